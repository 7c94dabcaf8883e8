// The rig of §5 (pam_rig_*): the animation skeleton of a PAM with its skin
// weights, and linear blend skinning of the rest positions.
import CPAMesh

/// One vertex's skin weights: up to four joints of the animation skeleton,
/// sorted by decreasing weight, the weights summing to 1 (unused slots hold
/// joint 0 with weight 0).
public struct SkinWeight: Equatable, Sendable, CustomStringConvertible {
    public var joints: SIMD4<Int>
    public var weights: SIMD4<Double>

    public var description: String {
        (0..<4).filter { weights[$0] > 0 }.map { "joint \(joints[$0]): \(weights[$0])" }.joined(separator: ", ")
    }
}

/// The rig of a PAM (§5): the joint hierarchy over its line skeleton, the
/// animation skeleton with the straight joints collapsed, and skin weights.
///
/// A `Rig` owns one library handle, freed when the object is released. It
/// copies the rest positions, so it stays valid when the mesh it was made
/// from is edited or released. Joints are numbered parents first; joint 0 is
/// the root. Like `Mesh` it is `Sendable`: its own lock serialises the calls.
public final class Rig: @unchecked Sendable, CustomStringConvertible {
    /// The `pam_rig*`; never nil, owned by this object. Reached only
    /// through `withHandle`.
    private let handle: OpaquePointer
    private let lock = HandleLock()
    /// The number of joints of the animation skeleton.
    public let jointCount: Int
    /// The vertex count of the mesh the rig was made from.
    public let vertexCount: Int

    /// Runs `body` with the `pam_rig*` while holding this rig's lock.
    func withHandle<R>(_ body: (OpaquePointer) throws -> R) rethrows -> R {
        try lock.run { try body(handle) }
    }

    /// Builds the rig of a closed, valid PAM.
    /// - Parameters:
    ///   - rootVertex: a vertex of the root's skeleton node; nil roots the
    ///     rig at the skeleton's centre, so every tip (pole) is a leaf.
    ///   - straightAngle: joints straighter than this (degrees, in (0, 180])
    ///     are collapsed; nil is the library's default (the paper's
    ///     threshold; `pam_rig_options_init`, see pam.h).
    ///   - branchCollapses: how many nodes a branching joint moves towards
    ///     the root; nil is the library's default.
    /// - Throws: `.outOfRange` (rootVertex), `.invalidArgument`
    ///   (straightAngle, counts a `uint32_t` cannot hold), `.notPAM` (an
    ///   open or invalid PAM).
    /// - Complexity: O(V + nodes log nodes).
    public init(for mesh: Mesh, rootVertex: Int? = nil, straightAngle: Double? = nil,
                branchCollapses: Int? = nil) throws {
        var o = pam_rig_options()
        pam_rig_options_init(&o)
        if let rootVertex {
            // UInt32.max is the C API's "centre" marker, never a vertex.
            guard let root = UInt32(exactly: rootVertex), root != UInt32.max else {
                throw PAMError(status: .outOfRange, message: "rootVertex \(rootVertex) is not a vertex id")
            }
            o.root_vertex = root
        }
        o.straight_angle_degrees = straightAngle ?? o.straight_angle_degrees
        o.branch_collapses = try uint32(branchCollapses, "branchCollapses", default: o.branch_collapses)
        var out: OpaquePointer?
        try mesh.withHandle { meshHandle in try check(pam_rig_create(&out, meshHandle, &o)) }
        guard let out else {
            throw PAMError(status: .internalError, message: "the library reported success but returned no rig")
        }
        var joints = 0, vertices = 0
        let status = pam_rig_get_counts(&joints, &vertices, out)
        if Int32(truncatingIfNeeded: status.rawValue) != 0 {
            pam_rig_destroy(out)
            try check(status)
        }
        handle = out
        jointCount = joints
        vertexCount = vertices
    }

    public var description: String { "Rig(\(jointCount) joints, \(vertexCount) vertices)" }

    deinit {
        pam_rig_destroy(handle)
    }

    /// The rest position of every joint (its skeleton node's barycentre).
    public func jointPositions() throws -> [SIMD3<Double>] {
        let n = jointCount
        var count = 0  // the count the call reports (n)
        var flat = [Double](repeating: 0, count: 3 * n)
        try withHandle { handle in
            try flat.withUnsafeMutableBufferPointer { try check(pam_rig_get_joints($0.baseAddress, nil, nil, n, &count, handle)) }
        }
        return unflatten(flat)
    }

    /// The parent of every joint, nil for the root; parents come first.
    public func parents() throws -> [Int?] {
        let n = jointCount
        var count = 0  // the count the call reports (n)
        var out = [Int32](repeating: 0, count: n)
        try withHandle { handle in
            try out.withUnsafeMutableBufferPointer { try check(pam_rig_get_joints(nil, $0.baseAddress, nil, n, &count, handle)) }
        }
        return out.map { $0 < 0 ? nil : Int($0) }
    }

    /// The skeleton node of every joint (`Mesh.skeletonNodes` numbering of
    /// the mesh the rig was made from).
    public func nodes() throws -> [Int] {
        let n = jointCount
        var count = 0  // the count the call reports (n)
        var out = [UInt32](repeating: 0, count: n)
        try withHandle { handle in
            try out.withUnsafeMutableBufferPointer { try check(pam_rig_get_joints(nil, nil, $0.baseAddress, n, &count, handle)) }
        }
        return ints(out)
    }

    /// The joints without children, ascending.
    public func leaves() throws -> [Int] {
        let p = try parents()
        var hasChild = [Bool](repeating: false, count: p.count)
        for case let parent? in p { hasChild[parent] = true }
        return hasChild.indices.filter { !hasChild[$0] }
    }

    /// The skin weights of every vertex.
    public func weights() throws -> [SkinWeight] {
        let n = vertexCount
        var count = 0  // the count the call reports (n)
        var joints = [UInt32](repeating: 0, count: 4 * n)
        var weights = [Double](repeating: 0, count: 4 * n)
        try withHandle { handle in
            try joints.withUnsafeMutableBufferPointer { j in
                try weights.withUnsafeMutableBufferPointer { w in
                    try check(pam_rig_get_weights(j.baseAddress, w.baseAddress, n, &count, handle))
                }
            }
        }
        return (0..<n).map { (v: Int) -> SkinWeight in
            let j: [Int] = joints[(4 * v)..<(4 * v + 4)].map { Int($0) }
            let w = SIMD4<Double>(weights[(4 * v)..<(4 * v + 4)])
            return SkinWeight(joints: SIMD4<Int>(j), weights: w)
        }
    }

    /// One identity rotation per joint: the rest pose, to edit and pass to
    /// `positions(posedBy:)`.
    public var identityRotations: [SIMD4<Double>] {
        [SIMD4<Double>](repeating: SIMD4(1, 0, 0, 0), count: jointCount)
    }

    /// Linear blend skinning of the rest positions: one quaternion per
    /// joint, given as `SIMD4(w, x, y, z)` (lanes in that order), its local
    /// rotation about its rest position, composed parent first (normalised
    /// by the library).
    /// - Returns: the posed position of every vertex.
    /// - Throws: `.invalidArgument` (not one rotation per joint, a zero
    ///   quaternion), `.nonFinite` (NaN or infinite).
    /// - Complexity: O(V + joints).
    public func positions(posedBy rotations: [SIMD4<Double>]) throws -> [SIMD3<Double>] {
        let n = vertexCount
        var count = 0  // the count the call reports (n)
        var flat = [Double]()
        flat.reserveCapacity(4 * rotations.count)
        for q in rotations { for k in 0..<4 { flat.append(q[k]) } }
        var out = [Double](repeating: 0, count: 3 * n)
        try withHandle { handle in
            try withNonNull(flat) { q in
                try out.withUnsafeMutableBufferPointer { o in
                    try withNonNullMutable(o) { try check(pam_rig_pose($0, n, &count, handle, q, rotations.count)) }
                }
            }
        }
        return unflatten(out)
    }
}

/// A mutable buffer's storage, never NULL (an empty array's may be).
private func withNonNullMutable<T, R>(_ buffer: UnsafeMutableBufferPointer<T>,
                                      _ body: (UnsafeMutablePointer<T>) throws -> R) throws -> R {
    if let base = buffer.baseAddress { return try body(base) }
    let dummy = UnsafeMutablePointer<T>.allocate(capacity: 1)
    defer { dummy.deallocate() }
    return try body(dummy)
}
