// Validation: the fixtures are PAMs, and broken polygon meshes are rejected
// with the status, rule and elements that explain why.
import XCTest
import PAMesh

final class ValidationTests: XCTestCase {
    func testFixturesAreValid() throws {
        let meshes: [(String, Mesh)] = [
            ("capsule", try Mesh.capsule()),
            ("thin capsule", try Mesh.capsule(ribLoops: 1, spines: 3)),
            ("torus", try Mesh.torus()),
            ("torus, ribs around z", try Mesh.torus(ribsAroundTube: false)),
            ("octahedron", try Mesh.octahedron()),
            ("junction", try Mesh.junction()),
            ("small junction", try Mesh.junction(arcVertices: 1, loopsPerBranch: 1)),
        ]
        for (name, mesh) in meshes {
            XCTAssertNil(try mesh.validate(), name)
            XCTAssertNil(try mesh.validate(checkPositions: false), name)
        }
    }

    /// Rejection of a polygon mesh: the status is one of the two mesh
    /// errors and the error carries a violation that names a rule.
    private func rejection(_ positions: [SIMD3<Double>], _ faces: [[Int]], seed: LabelSeed? = nil,
                           file: StaticString = #filePath, line: UInt = #line) -> Violation? {
        guard let error = assertPAMError(try Mesh(positions: positions, faces: faces, seed: seed),
                                         file: file, line: line) else { return nil }
        XCTAssertTrue([.invalidMesh, .notPAM].contains(error.status), "\(error)", file: file, line: line)
        XCTAssertFalse(error.message.isEmpty, file: file, line: line)
        guard let violation = error.violation else {
            XCTFail("no violation in \(error)", file: file, line: line)
            return nil
        }
        XCTAssertNotEqual(violation.rule, .none, file: file, line: line)
        XCTAssertNotEqual(violation.rule, .unknown, file: file, line: line)
        XCTAssertFalse(violation.message.isEmpty, file: file, line: line)
        return violation
    }

    func testSingleTriangleIsRejected() {
        let v = rejection([SIMD3(0, 0, 0), SIMD3(1, 0, 0), SIMD3(0, 1, 0)], [[0, 1, 2]])
        XCTAssertNotNil(v)
    }

    /// A pentagonal prism is closed and manifold but has two pentagons.
    func testPentagonIsReportedAsFaceDegree() {
        var positions = [SIMD3<Double>]()
        for z in [0.0, 1.0] {
            for k in 0..<5 {
                let a = Double(k) * 2 * Double.pi / 5
                positions.append(SIMD3(cos(a), sin(a), z))
            }
        }
        var faces: [[Int]] = [[4, 3, 2, 1, 0], [5, 6, 7, 8, 9]]
        for k in 0..<5 {
            let n = Int((k + 1) % 5)
            faces.append([Int(k), n, n + 5, Int(k) + 5])
        }
        let v = rejection(positions, faces)
        XCTAssertEqual(v?.rule, .faceDegree)
        XCTAssertEqual(v?.element, .face)
        XCTAssertTrue([0, 1].contains(v?.ids.first ?? -1), "\(String(describing: v))")
        XCTAssertEqual(v?.ruleName, "PAM_RULE_FACE_DEGREE")
    }

    /// A cube is closed and manifold, all quads, but its valence-3 vertices
    /// cannot alternate rib/spine: no labelling makes its quads rings.
    func testCubeIsNotAPAM() throws {
        let positions: [SIMD3<Double>] = [
            SIMD3(0, 0, 0), SIMD3(1, 0, 0), SIMD3(1, 1, 0), SIMD3(0, 1, 0),
            SIMD3(0, 0, 1), SIMD3(1, 0, 1), SIMD3(1, 1, 1), SIMD3(0, 1, 1),
        ]
        let faces: [[Int]] = [
            [0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7],
        ]
        let error = assertPAMError(try Mesh(positions: positions, faces: faces, seed: LabelSeed(0, 1, kind: .rib)))
        XCTAssertEqual(error?.status, .notPAM, "\(String(describing: error))")
        let structural: [PAMRule] = [.quadNotInRing, .triangleNotInFan, .quadTriangleSpine, .ribAtPole,
                                     .notAlternating]
        XCTAssertTrue(structural.contains(error?.violation?.rule ?? .none), "\(String(describing: error))")
    }

    /// Octahedron arrays to break one rule at a time, with the seed that
    /// labels them. Pure-triangle bipyramids are ambiguous without one, and
    /// a spine at a pole is not enough (its other end could be the pole):
    /// seed the rib opposite a pole.
    private func octahedronArrays() throws -> ([SIMD3<Double>], [[Int]], LabelSeed) {
        let mesh = try Mesh.octahedron()
        let faces = try mesh.faces()
        let pole = try mesh.poles()[0]
        let face = faces.first { $0.contains(pole) }!
        let rib = face.filter { $0 != pole }
        return (try mesh.positions(), faces, LabelSeed(rib[0], rib[1], kind: .rib))
    }

    func testOctahedronArraysAreValid() throws {
        let (positions, faces, seed) = try octahedronArrays()
        let mesh = try Mesh(positions: positions, faces: faces, seed: seed)
        XCTAssertNil(try mesh.validate())
        XCTAssertEqual(try mesh.poles(), try Mesh.octahedron().poles())
        XCTAssertEqual(try mesh.counts, try Mesh.octahedron().counts)
        XCTAssertEqual(try mesh.kind(ofEdge: try XCTUnwrap(mesh.edge(between: seed.vertexA, and: seed.vertexB))), .rib)

        // Without a seed, or with a spine at a pole, there are several labellings.
        XCTAssertEqual(assertPAMError(try Mesh(positions: positions, faces: faces))?.status, .ambiguousLabelling)
        let pole = try mesh.poles()[0]
        let spine = LabelSeed(pole, seed.vertexA, kind: .spine)
        XCTAssertEqual(assertPAMError(try Mesh(positions: positions, faces: faces, seed: spine))?.status,
                       .ambiguousLabelling)
    }

    func testBadIndexIsADegenerateFace() throws {
        let (positions, original, seed) = try octahedronArrays()
        var faces = original
        faces[3][1] = 99
        let v = rejection(positions, faces, seed: seed)
        XCTAssertEqual(v?.rule, .degenerateFace)
        XCTAssertEqual(v?.element, .face)
        XCTAssertEqual(v?.ids.first, 3)
    }

    func testRepeatedVertexIsADegenerateFace() throws {
        let (positions, original, seed) = try octahedronArrays()
        var faces = original
        faces[5][2] = faces[5][0]
        let v = rejection(positions, faces, seed: seed)
        XCTAssertEqual(v?.rule, .degenerateFace)
        XCTAssertEqual(v?.ids.first, 5)
    }

    func testIsolatedVertexIsNamed() throws {
        let (original, faces, seed) = try octahedronArrays()
        let positions = original + [SIMD3(5, 5, 5)]
        let v = rejection(positions, faces, seed: seed)
        XCTAssertEqual(v?.rule, .isolatedVertex)
        XCTAssertEqual(v?.element, .vertex)
        XCTAssertEqual(v?.ids, [6])
    }

    func testMissingFaceOpensTheBoundary() throws {
        let (positions, faces, seed) = try octahedronArrays()
        let v = rejection(positions, Array(faces.dropLast()), seed: seed)
        XCTAssertEqual(v?.rule, .openBoundary)
    }

    func testNoFacesIsEmpty() {
        let v = rejection([SIMD3(0, 0, 0)], [])
        XCTAssertTrue([.empty, .isolatedVertex].contains(v?.rule ?? .none), "\(String(describing: v))")
        let none = rejection([], [])
        XCTAssertEqual(none?.rule, .empty)
    }

    func testNonFiniteInputIsRejected() throws {
        let (original, faces, seed) = try octahedronArrays()
        var positions = original
        positions[2].y = .nan
        let error = assertPAMError(try Mesh(positions: positions, faces: faces, seed: seed))
        XCTAssertEqual(error?.status, .nonFinite, "\(String(describing: error))")
    }

    func testStatusNamesMatchTheLibrary() {
        XCTAssertEqual(PAMStatus.notPAM.description, "PAM_ERR_NOT_PAM")
        XCTAssertEqual(PAMStatus.ok.description, "PAM_OK")
        XCTAssertEqual(PAMStatus.nothingToUndo.description, "PAM_ERR_NOTHING_TO_UNDO")
        XCTAssertEqual(PAMStatus(code: -5), .notPAM)
        XCTAssertEqual(PAMStatus(code: -1234), .unknown)
    }
}
