// §6 "Sculpting and Smoothing" as gestures (libpam/sculpt/brush_gesture.h):
// a bump or dent moves only the vertices within the brush's reach, with the
// fall-off; smoothing along the ribs lowers a roughness measure; cancel,
// end and undo/redo are exact; bad input throws and changes nothing.
#include "journal/journal.h"
#include "mesh/errors.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "mirror_helpers.h"
#include "sculpt/brush_gesture.h"
#include "sculpt/pick.h"
#include "sculpt_helpers.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace pam;
using pam::test::kernel_of;

namespace {

using Vec = OpenMesh::Vec3d;

Mesh capsule() { return make_capsule(21, 24, 1.0, 12.0); }

// Sum over `ids` (non-poles) of |p − mean of its rib neighbours|².
double rib_roughness(const Mesh& mesh, std::span<const std::uint32_t> ids) {
  const PolyMesh& m = mesh.poly();
  double r = 0;
  for (std::uint32_t id : ids) {
    Vec s(0, 0, 0);
    int k = 0;
    for (HH h : m.voh_range(VH(int(id))))
      if (mesh.kind(h) == EdgeKind::Rib) s += m.point(m.to_vertex_handle(h)), ++k;
    if (k) r += (m.point(VH(int(id))) - s / double(k)).sqrnorm();
  }
  return r;
}

// Mean over `ids` of |p − centroid of all its neighbours| (the umbrella
// operator's length).
double umbrella_roughness(const Mesh& mesh, std::span<const std::uint32_t> ids) {
  const PolyMesh& m = mesh.poly();
  double r = 0;
  for (std::uint32_t id : ids) {
    Vec s(0, 0, 0);
    int k = 0;
    for (VH w : m.vv_range(VH(int(id)))) s += m.point(w), ++k;
    r += (m.point(VH(int(id))) - s / double(k)).norm();
  }
  return r / double(ids.size());
}

// The capsule with every non-pole vertex pushed radially by up to ±15 %.
Mesh noisy_capsule() {
  Mesh m = capsule();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> noise(-0.15, 0.15);
  for (VH v : m.poly().vertices()) {
    if (is_pole(m, v)) continue;
    Vec p = m.point(v);
    const double s = 1 + noise(rng);
    p[0] *= s, p[1] *= s;
    m.set_point(v, p);
  }
  return m;
}

}  // namespace

TEST(BrushGesture, BumpAndDentMoveOnlyVerticesWithinReach) {
  Mesh m = capsule();
  const std::vector<double> before = flat_positions(m);
  const std::uint32_t c = *nearest_vertex(m, Vec(1, 0, 0));
  const Vec pc = m.point(VH(int(c)));
  const double radius = 1.2;
  BrushGesture g;
  g.begin(m, c, radius);
  ASSERT_GT(g.affected().size(), 10u);
  for (double amount : {0.3, -0.25}) {
    g.update(amount);
    const std::vector<double> after = flat_positions(m);
    std::size_t moved = 0;
    for (std::size_t i = 0; i < m.n_vertices(); ++i) {
      const Vec p0(before[3 * i], before[3 * i + 1], before[3 * i + 2]);
      const Vec p(after[3 * i], after[3 * i + 1], after[3 * i + 2]);
      if (p == p0) continue;
      ++moved;
      EXPECT_LT((p0 - pc).norm(), radius) << "vertex " << i << " moved from outside the brush";
      // Never more than the amount, and less farther out (the fall-off).
      EXPECT_LE((p - p0).norm(), std::abs(amount) + 1e-12);
    }
    EXPECT_GT(moved, 10u);
    // The centre moves along its normal (outward for a bump, in for a dent).
    const double r_now = std::hypot(m.point(VH(int(c)))[0], m.point(VH(int(c)))[1]);
    const double r0 = std::hypot(pc[0], pc[1]);
    EXPECT_NEAR(r_now - r0, amount, 0.02);
  }
  // Weights fall off with distance.
  const auto ids = g.affected();
  const auto w = g.weights();
  for (std::size_t a = 0; a < ids.size(); ++a)
    for (std::size_t b = 0; b < ids.size(); ++b) {
      const double da = (Vec(before[3 * ids[a]], before[3 * ids[a] + 1], before[3 * ids[a] + 2]) - pc).norm();
      const double db = (Vec(before[3 * ids[b]], before[3 * ids[b] + 1], before[3 * ids[b] + 2]) - pc).norm();
      if (da < db) {
        EXPECT_GE(w[a], w[b]);
      }
    }
  EXPECT_FALSE(validate(m)) << validate(m).message;
  g.cancel();
}

TEST(BrushGesture, SmoothingAlongRibsLowersRoughness) {
  Mesh m = noisy_capsule();
  const std::vector<double> before = flat_positions(m);
  BrushOptions o;
  o.mode = BrushMode::SmoothRibs;
  BrushGesture g;
  const std::uint32_t c = *nearest_vertex(m, Vec(1, 0, 0.3));
  const Vec pc = m.point(VH(int(c)));
  g.begin(m, c, 2.5, o);
  const std::vector<std::uint32_t> ids(g.affected().begin(), g.affected().end());
  // Measure where the weight is substantial (the brush's inner part).
  std::vector<std::uint32_t> inner;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (g.weights()[k] > 0.5) inner.push_back(ids[k]);
  ASSERT_GT(inner.size(), 10u);
  const double rough0 = rib_roughness(m, inner);
  g.update(0.5);
  const double rough_half = rib_roughness(m, inner);
  g.update(1.0);
  const double rough1 = rib_roughness(m, inner);
  EXPECT_LT(rough_half, rough0);
  EXPECT_LT(rough1, 0.5 * rough0) << rough0 << " -> " << rough_half << " -> " << rough1;
  const std::vector<double> after = flat_positions(m);
  for (std::size_t i = 0; i < m.n_vertices(); ++i) {
    const Vec p0(before[3 * i], before[3 * i + 1], before[3 * i + 2]);
    if ((p0 - pc).norm() < 2.5) continue;
    for (int k = 0; k < 3; ++k) ASSERT_EQ(before[3 * i + k], after[3 * i + k]) << i;
  }
  g.cancel();
  EXPECT_EQ(flat_positions(m), before);
}

TEST(BrushGesture, CancelEndUndoRedoAreExact) {
  Mesh m = capsule();
  const auto before = kernel_of(m);
  Journal j;
  BrushGesture g;
  const std::uint32_t c = *nearest_vertex(m, Vec(0, 1, 1));
  g.begin(m, c, 1.0);
  const std::uint64_t s = g.stamp();
  g.update(0.2);
  EXPECT_EQ(g.changed_since(s).size(), g.affected().size());
  EXPECT_TRUE(g.changed_since(g.stamp()).empty());
  g.update(0.4);
  g.cancel();
  EXPECT_TRUE(kernel_of(m) == before);
  EXPECT_EQ(j.undo_count(), 0u);
  g.begin(m, c, 1.0);
  g.update(0.1);
  g.update(0.35);
  const auto sculpted = kernel_of(m);
  g.end(j);
  EXPECT_EQ(j.undo_count(), 1u);
  EXPECT_EQ(*j.undo_name(), "sculpt");
  EXPECT_TRUE(kernel_of(m) == sculpted);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  ASSERT_TRUE(j.redo(m));
  EXPECT_TRUE(kernel_of(m) == sculpted);
  j.check_invariants();
}

TEST(BrushGesture, BadInputThrowsAndChangesNothing) {
  Mesh m = capsule();
  const auto pristine = kernel_of(m);
  BrushGesture g;
  const std::uint32_t c = *nearest_vertex(m, Vec(1, 0, 0));
  EXPECT_THROW(g.begin(m, std::uint32_t(m.n_vertices()), 1.0), OutOfRangeError);
  EXPECT_THROW(g.begin(m, *nearest_pole(m, Vec(0, 0, 10)), 1.0), std::invalid_argument);
  EXPECT_THROW(g.begin(m, c, 0.0), std::invalid_argument);
  EXPECT_THROW(g.begin(m, c, std::nan("")), std::invalid_argument);
  EXPECT_THROW(g.update(0.1), std::logic_error);
  EXPECT_FALSE(g.active());
  g.begin(m, c, 1.0);
  g.update(0.2);
  const auto frame = kernel_of(m);
  EXPECT_THROW(g.update(std::nan("")), NonFiniteError);
  EXPECT_THROW(g.update(INFINITY), NonFiniteError);
  EXPECT_TRUE(kernel_of(m) == frame);
  g.cancel();
  EXPECT_TRUE(kernel_of(m) == pristine);
  // Touch form: a singular camera, a touch on the background.
  const Camera cam = pam::test::camera_at(Vec(14, 0, 0));
  Camera singular = cam;
  singular.projection.setZero();
  PickIndex index;
  EXPECT_THROW(g.begin(m, index, singular, TouchSample{500, 400, 0}, 30), std::invalid_argument);
  EXPECT_THROW(g.begin(m, index, cam, TouchSample{3, 3, 0}, 30), std::domain_error);
  EXPECT_THROW(g.begin(m, index, cam, TouchSample{500, 400, 0}, -1), std::invalid_argument);
  EXPECT_FALSE(g.active());
  EXPECT_TRUE(kernel_of(m) == pristine);
}

TEST(BrushGesture, TouchFormPicksTheVertexUnderTheFingers) {
  Mesh m = capsule();
  const Camera cam = pam::test::camera_at(Vec(14, 0, 0));
  const std::uint32_t v = *nearest_vertex(m, Vec(1, 0, 0.5));
  const ScreenPoint p = project(cam, m.point(VH(int(v))));
  PickIndex index;
  BrushGesture g;
  g.begin(m, index, cam, TouchSample{p.x, p.y, 0}, 40);
  ASSERT_TRUE(g.active());
  EXPECT_EQ(g.affected()[0], v);
  // 40 pixels at this distance are a world length of about 40 / 1000 of
  // the view's width there: the reach spans a few loops, not the model.
  EXPECT_GT(g.affected().size(), 3u);
  EXPECT_LT(g.affected().size(), m.n_vertices() / 4);
  g.cancel();
}

TEST(BrushGesture, TwoFingersGatherABumpAndSpreadADent) {
  Mesh m = capsule();
  const Camera cam = pam::test::camera_at(Vec(14, 0, 0));
  const std::uint32_t v = *nearest_vertex(m, Vec(1, 0, 0.5));
  const ScreenPoint p = project(cam, m.point(VH(int(v))));
  PickIndex index;
  BrushTouchGesture g;
  const TouchSample a0{p.x - 30, p.y, 0}, b0{p.x + 30, p.y, 0};
  g.begin(m, index, cam, a0, b0);
  const std::uint32_t c = g.brush().affected()[0];
  const double r0 = std::hypot(m.point(VH(int(c)))[0], m.point(VH(int(c)))[1]);
  g.update({p.x - 20, p.y, 0.1}, {p.x + 20, p.y, 0.1});  // gather: a bump
  const double r_bump = std::hypot(m.point(VH(int(c)))[0], m.point(VH(int(c)))[1]);
  EXPECT_GT(r_bump, r0);
  // 20 pixels at the centre's depth, in model units, is the amount.
  EXPECT_NEAR(r_bump - r0, g.amount_for({p.x - 20, p.y, 0}, {p.x + 20, p.y, 0}), 0.01);
  g.update({p.x - 45, p.y, 0.2}, {p.x + 45, p.y, 0.2});  // spread: a dent
  EXPECT_LT(std::hypot(m.point(VH(int(c)))[0], m.point(VH(int(c)))[1]), r0);
  EXPECT_THROW(g.update({std::nan(""), 0, 0}, b0), NonFiniteError);
  g.cancel();
  EXPECT_THROW(g.begin(m, index, cam, a0, a0), std::invalid_argument);
  EXPECT_FALSE(g.brush().active());
}

TEST(BrushGesture, PattingSmoothsKeepingTheVolumeAndNothingOutsideMoves) {
  Mesh m = noisy_capsule();
  const std::vector<double> before = flat_positions(m);
  const std::uint32_t c = *nearest_vertex(m, Vec(1, 0, 0.3));
  const Vec pc = m.point(VH(int(c)));
  const double radius = 2.5;
  BrushOptions o;
  o.mode = BrushMode::Smooth;
  BrushGesture g;
  g.begin(m, c, radius, o);
  std::vector<std::uint32_t> inner;
  for (std::size_t k = 0; k < g.affected().size(); ++k)
    if (g.weights()[k] > 0.5) inner.push_back(g.affected()[k]);
  ASSERT_GT(inner.size(), 10u);
  auto mean_radius = [&] {
    double r = 0;
    for (std::uint32_t v : inner) r += std::hypot(m.point(VH(int(v)))[0], m.point(VH(int(v)))[1]);
    return r / double(inner.size());
  };
  const double rough0 = umbrella_roughness(m, inner), r0 = mean_radius();
  g.update(0.5);
  const double rough_half = umbrella_roughness(m, inner);
  g.update(1.0);
  const double rough1 = umbrella_roughness(m, inner);
  EXPECT_LT(rough_half, rough0);
  EXPECT_LT(rough1, 0.6 * rough0) << rough0 << " -> " << rough_half << " -> " << rough1;
  // Taubin's inflating step keeps the volume: the inner part's mean radius
  // changes by far less than the noise (±15 %).
  EXPECT_NEAR(mean_radius(), r0, 0.02 * r0);
  const std::vector<double> after = flat_positions(m);
  for (std::size_t i = 0; i < m.n_vertices(); ++i) {
    const Vec p0(before[3 * i], before[3 * i + 1], before[3 * i + 2]);
    if ((p0 - pc).norm() < radius) continue;
    for (int k = 0; k < 3; ++k) ASSERT_EQ(before[3 * i + k], after[3 * i + k]) << i;
  }
  Journal j;
  g.end(j);
  EXPECT_EQ(*j.undo_name(), "smooth");
  ASSERT_TRUE(j.undo(m));
  EXPECT_EQ(flat_positions(m), before);
}

TEST(BrushGesture, PatGestureSmoothsMoreWithEveryPat) {
  Mesh m = noisy_capsule();
  const std::vector<double> before = flat_positions(m);
  const Camera cam = pam::test::camera_at(Vec(14, 0, 0));
  PickIndex index;
  PatGesture g;
  BrushOptions o;
  o.pat_fraction = 0.4;
  g.begin(m, index, cam, TouchSample{500, 400, 0}, 120, o);
  ASSERT_TRUE(g.active());
  EXPECT_DOUBLE_EQ(g.amount_for(0), 0.0);
  EXPECT_NEAR(g.amount_for(1), 0.4, 1e-15);
  EXPECT_NEAR(g.amount_for(3), 1 - std::pow(0.6, 3), 1e-15);
  std::vector<std::uint32_t> inner;
  for (std::size_t k = 0; k < g.brush().affected().size(); ++k)
    if (g.brush().weights()[k] > 0.5) inner.push_back(g.brush().affected()[k]);
  ASSERT_GT(inner.size(), 5u);
  double last = umbrella_roughness(m, inner);
  g.update(0);
  EXPECT_EQ(flat_positions(m), before);
  for (std::uint32_t pats = 1; pats <= 5; ++pats) {
    g.update(pats);
    const double r = umbrella_roughness(m, inner);
    EXPECT_LT(r, last) << pats << " pats";
    last = r;
  }
  g.cancel();
  EXPECT_EQ(flat_positions(m), before);
  o.pat_fraction = 0;
  EXPECT_THROW(g.begin(m, index, cam, TouchSample{500, 400, 0}, 120, o), std::invalid_argument);
  o.pat_fraction = 1.5;
  EXPECT_THROW(g.begin(m, index, cam, TouchSample{500, 400, 0}, 120, o), std::invalid_argument);
  EXPECT_THROW(g.update(1), std::logic_error);
  EXPECT_FALSE(g.active());
  EXPECT_EQ(flat_positions(m), before);
}

TEST(BrushGesture, MirroredBumpIsSymmetric) {
  Mesh m = pam::test::capsule_along_x();
  const std::vector<std::uint32_t> partner = pam::test::mirror_partners(m);
  for (BrushMode mode : {BrushMode::Displace, BrushMode::Smooth}) {
    BrushOptions o;
    o.mode = mode;
    o.mirror = MirrorPlane{Vec(0, 0, 0), Vec(1, 0, 0)};
    const std::uint32_t c = *nearest_vertex(m, Vec(-3, 0.7, 0.7));
    BrushGesture g;
    g.begin(m, c, 1.2, o);
    ASSERT_TRUE(g.mirrored());
    EXPECT_EQ(g.twin_centre(), partner[c]);
    BrushGesture single;
    BrushOptions plain = o;
    plain.mirror.reset();
    single.begin(m, c, 1.2, plain);
    EXPECT_EQ(g.affected().size(), 2 * single.affected().size());
    single.cancel();
    for (double amount : {0.3, -0.2, 1.0}) {
      g.update(amount);
      EXPECT_LT(pam::test::mirror_asymmetry(m, partner), 1e-9);
    }
    Journal j;
    g.end(j);
    EXPECT_EQ(j.undo_count(), 1u);
    ASSERT_TRUE(j.undo(m));
  }
  // A brush at the plane: the twin would overlap, so there is none.
  BrushOptions o;
  o.mirror = MirrorPlane{Vec(0, 0, 0), Vec(1, 0, 0)};
  BrushGesture g;
  const std::uint32_t c = *nearest_vertex(m, Vec(0.3, 1, 0));
  g.begin(m, c, 1.0, o);
  EXPECT_FALSE(g.mirrored());
  const std::size_t n = g.affected().size();
  g.cancel();
  o.mirror.reset();
  g.begin(m, c, 1.0, o);
  EXPECT_EQ(g.affected().size(), n);
  g.cancel();
}
