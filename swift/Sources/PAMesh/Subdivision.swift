// Auxiliary methods (§5) on a mesh: polar subdivision
// (pam_mesh_subdivide_polar_with_options).
import CPAMesh

extension Mesh {
    /// Polar subdivision, `levels` times (1...6): Catmull-Clark on the
    /// annular regions while every pole keeps its fan, its valence doubled.
    /// Each level splits a quad into four quads and a fan triangle into two
    /// triangles and two quads (about 4× the faces) and adds a rib loop in
    /// the middle of every region, so the skeleton is the subdivided one
    /// with the same topology.
    ///
    /// Original vertices keep their ids (and move a little); the new ones
    /// follow, per level one per edge (in edge order), then one per face (in
    /// face order).
    /// `levels` nil is the library's default (`pam_subdivide_options_init`,
    /// see pam.h).
    /// - Throws: `.invalidArgument` for `levels` outside 1...6, `.notPAM` for
    ///   an open or invalid PAM; the mesh and journal are then unchanged.
    /// - Complexity: O(result); one journal step (a snapshot), so one
    ///   `undo()` restores the input bit for bit.
    ///
    /// It runs on the calling task, reporting to `progress`; cancelling the
    /// task stops it within about 20 ms of work with `CancellationError`,
    /// the mesh and journal unchanged.
    public func subdividePolar(levels: Int? = nil, progress: ProgressHandler? = nil) async throws {
        var o = pam_subdivide_options()
        pam_subdivide_options_init(&o)
        if let levels {
            // Values a uint32_t cannot hold are refused here in the library's words;
            // 0 and 7 and up reach the library's own check.
            guard let n = UInt32(exactly: levels) else {
                throw invalidArgument("subdividePolar: levels must be between 1 and 6, not \(levels)")
            }
            o.levels = n
        }
        try cancellable(progress, stages: false) { _, hook in
            o.progress = hook?.callback
            o.progress_user = hook?.user
            try withHandle { handle in try check(pam_mesh_subdivide_polar_with_options(handle, &o)) }
        }
    }
}
