// The journal's accounting under every kind of step: 1,000 seeded sequences
// mixing vertex moves, local topology edits (§3.1 refine/contract), snapshots
// of growing (polar subdivision) and shrinking meshes, simplification, nested
// groups, budgets down to a few KB, clears, undo and redo. After every
// operation the accounting invariant is checked (Journal::check_invariants),
// the undo/redo counts must match a model of the history, the last change
// must still be undoable, and every undo and redo must give back the exact
// state (positions, connectivity, labels and ids) the model remembers.
// Seeded (PAMESH_TEST_SEED overrides); the seed is printed.
#include "journal/journal.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "ops/contract_region.h"
#include "ops/refine_region.h"
#include "process/polar_subdivision.h"
#include "process/simplify.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <random>
#include <string>

using namespace pam;
using pam::test::Kernel;
using pam::test::kernel_of;

namespace {

// The history the journal should hold: hist[pos] is the present, hist[pos-k]
// the state k undos away, hist[pos+k] the state k redos away.
struct Model {
  std::deque<Kernel> hist;
  std::size_t pos = 0;

  // A top-level step landed: redo history goes, the present is new.
  void push(const Kernel& now) {
    hist.erase(hist.begin() + std::ptrdiff_t(pos) + 1, hist.end());
    hist.push_back(now);
    ++pos;
  }
  // Forget what the journal dropped under its budget (or cleared).
  void trim(std::size_t undo_count, std::size_t redo_count) {
    while (pos > undo_count) {
      hist.pop_front();
      --pos;
    }
    while (hist.size() - 1 - pos > redo_count) hist.pop_back();
  }
  std::size_t redos() const { return hist.size() - 1 - pos; }
};

const std::size_t kBudgets[] = {3u << 10, 8u << 10, 20u << 10, 100u << 10, SIZE_MAX};

// One sequence; returns an error text, empty when every check held.
std::string run_sequence(std::uint64_t seed, int& steps_done) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Mesh m = (seed % 3 == 0) ? make_capsule(3, 6) : (seed % 3 == 1) ? make_junction(2, 2) : make_capsule(2, 5);
  Journal j;
  j.set_budget(kBudgets[rng() % 5]);
  Model model;
  model.hist.push_back(kernel_of(m));
  int depth = 0;             // open groups
  bool group_edited = false; // something was recorded inside the open groups
  const int length = 10 + int(rng() % 30);
  for (int step = 0; step < length; ++step, ++steps_done) {
    const std::string where = "seed " + std::to_string(seed) + " step " + std::to_string(step);
    const int kind = int(rng() % 12);
    const Kernel before = kernel_of(m);
    const std::size_t undo_before = j.undo_count(), redo_before = j.redo_count();
    bool recorded = false;  // one top-level step or one step into a group
    try {
      switch (kind) {
        case 0: {  // move a few vertices (with a repeat)
          std::vector<std::uint32_t> ids;
          for (int k = 0; k < 4; ++k) ids.push_back(std::uint32_t(rng() % m.n_vertices()));
          ids.push_back(ids[0]);
          j.record_move(m, "move", ids);
          for (auto v : ids)
            m.set_point(VH(int(v)), m.point(VH(int(v))) + OpenMesh::Vec3d(u(rng), u(rng), u(rng)) * 0.01);
          recorded = true;
          break;
        }
        case 1: {  // move everything
          j.record_move(m, "transform", {});
          const double s = 1 + 0.01 * u(rng);
          for (VH v : m.poly().vertices()) m.set_point(v, m.point(v) * s);
          recorded = true;
          break;
        }
        case 2:  // local edit that grows the mesh
          if (m.n_faces() > 600) break;
          refine_region(m, &j, FH(int(rng() % m.n_faces())), 0.3 + 0.4 * (u(rng) + 1) / 2);
          recorded = true;
          break;
        case 3:  // local edit that may be refused
          contract_region(m, &j, FH(int(rng() % m.n_faces())));
          recorded = true;
          break;
        case 4:  // snapshot of a growing mesh
          if (m.n_faces() > 300) break;
          j.replace(m, polar_subdivide(m), "subdivide");
          recorded = true;
          break;
        case 5:  // snapshot of a shrinking mesh
          j.replace(m, make_capsule(1 + std::uint32_t(rng() % 2), 4 + std::uint32_t(rng() % 2)), "load");
          recorded = true;
          break;
        case 6: {  // simplification: its contractions as one group
          SimplifyOptions o;
          o.target_faces = std::uint32_t(m.n_faces() / 2);
          j.begin_group("simplify");
          const SimplifyResult r = simplify(m, &j, o);
          j.end_group();
          recorded = r.regions_removed + r.coregions_removed > 0;
          break;
        }
        case 7:
          if (depth < 2) {
            j.begin_group("gesture");
            ++depth;
          }
          break;
        case 8:
          if (depth > 0) {
            j.end_group();
            if (--depth == 0 && group_edited) {
              model.push(kernel_of(m));
              group_edited = false;
            }
          }
          break;
        case 9:
          j.set_budget(kBudgets[rng() % 5]);
          break;
        case 10:
          if (depth == 0 && model.pos > 0) {
            if (!j.undo(m)) return where + ": undo refused with " + std::to_string(model.pos) + " steps";
            --model.pos;
            if (!(kernel_of(m) == model.hist[model.pos])) return where + ": undo is not exact";
          }
          break;
        default:
          if (depth == 0 && model.redos() > 0) {
            if (!j.redo(m)) return where + ": redo refused";
            ++model.pos;
            if (!(kernel_of(m) == model.hist[model.pos])) return where + ": redo is not exact";
          } else if (depth == 0 && rng() % 8 == 0) {
            j.clear();
          }
          break;
      }
    } catch (const std::domain_error&) {
      // A refused operation leaves mesh and journal as they were.
      if (!(kernel_of(m) == before)) return where + ": a refused operation changed the mesh";
      if (j.undo_count() != undo_before || j.redo_count() != redo_before)
        return where + ": a refused operation changed the journal";
      recorded = false;
    }
    if (recorded) {
      if (Violation v = validate(m)) return where + ": invalid PAM: " + v.message;
      if (depth == 0) {
        model.push(kernel_of(m));
      } else {
        group_edited = true;
      }
    }
    try {
      j.check_invariants();
    } catch (const std::logic_error& e) {
      return where + ": " + e.what();
    }
    if (j.bytes() > (std::size_t{1} << 30)) return where + ": implausible size " + std::to_string(j.bytes());
    model.trim(j.undo_count(), j.redo_count());
    if (j.undo_count() != model.pos || j.redo_count() != model.redos())
      return where + ": journal has " + std::to_string(j.undo_count()) + " undo / " +
             std::to_string(j.redo_count()) + " redo, history has " + std::to_string(model.pos) +
             " / " + std::to_string(model.redos());
    // The change just made can always be undone, whatever the budget.
    if (recorded && depth == 0 && !j.can_undo()) return where + ": the last change cannot be undone";
  }
  while (depth-- > 0) j.end_group();
  // Walk the whole remaining history back and forth.
  model.trim(j.undo_count(), j.redo_count());
  if (group_edited) model.push(kernel_of(m));
  while (j.undo(m)) {
    --model.pos;
    if (!(kernel_of(m) == model.hist[model.pos])) return "seed " + std::to_string(seed) + ": final undo is not exact";
  }
  while (j.redo(m)) {
    ++model.pos;
    if (!(kernel_of(m) == model.hist[model.pos])) return "seed " + std::to_string(seed) + ": final redo is not exact";
  }
  j.check_invariants();
  return {};
}

}  // namespace

TEST(JournalRandom, ThousandSequencesKeepExactAccountingAndStates) {
  std::uint64_t seed = 20261217;
  if (const char* env = std::getenv("PAMESH_TEST_SEED")) seed = std::strtoull(env, nullptr, 10);
  std::printf("JournalRandom seed %llu (set PAMESH_TEST_SEED to repeat another)\n",
              static_cast<unsigned long long>(seed));
  int steps = 0;
  for (std::uint64_t s = 0; s < 1000; ++s) {
    const std::string error = run_sequence(seed + s, steps);
    ASSERT_TRUE(error.empty()) << error;
  }
  std::printf("JournalRandom: %d operations checked\n", steps);
  EXPECT_GT(steps, 20000);
}

// Defect: after undoing a snapshot of a larger mesh, the next edit dropped a
// redo step counted at its new (larger) size, the total wrapped to about
// 2^64 and every later step was dropped at once.
TEST(Journal, UndoOfGrowingSnapshotThenEditKeepsUndo) {
  Mesh m = make_capsule(3, 8);
  Journal j;
  j.replace(m, polar_subdivide(m), "subdivide");
  ASSERT_TRUE(j.undo(m));
  j.record_move(m, "move", {0, 1});
  j.check_invariants();
  EXPECT_LT(j.bytes(), std::size_t{1} << 30);
  EXPECT_TRUE(j.can_undo());
  j.record_move(m, "move again", {2});
  EXPECT_EQ(j.undo_count(), 2u);
}

// Defect: after undoing a snapshot of a smaller mesh, each undo-then-edit
// cycle left phantom bytes.
TEST(Journal, UndoOfShrinkingSnapshotLeavesNoPhantomBytes) {
  Mesh m = polar_subdivide(make_capsule(3, 8));
  Journal j;
  j.record_move(m, "first", {0});
  std::size_t expected = 0;
  for (int cycle = 0; cycle < 20; ++cycle) {
    j.replace(m, make_capsule(1, 4), "load smaller");
    ASSERT_TRUE(j.undo(m));
    j.record_move(m, "edit", {1});  // drops the snapshot from redo
    j.check_invariants();
    if (cycle == 0) expected = j.bytes();
    EXPECT_EQ(j.bytes(), expected) << "cycle " << cycle;
    ASSERT_TRUE(j.undo(m));  // "edit" waits in redo; the next replace drops it
  }
}

// Defect: an open group's steps were not counted, and a group larger than
// the budget was dropped whole at its end.
TEST(Journal, OpenGroupCountsAndSurvivesTheBudget) {
  Mesh m = make_capsule(3, 8);
  Journal j;
  j.set_budget(50u << 10);
  j.record_move(m, "before", {0});
  j.begin_group("gesture");
  for (int i = 0; i < 5000; ++i) j.record_move(m, "drag", {std::uint32_t(i % m.n_vertices())});
  EXPECT_GT(j.bytes(), 5000u * sizeof(OpenMesh::Vec3d));
  j.check_invariants();
  j.end_group();
  j.check_invariants();
  EXPECT_EQ(j.undo_count(), 1u);  // "before" was dropped for the group, the group stays
  EXPECT_EQ(*j.undo_name(), "gesture");
}
