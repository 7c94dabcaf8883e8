// Tests of the rig (§5): the joint hierarchy S, the animation skeleton A
// (one chain per limb of a generated creature) and the skin weights.
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "examples/implicit_creature.h"
#include "mesh/fixtures.h"
#include "rig/animation_skeleton.h"
#include "rig/pose_skin.h"
#include "rig/skin_weights.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pam {
namespace {

Mesh converted_creature(std::uint32_t legs) {
  const TriangleMesh t = make_creature({legs, 40});
  const Eigen::VectorXd f = harmonic_field(t, automatic_constraints(find_protrusions(t, analyse_triangles(t))));
  ConvertOptions o;
  o.slices = 60;
  o.report_distance = false;
  return convert_to_pam(t, f, o).pam;
}

TEST(Rig, HierarchyIsATreeOverEveryNode) {
  const Mesh m = converted_creature(4);
  const std::uint32_t root_vertex = m.structure().poles.front();
  const JointHierarchy S = joint_hierarchy(m, root_vertex);
  const std::size_t n = m.structure().skeleton.node_count();
  ASSERT_EQ(S.parent.size(), n);
  EXPECT_EQ(S.order.size(), n);
  EXPECT_EQ(S.parent[S.root], -1);
  std::size_t roots = 0;
  for (std::int32_t p : S.parent) roots += p < 0;
  EXPECT_EQ(roots, 1u);
  // Breadth-first: every parent comes before its child.
  std::vector<std::size_t> rank(n);
  for (std::size_t i = 0; i < n; ++i) rank[S.order[i]] = i;
  for (std::size_t v = 0; v < n; ++v)
    if (S.parent[v] >= 0) {
      EXPECT_LT(rank[std::size_t(S.parent[v])], rank[v]);
    }
  EXPECT_THROW(joint_hierarchy(m, std::uint32_t(m.n_vertices())), std::out_of_range);
}

TEST(Rig, AnimationSkeletonHasOneChainPerLimb) {
  for (std::uint32_t legs : {2u, 4u, 6u}) {
    SCOPED_TRACE(legs);
    const Mesh m = converted_creature(legs);
    // Root at the first pole; the other legs + 1 poles end the chains.
    const JointHierarchy S = joint_hierarchy(m, m.structure().poles.front());
    const AnimationSkeleton A = animation_skeleton(S);
    std::vector<std::uint32_t> kids(A.parent.size(), 0);
    for (std::int32_t p : A.parent)
      if (p >= 0) ++kids[std::size_t(p)];
    const std::size_t leaves = std::size_t(std::count(kids.begin(), kids.end(), 0u));
    EXPECT_EQ(leaves, legs + 1) << "one chain per protrusion besides the root's";
    // Collapsing: far fewer joints than skeleton nodes, and every leaf is a pole.
    EXPECT_LT(A.joint_node.size(), S.parent.size() / 2);
    for (std::size_t j = 0; j < kids.size(); ++j)
      if (kids[j] == 0) {
        EXPECT_EQ(m.structure().skeleton.node_kind[A.joint_node[j]], NodeKind::Pole);
      }
    // A straight threshold of 180° keeps every bent node: more joints.
    EXPECT_GT(animation_skeleton(S, 179.9).joint_node.size(), A.joint_node.size());
  }
}

TEST(Rig, SkinWeightsAreSortedBoundedAndSumToOne) {
  const Mesh m = converted_creature(4);
  const JointHierarchy S = joint_hierarchy(m, m.structure().poles.front());
  const AnimationSkeleton A = animation_skeleton(S);
  const SkinWeights w = skin_weights(m, S, A);
  ASSERT_EQ(w.weights.size(), m.n_vertices());
  std::size_t blended = 0;
  for (std::size_t v = 0; v < w.weights.size(); ++v) {
    double sum = 0;
    int used = 0;
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(w.weights[v][std::size_t(k)], 0);
      if (k > 0) {
        EXPECT_LE(w.weights[v][std::size_t(k)], w.weights[v][std::size_t(k - 1)]);
      }
      sum += w.weights[v][std::size_t(k)];
      used += w.weights[v][std::size_t(k)] > 0;
      EXPECT_LT(w.joints[v][std::size_t(k)], A.joint_node.size());
    }
    EXPECT_NEAR(sum, 1, 1e-9);
    EXPECT_LE(used, 4);
    blended += used > 1;
  }
  // Near joints vertices blend two bones; in the middle of bones one.
  EXPECT_GT(blended, 0u);
  EXPECT_LT(blended, m.n_vertices());
}

TEST(Rig, BendingOneLegJointMovesOnlyThatLeg) {
  const Mesh m = converted_creature(4);
  const JointHierarchy S = joint_hierarchy(m, m.structure().poles.front());
  const AnimationSkeleton A = animation_skeleton(S);
  const SkinWeights w = skin_weights(m, S, A);
  std::vector<Eigen::Quaterniond> rest(A.joint_node.size(), Eigen::Quaterniond::Identity());
  // The rest pose reproduces the mesh.
  const std::vector<double> same = pose_vertices(m, w, joint_transforms(S, A, rest));
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(same[3 * v + std::size_t(c)], m.point(VH(int(v)))[c], 1e-12);
  // Pick a leaf chain (a limb): its joint just below a branching joint.
  std::vector<std::uint32_t> kids(A.parent.size(), 0);
  for (std::int32_t p : A.parent)
    if (p >= 0) ++kids[std::size_t(p)];
  std::size_t leaf = 0;
  while (kids[leaf] != 0) ++leaf;
  std::size_t limb = leaf;  // walk up to the child of the first branching joint
  while (A.parent[limb] >= 0 && kids[std::size_t(A.parent[limb])] == 1) limb = std::size_t(A.parent[limb]);
  ASSERT_GE(A.parent[limb], 0);
  // Joints of that limb: limb and its descendants.
  std::vector<bool> in_limb(A.joint_node.size(), false);
  for (std::size_t j = 0; j < A.joint_node.size(); ++j)
    for (std::int32_t k = std::int32_t(j); k >= 0; k = A.parent[std::size_t(k)])
      if (std::size_t(k) == limb) in_limb[j] = true;
  std::vector<Eigen::Quaterniond> bent = rest;
  bent[limb] = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ());
  const std::vector<double> posed = pose_vertices(m, w, joint_transforms(S, A, bent));
  std::size_t moved = 0;
  for (std::size_t v = 0; v < m.n_vertices(); ++v) {
    bool touches = false;
    for (int k = 0; k < 4; ++k) touches |= w.weights[v][std::size_t(k)] > 0 && in_limb[w.joints[v][std::size_t(k)]];
    double d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(posed[3 * v + std::size_t(c)] - m.point(VH(int(v)))[c]));
    if (!touches) {
      EXPECT_LT(d, 1e-12) << "vertex " << v << " outside the limb moved";
    }
    moved += d > 1e-6;
  }
  EXPECT_GT(moved, 10u);
  EXPECT_THROW(joint_transforms(S, A, {}), std::invalid_argument);
}

}  // namespace
}  // namespace pam
