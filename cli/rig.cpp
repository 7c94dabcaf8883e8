// pamesh rig — the animation skeleton and skin weights of a PAM (§5),
// written with the mesh as a skinned glTF 2.0 file.
#include "commands.h"
#include "common.h"
#include "files.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace pamesh::cli {

namespace {

class Rig final : public Command {
 public:
  Rig() {
    pam_rig_options_init(&options_);
    pam_gltf_options_init(&gltf_);
  }

  CommandSpec spec() override {
    pam_rig_options& o = options_;
    return {.name = "rig",
            .summary = "build the rig of a PAM (§5) and write it as a skinned glTF",
            .positionals = {{.name = "FILE"},
                            {.name = "OUTPUT", .extensions = {".glb", ".gltf"}, .output = true}},
            .description =
                "Read a PAM (OBJ, PLY or OFF), build its animation skeleton and skin weights (§5) "
                "and write them with the mesh as a skinned glTF 2.0 file (OUTPUT .glb binary or "
                ".gltf text); print the joint and leaf counts.",
            .options = {
                // PAM_RIG_ROOT_CENTRE (UINT32_MAX) is the library's sentinel,
                // not a vertex, so the range stops below it.
                count({.name = "--root",
                       .metavar = "V",
                       .help = "root the joint hierarchy at vertex V's skeleton node",
                       .noun = "vertex id",
                       .max = double(PAM_RIG_ROOT_CENTRE) - 1,
                       .special = "the skeleton's centre",
                       .special_value = double(PAM_RIG_ROOT_CENTRE)},
                      o.root_vertex),
                real({.name = "--angle",
                      .metavar = "DEG",
                      .help = "collapse joints straighter than DEG",
                      .noun = "angle",
                      .min = 0,
                      .max = 180,
                      .min_open = true,
                      .unit = "degrees"},
                     o.straight_angle_degrees),
                count({.name = "--collapses",
                       .metavar = "N",
                       .help = "move branching joints up to N nodes towards the root",
                       .noun = "non-negative integer"},
                      o.branch_collapses),
                flag({.name = "--animation",
                      .help = "add a sample animation that bends one joint by 40 degrees and back"},
                     gltf_.sample_animation, 1),
            }};
  }

  int run(const Arguments& a) override {
    const std::string& file = a.positional[0];
    const std::string& output = a.positional[1];
    MeshPtr mesh = load_pam("rig", file);
    if (!mesh) return kExitFailure;
    pam_rig* raw = nullptr;
    pam_status st = pam_rig_create(&raw, mesh.get(), &options_);
    RigPtr rig(raw);
    if (st != PAM_OK) {
      print_error("cannot build the rig of " + file, st);
      return kExitFailure;
    }
    std::size_t joints = 0, vertices = 0;
    if ((st = pam_rig_get_counts(&joints, &vertices, rig.get())) != PAM_OK) {
      print_error("cannot read the rig's counts", st);
      return kExitFailure;
    }
    std::vector<std::int32_t> parents(joints);
    std::vector<double> positions(3 * joints);
    std::size_t filled = 0;
    if ((st = pam_rig_get_joints(positions.data(), parents.data(), nullptr, joints, &filled,
                                 rig.get())) != PAM_OK) {
      print_error("cannot read the rig's joints", st);
      return kExitFailure;
    }
    std::vector<std::uint32_t> children(joints, 0);
    for (const std::int32_t p : parents)
      if (p >= 0) ++children[std::size_t(p)];
    const std::size_t leaves = std::size_t(std::count(children.begin(), children.end(), 0u));
    pam_gltf_options gltf = gltf_;
    gltf.rig = rig.get();
    if ((st = pam_mesh_export_gltf(mesh.get(), output.c_str(), &gltf)) != PAM_OK) {
      print_error("cannot write " + output, st);
      return kExitFailure;
    }
    std::printf("rig of %s (%zu vertices)\n", file.c_str(), vertices);
    std::printf("joints: %zu\nleaves: %zu\n", joints, leaves);
    if (joints > 0)
      std::printf("root joint at (%.6g, %.6g, %.6g)\n", positions[0], positions[1], positions[2]);
    std::printf("wrote the skinned glTF to %s\n", output.c_str());
    return kExitOk;
  }

 private:
  pam_rig_options options_{};
  pam_gltf_options gltf_{};
};

}  // namespace

std::unique_ptr<Command> make_rig_command() {
  return std::make_unique<Rig>();
}

}  // namespace pamesh::cli
