// Simplification and refitting (§5) through the Swift API: Mesh.simplify and
// Mesh.refit on the converted built-in creature. Simplifying to half the faces
// keeps a valid PAM with as many skeleton leaves and undoes exactly;
// maxRemovals bounds the contractions; refitting changes positions only, keeps
// the poles and undoes bit for bit; rejected calls change neither mesh nor
// journal.
import XCTest
import CPAMesh
import PAMesh

final class ProcessTests: XCTestCase {
    static let creature = try! Mesh.exampleCreature(legs: 4, resolution: 32)

    private func converted() async throws -> Mesh {
        let options = ConvertOptions(slices: 40, fitTolerance: 0, reportDistance: false)
        return try await Mesh.convert(positions: Self.creature.positions, triangles: Self.creature.triangles,
                                options: options).mesh
    }

    private func leaves(_ mesh: Mesh) throws -> Int {
        nodeDegrees(try mesh.skeletonArcs(), nodeCount: try mesh.counts.skeletonNodes).filter { $0 == 1 }.count
    }

    func testSimplifyToHalfAndUndo() async throws {
        let mesh = try await converted()
        let before = try MeshState(mesh), c0 = try mesh.counts, leaves0 = try leaves(mesh)
        let removed = try mesh.simplify(targetFaces: c0.faces / 2)
        XCTAssertGreaterThan(removed, 0)
        XCTAssertLessThanOrEqual(try mesh.counts.faces, c0.faces / 2)
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(try leaves(mesh), leaves0)
        try mesh.undo()
        XCTAssertEqual(try mesh.counts, c0)
        XCTAssertEqual(try MeshState(mesh), before)
    }

    func testSimplifyMaxRemovals() async throws {
        let mesh = try await converted()
        XCTAssertEqual(try mesh.simplify(maxRemovals: 3), 3)
        XCTAssertNil(try mesh.validate())
    }

    func testRefitMovesPositionsOnly() async throws {
        let mesh = try await converted()
        let before = try MeshState(mesh), c0 = try mesh.counts, poles = try mesh.poles()
        let p0 = try mesh.positions()
        try await mesh.refit(positions: Self.creature.positions, triangles: Self.creature.triangles, iterations: 5)
        let after = try MeshState(mesh), p1 = try mesh.positions()
        XCTAssertEqual(try mesh.counts, c0)
        XCTAssertEqual(after.faces, before.faces)
        XCTAssertEqual(after.edges, before.edges)
        XCTAssertEqual(after.edgeKinds, before.edgeKinds)
        XCTAssertNotEqual(after.positionBits, before.positionBits, "refit moved nothing")
        for pole in poles { XCTAssertEqual(bits([p1[Int(pole)]]), bits([p0[Int(pole)]]), "pole \(pole) moved") }
        try mesh.undo()
        XCTAssertEqual(try MeshState(mesh), before)
    }

    func testRejectedCallsChangeNothing() async throws {
        let mesh = try await converted()
        let before = try MeshState(mesh), journal = try mesh.journalInfo
        let (positions, triangles) = (Self.creature.positions, Self.creature.triangles)
        await assertStatus(.invalidArgument, try await mesh.refit(positions: positions, triangles: triangles, step: 0))
        await assertStatus(.invalidMesh, try await mesh.refit(positions: positions,
                                                     triangles: Array(triangles.dropLast(3))))
        await assertStatus(.invalidArgument, try await mesh.refit(positions: positions,
                                                     triangles: Array(triangles.dropLast())))
        XCTAssertEqual(assertPAMError(try mesh.simplify(targetFaces: -1))?.status, .invalidArgument)
        XCTAssertEqual(try MeshState(mesh), before)
        XCTAssertEqual(try mesh.journalInfo, journal)
    }
}
