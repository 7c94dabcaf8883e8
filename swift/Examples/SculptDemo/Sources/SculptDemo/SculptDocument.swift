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
        case .branch, .deleteBranch:
            try branchTool(stroke, record: stroke.camera ?? sessionCamera, label: label)
            return
        default:
            break
        }
        let down = stroke.touches[0]
        // The library's picking: the visible vertex nearest the touch.
        guard let vertex = try mesh.pickVertex(at: [down.x, down.y], camera: libraryCamera(stroke.camera ?? sessionCamera),
                                               within: 120) else {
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
            case .undo, .redo, .branch, .deleteBranch:
                break
            }
            editCount += 1
        } catch let error as PAMError {
            // A refused edit changes nothing; the app tells the user and goes on.
            refused += 1
            note("\(label) at vertex \(vertex), face \(face): refused, \(error.status): \(error.message)")
        }
    }

    /// The session's camera as the library takes it.
    private func libraryCamera(_ record: CameraRecord) -> PAMesh.Camera {
        PAMesh.Camera(view: matrix(rows: record.view), projection: matrix(rows: record.projection),
                      viewportWidth: record.viewport[0], viewportHeight: record.viewport[1])
    }

    /// The §6 branch tools: a one-finger stroke grows a branch from the
    /// touched vertex (or extends the touched pole); a delete pins the first
    /// touch and takes the side the rest of the swipe crosses.
    private func branchTool(_ stroke: Stroke, record: CameraRecord, label: String) throws {
        let camera = libraryCamera(record)
        let mirror = stroke.mirrorNormal.map { MirrorPlane(normal: [$0[0], $0[1], $0[2]]) }
        let samples = stroke.touches.map { PAMesh.TouchSample(x: $0.x, y: $0.y, time: $0.t) }
        do {
            if stroke.tool == .branch {
                let made = try mesh.createBranch(fromStroke: samples, camera: camera, mirror: mirror)
                note("\(label): \(made.extended ? "extended a pole" : "a new branch"), "
                     + "\(made.newVertices.count) vertices, \(made.poles.count) pole(s)\(made.mirrored ? ", mirrored" : "")")
            } else {
                let removed = try mesh.deleteBranch(pin: samples[0], swipe: Array(samples.dropFirst()), camera: camera,
                                                    mirror: mirror)
                note("\(label): \(removed.removedVertexCount) vertices removed, the hole "
                     + (removed.poles.isEmpty ? "stitched" : "capped"))
            }
            editCount += 1
        } catch let error as PAMError {
            refused += 1
            note("\(label): refused, \(error.status): \(error.message)")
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
