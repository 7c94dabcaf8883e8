// Region contraction (§3.1): validity, counts, the skeleton losing one node,
// refusals that leave the mesh unchanged, and exact undo/redo.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/contract_region.h"
#include "ops/refine_region.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

TEST(OpsContractRegion, EveryRegionOfEveryFixtureContractsOrIsRefused) {
  const std::vector<Mesh> fixtures = pam::test::op_fixtures();
  int fixture = 0, contracted = 0, refused = 0;
  for (const Mesh& original : fixtures) {
    const Structure st0 = original.structure();
    for (std::uint32_t r = 0; r < st0.region_kind.size(); ++r) {
      Mesh m = original;
      FH face;
      std::size_t region_faces = 0;
      for (FH f : m.poly().faces())
        if (st0.face_region[f.idx()] == r) {
          if (!face.is_valid()) face = f;
          ++region_faces;
        }
      SCOPED_TRACE("fixture " + std::to_string(fixture) + " region " + std::to_string(r));
      const Kernel before = kernel_of(m);
      Journal j;
      try {
        contract_region(m, &j, face);
      } catch (const std::domain_error& e) {
        ++refused;
        EXPECT_TRUE(kernel_of(m) == before) << e.what();
        EXPECT_EQ(j.undo_count(), 0u);
        continue;
      }
      ++contracted;
      ASSERT_FALSE(validate(m)) << validate(m).message;
      const Structure& st = m.structure();
      EXPECT_EQ(m.n_faces(), original.n_faces() - region_faces);
      EXPECT_EQ(m.n_vertices(), original.n_vertices() - region_faces);
      EXPECT_EQ(st.skeleton.node_count(), st0.skeleton.node_count() - 1);
      EXPECT_EQ(st.region_kind.size(), st0.region_kind.size() - 1);
      EXPECT_EQ(st.poles.size(), st0.poles.size());
      const Kernel after = kernel_of(m);
      ASSERT_TRUE(j.undo(m));
      EXPECT_TRUE(kernel_of(m) == before);
      ASSERT_TRUE(j.redo(m));
      EXPECT_TRUE(kernel_of(m) == after);
    }
    ++fixture;
  }
  EXPECT_GT(contracted, 15);
  // The octahedron's fans and the 2-loop capsule's fans have no ring beyond.
  EXPECT_GT(refused, 0);
}

TEST(OpsContractRegion, ContractionUndoesRefinementGeometry) {
  Mesh m = make_capsule(3, 8);
  const std::size_t nf = m.n_faces();
  auto res = refine_region(m, nullptr, FH(int(8 + 3)), 0.5);  // an annular region
  ASSERT_EQ(m.n_faces(), nf + 8);
  // Contracting the new region (which contains a face with a new vertex)
  // restores the counts and the skeleton.
  FH f;
  for (FH g : m.poly().faces())
    for (VH v : m.poly().fv_range(g))
      if (v == res.new_vertices[0] && !f.is_valid()) f = g;
  contract_region(m, nullptr, f);
  ASSERT_FALSE(validate(m)) << validate(m).message;
  EXPECT_EQ(m.n_faces(), nf);
  EXPECT_EQ(m.structure().skeleton.node_count(), 3u + 2u);
}

TEST(OpsContractRegion, RandomRefineContractSequencesUndoExactly) {
  const int contractions = pam::test::random_refine_contract(
      make_junction(2, 3), 99, [](Mesh& m, Journal* j, FH f) { refine_region(m, j, f, 0.5); },
      [](Mesh& m, Journal* j, FH f) { contract_region(m, j, f); }, true);
  EXPECT_GT(contractions, 20);
}

// Open PAMs (branches before they are attached) have boundary half-edges with
// no face; the merged-star check once walked them and read before the face
// array (found by AddressSanitizer). Every face of every open branch now
// contracts to a valid open PAM or is refused with the mesh unchanged.
TEST(OpsContractRegion, OpenBranchesContractOrRefuseWithoutTouchingBoundaryFaces) {
  int contracted = 0, refused = 0;
  for (std::uint32_t loops : {2u, 3u, 5u}) {
    for (std::uint32_t spines : {4u, 5u, 8u}) {
      const Mesh original = make_branch(loops, spines);
      for (FH f : original.poly().faces()) {
        Mesh m = original;
        const Kernel before = kernel_of(m);
        Journal j;
        SCOPED_TRACE("branch " + std::to_string(loops) + "x" + std::to_string(spines) + " face " +
                     std::to_string(f.idx()));
        try {
          contract_region(m, &j, f);
        } catch (const std::domain_error&) {
          ++refused;
          EXPECT_TRUE(kernel_of(m) == before);
          continue;
        }
        ++contracted;
        const Violation v = validate(m, {.allow_rib_boundaries = true});
        EXPECT_FALSE(v) << v.message;
        ASSERT_TRUE(j.undo(m));
        EXPECT_TRUE(kernel_of(m) == before);
      }
    }
  }
  EXPECT_GT(contracted, 20);
  std::printf("open branches: %d contracted, %d refused\n", contracted, refused);
}
