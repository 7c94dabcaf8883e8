// simd_double4x4 for the affine maps of `Mesh.transform(by:)`: Apple's simd
// type where the simd module exists, and a minimal stand-in of the same name
// and layout (four columns) elsewhere, so app code reads the same everywhere.
#if canImport(simd)
@_exported import simd
#else
/// A 4×4 matrix of doubles stored as four columns, like Apple's simd type of
/// this name (the members PAMesh and its examples need: columns,
/// subscripts, identity, products).
public struct simd_double4x4: Sendable, Equatable, CustomStringConvertible {
    public var columns: (SIMD4<Double>, SIMD4<Double>, SIMD4<Double>, SIMD4<Double>)

    public init(_ c0: SIMD4<Double>, _ c1: SIMD4<Double>, _ c2: SIMD4<Double>, _ c3: SIMD4<Double>) {
        columns = (c0, c1, c2, c3)
    }

    public init(columns: (SIMD4<Double>, SIMD4<Double>, SIMD4<Double>, SIMD4<Double>)) {
        self.columns = columns
    }

    /// The diagonal matrix with `diagonal` on its diagonal.
    public init(diagonal: SIMD4<Double>) {
        columns = (SIMD4(diagonal.x, 0, 0, 0), SIMD4(0, diagonal.y, 0, 0),
                   SIMD4(0, 0, diagonal.z, 0), SIMD4(0, 0, 0, diagonal.w))
    }

    /// Column `column`.
    public subscript(column: Int) -> SIMD4<Double> {
        get {
            switch column {
            case 0: return columns.0
            case 1: return columns.1
            case 2: return columns.2
            case 3: return columns.3
            default: preconditionFailure("simd_double4x4: column \(column) is outside 0...3")
            }
        }
        set {
            switch column {
            case 0: columns.0 = newValue
            case 1: columns.1 = newValue
            case 2: columns.2 = newValue
            case 3: columns.3 = newValue
            default: preconditionFailure("simd_double4x4: column \(column) is outside 0...3")
            }
        }
    }

    /// The entry in `column`, `row`.
    public subscript(column: Int, row: Int) -> Double {
        get { self[column][row] }
        set { self[column][row] = newValue }
    }

    public static func == (a: simd_double4x4, b: simd_double4x4) -> Bool {
        (0..<4).allSatisfy { a[$0] == b[$0] }
    }

    public static func * (m: simd_double4x4, v: SIMD4<Double>) -> SIMD4<Double> {
        m.columns.0 * v.x + m.columns.1 * v.y + m.columns.2 * v.z + m.columns.3 * v.w
    }

    public static func * (a: simd_double4x4, b: simd_double4x4) -> simd_double4x4 {
        simd_double4x4(a * b.columns.0, a * b.columns.1, a * b.columns.2, a * b.columns.3)
    }

    public var description: String {
        "simd_double4x4(\((0..<4).map { "\(self[$0])" }.joined(separator: ", ")))"
    }
}

/// The identity, as Apple's simd module names it.
public let matrix_identity_double4x4 = simd_double4x4(diagonal: SIMD4(1, 1, 1, 1))
#endif

extension simd_double4x4 {
    /// The 16 entries row after row, as pam.h's `matrix[16]` reads them.
    var rowMajor: [Double] {
        var entries = [Double]()
        entries.reserveCapacity(16)
        for row in 0..<4 {
            for column in 0..<4 { entries.append(self[column][row]) }
        }
        return entries
    }
}
