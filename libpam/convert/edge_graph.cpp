// libpam/convert — edge graph and Dijkstra (edge_graph.h).
#include "convert/edge_graph.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace pam {

EdgeGraph edge_graph(const TriangleMesh& mesh, const TriangleTopology& topo) {
  const std::size_t nv = std::size_t(mesh.positions.rows()), ne = topo.n_edges();
  EdgeGraph g;
  g.begin.assign(nv + 1, 0);
  for (std::size_t e = 0; e < ne; ++e)
    ++g.begin[topo.edge_vertex[2 * e] + 1], ++g.begin[topo.edge_vertex[2 * e + 1] + 1];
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

void dijkstra(const EdgeGraph& g, std::uint32_t source, std::vector<double>& d) {
  d.assign(g.begin.size() - 1, std::numeric_limits<double>::infinity());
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

}  // namespace pam
