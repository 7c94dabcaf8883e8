// libpam/process — refitting (§5).
#include "process/refit.h"

#include "convert/surface_distance.h"
#include "convert/triangle_topology.h"
#include "mesh/build_mesh.h"
#include "mesh/progress.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace pam {

namespace {

// One round of the least-squares normal fit (see refit.h). Every sample s
// with closest point c on a PAM triangle asks that triangle's corners to
// move by (s - c) along their normals, weighted by c's barycentrics; each
// free vertex takes the weighted mean of its requests, clamped to half its
// shortest edge so a round can never fold a face. Source samples: its
// vertices (they see features the PAM cuts off); PAM samples: face centres
// (they see where the PAM bulges out or sags in), pulling their corners
// equally.
void normal_fit_round(std::vector<Eigen::Vector3d>& x, PolygonArrays& faces, const std::vector<bool>& fixed,
                      const TriangleMesh& source, const TriangleIndex& source_index,
                      const std::vector<double>& reach, std::vector<int>& sample_hint, std::vector<int>& centre_hint,
                      ProgressTicker& ticker) {
  const std::size_t nv = x.size();
  faces.positions.resize(3 * nv);
  for (std::size_t v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) faces.positions[3 * v + std::size_t(c)] = x[v][c];
  const TriangleMesh pt = fan_triangulation(faces);
  const TriangleIndex pam_index(pt);
  ticker.poll();
  auto corner = [&](Eigen::Index t, int k) { return x[std::size_t(pt.triangles(t, k))]; };
  std::vector<Eigen::Vector3d> normal(nv, Eigen::Vector3d::Zero());
  for (Eigen::Index t = 0; t < pt.triangles.rows(); ++t) {
    const Eigen::Vector3d n = (corner(t, 1) - corner(t, 0)).cross(corner(t, 2) - corner(t, 0));
    for (int k = 0; k < 3; ++k) normal[std::size_t(pt.triangles(t, k))] += n;  // area-weighted
  }
  for (auto& n : normal)
    if (n.squaredNorm() > 0) n.normalize();
  std::vector<double> request(nv, 0), weight(nv, 0);
  auto pull = [&](const Eigen::Vector3d& target, Eigen::Index t, const Eigen::Vector3d& c) {
    const Eigen::Vector3d a = corner(t, 0), b = corner(t, 1), d = corner(t, 2);
    const Eigen::Vector3d n = (b - a).cross(d - a);
    const double area2 = n.squaredNorm();
    if (!(area2 > 0)) return;
    const double wa = (b - c).cross(d - c).dot(n) / area2, wb = (d - c).cross(a - c).dot(n) / area2;
    const double w[3] = {wa, wb, 1 - wa - wb};
    const Eigen::Vector3d r = target - c;
    for (int k = 0; k < 3; ++k) {
      const std::size_t v = std::size_t(pt.triangles(t, k));
      request[v] += w[k] * r.dot(normal[v]);
      weight[v] += w[k];
    }
  };
  // The connectivity never changes, so last round's answers are this
  // round's hints (the exact search then prunes almost everything).
  const Eigen::Index ns = source.positions.rows();
  sample_hint.resize(std::size_t(ns), -1);
  centre_hint.resize(faces.sizes.size(), -1);
  auto pull_from_source = [&](const Eigen::Vector3d& s, int& hint) {
    const Eigen::Vector3d c = pam_index.closest(s, &hint, hint);
    pull(s, hint, c);
  };
  for (Eigen::Index i = 0; i < ns; ++i) {
    if ((i & 255) == 0) ticker.poll();
    pull_from_source(source.positions.row(i), sample_hint[std::size_t(i)]);
  }
  // PAM side: one sample per face, its centre, pulling all its corners alike.
  std::size_t at = 0;
  for (std::size_t f = 0; f < faces.sizes.size(); ++f) {
    if ((f & 255) == 0) ticker.poll();
    const std::uint32_t n = faces.sizes[f];
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::uint32_t k = 0; k < n; ++k) c += x[faces.indices[at + k]];
    c /= double(n);
    int& hint = centre_hint[f];
    const Eigen::Vector3d r = source_index.closest(c, &hint, hint) - c;
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t v = faces.indices[at + k];
      request[v] += r.dot(normal[v]) / n;
      weight[v] += 1.0 / n;
    }
    at += n;
  }
  for (std::size_t v = 0; v < nv; ++v)
    if (!fixed[v] && weight[v] > 0) x[v] += std::clamp(request[v] / weight[v], -reach[v], reach[v]) * normal[v];
}

}  // namespace

void refit(Mesh& pam, const TriangleMesh& source, const RefitOptions& o) {
  if (o.iterations > 10000 || o.fit_rounds > 10000 || !(o.step > 0 && o.step <= 1))
    throw std::invalid_argument("refit: iterations and fit rounds must be at most 10000 and step in (0, 1]");
  // Progress: the projection and each relaxation iteration and fit round
  // count alike; loops poll every 256 vertices or samples.
  ProgressTicker ticker(o.progress);
  const double parts = 1.0 + o.iterations + o.fit_rounds;
  ticker.report(0);
  const TriangleIndex index(source);
  ticker.poll();
  PolyMesh& m = pam.poly();
  const std::size_t nv = m.n_vertices();
  std::vector<bool> fixed(nv, false);
  if (o.keep_poles)
    for (std::uint32_t p : pam.structure().poles) fixed[p] = true;
  std::vector<Eigen::Vector3d> x(nv), next(nv);
  std::vector<int> face(nv, -1);  // each vertex's source triangle: the next query's hint
  for (std::size_t v = 0; v < nv; ++v) {
    if ((v & 255) == 0) ticker.poll();
    const auto& p = m.point(VH(int(v)));
    x[v] = Eigen::Vector3d(p[0], p[1], p[2]);
    if (!fixed[v]) x[v] = index.closest(x[v], &face[v]);
  }
  for (std::uint32_t it = 0; it < o.iterations; ++it) {
    ticker.report((1.0 + it) / parts);
    for (std::size_t v = 0; v < nv; ++v) {
      if ((v & 255) == 0) ticker.poll();
      if (fixed[v]) {
        next[v] = x[v];
        continue;
      }
      const VH h{int(v)};
      Eigen::Vector3d mean = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
      int k = 0;
      for (VH w : m.vv_range(h)) mean += x[std::size_t(w.idx())], ++k;
      mean /= k;
      // Area-weighted normal from the current one-ring (the fan of edge pairs).
      for (HH e : m.voh_range(h)) {
        const Eigen::Vector3d a = x[std::size_t(m.to_vertex_handle(e).idx())] - x[v],
                              b = x[std::size_t(m.to_vertex_handle(m.next_halfedge_handle(m.opposite_halfedge_handle(e))).idx())] - x[v];
        normal += b.cross(a);
      }
      Eigen::Vector3d d = o.step * (mean - x[v]);
      if (normal.squaredNorm() > 0) d -= d.dot(normal.normalized()) * normal.normalized();
      next[v] = index.closest(x[v] + d, &face[v], face[v]);
    }
    std::swap(x, next);
  }
  if (o.fit_rounds > 0) {
    PolygonArrays faces;
    face_arrays(pam, faces.sizes, faces.indices);
    std::vector<double> reach(nv, INFINITY);
    for (EH e : m.edges()) {
      const HH h = m.halfedge_handle(e, 0);
      const std::size_t a = std::size_t(m.from_vertex_handle(h).idx()), b = std::size_t(m.to_vertex_handle(h).idx());
      const double half = 0.5 * (x[a] - x[b]).norm();
      reach[a] = std::min(reach[a], half);
      reach[b] = std::min(reach[b], half);
    }
    std::vector<int> sample_hint, centre_hint;
    for (std::uint32_t round = 0; round < o.fit_rounds; ++round) {
      ticker.report((1.0 + o.iterations + round) / parts);
      normal_fit_round(x, faces, fixed, source, index, reach, sample_hint, centre_hint, ticker);
    }
  }
  ticker.report(1);
  for (std::size_t v = 0; v < nv; ++v) pam.set_point(VH(int(v)), OpenMesh::Vec3d(x[v][0], x[v][1], x[v][2]));
}

}  // namespace pam
