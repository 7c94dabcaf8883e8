// libpam/convert — protrusion tips by geodesic-distance persistence (§4, §8).
#include "convert/auto_constraints.h"

#include "mesh/union_find.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace pam {
namespace {

struct Graph {
  std::vector<std::uint32_t> begin, target;
  std::vector<double> length;
};

Graph edge_graph(const TriangleMesh& mesh, const TriangleTopology& topo) {
  const std::size_t nv = std::size_t(mesh.positions.rows()), ne = topo.n_edges();
  Graph g;
  g.begin.assign(nv + 1, 0);
  for (std::size_t e = 0; e < ne; ++e) ++g.begin[topo.edge_vertex[2 * e] + 1], ++g.begin[topo.edge_vertex[2 * e + 1] + 1];
  for (std::size_t v = 0; v < nv; ++v) g.begin[v + 1] += g.begin[v];
  g.target.resize(2 * ne);
  g.length.resize(2 * ne);
  std::vector<std::uint32_t> at(g.begin.begin(), g.begin.end() - 1);
  for (std::size_t e = 0; e < ne; ++e) {
    const std::uint32_t a = topo.edge_vertex[2 * e], b = topo.edge_vertex[2 * e + 1];
    const double l = (mesh.positions.row(a) - mesh.positions.row(b)).norm();
    g.target[at[a]] = b, g.length[at[a]++] = l;
    g.target[at[b]] = a, g.length[at[b]++] = l;
  }
  return g;
}

void dijkstra(const Graph& g, std::uint32_t source, std::vector<double>& d) {
  std::fill(d.begin(), d.end(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  d[source] = 0;
  q.emplace(0, source);
  while (!q.empty()) {
    const auto [dv, v] = q.top();
    q.pop();
    if (dv > d[v]) continue;
    for (std::uint32_t k = g.begin[v]; k < g.begin[v + 1]; ++k) {
      const std::uint32_t w = g.target[k];
      if (const double dw = dv + g.length[k]; dw < d[w]) {
        d[w] = dw;
        q.emplace(dw, w);
      }
    }
  }
}

}  // namespace

Protrusions find_protrusions(const TriangleMesh& mesh, const TriangleTopology& topo, const AutoConstraintOptions& options,
                             ProgressTicker* ticker) {
  ProgressTicker none;
  ProgressTicker& progress = ticker ? *ticker : none;
  const std::size_t nv = std::size_t(mesh.positions.rows());
  const Graph g = edge_graph(mesh, topo);
  progress.poll();
  std::vector<std::uint32_t> part(nv);
  for (std::size_t t = 0; t < std::size_t(mesh.triangles.rows()); ++t)
    for (int c = 0; c < 3; ++c) part[std::size_t(mesh.triangles(Eigen::Index(t), c))] = topo.triangle_component[t];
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
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return d[a] > d[b] || (d[a] == d[b] && a < b); });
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
        const bool c_lower = d[peak[c]] < d[peak[m]] || (d[peak[c]] == d[peak[m]] && peak[c] > peak[m]);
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

FieldConstraints automatic_constraints(const Protrusions& pr) {
  FieldConstraints c;
  for (std::uint32_t r : pr.roots) c.vertices.emplace_back(r, 0.0);
  for (std::uint32_t t : pr.tips) c.vertices.emplace_back(t, 1.0);
  return c;
}

}  // namespace pam
