// libpam/examples — implicit creature and marching tetrahedra.
#include "examples/implicit_creature.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace pam {
namespace {

struct Capsule {
  Eigen::Vector3d a, b;
  double ra, rb;  // radius at a and at b (tapered)
};

struct Creature {
  std::vector<Capsule> parts;
  Eigen::Vector3d body_radii{1.0, 0.45, 0.42};
  Eigen::Vector3d head{1.3, 0.25, 0.0};
  double head_radius = 0.34;
  std::vector<Capsule> extras;  // ears and snout: blended with the head
  bool bump = false;
  Eigen::Vector3d tip_of_head;
};

const Eigen::Vector3d bump_centre(0.0, -0.05, 0.0);
const double bump_radius = 0.62;  // the body's top is at 0.45: a hump 0.12 high and about 1 wide

Creature build(const CreatureOptions& o, const CreatureFeatures& f) {
  Creature c;
  c.tip_of_head = c.head + Eigen::Vector3d(c.head_radius, 0, 0);
  if (f.ears)
    for (int side : {-1, 1})
      c.extras.push_back({c.head + Eigen::Vector3d(-0.05, 0.2, side * 0.14),
                          c.head + Eigen::Vector3d(-0.1, 0.5, side * 0.24), 0.1, 0.05});
  if (f.snout) {
    c.extras.push_back({c.head, c.head + Eigen::Vector3d(0.45, -0.08, 0), 0.2, 0.15});
    c.tip_of_head = c.head + Eigen::Vector3d(0.6, -0.08, 0);
  }
  c.bump = f.flat_bump;
  // Tail: a tapering capsule curling up at the back.
  c.parts.push_back({{-0.8, 0.05, 0}, {-1.75, 0.45, 0}, 0.17, 0.1});
  // Legs: pairs along the body, splayed outwards, down to the ground.
  // Many legs are spread further and made slimmer so neighbours never
  // touch (which would add handles).
  const std::uint32_t pairs = o.legs / 2;
  const double span = f.close_legs ? 0.45 * double(pairs > 1 ? pairs - 1 : 0)
                      : pairs >= 4 ? 1.5
                                   : 1.2;
  const double thigh = f.close_legs ? 0.12 : pairs >= 4 ? 0.14 : 0.17;
  for (std::uint32_t i = 0; i < pairs; ++i) {
    const double x = pairs == 1 ? 0.0 : 0.5 * span - span * double(i) / double(pairs - 1);
    for (int side : {-1, 1}) {
      if (f.stubby_legs)
        c.parts.push_back({{x, -0.2, side * 0.22}, {x + 0.05, -0.62, side * 0.32}, 0.22, 0.2});
      else
        c.parts.push_back({{x, -0.15, side * 0.22},
                           {x + 0.1, -0.95, side * 0.55},
                           thigh,
                           f.close_legs ? 0.1 : 0.12});
    }
  }
  if (o.legs % 2 == 1) c.parts.push_back({{0.0, -0.2, 0.0}, {0.05, -0.95, 0.0}, 0.16, 0.12});
  return c;
}

double capsule_distance(const Eigen::Vector3d& p, const Capsule& c) {
  const Eigen::Vector3d ab = c.b - c.a;
  const double t = std::clamp((p - c.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (c.a + t * ab)).norm() - ((1 - t) * c.ra + t * c.rb);
}

// Polynomial smooth minimum (blend width k): organic joints, no creases.
double smooth_min(double a, double b, double k) {
  const double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b * (1 - h) + a * h - k * h * (1 - h);
}

double distance(const Creature& c, const Eigen::Vector3d& p) {
  // Ellipsoid: a scaled-sphere distance (not exact, but smooth and signed).
  const Eigen::Vector3d q = p.cwiseQuotient(c.body_radii);
  double d = (q.norm() - 1) * c.body_radii.minCoeff();
  double head = (p - c.head).norm() - c.head_radius;
  for (const Capsule& part : c.extras) head = smooth_min(head, capsule_distance(p, part), 0.06);
  d = smooth_min(d, head, 0.2);
  if (c.bump) d = smooth_min(d, (p - bump_centre).norm() - bump_radius, 0.15);
  for (const Capsule& part : c.parts) d = smooth_min(d, capsule_distance(p, part), 0.12);
  return d;
}

}  // namespace

std::vector<Eigen::Vector3d> creature_tips(const CreatureOptions& o, const CreatureFeatures& f) {
  const Creature c = build(o, f);
  std::vector<Eigen::Vector3d> tips{c.tip_of_head};
  for (const Capsule& part : c.parts)
    tips.push_back(part.b + (part.b - part.a).normalized() * part.rb);
  if (f.ears)
    for (std::size_t k = 0; k < 2; ++k) {
      const Capsule& ear = c.extras[k];
      tips.push_back(ear.b + (ear.b - ear.a).normalized() * ear.rb);
    }
  return tips;
}

Eigen::Vector3d creature_bump_top() {
  return bump_centre + Eigen::Vector3d(0, bump_radius, 0);
}

TriangleMesh make_creature(const CreatureOptions& o, const CreatureFeatures& f) {
  if (o.legs > 8) throw std::invalid_argument("a creature has at most 8 legs");
  if (o.resolution < 24 || o.resolution > 2000)
    throw std::invalid_argument("resolution must be between 24 and 2000");
  const Creature c = build(o, f);
  // The default grid, grown only for the parts that reach beyond it.
  const Eigen::Vector3d lo(-2.0, -1.15, -0.85),
      hi(f.snout ? 2.05 : 1.75, f.ears ? 1.0 : 0.75, 0.85);
  const double h = (hi.x() - lo.x()) / o.resolution;
  const int nx = int(std::ceil((hi.x() - lo.x()) / h)) + 1,
            ny = int(std::ceil((hi.y() - lo.y()) / h)) + 1,
            nz = int(std::ceil((hi.z() - lo.z()) / h)) + 1;
  auto index = [&](int i, int j, int k) { return (std::int64_t(k) * ny + j) * nx + i; };
  auto point = [&](int i, int j, int k) {
    return Eigen::Vector3d(lo.x() + i * h, lo.y() + j * h, lo.z() + k * h);
  };
  std::vector<double> value(std::size_t(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        // A value of exactly 0 counts as outside (the half-open rule of §4
        // again), so no surface vertex sits on a grid point.
        value[std::size_t(index(i, j, k))] = distance(c, point(i, j, k));
      }
  // Marching tetrahedra on the Kuhn subdivision (six tetrahedra per cube
  // along its main diagonal): translation invariant, so neighbouring cubes
  // share their face triangulations and the surface comes out closed and
  // manifold. Every tetrahedron edge runs from a grid point to one with
  // coordinates +0/+1, so (lower point, offset bits) names it.
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::unordered_map<std::uint64_t, int> edge_vertex;
  edge_vertex.reserve(std::size_t(60) * o.resolution * o.resolution);
  auto inside = [&](std::int64_t g) { return value[std::size_t(g)] < 0; };
  const std::int64_t step[3] = {1, nx, std::int64_t(nx) * ny};
  auto grid_point = [&](std::int64_t g) {
    const int i = int(g % nx), j = int((g / nx) % ny), k = int(g / (std::int64_t(nx) * ny));
    return point(i, j, k);
  };
  auto vertex_at = [&](std::int64_t a, int bits_a, std::int64_t b, int bits_b) {
    if (a > b) std::swap(a, b), std::swap(bits_a, bits_b);
    const std::uint64_t key = std::uint64_t(a) * 8 + std::uint64_t(bits_b & ~bits_a);
    auto [it, added] = edge_vertex.emplace(key, int(vertices.size()));
    if (added) {
      const double fa = value[std::size_t(a)], fb = value[std::size_t(b)];
      const double t = std::clamp(fa / (fa - fb), 1e-3, 1 - 1e-3);
      vertices.push_back((1 - t) * grid_point(a) + t * grid_point(b));
    }
    return it->second;
  };
  static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        const std::int64_t base = index(i, j, k);
        auto corner = [&](int bits) {
          return base + ((bits & 1) ? step[0] : 0) + ((bits & 2) ? step[1] : 0) +
                 ((bits & 4) ? step[2] : 0);
        };
        bool any_in = false, any_out = false;
        for (int bits = 0; bits < 8; ++bits) (inside(corner(bits)) ? any_in : any_out) = true;
        if (!any_in || !any_out) continue;
        for (const auto& pm : perm) {
          const int bits[4] = {0, 1 << pm[0], (1 << pm[0]) | (1 << pm[1]), 7};
          std::int64_t g[4];
          int in[4], out[4], nin = 0, nout = 0;
          for (int v = 0; v < 4; ++v) {
            g[v] = corner(bits[v]);
            (inside(g[v]) ? in[nin++] : out[nout++]) = v;
          }
          if (nin == 0 || nout == 0) continue;
          Eigen::Vector3d cin = Eigen::Vector3d::Zero(), cout = Eigen::Vector3d::Zero();
          for (int v = 0; v < nin; ++v) cin += grid_point(g[in[v]]) / nin;
          for (int v = 0; v < nout; ++v) cout += grid_point(g[out[v]]) / nout;
          auto emit = [&](int a, int b, int c2) {
            const Eigen::Vector3d n =
                (vertices[std::size_t(b)] - vertices[std::size_t(a)])
                    .cross(vertices[std::size_t(c2)] - vertices[std::size_t(a)]);
            // Outward: the normal points from the inside corners to the outside ones.
            if (n.dot(cout - cin) < 0) std::swap(b, c2);
            triangles.push_back({a, b, c2});
          };
          auto ev = [&](int x, int y) { return vertex_at(g[x], bits[x], g[y], bits[y]); };
          if (nin == 1 || nout == 1) {
            const int lone = nin == 1 ? in[0] : out[0];
            int others[3], n = 0;
            for (int v = 0; v < 4; ++v)
              if (v != lone) others[n++] = v;
            emit(ev(lone, others[0]), ev(lone, others[1]), ev(lone, others[2]));
          } else {
            // Two inside, two outside: the quad in1-out1, in1-out2, in2-out2, in2-out1.
            const int q0 = ev(in[0], out[0]), q1 = ev(in[0], out[1]), q2 = ev(in[1], out[1]),
                      q3 = ev(in[1], out[0]);
            emit(q0, q1, q2);
            emit(q0, q2, q3);
          }
        }
      }
  TriangleMesh mesh;
  mesh.positions.resize(Eigen::Index(vertices.size()), 3);
  for (std::size_t v = 0; v < vertices.size(); ++v)
    mesh.positions.row(Eigen::Index(v)) = vertices[v].transpose();
  mesh.triangles.resize(Eigen::Index(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int c2 = 0; c2 < 3; ++c2)
      mesh.triangles(Eigen::Index(t), c2) = triangles[t][std::size_t(c2)];
  return mesh;
}

}  // namespace pam
