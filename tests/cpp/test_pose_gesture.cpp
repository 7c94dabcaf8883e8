// §6 "Branch deformation" as a gesture (libpam/sculpt/pose_gesture.h): the
// pin's far side never moves, the transition weights fall off monotonically,
// rib rotation makes transition loops perpendicular to the skeletal tangent,
// cancel and undo/redo are bit-exact, end writes one journal step, bad input
// throws and changes nothing; the two-finger touch form maps twist, spread
// and pan to the model on screen.
#include "journal/journal.h"
#include "mesh/errors.h"
#include "mesh/fixtures.h"
#include "mesh/validate.h"
#include "mirror_helpers.h"
#include "sculpt/pick.h"
#include "sculpt/pose_gesture.h"
#include "sculpt_helpers.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

using namespace pam;
using pam::test::kernel_of;

namespace {

using Vec = OpenMesh::Vec3d;

// Capsule of 21 loops on an ellipsoid along z in [-6, 6], radius 1 (loop
// spacing up to ~0.86).
Mesh capsule() { return make_capsule(21, 12, 1.0, 12.0); }

std::uint32_t vertex_near(const Mesh& m, const Vec& p) { return *nearest_vertex(m, p); }

Eigen::Matrix4d rotation_x(double degrees, const Vec& translate = Vec(0, 0, 0)) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(degrees * std::numbers::pi / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  M.topRightCorner<3, 1>() = Eigen::Vector3d(translate[0], translate[1], translate[2]);
  return M;
}

// Vertices of skeleton node n and their barycentre, from the mesh now.
std::vector<VH> node_vertices(const Mesh& m, std::uint32_t n) {
  std::vector<VH> out;
  const auto& vn = m.structure().skeleton.vertex_node;
  for (std::size_t v = 0; v < vn.size(); ++v)
    if (vn[v] == n) out.push_back(VH(int(v)));
  return out;
}
Vec barycentre(const Mesh& m, std::uint32_t n) {
  Vec c(0, 0, 0);
  const auto vs = node_vertices(m, n);
  for (VH v : vs) c += m.point(v);
  return c / double(vs.size());
}
// Unit normal of the best-fit plane of node n's vertices.
Vec plane_normal(const Mesh& m, std::uint32_t n) {
  const Vec c = barycentre(m, n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (VH v : node_vertices(m, n)) {
    const Vec d = m.point(v) - c;
    const Eigen::Vector3d e(d[0], d[1], d[2]);
    cov += e * e.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d x = es.eigenvectors().col(0);
  return Vec(x[0], x[1], x[2]);
}
double angle_degrees(const Vec& a, const Vec& b) {
  const double c = std::abs(OpenMesh::dot(a.normalized(), b.normalized()));
  return std::acos(std::min(1.0, c)) * 180 / std::numbers::pi;
}

// Worst angle over the chain's interior loops between the best-fit plane
// normal and the line joining the neighbours' barycentres.
double worst_rib_angle(const Mesh& m, const PoseGesture& g) {
  double worst = 0;
  const auto& chain = g.chain();
  for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
    const Vec tangent = barycentre(m, chain[i + 1]) - barycentre(m, chain[i - 1]);
    worst = std::max(worst, angle_degrees(plane_normal(m, chain[i]), tangent));
  }
  return worst;
}

}  // namespace

TEST(PoseGesture, FarSideOfPinIsBitIdenticalAndBeyondIsRigid) {
  Mesh m = capsule();
  const std::vector<double> before = flat_positions(m);
  PoseGesture g;
  g.begin(m, vertex_near(m, Vec(1, 0, -1)), vertex_near(m, Vec(1, 0, 2)));
  const double pin_z = barycentre(m, g.pin_node())[2], pivot_z = barycentre(m, g.pivot_node())[2];
  ASSERT_LT(pin_z, pivot_z);
  const std::set<std::uint32_t> affected(g.affected().begin(), g.affected().end());
  for (VH v : m.poly().vertices()) {
    const double z = m.point(v)[2];
    if (z <= pin_z + 1e-9) {
      EXPECT_FALSE(affected.count(std::uint32_t(v.idx()))) << v.idx();
    } else {
      EXPECT_TRUE(affected.count(std::uint32_t(v.idx()))) << v.idx();
    }
  }
  for (double deg : {10.0, 35.0, 70.0, -20.0}) g.update(rotation_x(deg, Vec(0.3, -0.2, 0.1)));
  const std::vector<double> after = flat_positions(m);
  std::size_t unmoved = 0;
  for (VH v : m.poly().vertices()) {
    const std::size_t i = std::size_t(v.idx());
    if (affected.count(std::uint32_t(i))) continue;
    ++unmoved;
    for (int k = 0; k < 3; ++k) ASSERT_EQ(before[3 * i + k], after[3 * i + k]) << "vertex " << i;
  }
  EXPECT_GT(unmoved, 12u * 5);
  // Beyond the pivot: exactly the last transform, applied about the centre.
  const Eigen::Matrix4d M = rotation_x(-20, Vec(0.3, -0.2, 0.1));
  const Vec c = g.centre();
  double worst = 0;
  for (VH v : m.poly().vertices()) {
    const std::size_t i = std::size_t(v.idx());
    if (before[3 * i + 2] < pivot_z - 1e-9) continue;
    const Eigen::Vector3d p0(before[3 * i] - c[0], before[3 * i + 1] - c[1], before[3 * i + 2] - c[2]);
    const Eigen::Vector3d want = M.topLeftCorner<3, 3>() * p0 + M.topRightCorner<3, 1>() + Eigen::Vector3d(c[0], c[1], c[2]);
    const Vec got = m.point(v);
    worst = std::max(worst, (Eigen::Vector3d(got[0], got[1], got[2]) - want).norm());
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_FALSE(validate(m)) << validate(m).message;
  g.cancel();
}

TEST(PoseGesture, FallOffIsMonotoneOverTransitionLoops) {
  Mesh m = capsule();
  PoseGesture g;
  g.begin(m, vertex_near(m, Vec(1, 0, -3)), vertex_near(m, Vec(1, 0, 2)));
  const auto& w = g.chain_weights();
  ASSERT_GE(w.size(), 6u);
  EXPECT_EQ(w.front(), 0.0);
  EXPECT_EQ(w.back(), 1.0);
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_GT(w[i], w[i - 1]) << i;
  // The same order holds vertex by vertex along the capsule's axis.
  std::vector<std::pair<double, double>> zw;
  for (VH v : m.poly().vertices()) zw.push_back({m.point(v)[2], g.vertex_weight(std::uint32_t(v.idx()))});
  std::sort(zw.begin(), zw.end());
  for (std::size_t i = 1; i < zw.size(); ++i) EXPECT_GE(zw[i].second, zw[i - 1].second) << zw[i].first;
  // And it is smooth: no step much above smoothstep's peak slope (1.5) over
  // evenly spaced loops (a hard 0 -> 1 switch would fail this).
  double biggest = 0;
  for (std::size_t i = 1; i < w.size(); ++i) biggest = std::max(biggest, w[i] - w[i - 1]);
  EXPECT_LT(biggest, 2.0 / double(w.size() - 1));
  g.cancel();
}

TEST(PoseGesture, FallOffOnAJunctionSideBranchFollowsItsAttachment) {
  // Pin on branch A, pivot on branch B: the transition runs through the
  // junction; branch C hangs off it and must move with the junction's weight.
  Mesh m = make_junction(3, 4, 3.0, 0.6);
  const Skeleton& sk = m.structure().skeleton;
  std::uint32_t junction = 0;
  for (std::uint32_t n = 0; n < sk.node_count(); ++n)
    if (sk.node_kind[n] == NodeKind::Junction) junction = n;
  // Two loops adjacent to the junction's neighbours, on different branches.
  std::vector<std::uint32_t> loops;
  for (auto [a, b] : sk.arcs) {
    if (a == junction && sk.node_kind[b] == NodeKind::Loop) loops.push_back(b);
    if (b == junction && sk.node_kind[a] == NodeKind::Loop) loops.push_back(a);
  }
  ASSERT_GE(loops.size(), 3u);
  PoseGesture g;
  g.begin(m, node_vertices(m, loops[0])[0].idx(), node_vertices(m, loops[1])[0].idx());
  ASSERT_EQ(g.chain().size(), 3u);
  EXPECT_EQ(g.chain()[1], junction);
  const double wj = g.chain_weights()[1];
  EXPECT_GT(wj, 0.0);
  EXPECT_LT(wj, 1.0);
  for (VH v : node_vertices(m, loops[2])) EXPECT_EQ(g.vertex_weight(std::uint32_t(v.idx())), wj);
  g.cancel();
}

TEST(PoseGesture, RibRotationMakesTransitionLoopsPerpendicularToTheTangent) {
  for (bool rotate : {true, false}) {
    Mesh m = capsule();
    PoseOptions o;
    o.rotate_ribs = rotate;
    PoseGesture g;
    g.begin(m, vertex_near(m, Vec(1, 0, -3)), vertex_near(m, Vec(1, 0, 1)), o);
    g.update(rotation_x(75, Vec(0, 1.5, 0)));
    const double worst = worst_rib_angle(m, g);
    if (rotate) {
      EXPECT_LT(worst, 1.0);
    } else {
      EXPECT_GT(worst, 3.0);  // the blend alone shears the loops: the check can fail
    }
    EXPECT_FALSE(validate(m)) << validate(m).message;
    g.cancel();
  }
}

TEST(PoseGesture, CancelRestoresBitForBit) {
  Mesh m = capsule();
  const auto before = kernel_of(m);
  Journal j;
  PoseGesture g;
  g.begin(m, vertex_near(m, Vec(1, 0, -2)), vertex_near(m, Vec(1, 0, 3)));
  for (int i = 1; i <= 5; ++i) {
    Eigen::Matrix4d M = rotation_x(13.7 * i, Vec(0.1 * i, 0, 0));
    M.topLeftCorner<3, 3>() *= 1 + 0.05 * i;
    g.update(M);
  }
  EXPECT_FALSE(kernel_of(m) == before);
  g.cancel();
  EXPECT_FALSE(g.active());
  EXPECT_TRUE(kernel_of(m) == before);
  EXPECT_EQ(j.undo_count(), 0u);
}

TEST(PoseGesture, EndAddsOneStepAndUndoRedoAreExact) {
  Mesh m = capsule();
  const auto before = kernel_of(m);
  Journal j;
  PoseGesture g;
  g.begin(m, vertex_near(m, Vec(1, 0, -2)), vertex_near(m, Vec(1, 0, 3)));
  for (double deg : {5.0, 25.0, 45.0}) g.update(rotation_x(deg));
  const auto posed = kernel_of(m);
  g.end(j);
  EXPECT_FALSE(g.active());
  EXPECT_EQ(j.undo_count(), 1u);
  EXPECT_EQ(*j.undo_name(), "pose");
  EXPECT_TRUE(kernel_of(m) == posed);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  ASSERT_TRUE(j.redo(m));
  EXPECT_TRUE(kernel_of(m) == posed);
  j.check_invariants();
  // Inside an open group the step joins the group.
  j.begin_group("gesture");
  g.begin(m, vertex_near(m, Vec(1, 0, -2)), vertex_near(m, Vec(1, 0, 3)));
  g.update(rotation_x(-30));
  g.end(j);
  j.end_group();
  EXPECT_EQ(j.undo_count(), 2u);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == posed);
}

TEST(PoseGesture, ChangedVerticesAreReported) {
  Mesh m = capsule();
  PoseGesture g;
  g.begin(m, vertex_near(m, Vec(1, 0, -2)), vertex_near(m, Vec(1, 0, 3)));
  const std::uint64_t s0 = g.stamp();
  EXPECT_TRUE(g.changed_since(s0).empty());
  const std::vector<double> before = flat_positions(m);
  g.update(rotation_x(30));
  const auto changed = g.changed_since(s0);
  const std::set<std::uint32_t> listed(changed.begin(), changed.end());
  const std::vector<double> after = flat_positions(m);
  for (std::size_t i = 0; i < m.n_vertices(); ++i) {
    const bool moved = before[3 * i] != after[3 * i] || before[3 * i + 1] != after[3 * i + 1] ||
                       before[3 * i + 2] != after[3 * i + 2];
    if (moved) {
      EXPECT_TRUE(listed.count(std::uint32_t(i))) << i;
    }
  }
  EXPECT_LT(listed.size(), m.n_vertices());
  const std::uint64_t s1 = g.stamp();
  EXPECT_GT(s1, s0);
  EXPECT_TRUE(g.changed_since(s1).empty());
  g.cancel();
  EXPECT_EQ(g.changed_since(s1).size(), listed.size());
}

TEST(PoseGesture, InferredPinLiesBackTowardsTheBody) {
  Mesh m = capsule();
  PoseGesture g;
  // Pivot near the +z end: the bigger side is towards -z.
  g.begin(m, vertex_near(m, Vec(1, 0, 3.5)));
  const Vec c = barycentre(m, g.pivot_node());
  const double pivot_z = c[2], pin_z = barycentre(m, g.pin_node())[2];
  EXPECT_LT(pin_z, pivot_z);
  // Two of the pivot loop's radii back (the capsule's loops lie on an
  // ellipsoid), overshooting by less than one loop spacing (< 0.8 here).
  double r = 0;
  const auto loop = node_vertices(m, g.pivot_node());
  for (VH v : loop) r += (m.point(v) - c).norm();
  r /= double(loop.size());
  EXPECT_GE(pivot_z - pin_z, 2 * r);
  EXPECT_LT(pivot_z - pin_z, 2 * r + 0.8);
  g.cancel();
  // From the other end, the other way.
  g.begin(m, vertex_near(m, Vec(1, 0, -3.5)));
  EXPECT_GT(barycentre(m, g.pin_node())[2], barycentre(m, g.pivot_node())[2]);
  g.cancel();
}

TEST(PoseGesture, BadInputThrowsAndChangesNothing) {
  Mesh m = capsule();
  const auto pristine = kernel_of(m);
  PoseGesture g;
  const std::uint32_t a = vertex_near(m, Vec(1, 0, -2)), b = vertex_near(m, Vec(1, 0, 3));
  const std::uint32_t same_loop = vertex_near(m, Vec(-1, 0, m.point(VH(int(a))).data()[2]));
  EXPECT_THROW(g.begin(m, a, same_loop), std::invalid_argument);
  EXPECT_THROW(g.begin(m, a, std::uint32_t(m.n_vertices())), OutOfRangeError);
  const std::uint32_t pole = *nearest_pole(m, Vec(0, 0, 10));
  EXPECT_THROW(g.begin(m, pole, b), std::invalid_argument);
  EXPECT_THROW(g.begin(m, a, pole), std::invalid_argument);
  EXPECT_THROW(g.begin(m, pole), std::invalid_argument);
  EXPECT_FALSE(g.active());
  EXPECT_TRUE(kernel_of(m) == pristine);
  EXPECT_THROW(g.update(Eigen::Matrix4d::Identity()), std::logic_error);
  Journal j;
  EXPECT_THROW(g.end(j), std::logic_error);

  // Mid-gesture: a bad transform leaves the last good frame in place.
  g.begin(m, a, b);
  EXPECT_THROW(g.begin(m, a, b), std::logic_error);
  g.update(rotation_x(20));
  const auto frame = kernel_of(m);
  Eigen::Matrix4d nan = rotation_x(30);
  nan(1, 2) = std::nan("");
  EXPECT_THROW(g.update(nan), NonFiniteError);
  Eigen::Matrix4d projective = rotation_x(30);
  projective(3, 0) = 0.1;
  EXPECT_THROW(g.update(projective), std::invalid_argument);
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror(0, 0) = -1;
  EXPECT_THROW(g.update(mirror), std::invalid_argument);
  EXPECT_THROW(g.update(Eigen::Vector4d(0, 0, 0, 1).asDiagonal().toDenseMatrix()), std::invalid_argument);
  EXPECT_TRUE(kernel_of(m) == frame);
  EXPECT_TRUE(g.active());
  g.cancel();
  EXPECT_TRUE(kernel_of(m) == pristine);

  // A torus: no rib loop separates it.
  Mesh t = make_torus(16, 8);
  const auto torus = kernel_of(t);
  EXPECT_THROW(g.begin(t, 0, 8 * 4), std::domain_error);
  EXPECT_TRUE(kernel_of(t) == torus);
  EXPECT_FALSE(g.active());
}

TEST(PoseGesture, TouchFormFollowsTheFingers) {
  Mesh m = capsule();
  // Looking at the pivot region from +y, so the pivot's loop centre is on
  // the view axis.
  const std::uint32_t pin = vertex_near(m, Vec(0, 1, -2)), pivot = vertex_near(m, Vec(0, 1, 2));
  const Vec centre_guess(0, 0, m.point(VH(int(pivot)))[2]);
  const Camera cam = pam::test::camera_at(centre_guess + Vec(0, 14, 0), centre_guess);
  const ScreenPoint ppin = project(cam, m.point(VH(int(pin)))), ppiv = project(cam, m.point(VH(int(pivot))));
  PickIndex index;
  PoseTouchGesture g;
  const TouchSample a0{ppiv.x - 60, ppiv.y, 0}, b0{ppiv.x + 60, ppiv.y, 0};
  g.begin(m, index, cam, TouchSample{ppin.x, ppin.y, 0}, TouchSample{ppiv.x, ppiv.y, 0}, a0, b0);
  ASSERT_EQ(g.pose().pin_node(), m.structure().skeleton.vertex_node[pin]);
  ASSERT_EQ(g.pose().pivot_node(), m.structure().skeleton.vertex_node[pivot]);
  const Vec c = g.pose().centre();
  const ScreenPoint pc = project(cam, c);
  const std::uint32_t tip = *nearest_pole(m, Vec(0, 0, 10));
  const Vec tip0 = m.point(VH(int(tip)));
  const ScreenPoint t0 = project(cam, tip0);
  // Twist by 25 degrees (clockwise on screen, y down): the tip turns with it.
  const double twist = 25 * std::numbers::pi / 180;
  const TouchSample a{ppiv.x - 60 * std::cos(twist), ppiv.y - 60 * std::sin(twist), 0.1},
      b{ppiv.x + 60 * std::cos(twist), ppiv.y + 60 * std::sin(twist), 0.1};
  g.update(a, b);
  const ScreenPoint t1 = project(cam, m.point(VH(int(tip))));
  const double turned = std::atan2(t1.y - pc.y, t1.x - pc.x) - std::atan2(t0.y - pc.y, t0.x - pc.x);
  EXPECT_NEAR(turned, twist, 0.01);
  // Spread to twice the distance: the tip is twice as far from the centre.
  g.update({ppiv.x - 120, ppiv.y, 0.2}, {ppiv.x + 120, ppiv.y, 0.2});
  const ScreenPoint t2 = project(cam, m.point(VH(int(tip))));
  EXPECT_NEAR(std::hypot(t2.x - pc.x, t2.y - pc.y), 2 * std::hypot(t0.x - pc.x, t0.y - pc.y), 0.5);
  // Pan by (40, -30) pixels: the tip follows on screen.
  g.update({a0.x + 40, a0.y - 30, 0.3}, {b0.x + 40, b0.y - 30, 0.3});
  const ScreenPoint t3 = project(cam, m.point(VH(int(tip))));
  EXPECT_NEAR(t3.x - t0.x, 40, 0.5);
  EXPECT_NEAR(t3.y - t0.y, -30, 0.5);
  // Cancel puts the tip back.
  const auto before_cancel = kernel_of(m);
  g.cancel();
  EXPECT_FALSE(kernel_of(m) == before_cancel);
  EXPECT_TRUE(m.point(VH(int(tip))) == tip0);
}

TEST(PoseGesture, TouchFormRefusesBadCamerasAndTouches) {
  Mesh m = capsule();
  const auto pristine = kernel_of(m);
  const Camera good = pam::test::camera_at(Vec(0, 14, 0));
  const ScreenPoint p = project(good, m.point(VH(int(vertex_near(m, Vec(0, 1, 2))))));
  PickIndex index;
  PoseTouchGesture g;
  const TouchSample piv{p.x, p.y, 0}, a0{p.x - 50, p.y, 0}, b0{p.x + 50, p.y, 0};
  Camera singular = good;
  singular.view.row(2).setZero();
  EXPECT_THROW(g.begin(m, index, singular, std::nullopt, piv, a0, b0), std::invalid_argument);
  Camera nan_cam = good;
  nan_cam.projection(0, 0) = std::nan("");
  EXPECT_THROW(g.begin(m, index, nan_cam, std::nullopt, piv, a0, b0), NonFiniteError);
  EXPECT_THROW(g.begin(m, index, good, std::nullopt, piv, a0, a0), std::invalid_argument);
  EXPECT_THROW(g.begin(m, index, good, std::nullopt, TouchSample{5, 5, 0}, a0, b0), std::domain_error);
  EXPECT_FALSE(g.pose().active());
  EXPECT_TRUE(kernel_of(m) == pristine);
  // The inferred-pin form works from the same touches.
  g.begin(m, index, good, std::nullopt, piv, a0, b0);
  EXPECT_TRUE(g.pose().active());
  EXPECT_THROW(g.update(a0, a0), std::invalid_argument);
  EXPECT_THROW(g.update({std::nan(""), 0, 0}, b0), NonFiniteError);
  EXPECT_TRUE(kernel_of(m) == pristine);
  g.cancel();
}

TEST(PoseGesture, PosesALegOfAConvertedCreature) {
  // A PAM from the conversion (§4), never built by hand: pivot three loops
  // from a foot's pole, pin inferred.
  Mesh m = pam::test::converted_creature();
  const Skeleton& sk = m.structure().skeleton;
  const std::uint32_t cur = pam::test::node_loops_from_a_pole(m, 3);
  ASSERT_EQ(sk.node_kind[cur], NodeKind::Loop);
  const std::uint32_t pivot = node_vertices(m, cur)[0].idx();
  const auto before = kernel_of(m);
  Journal j;
  PoseGesture g;
  g.begin(m, pivot);
  EXPECT_GE(g.chain().size(), 3u);
  const std::set<std::uint32_t> affected(g.affected().begin(), g.affected().end());
  EXPECT_LT(affected.size(), m.n_vertices() / 2);  // the leg, not the body
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1, 0.3).normalized()).toRotationMatrix();
  g.update(M);
  EXPECT_LT(worst_rib_angle(m, g), 1.0);
  const std::vector<double> after = flat_positions(m);
  for (std::size_t i = 0; i < m.n_vertices(); ++i) {
    if (affected.count(std::uint32_t(i))) continue;
    for (int k = 0; k < 3; ++k) ASSERT_EQ(before.positions[3 * i + k], after[3 * i + k]) << i;
  }
  g.end(j);
  const auto posed = kernel_of(m);
  ASSERT_TRUE(j.undo(m));
  EXPECT_TRUE(kernel_of(m) == before);
  ASSERT_TRUE(j.redo(m));
  EXPECT_TRUE(kernel_of(m) == posed);
}

TEST(PoseGesture, AdjacentLoopsHaveNoTransitionAndTopologyChangesAreRefused) {
  Mesh m = capsule();
  const Skeleton& sk = m.structure().skeleton;
  // Two neighbouring rib loops: everything past the pivot's loop is rigid.
  std::uint32_t a = 0, b = 0;
  for (auto [x, y] : sk.arcs)
    if (sk.node_kind[x] == NodeKind::Loop && sk.node_kind[y] == NodeKind::Loop) {
      a = x, b = y;
      break;
    }
  PoseGesture g;
  g.begin(m, node_vertices(m, a)[0].idx(), node_vertices(m, b)[0].idx());
  EXPECT_EQ(g.chain().size(), 2u);
  EXPECT_TRUE(g.transition().empty());
  EXPECT_EQ(g.beyond().size(), g.affected().size());
  g.update(rotation_x(40));
  // A connectivity change mid-gesture: update and end refuse, cancel only
  // drops the gesture (its ids may name other vertices now).
  const auto frame = kernel_of(m);
  m.topology_changed();
  EXPECT_THROW(g.update(rotation_x(50)), std::logic_error);
  Journal j;
  EXPECT_THROW(g.end(j), std::logic_error);
  EXPECT_EQ(j.undo_count(), 0u);
  EXPECT_TRUE(kernel_of(m) == frame);
  g.cancel();
  EXPECT_FALSE(g.active());
  EXPECT_TRUE(kernel_of(m) == frame);
}

TEST(PoseGesture, MirroredPoseIsSymmetricAndOneStep) {
  Mesh m = pam::test::capsule_along_x();
  const std::vector<std::uint32_t> partner = pam::test::mirror_partners(m);
  const std::vector<double> before = flat_positions(m);
  PoseOptions o;
  o.mirror = MirrorPlane{Vec(0, 0, 0), Vec(-3, 0, 0)};
  const std::uint32_t pin = vertex_near(m, Vec(-2, 1, 0)), pivot = vertex_near(m, Vec(-4, 0, 1));
  for (bool inferred : {false, true}) {
    PoseGesture g;
    if (inferred)
      g.begin(m, pivot, o);
    else
      g.begin(m, pin, pivot, o);
    ASSERT_TRUE(g.mirrored()) << inferred;
    const Skeleton& sk = m.structure().skeleton;
    EXPECT_EQ(g.twin_pivot_node(), sk.vertex_node[partner[pivot]]);
    if (!inferred) {
      EXPECT_EQ(g.twin_pin_node(), sk.vertex_node[partner[pin]]);
    }
    PoseGesture single;
    PoseOptions plain = o;
    plain.mirror.reset();
    if (inferred)
      single.begin(m, pivot, plain);
    else
      single.begin(m, pin, pivot, plain);
    EXPECT_EQ(g.affected().size(), 2 * single.affected().size());
    single.cancel();
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    M.topLeftCorner<3, 3>() =
        0.9 * Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1, 0.4).normalized()).toRotationMatrix();
    M.topRightCorner<3, 1>() = Eigen::Vector3d(0.3, -0.4, 0.5);
    const std::uint64_t s = g.stamp();
    g.update(M);
    EXPECT_EQ(g.changed_since(s).size(), g.affected().size());
    EXPECT_LT(pam::test::mirror_asymmetry(m, partner), 1e-9);
    // The twin moved too: the reflection of the pivot's image.
    const Vec p = m.point(VH(int(pivot))), q = m.point(VH(int(partner[pivot])));
    EXPECT_GT((p - Vec(before[3 * pivot], before[3 * pivot + 1], before[3 * pivot + 2])).norm(), 0.1);
    EXPECT_NEAR((q - Vec(-p[0], p[1], p[2])).norm(), 0, 1e-9);
    Journal j;
    g.end(j);
    EXPECT_EQ(j.undo_count(), 1u);
    ASSERT_TRUE(j.undo(m));
    EXPECT_EQ(flat_positions(m), before);
  }
}

TEST(PoseGesture, MirrorOverlappingTheFirstIsSkipped) {
  Mesh m = pam::test::capsule_along_x();
  PoseOptions o;
  o.mirror = MirrorPlane{Vec(0, 0, 0), Vec(1, 0, 0)};
  // The moving side x > -1 meets its reflection x < 1.
  const std::uint32_t pin = vertex_near(m, Vec(-1, 1, 0)), pivot = vertex_near(m, Vec(3, 1, 0));
  PoseGesture g;
  g.begin(m, pin, pivot, o);
  EXPECT_FALSE(g.mirrored());
  const std::size_t n = g.affected().size();
  g.cancel();
  o.mirror.reset();
  g.begin(m, pin, pivot, o);
  EXPECT_EQ(g.affected().size(), n);
  g.cancel();
  o.mirror = MirrorPlane{Vec(0, 0, 0), Vec(0, 0, 0)};
  EXPECT_THROW(g.begin(m, pin, pivot, o), std::invalid_argument);
  EXPECT_FALSE(g.active());
}
