// libpam/convert — quads and convex polygons into triangles
// (polygon_triangulation.h).
#include "convert/polygon_triangulation.h"

#include "convert/convert_error.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace pam {
namespace {

[[noreturn]] void invalid(const std::string& m) {
  throw ConvertError(ConvertErrorKind::InvalidArgument, m);
}

}  // namespace

TriangleMesh triangulate_polygons(const PolygonArrays& a, std::uint32_t* split_faces) {
  if (a.positions.size() % 3 != 0) invalid("positions must hold 3 values per vertex");
  const std::size_t nv = a.positions.size() / 3;
  std::size_t corners = 0, tris = 0;
  for (std::size_t f = 0; f < a.sizes.size(); ++f) {
    if (a.sizes[f] < 3)
      invalid("face " + std::to_string(f) + " has " + std::to_string(a.sizes[f]) +
              " corners (fewer than 3)");
    corners += a.sizes[f];
    tris += a.sizes[f] - 2;
  }
  if (corners != a.indices.size()) invalid("face sizes and indices disagree");
  for (std::size_t i = 0, f = 0, at = 0; i < a.indices.size(); ++i) {
    while (i >= at + a.sizes[f]) at += a.sizes[f++];
    if (a.indices[i] >= nv)
      invalid("face " + std::to_string(f) + " uses vertex " + std::to_string(a.indices[i]) +
              ", out of range");
  }
  TriangleMesh t;
  t.positions.resize(Eigen::Index(nv), 3);
  for (std::size_t v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c)
      t.positions(Eigen::Index(v), c) = a.positions[3 * v + std::size_t(c)];
  t.triangles.resize(Eigen::Index(tris), 3);
  auto P = [&](std::uint32_t v) {
    return Eigen::Vector3d(t.positions.row(Eigen::Index(v)).transpose());
  };
  Eigen::Index row = 0;
  std::uint32_t split = 0;
  std::vector<std::uint32_t> poly;
  for (std::size_t f = 0, at = 0; f < a.sizes.size(); at += a.sizes[f], ++f) {
    const std::uint32_t k = a.sizes[f];
    const std::uint32_t* c = a.indices.data() + at;
    if (k == 3) {
      t.triangles.row(row++) << int(c[0]), int(c[1]), int(c[2]);
      continue;
    }
    ++split;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();  // Newell normal
    for (std::uint32_t i = 0; i < k; ++i) n += P(c[i]).cross(P(c[(i + 1) % k]));
    auto faces_n = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
      return (P(y) - P(x)).cross(P(z) - P(x)).dot(n) > 0;
    };
    if (k == 4) {
      // Diagonal 0-2 or 1-3: valid when both halves face n; shorter first.
      const bool ok02 = faces_n(c[0], c[1], c[2]) && faces_n(c[0], c[2], c[3]);
      const bool ok13 = faces_n(c[1], c[2], c[3]) && faces_n(c[1], c[3], c[0]);
      const bool short02 = (P(c[0]) - P(c[2])).squaredNorm() <= (P(c[1]) - P(c[3])).squaredNorm();
      if ((ok02 && (short02 || !ok13)) || (!ok02 && !ok13 && short02)) {
        t.triangles.row(row++) << int(c[0]), int(c[1]), int(c[2]);
        t.triangles.row(row++) << int(c[0]), int(c[2]), int(c[3]);
      } else {
        t.triangles.row(row++) << int(c[1]), int(c[2]), int(c[3]);
        t.triangles.row(row++) << int(c[1]), int(c[3]), int(c[0]);
      }
      continue;
    }
    for (std::uint32_t i = 0; i < k; ++i)
      if (!faces_n(c[(i + k - 1) % k], c[i], c[(i + 1) % k]))
        invalid("face " + std::to_string(f) + " (" + std::to_string(k) +
                " corners) is not convex; split it into convex polygons before converting");
    // Cut off the corner of the shortest diagonal until a triangle is left.
    poly.assign(c, c + k);
    while (poly.size() > 3) {
      const std::size_t m = poly.size();
      std::size_t best = 0;
      double shortest = INFINITY;
      for (std::size_t i = 0; i < m; ++i) {
        const double l = (P(poly[(i + m - 1) % m]) - P(poly[(i + 1) % m])).squaredNorm();
        if (l < shortest) shortest = l, best = i;
      }
      t.triangles.row(row++) << int(poly[(best + m - 1) % m]), int(poly[best]),
          int(poly[(best + 1) % m]);
      poly.erase(poly.begin() + std::ptrdiff_t(best));
    }
    t.triangles.row(row++) << int(poly[0]), int(poly[1]), int(poly[2]);
  }
  if (split_faces) *split_faces = split;
  return t;
}

}  // namespace pam
