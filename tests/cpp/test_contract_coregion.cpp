// Co-region contraction (§3.1): validity, counts, unchanged skeleton,
// refusals that leave the mesh unchanged, and exact undo/redo.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/contract_coregion.h"
#include "ops/refine_coregion.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <random>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

TEST(OpsContractCoregion, EveryCoregionOfEveryFixtureContractsOrIsRefused) {
  const std::vector<Mesh> fixtures = pam::test::op_fixtures();
  int fixture = 0, contracted = 0, refused = 0;
  for (const Mesh& original : fixtures) {
    const Structure st0 = original.structure();
    for (std::uint32_t c = 0; c < st0.coregion_count; ++c) {
      Mesh m = original;
      FH face;
      std::size_t faces = 0;
      for (FH f : m.poly().faces())
        if (st0.face_coregion[f.idx()] == c) {
          if (!face.is_valid()) face = f;
          ++faces;
        }
      SCOPED_TRACE("fixture " + std::to_string(fixture) + " co-region " + std::to_string(c));
      const CoregionWalk w = walk_coregion(m, face);
      const Kernel before = kernel_of(m);
      Journal j;
      try {
        contract_coregion(m, &j, face);
      } catch (const std::domain_error& e) {
        ++refused;
        EXPECT_TRUE(kernel_of(m) == before) << e.what();
        EXPECT_EQ(j.undo_count(), 0u);
        continue;
      }
      ++contracted;
      ASSERT_FALSE(validate(m)) << validate(m).message;
      const Structure& st = m.structure();
      EXPECT_EQ(m.n_faces(), original.n_faces() - faces);
      EXPECT_EQ(m.n_vertices(), original.n_vertices() - w.ribs.size());
      EXPECT_EQ(st.coregion_count, st0.coregion_count - 1);
      EXPECT_EQ(st.skeleton.node_count(), st0.skeleton.node_count());
      EXPECT_EQ(st.skeleton.arcs.size(), st0.skeleton.arcs.size());
      EXPECT_EQ(st.poles.size(), st0.poles.size());
      const Kernel after = kernel_of(m);
      ASSERT_TRUE(j.undo(m));
      EXPECT_TRUE(kernel_of(m) == before);
      ASSERT_TRUE(j.redo(m));
      EXPECT_TRUE(kernel_of(m) == after);
    }
    ++fixture;
  }
  EXPECT_GT(contracted, 20);
  EXPECT_EQ(refused, 0);  // every fixture's loops and fans are large enough
}

TEST(OpsContractCoregion, RefusesToShrinkThreeVertexLoopsAndFans) {
  Mesh m = make_capsule(3, 3);
  const Kernel before = kernel_of(m);
  Journal j;
  for (FH f : m.poly().faces()) {
    EXPECT_THROW(contract_coregion(m, &j, f), std::domain_error);
    EXPECT_TRUE(kernel_of(m) == before);
  }
  EXPECT_EQ(j.undo_count(), 0u);
  EXPECT_THROW(contract_coregion(m, &j, FH(1000)), std::invalid_argument);
}

TEST(OpsContractCoregion, RandomRefineContractSequencesUndoExactly) {
  const int contractions = pam::test::random_refine_contract(
      make_junction(2, 2), 5, [](Mesh& m, Journal* j, FH f) { refine_coregion(m, j, f, 0.5); },
      [](Mesh& m, Journal* j, FH f) { contract_coregion(m, j, f); }, false);
  EXPECT_GT(contractions, 20);
}
