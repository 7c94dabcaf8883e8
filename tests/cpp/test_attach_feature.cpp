// Attaching PAM features (§3.1, Figure 5c): incise + attach grows a branch;
// cut + attach replaces one; rib counts are matched by refinement, odd
// differences included; failures leave mesh and journal unchanged.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/attach_feature.h"
#include "ops/incise.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

namespace {

HH quad_quad_rib(const Mesh& m) {
  for (HH h : m.poly().halfedges())
    if (m.kind(h) == EdgeKind::Rib && m.poly().valence(m.poly().face_handle(h)) == 4 &&
        m.poly().valence(m.poly().opposite_face_handle(h)) == 4)
      return h;
  return HH();
}

std::vector<VH> straight_rib_path(const Mesh& mesh, HH h, std::size_t n) {
  const PolyMesh& m = mesh.poly();
  std::vector<VH> path{m.from_vertex_handle(h)};
  for (std::size_t i = 0; i < n; ++i) {
    path.push_back(m.to_vertex_handle(h));
    h = m.next_halfedge_handle(m.opposite_halfedge_handle(m.next_halfedge_handle(h)));
  }
  return path;
}

}  // namespace

TEST(OpsAttachFeature, BranchValidatesAsAnOpenPam) {
  Mesh b = make_branch(3, 6);
  EXPECT_FALSE(validate(b, {.check_positions = true, .allow_rib_boundaries = true}));
  EXPECT_EQ(validate(b).rule, Rule::OpenBoundary);
  ASSERT_EQ(boundary_loops(b).size(), 1u);
  EXPECT_EQ(boundary_loops(b)[0].size(), 6u);
  EXPECT_EQ(b.structure().poles.size(), 1u);
}

TEST(OpsAttachFeature, InciseAndAttachGrowsABranchAtAJunction) {
  for (std::uint32_t spines : {4u, 5u, 3u, 7u}) {  // equal, odd and both directions of difference
    Mesh m = make_capsule(4, 8);
    const Structure st0 = m.structure();
    const Kernel start = kernel_of(m);
    Journal j;
    InciseResult inc = incise(m, &j, straight_rib_path(m, quad_quad_rib(m), 2));  // loop of 4
    const Kernel opened = kernel_of(m);
    Mesh branch = make_branch(3, spines);
    SCOPED_TRACE("branch spines " + std::to_string(spines));
    AttachResult r = attach_feature(m, &j, inc.boundary, branch, 1);
    ASSERT_FALSE(validate(m)) << validate(m).message;
    EXPECT_EQ(r.refinements, std::size_t(std::abs(int(spines) - 4)));
    const Structure& st = m.structure();
    EXPECT_EQ(st.poles.size(), st0.poles.size() + 1);
    const Skeleton& sk = st.skeleton;
    EXPECT_EQ(std::count(sk.node_kind.begin(), sk.node_kind.end(), NodeKind::Junction), 1);
    auto deg = sk.degrees();
    for (std::size_t n = 0; n < sk.node_count(); ++n)
      if (sk.node_kind[n] == NodeKind::Junction) {
        EXPECT_EQ(deg[n], 3u);
      }
    // One step for the attachment; undo restores the incised mesh exactly.
    const Kernel attached = kernel_of(m);
    ASSERT_TRUE(j.undo(m));
    EXPECT_TRUE(kernel_of(m) == opened);
    ASSERT_TRUE(j.undo(m));
    EXPECT_TRUE(kernel_of(m) == start);
    ASSERT_TRUE(j.redo(m));
    ASSERT_TRUE(j.redo(m));
    EXPECT_TRUE(kernel_of(m) == attached);
  }
}

TEST(OpsAttachFeature, CutAndAttachReplacesAnEnd) {
  Mesh m = make_capsule(4, 6);
  std::vector<VH> loop;
  for (int k = 0; k < 6; ++k) loop.push_back(VH(1 + 3 * 6 + k));  // the last rib loop
  loop.push_back(loop.front());
  Journal j;
  InciseResult cut = incise(m, &j, loop);
  // Keep the big piece open and give it a longer branch; cap the cut-off end
  // with another branch so the mesh is closed again.
  attach_feature(m, &j, cut.boundary, make_branch(4, 6), 0);
  attach_feature(m, &j, cut.other_boundary, make_branch(2, 6), 0);
  ASSERT_FALSE(validate(m)) << validate(m).message;
  EXPECT_TRUE(boundary_loops(m).empty());
}

TEST(OpsAttachFeature, FailuresLeaveMeshAndJournalUnchanged) {
  Mesh m = make_capsule(4, 8);
  Journal j;
  InciseResult inc = incise(m, &j, straight_rib_path(m, quad_quad_rib(m), 2));
  const Kernel opened = kernel_of(m);
  const std::size_t steps = j.undo_count(), bytes = j.bytes();
  EXPECT_THROW(attach_feature(m, &j, HH(0), make_branch(2, 4)), std::invalid_argument);
  EXPECT_THROW(attach_feature(m, &j, inc.boundary, make_capsule(2, 4)), std::invalid_argument);
  // A feature whose co-regions end at both... a branch of one ring only has
  // fans reaching the loop; an open tube (two loops) is refused.
  Mesh tube = make_capsule(3, 4);
  incise(tube, nullptr, {VH(1), VH(2), VH(3), VH(4), VH(1)});
  EXPECT_THROW(attach_feature(m, &j, inc.boundary, tube), std::invalid_argument);
  EXPECT_TRUE(kernel_of(m) == opened);
  EXPECT_EQ(j.undo_count(), steps);
  EXPECT_EQ(j.bytes(), bytes);
}
