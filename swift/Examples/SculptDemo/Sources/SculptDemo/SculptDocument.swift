// The app's document: main-actor state holding the mesh, its rig and the
// replay's tally. Edits run here, as a touch handler's would.
import PAMesh

@MainActor
final class SculptDocument {
    let mesh: Mesh
    /// The rig of the current rest shape; rebuilt after any edit.
    private var rig: Rig?
    private var rigEditCount = -1
    private(set) var editCount = 0
    private(set) var log = [String]()
    private(set) var refused = 0

    init(mesh: Mesh) {
        self.mesh = mesh
    }

    func note(_ line: String) {
        log.append(line)
        print(line)
    }

    /// Replays one stroke through the tool it was recorded with.
    func replay(_ stroke: Stroke, index: Int, camera sessionCamera: CameraRecord) throws {
        let camera = try Camera(stroke.camera ?? sessionCamera)
        let label = "stroke \(index) \(stroke.tool.rawValue)"
        switch stroke.tool {
        case .undo:
            try mesh.undo()
            editCount += 1
            note("\(label): undone (\(try mesh.journalInfo))")
            return
        case .redo:
            try mesh.redo()
            editCount += 1
            note("\(label): redone (\(try mesh.journalInfo))")
            return
        default:
            break
        }
        let down = stroke.touches[0]
        guard let vertex = pickVertex(try mesh.positions(), along: camera.ray(through: down)) else {
            note("\(label): the touch hit nothing")
            return
        }
        let faces = try mesh.faces()
        guard let face = face(containing: vertex, in: faces) else {
            throw DemoError("\(label): vertex \(vertex) is in no face")
        }
        do {
            switch stroke.tool {
            case .refineRegion:
                let loop = try mesh.refineRegion(containing: face, at: stroke.parameter ?? 0.5)
                note("\(label) at vertex \(vertex), face \(face): a new rib loop of \(loop.count) vertices")
            case .refineCoregion:
                let ribs = try mesh.refineCoregion(containing: face, at: stroke.parameter ?? 0.5)
                note("\(label) at vertex \(vertex), face \(face): \(ribs.count) ribs split")
            case .contractRegion:
                try mesh.contractRegion(containing: face)
                note("\(label) at vertex \(vertex), face \(face): contracted")
            case .contractCoregion:
                try mesh.contractCoregion(containing: face)
                note("\(label) at vertex \(vertex), face \(face): contracted")
            case .pose:
                try pose(stroke, vertex: vertex, camera: camera, label: label)
            case .undo, .redo:
                break
            }
            editCount += 1
        } catch let error as PAMError {
            // A refused edit changes nothing; the app tells the user and goes on.
            refused += 1
            note("\(label) at vertex \(vertex), face \(face): refused, \(error.status): \(error.message)")
        }
    }

    private func currentRig() throws -> Rig {
        if let rig, rigEditCount == editCount { return rig }
        let made = try Rig(for: mesh)
        rig = made
        rigEditCount = editCount
        return made
    }

    /// A pose gesture: begin at finger down, update per sample, end (one
    /// undo step) or cancel (nothing).
    private func pose(_ stroke: Stroke, vertex: Int, camera: Camera, label: String) throws {
        let rig = try currentRig()
        var gesture = try PoseGesture(mesh: mesh, rig: rig, vertex: vertex, camera: camera, touch: stroke.touches[0])
        for touch in stroke.touches.dropFirst() {
            try gesture.update(touch)
        }
        let before = try mesh.positions()
        if stroke.cancelled == true {
            gesture.cancel()
            note("\(label): joint \(gesture.joint) of \(rig.jointCount), cancelled after "
                 + "\(stroke.touches.count) samples")
            return
        }
        try gesture.end()
        let moved = zip(before, try mesh.positions()).filter { $0 != $1 }.count
        note("\(label): joint \(gesture.joint) of \(rig.jointCount) turned, \(moved) vertices moved")
    }
}
