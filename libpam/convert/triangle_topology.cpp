// libpam/convert — input checks and edge adjacency for the conversion (§4).
#include "convert/triangle_topology.h"

#include "convert/polygon_triangulation.h"
#include "convert/triangle_diagnosis.h"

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

}  // namespace

TriangleTopology analyse_triangles(const TriangleMesh& mesh, ProgressTicker* ticker) {
  auto poll = [ticker] {
    if (ticker) ticker->poll();
  };
  const std::size_t nv = std::size_t(mesh.positions.rows()), nt = std::size_t(mesh.triangles.rows());
  // Every problem class at once, so one run tells the user all there is to fix.
  const TriangleDiagnosis diagnosis = diagnose_triangles(mesh);
  poll();
  if (const Rule rule = diagnosis.rule(); rule != Rule::None) {
    const ConvertErrorKind kind = rule == Rule::NonFinitePosition ? ConvertErrorKind::NonFinite
                                  : rule == Rule::FaceDegree      ? ConvertErrorKind::InvalidArgument
                                                                  : ConvertErrorKind::InvalidMesh;
    throw ConvertError(kind, diagnosis.message(), rule);
  }
  std::vector<std::uint32_t> indices(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int c = 0; c < 3; ++c) indices[3 * t + std::size_t(c)] = std::uint32_t(mesh.triangles(Eigen::Index(t), c));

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
    // The diagnosis guarantees every edge has exactly two faces.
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

TriangleMesh triangles_from_polygons(const PolygonArrays& a, std::uint32_t* split_faces) {
  return triangulate_polygons(a, split_faces);
}

}  // namespace pam
