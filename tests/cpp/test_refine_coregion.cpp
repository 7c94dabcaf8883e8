// Co-region refinement (§3.1, Figure 5b) on every fixture: validity, counts,
// an unchanged skeleton shape, pole valences, and exact undo/redo.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/refine_coregion.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <random>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

TEST(OpsRefineCoregion, EveryCoregionOfEveryFixture) {
  const std::vector<Mesh> fixtures = pam::test::op_fixtures();
  int fixture = 0;
  for (const Mesh& original : fixtures) {
    const Structure st0 = original.structure();
    for (std::uint32_t c = 0; c < st0.coregion_count; ++c) {
      Mesh m = original;
      FH face;
      std::size_t faces = 0, tris = 0;
      for (FH f : m.poly().faces())
        if (st0.face_coregion[f.idx()] == c) {
          if (!face.is_valid()) face = f;
          ++faces;
          tris += m.poly().valence(f) == 3;
        }
      SCOPED_TRACE("fixture " + std::to_string(fixture) + " co-region " + std::to_string(c));
      const CoregionWalk w = walk_coregion(m, face);
      ASSERT_EQ(w.faces.size(), faces);
      const std::size_t ribs = w.ribs.size();
      EXPECT_EQ(ribs, w.closed ? faces : faces - 1);
      const Kernel before = kernel_of(m);
      Journal j;
      RefineCoregionResult res = refine_coregion(m, &j, face, 0.4);
      ASSERT_FALSE(validate(m)) << validate(m).message;
      EXPECT_EQ(res.new_vertices.size(), ribs);
      EXPECT_EQ(m.n_vertices(), original.n_vertices() + ribs);
      EXPECT_EQ(m.n_faces(), original.n_faces() + faces);
      EXPECT_EQ(m.n_edges(), original.n_edges() + ribs + faces);
      const Structure& st = m.structure();
      EXPECT_EQ(st.coregion_count, st0.coregion_count + 1);
      // The skeleton keeps its nodes and arcs; loops gain vertices.
      EXPECT_EQ(st.skeleton.node_count(), st0.skeleton.node_count());
      EXPECT_EQ(st.skeleton.arcs, st0.skeleton.arcs);
      EXPECT_EQ(st.skeleton.node_kind, st0.skeleton.node_kind);
      EXPECT_EQ(st.region_kind.size(), st0.region_kind.size());
      // Each end triangle's pole gains one spine.
      std::size_t grew = 0;
      for (std::uint32_t p : st0.poles)
        grew += m.poly().valence(VH(int(p))) - original.poly().valence(VH(int(p)));
      EXPECT_EQ(grew, tris);
      EXPECT_EQ(st.poles, st0.poles);
      const Kernel after = kernel_of(m);
      ASSERT_TRUE(j.undo(m));
      EXPECT_TRUE(kernel_of(m) == before);
      ASSERT_TRUE(j.redo(m));
      EXPECT_TRUE(kernel_of(m) == after);
    }
    ++fixture;
  }
}

TEST(OpsRefineCoregion, MixedRefinementsStayValidAndUndoExactly) {
  std::mt19937_64 rng(11);
  Mesh m = make_junction(1, 2);
  Journal j;
  std::vector<Kernel> states{kernel_of(m)};
  for (int i = 0; i < 30; ++i) {
    const FH f(int(rng() % m.n_faces()));
    refine_coregion(m, &j, f, 0.5);
    ASSERT_FALSE(validate(m)) << "step " << i << ": " << validate(m).message;
    states.push_back(kernel_of(m));
  }
  for (int i = 30; i > 0; --i) {
    ASSERT_TRUE(j.undo(m));
    ASSERT_TRUE(kernel_of(m) == states[i - 1]);
  }
}

TEST(OpsRefineCoregion, BadArgumentsLeaveTheMeshUnchanged) {
  Mesh m = make_capsule(2, 5);
  const Kernel before = kernel_of(m);
  Journal j;
  EXPECT_THROW(refine_coregion(m, &j, FH(0), 0.0), std::invalid_argument);
  EXPECT_THROW(refine_coregion(m, &j, FH(-1), 0.5), std::invalid_argument);
  EXPECT_THROW(refine_coregion(m, &j, FH(100000), 0.5), std::invalid_argument);
  EXPECT_TRUE(kernel_of(m) == before);
  EXPECT_EQ(j.undo_count(), 0u);
}
