// Triangle mesh -> PAM conversion (§4) and the scalar fields that drive it:
// pam_convert_run, pam_convert_run_file, pam_field_compute, pam_field_find_constraints,
// pam_example_create_creature, pam_field_compute_harmonic and pam_field_compute_coordinate.
import CPAMesh
import Foundation

/// The stages a conversion reports progress for, in order
/// (`pam_convert_stage`). `embed`, `front` and `dual` repeat for each
/// connected part and each refit round.
public enum ConvertStage: Int, Sendable, CaseIterable, CustomStringConvertible {
    case field = 0
    case embed = 1
    case front = 2
    case dual = 3
    case validate = 4
    case report = 5

    public var description: String { ["field", "embed", "front", "dual", "validate", "report"][rawValue] }
}

/// The scalar field that drives a conversion (`pam_field_kind` with the data
/// each kind needs).
public enum ScalarField: Sendable, Equatable {
    /// Harmonic, with constraints found by pamesh: 1 at protrusion tips, 0
    /// at one root per part (`ConvertOptions.persistence` says how far a tip
    /// must protrude).
    case automatic
    /// Harmonic, fixed to `values[i]` at `vertices[i]`; a loop constraint is
    /// one value given to every vertex of the loop.
    case harmonic(vertices: [Int], values: [Double])
    /// The coordinate along `axis` (finite, non-zero).
    case coordinate(axis: SIMD3<Double>)
    /// One finite value per vertex, e.g. from `Mesh.convertField` edited.
    case given([Double])

    /// Harmonic from a vertex -> value map (ordered by vertex id).
    public static func harmonic(_ constraints: [Int: Double]) -> ScalarField {
        let sorted = constraints.sorted { $0.key < $1.key }
        return .harmonic(vertices: sorted.map(\.key), values: sorted.map(\.value))
    }
}

/// How a triangle mesh is converted (`pam_convert_options`). The defaults
/// are the library's (`pam_convert_options_init`). Progress and
/// cancellation are not options: the `async` calls take a `progress`
/// handler and stop when their task is cancelled.
public struct ConvertOptions: Sendable, Equatable {
    /// Levels over each part's range of the field (2...100000).
    public var slices: Int
    /// > 0: the edge length along level curves; 0: square quads.
    public var targetEdge: Double
    /// > 0: the sample count on the longest middle-level curve.
    public var zeroLevelSamples: Int
    /// Counts per branch from its perimeter (false: one count).
    public var adaptiveSampling: Bool
    /// Levels evenly spaced on the surface (false: equal steps in the field).
    public var surfaceSpacing: Bool
    /// Insert levels where the PAM strays further than this fraction of the
    /// bounding-box diagonal; 0 disables.
    public var fitTolerance: Double
    /// At most this many refits by slicing (0...64).
    public var fitRounds: Int
    /// Measure the two-sided distance for the report.
    public var reportDistance: Bool
    /// The field to slice.
    public var field: ScalarField
    /// `.automatic`: how far a tip must protrude, as a fraction of the
    /// longest geodesic distance.
    public var persistence: Double

    /// The library's defaults, so the Swift ones never drift from them.
    @usableFromInline static var cDefaults: pam_convert_options {
        var o = pam_convert_options()
        pam_convert_options_init(&o)
        return o
    }

    public init(slices: Int = Int(ConvertOptions.cDefaults.slices),
                targetEdge: Double = ConvertOptions.cDefaults.target_edge,
                zeroLevelSamples: Int = Int(ConvertOptions.cDefaults.zero_level_samples),
                adaptiveSampling: Bool = ConvertOptions.cDefaults.adaptive_sampling != 0,
                surfaceSpacing: Bool = ConvertOptions.cDefaults.surface_spacing != 0,
                fitTolerance: Double = ConvertOptions.cDefaults.fit_tolerance,
                fitRounds: Int = Int(ConvertOptions.cDefaults.fit_rounds),
                reportDistance: Bool = ConvertOptions.cDefaults.report_distance != 0,
                field: ScalarField = .automatic,
                persistence: Double = ConvertOptions.cDefaults.persistence) {
        self.slices = slices
        self.targetEdge = targetEdge
        self.zeroLevelSamples = zeroLevelSamples
        self.adaptiveSampling = adaptiveSampling
        self.surfaceSpacing = surfaceSpacing
        self.fitTolerance = fitTolerance
        self.fitRounds = fitRounds
        self.reportDistance = reportDistance
        self.field = field
        self.persistence = persistence
    }
}

/// What a conversion did (`pam_convert_report`).
public struct ConvertReport: Hashable, Sendable, CustomStringConvertible {
    public var trianglesIn = 0, components = 0, genus = 0
    /// Levels used; of them, added at critical points or where the PAM strayed.
    public var levels = 0, insertedLevels = 0
    public var faces = 0, quads = 0, triangles = 0, poles = 0, regions = 0, skeletonNodes = 0
    /// The bounding-box diagonal of the input.
    public var diagonal = 0.0
    /// Two-sided distance as fractions of the diagonal (0 if not measured).
    public var maxDistance = 0.0, rmsDistance = 0.0
    /// Wall-clock time of the field and of the rest.
    public var fieldSeconds = 0.0, convertSeconds = 0.0

    public init() {}

    public var description: String {
        "\(trianglesIn) triangles -> \(faces) faces (\(quads) quads, \(triangles) triangles), \(poles) poles, "
            + "\(regions) regions, \(levels) levels; distance max \(maxDistance), rms \(rmsDistance) of the diagonal"
    }

    init(_ r: pam_convert_report) {
        trianglesIn = Int(r.triangles_in); components = Int(r.components); genus = Int(r.genus)
        levels = Int(r.levels); insertedLevels = Int(r.inserted_levels)
        faces = Int(r.faces); quads = Int(r.quads); triangles = Int(r.triangles)
        poles = Int(r.poles); regions = Int(r.regions); skeletonNodes = Int(r.skeleton_nodes)
        diagonal = r.diagonal; maxDistance = r.max_distance; rmsDistance = r.rms_distance
        fieldSeconds = r.field_seconds; convertSeconds = r.convert_seconds
    }
}

/// Calls `body` with the C options for `options`, every pointer in them
/// valid for the call. `vertexCount` bounds a given field (nil: unknown,
/// as for a file, where a given field is refused).
private func withCOptions<R>(_ options: ConvertOptions, vertexCount: Int?, _ what: String,
                             progress hook: ProgressHook<pam_progress_fn>?,
                             _ body: (UnsafePointer<pam_convert_options>) throws -> R) throws -> R {
    var o = pam_convert_options()
    pam_convert_options_init(&o)
    o.slices = try uint32(options.slices, "slices")
    o.target_edge = options.targetEdge
    o.zero_level_samples = try uint32(options.zeroLevelSamples, "zeroLevelSamples")
    o.adaptive_sampling = options.adaptiveSampling ? 1 : 0
    o.surface_spacing = options.surfaceSpacing ? 1 : 0
    o.fit_tolerance = options.fitTolerance
    o.fit_rounds = try uint32(options.fitRounds, "fitRounds")
    o.report_distance = options.reportDistance ? 1 : 0
    o.persistence = options.persistence
    var vertices = [UInt32](), values = [Double](), given = [Double]()
    switch options.field {
    case .automatic:
        o.field = PAM_FIELD_AUTOMATIC
    case let .harmonic(v, w):
        guard v.count == w.count else {
            throw invalidArgument("\(what): \(v.count) constraint vertices but \(w.count) values")
        }
        o.field = PAM_FIELD_HARMONIC
        vertices = try cids(v, "constraint vertex")
        values = w
    case let .coordinate(axis):
        o.field = PAM_FIELD_COORDINATE
        o.axis = (axis.x, axis.y, axis.z)
    case let .given(f):
        // C reads one value per vertex: the count must be checked here.
        guard let n = vertexCount else {
            throw invalidArgument("\(what) cannot take a given field (its length cannot be checked "
                                  + "against the file's vertex count); read the mesh and convert the arrays")
        }
        guard f.count == n else {
            throw invalidArgument("\(what): the given field has \(f.count) values for \(n) vertices")
        }
        o.field = PAM_FIELD_GIVEN
        given = f
    }
    o.progress = hook?.callback
    o.progress_user = hook?.user
    return try vertices.withUnsafeBufferPointer { v in
        try values.withUnsafeBufferPointer { w in
            try given.withUnsafeBufferPointer { g in
                o.constraint_vertices = v.baseAddress
                o.constraint_values = w.baseAddress
                o.constraint_count = v.count
                o.field_values = g.baseAddress
                o.field_value_count = g.count
                return try body(&o)
            }
        }
    }
}

/// Flat triangle indices, checked to be whole triangles, as the C API's ids.
private func cTriangles(_ triangles: [Int], _ what: String) throws -> [UInt32] {
    guard triangles.count % 3 == 0 else {
        throw invalidArgument("\(what): \(triangles.count) triangle indices are not a multiple of 3")
    }
    return try cids(triangles, "\(what): triangle vertex")
}

private func flatPositions(_ positions: [Double], _ what: String) throws {
    guard positions.count % 3 == 0 else {
        throw invalidArgument("\(what): \(positions.count) coordinates are not a multiple of 3")
    }
}

extension Mesh {
    // MARK: - Triangle mesh -> PAM conversion (§4)

    /// Converts a closed triangle mesh into a new, labelled and validated PAM
    /// with the input's genus and parts (its journal starts empty; it keeps
    /// the input as its source, see `source()`).
    ///
    /// The work runs on the calling task (call it from a background task to
    /// keep the main actor free; the returned `Mesh` is `Sendable`), reports
    /// every stage to `progress` and stops when the task is cancelled: the
    /// library is asked to stop within about 20 ms of work, nothing is
    /// created and `CancellationError` is thrown.
    ///
    /// - Parameters:
    ///   - positions: the vertices.
    ///   - triangles: three vertex ids per triangle, counter-clockwise seen
    ///     from outside.
    ///   - progress: receives each stage with its fraction in [0, 1].
    /// - Returns: the PAM and what was done.
    /// - Throws: `CancellationError`; `PAMError` with `.invalidMesh` (open
    ///   boundary, non-manifold edge or vertex, inconsistent orientation,
    ///   degenerate or duplicate face, unused vertex), `.nonFinite`,
    ///   `.invalidArgument` (array sizes, bad index, conflicting or missing
    ///   constraints, a field constant on a part, options),
    ///   `.conversionFailed` (a degenerate critical point no level can
    ///   separate).
    /// - Complexity: O(m log m + output) for m triangles.
    public static func convert(positions: [SIMD3<Double>], triangles: [Int],
                               options: ConvertOptions = ConvertOptions(),
                               progress: ProgressHandler? = nil) async throws
        -> (mesh: Mesh, report: ConvertReport) {
        try convertFlat(flatten(positions), triangles: triangles, options: options, progress: progress)
    }

    /// `convert(positions:triangles:options:progress:)` with positions as
    /// x, y, z triples in one array.
    public static func convert(flatPositions positions: [Double], triangles: [Int],
                               options: ConvertOptions = ConvertOptions(),
                               progress: ProgressHandler? = nil) async throws
        -> (mesh: Mesh, report: ConvertReport) {
        guard positions.count % 3 == 0 else {
            throw invalidArgument("convert: \(positions.count) coordinates are not a multiple of 3")
        }
        return try convertFlat(positions, triangles: triangles, options: options, progress: progress)
    }

    private static func convertFlat(_ positions: [Double], triangles: [Int], options: ConvertOptions,
                                    progress: ProgressHandler?) throws -> (mesh: Mesh, report: ConvertReport) {
        let what = "convert"
        let t = try cTriangles(triangles, what)
        let vertexCount = positions.count / 3
        var report = pam_convert_report()
        report.struct_size = MemoryLayout<pam_convert_report>.size
        var out: OpaquePointer?
        try cancellable(progress, stages: true) { hook, _ in
            try withCOptions(options, vertexCount: vertexCount, what, progress: hook) { o in
                try positions.withUnsafeBufferPointer { p in
                    try t.withUnsafeBufferPointer { tp in
                        try check(pam_convert_run(&out, &report, p.baseAddress, vertexCount,
                                                  tp.baseAddress, tp.count / 3, o))
                    }
                }
            }
        }
        return (try adopt(out), ConvertReport(report))
    }

    /// Converts the triangle mesh in an OBJ, PLY or OFF file (faces must be
    /// triangles), as `convert(positions:triangles:options:progress:)`.
    /// - Throws: `.io` for a missing or unreadable file; `.invalidArgument`
    ///   for a `.given` field (its length cannot be checked against the
    ///   file); otherwise as `convert(positions:triangles:options:progress:)`.
    public static func convert(contentsOf url: URL, options: ConvertOptions = ConvertOptions(),
                               progress: ProgressHandler? = nil) async throws
        -> (mesh: Mesh, report: ConvertReport) {
        let path = try filePath(url)
        var report = pam_convert_report()
        report.struct_size = MemoryLayout<pam_convert_report>.size
        var out: OpaquePointer?
        try cancellable(progress, stages: true) { hook, _ in
            try withCOptions(options, vertexCount: nil, "convert(contentsOf:)", progress: hook) { o in
                try check(pam_convert_run_file(&out, &report, path, o))
            }
        }
        return (try adopt(out), ConvertReport(report))
    }

    /// The per-vertex field `convert` would use with `options.field` (and
    /// `persistence`), to inspect or edit and pass back as `.given`.
    /// Errors, progress and cancellation as `convert`; costs a field solve.
    public static func convertField(positions: [SIMD3<Double>], triangles: [Int],
                                    options: ConvertOptions = ConvertOptions(),
                                    progress: ProgressHandler? = nil) async throws -> [Double] {
        let what = "convertField"
        let t = try cTriangles(triangles, what)
        let flat = flatten(positions)
        var values = [Double](repeating: 0, count: positions.count)
        var count = 0
        try cancellable(progress, stages: true) { hook, _ in
            try withCOptions(options, vertexCount: positions.count, what, progress: hook) { o in
                try flat.withUnsafeBufferPointer { p in
                    try t.withUnsafeBufferPointer { tp in
                        try values.withUnsafeMutableBufferPointer { out in
                            try check(pam_field_compute(out.baseAddress, out.count, &count, p.baseAddress,
                                                        positions.count, tp.baseAddress, tp.count / 3, o))
                        }
                    }
                }
            }
        }
        return Array(values.prefix(count))
    }

    /// The constraints `.automatic` uses: one vertex per protrusion tip
    /// (value 1) and one root per part (value 0). `persistence` nil is the
    /// library's default. Errors as `convert`. O(n log n).
    public static func autoConstraints(positions: [SIMD3<Double>], triangles: [Int],
                                       persistence: Double? = nil) throws -> (vertices: [Int], values: [Double]) {
        let t = try cTriangles(triangles, "autoConstraints")
        let flat = flatten(positions)
        // Each constraint names a distinct vertex, so n entries suffice.
        var vertices = [UInt32](repeating: 0, count: positions.count)
        var values = [Double](repeating: 0, count: positions.count)
        var count = 0
        // pam.h: persistence <= 0 means the library's default.
        let p = persistence ?? 0
        try flat.withUnsafeBufferPointer { pp in
            try t.withUnsafeBufferPointer { tp in
                try vertices.withUnsafeMutableBufferPointer { v in
                    try values.withUnsafeMutableBufferPointer { w in
                        try check(pam_field_find_constraints(v.baseAddress, w.baseAddress, v.count, &count,
                                                             pp.baseAddress, positions.count, tp.baseAddress,
                                                             tp.count / 3, p))
                    }
                }
            }
        }
        return (ints(Array(vertices.prefix(count))), Array(values.prefix(count)))
    }

    /// The built-in example: a branching creature (body, head, tail and
    /// `legs` legs, 0...8) polygonised from an implicit surface at
    /// `resolution` grid cells along its length (24...2000).
    /// - Returns: its vertices, triangles (three ids each) and tips (head,
    ///   tail, feet: legs + 2 points).
    /// - Throws: `.invalidArgument` for options out of range.
    /// - Complexity: O(resolution³), paid twice (query, then fill).
    public static func exampleCreature(legs: Int = 4, resolution: Int = 64) throws
        -> (positions: [SIMD3<Double>], triangles: [Int], tips: [SIMD3<Double>]) {
        let l = try uint32(legs, "legs")
        let r = try uint32(resolution, "resolution")
        var vertexCount = 0, triangleCount = 0
        try check(pam_example_create_creature(nil, 0, &vertexCount, nil, 0, &triangleCount, nil, l, r))
        var positions = [Double](repeating: 0, count: 3 * vertexCount)
        var triangles = [UInt32](repeating: 0, count: 3 * triangleCount)
        var tips = [Double](repeating: 0, count: 3 * (Int(l) + 2))
        // Capacities count vertices and triangles, not scalars.
        try positions.withUnsafeMutableBufferPointer { p in
            try triangles.withUnsafeMutableBufferPointer { t in
                try tips.withUnsafeMutableBufferPointer { tip in
                    try check(pam_example_create_creature(p.baseAddress, p.count / 3, &vertexCount, t.baseAddress,
                                                   t.count / 3, &triangleCount, tip.baseAddress, l, r))
                }
            }
        }
        guard 3 * vertexCount == positions.count, 3 * triangleCount == triangles.count else {
            throw PAMError(status: .internalError, message: "the creature changed between query and fill")
        }
        return (unflatten(positions), ints(triangles), unflatten(tips))
    }

    // MARK: - Scalar fields (§4)

    /// The harmonic field (mean-value Laplacian; sparse LU, multigrid on large meshes) on a closed
    /// triangle mesh, fixed to `values[i]` at `vertices[i]`; a loop
    /// constraint gives one value to every vertex of the loop.
    /// - Throws: `.invalidArgument` (bad index, a zero-length edge, no
    ///   constraints or one value only, a vertex given two values, a part
    ///   without a constraint, lengths that differ), `.nonFinite`.
    public static func harmonicField(positions: [SIMD3<Double>], triangles: [Int],
                                     vertices constraintVertices: [Int], values: [Double]) throws -> [Double] {
        let what = "harmonicField"
        let triangles = try cTriangles(triangles, what)
        let vertices = try cids(constraintVertices, "constraint vertex")
        guard vertices.count == values.count else {
            throw invalidArgument("\(what): \(vertices.count) constraint vertices but \(values.count) values")
        }
        let flat = flatten(positions)
        var out = [Double](repeating: 0, count: positions.count)
        var count = 0
        try flat.withUnsafeBufferPointer { p in
            try triangles.withUnsafeBufferPointer { t in
                try vertices.withUnsafeBufferPointer { v in
                    try values.withUnsafeBufferPointer { w in
                        try out.withUnsafeMutableBufferPointer { o in
                            try check(pam_field_compute_harmonic(o.baseAddress, o.count, &count, p.baseAddress,
                                                         positions.count, t.baseAddress, t.count / 3,
                                                         v.baseAddress, w.baseAddress, v.count))
                        }
                    }
                }
            }
        }
        return Array(out.prefix(count))
    }

    /// f(v) = <x_v, axis / |axis|>.
    /// - Throws: `.invalidArgument` for a zero axis, `.nonFinite` for NaN or
    ///   infinite input.
    public static func coordinateField(positions: [SIMD3<Double>], axis: SIMD3<Double>) throws -> [Double] {
        let flat = flatten(positions)
        let a = [axis.x, axis.y, axis.z]
        var out = [Double](repeating: 0, count: positions.count)
        var count = 0
        try flat.withUnsafeBufferPointer { p in
            try a.withUnsafeBufferPointer { ap in
                try out.withUnsafeMutableBufferPointer { o in
                    try check(pam_field_compute_coordinate(o.baseAddress, o.count, &count, p.baseAddress,
                                                   positions.count, ap.baseAddress))
                }
            }
        }
        return Array(out.prefix(count))
    }

    /// Takes ownership of a handle a successful create call returned.
    private static func adopt(_ handle: OpaquePointer?) throws -> Mesh {
        guard let handle else {
            throw PAMError(status: .internalError, message: "the library reported success but returned no mesh")
        }
        return Mesh(handle: handle)
    }
}
