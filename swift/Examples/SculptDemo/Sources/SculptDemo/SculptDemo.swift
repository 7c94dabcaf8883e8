// SculptDemo: loads or converts a model on a background task with progress,
// replays a recorded modelling run through the tools on the main actor,
// checks that undoing everything and redoing it is exact, and writes glTF.
//
//   SculptDemo RECORDING.json OUTPUT.glb [--model MESH.obj|.ply|.off]
//
// Exits 0 when the replay ran and every check held.
import Foundation
import PAMesh

@main
struct SculptDemo {
    static func main() async {
        do {
            try await run(Array(CommandLine.arguments.dropFirst()))
        } catch {
            FileHandle.standardError.write(Data("SculptDemo: \(error)\n".utf8))
            exit(1)
        }
    }

    static func run(_ arguments: [String]) async throws {
        var positional = [String]()
        var modelPath: String?
        var i = 0
        while i < arguments.count {
            if arguments[i] == "--model", i + 1 < arguments.count {
                modelPath = arguments[i + 1]
                i += 2
            } else {
                positional.append(arguments[i])
                i += 1
            }
        }
        guard positional.count == 2 else {
            throw DemoError("usage: SculptDemo RECORDING.json OUTPUT.glb [--model MESH]")
        }
        let recordingURL = URL(fileURLWithPath: positional[0])
        let output = URL(fileURLWithPath: positional[1])
        let recording = try Recording.load(from: recordingURL)
        print("PAMesh \(Mesh.libraryVersion); \(recording.strokes.count) strokes to replay")

        // Load or convert off the main actor, reporting progress.
        let source = try modelSource(recording.model, override: modelPath, relativeTo: recordingURL)
        let options = ConvertOptions(slices: recording.model.slices ?? ConvertOptions().slices)
        let conversion = Task.detached(priority: .userInitiated) { () async throws -> Mesh in
            let printer = ProgressPrinter()
            switch source {
            case let .example(legs, resolution):
                let creature = try Mesh.exampleCreature(legs: legs, resolution: resolution)
                let (mesh, report) = try await Mesh.convert(positions: creature.positions,
                                                            triangles: creature.triangles,
                                                            options: options, progress: printer.report)
                print("converted the example creature: \(report)")
                return mesh
            case let .file(url):
                let (mesh, report) = try await Mesh.convert(contentsOf: url, options: options,
                                                            progress: printer.report)
                print("converted \(url.lastPathComponent): \(report)")
                return mesh
            }
        }
        let mesh = try await conversion.value

        // The document lives on the main actor; the strokes are replayed there.
        try await MainActor.run {
            let document = SculptDocument(mesh: mesh)
            try replay(recording, into: document)
        }
        try mesh.exportGLTF(to: output, rig: try? Rig(for: mesh))
        let size = try FileManager.default.attributesOfItem(atPath: output.path)[.size] as? Int ?? 0
        print("wrote \(output.lastPathComponent) (\(size) bytes): \(try mesh.counts)")
    }

    @MainActor
    static func replay(_ recording: Recording, into document: SculptDocument) throws {
        let mesh = document.mesh
        let start = try Snapshot(mesh)
        for (index, stroke) in recording.strokes.enumerated() {
            try document.replay(stroke, index: index, camera: recording.camera)
        }
        if let problem = try mesh.validate() {
            throw DemoError("the replayed model is not a valid PAM: \(problem)")
        }
        let end = try Snapshot(mesh)
        // Undo every step, then redo them all: both ends must be exact.
        let steps = try mesh.journalInfo.undoSteps
        for _ in 0..<steps { try mesh.undo() }
        guard try Snapshot(mesh) == start else { throw DemoError("undoing all \(steps) steps is not exact") }
        for _ in 0..<steps { try mesh.redo() }
        guard try Snapshot(mesh) == end else { throw DemoError("redoing all \(steps) steps is not exact") }
        print("replayed \(recording.strokes.count) strokes: \(document.refused) refused, \(steps) undo steps; "
              + "undo all and redo all exact")
    }

    enum Source: Sendable {
        case example(legs: Int, resolution: Int)
        case file(URL)
    }

    static func modelSource(_ model: ModelSource, override: String?, relativeTo recording: URL) throws -> Source {
        if let override { return .file(URL(fileURLWithPath: override)) }
        if let file = model.file {
            return .file(URL(fileURLWithPath: file, relativeTo: recording.deletingLastPathComponent()))
        }
        if let example = model.example { return .example(legs: example.legs, resolution: example.resolution) }
        throw DemoError("the recording's model names neither an example nor a file")
    }
}

/// Positions (bit for bit) and faces: what undo and redo must restore.
struct Snapshot: Equatable {
    var bits: [UInt64]
    var faces: [[Int]]
    init(_ mesh: Mesh) throws {
        bits = try mesh.positions().flatMap { [$0.x.bitPattern, $0.y.bitPattern, $0.z.bitPattern] }
        faces = try mesh.faces()
    }
}

/// Prints a line when a stage starts and at every quarter of it. The
/// handler runs on the converting task, so its state is behind a lock.
final class ProgressPrinter: @unchecked Sendable {
    private let lock = NSLock()
    private var last: (stage: ConvertStage?, quarter: Int)?

    var report: ProgressHandler {
        { [self] update in
            lock.lock()
            defer { lock.unlock() }
            let quarter = Int(update.fraction * 4)
            if let last, last.stage == update.stage, last.quarter == quarter { return }
            last = (update.stage, quarter)
            print("  progress: \(update)")
        }
    }
}
