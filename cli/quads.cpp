// pamesh quads — a PAM for tools that dislike poles (§5 "Pole
// Quadrangulation", Figure 10): pole fans rebuilt from quads, then
// Catmull-Clark subdivision.
#include "commands.h"
#include "common.h"
#include "files.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace pamesh::cli {

namespace {

class Quads final : public Command {
 public:
  Quads() { pam_quad_options_init(&options_); }

  CommandSpec spec() override {
    pam_quad_options& o = options_;
    return {
        .name = "quads",
        .summary = "write a PAM with its pole fans made of quads (§5, Figure 10)",
        .positionals = {{.name = "FILE"},
                        {.name = "OUTPUT", .extensions = {".obj", ".ply", ".off"}, .output = true}},
        .description =
            "Read a PAM and write it for tools that dislike poles (§5, Figure 10): pole fans "
            "rebuilt from quads, then Catmull-Clark subdivision; OUTPUT is OBJ, PLY or OFF by "
            "extension. Prints the face counts.",
        .options = {
            count({.name = "--levels",
                   .metavar = "N",
                   .help = "Catmull-Clark levels; from 1 on, no triangle is left",
                   .noun = "level count",
                   .min = 0,
                   .max = 4},
                  o.catmull_clark_levels),
            flag({.name = "--limit",
                  .help = "put the vertices on the limit surface; needs --levels 1 or more"},
                 o.limit_positions, 1),
        }};
  }

  std::string check(const Arguments&) override {
    if (options_.limit_positions && options_.catmull_clark_levels == 0)
      return "--limit needs --levels 1 or more";
    return "";
  }

  int run(const Arguments& a) override {
    const std::string& file = a.positional[0];
    const std::string& output = a.positional[1];
    MeshPtr mesh = load_pam("quads", file);
    if (!mesh) return kExitFailure;
    // The quad mesh is computed once; its counts and sizes are read from it.
    std::size_t nv = 0, nf = 0, ni = 0;
    pam_quad_mesh* quads = nullptr;
    pam_status st = pam_quad_mesh_create(&quads, mesh.get(), &options_);
    const std::unique_ptr<pam_quad_mesh, decltype(&pam_quad_mesh_destroy)> owner(
        quads, &pam_quad_mesh_destroy);
    if (st == PAM_OK) st = pam_quad_mesh_get_counts(&nv, &nf, &ni, quads);
    std::vector<std::uint32_t> sizes(nf);
    if (st == PAM_OK) st = pam_quad_mesh_get_faces(sizes.data(), nf, nullptr, 0, &nf, &ni, quads);
    if (st != PAM_OK) {
      print_error("cannot quadrangulate " + file, st);
      return kExitFailure;
    }
    if ((st = pam_quad_mesh_save(quads, output.c_str())) != PAM_OK) {
      print_error("cannot write " + output, st);
      return kExitFailure;
    }
    std::size_t by_size[2] = {0, 0};  // triangles, quads
    for (const std::uint32_t n : sizes)
      if (n == 3 || n == 4) ++by_size[n - 3];
    const std::uint32_t levels = options_.catmull_clark_levels;
    std::printf("quads of %s (%u Catmull-Clark level%s%s)\n", file.c_str(), levels,
                levels == 1 ? "" : "s", options_.limit_positions ? ", limit positions" : "");
    std::printf("vertices: %zu\nfaces: %zu\nquads: %zu\ntriangles: %zu\n", nv, nf, by_size[1],
                by_size[0]);
    std::printf("wrote %s\n", output.c_str());
    return kExitOk;
  }

 private:
  pam_quad_options options_{};
};

}  // namespace

std::unique_ptr<Command> make_quads_command() {
  return std::make_unique<Quads>();
}

}  // namespace pamesh::cli
