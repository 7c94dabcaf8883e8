// How the Swift classes reach their C handles: one recursive lock per handle
// serialises every call, which is what makes Mesh and Rig Sendable.
import Foundation

/// Owns the serialisation of one C handle. The C ABI allows one thread per
/// handle at a time; every call through `withHandle` holds this lock, so a
/// `Mesh` or `Rig` may be shared between tasks and threads (calls on one
/// object run one after another; distinct objects run in parallel).
///
/// The lock is recursive so that a body may call other methods of the same
/// object (e.g. `group` calling `beginGroup`).
final class HandleLock: @unchecked Sendable {
    private let lock = NSRecursiveLock()

    /// Runs `body` while holding the lock.
    func run<R>(_ body: () throws -> R) rethrows -> R {
        lock.lock()
        defer { lock.unlock() }
        return try body()
    }
}

/// Holds the locks of two objects in a fixed order (by address), so two
/// threads locking the same pair in opposite roles cannot deadlock; the same
/// object twice is locked once.
func withBothLocked<R>(_ a: HandleLock, _ b: HandleLock, _ body: () throws -> R) rethrows -> R {
    if a === b { return try a.run(body) }
    let (first, second) = ObjectIdentifier(a) < ObjectIdentifier(b) ? (a, b) : (b, a)
    return try first.run { try second.run(body) }
}

/// A count under a lock (the live `Mesh` handles, for the tests' leak checks).
final class InstanceCounter: @unchecked Sendable {
    private let lock = NSLock()
    private var count = 0

    func add(_ delta: Int) {
        lock.lock()
        count += delta
        lock.unlock()
    }

    var value: Int {
        lock.lock()
        defer { lock.unlock() }
        return count
    }
}
