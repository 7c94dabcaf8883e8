// libpam/convert — the dual of the pre-dual mesh (§4).
#include "convert/dual_mesh.h"

#include "convert/surface_distance.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <limits>

namespace pam {
namespace {

// Moves p (on triangle tri of the surface) across the surface until the
// field there lies in [low, high]: steps along the gradient of the linear
// interpolant of its triangle, each followed by the projection back onto the
// surface. The closest point to a centroid can land beyond one of the band's
// curves (the centroid sags inside the surface by the square of the spacing
// over the curvature radius, and the projection moves it along the normal,
// which is not level where the surface tilts): across a band thinner than
// that sag, the rib vertex then sits on the wrong side of a curve, and the
// quads of that curve fold over it. A few steps, as the projection changes
// the field only by the part of the step off the triangle's plane.
Eigen::Vector3d keep_in_band(const TriangleMesh& mesh, const Eigen::VectorXd& f, const TriangleIndex& surface,
                             Eigen::Vector3d p, int tri, double low, double high) {
  for (int step = 0; step < 4 && tri >= 0; ++step) {
    const int i = mesh.triangles(tri, 0), j = mesh.triangles(tri, 1), k = mesh.triangles(tri, 2);
    const Eigen::Vector3d a = mesh.positions.row(i).transpose(), b = mesh.positions.row(j).transpose(),
                          c = mesh.positions.row(k).transpose();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double nn = n.squaredNorm();
    if (!(nn > 0)) break;
    const Eigen::Vector3d g = n.cross(f[i] * (c - b) + f[j] * (a - c) + f[k] * (b - a)) / nn;
    const double value = f[i] + g.dot(p - a), gg = g.squaredNorm();
    if ((value >= low && value <= high) || !(gg > 0)) break;
    const Eigen::Vector3d q = p + (std::clamp(value, low, high) - value) / gg * g;
    // Still on the triangle (most steps, being short): on the surface as it is.
    const Eigen::Vector3d d = q - a;
    const double u = n.dot((c - b).cross(q - b)), v = n.dot((a - c).cross(q - c)), w = n.dot((b - a).cross(d));
    if (u >= 0 && v >= 0 && w >= 0) return q;
    p = surface.closest(q, &tri, tri);
  }
  return p;
}

// Rib vertices r with want(r), placed into positions (3 per rib vertex).
template <class Want>
void place(const TriangleMesh& mesh, const Eigen::VectorXd& f, const TriangleIndex& surface, const Front& fr,
           Want&& want, std::vector<double>& positions, ProgressTicker& progress) {
  const std::size_t nr = fr.rib_pole.size();
  for (std::size_t r = 0; r < nr; ++r) {
    if ((r & 255) == 0) progress.poll();
    if (!want(r)) continue;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    int tri = -1;
    if (fr.rib_pole[r] >= 0) {
      p = mesh.positions.row(fr.rib_pole[r]).transpose();
    } else {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      int count = 0;
      for (std::uint32_t i = fr.rib_begin[r]; i < fr.rib_begin[r + 1]; ++i) {
        const CurveGap g = fr.rib_gaps[i];
        const std::uint32_t n = fr.count[g.curve], base = fr.sample_base[g.curve];
        for (std::uint32_t k : {(g.gap + n - 1) % n, g.gap}) {
          centroid += fr.sample_point[base + k];
          ++count;
        }
      }
      centroid /= count;
      // The samples' own triangles first; where curves pass a saddle or wrap
      // a fold they can lie across a gap from the centroid, and then the
      // closest point of the whole surface is taken.
      double spread = 0, best = std::numeric_limits<double>::infinity();
      std::array<std::uint32_t, 16> tested;
      std::size_t ntested = 0;
      for (std::uint32_t i = fr.rib_begin[r]; i < fr.rib_begin[r + 1]; ++i) {
        const CurveGap g = fr.rib_gaps[i];
        const std::uint32_t n = fr.count[g.curve], base = fr.sample_base[g.curve];
        for (std::uint32_t k : {(g.gap + n - 1) % n, g.gap}) {
          spread = std::max(spread, (fr.sample_point[base + k] - centroid).squaredNorm());
          const std::uint32_t t = fr.sample_triangle[base + k];
          // Neighbouring samples often share a triangle: test each once
          // (a repeat could not lower `best`).
          if (std::find(tested.begin(), tested.begin() + ntested, t) != tested.begin() + ntested) continue;
          if (ntested < tested.size()) tested[ntested++] = t;
          const Eigen::Vector3d q = closest_point_on_triangle(centroid, mesh.positions.row(mesh.triangles(t, 0)).transpose(),
                                                              mesh.positions.row(mesh.triangles(t, 1)).transpose(),
                                                              mesh.positions.row(mesh.triangles(t, 2)).transpose());
          if (const double d = (q - centroid).squaredNorm(); d < best) best = d, p = q, tri = int(t);
        }
      }
      if (best > 0.01 * spread) p = surface.closest(centroid, &tri, tri);
      p = keep_in_band(mesh, f, surface, p, tri, fr.rib_low[r], fr.rib_high[r]);
    }
    for (int k = 0; k < 3; ++k) positions[3 * r + k] = p[k];
  }
}

}  // namespace

void place_rib_vertices(const TriangleMesh& mesh, const Eigen::VectorXd& f, const TriangleIndex& surface,
                        const Front& fr, const std::vector<bool>& placed, PolygonArrays& polygons,
                        ProgressTicker* ticker) {
  ProgressTicker none;
  place(mesh, f, surface, fr, [&](std::size_t r) { return !placed[r]; }, polygons.positions,
        ticker ? *ticker : none);
}

PolygonArrays dual_mesh(const TriangleMesh& mesh, const Eigen::VectorXd& f, const TriangleIndex& surface,
                        const Front& fr, ProgressTicker* ticker, const std::vector<bool>* only) {
  ProgressTicker none;
  ProgressTicker& progress = ticker ? *ticker : none;
  PolygonArrays out;
  out.positions.assign(3 * fr.rib_pole.size(), 0.0);
  if (only)
    place(mesh, f, surface, fr, [&](std::size_t r) { return bool((*only)[r]); }, out.positions, progress);
  else
    place(mesh, f, surface, fr, [](std::size_t) { return true; }, out.positions, progress);
  const std::size_t ncurves = fr.count.size();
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
    }
  }
  return out;
}

}  // namespace pam
