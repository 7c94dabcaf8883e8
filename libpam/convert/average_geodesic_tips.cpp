// libpam/convert — protrusion tips from the average geodesic distance
// (average_geodesic_tips.h; §4, §8).
#include "convert/average_geodesic_tips.h"

#include "convert/edge_graph.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pam {
namespace {

struct Candidate {
  std::uint32_t peak;
  double persistence;  // +infinity for the part's highest maximum
};

// The vertices of `part` whose field value lies within `drop` of the peak's
// and that connect to it through such vertices; returns the one nearest to
// their area centre (the middle of a tip's cap).
std::uint32_t cap_centre(const TriangleMesh& mesh, const EdgeGraph& g, const std::vector<double>& f,
                         const std::vector<double>& area, std::uint32_t peak, double drop,
                         std::vector<char>& seen) {
  const double low = f[peak] - drop;
  std::vector<std::uint32_t> cap{peak}, stack{peak};
  seen[peak] = 1;
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    for (std::uint32_t k = g.begin[v]; k < g.begin[v + 1]; ++k)
      if (const std::uint32_t w = g.target[k]; !seen[w] && f[w] >= low) {
        seen[w] = 1;
        cap.push_back(w);
        stack.push_back(w);
      }
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double total = 0;
  for (std::uint32_t v : cap) {
    centre += area[v] * mesh.positions.row(v).transpose();
    total += area[v];
  }
  if (total > 0) centre /= total;
  std::uint32_t best = peak;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::uint32_t v : cap) {
    seen[v] = 0;
    if (const double d = (mesh.positions.row(v).transpose() - centre).squaredNorm(); d < best_d)
      best_d = d, best = v;
  }
  return best;
}

}  // namespace

AverageGeodesicTips find_average_geodesic_tips(const TriangleMesh& mesh,
                                               const TriangleTopology& topo,
                                               const AverageGeodesicTipOptions& o,
                                               ProgressTicker* ticker) {
  auto fraction_ok = [](double x) { return std::isfinite(x) && x >= 0; };
  if (o.sources < 1 || o.sources > 64)
    throw std::invalid_argument("tip finder: sources must be 1..64");
  if (!fraction_ok(o.smallest_protrusion) || !fraction_ok(o.slenderness) ||
      !fraction_ok(o.merge_distance) || !fraction_ok(o.centroid_weight))
    throw std::invalid_argument(
        "tip finder: smallest_protrusion, slenderness, merge_distance and centroid_weight must be "
        "finite and >= 0");
  ProgressTicker none;
  ProgressTicker& progress = ticker ? *ticker : none;
  const std::size_t nv = std::size_t(mesh.positions.rows());
  AverageGeodesicTips out;
  if (nv == 0 || mesh.triangles.rows() == 0) return out;
  const EdgeGraph g = edge_graph(mesh, topo);
  const double diag =
      (mesh.positions.colwise().maxCoeff() - mesh.positions.colwise().minCoeff()).norm();
  const double rise = 1 + o.centroid_weight / 2;  // of the field per unit of protrusion length
  // Vertex areas (a third of each incident triangle): the protrusion's area
  // in the slenderness test.
  std::vector<double> area(nv, 0.0);
  std::vector<std::uint32_t> part(nv, 0);
  std::vector<char> used(nv, 0);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const auto a = mesh.positions.row(mesh.triangles(t, 0)),
               b = mesh.positions.row(mesh.triangles(t, 1)),
               c = mesh.positions.row(mesh.triangles(t, 2));
    const double third = (b - a).cross(c - a).norm() / 6;
    for (int k = 0; k < 3; ++k) {
      const std::size_t v = std::size_t(mesh.triangles(t, k));
      area[v] += third;
      part[v] = topo.triangle_component[std::size_t(t)];
      used[v] = 1;
    }
  }
  std::vector<std::vector<std::uint32_t>> members(topo.component_count);
  for (std::size_t v = 0; v < nv; ++v)
    if (used[v]) members[part[v]].push_back(std::uint32_t(v));
  progress.poll();
  std::vector<double> d, nearest(nv), f(nv, 0.0);
  std::vector<std::int64_t> comp(nv, -1);
  std::vector<char> seen(nv, 0);
  out.parts.resize(topo.component_count);
  for (std::uint32_t p = 0; p < topo.component_count; ++p) {
    const std::vector<std::uint32_t>& vs = members[p];
    // Farthest-point sources: each the vertex farthest from those before
    // (the first: farthest from an arbitrary vertex, an extremity).
    dijkstra(g, vs.front(), d);
    for (std::uint32_t v : vs) nearest[v] = d[v], f[v] = 0;
    for (std::uint32_t s = 0; s < o.sources; ++s) {
      std::uint32_t source = vs.front();
      for (std::uint32_t v : vs)
        if (nearest[v] > nearest[source]) source = v;
      dijkstra(g, source, d);
      progress.poll();
      for (std::uint32_t v : vs) {
        f[v] += d[v] / o.sources;
        nearest[v] = s == 0 ? d[v] : std::min(nearest[v], d[v]);
      }
    }
    // The second field: the Euclidean distance from the part's area centroid
    // rises towards every end that points away from the middle, the blunt
    // ones the mean geodesic distance hardly rises towards (a rump, a seat's
    // corner, a stub of a tail, a head between its shoulders); a protrusion
    // of length l raises it by l cos(angle to the radial direction), so the
    // sum rises by about (1 + centroid_weight / 2) l (cos averages 1/2 over
    // the outward directions), which `rise` turns back into a length.
    if (o.centroid_weight > 0) {
      Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
      double total = 0;
      for (std::uint32_t v : vs) centroid += area[v] * mesh.positions.row(v), total += area[v];
      if (total > 0) centroid /= total;
      for (std::uint32_t v : vs)
        f[v] += o.centroid_weight * (mesh.positions.row(v) - centroid).norm();
    }
    // 0-dimensional persistence of the superlevel sets of f (descending,
    // ties by id: a total order, so a plateau has one peak); each component
    // carries its peak and area.
    std::vector<std::uint32_t> order = vs;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return f[a] > f[b] || (f[a] == f[b] && a < b);
    });
    std::vector<std::uint32_t> peak, parent;
    std::vector<double> comp_area;
    auto find = [&](std::uint32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<Candidate> candidates;
    for (std::uint32_t v : order) {
      std::int64_t mine = -1;
      for (std::uint32_t k = g.begin[v]; k < g.begin[v + 1]; ++k) {
        const std::uint32_t w = g.target[k];
        if (comp[w] < 0) continue;
        const std::uint32_t c = find(std::uint32_t(comp[w]));
        if (mine < 0) {
          mine = c;
          continue;
        }
        const std::uint32_t m = find(std::uint32_t(mine));
        if (c == m) continue;
        const bool c_lower =
            f[peak[c]] < f[peak[m]] || (f[peak[c]] == f[peak[m]] && peak[c] > peak[m]);
        const std::uint32_t dead = c_lower ? c : m, alive = c_lower ? m : c;
        const double h = f[peak[dead]] - f[v], length = h / rise;
        if (length >= o.smallest_protrusion * diag &&
            length * length >= o.slenderness * comp_area[dead])
          candidates.push_back({peak[dead], h});
        parent[dead] = alive;
        comp_area[alive] += comp_area[dead];
        mine = alive;
      }
      if (mine < 0) {
        mine = std::int64_t(peak.size());
        peak.push_back(v);
        parent.push_back(std::uint32_t(mine));
        comp_area.push_back(0);
      }
      comp_area[std::size_t(mine)] += area[v];
      comp[v] = mine;
    }
    for (std::uint32_t v : vs) comp[v] = -1;
    candidates.push_back({order.front(), std::numeric_limits<double>::infinity()});
    std::stable_sort(
        candidates.begin(), candidates.end(),
        [](const Candidate& a, const Candidate& b) { return a.persistence > b.persistence; });
    std::vector<std::uint32_t>& tips = out.parts[p];
    for (const Candidate& c : candidates) {
      // The part's highest maximum has no finite persistence: a fixed 1 %.
      const double drop =
          std::isinf(c.persistence) ? 0.01 * diag : std::min(0.1 * c.persistence, 0.03 * diag);
      const std::uint32_t t = cap_centre(mesh, g, f, area, c.peak, drop, seen);
      bool near = false;
      for (std::uint32_t kept : tips)
        near |= (mesh.positions.row(kept) - mesh.positions.row(t)).norm() < o.merge_distance * diag;
      if (!near) tips.push_back(t);
    }
    // A harmonic field needs two distinct values per part: a part with a
    // single maximum (a blob) gets the vertex farthest from it as well.
    if (tips.size() == 1 && vs.size() > 1) {
      dijkstra(g, tips.front(), d);
      std::uint32_t far = vs.front();
      for (std::uint32_t v : vs)
        if (d[v] > d[far]) far = v;
      if (far != tips.front()) tips.push_back(far);
    }
  }
  return out;
}

}  // namespace pam
