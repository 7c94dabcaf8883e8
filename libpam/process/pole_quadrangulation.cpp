// libpam/process — pole quadrangulation (§5, Figure 10).
#include "process/pole_quadrangulation.h"

#include "convert/surface_distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pam {

namespace {

// Smoothing sweeps over the new vertices: they start on a straight chain
// towards the cluster's middle and only need to spread between the ring and
// the pole; more sweeps change nothing visible.
constexpr int kSmoothingSweeps = 30;

struct Builder {
  std::vector<OpenMesh::Vec3d> position;
  std::vector<std::uint32_t> sizes, indices;

  std::uint32_t add_vertex(const OpenMesh::Vec3d& p) {
    position.push_back(p);
    return std::uint32_t(position.size() - 1);
  }
  void face(std::initializer_list<std::uint32_t> f) {
    sizes.push_back(std::uint32_t(f.size()));
    indices.insert(indices.end(), f);
  }
};

// Figure 10 on one wedge of a fan: centre c and its ring r[lo..hi] in
// counter-clockwise order; the spokes c-r[lo+1] .. c-r[hi-1] are the cluster.
// Iterative form of the paper's repeat-until: each round splits the cluster
// spokes, collapses their midpoints into a new centre q and drops the two
// outer spokes; `added` collects the new vertices.
void quadrangulate_wedge(Builder& b, std::uint32_t c, const std::vector<std::uint32_t>& r, std::size_t lo,
                         std::size_t hi, std::vector<std::uint32_t>& added) {
  while (hi - lo - 1 >= 2) {
    OpenMesh::Vec3d mean(0, 0, 0);
    for (std::size_t i = lo + 1; i < hi; ++i) mean += b.position[r[i]];
    mean /= double(hi - lo - 1);
    const std::uint32_t q = b.add_vertex(0.5 * (b.position[c] + mean));
    added.push_back(q);
    // The outer triangles (c, r[lo], r[lo+1]) and (c, r[hi-1], r[hi]) each
    // gained the collapsed midpoint: quads.
    b.face({c, r[lo], r[lo + 1], q});
    b.face({c, q, r[hi - 1], r[hi]});
    c = q;
    ++lo;
    --hi;
  }
  if (hi - lo - 1 == 1)
    b.face({c, r[lo], r[lo + 1], r[hi]});  // the last spoke removed: its two triangles merge
  else
    b.face({c, r[lo], r[hi]});  // no spoke left: one triangle stays
}

}  // namespace

PolygonArrays quadrangulate_poles(const Mesh& pam) {
  const PolyMesh& m = pam.poly();
  const Structure& st = pam.structure();
  Builder b;
  b.position.reserve(m.n_vertices() + 8 * st.poles.size());
  for (VH v : m.vertices()) b.position.push_back(m.point(v));

  std::vector<std::uint8_t> replaced_pole(m.n_vertices(), 0);
  for (std::uint32_t p : st.poles)
    if (m.valence(VH(int(p))) >= 5) replaced_pole[p] = 1;
  // Faces of no replaced fan, in order.
  for (FH f : m.faces()) {
    bool in_fan = false;
    for (VH v : m.fv_range(f)) in_fan |= replaced_pole[std::size_t(v.idx())] != 0;
    if (in_fan) continue;
    std::uint32_t n = 0;
    for (VH v : m.fv_range(f)) b.indices.push_back(std::uint32_t(v.idx())), ++n;
    b.sizes.push_back(n);
  }

  std::vector<std::uint32_t> added;
  std::vector<std::size_t> pole_of_added;           // index into `fans`
  std::vector<std::vector<std::array<std::uint32_t, 3>>> fans;  // original triangles per pole
  for (std::uint32_t p : st.poles) {
    if (!replaced_pole[p]) continue;
    const VH pv{int(p)};
    // Ring in counter-clockwise order: triangle i is (p, ring[i], ring[i+1]).
    std::vector<std::uint32_t> ring;
    const HH start = m.halfedge_handle(pv);
    HH h = start;
    do {
      ring.push_back(std::uint32_t(m.to_vertex_handle(h).idx()));
      h = m.ccw_rotated_halfedge_handle(h);
    } while (h != start);
    const std::size_t k = ring.size();
    std::vector<std::array<std::uint32_t, 3>> fan;
    for (std::size_t i = 0; i < k; ++i) fan.push_back({p, ring[i], ring[(i + 1) % k]});
    // The divider: the shortest spoke, so the quads next to it are the
    // flattest (the prototype's choice).
    std::size_t d = 0;
    for (std::size_t i = 1; i < k; ++i)
      if ((m.point(VH(int(ring[i]))) - m.point(pv)).sqrnorm() < (m.point(VH(int(ring[d]))) - m.point(pv)).sqrnorm())
        d = i;
    std::vector<std::uint32_t> r(k + 1);
    for (std::size_t i = 0; i <= k; ++i) r[i] = ring[(d + i) % k];  // r[0] = r[k]: the divider
    const std::size_t n = k - 2, ccw = (n + 1) / 2;
    quadrangulate_wedge(b, p, r, 0, ccw + 1, added);  // the ceil(n/2) spokes after the divider
    quadrangulate_wedge(b, p, r, ccw + 1, k, added);  // the floor(n/2) before it
    pole_of_added.resize(added.size(), fans.size());
    fans.push_back(std::move(fan));
  }

  // Spread the new vertices (uniform Laplacian, Jacobi sweeps over the new
  // vertices only; the pole and the rings hold them in place), then put each
  // back on its fan: the fan's triangles are the surface being re-meshed.
  if (!added.empty()) {
    std::vector<std::int32_t> slot(b.position.size(), -1);
    for (std::size_t i = 0; i < added.size(); ++i) slot[added[i]] = std::int32_t(i);
    std::vector<std::vector<std::uint32_t>> nbr(added.size());
    std::size_t at = 0;
    for (std::uint32_t s : b.sizes) {
      for (std::uint32_t j = 0; j < s; ++j) {
        const std::uint32_t u = b.indices[at + j], w = b.indices[at + (j + 1) % s];
        if (slot[u] >= 0) nbr[std::size_t(slot[u])].push_back(w);
        if (slot[w] >= 0) nbr[std::size_t(slot[w])].push_back(u);
      }
      at += s;
    }
    for (auto& list : nbr) {  // every edge is seen from both of its faces
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    std::vector<OpenMesh::Vec3d> next(added.size());
    for (int sweep = 0; sweep < kSmoothingSweeps; ++sweep) {
      for (std::size_t i = 0; i < added.size(); ++i) {
        OpenMesh::Vec3d mean(0, 0, 0);
        for (std::uint32_t w : nbr[i]) mean += b.position[w];
        next[i] = mean / double(nbr[i].size());
      }
      for (std::size_t i = 0; i < added.size(); ++i) b.position[added[i]] = next[i];
    }
    for (std::size_t i = 0; i < added.size(); ++i) {
      const OpenMesh::Vec3d& x = b.position[added[i]];
      const Eigen::Vector3d e(x[0], x[1], x[2]);
      auto eig = [&](std::uint32_t v) {
        const OpenMesh::Vec3d& y = b.position[v];
        return Eigen::Vector3d(y[0], y[1], y[2]);
      };
      Eigen::Vector3d best = e;
      double best_d = INFINITY;
      for (const auto& t : fans[pole_of_added[i]]) {
        const Eigen::Vector3d c = closest_point_on_triangle(e, eig(t[0]), eig(t[1]), eig(t[2]));
        if ((c - e).squaredNorm() < best_d) best_d = (c - e).squaredNorm(), best = c;
      }
      b.position[added[i]] = OpenMesh::Vec3d(best[0], best[1], best[2]);
    }
  }

  PolygonArrays out;
  out.positions.reserve(3 * b.position.size());
  for (const auto& x : b.position) out.positions.insert(out.positions.end(), {x[0], x[1], x[2]});
  out.sizes = std::move(b.sizes);
  out.indices = std::move(b.indices);
  return out;
}

}  // namespace pam
