// Dynamic resolution after a §6 gesture (libpam/sculpt/dynamic_resolution.h):
// a stretched branch is refined until every spine and rib edge of the area is
// under the target and the mesh stays a valid PAM; a shrunk one is
// contracted; end_with_resolution adds one journal step whose undo and redo
// are bit-exact; bad input and failures change nothing.
#include "journal/journal.h"
#include "mesh/errors.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "sculpt/brush_gesture.h"
#include "sculpt/dynamic_resolution.h"
#include "sculpt/pick.h"
#include "sculpt/pose_gesture.h"
#include "sculpt_helpers.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <span>
#include <stdexcept>
#include <vector>

using namespace pam;
using pam::test::kernel_of;

namespace {

using Vec = OpenMesh::Vec3d;

// Capsule of 21 loops of 12 vertices on an ellipsoid along z in [-6, 6],
// radius 1: spine edges up to ~0.86, rib edges ~0.52.
Mesh capsule() {
  return make_capsule(21, 12, 1.0, 12.0);
}

std::uint32_t vertex_near(const Mesh& m, const Vec& p) {
  return *nearest_vertex(m, p);
}

Eigen::Matrix4d scale(double s) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() *= s;
  return M;
}

// A pose of the capsule's upper part (pin near z = -1, pivot near z = 2)
// scaled by s about the pivot loop's centre, still active.
void pose(Mesh& m, PoseGesture& g, double s) {
  g.begin(m, vertex_near(m, Vec(1, 0, -1)), vertex_near(m, Vec(1, 0, 2)));
  g.update(scale(s));
}

double length(const Mesh& m, EH e) {
  return m.poly().calc_edge_length(e);
}

// The longest spine or rib edge with an endpoint in `ids` (or, with
// from_id set, any endpoint id >= from_id).
double longest_at(const Mesh& m, const std::set<std::uint32_t>& ids,
                  std::size_t from_id = SIZE_MAX) {
  double longest = 0;
  for (EH e : m.poly().edges()) {
    const auto a = std::uint32_t(m.poly().from_vertex_handle(m.poly().halfedge_handle(e, 0)).idx());
    const auto b = std::uint32_t(m.poly().to_vertex_handle(m.poly().halfedge_handle(e, 0)).idx());
    if (ids.count(a) || ids.count(b) || a >= from_id || b >= from_id)
      longest = std::max(longest, length(m, e));
  }
  return longest;
}

struct Counts {
  std::size_t regions, coregions, rib_loops;
};
Counts counts(const Mesh& m) {
  const Structure& s = m.structure();
  return {s.region_kind.size(), s.coregion_count, s.rib_loop_count};
}

// A gesture whose end commits the pose, then fails.
struct FailingEnd {
  PoseGesture& g;
  std::span<const std::uint32_t> affected() const { return g.affected(); }
  void end(Journal& j) {
    g.end(j);
    throw std::runtime_error("failing end");
  }
};

}  // namespace

TEST(DynamicResolution, StretchedBranchEndsUnderTheTargetAndValid) {
  Mesh m = capsule();
  PoseGesture g;
  pose(m, g, 3.0);
  const std::vector<std::uint32_t> area(g.affected().begin(), g.affected().end());
  const std::set<std::uint32_t> in_area(area.begin(), area.end());
  Journal j;
  g.end(j);
  const double target = 1.0;
  ASSERT_GT(longest_at(m, in_area), 2 * target);  // the stretch needs two rounds or more
  const std::vector<double> posed = flat_positions(m);
  const std::size_t n0 = m.n_vertices();
  const Counts before = counts(m);

  ResolutionOptions o;
  o.target_length = target;
  const ResolutionReport r = resample_gesture_area(m, &j, area, o);
  ASSERT_FALSE(validate(m)) << validate(m).message;
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.rounds, 1u);
  EXPECT_GT(r.refined_regions, 0u);
  EXPECT_GT(r.refined_coregions, 0u);
  EXPECT_EQ(r.contracted_regions + r.contracted_coregions, 0u);
  EXPECT_FALSE(r.renumbered);
  EXPECT_TRUE(r.removed_vertices.empty() && r.moved_vertices.empty());
  EXPECT_EQ(r.first_new_vertex, n0);
  EXPECT_EQ(r.new_vertices, m.n_vertices() - n0);
  // Every spine and rib edge of the area, and every edge at a new vertex, is
  // under the target.
  EXPECT_LE(longest_at(m, in_area, n0), target);
  // Each region refinement adds one rib loop and one region, each co-region
  // refinement one co-region.
  const Counts after = counts(m);
  EXPECT_EQ(after.regions, before.regions + r.refined_regions);
  EXPECT_EQ(after.rib_loops, before.rib_loops + r.refined_regions);
  EXPECT_EQ(after.coregions, before.coregions + r.refined_coregions);
  // Existing vertices keep their ids and positions, bit for bit.
  const std::vector<double> now = flat_positions(m);
  ASSERT_GE(now.size(), posed.size());
  EXPECT_TRUE(std::equal(posed.begin(), posed.end(), now.begin()));
  // The pose and the resampling: two steps here (no group was open).
  EXPECT_EQ(j.undo_count(), 2u);
  EXPECT_EQ(*j.undo_name(), "dynamic resolution");
  j.check_invariants();
}

TEST(DynamicResolution, NewRibVerticesFollowTheRoundLoop) {
  // The beyond part is scaled rigidly, so its loops are circles about the z
  // axis: a vertex new on a rib there lies nearer the circle than the
  // chord's midpoint would.
  Mesh m = capsule();
  PoseGesture g;
  pose(m, g, 3.0);
  const std::vector<std::uint32_t> area(g.affected().begin(), g.affected().end());
  Journal j;
  g.end(j);
  const std::size_t n0 = m.n_vertices();
  ResolutionOptions o;
  o.target_length = 1.0;
  const ResolutionReport r = resample_gesture_area(m, &j, area, o);
  ASSERT_GT(r.refined_coregions, 0u);
  const PolyMesh& p = m.poly();
  auto radius = [](const Vec& x) { return std::hypot(x[0], x[1]); };
  int checked = 0;
  for (std::size_t i = n0; i < m.n_vertices(); ++i) {
    const VH v{int(i)};
    std::vector<VH> ends;
    for (HH h : p.voh_range(v))
      if (m.kind(h) == EdgeKind::Rib) ends.push_back(p.to_vertex_handle(h));
    if (ends.size() != 2 || std::size_t(ends[0].idx()) >= n0 || std::size_t(ends[1].idx()) >= n0)
      continue;
    const Vec a = p.point(ends[0]), b = p.point(ends[1]);
    const double rho = radius(a);
    if (std::abs(a[2] - b[2]) > 1e-9 || std::abs(radius(b) - rho) > 1e-9)
      continue;  // not on a circle
    const double chord_error = rho - radius(0.5 * (a + b));
    ASSERT_GT(chord_error, 0);
    EXPECT_LT(std::abs(radius(p.point(v)) - rho), 0.5 * chord_error) << "vertex " << i;
    EXPECT_NEAR(p.point(v)[2], a[2], 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(DynamicResolution, EndWithResolutionIsOneStepAndUndoRedoAreExact) {
  Mesh m = capsule();
  Journal j;
  // An earlier step, so the test sees the count grow rather than start.
  PoseGesture g;
  pose(m, g, 1.2);
  g.end(j);
  ASSERT_EQ(j.undo_count(), 1u);
  const auto before = kernel_of(m);

  pose(m, g, 3.0);
  ResolutionOptions o;
  o.target_length = 1.0;
  o.min_length = 0.1;
  const ResolutionReport r = end_with_resolution(g, m, j, o, "pose");
  EXPECT_FALSE(g.active());
  EXPECT_GT(r.new_vertices, 0u);
  EXPECT_EQ(j.undo_count(), 2u);
  EXPECT_EQ(*j.undo_name(), "pose");
  ASSERT_FALSE(validate(m)) << validate(m).message;
  const auto after = kernel_of(m);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  ASSERT_TRUE(j.redo(m));
  EXPECT_TRUE(kernel_of(m) == after);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  EXPECT_EQ(j.undo_count(), 1u);
  j.check_invariants();

  // The C ABI's form: an open group around end and the resampling.
  pose(m, g, 3.0);
  j.begin_group("pose");
  g.end(j);
  const std::vector<std::uint32_t> area(g.affected().begin(), g.affected().end());
  resample_gesture_area(m, &j, area, o);
  j.end_group();
  EXPECT_EQ(j.undo_count(), 2u);
  EXPECT_TRUE(kernel_of(m) == after);  // the same gesture gives the same mesh
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  ASSERT_TRUE(j.redo(m));
  EXPECT_TRUE(kernel_of(m) == after);
  j.check_invariants();
}

TEST(DynamicResolution, WorksForABrushGestureToo) {
  // A tall bump stretches the spines and ribs under the brush.
  Mesh m = capsule();
  const auto before = kernel_of(m);
  BrushGesture g;
  g.begin(m, vertex_near(m, Vec(1, 0, 0)), 1.5);
  g.update(1.5);
  const std::vector<std::uint32_t> area(g.affected().begin(), g.affected().end());
  const std::set<std::uint32_t> in_area(area.begin(), area.end());
  const double target = 0.7;
  ASSERT_GT(longest_at(m, in_area), target);
  Journal j;
  ResolutionOptions o;
  o.target_length = target;
  o.min_length = 0.05;
  const ResolutionReport r = end_with_resolution(g, m, j, o, "sculpt");
  ASSERT_FALSE(validate(m)) << validate(m).message;
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.new_vertices, 0u);
  // (Edges at new vertices outside the area, from co-regions running on
  // round the capsule, may be as long as the unbrushed capsule's.)
  EXPECT_LE(longest_at(m, in_area), target);
  EXPECT_EQ(j.undo_count(), 1u);
  const auto after = kernel_of(m);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  ASSERT_TRUE(j.redo(m));
  EXPECT_TRUE(kernel_of(m) == after);
  j.check_invariants();
}

TEST(DynamicResolution, StretchedLegOfAConvertedCreature) {
  // A PAM from the conversion (§4), with junctions and uneven loops: a leg
  // posed (pivot three loops from a foot's pole, pin inferred) and scaled
  // 2.5x, then resampled to the leg's own longest edge before the pose.
  Mesh m = pam::test::converted_creature();
  const Skeleton& sk = m.structure().skeleton;
  const std::uint32_t cur = pam::test::node_loops_from_a_pole(m, 3);
  ASSERT_EQ(sk.node_kind[cur], NodeKind::Loop);
  std::uint32_t pivot = 0;
  while (sk.vertex_node[pivot] != cur) ++pivot;
  const auto before = kernel_of(m);
  PoseGesture g;
  g.begin(m, pivot);
  const std::vector<std::uint32_t> area(g.affected().begin(), g.affected().end());
  const std::set<std::uint32_t> in_area(area.begin(), area.end());
  EXPECT_LT(area.size(), m.n_vertices() / 2);  // the leg, not the body
  const double longest = longest_at(m, in_area);
  g.update(scale(2.5));
  ASSERT_GT(longest_at(m, in_area), 1.5 * longest);
  Journal j;
  ResolutionOptions o;
  o.target_length = longest;
  o.min_length = 0.2 * longest;
  const ResolutionReport r = end_with_resolution(g, m, j, o, "pose");
  ASSERT_FALSE(validate(m)) << validate(m).message;
  EXPECT_GT(r.refined_regions, 0u);
  EXPECT_GT(r.new_vertices, 0u);
  if (r.converged) {
    EXPECT_LE(longest_at(m, in_area), longest);
  }
  EXPECT_EQ(j.undo_count(), 1u);
  const auto after = kernel_of(m);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  ASSERT_TRUE(j.redo(m));
  EXPECT_TRUE(kernel_of(m) == after);
}

TEST(DynamicResolution, ShrunkBranchIsContractedAndStaysValid) {
  Mesh m = capsule();
  PoseGesture g;
  pose(m, g, 0.15);
  const std::vector<std::uint32_t> area(g.affected().begin(), g.affected().end());
  const std::set<std::uint32_t> in_area(area.begin(), area.end());
  Journal j;
  g.end(j);
  const Mesh posed = m;
  const std::size_t n0 = m.n_vertices();
  const std::size_t loops0 = counts(m).rib_loops;
  // The transition's spines stretch a little (to ~1.25): a target above
  // them leaves contraction alone at work.
  ASSERT_LT(longest_at(m, in_area), 2.0);

  ResolutionOptions o;
  o.target_length = 2.0;
  o.min_length = 0.2;
  const ResolutionReport r = resample_gesture_area(m, &j, area, o);
  ASSERT_FALSE(validate(m)) << validate(m).message;
  EXPECT_GT(r.contracted_regions, 0u);
  EXPECT_TRUE(r.renumbered);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.new_vertices, 0u);
  // Every contraction of a 12-vertex loop removes its vertices.
  EXPECT_EQ(counts(m).rib_loops + r.contracted_regions, loops0);
  EXPECT_EQ(m.n_vertices() + r.removed_vertices.size(), n0);
  EXPECT_EQ(r.removed_vertices.size(), 12u * r.contracted_regions);
  // The renumbering as reported: a vertex away from the contractions keeps
  // its position bit for bit under its reported id; new ids are dense and
  // distinct.
  std::vector<std::int64_t> id_now(n0);
  for (std::size_t i = 0; i < n0; ++i) id_now[i] = std::int64_t(i);
  for (std::uint32_t v : r.removed_vertices) id_now[v] = -1;
  for (auto [was, now] : r.moved_vertices) id_now[was] = now;
  std::set<std::int64_t> seen;
  std::size_t unaffected = 0;
  for (std::size_t i = 0; i < n0; ++i) {
    if (id_now[i] < 0) continue;
    ASSERT_LT(id_now[i], std::int64_t(m.n_vertices()));
    EXPECT_TRUE(seen.insert(id_now[i]).second);
    if (in_area.count(std::uint32_t(i))) continue;
    ++unaffected;
    const Vec a = posed.point(VH(int(i))), b = m.point(VH(int(id_now[i])));
    EXPECT_TRUE(a == b) << "vertex " << i << " -> " << id_now[i];
  }
  EXPECT_EQ(seen.size(), m.n_vertices());
  EXPECT_GT(unaffected, 60u);
  // What is left of the area has no region all of whose spines are short
  // that could still be contracted, and the whole change undoes exactly.
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == kernel_of(posed));
  ASSERT_TRUE(j.redo(m));
  EXPECT_FALSE(validate(m));
  j.check_invariants();
}

TEST(DynamicResolution, ContractionStopsWhereTheOperationsRefuse) {
  // A tiny capsule: every region is short, but a polar region's last ring
  // and what would leave fewer than three spines at a pole are refused.
  for (const std::uint32_t loops : {1u, 2u, 4u}) {
    Mesh m = make_capsule(loops, 6, 0.05, 0.2);
    std::vector<std::uint32_t> all(m.n_vertices());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::uint32_t(i);
    Journal j;
    const auto before = kernel_of(m);
    ResolutionOptions o;
    o.target_length = 1.0;
    o.min_length = 0.4;
    const ResolutionReport r = resample_gesture_area(m, &j, all, o);
    ASSERT_FALSE(validate(m)) << loops << " loops: " << validate(m).message;
    EXPECT_GE(counts(m).rib_loops, 1u);
    if (loops > 1) {
      EXPECT_GT(r.contracted_regions + r.contracted_coregions, 0u) << loops;
    }
    if (r.contracted_regions + r.contracted_coregions > 0) {
      ASSERT_TRUE(j.undo(m));
      EXPECT_TRUE(kernel_of(m) == before);
    } else {
      EXPECT_EQ(j.undo_count(), 0u);
      EXPECT_TRUE(kernel_of(m) == before);
    }
  }
}

TEST(DynamicResolution, OtherShapesStayValid) {
  // Stretch, then shrink, whole meshes (every vertex in the area): the
  // torus's closed co-regions, the octahedron's bare fans, the junction's
  // theta-shaped loop, and an open branch (a boundary rib loop, §3.1). What
  // the operations refuse is skipped; the result is always a valid PAM and
  // undoes exactly.
  std::vector<Mesh> shapes = pam::test::op_fixtures();
  shapes.push_back(make_branch(4, 8));
  ValidateOptions open;
  open.allow_rib_boundaries = true;
  for (const double factor : {2.5, 0.2}) {
    for (const Mesh& shape : shapes) {
      Mesh m = shape;
      std::vector<std::uint32_t> all(m.n_vertices());
      for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::uint32_t(i);
      double longest = 0;
      for (EH e : m.poly().edges()) longest = std::max(longest, length(m, e));
      for (VH v : m.poly().vertices()) m.set_point(v, factor * m.point(v));
      const auto before = kernel_of(m);
      Journal j;
      ResolutionOptions o;
      o.target_length = longest;
      o.min_length = 0.45 * longest;
      const ResolutionReport r = resample_gesture_area(m, &j, all, o);
      ASSERT_FALSE(validate(m, open)) << factor << ": " << validate(m, open).message;
      if (factor > 1) {
        EXPECT_GT(r.new_vertices, 0u);
        EXPECT_EQ(r.contracted_regions + r.contracted_coregions, 0u);
        if (r.converged) {
          EXPECT_LE(
              longest_at(m, std::set<std::uint32_t>(all.begin(), all.end()), r.first_new_vertex),
              longest);
        }
      } else {
        EXPECT_EQ(r.new_vertices, 0u);
        EXPECT_EQ(m.n_vertices() + r.removed_vertices.size(), shape.n_vertices());
      }
      if (j.undo_count() > 0) {
        ASSERT_TRUE(j.undo(m));
        EXPECT_TRUE(kernel_of(m) == before);
        ASSERT_TRUE(j.redo(m));
        EXPECT_FALSE(validate(m, open));
      } else {
        EXPECT_TRUE(kernel_of(m) == before);
      }
    }
  }
}

TEST(DynamicResolution, TargetZeroDoesNothing) {
  Mesh m = capsule();
  PoseGesture g;
  pose(m, g, 3.0);
  const std::vector<std::uint32_t> area(g.affected().begin(), g.affected().end());
  Journal j;
  g.end(j);
  const auto posed = kernel_of(m);
  ResolutionOptions o;
  o.min_length = 0.3;  // ignored while the target is 0
  const ResolutionReport r = resample_gesture_area(m, &j, area, o);
  EXPECT_TRUE(kernel_of(m) == posed);
  EXPECT_EQ(j.undo_count(), 1u);
  EXPECT_EQ(r.refined_regions + r.refined_coregions + r.contracted_regions + r.contracted_coregions,
            0u);
  EXPECT_EQ(r.new_vertices, 0u);
  EXPECT_FALSE(r.renumbered);
  // And a target no edge exceeds adds no step either.
  o.target_length = 100;
  resample_gesture_area(m, &j, area, o);
  EXPECT_TRUE(kernel_of(m) == posed);
  EXPECT_EQ(j.undo_count(), 1u);
}

TEST(DynamicResolution, BadOptionsAndIdsChangeNothing) {
  Mesh m = capsule();
  PoseGesture g;
  pose(m, g, 3.0);
  const std::vector<std::uint32_t> area(g.affected().begin(), g.affected().end());
  const auto posed = kernel_of(m);
  Journal j;
  const double nan = std::numeric_limits<double>::quiet_NaN(),
               inf = std::numeric_limits<double>::infinity();
  for (auto [target, min] : std::vector<std::pair<double, double>>{
           {nan, 0}, {1, nan}, {-1, 0}, {1, -0.1}, {inf, 0}, {1, inf}, {1, 0.5}, {1, 0.7}}) {
    ResolutionOptions o;
    o.target_length = target;
    o.min_length = min;
    EXPECT_THROW(resample_gesture_area(m, &j, area, o), std::invalid_argument)
        << target << " " << min;
    // Before end: the gesture stays active, nothing is recorded.
    EXPECT_THROW(end_with_resolution(g, m, j, o, "pose"), std::invalid_argument);
    EXPECT_TRUE(g.active());
  }
  ResolutionOptions o;
  o.target_length = 1.0;
  std::vector<std::uint32_t> bad = area;
  bad.push_back(std::uint32_t(m.n_vertices()));
  EXPECT_THROW(resample_gesture_area(m, &j, bad, o), OutOfRangeError);
  EXPECT_TRUE(kernel_of(m) == posed);
  EXPECT_EQ(j.undo_count(), 0u);
  g.cancel();
}

TEST(DynamicResolution, AThrowInsideEndWithResolutionChangesNothing) {
  Mesh m = capsule();
  Journal j;
  PoseGesture g;
  pose(m, g, 1.2);
  g.end(j);
  pose(m, g, 3.0);
  const auto posed = kernel_of(m);
  FailingEnd failing{g};
  ResolutionOptions o;
  o.target_length = 1.0;
  EXPECT_THROW(end_with_resolution(failing, m, j, o, "pose"), std::runtime_error);
  EXPECT_TRUE(kernel_of(m) == posed);
  EXPECT_EQ(j.undo_count(), 1u);
  EXPECT_EQ(j.group_depth(), 0u);
  j.check_invariants();
  ASSERT_FALSE(validate(m));
}
