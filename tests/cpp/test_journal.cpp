// The undo journal: bit-identical undo/redo over mixed edits, groups, budget.
#include "journal/journal.h"
#include "mesh/validate.h"
#include "mesh/fixtures.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <random>

using namespace pam;
using pam::test::State;
using pam::test::state_of;

namespace {

// One random edit through the journal; returns its kind for diagnostics.
int random_edit(Mesh& m, Journal& j, std::mt19937_64& rng, int i) {
  std::uniform_real_distribution<double> u(-1, 1);
  const std::uint32_t nv = std::uint32_t(m.n_vertices());
  const int kind = int(rng() % 4);
  if (kind == 0) {  // move a random subset (with a repeated id)
    std::vector<std::uint32_t> ids;
    for (int k = 0; k < 5; ++k) ids.push_back(std::uint32_t(rng() % nv));
    ids.push_back(ids[0]);
    j.record_move(m, "move", ids);
    for (auto v : ids) m.set_point(VH(int(v)), m.point(VH(int(v))) + OpenMesh::Vec3d(u(rng), u(rng), u(rng)) * 0.1);
  } else if (kind == 1) {  // transform everything
    j.record_move(m, "transform", {});
    const double s = 1 + 0.01 * u(rng);
    for (VH v : m.poly().vertices()) m.set_point(v, m.point(v) * s + OpenMesh::Vec3d(0.1 / 3, 0, 0));
  } else if (kind == 2) {  // a group of two moves
    j.begin_group("gesture " + std::to_string(i));
    for (int g = 0; g < 2; ++g) {
      std::uint32_t v = std::uint32_t(rng() % nv);
      j.record_move(m, "drag", {v});
      m.set_point(VH(int(v)), m.point(VH(int(v))) + OpenMesh::Vec3d(u(rng), 0, 0));
    }
    j.end_group();
  } else {  // replace the whole mesh
    Mesh other = (i % 2) ? make_capsule(2 + i % 3, 5 + i % 4) : make_junction(1, 1 + i % 2);
    j.replace(m, std::move(other), "load");
  }
  return kind;
}

}  // namespace

TEST(Journal, HundredMixedEditsUndoRedoBitIdentical) {
  const std::uint64_t seed = 20261213;
  std::mt19937_64 rng(seed);
  Mesh m = make_capsule(4, 9);
  Journal j;
  std::vector<State> states{state_of(m)};
  for (int i = 0; i < 100; ++i) {
    random_edit(m, j, rng, i);
    states.push_back(state_of(m));
  }
  ASSERT_EQ(j.undo_count(), 100u) << "seed " << seed;
  for (int i = 100; i > 0; --i) {
    ASSERT_TRUE(j.undo(m));
    ASSERT_TRUE(state_of(m) == states[i - 1]) << "after undo to state " << i - 1 << ", seed " << seed;
    // The derived structure follows the restored mesh.
    EXPECT_FALSE(validate(m));
  }
  EXPECT_FALSE(j.undo(m));
  for (int i = 1; i <= 100; ++i) {
    ASSERT_TRUE(j.redo(m));
    ASSERT_TRUE(state_of(m) == states[i]) << "after redo to state " << i << ", seed " << seed;
  }
  EXPECT_FALSE(j.redo(m));
}

TEST(Journal, NewEditClearsRedo) {
  Mesh m = make_capsule(2, 5);
  Journal j;
  j.record_move(m, "a", {1});
  m.set_point(VH(1), OpenMesh::Vec3d(1, 2, 3));
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(j.can_redo());
  j.record_move(m, "b", {2});
  EXPECT_FALSE(j.can_redo());
  EXPECT_EQ(*j.undo_name(), "b");
}

TEST(Journal, GroupsNestAndEmptyGroupsVanish) {
  Mesh m = make_capsule(2, 5);
  Journal j;
  j.begin_group("outer");
  j.begin_group("inner");
  j.record_move(m, "x", {1});
  m.set_point(VH(1), OpenMesh::Vec3d(7, 7, 7));
  j.end_group();
  EXPECT_THROW(j.undo(m), std::logic_error);
  j.end_group();
  EXPECT_EQ(j.undo_count(), 1u);
  EXPECT_EQ(*j.undo_name(), "outer");
  j.begin_group("empty");
  j.end_group();
  EXPECT_EQ(j.undo_count(), 1u);
  EXPECT_THROW(j.end_group(), std::logic_error);
}

TEST(Journal, BudgetDropsOldestSteps) {
  Mesh m = make_capsule(3, 16);
  Journal j;
  for (int i = 0; i < 10; ++i) j.record_move(m, "all", {});
  const std::size_t one = j.bytes() / 10;
  EXPECT_GT(one, m.n_vertices() * sizeof(OpenMesh::Vec3d));
  j.set_budget(3 * one + one / 2);
  EXPECT_EQ(j.undo_count(), 3u);
  EXPECT_LE(j.bytes(), j.budget());
  // The newest step is never dropped: the last change stays undoable.
  j.set_budget(1);
  EXPECT_EQ(j.undo_count(), 1u);
  EXPECT_EQ(j.bytes(), one);
  j.record_move(m, "newest", {});
  EXPECT_EQ(j.undo_count(), 1u);
  EXPECT_EQ(*j.undo_name(), "newest");
  j.check_invariants();
  EXPECT_TRUE(j.undo(m));
  EXPECT_FALSE(j.undo(m));
  EXPECT_EQ(j.redo_count(), 1u);  // and the undone step can be redone
  // A budget of 0 asks for no undo: nothing is kept.
  j.set_budget(0);
  EXPECT_EQ(j.redo_count(), 0u);
  j.record_move(m, "dropped", {});
  EXPECT_EQ(j.undo_count(), 0u);
  EXPECT_EQ(j.bytes(), 0u);
  j.check_invariants();
}

TEST(Journal, SnapshotRestoresIdsAndLabels) {
  Mesh m = make_torus(8, 4, 2, 0.5, true);
  const State before = state_of(m);
  Journal j;
  j.replace(m, make_torus(8, 4, 2, 0.5, false), "relabel");
  EXPECT_FALSE(state_of(m) == before);
  EXPECT_EQ(m.structure().rib_loop_count, 4u);
  j.undo(m);
  EXPECT_TRUE(state_of(m) == before);
  EXPECT_EQ(m.structure().rib_loop_count, 8u);
}
