// Auxiliary methods (§5) on a mesh: simplification (pam_mesh_simplify) and
// refitting to a source triangle mesh (pam_mesh_refit).
import CPAMesh

extension Mesh {
    /// Simplification (§5): contracts annular regions (`regions`) and
    /// co-regions (`coregions`), the one with the shortest longest spine
    /// (region) or rib (co-region) first, until at most `targetFaces` faces
    /// remain (0: no face target) or `maxRemovals` contractions are done
    /// (nil: no limit). Polar regions are never contracted, so no branch of
    /// the skeleton vanishes; a contraction that would break the PAM is
    /// skipped. Ids are renumbered.
    /// - Returns: the number of contractions done.
    /// - Throws: `.invalidArgument` for counts a `uint32_t` cannot hold or
    ///   options the library refuses, `.notPAM` for an open or invalid PAM;
    ///   the mesh and journal are then unchanged.
    /// - Complexity: O(rounds · n log n); one journal step (a snapshot), so
    ///   one `undo()` restores the input bit for bit.
    @discardableResult
    public func simplify(targetFaces: Int = 0, maxRemovals: Int? = nil,
                         regions: Bool = true, coregions: Bool = true) throws -> Int {
        var o = pam_simplify_options()
        pam_simplify_options_init(&o)
        o.target_faces = try uint32(targetFaces, "targetFaces")
        if let maxRemovals { o.max_removals = try uint32(maxRemovals, "maxRemovals") }
        o.regions = regions ? 1 : 0
        o.coregions = coregions ? 1 : 0
        var removed: UInt32 = 0
        try check(pam_mesh_simplify(&removed, handle, &o))
        return Int(removed)
    }

    /// Refit (§5): moves every free vertex onto the closed source triangle
    /// mesh (`positions`, and `triangles` with three vertex ids each) and
    /// relaxes it in its tangent plane `iterations` times, each time moving
    /// it `step` (in (0, 1]) of the way to its neighbours' mean and putting
    /// it back on the source by a closest-point query. With `keepPoles` the
    /// poles are neither moved nor projected. Only positions change.
    /// - Throws: `.invalidArgument` (a triangle array whose length is not a
    ///   multiple of 3, options, indices), `.invalidMesh` or `.nonFinite`
    ///   (the source), `.notPAM` (an open or invalid PAM); the mesh and
    ///   journal are then unchanged.
    /// - Complexity: O(iterations · V log m); one journal step.
    public func refit(positions: [SIMD3<Double>], triangles: [UInt32], iterations: Int = 10,
                      step: Double = 0.5, keepPoles: Bool = true) throws {
        guard triangles.count % 3 == 0 else {
            throw invalidArgument("refit: \(triangles.count) triangle indices are not a multiple of 3")
        }
        var o = pam_refit_options()
        pam_refit_options_init(&o)
        o.iterations = try uint32(iterations, "iterations")
        o.step = step
        o.keep_poles = keepPoles ? 1 : 0
        let flat = flatten(positions)
        try withNonNull(flat) { p in
            try withNonNull(triangles) { t in
                try check(pam_mesh_refit(handle, p, positions.count, t, triangles.count / 3, &o))
            }
        }
    }
}
