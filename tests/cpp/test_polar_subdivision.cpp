// Tests of polar subdivision (§5): valid PAMs, face counts, doubled pole
// valence, the skeleton's topology kept with one new rib loop per region,
// and positions that stay on the model.
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "examples/implicit_creature.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "process/polar_subdivision.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pam {
namespace {

struct SkeletonShape {
  std::size_t leaves = 0, junctions = 0;
  long cycle_rank = 0;  // arcs - nodes + 1 for one part
};

SkeletonShape shape(const Mesh& m) {
  const Skeleton& s = m.structure().skeleton;
  SkeletonShape out;
  const std::vector<std::uint32_t> d = s.degrees();
  out.leaves = std::size_t(std::count(d.begin(), d.end(), 1u));
  out.junctions = std::size_t(std::count(s.node_kind.begin(), s.node_kind.end(), NodeKind::Junction));
  out.cycle_rank = long(s.arcs.size()) - long(s.node_count()) + 1;
  return out;
}

void check_subdivision(const Mesh& in) {
  ASSERT_FALSE(validate(in));
  const Mesh out = polar_subdivide(in);
  EXPECT_FALSE(validate(out)) << validate(out).message;
  std::size_t quads = 0, tris = 0;
  for (FH f : in.poly().faces()) (in.poly().valence(f) == 4 ? quads : tris) += 1;
  std::size_t quads2 = 0, tris2 = 0;
  for (FH f : out.poly().faces()) (out.poly().valence(f) == 4 ? quads2 : tris2) += 1;
  EXPECT_EQ(quads2, 4 * quads + 2 * tris);
  EXPECT_EQ(tris2, 2 * tris);
  // Poles stay poles (same ids) with twice the valence.
  const Structure &a = in.structure(), &b = out.structure();
  ASSERT_EQ(a.poles.size(), b.poles.size());
  for (std::size_t i = 0; i < a.poles.size(); ++i) {
    EXPECT_EQ(a.poles[i], b.poles[i]);
    EXPECT_EQ(out.poly().valence(VH(int(b.poles[i]))), 2 * in.poly().valence(VH(int(a.poles[i]))));
  }
  // The subdivided skeleton: same topology, one more rib loop per region.
  EXPECT_EQ(b.rib_loop_count, a.rib_loop_count + a.region_kind.size());
  const SkeletonShape sa = shape(in), sb = shape(out);
  EXPECT_EQ(sb.leaves, sa.leaves);
  EXPECT_EQ(sb.junctions, sa.junctions);
  EXPECT_EQ(sb.cycle_rank, sa.cycle_rank);
  // Averaging never leaves the convex hull: the bounding box can only shrink.
  OpenMesh::Vec3d lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
  for (VH v : in.poly().vertices()) lo.minimize(in.point(v)), hi.maximize(in.point(v));
  for (VH v : out.poly().vertices())
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(out.point(v)[k], lo[k] - 1e-9);
      EXPECT_LE(out.point(v)[k], hi[k] + 1e-9);
    }
}

TEST(PolarSubdivision, Fixtures) {
  {
    SCOPED_TRACE("capsule");
    check_subdivision(make_capsule(5, 8));
  }
  {
    SCOPED_TRACE("octahedron");
    check_subdivision(make_octahedron());
  }
  {
    SCOPED_TRACE("torus");
    check_subdivision(make_torus(8, 6));
  }
  {
    SCOPED_TRACE("junction");
    check_subdivision(make_junction());
  }
}

TEST(PolarSubdivision, TwoLevelsOfAConvertedCreature) {
  const TriangleMesh t = make_creature({4, 32});
  const Eigen::VectorXd f = harmonic_field(t, automatic_constraints(find_protrusions(t, analyse_triangles(t))));
  ConvertOptions o;
  o.slices = 30;
  o.report_distance = false;
  const Mesh pam = convert_to_pam(t, f, o).pam;
  {
    SCOPED_TRACE("level 1");
    check_subdivision(pam);
  }
  const Mesh once = polar_subdivide(pam);
  SCOPED_TRACE("level 2");
  check_subdivision(once);
}

TEST(PolarSubdivision, StaysCloseToTheEllipsoidOfTheCapsule) {
  // The capsule fixture's loops lie on the ellipsoid x^2 + y^2 + (z/2)^2 = 1.
  // Averaging of a convex shape moves points inwards, never out, and two
  // levels keep them near the surface (rings filtered, not collapsed).
  const Mesh m = polar_subdivide(polar_subdivide(make_capsule(6, 12, 1.0, 4.0)));
  double lo = 1e9, hi = 0;
  for (VH v : m.poly().vertices()) {
    const auto& p = m.point(v);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + 0.25 * p[2] * p[2]);
    lo = std::min(lo, r), hi = std::max(hi, r);
  }
  EXPECT_GT(lo, 0.9);
  EXPECT_LT(hi, 1.0 + 1e-9);
}

TEST(PolarSubdivision, RefusesANonPam) {
  Mesh m = make_capsule(3, 6);
  m.set_kind(EH(0), m.is_rib(EH(0)) ? EdgeKind::Spine : EdgeKind::Rib);
  EXPECT_THROW(polar_subdivide(m), std::invalid_argument);
}

}  // namespace
}  // namespace pam
