// libpam/process — refitting (§5).
#include "process/refit.h"

#include "convert/surface_distance.h"

#include <Eigen/Geometry>

#include <stdexcept>
#include <vector>

namespace pam {

void refit(Mesh& pam, const TriangleMesh& source, const RefitOptions& o) {
  if (o.iterations > 10000 || !(o.step > 0 && o.step <= 1))
    throw std::invalid_argument("refit: iterations must be at most 10000 and step in (0, 1]");
  const TriangleIndex index(source);
  PolyMesh& m = pam.poly();
  const std::size_t nv = m.n_vertices();
  std::vector<bool> fixed(nv, false);
  if (o.keep_poles)
    for (std::uint32_t p : pam.structure().poles) fixed[p] = true;
  std::vector<Eigen::Vector3d> x(nv), next(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& p = m.point(VH(int(v)));
    x[v] = Eigen::Vector3d(p[0], p[1], p[2]);
    if (!fixed[v]) x[v] = index.closest(x[v]);
  }
  for (std::uint32_t it = 0; it < o.iterations; ++it) {
    for (std::size_t v = 0; v < nv; ++v) {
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
      next[v] = index.closest(x[v] + d);
    }
    std::swap(x, next);
  }
  for (std::size_t v = 0; v < nv; ++v) pam.set_point(VH(int(v)), OpenMesh::Vec3d(x[v][0], x[v][1], x[v][2]));
}

}  // namespace pam
