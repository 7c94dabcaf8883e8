// Shared helpers of the §6 modelling tests and benchmarks: cameras, strokes
// and the converted creature fixture.
#pragma once

#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "mesh/mesh.h"
#include "sculpt/camera.h"

#include <array>
#include <cmath>
#include <vector>

namespace pam::test {

// Row-major look-at view matrix (right-handed, looking down -z).
inline std::array<double, 16> look_at(const OpenMesh::Vec3d& eye, const OpenMesh::Vec3d& target,
                                      const OpenMesh::Vec3d& up) {
  const OpenMesh::Vec3d f = (target - eye).normalized();
  const OpenMesh::Vec3d s = OpenMesh::cross(f, up).normalized();
  const OpenMesh::Vec3d u = OpenMesh::cross(s, f);
  return {s[0],  s[1],  s[2],  -OpenMesh::dot(s, eye), u[0], u[1], u[2], -OpenMesh::dot(u, eye),
          -f[0], -f[1], -f[2], OpenMesh::dot(f, eye),  0,    0,    0,    1};
}

// Row-major OpenGL perspective projection.
inline std::array<double, 16> perspective(double fovy, double aspect, double n, double f) {
  const double t = 1 / std::tan(fovy / 2);
  return {t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (f + n) / (n - f), 2 * f * n / (n - f), 0, 0, -1, 0};
}

// A 1000 x 800 camera at `eye` looking at `target` (y up unless nearly
// parallel to the view).
inline Camera camera_at(const OpenMesh::Vec3d& eye, const OpenMesh::Vec3d& target = {0, 0, 0}) {
  OpenMesh::Vec3d up(0, 1, 0);
  if (std::abs(OpenMesh::dot((target - eye).normalized(), up)) > 0.9) up = OpenMesh::Vec3d(0, 0, 1);
  return make_camera(look_at(eye, target, up), perspective(0.8, 1.25, 0.1, 100), 1000, 800);
}

// A straight stroke of n samples from (x0, y0) to (x1, y1) over `seconds`.
inline std::vector<TouchSample> stroke(double x0, double y0, double x1, double y1, int n = 20,
                                       double seconds = 0.25) {
  std::vector<TouchSample> s;
  for (int i = 0; i < n; ++i) {
    const double a = double(i) / (n - 1);
    s.push_back({x0 + a * (x1 - x0), y0 + a * (y1 - y0), a * seconds});
  }
  return s;
}

// A converted creature (automatic mode) with `legs` legs: a PAM the tests
// never built by hand.
inline Mesh converted_creature(std::uint32_t legs = 4, std::uint32_t resolution = 40, std::uint32_t slices = 80) {
  const TriangleMesh t = make_creature({legs, resolution});
  ConvertOptions o;
  o.slices = slices;
  const Eigen::VectorXd f = harmonic_field(t, automatic_constraints(find_protrusions(t, analyse_triangles(t))));
  return convert_to_pam(t, f, o).pam;
}

// The skeleton node `loops` rib loops in from the last pole (the end of a
// limb), walking its arc chain; it stops early at a junction.
inline std::uint32_t node_loops_from_a_pole(const Mesh& m, int loops) {
  const Skeleton& sk = m.structure().skeleton;
  std::vector<std::vector<std::uint32_t>> adj(sk.node_count());
  for (auto [a, b] : sk.arcs)
    if (a != b) adj[a].push_back(b), adj[b].push_back(a);
  std::uint32_t pole = 0;
  for (std::uint32_t n = 0; n < sk.node_count(); ++n)
    if (sk.node_kind[n] == NodeKind::Pole) pole = n;
  std::uint32_t prev = pole, cur = adj[pole][0];
  for (int i = 0; i < loops && adj[cur].size() == 2; ++i) {
    const std::uint32_t next = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
    prev = cur, cur = next;
  }
  return cur;
}

}  // namespace pam::test
