// Which face a picked vertex stands for (the §3.1 tools act on a face);
// the vertex itself comes from the library's §6 picking (Mesh.pickVertex:
// the visible vertex nearest the touch).
import PAMesh

/// A face holding `vertex` (the lowest id).
func face(containing vertex: Int, in faces: [[Int]]) -> Int? {
    faces.firstIndex { $0.contains(vertex) }
}
