// Tests of refitting (§5): on the source surface, closer to it than the
// plain conversion in RMS, poles fixed, connectivity unchanged.
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/surface_distance.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "mesh/validate.h"
#include "io/mesh_files.h"
#include "process/polar_subdivision.h"
#include "process/refit.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace pam {
namespace {

TriangleMesh triangles_of(const Mesh& m) { return fan_triangulation(test::arrays_of(m)); }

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
  // The normal fit leaves vertices off the source by a fraction of a chord's
  // sag: well under the RMS distance the conversion started from.
  const TriangleIndex index(src);
  for (VH v : pam.poly().vertices()) {
    const auto& p = pam.point(v);
    const Eigen::Vector3d x(p[0], p[1], p[2]);
    EXPECT_LT((index.closest(x) - x).norm(), 0.01 * diag);
  }
  RefitOptions zero_step, too_many_rounds;
  zero_step.step = 0.0;
  too_many_rounds.fit_rounds = 10001;
  EXPECT_THROW(refit(pam, src, zero_step), std::invalid_argument);
  EXPECT_THROW(refit(pam, src, too_many_rounds), std::invalid_argument);
}

TEST(Refit, WithoutTheNormalFitEveryFreeVertexLiesOnTheSource) {
  // fit_rounds = 0 is the paper's refit: relaxation on the source only.
  const TriangleMesh src = make_creature({2, 40});
  ConvertOptions o;
  o.slices = 30;
  o.fit_tolerance = 0;
  Mesh pam = convert_to_pam(src, harmonic_field(src, automatic_constraints(find_protrusions(src, analyse_triangles(src)))), o).pam;
  const double diag = (src.positions.colwise().maxCoeff() - src.positions.colwise().minCoeff()).norm();
  RefitOptions r;
  r.fit_rounds = 0;
  refit(pam, src, r);
  EXPECT_FALSE(validate(pam));
  const TriangleIndex index(src);
  std::size_t on_source = 0;
  for (VH v : pam.poly().vertices()) {
    const auto& p = pam.point(v);
    const Eigen::Vector3d x(p[0], p[1], p[2]);
    const bool pole = std::binary_search(pam.structure().poles.begin(), pam.structure().poles.end(), std::uint32_t(v.idx()));
    if (pole) continue;
    EXPECT_LT((index.closest(x) - x).norm(), 1e-9 * diag);
    ++on_source;
  }
  EXPECT_GT(on_source, 100u);
}

// --- the shared real meshes -------------------------------------------------

TEST(RefitSharedData, EveryMeshCloserAfterRefitAndSubdivision) {
#ifndef PAMESH_SHARED_DATA
  GTEST_SKIP() << "PAMESH_SHARED_DATA is not defined by the build";
#else
  namespace fs = std::filesystem;
  const fs::path data = PAMESH_SHARED_DATA;
  if (!fs::is_directory(data)) GTEST_SKIP() << "the shared test meshes are absent (" << data.string() << ")";
  std::size_t checked = 0;
  for (const char* file : {"arm_libigl.obj", "armadillo_29170_odedstein.obj", "bunny_6966_libigl.off",
                           "fertility_libigl.off", "hand_closed_smpl.obj", "human_man_smpl.obj",
                           "knight_decimated.off", "koala_low.obj", "maxplanck_head_10540_libigl.obj", "penguin.obj",
                           "spot_triangulated.obj"}) {
    const fs::path path = data / file;
    if (!fs::exists(path)) continue;
    SCOPED_TRACE(file);
    const TriangleMesh src = triangles_from_polygons(read_polygons(path.string()));
    const double diag = (src.positions.colwise().maxCoeff() - src.positions.colwise().minCoeff()).norm();
    const Eigen::VectorXd f = harmonic_field(src, automatic_constraints(find_protrusions(src, analyse_triangles(src))));
    ConvertOptions o;
    o.slices = 150;
    o.report_distance = false;
    Mesh pam = convert_to_pam(src, f, o).pam;
    const double before = two_sided_distance(src, triangles_of(pam)).rms / diag;
    std::vector<std::uint32_t> sizes0, idx0, sizes1, idx1;
    face_arrays(pam, sizes0, idx0);
    refit(pam, src);
    const double after = two_sided_distance(src, triangles_of(pam)).rms / diag;
    EXPECT_FALSE(validate(pam));
    face_arrays(pam, sizes1, idx1);
    EXPECT_TRUE(sizes0 == sizes1 && idx0 == idx1) << "connectivity changed";
    Mesh fine = polar_subdivide(pam);
    refit(fine, src);
    const double subdivided = two_sided_distance(src, triangles_of(fine)).rms / diag;
    std::printf("%-34s rms before %.5f%%  refit %.5f%%  subdivided+refit %.5f%%\n", file, 100 * before, 100 * after,
                100 * subdivided);
    EXPECT_LT(after, before);
    EXPECT_LT(after, 0.0025);
    EXPECT_LT(subdivided, 0.001);
    EXPECT_FALSE(validate(fine));
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "none of the expected meshes is in " << data.string();
#endif
}

}  // namespace
}  // namespace pam
