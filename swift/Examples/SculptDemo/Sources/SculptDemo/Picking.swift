// Which vertex a touch means: the vertex nearest the touch's ray, preferring
// the nearer to the eye among those about as close to the ray. A stand-in
// until the library's §6 picking (visible vertices) reaches Swift.
import PAMesh

/// The vertex nearest `ray` (ties to the nearer to the eye, then the lower id).
func pickVertex(_ positions: [SIMD3<Double>], along ray: Ray) -> Int? {
    var best: (id: Int, distance: Double, depth: Double)?
    for (id, p) in positions.enumerated() {
        let v = p - ray.origin
        let depth = (v * ray.direction).sum()
        guard depth > 0 else { continue }
        let off = v - depth * ray.direction
        let distance = (off * off).sum().squareRoot()
        if let b = best, distance > b.distance + 1e-9 || (abs(distance - b.distance) <= 1e-9 && depth >= b.depth) {
            continue
        }
        best = (id, distance, depth)
    }
    return best?.id
}

/// A face holding `vertex` (the lowest id).
func face(containing vertex: Int, in faces: [[Int]]) -> Int? {
    faces.firstIndex { $0.contains(vertex) }
}
