// Touches to rays: the inverse of projection × view takes a viewport point
// at the near and far planes back into the model's space.
import PAMesh

/// A ray from the eye through a touch.
struct Ray {
    var origin: SIMD3<Double>
    var direction: SIMD3<Double>  // unit length
}

struct Camera {
    let view: simd_double4x4
    let projection: simd_double4x4
    let viewport: SIMD2<Double>
    private let inverseViewProjection: simd_double4x4

    init(_ record: CameraRecord) throws {
        view = matrix(rows: record.view)
        projection = matrix(rows: record.projection)
        viewport = SIMD2(record.viewport[0], record.viewport[1])
        guard let inverse = inverted(projection * view) else {
            throw DemoError("the camera's projection × view is singular")
        }
        inverseViewProjection = inverse
    }

    /// The ray through a touch (pixels, y down).
    func ray(through touch: TouchSample) -> Ray {
        let ndc = SIMD2(2 * touch.x / viewport.x - 1, 1 - 2 * touch.y / viewport.y)
        let near = unproject(SIMD4(ndc.x, ndc.y, -1, 1))
        let far = unproject(SIMD4(ndc.x, ndc.y, 1, 1))
        let d = far - near
        return Ray(origin: near, direction: d / (d * d).sum().squareRoot())
    }

    /// The direction the camera looks in, in model space.
    var viewDirection: SIMD3<Double> {
        ray(through: TouchSample(x: viewport.x / 2, y: viewport.y / 2, t: 0)).direction
    }

    private func unproject(_ p: SIMD4<Double>) -> SIMD3<Double> {
        let q = inverseViewProjection * p
        return SIMD3(q.x, q.y, q.z) / q.w
    }
}

/// The matrix whose rows are the 16 numbers, row after row.
func matrix(rows e: [Double]) -> simd_double4x4 {
    simd_double4x4(SIMD4(e[0], e[4], e[8], e[12]), SIMD4(e[1], e[5], e[9], e[13]),
                   SIMD4(e[2], e[6], e[10], e[14]), SIMD4(e[3], e[7], e[11], e[15]))
}

/// The inverse by Gauss-Jordan elimination with partial pivoting, nil when
/// singular (the same code on every platform).
func inverted(_ m: simd_double4x4) -> simd_double4x4? {
    var a = (0..<4).map { r in (0..<4).map { c in m[c][r] } + (0..<4).map { $0 == r ? 1.0 : 0.0 } }
    for col in 0..<4 {
        guard let pivot = (col..<4).max(by: { abs(a[$0][col]) < abs(a[$1][col]) }),
              abs(a[pivot][col]) > 1e-300 else { return nil }
        a.swapAt(col, pivot)
        let p = a[col][col]
        a[col] = a[col].map { $0 / p }
        for r in 0..<4 where r != col {
            let f = a[r][col]
            if f != 0 { a[r] = zip(a[r], a[col]).map { $0 - f * $1 } }
        }
    }
    return simd_double4x4(SIMD4(a[0][4], a[1][4], a[2][4], a[3][4]), SIMD4(a[0][5], a[1][5], a[2][5], a[3][5]),
                          SIMD4(a[0][6], a[1][6], a[2][6], a[3][6]), SIMD4(a[0][7], a[1][7], a[2][7], a[3][7]))
}
