// pamesh subdivide — polar subdivision of a PAM (§5): Catmull-Clark on the
// rings while every pole keeps its fan.
#include "commands.h"
#include "common.h"
#include "files.h"
#include "reports.h"

#include <cstdio>
#include <string>

namespace pamesh::cli {

namespace {

class Subdivide final : public Command {
 public:
  Subdivide() { pam_subdivide_options_init(&options_); }
  CommandSpec spec() override {
    return {
        .name = "subdivide",
        .summary = "apply polar subdivision to a PAM (§5)",
        .positionals = {{.name = "FILE"},
                        {.name = "OUTPUT", .extensions = {".obj", ".ply", ".off"}, .output = true}},
        .description =
            "Read a PAM and apply polar subdivision (§5): Catmull-Clark on the rings while every "
            "pole keeps its fan (valence doubled); about 4x the faces per level, a new rib loop "
            "inside every region, the same skeleton topology. OUTPUT is OBJ, PLY or OFF by "
            "extension. Prints the face and skeleton counts before and after.",
        .options = {
            count({.name = "--levels",
                   .metavar = "N",
                   .help = "subdivision levels",
                   .noun = "level count",
                   .min = 1,
                   .max = 6},
                  options_.levels),
            path({.name = "--gltf",
                  .metavar = "FILE",
                  .help = "also export glTF 2.0 (.glb binary or .gltf text)",
                  .extensions = {".glb", ".gltf"},
                  .output = true},
                 gltf_),
        }};
  }

  int run(const Arguments& a) override {
    const std::string& file = a.positional[0];
    const std::string& output = a.positional[1];
    MeshPtr mesh = load_pam("subdivide", file);
    Shape before, after;
    if (!mesh || !read_shape(mesh.get(), before)) return kExitFailure;
    const pam_status st = pam_mesh_subdivide_polar_with_options(mesh.get(), &options_);
    if (st != PAM_OK) {
      print_error("cannot subdivide " + file, st);
      return kExitFailure;
    }
    if (!read_shape(mesh.get(), after)) return kExitFailure;
    std::printf("subdivided %s (%u level%s of polar subdivision)\n", file.c_str(), options_.levels,
                options_.levels == 1 ? "" : "s");
    print_change("vertices", before.counts.vertices, after.counts.vertices);
    std::printf(
        "faces: %zu -> %zu (x%.2f)\n", before.counts.faces, after.counts.faces,
        before.counts.faces ? double(after.counts.faces) / double(before.counts.faces) : 0.0);
    if (!print_skeleton_change(before, after)) {
      // The library promises the subdivided skeleton: a library bug, and no
      // file is written.
      std::fprintf(stderr, "pamesh: subdivide: the skeleton's topology changed; nothing written\n");
      return kExitFailure;
    }
    std::printf("skeleton topology kept\n");
    if (!write_outputs(mesh.get(), output, "", gltf_)) return kExitFailure;
    std::printf("wrote %s\n", output.c_str());
    if (!gltf_.empty()) std::printf("wrote glTF to %s\n", gltf_.c_str());
    return kExitOk;
  }

 private:
  pam_subdivide_options options_;  // the library's defaults until parsed
  std::string gltf_;
};

}  // namespace

std::unique_ptr<Command> make_subdivide_command() {
  return std::make_unique<Subdivide>();
}

}  // namespace pamesh::cli
