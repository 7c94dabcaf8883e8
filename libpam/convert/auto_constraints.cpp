// libpam/convert — protrusion tips for the automatic constraints (§4, §8).
#include "convert/auto_constraints.h"

#include "convert/edge_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace pam {

namespace {

// The earlier finder (TipFinder::SingleExtremity).
Protrusions single_extremity_protrusions(const TriangleMesh& mesh, const TriangleTopology& topo,
                                         const AutoConstraintOptions& options,
                                         ProgressTicker* ticker) {
  ProgressTicker none;
  ProgressTicker& progress = ticker ? *ticker : none;
  const std::size_t nv = std::size_t(mesh.positions.rows());
  const EdgeGraph g = edge_graph(mesh, topo);
  progress.poll();
  std::vector<std::uint32_t> part(nv);
  for (std::size_t t = 0; t < std::size_t(mesh.triangles.rows()); ++t)
    for (int c = 0; c < 3; ++c)
      part[std::size_t(mesh.triangles(Eigen::Index(t), c))] = topo.triangle_component[t];
  std::vector<std::int64_t> seed(topo.component_count, -1);
  for (std::size_t v = 0; v < nv; ++v)
    if (seed[part[v]] < 0) seed[part[v]] = std::int64_t(v);
  Protrusions out;
  std::vector<double> d(nv);
  // Dijkstra from one part's seed reaches only that part, so one distance
  // array serves all parts in turn.
  for (std::uint32_t p = 0; p < topo.component_count; ++p) {
    dijkstra(g, std::uint32_t(seed[p]), d);
    progress.poll();
    std::uint32_t root = std::uint32_t(seed[p]);
    for (std::size_t v = 0; v < nv; ++v)
      if (part[v] == p && d[v] > d[root]) root = std::uint32_t(v);
    dijkstra(g, root, d);
    progress.poll();
    std::vector<std::uint32_t> order;
    for (std::size_t v = 0; v < nv; ++v)
      if (part[v] == p) order.push_back(std::uint32_t(v));
    // Descending distance, ties by id (a total order: plateaus have one peak).
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return d[a] > d[b] || (d[a] == d[b] && a < b);
    });
    const double top = d[order.front()];
    // Superlevel-set components: each remembers its peak; when two meet,
    // the lower peak dies with persistence peak - d(meeting vertex).
    std::vector<std::int64_t> comp(nv, -1);
    std::vector<std::uint32_t> peak;
    std::vector<std::uint32_t> uf_parent;
    auto find = [&](std::uint32_t x) {
      while (uf_parent[x] != x) x = uf_parent[x] = uf_parent[uf_parent[x]];
      return x;
    };
    std::vector<std::uint32_t> tips;
    for (std::uint32_t v : order) {
      std::int64_t mine = -1;
      for (std::uint32_t k = g.begin[v]; k < g.begin[v + 1]; ++k) {
        const std::uint32_t w = g.target[k];
        if (comp[w] < 0) continue;
        std::uint32_t c = find(std::uint32_t(comp[w]));
        if (mine < 0) {
          mine = c;
          continue;
        }
        std::uint32_t m = find(std::uint32_t(mine));
        if (c == m) continue;
        // The component with the lower peak dies here.
        const bool c_lower =
            d[peak[c]] < d[peak[m]] || (d[peak[c]] == d[peak[m]] && peak[c] > peak[m]);
        const std::uint32_t dead = c_lower ? c : m, alive = c_lower ? m : c;
        if (d[peak[dead]] - d[v] >= options.persistence * top) tips.push_back(peak[dead]);
        uf_parent[dead] = alive;
        mine = alive;
      }
      if (mine < 0) {
        mine = std::int64_t(peak.size());
        peak.push_back(v);
        uf_parent.push_back(std::uint32_t(mine));
      }
      comp[v] = mine;
    }
    tips.push_back(order.front());  // the global maximum never dies
    out.roots.push_back(root);
    for (std::uint32_t t : tips)
      if (t != root) out.tips.push_back(t);
  }
  return out;
}

}  // namespace

Protrusions find_protrusions(const TriangleMesh& mesh, const TriangleTopology& topo,
                             const AutoConstraintOptions& options, ProgressTicker* ticker) {
  if (options.finder == TipFinder::SingleExtremity)
    return single_extremity_protrusions(mesh, topo, options, ticker);
  AverageGeodesicTipOptions o;
  o.smallest_protrusion = options.smallest_protrusion;
  const AverageGeodesicTips found = find_average_geodesic_tips(mesh, topo, o, ticker);
  Protrusions out;
  for (const std::vector<std::uint32_t>& tips : found.parts) {
    if (tips.empty()) continue;
    out.roots.push_back(tips.front());
    out.tips.insert(out.tips.end(), tips.begin() + 1, tips.end());
  }
  return out;
}

FieldConstraints automatic_constraints(const Protrusions& pr) {
  FieldConstraints c;
  for (std::uint32_t r : pr.roots) c.vertices.emplace_back(r, 0.0);
  for (std::uint32_t t : pr.tips) c.vertices.emplace_back(t, 1.0);
  return c;
}

}  // namespace pam
