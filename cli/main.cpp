// pamesh — the command-line tool. It is a plain user of the C ABI: it
// includes pam.h only and links the shared library, so it doubles as a check
// that the public API is enough to inspect and export a PAM.
//
//   pamesh info FILE [--seed A B rib|spine]   describe a mesh file
//   pamesh demo [OUTPUT_DIR]                  build, check and export the Figure 4 meshes
//   pamesh --version | help
//
// Exit status: 0 success (info: the file is a valid PAM), 1 not a PAM or any
// other failure, 2 bad usage.
#include <pam.h>

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

struct MeshDeleter {
  void operator()(pam_mesh* m) const { pam_mesh_destroy(m); }
};
using MeshPtr = std::unique_ptr<pam_mesh, MeshDeleter>;

void print_usage(std::FILE* out) {
  std::fprintf(out,
               "usage: pamesh info FILE [--seed A B rib|spine]\n"
               "       pamesh demo [OUTPUT_DIR]\n"
               "       pamesh --version\n"
               "       pamesh help\n"
               "\n"
               "  info   read an OBJ, PLY or OFF file, check it is a Polar-Annular Mesh and\n"
               "         print its counts and structure. Pure-quad and pure-triangle meshes\n"
               "         need a seed edge (two adjacent vertex ids, 0-based in file order)\n"
               "         and its kind.\n"
               "  demo   build the example meshes (capsule, torus in both labellings,\n"
               "         octahedron, three-branch junction), check them, print their\n"
               "         skeletons and write OBJ and glTF files to OUTPUT_DIR\n"
               "         (default: ./pamesh-demo).\n"
               "\n"
               "exit status: 0 ok / valid PAM, 1 not a PAM or error, 2 bad usage\n");
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "pamesh: %s\n", message.c_str());
  print_usage(stderr);
  return kExitUsage;
}

// Prints the library's reason for the last failure on this thread.
void print_error(const std::string& context, pam_status status) {
  std::fprintf(stderr, "pamesh: %s: %s [%s]\n", context.c_str(), pam_last_error_message(),
               pam_status_name(status));
}

const char* element_name(pam_element e) {
  switch (e) {
    case PAM_ELEMENT_VERTEX: return "vertex";
    case PAM_ELEMENT_EDGE: return "edge";
    case PAM_ELEMENT_FACE: return "face";
    default: return "element";
  }
}

const char* node_kind_name(std::uint8_t kind) {
  switch (kind) {
    case PAM_NODE_POLE: return "pole";
    case PAM_NODE_LOOP: return "loop";
    case PAM_NODE_JUNCTION: return "junction";
    default: return "?";
  }
}

void print_violation(const pam_violation& v) {
  std::printf("not a PAM: %s", pam_rule_name(v.rule));
  if (v.element != PAM_ELEMENT_NONE && v.ids[0] >= 0) {
    std::printf(" (%s %" PRId64, element_name(v.element), v.ids[0]);
    if (v.ids[1] >= 0) std::printf(", %" PRId64, v.ids[1]);
    std::printf(")");
  }
  std::printf(": %s\n", v.message);
}

// Query-then-fill for the ABI's array getters: `get(buffer, capacity, &count)`.
template <class T, class Get>
bool fetch(std::vector<T>& out, std::size_t items_per_element, Get get, const char* what) {
  std::size_t count = 0;
  pam_status st = get(nullptr, 0, &count);
  if (st == PAM_OK) {
    out.resize(count * items_per_element);
    st = get(out.data(), count, &count);
  }
  if (st != PAM_OK) {
    print_error(std::string("cannot read the ") + what, st);
    return false;
  }
  return true;
}

// Counts, validation and the derived structure of §3. Returns false when the
// mesh is not a valid PAM or a query failed.
bool print_summary(const pam_mesh* mesh, bool list_skeleton) {
  pam_counts c{};
  c.struct_size = sizeof c;
  pam_status st = pam_mesh_get_counts(&c, mesh);
  if (st != PAM_OK) {
    print_error("cannot read the counts", st);
    return false;
  }
  std::printf("vertices: %zu\nedges: %zu\nfaces: %zu\ntriangles: %zu\nquads: %zu\n", c.vertices,
              c.edges, c.faces, c.triangles, c.quads);

  pam_violation violation;
  pam_violation_init(&violation);
  st = pam_mesh_validate(&violation, mesh, nullptr);
  if (st == PAM_ERR_NOT_PAM) {
    print_violation(violation);
    return false;
  }
  if (st != PAM_OK) {
    print_error("validation failed", st);
    return false;
  }
  std::printf("valid PAM\n");
  std::printf("rib edges: %zu\nspine edges: %zu\n", c.rib_edges, c.spine_edges);

  std::vector<std::uint32_t> poles;
  if (!fetch(poles, 1,
             [&](std::uint32_t* b, std::size_t cap, std::size_t* n) {
               return pam_mesh_get_poles(b, cap, n, mesh);
             },
             "poles"))
    return false;
  std::printf("poles: %zu", poles.size());
  constexpr std::size_t kListed = 12;
  for (std::size_t i = 0; i < poles.size() && i < kListed; ++i)
    std::printf("%s%u", i ? ", " : " (vertices ", poles[i]);
  std::printf("%s\n", poles.empty() ? "" : poles.size() > kListed ? ", ...)" : ")");

  std::printf("regions: %zu (%zu polar, %zu annular)\n", c.regions, c.polar_regions,
              c.annular_regions);
  std::printf("co-regions: %zu\nrib loops: %zu\n", c.coregions, c.rib_loops);

  std::vector<double> node_pos;
  std::vector<std::uint8_t> node_kind;
  std::vector<std::uint32_t> arcs;
  std::vector<std::uint8_t> region_kind;
  if (!fetch(node_kind, 1,
             [&](std::uint8_t* b, std::size_t cap, std::size_t* n) {
               return pam_skeleton_get_nodes(nullptr, b, cap, n, mesh);
             },
             "skeleton nodes") ||
      !fetch(node_pos, 3,
             [&](double* b, std::size_t cap, std::size_t* n) {
               return pam_skeleton_get_nodes(b, nullptr, cap, n, mesh);
             },
             "skeleton node positions") ||
      !fetch(arcs, 2,
             [&](std::uint32_t* b, std::size_t cap, std::size_t* n) {
               return pam_skeleton_get_arcs(b, cap, n, mesh);
             },
             "skeleton arcs") ||
      !fetch(region_kind, 1,
             [&](std::uint8_t* b, std::size_t cap, std::size_t* n) {
               return pam_mesh_get_region_kinds(b, cap, n, mesh);
             },
             "region kinds"))
    return false;
  std::size_t by_kind[3] = {0, 0, 0};
  for (const std::uint8_t k : node_kind)
    if (k < 3) ++by_kind[k];
  std::printf("skeleton nodes: %zu (%zu poles, %zu loops, %zu junctions)\n", node_kind.size(),
              by_kind[PAM_NODE_POLE], by_kind[PAM_NODE_LOOP], by_kind[PAM_NODE_JUNCTION]);
  std::printf("skeleton arcs: %zu\n", arcs.size() / 2);
  if (list_skeleton) {
    // Barycentres of symmetric loops come out as 1e-17 instead of 0; print
    // them as 0 so the listing reads as the shape it describes.
    double scale = 0;
    for (const double x : node_pos) scale = std::max(scale, std::fabs(x));
    auto clean = [&](double x) { return std::fabs(x) <= 1e-12 * scale ? 0.0 : x; };
    for (std::size_t i = 0; i < node_kind.size(); ++i)
      std::printf("  node %zu: %-8s at (%.6g, %.6g, %.6g)\n", i, node_kind_name(node_kind[i]),
                  clean(node_pos[3 * i]), clean(node_pos[3 * i + 1]), clean(node_pos[3 * i + 2]));
    for (std::size_t i = 0; i < arcs.size() / 2; ++i)
      std::printf("  arc %zu: node %u - node %u (%s region)\n", i, arcs[2 * i], arcs[2 * i + 1],
                  i < region_kind.size() && region_kind[i] == PAM_REGION_POLAR ? "polar"
                                                                               : "annular");
  }
  return true;
}

bool parse_vertex_id(const char* s, std::int64_t& out) {
  if (!s || !*s || *s == '-' || *s == '+') return false;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s, &end, 10);
  if (errno || *end || v < 0) return false;
  out = v;
  return true;
}

int cmd_info(int argc, char** argv) {
  const char* file = nullptr;
  pam_label_options label;
  pam_label_options_init(&label);
  bool seeded = false;
  for (int i = 0; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--seed") {
      if (i + 3 >= argc)
        return usage_error("--seed needs two vertex ids and a kind (rib or spine)");
      if (!parse_vertex_id(argv[i + 1], label.seed_vertex_a) ||
          !parse_vertex_id(argv[i + 2], label.seed_vertex_b))
        return usage_error("--seed: vertex ids must be non-negative integers");
      const std::string_view kind = argv[i + 3];
      if (kind == "rib") label.seed_kind = PAM_EDGE_RIB;
      else if (kind == "spine") label.seed_kind = PAM_EDGE_SPINE;
      else return usage_error("--seed: the kind must be 'rib' or 'spine', not '" +
                              std::string(kind) + "'");
      seeded = true;
      i += 3;
    } else if (a.starts_with("-") && a.size() > 1) {
      return usage_error("info: unknown option '" + std::string(a) + "'");
    } else if (file) {
      return usage_error("info: only one FILE, got '" + std::string(file) + "' and '" +
                         std::string(a) + "'");
    } else {
      file = argv[i];
    }
  }
  if (!file) return usage_error("info: missing FILE");

  std::printf("file: %s\n", file);
  if (seeded)
    std::printf("seed: %" PRId64 " %" PRId64 " %s\n", label.seed_vertex_a, label.seed_vertex_b,
                label.seed_kind == PAM_EDGE_RIB ? "rib" : "spine");
  pam_mesh* raw = nullptr;
  pam_violation violation;
  pam_violation_init(&violation);
  const pam_status st = pam_mesh_create_from_file(&raw, &violation, file, &label);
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
  const uint32_t loop = 2, first = 1 + loop * o.spines;
  const uint32_t path[3] = {first, first + 1, first + 2};
  if ((st = pam_mesh_incise(nullptr, body, path, 3)) != PAM_OK) return st;
  // Place the branch: its base (z = 0, radius 0.5) at the middle of the cut,
  // pointing outwards along the cut's direction from the axis.
  double p[3 * 3];
  for (int k = 0; k < 3; ++k) {
    size_t n = 0;
    std::vector<double> all;
    pam_mesh_get_positions(nullptr, 0, &n, body);
    all.resize(3 * n);
    pam_mesh_get_positions(all.data(), n, &n, body);
    for (int c = 0; c < 3; ++c) p[3 * k + c] = all[3 * path[k] + c];
  }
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

int cmd_demo(int argc, char** argv) {
  if (argc > 1) return usage_error("demo: at most one OUTPUT_DIR");
  if (argc == 1 && argv[0][0] == '-' && argv[0][1] != '\0')
    return usage_error("demo: unknown option '" + std::string(argv[0]) + "'");
  const std::filesystem::path dir = argc == 1 ? argv[0] : "pamesh-demo";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "pamesh: cannot create the folder '%s': %s\n", dir.string().c_str(),
                 ec ? ec.message().c_str() : "not a directory");
    return kExitFailure;
  }

  bool all_ok = true;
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

  std::size_t written = 0;
  bool first = true;
  for (const DemoMesh& d : meshes) {
    std::printf("%s== %s\n", first ? "" : "\n", d.name.c_str());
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage_error("missing command");
  const std::string_view cmd = argv[1];
  if (cmd == "--version" || cmd == "version") {
    std::printf("pamesh %s\n", pam_version());
    if (pam_version_number() != PAM_VERSION_NUMBER)
      std::fprintf(stderr, "pamesh: warning: built against pam.h %d, running library %d\n",
                   PAM_VERSION_NUMBER, pam_version_number());
    return kExitOk;
  }
  if (cmd == "help" || cmd == "--help" || cmd == "-h") {
    print_usage(stdout);
    return kExitOk;
  }
  if (cmd == "info") return cmd_info(argc - 2, argv + 2);
  if (cmd == "demo") return cmd_demo(argc - 2, argv + 2);
  return usage_error("unknown command '" + std::string(cmd) + "'");
}
