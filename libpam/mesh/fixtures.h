// libpam/mesh — the PAMs of Figure 4, built procedurally; they are the test
// fixtures of every later feature and the benchmark inputs.
#pragma once

#include "mesh/build_mesh.h"
#include "mesh/mesh.h"

#include <cstdint>

namespace pam {

// The fixtures' defaults, written once (the C ABI's pam_*_options_init read
// them from here).
struct CapsuleOptions {
  std::uint32_t rib_loops = 4;
  std::uint32_t spines = 8;
  double radius = 1.0;
  double length = 4.0;
};
struct TorusOptions {
  std::uint32_t major_segments = 16;
  std::uint32_t minor_segments = 8;
  double major_radius = 2.0;
  double minor_radius = 0.5;
  bool ribs_around_tube = true;
};
struct JunctionOptions {
  std::uint32_t arc_vertices = 3;
  std::uint32_t loops_per_branch = 3;
  double branch_length = 3.0;
  double radius = 0.6;
};

// Figure 4b: `rib_loops` loops of `spines` vertices along z, two polar caps.
// Throws std::invalid_argument for rib_loops < 1, spines < 3, radius/length <= 0.
Mesh make_capsule(std::uint32_t rib_loops, std::uint32_t spines,
                  double radius = CapsuleOptions{}.radius, double length = CapsuleOptions{}.length);

// Figure 4a: quad torus; ribs_around_tube selects which family is ribs.
Mesh make_torus(std::uint32_t major_segments, std::uint32_t minor_segments,
                double major_radius = TorusOptions{}.major_radius,
                double minor_radius = TorusOptions{}.minor_radius,
                bool ribs_around_tube = TorusOptions{}.ribs_around_tube);

// Figure 4c: octahedron with poles on axis pole_axis (0, 1 or 2).
Mesh make_octahedron(double size = 1.0, int pole_axis = 2);

// Figure 4d: three branches meeting at a junction whose rib edges form a
// theta graph; each branch has loops_per_branch loops of 2*(arc_vertices+1)
// vertices and a polar cap.
Mesh make_junction(std::uint32_t arc_vertices = JunctionOptions{}.arc_vertices,
                   std::uint32_t loops_per_branch = JunctionOptions{}.loops_per_branch,
                   double branch_length = JunctionOptions{}.branch_length,
                   double radius = JunctionOptions{}.radius);

// A PAM feature to attach (§3.1, Figure 5c): a capsule without its south
// fan, open at its first rib loop of `spines` rib edges (vertices 0..spines-1,
// the boundary), with `rib_loops` loops in all and a polar cap at the top.
// Its base is centred at the origin in the z = 0 plane, extending along +z.
Mesh make_branch(std::uint32_t rib_loops, std::uint32_t spines, double radius = 0.5,
                 double length = 2.0);

// Polygon arrays of the same shapes (for tests of the builders and labelling).
PolygonArrays capsule_polygons(std::uint32_t rib_loops, std::uint32_t spines, double radius = 1.0,
                               double length = 4.0);
PolygonArrays torus_polygons(std::uint32_t major_segments, std::uint32_t minor_segments,
                             double major_radius = 2.0, double minor_radius = 0.5);
PolygonArrays octahedron_polygons(double size = 1.0, int pole_axis = 2);
PolygonArrays branch_polygons(std::uint32_t rib_loops, std::uint32_t spines, double radius = 0.5,
                              double length = 2.0);
PolygonArrays junction_polygons(std::uint32_t arc_vertices = 3, std::uint32_t loops_per_branch = 3,
                                double branch_length = 3.0, double radius = 0.6);

}  // namespace pam
