// The Swift face of a pam_mesh handle: construction, reading, editing, files
// and the undo journal. Every call maps to one pam.h call (or a query-then-fill
// pair) and throws PAMError when the library reports a failure.
import CPAMesh
import Foundation

/// A Polar-Annular Mesh with its derived structure (regions, rib loops,
/// skeleton) and its undo journal.
///
/// A `Mesh` owns one library handle, freed when the object is released. It
/// is `Sendable`: every call holds the mesh's own lock, so a mesh made on a
/// background task can be handed to the main actor, and calls from several
/// tasks on one mesh run one after another (distinct meshes run in
/// parallel). Element ids are the dense indices `0..<n` of the current mesh,
/// as `Int`. Each successful edit appends one undo step; a failed edit
/// changes nothing.
public final class Mesh: @unchecked Sendable, CustomStringConvertible {
    /// The `pam_mesh*`; never nil, owned by this object. Reached only
    /// through `withHandle`.
    private let handle: OpaquePointer
    /// Serialises every use of `handle`.
    let lock = HandleLock()

    /// Adopts a handle the library just created (also used by the conversion calls).
    init(handle: OpaquePointer) {
        self.handle = handle
        Mesh.instances.add(1)
    }

    /// How many `Mesh` objects (library handles) are alive: the tests' leak check.
    static let instances = InstanceCounter()

    /// Runs `body` with the `pam_mesh*` while holding this mesh's lock: the
    /// one way code in this module reaches the handle.
    func withHandle<R>(_ body: (OpaquePointer) throws -> R) rethrows -> R {
        try lock.run { try body(handle) }
    }

    deinit {
        pam_mesh_destroy(handle)
        Mesh.instances.add(-1)
    }

    /// "Mesh(<counts>)", or the error reading them.
    public var description: String {
        do {
            return "Mesh(\(try counts))"
        } catch {
            return "Mesh(counts unavailable: \(error))"
        }
    }

    /// The library version loaded at run time, e.g. "0.1.0".
    public static var libraryVersion: String { String(cString: pam_version()) }

    /// The run-time version as major * 10000 + minor * 100 + patch.
    public static var libraryVersionNumber: Int { Int(pam_version_number()) }

    // MARK: - Creating meshes

    /// Runs a create call and takes ownership of the handle it returns.
    private static func create(_ call: (UnsafeMutablePointer<OpaquePointer?>) -> pam_status) throws -> OpaquePointer {
        var out: OpaquePointer?
        try check(call(&out))
        guard let out else {
            throw PAMError(status: .internalError, message: "the library reported success but returned no mesh")
        }
        return out
    }

    /// Builds and labels a PAM from vertex positions and triangle/quad faces
    /// (vertex indices counter-clockwise seen from outside).
    ///
    /// - Parameter seed: a labelled edge; needed when the labelling is
    ///   ambiguous (pure-quad or pure-triangle meshes).
    /// - Throws: `PAMError` with `.invalidMesh` or `.notPAM` and a
    ///   `violation` naming input indices, `.ambiguousLabelling` when a seed
    ///   is needed, `.nonFinite` for NaN/infinite coordinates.
    /// - Complexity: O(n log n) in the number of face corners.
    public convenience init(positions: [SIMD3<Double>], faces: [[Int]], seed: LabelSeed? = nil) throws {
        let flat = flatten(positions)
        var sizes = [UInt32]()
        sizes.reserveCapacity(faces.count)
        var indices = [UInt32]()
        indices.reserveCapacity(faces.count * 4)
        for face in faces {
            sizes.append(try uint32(face.count, "face size"))
            for v in face { indices.append(try cid(v, "face vertex")) }
        }
        var options = LabelSeed.options(seed)
        var violation = pam_violation()
        pam_violation_init(&violation)
        let status = flat.withUnsafeBufferPointer { p in
            sizes.withUnsafeBufferPointer { s in
                indices.withUnsafeBufferPointer { i in
                    var out: OpaquePointer?
                    let status = pam_mesh_create_from_polygons(&out, &violation, p.baseAddress, positions.count,
                                                               s.baseAddress, s.count, i.baseAddress, i.count,
                                                               &options)
                    return (status, out)
                }
            }
        }
        try check(status.0, violation: violation)
        guard let handle = status.1 else {
            throw PAMError(status: .internalError, message: "the library reported success but returned no mesh")
        }
        self.init(handle: handle)
    }

    /// Loads an OBJ, PLY or OFF file (chosen by extension) and labels it.
    /// - Throws: `PAMError` with `.io` for a missing or unreadable file,
    ///   otherwise as `init(positions:faces:seed:)`.
    public convenience init(contentsOf url: URL, seed: LabelSeed? = nil) throws {
        let path = try filePath(url)
        var options = LabelSeed.options(seed)
        var violation = pam_violation()
        pam_violation_init(&violation)
        var out: OpaquePointer?
        let status = pam_mesh_create_from_file(&out, &violation, path, &options)
        try check(status, violation: violation)
        guard let out else {
            throw PAMError(status: .internalError, message: "the library reported success but returned no mesh")
        }
        self.init(handle: out)
    }

    /// A deep copy of positions, connectivity and labels, with an empty journal.
    public func clone() throws -> Mesh {
        try withHandle { handle in
            Mesh(handle: try Mesh.create { pam_mesh_clone($0, handle) })
        }
    }

    /// The capsule of Figure 4b: `ribLoops` rib loops of `spines` vertices
    /// each along the z axis, capped by two polar fans. It has
    /// 2·spines triangles and (ribLoops − 1)·spines quads. Each argument
    /// left nil is the library's default (`pam_capsule_options_init`, see pam.h).
    /// - Throws: `.invalidArgument` for ribLoops < 1, spines < 3, or a
    ///   non-positive radius or length.
    public static func capsule(ribLoops: Int? = nil, spines: Int? = nil,
                               radius: Double? = nil, length: Double? = nil) throws -> Mesh {
        var o = pam_capsule_options()
        pam_capsule_options_init(&o)
        o.rib_loops = try uint32(ribLoops, "ribLoops", default: o.rib_loops)
        o.spines = try uint32(spines, "spines", default: o.spines)
        o.radius = radius ?? o.radius
        o.length = length ?? o.length
        return Mesh(handle: try create { pam_mesh_create_capsule($0, &o) })
    }

    /// A quad torus (Figure 4a) around the z axis. With `ribsAroundTube` the
    /// rib loops are the small circles around the tube (the skeleton is a
    /// cycle of `majorSegments` nodes); otherwise they run around the z axis
    /// (a cycle of `minorSegments` nodes). Each argument left nil is the
    /// library's default (`pam_torus_options_init`, see pam.h).
    /// - Throws: `.invalidArgument` for fewer than 3 segments or radii
    ///   outside 0 < minorRadius < majorRadius.
    public static func torus(majorSegments: Int? = nil, minorSegments: Int? = nil,
                             majorRadius: Double? = nil, minorRadius: Double? = nil,
                             ribsAroundTube: Bool? = nil) throws -> Mesh {
        var o = pam_torus_options()
        pam_torus_options_init(&o)
        o.major_segments = try uint32(majorSegments, "majorSegments", default: o.major_segments)
        o.minor_segments = try uint32(minorSegments, "minorSegments", default: o.minor_segments)
        o.major_radius = majorRadius ?? o.major_radius
        o.minor_radius = minorRadius ?? o.minor_radius
        o.ribs_around_tube = flag(ribsAroundTube, default: o.ribs_around_tube)
        return Mesh(handle: try create { pam_mesh_create_torus($0, &o) })
    }

    /// The octahedron of Figure 4c with half-diagonal `size` and its two
    /// poles on `poleAxis`.
    public static func octahedron(size: Double = 1, poleAxis: Axis = .z) throws -> Mesh {
        Mesh(handle: try create { pam_mesh_create_octahedron($0, size, poleAxis.rawValue) })
    }

    /// Three branches meeting at a junction (Figure 4d): the skeleton has one
    /// junction node of degree 3 and three pole leaves. Each branch has
    /// `loopsPerBranch` rib loops of 2·(arcVertices + 1) vertices and a cap.
    /// Each argument left nil is the library's default
    /// (`pam_junction_options_init`, see pam.h).
    /// - Throws: `.invalidArgument` for counts below 1 or a non-positive
    ///   length or radius.
    public static func junction(arcVertices: Int? = nil, loopsPerBranch: Int? = nil,
                                branchLength: Double? = nil, radius: Double? = nil) throws -> Mesh {
        var o = pam_junction_options()
        pam_junction_options_init(&o)
        o.arc_vertices = try uint32(arcVertices, "arcVertices", default: o.arc_vertices)
        o.loops_per_branch = try uint32(loopsPerBranch, "loopsPerBranch", default: o.loops_per_branch)
        o.branch_length = branchLength ?? o.branch_length
        o.radius = radius ?? o.radius
        return Mesh(handle: try create { pam_mesh_create_junction($0, &o) })
    }

    /// A PAM feature to attach (§3.1, Figure 5c): an open capsule whose base
    /// rib loop of `spines` edges (vertices `0..<spines`) is left open, with
    /// `ribLoops` loops in all and a polar cap; the base is centred at the
    /// origin in z = 0 and the branch extends along +z. It is an open PAM:
    /// `validate(allowRibBoundaries: true)` accepts it and
    /// `attach(_:from:to:rotation:)` glues it onto a boundary loop.
    /// - Throws: `.invalidArgument` for ribLoops < 1, spines < 3, or a
    ///   non-positive radius or length.
    public static func branch(ribLoops: Int, spines: Int, radius: Double = 0.5,
                              length: Double = 2) throws -> Mesh {
        let r = try uint32(ribLoops, "ribLoops")
        let s = try uint32(spines, "spines")
        return Mesh(handle: try create { pam_mesh_create_branch($0, r, s, radius, length) })
    }

    // MARK: - Reading

    /// Element counts. O(1) when the derived structure is cached, O(n) after
    /// a topology change.
    public var counts: Counts {
        get throws {
            try withHandle { handle in
                var c = pam_counts()
                c.struct_size = MemoryLayout<pam_counts>.size
                try check(pam_mesh_get_counts(&c, handle))
                return Counts(c)
            }
        }
    }

    /// A copy of the vertex positions, indexed by vertex id. O(vertices).
    public func positions() throws -> [SIMD3<Double>] {
        try withHandle { handle in
            unflatten(try fetch(width: 3, 0.0) { pam_mesh_get_positions($0, $1, $2, handle) })
        }
    }

    /// The faces as vertex-id lists (3 or 4 ids, counter-clockwise seen from
    /// outside), indexed by face id. O(faces).
    public func faces() throws -> [[Int]] {
        try withHandle { handle in
            var faceCount = 0
            var indexCount = 0
            try check(pam_mesh_get_faces(nil, 0, nil, 0, &faceCount, &indexCount, handle))
            var sizes = [UInt32](repeating: 0, count: faceCount)
            var indices = [UInt32](repeating: 0, count: indexCount)
            if faceCount > 0 {
                try sizes.withUnsafeMutableBufferPointer { s in
                    try indices.withUnsafeMutableBufferPointer { i in
                        try check(pam_mesh_get_faces(s.baseAddress, s.count, i.baseAddress, i.count,
                                                     &faceCount, &indexCount, handle))
                    }
                }
            }
            return try split(indices, sizes: sizes)
        }
    }

    /// The edges by their end vertices, indexed by edge id. O(edges).
    public func edges() throws -> [Edge] {
        try withHandle { handle in
            let flat = try fetch(width: 2, UInt32(0)) { pam_mesh_get_edges($0, nil, $1, $2, handle) }
            return stride(from: 0, to: flat.count, by: 2).map { Edge(Int(flat[$0]), Int(flat[$0 + 1])) }
        }
    }

    /// The rib/spine label of every edge, indexed by edge id. O(edges).
    public func edgeKinds() throws -> [EdgeKind] {
        try withHandle { handle in
            let raw = try fetch(width: 1, UInt8(0)) { pam_mesh_get_edges(nil, $0, $1, $2, handle) }
            return try raw.map { try decode(EdgeKind.self, $0) }
        }
    }

    /// The label of one edge. Throws `.outOfRange` for a bad id.
    public func kind(ofEdge edge: Int) throws -> EdgeKind {
        let e = try cid(edge, "edge")
        return try withHandle { handle in
            var kind = pam_edge_kind(rawValue: 0)
            try check(pam_mesh_get_edge_kind(&kind, handle, e))
            return try decode(EdgeKind.self, UInt8(truncatingIfNeeded: kind.rawValue))
        }
    }

    /// The id of the edge joining two vertices, or nil when they are not
    /// adjacent. Throws `.outOfRange` for a vertex id that does not exist.
    /// O(valence).
    public func edge(between a: Int, and b: Int) throws -> Int? {
        let (ca, cb) = (try cid(a, "vertex"), try cid(b, "vertex"))
        return try withHandle { handle in
            let vertices = try counts.vertices
            for (id, raw) in [(a, ca), (b, cb)] where Int(raw) >= vertices {
                throw PAMError(status: .outOfRange, message: "vertex \(id) is not a vertex id (\(vertices) vertices)")
            }
            var edge: UInt32 = 0
            let status = pam_mesh_find_edge(&edge, handle, ca, cb)
            if Int32(truncatingIfNeeded: status.rawValue) == PAMStatus.outOfRange.rawValue { return nil }
            try check(status)
            return Int(edge)
        }
    }

    /// The pole vertex ids, ascending.
    public func poles() throws -> [Int] {
        try withHandle { handle in ints(try fetch(width: 1, UInt32(0)) { pam_mesh_get_poles($0, $1, $2, handle) }) }
    }

    /// The region id of every face. O(faces).
    public func faceRegions() throws -> [Int] {
        try withHandle { handle in
            ints(try fetch(width: 1, UInt32(0)) { pam_mesh_get_face_regions($0, $1, $2, handle) })
        }
    }

    /// The kind of every region, indexed by region id.
    public func regionKinds() throws -> [RegionKind] {
        try withHandle { handle in
            let raw = try fetch(width: 1, UInt8(0)) { pam_mesh_get_region_kinds($0, $1, $2, handle) }
            return try raw.map { try decode(RegionKind.self, $0) }
        }
    }

    /// The co-region id of every face (faces connected across rib edges). O(faces).
    public func faceCoregions() throws -> [Int] {
        try withHandle { handle in
            ints(try fetch(width: 1, UInt32(0)) { pam_mesh_get_face_coregions($0, $1, $2, handle) })
        }
    }

    /// The rib loop of every edge; nil for spine edges. O(edges).
    public func edgeRibLoops() throws -> [Int?] {
        try withHandle { handle in
            try fetch(width: 1, Int32(0)) { pam_mesh_get_edge_rib_loops($0, $1, $2, handle) }
                .map { $0 < 0 ? nil : Int($0) }
        }
    }

    // MARK: - The line skeleton

    /// The skeleton node positions (barycentres of their vertices): rib loops
    /// first (node i is rib loop i), then poles in ascending vertex order.
    public func skeletonNodes() throws -> [SIMD3<Double>] {
        try withHandle { handle in
            unflatten(try fetch(width: 3, 0.0) { pam_skeleton_get_nodes($0, nil, $1, $2, handle) })
        }
    }

    /// The kind of every skeleton node.
    public func skeletonNodeKinds() throws -> [NodeKind] {
        try withHandle { handle in
            let raw = try fetch(width: 1, UInt8(0)) { pam_skeleton_get_nodes(nil, $0, $1, $2, handle) }
            return try raw.map { try decode(NodeKind.self, $0) }
        }
    }

    /// The skeleton arcs, one per region (arc i is region i).
    public func skeletonArcs() throws -> [SkeletonArc] {
        try withHandle { handle in
            let flat = try fetch(width: 2, UInt32(0)) { pam_skeleton_get_arcs($0, $1, $2, handle) }
            return stride(from: 0, to: flat.count, by: 2).map { SkeletonArc(Int(flat[$0]), Int(flat[$0 + 1])) }
        }
    }

    /// The skeleton node of every vertex. O(vertices).
    public func vertexNodes() throws -> [Int] {
        try withHandle { handle in
            ints(try fetch(width: 1, UInt32(0)) { pam_skeleton_get_vertex_nodes($0, $1, $2, handle) })
        }
    }

    /// The rib loops joined to rib loop `loop` by a skeleton arc (poles
    /// excluded), ascending. Loop i is skeleton node i.
    /// - Throws: `.outOfRange` for an id that is not a rib loop.
    /// - Complexity: O(arcs).
    public func loops(adjacentTo loop: Int) throws -> [Int] {
        let l = try cid(loop, "rib loop")
        return try withHandle { handle in
            ints(try fetch(width: 1, UInt32(0)) { pam_skeleton_get_adjacent_loops($0, $1, $2, handle, l) })
        }
    }

    /// The branch on one side of a rib loop: the skeleton nodes reached from
    /// the face of rib half-edge `from -> to` without crossing that edge's
    /// loop, with their faces and vertices (the loop itself excluded). The
    /// opposite half-edge `to -> from` gives the other side.
    /// - Throws: `.outOfRange` (bad ids, vertices not adjacent),
    ///   `.invalidArgument` (a spine edge, or a boundary half-edge, which has
    ///   no face).
    /// - Complexity: O(n).
    public func branch(from a: Int, to b: Int) throws -> SkeletonBranch {
        let (ca, cb) = (try cid(a, "vertex"), try cid(b, "vertex"))
        return try withHandle { handle in
            var nodes = 0, faces = 0, vertices = 0
            try check(pam_skeleton_get_branch(nil, 0, nil, 0, nil, 0, &nodes, &faces, &vertices, handle, ca, cb))
            var n = [UInt32](repeating: 0, count: nodes)
            var f = [UInt32](repeating: 0, count: faces)
            var v = [UInt32](repeating: 0, count: vertices)
            let want = (nodes, faces, vertices)
            // Empty arrays pass NULL with capacity 0: a pure query for that part.
            try n.withUnsafeMutableBufferPointer { np in
                try f.withUnsafeMutableBufferPointer { fp in
                    try v.withUnsafeMutableBufferPointer { vp in
                        try check(pam_skeleton_get_branch(np.baseAddress, np.count, fp.baseAddress, fp.count,
                                                          vp.baseAddress, vp.count, &nodes, &faces, &vertices,
                                                          handle, ca, cb))
                    }
                }
            }
            guard want == (nodes, faces, vertices) else {
                throw PAMError(status: .internalError, message: "branch counts changed between query and fill")
            }
            return SkeletonBranch(nodes: ints(n), faces: ints(f), vertices: ints(v))
        }
    }

    /// The chain of spine edges from `vertex` to rib loop `loop` along the
    /// skeleton's shortest path, as vertex ids: `vertex` first, a vertex of
    /// the loop last; empty when `vertex` is on the loop.
    /// - Throws: `.outOfRange` for bad ids, `.notPAM` when no spine chain
    ///   leads there (e.g. the loop is in another piece).
    public func spineChain(from vertex: Int, toLoop loop: Int) throws -> [Int] {
        let (v, l) = (try cid(vertex, "vertex"), try cid(loop, "rib loop"))
        return try withHandle { handle in
            ints(try fetch(width: 1, UInt32(0)) { pam_skeleton_get_spine_chain($0, $1, $2, handle, v, l) })
        }
    }

    /// The rib loop whose barycentre (`skeletonNodes()[loop]`) is nearest `point`.
    /// - Throws: `.nonFinite` for a NaN or infinite coordinate, `.notPAM`
    ///   when the mesh has no rib loop.
    /// - Complexity: O(vertices).
    public func nearestLoop(to point: SIMD3<Double>) throws -> Int {
        try withHandle { handle in
            var loop: UInt32 = 0
            let p = [point.x, point.y, point.z]
            try p.withUnsafeBufferPointer { try check(pam_skeleton_find_nearest_loop(&loop, handle, $0.baseAddress)) }
            return Int(loop)
        }
    }

    // MARK: - Validation

    /// Checks every rule of Definition 1 and its §3 consequences.
    /// - Parameters:
    ///   - checkPositions: NaN/infinite coordinates count as violations.
    ///   - allowRibBoundaries: accept an open PAM (after `incise(along:)`, or
    ///     a `branch`): boundary loops of rib edges and nothing else open.
    ///     Without it an open mesh reports `.openBoundary`.
    ///   Either left nil is the library's default (`pam_validate_options_init`,
    ///   see pam.h).
    /// - Returns: nil for a valid PAM, else the first violation found.
    /// - Throws: `PAMError` only when the check itself fails.
    /// - Complexity: O(n).
    public func validate(checkPositions: Bool? = nil, allowRibBoundaries: Bool? = nil) throws -> Violation? {
        try withHandle { handle in
            var options = pam_validate_options()
            pam_validate_options_init(&options)
            options.check_positions = flag(checkPositions, default: options.check_positions)
            options.allow_rib_boundaries = flag(allowRibBoundaries, default: options.allow_rib_boundaries)
            var v = pam_violation()
            pam_violation_init(&v)
            let status = pam_mesh_validate(&v, handle, &options)
            let code = Int32(truncatingIfNeeded: status.rawValue)
            if code == PAMStatus.ok.rawValue { return nil }
            if code == PAMStatus.notPAM.rawValue {
                // The record always names a rule on NOT_PAM; fall back to the
                // message so a violation is never lost.
                let message = String(cString: pam_last_error_message())
                return Violation(v) ?? Violation(rule: .unknown, ruleCode: -1, element: .none, ids: [],
                                                 message: message)
            }
            try check(status)
            return nil
        }
    }
    // MARK: - Editing (journaled)

    /// Moves every vertex: `positions[i]` becomes vertex i's position.
    /// - Throws: `.invalidArgument` when the count differs from the vertex
    ///   count, `.nonFinite` for NaN/infinite coordinates; the mesh is then
    ///   unchanged.
    /// - Complexity: O(vertices); one journal step.
    public func setPositions(_ positions: [SIMD3<Double>]) throws {
        let flat = flatten(positions)
        try withHandle { handle in
            try withNonNull(flat) { p in
                try check(pam_mesh_set_positions(handle, nil, positions.count, p))
            }
        }
    }

    /// Moves vertex `vertices[k]` to `positions[k]` for every k.
    /// - Throws: `.invalidArgument` when the arrays' lengths differ,
    ///   `.outOfRange` for a bad id, `.nonFinite` for NaN/infinite
    ///   coordinates; the mesh is then unchanged.
    /// - Complexity: O(vertices.count); one journal step.
    public func setPositions(_ positions: [SIMD3<Double>], ofVertices vertices: [Int]) throws {
        guard vertices.count == positions.count else {
            throw invalidArgument("setPositions: \(vertices.count) vertices but \(positions.count) positions")
        }
        let ids = try cids(vertices, "vertex")
        let flat = flatten(positions)
        try withHandle { handle in
            try withNonNull(ids) { i in
                try withNonNull(flat) { p in
                    try check(pam_mesh_set_positions(handle, i, ids.count, p))
                }
            }
        }
    }

    /// Applies the affine map p' = A p + t: `matrix` maps points as
    /// `matrix * SIMD4(p, 1)`, so its last row must be 0 0 0 1 and A
    /// invertible.
    /// - Throws: `.invalidArgument` for a last row other than 0 0 0 1 or a
    ///   singular A, `.nonFinite` for NaN or infinite entries; the mesh is
    ///   then unchanged.
    /// - Complexity: O(vertices); one journal step.
    public func transform(by matrix: simd_double4x4) throws {
        let entries = matrix.rowMajor
        try withHandle { handle in
            try entries.withUnsafeBufferPointer { m in
                try check(pam_mesh_transform(handle, m.baseAddress!))
            }
        }
    }

    // MARK: - Primitive operations (§3.1, journaled)

    /// Refines the region (polar fan or annular ring) containing `face`
    /// (Figure 5a): a new vertex on every spine edge of the region at
    /// parameter `t` — measured from the rib loop of a polar region, and from
    /// the side holding the region's smallest vertex id of an annular one —
    /// joined into a new rib loop. The region becomes two and the skeleton
    /// gains a node.
    /// - Returns: the ids of the new vertices, one per face of the region.
    ///   They are appended (`counts.vertices` before the call onwards), so
    ///   existing ids keep their numbers.
    /// - Throws: `.outOfRange` for a bad face, `.invalidArgument` for `t`
    ///   outside (0, 1) or NaN; the mesh and journal are then unchanged.
    /// - Complexity: O(region), independent of the mesh size; one journal step.
    @discardableResult
    public func refineRegion(containing face: Int, at t: Double = 0.5) throws -> [Int] {
        let f = try cid(face, "face")
        return try withHandle { handle in try refine { pam_mesh_refine_region($0, $1, handle, f, t) } }
    }

    /// Refines the co-region containing `face` (Figure 5b): every rib edge of
    /// the co-region is split at parameter `t`, measured from the co-region's
    /// side holding its smallest vertex id, and its faces are split by new
    /// spine edges (a fan triangle by a spine to its pole). The co-region
    /// becomes two; the skeleton's nodes and arcs are unchanged.
    /// - Returns: the ids of the new vertices, one per rib of the co-region,
    ///   appended as for `refineRegion(containing:at:)`.
    /// - Throws: as `refineRegion(containing:at:)`.
    /// - Complexity: O(co-region); one journal step.
    @discardableResult
    public func refineCoregion(containing face: Int, at t: Double = 0.5) throws -> [Int] {
        let f = try cid(face, "face")
        return try withHandle { handle in try refine { pam_mesh_refine_coregion($0, $1, handle, f, t) } }
    }

    /// Contracts the region containing `face`, the inverse of
    /// `refineRegion(containing:at:)`: every spine edge of an annular region
    /// collapses to its midpoint, merging its two rib loops; a polar region's
    /// loop merges into its pole (moved halfway to the loop's barycentre) and
    /// the ring beyond becomes the fan. The region's n faces and n vertices
    /// go; the skeleton loses a node and an arc.
    ///
    /// Ids are renumbered: each freed vertex, edge and face id is filled by
    /// moving the last element of its kind into it.
    /// - Throws: `.outOfRange` for a bad face; `.notPAM`, with the library's
    ///   reason, when the result would not be a PAM (e.g. a fan with no ring
    ///   of quads beyond it). The mesh and journal are then unchanged.
    /// - Complexity: O(region); one journal step.
    public func contractRegion(containing face: Int) throws {
        let f = try cid(face, "face")
        try withHandle { handle in try check(pam_mesh_contract_region(handle, f)) }
    }

    /// Contracts the co-region containing `face`, the inverse of
    /// `refineCoregion(containing:at:)`: every rib edge of it collapses to
    /// its midpoint, so the spines on its two sides merge and the poles at
    /// its ends lose one spine. Its faces and one vertex per rib go; the
    /// skeleton keeps its nodes and arcs. Renumbers as `contractRegion(containing:)`.
    /// - Throws: `.outOfRange` for a bad face; `.notPAM` when a rib loop would
    ///   drop below three vertices, a pole below three spines, or a double
    ///   edge would form. The mesh and journal are then unchanged.
    /// - Complexity: O(co-region); one journal step.
    public func contractCoregion(containing face: Int) throws {
        let f = try cid(face, "face")
        try withHandle { handle in try check(pam_mesh_contract_coregion(handle, f)) }
    }

    /// Runs a refinement and turns its (first, count) result into the ids.
    private func refine(_ call: (UnsafeMutablePointer<UInt32>, UnsafeMutablePointer<Int>) -> pam_status) throws
        -> [Int] {
        var first: UInt32 = 0
        var count = 0
        try check(call(&first, &count))
        guard count >= 0, UInt64(first) + UInt64(count) <= UInt64(UInt32.max) + 1 else {
            throw PAMError(status: .internalError,
                           message: "the library returned new vertices [\(first), +\(count)) beyond the id range")
        }
        return Array(Int(first)..<(Int(first) + count))
    }

    // MARK: - Opening and closing (§3.1, Figure 5c; journaled)

    /// Cuts along the rib path `path[0] - ... - path[n]` (n + 1 ≥ 2 vertex
    /// ids, consecutive ones joined by rib edges, none repeated). The faces
    /// to the left of the walked direction (seen from outside) keep the
    /// path's vertices; those to the right get copies of the n − 1 interior
    /// vertices. The result is an open PAM with one more boundary loop, of
    /// 2n rib edges: check it with `validate(allowRibBoundaries: true)`,
    /// close it with `capBoundary(from:to:pole:)` or
    /// `attach(_:from:to:rotation:)`. A closed path
    /// (`path.last == path.first`, n ≥ 3) cuts a whole rib loop: all n
    /// vertices are copied and two boundary loops of n edges remain (two
    /// pieces when the loop separates the model).
    /// - Returns: the ids of the copies; they are appended.
    /// - Throws: `.invalidArgument` naming the bad vertex or edge (a spine,
    ///   not adjacent, repeated, already on a boundary, fewer than two
    ///   vertices), `.outOfRange` for a bad id; the mesh and journal are then
    ///   unchanged.
    /// - Complexity: O(path); one journal step.
    @discardableResult
    public func incise(along path: [Int]) throws -> [Int] {
        let ids = try cids(path, "vertex")
        return try withHandle { handle in
            var first: UInt32 = 0
            try withNonNull(ids) { p in try check(pam_mesh_incise(&first, handle, p, ids.count)) }
            var vertices = 0
            try check(pam_mesh_get_positions(nil, 0, &vertices, handle))
            guard UInt64(first) <= UInt64(vertices), vertices <= Int(UInt32.max) + 1 else {
                throw PAMError(status: .internalError,
                               message: "the library returned new vertices from \(first) of \(vertices)")
            }
            return Array(Int(first)..<vertices)
        }
    }

    /// The boundary loops of an open PAM (empty for a closed one): for each
    /// loop its vertex ids in order, walking with the hole on the left;
    /// consecutive ids (cyclically) are boundary edges in the direction
    /// `capBoundary` and `attach` expect.
    public func boundaryLoops() throws -> [[Int]] {
        try withHandle { handle in
            var loops = 0, total = 0
            try check(pam_mesh_get_boundary_loops(nil, 0, nil, 0, &loops, &total, handle))
            if loops == 0 { return [] }
            var sizes = [UInt32](repeating: 0, count: loops)
            var vertices = [UInt32](repeating: 0, count: total)
            let (wantLoops, wantTotal) = (loops, total)
            try sizes.withUnsafeMutableBufferPointer { s in
                try vertices.withUnsafeMutableBufferPointer { v in
                    try check(pam_mesh_get_boundary_loops(s.baseAddress, s.count, v.baseAddress, v.count,
                                                          &loops, &total, handle))
                }
            }
            guard loops == wantLoops, total == wantTotal else {
                throw PAMError(status: .internalError, message: "boundary loop counts changed between query and fill")
            }
            return try split(vertices, sizes: sizes)
        }
    }

    /// Closes the boundary loop through boundary edge `from -> to` (in the
    /// loop's order, as `boundaryLoops()` lists it) with a polar region: a
    /// new pole joined to every loop vertex by a spine, at `pole` or, with
    /// nil, at the loop's centroid.
    /// - Returns: the new pole's id (appended).
    /// - Throws: `.invalidArgument` (not a boundary edge in that direction, a
    ///   loop shorter than 3 or with a spine), `.outOfRange` (bad id),
    ///   `.nonFinite` (NaN/infinite position); the mesh is then unchanged.
    /// - Complexity: O(loop); one journal step.
    @discardableResult
    public func capBoundary(from a: Int, to b: Int, pole position: SIMD3<Double>? = nil) throws -> Int {
        let (ca, cb) = (try cid(a, "vertex"), try cid(b, "vertex"))
        return try withHandle { handle in
            var pole: UInt32 = 0
            if let position {
                let p = [position.x, position.y, position.z]
                try p.withUnsafeBufferPointer { try check(pam_mesh_cap_boundary(&pole, handle, ca, cb, $0.baseAddress)) }
            } else {
                try check(pam_mesh_cap_boundary(&pole, handle, ca, cb, nil))
            }
            return Int(pole)
        }
    }

    /// Closes the boundary loop through boundary edge `from -> to` (in loop
    /// order) with a copy of `feature`, an open PAM with exactly one boundary
    /// loop of rib edges (e.g. `Mesh.branch`); `feature` is not modified.
    /// Feature loop vertex i (in its `boundaryLoops()` order) meets target
    /// loop vertex (rotation − i) mod n. When the rib counts differ, the
    /// copy's co-regions reaching its loop are refined or contracted until
    /// they match. Feature positions are used as given; new ids are appended.
    /// - Throws: `.invalidArgument` naming the problem (not a boundary edge,
    ///   a feature that is not an open PAM with one loop, the mesh itself as
    ///   feature), `.outOfRange` (bad id); mesh and journal are then unchanged.
    /// - Complexity: O(feature + loop); one journal step.
    public func attach(_ feature: Mesh, from a: Int, to b: Int, rotation: Int = 0) throws {
        let (ca, cb) = (try cid(a, "vertex"), try cid(b, "vertex"))
        guard let r = Int32(exactly: rotation) else { throw invalidArgument("attach: rotation \(rotation) is too large") }
        try withBothLocked(lock, feature.lock) {
            try withHandle { handle in
                try feature.withHandle { featureHandle in
                    try check(pam_mesh_attach_feature(handle, ca, cb, featureHandle, r))
                }
            }
        }
    }

    /// Removes a feature (§3.1): cuts at the rib loop through rib edge
    /// `from -> to`, deletes the side the face of that half-edge lies on, and
    /// caps the kept side with a new pole at the loop's centroid. At a
    /// junction the branch is cut along its ring and the hole stitched shut,
    /// so the other branches join and no pole is made. The kept side keeps
    /// its ids except where deleted slots are refilled by moving last elements.
    /// - Returns: the new pole's id, or nil when the hole was stitched at a
    ///   junction.
    /// - Throws: `.invalidArgument` (not an interior rib edge), `.outOfRange`
    ///   (bad id), `.notPAM` (the cut does not separate the model, as on a
    ///   torus, or a junction hole with arcs of unequal length); the mesh is
    ///   then unchanged.
    /// - Complexity: O(removed side + loop); one journal step.
    @discardableResult
    public func removeFeature(from a: Int, to b: Int) throws -> Int? {
        let (ca, cb) = (try cid(a, "vertex"), try cid(b, "vertex"))
        return try withHandle { handle in
            var pole: UInt32 = 0
            try check(pam_mesh_remove_feature(&pole, handle, ca, cb))
            // pam.h: UINT32_MAX when no pole was made.
            return pole == UInt32.max ? nil : Int(pole)
        }
    }

    /// Stitches two boundary loops of this mesh (§3.1): the loop through
    /// boundary edge `from -> to` and the loop through `otherFrom ->
    /// otherTo` (each in its `boundaryLoops()` order) must differ, have
    /// equal lengths and only rib edges. Vertex i of the first loop
    /// (counting from `from`) meets vertex (rotation − i) mod n of the second
    /// (counting from `otherFrom`); merged pairs move to their midpoints and
    /// keep the first loop's ids. The second loop's vertices and edges are
    /// removed and ids renumbered by moving the last elements into the
    /// freed slots.
    /// - Throws: `.invalidArgument` (not boundary edges in loop order, the
    ///   same loop, different lengths, spines), `.outOfRange` (bad id),
    ///   `.notPAM` (the stitch would make a double edge or pinch a vertex);
    ///   the mesh and journal are then unchanged.
    /// - Complexity: O(loop); one journal step.
    public func stitchBoundary(from a1: Int, to b1: Int, toBoundaryFrom a2: Int, to b2: Int,
                               rotation: Int = 0) throws {
        let ids = try cids([a1, b1, a2, b2], "vertex")
        guard let r = Int32(exactly: rotation) else {
            throw invalidArgument("stitchBoundary: rotation \(rotation) is too large")
        }
        try withHandle { handle in
            try check(pam_mesh_stitch_boundaries(handle, ids[0], ids[1], ids[2], ids[3], r))
        }
    }

    /// Takes the connected piece containing `face` out of this mesh and
    /// returns it as a new mesh (labels kept; it may be an open PAM; its
    /// journal is empty). After `incise(along:)` along a whole rib loop that
    /// separates the model, either piece can be kept this way. The piece is
    /// deleted here, ids renumbered by moving the last elements into the
    /// freed slots; `undo()` puts it back (the returned mesh stays
    /// independent).
    /// - Throws: `.outOfRange` (bad face), `.invalidArgument` (the piece is
    ///   the whole mesh); nothing changes then.
    /// - Complexity: O(piece); one journal step.
    public func splitComponent(containing face: Int) throws -> Mesh {
        let f = try cid(face, "face")
        return try withHandle { handle in Mesh(handle: try Mesh.create { pam_mesh_split_component($0, handle, f) }) }
    }

    /// Replaces the mesh by the contents of an OBJ/PLY/OFF file. Ids are
    /// renumbered. On failure the mesh is unchanged. One journal step.
    public func load(contentsOf url: URL, seed: LabelSeed? = nil) throws {
        let path = try filePath(url)
        try withHandle { handle in
            var options = LabelSeed.options(seed)
            var violation = pam_violation()
            pam_violation_init(&violation)
            let status = pam_mesh_load(handle, &violation, path, &options)
            try check(status, violation: violation)
        }
    }

    // MARK: - Files

    /// Saves as OBJ, PLY or OFF (by extension), keeping triangles and quads;
    /// labels are recomputed on load. Throws `.io` on failure.
    public func save(to url: URL) throws {
        let path = try filePath(url)
        try withHandle { handle in try check(pam_mesh_save(handle, path)) }
    }

    /// Exports glTF 2.0 (triangulated, with normals).
    /// - Parameters:
    ///   - regionColors: colour each region distinctly (COLOR_0); nil is the
    ///     library's default (`pam_gltf_options_init`, see pam.h).
    ///   - binary: nil is the library's default, which chooses by extension
    ///     (.glb binary, .gltf text).
    ///   - rig: also write this rig as a skin (joint nodes, inverse bind
    ///     matrices, JOINTS_0 and WEIGHTS_0); it must have this mesh's
    ///     vertex count.
    /// - Throws: `.io` on failure, `.invalidArgument` for a rig made for
    ///   another vertex count (nothing is written).
    public func exportGLTF(to url: URL, regionColors: Bool? = nil, binary: Bool? = nil,
                           rig: Rig? = nil) throws {
        let path = try filePath(url)
        var options = pam_gltf_options()
        pam_gltf_options_init(&options)
        options.region_colors = flag(regionColors, default: options.region_colors)
        options.binary = flag(binary, default: options.binary)
        try withHandle { handle in
            if let rig {
                try rig.withHandle { rigHandle in
                    options.rig = rigHandle
                    try check(pam_mesh_export_gltf(handle, path, &options))
                }
            } else {
                try check(pam_mesh_export_gltf(handle, path, &options))
            }
        }
    }
    // MARK: - The undo journal

    /// Undoes the newest step, restoring bit-identical state.
    /// Throws `.nothingToUndo` when the journal is empty, `.groupState`
    /// inside an open group.
    public func undo() throws {
        try withHandle { handle in
            try check(pam_journal_undo(handle))
        }
    }

    /// Redoes the newest undone step. Throws `.nothingToRedo` when there is
    /// none; any new edit clears the redo list.
    public func redo() throws {
        try withHandle { handle in
            try check(pam_journal_redo(handle))
        }
    }

    /// Opens a group: every step until the matching `endGroup()` folds into
    /// one step named `name`. Groups nest; only the outermost makes a step.
    /// For gestures that span several events; prefer `group(_:_:)` when the
    /// edits run in one scope.
    public func beginGroup(_ name: String? = nil) throws {
        try withHandle { handle in
            if let name {
                try check(pam_journal_begin_group(handle, name))
            } else {
                try check(pam_journal_begin_group(handle, nil))
            }
        }
    }

    /// Closes the innermost group. Throws `.groupState` without an open
    /// group. An empty group leaves no step.
    public func endGroup() throws {
        try withHandle { handle in
            try check(pam_journal_end_group(handle))
        }
    }

    /// Runs `body` inside a journal group, so its edits undo as one step.
    /// The group is closed even when `body` throws; the edits `body` made
    /// before throwing then stay applied, as one step that `undo()` reverts.
    /// - Throws: what `body` throws (it wins over a failure to close the
    ///   group), or the `PAMError` of opening or closing the group.
    ///   (Not `rethrows`: opening and closing can fail on their own.)
    ///
    /// The mesh's lock is held for the whole of `body`, so no other task's
    /// edit can fall into the group.
    public func group<T>(_ name: String? = nil, _ body: () throws -> T) throws -> T {
        try lock.run {
            try beginGroup(name)
            let result: T
            do {
                result = try body()
            } catch {
                try? endGroup()
                throw error
            }
            try endGroup()
            return result
        }
    }

    /// The journal's step counts, size and budget.
    public var journalInfo: JournalInfo {
        get throws {
            try withHandle { handle in
                var info = pam_journal_info()
                info.struct_size = MemoryLayout<pam_journal_info>.size
                try check(pam_journal_get_info(&info, handle))
                return JournalInfo(undoSteps: info.undo_steps, redoSteps: info.redo_steps, bytes: info.bytes,
                                   budgetBytes: info.budget_bytes, groupDepth: info.group_depth)
            }
        }
    }

    /// Sets the journal's memory budget in bytes; the oldest steps are
    /// dropped until it fits. 0 disables undo. A new mesh has the library's
    /// default budget (see pam.h; `journalInfo.budgetBytes` reads it).
    public func setJournalBudget(_ bytes: Int) throws {
        try withHandle { handle in
            guard bytes >= 0 else { throw invalidArgument("setJournalBudget: negative budget \(bytes)") }
            try check(pam_journal_set_budget(handle, bytes))
        }
    }

    /// Drops every undo and redo step. Throws `.groupState` inside a group.
    public func clearJournal() throws {
        try withHandle { handle in
            try check(pam_journal_clear(handle))
        }
    }

    /// The name of the step `undo()` would revert ("" for an unnamed step),
    /// or nil when there is nothing to undo.
    public var undoName: String? {
        get throws {
            try withHandle { handle in
                var length = 0
                let status = pam_journal_get_undo_name(nil, 0, &length, handle)
                if Int32(truncatingIfNeeded: status.rawValue) == PAMStatus.nothingToUndo.rawValue { return nil }
                try check(status)
                var buffer = [CChar](repeating: 0, count: length + 1)
                try buffer.withUnsafeMutableBufferPointer { b in
                    try check(pam_journal_get_undo_name(b.baseAddress, b.count, &length, handle))
                }
                return String(decoding: buffer.prefix(length).map { UInt8(bitPattern: $0) }, as: UTF8.self)
            }
        }
    }
}

// MARK: - Helpers

/// Runs a query-then-fill getter: once without a buffer to learn the element
/// count n, then with a buffer of n·width values and capacity n.
func fetch<T>(width: Int, _ zero: T,
                      _ call: (UnsafeMutablePointer<T>?, Int, UnsafeMutablePointer<Int>) -> pam_status) throws -> [T] {
    var count = 0
    try check(call(nil, 0, &count))
    if count == 0 { return [] }
    var buffer = [T](repeating: zero, count: count * width)
    let capacity = count
    try buffer.withUnsafeMutableBufferPointer { b in
        try check(call(b.baseAddress, capacity, &count))
    }
    guard count == capacity else {
        throw PAMError(status: .internalError, message: "the element count changed between query and fill")
    }
    return buffer
}

/// Splits a flat id list into lists of the given sizes.
func split(_ flat: [UInt32], sizes: [UInt32]) throws -> [[Int]] {
    var result = [[Int]]()
    result.reserveCapacity(sizes.count)
    var start = 0
    for size in sizes {
        let end = start + Int(size)
        guard end <= flat.count else {
            throw PAMError(status: .internalError, message: "list sizes exceed the id list")
        }
        result.append(flat[start..<end].map { Int($0) })
        start = end
    }
    return result
}

/// The file-system path of a file URL, for the C calls.
func filePath(_ url: URL) throws -> String {
    guard url.isFileURL else {
        throw PAMError(status: .io, message: "\(url) is not a file URL")
    }
    return url.path
}

/// SIMD3<Double> is padded to four lanes, so positions cross as packed triples.
func flatten(_ points: [SIMD3<Double>]) -> [Double] {
    var flat = [Double]()
    flat.reserveCapacity(points.count * 3)
    for p in points { flat.append(p.x); flat.append(p.y); flat.append(p.z) }
    return flat
}

func unflatten(_ flat: [Double]) -> [SIMD3<Double>] {
    stride(from: 0, to: flat.count - 2, by: 3).map { SIMD3(flat[$0], flat[$0 + 1], flat[$0 + 2]) }
}

/// Passes an array's storage, never NULL: for the C API a NULL pointer can
/// mean something else ("all vertices"), and an empty array's base address
/// may be NULL.
func withNonNull<T, R>(_ array: [T], _ body: (UnsafePointer<T>) throws -> R) throws -> R {
    try array.withUnsafeBufferPointer { b in
        if let base = b.baseAddress { return try body(base) }
        let dummy = UnsafeMutablePointer<T>.allocate(capacity: 1)
        defer { dummy.deallocate() }
        return try body(UnsafePointer(dummy))
    }
}

/// Maps a kind byte from the library; an unknown value is a library bug.
private func decode<K: RawRepresentable>(_ type: K.Type, _ raw: UInt8) throws -> K where K.RawValue == UInt8 {
    guard let kind = K(rawValue: raw) else {
        throw PAMError(status: .internalError, message: "unknown \(K.self) value \(raw) from the library")
    }
    return kind
}
