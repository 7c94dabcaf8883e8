// libpam/convert — input checks and edge adjacency for the conversion (§4).
#include "convert/triangle_topology.h"

#include "mesh/build_mesh.h"
#include "mesh/union_find.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {
namespace {

std::string s(long long v) { return std::to_string(v); }

[[noreturn]] void bad_mesh(const std::string& message, Rule rule) {
  throw ConvertError(ConvertErrorKind::InvalidMesh, message, rule);
}

}  // namespace

TriangleTopology analyse_triangles(const TriangleMesh& mesh, ProgressTicker* ticker) {
  auto poll = [ticker] {
    if (ticker) ticker->poll();
  };
  const std::size_t nv = std::size_t(mesh.positions.rows()), nt = std::size_t(mesh.triangles.rows());
  if (nv == 0 || nt == 0) bad_mesh("the triangle mesh is empty", Rule::Empty);
  if (!mesh.positions.allFinite()) {
    for (std::size_t v = 0; v < nv; ++v)
      if (!mesh.positions.row(Eigen::Index(v)).allFinite())
        throw ConvertError(ConvertErrorKind::NonFinite,
                           "vertex " + s(long(v)) + " has a non-finite coordinate (NaN or infinity)",
                           Rule::NonFinitePosition);
  }
  // The closed-manifold checks of the PAM builder apply unchanged to
  // triangles: one code path names the same problems for both.
  std::vector<double> positions(3 * nv);
  for (std::size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) positions[3 * v + k] = mesh.positions(Eigen::Index(v), k);
  std::vector<std::uint32_t> sizes(nt, 3), indices(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c) {
      const int i = mesh.triangles(Eigen::Index(t), c);
      if (i < 0 || std::size_t(i) >= nv)
        throw ConvertError(ConvertErrorKind::InvalidArgument,
                           "triangle " + s(long(t)) + " uses vertex " + s(i) + ", out of range");
      indices[3 * t + c] = std::uint32_t(i);
    }
  poll();
  if (Violation v = check_polygons(positions, sizes, indices)) bad_mesh(v.message, v.rule);
  poll();

  // Zero-area faces have no normal and no level-set segment direction; a
  // relative threshold keeps the test independent of the model's scale.
  Eigen::Vector3d lo = mesh.positions.colwise().minCoeff(), hi = mesh.positions.colwise().maxCoeff();
  const double diag = (hi - lo).norm();
  for (std::size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3d a = mesh.positions.row(indices[3 * t]), b = mesh.positions.row(indices[3 * t + 1]),
                          c = mesh.positions.row(indices[3 * t + 2]);
    if (!((b - a).cross(c - a).norm() > 1e-14 * diag * diag))
      bad_mesh("triangle " + s(long(t)) + " has zero area (degenerate face)", Rule::DegenerateFace);
  }
  {
    std::vector<std::array<std::uint32_t, 4>> keys(nt);
    for (std::size_t t = 0; t < nt; ++t) {
      std::array<std::uint32_t, 3> k{indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
      std::sort(k.begin(), k.end());
      keys[t] = {k[0], k[1], k[2], std::uint32_t(t)};
    }
    poll();
    std::sort(keys.begin(), keys.end());
    poll();
    for (std::size_t i = 1; i < nt; ++i)
      if (std::equal(keys[i].begin(), keys[i].begin() + 3, keys[i - 1].begin()))
        bad_mesh("triangles " + s(keys[i - 1][3]) + " and " + s(keys[i][3]) + " are duplicates (same vertices)",
                 Rule::NonManifoldEdge);
  }

  TriangleTopology topo;
  // Edges by sorting the 3m directed corners on their undirected key.
  std::vector<std::uint64_t> key(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c) {
      const std::uint64_t a = indices[3 * t + c], b = indices[3 * t + (c + 1) % 3];
      key[3 * t + c] = (std::min(a, b) << 32) | std::max(a, b);
    }
  std::vector<std::uint32_t> order(3 * nt);
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  poll();
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return key[x] < key[y]; });
  poll();
  topo.corner_edge.resize(3 * nt);
  topo.edge_vertex.reserve(3 * nt);
  topo.edge_triangle.reserve(3 * nt);
  for (std::size_t i = 0; i < order.size(); i += 2) {
    // check_polygons guarantees every edge has exactly two faces.
    const std::uint32_t e = std::uint32_t(topo.edge_vertex.size() / 2);
    topo.edge_vertex.push_back(std::uint32_t(key[order[i]] >> 32));
    topo.edge_vertex.push_back(std::uint32_t(key[order[i]] & 0xffffffffu));
    topo.edge_triangle.push_back(order[i] / 3);
    topo.edge_triangle.push_back(order[i + 1] / 3);
    topo.corner_edge[order[i]] = topo.corner_edge[order[i + 1]] = e;
  }
  topo.vertex_triangle.assign(nv, 0);
  for (std::size_t t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c) topo.vertex_triangle[indices[3 * t + c]] = std::uint32_t(t);
  UnionFind parts(nt);
  for (std::size_t e = 0; e < topo.n_edges(); ++e) parts.unite(topo.edge_triangle[2 * e], topo.edge_triangle[2 * e + 1]);
  topo.triangle_component = parts.take_dense_labels(topo.component_count);
  return topo;
}

TriangleMesh extract_component(const TriangleMesh& mesh, const TriangleTopology& topology,
                               std::uint32_t component, std::vector<std::uint32_t>& vertex_map) {
  const std::size_t nv = std::size_t(mesh.positions.rows()), nt = std::size_t(mesh.triangles.rows());
  std::vector<std::int64_t> local(nv, -1);
  vertex_map.clear();
  std::size_t count = 0;
  for (std::size_t t = 0; t < nt; ++t) count += topology.triangle_component[t] == component;
  TriangleMesh out;
  out.triangles.resize(Eigen::Index(count), 3);
  Eigen::Index row = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    if (topology.triangle_component[t] != component) continue;
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.triangles(Eigen::Index(t), c);
      if (local[std::size_t(v)] < 0) {
        local[std::size_t(v)] = std::int64_t(vertex_map.size());
        vertex_map.push_back(std::uint32_t(v));
      }
      out.triangles(row, c) = int(local[std::size_t(v)]);
    }
    ++row;
  }
  out.positions.resize(Eigen::Index(vertex_map.size()), 3);
  for (std::size_t i = 0; i < vertex_map.size(); ++i) out.positions.row(Eigen::Index(i)) = mesh.positions.row(vertex_map[i]);
  return out;
}

TriangleMesh fan_triangulation(const PolygonArrays& a) {
  // A face below three corners has no fan; refusing it keeps `k - 2` (on an
  // unsigned k) from wrapping into a request for billions of triangles.
  std::size_t tris = 0;
  for (std::size_t f = 0; f < a.sizes.size(); ++f) {
    if (a.sizes[f] < 3)
      throw std::invalid_argument("fan_triangulation: face " + s(long(f)) + " has " +
                                  s(a.sizes[f]) + " corners (fewer than 3)");
    tris += a.sizes[f] - 2;
  }
  TriangleMesh t;
  const Eigen::Index nv = Eigen::Index(a.positions.size() / 3);
  t.positions.resize(nv, 3);
  for (Eigen::Index v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) t.positions(v, c) = a.positions[std::size_t(3 * v + c)];
  t.triangles.resize(Eigen::Index(tris), 3);
  std::size_t at = 0, row = 0;
  for (std::uint32_t k : a.sizes) {
    for (std::uint32_t i = 1; i + 1 < k; ++i, ++row)
      t.triangles.row(Eigen::Index(row)) << int(a.indices[at]), int(a.indices[at + i]), int(a.indices[at + i + 1]);
    at += k;
  }
  return t;
}

TriangleMesh triangles_from_polygons(const PolygonArrays& a) {
  if (a.positions.size() % 3 != 0)
    throw ConvertError(ConvertErrorKind::InvalidArgument, "positions must hold 3 values per vertex");
  std::size_t total = 0;
  for (std::size_t f = 0; f < a.sizes.size(); ++f) {
    if (a.sizes[f] != 3)
      throw ConvertError(ConvertErrorKind::InvalidArgument,
                         "face " + s(long(f)) + " has " + s(a.sizes[f]) + " corners; the conversion takes triangles");
    total += 3;
  }
  if (total != a.indices.size())
    throw ConvertError(ConvertErrorKind::InvalidArgument, "face sizes and indices disagree");
  const std::uint32_t nv = std::uint32_t(a.positions.size() / 3);
  for (std::size_t i = 0; i < a.indices.size(); ++i)
    if (a.indices[i] >= nv)
      throw ConvertError(ConvertErrorKind::InvalidArgument,
                         "face " + s(long(i / 3)) + " uses vertex " + s(a.indices[i]) + ", out of range");
  return fan_triangulation(a);
}

}  // namespace pam
