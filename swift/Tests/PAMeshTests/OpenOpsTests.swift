// Opening and closing PAMs (§3.1, Figure 5c) through the Swift API:
// Mesh.branch, incise(along:), boundaryLoops, capBoundary(a:b:pole:),
// attach(_:from:to:rotation:), removeFeature(from:to:) and
// validate(allowRibBoundaries:). Open results fail default validation with
// .openBoundary and pass the open mode; closed results validate; every step
// undoes and redoes bit for bit; rejected calls change nothing.
//
// Capsule ids: vertex 0 is the south pole, vertex j of rib loop i is
// 1 + i·spines + j; the half-edge (1+i·S+j) -> (1+i·S+j+1) lies north of loop i.
import XCTest
import PAMesh

final class OpenOpsTests: XCTestCase {
    private func v(_ spines: Int, _ loop: Int, _ j: Int) -> Int { 1 + loop * spines + j % spines }

    private func assertOpen(_ mesh: Mesh, file: StaticString = #filePath, line: UInt = #line) throws {
        XCTAssertEqual(try mesh.validate()?.rule, .openBoundary, file: file, line: line)
        XCTAssertNil(try mesh.validate(allowRibBoundaries: true), file: file, line: line)
    }

    private func junctions(_ mesh: Mesh) throws -> Int { try mesh.skeletonNodeKinds().filter { $0 == .junction }.count }

    /// Undoes back through `states` and redoes forward, comparing exactly.
    private func assertUndoRedo(_ mesh: Mesh, _ states: [MeshState],
                                file: StaticString = #filePath, line: UInt = #line) throws {
        for i in stride(from: states.count - 1, to: 0, by: -1) {
            try mesh.undo()
            XCTAssertEqual(try MeshState(mesh), states[i - 1], "undo to \(i - 1)", file: file, line: line)
        }
        for i in 1..<states.count {
            try mesh.redo()
            XCTAssertEqual(try MeshState(mesh), states[i], "redo to \(i)", file: file, line: line)
        }
    }

    func testBranchIsAnOpenPAM() throws {
        let b = try Mesh.branch(ribLoops: 3, spines: 6)
        try assertOpen(b)
        let c = try b.counts
        XCTAssertEqual(c.vertices, 19)
        XCTAssertEqual(c.faces, 18)
        XCTAssertEqual(c.poles, 1)
        let loops = try b.boundaryLoops()
        XCTAssertEqual(loops.count, 1)
        XCTAssertEqual(loops.first?.sorted(), Array(0..<6))
        XCTAssertEqual(try b.positions().last?.z ?? 0, 2, accuracy: 1e-12)
        XCTAssertEqual(assertPAMError(try Mesh.branch(ribLoops: 3, spines: 2))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Mesh.branch(ribLoops: 0, spines: 6))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Mesh.branch(ribLoops: 2, spines: 6, radius: 0))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Mesh.branch(ribLoops: -1, spines: 6))?.status, .invalidArgument)
    }

    func testInciseAndCapUndoRedoExactly() throws {
        for n in Int(2)...4 {
            let mesh = try Mesh.capsule(ribLoops: 3, spines: 8)
            let before = try mesh.counts
            var states = [try MeshState(mesh)]
            let path = (0...n).map { v(8, 1, $0) }
            let copies = try mesh.incise(along: path)
            XCTAssertEqual(copies, (0..<Int(n) - 1).map { Int(before.vertices + $0) })
            try assertOpen(mesh)
            let loops = try mesh.boundaryLoops()
            XCTAssertEqual(loops.map(\.count), [2 * Int(n)])
            XCTAssertEqual(loops[0].sorted(), (path + copies).sorted())
            states.append(try MeshState(mesh))
            let pole = try mesh.capBoundary(from: loops[0][0], to: loops[0][1])
            XCTAssertEqual(Int(pole), before.vertices + Int(n) - 1)
            XCTAssertNil(try mesh.validate())
            XCTAssertEqual(try mesh.boundaryLoops(), [])
            let after = try mesh.counts
            XCTAssertEqual(after.poles, before.poles + 1)
            XCTAssertEqual(after.faces, before.faces + 2 * Int(n))
            XCTAssertEqual(try junctions(mesh), 1)
            XCTAssertEqual(try mesh.journalInfo.undoSteps, 2)
            states.append(try MeshState(mesh))
            try assertUndoRedo(mesh, states)
        }
    }

    func testCapAtAGivenPosition() throws {
        let mesh = try Mesh.capsule(ribLoops: 3, spines: 6)
        try mesh.incise(along: [v(6, 1, 0), v(6, 1, 1), v(6, 1, 2)])
        let loop = try mesh.boundaryLoops()[0]
        let p = SIMD3(0.125, -3.5, 1e-3)
        let pole = try mesh.capBoundary(from: loop[0], to: loop[1], pole: p)
        XCTAssertEqual(bits([try mesh.positions()[Int(pole)]]), bits([p]))
        XCTAssertNil(try mesh.validate())
    }

    func testCuttingAWholeLoopGivesTwoCapsules() throws {
        let mesh = try Mesh.capsule(ribLoops: 4, spines: 6)
        var states = [try MeshState(mesh)]
        let ring = (0..<6).map { v(6, 1, Int($0)) }
        XCTAssertEqual(try mesh.incise(along: ring + [ring[0]]).count, 6)
        try assertOpen(mesh)
        states.append(try MeshState(mesh))
        let loops = try mesh.boundaryLoops()
        XCTAssertEqual(loops.map(\.count), [6, 6])
        for loop in loops {
            try mesh.capBoundary(from: loop[0], to: loop[1])
            states.append(try MeshState(mesh))
        }
        XCTAssertNil(try mesh.validate())
        let c = try mesh.counts
        XCTAssertEqual(c.poles, 4)
        XCTAssertEqual(c.skeletonNodes - c.skeletonArcs, 2)
        try assertUndoRedo(mesh, states)
    }

    func testInciseAndAttachBranches() throws {
        for spines in [4, 5, 3, 7] {
            let mesh = try Mesh.capsule(ribLoops: 4, spines: 8)
            let feature = try Mesh.branch(ribLoops: 3, spines: spines)
            let featureState = try MeshState(feature)
            let poles = try mesh.counts.poles
            var states = [try MeshState(mesh)]
            try mesh.incise(along: [v(8, 1, 0), v(8, 1, 1), v(8, 1, 2)])
            states.append(try MeshState(mesh))
            let opened = try mesh.counts
            let loop = try mesh.boundaryLoops()[0]
            XCTAssertEqual(loop.count, 4)
            try mesh.attach(feature, from: loop[0], to: loop[1], rotation: 1)
            XCTAssertNil(try mesh.validate(), "branch of \(spines) spines")
            XCTAssertEqual(try mesh.boundaryLoops(), [])
            // The feature is matched to four loop edges: 3 loops of 4 and a pole.
            XCTAssertEqual(try mesh.counts.vertices, opened.vertices + 2 * 4 + 1)
            XCTAssertEqual(try mesh.counts.poles, poles + 1)
            XCTAssertEqual(try junctions(mesh), 1)
            let kinds = try mesh.skeletonNodeKinds()
            let degree = nodeDegrees(try mesh.skeletonArcs(), nodeCount: kinds.count)
            XCTAssertEqual(zip(kinds, degree).filter { $0.0 == .junction }.map(\.1), [3])
            XCTAssertEqual(try MeshState(feature), featureState, "the feature changed")
            states.append(try MeshState(mesh))
            try assertUndoRedo(mesh, states)
        }
    }

    func testCutAndAttachBothSides() throws {
        let mesh = try Mesh.capsule(ribLoops: 4, spines: 6)
        var states = [try MeshState(mesh)]
        let ring = (0..<6).map { v(6, 3, Int($0)) }
        try mesh.incise(along: ring + [ring[0]])
        states.append(try MeshState(mesh))
        for loops in [4, 2] {
            let loop = try mesh.boundaryLoops()[0]
            try mesh.attach(try Mesh.branch(ribLoops: loops, spines: 6), from: loop[0], to: loop[1])
            states.append(try MeshState(mesh))
        }
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(try mesh.counts.poles, 4)
        try assertUndoRedo(mesh, states)
    }

    func testRemoveFeatureOfACapsule() throws {
        let mesh = try Mesh.capsule(ribLoops: 5, spines: 6)
        let start = try MeshState(mesh)
        let ring = (0..<6).map { Int(v(6, 3, Int($0))) }
        let points = try mesh.positions()
        let centroid = ring.map { points[$0] }.reduce(SIMD3<Double>(), +) / 6
        let pole = try XCTUnwrap(try mesh.removeFeature(from: v(6, 3, 0), to: v(6, 3, 1)), "a capped cut makes a pole")
        XCTAssertNil(try mesh.validate())
        let c = try mesh.counts
        XCTAssertEqual(c.poles, 2)
        XCTAssertEqual(c.skeletonNodes, 6)
        XCTAssertEqual(c.faces, 30)
        XCTAssertTrue(try mesh.poles().contains(pole))
        let q = try mesh.positions()[Int(pole)]
        XCTAssertEqual(q.x, centroid.x, accuracy: 1e-12)
        XCTAssertEqual(q.y, centroid.y, accuracy: 1e-12)
        XCTAssertEqual(q.z, centroid.z, accuracy: 1e-12)
        try assertUndoRedo(mesh, [start, try MeshState(mesh)])
    }

    func testErrorsChangeNothing() throws {
        let mesh = try Mesh.capsule(ribLoops: 3, spines: 8)
        let state = try MeshState(mesh)
        let a = v(8, 1, 0), b = v(8, 1, 1), c = v(8, 1, 2)
        XCTAssertEqual(assertPAMError(try mesh.incise(along: [0, v(8, 0, 0)]))?.status, .invalidArgument)  // a spine
        XCTAssertEqual(assertPAMError(try mesh.incise(along: [a, v(8, 2, 4)]))?.status, .invalidArgument)  // not adjacent
        XCTAssertEqual(assertPAMError(try mesh.incise(along: [a]))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try mesh.incise(along: []))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try mesh.incise(along: [a, 100_000]))?.status, .outOfRange)
        XCTAssertEqual(assertPAMError(try mesh.capBoundary(from: a, to: b))?.status, .invalidArgument)  // closed
        XCTAssertEqual(assertPAMError(try mesh.removeFeature(from: 0, to: v(8, 0, 0)))?.status, .invalidArgument)
        let branch = try Mesh.branch(ribLoops: 2, spines: 4)
        XCTAssertEqual(assertPAMError(try mesh.attach(branch, from: a, to: b))?.status, .invalidArgument)
        XCTAssertEqual(try MeshState(mesh), state)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 0)

        try mesh.incise(along: [a, b, c])
        let opened = try MeshState(mesh)
        let steps = try mesh.journalInfo
        let loop = try mesh.boundaryLoops()[0]
        XCTAssertEqual(assertPAMError(try mesh.capBoundary(from: loop[1], to: loop[0]))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try mesh.capBoundary(from: loop[0], to: loop[1], pole: SIMD3(.nan, 0, 0)))?.status,
                       .nonFinite)
        XCTAssertEqual(assertPAMError(try mesh.attach(mesh, from: loop[0], to: loop[1]))?.status,
                       .invalidArgument)
        XCTAssertEqual(assertPAMError(try mesh.attach(try Mesh.capsule(), from: loop[0], to: loop[1]))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try mesh.removeFeature(from: loop[0], to: loop[1]))?.status, .invalidArgument)
        XCTAssertEqual(try MeshState(mesh), opened)
        XCTAssertEqual(try mesh.journalInfo, steps)

        let torus = try Mesh.torus()
        let torusState = try MeshState(torus)
        let rib = try torus.edges()[try torus.edgeKinds().firstIndex(of: .rib)!]
        XCTAssertEqual(assertPAMError(try torus.removeFeature(from: rib.v0, to: rib.v1))?.status, .notPAM)
        XCTAssertEqual(try MeshState(torus), torusState)
        let junction = try Mesh.junction()
        let nodes = try junction.vertexNodes(), kinds = try junction.skeletonNodeKinds()
        let junctionRib = zip(try junction.edges(), try junction.edgeKinds()).first {
            $0.1 == .rib && kinds[Int(nodes[Int($0.0.v0)])] == .junction
        }!.0
        // At a junction the branch is cut off and the hole stitched shut:
        // the other two branches join, no pole is made.
        let junctionState = try MeshState(junction)
        XCTAssertNil(try junction.removeFeature(from: junctionRib.v0, to: junctionRib.v1), "stitched: no pole")
        XCTAssertNil(try junction.validate())
        XCTAssertEqual(try junctions(junction), 0)
        XCTAssertEqual(try junction.poles().count, 2)
        try junction.undo()
        XCTAssertEqual(try MeshState(junction), junctionState)
    }
}
