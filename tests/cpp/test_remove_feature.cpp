// Removing a feature (§3.1): cut at a loop, delete one side, cap the hole;
// the skeleton loses exactly the branch's nodes; refusals change nothing.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "mesh/skeleton_queries.h"
#include "ops/remove_feature.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

TEST(OpsRemoveFeature, RemovingABranchOfTheJunctionLeavesAValidCapsuleLikeShape) {
  Mesh m = make_junction(2, 3);
  const Structure st0 = m.structure();
  // A rib of the second loop of some branch: find a loop node of degree 2
  // whose neighbours are a loop and... simply take a rib whose vertices are
  // valence 4 and walk: remove the side away from the junction.
  const Kernel start = kernel_of(m);
  int removed = 0;
  for (HH h : m.poly().halfedges()) {
    if (m.kind(h) != EdgeKind::Rib || m.poly().valence(m.poly().from_vertex_handle(h)) != 4) continue;
    Mesh c = m;
    Journal j;
    RemoveFeatureResult r;
    const std::size_t branch_nodes = branch_on_side(m, h).nodes.size();
    try {
      r = remove_feature(c, &j, h);
    } catch (const std::domain_error&) {
      EXPECT_TRUE(kernel_of(c) == start);
      continue;
    }
    ASSERT_FALSE(validate(c)) << validate(c).message;
    const Structure& st = c.structure();
    // One new pole replaces what was cut off; the skeleton is still a tree.
    EXPECT_EQ(st.skeleton.node_count(), st.skeleton.arcs.size() + 1);
    EXPECT_LT(c.n_faces(), m.n_faces());
    // The cap adds one triangle per loop edge (the pole's valence); a
    // junction hole is stitched instead, adding nothing.
    if (r.pole.is_valid()) {
      EXPECT_EQ(c.n_faces(), m.n_faces() - r.removed_faces + c.poly().valence(r.pole));
    } else {
      EXPECT_EQ(c.n_faces(), m.n_faces() - r.removed_faces);
    }
    // Cutting off a branch tip keeps three poles; cutting off the junction
    // side (two branches) leaves the tip's pole and the cap's.
    EXPECT_TRUE(st.poles.size() == 3 || st.poles.size() == 2) << st.poles.size();
    const auto junctions = std::count(st.skeleton.node_kind.begin(), st.skeleton.node_kind.end(),
                                      NodeKind::Junction);
    EXPECT_EQ(junctions, st.poles.size() == 3 ? 1 : 0);
    // Exactly the branch's nodes go; a cap adds its pole.
    EXPECT_EQ(st.skeleton.node_count(),
              st0.skeleton.node_count() - branch_nodes + (r.pole.is_valid() ? 1 : 0));
    ASSERT_TRUE(j.undo(c));
    EXPECT_TRUE(kernel_of(c) == start);
    ++removed;
    if (removed > 12) break;
  }
  EXPECT_GT(removed, 5);
}

TEST(OpsRemoveFeature, RemovingTheCapsulesEndCountsNodes) {
  Mesh m = make_capsule(5, 6);
  // Loop 3 (vertices 1+18 .. 1+23): removing the north side drops loop 4 and
  // the north pole, and the new cap adds a pole: 7 - 2 + 1 = 6 nodes.
  const HH rib = m.poly().find_halfedge(VH(1 + 18), VH(1 + 19));
  // face(rib) is on the side the halfedge runs counter-clockwise around: pick
  // whichever side holds the north pole.
  HH h = rib;
  bool north = false;
  for (VH v : m.poly().fv_range(m.poly().face_handle(h)))
    if (m.point(v)[2] > m.point(VH(1 + 18))[2] + 1e-9) north = true;
  if (!north) h = m.poly().opposite_halfedge_handle(rib);
  Journal j;
  RemoveFeatureResult r = remove_feature(m, &j, h);
  ASSERT_FALSE(validate(m)) << validate(m).message;
  EXPECT_EQ(m.structure().skeleton.node_count(), 6u);
  EXPECT_EQ(m.structure().poles.size(), 2u);
  EXPECT_EQ(r.removed_faces, 6u + 6u);  // one ring of quads and the north fan
  EXPECT_EQ(m.n_faces(), 2 * 6 + 4 * 6 - 12 + 6u);
}

TEST(OpsRemoveFeature, RemovingABranchAtTheJunctionStitchesTheOtherTwo) {
  const Mesh original = make_junction(2, 2);
  const std::size_t nodes0 = original.structure().skeleton.node_count();  // 1 + 3 * 3
  int done = 0;
  for (HH h : original.poly().voh_range(VH(0))) {  // J1's theta ribs, one per branch side
    if (original.kind(h) != EdgeKind::Rib) continue;
    Mesh m = original;
    const Kernel start = kernel_of(m);
    Journal j;
    const std::size_t branch_nodes = branch_on_side(m, h).nodes.size();
    EXPECT_EQ(branch_nodes, 3u);  // two loops and a pole
    remove_feature(m, &j, h);
    ASSERT_FALSE(validate(m)) << validate(m).message;
    const Structure& st = m.structure();
    EXPECT_EQ(st.poles.size(), 2u);
    EXPECT_EQ(std::count(st.skeleton.node_kind.begin(), st.skeleton.node_kind.end(), NodeKind::Junction), 0);
    // The branch's two loops and pole are gone; the junction became a loop.
    EXPECT_EQ(st.skeleton.node_count(), nodes0 - 3);
    for (auto d : st.skeleton.degrees()) EXPECT_LE(d, 2u);  // a path
    EXPECT_EQ(j.undo_count(), 1u);
    ASSERT_TRUE(j.undo(m));
    EXPECT_TRUE(kernel_of(m) == start);
    ++done;
  }
  EXPECT_EQ(done, 3);
}

TEST(OpsRemoveFeature, RefusesNonSeparatingLoops) {
  Mesh t = make_torus(8, 5, 2, 0.5, true);
  const Kernel tk = kernel_of(t);
  HH rib;
  for (HH h : t.poly().halfedges())
    if (t.kind(h) == EdgeKind::Rib) rib = h;
  Journal j;
  EXPECT_THROW(remove_feature(t, &j, rib), std::domain_error);
  EXPECT_TRUE(kernel_of(t) == tk);
  EXPECT_EQ(j.undo_count(), 0u);
  EXPECT_THROW(remove_feature(t, &j, HH(-1)), std::invalid_argument);
}
