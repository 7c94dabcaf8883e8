// libpam/convert — the dual of the pre-dual mesh (§4).
#include "convert/dual_mesh.h"

#include "convert/surface_distance.h"

#include <cstdio>
#include <cstdlib>
#include <limits>

namespace pam {

PolygonArrays dual_mesh(const TriangleMesh& mesh, const Front& fr) {
  PolygonArrays out;
  const std::size_t nr = fr.rib_pole.size();
  out.positions.resize(3 * nr);
  std::vector<std::uint32_t> near;
  const TriangleIndex index(mesh);
  for (std::size_t r = 0; r < nr; ++r) {
    Eigen::Vector3d p;
    if (fr.rib_pole[r] >= 0) {
      p = mesh.positions.row(fr.rib_pole[r]).transpose();
    } else {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      near.clear();
      int count = 0;
      for (std::uint32_t i = fr.rib_begin[r]; i < fr.rib_begin[r + 1]; ++i) {
        const CurveGap g = fr.rib_gaps[i];
        const std::uint32_t n = fr.count[g.curve], base = fr.sample_base[g.curve];
        for (std::uint32_t k : {(g.gap + n - 1) % n, g.gap}) {
          centroid += fr.sample_point[base + k];
          near.push_back(fr.sample_triangle[base + k]);
          ++count;
        }
      }
      centroid /= count;
      // The closest point of the whole surface: where curves pass a saddle
      // or wrap a sharp fold, the samples' own triangles can lie across a gap.
      p = index.closest(centroid);
    }
    for (int k = 0; k < 3; ++k) out.positions[3 * r + k] = p[k];
  }
  const std::size_t ncurves = fr.count.size();
  double dbg[4] = {0, 0, 0, 0};
  Eigen::Vector3d dbgp[4];
  out.sizes.reserve(fr.sample_point.size());
  out.indices.reserve(4 * fr.sample_point.size());
  for (std::size_t c = 0; c < ncurves; ++c) {
    const std::uint32_t n = fr.count[c], base = fr.sample_base[c];
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t k1 = (k + 1) % n;
      // The curve runs with its high side on the left, so lower gaps then
      // upper gaps backwards is counter-clockwise seen from outside.
      const std::uint32_t l0 = fr.gap_vertex[0][base + k], l1 = fr.gap_vertex[0][base + k1],
                          u1 = fr.gap_vertex[1][base + k1], u0 = fr.gap_vertex[1][base + k];
      if (l0 == l1 && u0 == u1)
        throw ConvertError(ConvertErrorKind::Failed, "a level curve lies between two poles (too few slices)");
      if (l0 == l1) out.indices.insert(out.indices.end(), {l0, u1, u0});
      else if (u0 == u1) out.indices.insert(out.indices.end(), {l0, l1, u0});
      else out.indices.insert(out.indices.end(), {l0, l1, u1, u0});
      out.sizes.push_back(l0 == l1 || u0 == u1 ? 3 : 4);
      if (std::getenv("PAMESH_DEBUG_FACES")) {
        Eigen::Vector3d cen = Eigen::Vector3d::Zero();
        int kind = 0;
        for (std::uint32_t v : {l0, l1, u1, u0}) {
          cen += Eigen::Vector3d(out.positions[3 * v], out.positions[3 * v + 1], out.positions[3 * v + 2]) / 4;
          kind = std::max<int>(kind, fr.rib_kind[v]);
        }
        const double d = (index.closest(cen) - cen).norm();
        if (d > dbg[kind]) dbg[kind] = d, dbgp[kind] = cen;
      }
    }
  }
  if (std::getenv("PAMESH_DEBUG_FACES"))
    for (int k = 0; k < 4; ++k) std::fprintf(stderr, "kind %d max face error %.5f at %.3f %.3f %.3f\n", k, dbg[k], dbgp[k][0], dbgp[k][1], dbgp[k][2]);
  return out;
}

}  // namespace pam
