// Auxiliary methods (§5) on a mesh: simplification (pam_mesh_simplify),
// refitting to a source triangle mesh (pam_mesh_refit), the kept source mesh
// (pam_mesh_set_source/get_source) and quad export (pam_quad_mesh_create,
// _get_counts, _get_positions, _get_faces, _save, _destroy).
import CPAMesh
import Foundation

extension Mesh {
    /// Simplification (§5): contracts annular regions (`regions`) and
    /// co-regions (`coregions`), the one with the shortest longest spine
    /// (region) or rib (co-region) first, until at most `targetFaces` faces
    /// remain (0: no face target) or `maxRemovals` contractions are done.
    /// Polar regions are never contracted, so no branch of the skeleton
    /// vanishes; a contraction that would break the PAM is skipped. Ids are
    /// renumbered. Each argument left nil is the library's default
    /// (`pam_simplify_options_init`, see pam.h).
    /// - Returns: the number of contractions done.
    /// - Throws: `.invalidArgument` for counts a `uint32_t` cannot hold or
    ///   options the library refuses, `.notPAM` for an open or invalid PAM;
    ///   the mesh and journal are then unchanged.
    /// - Complexity: O(rounds · n log n); one journal step (a snapshot), so
    ///   one `undo()` restores the input bit for bit.
    @discardableResult
    public func simplify(targetFaces: Int? = nil, maxRemovals: Int? = nil,
                         regions: Bool? = nil, coregions: Bool? = nil) throws -> Int {
        var o = pam_simplify_options()
        pam_simplify_options_init(&o)
        o.target_faces = try uint32(targetFaces, "targetFaces", default: o.target_faces)
        o.max_removals = try uint32(maxRemovals, "maxRemovals", default: o.max_removals)
        o.regions = flag(regions, default: o.regions)
        o.coregions = flag(coregions, default: o.coregions)
        var removed: UInt32 = 0
        try withHandle { handle in try check(pam_mesh_simplify(&removed, handle, &o)) }
        return Int(removed)
    }

    /// Refit (§5): moves every free vertex onto the closed source triangle
    /// mesh (`positions`, and `triangles` with three vertex ids each) and
    /// relaxes it in its tangent plane `iterations` times, each time moving
    /// it `step` (in (0, 1]) of the way to its neighbours' mean and putting
    /// it back on the source by a closest-point query; then `fitRounds`
    /// rounds of a least-squares fit along the vertex normals pull the faces
    /// onto the source (0: the paper's on-surface refit). With `keepPoles`
    /// the poles are neither moved nor projected. Only positions change.
    /// Each option left nil is the library's default (`pam_refit_options_init`,
    /// see pam.h).
    /// - Throws: `.invalidArgument` (a triangle array whose length is not a
    ///   multiple of 3, options, indices), `.invalidMesh` or `.nonFinite`
    ///   (the source), `.notPAM` (an open or invalid PAM); the mesh and
    ///   journal are then unchanged.
    /// - Complexity: O((iterations + fitRounds) · (V + m) log(V + m)); one journal step.
    ///
    /// It runs on the calling task, reporting to `progress`; cancelling the
    /// task stops it within about 20 ms of work with `CancellationError`,
    /// the mesh and journal unchanged.
    public func refit(positions: [SIMD3<Double>], triangles: [Int], iterations: Int? = nil,
                      step: Double? = nil, keepPoles: Bool? = nil, fitRounds: Int? = nil,
                      progress: ProgressHandler? = nil) async throws {
        guard triangles.count % 3 == 0 else {
            throw invalidArgument("refit: \(triangles.count) triangle indices are not a multiple of 3")
        }
        let t = try cids(triangles, "triangle vertex")
        let flat = flatten(positions)
        var o = try refitOptions(iterations, step, keepPoles, fitRounds)
        try cancellable(progress, stages: false) { _, hook in
            o.progress = hook?.callback
            o.progress_user = hook?.user
            try withHandle { handle in
                try withNonNull(flat) { p in
                    try withNonNull(t) { tp in
                        try check(pam_mesh_refit(handle, p, positions.count, tp, t.count / 3, &o))
                    }
                }
            }
        }
    }

    /// Refit (§5) to the source mesh kept with this PAM (`source()`): as
    /// `refit(positions:triangles:...)` with that mesh.
    /// - Throws: `.invalidArgument` when no source is kept ("no source mesh
    ///   kept; pass one or call pam_mesh_set_source") or for options,
    ///   `.notPAM`; the mesh and journal are then unchanged.
    public func refit(iterations: Int? = nil, step: Double? = nil, keepPoles: Bool? = nil,
                      fitRounds: Int? = nil, progress: ProgressHandler? = nil) async throws {
        var o = try refitOptions(iterations, step, keepPoles, fitRounds)
        try cancellable(progress, stages: false) { _, hook in
            o.progress = hook?.callback
            o.progress_user = hook?.user
            try withHandle { handle in try check(pam_mesh_refit(handle, nil, 0, nil, 0, &o)) }
        }
    }

    /// The options of both `refit` overloads (nil: the library's default);
    /// throws for counts out of range.
    private func refitOptions(_ iterations: Int?, _ step: Double?, _ keepPoles: Bool?,
                              _ fitRounds: Int?) throws -> pam_refit_options {
        var o = pam_refit_options()
        pam_refit_options_init(&o)
        o.iterations = try uint32(iterations, "iterations", default: o.iterations)
        o.step = step ?? o.step
        o.keep_poles = flag(keepPoles, default: o.keep_poles)
        o.fit_rounds = try uint32(fitRounds, "fitRounds", default: o.fit_rounds)
        return o
    }

    // MARK: - The kept source mesh

    /// The triangle mesh kept with the PAM for `refit()`, or nil: a
    /// conversion keeps its input, `clone()` shares it, undo and redo leave
    /// it as it is.
    public func source() throws -> (positions: [SIMD3<Double>], triangles: [Int])? {
        try withHandle { handle in
            var vertices = 0, triangles = 0
            try check(pam_mesh_get_source_counts(&vertices, &triangles, handle))
            if vertices == 0 && triangles == 0 { return nil }
            var p = [Double](repeating: 0, count: 3 * vertices)
            var t = [UInt32](repeating: 0, count: 3 * triangles)
            try p.withUnsafeMutableBufferPointer { pb in
                try t.withUnsafeMutableBufferPointer { tb in
                    var nv = 0, nt = 0
                    try check(pam_mesh_get_source(pb.baseAddress, vertices, &nv, tb.baseAddress, triangles, &nt,
                                                  handle))
                }
            }
            return (unflatten(p), ints(t))
        }
    }

    /// Keeps (a copy of) a closed triangle mesh as this PAM's source,
    /// replacing any previous one. No journal step.
    /// - Throws: `.invalidArgument` (an empty mesh, a triangle array whose
    ///   length is not a multiple of 3, indices), `.invalidMesh` (open,
    ///   non-manifold, ...), `.nonFinite`; the kept source is then unchanged.
    public func setSource(positions: [SIMD3<Double>], triangles: [Int]) throws {
        guard triangles.count % 3 == 0 else {
            throw invalidArgument("setSource: \(triangles.count) triangle indices are not a multiple of 3")
        }
        guard !positions.isEmpty || !triangles.isEmpty else {
            throw invalidArgument("setSource: the source mesh is empty; use removeSource() to remove it")
        }
        let flat = flatten(positions)
        let t = try cids(triangles, "triangle vertex")
        try withHandle { handle in
            try withNonNull(flat) { p in
                try withNonNull(t) { tp in
                    try check(pam_mesh_set_source(handle, p, positions.count, tp, t.count / 3))
                }
            }
        }
    }

    /// Removes the kept source mesh (`refit()` then needs one passed).
    public func removeSource() throws {
        try withHandle { handle in try check(pam_mesh_set_source(handle, nil, 0, nil, 0)) }
    }

    // MARK: - Quad export (§5, Figure 10)

    private static func quadOptions(levels: Int?, limit: Bool?) throws -> pam_quad_options {
        var o = pam_quad_options()
        pam_quad_options_init(&o)
        o.catmull_clark_levels = try uint32(levels, "levels", default: o.catmull_clark_levels)
        o.limit_positions = flag(limit, default: o.limit_positions)
        return o
    }

    /// The mesh for tools that dislike poles: every pole fan of valence
    /// >= 5 rebuilt from quads (at most two triangles per such pole remain;
    /// original vertices keep their ids), then `levels` (0...4)
    /// Catmull-Clark levels, after which no triangle is left; with `limit`
    /// (levels >= 1) the vertices lie on the limit surface. This mesh is
    /// not changed. `levels` and `limit` left nil are the library's defaults
    /// (`pam_quad_options_init`, see pam.h).
    /// - Returns: positions and faces (vertex-id lists).
    /// - Throws: `.invalidArgument` (levels, limit with 0 levels), `.notPAM`.
    /// - Complexity: O(4^levels · faces).
    public func quadMesh(levels: Int? = nil, limit: Bool? = nil) throws
        -> (positions: [SIMD3<Double>], faces: [[Int]]) {
        var o = try Mesh.quadOptions(levels: levels, limit: limit)
        var created: OpaquePointer?
        try withHandle { handle in try check(pam_quad_mesh_create(&created, handle, &o)) }
        let quads = created
        defer { pam_quad_mesh_destroy(quads) }  // computed once, then read
        var nv = 0, nf = 0, ni = 0
        try check(pam_quad_mesh_get_counts(&nv, &nf, &ni, quads))
        var p = [Double](repeating: 0, count: 3 * nv)
        var sizes = [UInt32](repeating: 0, count: nf)
        var indices = [UInt32](repeating: 0, count: ni)
        try p.withUnsafeMutableBufferPointer { pb in
            try sizes.withUnsafeMutableBufferPointer { sb in
                try indices.withUnsafeMutableBufferPointer { ib in
                    try check(pam_quad_mesh_get_positions(pb.baseAddress, nv, &nv, quads))
                    try check(pam_quad_mesh_get_faces(sb.baseAddress, nf, ib.baseAddress, ni, &nf, &ni, quads))
                }
            }
        }
        return (unflatten(p), try split(indices, sizes: sizes))
    }

    /// Writes `quadMesh(levels:limit:)` as OBJ, PLY or OFF (by extension);
    /// a failure leaves any previous file intact.
    /// - Throws: as `quadMesh`, and `.io` (extension, unwritable path).
    public func exportQuads(to url: URL, levels: Int? = nil, limit: Bool? = nil) throws {
        let path = try filePath(url)
        var o = try Mesh.quadOptions(levels: levels, limit: limit)
        var created: OpaquePointer?
        try withHandle { handle in try check(pam_quad_mesh_create(&created, handle, &o)) }
        defer { pam_quad_mesh_destroy(created) }
        try check(pam_quad_mesh_save(created, path))
    }
}
