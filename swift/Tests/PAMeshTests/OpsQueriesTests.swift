// Skeleton queries and piece operations (§3.1) through the Swift API:
// loops(adjacentTo: _:), branchOnSide(a:b:), spineChain(from:toLoop:),
// nearestLoop(to:), stitchBoundaries(a1:b1:a2:b2:rotation:) and
// splitComponent(containing:). Stitching a closed incision back with the matching
// rotation restores the start bit for bit; splitting it gives two open pieces
// that cap into closed PAMs; rejected calls change nothing.
//
// Capsule ids: vertex 0 is the south pole, vertex j of rib loop i is
// 1 + i·spines + j, the north pole 1 + ribLoops·spines; rib loop i is node i,
// the poles follow. The half-edge (1+i·S+j) -> (1+i·S+j+1) lies north of loop i.
import XCTest
import PAMesh

final class OpsQueriesTests: XCTestCase {
    private func v(_ spines: Int, _ loop: Int, _ j: Int) -> Int { 1 + loop * spines + j % spines }

    private func cutWholeLoop(_ mesh: Mesh, spines: Int, loop: Int) throws {
        let path = (0..<spines).map { v(spines, loop, $0) }
        try mesh.incise(along: path + [path[0]])
    }

    /// `body` throws a PAMError with `status`; mesh and journal stay as they were.
    private func assertRejected(_ mesh: Mesh, _ status: PAMStatus, _ body: () throws -> Void,
                                file: StaticString = #filePath, line: UInt = #line) throws {
        let before = try MeshState(mesh)
        let journal = try mesh.journalInfo
        XCTAssertEqual(assertPAMError(try body(), file: file, line: line)?.status, status, file: file, line: line)
        XCTAssertEqual(try MeshState(mesh), before, "a rejected call changed the mesh", file: file, line: line)
        XCTAssertEqual(try mesh.journalInfo, journal, "a rejected call changed the journal", file: file, line: line)
    }

    func testCapsuleLoopsFormAPath() throws {
        let mesh = try Mesh.capsule(ribLoops: 4, spines: 6)
        var ends = 0
        for loop in Int(0)..<4 {
            let adjacent = try mesh.loops(adjacentTo: loop)
            XCTAssertEqual(adjacent, [loop - 1, loop + 1].filter { 0 <= $0 && $0 < 4 }, "loop \(loop)")
            if adjacent.count == 1 { ends += 1 }
        }
        XCTAssertEqual(ends, 2)
        try assertRejected(mesh, .outOfRange) { _ = try mesh.loops(adjacentTo: 4) }
    }

    func testBranchSidesOfACapsuleLoop() throws {
        let (r, s): (Int, Int) = (4, 6)
        let mesh = try Mesh.capsule(ribLoops: Int(r), spines: Int(s))
        let faces = try mesh.counts.faces
        for loop in Int(0)..<r {
            let north = try mesh.branch(from: v(s, loop, 2), to: v(s, loop, 3))
            let south = try mesh.branch(from: v(s, loop, 3), to: v(s, loop, 2))
            XCTAssertEqual(south.nodes, Array(0..<loop) + [r])
            XCTAssertEqual(north.nodes, Array((loop + 1)..<r) + [r + 1])
            XCTAssertEqual(south.faces.count, Int(loop + 1) * Int(s))
            XCTAssertEqual(north.faces.count + south.faces.count, faces)
            XCTAssertTrue(Set(north.faces).isDisjoint(with: south.faces))
            XCTAssertEqual(south.vertices.count, 1 + Int(loop * s))
            XCTAssertEqual(south.vertices, south.vertices.sorted())
        }
        // A spine, and a boundary half-edge after an incision.
        try assertRejected(mesh, .invalidArgument) { _ = try mesh.branch(from: 0, to: v(s, 0, 0)) }
        try assertRejected(mesh, .outOfRange) { _ = try mesh.branch(from: v(s, 1, 0), to: v(s, 1, 3)) }
        try mesh.incise(along: [v(s, 1, 0), v(s, 1, 1), v(s, 1, 2)])
        let loop = try mesh.boundaryLoops()[0]
        try assertRejected(mesh, .invalidArgument) { _ = try mesh.branch(from: loop[0], to: loop[1]) }
    }

    func testJunctionFanSide() throws {
        let mesh = try Mesh.junction()
        let poles = Set(try mesh.poles())
        let kinds = try mesh.skeletonNodeKinds()
        let nodes = try mesh.vertexNodes()
        let faces = try mesh.faces()
        let junction = Int(kinds.firstIndex(of: .junction) ?? -1)
        guard let triangle = faces.first(where: { $0.count == 3 }),
              let k = triangle.firstIndex(where: { poles.contains($0) }) else {
            return XCTFail("no fan triangle")
        }
        let pole = triangle[k], a = triangle[(k + 1) % 3], b = triangle[(k + 2) % 3]
        let fan = try mesh.branch(from: a, to: b)
        XCTAssertEqual(fan.nodes, [nodes[Int(pole)]])
        XCTAssertEqual(fan.vertices, [pole])
        XCTAssertEqual(fan.faces, faces.indices.filter { faces[$0].contains(pole) }.map { Int($0) })
        let rest = try mesh.branch(from: b, to: a)
        XCTAssertEqual(rest.nodes.count + 2, kinds.count)
        XCTAssertEqual(rest.faces.count + fan.faces.count, faces.count)
        XCTAssertTrue(rest.nodes.contains(junction))
    }

    func testSpineChainsAndNearestLoops() throws {
        let (r, s): (Int, Int) = (5, 8)
        let mesh = try Mesh.capsule(ribLoops: Int(r), spines: Int(s), length: 6)
        let nodes = try mesh.vertexNodes()
        let centres = try mesh.skeletonNodes()
        for loop in Int(0)..<r {
            let chain = try mesh.spineChain(from: 0, toLoop: loop)
            XCTAssertEqual(chain.count, Int(loop) + 2)
            XCTAssertEqual(chain.first, 0)
            XCTAssertEqual(chain.last.map { nodes[Int($0)] }, loop)
            for (x, y) in zip(chain, chain.dropFirst()) {
                XCTAssertEqual(try mesh.kind(ofEdge: try XCTUnwrap(mesh.edge(between: x, and: y))), .spine)
            }
            XCTAssertEqual(try mesh.nearestLoop(to: centres[Int(loop)]), loop)
            XCTAssertEqual(try mesh.nearestLoop(to: centres[Int(loop)] + SIMD3(0.03, -0.02, 0.01)), loop)
        }
        XCTAssertEqual(try mesh.spineChain(from: v(s, 2, 5), toLoop: 2), [])
        try assertRejected(mesh, .outOfRange) { _ = try mesh.spineChain(from: 0, toLoop: r) }
        try assertRejected(mesh, .nonFinite) { _ = try mesh.nearestLoop(to: SIMD3(0, .nan, 0)) }
    }

    func testStitchRestoresAClosedIncision() throws {
        let (r, s): (Int, Int) = (4, 6)
        let mesh = try Mesh.capsule(ribLoops: Int(r), spines: Int(s))
        let start = try MeshState(mesh)
        let vertices = try mesh.counts.vertices
        try cutWholeLoop(mesh, spines: s, loop: 1)
        let opened = try MeshState(mesh)
        let loops = try mesh.boundaryLoops().sorted { $0.min()! < $1.min()! }
        XCTAssertEqual(loops.count, 2)
        let (orig, copy) = (loops[0], loops[1])
        XCTAssertTrue(orig.max()! < Int(vertices) && copy.min()! >= Int(vertices))
        // The rotation meeting every vertex with its own copy.
        let p = try mesh.positions().map { [$0.x.bitPattern, $0.y.bitPattern, $0.z.bitPattern] }
        let n = orig.count
        guard let rotation = (0..<n).first(where: { rot in
            (0..<n).allSatisfy { i in p[Int(orig[i])] == p[Int(copy[((rot - i) % n + n) % n])] }
        }) else { return XCTFail("no matching rotation") }
        try mesh.stitchBoundary(from: orig[0], to: orig[1], toBoundaryFrom: copy[0], to: copy[1], rotation: rotation)
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(try mesh.boundaryLoops(), [])
        XCTAssertEqual(try mesh.counts.vertices, vertices)
        XCTAssertEqual(bits(try mesh.positions()), start.positionBits)
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), opened)
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), start)
        try mesh.redo()
        // Refused: a loop to itself.
        try assertRejected(mesh, .invalidArgument) {
            try mesh.stitchBoundary(from: orig[0], to: orig[1], toBoundaryFrom: orig[2], to: orig[3])
        }
        XCTAssertEqual(try MeshState(mesh), opened)
    }

    func testSplitComponentGivesTwoCappablePieces() throws {
        let (r, s): (Int, Int) = (5, 6)
        let mesh = try Mesh.capsule(ribLoops: Int(r), spines: Int(s))
        try cutWholeLoop(mesh, spines: s, loop: 1)
        let opened = try MeshState(mesh)
        let total = try mesh.counts.faces
        let faces = try mesh.faces()
        guard let south = faces.firstIndex(where: { $0.contains(0) }) else { return XCTFail("no face at the pole") }
        let piece = try mesh.splitComponent(containing: Int(south))
        XCTAssertEqual(try piece.counts.faces, 2 * Int(s))
        XCTAssertEqual(try piece.counts.faces + mesh.counts.faces, total)
        XCTAssertEqual(try piece.journalInfo.undoSteps, 0)
        for part in [mesh, piece] {
            XCTAssertEqual(try part.validate()?.rule, .openBoundary)
            XCTAssertNil(try part.validate(allowRibBoundaries: true))
            let loops = try part.boundaryLoops()
            XCTAssertEqual(loops.map(\.count), [Int(s)])
            try part.capBoundary(from: loops[0][0], to: loops[0][1])
            XCTAssertNil(try part.validate())
        }
        try mesh.undo()  // the cap
        try mesh.undo()  // the split
        XCTAssertEqual(try MeshState(mesh), opened)
        // Refused: the whole of a connected mesh.
        let whole = try Mesh.capsule(ribLoops: 2, spines: 5)
        try assertRejected(whole, .invalidArgument) { _ = try whole.splitComponent(containing: 0) }
        try assertRejected(whole, .outOfRange) { _ = try whole.splitComponent(containing: 1000) }
    }
}
