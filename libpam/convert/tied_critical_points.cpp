// libpam/convert — tied critical points pulled apart (tied_critical_points.h).
#include "convert/tied_critical_points.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pam {

namespace {

// The neighbours of v in cyclic order (its link), walking the triangles
// around it across the edges leaving v. O(valence).
std::vector<std::uint32_t> link_of(const TriangleMesh& mesh, const TriangleTopology& topo,
                                   std::uint32_t v) {
  std::vector<std::uint32_t> ring;
  const std::uint32_t t0 = topo.vertex_triangle[v];
  std::uint32_t t = t0;
  do {
    int i = 0;
    while (std::uint32_t(mesh.triangles(t, i)) != v) ++i;
    ring.push_back(std::uint32_t(mesh.triangles(t, (i + 1) % 3)));
    const std::uint32_t e = topo.corner_edge[3 * std::size_t(t) + std::size_t(i)];
    t = topo.edge_triangle[2 * e] == t ? topo.edge_triangle[2 * e + 1] : topo.edge_triangle[2 * e];
  } while (t != t0 && ring.size() <= 4 * topo.vertex_triangle.size());
  return ring;
}

// A saddle of multiplicity k - 1 >= 2 at one vertex (its link alternates
// above and below it 2k >= 6 times: a monkey saddle) split into simpler
// ones: the shortest run of the link is moved across f(v), just far enough
// not to pass any other value around, which joins its two neighbouring runs
// and leaves v and that run's vertices saddles of lower multiplicity at
// distinct values (the local perturbation that unfolds a multiple saddle).
bool split_multiple_saddle(const TriangleMesh& mesh, const TriangleTopology& topo,
                           Eigen::VectorXd& f, std::uint32_t v) {
  const std::vector<std::uint32_t> ring = link_of(mesh, topo, v);
  const std::size_t n = ring.size();
  if (n < 6) return false;
  std::vector<int> up(n);
  for (std::size_t j = 0; j < n; ++j) up[j] = f[ring[j]] > f[v] ? 1 : 0;
  std::size_t start = 0;  // a run boundary
  while (start < n && up[start] == up[(start + n - 1) % n]) ++start;
  if (start == n) return false;                           // an extremum, not a saddle
  std::vector<std::pair<std::size_t, std::size_t>> runs;  // (first, length) from `start`
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t at = (start + j) % n;
    if (j == 0 || up[at] != up[(at + n - 1) % n]) runs.emplace_back(at, 0);
    ++runs.back().second;
  }
  if (runs.size() < 6) return false;  // a simple saddle
  const auto shortest = *std::min_element(runs.begin(), runs.end(),
                                          [](auto a, auto b) { return a.second < b.second; });
  std::vector<std::uint32_t> moved;
  for (std::size_t j = 0; j < shortest.second; ++j) moved.push_back(ring[(shortest.first + j) % n]);
  // The closest other value around v and the moved vertices bounds the move.
  double gap = std::numeric_limits<double>::infinity();
  auto consider = [&](std::uint32_t x) {
    if (x == v || std::find(moved.begin(), moved.end(), x) != moved.end()) return;
    gap = std::min(gap, std::abs(f[x] - f[v]));
  };
  for (std::uint32_t x : ring) consider(x);
  for (std::uint32_t u : moved)
    for (std::uint32_t x : link_of(mesh, topo, u)) consider(x);
  if (!(gap > 0) || !std::isfinite(gap)) return false;
  const double sign = up[shortest.first] ? -1.0 : 1.0;
  for (std::size_t j = 0; j < moved.size(); ++j)
    f[moved[j]] = f[v] + sign * 0.5 * gap * double(j + 1) / double(moved.size() + 1);
  return true;
}

}  // namespace

bool separate_tied_vertices(const TriangleMesh& mesh, const TriangleTopology& topo,
                            Eigen::VectorXd& f, const LevelSets& ls, std::uint32_t interval) {
  (void)mesh;
  std::vector<std::uint32_t> tied;
  for (std::uint32_t v = 0; v < ls.vertex_band.size(); ++v)
    if (ls.vertex_band[v] == interval) tied.push_back(v);
  if (tied.size() == 1) return split_multiple_saddle(mesh, topo, f, tied[0]);
  std::vector<char> in(ls.vertex_band.size(), 0);
  for (std::uint32_t v : tied) in[v] = 1;
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < topo.n_edges(); ++e) {
    const std::uint32_t a = topo.edge_vertex[2 * e], b = topo.edge_vertex[2 * e + 1];
    if (in[a] != in[b]) gap = std::min(gap, std::abs(f[a] - f[b]));
  }
  if (!(gap > 0) || !std::isfinite(gap)) return false;
  std::sort(tied.begin(), tied.end(),
            [&](std::uint32_t x, std::uint32_t y) { return f[x] < f[y]; });
  // Centred on the middle of the set, so the values stay within gap / 8 of
  // where they were.
  const double step = 0.25 * gap / double(tied.size() - 1);
  const double base = -0.125 * gap;
  for (std::size_t i = 0; i < tied.size(); ++i) f[tied[i]] += base + step * double(i);
  return true;
}

}  // namespace pam
