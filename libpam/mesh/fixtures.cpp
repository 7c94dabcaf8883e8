// libpam/mesh — the PAMs of Figure 4, as polygon arrays and as labelled meshes.
#include "mesh/fixtures.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pam {
namespace {

constexpr double kPi = std::numbers::pi;

void push(PolygonArrays& a, const Eigen::Vector3d& p) {
  a.positions.insert(a.positions.end(), {p.x(), p.y(), p.z()});
}
void face(PolygonArrays& a, std::initializer_list<std::uint32_t> v) {
  a.sizes.push_back(std::uint32_t(v.size()));
  a.indices.insert(a.indices.end(), v);
}
Mesh build(const PolygonArrays& a, const LabelOptions& o = {}) {
  return build_pam(a.positions, a.sizes, a.indices, o);
}

}  // namespace

PolygonArrays capsule_polygons(std::uint32_t R, std::uint32_t S, double radius, double length) {
  if (R < 1 || S < 3) throw std::invalid_argument("capsule needs rib_loops >= 1 and spines >= 3");
  if (!(radius > 0) || !(length > 0) || !std::isfinite(radius) || !std::isfinite(length))
    throw std::invalid_argument("capsule radius and length must be positive and finite");
  PolygonArrays a;
  const double h = length / 2;
  // Vertex 0 is the south pole, then loop i (from the south) vertex j at
  // 1 + i*S + j, then the north pole. Loops sit on an ellipsoid.
  push(a, {0, 0, -h});
  for (std::uint32_t i = 0; i < R; ++i) {
    const double theta = kPi * (i + 1) / (R + 1);
    for (std::uint32_t j = 0; j < S; ++j) {
      const double phi = 2 * kPi * j / S;
      push(a, {radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
               -h * std::cos(theta)});
    }
  }
  push(a, {0, 0, h});
  const std::uint32_t north = 1 + R * S;
  auto at = [&](std::uint32_t i, std::uint32_t j) { return 1 + i * S + (j % S); };
  for (std::uint32_t j = 0; j < S; ++j) face(a, {0, at(0, j + 1), at(0, j)});
  for (std::uint32_t i = 0; i + 1 < R; ++i)
    for (std::uint32_t j = 0; j < S; ++j) face(a, {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
  for (std::uint32_t j = 0; j < S; ++j) face(a, {north, at(R - 1, j), at(R - 1, j + 1)});
  return a;
}

Mesh make_capsule(std::uint32_t rib_loops, std::uint32_t spines, double radius, double length) {
  // With a single rib loop the capsule is a bipyramid, which only a seed
  // disambiguates (Figure 4c); the edge 1-2 lies on the first rib loop.
  return build(capsule_polygons(rib_loops, spines, radius, length), {1, 2, EdgeKind::Rib});
}

PolygonArrays branch_polygons(std::uint32_t R, std::uint32_t S, double radius, double length) {
  if (R < 1 || S < 3) throw std::invalid_argument("branch needs rib_loops >= 1 and spines >= 3");
  if (!(radius > 0) || !(length > 0) || !std::isfinite(radius) || !std::isfinite(length))
    throw std::invalid_argument("branch radius and length must be positive and finite");
  PolygonArrays a;
  // Loop i at height i * length / R (loop 0 is the open base), radius
  // tapering to the cap; the pole last.
  for (std::uint32_t i = 0; i < R; ++i) {
    const double z = length * i / R, r = radius * std::cos(0.5 * kPi * i / R);
    for (std::uint32_t j = 0; j < S; ++j) {
      const double phi = 2 * kPi * j / S;
      push(a, {r * std::cos(phi), r * std::sin(phi), z});
    }
  }
  push(a, {0, 0, length});
  const std::uint32_t pole = R * S;
  auto at = [&](std::uint32_t i, std::uint32_t j) { return i * S + (j % S); };
  for (std::uint32_t i = 0; i + 1 < R; ++i)
    for (std::uint32_t j = 0; j < S; ++j) face(a, {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
  for (std::uint32_t j = 0; j < S; ++j) face(a, {pole, at(R - 1, j), at(R - 1, j + 1)});
  return a;
}

Mesh make_branch(std::uint32_t rib_loops, std::uint32_t spines, double radius, double length) {
  const PolygonArrays a = branch_polygons(rib_loops, spines, radius, length);
  // Edge 0-1 lies on the open base loop, a rib.
  return build_pam(a.positions, a.sizes, a.indices, {0, 1, EdgeKind::Rib}, true);
}

PolygonArrays torus_polygons(std::uint32_t M, std::uint32_t m, double R, double r) {
  if (M < 3 || m < 3) throw std::invalid_argument("torus needs at least 3 segments each way");
  if (!(r > 0) || !(R > r) || !std::isfinite(R))
    throw std::invalid_argument("torus radii must satisfy 0 < minor < major");
  PolygonArrays a;
  for (std::uint32_t i = 0; i < M; ++i) {
    const double u = 2 * kPi * i / M;
    for (std::uint32_t j = 0; j < m; ++j) {
      const double v = 2 * kPi * j / m;
      push(a, {(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
               r * std::sin(v)});
    }
  }
  auto at = [&](std::uint32_t i, std::uint32_t j) { return (i % M) * m + (j % m); };
  for (std::uint32_t i = 0; i < M; ++i)
    for (std::uint32_t j = 0; j < m; ++j) face(a, {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return a;
}

Mesh make_torus(std::uint32_t M, std::uint32_t m, double R, double r, bool ribs_around_tube) {
  // Vertices 0 and 1 lie on the small circle of i = 0: that edge is a rib
  // exactly when the rib loops go around the tube.
  LabelOptions seed{0, 1, ribs_around_tube ? EdgeKind::Rib : EdgeKind::Spine};
  return build(torus_polygons(M, m, R, r), seed);
}

PolygonArrays octahedron_polygons(double size, int pole_axis) {
  if (!(size > 0) || !std::isfinite(size)) throw std::invalid_argument("octahedron size must be positive");
  if (pole_axis < 0 || pole_axis > 2) throw std::invalid_argument("pole_axis must be 0, 1 or 2");
  PolygonArrays a;
  // 0:+x 1:-x 2:+y 3:-y 4:+z 5:-z
  for (int axis = 0; axis < 3; ++axis)
    for (double sgn : {1.0, -1.0}) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      p[axis] = sgn * size;
      push(a, p);
    }
  for (int sx : {0, 1})
    for (int sy : {0, 1})
      for (int sz : {0, 1}) {
        const std::uint32_t x = sx, y = 2 + sy, z = 4 + sz;
        // (+x,+y,+z) is counter-clockwise from outside; each sign flip mirrors.
        if ((sx + sy + sz) % 2 == 0) face(a, {x, y, z});
        else face(a, {x, z, y});
      }
  return a;
}

Mesh make_octahedron(double size, int pole_axis) {
  // A rib between two equator vertices fixes the poles (Figure 4c).
  static const std::int64_t equator_edge[3][2] = {{2, 4}, {0, 4}, {0, 2}};
  LabelOptions seed{equator_edge[pole_axis < 0 || pole_axis > 2 ? 0 : pole_axis][0],
                    equator_edge[pole_axis < 0 || pole_axis > 2 ? 0 : pole_axis][1], EdgeKind::Rib};
  return build(octahedron_polygons(size, pole_axis), seed);
}

PolygonArrays junction_polygons(std::uint32_t k, std::uint32_t L, double length, double radius) {
  if (k < 1 || L < 1) throw std::invalid_argument("junction needs arc_vertices >= 1 and loops_per_branch >= 1");
  if (!(length > 0) || !(radius > 0) || !std::isfinite(length) || !std::isfinite(radius))
    throw std::invalid_argument("junction length and radius must be positive and finite");
  PolygonArrays a;
  const double h = radius, rho = radius * 0.9;
  // The junction's rib edges form a theta graph: poles-of-the-theta J1 (top)
  // and J2 (bottom) joined by three arcs at azimuths 90°, 210°, 330°; each
  // branch is glued to the cycle of two consecutive arcs (Figure 4d).
  push(a, {0, 0, h});
  push(a, {0, 0, -h});
  auto azimuth = [](int arc) { return kPi / 2 + 2 * kPi * arc / 3; };
  for (int arc = 0; arc < 3; ++arc)
    for (std::uint32_t t = 0; t < k; ++t) {
      const double s = double(t + 1) / (k + 1), th = azimuth(arc);
      push(a, {rho * std::sin(kPi * s) * std::cos(th), rho * std::sin(kPi * s) * std::sin(th),
               h * std::cos(kPi * s)});
    }
  auto arc_vertex = [&](int arc, std::uint32_t t) { return 2 + std::uint32_t(arc % 3) * k + t; };
  const std::uint32_t S = 2 * (k + 1);
  const double step = length / (L + 1);
  const Eigen::Vector3d ez(0, 0, 1);
  for (int b = 0; b < 3; ++b) {
    std::vector<std::uint32_t> prev;  // the junction cycle of this branch
    prev.push_back(0);
    for (std::uint32_t t = 0; t < k; ++t) prev.push_back(arc_vertex(b, t));
    prev.push_back(1);
    for (std::uint32_t t = k; t-- > 0;) prev.push_back(arc_vertex(b + 1, t));
    const double psi = azimuth(b) + kPi / 3;
    const Eigen::Vector3d d(std::cos(psi), std::sin(psi), 0);
    const Eigen::Vector3d e_arc(std::cos(azimuth(b)), std::sin(azimuth(b)), 0);
    const Eigen::Vector3d u = (e_arc - e_arc.dot(d) * d).normalized();
    for (std::uint32_t l = 1; l <= L; ++l) {
      const Eigen::Vector3d c = d * (rho + l * step);
      std::vector<std::uint32_t> loop;
      for (std::uint32_t mm = 0; mm < S; ++mm) {
        const double ang = 2 * kPi * mm / S;
        loop.push_back(std::uint32_t(a.positions.size() / 3));
        push(a, c + radius * (std::cos(ang) * ez + std::sin(ang) * u));
      }
      for (std::uint32_t mm = 0; mm < S; ++mm)
        face(a, {prev[mm], prev[(mm + 1) % S], loop[(mm + 1) % S], loop[mm]});
      prev = loop;
    }
    const std::uint32_t pole = std::uint32_t(a.positions.size() / 3);
    push(a, d * (rho + L * step + 0.7 * step));
    for (std::uint32_t mm = 0; mm < S; ++mm) face(a, {prev[mm], prev[(mm + 1) % S], pole});
  }
  // Orient outwards: flip every face if the signed volume is negative.
  double volume = 0;
  std::size_t at = 0;
  auto P = [&](std::uint32_t v) {
    return Eigen::Vector3d(a.positions[3 * v], a.positions[3 * v + 1], a.positions[3 * v + 2]);
  };
  for (std::uint32_t n : a.sizes) {
    for (std::uint32_t i = 1; i + 1 < n; ++i)
      volume += P(a.indices[at]).dot(P(a.indices[at + i]).cross(P(a.indices[at + i + 1])));
    at += n;
  }
  if (volume < 0) {
    at = 0;
    for (std::uint32_t n : a.sizes) {
      std::reverse(a.indices.begin() + at, a.indices.begin() + at + n);
      at += n;
    }
  }
  return a;
}

Mesh make_junction(std::uint32_t arc_vertices, std::uint32_t loops_per_branch, double branch_length,
                   double radius) {
  return build(junction_polygons(arc_vertices, loops_per_branch, branch_length, radius));
}

}  // namespace pam
