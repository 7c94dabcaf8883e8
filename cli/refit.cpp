// pamesh refit — move a PAM onto a closed mesh (§5, Figure 9): projection
// and tangential relaxation, then a least-squares fit along the normals.
#include "commands.h"
#include "common.h"
#include "files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace pamesh::cli {

namespace {

class Refit final : public Command {
 public:
  Refit() { pam_refit_options_init(&options_); }

  CommandSpec spec() override {
    pam_refit_options& o = options_;
    return {
        .name = "refit",
        .summary = "move a PAM onto a closed mesh (§5, Figure 9)",
        .positionals = {{.name = "FILE"},
                        {.name = "SOURCE"},
                        {.name = "OUTPUT", .extensions = {".obj", ".ply", ".off"}, .output = true}},
        .description =
            "Read a PAM and move it onto SOURCE, a closed mesh (OBJ, PLY or OFF; e.g. the "
            "triangle mesh it was converted from; polygons are split into triangles) (§5, "
            "Figure 9): every free vertex is projected onto it and relaxed along it, then a "
            "least-squares fit pulls the faces onto it. Positions only change; OUTPUT is OBJ, PLY "
            "or OFF. Prints how many vertices moved and how far.",
        .options = {
            count({.name = "--iterations",
                   .metavar = "N",
                   .help = "relaxation iterations",
                   .noun = "iteration count",
                   .min = 0,
                   .max = 10000},
                  o.iterations),
            real({.name = "--step",
                  .metavar = "S",
                  .help = "fraction of the way to the neighbours' mean per iteration",
                  .noun = "step",
                  .min = 0,
                  .max = 1,
                  .min_open = true},
                 o.step),
            count({.name = "--fit-rounds",
                   .metavar = "N",
                   .help = "least-squares fit rounds; 0: the vertices end on SOURCE, the "
                           "paper's refit",
                   .noun = "round count",
                   .min = 0,
                   .max = 10000},
                  o.fit_rounds),
            flag({.name = "--move-poles", .help = "move and project the poles too"}, o.keep_poles,
                 0),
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
    const std::string& source = a.positional[1];
    const std::string& output = a.positional[2];
    MeshPtr mesh = load_pam("refit", file);
    if (!mesh) return kExitFailure;
    TriangleArrays t;
    if (!read_triangle_mesh("refit", source, t)) return kExitFailure;
    std::vector<double> before, after;
    if (!read_positions(mesh.get(), before)) return kExitFailure;
    const pam_status st = pam_mesh_refit(mesh.get(), t.positions.data(), t.vertex_count(),
                                         t.triangles.data(), t.triangle_count(), &options_);
    if (st != PAM_OK) {
      print_error("cannot refit " + file + " to " + source, st);
      return kExitFailure;
    }
    if (!read_positions(mesh.get(), after) || !write_outputs(mesh.get(), output, "", gltf_))
      return kExitFailure;
    // No call measures the distance to the source, so report how far the
    // vertices went, against the source's size.
    std::size_t moved = 0;
    double largest = 0, sum_squares = 0;
    for (std::size_t v = 0; 3 * v < before.size(); ++v) {
      double d2 = 0;
      for (std::size_t c = 0; c < 3; ++c) {
        const double d = after[3 * v + c] - before[3 * v + c];
        d2 += d * d;
      }
      if (d2 > 0) ++moved;
      largest = std::max(largest, std::sqrt(d2));
      sum_squares += d2;
    }
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (std::size_t i = 0; i < t.positions.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], t.positions[i]);
      hi[i % 3] = std::max(hi[i % 3], t.positions[i]);
    }
    const double diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    const std::size_t vertices = before.size() / 3;
    auto percent = [&](double d) { return diagonal > 0 ? 100 * d / diagonal : 0.0; };
    std::printf("refitted %s to %s (%zu vertices, %zu triangles)\n", file.c_str(), source.c_str(),
                t.vertex_count(), t.triangle_count());
    std::printf("iterations: %u\nstep: %s\nfit rounds: %u\npoles: %s\n", options_.iterations,
                format_number(options_.step).c_str(), options_.fit_rounds,
                options_.keep_poles ? "kept" : "moved");
    std::printf("vertices moved: %zu of %zu\n", moved, vertices);
    std::printf("largest move: %.3f %% of the source's bounding-box diagonal (%.6g)\n",
                percent(largest), largest);
    std::printf("RMS move: %.3f %% of the source's bounding-box diagonal\n",
                percent(vertices ? std::sqrt(sum_squares / double(vertices)) : 0.0));
    std::printf("wrote %s\n", output.c_str());
    if (!gltf_.empty()) std::printf("wrote glTF to %s\n", gltf_.c_str());
    return kExitOk;
  }

 private:
  pam_refit_options options_{};
  std::string gltf_;
};

}  // namespace

std::unique_ptr<Command> make_refit_command() {
  return std::make_unique<Refit>();
}

}  // namespace pamesh::cli
