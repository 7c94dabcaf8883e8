// pamesh simplify — contract annular regions and co-regions of a PAM (§5,
// Figure 9 bottom), never a polar region.
#include "commands.h"
#include "common.h"
#include "files.h"
#include "reports.h"

#include <cstdio>
#include <string>

namespace pamesh::cli {

namespace {

class Simplify final : public Command {
 public:
  Simplify() { pam_simplify_options_init(&options_); }

  CommandSpec spec() override {
    pam_simplify_options& o = options_;
    return {
        .name = "simplify",
        .summary = "contract regions and co-regions of a PAM (§5, Figure 9)",
        .positionals = {{.name = "FILE"},
                        {.name = "OUTPUT", .extensions = {".obj", ".ply", ".off"}, .output = true}},
        .description =
            "Read a PAM and contract annular regions and co-regions (§5, Figure 9), shortest "
            "first, never a polar region (no branch vanishes); without --faces or --removals, as "
            "far as the PAM allows. Prints the face counts before and after and the contractions "
            "done.",
        .options = {
            count({.name = "--faces",
                   .metavar = "N",
                   .help = "stop at or below N faces",
                   .noun = "face count",
                   .min = 1,
                   .special = "no face target",
                   .special_value = 0,
                   .group = "target"},
                  o.target_faces),
            count({.name = "--removals",
                   .metavar = "N",
                   .help = "stop after N contractions",
                   .noun = "number of contractions",
                   .min = 1,
                   .special = "no limit",
                   .special_value = double(UINT32_MAX),
                   .group = "target"},
                  o.max_removals),
            flag({.name = "--no-regions", .help = "do not contract regions, only co-regions"},
                 o.regions, 0),
            flag({.name = "--no-coregions", .help = "do not contract co-regions, only regions"},
                 o.coregions, 0),
            path({.name = "--gltf",
                  .metavar = "FILE",
                  .help = "also export glTF 2.0 (.glb binary or .gltf text)",
                  .extensions = {".glb", ".gltf"},
                  .output = true},
                 gltf_),
        }};
  }

  std::string check(const Arguments& a) override {
    faces_given_ = a.has("--faces");
    removals_given_ = a.has("--removals");
    if (!options_.regions && !options_.coregions)
      return "--no-regions and --no-coregions together leave nothing to contract";
    return "";
  }

  int run(const Arguments& a) override {
    const std::string& file = a.positional[0];
    const std::string& output = a.positional[1];
    MeshPtr mesh = load_pam("simplify", file);
    Shape before, after;
    if (!mesh || !read_shape(mesh.get(), before)) return kExitFailure;
    std::uint32_t removed = 0;
    const pam_status st = pam_mesh_simplify(&removed, mesh.get(), &options_);
    if (st != PAM_OK) {
      print_error("cannot simplify " + file, st);
      return kExitFailure;
    }
    if (!read_shape(mesh.get(), after) || !write_outputs(mesh.get(), output, "", gltf_))
      return kExitFailure;
    const char* what = options_.regions && options_.coregions ? "regions and co-regions"
                       : options_.regions                     ? "regions only"
                                                              : "co-regions only";
    if (faces_given_)
      std::printf("simplified %s (target: at most %u faces; %s)\n", file.c_str(),
                  options_.target_faces, what);
    else if (removals_given_)
      std::printf("simplified %s (at most %u contractions; %s)\n", file.c_str(),
                  options_.max_removals, what);
    else
      std::printf("simplified %s (as far as it goes; %s)\n", file.c_str(), what);
    print_change("vertices", before.counts.vertices, after.counts.vertices);
    print_change("faces", before.counts.faces, after.counts.faces);
    std::printf("contractions: %u\n", removed);
    print_skeleton_change(before, after);
    if (faces_given_ && after.counts.faces > options_.target_faces)
      std::printf(
          "note: %zu faces remain above the target of %u: no other contraction keeps a valid "
          "PAM (polar regions are never contracted)\n",
          after.counts.faces, options_.target_faces);
    std::printf("wrote %s\n", output.c_str());
    if (!gltf_.empty()) std::printf("wrote glTF to %s\n", gltf_.c_str());
    return kExitOk;
  }

 private:
  pam_simplify_options options_{};
  bool faces_given_ = false, removals_given_ = false;
  std::string gltf_;
};

}  // namespace

std::unique_ptr<Command> make_simplify_command() {
  return std::make_unique<Simplify>();
}

}  // namespace pamesh::cli
