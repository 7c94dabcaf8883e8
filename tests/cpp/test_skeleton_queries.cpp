// Skeleton queries (§3.1): adjacent loops, branches, spine chains, nearest loop.
#include "mesh/fixtures.h"
#include "mesh/skeleton_queries.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pam;

TEST(SkeletonQueries, CapsuleLoopsFormAPath) {
  Mesh m = make_capsule(4, 6);
  const Structure& st = m.structure();
  std::size_t ends = 0;
  for (std::uint32_t l = 0; l < st.rib_loop_count; ++l) {
    const auto adj = adjacent_loops(m, l);
    EXPECT_TRUE(adj.size() == 1 || adj.size() == 2);
    ends += adj.size() == 1;
  }
  EXPECT_EQ(ends, 2u);
  EXPECT_THROW(adjacent_loops(m, 99), std::out_of_range);
}

TEST(SkeletonQueries, BranchOfAJunctionArmHoldsOneBranch) {
  Mesh m = make_junction(2, 3);
  const Structure& st = m.structure();
  const Skeleton& sk = st.skeleton;
  // A rib of a loop next to a pole's fan: the side of the fan is the fan.
  for (HH h : m.poly().halfedges()) {
    if (m.kind(h) != EdgeKind::Rib || m.poly().valence(m.poly().face_handle(h)) != 3) continue;
    const Branch b = branch_on_side(m, h);
    ASSERT_EQ(b.nodes.size(), 1u);
    EXPECT_EQ(sk.node_kind[b.nodes[0]], NodeKind::Pole);
    EXPECT_EQ(b.vertices.size(), 1u);
    EXPECT_EQ(b.faces.size(), m.poly().valence(VH(int(b.vertices[0]))));
    // The other side holds everything else but the loop.
    const Branch other = branch_on_side(m, m.poly().opposite_halfedge_handle(h));
    EXPECT_EQ(other.nodes.size() + b.nodes.size() + 1, sk.node_count());
    EXPECT_EQ(other.faces.size() + b.faces.size(), m.n_faces());
    const auto junction = std::uint32_t(
        std::find(sk.node_kind.begin(), sk.node_kind.end(), NodeKind::Junction) - sk.node_kind.begin());
    ASSERT_LT(junction, sk.node_count());
    EXPECT_TRUE(std::binary_search(other.nodes.begin(), other.nodes.end(), junction));
    break;
  }
  EXPECT_THROW(branch_on_side(m, HH(-1)), std::invalid_argument);
}

TEST(SkeletonQueries, SpineChainWalksToTheLoop) {
  Mesh m = make_capsule(5, 8);
  const Structure& st = m.structure();
  const VH south(0);
  for (std::uint32_t l = 0; l < st.rib_loop_count; ++l) {
    const auto chain = spine_chain(m, south, l);
    ASSERT_GE(chain.size(), 2u);
    EXPECT_EQ(chain.front(), south);
    EXPECT_EQ(st.skeleton.vertex_node[chain.back().idx()], l);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      const HH h = m.poly().find_halfedge(chain[i], chain[i + 1]);
      ASSERT_TRUE(h.is_valid());
      EXPECT_EQ(m.kind(h), EdgeKind::Spine);
    }
  }
  // A vertex on the loop needs no chain.
  EXPECT_TRUE(spine_chain(m, VH(1), st.skeleton.vertex_node[1]).empty());
}

TEST(SkeletonQueries, NearestLoopByBarycentre) {
  Mesh m = make_capsule(5, 8, 1.0, 6.0);
  const auto pos = m.node_positions();
  for (std::uint32_t l = 0; l < m.structure().rib_loop_count; ++l)
    EXPECT_EQ(nearest_loop(m, pos[l] + OpenMesh::Vec3d(0.3, -0.2, 0.01)), l);
}
