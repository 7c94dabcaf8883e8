// Region refinement (§3.1, Figure 5a) on every fixture: validity, counts,
// the skeleton gaining one node on the right arc, and exact undo/redo.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/refine_region.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;


TEST(OpsRefineRegion, EveryRegionOfEveryFixture) {
  int fixture = 0;
  for (const Mesh& original : pam::test::op_fixtures()) {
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
      const Kernel before = kernel_of(m);
      Journal j;
      RefineRegionResult res = refine_region(m, &j, face, 0.3);
      SCOPED_TRACE("fixture " + std::to_string(fixture) + " region " + std::to_string(r));
      ASSERT_FALSE(validate(m)) << validate(m).message;
      EXPECT_EQ(res.new_vertices.size(), region_faces);
      EXPECT_EQ(m.n_vertices(), original.n_vertices() + region_faces);
      EXPECT_EQ(m.n_faces(), original.n_faces() + region_faces);
      EXPECT_EQ(m.n_edges(), original.n_edges() + 2 * region_faces);
      const Structure& st = m.structure();
      // One more rib loop, region and skeleton node; the skeleton's shape is
      // the same with the arc of region r subdivided.
      EXPECT_EQ(st.rib_loop_count, st0.rib_loop_count + 1);
      EXPECT_EQ(st.region_kind.size(), st0.region_kind.size() + 1);
      EXPECT_EQ(st.skeleton.node_count(), st0.skeleton.node_count() + 1);
      EXPECT_EQ(st.poles.size(), st0.poles.size());
      EXPECT_EQ(st.coregion_count, st0.coregion_count);
      // The new loop's node has degree 2 and sits between the arc's two nodes.
      const std::uint32_t new_node = st.skeleton.vertex_node[res.new_vertices[0].idx()];
      for (VH v : res.new_vertices) EXPECT_EQ(st.skeleton.vertex_node[v.idx()], new_node);
      EXPECT_EQ(st.skeleton.degrees()[new_node], 2u);
      // ... on the right arc: its neighbours are the nodes the refined
      // region joined (found again through vertices that kept their ids).
      {
        const auto arc0 = st0.skeleton.arcs[r];
        VH v0, v1;
        for (VH v : original.poly().vertices()) {
          if (!v0.is_valid() && st0.skeleton.vertex_node[v.idx()] == arc0[0]) v0 = v;
          if (!v1.is_valid() && st0.skeleton.vertex_node[v.idx()] == arc0[1]) v1 = v;
        }
        std::vector<std::uint32_t> expected{st.skeleton.vertex_node[v0.idx()], st.skeleton.vertex_node[v1.idx()]};
        std::vector<std::uint32_t> neighbours;
        for (const auto& a : st.skeleton.arcs) {
          if (a[0] == new_node) neighbours.push_back(a[1]);
          if (a[1] == new_node) neighbours.push_back(a[0]);
        }
        std::sort(expected.begin(), expected.end());
        std::sort(neighbours.begin(), neighbours.end());
        EXPECT_EQ(neighbours, expected);
      }
      EXPECT_EQ(st.skeleton.node_vertex_count[new_node], region_faces);
      // Old ids keep their positions.
      for (std::size_t v = 0; v < original.n_vertices(); ++v)
        EXPECT_EQ(m.point(VH(int(v))), original.point(VH(int(v))));
      const Kernel after = kernel_of(m);
      ASSERT_TRUE(j.undo(m));
      EXPECT_TRUE(kernel_of(m) == before);
      EXPECT_FALSE(validate(m));
      ASSERT_TRUE(j.redo(m));
      EXPECT_TRUE(kernel_of(m) == after);
    }
    ++fixture;
  }
}

TEST(OpsRefineRegion, NewVerticesAtParameterT) {
  Mesh m = make_capsule(2, 6, 1.0, 4.0);
  // Face 0 is in the south fan: t is measured from the rib loop towards the pole.
  auto res = refine_region(m, nullptr, FH(0), 0.25);
  const OpenMesh::Vec3d pole = m.point(VH(0));
  for (VH v : res.new_vertices) {
    // On a spine from a loop-0 vertex (z = -2 cos(pi/3) = -1) to the pole (z = -2).
    EXPECT_NEAR(m.point(v)[2], -1.0 + 0.25 * (pole[2] + 1.0), 1e-12);
  }
}

TEST(OpsRefineRegion, RepeatedRefinementStaysValidAndUndoesExactly) {
  std::mt19937_64 rng(7);
  Mesh m = make_junction(1, 1);
  Journal j;
  std::vector<Kernel> states{kernel_of(m)};
  for (int i = 0; i < 40; ++i) {
    FH f(int(rng() % m.n_faces()));
    refine_region(m, &j, f, 0.2 + 0.6 * double(rng() % 100) / 100.0);
    ASSERT_FALSE(validate(m)) << "step " << i << ": " << validate(m).message;
    states.push_back(kernel_of(m));
  }
  EXPECT_EQ(m.structure().skeleton.node_count(), 1 + 3 * 2 + 40u);
  for (int i = 40; i > 0; --i) {
    ASSERT_TRUE(j.undo(m));
    ASSERT_TRUE(kernel_of(m) == states[i - 1]) << "undo to " << i - 1;
  }
  for (int i = 1; i <= 40; ++i) {
    ASSERT_TRUE(j.redo(m));
    ASSERT_TRUE(kernel_of(m) == states[i]) << "redo to " << i;
  }
}

TEST(OpsRefineRegion, BadArgumentsLeaveTheMeshUnchanged) {
  Mesh m = make_capsule(2, 5);
  const Kernel before = kernel_of(m);
  Journal j;
  EXPECT_THROW(refine_region(m, &j, FH(0), 0.0), std::invalid_argument);
  EXPECT_THROW(refine_region(m, &j, FH(0), 1.0), std::invalid_argument);
  EXPECT_THROW(refine_region(m, &j, FH(0), std::nan("")), std::invalid_argument);
  EXPECT_THROW(refine_region(m, &j, FH(9999), 0.5), std::invalid_argument);
  // A mislabelled region cannot be walked.
  Mesh bad = m;
  bad.set_kind(bad.poly().edge_handle(bad.poly().halfedge_handle(VH(0))), EdgeKind::Rib);
  EXPECT_THROW(refine_region(bad, &j, FH(0), 0.5), std::domain_error);
  EXPECT_TRUE(kernel_of(m) == before);
  EXPECT_EQ(j.undo_count(), 0u);
}
