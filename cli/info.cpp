// pamesh info — read a mesh file, check that it is a Polar-Annular Mesh
// (Definition 1) and print its counts and the structure of §3.
#include "commands.h"
#include "common.h"
#include "reports.h"

#include <cinttypes>
#include <cstdio>
#include <string>

namespace pamesh::cli {

namespace {

bool parse_vertex_id(std::string_view s, std::int64_t& out) {
  std::uint32_t v = 0;
  if (!parse_u32(s, v)) return false;
  out = v;
  return true;
}

class Info final : public Command {
 public:
  Info() { pam_label_options_init(&label_); }

  CommandSpec spec() override {
    return {
        .name = "info",
        .summary = "check that a mesh file is a PAM and describe its structure (§3)",
        .positionals = {{.name = "FILE"}},
        .description =
            "Read an OBJ, PLY or OFF file, check it is a Polar-Annular Mesh and print its counts "
            "and structure (poles, regions, co-regions, rib loops, the line skeleton). Pure-quad "
            "and pure-triangle meshes need a seed edge (two adjacent vertex ids, 0-based in file "
            "order) and its kind. Exit status 1 means the file is not a PAM (the violated rule "
            "is printed) or could not be read.",
        .options = {
            custom(
                {.name = "--seed",
                 .metavar = "A B rib|spine",
                 .help = "label the edge from vertex A to vertex B as a rib or a spine; the "
                         "rest of the labelling follows from it"},
                3,
                [this](std::span<const std::string> v) -> std::string {
                  if (!parse_vertex_id(v[0], label_.seed_vertex_a) ||
                      !parse_vertex_id(v[1], label_.seed_vertex_b))
                    return "--seed: vertex ids must be non-negative integers, not '" + v[0] +
                           "' and '" + v[1] + "'";
                  if (v[2] == "rib")
                    label_.seed_kind = PAM_EDGE_RIB;
                  else if (v[2] == "spine")
                    label_.seed_kind = PAM_EDGE_SPINE;
                  else
                    return "--seed: the kind must be 'rib' or 'spine', not '" + v[2] + "'";
                  return "";
                },
                "found from the mesh's triangles and quads"),
        }};
  }

  int run(const Arguments& a) override {
    const std::string& file = a.positional[0];
    std::printf("file: %s\n", file.c_str());
    if (a.has("--seed"))
      std::printf("seed: %" PRId64 " %" PRId64 " %s\n", label_.seed_vertex_a, label_.seed_vertex_b,
                  label_.seed_kind == PAM_EDGE_RIB ? "rib" : "spine");
    pam_mesh* raw = nullptr;
    pam_violation violation;
    pam_violation_init(&violation);
    const pam_status st = pam_mesh_create_from_file(&raw, &violation, file.c_str(), &label_);
    MeshPtr mesh(raw);
    if (st == PAM_ERR_NOT_PAM || st == PAM_ERR_INVALID_MESH) {
      print_violation(violation);
      if (st == PAM_ERR_INVALID_MESH)
        std::printf("(not a closed manifold mesh of triangles and quads)\n");
      return kExitFailure;
    }
    if (st == PAM_ERR_AMBIGUOUS_LABELLING) {
      print_error(file, st);
      std::fprintf(stderr,
                   "pamesh: the labelling is ambiguous; give a seed edge with "
                   "--seed A B rib|spine\n");
      return kExitFailure;
    }
    if (st != PAM_OK) {
      print_error(file, st);
      return kExitFailure;
    }
    return print_summary(mesh.get(), /*list_skeleton=*/false) ? kExitOk : kExitFailure;
  }

 private:
  pam_label_options label_{};
};

}  // namespace

std::unique_ptr<Command> make_info_command() {
  return std::make_unique<Info>();
}

}  // namespace pamesh::cli
