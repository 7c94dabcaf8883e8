// Shared helpers: a seeded RNG, exact comparisons, temporary files.
import Foundation
import XCTest
@testable import PAMesh

/// SplitMix64 (Steele, Lea, Flood 2014): a tiny deterministic generator, so
/// every run of the tests makes the same edits on every platform.
struct SplitMix64: RandomNumberGenerator {
    private var state: UInt64
    init(seed: UInt64) { state = seed }
    mutating func next() -> UInt64 {
        state &+= 0x9E37_79B9_7F4A_7C15
        var z = state
        z = (z ^ (z >> 30)) &* 0xBF58_476D_1CE4_E5B9
        z = (z ^ (z >> 27)) &* 0x94D0_49BB_1331_11EB
        return z ^ (z >> 31)
    }
    /// Uniform in [lo, hi), from the top 53 bits.
    mutating func uniform(_ lo: Double, _ hi: Double) -> Double {
        lo + (hi - lo) * Double(next() >> 11) / Double(1 << 53)
    }
    /// Uniform in 0..<n.
    mutating func below(_ n: Int) -> Int { Int(next() % UInt64(n)) }
    mutating func point(_ extent: Double) -> SIMD3<Double> {
        SIMD3(uniform(-extent, extent), uniform(-extent, extent), uniform(-extent, extent))
    }
}

/// The exact bits of every coordinate: == on Double would call 0.0 and -0.0
/// equal, and the journal promises bit-identical state.
func bits(_ points: [SIMD3<Double>]) -> [UInt64] {
    points.flatMap { [$0.x.bitPattern, $0.y.bitPattern, $0.z.bitPattern] }
}

/// Everything an edit or its undo could touch, compared exactly.
struct MeshState: Equatable {
    var positionBits: [UInt64]
    var faces: [[Int]]
    var edges: [Edge]
    var edgeKinds: [EdgeKind]
    init(_ mesh: Mesh) throws {
        positionBits = bits(try mesh.positions())
        faces = try mesh.faces()
        edges = try mesh.edges()
        edgeKinds = try mesh.edgeKinds()
    }
}

/// Asserts that `body` throws a PAMError and returns it for further checks.
@discardableResult
func assertPAMError<T>(_ body: @autoclosure () throws -> T, file: StaticString = #filePath, line: UInt = #line)
    -> PAMError? {
    do {
        _ = try body()
        XCTFail("expected a PAMError, nothing was thrown", file: file, line: line)
    } catch let error as PAMError {
        return error
    } catch {
        XCTFail("expected a PAMError, got \(error)", file: file, line: line)
    }
    return nil
}

/// `assertPAMError` for an async call.
@discardableResult
func assertPAMErrorAsync<T>(_ body: @autoclosure () async throws -> T, file: StaticString = #filePath,
                            line: UInt = #line) async -> PAMError? {
    do {
        _ = try await body()
        XCTFail("expected a PAMError, nothing was thrown", file: file, line: line)
    } catch let error as PAMError {
        return error
    } catch {
        XCTFail("expected a PAMError, got \(error)", file: file, line: line)
    }
    return nil
}

/// The matrix whose rows are `entries` (16 numbers, row after row), the
/// layout of pam.h's `matrix[16]`.
func rowMajor(_ entries: [Double]) -> simd_double4x4 {
    precondition(entries.count == 16)
    let column = { (c: Int) in SIMD4(entries[c], entries[4 + c], entries[8 + c], entries[12 + c]) }
    return simd_double4x4(column(0), column(1), column(2), column(3))
}

/// Asserts that the async `body` throws a PAMError with `status`.
func assertStatus<T>(_ status: PAMStatus, _ body: @autoclosure () async throws -> T,
                     file: StaticString = #filePath, line: UInt = #line) async {
    let error = await assertPAMErrorAsync(try await body(), file: file, line: line)
    XCTAssertEqual(error?.status, status, String(describing: error), file: file, line: line)
}

/// Collects values from a `@Sendable` progress handler (which may run on
/// another thread), under a lock.
final class Recorder<T: Sendable>: @unchecked Sendable {
    private let lock = NSLock()
    private var items = [T]()
    func append(_ item: T) { lock.lock(); items.append(item); lock.unlock() }
    var values: [T] { lock.lock(); defer { lock.unlock() }; return items }
}

/// A fresh, empty directory removed at the end of the test.
func temporaryDirectory(_ test: XCTestCase) throws -> URL {
    let url = FileManager.default.temporaryDirectory
        .appendingPathComponent("pamesh-swift-\(UUID().uuidString)", isDirectory: true)
    try FileManager.default.createDirectory(at: url, withIntermediateDirectories: true)
    test.addTeardownBlock { try? FileManager.default.removeItem(at: url) }
    return url
}

/// Node degrees computed from the skeleton's arcs (a self-loop counts twice).
func nodeDegrees(_ arcs: [SkeletonArc], nodeCount: Int) -> [Int] {
    var degree = [Int](repeating: 0, count: nodeCount)
    for arc in arcs {
        degree[Int(arc.node0)] += 1
        degree[Int(arc.node1)] += 1
    }
    return degree
}
