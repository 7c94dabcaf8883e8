// Polar subdivision (§5) through the Swift API: Mesh.subdividePolar(levels:).
// One level splits every quad into four quads and every fan triangle into two
// triangles and two quads; poles keep their ids and double their valence;
// every region gets a new rib loop (same skeleton topology); original
// vertices stay within the input's bounding box. levels: 2 equals two calls
// bit for bit; one call is one journal step undone and redone exactly;
// rejected calls change neither mesh nor journal.
import XCTest
import CPAMesh
import PAMesh

final class SubdivisionTests: XCTestCase {
    private func valences(_ mesh: Mesh) throws -> [Int] {
        var valence = [Int](repeating: 0, count: try mesh.counts.vertices)
        for e in try mesh.edges() {
            valence[Int(e.v0)] += 1
            valence[Int(e.v1)] += 1
        }
        return valence
    }

    /// (leaves, cycle rank) of a connected skeleton.
    private func skeletonShape(_ mesh: Mesh) throws -> (leaves: Int, rank: Int) {
        let c = try mesh.counts
        let degree = nodeDegrees(try mesh.skeletonArcs(), nodeCount: c.skeletonNodes)
        return (degree.filter { $0 == 1 }.count, c.skeletonArcs - c.skeletonNodes + 1)
    }

    /// `after` is `before` subdivided once.
    private func assertOneLevel(_ before: Mesh, _ after: Mesh,
                                file: StaticString = #filePath, line: UInt = #line) throws {
        XCTAssertNil(try after.validate(), file: file, line: line)
        let c0 = try before.counts, c1 = try after.counts
        XCTAssertEqual(c1.faces, 4 * c0.quads + 4 * c0.triangles, file: file, line: line)
        XCTAssertEqual(c1.quads, 4 * c0.quads + 2 * c0.triangles, file: file, line: line)
        XCTAssertEqual(c1.triangles, 2 * c0.triangles, file: file, line: line)
        XCTAssertEqual(c1.vertices, c0.vertices + c0.edges + c0.faces, file: file, line: line)
        XCTAssertEqual(c1.vertices - c1.edges + c1.faces, c0.vertices - c0.edges + c0.faces,
                       file: file, line: line)

        let poles0 = try before.poles(), poles1 = try after.poles()
        XCTAssertEqual(poles1, poles0, file: file, line: line)
        let v0 = try valences(before), v1 = try valences(after)
        XCTAssertEqual(poles1.map { v1[Int($0)] }, poles0.map { 2 * v0[Int($0)] }, "pole valences",
                       file: file, line: line)

        XCTAssertEqual(c1.ribLoops, c0.ribLoops + c0.regions, file: file, line: line)
        XCTAssertEqual(c1.regions, 2 * c0.regions, file: file, line: line)
        XCTAssertEqual(c1.skeletonNodes, c0.skeletonNodes + c0.regions, file: file, line: line)
        XCTAssertEqual(c1.skeletonArcs, 2 * c0.skeletonArcs, file: file, line: line)
        let s0 = try skeletonShape(before), s1 = try skeletonShape(after)
        XCTAssertEqual(s1.leaves, s0.leaves, "skeleton leaves", file: file, line: line)
        XCTAssertEqual(s1.rank, s0.rank, "skeleton cycle rank", file: file, line: line)

        // Input edge e = (a, b): vertex V + e is joined to a and b by edges of e's kind.
        let kinds0 = try before.edgeKinds(), kinds1 = try after.edgeKinds()
        for (e, edge) in try before.edges().enumerated() {
            let mid = Int(c0.vertices + e)
            for end in [edge.v0, edge.v1] {
                XCTAssertEqual(kinds1[Int(try XCTUnwrap(after.edge(between: end, and: mid)))], kinds0[e], "half of edge \(e)",
                               file: file, line: line)
            }
        }

        // Original vertices move but stay within the input's bounding box.
        let p0 = try before.positions(), p1 = Array(try after.positions().prefix(c0.vertices))
        var lo = p0[0], hi = p0[0]
        for p in p0 {
            lo = pointwiseMin(lo, p)
            hi = pointwiseMax(hi, p)
        }
        let d = hi - lo
        let slack = 1e-12 * (d * d).sum().squareRoot()
        for (i, p) in p1.enumerated() {
            XCTAssertTrue(all(p .>= lo - slack) && all(p .<= hi + slack), "vertex \(i) left the box: \(p)",
                          file: file, line: line)
        }
        XCTAssertNotEqual(bits(p1), bits(p0), "no original vertex moved", file: file, line: line)
    }

    func testCapsuleOnce() async throws {
        for (loops, spines) in [(4, 8), (1, 3), (2, 5)] {
            let before = try Mesh.capsule(ribLoops: loops, spines: spines)
            let after = try before.clone()
            try await after.subdividePolar()
            try assertOneLevel(before, after)
            XCTAssertEqual(try after.journalInfo.undoSteps, 1)
        }
        let mesh = try Mesh.capsule(ribLoops: 4, spines: 8)
        try await mesh.subdividePolar(levels: 1)
        let c = try mesh.counts
        XCTAssertEqual([c.faces, c.triangles, c.quads], [160, 32, 128])
        XCTAssertEqual([c.poles, c.ribLoops, c.regions, c.skeletonNodes, c.skeletonArcs], [2, 9, 10, 11, 10])
        let valence = try valences(mesh)
        XCTAssertEqual(try mesh.poles().map { valence[Int($0)] }, [16, 16])
    }

    func testJunctionTorusAndOctahedron() async throws {
        let cases: [(Mesh, Int)] = [
            (try Mesh.junction(), 2),
            (try Mesh.torus(majorSegments: 8, minorSegments: 6), 0),
            (try Mesh.torus(majorSegments: 5, minorSegments: 7, ribsAroundTube: false), 0),
            (try Mesh.octahedron(), 2),
        ]
        for (before, euler) in cases {
            let after = try before.clone()
            try await after.subdividePolar()
            try assertOneLevel(before, after)
            let c = try after.counts
            XCTAssertEqual(c.vertices - c.edges + c.faces, euler)
        }
        let torus = try Mesh.torus(majorSegments: 8, minorSegments: 6)
        try await torus.subdividePolar(levels: 2)
        XCTAssertNil(try torus.validate())
        let c = try torus.counts
        XCTAssertEqual([c.poles, c.triangles, c.faces], [0, 0, 16 * 48])
        XCTAssertEqual(c.vertices - c.edges + c.faces, 0)
        let shape = try skeletonShape(torus)
        XCTAssertEqual(shape.leaves, 0)
        XCTAssertEqual(shape.rank, 1)
    }

    func testTwoLevelsEqualTwoCalls() async throws {
        let makers: [() throws -> Mesh] = [
            { try Mesh.capsule(ribLoops: 4, spines: 8) },
            { try Mesh.junction() },
        ]
        for make in makers {
            let twice = try make()
            let atOnce = try twice.clone()
            let faces = try twice.counts.faces
            try await twice.subdividePolar()
            try await twice.subdividePolar()
            try await atOnce.subdividePolar(levels: 2)
            XCTAssertEqual(try atOnce.counts, try twice.counts)
            XCTAssertEqual(try MeshState(atOnce), try MeshState(twice))
            XCTAssertEqual(try atOnce.counts.faces, 16 * faces)
            XCTAssertEqual(try twice.journalInfo.undoSteps, 2)
            XCTAssertEqual(try atOnce.journalInfo.undoSteps, 1)
        }
    }

    func testUndoRedoExactly() async throws {
        let mesh = try Mesh.capsule(ribLoops: 4, spines: 8)
        try mesh.setPositions([SIMD3(1.25, 0.5, -0.75)], ofVertices: [3])
        let s0 = try MeshState(mesh), c0 = try mesh.counts
        try await mesh.subdividePolar()
        let s1 = try MeshState(mesh), c1 = try mesh.counts
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 2)
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), s0)
        XCTAssertEqual(try mesh.counts, c0)
        XCTAssertEqual(try mesh.journalInfo.redoSteps, 1)
        try mesh.redo()
        XCTAssertEqual(try MeshState(mesh), s1)
        XCTAssertEqual(try mesh.counts, c1)
        XCTAssertEqual(try mesh.journalInfo.redoSteps, 0)
    }

    func testRejectedCallsChangeNothing() async throws {
        XCTAssertEqual(pam_mesh_subdivide_polar(nil, 1), PAM_ERR_INVALID_ARGUMENT)
        let nullMessage = String(cString: pam_last_error_message())
        XCTAssertTrue(nullMessage.contains("mesh is NULL"), nullMessage)

        let mesh = try Mesh.capsule(ribLoops: 4, spines: 8)
        let before = try MeshState(mesh), journal = try mesh.journalInfo
        for levels in [0, 7, -1, Int(UInt32.max) + 1] {
            let error = await assertPAMErrorAsync(try await mesh.subdividePolar(levels: levels))
            XCTAssertEqual(error?.status, .invalidArgument, "levels \(levels)")
            XCTAssertTrue(error?.message.contains("levels must be between 1 and 6") ?? false,
                          "levels \(levels): \(error?.message ?? "")")
        }
        XCTAssertEqual(try MeshState(mesh), before)
        XCTAssertEqual(try mesh.journalInfo, journal)

        // An open PAM: an incision of two rib edges on rib loop 1.
        _ = try mesh.incise(along: [9, 10, 11])
        XCTAssertEqual(try mesh.validate()?.rule, .openBoundary)
        let open = try MeshState(mesh), openCounts = try mesh.counts, openJournal = try mesh.journalInfo
        let error = await assertPAMErrorAsync(try await mesh.subdividePolar())
        XCTAssertEqual(error?.status, .notPAM)
        XCTAssertTrue(error?.message.contains("needs a closed, valid PAM") ?? false, error?.message ?? "")
        XCTAssertEqual(try MeshState(mesh), open)
        XCTAssertEqual(try mesh.counts, openCounts)
        XCTAssertEqual(try mesh.journalInfo, openJournal)
        XCTAssertEqual(openJournal.undoSteps, 1)
    }
}
