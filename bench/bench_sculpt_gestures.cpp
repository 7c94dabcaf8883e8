// bench/bench_sculpt_gestures — the §6 posing gesture (libpam/sculpt/
// pose_gesture.h) on "a PAM representation of the Armadillo model at 37604
// vertices", beside the paper's iPad figures (§6 "Branch deformation":
// "Deformations are performed at 56-60 fps for 20000 vertices", "Segment
// computation takes 0.1 sec. for 20000 vertices", "Rib rotation takes
// 0.01 sec. for 15000 vertices in the transition area").
// Goals (issue #13): a posing update moving ~20k vertices under 1 ms, the
// segmentation (begin) of 20k under 3 ms, rib rotation over a 15k-vertex
// transition under 0.3 ms, and no allocation in a steady-state update
// (counted by the replaced global operator new below). Also the sculpt
// brush (libpam/sculpt/brush_gesture.h) on ~5000 vertices beside §6's
// "5000 vertices affected by sculpting are determined within 0.02 sec.".
//
// Input: ../shared/data/armadillo_29170_odedstein.obj converted (§4,
// automatic constraints) at the slice count giving about 37.6k vertices;
// without it a generated creature stands in and the output says so.
// PAMESH_DATA overrides the folder. The pin is the rib loop with a side
// nearest 20k vertices; the pivot the node on that side whose pin -> pivot
// chain of rib loops (what rib rotation turns) holds nearest 15k vertices.
// Figures are medians.
// Usage: bench_sculpt_gestures [runs]   (runs default 101)
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"
#include "journal/journal.h"
#include "sculpt/brush_gesture.h"
#include "sculpt/pose_gesture.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

// --- allocation counter --------------------------------------------------------

namespace {
std::atomic<std::size_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t al = std::size_t(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace {

using namespace pam;
using Vec = OpenMesh::Vec3d;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::filesystem::path data_folder() {
  const char* env = std::getenv("PAMESH_DATA");
  return env ? std::filesystem::path(env) : std::filesystem::path(PAMESH_SOURCE_DIR) / ".." / "shared" / "data";
}

// Convert at slice counts chosen so the PAM comes out near `target`
// vertices (vertices grow about like slices^2).
Mesh convert_near(const TriangleMesh& t, std::uint32_t target, std::uint32_t slices, std::uint32_t& used) {
  const TriangleTopology topo = analyse_triangles(t);
  const Eigen::VectorXd f = harmonic_field(t, automatic_constraints(find_protrusions(t, topo)));
  Mesh best;
  double best_err = 1e300;
  for (int round = 0; round < 4; ++round) {
    ConvertOptions o;
    o.slices = slices;
    o.report_distance = false;
    Mesh pam = convert_to_pam(t, topo, f, o).pam;
    const double n = double(pam.n_vertices());
    const double err = std::abs(n - target) / target;
    if (err < best_err) best_err = err, best = std::move(pam), used = slices;
    if (err < 0.02) break;
    const std::uint32_t next = std::uint32_t(std::lround(slices * std::sqrt(target / n)));
    if (next == slices) break;
    slices = next;
  }
  return best;
}

// Vertices on the side of node `from` that holds node `start` (BFS over
// the skeleton without `from`). O(nodes + arcs).
std::vector<std::uint8_t> side_nodes(const Skeleton& sk, std::uint32_t from, std::uint32_t start) {
  std::vector<std::vector<std::uint32_t>> adj(sk.node_count());
  for (auto [a, b] : sk.arcs)
    if (a != b) adj[a].push_back(b), adj[b].push_back(a);
  std::vector<std::uint8_t> seen(sk.node_count(), 0);
  std::vector<std::uint32_t> queue{start};
  seen[start] = 1;
  seen[from] = 2;
  for (std::size_t i = 0; i < queue.size(); ++i)
    for (std::uint32_t m : adj[queue[i]])
      if (!seen[m]) seen[m] = 1, queue.push_back(m);
  seen[from] = 0;
  return seen;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(3, std::atoi(argv[1])) : 101;
  std::string name;
  std::uint32_t slices = 0;
  Mesh mesh;
  const std::filesystem::path path = data_folder() / "armadillo_29170_odedstein.obj";
  if (std::filesystem::exists(path)) {
    mesh = convert_near(triangles_from_polygons(read_polygons(path.string())), 37604, 250, slices);
    name = "armadillo_29170_odedstein.obj (shared data)";
  } else {
    std::printf("NOTE: %s not found: a generated creature stands in for the paper's armadillo\n",
                path.string().c_str());
    mesh = convert_near(make_creature({4, 80}), 37604, 250, slices);
    name = "generated creature";
  }
  // structure() after a topology change (begin needs it; it stays cached
  // while only positions change, so it is not part of the timed begin).
  double structure_s = 0;
  {
    Mesh copy = mesh;
    copy.topology_changed();
    const auto t = clock_type::now();
    (void)copy.structure();
    structure_s = seconds_since(t);
  }
  auto t0 = clock_type::now();
  const Skeleton& sk = mesh.structure().skeleton;
  std::printf("model: %s, %u slices -> %zu vertices, %zu skeleton nodes (structure() after a topology change "
              "%.2f ms; cached before the runs, as after any position-only edit)\n",
              name.c_str(), slices, mesh.n_vertices(), sk.node_count(), 1e3 * structure_s);

  // Pin: the rib loop with a side nearest 20k vertices.
  std::uint32_t pin = 0, side_start = 0;
  double best = 1e300;
  for (std::uint32_t n = 0; n < sk.node_count(); ++n) {
    if (sk.node_kind[n] != NodeKind::Loop) continue;
    for (auto [a, b] : sk.arcs) {
      if (a == b || (a != n && b != n)) continue;
      const std::uint32_t other = a == n ? b : a;
      const std::vector<std::uint8_t> s = side_nodes(sk, n, other);
      double count = 0;
      for (std::uint32_t k = 0; k < sk.node_count(); ++k)
        if (s[k]) count += sk.node_vertex_count[k];
      if (std::abs(count - 20000) < best) best = std::abs(count - 20000), pin = n, side_start = other;
    }
  }
  auto vertex_of = [&](std::uint32_t node) {
    for (std::uint32_t v = 0; v < sk.vertex_node.size(); ++v)
      if (sk.vertex_node[v] == node) return v;
    return 0u;
  };
  // Pivot: the node on that side whose chain pin -> pivot (the loops rib
  // rotation turns) holds nearest 15k vertices.
  const std::vector<std::uint8_t> side = side_nodes(sk, pin, side_start);
  PoseGesture g;
  std::uint32_t pivot = side_start;
  best = 1e300;
  for (std::uint32_t n = 0; n < sk.node_count(); ++n) {
    if (!side[n] || sk.node_kind[n] == NodeKind::Pole) continue;
    g.begin(mesh, vertex_of(pin), vertex_of(n));
    double on_chain = 0;
    for (std::size_t i = 1; i + 1 < g.chain().size(); ++i) on_chain += sk.node_vertex_count[g.chain()[i]];
    g.cancel();
    if (std::abs(on_chain - 15000) < best) best = std::abs(on_chain - 15000), pivot = n;
  }
  g.begin(mesh, vertex_of(pin), vertex_of(pivot));
  const std::size_t affected = g.affected().size(), transition = g.transition().size();
  std::size_t chain_vertices = 0;
  for (std::size_t i = 1; i + 1 < g.chain().size(); ++i) chain_vertices += sk.node_vertex_count[g.chain()[i]];
  g.cancel();
  std::printf("pin node %u, pivot node %u: %zu vertices move (%zu in the transition, %zu of them on the %zu "
              "chain loops that rib rotation turns)\n",
              pin, pivot, affected, transition, chain_vertices, g.chain().size() - 2);

  // Segmentation: begin (structure cached, as after the previous edit).
  std::vector<double> seg;
  std::size_t begin_allocations = 0;
  for (int r = 0; r < runs; ++r) {
    const std::size_t a = g_allocations.load();
    t0 = clock_type::now();
    g.begin(mesh, vertex_of(pin), vertex_of(pivot));
    seg.push_back(seconds_since(t0));
    begin_allocations = g_allocations.load() - a;
    g.cancel();
  }
  // Updates with and without rib rotation, a slowly turning drag.
  auto frames = [&](bool rotate, std::size_t& allocations) {
    PoseOptions o;
    o.rotate_ribs = rotate;
    g.begin(mesh, vertex_of(pin), vertex_of(pivot), o);
    std::vector<double> t;
    t.reserve(std::size_t(runs));
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    g.update(M);  // warm
    const std::size_t a0 = g_allocations.load();
    for (int r = 0; r < runs; ++r) {
      const double angle = 0.6 * std::sin(0.05 * r);
      M.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, Eigen::Vector3d(0.3, 0.9, 0.3).normalized()).toRotationMatrix();
      M.topRightCorner<3, 1>() = Eigen::Vector3d(0.01 * r, 0, 0);
      const auto s = clock_type::now();
      g.update(M);
      t.push_back(seconds_since(s));
    }
    allocations = g_allocations.load() - a0;
    g.cancel();
    return median(t);
  };
  std::size_t alloc_on = 0, alloc_off = 0;
  const double upd_on = frames(true, alloc_on), upd_off = frames(false, alloc_off);
  const double seg_s = median(seg), rib_s = std::max(0.0, upd_on - upd_off);

  // end(): one journal step (not a per-frame cost; printed for reference).
  Journal journal;
  std::vector<double> ends;
  for (int r = 0; r < std::min(runs, 21); ++r) {
    g.begin(mesh, vertex_of(pin), vertex_of(pivot));
    g.update(Eigen::Matrix4d::Identity());
    t0 = clock_type::now();
    g.end(journal);
    ends.push_back(seconds_since(t0));
    journal.undo(mesh);
  }

  std::printf("\nposing gesture (median of %d)            pamesh       paper (iPad)    paper/pamesh   goal\n", runs);
  std::printf("update, %6zu vertices (rib rotation on) %8.3f ms  %8.1f ms      %8.0fx   < 1 ms\n", affected,
              1e3 * upd_on, 1e3 / 58, (1.0 / 58) / upd_on);
  std::printf("update, %6zu vertices (rib rotation off)%8.3f ms\n", affected, 1e3 * upd_off);
  std::printf("segmentation (begin), %6zu vertices     %8.3f ms  %8.1f ms      %8.0fx   < 3 ms\n", affected,
              1e3 * seg_s, 100.0, 0.1 / seg_s);
  std::printf("rib rotation, %6zu vertices on chain loops %6.3f ms  %8.1f ms      %8.0fx   < 0.3 ms\n",
              chain_vertices, 1e3 * rib_s, 10.0, rib_s > 0 ? 0.01 / rib_s : 0.0);
  std::printf("  (update with minus without rib rotation; the transition holds %zu vertices, side branches included)\n",
              transition);
  std::printf("allocations per steady-state update      %8.2f (rib rotation on), %.2f (off)         0\n",
              double(alloc_on) / runs, double(alloc_off) / runs);
  std::printf("(the counter is live: one begin makes %zu allocations)\n", begin_allocations);
  std::printf("end (one journal step)                   %8.3f ms\n", 1e3 * median(ends));
  std::printf("(paper's update figure: 1/58 s, the middle of its 56-60 fps; its counts are 20000 and 15000 vertices)\n");

  // Sculpt brush (§6 "Sculpting and Smoothing": "5000 vertices affected by
  // sculpting are determined within 0.02 sec. Deformations are carried on
  // at 58-60 fps"): a bump whose reach holds about 5000 vertices, centred
  // on the vertex nearest the model's centroid direction +x.
  std::uint32_t centre = 0;
  {
    Vec lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
    for (auto v : mesh.poly().vertices()) lo.minimize(mesh.point(v)), hi.maximize(mesh.point(v));
    const Vec target((lo[0] + hi[0]) / 2, hi[1] - 0.35 * (hi[1] - lo[1]), hi[2]);
    double best_d = 1e300;
    for (auto v : mesh.poly().vertices())
      if (const double d = (mesh.point(v) - target).sqrnorm(); d < best_d) best_d = d, centre = std::uint32_t(v.idx());
  }
  BrushGesture brush;
  double r_lo = 0, r_hi = 0;
  {
    Vec lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
    for (auto v : mesh.poly().vertices()) lo.minimize(mesh.point(v)), hi.maximize(mesh.point(v));
    r_hi = (hi - lo).norm();
  }
  for (int i = 0; i < 40; ++i) {  // bisect the radius for ~5000 vertices
    const double r = 0.5 * (r_lo + r_hi);
    brush.begin(mesh, centre, r);
    const std::size_t n = brush.affected().size();
    brush.cancel();
    (n < 5000 ? r_lo : r_hi) = r;
  }
  const double radius = 0.5 * (r_lo + r_hi);
  std::vector<double> brush_begin, brush_update;
  std::size_t brush_n = 0, brush_alloc = 0;
  for (int r = 0; r < runs; ++r) {
    t0 = clock_type::now();
    brush.begin(mesh, centre, radius);
    brush_begin.push_back(seconds_since(t0));
    brush_n = brush.affected().size();
    brush.update(0.0);
    const std::size_t a = g_allocations.load();
    t0 = clock_type::now();
    brush.update(0.01 * (1 + r % 7));
    const double dt = seconds_since(t0);
    brush_alloc += g_allocations.load() - a;
    brush_update.push_back(dt);
    brush.cancel();
  }
  std::printf("\nsculpt brush (median of %d)               pamesh       paper (iPad)    paper/pamesh\n", runs);
  std::printf("affected vertices found (begin), %5zu    %8.3f ms  %8.1f ms      %8.0fx\n", brush_n,
              1e3 * median(brush_begin), 20.0, 0.02 / median(brush_begin));
  std::printf("bump update, %5zu vertices               %8.3f ms  %8.1f ms      %8.0fx\n", brush_n,
              1e3 * median(brush_update), 1e3 / 59, (1.0 / 59) / median(brush_update));
  std::printf("allocations per brush update             %8.2f\n", double(brush_alloc) / runs);

  const bool ok = upd_on < 1e-3 && seg_s < 3e-3 && rib_s < 0.3e-3 && alloc_on == 0 && alloc_off == 0 &&
                  brush_alloc == 0;
  std::printf("goals %s\n", ok ? "met" : "NOT met");
  return ok ? 0 : 1;
}
