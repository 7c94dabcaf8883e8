// libpam/process — polar subdivision (§5).
#include "process/polar_subdivision.h"

#include "mesh/build_mesh.h"
#include "mesh/validate.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace pam {

Mesh polar_subdivide(const Mesh& pam, ProgressTicker* ticker) {
  ProgressTicker none;
  ProgressTicker& progress = ticker ? *ticker : none;
  if (Violation v = validate(pam)) throw std::invalid_argument("polar subdivision needs a valid PAM: " + v.message);
  progress.set(0.1);
  const PolyMesh& m = pam.poly();
  const std::size_t nv = m.n_vertices(), ne = m.n_edges();
  // Linear refinement: original vertices, edge midpoints, then per face its
  // centre (quads) or the midpoint of its new pole spine (fan triangles).
  std::vector<OpenMesh::Vec3d> p;
  p.reserve(nv + ne + m.n_faces());
  for (std::size_t v = 0; v < nv; ++v) p.push_back(m.point(VH(int(v))));
  for (std::size_t e = 0; e < ne; ++e) {
    const HH h = m.halfedge_handle(EH(int(e)), 0);
    p.push_back(0.5 * (m.point(m.from_vertex_handle(h)) + m.point(m.to_vertex_handle(h))));
  }
  auto mid = [&](HH h) { return std::uint32_t(nv + std::size_t(m.edge_handle(h).idx())); };
  std::vector<std::uint32_t> sizes, indices;
  sizes.reserve(4 * m.n_faces());
  indices.reserve(16 * m.n_faces());
  std::int64_t seed_a = -1, seed_b = -1;  // one rib of the result, to fix the labelling
  auto face = [&](std::initializer_list<std::uint32_t> f) {
    sizes.push_back(std::uint32_t(f.size()));
    indices.insert(indices.end(), f);
  };
  for (FH f : m.faces()) {
    if ((f.idx() & 255) == 0) progress.poll();
    HH hs[4];
    int n = 0;
    for (HH h : m.fh_range(f)) hs[n++] = h;
    if (n == 4) {
      OpenMesh::Vec3d c(0, 0, 0);
      for (int i = 0; i < 4; ++i) c += 0.25 * m.point(m.from_vertex_handle(hs[i]));
      const std::uint32_t centre = std::uint32_t(p.size());
      p.push_back(c);
      // Corner i: v_i, midpoint of the edge leaving it, centre, midpoint of the edge arriving.
      for (int i = 0; i < 4; ++i)
        face({std::uint32_t(m.from_vertex_handle(hs[i]).idx()), mid(hs[i]), centre, mid(hs[(i + 3) % 4])});
      if (seed_a < 0) {
        // The half of a rib edge is a rib.
        const HH r = pam.is_rib(m.edge_handle(hs[0])) ? hs[0] : hs[1];
        seed_a = m.from_vertex_handle(r).idx();
        seed_b = mid(r);
      }
    } else {
      // A fan triangle: its rib lies opposite the pole.
      int r = 0;
      while (!pam.is_rib(m.edge_handle(hs[r]))) ++r;
      const HH rib = hs[r], spine_out = hs[(r + 1) % 3], spine_in = hs[(r + 2) % 3];
      const std::uint32_t a = std::uint32_t(m.from_vertex_handle(rib).idx()), b = std::uint32_t(m.to_vertex_handle(rib).idx()),
                          pole = std::uint32_t(m.to_vertex_handle(spine_out).idx());
      const std::uint32_t mr = mid(rib), sa = mid(spine_in), sb = mid(spine_out);
      const std::uint32_t sm = std::uint32_t(p.size());
      p.push_back(0.5 * (m.point(VH(int(pole))) + p[mr]));
      // Triangle (pole, a, b) split at the rib midpoint, then at the spine midpoints.
      face({pole, sa, sm});
      face({sa, a, mr, sm});
      face({pole, sm, sb});
      face({sm, mr, b, sb});
    }
  }
  std::vector<double> flat(3 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) flat[3 * i + std::size_t(k)] = p[i][k];
  LabelOptions seed;
  seed.seed_a = seed_a;
  seed.seed_b = seed_b;
  seed.seed_kind = EdgeKind::Rib;
  progress.set(0.3);
  Mesh out = build_pam(flat, sizes, indices, seed, false, ticker);
  progress.set(0.8);

  // Smoothing from the linear positions.
  PolyMesh& o = out.poly();
  const Structure& st = out.structure();
  std::vector<OpenMesh::Vec3d> q(p.size());
  for (VH v : o.vertices()) {
    if ((v.idx() & 255) == 0) progress.poll();
    const OpenMesh::Vec3d x = p[std::size_t(v.idx())];
    OpenMesh::Vec3d others(0, 0, 0);
    for (FH f : o.vf_range(v))
      for (VH w : o.fv_range(f))
        if (w != v) others += p[std::size_t(w.idx())];
    const double n = double(o.valence(v));
    q[std::size_t(v.idx())] = (1 - 3 / n) * x + others / (n * n);
  }
  // Poles and their first rings.
  for (std::uint32_t pole : st.poles) {
    const VH v{int(pole)};
    std::vector<std::uint32_t> ring;
    for (VH w : o.vv_range(v)) ring.push_back(std::uint32_t(w.idx()));
    const std::size_t n = ring.size();
    OpenMesh::Vec3d mean(0, 0, 0);
    for (std::uint32_t w : ring) mean += p[w] / double(n);
    q[pole] = 0.5 * p[pole] + 0.5 * mean;
    for (std::size_t j = 0; j < n; ++j) {
      OpenMesh::Vec3d s(0, 0, 0);
      for (std::size_t k = 0; k < n; ++k) {
        const double t = 2 * std::numbers::pi * double(k) / double(n);
        s += (1 + 2 * std::cos(t) + std::cos(2 * t)) / double(n) * p[ring[(j + k) % n]];
      }
      q[ring[j]] = s;
    }
  }
  for (VH v : o.vertices()) out.set_point(v, q[std::size_t(v.idx())]);
  return out;
}

}  // namespace pam
