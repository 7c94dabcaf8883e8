// §6 "Sculpting and Smoothing" contouring as a gesture (libpam/sculpt/
// contour_gesture.h) and the two-finger dispatch (sculpt_touch_gesture.h):
// both-sided contouring scales whole rib loops about their barycentres with
// a monotone skeletal fall-off and leaves loops beyond the reach
// bit-identical; one-sided contouring leaves the other side bit-identical;
// anisotropic contouring changes the extent along the axis only; cancel,
// end and undo/redo are exact; bad input throws and changes nothing; the
// touch dispatch picks each tool from real ray picks; mirror mode is
// symmetric; a recorded touch sequence replays bit for bit.
#include "journal/journal.h"
#include "mesh/errors.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "mirror_helpers.h"
#include "sculpt/contour_gesture.h"
#include "sculpt/pick.h"
#include "sculpt/sculpt_touch_gesture.h"
#include "sculpt_helpers.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace pam;
using pam::test::kernel_of;

namespace {

using Vec = OpenMesh::Vec3d;

// Capsule of 21 loops on an ellipsoid along z in [-6, 6], radius 1 (loop
// spacing up to ~0.86); the middle loop lies at z = 0.
Mesh capsule() { return make_capsule(21, 24, 1.0, 12.0); }

struct LoopStats {
  Vec bary{0, 0, 0};
  double radius = 0;
  Vec lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
};

// Barycentre, mean radius and bounding box of skeleton node n's vertices.
LoopStats loop_stats(const Mesh& m, std::uint32_t n) {
  const Skeleton& sk = m.structure().skeleton;
  LoopStats s;
  std::vector<Vec> pts;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
    if (sk.vertex_node[v] == n) pts.push_back(m.point(VH(int(v))));
  for (const Vec& p : pts) s.bary += p / double(pts.size()), s.lo.minimize(p), s.hi.maximize(p);
  for (const Vec& p : pts) s.radius += (p - s.bary).norm() / double(pts.size());
  return s;
}

std::uint32_t node_of(const Mesh& m, std::uint32_t v) { return m.structure().skeleton.vertex_node[v]; }

}  // namespace

TEST(ContourGesture, BothSidesScaleLoopsAboutBarycentresWithMonotoneFallOff) {
  Mesh m = capsule();
  const std::vector<double> before = flat_positions(m);
  const std::uint32_t v = *nearest_vertex(m, Vec(1, 0, 0));
  const std::uint32_t centre = node_of(m, v);
  ContourOptions o;
  o.reach = 4;
  ContourGesture g;
  g.begin(m, v, Vec(0, 0, 0), Vec(0, 0, 0), o);
  ASSERT_TRUE(g.active());
  // The loops within 4 model units along the skeleton: the centre and about
  // four loops either side (spacing ~0.86).
  ASSERT_GE(g.loops().size(), 7u);
  EXPECT_EQ(g.loops()[0], centre);
  std::vector<LoopStats> s0;
  for (std::uint32_t n : g.loops()) s0.push_back(loop_stats(m, n));
  const double scale = 1.4;
  g.update(scale);
  std::vector<std::pair<double, double>> ratio_by_distance;
  for (std::size_t i = 0; i < g.loops().size(); ++i) {
    const LoopStats s1 = loop_stats(m, g.loops()[i]);
    EXPECT_LT((s1.bary - s0[i].bary).norm(), 1e-12) << "loop " << g.loops()[i] << " moved its barycentre";
    const double ratio = s1.radius / s0[i].radius;
    // The loop's factor: 1 + (scale − 1)(1 − smoothstep(d / reach)).
    EXPECT_NEAR(ratio, 1 + (scale - 1) * g.loop_weights()[i], 1e-12);
    EXPECT_LT(g.loop_distances()[i], g.reach());
    ratio_by_distance.push_back({g.loop_distances()[i], ratio});
  }
  EXPECT_NEAR(loop_stats(m, centre).radius / s0[0].radius, scale, 1e-12);
  std::sort(ratio_by_distance.begin(), ratio_by_distance.end());
  for (std::size_t i = 1; i < ratio_by_distance.size(); ++i)
    EXPECT_LE(ratio_by_distance[i].second, ratio_by_distance[i - 1].second + 1e-15);
  EXPECT_GT(ratio_by_distance.back().second, 1.0);
  EXPECT_LT(ratio_by_distance.back().second, 1.1);
  // Loops beyond the reach are bit-identical.
  const std::set<std::uint32_t> within(g.loops().begin(), g.loops().end());
  const std::vector<double> after = flat_positions(m);
  std::size_t untouched = 0;
  for (std::size_t i = 0; i < m.n_vertices(); ++i) {
    if (within.count(node_of(m, std::uint32_t(i)))) continue;
    ++untouched;
    for (int k = 0; k < 3; ++k) ASSERT_EQ(before[3 * i + k], after[3 * i + k]) << "vertex " << i;
  }
  EXPECT_GT(untouched, m.n_vertices() / 3);
  EXPECT_FALSE(validate(m)) << validate(m).message;
  g.cancel();
  EXPECT_EQ(flat_positions(m), before);
}

TEST(ContourGesture, DefaultReachIsOneAndAHalfLoopRadii) {
  Mesh m = capsule();
  const std::uint32_t v = *nearest_vertex(m, Vec(1, 0, 0));
  ContourGesture g;
  g.begin(m, v, Vec(0, 0, 0), Vec(0, 0, 0));
  EXPECT_NEAR(g.reach(), 1.5 * loop_stats(m, node_of(m, v)).radius, 1e-12);
  // Spacing ~0.86: the centre and one loop either side.
  EXPECT_EQ(g.loops().size(), 3u);
  g.cancel();
}

TEST(ContourGesture, OneSidedLeavesTheOtherSideBitIdentical) {
  Mesh m = capsule();
  const std::vector<double> before = flat_positions(m);
  const std::uint32_t v = *nearest_vertex(m, Vec(1, 0, 0));
  const std::uint32_t centre = node_of(m, v);
  ContourOptions o;
  o.reach = 3;
  ContourGesture g;
  g.begin(m, v, Vec(5, 0, 0), Vec(0, 0, 0), o);  // any length
  const LoopStats s0 = loop_stats(m, centre);
  g.update(1.5);
  std::size_t moved_out = 0, kept = 0;
  const std::set<std::uint32_t> within(g.loops().begin(), g.loops().end());
  const Skeleton& sk = m.structure().skeleton;
  for (std::size_t i = 0; i < m.n_vertices(); ++i) {
    const Vec p0(before[3 * i], before[3 * i + 1], before[3 * i + 2]);
    const Vec p = m.point(VH(int(i)));
    if (!within.count(sk.vertex_node[i]) || p0[0] < -1e-9) {
      ASSERT_EQ(p, p0) << "vertex " << i << " on the other side moved";
      ++kept;
    } else if (p0[0] > 0.1) {
      EXPECT_GT(p[0], p0[0]) << "vertex " << i;
      ++moved_out;
    }
  }
  EXPECT_GT(moved_out, 10u);
  EXPECT_GT(kept, m.n_vertices() / 2);
  // The vertex on the side direction scales by the full factor about the
  // loop's barycentre.
  EXPECT_NEAR((m.point(VH(int(v))) - s0.bary).norm(),
              1.5 * (Vec(before[3 * v], before[3 * v + 1], before[3 * v + 2]) - s0.bary).norm(), 1e-12);
  // On the centre loop the weight is smoothstep(cos φ), φ the angle from
  // the side direction: it falls smoothly to 0 at the perpendicular.
  const Skeleton& sk0 = m.structure().skeleton;
  std::vector<std::pair<double, double>> by_cosine;
  for (std::size_t i = 0; i < m.n_vertices(); ++i) {
    if (sk0.vertex_node[i] != centre) continue;
    const Vec o0 = Vec(before[3 * i], before[3 * i + 1], before[3 * i + 2]) - s0.bary;
    const double cosine = o0[0] / std::hypot(o0[0], o0[1]);
    const double moved = (m.point(VH(int(i))) - s0.bary).norm() - o0.norm();
    const double w = cosine > 0 ? cosine * cosine * (3 - 2 * cosine) : 0;
    EXPECT_NEAR(moved, 0.5 * w * o0.norm(), 1e-12) << "vertex " << i;
    by_cosine.push_back({cosine, moved});
  }
  std::sort(by_cosine.begin(), by_cosine.end());
  for (std::size_t i = 1; i < by_cosine.size(); ++i) EXPECT_GE(by_cosine[i].second, by_cosine[i - 1].second - 1e-15);
  g.cancel();
  EXPECT_EQ(flat_positions(m), before);
}

TEST(ContourGesture, AnisotropicChangesTheExtentAlongTheAxisOnly) {
  Mesh m = capsule();
  const std::uint32_t v = *nearest_vertex(m, Vec(0, 1, 0));
  const std::uint32_t centre = node_of(m, v);
  ContourOptions o;
  o.anisotropic = true;
  o.reach = 3;
  ContourGesture g;
  g.begin(m, v, Vec(0, 0, 0), Vec(2, 0, 0.3), o);  // the axis' skeletal part is ignored
  const LoopStats s0 = loop_stats(m, centre);
  std::vector<LoopStats> n0;
  for (std::uint32_t n : g.loops()) n0.push_back(loop_stats(m, n));
  g.update(1.5);
  const LoopStats s1 = loop_stats(m, centre);
  EXPECT_NEAR((s1.hi[0] - s1.lo[0]) / (s0.hi[0] - s0.lo[0]), 1.5, 1e-9);
  EXPECT_NEAR(s1.hi[1] - s1.lo[1], s0.hi[1] - s0.lo[1], 1e-9);
  EXPECT_NEAR(s1.hi[2] - s1.lo[2], s0.hi[2] - s0.lo[2], 1e-9);
  for (std::size_t i = 0; i < g.loops().size(); ++i) {
    const LoopStats s = loop_stats(m, g.loops()[i]);
    EXPECT_NEAR(s.hi[1] - s.lo[1], n0[i].hi[1] - n0[i].lo[1], 1e-9) << "loop " << g.loops()[i];
    EXPECT_GE(s.hi[0] - s.lo[0], n0[i].hi[0] - n0[i].lo[0] - 1e-12);
  }
  g.cancel();
}

TEST(ContourGesture, CancelEndUndoRedoAreExact) {
  Mesh m = capsule();
  const auto before = kernel_of(m);
  Journal j;
  ContourGesture g;
  const std::uint32_t v = *nearest_vertex(m, Vec(0, 1, 2));
  g.begin(m, v, Vec(0, 0, 0), Vec(0, 0, 0));
  const std::uint64_t s = g.stamp();
  g.update(1.3);
  EXPECT_EQ(g.changed_since(s).size(), g.affected().size());
  EXPECT_TRUE(g.changed_since(g.stamp()).empty());
  g.update(0.6);
  g.cancel();
  EXPECT_FALSE(g.active());
  EXPECT_TRUE(kernel_of(m) == before);
  EXPECT_EQ(j.undo_count(), 0u);
  g.begin(m, v, Vec(0, 1, 0), Vec(0, 0, 0));
  g.update(1.2);
  g.update(0.7);
  const auto contoured = kernel_of(m);
  g.end(j);
  EXPECT_FALSE(g.active());
  EXPECT_EQ(j.undo_count(), 1u);
  EXPECT_EQ(*j.undo_name(), "contour");
  EXPECT_TRUE(kernel_of(m) == contoured);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  ASSERT_TRUE(j.redo(m));
  EXPECT_TRUE(kernel_of(m) == contoured);
  j.check_invariants();
}

TEST(ContourGesture, BadInputThrowsAndChangesNothing) {
  Mesh m = capsule();
  const auto pristine = kernel_of(m);
  ContourGesture g;
  const std::uint32_t v = *nearest_vertex(m, Vec(1, 0, 0));
  const Vec zero(0, 0, 0), nan_vec(std::nan(""), 0, 0);
  EXPECT_THROW(g.begin(m, std::uint32_t(m.n_vertices()), zero, zero), OutOfRangeError);
  EXPECT_THROW(g.begin(m, *nearest_pole(m, Vec(0, 0, 10)), zero, zero), std::invalid_argument);
  EXPECT_THROW(g.begin(m, v, nan_vec, zero), NonFiniteError);
  EXPECT_THROW(g.begin(m, v, zero, Vec(0, INFINITY, 0)), NonFiniteError);
  ContourOptions aniso;
  aniso.anisotropic = true;
  EXPECT_THROW(g.begin(m, v, zero, zero, aniso), std::invalid_argument);
  ContourOptions bad_reach;
  bad_reach.reach = -1;
  EXPECT_THROW(g.begin(m, v, zero, zero, bad_reach), std::invalid_argument);
  bad_reach.reach = std::nan("");
  EXPECT_THROW(g.begin(m, v, zero, zero, bad_reach), std::invalid_argument);
  ContourOptions bad_plane;
  bad_plane.mirror = MirrorPlane{Vec(0, 0, 0), Vec(0, 0, 0)};
  EXPECT_THROW(g.begin(m, v, zero, zero, bad_plane), std::invalid_argument);
  EXPECT_THROW(g.update(1.1), std::logic_error);
  EXPECT_FALSE(g.active());
  EXPECT_TRUE(kernel_of(m) == pristine);
  g.begin(m, v, zero, zero);
  EXPECT_THROW(g.begin(m, v, zero, zero), std::logic_error);
  g.update(1.2);
  const auto frame = kernel_of(m);
  EXPECT_THROW(g.update(std::nan("")), NonFiniteError);
  EXPECT_THROW(g.update(INFINITY), NonFiniteError);
  EXPECT_THROW(g.update(0.0), std::invalid_argument);
  EXPECT_THROW(g.update(-0.5), std::invalid_argument);
  EXPECT_TRUE(kernel_of(m) == frame);
  g.cancel();
  EXPECT_TRUE(kernel_of(m) == pristine);
}

// --- two-finger dispatch -------------------------------------------------------

namespace {

// The capsule (along z) seen from +x at 14 units: its axis runs across the
// screen through the middle, radius 1 is about 68 pixels, so (500, 400) is
// on the model and (500, 300) / (500, 500) are background.
struct Scene {
  Mesh mesh = capsule();
  Camera camera = pam::test::camera_at(Vec(14, 0, 0));
  PickIndex index;
  bool on_model(double x, double y) {
    index.sync(mesh);
    return pick_surface(mesh, index, camera, x, y).has_value();
  }
};

}  // namespace

TEST(SculptTouchGesture, BothFingersOnTheModelSculptABumpOrDent) {
  Scene s;
  const TouchSample a0{480, 400, 0}, b0{520, 400, 0};
  ASSERT_TRUE(s.on_model(a0.x, a0.y));
  ASSERT_TRUE(s.on_model(b0.x, b0.y));
  const std::vector<double> before = flat_positions(s.mesh);
  SculptTouchGesture g;
  g.begin(s.mesh, s.index, s.camera, a0, b0);
  EXPECT_EQ(g.kind(), SculptKind::Bump);
  const std::uint32_t c = g.affected()[0];
  const double r0 = std::hypot(before[3 * c], before[3 * c + 1]);
  g.update({490, 400, 0.1}, {510, 400, 0.1});  // gathering: a bump
  EXPECT_GT(std::hypot(s.mesh.point(VH(int(c)))[0], s.mesh.point(VH(int(c)))[1]), r0 + 0.01);
  g.update({470, 400, 0.2}, {530, 400, 0.2});  // spreading: a dent
  EXPECT_LT(std::hypot(s.mesh.point(VH(int(c)))[0], s.mesh.point(VH(int(c)))[1]), r0 - 0.01);
  g.cancel();
  EXPECT_EQ(flat_positions(s.mesh), before);
}

TEST(SculptTouchGesture, BothFingersOnTheBackgroundContourBothSides) {
  Scene s;
  const TouchSample a0{500, 300, 0}, b0{500, 500, 0};
  ASSERT_FALSE(s.on_model(a0.x, a0.y));
  ASSERT_FALSE(s.on_model(b0.x, b0.y));
  SculptTouchGesture g;
  g.begin(s.mesh, s.index, s.camera, a0, b0);
  EXPECT_EQ(g.kind(), SculptKind::Contour);
  // The centre loop is the one under the midpoint: the middle loop (z = 0).
  const std::uint32_t centre = g.contour().loops()[0];
  const LoopStats s0 = loop_stats(s.mesh, centre);
  EXPECT_NEAR(s0.bary[2], 0, 0.5);
  EXPECT_NEAR(g.scale_for({500, 250, 0}, {500, 550, 0}), 1.5, 1e-12);
  g.update({500, 250, 0.1}, {500, 550, 0.1});
  EXPECT_NEAR(loop_stats(s.mesh, centre).radius / s0.radius, 1.5, 1e-12);
  EXPECT_THROW(g.update({500, 400, 0.2}, {500, 400, 0.2}), std::invalid_argument);  // fingers on one point
  Journal j;
  g.end(j);
  EXPECT_EQ(*j.undo_name(), "contour");
  EXPECT_FALSE(g.active());
}

TEST(SculptTouchGesture, OneFingerOnTheModelContoursTowardsTheOther) {
  Scene s;
  // Model finger at the middle, the other above the model (screen up is +y).
  const TouchSample a0{500, 400, 0}, b0{500, 300, 0};
  ASSERT_TRUE(s.on_model(a0.x, a0.y));
  ASSERT_FALSE(s.on_model(b0.x, b0.y));
  const std::vector<double> before = flat_positions(s.mesh);
  SculptTouchGesture g;
  g.begin(s.mesh, s.index, s.camera, a0, b0);
  EXPECT_EQ(g.kind(), SculptKind::ContourOneSide);
  g.update({500, 400, 0.1}, {500, 260, 0.1});  // spread 140 / 100
  std::size_t up = 0;
  for (std::size_t i = 0; i < s.mesh.n_vertices(); ++i) {
    const Vec p0(before[3 * i], before[3 * i + 1], before[3 * i + 2]);
    const Vec p = s.mesh.point(VH(int(i)));
    if (p0[1] < -1e-9) {
      ASSERT_EQ(p, p0) << "vertex " << i << " below the model finger moved";
    }
    if (p != p0) {
      EXPECT_GT(p[1], p0[1]) << "vertex " << i;
      ++up;
    }
  }
  EXPECT_GT(up, 10u);
  // Swapping the fingers gives the same tool and side.
  g.cancel();
  g.begin(s.mesh, s.index, s.camera, b0, a0);
  EXPECT_EQ(g.kind(), SculptKind::ContourOneSide);
  g.cancel();
  EXPECT_EQ(flat_positions(s.mesh), before);
}

TEST(SculptTouchGesture, BadInputThrowsAndChangesNothing) {
  Scene s;
  const auto pristine = kernel_of(s.mesh);
  SculptTouchGesture g;
  Camera singular = s.camera;
  singular.projection.setZero();
  EXPECT_THROW(g.begin(s.mesh, s.index, singular, {500, 300, 0}, {500, 500, 0}), std::invalid_argument);
  EXPECT_THROW(g.begin(s.mesh, s.index, s.camera, {std::nan(""), 300, 0}, {500, 500, 0}), NonFiniteError);
  EXPECT_THROW(g.begin(s.mesh, s.index, s.camera, {500, 300, 0}, {500, 300.5, 0}), std::invalid_argument);
  // Both on the background far from the model: nothing to contour.
  EXPECT_THROW(g.begin(s.mesh, s.index, s.camera, {20, 20, 0}, {60, 20, 0}), std::domain_error);
  EXPECT_THROW(g.update({500, 300, 0}, {500, 500, 0}), std::logic_error);
  EXPECT_FALSE(g.active());
  EXPECT_TRUE(kernel_of(s.mesh) == pristine);
  g.begin(s.mesh, s.index, s.camera, {500, 300, 0}, {500, 500, 0});
  g.update({500, 280, 0}, {500, 520, 0});
  const auto frame = kernel_of(s.mesh);
  EXPECT_THROW(g.update({500, INFINITY, 0}, {500, 520, 0}), NonFiniteError);
  EXPECT_TRUE(kernel_of(s.mesh) == frame);
  g.cancel();
  EXPECT_TRUE(kernel_of(s.mesh) == pristine);
}

TEST(SculptTouchGesture, ARecordedTouchSequenceReplaysBitForBit) {
  // Three gestures (a bump, a both-sided and a one-sided contour), each a
  // recorded sequence of two-finger samples, ended into the journal.
  struct Recorded {
    TouchSample a0, b0;
    std::vector<std::pair<TouchSample, TouchSample>> frames;
  };
  std::vector<Recorded> script;
  {
    Recorded r{{480, 400, 0}, {520, 400, 0}, {}};
    for (int i = 1; i <= 12; ++i) r.frames.push_back({{480.0 + i, 400, 0.02 * i}, {520.0 - i, 400.5, 0.02 * i}});
    script.push_back(r);
    Recorded c{{430, 300, 0}, {430, 500, 0}, {}};
    for (int i = 1; i <= 12; ++i)
      c.frames.push_back({{430, 300.0 - 3 * i, 0.02 * i}, {431, 500.0 + 2.5 * i, 0.02 * i}});
    script.push_back(c);
    Recorded o{{600, 400, 0}, {600, 290, 0}, {}};
    for (int i = 1; i <= 12; ++i) o.frames.push_back({{600, 400, 0.02 * i}, {600.0 + i, 290.0 - 2 * i, 0.02 * i}});
    script.push_back(o);
  }
  auto run = [&](Mesh& mesh, std::vector<SculptKind>& kinds) {
    const Camera cam = pam::test::camera_at(Vec(14, 0, 0));
    PickIndex index;
    Journal j;
    SculptTouchGesture g;
    for (const Recorded& r : script) {
      g.begin(mesh, index, cam, r.a0, r.b0);
      kinds.push_back(g.kind());
      for (const auto& [a, b] : r.frames) g.update(a, b);
      g.end(j);
    }
    return j.undo_count();
  };
  Mesh one = capsule(), two = capsule();
  std::vector<SculptKind> k1, k2;
  EXPECT_EQ(run(one, k1), 3u);
  EXPECT_EQ(run(two, k2), 3u);
  EXPECT_EQ(k1, (std::vector<SculptKind>{SculptKind::Bump, SculptKind::Contour, SculptKind::ContourOneSide}));
  EXPECT_EQ(k1, k2);
  EXPECT_EQ(flat_positions(one), flat_positions(two));
  // The stamp keeps growing across gestures of either kind.
  {
    Mesh mesh = capsule();
    const Camera cam = pam::test::camera_at(Vec(14, 0, 0));
    PickIndex index;
    SculptTouchGesture g;
    std::uint64_t last = g.stamp();
    for (const Recorded& r : script) {
      g.begin(mesh, index, cam, r.a0, r.b0);
      const std::uint64_t s = g.stamp();
      EXPECT_GE(s, last);
      EXPECT_TRUE(g.changed_since(s).empty());
      g.update(r.frames[0].first, r.frames[0].second);
      EXPECT_GT(g.stamp(), s);
      EXPECT_EQ(g.changed_since(s).size(), g.affected().size());
      EXPECT_TRUE(g.changed_since(g.stamp()).empty());
      g.cancel();
      last = g.stamp();
    }
  }
  EXPECT_NE(flat_positions(one), flat_positions(capsule()));
}

// --- mirror mode -----------------------------------------------------------------

TEST(ContourGesture, MirroredContourIsSymmetric) {
  Mesh m = pam::test::capsule_along_x();
  const std::vector<std::uint32_t> partner = pam::test::mirror_partners(m);
  ASSERT_LT(pam::test::mirror_asymmetry(m, partner), 1e-12);
  const std::uint32_t v = *nearest_vertex(m, Vec(-3, 1, 0));
  for (int variant = 0; variant < 3; ++variant) {
    ContourOptions o;
    o.mirror = MirrorPlane{Vec(0, 0, 0), Vec(2, 0, 0)};
    o.anisotropic = variant == 2;
    ContourGesture g;
    const Vec side = variant == 1 ? Vec(0.3, 1, 0.2) : Vec(0, 0, 0);
    g.begin(m, v, side, Vec(0.1, 0, 1), o);
    ASSERT_TRUE(g.mirrored()) << variant;
    ContourGesture single;
    ContourOptions plain = o;
    plain.mirror.reset();
    single.begin(m, v, side, Vec(0.1, 0, 1), plain);
    EXPECT_EQ(g.affected().size(), 2 * single.affected().size());
    single.cancel();
    for (double scale : {1.6, 0.7}) {
      g.update(scale);
      EXPECT_LT(pam::test::mirror_asymmetry(m, partner), 1e-9) << variant << " " << scale;
    }
    Journal j;
    g.end(j);
    EXPECT_EQ(j.undo_count(), 1u);  // one step for both sides
    ASSERT_TRUE(j.undo(m));
  }
}

TEST(ContourGesture, MirrorOverlappingTheFirstIsSkipped) {
  Mesh m = pam::test::capsule_along_x();
  const std::uint32_t v = *nearest_vertex(m, Vec(0, 1, 0));  // the middle loop, on the plane
  ContourOptions o;
  o.mirror = MirrorPlane{Vec(0, 0, 0), Vec(1, 0, 0)};
  ContourGesture g;
  g.begin(m, v, Vec(0, 0, 0), Vec(0, 0, 0), o);
  EXPECT_FALSE(g.mirrored());
  const std::vector<std::uint32_t> mirrored_ids(g.affected().begin(), g.affected().end());
  g.cancel();
  o.mirror.reset();
  g.begin(m, v, Vec(0, 0, 0), Vec(0, 0, 0), o);
  EXPECT_EQ(std::vector<std::uint32_t>(g.affected().begin(), g.affected().end()), mirrored_ids);
  g.cancel();
}

TEST(ContourGesture, ContoursAcrossAJunctionOfAConvertedCreature) {
  // A PAM from the conversion (§4), never built by hand: the centre is a
  // rib loop beside a junction, and the reach takes the junction in.
  Mesh m = pam::test::converted_creature();
  const Skeleton& sk = m.structure().skeleton;
  const std::vector<Vec> bary = m.node_positions();
  std::uint32_t loop = 0, junction = 0;
  bool found = false;
  for (auto [a, b] : sk.arcs) {
    if (a == b) continue;
    for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}})
      if (!found && sk.node_kind[x] == NodeKind::Loop && sk.node_kind[y] == NodeKind::Junction)
        loop = x, junction = y, found = true;
  }
  ASSERT_TRUE(found) << "the creature has no junction beside a rib loop";
  std::uint32_t v = 0;
  while (sk.vertex_node[v] != loop) ++v;
  ContourOptions o;
  o.reach = 1.5 * (bary[junction] - bary[loop]).norm();
  const std::vector<double> before = flat_positions(m);
  ContourGesture g;
  g.begin(m, v, Vec(0, 0, 0), Vec(0, 0, 0), o);
  const std::set<std::uint32_t> within(g.loops().begin(), g.loops().end());
  EXPECT_TRUE(within.count(junction));
  EXPECT_LT(within.size(), sk.node_count() / 2);
  for (std::size_t i = 1; i < g.loops().size(); ++i) EXPECT_GE(g.loop_distances()[i], g.loop_distances()[i - 1]);
  std::vector<LoopStats> s0;
  for (std::uint32_t n : g.loops()) s0.push_back(loop_stats(m, n));
  g.update(0.8);
  for (std::size_t i = 0; i < g.loops().size(); ++i) {
    if (sk.node_kind[g.loops()[i]] == NodeKind::Pole) continue;
    const LoopStats s1 = loop_stats(m, g.loops()[i]);
    EXPECT_LT((s1.bary - s0[i].bary).norm(), 1e-9);
    EXPECT_NEAR(s1.radius / s0[i].radius, 1 - 0.2 * g.loop_weights()[i], 1e-9) << "node " << g.loops()[i];
  }
  EXPECT_NEAR(loop_stats(m, loop).radius / s0[0].radius, 0.8, 1e-12);
  const std::vector<double> after = flat_positions(m);
  for (std::size_t i = 0; i < m.n_vertices(); ++i) {
    if (within.count(sk.vertex_node[i])) continue;
    for (int k = 0; k < 3; ++k) ASSERT_EQ(before[3 * i + k], after[3 * i + k]) << "vertex " << i;
  }
  EXPECT_FALSE(validate(m)) << validate(m).message;
  g.cancel();
  EXPECT_EQ(flat_positions(m), before);
}
