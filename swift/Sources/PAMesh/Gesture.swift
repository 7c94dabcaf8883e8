// The §6 gestures (pam.h "Gestures"): posing, sculpting, contouring,
// smoothing and patting as begin → update … → end (one undo step) or cancel
// (bit-exact), the changed-vertex query an app re-uploads from, the
// whole-mesh render buffer, and recording and replaying touch tracks.
import CPAMesh
import Foundation

/// What a gesture does (pam_gesture_kind).
public enum GestureKind: Int, Sendable, Codable, Equatable {
    case pose = 0, sculpt = 1, smoothRibs = 2, smooth = 3, contour = 4, pat = 5
}

/// A 3D brush's mode (pam_brush_mode).
public enum BrushMode: Int, Sendable, Codable, Equatable {
    /// `update(amount:)`: model units at the centre, > 0 a bump, < 0 a dent.
    case displace = 0
    /// `update(amount:)`: the smoothing fraction in [0, 1], along the rib loops.
    case smoothRibs = 1
    /// As smoothRibs over all neighbours, with Taubin's volume compensation.
    case smooth = 2
}

/// The gestures' options; nil takes the library's default
/// (pam_gesture_options_init).
public struct GestureOptions: Sendable, Equatable, Codable {
    /// Pose: turn the transition's rib loops against shearing.
    public var rotateRibs: Bool?
    /// Pose with an inferred pin: the pin lies this many pivot-loop radii back.
    public var inferredPinRadii: Double?
    /// Touch forms: how far (pixels) a touch may be from the vertex it picks.
    public var pickPixels: Double?
    /// Smoothing brushes: iterations computed at begin.
    public var smoothIterations: Int?
    /// Dynamic resolution at end (nil or 0: off): edges longer than
    /// `targetEdgeLength` are refined, regions with all edges shorter than
    /// `minEdgeLength` contracted, in the gesture's one undo step.
    public var targetEdgeLength: Double?
    public var minEdgeLength: Double?
    public var resolutionRounds: Int?
    /// Patting: the fraction of the way to the smoothed shape per pat.
    public var patFraction: Double?
    /// Contouring: scale along the axis only; the reach along the skeleton
    /// (0: 1.5 loop radii); the pick radius with both fingers off the model.
    public var anisotropic: Bool?
    public var contourReach: Double?
    public var contourPickPixels: Double?
    /// Mirror mode: the same gesture at the reflected place too.
    public var mirror: MirrorPlane?

    public init(rotateRibs: Bool? = nil, inferredPinRadii: Double? = nil, pickPixels: Double? = nil,
                smoothIterations: Int? = nil, targetEdgeLength: Double? = nil, minEdgeLength: Double? = nil,
                resolutionRounds: Int? = nil, patFraction: Double? = nil, anisotropic: Bool? = nil,
                contourReach: Double? = nil, contourPickPixels: Double? = nil, mirror: MirrorPlane? = nil) {
        self.rotateRibs = rotateRibs
        self.inferredPinRadii = inferredPinRadii
        self.pickPixels = pickPixels
        self.smoothIterations = smoothIterations
        self.targetEdgeLength = targetEdgeLength
        self.minEdgeLength = minEdgeLength
        self.resolutionRounds = resolutionRounds
        self.patFraction = patFraction
        self.anisotropic = anisotropic
        self.contourReach = contourReach
        self.contourPickPixels = contourPickPixels
        self.mirror = mirror
    }

    func cValue() throws -> pam_gesture_options {
        var o = pam_gesture_options()
        pam_gesture_options_init(&o)
        if let rotateRibs { o.rotate_ribs = rotateRibs ? 1 : 0 }
        if let inferredPinRadii { o.inferred_pin_radii = inferredPinRadii }
        if let pickPixels { o.pick_pixels = pickPixels }
        if let smoothIterations { o.smooth_iterations = try uint32(smoothIterations, "smoothIterations") }
        if let targetEdgeLength { o.target_edge_length = targetEdgeLength }
        if let minEdgeLength { o.min_edge_length = minEdgeLength }
        if let resolutionRounds { o.resolution_rounds = try uint32(resolutionRounds, "resolutionRounds") }
        if let patFraction { o.pat_fraction = patFraction }
        if let anisotropic { o.anisotropic = anisotropic ? 1 : 0 }
        if let contourReach { o.contour_reach = contourReach }
        if let contourPickPixels { o.contour_pick_pixels = contourPickPixels }
        if let mirror {
            o.use_mirror = 1
            o.mirror = mirror.cValue
        }
        return o
    }
}

extension MirrorPlane: Codable {
    private enum CodingKeys: String, CodingKey { case point, normal }
    public init(from decoder: Decoder) throws {
        let c = try decoder.container(keyedBy: CodingKeys.self)
        self.init(point: try c.decode(SIMD3<Double>.self, forKey: .point),
                  normal: try c.decode(SIMD3<Double>.self, forKey: .normal))
    }
    public func encode(to encoder: Encoder) throws {
        var c = encoder.container(keyedBy: CodingKeys.self)
        try c.encode(point, forKey: .point)
        try c.encode(normal, forKey: .normal)
    }
}

extension TouchSample: Codable {
    private enum CodingKeys: String, CodingKey { case x, y, time }
    public init(from decoder: Decoder) throws {
        let c = try decoder.container(keyedBy: CodingKeys.self)
        self.init(x: try c.decode(Double.self, forKey: .x), y: try c.decode(Double.self, forKey: .y),
                  time: try c.decode(Double.self, forKey: .time))
    }
    public func encode(to encoder: Encoder) throws {
        var c = encoder.container(keyedBy: CodingKeys.self)
        try c.encode(x, forKey: .x)
        try c.encode(y, forKey: .y)
        try c.encode(time, forKey: .time)
    }
}

/// A camera as plain numbers (row-major matrices), for recordings.
public struct RecordedCamera: Sendable, Equatable, Codable {
    public var view: [Double]
    public var projection: [Double]
    public var width: Double
    public var height: Double

    public init(_ camera: Camera) {
        view = camera.view.rowMajor
        projection = camera.projection.rowMajor
        width = camera.viewportWidth
        height = camera.viewportHeight
    }

    public var camera: Camera {
        Camera(view: matrix(fromRowMajor: view), projection: matrix(fromRowMajor: projection), viewportWidth: width,
               viewportHeight: height)
    }
}

func matrix(fromRowMajor m: [Double]) -> simd_double4x4 {
    let e = m.count == 16 ? m : Array(repeating: .nan, count: 16)
    return simd_double4x4(SIMD4(e[0], e[4], e[8], e[12]), SIMD4(e[1], e[5], e[9], e[13]),
                          SIMD4(e[2], e[6], e[10], e[14]), SIMD4(e[3], e[7], e[11], e[15]))
}

/// One event of a recorded modelling run (Codable, e.g. as JSON): a
/// gesture's begin with its camera and touches or ids, its updates, and its
/// end or cancel. `Gesture.replay` drives them on a mesh.
public enum GestureEvent: Sendable, Equatable, Codable {
    case beginPose(camera: RecordedCamera, pivot: TouchSample, pin: TouchSample?, fingers: [TouchSample],
                   options: GestureOptions)
    case beginPoseAt(pivot: Int, pin: Int?, options: GestureOptions)
    case beginSculpt(camera: RecordedCamera, fingers: [TouchSample], options: GestureOptions)
    case beginBrush(centre: Int, radius: Double, mode: BrushMode, options: GestureOptions)
    case beginContour(loopVertex: Int, side: SIMD3<Double>?, axis: SIMD3<Double>?, options: GestureOptions)
    case beginPat(camera: RecordedCamera, tap: TouchSample, radiusPixels: Double, options: GestureOptions)
    case updateFingers([TouchSample])
    case updateTransform([Double])
    case updateAmount(Double)
    case updatePats(Int)
    case end
    case cancel
}

extension GestureEvent {
    /// Whether the event begins a gesture.
    public var isBegin: Bool {
        switch self {
        case .beginPose, .beginPoseAt, .beginSculpt, .beginBrush, .beginContour, .beginPat: return true
        default: return false
        }
    }
}

/// Collects the events of the gestures begun with it (thread-safe).
public final class GestureRecorder: @unchecked Sendable {
    private let lock = NSLock()
    private var recorded: [GestureEvent] = []

    public init() {}

    /// The events so far, in order.
    public var events: [GestureEvent] {
        lock.lock()
        defer { lock.unlock() }
        return recorded
    }

    func append(_ event: GestureEvent) {
        lock.lock()
        recorded.append(event)
        lock.unlock()
    }
}

/// The vertices a gesture wrote after a stamp, for re-uploading only those.
public struct GestureChanges: Sendable, Equatable {
    public var ids: [Int]
    public var positions: [SIMD3<Double>]
    /// Unit normals over each vertex's faces as they are now.
    public var normals: [SIMD3<Double>]
    /// The stamp now: pass it as `since` next time.
    public var stamp: UInt64
}

/// What `Gesture.end()` committed (one undo step).
public struct GestureResult: Sendable, Equatable {
    public var kind: GestureKind?
    public var movedVertexCount: Int
    public var updateCount: Int
    /// Dynamic resolution: the vertices it added, removed, and the regions
    /// and co-regions it refined and contracted; renumbered: re-read ids.
    public var newVertices: Range<Int>
    public var removedVertexCount: Int
    public var refinedCount: Int
    public var contractedCount: Int
    public var renumbered: Bool
    public var converged: Bool
    public var mirrored: Bool

    init(_ r: pam_gesture_result) {
        kind = GestureKind(rawValue: Int(r.kind))
        movedVertexCount = Int(r.moved_vertices)
        updateCount = Int(r.updates)
        newVertices = Int(r.first_new_vertex)..<Int(r.first_new_vertex) + Int(r.new_vertices)
        removedVertexCount = Int(r.removed_vertices)
        refinedCount = Int(r.refined)
        contractedCount = Int(r.contracted)
        renumbered = r.renumbered != 0
        converged = r.converged != 0
        mirrored = r.mirrored != 0
    }
}

/// A whole mesh for drawing: triangles (3 ids each; quads split along the
/// shorter diagonal, as the glTF export), unit vertex normals, and the
/// skeleton-node colours of the glTF export's COLOR_0 (linear RGB).
public struct RenderBuffer: Sendable, Equatable {
    public var triangles: [UInt32]
    public var normals: [SIMD3<Double>]
    public var colors: [SIMD3<Double>]?
}

extension Mesh {
    /// The render buffer (positions: `positions()`).
    /// - Complexity: O(V + F).
    public func renderBuffer(colors: Bool = true) throws -> RenderBuffer {
        try withHandle { h in
            var nt = 0, nv = 0
            try check(pam_mesh_get_render_buffer(nil, 0, &nt, nil, nil, 0, &nv, h))
            var t = [UInt32](repeating: 0, count: 3 * nt)
            var n = [Double](repeating: 0, count: 3 * nv)
            var c = [Double](repeating: 0, count: colors ? 3 * nv : 0)
            if colors {
                try check(pam_mesh_get_render_buffer(&t, nt, &nt, &n, &c, nv, &nv, h))
            } else {
                try check(pam_mesh_get_render_buffer(&t, nt, &nt, &n, nil, nv, &nv, h))
            }
            return RenderBuffer(triangles: t, normals: vectors(n), colors: colors ? vectors(c) : nil)
        }
    }
}

func vectors(_ flat: [Double]) -> [SIMD3<Double>] {
    stride(from: 0, to: flat.count - flat.count % 3, by: 3).map { SIMD3(flat[$0], flat[$0 + 1], flat[$0 + 2]) }
}

/// One §6 gesture on one mesh (pam_gesture): begun by one of the static
/// functions, updated any number of times (each update rewrites the
/// affected vertices from their positions at begin, writes no undo step and
/// costs O(affected)), then `end()` (exactly one undo step) or `cancel()`
/// (bit-exact). While it is active the mesh refuses edits
/// (`.groupState`); reading works. A gesture released while active is
/// cancelled. Every call holds the mesh's lock.
public final class Gesture: @unchecked Sendable {
    private enum Form { case touches, transform, amount, pats }
    private let handle: OpaquePointer
    private let form: Form
    private let recorder: GestureRecorder?
    /// The mesh the gesture works on.
    public let mesh: Mesh

    private init(handle: OpaquePointer, mesh: Mesh, form: Form, recorder: GestureRecorder?) {
        self.handle = handle
        self.mesh = mesh
        self.form = form
        self.recorder = recorder
    }

    deinit {
        mesh.withHandle { _ in pam_gesture_destroy(handle) }
    }

    private static func begin(_ mesh: Mesh, _ form: Form, _ recorder: GestureRecorder?, _ event: GestureEvent,
                              _ call: (UnsafeMutablePointer<OpaquePointer?>, OpaquePointer) -> pam_status) throws
        -> Gesture {
        let h: OpaquePointer = try mesh.withHandle { m in
            var out: OpaquePointer?
            try check(call(&out, m))
            guard let out else { throw PAMError(status: .internalError, message: "no gesture returned") }
            return out
        }
        recorder?.append(event)
        return Gesture(handle: h, mesh: mesh, form: form, recorder: recorder)
    }

    private static func cFingers(_ fingers: [TouchSample]) throws -> [pam_touch] {
        guard fingers.count == 2 else {
            throw PAMError(status: .invalidArgument, message: "fingers: two samples are needed, got \(fingers.count)")
        }
        return cTouches(fingers)
    }

    /// §6 two-finger posing: the pivot (and the long-press pin; nil:
    /// inferred) are picked under the touches; `fingers` are the two
    /// fingers' first samples. Updates take the fingers now: twist rotates,
    /// spread scales, pan moves.
    public static func pose(on mesh: Mesh, camera: Camera, pivot: TouchSample, fingers: [TouchSample],
                            pin: TouchSample? = nil, options: GestureOptions = GestureOptions(),
                            recordingInto recorder: GestureRecorder? = nil) throws -> Gesture {
        var c = camera.cValue, o = try options.cValue()
        var q = pam_touch(x: pivot.x, y: pivot.y, t: pivot.time)
        var p = pam_touch(x: pin?.x ?? 0, y: pin?.y ?? 0, t: pin?.time ?? 0)
        let f = try cFingers(fingers)
        let event = GestureEvent.beginPose(camera: RecordedCamera(camera), pivot: pivot, pin: pin, fingers: fingers,
                                           options: options)
        return try begin(mesh, .touches, recorder, event) { out, m in
            pin != nil ? pam_gesture_begin_pose(out, m, &c, &p, &q, f, &o)
                : pam_gesture_begin_pose(out, m, &c, nil, &q, f, &o)
        }
    }

    /// §6 posing, 3D form: pin and pivot vertex ids on different rib loops
    /// (pin nil: inferred). Updates take a 4x4 matrix about the pivot loop's
    /// centre.
    public static func pose(on mesh: Mesh, pivot: Int, pin: Int? = nil, options: GestureOptions = GestureOptions(),
                            recordingInto recorder: GestureRecorder? = nil) throws -> Gesture {
        let q = try cid(pivot, "pivot")
        let p = try pin.map { try cid($0, "pin") } ?? UInt32.max  // PAM_GESTURE_INFERRED_PIN
        var o = try options.cValue()
        return try begin(mesh, .transform, recorder, .beginPoseAt(pivot: pivot, pin: pin, options: options)) { out, m in
            pam_gesture_begin_pose_at(out, m, p, q, &o)
        }
    }

    /// §6 two-finger sculpting, chosen by what the fingers touch: both on
    /// the model a bump (gather) or dent (spread); both beside it a contour
    /// of the rib loops there; one on, one off a one-sided contour (`kind`
    /// says which).
    public static func sculpt(on mesh: Mesh, camera: Camera, fingers: [TouchSample],
                              options: GestureOptions = GestureOptions(),
                              recordingInto recorder: GestureRecorder? = nil) throws -> Gesture {
        var c = camera.cValue, o = try options.cValue()
        let f = try cFingers(fingers)
        let event = GestureEvent.beginSculpt(camera: RecordedCamera(camera), fingers: fingers, options: options)
        return try begin(mesh, .touches, recorder, event) { out, m in pam_gesture_begin_sculpt(out, m, &c, f, &o) }
    }

    /// A brush at vertex `centre` reaching `radius` (model units); updates
    /// take the amount (see `BrushMode`).
    public static func brush(on mesh: Mesh, centre: Int, radius: Double, mode: BrushMode = .displace,
                             options: GestureOptions = GestureOptions(),
                             recordingInto recorder: GestureRecorder? = nil) throws -> Gesture {
        let v = try cid(centre, "centre")
        var o = try options.cValue()
        let event = GestureEvent.beginBrush(centre: centre, radius: radius, mode: mode, options: options)
        return try begin(mesh, .amount, recorder, event) { out, m in
            pam_gesture_begin_brush_at(out, m, v, radius, Int32(mode.rawValue), &o)
        }
    }

    /// §6 contouring, 3D form: the rib loop of `loopVertex` and those within
    /// the reach scaled about their centres by `update(amount:)` (the scale
    /// at the centre loop); `side` (nil: both sides) moves only that side,
    /// `axis` is the anisotropic direction.
    public static func contour(on mesh: Mesh, loopVertex: Int, side: SIMD3<Double>? = nil, axis: SIMD3<Double>? = nil,
                               options: GestureOptions = GestureOptions(),
                               recordingInto recorder: GestureRecorder? = nil) throws -> Gesture {
        let v = try cid(loopVertex, "loopVertex")
        var o = try options.cValue()
        let s = side.map { [$0.x, $0.y, $0.z] }, a = axis.map { [$0.x, $0.y, $0.z] }
        let event = GestureEvent.beginContour(loopVertex: loopVertex, side: side, axis: axis, options: options)
        return try begin(mesh, .amount, recorder, event) { out, m in
            switch (s, a) {
            case let (s?, a?): return pam_gesture_begin_contour_at(out, m, v, s, a, &o)
            case let (s?, nil): return pam_gesture_begin_contour_at(out, m, v, s, nil, &o)
            case let (nil, a?): return pam_gesture_begin_contour_at(out, m, v, nil, a, &o)
            case (nil, nil): return pam_gesture_begin_contour_at(out, m, v, nil, nil, &o)
            }
        }
    }

    /// §6 patting: the spot under `tap`, reaching `radiusPixels` on screen;
    /// `update(pats:)` after n pats smooths it 1 − (1 − patFraction)^n of
    /// the way.
    public static func pat(on mesh: Mesh, camera: Camera, tap: TouchSample, radiusPixels: Double,
                           options: GestureOptions = GestureOptions(),
                           recordingInto recorder: GestureRecorder? = nil) throws -> Gesture {
        var c = camera.cValue, o = try options.cValue()
        var t = pam_touch(x: tap.x, y: tap.y, t: tap.time)
        let event = GestureEvent.beginPat(camera: RecordedCamera(camera), tap: tap, radiusPixels: radiusPixels,
                                          options: options)
        return try begin(mesh, .pats, recorder, event) { out, m in
            pam_gesture_begin_pat(out, m, &c, &t, radiusPixels, &o)
        }
    }

    /// Touch forms: the two fingers now. O(affected), no allocation in the library.
    public func update(fingers: [TouchSample]) throws {
        let f = try Gesture.cFingers(fingers)
        try mesh.withHandle { _ in try check(pam_gesture_update_touches(handle, f)) }
        recorder?.append(.updateFingers(fingers))
    }

    /// Pose, 3D form: an affine transform about the pivot loop's centre.
    public func update(transform: simd_double4x4) throws {
        let m = transform.rowMajor
        try mesh.withHandle { _ in try check(pam_gesture_update_transform(handle, m)) }
        recorder?.append(.updateTransform(m))
    }

    /// Brushes and contours, 3D form: the amount or scale.
    public func update(amount: Double) throws {
        try mesh.withHandle { _ in try check(pam_gesture_update_amount(handle, amount)) }
        recorder?.append(.updateAmount(amount))
    }

    /// Patting: the pats so far.
    public func update(pats: Int) throws {
        let n = try uint32(pats, "pats")
        try mesh.withHandle { _ in try check(pam_gesture_update_pats(handle, n)) }
        recorder?.append(.updatePats(pats))
    }

    private func kindAndActive() throws -> (Int32, Bool) {
        try mesh.withHandle { _ in
            var kind: Int32 = 0, active: Int32 = 0
            try check(pam_gesture_get_kind(&kind, &active, handle))
            return (kind, active != 0)
        }
    }

    public var kind: GestureKind? { (try? kindAndActive()).flatMap { GestureKind(rawValue: Int($0.0)) } }
    public var isActive: Bool { (try? kindAndActive())?.1 ?? false }

    /// Grows with every update and with cancel.
    public var stamp: UInt64 {
        mesh.withHandle { _ in
            var s: UInt64 = 0
            _ = pam_gesture_get_stamp(&s, handle)
            return s
        }
    }

    /// The vertices written after stamp `since` (0: since begin), with their
    /// positions and normals. O(changed).
    public func changes(since: UInt64 = 0) throws -> GestureChanges {
        try mesh.withHandle { _ in
            var n = 0, stamp: UInt64 = 0
            try check(pam_gesture_get_changed(nil, nil, nil, 0, &n, &stamp, handle, since))
            var ids = [UInt32](repeating: 0, count: n)
            var p = [Double](repeating: 0, count: 3 * n), nn = [Double](repeating: 0, count: 3 * n)
            try check(pam_gesture_get_changed(&ids, &p, &nn, n, &n, &stamp, handle, since))
            return GestureChanges(ids: ints(ids), positions: vectors(p), normals: vectors(nn), stamp: stamp)
        }
    }

    /// Commits the gesture as one undo step.
    @discardableResult
    public func end() throws -> GestureResult {
        let r: pam_gesture_result = try mesh.withHandle { _ in
            var r = pam_gesture_result()
            r.struct_size = MemoryLayout<pam_gesture_result>.size
            try check(pam_gesture_end(&r, handle))
            return r
        }
        recorder?.append(.end)
        return GestureResult(r)
    }

    /// Restores the positions at begin bit for bit (no undo step).
    public func cancel() throws {
        let wasActive = isActive
        try mesh.withHandle { _ in try check(pam_gesture_cancel(handle)) }
        if wasActive { recorder?.append(.cancel) }
    }

    /// Drives recorded events on `mesh` in order and returns the results of
    /// the ends. A gesture still active at the end is cancelled. Throws
    /// `.invalidArgument` for an event out of order (an update without a
    /// gesture, a begin during one) and the library's error for a refused
    /// call.
    @discardableResult
    public static func replay(_ events: [GestureEvent], on mesh: Mesh) throws -> [GestureResult] {
        var results: [GestureResult] = []
        var current: Gesture?
        defer { if let current, current.isActive { try? current.cancel() } }
        for (i, event) in events.enumerated() {
            func active() throws -> Gesture {
                guard let g = current, g.isActive else {
                    throw PAMError(status: .invalidArgument, message: "event \(i): no active gesture")
                }
                return g
            }
            if event.isBegin, current?.isActive == true {
                throw PAMError(status: .invalidArgument, message: "event \(i): a gesture begins while another is active")
            }
            switch event {
            case let .beginPose(camera, pivot, pin, fingers, options):
                current = try pose(on: mesh, camera: camera.camera, pivot: pivot, fingers: fingers, pin: pin,
                                   options: options)
            case let .beginPoseAt(pivot, pin, options):
                current = try pose(on: mesh, pivot: pivot, pin: pin, options: options)
            case let .beginSculpt(camera, fingers, options):
                current = try sculpt(on: mesh, camera: camera.camera, fingers: fingers, options: options)
            case let .beginBrush(centre, radius, mode, options):
                current = try brush(on: mesh, centre: centre, radius: radius, mode: mode, options: options)
            case let .beginContour(loopVertex, side, axis, options):
                current = try contour(on: mesh, loopVertex: loopVertex, side: side, axis: axis, options: options)
            case let .beginPat(camera, tap, radiusPixels, options):
                current = try pat(on: mesh, camera: camera.camera, tap: tap, radiusPixels: radiusPixels,
                                  options: options)
            case let .updateFingers(fingers): try active().update(fingers: fingers)
            case let .updateTransform(m):
                guard m.count == 16 else {
                    throw PAMError(status: .invalidArgument, message: "event \(i): a transform needs 16 numbers")
                }
                try active().update(transform: matrix(fromRowMajor: m))
            case let .updateAmount(a): try active().update(amount: a)
            case let .updatePats(n): try active().update(pats: n)
            case .end: results.append(try active().end())
            case .cancel: try active().cancel()
            }
        }
        return results
    }
}
