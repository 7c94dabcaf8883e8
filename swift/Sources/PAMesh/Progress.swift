// Progress of the long calls (conversion, field, refit, subdivision) and
// their cancellation through Swift's Task cancellation.
import CPAMesh

/// One progress report of a long call: the conversion stage (nil for the
/// single-stage calls, refit and subdivision) and the fraction done in [0, 1].
public struct ProgressUpdate: Sendable, Hashable, CustomStringConvertible {
    public var stage: ConvertStage?
    public var fraction: Double

    public init(stage: ConvertStage?, fraction: Double) {
        self.stage = stage
        self.fraction = fraction
    }

    public var description: String {
        let percent = (fraction * 100).rounded()
        if let stage { return "\(stage) \(percent)%" }
        return "\(percent)%"
    }
}

/// Receives progress on the thread doing the work, in order, at least every
/// 20 ms or so of work. It must return quickly; to update a UI, hop to the
/// main actor or feed an `AsyncStream` (see README.md). It must not call the
/// mesh being worked on: that call would re-enter the library in the middle
/// of the long one (the mesh's lock is recursive, so it would not wait).
public typealias ProgressHandler = @Sendable (ProgressUpdate) -> Void

/// What the C callbacks' `user` pointer points to during one long call. It
/// lives on the calling task's stack frame (withExtendedLifetime) and is only
/// touched on that task's thread, inside the C call.
private final class ProgressContext {
    let handler: ProgressHandler?
    init(_ handler: ProgressHandler?) { self.handler = handler }

    /// Reports, then asks the library to stop (nonzero) when the task that
    /// runs the call has been cancelled. The callback runs synchronously on
    /// the calling task's thread, so `Task.isCancelled` is that task's flag.
    func report(_ update: ProgressUpdate) -> Int32 {
        handler?(update)
        return Task.isCancelled ? 1 : 0
    }
}

/// pam_progress_fn (conversion, field). A stage newer than this package is
/// reported without a stage.
private let stageTrampoline: pam_progress_fn = { stage, fraction, user in
    guard let user else { return 0 }
    let context = Unmanaged<ProgressContext>.fromOpaque(user).takeUnretainedValue()
    return context.report(ProgressUpdate(stage: ConvertStage(rawValue: Int(stage.rawValue)), fraction: fraction))
}

/// pam_fraction_fn (refit, subdivision).
private let fractionTrampoline: pam_fraction_fn = { fraction, user in
    guard let user else { return 0 }
    let context = Unmanaged<ProgressContext>.fromOpaque(user).takeUnretainedValue()
    return context.report(ProgressUpdate(stage: nil, fraction: fraction))
}

/// The C callback pair of one long call.
struct ProgressHook<Callback> {
    var callback: Callback
    var user: UnsafeMutableRawPointer
}

/// Runs a long C call on the current task: `body` gets the callback and its
/// `user` pointer to put into the call's options. Task cancellation stops
/// the call through that callback (the library then changes and creates
/// nothing) and surfaces as `CancellationError`; a task cancelled before
/// the call starts does not start it.
func cancellable<R>(_ handler: ProgressHandler?, stages: Bool,
                    _ body: (ProgressHook<pam_progress_fn>?, ProgressHook<pam_fraction_fn>?) throws -> R)
    throws -> R {
    try Task.checkCancellation()
    let context = ProgressContext(handler)
    return try withExtendedLifetime(context) {
        let user = Unmanaged.passUnretained(context).toOpaque()
        do {
            if stages {
                return try body(ProgressHook(callback: stageTrampoline, user: user), nil)
            }
            return try body(nil, ProgressHook(callback: fractionTrampoline, user: user))
        } catch let error as PAMError where error.status == .cancelled && Task.isCancelled {
            throw CancellationError()
        }
    }
}
