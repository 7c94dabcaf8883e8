// libpam/convert — shading quality of a polygon mesh for the conversion's
// report (§4 produces the PAM; §5's subdivision keeps what it is given):
// folded edges, whose two faces' normals are more than a given angle apart
// (they shade badly and survive subdivision), and the worst quad's scaled
// Jacobian.
#pragma once

#include "convert/triangle_topology.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <span>

namespace pam {

struct FaceQuality {
  std::uint32_t edges = 0;         // edges with exactly two faces
  std::uint32_t folded_edges = 0;  // of them, with normals more than the angle apart
  // min over quads of min over corners of (e1 × e2)·n / (|e1| |e2|), n the
  // quad's unit Newell normal, e1, e2 the corner's edges: 1 for a square,
  // 0 for a corner on a line, negative for a folded corner; 1 if no quads.
  double worst_scaled_jacobian = 1;
};

// Measure polygon arrays (positions 3 per vertex, faces as sizes + flat
// indices, consistently oriented). A face of zero normal folds with no edge.
// Preconditions: indices in range. Changes nothing. Cost O(c log c) for c
// corners. No errors.
FaceQuality face_quality(std::span<const double> positions, std::span<const std::uint32_t> sizes,
                         std::span<const std::uint32_t> indices, double fold_degrees = 120);

// The same on a triangle mesh with its adjacency (analyse_triangles), and
// on a mesh with its own edges (a PAM): no sort, O(m) and O(faces + edges).
FaceQuality face_quality(const TriangleMesh& mesh, const TriangleTopology& topology,
                         double fold_degrees = 120);
FaceQuality face_quality(const Mesh& mesh, double fold_degrees = 120);

}  // namespace pam
