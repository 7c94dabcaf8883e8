// Opening and closing (§3.1, Figure 5c): incisions give open PAMs with one
// boundary loop of 2n rib edges; capping it gives a closed valid PAM with a
// new pole; undo/redo are exact.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/cap.h"
#include "ops/incise.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <random>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

namespace {

// n consecutive rib edges along the rib loop through rib half-edge h.
std::vector<VH> rib_path(const Mesh& mesh, HH h, std::size_t n) {
  const PolyMesh& m = mesh.poly();
  std::vector<VH> path{m.from_vertex_handle(h)};
  for (std::size_t i = 0; i < n; ++i) {
    path.push_back(m.to_vertex_handle(h));
    // Continue straight: at a valence-4 vertex the rib opposite the incoming one.
    HH next = m.next_halfedge_handle(m.opposite_halfedge_handle(m.next_halfedge_handle(h)));
    h = next;
  }
  return path;
}

const ValidateOptions kOpen{.check_positions = true, .allow_rib_boundaries = true};

}  // namespace

TEST(OpsInciseCap, IncisionOpensALoopOfTwoNRibEdgesAndACapClosesIt) {
  for (std::size_t n : {2u, 3u, 4u}) {
    Mesh m = make_capsule(3, 8);
    const std::size_t nv = m.n_vertices(), nf = m.n_faces(), poles = m.structure().poles.size();
    HH rib;
    for (HH h : m.poly().halfedges())
      if (m.kind(h) == EdgeKind::Rib && m.poly().valence(m.poly().face_handle(h)) == 4 &&
          m.poly().valence(m.poly().opposite_face_handle(h)) == 4) {
        rib = h;
        break;
      }
    ASSERT_TRUE(rib.is_valid());
    const auto path = rib_path(m, rib, n);
    const Kernel start = kernel_of(m);
    Journal j;
    InciseResult inc = incise(m, &j, path);
    SCOPED_TRACE("n = " + std::to_string(n));
    EXPECT_EQ(validate(m).rule, Rule::OpenBoundary);
    ASSERT_FALSE(validate(m, kOpen)) << validate(m, kOpen).message;
    auto loops = boundary_loops(m);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_EQ(loops[0].size(), 2 * n);
    EXPECT_EQ(m.n_vertices(), nv + n - 1);
    const Kernel opened = kernel_of(m);
    VH pole = cap_boundary(m, &j, inc.boundary);
    ASSERT_FALSE(validate(m)) << validate(m).message;
    EXPECT_EQ(m.n_faces(), nf + 2 * n);
    EXPECT_EQ(m.poly().valence(pole), 2 * n);
    EXPECT_EQ(m.structure().poles.size(), poles + 1);
    // The cut loop became a junction (three regions meet at the path's ends).
    const Skeleton& sk = m.structure().skeleton;
    EXPECT_EQ(std::count(sk.node_kind.begin(), sk.node_kind.end(), NodeKind::Junction), 1);
    const Kernel closed = kernel_of(m);
    ASSERT_TRUE(j.undo(m));
    EXPECT_TRUE(kernel_of(m) == opened);
    ASSERT_TRUE(j.undo(m));
    EXPECT_TRUE(kernel_of(m) == start);
    ASSERT_TRUE(j.redo(m));
    ASSERT_TRUE(j.redo(m));
    EXPECT_TRUE(kernel_of(m) == closed);
  }
}

TEST(OpsInciseCap, BadPathsAndCapsLeaveTheMeshUnchanged) {
  Mesh m = make_capsule(3, 8);
  const Kernel before = kernel_of(m);
  Journal j;
  EXPECT_THROW(incise(m, &j, {VH(0)}), std::invalid_argument);
  EXPECT_THROW(incise(m, &j, {VH(0), VH(1)}), std::invalid_argument);  // a spine
  EXPECT_THROW(incise(m, &j, {VH(1), VH(20)}), std::invalid_argument);  // not adjacent
  EXPECT_THROW(incise(m, &j, {VH(1), VH(2), VH(1)}), std::invalid_argument);
  EXPECT_THROW(incise(m, &j, {VH(1), VH(99999)}), std::invalid_argument);
  EXPECT_THROW(cap_boundary(m, &j, HH(0)), std::invalid_argument);  // not a boundary
  // A one-edge incision opens a two-edge loop, too short for a fan.
  HH rib;
  for (HH h : m.poly().halfedges())
    if (m.kind(h) == EdgeKind::Rib && m.poly().valence(m.poly().face_handle(h)) == 4 &&
        m.poly().valence(m.poly().opposite_face_handle(h)) == 4)
      rib = h;
  InciseResult one = incise(m, &j, {m.poly().from_vertex_handle(rib), m.poly().to_vertex_handle(rib)});
  ASSERT_EQ(boundary_loops(m)[0].size(), 2u);
  const Kernel opened = kernel_of(m);
  EXPECT_THROW(cap_boundary(m, &j, one.boundary), std::invalid_argument);
  EXPECT_TRUE(kernel_of(m) == opened);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  EXPECT_EQ(j.undo_count(), 0u);
}

TEST(OpsInciseCap, RandomIncisionsAndCapsStayValid) {
  const std::uint64_t seed = 17;
  std::mt19937_64 rng(seed);
  Mesh m = make_junction(3, 3);
  Journal j;
  std::vector<Kernel> states{kernel_of(m)};
  int done = 0;
  for (int i = 0; i < 60; ++i) {
    // A random quad-quad rib edge whose ends have valence 4.
    HH h(int(rng() % m.poly().n_halfedges()));
    const PolyMesh& p = m.poly();
    if (m.kind(h) != EdgeKind::Rib || p.valence(p.face_handle(h)) != 4 ||
        p.valence(p.opposite_face_handle(h)) != 4 || p.valence(p.from_vertex_handle(h)) != 4)
      continue;
    const std::size_t n = 2 + rng() % 2;
    const auto path = rib_path(m, h, n);
    bool ok = true;
    for (VH v : path) ok = ok && p.valence(v) == 4;
    if (!ok) continue;
    InciseResult inc;
    try {
      inc = incise(m, &j, path);
    } catch (const std::invalid_argument&) {
      ASSERT_TRUE(kernel_of(m) == states.back());
      continue;
    }
    ASSERT_FALSE(validate(m, kOpen)) << "seed " << seed << " step " << i;
    cap_boundary(m, &j, inc.boundary);
    ASSERT_FALSE(validate(m)) << "seed " << seed << " step " << i << ": " << validate(m).message;
    states.push_back(kernel_of(m));
    ++done;
  }
  EXPECT_GT(done, 3);
  for (std::size_t i = states.size() - 1; i > 0; --i) {
    ASSERT_TRUE(j.undo(m));  // the cap
    ASSERT_TRUE(j.undo(m));  // the incision
    ASSERT_TRUE(kernel_of(m) == states[i - 1]) << "seed " << seed;
  }
}

TEST(OpsInciseCap, CuttingAWholeLoopAndCappingBothSidesGivesTwoPams) {
  Mesh m = make_capsule(4, 6);
  // Rib loop 1 (vertices 7..12 of the capsule's second loop).
  std::vector<VH> loop;
  for (int j = 0; j < 6; ++j) loop.push_back(VH(1 + 6 + j));
  loop.push_back(loop.front());
  const Kernel start = kernel_of(m);
  Journal j;
  InciseResult cut = incise(m, &j, loop);
  ASSERT_FALSE(validate(m, kOpen)) << validate(m, kOpen).message;
  auto loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_EQ(loops[0].size(), 6u);
  EXPECT_EQ(loops[1].size(), 6u);
  EXPECT_EQ(cut.new_vertices.size(), 6u);
  cap_boundary(m, &j, cut.boundary);
  cap_boundary(m, &j, cut.other_boundary);
  ASSERT_FALSE(validate(m)) << validate(m).message;
  // Two capsules: four poles, two paths in the skeleton.
  const Structure& st = m.structure();
  EXPECT_EQ(st.poles.size(), 4u);
  EXPECT_EQ(st.rib_loop_count, 5u);
  EXPECT_EQ(st.skeleton.node_count() - st.skeleton.arcs.size(), 2u);  // two trees
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == start);
}
