// libpam/rig — the rig of §5 as one value (see rig.h).
#include "rig/rig.h"

#include "mesh/errors.h"
#include "rig/pose_skin.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pam {

void check_rig_options(const Mesh& pam, const RigOptions& o) {
  if (!(std::isfinite(o.straight_angle_degrees) && o.straight_angle_degrees > 0 &&
        o.straight_angle_degrees <= 180))
    throw std::invalid_argument("straight_angle_degrees must be in (0, 180], got " +
                                std::to_string(o.straight_angle_degrees));
  if (o.root_vertex != kRigCentreRoot && o.root_vertex >= pam.n_vertices())
    throw OutOfRangeError("root_vertex " + std::to_string(o.root_vertex) + " out of range (" +
                          std::to_string(pam.n_vertices()) +
                          " vertices; the centre root for the skeleton's centre)");
}

Rig make_rig(const Mesh& pam, const RigOptions& o) {
  check_rig_options(pam, o);
  Rig rig;
  const std::uint32_t root =
      o.root_vertex == kRigCentreRoot ? skeleton_centre_vertex(pam) : o.root_vertex;
  rig.hierarchy = joint_hierarchy(pam, root);
  rig.skeleton = animation_skeleton(rig.hierarchy, o.straight_angle_degrees, o.branch_collapses);
  rig.weights = skin_weights(pam, rig.hierarchy, rig.skeleton);
  rig.rest = flat_positions(pam);
  return rig;
}

std::vector<double> pose_rig(const Rig& rig, const std::vector<Eigen::Quaterniond>& rotations) {
  return pose_positions(rig.rest, rig.weights,
                        joint_transforms(rig.hierarchy, rig.skeleton, rotations));
}

}  // namespace pam
