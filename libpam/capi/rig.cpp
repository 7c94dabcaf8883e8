// libpam/capi — the rig of §5: animation skeleton, skin weights and posing
// (pam.h "Rig"). pam::Rig (libpam/rig/rig.h) does the work.
#include "capi/boundary.h"

using namespace pam::capi;

extern "C" {

void pam_rig_options_init(pam_rig_options* o) {
  if (!o) return;
  const pam::RigOptions d;
  *o = pam_rig_options{sizeof(pam_rig_options), d.root_vertex, d.straight_angle_degrees,
                       d.branch_collapses};
}

pam_status pam_rig_create(pam_rig** out, const pam_mesh* mesh, const pam_rig_options* options) {
  return guarded("pam_rig_create", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    const pam::Mesh& m = PAM_NEED_MESH().mesh;
    const pam_rig_options o = read_options(options);
    static_assert(PAM_RIG_ROOT_CENTRE == pam::kRigCentreRoot);
    const pam::RigOptions ro{o.root_vertex, o.straight_angle_degrees, o.branch_collapses};
    pam::check_rig_options(m, ro);  // first, so a bad option is named even on an invalid mesh
    require_valid_pam(m, "a rig");
    auto rig = std::make_unique<pam_rig>(pam_rig{pam::make_rig(m, ro)});
    *out = rig.release();
    return PAM_OK;
  });
}

void pam_rig_destroy(pam_rig* rig) { delete rig; }

#define PAM_NEED_RIG() ::pam::capi::need(rig, "rig").rig

pam_status pam_rig_get_counts(size_t* out_joint_count, size_t* out_vertex_count,
                              const pam_rig* rig) {
  return guarded("pam_rig_get_counts", [&]() -> pam_status {
    const pam::Rig& r = PAM_NEED_RIG();
    if (out_joint_count) *out_joint_count = r.joint_count();
    if (out_vertex_count) *out_vertex_count = r.vertex_count();
    return PAM_OK;
  });
}

pam_status pam_rig_get_joints(double* out_positions, int32_t* out_parents, uint32_t* out_nodes,
                              size_t capacity, size_t* out_count, const pam_rig* rig) {
  return guarded("pam_rig_get_joints", [&]() -> pam_status {
    const pam::Rig& r = PAM_NEED_RIG();
    const pam::AnimationSkeleton& A = r.skeleton;
    const std::size_t nj = r.joint_count();
    set_count(out_count, nj);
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
                               size_t* out_count, const pam_rig* rig) {
  return guarded("pam_rig_get_weights", [&]() -> pam_status {
    const pam::SkinWeights& w = PAM_NEED_RIG().weights;
    const std::size_t nv = w.joints.size();
    set_count(out_count, nv);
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

pam_status pam_rig_pose(double* out_positions, size_t capacity, size_t* out_count,
                        const pam_rig* rig, const double* rotations, size_t joint_count) {
  return guarded("pam_rig_pose", [&]() -> pam_status {
    const pam::Rig& r = PAM_NEED_RIG();
    const std::size_t nj = r.joint_count(), nv = r.vertex_count();
    set_count(out_count, nv);
    if (!check_buffers({{out_positions, capacity, nv, "positions"}})) return PAM_OK;  // a query
    PAM_REQUIRE(rotations, "rotations is NULL");
    PAM_REQUIRE(joint_count == nj, "joint_count is " + std::to_string(joint_count) +
                                       ", the rig has " + std::to_string(nj) + " joints");
    // The quaternions as C passes them (w, x, y, z): finite and not zero.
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
      PAM_REQUIRE(scale > 0,
                  "the rotation of joint " + std::to_string(j) + " is the zero quaternion");
      // Scaled first so that normalising neither underflows nor overflows.
      q[j] = Eigen::Quaterniond(rj[0] / scale, rj[1] / scale, rj[2] / scale, rj[3] / scale);
    }
    const std::vector<double> posed = pam::pose_rig(r, q);
    std::copy(posed.begin(), posed.end(), out_positions);
    return PAM_OK;
  });
}

}  // extern "C"
