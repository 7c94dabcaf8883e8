// The Swift surface itself: simd_double4x4 maps points as Apple's simd does
// (columns, p' = M p), descriptions read well, ids outside the C range are
// refused as out of range, and optionals stand where the C API has sentinels.
import XCTest
import PAMesh

final class SwiftSurfaceTests: XCTestCase {
    func testTransformTakesAColumnMajorSimdMatrix() throws {
        let mesh = try Mesh.capsule(ribLoops: 3, spines: 6)
        let before = try mesh.positions()
        var shift = matrix_identity_double4x4
        shift.columns.3 = SIMD4(0.5, -1, 2, 1)
        try mesh.transform(by: shift)
        for (p, q) in zip(try mesh.positions(), before) {
            XCTAssertEqual(p.x, q.x + 0.5, accuracy: 1e-12)
            XCTAssertEqual(p.y, q.y - 1, accuracy: 1e-12)
            XCTAssertEqual(p.z, q.z + 2, accuracy: 1e-12)
        }
        // A quarter turn about z: (x, y, z) -> (-y, x, z).
        try mesh.undo()
        let turn = simd_double4x4(SIMD4(0, 1, 0, 0), SIMD4(-1, 0, 0, 0), SIMD4(0, 0, 1, 0), SIMD4(0, 0, 0, 1))
        try mesh.transform(by: turn)
        for (p, q) in zip(try mesh.positions(), before) {
            XCTAssertEqual(p.x, -q.y, accuracy: 1e-12)
            XCTAssertEqual(p.y, q.x, accuracy: 1e-12)
            XCTAssertEqual(p.z, q.z, accuracy: 1e-12)
        }
        // The last row must be 0 0 0 1 (here the projective entry of column 0).
        var projective = matrix_identity_double4x4
        projective.columns.0.w = 0.5
        XCTAssertEqual(assertPAMError(try mesh.transform(by: projective))?.status, .invalidArgument)
    }

    func testDescriptions() throws {
        let mesh = try Mesh.capsule(ribLoops: 4, spines: 8)
        XCTAssertTrue(mesh.description.hasPrefix("Mesh(34 vertices"), mesh.description)
        XCTAssertTrue(try mesh.counts.description.contains("4 rib loops"))
        XCTAssertEqual(PAMStatus.notPAM.description, "PAM_ERR_NOT_PAM")
        XCTAssertEqual(String(describing: PAMRule.quadNotInRing), "PAM_RULE_QUAD_NOT_IN_RING")
        XCTAssertEqual(Edge(3, 4).description, "3-4")
        XCTAssertEqual(String(describing: EdgeKind.spine), "spine")
        XCTAssertEqual(ProgressUpdate(stage: .embed, fraction: 0.25).description, "embed 25.0%")
        XCTAssertEqual(ProgressUpdate(stage: nil, fraction: 1).description, "100.0%")
        let rig = try Rig(for: mesh)
        XCTAssertEqual(rig.description, "Rig(\(rig.jointCount) joints, 34 vertices)")
        let twoFans = try Mesh.capsule(ribLoops: 1, spines: 8)  // no ring to contract a fan into
        let error = try XCTUnwrap(assertPAMError(try twoFans.contractRegion(containing: 0)))
        XCTAssertTrue(error.description.hasPrefix("PAM_ERR_NOT_PAM (-5): "), error.description)
    }

    func testIdsTheCAPICannotHoldAreOutOfRange() throws {
        let mesh = try Mesh.capsule()
        let before = try MeshState(mesh)
        for id in [-1, Int(UInt32.max) + 1, Int.min] {
            XCTAssertEqual(assertPAMError(try mesh.refineRegion(containing: id))?.status, .outOfRange, "\(id)")
            XCTAssertEqual(assertPAMError(try mesh.setPositions([.zero], ofVertices: [id]))?.status, .outOfRange)
            XCTAssertEqual(assertPAMError(try mesh.capBoundary(from: id, to: 0))?.status, .outOfRange)
        }
        XCTAssertEqual(try MeshState(mesh), before)
        XCTAssertEqual(try mesh.journalInfo.undoSteps, 0)
    }

    func testOptionalsWhereTheCAPIHasSentinels() throws {
        let mesh = try Mesh.capsule(ribLoops: 4, spines: 8)
        let rig = try Rig(for: mesh)
        let parents = try rig.parents()
        XCTAssertNil(parents[0], "the root has no parent")
        XCTAssertTrue(parents.dropFirst().allSatisfy { $0 != nil })
        let loops = try mesh.edgeRibLoops(), kinds = try mesh.edgeKinds()
        for (loop, kind) in zip(loops, kinds) { XCTAssertEqual(loop == nil, kind == .spine) }
        let poles = try mesh.poles()
        XCTAssertEqual(poles.count, 2)
        XCTAssertNil(try mesh.edge(between: poles[0], and: poles[1]), "the two poles are not adjacent")
    }
}
