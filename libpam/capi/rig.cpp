// libpam/capi — the rig of §5: animation skeleton, skin weights and posing
// (pam.h "Rig").
#include "capi/boundary.h"

#include "rig/pose_skin.h"

using namespace pam::capi;

extern "C" {

void pam_rig_options_init(pam_rig_options* o) {
  if (!o) return;
  *o = pam_rig_options{sizeof(pam_rig_options), PAM_RIG_ROOT_CENTRE, 164.0, 2};
}

pam_status pam_rig_create(pam_rig** out, const pam_mesh* mesh, const pam_rig_options* options) {
  return guarded("pam_rig_create", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    const pam_rig_options o = read_options(options);
    PAM_REQUIRE(std::isfinite(o.straight_angle_degrees) && o.straight_angle_degrees > 0 &&
                    o.straight_angle_degrees <= 180,
                "straight_angle_degrees must be in (0, 180], got " +
                    std::to_string(o.straight_angle_degrees));
    if (o.root_vertex != PAM_RIG_ROOT_CENTRE && o.root_vertex >= m.n_vertices())
      raise(PAM_ERR_OUT_OF_RANGE, "root_vertex " + std::to_string(o.root_vertex) +
                                      " out of range (" + std::to_string(m.n_vertices()) +
                                      " vertices; PAM_RIG_ROOT_CENTRE for the skeleton's centre)");
    require_valid_pam(m, "a rig");
    auto rig = std::make_unique<pam_rig>();
    const std::uint32_t root =
        o.root_vertex == PAM_RIG_ROOT_CENTRE ? pam::skeleton_centre_vertex(m) : o.root_vertex;
    rig->hierarchy = pam::joint_hierarchy(m, root);
    rig->skeleton =
        pam::animation_skeleton(rig->hierarchy, o.straight_angle_degrees, o.branch_collapses);
    rig->weights = pam::skin_weights(m, rig->hierarchy, rig->skeleton);
    rig->rest = pam::flat_positions(m);
    *out = rig.release();
    return PAM_OK;
  });
}

void pam_rig_destroy(pam_rig* rig) { delete rig; }

#define PAM_NEED_RIG() ::pam::capi::need(rig, "rig")

pam_status pam_rig_get_counts(uint32_t* out_joint_count, uint32_t* out_vertex_count,
                              const pam_rig* rig) {
  return guarded("pam_rig_get_counts", [&]() -> pam_status {
    const pam_rig& r = PAM_NEED_RIG();
    if (out_joint_count) *out_joint_count = std::uint32_t(r.skeleton.joint_node.size());
    if (out_vertex_count) *out_vertex_count = std::uint32_t(r.weights.joints.size());
    return PAM_OK;
  });
}

pam_status pam_rig_get_joints(double* out_positions, int32_t* out_parents, uint32_t* out_nodes,
                              size_t capacity, const pam_rig* rig) {
  return guarded("pam_rig_get_joints", [&]() -> pam_status {
    const pam_rig& r = PAM_NEED_RIG();
    const pam::AnimationSkeleton& A = r.skeleton;
    const std::size_t nj = A.joint_node.size();
    check_buffers({{out_positions, capacity, nj, "positions"},
                   {out_parents, capacity, nj, "parents"},
                   {out_nodes, capacity, nj, "nodes"}});
    for (std::size_t j = 0; j < nj; ++j) {
      if (out_positions)
        for (int c = 0; c < 3; ++c)
          out_positions[3 * j + std::size_t(c)] = r.hierarchy.position[A.joint_node[j]][c];
      if (out_parents) out_parents[j] = A.parent[j];
      if (out_nodes) out_nodes[j] = A.joint_node[j];
    }
    return PAM_OK;
  });
}

pam_status pam_rig_get_weights(uint32_t* out_joints, double* out_weights, size_t capacity,
                               const pam_rig* rig) {
  return guarded("pam_rig_get_weights", [&]() -> pam_status {
    const pam::SkinWeights& w = PAM_NEED_RIG().weights;
    const std::size_t nv = w.joints.size();
    check_buffers(
        {{out_joints, capacity, nv, "joints"}, {out_weights, capacity, nv, "weights"}});
    for (std::size_t v = 0; v < nv; ++v)
      for (std::size_t k = 0; k < 4; ++k) {
        if (out_joints) out_joints[4 * v + k] = w.joints[v][k];
        if (out_weights) out_weights[4 * v + k] = w.weights[v][k];
      }
    return PAM_OK;
  });
}

pam_status pam_rig_pose(double* out_positions, size_t capacity, const pam_rig* rig,
                        const double* rotations, size_t joint_count) {
  return guarded("pam_rig_pose", [&]() -> pam_status {
    PAM_REQUIRE(out_positions, "out_positions is NULL");
    const pam_rig& r = PAM_NEED_RIG();
    PAM_REQUIRE(rotations, "rotations is NULL");
    const std::size_t nj = r.skeleton.joint_node.size(), nv = r.weights.joints.size();
    PAM_REQUIRE(joint_count == nj, "joint_count is " + std::to_string(joint_count) +
                                       ", the rig has " + std::to_string(nj) + " joints");
    check_buffers({{out_positions, capacity, nv, "positions"}});
    std::vector<Eigen::Quaterniond> q(nj);
    for (std::size_t j = 0; j < nj; ++j) {
      const double* rj = rotations + 4 * j;
      double scale = 0;
      for (std::size_t c = 0; c < 4; ++c) {
        if (!std::isfinite(rj[c]))
          raise(PAM_ERR_NON_FINITE, "rotations[" + std::to_string(4 * j + c) + "] (joint " +
                                        std::to_string(j) + ") is not finite");
        scale = std::max(scale, std::abs(rj[c]));
      }
      PAM_REQUIRE(scale > 0, "the rotation of joint " + std::to_string(j) + " is the zero quaternion");
      // Scaled first so that the norm neither underflows nor overflows.
      q[j] = Eigen::Quaterniond(rj[0] / scale, rj[1] / scale, rj[2] / scale, rj[3] / scale)
                 .normalized();
    }
    const std::vector<Eigen::Isometry3d> T = pam::joint_transforms(r.hierarchy, r.skeleton, q);
    const pam::SkinWeights& w = r.weights;
    // pose_vertices' blend, over the rest positions the rig keeps.
    for (std::size_t v = 0; v < nv; ++v) {
      const Eigen::Vector3d x(r.rest[3 * v], r.rest[3 * v + 1], r.rest[3 * v + 2]);
      Eigen::Vector3d y = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < 4; ++k)
        if (w.weights[v][k] > 0) y += w.weights[v][k] * (T[w.joints[v][k]] * x);
      for (int c = 0; c < 3; ++c) out_positions[3 * v + std::size_t(c)] = y[c];
    }
    return PAM_OK;
  });
}

}  // extern "C"
