// pamesh demo — the §4 pipeline on the built-in creature and the Figure 4
// example meshes, each checked, summarised and written as OBJ and glTF.
#include "commands.h"
#include "common.h"
#include "files.h"
#include "reports.h"
#include "scripted_modelling.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace pamesh::cli {

namespace {

constexpr const char* kDefaultFolder = "pamesh-demo";

// §3.1 in action: open a capsule along two rib edges of its middle loop and
// attach a branch (an open capsule of 4 ribs) there, through the C ABI.
pam_status make_capsule_with_branch(pam_mesh** out) {
  pam_capsule_options o;
  pam_capsule_options_init(&o);
  o.rib_loops = 5;
  pam_mesh* body = nullptr;
  pam_status st = pam_mesh_create_capsule(&body, &o);
  if (st != PAM_OK) return st;
  MeshPtr owner(body);
  // Capsule vertex ids: 0 = south pole, loop i vertex j = 1 + i*spines + j.
  const std::uint32_t loop = 2, first = 1 + loop * o.spines;
  const std::uint32_t path[3] = {first, first + 1, first + 2};
  if ((st = pam_mesh_incise(nullptr, body, path, 3)) != PAM_OK) return st;
  // Place the branch: its base (z = 0, radius 0.5) at the middle of the cut,
  // pointing outwards along the cut's direction from the axis.
  std::size_t n = 0;
  if ((st = pam_mesh_get_positions(nullptr, 0, &n, body)) != PAM_OK) return st;
  std::vector<double> all(3 * n);
  if ((st = pam_mesh_get_positions(all.data(), n, &n, body)) != PAM_OK) return st;
  double p[3 * 3];
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t c = 0; c < 3; ++c) p[3 * k + c] = all[3 * std::size_t(path[k]) + c];
  double nx = p[3], ny = p[4];
  const double len = std::sqrt(nx * nx + ny * ny);
  nx /= len;
  ny /= len;
  pam_mesh* branch = nullptr;
  if ((st = pam_mesh_create_branch(&branch, 3, 4, 0.3, 1.5)) != PAM_OK) return st;
  MeshPtr branch_owner(branch);
  // Rotate +z onto (nx, ny, 0) about the axis (-ny, nx, 0), then translate.
  const double m[16] = {ny * ny, -nx * ny, nx, p[3], -nx * ny, nx * nx, ny, p[4],
                        -nx,     -ny,      0,  p[5], 0,        0,       0,  1};
  if ((st = pam_mesh_transform(branch, m)) != PAM_OK) return st;
  // The incision's boundary loop runs through path[2] -> path[1] on the kept side.
  if ((st = pam_mesh_attach_feature(body, path[2], path[1], branch, 0)) != PAM_OK) return st;
  *out = owner.release();
  return PAM_OK;
}

struct DemoMesh {
  std::string name;
  MeshPtr mesh;
};

// The §4 pipeline on the built-in creature with the library's default
// conversion options: writes its triangle mesh, the PAM, the line skeleton
// and a glTF to `dir` (counting them in `written`) and prints the quality
// report and the PAM's summary. False on any failure.
bool demo_creature(const std::filesystem::path& dir, std::size_t& written) {
  pam_convert_options options;
  pam_convert_options_init(&options);
  std::printf("== creature (built-in example: %u legs, resolution %u, %u slices)\n", kCreatureLegs,
              kCreatureResolution, options.slices);
  TriangleArrays t;
  pam_status st = make_creature(t, kCreatureLegs, kCreatureResolution);
  if (st != PAM_OK) {
    print_error("cannot build the creature", st);
    return false;
  }
  bool ok = true;
  const std::string input = (dir / "creature_input.obj").string();
  if (write_triangle_obj(t, input, "pamesh example creature (triangle mesh)"))
    ++written;
  else
    ok = false;

  pam_convert_report report{};
  report.struct_size = sizeof report;
  pam_mesh* raw = nullptr;
  st = pam_convert_run(&raw, &report, t.positions.data(), t.vertex_count(), t.triangles.data(),
                       t.triangle_count(), &options);
  MeshPtr mesh(raw);
  if (st != PAM_OK) {
    print_error("cannot convert the creature", st);
    return false;
  }
  print_report(report, options.report_distance != 0);
  if (!print_summary(mesh.get(), /*list_skeleton=*/false)) ok = false;
  const std::string pam_obj = (dir / "creature_pam.obj").string();
  const std::string skeleton = (dir / "creature_skeleton.obj").string();
  const std::string glb = (dir / "creature_pam.glb").string();
  if ((st = pam_mesh_save(mesh.get(), pam_obj.c_str())) == PAM_OK)
    ++written;
  else {
    print_error("cannot write " + pam_obj, st);
    ok = false;
  }
  if (write_skeleton_obj(mesh.get(), skeleton))
    ++written;
  else
    ok = false;
  if ((st = pam_mesh_export_gltf(mesh.get(), glb.c_str(), nullptr)) == PAM_OK)
    ++written;
  else {
    print_error("cannot write " + glb, st);
    ok = false;
  }
  return ok;
}

class Demo final : public Command {
 public:
  CommandSpec spec() override {
    pam_convert_options convert;
    pam_convert_options_init(&convert);
    return {
        .name = "demo",
        .summary = "convert the built-in creature and write the Figure 4 example meshes",
        .positionals = {{.name = "OUTPUT_DIR", .optional = true}},
        .description = "Convert the built-in creature (" + std::to_string(kCreatureLegs) +
                       " legs, resolution " + std::to_string(kCreatureResolution) + ", " +
                       std::to_string(convert.slices) +
                       " slices) and print its report, build the example meshes (capsule, torus "
                       "in both labellings, octahedron, three-branch junction, a capsule with an "
                       "attached branch), grow a creature from scripted touch strokes with the §6 tools (body, "
                       "mirrored legs, head, tail, a deleted horn, cloned legs) and shape it with the §6 gestures "
                       "(the tail posed and resampled, mirrored bumps, a widened belly, patting), check them, "
                       "print their "
                       "skeletons and write OBJ and glTF files to OUTPUT_DIR (default: ./" +
                       kDefaultFolder + ", created if missing).",
        .options = {}};
  }

  int run(const Arguments& a) override {
    const std::filesystem::path dir = a.positional.empty() ? kDefaultFolder : a.positional[0];
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
      std::fprintf(stderr, "pamesh: cannot create the folder '%s': %s\n", dir.string().c_str(),
                   ec ? ec.message().c_str() : "not a directory");
      return kExitFailure;
    }

    std::size_t written = 0;
    bool all_ok = demo_creature(dir, written);
    all_ok = demo_scripted_modelling(dir, written) && all_ok;
    std::vector<DemoMesh> meshes;
    auto add = [&](const char* name, pam_status st, pam_mesh* m) {
      if (st != PAM_OK) {
        print_error(std::string("cannot build ") + name, st);
        all_ok = false;
        return;
      }
      meshes.push_back({name, MeshPtr(m)});
    };
    pam_mesh* m = nullptr;
    pam_capsule_options capsule;
    pam_capsule_options_init(&capsule);
    pam_status st = pam_mesh_create_capsule(&m, &capsule);
    add("capsule", st, m);
    pam_torus_options torus;
    pam_torus_options_init(&torus);
    torus.ribs_around_tube = 1;
    st = pam_mesh_create_torus(&m, &torus);
    add("torus_tube_ribs", st, m);
    torus.ribs_around_tube = 0;
    st = pam_mesh_create_torus(&m, &torus);
    add("torus_axis_ribs", st, m);
    st = pam_mesh_create_octahedron(&m, 1.0, 2);
    add("octahedron", st, m);
    pam_junction_options junction;
    pam_junction_options_init(&junction);
    st = pam_mesh_create_junction(&m, &junction);
    add("junction", st, m);
    st = make_capsule_with_branch(&m);
    add("capsule_branch", st, m);

    bool first = true;
    for (const DemoMesh& d : meshes) {
      std::printf("\n== %s\n", d.name.c_str());
      if (!print_summary(d.mesh.get(), /*list_skeleton=*/true)) all_ok = false;
      std::vector<std::string> files = {d.name + ".obj", d.name + ".glb"};
      // One text glTF (buffer embedded as a data URI) to show both encodings.
      if (first) files.push_back(d.name + ".gltf");
      first = false;
      for (const std::string& f : files) {
        const std::string path = (dir / f).string();
        const bool obj = f.ends_with(".obj");
        const pam_status ws = obj ? pam_mesh_save(d.mesh.get(), path.c_str())
                                  : pam_mesh_export_gltf(d.mesh.get(), path.c_str(), nullptr);
        if (ws != PAM_OK) {
          print_error("cannot write " + path, ws);
          all_ok = false;
          continue;
        }
        ++written;
      }
    }
    const std::filesystem::path shown = std::filesystem::absolute(dir, ec);
    std::printf("\nwrote %zu files to %s\n", written, (ec ? dir : shown).string().c_str());
    return all_ok ? kExitOk : kExitFailure;
  }
};

}  // namespace

std::unique_ptr<Command> make_demo_command() {
  return std::make_unique<Demo>();
}

}  // namespace pamesh::cli
