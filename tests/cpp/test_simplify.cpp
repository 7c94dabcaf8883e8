// Tests of simplification (§5): halving a converted model keeps a valid PAM
// with the same skeleton leaves; limits and undo.
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"
#include "mesh/validate.h"
#include "process/simplify.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace pam {
namespace {

std::size_t leaves(const Mesh& m) {
  const std::vector<std::uint32_t> d = m.structure().skeleton.degrees();
  return std::size_t(std::count(d.begin(), d.end(), 1u));
}

Mesh converted(const TriangleMesh& t, std::uint32_t slices) {
  const Eigen::VectorXd f = harmonic_field(t, automatic_constraints(find_protrusions(t, analyse_triangles(t))));
  ConvertOptions o;
  o.slices = slices;
  o.report_distance = false;
  return convert_to_pam(t, f, o).pam;
}

TEST(Simplify, HalvingACreatureKeepsItsBranches) {
  Mesh m = converted(make_creature({4, 40}), 80);
  const std::size_t faces = m.n_faces(), leaf_count = leaves(m);
  SimplifyOptions o;
  o.target_faces = std::uint32_t(faces / 2);
  const SimplifyResult r = simplify(m, nullptr, o);
  EXPECT_FALSE(validate(m)) << validate(m).message;
  EXPECT_LE(m.n_faces(), faces / 2);
  EXPECT_EQ(leaves(m), leaf_count);
  EXPECT_GT(r.regions_removed, 0u);
  EXPECT_GT(r.coregions_removed, 0u);
}

TEST(Simplify, RemovalLimitAndUndo) {
  Mesh m = converted(make_creature({2, 32}), 40);
  const std::vector<double> before = flat_positions(m);
  const std::size_t faces = m.n_faces();
  Journal journal;
  SimplifyOptions o;
  o.max_removals = 5;
  const SimplifyResult r = simplify(m, &journal, o);
  EXPECT_EQ(r.regions_removed + r.coregions_removed, 5u);
  EXPECT_LT(m.n_faces(), faces);
  EXPECT_FALSE(validate(m));
  // Each contraction is one journal step: undoing all restores the model.
  while (journal.can_undo()) journal.undo(m);
  EXPECT_EQ(m.n_faces(), faces);
  EXPECT_EQ(flat_positions(m), before);
}

TEST(SimplifySharedData, ArmadilloToHalfItsFaces) {
#ifndef PAMESH_SHARED_DATA
  GTEST_SKIP() << "PAMESH_SHARED_DATA is not defined by the build";
#else
  const std::filesystem::path path = std::filesystem::path(PAMESH_SHARED_DATA) / "armadillo_29170_odedstein.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path.string() << " is absent";
  Mesh m = converted(triangles_from_polygons(read_polygons(path.string())), 150);
  const std::size_t faces = m.n_faces(), leaf_count = leaves(m);
  SimplifyOptions o;
  o.target_faces = std::uint32_t(faces / 2);
  simplify(m, nullptr, o);
  EXPECT_FALSE(validate(m)) << validate(m).message;
  EXPECT_LE(m.n_faces(), faces / 2);
  EXPECT_EQ(leaves(m), leaf_count);
#endif
}

}  // namespace
}  // namespace pam
