// pamesh convert — a closed triangle mesh (a file or the built-in creature)
// into a Polar-Annular Mesh by slicing a scalar field (§4), then a quality
// report.
#include "commands.h"
#include "common.h"
#include "files.h"
#include "progress.h"
#include "reports.h"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace pamesh::cli {

namespace {

// "X,Y,Z": three finite numbers, not all zero.
bool parse_axis(std::string_view s, double out[3]) {
  double v[3];
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = s.find(',');
    if ((k < 2) != (comma != std::string_view::npos)) return false;
    if (!parse_finite(s.substr(0, comma), v[k])) return false;
    s = k < 2 ? s.substr(comma + 1) : std::string_view();
  }
  if (v[0] == 0 && v[1] == 0 && v[2] == 0) return false;
  for (int k = 0; k < 3; ++k) out[k] = v[k];
  return true;
}

// "V=VALUE": a vertex id and a finite value.
bool parse_constraint(std::string_view s, std::uint32_t& vertex, double& value) {
  const std::size_t eq = s.find('=');
  if (eq == std::string_view::npos) return false;
  return parse_u32(s.substr(0, eq), vertex) && parse_finite(s.substr(eq + 1), value);
}

class Convert final : public Command {
 public:
  Convert() { pam_convert_options_init(&options_); }

  CommandSpec spec() override {
    pam_convert_options& o = options_;
    return {
        .name = "convert",
        .summary = "turn a closed triangle mesh into a Polar-Annular Mesh (§4)",
        .positionals = {{.name = "INPUT"},
                        {.name = "OUTPUT", .extensions = {".obj", ".ply", ".off"}, .output = true}},
        .description =
            "Turn a closed triangle mesh (OBJ, PLY or OFF) into a Polar-Annular Mesh by slicing a "
            "scalar field (§4) and write it as OBJ, PLY or OFF (by OUTPUT's extension), then "
            "print a quality report. INPUT may be the word 'creature' for the built-in branching "
            "example (write ./creature for a file of that name). Every output file is checked "
            "for being writable before the conversion starts. Batch: `pamesh convert INPUT... "
            "--output-dir DIR [-j N]` converts every INPUT (none may be 'creature') into "
            "DIR/<name>.obj, N at a time, printing one line per file; it exits 1 if any failed.",
        .options =
            {
                count({.name = "--legs",
                       .metavar = "N",
                       .help = "creature: number of legs",
                       .noun = "leg count"},
                      legs_),
                count({.name = "--resolution",
                       .metavar = "R",
                       .help = "creature: grid cells along its length",
                       .noun = "cell count"},
                      resolution_),
                count({.name = "--slices",
                       .metavar = "N",
                       .help = "levels over each part's range of the field",
                       .noun = "level count",
                       .min = 2},
                      o.slices),
                real({.name = "--edge",
                      .metavar = "L",
                      .help = "edge length along the level curves",
                      .noun = "length",
                      .min = 0,
                      .min_open = true,
                      .special = "square quads",
                      .special_value = 0},
                     o.target_edge),
                count({.name = "--samples",
                       .metavar = "N",
                       .help = "samples on the longest middle level curve, the paper's control",
                       .noun = "sample count",
                       .min = 1,
                       .special = "set by --edge",
                       .special_value = 0},
                      o.zero_level_samples),
                choice(
                    {.name = "--field",
                     .metavar = "KIND",
                     .help = "the scalar field: harmonic with the tips found automatically "
                             "(auto), harmonic from --constraint, or the coordinate along --axis"},
                    o.field,
                    {{"auto", PAM_FIELD_AUTOMATIC},
                     {"harmonic", PAM_FIELD_HARMONIC},
                     {"axis", PAM_FIELD_COORDINATE}}),
                custom({.name = "--constraint",
                        .metavar = "V=X",
                        .help = "harmonic: fix the field to X at vertex V (0-based in file order); "
                                "repeat, with at least two distinct values"},
                       1,
                       [this](std::span<const std::string> v) -> std::string {
                         std::uint32_t vertex = 0;
                         double value = 0;
                         if (!parse_constraint(v[0], vertex, value))
                           return "--constraint: '" + v[0] +
                                  "' is not V=VALUE (a vertex id and a finite number)";
                         constraint_vertices_.push_back(vertex);
                         constraint_values_.push_back(value);
                         return "";
                       }),
                custom({.name = "--axis",
                        .metavar = "X,Y,Z",
                        .help = "axis: the field is the coordinate along this direction"},
                       1,
                       [this](std::span<const std::string> v) -> std::string {
                         if (!parse_axis(v[0], options_.axis))
                           return "--axis: '" + v[0] +
                                  "' is not three finite numbers X,Y,Z, not all zero";
                         axis_given_ = true;
                         return "";
                       }),
                flag({.name = "--uniform-levels",
                      .help = "equal steps in the field instead of even spacing on the surface"},
                     o.surface_spacing, 0),
                flag({.name = "--no-adaptive",
                      .help = "one sample count per level instead of one per branch"},
                     o.adaptive_sampling, 0),
                flag({.name = "--no-fit",
                      .help =
                          "do not add levels where the PAM strays from the input by more than " +
                          format_number(100 * o.fit_tolerance) + " % of the bounding-box diagonal"},
                     o.fit_tolerance, 0.0),
                flag({.name = "--no-report", .help = "do not measure the distance to the input"},
                     o.report_distance, 0),
                path({.name = "--skeleton",
                      .metavar = "FILE",
                      .help = "write the line skeleton as OBJ (nodes as v, arcs as l)",
                      .output = true},
                     skeleton_),
                path({.name = "--gltf",
                      .metavar = "FILE",
                      .help = "also export glTF 2.0 (.glb binary or .gltf text)",
                      .extensions = {".glb", ".gltf"},
                      .output = true},
                     gltf_),
                choice({.name = "--progress",
                        .metavar = "MODE",
                        .help = "progress on stderr: a bar redrawn in place, one line per stage "
                                "or none; auto: the bar on a terminal, lines otherwise"},
                       progress_,
                       {{"auto", ProgressMode::Auto},
                        {"bar", ProgressMode::Bar},
                        {"lines", ProgressMode::Lines},
                        {"none", ProgressMode::None}}),
                flag({.name = "--quiet", .help = "no progress and no report, errors only"}, quiet_),
                path({.name = "--output-dir",
                      .metavar = "DIR",
                      .help = "batch: every positional argument is an INPUT, each written to "
                              "DIR/<name>.obj"},
                     output_dir_),
                count({.name = "-j",
                       .metavar = "N",
                       .help = "batch: convert N inputs at a time",
                       .noun = "worker count",
                       .max = 1024,
                       .special = "one per processor core",
                       .special_value = 0},
                      jobs_),
            },
        .batch_option = "--output-dir"};
  }

  std::string check(const Arguments& a) override {
    if (a.has("--output-dir")) return check_batch(a);
    if (a.has("-j")) return "-j applies to a batch (--output-dir DIR) only";
    creature_ = a.positional[0] == "creature";
    if (!creature_ && (a.has("--legs") || a.has("--resolution")))
      return "--legs and --resolution apply to the built-in 'creature' only";
    if (options_.field == PAM_FIELD_COORDINATE && !axis_given_)
      return "--field axis needs --axis X,Y,Z";
    if (options_.field != PAM_FIELD_COORDINATE && axis_given_)
      return "--axis applies to --field axis only";
    if (options_.field == PAM_FIELD_HARMONIC && constraint_vertices_.empty())
      return "--field harmonic needs --constraint V=VALUE (at least two values)";
    if (options_.field != PAM_FIELD_HARMONIC && !constraint_vertices_.empty())
      return "--constraint applies to --field harmonic only";
    return "";
  }

  int run(const Arguments& a) override {
    if (!output_dir_.empty()) return run_batch(a.positional);
    const std::string& input = a.positional[0];
    const std::string& output = a.positional[1];
    TriangleArrays arrays;
    if (creature_) {
      const pam_status st = make_creature(arrays, legs_, resolution_);
      // The library owns the limits; out of range is still bad usage.
      if (st == PAM_ERR_INVALID_ARGUMENT)
        return usage_error(spec(), std::string("--legs or --resolution out of range (") +
                                       pam_last_error_message() + ")");
      if (st != PAM_OK) {
        print_error("cannot build the creature", st);
        return kExitFailure;
      }
    }
    if (options_.field == PAM_FIELD_HARMONIC) {
      options_.constraint_vertices = constraint_vertices_.data();
      options_.constraint_values = constraint_values_.data();
      options_.constraint_count = constraint_vertices_.size();
    }
    ConvertProgress progress(quiet_ ? ProgressMode::None : progress_);
    progress.attach(options_);
    pam_convert_report report{};
    report.struct_size = sizeof report;
    pam_mesh* raw = nullptr;
    const pam_status st =
        creature_ ? pam_convert_run(&raw, &report, arrays.positions.data(), arrays.vertex_count(),
                                    arrays.triangles.data(), arrays.triangle_count(), &options_)
                  : pam_convert_run_file(&raw, &report, input.c_str(), &options_);
    progress.finish(st == PAM_OK);
    MeshPtr mesh(raw);
    if (st != PAM_OK) {
      print_error(creature_ ? std::string("cannot convert the built-in creature")
                            : "cannot convert " + input,
                  st);
      return kExitFailure;
    }
    if (!write_outputs(mesh.get(), output, skeleton_, gltf_)) return kExitFailure;
    if (quiet_) return kExitOk;
    std::printf("converted %s into %s\n", creature_ ? "the built-in creature" : input.c_str(),
                output.c_str());
    print_report(report, options_.report_distance != 0);
    if (!skeleton_.empty()) std::printf("wrote the skeleton to %s\n", skeleton_.c_str());
    if (!gltf_.empty()) std::printf("wrote glTF to %s\n", gltf_.c_str());
    return kExitOk;
  }

 private:
  std::string check_batch(const Arguments& a) {
    for (const char* single : {"--skeleton", "--gltf", "--legs", "--resolution"})
      if (a.has(single))
        return std::string(single) + " names one file; it cannot go with --output-dir";
    if (options_.field == PAM_FIELD_HARMONIC)
      return "--field harmonic names vertices of one mesh; it cannot go with --output-dir";
    if (options_.field == PAM_FIELD_COORDINATE && !axis_given_)
      return "--field axis needs --axis X,Y,Z";
    std::set<std::string> names;
    for (const std::string& input : a.positional) {
      if (input == "creature")
        return "the built-in 'creature' cannot be a batch input (write ./creature for a file)";
      const std::string name = std::filesystem::path(input).stem().string() + ".obj";
      if (!names.insert(name).second)
        return "two inputs would both be written to " + name + " in " + output_dir_;
    }
    return "";
  }

  // Converts every input into output_dir_/<stem>.obj with jobs_ threads
  // (each call on its own handle, so they run in parallel), one line each.
  int run_batch(const std::vector<std::string>& inputs) {
    namespace fs = std::filesystem;
    std::vector<std::string> outputs;
    for (const std::string& input : inputs)
      outputs.push_back(
          (fs::path(output_dir_) / (fs::path(input).stem().string() + ".obj")).string());
    for (const std::string& output : outputs)
      if (!check_writable("convert", output)) return kExitFailure;
    std::size_t workers = jobs_ != 0 ? jobs_ : std::max(1u, std::thread::hardware_concurrency());
    workers = std::min(workers, inputs.size());
    std::atomic<std::size_t> next{0}, done{0}, failed{0};
    std::mutex print;
    auto work = [&] {
      for (std::size_t i = next++; i < inputs.size(); i = next++) {
        pam_convert_options options = options_;  // progress stays off: lines per file
        options.progress = nullptr;
        pam_convert_report report{};
        report.struct_size = sizeof report;
        pam_mesh* raw = nullptr;
        pam_status st = pam_convert_run_file(&raw, &report, inputs[i].c_str(), &options);
        MeshPtr mesh(raw);
        if (st == PAM_OK) st = pam_mesh_save(mesh.get(), outputs[i].c_str());
        const std::lock_guard<std::mutex> lock(print);
        const std::size_t k = ++done;
        if (st != PAM_OK) {
          ++failed;
          print_error("cannot convert " + inputs[i], st);
        } else if (!quiet_) {
          std::printf("[%zu/%zu] %s -> %s: %u faces, %u poles, %.3g s\n", k, inputs.size(),
                      inputs[i].c_str(), outputs[i].c_str(), report.faces, report.poles,
                      report.field_seconds + report.convert_seconds);
          std::fflush(stdout);
        }
      }
    };
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (!quiet_)
      std::printf("converted %zu of %zu inputs into %s with %zu worker%s\n", inputs.size() - failed,
                  inputs.size(), output_dir_.c_str(), workers, workers == 1 ? "" : "s");
    return failed == 0 ? kExitOk : kExitFailure;
  }

  pam_convert_options options_{};
  std::uint32_t legs_ = kCreatureLegs, resolution_ = kCreatureResolution;
  std::vector<std::uint32_t> constraint_vertices_;
  std::vector<double> constraint_values_;
  bool axis_given_ = false, quiet_ = false, creature_ = false;
  std::string skeleton_, gltf_, output_dir_;
  std::uint32_t jobs_ = 1;
  ProgressMode progress_ = ProgressMode::Auto;
};

}  // namespace

std::unique_ptr<Command> make_convert_command() {
  return std::make_unique<Convert>();
}

}  // namespace pamesh::cli
