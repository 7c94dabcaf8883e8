// libpam/io — triangles, normals and node colours for drawing a PAM (see
// render_buffer.h).
#include "io/render_buffer.h"

#include <cmath>

namespace pam {
namespace {

// sRGB in [0,1] to the linear values glTF vertex colours are defined in.
float srgb_to_linear(double c) {
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

std::array<double, 3> hsv_to_rgb(double h, double s, double v) {
  const double h6 = (h - std::floor(h)) * 6.0;
  const int sector = static_cast<int>(h6) % 6;
  const double f = h6 - std::floor(h6);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (sector) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

}  // namespace

std::array<float, 3> region_color(std::uint32_t id, RegionKind kind) {
  constexpr double kInversePhi = 0.6180339887498949;
  const double hue = std::fmod(0.13 + kInversePhi * id, 1.0);
  const bool polar = kind == RegionKind::Polar;
  const auto rgb = hsv_to_rgb(hue, polar ? 0.35 : 0.75, polar ? 1.0 : 0.85);
  return {srgb_to_linear(rgb[0]), srgb_to_linear(rgb[1]), srgb_to_linear(rgb[2])};
}

std::vector<std::array<float, 3>> node_colors(const Skeleton& skeleton) {
  std::vector<std::array<float, 3>> out(skeleton.node_kind.size());
  for (std::uint32_t n = 0; n < out.size(); ++n)
    out[n] = region_color(n, skeleton.node_kind[n] == NodeKind::Pole ? RegionKind::Polar : RegionKind::Annular);
  return out;
}

void append_face_triangles(std::span<const std::uint32_t> corners, std::span<const OpenMesh::Vec3d> p,
                           std::vector<std::uint32_t>& out) {
  const std::size_t k = corners.size();
  if (k == 4 && (p[0] - p[2]).sqrnorm() > (p[1] - p[3]).sqrnorm()) {
    // The 1-3 diagonal is shorter: split along it.
    out.insert(out.end(), {corners[0], corners[1], corners[3]});
    out.insert(out.end(), {corners[1], corners[2], corners[3]});
  } else {
    for (std::size_t i = 1; i + 1 < k; ++i) out.insert(out.end(), {corners[0], corners[i], corners[i + 1]});
  }
}

std::vector<std::uint32_t> render_triangles(const Mesh& mesh) {
  const PolyMesh& poly = mesh.poly();
  std::vector<std::uint32_t> out, corners;
  std::vector<OpenMesh::Vec3d> p;
  out.reserve(6 * poly.n_faces());
  for (const FH f : poly.faces()) {
    corners.clear();
    p.clear();
    for (const VH v : poly.fv_range(f)) {
      corners.push_back(static_cast<std::uint32_t>(v.idx()));
      p.push_back(poly.point(v));
    }
    append_face_triangles(corners, p, out);
  }
  return out;
}

std::vector<OpenMesh::Vec3d> render_normals(const Mesh& mesh) {
  const PolyMesh& poly = mesh.poly();
  std::vector<OpenMesh::Vec3d> n(poly.n_vertices(), OpenMesh::Vec3d(0, 0, 0));
  std::vector<OpenMesh::Vec3d> p;
  for (const FH f : poly.faces()) {
    p.clear();
    for (const VH v : poly.fv_range(f)) p.push_back(poly.point(v));
    // Newell's normal: twice the area times the unit normal, also for a
    // non-planar quad.
    OpenMesh::Vec3d nf(0, 0, 0);
    for (std::size_t i = 0; i < p.size(); ++i) nf += OpenMesh::cross(p[i], p[(i + 1) % p.size()]);
    for (const VH v : poly.fv_range(f)) n[static_cast<std::size_t>(v.idx())] += nf;
  }
  for (OpenMesh::Vec3d& x : n) {
    const double len = x.norm();
    x = len > 0 && std::isfinite(len) ? x / len : OpenMesh::Vec3d(0, 0, 1);
  }
  return n;
}

}  // namespace pam
