// The recorded modelling run the demo replays: the model to start from, the
// camera, and strokes of touch samples, each for one tool. JSON, decoded
// with Codable; an unknown tool or a malformed camera is refused on load
// with a message naming it.
import Foundation
import PAMesh

/// A recorded session.
struct Recording: Codable, Sendable {
    /// Where the model comes from.
    var model: ModelSource
    /// The camera of the session (a stroke may bring its own).
    var camera: CameraRecord
    var strokes: [Stroke]

    static func load(from url: URL) throws -> Recording {
        let data = try Data(contentsOf: url)
        let recording = try JSONDecoder().decode(Recording.self, from: data)
        try recording.camera.check("camera")
        for (i, stroke) in recording.strokes.enumerated() {
            try stroke.camera?.check("stroke \(i) camera")
            if stroke.tool.needsTouches && stroke.touches.isEmpty {
                throw DemoError("stroke \(i) (\(stroke.tool.rawValue)) has no touch samples")
            }
        }
        return recording
    }
}

/// The model a session starts from: the built-in creature or a triangle
/// mesh file (relative to the recording) converted to a PAM.
struct ModelSource: Codable, Sendable {
    struct Example: Codable, Sendable {
        var legs: Int
        var resolution: Int
    }
    var example: Example?
    var file: String?
    /// Conversion slices (nil: the library's default).
    var slices: Int?
}

/// The camera as an app has it: view and projection matrices (16 numbers
/// each, row after row, mapping column vectors) and the viewport in pixels.
struct CameraRecord: Codable, Sendable {
    var view: [Double]
    var projection: [Double]
    var viewport: [Double]

    func check(_ what: String) throws {
        guard view.count == 16, projection.count == 16 else {
            throw DemoError("\(what): view and projection need 16 numbers each")
        }
        guard viewport.count == 2, viewport.allSatisfy({ $0 > 0 }) else {
            throw DemoError("\(what): viewport needs a positive width and height")
        }
    }
}

/// One touch sample: a point in the viewport (pixels, y down) at a time (s).
struct TouchSample: Codable, Sendable {
    var x: Double
    var y: Double
    var t: Double
}

/// The tools the demo maps strokes to: the §3.1 operations at the touched
/// place, posing through the rig, the §6 branch tools (a branch from a
/// one-finger stroke; a delete at a pin with a swipe across the branch) and
/// the journal.
enum Tool: String, Codable, Sendable {
    case refineRegion, refineCoregion, contractRegion, contractCoregion
    case pose
    case branch, deleteBranch
    case undo, redo

    var needsTouches: Bool { self != .undo && self != .redo }
}

/// A stroke: the touch samples from finger down to finger up.
struct Stroke: Codable, Sendable {
    var tool: Tool
    var touches: [TouchSample]
    /// refine*: where the new loop or spine goes, in (0, 1) (nil: 0.5).
    var parameter: Double?
    /// pose: true when the gesture was cancelled (a second finger, say).
    var cancelled: Bool?
    /// branch, deleteBranch: the normal of a mirror plane through the
    /// origin (mirror mode: the tool acts at the reflected place too).
    var mirrorNormal: [Double]?
    var camera: CameraRecord?
}

/// A failure of the demo itself (bad recording, a check that failed).
struct DemoError: Error, CustomStringConvertible {
    var description: String
    init(_ description: String) { self.description = description }
}
