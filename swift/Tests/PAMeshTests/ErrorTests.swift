// Failure paths: every fallible call throws PAMError with the library's
// status and message, and a failed edit leaves the mesh and journal as they were.
import XCTest
import PAMesh

final class ErrorTests: XCTestCase {
    /// Asserts `edit` fails with `status` and changes nothing; returns the error.
    @discardableResult
    private func assertRejected(_ mesh: Mesh, _ status: PAMStatus, _ edit: () throws -> Void,
                                file: StaticString = #filePath, line: UInt = #line) throws -> PAMError? {
        let before = try MeshState(mesh)
        let journal = try mesh.journalInfo
        let error = assertPAMError(try edit(), file: file, line: line)
        XCTAssertEqual(error?.status, status, "\(String(describing: error))", file: file, line: line)
        XCTAssertEqual(error?.code, status.rawValue, file: file, line: line)
        XCTAssertFalse(error?.message.isEmpty ?? true, "no message", file: file, line: line)
        XCTAssertEqual(try MeshState(mesh), before, "a failed edit changed the mesh", file: file, line: line)
        XCTAssertEqual(try mesh.journalInfo, journal, "a failed edit changed the journal", file: file, line: line)
        return error
    }

    func testNonFinitePositionsThrow() throws {
        let mesh = try Mesh.capsule()
        try mesh.setPositions([SIMD3(1, 1, 1)], ofVertices: [3])  // a journal to keep intact
        let nan = try assertRejected(mesh, .nonFinite) {
            try mesh.setPositions([SIMD3(0, 0, 0), SIMD3(0, .nan, 0)], ofVertices: [0, 5])
        }
        let text = nan?.message.lowercased() ?? ""
        XCTAssertTrue(text.contains("nan") || text.contains("finite"), "message: \(text)")

        var all = try mesh.positions()
        all[all.count - 1].z = .infinity
        let inf = try assertRejected(mesh, .nonFinite) { try mesh.setPositions(all) }
        let infText = inf?.message.lowercased() ?? ""
        XCTAssertTrue(infText.contains("inf") || infText.contains("finite"), "message: \(infText)")

        try assertRejected(mesh, .nonFinite) {
            try mesh.transform(by: rowMajor([1, 0, 0, .nan, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]))
        }
    }

    func testBadIdThrowsOutOfRange() throws {
        let mesh = try Mesh.capsule()
        let n = Int(try mesh.counts.vertices)
        let error = try assertRejected(mesh, .outOfRange) {
            try mesh.setPositions([SIMD3(0, 0, 0), SIMD3(1, 1, 1)], ofVertices: [0, n + 1000])
        }
        XCTAssertTrue(error?.message.contains("\(n + 1000)") ?? false,
                      "the message names the id: \(String(describing: error?.message))")
        try assertRejected(mesh, .outOfRange) { try mesh.setPositions([SIMD3(0, 0, 0)], ofVertices: [n]) }
        XCTAssertEqual(assertPAMError(try mesh.kind(ofEdge: Int(try mesh.counts.edges)))?.status, .outOfRange)
        XCTAssertEqual(assertPAMError(try mesh.edge(between: 0, and: n + 5))?.status, .outOfRange)
        XCTAssertEqual(assertPAMError(try mesh.edge(between: -1, and: 0))?.status, .outOfRange)
        // The two poles, at opposite ends of the capsule, are not adjacent: no edge.
        let poles = try mesh.poles()
        XCTAssertNil(try mesh.edge(between: poles[0], and: poles[1]))
        let fan = try XCTUnwrap(try mesh.faces().first { $0.contains(poles[0]) })
        XCTAssertNotNil(try mesh.edge(between: poles[0], and: fan.first { $0 != poles[0] }!))
    }

    func testFreshMeshHasNothingToUndo() throws {
        for mesh in [try Mesh.capsule(), try Mesh.torus(), try Mesh.octahedron(), try Mesh.junction()] {
            let error = assertPAMError(try mesh.undo())
            XCTAssertEqual(error?.status, .nothingToUndo)
            XCTAssertEqual(error?.code, -9)
            XCTAssertEqual(assertPAMError(try mesh.redo())?.status, .nothingToRedo)
            XCTAssertNil(try mesh.undoName)
        }
    }

    func testMismatchedArguments() throws {
        let mesh = try Mesh.capsule()
        try assertRejected(mesh, .invalidArgument) { try mesh.setPositions([SIMD3(0, 0, 0)], ofVertices: [0, 1]) }
        let positions = try mesh.positions()
        try assertRejected(mesh, .invalidArgument) { try mesh.setPositions(Array(positions.dropLast())) }
        // The last row must be 0 0 0 1; A must be invertible.
        try assertRejected(mesh, .invalidArgument) {
            try mesh.transform(by: rowMajor([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1]))
        }
        try assertRejected(mesh, .invalidArgument) {
            try mesh.transform(by: simd_double4x4(SIMD4(1, 0, 0, 0), SIMD4(0, 1, 0, 0), SIMD4(0, 0, 0, 0), SIMD4(0, 0, 0, 1)))
        }
    }

    func testBadFixtureOptions() {
        XCTAssertEqual(assertPAMError(try Mesh.capsule(ribLoops: 0))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Mesh.capsule(spines: 2))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Mesh.capsule(spines: -1))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Mesh.capsule(radius: -1))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Mesh.torus(majorRadius: 1, minorRadius: 2))?.status, .invalidArgument)
        XCTAssertEqual(assertPAMError(try Mesh.junction(arcVertices: 0))?.status, .invalidArgument)
        let error = assertPAMError(try Mesh.capsule(ribLoops: 0))
        XCTAssertFalse(error?.message.isEmpty ?? true)
        XCTAssertTrue(error?.description.hasPrefix("PAM_ERR_INVALID_ARGUMENT (-1)") ?? false,
                      String(describing: error?.description))
    }
}
