// The §6 modelling tools (pam.h "Sculpting"): touch input, picking, shape
// from a stroke, branch creation and extension, delete, and the branch edit
// gesture (detach or copy, rotate, move, paste). Each maps to one pam.h call;
// each successful edit is one undo step, a refused one changes nothing.
import CPAMesh
import Foundation

/// One touch sample: pixels from the viewport's top-left corner (y down) and
/// time in seconds.
public struct TouchSample: Sendable, Equatable {
    public var x: Double
    public var y: Double
    public var time: Double
    public init(x: Double, y: Double, time: Double) {
        self.x = x
        self.y = y
        self.time = time
    }
}

/// The camera that maps the model to the screen: view and projection
/// matrices (`clip = projection * view * point`) and the viewport in pixels.
public struct Camera: Sendable, Equatable {
    public var view: simd_double4x4
    public var projection: simd_double4x4
    public var viewportWidth: Double
    public var viewportHeight: Double

    public init(view: simd_double4x4, projection: simd_double4x4, viewportWidth: Double, viewportHeight: Double) {
        self.view = view
        self.projection = projection
        self.viewportWidth = viewportWidth
        self.viewportHeight = viewportHeight
    }

    /// A perspective camera at `eye` looking at `target` (OpenGL clip depth).
    public static func lookingAt(_ target: SIMD3<Double>, from eye: SIMD3<Double>, up: SIMD3<Double> = [0, 1, 0],
                                 fieldOfViewY: Double = 0.8, viewportWidth: Double = 1000,
                                 viewportHeight: Double = 800, near: Double = 0.1, far: Double = 1000) -> Camera {
        func normalized(_ v: SIMD3<Double>) -> SIMD3<Double> { v / (v * v).sum().squareRoot() }
        func cross(_ a: SIMD3<Double>, _ b: SIMD3<Double>) -> SIMD3<Double> {
            [a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x]
        }
        func dot(_ a: SIMD3<Double>, _ b: SIMD3<Double>) -> Double { (a * b).sum() }
        let f = normalized(target - eye)
        var upAxis = up
        if abs(dot(f, normalized(up))) > 0.99 { upAxis = abs(f.z) < 0.9 ? [0, 0, 1] : [0, 1, 0] }
        let s = normalized(cross(f, upAxis)), u = cross(s, f)
        let view = simd_double4x4(SIMD4(s.x, u.x, -f.x, 0), SIMD4(s.y, u.y, -f.y, 0), SIMD4(s.z, u.z, -f.z, 0),
                                  SIMD4(-dot(s, eye), -dot(u, eye), dot(f, eye), 1))
        let t = 1 / tan(fieldOfViewY / 2), aspect = viewportWidth / viewportHeight
        let projection = simd_double4x4(SIMD4(t / aspect, 0, 0, 0), SIMD4(0, t, 0, 0),
                                        SIMD4(0, 0, (far + near) / (near - far), -1),
                                        SIMD4(0, 0, 2 * far * near / (near - far), 0))
        return Camera(view: view, projection: projection, viewportWidth: viewportWidth, viewportHeight: viewportHeight)
    }

    /// The screen position (pixels, y down) of a model-space point.
    public func project(_ point: SIMD3<Double>) -> SIMD2<Double> {
        let clip = projection * (view * SIMD4(point.x, point.y, point.z, 1))
        return [(clip.x / clip.w + 1) * 0.5 * viewportWidth, (1 - clip.y / clip.w) * 0.5 * viewportHeight]
    }

    var cValue: pam_camera {
        var c = pam_camera()
        pam_camera_init(&c)
        let v = view.rowMajor, p = projection.rowMajor
        withUnsafeMutableBytes(of: &c.view) { raw in
            for i in 0..<16 { raw.storeBytes(of: v[i], toByteOffset: 8 * i, as: Double.self) }
        }
        withUnsafeMutableBytes(of: &c.projection) { raw in
            for i in 0..<16 { raw.storeBytes(of: p[i], toByteOffset: 8 * i, as: Double.self) }
        }
        c.width = viewportWidth
        c.height = viewportHeight
        return c
    }
}

/// A mirror plane (a point on it and its normal): mirror mode applies a tool
/// at the reflected place too, in the same undo step.
public struct MirrorPlane: Sendable, Equatable {
    public var point: SIMD3<Double>
    public var normal: SIMD3<Double>
    public init(point: SIMD3<Double> = .zero, normal: SIMD3<Double>) {
        self.point = point
        self.normal = normal
    }
    var cValue: pam_plane {
        var p = pam_plane()
        p.point = (point.x, point.y, point.z)
        p.normal = (normal.x, normal.y, normal.z)
        return p
    }
}

/// Where a ray or a touch met the mesh.
public struct SurfaceHit: Sendable, Equatable {
    public var face: Int
    public var distance: Double
    public var point: SIMD3<Double>
    /// The face's corners (the order of `faces()`) and their weights (sum 1).
    public var corners: [Int]
    public var weights: [Double]
    /// The rib loop of the face's rib edge nearest the point, and the
    /// skeleton node of its nearest corner.
    public var ribLoop: Int
    public var node: Int
    public var nearestCorner: Int
}

/// What a sculpting tool made.
public struct SculptResult: Sendable, Equatable {
    /// The new vertices' ids.
    public var newVertices: Range<Int>
    /// The poles the tool made (branch tips, a cap over a hole).
    public var poles: [Int]
    public var removedVertexCount: Int
    public var removedFaceCount: Int
    /// A branch grew from a pole; the mirrored twin was made; a pasted
    /// branch left its place (the hole was capped).
    public var extended: Bool
    public var mirrored: Bool
    public var movedToNewPlace: Bool

    init(_ r: pam_sculpt_result) {
        newVertices = Int(r.first_vertex)..<Int(r.first_vertex) + Int(r.vertex_count)
        let all = [r.poles.0, r.poles.1, r.poles.2, r.poles.3]
        poles = all.prefix(Int(r.pole_count)).map { Int($0) }
        removedVertexCount = Int(r.removed_vertices)
        removedFaceCount = Int(r.removed_faces)
        extended = r.extended != 0
        mirrored = r.mirrored != 0
        movedToNewPlace = r.at_new_place != 0
    }
}

func newSculptResult() -> pam_sculpt_result {
    var r = pam_sculpt_result()
    r.struct_size = MemoryLayout<pam_sculpt_result>.size
    return r
}

func cTouches(_ samples: [TouchSample]) -> [pam_touch] {
    samples.map { pam_touch(x: $0.x, y: $0.y, t: $0.time) }
}

func flat(_ points: [SIMD3<Double>]) -> [Double] {
    points.flatMap { [$0.x, $0.y, $0.z] }
}

/// Calls `body` with a pointer to `value`'s C form, or nil.
func withOptionalPlane<R>(_ plane: MirrorPlane?, _ body: (UnsafePointer<pam_plane>?) throws -> R) rethrows -> R {
    guard let plane else { return try body(nil) }
    var p = plane.cValue
    return try body(&p)
}

extension Mesh {
    // MARK: - Sculpting (§6)

    /// An empty mesh: the canvas of `createShape`.
    public static func empty() throws -> Mesh {
        var out: OpaquePointer?
        try check(pam_mesh_create_empty(&out))
        guard let out else { throw PAMError(status: .internalError, message: "no mesh returned") }
        return Mesh(handle: out)
    }

    /// The visible non-pole vertex nearest `point` on screen within
    /// `radius` pixels (nil: the library's pick radius), or nil.
    /// - Complexity: O(log F) after the first pick following an edit.
    public func pickVertex(at point: SIMD2<Double>, camera: Camera, within radius: Double? = nil) throws -> Int? {
        let r = try radius ?? Mesh.defaultPickRadius()
        var c = camera.cValue
        return try withHandle { h in
            var v: UInt32 = 0
            var found: Int32 = 0
            try check(pam_sculpt_pick_vertex(&v, &found, h, &c, point.x, point.y, r))
            return found != 0 ? Int(v) : nil
        }
    }

    /// The visible pole nearest `point` on screen within `radius` pixels, or nil.
    public func pickPole(at point: SIMD2<Double>, camera: Camera, within radius: Double? = nil) throws -> Int? {
        let r = try radius ?? Mesh.defaultPickRadius()
        var c = camera.cValue
        return try withHandle { h in
            var v: UInt32 = 0
            var found: Int32 = 0
            try check(pam_sculpt_pick_pole(&v, &found, h, &c, point.x, point.y, r))
            return found != 0 ? Int(v) : nil
        }
    }

    /// The surface under `point` on screen, or nil.
    public func pickSurface(at point: SIMD2<Double>, camera: Camera) throws -> SurfaceHit? {
        var c = camera.cValue
        return try withHandle { h in
            var hit = pam_hit()
            hit.struct_size = MemoryLayout<pam_hit>.size
            try check(pam_sculpt_pick_surface(&hit, h, &c, point.x, point.y))
            return SurfaceHit(hit)
        }
    }

    /// The first hit of the ray `origin + t direction` (t > 0), or nil.
    public func castRay(from origin: SIMD3<Double>, direction: SIMD3<Double>) throws -> SurfaceHit? {
        let o = [origin.x, origin.y, origin.z], d = [direction.x, direction.y, direction.z]
        return try withHandle { h in
            var hit = pam_hit()
            hit.struct_size = MemoryLayout<pam_hit>.size
            try check(pam_sculpt_cast_ray(&hit, h, o, d))
            return SurfaceHit(hit)
        }
    }

    /// The non-pole vertex nearest a model-space point, or nil (an empty mesh).
    public func nearestVertex(to point: SIMD3<Double>) throws -> Int? {
        let p = [point.x, point.y, point.z]
        return try withHandle { h in
            var v: UInt32 = 0
            var found: Int32 = 0
            try check(pam_sculpt_nearest_vertex(&v, &found, h, p))
            return found != 0 ? Int(v) : nil
        }
    }

    /// The pole nearest a model-space point, or nil.
    public func nearestPole(to point: SIMD3<Double>) throws -> Int? {
        let p = [point.x, point.y, point.z]
        return try withHandle { h in
            var v: UInt32 = 0
            var found: Int32 = 0
            try check(pam_sculpt_nearest_pole(&v, &found, h, p))
            return found != 0 ? Int(v) : nil
        }
    }

    /// §6 initial shape: a skeletal polyline with a radius per point swept
    /// into rib loops with poles at its ends, appended as a new component.
    /// Parameters left nil take the library's defaults.
    @discardableResult
    public func createShape(along curve: [SIMD3<Double>], radii: [Double], spines: Int? = nil,
                            loopSpacing: Double? = nil) throws -> SculptResult {
        var o = try Mesh.shapeOptions(spines: spines, loopSpacing: loopSpacing)
        let points = flat(curve)
        return try withHandle { h in
            var r = newSculptResult()
            try check(pam_sculpt_create_shape(&r, h, points, curve.count, radii, radii.count, &o))
            return SculptResult(r)
        }
    }

    /// §6 initial shape from two finger tracks, averaged and smoothed on the
    /// view plane at `depth` (0: through the origin); the radius is half the
    /// fingers' distance.
    @discardableResult
    public func createShape(fromTrack first: [TouchSample], and second: [TouchSample], camera: Camera,
                            depth: Double = 0, spines: Int? = nil) throws -> SculptResult {
        var o = try Mesh.shapeOptions(spines: spines, loopSpacing: nil)
        var c = camera.cValue
        let a = cTouches(first), b = cTouches(second)
        return try withHandle { h in
            var r = newSculptResult()
            try check(pam_sculpt_create_shape_from_touches(&r, h, &c, a, a.count, b, b.count, depth, &o))
            return SculptResult(r)
        }
    }

    /// §6 branch creation at non-pole `vertex` along `curve`, `width` wide;
    /// `mirror` also grows the twin at the reflected vertex.
    @discardableResult
    public func createBranch(at vertex: Int, along curve: [SIMD3<Double>], width: Double,
                             mirror: MirrorPlane? = nil) throws -> SculptResult {
        let v = try cid(vertex, "vertex"), points = flat(curve)
        return try withHandle { h in
            try withOptionalPlane(mirror) { plane in
                var r = newSculptResult()
                try check(pam_sculpt_create_branch(&r, h, v, points, curve.count, width, nil, plane))
                return SculptResult(r)
            }
        }
    }

    /// §6 branch extension: removes `pole` and continues its branch along `curve`.
    @discardableResult
    public func extendBranch(atPole pole: Int, along curve: [SIMD3<Double>],
                             mirror: MirrorPlane? = nil) throws -> SculptResult {
        let p = try cid(pole, "pole"), points = flat(curve)
        return try withHandle { h in
            try withOptionalPlane(mirror) { plane in
                var r = newSculptResult()
                try check(pam_sculpt_extend_branch(&r, h, p, points, curve.count, nil, plane))
                return SculptResult(r)
            }
        }
    }

    /// §6 touch form: the stroke's first sample picks the vertex (or a pole:
    /// extend) and its speed sets the width. Throws `.invalidArgument` when
    /// the stroke misses the model.
    @discardableResult
    public func createBranch(fromStroke stroke: [TouchSample], camera: Camera,
                             mirror: MirrorPlane? = nil) throws -> SculptResult {
        var c = camera.cValue
        let s = cTouches(stroke)
        return try withHandle { h in
            try withOptionalPlane(mirror) { plane in
                var r = newSculptResult()
                try check(pam_sculpt_branch_from_stroke(&r, h, &c, s, s.count, nil, plane))
                return SculptResult(r)
            }
        }
    }

    /// §6 delete: the branch beyond the rib loop through `pin` on the side of
    /// `side` (nil: the smaller side); the hole is capped, or stitched at a
    /// junction.
    @discardableResult
    public func deleteBranch(pinnedAt pin: Int, towards side: SIMD3<Double>? = nil,
                             mirror: MirrorPlane? = nil) throws -> SculptResult {
        let p = try cid(pin, "pin")
        let s = side.map { [$0.x, $0.y, $0.z] }
        return try withHandle { h in
            try withOptionalPlane(mirror) { plane in
                var r = newSculptResult()
                if let s {
                    try check(pam_sculpt_delete_branch(&r, h, p, s, plane))
                } else {
                    try check(pam_sculpt_delete_branch(&r, h, p, nil, plane))
                }
                return SculptResult(r)
            }
        }
    }

    /// Touch form of `deleteBranch`: the pin is the visible vertex nearest
    /// `pin`, the side the surface under the swipe.
    @discardableResult
    public func deleteBranch(pin: TouchSample, swipe: [TouchSample], camera: Camera,
                             mirror: MirrorPlane? = nil) throws -> SculptResult {
        let radius = try Mesh.defaultPickRadius()
        var c = camera.cValue
        var t = pam_touch(x: pin.x, y: pin.y, t: pin.time)
        let s = cTouches(swipe)
        return try withHandle { h in
            try withOptionalPlane(mirror) { plane in
                var r = newSculptResult()
                try check(pam_sculpt_delete_branch_at(&r, h, &c, &t, s, s.count, radius, plane))
                return SculptResult(r)
            }
        }
    }

    static func defaultPickRadius() throws -> Double {
        var o = pam_branch_options()
        pam_branch_options_init(&o)
        return o.pick_pixels
    }

    static func shapeOptions(spines: Int?, loopSpacing: Double?) throws -> pam_shape_options {
        var o = pam_shape_options()
        pam_shape_options_init(&o)
        if let spines { o.spines = try uint32(spines, "spines") }
        if let loopSpacing { o.loop_spacing = loopSpacing }
        return o
    }
}

extension SurfaceHit {
    init?(_ h: pam_hit) {
        guard h.found != 0 else { return nil }
        let n = Int(h.corner_count)
        face = Int(h.face)
        distance = h.distance
        point = [h.point.0, h.point.1, h.point.2]
        corners = [h.corners.0, h.corners.1, h.corners.2, h.corners.3].prefix(n).map { Int($0) }
        weights = Array([h.weights.0, h.weights.1, h.weights.2, h.weights.3].prefix(n))
        ribLoop = Int(h.rib_loop)
        node = Int(h.node)
        nearestCorner = Int(h.vertex)
    }
}

/// The §6 branch cut-copy-and-paste gesture: `detach` or `copy` begins it,
/// `rotate(to:)` and `move(to:)` update it, `paste()` ends it (one undo step
/// for a detached branch, one per clone of a copy) and `cancel()` restores
/// the mesh bit for bit. An edit that is released unfinished is cancelled.
public final class BranchEdit: @unchecked Sendable {
    private let handle: OpaquePointer
    /// The mesh the edit works on; every call holds its lock.
    public let mesh: Mesh

    private init(handle: OpaquePointer, mesh: Mesh) {
        self.handle = handle
        self.mesh = mesh
    }

    deinit {
        mesh.withHandle { _ in pam_branch_edit_destroy(handle) }
    }

    /// Detaches the branch beyond the rib loop through `pin` on the side of
    /// `side` (nil: the smaller side): the loop is cut and the branch hangs
    /// loose until it is pasted.
    public static func detach(from mesh: Mesh, pinnedAt pin: Int, towards side: SIMD3<Double>? = nil) throws -> BranchEdit {
        try begin(mesh, pin, side, pam_branch_edit_detach)
    }

    /// Copies the branch (the mesh does not change); each `move(to:)` then
    /// `paste()` makes a clone.
    public static func copy(from mesh: Mesh, pinnedAt pin: Int, towards side: SIMD3<Double>? = nil) throws -> BranchEdit {
        try begin(mesh, pin, side, pam_branch_edit_copy)
    }

    private static func begin(_ mesh: Mesh, _ pin: Int, _ side: SIMD3<Double>?,
                              _ call: (UnsafeMutablePointer<OpaquePointer?>, OpaquePointer, UInt32,
                                       UnsafePointer<Double>?) -> pam_status) throws -> BranchEdit {
        let p = try cid(pin, "pin")
        let s = side.map { [$0.x, $0.y, $0.z] }
        let h: OpaquePointer = try mesh.withHandle { m in
            var out: OpaquePointer?
            if let s {
                try check(call(&out, m, p, s))
            } else {
                try check(call(&out, m, p, nil))
            }
            guard let out else { throw PAMError(status: .internalError, message: "no branch edit returned") }
            return out
        }
        return BranchEdit(handle: h, mesh: mesh)
    }

    /// Spins the branch about its first skeletal segment to `angle` radians
    /// from how it was detached or copied.
    public func rotate(to angle: Double) throws {
        try mesh.withHandle { _ in try check(pam_branch_edit_rotate(handle, angle)) }
    }

    /// Attaches the branch at non-pole vertex `target` (a copy: a clone);
    /// moving again replaces the last place. `mirror` (copies): a mirrored
    /// clone at the reflected place too.
    public func move(to target: Int, mirror: MirrorPlane? = nil) throws {
        let t = try cid(target, "target")
        try mesh.withHandle { _ in
            try withOptionalPlane(mirror) { plane in try check(pam_branch_edit_move_to(handle, t, plane)) }
        }
    }

    /// Ends the gesture: a detached branch not moved is stitched back; one
    /// moved stays and its old place is capped.
    @discardableResult
    public func paste() throws -> SculptResult {
        try mesh.withHandle { _ in
            var r = newSculptResult()
            try check(pam_branch_edit_paste(&r, handle))
            return SculptResult(r)
        }
    }

    /// Undoes everything the edit did since its group opened.
    public func cancel() throws {
        try mesh.withHandle { _ in try check(pam_branch_edit_cancel(handle)) }
    }

    /// The detached branch's vertices (empty once placed), for drawing it.
    public func branchVertices() throws -> [Int] {
        try mesh.withHandle { _ in
            var n = 0
            try check(pam_branch_edit_get_vertices(nil, 0, &n, handle))
            var ids = [UInt32](repeating: 0, count: n)
            try check(pam_branch_edit_get_vertices(&ids, n, &n, handle))
            return ints(Array(ids.prefix(n)))
        }
    }
}
