// The §6 tools from Swift: each tool once with its skeleton change, undo,
// and an error path that changes nothing.
import PAMesh
import XCTest

final class SculptTests: XCTestCase {
    private func tube() throws -> Mesh {
        let mesh = try Mesh.empty()
        let curve = (0...12).map { SIMD3<Double>(-3 + 0.5 * Double($0), 0, 0) }
        try mesh.createShape(along: curve, radii: Array(repeating: 1, count: 13), spines: 16)
        return mesh
    }

    func testShapeAndPicking() throws {
        let mesh = try tube()
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(try mesh.poles().count, 2)
        let camera = Camera.lookingAt(.zero, from: [0, -10, 0], up: [0, 0, 1])
        let v = try XCTUnwrap(try mesh.pickVertex(at: [500, 400], camera: camera, within: 80))
        XCTAssertLessThan(try mesh.positions()[v].y, 0, "the picked vertex faces the camera")
        let hit = try XCTUnwrap(try mesh.pickSurface(at: [500, 400], camera: camera))
        XCTAssertEqual(hit.weights.reduce(0, +), 1, accuracy: 1e-12)
        XCTAssertNil(try mesh.pickSurface(at: [2, 2], camera: camera))
        XCTAssertNotNil(try mesh.castRay(from: [0, 0, 10], direction: [0, 0, -1]))
        XCTAssertEqual(try mesh.nearestPole(to: [9, 0, 0]), try mesh.poles().first { try mesh.positions()[$0].x > 0 })
        let before = try mesh.positions()
        XCTAssertThrowsError(try mesh.createShape(along: [.zero, [1, 0, 0]], radii: [1, -1])) { error in
            XCTAssertEqual((error as? PAMError)?.status, .invalidArgument)
        }
        var singular = camera
        singular.projection = simd_double4x4(diagonal: SIMD4(0, 0, 0, 0))
        XCTAssertThrowsError(try mesh.pickVertex(at: [1, 1], camera: singular))
        XCTAssertEqual(try mesh.positions(), before)
    }

    func testBranchesMirrorExtendDeleteAndUndo() throws {
        let mesh = try tube()
        let v = try XCTUnwrap(try mesh.nearestVertex(to: [0.2, 1.5, 0.3]))
        let p = try mesh.positions()[v]
        let curve = (0..<8).map { p + SIMD3<Double>(0, 2.5 * Double($0) / 7, 0) }
        let before = try mesh.positions()
        let made = try mesh.createBranch(at: v, along: curve, width: 1.0, mirror: MirrorPlane(normal: [0, 1, 0]))
        XCTAssertTrue(made.mirrored)
        XCTAssertEqual(made.poles.count, 2)
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(try mesh.poles().count, 4)
        try mesh.undo()
        XCTAssertEqual(try mesh.positions(), before)
        try mesh.redo()
        let tip = try mesh.positions()[made.poles[0]]
        let extended = try mesh.extendBranch(atPole: made.poles[0], along: (0..<5).map { tip + SIMD3<Double>(0.3 * Double($0), 0, 0) })
        XCTAssertTrue(extended.extended)
        let pin = try XCTUnwrap(try mesh.nearestVertex(to: p + SIMD3<Double>(0, 0.8, 0)))
        let deleted = try mesh.deleteBranch(pinnedAt: pin, towards: try mesh.positions()[extended.poles[0]])
        XCTAssertGreaterThan(deleted.removedVertexCount, 10)
        XCTAssertNil(try mesh.validate())
        let now = try mesh.positions()
        XCTAssertThrowsError(try mesh.createBranch(at: v, along: curve, width: 100)) { error in
            XCTAssertEqual((error as? PAMError)?.status, .invalidArgument)
        }
        XCTAssertThrowsError(try mesh.deleteBranch(pinnedAt: deleted.poles[0])) { error in
            XCTAssertEqual((error as? PAMError)?.status, .invalidArgument, "a pin on a pole")
        }
        XCTAssertEqual(try mesh.positions(), now)
    }

    func testStrokeOnScreen() throws {
        let mesh = try tube()
        let camera = Camera.lookingAt(.zero, from: [0, -12, 0], up: [0, 0, 1])
        let start = camera.project(try mesh.positions()[try XCTUnwrap(try mesh.nearestVertex(to: [0, -1, 0]))])
        let stroke = (0..<16).map { TouchSample(x: start.x + 15 * Double($0), y: start.y, time: 0.02 * Double($0)) }
        let made = try mesh.createBranch(fromStroke: stroke, camera: camera)
        XCTAssertFalse(made.extended)
        XCTAssertNil(try mesh.validate())
        let miss = (0..<5).map { TouchSample(x: Double($0), y: 2, time: 0.1 * Double($0)) }
        XCTAssertThrowsError(try mesh.createBranch(fromStroke: miss, camera: camera))
    }

    func testDetachMovePasteCancelAndClone() throws {
        let mesh = try tube()
        let v = try XCTUnwrap(try mesh.nearestVertex(to: [0.2, 1.5, 0.3]))
        let p = try mesh.positions()[v]
        let made = try mesh.createBranch(at: v, along: (0..<8).map { p + SIMD3<Double>(0, 3 * Double($0) / 7, 0) }, width: 1.2)
        let tip = try mesh.positions()[made.poles[0]]
        let pin = try XCTUnwrap(try mesh.nearestVertex(to: p + SIMD3<Double>(0, 1.6, 0)))
        let target = try XCTUnwrap(try mesh.nearestVertex(to: [2, -1, 0]))
        let start = try mesh.positions()
        let edit = try BranchEdit.detach(from: mesh, pinnedAt: pin, towards: tip)
        XCTAssertFalse(try edit.branchVertices().isEmpty)
        XCTAssertThrowsError(try mesh.undo()) { error in
            XCTAssertEqual((error as? PAMError)?.status, .groupState, "undo waits for the gesture")
        }
        try edit.rotate(to: 0.5)
        try edit.move(to: target)
        let pasted = try edit.paste()
        XCTAssertTrue(pasted.movedToNewPlace)
        XCTAssertNil(try mesh.validate())
        try mesh.undo()
        XCTAssertEqual(try mesh.positions(), start)
        let again = try BranchEdit.detach(from: mesh, pinnedAt: pin, towards: tip)
        try again.move(to: target)
        try again.cancel()
        XCTAssertEqual(try mesh.positions(), start)
        let poles = try mesh.poles().count
        let copy = try BranchEdit.copy(from: mesh, pinnedAt: pin, towards: tip)
        XCTAssertThrowsError(try copy.paste(), "a copy must be placed first")
        try copy.move(to: target)
        try copy.paste()
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(try mesh.poles().count, poles + 1)
    }
}
