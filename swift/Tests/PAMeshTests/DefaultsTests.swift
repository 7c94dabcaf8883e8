// Option defaults are defined once, in libpam: every Swift argument that one
// of pam.h's options structs holds defaults to nil, and nil means the value
// `pam_<x>_options_init` put into the struct. Each test reads that struct
// through CPAMesh, passes its values explicitly and checks that the call
// without them gives the same result; a third call with another value shows
// the argument reaches the library, so the equality cannot hold by accident.
import Foundation
import XCTest
import CPAMesh
import PAMesh

final class DefaultsTests: XCTestCase {
    static let creature = try! Mesh.exampleCreature(legs: 4, resolution: 32)

    /// A coarse PAM of the creature that keeps its source (for refit()).
    private func converted() async throws -> Mesh {
        let options = ConvertOptions(slices: 40, fitTolerance: 0, reportDistance: false)
        return try await Mesh.convert(positions: Self.creature.positions, triangles: Self.creature.triangles,
                                options: options).mesh
    }

    func testFixtureDefaultsAreTheLibrarys() throws {
        var c = pam_capsule_options()
        pam_capsule_options_init(&c)
        let capsule = try MeshState(Mesh.capsule())
        XCTAssertEqual(capsule, try MeshState(Mesh.capsule(ribLoops: Int(c.rib_loops), spines: Int(c.spines),
                                                           radius: c.radius, length: c.length)))
        XCTAssertNotEqual(capsule, try MeshState(Mesh.capsule(ribLoops: Int(c.rib_loops) + 1)))

        var t = pam_torus_options()
        pam_torus_options_init(&t)
        let torus = try MeshState(Mesh.torus())
        XCTAssertEqual(torus, try MeshState(Mesh.torus(majorSegments: Int(t.major_segments),
                                                       minorSegments: Int(t.minor_segments),
                                                       majorRadius: t.major_radius, minorRadius: t.minor_radius,
                                                       ribsAroundTube: t.ribs_around_tube != 0)))
        XCTAssertNotEqual(torus, try MeshState(Mesh.torus(ribsAroundTube: t.ribs_around_tube == 0)))

        var j = pam_junction_options()
        pam_junction_options_init(&j)
        let junction = try MeshState(Mesh.junction())
        XCTAssertEqual(junction, try MeshState(Mesh.junction(arcVertices: Int(j.arc_vertices),
                                                             loopsPerBranch: Int(j.loops_per_branch),
                                                             branchLength: j.branch_length, radius: j.radius)))
        XCTAssertNotEqual(junction, try MeshState(Mesh.junction(radius: 2 * j.radius)))
    }

    func testValidateDefaultsAreTheLibrarys() throws {
        var o = pam_validate_options()
        pam_validate_options_init(&o)
        // An open branch is a violation only when rib boundaries are not allowed.
        let feature = try Mesh.branch(ribLoops: 3, spines: 6)
        let implicit = try feature.validate()
        XCTAssertEqual(implicit, try feature.validate(checkPositions: o.check_positions != 0,
                                                      allowRibBoundaries: o.allow_rib_boundaries != 0))
        XCTAssertEqual(implicit == nil, o.allow_rib_boundaries != 0)
        XCTAssertNotEqual(implicit == nil, try feature.validate(allowRibBoundaries: o.allow_rib_boundaries == 0) == nil)
    }

    func testSubdivideDefaultsAreTheLibrarys() async throws {
        var o = pam_subdivide_options()
        pam_subdivide_options_init(&o)
        let implicit = try Mesh.capsule(), explicit = try Mesh.capsule(), other = try Mesh.capsule()
        try await implicit.subdividePolar()
        try await explicit.subdividePolar(levels: Int(o.levels))
        try await other.subdividePolar(levels: Int(o.levels) + 1)
        XCTAssertEqual(try MeshState(implicit), try MeshState(explicit))
        XCTAssertGreaterThan(try other.counts.faces, try implicit.counts.faces)
    }

    func testSimplifyDefaultsAreTheLibrarys() async throws {
        var o = pam_simplify_options()
        pam_simplify_options_init(&o)
        let implicit = try await converted(), explicit = try await converted(), other = try await converted()
        let removed = try implicit.simplify()
        XCTAssertGreaterThan(removed, 1)
        XCTAssertEqual(try explicit.simplify(targetFaces: Int(o.target_faces), maxRemovals: Int(o.max_removals),
                                             regions: o.regions != 0, coregions: o.coregions != 0), removed)
        XCTAssertEqual(try MeshState(implicit), try MeshState(explicit))
        XCTAssertEqual(try other.simplify(maxRemovals: 1), 1)
    }

    func testRefitDefaultsAreTheLibrarys() async throws {
        var o = pam_refit_options()
        pam_refit_options_init(&o)
        let start = try await converted()
        let implicit = try start.clone(), explicit = try start.clone(), other = try start.clone()
        try await implicit.refit()
        try await explicit.refit(iterations: Int(o.iterations), step: o.step, keepPoles: o.keep_poles != 0,
                           fitRounds: Int(o.fit_rounds))
        try await other.refit(iterations: Int(o.iterations) + 1)
        // Bit for bit: the same options give the same floating-point operations.
        // (XCTAssertTrue: a failure would otherwise print every coordinate.)
        let refitted = bits(try implicit.positions())
        XCTAssertTrue(refitted == bits(try explicit.positions()), "refit() differs from the library's options")
        XCTAssertTrue(refitted != bits(try other.positions()), "iterations did not reach the library")
        XCTAssertTrue(refitted != bits(try start.positions()), "refit() moved nothing")
        // The overload taking the source uses the same defaults.
        let given = try start.clone()
        try await given.refit(positions: Self.creature.positions, triangles: Self.creature.triangles)
        XCTAssertTrue(bits(try given.positions()) == refitted, "refit(positions:triangles:) has other defaults")
    }

    func testRigDefaultsAreTheLibrarys() async throws {
        var o = pam_rig_options()
        pam_rig_options_init(&o)
        XCTAssertEqual(o.root_vertex, UInt32.max)  // PAM_RIG_ROOT_CENTRE, what rootVertex nil means
        let mesh = try await converted()
        let implicit = try Rig(for: mesh)
        let explicit = try Rig(for: mesh, straightAngle: o.straight_angle_degrees,
                               branchCollapses: Int(o.branch_collapses))
        XCTAssertEqual(try implicit.parents(), try explicit.parents())
        XCTAssertEqual(try implicit.nodes(), try explicit.nodes())
        XCTAssertEqual(try implicit.weights(), try explicit.weights())
        // At 180 degrees only exactly straight joints collapse: more joints stay.
        XCTAssertGreaterThan(try Rig(for: mesh, straightAngle: 180).jointCount, implicit.jointCount)
    }

    func testQuadAndGLTFDefaultsAreTheLibrarys() async throws {
        var q = pam_quad_options()
        pam_quad_options_init(&q)
        let mesh = try await converted()
        let implicit = try mesh.quadMesh()
        let explicit = try mesh.quadMesh(levels: Int(q.catmull_clark_levels), limit: q.limit_positions != 0)
        XCTAssertTrue(bits(implicit.positions) == bits(explicit.positions), "quadMesh() differs")
        XCTAssertEqual(implicit.faces, explicit.faces)
        XCTAssertNotEqual(try mesh.quadMesh(levels: Int(q.catmull_clark_levels) + 1).faces.count,
                          implicit.faces.count)

        var g = pam_gltf_options()
        pam_gltf_options_init(&g)
        XCTAssertEqual(g.binary, -1)  // by extension, what binary nil means
        let folder = try temporaryDirectory(self)
        let paths = ["implicit", "explicit", "other"].map { folder.appendingPathComponent("\($0).glb") }
        try mesh.exportGLTF(to: paths[0])
        try mesh.exportGLTF(to: paths[1], regionColors: g.region_colors != 0)
        try mesh.exportGLTF(to: paths[2], regionColors: g.region_colors == 0)
        let files = try paths.map { try Data(contentsOf: $0) }
        XCTAssertEqual(files[0], files[1])
        XCTAssertNotEqual(files[0], files[2])
        XCTAssertEqual(Array(files[0].prefix(4)), Array("glTF".utf8))
    }
}
