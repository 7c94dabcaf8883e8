// libpam/convert — every problem of a triangle mesh at once
// (triangle_diagnosis.h).
#include "convert/triangle_diagnosis.h"

#include "mesh/union_find.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <vector>

namespace pam {
namespace {

std::string s(std::int64_t v) {
  return std::to_string(v);
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

bool TriangleDiagnosis::ok(bool allow_unused) const {
  return rule(allow_unused) == Rule::None;
}

Rule TriangleDiagnosis::rule(bool allow_unused) const {
  if (vertices == 0 || triangles == 0) return Rule::Empty;
  if (non_finite_vertices) return Rule::NonFinitePosition;
  if (out_of_range_corners) return Rule::FaceDegree;
  if (open_edges) return Rule::OpenBoundary;
  if (non_manifold_edges || inconsistent_edges) return Rule::NonManifoldEdge;
  if (non_manifold_vertices) return Rule::NonManifoldVertex;
  if (degenerate_faces) return Rule::DegenerateFace;
  if (duplicate_faces) return Rule::NonManifoldEdge;
  if (unused_vertices && !allow_unused) return Rule::IsolatedVertex;
  return Rule::None;
}

std::string TriangleDiagnosis::message(bool allow_unused) const {
  if (vertices == 0 || triangles == 0) return "the triangle mesh is empty";
  std::vector<std::string> p;
  auto edge = [](const std::int64_t e[2]) { return "vertices " + s(e[0]) + " and " + s(e[1]); };
  if (non_finite_vertices)
    p.push_back(plural(non_finite_vertices, "vertex", "vertices") +
                " with a non-finite coordinate (NaN or infinity; the first is vertex " +
                s(first_non_finite) + ")");
  if (out_of_range_corners)
    p.push_back(plural(out_of_range_corners, "corner", "corners") +
                " using a vertex out of range (the first in triangle " + s(first_out_of_range) +
                ")");
  if (open_edges)
    p.push_back(plural(open_edges, "open edge", "open edges") + " in " +
                plural(boundary_loops, "boundary loop", "boundary loops") +
                " (the mesh is open; the first between " + edge(first_open) + ")");
  if (non_manifold_edges)
    p.push_back(plural(non_manifold_edges, "non-manifold edge", "non-manifold edges") +
                " (more than two faces; the first between " + edge(first_non_manifold_edge) + ")");
  if (inconsistent_edges)
    p.push_back(
        plural(inconsistent_edges, "edge", "edges") +
        " whose two faces run it the same way (inconsistent orientation; the first between " +
        edge(first_inconsistent) + ")");
  if (non_manifold_vertices)
    p.push_back(plural(non_manifold_vertices, "non-manifold vertex", "non-manifold vertices") +
                " (separate fans of faces meeting there; the first is vertex " +
                s(first_non_manifold_vertex) + ")");
  if (degenerate_faces)
    p.push_back(plural(degenerate_faces, "degenerate face", "degenerate faces") +
                " (zero area or a repeated corner; the first is triangle " + s(first_degenerate) +
                ")");
  if (duplicate_faces)
    p.push_back(plural(duplicate_faces, "duplicate face", "duplicate faces") + " (triangles " +
                s(first_duplicate[0]) + " and " + s(first_duplicate[1]) +
                " are duplicates: the same vertices twice)");
  if (unused_vertices && !allow_unused)
    p.push_back(plural(unused_vertices, "unused vertex", "unused vertices") +
                " (in no face; the first is vertex " + s(first_unused) + ")");
  if (p.empty()) return "";
  std::string m = "the triangle mesh has " + plural(p.size(), "problem", "problems") + ": ";
  for (std::size_t i = 0; i < p.size(); ++i) m += (i ? "; " : "") + p[i];
  m += " (" + plural(vertices, "vertex", "vertices") + ", " +
       plural(triangles, "triangle", "triangles") + " in " +
       plural(components, "connected part", "connected parts") + ")";
  return m;
}

TriangleDiagnosis diagnose_triangles(const TriangleMesh& mesh) {
  TriangleDiagnosis d;
  const std::size_t nv = std::size_t(mesh.positions.rows()),
                    nt = std::size_t(mesh.triangles.rows());
  d.vertices = nv;
  d.triangles = nt;
  if (nv == 0 || nt == 0) return d;

  std::vector<char> finite(nv, 1);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (std::size_t v = 0; v < nv; ++v) {
    const Eigen::Vector3d p = mesh.positions.row(Eigen::Index(v)).transpose();
    if (!p.allFinite()) {
      finite[v] = 0;
      if (d.non_finite_vertices++ == 0) d.first_non_finite = std::int64_t(v);
      continue;
    }
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diag = d.non_finite_vertices == nv ? 0.0 : (hi - lo).norm();

  // Triangles that take part in the edge analysis: corners in range and distinct.
  std::vector<char> valid(nt, 1), used(nv, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
      c[std::size_t(k)] = mesh.triangles(Eigen::Index(t), k);
      if (c[std::size_t(k)] < 0 || std::size_t(c[std::size_t(k)]) >= nv) {
        if (d.out_of_range_corners++ == 0) d.first_out_of_range = std::int64_t(t);
        valid[t] = 0;
      } else {
        used[std::size_t(c[std::size_t(k)])] = 1;
      }
    }
    if (!valid[t]) continue;
    bool degenerate = c[0] == c[1] || c[1] == c[2] || c[0] == c[2];
    if (!degenerate && finite[std::size_t(c[0])] && finite[std::size_t(c[1])] &&
        finite[std::size_t(c[2])]) {
      const Eigen::Vector3d a = mesh.positions.row(c[0]), b = mesh.positions.row(c[1]),
                            e = mesh.positions.row(c[2]);
      degenerate = !((b - a).cross(e - a).norm() > 1e-14 * diag * diag);
    }
    if (degenerate) {
      if (d.degenerate_faces++ == 0) d.first_degenerate = std::int64_t(t);
      if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) valid[t] = 0;
    }
  }
  for (std::size_t v = 0; v < nv; ++v)
    if (!used[v] && d.unused_vertices++ == 0) d.first_unused = std::int64_t(v);

  // Duplicates: equal sorted corner triples.
  {
    std::vector<std::array<std::uint32_t, 4>> keys;
    keys.reserve(nt);
    for (std::size_t t = 0; t < nt; ++t) {
      if (!valid[t]) continue;
      std::array<std::uint32_t, 3> k{std::uint32_t(mesh.triangles(Eigen::Index(t), 0)),
                                     std::uint32_t(mesh.triangles(Eigen::Index(t), 1)),
                                     std::uint32_t(mesh.triangles(Eigen::Index(t), 2))};
      std::sort(k.begin(), k.end());
      keys.push_back({k[0], k[1], k[2], std::uint32_t(t)});
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 1; i < keys.size(); ++i)
      if (std::equal(keys[i].begin(), keys[i].begin() + 3, keys[i - 1].begin()) &&
          d.duplicate_faces++ == 0) {
        d.first_duplicate[0] = keys[i - 1][3];
        d.first_duplicate[1] = keys[i][3];
      }
  }

  // Edges: the directed corners of valid triangles sorted on their undirected key.
  std::vector<std::uint64_t> key(3 * nt);
  std::vector<std::uint32_t> order;
  order.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!valid[t]) continue;
    for (int c = 0; c < 3; ++c) {
      const std::uint64_t a = std::uint32_t(mesh.triangles(Eigen::Index(t), c)),
                          b = std::uint32_t(mesh.triangles(Eigen::Index(t), (c + 1) % 3));
      key[3 * t + std::size_t(c)] = (std::min(a, b) << 32) | std::max(a, b);
      order.push_back(std::uint32_t(3 * t + std::size_t(c)));
    }
  }
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) {
    return key[x] < key[y] || (key[x] == key[y] && x < y);
  });
  // Corners (3 t + c, the corner at vertex c of triangle t) of one fan are
  // joined across each edge; triangles across each edge.
  UnionFind fans(3 * nt), parts(nt);
  std::vector<std::uint32_t> open_vertices;
  auto corner_at = [&](std::uint32_t t, std::uint32_t v) {
    for (std::uint32_t c = 0; c < 3; ++c)
      if (std::uint32_t(mesh.triangles(Eigen::Index(t), int(c))) == v) return 3 * t + c;
    return 3 * t;
  };
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && key[order[j]] == key[order[i]]) ++j;
    const std::uint32_t a = std::uint32_t(key[order[i]] >> 32),
                        b = std::uint32_t(key[order[i]] & 0xffffffffu);
    const std::size_t n = j - i;
    if (n == 1) {
      if (d.open_edges++ == 0) d.first_open[0] = a, d.first_open[1] = b;
      open_vertices.push_back(a);
      open_vertices.push_back(b);
    } else if (n > 2) {
      if (d.non_manifold_edges++ == 0)
        d.first_non_manifold_edge[0] = a, d.first_non_manifold_edge[1] = b;
    } else {
      // Forward means the corner runs from the smaller id to the larger.
      auto forward = [&](std::uint32_t h) {
        return std::uint32_t(mesh.triangles(Eigen::Index(h / 3), int(h % 3))) == a;
      };
      if (forward(order[i]) == forward(order[i + 1]) && d.inconsistent_edges++ == 0)
        d.first_inconsistent[0] = a, d.first_inconsistent[1] = b;
    }
    for (std::size_t k = i + 1; k < j; ++k) {
      const std::uint32_t t0 = order[i] / 3, t1 = order[k] / 3;
      parts.unite(t0, t1);
      fans.unite(corner_at(t0, a), corner_at(t1, a));
      fans.unite(corner_at(t0, b), corner_at(t1, b));
    }
    i = j;
  }
  {  // boundary loops: connected sets of open-edge vertices
    std::sort(open_vertices.begin(), open_vertices.end());
    open_vertices.erase(std::unique(open_vertices.begin(), open_vertices.end()),
                        open_vertices.end());
    UnionFind loops(open_vertices.size());
    auto at = [&](std::uint32_t v) {
      return std::uint32_t(std::lower_bound(open_vertices.begin(), open_vertices.end(), v) -
                           open_vertices.begin());
    };
    for (std::size_t i = 0; i < order.size();) {
      std::size_t j = i;
      while (j < order.size() && key[order[j]] == key[order[i]]) ++j;
      if (j - i == 1)
        loops.unite(at(std::uint32_t(key[order[i]] >> 32)),
                    at(std::uint32_t(key[order[i]] & 0xffffffffu)));
      i = j;
    }
    for (std::uint32_t k = 0; k < open_vertices.size(); ++k) d.boundary_loops += loops.find(k) == k;
  }
  {  // non-manifold vertices: corners of one vertex in more than one fan
    std::vector<std::int64_t> fan_of(nv, -1);
    std::vector<char> flagged(nv, 0);
    for (std::size_t t = 0; t < nt; ++t) {
      if (!valid[t]) continue;
      for (int c = 0; c < 3; ++c) {
        const std::size_t v = std::size_t(mesh.triangles(Eigen::Index(t), c));
        const std::int64_t root = fans.find(std::uint32_t(3 * t + std::size_t(c)));
        if (fan_of[v] < 0)
          fan_of[v] = root;
        else if (fan_of[v] != root && !flagged[v]) {
          flagged[v] = 1;
          ++d.non_manifold_vertices;
          if (d.first_non_manifold_vertex < 0 || std::int64_t(v) < d.first_non_manifold_vertex)
            d.first_non_manifold_vertex = std::int64_t(v);
        }
      }
    }
  }
  for (std::size_t t = 0; t < nt; ++t)
    d.components += valid[t] && parts.find(std::uint32_t(t)) == t;
  return d;
}

}  // namespace pam
