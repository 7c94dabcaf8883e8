// bench/bench_sculpt — the modelling tools of §6 ("Multi-touch sculpting
// using PAMs") on the model §6 times them on, "a PAM representation of the
// Armadillo model at 37604 vertices", beside the timings §6 gives for the
// 5th-generation iPad (§7). Every figure is the median of several runs, each
// on a fresh copy of the mesh (copied outside the timed region, its skeleton
// structure cached and its arrays given the spare capacity of a mesh that
// grew in a session — see fresh()) so every run makes the same edit; journal
// recording is included. Figures are wall clock (steady_clock) with the
// thread's CPU time in brackets: on a shared machine the first can be
// several times the second; goals are judged on the first. Goals (sculpting
// issue): every tool at least 30x faster than the paper; one pick under
// 0.1 ms; deleting a 1k-vertex branch on a 10x larger PAM at most 3x the
// time on the small one (the tools are local: O(branch + loop), not O(mesh)).
//
// Input: ../shared/data/armadillo_29170_odedstein.obj (MANIFEST.md: the
// public armadillo closest to the paper's), converted (§4, automatic
// constraints) at the slice count that gives about 37.6k vertices. Without
// the data folder a generated creature (libpam/examples) stands in, and the
// output says so. PAMESH_DATA overrides the folder.
// Usage: bench_sculpt [runs [section]]   (runs default 7; section one of
// shape, create, detach, edit, pick, scaling: only that figure, for profiling)
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"
#include "journal/journal.h"
#include "mesh/normals.h"
#include "mesh/skeleton_queries.h"
#include "sculpt/branch_create.h"
#include "sculpt/branch_delete.h"
#include "sculpt/branch_edit.h"
#include "sculpt/camera.h"
#include "sculpt/pick.h"
#include "sculpt/pick_index.h"
#include "sculpt/rib_walk.h"
#include "sculpt/shape_from_stroke.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace pam;
using Vec = OpenMesh::Vec3d;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

// CPU time of this thread: beside the wall-clock figure it shows how much
// of that was waiting for a core on a shared machine.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

int g_runs = 7;

struct Timing {
  double wall = 0, cpu = 0;  // medians over the runs, seconds
};

// Medians of `runs` timed calls of op(state), each on a fresh state from
// setup() (built and destroyed outside the timed region).
template <class Setup, class Op>
Timing median_seconds(int runs, Setup&& setup, Op&& op) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < runs; ++r) {
    auto state = setup();
    const double c0 = thread_cpu_seconds();
    const auto t0 = clock_type::now();
    op(state);
    wall.push_back(seconds_since(t0));
    cpu.push_back(thread_cpu_seconds() - c0);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

// --- the input model ---------------------------------------------------------

std::filesystem::path data_folder() {
  const char* env = std::getenv("PAMESH_DATA");
  return env ? std::filesystem::path(env) : std::filesystem::path(PAMESH_SOURCE_DIR) / ".." / "shared" / "data";
}

struct Model {
  Mesh pam;
  std::string name;
  std::uint32_t slices = 0;
  std::string search;  // slice counts tried and the vertices they gave
};

// Convert at slice counts chosen so the PAM comes out near `target`
// vertices (vertices grow about like slices^2: quads stay square).
Model convert_near(const TriangleMesh& t, const std::string& name, std::uint32_t target, std::uint32_t slices) {
  const TriangleTopology topo = analyse_triangles(t);
  const Eigen::VectorXd f = harmonic_field(t, automatic_constraints(find_protrusions(t, topo)));
  Model best;
  double best_err = 1e300;
  std::string search;
  std::vector<std::uint32_t> tried;
  for (int round = 0; round < 6; ++round) {
    ConvertOptions o;
    o.slices = slices;
    o.report_distance = false;
    Mesh pam = convert_to_pam(t, topo, f, o).pam;
    tried.push_back(slices);
    const double n = double(pam.n_vertices());
    search += (search.empty() ? "" : ", ") + std::to_string(slices) + ": " + std::to_string(pam.n_vertices());
    const double err = std::abs(n - target) / target;
    if (err < best_err) best_err = err, best = Model{std::move(pam), name, slices, ""};
    if (err < 0.01) break;
    std::uint32_t next = std::uint32_t(std::lround(slices * std::sqrt(target / n)));
    if (next == slices) next = n < target ? slices + 1 : slices - 1;
    if (std::find(tried.begin(), tried.end(), next) != tried.end()) break;
    slices = next;
  }
  best.search = search;
  return best;
}

Model load_model(std::uint32_t target) {
  const std::filesystem::path path = data_folder() / "armadillo_29170_odedstein.obj";
  if (std::filesystem::exists(path)) {
    const TriangleMesh t = triangles_from_polygons(read_polygons(path.string()));
    return convert_near(t, "armadillo_29170_odedstein.obj (shared data)", target, 250);
  }
  std::printf("NOTE: %s not found: a generated creature (libpam/examples/implicit_creature) stands in for the "
              "paper's armadillo\n",
              path.string().c_str());
  return convert_near(make_creature({4, 80}), "generated creature (4 legs, resolution 80)", target, 250);
}

// --- branches: which rib loop to pin ---------------------------------------

// One side of a simple rib loop: the loop (skeleton node), a pin vertex on
// it, a point on the side (the centroid of a face at the pin on that side)
// and the side's vertex count (the loop excluded, as branch_on_side).
struct Side {
  std::uint32_t loop = 0;
  VH pin;
  Vec side_point;
  std::size_t vertices = 0;
};

Vec face_centroid(const PolyMesh& m, FH f) {
  Vec c(0, 0, 0);
  int n = 0;
  for (VH v : m.fv_range(f)) c += m.point(v), ++n;
  return c / double(n);
}

// Both sides of every simple rib loop of a tree skeleton, sizes from a pass
// over the tree (O(nodes)), nearest `target` first.
std::vector<Side> sides_near(const Mesh& mesh, std::size_t target) {
  const Structure& st = mesh.structure();
  const Skeleton& sk = st.skeleton;
  const std::size_t n = sk.node_count();
  std::vector<std::vector<std::uint32_t>> adj(n);
  for (const auto& a : sk.arcs)
    if (a[0] != a[1]) adj[a[0]].push_back(a[1]), adj[a[1]].push_back(a[0]);
  if (sk.arcs.size() + 1 != n) return {};  // not a tree: no loop separates the model
  // Subtree vertex sums from node 0.
  std::vector<std::uint32_t> parent(n, std::uint32_t(-1)), order{0};
  std::vector<std::uint8_t> seen(n, 0);
  seen[0] = 1;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::uint32_t k : adj[order[i]])
      if (!seen[k]) seen[k] = 1, parent[k] = order[i], order.push_back(k);
  std::vector<std::size_t> sub(n, 0);
  for (std::size_t i = order.size(); i-- > 0;) {
    const std::uint32_t u = order[i];
    sub[u] += sk.node_vertex_count[u];
    if (parent[u] != std::uint32_t(-1)) sub[parent[u]] += sub[u];
  }
  const std::size_t total = sub[0];
  std::vector<VH> loop_vertex(n);
  for (VH v : mesh.poly().vertices()) {
    const std::uint32_t node = sk.vertex_node[std::size_t(v.idx())];
    if (!loop_vertex[node].is_valid()) loop_vertex[node] = v;
  }
  struct Candidate {
    std::uint32_t loop;
    std::size_t size;
    std::uint32_t toward;  // a neighbouring node on the side
  };
  std::vector<Candidate> cand;
  for (std::uint32_t u = 0; u < n; ++u) {
    if (sk.node_kind[u] != NodeKind::Loop || adj[u].size() != 2) continue;
    for (std::uint32_t k : adj[u]) {
      const std::size_t size = k == parent[u] ? total - sub[u] : sub[k];
      cand.push_back({u, size, k});
    }
  }
  std::sort(cand.begin(), cand.end(), [&](const Candidate& a, const Candidate& b) {
    const auto da = a.size > target ? a.size - target : target - a.size;
    const auto db = b.size > target ? b.size - target : target - b.size;
    return da < db;
  });
  // The 12 nearest, measured with branch_on_side.
  const PolyMesh& m = mesh.poly();
  std::vector<Side> out;
  for (const Candidate& c : cand) {
    if (out.size() >= 12) break;
    const VH pin = loop_vertex[c.loop];
    HH rib;
    for (HH h : m.voh_range(pin))
      if (mesh.kind(h) == EdgeKind::Rib) rib = h;
    if (!rib.is_valid()) continue;
    // Of the rib edge's two faces, the one on the side of node `toward`.
    for (HH g : {rib, m.opposite_halfedge_handle(rib)}) {
      if (!m.face_handle(g).is_valid()) continue;
      const Branch b = branch_on_side(mesh, g);
      if (std::find(b.nodes.begin(), b.nodes.end(), c.toward) == b.nodes.end()) continue;
      out.push_back({c.loop, pin, face_centroid(m, m.face_handle(g)), b.vertices.size()});
    }
  }
  return out;
}

// Non-pole vertices on the largest simple rib loops, away from `avoid`
// (a rib loop), largest loop first: places to attach a branch.
std::vector<VH> attach_targets(const Mesh& mesh, std::uint32_t avoid_loop, const std::vector<std::uint32_t>& avoid) {
  const Structure& st = mesh.structure();
  const Skeleton& sk = st.skeleton;
  std::vector<std::uint32_t> loops;
  for (std::uint32_t u = 0; u < sk.node_count(); ++u)
    if (sk.node_kind[u] == NodeKind::Loop && u != avoid_loop) loops.push_back(u);
  std::sort(loops.begin(), loops.end(),
            [&](std::uint32_t a, std::uint32_t b) { return sk.node_vertex_count[a] > sk.node_vertex_count[b]; });
  std::vector<std::uint8_t> skip(mesh.n_vertices(), 0);
  for (std::uint32_t v : avoid) skip[v] = 1;
  std::vector<VH> out;
  for (std::uint32_t loop : loops) {
    if (out.size() >= 16) break;
    for (VH v : mesh.poly().vertices())
      if (sk.vertex_node[std::size_t(v.idx())] == loop && !skip[std::size_t(v.idx())]) {
        out.push_back(v);
        break;
      }
  }
  return out;
}

// --- output ----------------------------------------------------------------

bool g_all_met = true;

void header() {
  std::printf("\n%-40s %9s %11s %11s %9s %9s  %s\n", "tool (median, fresh copy per run)", "vertices", "pamesh",
              "(cpu)", "paper", "speed-up", "goal (on the wall-clock figure)");
}

// One figure: ours (wall clock, and the thread's CPU time) beside the
// paper's, the speed-up and the goal.
void row(const char* what, std::size_t vertices, Timing t, double paper_s, double min_speedup) {
  const double speedup = paper_s / t.wall;
  const bool met = speedup >= min_speedup;
  g_all_met = g_all_met && met;
  std::printf("%-40s %9zu %8.2f ms (%6.2f ms) %7.2f s %8.1fx  >= %.0fx (< %.1f ms): %s\n", what, vertices,
              1e3 * t.wall, 1e3 * t.cpu, paper_s, speedup, min_speedup, 1e3 * paper_s / min_speedup,
              met ? "met" : "NOT met");
}

void row_abs(const char* what, std::size_t vertices, Timing t, double goal_s, const char* paper) {
  const bool met = t.wall < goal_s;
  g_all_met = g_all_met && met;
  std::printf("%-40s %9zu %8.4f ms (%6.4f ms) %9s %9s  < %.3g ms: %s\n", what, vertices, 1e3 * t.wall, 1e3 * t.cpu,
              paper, "-", 1e3 * goal_s, met ? "met" : "NOT met");
}

void info(const char* what, std::size_t vertices, Timing t, const char* note) {
  std::printf("%-40s %9zu %8.3f ms (%6.3f ms) %9s %9s  %s\n", what, vertices, 1e3 * t.wall, 1e3 * t.cpu, "-", "-",
              note);
}

// --- the figures ------------------------------------------------------------

// "30000 vertices are created within 1 sec": a 3D polyline (a gentle S)
// with radii, 48 spines, the loop spacing set so the tube has ~30k vertices.
void shape_from_stroke() {
  const std::uint32_t spines = 48, loops = (30000 - 2) / spines;
  std::vector<Vec> curve;
  std::vector<double> radii;
  double length = 0;
  for (int i = 0; i <= 200; ++i) {
    const double s = i / 200.0;
    curve.emplace_back(20 * s, 2 * std::sin(2 * M_PI * s), 0.5 * std::sin(4 * M_PI * s));
    radii.push_back(0.8 + 0.3 * std::sin(3 * M_PI * s));
    if (i > 0) length += (curve[std::size_t(i)] - curve[std::size_t(i) - 1]).norm();
  }
  ShapeOptions o;
  o.spines = spines;
  o.loop_spacing = length / (loops + 1);
  std::size_t count = 0;
  struct State {
    Mesh mesh;
    Journal journal;
  };
  const Timing t = median_seconds(
      g_runs, [] { return std::make_unique<State>(); },
      [&](std::unique_ptr<State>& s) { count = create_shape(s->mesh, &s->journal, curve, radii, o).vertex_count; });
  row("shape from a stroke (create_shape)", count, t, 1.0, 30);
}

struct Fresh {
  Mesh mesh;
  Journal journal;
  std::optional<BranchEdit> edit;
};

// A copy of the model as the tools meet it in a session: its skeleton
// structure cached, and spare capacity in its element arrays as a mesh that
// grew by appending has (vector doubling). A plain copy has none, so its
// first new vertex would reallocate every array — an O(mesh) cost that a
// session pays once per doubling, amortised over edits, not in each edit
// (the scaling check shows it apart).
bool g_headroom = true;
std::unique_ptr<Fresh> fresh(const Mesh& model) {
  auto f = std::make_unique<Fresh>();
  f->mesh = model;
  if (g_headroom) {
    PolyMesh& m = f->mesh.poly();
    m.reserve(m.n_vertices() * 3 / 2, m.n_edges() * 3 / 2, m.n_faces() * 3 / 2);
  }
  (void)f->mesh.structure();
  return f;
}

// "30000 vertices are created within 2 sec": create_branch at a vertex of
// the largest simple rib loop, along the surface normal, width a quarter
// of the loop's perimeter, loop spacing chosen for ~30k new vertices.
void branch_creation(const Mesh& model) {
  const std::vector<VH> at = attach_targets(model, std::uint32_t(-1), {});
  for (VH v : at) {
    try {
      const std::vector<HH> walk = rib_loop_walk(model, v);
      const double width = 0.25 * walk_length(model, walk);
      const Vec p = model.point(v), nrm = vertex_normal(model, v);
      const double length = 4.0 * width;
      std::vector<Vec> curve;
      for (int i = 0; i <= 16; ++i) curve.push_back(p + (length * i / 16.0) * nrm);
      BranchOptions o;
      o.loop_spacing = width / 20;
      // Calibrate (untimed): the ring size fixes vertices per unit length.
      for (int round = 0; round < 3; ++round) {
        Mesh m = model;
        const std::uint32_t n = create_branch(m, nullptr, v, curve, width, o).vertex_count;
        if (std::abs(double(n) - 30000) < 300) break;
        o.loop_spacing *= double(n) / 30000;
      }
      std::size_t count = 0;
      const Timing t = median_seconds(
          g_runs, [&] { return fresh(model); },
          [&](std::unique_ptr<Fresh>& s) { count = create_branch(s->mesh, &s->journal, v, curve, width, o).vertex_count; });
      row("branch creation (create_branch)", count, t, 2.0, 30);
      return;
    } catch (const std::exception& e) {
      std::printf("  (create_branch refused at vertex %d: %s; trying another)\n", v.idx(), e.what());
    }
  }
  std::printf("branch creation: no vertex took a branch\n");
  g_all_met = false;
}

// A side nearest `target` vertices that detach accepts (tried untimed).
std::optional<Side> detachable_side(const Mesh& model, std::size_t target) {
  for (const Side& s : sides_near(model, target)) {
    try {
      auto f = fresh(model);
      BranchEdit::detach(f->mesh, f->journal, s.pin, s.side_point);
      return s;
    } catch (const std::exception& e) {
      std::printf("  (detach refused at vertex %d: %s; trying another)\n", s.pin.idx(), e.what());
    }
  }
  return std::nullopt;
}

// "For 20000 vertices, detaching takes 0.7 sec. and deletion takes 0.6 sec."
void detach_and_delete(const Mesh& model) {
  const auto side = detachable_side(model, 20000);
  if (!side) {
    std::printf("detach/delete 20k: no rib loop has a detachable side near 20000 vertices\n");
    g_all_met = false;
    return;
  }
  std::size_t count = 0;
  Timing t = median_seconds(
      g_runs, [&] { return fresh(model); },
      [&](std::unique_ptr<Fresh>& s) {
        s->edit.emplace(BranchEdit::detach(s->mesh, s->journal, side->pin, side->side_point));
        count = s->edit->branch_vertices().size();
      });
  row("detach (BranchEdit::detach)", count, t, 0.7, 30);
  t = median_seconds(
      g_runs, [&] { return fresh(model); },
      [&](std::unique_ptr<Fresh>& s) {
        count = delete_branch(s->mesh, &s->journal, side->pin, side->side_point).removed_vertices;
      });
  row("delete (delete_branch)", count, t, 0.6, 30);
}

// "Repositioning takes 1.4 sec. for 5000 vertices ... Copying of 5000
// vertices takes 1.4 sec. and cloning them takes 1.2 sec."
void reposition_copy_clone(const Mesh& model) {
  const auto side = detachable_side(model, 5000);
  if (!side) {
    std::printf("reposition/copy/clone 5k: no rib loop has a detachable side near 5000 vertices\n");
    g_all_met = false;
    return;
  }
  // The branch's own vertices are no place to attach it.
  HH rib;
  {
    const PolyMesh& m = model.poly();
    double best = -1e300;
    for (HH h : m.voh_range(side->pin))
      for (HH g : {h, m.opposite_halfedge_handle(h)})
        if (model.kind(g) == EdgeKind::Rib && m.face_handle(g).is_valid()) {
          const double d = -(face_centroid(m, m.face_handle(g)) - side->side_point).norm();
          if (d > best) best = d, rib = g;
        }
  }
  const std::vector<std::uint32_t> branch = branch_on_side(model, rib).vertices;
  std::optional<VH> target;
  for (VH v : attach_targets(model, side->loop, branch)) {
    try {
      auto f = fresh(model);
      BranchEdit e = BranchEdit::detach(f->mesh, f->journal, side->pin, side->side_point);
      e.move_to(f->mesh, f->journal, v);
      e.paste(f->mesh, f->journal);
      auto g = fresh(model);
      BranchEdit c = BranchEdit::copy(g->mesh, side->pin, side->side_point);
      c.move_to(g->mesh, g->journal, v);
      c.paste(g->mesh, g->journal);
      target = v;
      break;
    } catch (const std::exception& e) {
      std::printf("  (move_to refused at vertex %d: %s; trying another)\n", v.idx(), e.what());
    }
  }
  if (!target) {
    std::printf("reposition/clone 5k: no target vertex took the branch\n");
    g_all_met = false;
    return;
  }
  std::size_t count = 0;
  // Reposition: detach (untimed; timed above), then move_to + paste.
  Timing t = median_seconds(
      g_runs,
      [&] {
        auto f = fresh(model);
        f->edit.emplace(BranchEdit::detach(f->mesh, f->journal, side->pin, side->side_point));
        count = f->edit->branch_vertices().size();
        return f;
      },
      [&](std::unique_ptr<Fresh>& s) {
        s->edit->move_to(s->mesh, s->journal, *target);
        s->edit->paste(s->mesh, s->journal);
      });
  row("reposition (move_to + paste, detached)", count, t, 1.4, 30);
  t = median_seconds(
      g_runs, [&] { return fresh(model); },
      [&](std::unique_ptr<Fresh>& s) {
        s->edit.emplace(BranchEdit::copy(s->mesh, side->pin, side->side_point));
        count = s->edit->branch_vertex_count();
      });
  row("copy (BranchEdit::copy)", count, t, 1.4, 30);
  t = median_seconds(
      g_runs,
      [&] {
        auto f = fresh(model);
        f->edit.emplace(BranchEdit::copy(f->mesh, side->pin, side->side_point));
        return f;
      },
      [&](std::unique_ptr<Fresh>& s) {
        s->edit->move_to(s->mesh, s->journal, *target);
        s->edit->paste(s->mesh, s->journal);
      });
  row("clone (move_to + paste of a copy)", count, t, 1.2, 30);
}

// A 1000 x 800 perspective camera at `eye` looking at `target` (row-major,
// as tests/cpp/sculpt_helpers.h).
Camera camera_at(const Vec& eye, const Vec& target) {
  Vec up(0, 1, 0);
  const Vec f = (target - eye).normalized();
  if (std::abs(OpenMesh::dot(f, up)) > 0.9) up = Vec(0, 0, 1);
  const Vec s = OpenMesh::cross(f, up).normalized(), u = OpenMesh::cross(s, f);
  const std::array<double, 16> view{s[0],  s[1],  s[2],  -OpenMesh::dot(s, eye), u[0], u[1], u[2], -OpenMesh::dot(u, eye),
                                    -f[0], -f[1], -f[2], OpenMesh::dot(f, eye),  0,    0,    0,    1};
  const double fovy = 0.8, aspect = 1.25, n = 0.01, fa = 1000, t = 1 / std::tan(fovy / 2);
  const std::array<double, 16> proj{t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (fa + n) / (n - fa), 2 * fa * n / (n - fa),
                                    0,          0, -1, 0};
  return make_camera(view, proj, 1000, 800);
}

// Picking: the index build (a sync after a topology change), its refit (a
// sync after moves) and one pick_vertex at random screen points on the
// model (rays that hit it), timed one by one so the slow tail shows; points
// beside the silhouette take the O(V) projection path, shown apart.
void picking(const Mesh& model) {
  Mesh mesh = model;
  Vec lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
  for (VH v : mesh.poly().vertices()) lo.minimize(mesh.point(v)), hi.maximize(mesh.point(v));
  const Vec centre = 0.5 * (lo + hi);
  const double size = (hi - lo).norm();
  const Camera cam = camera_at(centre + Vec(0, 0, 1.5 * size), centre);
  PickIndex index;
  struct Ref {
    Mesh* mesh;
  };
  Timing t = median_seconds(
      g_runs, [&] { mesh.topology_changed(); return Ref{&mesh}; }, [&](Ref& r) { index.sync(*r.mesh); });
  info("pick index build (sync after topology)", mesh.n_faces(), t, "faces; paper: none");
  t = median_seconds(
      g_runs, [&] { mesh.set_point(VH(0), mesh.point(VH(0))); return Ref{&mesh}; },
      [&](Ref& r) { index.sync(*r.mesh); });
  info("pick index refit (sync after moves)", mesh.n_faces(), t, "faces; paper: none");
  // Screen box of the model, random points in it, split into hits and misses.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (VH v : mesh.poly().vertices()) {
    const ScreenPoint p = project(cam, mesh.point(v));
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  std::vector<std::array<double, 2>> on, off;
  while (on.size() < 20000 && on.size() + off.size() < 200000) {
    const double x = ux(rng), y = uy(rng);
    (pick_surface(mesh, index, cam, x, y) ? on : off).push_back({x, y});
  }
  std::size_t found = 0;
  std::vector<double> each;
  const double c0 = thread_cpu_seconds();
  const auto t0 = clock_type::now();
  for (const auto& p : on) {
    const auto ti = clock_type::now();
    found += pick_vertex(mesh, index, cam, p[0], p[1], 40).has_value();
    each.push_back(seconds_since(ti));
  }
  const Timing per_pick{seconds_since(t0) / double(on.size()), (thread_cpu_seconds() - c0) / double(on.size())};
  row_abs("one pick (pick_vertex, on the model)", mesh.n_vertices(), per_pick, 1e-4, "none");
  std::sort(each.begin(), each.end());
  const std::size_t slow = std::size_t(each.end() - std::upper_bound(each.begin(), each.end(), 1e-3));
  std::printf("  (mean of %zu picks at random points over the model; %zu found a visible vertex within 40 px; "
              "median %.4f ms, 99th percentile %.4f ms, %zu over 1 ms; screen box %.0fx%.0f px)\n",
              on.size(), found, 1e3 * each[each.size() / 2], 1e3 * each[each.size() * 99 / 100], slow, x1 - x0,
              y1 - y0);
  if (!off.empty()) {
    off.resize(std::min<std::size_t>(off.size(), 2000));
    const double c1 = thread_cpu_seconds();
    const auto t1 = clock_type::now();
    for (const auto& p : off) found += pick_vertex(mesh, index, cam, p[0], p[1], 40).has_value();
    info("one pick (off the model: O(V) path)", mesh.n_vertices(),
         Timing{seconds_since(t1) / double(off.size()), (thread_cpu_seconds() - c1) / double(off.size())},
         "beside the silhouette: every vertex projected");
  }
}

// The scaling check: the same ~1k-vertex branch deleted from a tube of
// ~40k and of ~400k vertices (same cross-section, 10x the length), with
// array headroom as in a session and, apart, on plain copies (whose first
// new vertex reallocates every array: O(mesh)).
void scaling() {
  const std::uint32_t spines = 40;
  const double radius = 1, spacing = 2 * M_PI * radius / spines;
  Timing times[2][2];
  std::size_t sizes[2] = {0, 0}, removed[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::uint32_t loops = k == 0 ? 1000 : 10000;
    const double length = spacing * (loops + 1);
    Mesh tube;
    const std::vector<Vec> curve{Vec(0, 0, 0), Vec(length, 0, 0)};
    const std::vector<double> radii{radius, radius};
    ShapeOptions so;
    so.spines = spines;
    so.loop_spacing = spacing;
    create_shape(tube, nullptr, curve, radii, so);
    // The branch: at the middle, along the normal, a quarter of the perimeter wide.
    const VH v(int(*nearest_vertex(tube, Vec(0.5 * length, 2 * radius, 0))));
    const Vec p = tube.point(v), nrm = vertex_normal(tube, v);
    BranchOptions bo;
    bo.loop_spacing = 0.1;
    const double width = 0.5 * M_PI * radius, blen = 5.0;
    std::vector<Vec> bcurve;
    for (int i = 0; i <= 8; ++i) bcurve.push_back(p + (blen * i / 8.0) * nrm);
    const BranchResult br = create_branch(tube, nullptr, v, bcurve, width, bo);
    const Vec tip = tube.point(VH(int(br.poles[0])));
    // Pin: the branch vertex nearest a point 10% of the way out.
    VH pin;
    double best = 1e300;
    const Vec at = p + 0.1 * blen * nrm;
    for (std::uint32_t i = br.first_vertex; i < br.first_vertex + br.vertex_count; ++i)
      if (!is_pole(tube, VH(int(i))) && (tube.point(VH(int(i))) - at).norm() < best)
        best = (tube.point(VH(int(i))) - at).norm(), pin = VH(int(i));
    (void)tube.structure();
    sizes[k] = tube.n_vertices();
    for (int headroom = 1; headroom >= 0; --headroom) {
      g_headroom = headroom;
      times[k][headroom] = median_seconds(
          g_runs, [&] { return fresh(tube); },
          [&](std::unique_ptr<Fresh>& s) { removed[k] = delete_branch(s->mesh, &s->journal, pin, tip).removed_vertices; });
    }
    g_headroom = true;
  }
  const double ratio = times[1][1].wall / times[0][1].wall;
  std::printf("\nscaling: deleting the same branch (delete_branch, median of %d) from a small and a 10x larger tube\n",
              g_runs);
  for (int k = 0; k < 2; ++k)
    std::printf("  %6zu-vertex PAM: %zu vertices removed in %.3f ms (cpu %.3f ms); on a plain copy (arrays "
                "reallocated by the first new vertex) %.3f ms\n",
                sizes[k], removed[k], 1e3 * times[k][1].wall, 1e3 * times[k][1].cpu, 1e3 * times[k][0].wall);
  const bool met = ratio <= 3;
  g_all_met = g_all_met && met;
  std::printf("  ratio %.2fx (cpu %.2fx; plain copies %.2fx)  goal <= 3x: %s\n", ratio,
              times[1][1].cpu / times[0][1].cpu, times[1][0].wall / times[0][0].wall, met ? "met" : "NOT met");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) g_runs = std::max(1, std::atoi(argv[1]));
  const std::string only = argc > 2 ? argv[2] : "";
  auto wanted = [&](const char* section) { return only.empty() || only == section; };
  std::printf("bench_sculpt: §6 tools; paper = the 5th-generation iPad timings of §6 (armadillo PAM, 37604 "
              "vertices)\n");
  std::optional<Model> model;
  if (wanted("create") || wanted("detach") || wanted("edit") || wanted("pick")) {
    const auto t0 = clock_type::now();
    model = load_model(37604);
    std::printf("model: %s, %u slices -> PAM of %zu vertices, %zu faces (paper: 37604 vertices)\n"
                "  (slices tried: vertices: %s; %.1f s)\n",
                model->name.c_str(), model->slices, model->pam.n_vertices(), model->pam.n_faces(),
                model->search.c_str(), seconds_since(t0));
  }
  std::printf("each figure: median of %d runs, each on a fresh copy of the model, journal recording included\n",
              g_runs);
  if (double load[3]; getloadavg(load, 3) == 3)
    std::printf("machine load average %.1f on %u hardware threads (wall clock above cpu time: waiting for a core)\n",
                load[0], std::thread::hardware_concurrency());
  header();
  if (wanted("shape")) shape_from_stroke();
  if (wanted("create")) branch_creation(model->pam);
  if (wanted("detach")) detach_and_delete(model->pam);
  if (wanted("edit")) reposition_copy_clone(model->pam);
  if (wanted("pick")) picking(model->pam);
  if (wanted("scaling")) scaling();
  std::printf("\ngoals %s\n", g_all_met ? "met" : "NOT all met");
  return g_all_met ? 0 : 1;
}
