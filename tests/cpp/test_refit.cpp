// Tests of refitting (§5): on the source surface, closer to it than the
// plain conversion in RMS, poles fixed, connectivity unchanged.
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/surface_distance.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "mesh/validate.h"
#include "process/refit.h"

#include <gtest/gtest.h>

namespace pam {
namespace {

TriangleMesh triangles_of(const Mesh& m) {
  PolygonArrays a;
  a.positions = flat_positions(m);
  face_arrays(m, a.sizes, a.indices);
  return fan_triangulation(a);
}

TEST(Refit, CloserToTheSourcePolesFixedConnectivityKept) {
  const TriangleMesh src = make_creature({4, 48});
  const Eigen::VectorXd f = harmonic_field(src, automatic_constraints(find_protrusions(src, analyse_triangles(src))));
  ConvertOptions o;
  o.slices = 40;
  o.fit_tolerance = 0;  // a coarse PAM, so refitting has work to do
  Mesh pam = convert_to_pam(src, f, o).pam;
  const double diag = (src.positions.colwise().maxCoeff() - src.positions.colwise().minCoeff()).norm();
  const SurfaceDistance before = two_sided_distance(src, triangles_of(pam));
  std::vector<std::uint32_t> sizes0, idx0, sizes1, idx1;
  face_arrays(pam, sizes0, idx0);
  std::vector<OpenMesh::Vec3d> poles;
  for (std::uint32_t p : pam.structure().poles) poles.push_back(pam.point(VH(int(p))));
  refit(pam, src);
  const SurfaceDistance after = two_sided_distance(src, triangles_of(pam));
  EXPECT_LT(after.rms, before.rms);
  EXPECT_LT(after.rms / diag, 0.0025);
  EXPECT_FALSE(validate(pam));
  face_arrays(pam, sizes1, idx1);
  EXPECT_EQ(sizes0, sizes1);
  EXPECT_EQ(idx0, idx1);
  for (std::size_t i = 0; i < poles.size(); ++i) EXPECT_EQ(pam.point(VH(int(pam.structure().poles[i]))), poles[i]);
  // Every free vertex lies on the source.
  const TriangleIndex index(src);
  for (VH v : pam.poly().vertices()) {
    const auto& p = pam.point(v);
    const Eigen::Vector3d x(p[0], p[1], p[2]);
    EXPECT_LT((index.closest(x) - x).norm(), 1e-9 * diag);
  }
  EXPECT_THROW(refit(pam, src, {10, 0.0, true}), std::invalid_argument);
}

}  // namespace
}  // namespace pam
