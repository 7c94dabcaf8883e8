// Stitching two boundary loops (§3.1): cutting a whole loop and stitching
// it back restores a closed valid PAM of the same shape; refusals are exact.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/incise.h"
#include "ops/stitch.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

TEST(OpsStitch, CutThenStitchRestoresTheShape) {
  for (int rotation = 0; rotation < 2; ++rotation) {
    Mesh m = make_capsule(4, 6);
    const Structure st0 = m.structure();
    std::vector<VH> loop;
    for (int k = 0; k < 6; ++k) loop.push_back(VH(1 + 6 + k));
    loop.push_back(loop.front());
    Journal j;
    const Kernel start = kernel_of(m);
    InciseResult cut = incise(m, &j, loop);
    const Kernel opened = kernel_of(m);
    // With the matching rotation the vertices meet their own copies.
    const VH p0 = m.poly().from_vertex_handle(cut.boundary);
    int r = 0;
    const auto c = [&] {
      std::vector<HH> l;
      HH h = cut.other_boundary;
      do {
        l.push_back(h);
        h = m.poly().next_halfedge_handle(h);
      } while (h != cut.other_boundary);
      return l;
    }();
    for (int k = 0; k < 6; ++k)
      if (m.point(m.poly().from_vertex_handle(c[k])) == m.point(p0)) r = k;
    stitch_boundaries(m, &j, cut.boundary, cut.other_boundary, r + rotation);
    ASSERT_FALSE(validate(m)) << validate(m).message;
    EXPECT_EQ(m.n_vertices(), start.vertex_halfedge.size());
    EXPECT_EQ(m.structure().skeleton.node_count(), st0.skeleton.node_count());
    EXPECT_TRUE(boundary_loops(m).empty());
    if (rotation == 0) {
      EXPECT_EQ(flat_positions(m), start.positions);  // same geometry
    }
    ASSERT_TRUE(j.undo(m));
    EXPECT_TRUE(kernel_of(m) == opened);
    ASSERT_TRUE(j.undo(m));
    EXPECT_TRUE(kernel_of(m) == start);
  }
}

TEST(OpsStitch, RefusalsLeaveTheMeshUnchanged) {
  Mesh m = make_capsule(4, 6);
  std::vector<VH> loop;
  for (int k = 0; k < 6; ++k) loop.push_back(VH(1 + 6 + k));
  loop.push_back(loop.front());
  InciseResult cut = incise(m, nullptr, loop);
  const Kernel opened = kernel_of(m);
  Journal j;
  EXPECT_THROW(stitch_boundaries(m, &j, cut.boundary, cut.boundary), std::invalid_argument);
  EXPECT_THROW(stitch_boundaries(m, &j, cut.boundary, HH(0)), std::invalid_argument);
  EXPECT_TRUE(kernel_of(m) == opened);
  EXPECT_EQ(j.undo_count(), 0u);
}
