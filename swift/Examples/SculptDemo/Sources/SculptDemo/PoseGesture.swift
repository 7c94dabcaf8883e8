// Posing as an app does it (§5, §6): a gesture with begin / update / end /
// cancel. begin picks the joint and keeps the rig; update poses the rest
// positions through the rig (the preview an app draws, nothing written);
// end writes the posed positions as one undo step; cancel writes nothing.
import Foundation
import PAMesh

struct PoseGesture {
    let mesh: Mesh
    let rig: Rig
    let joint: Int
    /// The rotation axis: the camera's view direction.
    let axis: SIMD3<Double>
    let start: TouchSample
    /// Radians per pixel of horizontal drag.
    let radiansPerPixel: Double
    private(set) var preview: [SIMD3<Double>]

    /// Picks the joint weighted most at the touched vertex (its parent when
    /// that is the root, which has nothing to turn against).
    init(mesh: Mesh, rig: Rig, vertex: Int, camera: Camera, touch: TouchSample) throws {
        let weights = try rig.weights()
        var joint = weights[vertex].joints[0]
        let parents = try rig.parents()
        if parents[joint] == nil, let child = parents.firstIndex(where: { $0 == joint }) { joint = child }
        self.mesh = mesh
        self.rig = rig
        self.joint = joint
        axis = camera.viewDirection
        start = touch
        radiansPerPixel = Double.pi / camera.viewport.x
        preview = try mesh.positions()
    }

    /// The rotations for a drag to `touch`: the joint turned about the axis.
    func rotations(at touch: TouchSample) -> [SIMD4<Double>] {
        let angle = (touch.x - start.x) * radiansPerPixel
        var q = rig.identityRotations
        let s = sin(angle / 2)
        q[joint] = SIMD4(cos(angle / 2), axis.x * s, axis.y * s, axis.z * s)
        return q
    }

    /// Per frame: the posed positions (the mesh is not touched).
    mutating func update(_ touch: TouchSample) throws {
        preview = try rig.positions(posedBy: rotations(at: touch))
    }

    /// Finger up: one journal step with the posed positions.
    func end() throws {
        try mesh.setPositions(preview)
    }

    /// Cancelled: nothing was written, so nothing to restore.
    func cancel() {}
}
