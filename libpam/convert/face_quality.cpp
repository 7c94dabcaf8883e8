// libpam/convert — folded edges and scaled Jacobians (face_quality.h).
#include "convert/face_quality.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace pam {

FaceQuality face_quality(std::span<const double> positions, std::span<const std::uint32_t> sizes,
                         std::span<const std::uint32_t> indices, double fold_degrees) {
  FaceQuality q;
  auto P = [&](std::uint32_t v) {
    return Eigen::Vector3d(positions[3 * std::size_t(v)], positions[3 * std::size_t(v) + 1],
                           positions[3 * std::size_t(v) + 2]);
  };
  const std::size_t nf = sizes.size();
  std::vector<Eigen::Vector3d> normal(nf);
  std::vector<std::uint64_t> key(indices.size());
  std::vector<std::uint32_t> face_of(indices.size());
  for (std::size_t f = 0, at = 0; f < nf; at += sizes[f], ++f) {
    const std::uint32_t k = sizes[f];
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (std::uint32_t i = 0; i < k; ++i) {
      const std::uint64_t a = indices[at + i], b = indices[at + (i + 1) % k];
      n += P(std::uint32_t(a)).cross(P(std::uint32_t(b)));
      key[at + i] = (std::min(a, b) << 32) | std::max(a, b);
      face_of[at + i] = std::uint32_t(f);
    }
    const double len = n.norm();
    normal[f] = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
    if (k != 4 || !(len > 0)) continue;
    for (std::uint32_t i = 0; i < 4; ++i) {
      const Eigen::Vector3d p = P(indices[at + i]), e1 = P(indices[at + (i + 1) % 4]) - p,
                            e2 = P(indices[at + (i + 3) % 4]) - p;
      const double l = e1.norm() * e2.norm();
      q.worst_scaled_jacobian =
          std::min(q.worst_scaled_jacobian, l > 0 ? e1.cross(e2).dot(normal[f]) / l : 0.0);
    }
  }
  std::vector<std::uint32_t> order(indices.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t x, std::uint32_t y) { return key[x] < key[y]; });
  const double limit = std::cos(fold_degrees * std::numbers::pi / 180.0);
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && key[order[j]] == key[order[i]]) ++j;
    if (j - i == 2) {
      ++q.edges;
      if (normal[face_of[order[i]]].dot(normal[face_of[order[i + 1]]]) < limit) ++q.folded_edges;
    }
    i = j;
  }
  return q;
}

FaceQuality face_quality(const TriangleMesh& mesh, const TriangleTopology& topo,
                         double fold_degrees) {
  FaceQuality q;
  const Eigen::Index nt = mesh.triangles.rows();
  std::vector<Eigen::Vector3d> normal(static_cast<std::size_t>(nt));
  for (Eigen::Index t = 0; t < nt; ++t) {
    const Eigen::Vector3d a = mesh.positions.row(mesh.triangles(t, 0)).transpose(),
                          b = mesh.positions.row(mesh.triangles(t, 1)).transpose(),
                          c = mesh.positions.row(mesh.triangles(t, 2)).transpose();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    normal[std::size_t(t)] = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  }
  const double limit = std::cos(fold_degrees * std::numbers::pi / 180.0);
  for (std::size_t e = 0; e < topo.n_edges(); ++e) {
    ++q.edges;
    if (normal[topo.edge_triangle[2 * e]].dot(normal[topo.edge_triangle[2 * e + 1]]) < limit)
      ++q.folded_edges;
  }
  return q;
}

FaceQuality face_quality(const Mesh& mesh, double fold_degrees) {
  FaceQuality q;
  const PolyMesh& m = mesh.poly();
  std::vector<Eigen::Vector3d> normal(m.n_faces());
  auto P = [&](OpenMesh::VertexHandle v) {
    const auto& p = m.point(v);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  std::vector<Eigen::Vector3d> corner;
  for (const auto f : m.faces()) {
    corner.clear();
    for (const auto v : m.fv_range(f)) corner.push_back(P(v));
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < corner.size(); ++i)
      n += corner[i].cross(corner[(i + 1) % corner.size()]);
    const double len = n.norm();
    normal[std::size_t(f.idx())] = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
    if (corner.size() != 4 || !(len > 0)) continue;
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector3d e1 = corner[(i + 1) % 4] - corner[i],
                            e2 = corner[(i + 3) % 4] - corner[i];
      const double l = e1.norm() * e2.norm();
      q.worst_scaled_jacobian =
          std::min(q.worst_scaled_jacobian,
                   l > 0 ? e1.cross(e2).dot(normal[std::size_t(f.idx())]) / l : 0.0);
    }
  }
  const double limit = std::cos(fold_degrees * std::numbers::pi / 180.0);
  for (const auto e : m.edges()) {
    if (m.is_boundary(e)) continue;
    ++q.edges;
    const auto h = m.halfedge_handle(e, 0);
    const int a = m.face_handle(h).idx(), b = m.face_handle(m.opposite_halfedge_handle(h)).idx();
    if (normal[std::size_t(a)].dot(normal[std::size_t(b)]) < limit) ++q.folded_edges;
  }
  return q;
}

}  // namespace pam
