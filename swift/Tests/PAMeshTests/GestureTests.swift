// The §6 gestures from Swift: each tool begun, updated and ended or
// cancelled, the changed-vertex query against the mesh, the render buffer,
// a recorded run replayed (also through JSON) to identical bits, and error
// paths that change nothing.
import Foundation
import PAMesh
import XCTest

final class GestureTests: XCTestCase {
    /// 21 rib loops of 12 vertices along z, radius 1, poles at z = ±6.
    private func tube() throws -> Mesh {
        try Mesh.capsule(ribLoops: 21, spines: 12, radius: 1, length: 12)
    }

    private func camera(z: Double = 0) -> Camera {
        Camera.lookingAt([0, 0, z], from: [0, -14, z], up: [0, 0, 1])
    }

    private func vertex(_ mesh: Mesh, _ p: SIMD3<Double>) throws -> Int {
        try XCTUnwrap(try mesh.nearestVertex(to: p))
    }

    /// Every moved vertex is listed, with the mesh's position and a unit normal.
    private func checkChanges(_ g: Gesture, before: [SIMD3<Double>], file: StaticString = #filePath,
                              line: UInt = #line) throws -> GestureChanges {
        let c = try g.changes()
        let now = try g.mesh.positions()
        let listed = Set(c.ids)
        XCTAssertEqual(listed.count, c.ids.count, "no vertex listed twice", file: file, line: line)
        for v in now.indices where now[v] != before[v] {
            XCTAssertTrue(listed.contains(v), "vertex \(v) moved but is not listed", file: file, line: line)
        }
        for (k, v) in c.ids.enumerated() {
            XCTAssertEqual(c.positions[k], now[v], file: file, line: line)
            XCTAssertEqual((c.normals[k] * c.normals[k]).sum(), 1, accuracy: 1e-12, file: file, line: line)
        }
        XCTAssertEqual(c.stamp, g.stamp, file: file, line: line)
        return c
    }

    func testPose3DEndsAsOneUndoStepAndCancelIsExact() throws {
        let mesh = try tube()
        let before = try mesh.positions()
        let g = try Gesture.pose(on: mesh, pivot: try vertex(mesh, [1, 0, 2]), pin: try vertex(mesh, [1, 0, -2]))
        XCTAssertEqual(g.kind, .pose)
        XCTAssertTrue(g.isActive)
        let a = 0.5
        var bend = matrix_identity_double4x4
        bend[1][1] = cos(a); bend[2][1] = -sin(a); bend[1][2] = sin(a); bend[2][2] = cos(a)
        try g.update(transform: bend)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 0)
        let c = try checkChanges(g, before: before)
        XCTAssertGreaterThan(c.ids.count, 12)
        XCTAssertTrue(try g.changes(since: c.stamp).ids.isEmpty)
        // The mesh refuses edits meanwhile.
        XCTAssertThrowsError(try mesh.undo()) { XCTAssertEqual(($0 as? PAMError)?.status, .groupState) }
        XCTAssertThrowsError(try mesh.transform(by: matrix_identity_double4x4)) {
            XCTAssertEqual(($0 as? PAMError)?.status, .groupState)
        }
        let result = try g.end()
        XCTAssertEqual(result.kind, .pose)
        XCTAssertEqual(result.updateCount, 1)
        XCTAssertFalse(g.isActive)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 1)
        let after = try mesh.positions()
        try mesh.undo()
        XCTAssertEqual(try mesh.positions(), before)
        try mesh.redo()
        XCTAssertEqual(try mesh.positions(), after)
        // Cancel, and a gesture released while active, restore bit for bit.
        let h = try Gesture.pose(on: mesh, pivot: try vertex(mesh, [1, 0, 3.5]))
        try h.update(transform: bend)
        XCTAssertNotEqual(try mesh.positions(), after)
        try h.cancel()
        XCTAssertEqual(try mesh.positions(), after)
        do {
            let k = try Gesture.pose(on: mesh, pivot: try vertex(mesh, [1, 0, 3.5]))
            try k.update(transform: bend)
        }
        XCTAssertEqual(try mesh.positions(), after)
        try mesh.undo()
        XCTAssertEqual(try mesh.positions(), before)
    }

    func testSculptContourPatAndRenderBuffer() throws {
        let mesh = try tube()
        let cam = camera()
        let before = try mesh.positions()
        let mid = cam.project([0, -1, 0])
        // Both fingers on the model: a bump.
        let g = try Gesture.sculpt(on: mesh, camera: cam, fingers: [TouchSample(x: mid.x - 50, y: mid.y, time: 0),
                                                                    TouchSample(x: mid.x + 50, y: mid.y, time: 0)])
        XCTAssertEqual(g.kind, .sculpt)
        try g.update(fingers: [TouchSample(x: mid.x - 30, y: mid.y, time: 0.1), TouchSample(x: mid.x + 30, y: mid.y, time: 0.1)])
        let centre = try vertex(mesh, [0, -1, 0])
        XCTAssertLessThan(try mesh.positions()[centre].y, before[centre].y - 1e-3)
        _ = try checkChanges(g, before: before)
        try g.end()
        // Both beside it: a contour.
        let bumped = try mesh.positions()
        let c = try Gesture.sculpt(on: mesh, camera: cam, fingers: [TouchSample(x: mid.x - 150, y: mid.y + 100, time: 0),
                                                                    TouchSample(x: mid.x + 150, y: mid.y + 100, time: 0)])
        XCTAssertEqual(c.kind, .contour)
        try c.update(fingers: [TouchSample(x: mid.x - 200, y: mid.y + 100, time: 0.1),
                               TouchSample(x: mid.x + 200, y: mid.y + 100, time: 0.1)])
        _ = try checkChanges(c, before: bumped)
        try c.cancel()
        XCTAssertEqual(try mesh.positions(), bumped)
        // Patting flattens the bump.
        let p = try Gesture.pat(on: mesh, camera: cam, tap: TouchSample(x: mid.x, y: mid.y, time: 0), radiusPixels: 80)
        XCTAssertEqual(p.kind, .pat)
        try p.update(pats: 3)
        XCTAssertGreaterThan(try mesh.positions()[centre].y, bumped[centre].y + 1e-4)
        try p.end()
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 2)
        // 3D contour, mirrored across z = 0.
        let up = try vertex(mesh, [1, 0, 3]), down = try vertex(mesh, [1, 0, -3])
        let k = try Gesture.contour(on: mesh, loopVertex: up, options: GestureOptions(mirror: MirrorPlane(normal: [0, 0, 1])))
        try k.update(amount: 1.2)
        let r = try k.end()
        XCTAssertTrue(r.mirrored)
        let q = try mesh.positions()
        XCTAssertEqual((q[up].x * q[up].x + q[up].y * q[up].y).squareRoot(),
                       (q[down].x * q[down].x + q[down].y * q[down].y).squareRoot(), accuracy: 1e-9)
        // The render buffer: 2 triangles per quad, 1 per triangle, unit normals.
        let faces = try mesh.faces()
        let rb = try mesh.renderBuffer()
        XCTAssertEqual(rb.triangles.count, 3 * faces.reduce(0) { $0 + $1.count - 2 })
        XCTAssertEqual(rb.normals.count, q.count)
        for n in rb.normals { XCTAssertEqual((n * n).sum(), 1, accuracy: 1e-12) }
        XCTAssertEqual(rb.colors?.count, q.count)
        XCTAssertNil(try mesh.renderBuffer(colors: false).colors)
    }

    /// A recorded run of every tool replays on fresh meshes to the same bits,
    /// also after a JSON round trip of the events.
    func testRecordedRunReplaysToIdenticalBits() throws {
        let live = try tube()
        let recorder = GestureRecorder()
        let cam = camera()
        let pivot = try vertex(live, [0, -1, 2.5])
        let camP = camera(z: try live.positions()[pivot].z)
        let pp = camP.project(try live.positions()[pivot])
        let pose = try Gesture.pose(on: live, camera: camP, pivot: TouchSample(x: pp.x, y: pp.y, time: 0),
                                    fingers: [TouchSample(x: pp.x - 60, y: pp.y, time: 0),
                                              TouchSample(x: pp.x + 60, y: pp.y, time: 0)], recordingInto: recorder)
        for k in 1...4 {
            let a = 0.07 * Double(k)
            try pose.update(fingers: [TouchSample(x: pp.x - 60 * cos(a), y: pp.y - 60 * sin(a), time: 0.05 * Double(k)),
                                      TouchSample(x: pp.x + 60 * cos(a), y: pp.y + 60 * sin(a), time: 0.05 * Double(k))])
        }
        try pose.end()
        let m = cam.project([0, -1, -1])
        let bump = try Gesture.sculpt(on: live, camera: cam, fingers: [TouchSample(x: m.x - 50, y: m.y, time: 0),
                                                                       TouchSample(x: m.x + 50, y: m.y, time: 0)],
                                      recordingInto: recorder)
        try bump.update(fingers: [TouchSample(x: m.x - 35, y: m.y, time: 0.1), TouchSample(x: m.x + 35, y: m.y, time: 0.1)])
        try bump.end()
        let stretch = try Gesture.pose(on: live, pivot: try vertex(live, [-1, 0, -3]),
                                       options: GestureOptions(targetEdgeLength: 0.9), recordingInto: recorder)
        try stretch.update(transform: simd_double4x4(diagonal: SIMD4(1, 1, 1.6, 1)))
        XCTAssertGreaterThan(try stretch.end().newVertices.count, 0)
        let contour = try Gesture.contour(on: live, loopVertex: try vertex(live, [1, 0, 1]), side: [1, 0, 0],
                                          recordingInto: recorder)
        try contour.update(amount: 0.85)
        try contour.end()
        let smooth = try Gesture.brush(on: live, centre: try vertex(live, [0, -1, -1]), radius: 1.2, mode: .smooth,
                                       recordingInto: recorder)
        try smooth.update(amount: 0.6)
        try smooth.cancel()
        let tap = cam.project(try live.positions()[try vertex(live, [0, -1, -1])])
        let pat = try Gesture.pat(on: live, camera: cam, tap: TouchSample(x: tap.x, y: tap.y, time: 0), radiusPixels: 60,
                                  recordingInto: recorder)
        try pat.update(pats: 2)
        try pat.end()
        XCTAssertNil(try live.validate())

        let events = recorder.events
        XCTAssertEqual(events.filter(\.isBegin).count, 6)
        let a = try tube(), b = try tube()
        let results = try Gesture.replay(events, on: a)
        XCTAssertEqual(results.map(\.kind), [.pose, .sculpt, .pose, .contour, .pat])
        let json = try JSONEncoder().encode(events)
        let decoded = try JSONDecoder().decode([GestureEvent].self, from: json)
        XCTAssertEqual(decoded, events)
        try Gesture.replay(decoded, on: b)
        XCTAssertEqual(try a.positions(), try live.positions())
        XCTAssertEqual(try b.positions(), try live.positions())
        XCTAssertEqual(try a.faces(), try live.faces())
        XCTAssertEqual(try b.faces(), try live.faces())
        XCTAssertEqual(try a.journalInfo.undoSteps, try live.journalInfo.undoSteps)
    }

    func testBadInputIsRefusedAndChangesNothing() throws {
        let mesh = try tube()
        let before = try mesh.positions()
        let cam = camera()
        let mid = cam.project([0, -1, 0])
        XCTAssertThrowsError(try Gesture.sculpt(on: mesh, camera: cam, fingers: [TouchSample(x: .nan, y: mid.y, time: 0),
                                                                                 TouchSample(x: mid.x, y: mid.y, time: 0)])) {
            XCTAssertEqual(($0 as? PAMError)?.status, .nonFinite)
        }
        var singular = cam
        singular.projection = simd_double4x4(diagonal: SIMD4(0, 0, 0, 0))
        XCTAssertThrowsError(try Gesture.pat(on: mesh, camera: singular, tap: TouchSample(x: mid.x, y: mid.y, time: 0),
                                             radiusPixels: 50)) {
            XCTAssertEqual(($0 as? PAMError)?.status, .invalidArgument)
        }
        XCTAssertThrowsError(try Gesture.pose(on: mesh, pivot: try vertex(mesh, [-1, 0, -2]), pin: try vertex(mesh, [1, 0, -2]))) {
            XCTAssertEqual(($0 as? PAMError)?.status, .invalidArgument, "pin and pivot on one loop")
        }
        XCTAssertThrowsError(try Gesture.brush(on: mesh, centre: 0, radius: 1)) {
            XCTAssertEqual(($0 as? PAMError)?.status, .invalidArgument, "a pole")
        }
        XCTAssertThrowsError(try Gesture.sculpt(on: mesh, camera: cam, fingers: [TouchSample(x: 1, y: 1, time: 0)]))
        XCTAssertEqual(try mesh.positions(), before)
        let g = try Gesture.brush(on: mesh, centre: try vertex(mesh, [1, 0, 0]), radius: 1)
        try g.update(amount: 0.2)
        let mid3 = try mesh.positions()
        XCTAssertThrowsError(try g.update(amount: .nan)) { XCTAssertEqual(($0 as? PAMError)?.status, .nonFinite) }
        XCTAssertThrowsError(try g.update(pats: 2)) { XCTAssertEqual(($0 as? PAMError)?.status, .invalidArgument) }
        XCTAssertThrowsError(try Gesture.brush(on: mesh, centre: 5, radius: 1)) {
            XCTAssertEqual(($0 as? PAMError)?.status, .groupState, "one gesture at a time")
        }
        XCTAssertEqual(try mesh.positions(), mid3)
        try g.cancel()
        XCTAssertEqual(try mesh.positions(), before)
        XCTAssertThrowsError(try g.end()) { XCTAssertEqual(($0 as? PAMError)?.status, .groupState) }
        XCTAssertThrowsError(try Gesture.replay([.updateAmount(1)], on: mesh)) {
            XCTAssertEqual(($0 as? PAMError)?.status, .invalidArgument)
        }
        XCTAssertEqual(try mesh.positions(), before)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 0)
    }
}
