// Tests of the rig (§5): the joint hierarchy S, the animation skeleton A
// (one chain per limb of a generated creature) and the skin weights.
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "examples/implicit_creature.h"
#include "mesh/fixtures.h"
#include "rig/animation_skeleton.h"
#include "io/gltf_export.h"
#include "io/mesh_files.h"
#include "rig/pose_skin.h"
#include "rig/skin_weights.h"

#include <gtest/gtest.h>

#include <tiny_gltf.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <map>

#include <algorithm>
#include <cmath>
#include <numbers>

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
    // Branch collapses move each branching joint towards the root: its node
    // is then an ancestor of the branching node of S, never deeper.
    const AnimationSkeleton A0 = animation_skeleton(S, 164, 0);
    auto depth = [&](std::uint32_t v) {
      int d = 0;
      for (std::int32_t p = S.parent[v]; p >= 0; p = S.parent[std::size_t(p)]) ++d;
      return d;
    };
    auto branch_depths = [&](const AnimationSkeleton& X) {
      std::vector<std::uint32_t> kids(X.parent.size(), 0);
      for (std::int32_t p : X.parent)
        if (p >= 0) ++kids[std::size_t(p)];
      int sum = 0, count = 0;
      for (std::size_t j = 0; j < kids.size(); ++j)
        if (kids[j] >= 2) sum += depth(X.joint_node[j]), ++count;
      return std::pair<int, int>{sum, count};
    };
    const auto [d0, c0] = branch_depths(A0);
    const auto [d2, c2] = branch_depths(A);
    EXPECT_EQ(c0, c2);
    EXPECT_LT(d2, d0);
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

template <class T>
std::vector<T> read_accessor(const tinygltf::Model& m, int index, std::size_t components) {
  const tinygltf::Accessor& a = m.accessors.at(std::size_t(index));
  const tinygltf::BufferView& v = m.bufferViews.at(std::size_t(a.bufferView));
  std::vector<T> out(a.count * components);
  std::memcpy(out.data(), m.buffers[0].data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(T));
  return out;
}

// Exports a skinned .glb and reads it back through tinygltf: the same
// joints, hierarchy, weights (to float precision) and inverse bind matrices.
void expect_gltf_round_trip(const Mesh& m, const JointHierarchy& S, const AnimationSkeleton& A, const SkinWeights& w) {
  GltfSkin skin;
  for (std::uint32_t node : A.joint_node) skin.joint_position.push_back(S.position[node]);
  skin.parent = A.parent;
  skin.joints = w.joints;
  skin.weights = w.weights;
  GltfOptions o;
  o.skin = &skin;
  o.region_colors = false;  // one output vertex per mesh vertex
  const std::string path = (std::filesystem::temp_directory_path() / "pamesh_test_skin.glb").string();
  export_gltf(m, path, o);
  tinygltf::Model g;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&g, &err, &warn, path)) << err;
  std::filesystem::remove(path);
  ASSERT_EQ(g.skins.size(), 1u);
  ASSERT_EQ(g.skins[0].joints.size(), A.joint_node.size());
  ASSERT_EQ(g.nodes.size(), 1 + A.joint_node.size());
  EXPECT_EQ(g.nodes[0].skin, 0);
  const auto& attrs = g.meshes[0].primitives[0].attributes;
  ASSERT_TRUE(attrs.count("JOINTS_0") && attrs.count("WEIGHTS_0"));
  const auto joints = read_accessor<std::uint16_t>(g, attrs.at("JOINTS_0"), 4);
  const auto weights = read_accessor<float>(g, attrs.at("WEIGHTS_0"), 4);
  ASSERT_EQ(joints.size(), 4 * m.n_vertices());
  // Output vertices are numbered in order of first use: match them to the
  // mesh's by their (float) positions.
  const auto pos = read_accessor<float>(g, attrs.at("POSITION"), 3);
  std::map<std::array<float, 3>, std::size_t> vertex_at;
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
    vertex_at[{float(m.point(VH(int(v)))[0]), float(m.point(VH(int(v)))[1]), float(m.point(VH(int(v)))[2])}] = v;
  for (std::size_t i = 0; i < m.n_vertices(); ++i) {
    const auto it = vertex_at.find({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});
    ASSERT_NE(it, vertex_at.end());
    const std::size_t v = it->second;
    float sum = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      sum += weights[4 * i + k];
      if (w.weights[v][k] > 0) {
        EXPECT_EQ(joints[4 * i + k], w.joints[v][k]);
        EXPECT_NEAR(weights[4 * i + k], w.weights[v][k], 1e-6);
      }
    }
    EXPECT_NEAR(sum, 1.f, 1e-6f);
  }
  // Each joint's world rest position (summed translations down its chain)
  // and its inverse bind matrix undo each other.
  const auto ibm = read_accessor<float>(g, g.skins[0].inverseBindMatrices, 16);
  for (std::size_t j = 0; j < A.joint_node.size(); ++j) {
    Eigen::Vector3d world = Eigen::Vector3d::Zero();
    for (std::int32_t k = std::int32_t(j); k >= 0; k = A.parent[std::size_t(k)]) {
      const auto& t = g.nodes[1 + std::size_t(k)].translation;
      world += Eigen::Vector3d(t[0], t[1], t[2]);
    }
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(world[c] + ibm[16 * j + 12 + std::size_t(c)], 0, 1e-5);
    // The node hierarchy is A's.
    const std::int32_t p = A.parent[j];
    if (p >= 0) {
      const auto& children = g.nodes[1 + std::size_t(p)].children;
      EXPECT_NE(std::find(children.begin(), children.end(), int(1 + j)), children.end()) << "joint " << j;
    }
  }
}

TEST(Rig, SkinnedGltfReloadsWithTheSameJointsAndWeights) {
  const Mesh m = converted_creature(4);
  const JointHierarchy S = joint_hierarchy(m, m.structure().poles.front());
  const AnimationSkeleton A = animation_skeleton(S);
  expect_gltf_round_trip(m, S, A, skin_weights(m, S, A));
}

std::vector<std::uint32_t> child_counts(const AnimationSkeleton& A) {
  std::vector<std::uint32_t> kids(A.parent.size(), 0);
  for (std::int32_t p : A.parent)
    if (p >= 0) ++kids[std::size_t(p)];
  return kids;
}

TEST(Rig, CentreRootMakesEveryTipALeaf) {
  for (std::uint32_t legs : {2u, 4u}) {
    const Mesh m = converted_creature(legs);
    const std::uint32_t root = skeleton_centre_vertex(m);
    const NodeKind kind = m.structure().skeleton.node_kind[m.structure().skeleton.vertex_node[root]];
    EXPECT_NE(kind, NodeKind::Pole);
    const JointHierarchy S = joint_hierarchy(m, root);
    const std::vector<std::uint32_t> kids = child_counts(animation_skeleton(S));
    EXPECT_EQ(std::size_t(std::count(kids.begin(), kids.end(), 0u)), m.structure().poles.size());
  }
}

// --- the shared man ----------------------------------------------------------

TEST(RigSharedData, ManHasOneChainPerLimbAndAnElbowBendMovesOnlyTheArm) {
#ifndef PAMESH_SHARED_DATA
  GTEST_SKIP() << "PAMESH_SHARED_DATA is not defined by the build";
#else
  const std::filesystem::path path = std::filesystem::path(PAMESH_SHARED_DATA) / "human_man_smpl.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path.string() << " is absent";
  const TriangleMesh t = triangles_from_polygons(read_polygons(path.string()));
  const double diag = (t.positions.colwise().maxCoeff() - t.positions.colwise().minCoeff()).norm();
  ConvertOptions o;
  o.slices = 150;
  o.report_distance = false;
  // The earlier tip finder: one pole per main limb (the default one also
  // gives the thumbs theirs), and a PAM whose vertices all have distinct
  // float positions, which the glb round trip below matches them by (the
  // default finder's PAM of the man, at smallest_protrusion 0.05, has 4
  // coincident pairs).
  AutoConstraintOptions limbs;
  limbs.finder = TipFinder::SingleExtremity;
  const Mesh m =
      convert_to_pam(t, harmonic_field(t, automatic_constraints(find_protrusions(t, analyse_triangles(t), limbs))), o)
          .pam;
  const JointHierarchy S = joint_hierarchy(m, skeleton_centre_vertex(m));
  const AnimationSkeleton A = animation_skeleton(S);
  const SkinWeights w = skin_weights(m, S, A);
  // Head, hands and feet of the model (T pose, y up), read off the mesh.
  const std::vector<Eigen::Vector3d> tips = {
      {0.026, 1.788, 0.008}, {-0.918, 1.441, -0.060}, {0.920, 1.440, -0.061}, {-0.077, 0.001, 0.176}, {0.068, 0.005, 0.175}};
  const std::vector<std::uint32_t> kids = child_counts(A);
  std::vector<int> leaf_at_tip(tips.size(), -1);
  for (std::size_t j = 0; j < kids.size(); ++j) {
    if (kids[j] != 0) continue;
    const OpenMesh::Vec3d p = S.position[A.joint_node[j]];
    std::size_t best = 0;
    for (std::size_t i = 1; i < tips.size(); ++i)
      if ((tips[i] - Eigen::Vector3d(p[0], p[1], p[2])).norm() < (tips[best] - Eigen::Vector3d(p[0], p[1], p[2])).norm())
        best = i;
    EXPECT_LT((tips[best] - Eigen::Vector3d(p[0], p[1], p[2])).norm(), 0.05 * diag) << "leaf joint " << j;
    EXPECT_EQ(leaf_at_tip[best], -1) << "two leaves at tip " << best;
    leaf_at_tip[best] = int(j);
  }
  for (std::size_t i = 0; i < tips.size(); ++i) EXPECT_GE(leaf_at_tip[i], 0) << "no chain ends at tip " << i;
  // Each limb's chain runs from its leaf up to a branching joint without
  // passing another branch: one chain per limb.
  for (int leaf : leaf_at_tip) {
    if (leaf < 0) continue;
    std::size_t joints = 0;
    for (std::int32_t j = leaf; j >= 0 && kids[std::size_t(j)] <= 1; j = A.parent[std::size_t(j)]) ++joints;
    EXPECT_GE(joints, 2u) << "a limb of at least two joints";
  }
  for (std::size_t v = 0; v < m.n_vertices(); ++v) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) sum += w.weights[v][std::size_t(k)];
    ASSERT_NEAR(sum, 1, 1e-6);
  }
  expect_gltf_round_trip(m, S, A, w);
  // An elbow bend of the arm at x < 0 moves only that arm. With the paper's
  // 164° the straight arm of the T pose keeps no joint between the shoulder
  // and the wrist, so the joint nearest the arm's middle is the wrist's; at
  // 179° the arm keeps its bent nodes and that joint is a real elbow.
  for (const double angle : {164.0, 179.0}) {
    SCOPED_TRACE("straight angle " + std::to_string(angle));
    const AnimationSkeleton B = animation_skeleton(S, angle);
    const SkinWeights wb = skin_weights(m, S, B);
    const std::vector<std::uint32_t> bk = child_counts(B);
    auto at = [&](std::size_t joint) {
      const OpenMesh::Vec3d p = S.position[B.joint_node[joint]];
      return Eigen::Vector3d(p[0], p[1], p[2]);
    };
    const Eigen::Vector3d hand = tips[1];
    std::size_t leaf = 0;
    for (std::size_t k = 0; k < bk.size(); ++k)
      if (bk[k] == 0 && (bk[leaf] != 0 || (at(k) - hand).norm() < (at(leaf) - hand).norm())) leaf = k;
    std::vector<std::size_t> chain;
    std::int32_t j = std::int32_t(leaf);
    for (; j >= 0 && bk[std::size_t(j)] <= 1; j = B.parent[std::size_t(j)]) chain.push_back(std::size_t(j));
    ASSERT_GE(j, 0);
    const Eigen::Vector3d shoulder = at(std::size_t(j)), middle = 0.5 * (hand + shoulder);
    std::size_t elbow = chain.front();
    for (std::size_t c : chain)
      if ((at(c) - middle).norm() < (at(elbow) - middle).norm()) elbow = c;
    const double arm = (hand - shoulder).norm();
    if (angle > 170) {
      EXPECT_GT((at(elbow) - hand).norm(), arm / 3) << "an elbow in the middle third of the arm";
      EXPECT_LT((at(elbow) - hand).norm(), 2 * arm / 3) << "an elbow in the middle third of the arm";
    }
    std::vector<Eigen::Quaterniond> rotations(B.joint_node.size(), Eigen::Quaterniond::Identity());
    rotations[elbow] = Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ());
    const std::vector<double> posed = pose_vertices(m, wb, joint_transforms(S, B, rotations));
    double largest = 0;
    for (std::size_t v = 0; v < m.n_vertices(); ++v) {
      const Eigen::Vector3d rest(m.point(VH(int(v)))[0], m.point(VH(int(v)))[1], m.point(VH(int(v)))[2]);
      const double d = (Eigen::Vector3d(posed[3 * v], posed[3 * v + 1], posed[3 * v + 2]) - rest).norm();
      largest = std::max(largest, d);
      if (d > 1e-6) {
        EXPECT_LT((rest - hand).norm(), arm + 0.02 * diag) << "vertex " << v << " away from the arm moved by " << d;
      }
    }
    EXPECT_GT(largest, 0.01 * diag);
  }
#endif
}

}  // namespace
}  // namespace pam
