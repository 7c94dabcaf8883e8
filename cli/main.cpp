// pamesh — the command-line tool. It is a plain user of the C ABI: it
// includes pam.h only and links the shared library, so it doubles as a check
// that the public API is enough to convert, inspect and export a PAM.
//
//   pamesh convert INPUT OUTPUT [options]     triangle mesh (or the built-in creature) -> PAM
//   pamesh info FILE [--seed A B rib|spine]   describe a mesh file
//   pamesh rig FILE OUTPUT.glb [options]      the §5 rig of a PAM as a skinned glTF
//   pamesh quads FILE OUTPUT [options]        quad-only export (§5, Figure 10)
//   pamesh subdivide FILE OUTPUT [options]    polar subdivision (§5)
//   pamesh simplify FILE OUTPUT [options]     contract regions and co-regions (§5, Figure 9)
//   pamesh refit FILE SOURCE OUTPUT [options] move a PAM onto a triangle mesh (§5, Figure 9)
//   pamesh demo [OUTPUT_DIR]                  convert the creature, build the Figure 4 meshes
//   pamesh --version | help
//
// Exit status: 0 success (info: the file is a valid PAM), 1 not a PAM or any
// other failure, 2 bad usage.
#include <pam.h>

#include <algorithm>
#include <cctype>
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
               "usage: pamesh convert INPUT OUTPUT [options]\n"
               "       pamesh info FILE [--seed A B rib|spine]\n"
               "       pamesh rig FILE OUTPUT [--root V] [--angle DEG] [--collapses N]\n"
               "       pamesh quads FILE OUTPUT [--levels N] [--limit]\n"
               "       pamesh subdivide FILE OUTPUT [--levels N] [--gltf FILE]\n"
               "       pamesh simplify FILE OUTPUT [--faces N | --removals N] [--no-regions]\n"
               "                       [--no-coregions] [--gltf FILE]\n"
               "       pamesh refit FILE SOURCE OUTPUT [--iterations N] [--step S]\n"
               "                    [--fit-rounds N] [--move-poles] [--gltf FILE]\n"
               "       pamesh demo [OUTPUT_DIR]\n"
               "       pamesh --version\n"
               "       pamesh help\n"
               "\n"
               "  convert  turn a closed triangle mesh (OBJ, PLY or OFF) into a Polar-Annular\n"
               "           Mesh by slicing a scalar field (§4) and write it as OBJ, PLY or OFF\n"
               "           (by OUTPUT's extension), then print a quality report. INPUT may be\n"
               "           the word 'creature' for the built-in branching example (write\n"
               "           ./creature for a file of that name).\n"
               "    --legs N            creature: number of legs, 0..8 (default 4)\n"
               "    --resolution R      creature: grid cells along its length, 24..2000\n"
               "                        (default 64)\n"
               "    --slices N          levels over each part's range of the field (default 100)\n"
               "    --edge L            edge length along the level curves (default: square\n"
               "                        quads)\n"
               "    --samples N         samples on the longest middle level curve\n"
               "    --field KIND        auto (default: harmonic, tips found automatically),\n"
               "                        harmonic (needs --constraint) or axis (needs --axis)\n"
               "    --constraint V=X    harmonic: fix the field to X at vertex V (0-based in\n"
               "                        file order); repeat, with at least two distinct values\n"
               "    --axis X,Y,Z        axis: the field is the coordinate along this direction\n"
               "    --uniform-levels    equal steps in the field instead of even spacing on\n"
               "                        the surface\n"
               "    --no-adaptive       one sample count per level instead of one per branch\n"
               "    --no-fit            do not add levels where the PAM strays from the input\n"
               "    --no-report         do not measure the distance to the input\n"
               "    --skeleton FILE     write the line skeleton as OBJ (nodes as v, arcs as l)\n"
               "    --gltf FILE         also export glTF 2.0 (.glb binary or .gltf text)\n"
               "    --quiet             no progress bar and no report (errors only)\n"
               "  info     read an OBJ, PLY or OFF file, check it is a Polar-Annular Mesh and\n"
               "           print its counts and structure. Pure-quad and pure-triangle meshes\n"
               "           need a seed edge (two adjacent vertex ids, 0-based in file order)\n"
               "           and its kind.\n"
               "  rig      read a PAM (OBJ, PLY or OFF), build its animation skeleton and skin\n"
               "           weights (§5) and write them with the mesh as a skinned glTF 2.0\n"
               "           (OUTPUT .glb binary or .gltf text); print the joint and leaf counts.\n"
               "    --root V            root the joint hierarchy at vertex V's skeleton node\n"
               "                        (default: the skeleton's centre)\n"
               "    --angle DEG         collapse joints straighter than DEG, in (0, 180]\n"
               "                        (default 164)\n"
               "    --collapses N       move branching joints up to N nodes towards the root\n"
               "                        (default 2)\n"
               "  quads    read a PAM and write it for tools that dislike poles (§5, Figure\n"
               "           10): pole fans rebuilt from quads, then Catmull-Clark subdivision;\n"
               "           OUTPUT is OBJ, PLY or OFF by extension. Prints the face counts.\n"
               "    --levels N          Catmull-Clark levels, 0..4 (default 1; from 1 on no\n"
               "                        triangle is left)\n"
               "    --limit             put the vertices on the limit surface (levels >= 1)\n"
               "  subdivide read a PAM and apply polar subdivision (§5): Catmull-Clark on the\n"
               "           rings while every pole keeps its fan (valence doubled); about 4x the\n"
               "           faces per level, a new rib loop inside every region, the same\n"
               "           skeleton topology. OUTPUT is OBJ, PLY or OFF by extension. Prints\n"
               "           the face and skeleton counts before and after.\n"
               "    --levels N          subdivision levels, 1..6 (default 1)\n"
               "    --gltf FILE         also export glTF 2.0 (.glb binary or .gltf text)\n"
               "  simplify read a PAM and contract annular regions and co-regions (§5, Figure\n"
               "           9), shortest first, never a polar region (no branch vanishes);\n"
               "           without --faces or --removals, as far as the PAM allows. Prints the\n"
               "           face counts before and after and the contractions done.\n"
               "    --faces N           stop at or below N faces\n"
               "    --removals N        stop after N contractions\n"
               "    --no-regions        do not contract regions (only co-regions)\n"
               "    --no-coregions      do not contract co-regions (only regions)\n"
               "    --gltf FILE         also export glTF 2.0 (.glb binary or .gltf text)\n"
               "  refit    read a PAM and move it onto SOURCE, a closed mesh (OBJ, PLY or OFF;\n"
               "           e.g. the triangle mesh it was converted from; polygons are split\n"
               "           into triangles) (§5, Figure 9): every free vertex is projected onto\n"
               "           it and relaxed along it, then a least-squares fit pulls the faces\n"
               "           onto it. Positions only change; OUTPUT is OBJ, PLY or OFF. Prints\n"
               "           how many vertices moved and how far.\n"
               "    --iterations N      relaxation iterations, 0..10000 (default 5)\n"
               "    --step S            fraction of the way to the neighbours' mean per\n"
               "                        iteration, in (0, 1] (default 0.5)\n"
               "    --fit-rounds N      least-squares fit rounds, 0..10000 (default 4; 0: the\n"
               "                        vertices end on SOURCE, the paper's refit)\n"
               "    --move-poles        move and project the poles too (default: kept)\n"
               "    --gltf FILE         also export glTF 2.0 (.glb binary or .gltf text)\n"
               "  demo     convert the built-in creature (4 legs, resolution 64, 100 slices)\n"
               "           and print its report, build the example meshes (capsule, torus in\n"
               "           both labellings, octahedron, three-branch junction), check them,\n"
               "           print their skeletons and write OBJ and glTF files to OUTPUT_DIR\n"
               "           (default: ./pamesh-demo).\n"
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

// Reads a PAM file for `command`, printing why it is not one. Null on failure.
MeshPtr load_pam(const char* command, const std::string& file) {
  pam_mesh* raw = nullptr;
  pam_violation violation;
  pam_violation_init(&violation);
  const pam_status st = pam_mesh_create_from_file(&raw, &violation, file.c_str(), nullptr);
  MeshPtr mesh(raw);
  if (st == PAM_ERR_NOT_PAM || st == PAM_ERR_INVALID_MESH) {
    std::printf("%s: %s is ", command, file.c_str());
    print_violation(violation);
    return nullptr;
  }
  if (st != PAM_OK) {
    print_error(std::string(command) + ": cannot read " + file, st);
    return nullptr;
  }
  return mesh;
}

// --- convert (§4) -------------------------------------------------------------

// A triangle mesh held by the tool (the built-in creature).
struct TriangleArrays {
  std::vector<double> positions;     // 3 per vertex
  std::vector<std::uint32_t> triangles;  // 3 per triangle
  std::size_t vertex_count() const { return positions.size() / 3; }
  std::size_t triangle_count() const { return triangles.size() / 3; }
};

// The built-in example through query-then-fill. The capacities passed are
// the full array lengths (3 per vertex and per triangle), which is what the
// library counts for this call.
pam_status make_creature(TriangleArrays& t, std::uint32_t legs, std::uint32_t resolution) {
  std::size_t nv = 0, nt = 0;
  pam_status st = pam_example_creature(nullptr, 0, &nv, nullptr, 0, &nt, nullptr, legs, resolution);
  if (st != PAM_OK) return st;
  t.positions.resize(3 * nv);
  t.triangles.resize(3 * nt);
  st = pam_example_creature(t.positions.data(), t.positions.size(), &nv, t.triangles.data(),
                            t.triangles.size(), &nt, nullptr, legs, resolution);
  if (st == PAM_OK && (3 * nv != t.positions.size() || 3 * nt != t.triangles.size())) {
    // The example is deterministic; a changed count would be a library bug.
    std::fprintf(stderr, "pamesh: the creature changed size between two identical calls\n");
    return PAM_ERR_INTERNAL;
  }
  return st;
}

// Writes and closes `f`, reporting a failure (disk full, ...) by path.
bool close_written(std::FILE* f, const std::string& path) {
  const bool ok = !std::ferror(f);
  if (std::fclose(f) != 0 || !ok) {
    std::fprintf(stderr, "pamesh: cannot write '%s': %s\n", path.c_str(), std::strerror(errno));
    return false;
  }
  return true;
}

std::FILE* open_for_writing(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    std::fprintf(stderr, "pamesh: cannot write '%s': %s\n", path.c_str(), std::strerror(errno));
  return f;
}

// The triangle mesh as OBJ (1-based, %.17g so it reads back bit-identical).
bool write_triangle_obj(const TriangleArrays& t, const std::string& path, const char* comment) {
  std::FILE* f = open_for_writing(path);
  if (!f) return false;
  std::fprintf(f, "# %s: %zu vertices, %zu triangles\n", comment, t.vertex_count(),
               t.triangle_count());
  for (std::size_t v = 0; v < t.vertex_count(); ++v)
    std::fprintf(f, "v %.17g %.17g %.17g\n", t.positions[3 * v], t.positions[3 * v + 1],
                 t.positions[3 * v + 2]);
  for (std::size_t i = 0; i < t.triangle_count(); ++i)
    std::fprintf(f, "f %u %u %u\n", t.triangles[3 * i] + 1, t.triangles[3 * i + 1] + 1,
                 t.triangles[3 * i + 2] + 1);
  return close_written(f, path);
}

// The line skeleton of §3 as OBJ: one `v` per node (its barycentre), one `l`
// per arc (a region joining two nodes; a self-loop repeats the node).
bool write_skeleton_obj(const pam_mesh* mesh, const std::string& path) {
  std::vector<double> nodes;
  std::vector<std::uint8_t> kinds;
  std::vector<std::uint32_t> arcs;
  if (!fetch(nodes, 3,
             [&](double* b, std::size_t cap, std::size_t* n) {
               return pam_skeleton_get_nodes(b, nullptr, cap, n, mesh);
             },
             "skeleton nodes") ||
      !fetch(kinds, 1,
             [&](std::uint8_t* b, std::size_t cap, std::size_t* n) {
               return pam_skeleton_get_nodes(nullptr, b, cap, n, mesh);
             },
             "skeleton node kinds") ||
      !fetch(arcs, 2,
             [&](std::uint32_t* b, std::size_t cap, std::size_t* n) {
               return pam_skeleton_get_arcs(b, cap, n, mesh);
             },
             "skeleton arcs"))
    return false;
  std::FILE* f = open_for_writing(path);
  if (!f) return false;
  std::size_t by_kind[3] = {0, 0, 0};
  for (const std::uint8_t k : kinds)
    if (k < 3) ++by_kind[k];
  std::fprintf(f,
               "# pamesh line skeleton: %zu nodes (%zu poles, %zu loops, %zu junctions) as v, "
               "%zu arcs as l\n",
               kinds.size(), by_kind[PAM_NODE_POLE], by_kind[PAM_NODE_LOOP],
               by_kind[PAM_NODE_JUNCTION], arcs.size() / 2);
  for (std::size_t i = 0; i < nodes.size() / 3; ++i)
    std::fprintf(f, "v %.17g %.17g %.17g\n", nodes[3 * i], nodes[3 * i + 1], nodes[3 * i + 2]);
  for (std::size_t i = 0; i < arcs.size() / 2; ++i)
    std::fprintf(f, "l %u %u\n", arcs[2 * i] + 1, arcs[2 * i + 1] + 1);
  return close_written(f, path);
}

const char* stage_name(pam_convert_stage stage) {
  switch (stage) {
    case PAM_CONVERT_FIELD: return "field";
    case PAM_CONVERT_EMBED: return "embed";
    case PAM_CONVERT_FRONT: return "front";
    case PAM_CONVERT_DUAL: return "dual";
    case PAM_CONVERT_VALIDATE: return "validate";
    case PAM_CONVERT_REPORT: return "report";
  }
  return "?";
}
constexpr int kStageCount = PAM_CONVERT_REPORT + 1;

// A one-line progress bar on stderr, redrawn in place with '\r' and only
// when what it shows changes. The conversion goes back to the embedding
// when it refits (adding levels where the PAM strays from the input), so
// the bar counts those passes instead of seeming to lose progress.
class ProgressBar {
 public:
  static int callback(pam_convert_stage stage, double fraction, void* user) {
    static_cast<ProgressBar*>(user)->draw(stage, fraction);
    return 0;  // never cancels
  }
  // Ends the bar's line so that what follows starts on a fresh one.
  void finish() {
    if (!drawn_) return;
    std::fputc('\n', stderr);
    std::fflush(stderr);
    drawn_ = false;
  }

 private:
  void draw(pam_convert_stage stage, double fraction) {
    const int s = int(stage);
    if (s < stage_) ++refit_;
    const int percent = int(std::lround(std::clamp(fraction, 0.0, 1.0) * 100));
    if (s == stage_ && percent == percent_) return;
    stage_ = s;
    percent_ = percent;
    constexpr int kWidth = 30;
    char bar[kWidth + 1];
    const int filled = percent * kWidth / 100;
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '-';
    bar[kWidth] = '\0';
    char refit[24] = "";
    if (refit_ > 0) std::snprintf(refit, sizeof refit, "  refit %d", refit_);
    // Fixed-width fields so a shorter line fully covers the previous one.
    std::fprintf(stderr, "\rconverting %d/%d %-8s [%s] %3d%%%-12s", s + 1, kStageCount,
                 stage_name(stage), bar, percent, refit);
    std::fflush(stderr);
    drawn_ = true;
  }
  int stage_ = -1, percent_ = -1, refit_ = 0;
  bool drawn_ = false;
};

// The quality report as aligned "name: value" lines. Distances are shown as
// percentages of the input's bounding-box diagonal.
void print_report(const pam_convert_report& r, bool distance_measured) {
  auto line = [](const char* name, const std::string& value) {
    std::printf("  %-17s %s\n", name, value.c_str());
  };
  char buf[160];
  std::printf("quality report:\n");
  line("triangles in:", std::to_string(r.triangles_in));
  line("parts:", std::to_string(r.components));
  line("genus:", std::to_string(r.genus));
  std::snprintf(buf, sizeof buf, "%u (%u inserted)", r.levels, r.inserted_levels);
  line("levels:", buf);
  line("faces out:", std::to_string(r.faces));
  std::snprintf(buf, sizeof buf, "%.1f %% (%u quads, %u triangles)",
                r.faces ? 100.0 * r.quads / r.faces : 0.0, r.quads, r.triangles);
  line("quads:", buf);
  line("poles:", std::to_string(r.poles));
  line("regions:", std::to_string(r.regions));
  line("skeleton nodes:", std::to_string(r.skeleton_nodes));
  if (distance_measured) {
    std::snprintf(buf, sizeof buf, "%.3f %% of the bounding-box diagonal (%.6g)",
                  100 * r.max_distance, r.diagonal);
    line("max distance:", buf);
    std::snprintf(buf, sizeof buf, "%.3f %% of the bounding-box diagonal", 100 * r.rms_distance);
    line("RMS distance:", buf);
  } else {
    line("max distance:", "not measured");
    line("RMS distance:", "not measured");
  }
  std::snprintf(buf, sizeof buf, "%.3f s", r.field_seconds);
  line("field time:", buf);
  std::snprintf(buf, sizeof buf, "%.3f s", r.convert_seconds);
  line("conversion time:", buf);
}

// Strict number parsing: the whole argument, no sign for counts.
bool parse_u32(const char* s, std::uint32_t& out) {
  if (!s || !*s || !std::isdigit(static_cast<unsigned char>(*s))) return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 10);
  if (errno || *end || v > UINT32_MAX) return false;
  out = std::uint32_t(v);
  return true;
}

bool parse_finite(std::string_view s, double& out) {
  const std::string text(s);
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (errno == ERANGE || *end || !std::isfinite(v)) return false;
  out = v;
  return true;
}

// "X,Y,Z": three finite numbers, not all zero.
bool parse_axis(std::string_view s, double out[3]) {
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = s.find(',');
    if ((k < 2) != (comma != std::string_view::npos)) return false;
    if (!parse_finite(s.substr(0, comma), out[k])) return false;
    s = k < 2 ? s.substr(comma + 1) : std::string_view();
  }
  return out[0] != 0 || out[1] != 0 || out[2] != 0;
}

// "V=VALUE": a vertex id and a finite value.
bool parse_constraint(std::string_view s, std::uint32_t& vertex, double& value) {
  const std::size_t eq = s.find('=');
  if (eq == std::string_view::npos) return false;
  const std::string id(s.substr(0, eq));
  return parse_u32(id.c_str(), vertex) && parse_finite(s.substr(eq + 1), value);
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Saves the PAM and the optional skeleton and glTF files; prints what failed.
bool write_outputs(const pam_mesh* mesh, const std::string& output, const std::string& skeleton,
                   const std::string& gltf) {
  bool ok = true;
  pam_status st = pam_mesh_save(mesh, output.c_str());
  if (st != PAM_OK) {
    print_error("cannot write " + output, st);
    ok = false;
  }
  if (!skeleton.empty() && !write_skeleton_obj(mesh, skeleton)) ok = false;
  if (!gltf.empty() && (st = pam_mesh_export_gltf(mesh, gltf.c_str(), nullptr)) != PAM_OK) {
    print_error("cannot write " + gltf, st);
    ok = false;
  }
  return ok;
}

int cmd_convert(int argc, char** argv) {
  std::vector<std::string> positional;
  pam_convert_options options;
  pam_convert_options_init(&options);
  std::uint32_t legs = 4, resolution = 64;
  bool legs_given = false, resolution_given = false, axis_given = false, quiet = false;
  std::string field = "auto", skeleton, gltf;
  std::vector<std::uint32_t> constraint_vertices;
  std::vector<double> constraint_values;
  for (int i = 0; i < argc; ++i) {
    const std::string_view a = argv[i];
    // Options that take a value; `value` is that argument.
    auto take = [&](const char*& value) {
      if (i + 1 >= argc) return false;
      value = argv[++i];
      return true;
    };
    const char* v = nullptr;
    if (a == "--quiet") {
      quiet = true;
    } else if (a == "--uniform-levels") {
      options.surface_spacing = 0;
    } else if (a == "--no-adaptive") {
      options.adaptive_sampling = 0;
    } else if (a == "--no-fit") {
      options.fit_tolerance = 0;
    } else if (a == "--no-report") {
      options.report_distance = 0;
    } else if (a == "--legs" || a == "--resolution" || a == "--slices" || a == "--samples") {
      std::uint32_t n = 0;
      if (!take(v)) return usage_error(std::string(a) + " needs a number");
      if (!parse_u32(v, n))
        return usage_error(std::string(a) + ": '" + v + "' is not a non-negative integer");
      if (a == "--legs") {
        legs = n;
        legs_given = true;
      } else if (a == "--resolution") {
        resolution = n;
        resolution_given = true;
      } else if (a == "--slices") {
        if (n < 2) return usage_error("--slices must be at least 2");
        options.slices = n;
      } else {
        if (n < 1) return usage_error("--samples must be at least 1");
        options.zero_level_samples = n;
      }
    } else if (a == "--edge") {
      if (!take(v)) return usage_error("--edge needs a length");
      if (!parse_finite(v, options.target_edge) || !(options.target_edge > 0))
        return usage_error(std::string("--edge: '") + v + "' is not a positive length");
    } else if (a == "--field") {
      if (!take(v)) return usage_error("--field needs auto, harmonic or axis");
      field = v;
      if (field != "auto" && field != "harmonic" && field != "axis")
        return usage_error("--field: '" + field + "' is not auto, harmonic or axis");
    } else if (a == "--axis") {
      if (!take(v)) return usage_error("--axis needs X,Y,Z");
      if (!parse_axis(v, options.axis))
        return usage_error(std::string("--axis: '") + v +
                           "' is not three finite numbers X,Y,Z, not all zero");
      axis_given = true;
    } else if (a == "--constraint") {
      std::uint32_t vertex = 0;
      double value = 0;
      if (!take(v)) return usage_error("--constraint needs V=VALUE");
      if (!parse_constraint(v, vertex, value))
        return usage_error(std::string("--constraint: '") + v +
                           "' is not V=VALUE (a vertex id and a finite number)");
      constraint_vertices.push_back(vertex);
      constraint_values.push_back(value);
    } else if (a == "--skeleton" || a == "--gltf") {
      if (!take(v)) return usage_error(std::string(a) + " needs a FILE");
      (a == "--skeleton" ? skeleton : gltf) = v;
    } else if (a.starts_with("-") && a.size() > 1) {
      return usage_error("convert: unknown option '" + std::string(a) + "'");
    } else {
      positional.emplace_back(a);
    }
  }
  if (positional.size() < 2)
    return usage_error(positional.empty() ? "convert: missing INPUT and OUTPUT"
                                          : "convert: missing OUTPUT");
  if (positional.size() > 2)
    return usage_error("convert: one INPUT and one OUTPUT, got also '" + positional[2] + "'");
  const std::string& input = positional[0];
  const std::string& output = positional[1];
  const bool creature = input == "creature";
  if (!creature && (legs_given || resolution_given))
    return usage_error("--legs and --resolution apply to the built-in 'creature' only");
  const std::string ext = lower_extension(output);
  if (ext != ".obj" && ext != ".ply" && ext != ".off")
    return usage_error("convert: OUTPUT must end in .obj, .ply or .off, not '" + output + "'");
  if (!gltf.empty() && lower_extension(gltf) != ".glb" && lower_extension(gltf) != ".gltf")
    return usage_error("--gltf: the file must end in .glb or .gltf, not '" + gltf + "'");
  if (field == "axis") {
    if (!axis_given) return usage_error("--field axis needs --axis X,Y,Z");
    options.field = PAM_FIELD_COORDINATE;
  } else if (axis_given) {
    return usage_error("--axis applies to --field axis only");
  }
  if (field == "harmonic") {
    if (constraint_vertices.empty())
      return usage_error("--field harmonic needs --constraint V=VALUE (at least two values)");
    options.field = PAM_FIELD_HARMONIC;
    options.constraint_vertices = constraint_vertices.data();
    options.constraint_values = constraint_values.data();
    options.constraint_count = constraint_vertices.size();
  } else if (!constraint_vertices.empty()) {
    return usage_error("--constraint applies to --field harmonic only");
  }

  TriangleArrays arrays;
  if (creature) {
    const pam_status st = make_creature(arrays, legs, resolution);
    // Out-of-range --legs / --resolution are usage errors; the library
    // names the limit.
    if (st == PAM_ERR_INVALID_ARGUMENT)
      return usage_error(std::string("--legs or --resolution out of range (") +
                         pam_last_error_message() + ")");
    if (st != PAM_OK) {
      print_error("cannot build the creature", st);
      return kExitFailure;
    }
  }
  ProgressBar bar;
  if (!quiet) {
    options.progress = &ProgressBar::callback;
    options.progress_user = &bar;
  }
  pam_convert_report report{};
  report.struct_size = sizeof report;
  pam_mesh* raw = nullptr;
  const pam_status st =
      creature ? pam_convert_run(&raw, &report, arrays.positions.data(), arrays.vertex_count(),
                                 arrays.triangles.data(), arrays.triangle_count(), &options)
               : pam_convert_file(&raw, &report, input.c_str(), &options);
  bar.finish();
  MeshPtr mesh(raw);
  if (st != PAM_OK) {
    print_error(creature ? std::string("cannot convert the built-in creature")
                         : "cannot convert " + input,
                st);
    return kExitFailure;
  }
  if (!write_outputs(mesh.get(), output, skeleton, gltf)) return kExitFailure;
  if (quiet) return kExitOk;
  std::printf("converted %s into %s\n", creature ? "the built-in creature" : input.c_str(),
              output.c_str());
  print_report(report, options.report_distance != 0);
  if (!skeleton.empty()) std::printf("wrote the skeleton to %s\n", skeleton.c_str());
  if (!gltf.empty()) std::printf("wrote glTF to %s\n", gltf.c_str());
  return kExitOk;
}

// --- rig and quads (§5) --------------------------------------------------------

struct RigDeleter {
  void operator()(pam_rig* r) const { pam_rig_destroy(r); }
};
using RigPtr = std::unique_ptr<pam_rig, RigDeleter>;

// Splits `argv` into positional arguments and options; `take(name, value)`
// handles an option with a value and returns an error message ("" if fine),
// `flag(name)` one without (false: unknown). Returns "" or a usage error.
template <class Take, class Flag>
std::string parse_args(const char* command, int argc, char** argv, std::vector<std::string>& positional,
                       Take&& take, Flag&& flag) {
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-') {
      if (flag(a)) continue;
      if (i + 1 < argc) {
        const std::string error = take(a, argv[i + 1]);
        if (error != "unknown") {
          if (!error.empty()) return error;
          ++i;
          continue;
        }
      } else if (take(a, nullptr) != "unknown") {
        return a + " needs a value";
      }
      return std::string(command) + ": unknown option '" + a + "'";
    }
    positional.push_back(a);
  }
  return "";
}

int cmd_rig(int argc, char** argv) {
  pam_rig_options options;
  pam_rig_options_init(&options);
  std::vector<std::string> positional;
  const std::string error = parse_args(
      "rig", argc, argv, positional,
      [&](const std::string& a, const char* v) -> std::string {
        if (a == "--root") {
          if (v && (!parse_u32(v, options.root_vertex) || options.root_vertex == PAM_RIG_ROOT_CENTRE))
            return std::string("--root: '") + v + "' is not a vertex id";
        } else if (a == "--angle") {
          if (v && (!parse_finite(v, options.straight_angle_degrees) || !(options.straight_angle_degrees > 0) ||
                    options.straight_angle_degrees > 180))
            return std::string("--angle: '") + v + "' is not an angle in (0, 180] degrees";
        } else if (a == "--collapses") {
          if (v && !parse_u32(v, options.branch_collapses))
            return std::string("--collapses: '") + v + "' is not a non-negative integer";
        } else {
          return "unknown";
        }
        return "";
      },
      [](const std::string&) { return false; });
  if (!error.empty()) return usage_error(error);
  if (positional.size() < 2)
    return usage_error(positional.empty() ? "rig: missing FILE and OUTPUT" : "rig: missing OUTPUT");
  if (positional.size() > 2) return usage_error("rig: one FILE and one OUTPUT, got also '" + positional[2] + "'");
  const std::string& file = positional[0];
  const std::string& output = positional[1];
  const std::string ext = lower_extension(output);
  if (ext != ".glb" && ext != ".gltf")
    return usage_error("rig: OUTPUT must end in .glb or .gltf, not '" + output + "'");
  MeshPtr mesh = load_pam("rig", file);
  if (!mesh) return kExitFailure;
  pam_rig* raw = nullptr;
  pam_status st = pam_rig_create(&raw, mesh.get(), &options);
  RigPtr rig(raw);
  if (st != PAM_OK) {
    print_error("cannot build the rig of " + file, st);
    return kExitFailure;
  }
  std::uint32_t joints = 0, vertices = 0;
  pam_rig_get_counts(&joints, &vertices, rig.get());
  std::vector<std::int32_t> parents(joints);
  std::vector<double> positions(3 * std::size_t(joints));
  if ((st = pam_rig_get_joints(positions.data(), parents.data(), nullptr, joints, rig.get())) != PAM_OK) {
    print_error("cannot read the rig's joints", st);
    return kExitFailure;
  }
  std::vector<std::uint32_t> children(joints, 0);
  for (const std::int32_t p : parents)
    if (p >= 0) ++children[std::size_t(p)];
  const std::size_t leaves = std::size_t(std::count(children.begin(), children.end(), 0u));
  pam_gltf_options gltf;
  pam_gltf_options_init(&gltf);
  gltf.rig = rig.get();
  if ((st = pam_mesh_export_gltf(mesh.get(), output.c_str(), &gltf)) != PAM_OK) {
    print_error("cannot write " + output, st);
    return kExitFailure;
  }
  std::printf("rig of %s (%u vertices)\n", file.c_str(), vertices);
  std::printf("joints: %u\nleaves: %zu\n", joints, leaves);
  std::printf("root joint at (%.6g, %.6g, %.6g)\n", positions[0], positions[1], positions[2]);
  std::printf("wrote the skinned glTF to %s\n", output.c_str());
  return kExitOk;
}

int cmd_quads(int argc, char** argv) {
  pam_quad_options options;
  pam_quad_options_init(&options);
  std::vector<std::string> positional;
  const std::string error = parse_args(
      "quads", argc, argv, positional,
      [&](const std::string& a, const char* v) -> std::string {
        if (a != "--levels") return "unknown";
        if (v && (!parse_u32(v, options.catmull_clark_levels) || options.catmull_clark_levels > 4))
          return std::string("--levels: '") + v + "' is not a level count 0..4";
        return "";
      },
      [&](const std::string& a) {
        if (a != "--limit") return false;
        options.limit_positions = 1;
        return true;
      });
  if (!error.empty()) return usage_error(error);
  if (positional.size() < 2)
    return usage_error(positional.empty() ? "quads: missing FILE and OUTPUT" : "quads: missing OUTPUT");
  if (positional.size() > 2)
    return usage_error("quads: one FILE and one OUTPUT, got also '" + positional[2] + "'");
  if (options.limit_positions && options.catmull_clark_levels == 0)
    return usage_error("--limit needs --levels 1 or more");
  const std::string& file = positional[0];
  const std::string& output = positional[1];
  const std::string ext = lower_extension(output);
  if (ext != ".obj" && ext != ".ply" && ext != ".off")
    return usage_error("quads: OUTPUT must end in .obj, .ply or .off, not '" + output + "'");
  MeshPtr mesh = load_pam("quads", file);
  if (!mesh) return kExitFailure;
  std::size_t nv = 0, nf = 0, ni = 0;
  pam_status st = pam_mesh_get_quad_mesh(nullptr, 0, nullptr, 0, nullptr, 0, &nv, &nf, &ni, mesh.get(), &options);
  std::vector<std::uint32_t> sizes(nf);
  if (st == PAM_OK)
    st = pam_mesh_get_quad_mesh(nullptr, 0, sizes.data(), nf, nullptr, 0, &nv, &nf, &ni, mesh.get(), &options);
  if (st != PAM_OK) {
    print_error("cannot quadrangulate " + file, st);
    return kExitFailure;
  }
  if ((st = pam_mesh_export_quads(mesh.get(), output.c_str(), &options)) != PAM_OK) {
    print_error("cannot write " + output, st);
    return kExitFailure;
  }
  std::size_t by_size[2] = {0, 0};  // triangles, quads
  for (const std::uint32_t n : sizes)
    if (n == 3 || n == 4) ++by_size[n - 3];
  std::printf("quads of %s (%u Catmull-Clark level%s%s)\n", file.c_str(), options.catmull_clark_levels,
              options.catmull_clark_levels == 1 ? "" : "s", options.limit_positions ? ", limit positions" : "");
  std::printf("vertices: %zu\nfaces: %zu\nquads: %zu\ntriangles: %zu\n", nv, nf, by_size[1], by_size[0]);
  std::printf("wrote %s\n", output.c_str());
  return kExitOk;
}

// --- subdivide, simplify and refit (§5) ----------------------------------------

// What the three editing commands print before and after: the mesh's size
// and the shape of its line skeleton.
struct Shape {
  pam_counts counts{};
  std::size_t junctions = 0;
};

bool read_shape(const pam_mesh* mesh, Shape& s) {
  s.counts = pam_counts{};
  s.counts.struct_size = sizeof s.counts;
  pam_status st = pam_mesh_get_counts(&s.counts, mesh);
  if (st != PAM_OK) {
    print_error("cannot read the counts", st);
    return false;
  }
  std::vector<std::uint8_t> kinds;
  if (!fetch(kinds, 1,
             [&](std::uint8_t* b, std::size_t cap, std::size_t* n) {
               return pam_skeleton_get_nodes(nullptr, b, cap, n, mesh);
             },
             "skeleton nodes"))
    return false;
  s.junctions = std::size_t(std::count(kinds.begin(), kinds.end(), std::uint8_t(PAM_NODE_JUNCTION)));
  return true;
}

void print_change(const char* name, std::size_t before, std::size_t after) {
  std::printf("%s: %zu -> %zu\n", name, before, after);
}

// The skeleton's nodes and arcs before and after, and whether its topology
// is the same: subdivision only puts new loop nodes into arcs, which keeps
// the poles, the junctions and nodes - arcs (the graph's Euler
// characteristic: with the same pieces, the same number of cycles).
bool print_skeleton_change(const Shape& a, const Shape& b) {
  std::printf("skeleton nodes: %zu -> %zu (poles %zu -> %zu, junctions %zu -> %zu)\n",
              a.counts.skeleton_nodes, b.counts.skeleton_nodes, a.counts.poles, b.counts.poles,
              a.junctions, b.junctions);
  print_change("skeleton arcs", a.counts.skeleton_arcs, b.counts.skeleton_arcs);
  auto euler = [](const Shape& s) {
    return std::int64_t(s.counts.skeleton_nodes) - std::int64_t(s.counts.skeleton_arcs);
  };
  return a.counts.poles == b.counts.poles && a.junctions == b.junctions && euler(a) == euler(b);
}

// The checks shared by subdivide, simplify and refit: the files `names`
// (the last one the OUTPUT: OBJ, PLY or OFF) and an optional --gltf file.
// "" or a usage error naming what is missing or extra.
std::string check_edit_files(const char* command, const std::vector<std::string>& positional,
                             const std::vector<std::string>& names, const std::string& gltf) {
  const std::size_t wanted = names.size();
  if (positional.size() < wanted) {
    std::string missing;
    for (std::size_t k = positional.size(); k < wanted; ++k)
      missing += (k == positional.size() ? "" : k + 1 == wanted ? " and " : ", ") + names[k];
    return std::string(command) + ": missing " + missing;
  }
  if (positional.size() > wanted)
    return std::string(command) + ": " + std::to_string(wanted) + " files expected, got also '" +
           positional[wanted] + "'";
  const std::string ext = lower_extension(positional.back());
  if (ext != ".obj" && ext != ".ply" && ext != ".off")
    return std::string(command) + ": OUTPUT must end in .obj, .ply or .off, not '" + positional.back() + "'";
  if (!gltf.empty() && lower_extension(gltf) != ".glb" && lower_extension(gltf) != ".gltf")
    return "--gltf: the file must end in .glb or .gltf, not '" + gltf + "'";
  return "";
}

int cmd_subdivide(int argc, char** argv) {
  std::uint32_t levels = 1;
  std::string gltf;
  std::vector<std::string> positional;
  const std::string error = parse_args(
      "subdivide", argc, argv, positional,
      [&](const std::string& a, const char* v) -> std::string {
        if (a == "--levels") {
          if (v && (!parse_u32(v, levels) || levels < 1 || levels > 6))
            return std::string("--levels: '") + v + "' is not a level count 1..6";
        } else if (a == "--gltf") {
          if (v) gltf = v;
        } else {
          return "unknown";
        }
        return "";
      },
      [](const std::string&) { return false; });
  if (!error.empty()) return usage_error(error);
  const std::string files = check_edit_files("subdivide", positional, {"FILE", "OUTPUT"}, gltf);
  if (!files.empty()) return usage_error(files);
  const std::string& file = positional[0];
  const std::string& output = positional[1];
  MeshPtr mesh = load_pam("subdivide", file);
  Shape before, after;
  if (!mesh || !read_shape(mesh.get(), before)) return kExitFailure;
  const pam_status st = pam_mesh_subdivide_polar(mesh.get(), levels);
  if (st != PAM_OK) {
    print_error("cannot subdivide " + file, st);
    return kExitFailure;
  }
  if (!read_shape(mesh.get(), after)) return kExitFailure;
  std::printf("subdivided %s (%u level%s of polar subdivision)\n", file.c_str(), levels, levels == 1 ? "" : "s");
  print_change("vertices", before.counts.vertices, after.counts.vertices);
  std::printf("faces: %zu -> %zu (x%.2f)\n", before.counts.faces, after.counts.faces,
              before.counts.faces ? double(after.counts.faces) / double(before.counts.faces) : 0.0);
  if (!print_skeleton_change(before, after)) {
    // The library promises the subdivided skeleton: a library bug, and no
    // file is written.
    std::fprintf(stderr, "pamesh: subdivide: the skeleton's topology changed; nothing written\n");
    return kExitFailure;
  }
  std::printf("skeleton topology kept\n");
  if (!write_outputs(mesh.get(), output, "", gltf)) return kExitFailure;
  std::printf("wrote %s\n", output.c_str());
  if (!gltf.empty()) std::printf("wrote glTF to %s\n", gltf.c_str());
  return kExitOk;
}

int cmd_simplify(int argc, char** argv) {
  pam_simplify_options options;
  pam_simplify_options_init(&options);
  bool faces_given = false, removals_given = false;
  std::string gltf;
  std::vector<std::string> positional;
  const std::string error = parse_args(
      "simplify", argc, argv, positional,
      [&](const std::string& a, const char* v) -> std::string {
        if (a == "--faces") {
          if (v && (!parse_u32(v, options.target_faces) || options.target_faces < 1))
            return std::string("--faces: '") + v + "' is not a positive face count";
          faces_given = true;
        } else if (a == "--removals") {
          if (v && (!parse_u32(v, options.max_removals) || options.max_removals < 1))
            return std::string("--removals: '") + v + "' is not a positive number of contractions";
          removals_given = true;
        } else if (a == "--gltf") {
          if (v) gltf = v;
        } else {
          return "unknown";
        }
        return "";
      },
      [&](const std::string& a) {
        if (a == "--no-regions") options.regions = 0;
        else if (a == "--no-coregions") options.coregions = 0;
        else return false;
        return true;
      });
  if (!error.empty()) return usage_error(error);
  if (faces_given && removals_given) return usage_error("simplify: give --faces or --removals, not both");
  if (!options.regions && !options.coregions)
    return usage_error("simplify: --no-regions and --no-coregions together leave nothing to contract");
  const std::string files = check_edit_files("simplify", positional, {"FILE", "OUTPUT"}, gltf);
  if (!files.empty()) return usage_error(files);
  const std::string& file = positional[0];
  const std::string& output = positional[1];
  MeshPtr mesh = load_pam("simplify", file);
  Shape before, after;
  if (!mesh || !read_shape(mesh.get(), before)) return kExitFailure;
  std::uint32_t removed = 0;
  const pam_status st = pam_mesh_simplify(&removed, mesh.get(), &options);
  if (st != PAM_OK) {
    print_error("cannot simplify " + file, st);
    return kExitFailure;
  }
  if (!read_shape(mesh.get(), after) || !write_outputs(mesh.get(), output, "", gltf)) return kExitFailure;
  const char* what = options.regions && options.coregions ? "regions and co-regions"
                     : options.regions                    ? "regions only"
                                                          : "co-regions only";
  if (faces_given)
    std::printf("simplified %s (target: at most %u faces; %s)\n", file.c_str(), options.target_faces, what);
  else if (removals_given)
    std::printf("simplified %s (at most %u contractions; %s)\n", file.c_str(), options.max_removals, what);
  else
    std::printf("simplified %s (as far as it goes; %s)\n", file.c_str(), what);
  print_change("vertices", before.counts.vertices, after.counts.vertices);
  print_change("faces", before.counts.faces, after.counts.faces);
  std::printf("contractions: %u\n", removed);
  print_skeleton_change(before, after);
  if (faces_given && after.counts.faces > options.target_faces)
    std::printf("note: %zu faces remain above the target of %u: no other contraction keeps a valid PAM "
                "(polar regions are never contracted)\n",
                after.counts.faces, options.target_faces);
  std::printf("wrote %s\n", output.c_str());
  if (!gltf.empty()) std::printf("wrote glTF to %s\n", gltf.c_str());
  return kExitOk;
}

// --- reading refit's source triangle mesh ----------------------------------------
//
// Reads a polygon mesh (OBJ, PLY or OFF by extension) as triangle arrays
// through pam_read_triangles (polygons split into fans, so a PAM file of
// quads can be the source too). pam_mesh_refit then checks the triangles
// (closed, manifold, consistently oriented, finite) and names what is wrong.
// False (after printing the file and what is wrong) on failure.
bool read_triangle_mesh(const char* command, const std::string& path, TriangleArrays& t) {
  // The library's message names the file.
  std::size_t nv = 0, nt = 0;
  pam_status st = pam_read_triangles(nullptr, 0, &nv, nullptr, 0, &nt, path.c_str());
  if (st == PAM_OK) {
    t.positions.resize(3 * nv);
    t.triangles.resize(3 * nt);
    st = pam_read_triangles(t.positions.data(), nv, &nv, t.triangles.data(), nt, &nt, path.c_str());
  }
  if (st != PAM_OK) {
    std::fprintf(stderr, "pamesh: %s: the source mesh: %s\n", command, pam_last_error_message());
    return false;
  }
  return true;
}

bool read_positions(const pam_mesh* mesh, std::vector<double>& out) {
  return fetch(out, 3,
               [&](double* b, std::size_t cap, std::size_t* n) { return pam_mesh_get_positions(b, cap, n, mesh); },
               "positions");
}

int cmd_refit(int argc, char** argv) {
  pam_refit_options options;
  pam_refit_options_init(&options);
  std::string gltf;
  std::vector<std::string> positional;
  const std::string error = parse_args(
      "refit", argc, argv, positional,
      [&](const std::string& a, const char* v) -> std::string {
        if (a == "--iterations") {
          if (v && (!parse_u32(v, options.iterations) || options.iterations > 10000))
            return std::string("--iterations: '") + v + "' is not an iteration count 0..10000";
        } else if (a == "--step") {
          if (v && (!parse_finite(v, options.step) || !(options.step > 0) || options.step > 1))
            return std::string("--step: '") + v + "' is not a step in (0, 1]";
        } else if (a == "--fit-rounds") {
          if (v && (!parse_u32(v, options.fit_rounds) || options.fit_rounds > 10000))
            return std::string("--fit-rounds: '") + v + "' is not a round count 0..10000";
        } else if (a == "--gltf") {
          if (v) gltf = v;
        } else {
          return "unknown";
        }
        return "";
      },
      [&](const std::string& a) {
        if (a != "--move-poles") return false;
        options.keep_poles = 0;
        return true;
      });
  if (!error.empty()) return usage_error(error);
  const std::string files = check_edit_files("refit", positional, {"FILE", "SOURCE", "OUTPUT"}, gltf);
  if (!files.empty()) return usage_error(files);
  const std::string& file = positional[0];
  const std::string& source = positional[1];
  const std::string& output = positional[2];
  MeshPtr mesh = load_pam("refit", file);
  if (!mesh) return kExitFailure;
  TriangleArrays t;
  if (!read_triangle_mesh("refit", source, t)) return kExitFailure;
  std::vector<double> before, after;
  if (!read_positions(mesh.get(), before)) return kExitFailure;
  const pam_status st = pam_mesh_refit(mesh.get(), t.positions.data(), t.vertex_count(), t.triangles.data(),
                                       t.triangle_count(), &options);
  if (st != PAM_OK) {
    print_error("cannot refit " + file + " to " + source, st);
    return kExitFailure;
  }
  if (!read_positions(mesh.get(), after) || !write_outputs(mesh.get(), output, "", gltf)) return kExitFailure;
  // No call measures the distance to the source, so report how far the
  // vertices went, against the source's size.
  std::size_t moved = 0;
  double largest = 0, sum_squares = 0;
  for (std::size_t v = 0; 3 * v < before.size(); ++v) {
    double d2 = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = after[3 * v + std::size_t(c)] - before[3 * v + std::size_t(c)];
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
  std::printf("iterations: %u\nstep: %g\nfit rounds: %u\npoles: %s\n", options.iterations, options.step,
              options.fit_rounds, options.keep_poles ? "kept" : "moved");
  std::printf("vertices moved: %zu of %zu\n", moved, vertices);
  std::printf("largest move: %.3f %% of the source's bounding-box diagonal (%.6g)\n", percent(largest), largest);
  std::printf("RMS move: %.3f %% of the source's bounding-box diagonal\n",
              percent(vertices ? std::sqrt(sum_squares / double(vertices)) : 0.0));
  std::printf("wrote %s\n", output.c_str());
  if (!gltf.empty()) std::printf("wrote glTF to %s\n", gltf.c_str());
  return kExitOk;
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

// The §4 pipeline on the built-in creature: writes its triangle mesh, the
// PAM, the line skeleton and a glTF to `dir` (counting them in `written`)
// and prints the quality report and the PAM's summary. False on any failure.
bool demo_creature(const std::filesystem::path& dir, std::size_t& written) {
  constexpr std::uint32_t kLegs = 4, kResolution = 64, kSlices = 100;
  std::printf("== creature (built-in example: %u legs, resolution %u, %u slices)\n", kLegs,
              kResolution, kSlices);
  TriangleArrays t;
  pam_status st = make_creature(t, kLegs, kResolution);
  if (st != PAM_OK) {
    print_error("cannot build the creature", st);
    return false;
  }
  bool ok = true;
  const std::string input = (dir / "creature_input.obj").string();
  if (write_triangle_obj(t, input, "pamesh example creature (triangle mesh)")) ++written;
  else ok = false;

  pam_convert_options options;
  pam_convert_options_init(&options);
  options.slices = kSlices;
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
  if ((st = pam_mesh_save(mesh.get(), pam_obj.c_str())) == PAM_OK) ++written;
  else {
    print_error("cannot write " + pam_obj, st);
    ok = false;
  }
  if (write_skeleton_obj(mesh.get(), skeleton)) ++written;
  else ok = false;
  if ((st = pam_mesh_export_gltf(mesh.get(), glb.c_str(), nullptr)) == PAM_OK) ++written;
  else {
    print_error("cannot write " + glb, st);
    ok = false;
  }
  return ok;
}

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

  std::size_t written = 0;
  bool all_ok = demo_creature(dir, written);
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
  if (cmd == "convert") return cmd_convert(argc - 2, argv + 2);
  if (cmd == "info") return cmd_info(argc - 2, argv + 2);
  if (cmd == "rig") return cmd_rig(argc - 2, argv + 2);
  if (cmd == "quads") return cmd_quads(argc - 2, argv + 2);
  if (cmd == "subdivide") return cmd_subdivide(argc - 2, argv + 2);
  if (cmd == "simplify") return cmd_simplify(argc - 2, argv + 2);
  if (cmd == "refit") return cmd_refit(argc - 2, argv + 2);
  if (cmd == "demo") return cmd_demo(argc - 2, argv + 2);
  return usage_error("unknown command '" + std::string(cmd) + "'");
}
