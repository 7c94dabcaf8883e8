// bench/bench_sculpt_gestures — the §6 posing gesture (libpam/sculpt/
// pose_gesture.h) on "a PAM representation of the Armadillo model at 37604
// vertices", beside the paper's iPad figures (§6 "Branch deformation":
// "Deformations are performed at 56-60 fps for 20000 vertices", "Segment
// computation takes 0.1 sec. for 20000 vertices", "Rib rotation takes
// 0.01 sec. for 15000 vertices in the transition area").
// Goals (issue #13): a posing update moving ~20k vertices under 1 ms, the
// segmentation (begin) of 20k under 3 ms, rib rotation over a 15k-vertex
// transition under 0.3 ms, finding the brush's ~5000 vertices under 0.7 ms,
// and no allocation in any steady-state update (counted by the replaced
// global operator new below). Also the sculpt brush, the contour
// (libpam/sculpt/contour_gesture.h) and patting on ~5000 vertices beside
// §6's "5000 vertices affected by sculpting are determined within 0.02
// sec. Deformations are carried on at 58-60 fps".
//
// Input: ../shared/data/armadillo_29170_odedstein.obj converted (§4,
// automatic constraints) at the slice count giving about 37.6k vertices;
// without it a generated creature stands in and the output says so.
// PAMESH_DATA overrides the folder. Pin and pivot: among the rib loops with
// a side of 15k-30k vertices and the nodes on that side, a pair whose
// transition area holds 15k vertices (within 5 %) with the most of them on
// the chain loops rib rotation turns (then: moving nearest 20k).
// Figures are medians.
// Usage: bench_sculpt_gestures [runs]   (runs default 101)
#include "convert/auto_constraints.h"
#include "convert/convert_mesh.h"
#include "convert/scalar_field.h"
#include "convert/triangle_topology.h"
#include "examples/implicit_creature.h"
#include "io/mesh_files.h"
#include "journal/journal.h"
#include "mesh/normals.h"
#include "sculpt/pick.h"
#include "sculpt/brush_gesture.h"
#include "sculpt/contour_gesture.h"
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

  auto vertex_of = [&](std::uint32_t node) {
    for (std::uint32_t v = 0; v < sk.vertex_node.size(); ++v)
      if (sk.vertex_node[v] == node) return v;
    return 0u;
  };
  // Pin and pivot: the transition area nearest 15k vertices (issue #13's
  // "rib rotation of a 15k-vertex transition area"), then the moving part
  // nearest 20k.
  std::uint32_t pin = 0, pivot = 0;
  PoseGesture g;
  {
    double best = 1e300;
    for (std::uint32_t n = 0; n < sk.node_count(); ++n) {
      if (sk.node_kind[n] != NodeKind::Loop) continue;
      for (auto [a, b] : sk.arcs) {
        if (a == b || (a != n && b != n)) continue;
        const std::vector<std::uint8_t> side = side_nodes(sk, n, a == n ? b : a);
        double count = 0;
        for (std::uint32_t k = 0; k < sk.node_count(); ++k)
          if (side[k]) count += sk.node_vertex_count[k];
        if (count < 15000 || count > 30000) continue;
        for (std::uint32_t q = 0; q < sk.node_count(); ++q) {
          if (!side[q] || sk.node_kind[q] == NodeKind::Pole) continue;
          try {
            g.begin(mesh, vertex_of(n), vertex_of(q));
          } catch (const std::exception&) {
            continue;
          }
          // Within 5 % of 15k, the most vertices on the chain loops that rib
          // rotation turns (not a transition of side branches).
          double chain_vertices = 0;
          for (std::size_t i = 1; i + 1 < g.chain().size(); ++i) chain_vertices += sk.node_vertex_count[g.chain()[i]];
          const double score = 10 * std::max(0.0, std::abs(double(g.transition().size()) - 15000) - 750) -
                               chain_vertices + 0.01 * std::abs(double(g.affected().size()) - 20000);
          g.cancel();
          if (score < best) best = score, pin = n, pivot = q;
        }
      }
    }
  }
  g.begin(mesh, vertex_of(pin), vertex_of(pivot));
  const std::size_t affected = g.affected().size(), transition = g.transition().size();
  std::size_t chain_vertices = 0;
  for (std::size_t i = 1; i + 1 < g.chain().size(); ++i) chain_vertices += sk.node_vertex_count[g.chain()[i]];
  g.cancel();
  std::printf("pin node %u, pivot node %u: %zu vertices move (%zu in the transition area, %zu of them on the %zu "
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
  std::printf("update, %6zu vertices (rib rotation off)%8.3f ms  %8.1f ms      %8.0fx   < 1 ms\n", affected,
              1e3 * upd_off, 1e3 / 58, (1.0 / 58) / upd_off);
  std::printf("segmentation (begin), %6zu vertices     %8.3f ms  %8.1f ms      %8.0fx   < 3 ms\n", affected,
              1e3 * seg_s, 100.0, 0.1 / seg_s);
  std::printf("rib rotation, %6zu-vertex transition area %6.3f ms  %8.1f ms      %8.0fx   < 0.3 ms\n",
              transition, 1e3 * rib_s, 10.0, rib_s > 0 ? 0.01 / rib_s : 0.0);
  std::printf("  (update with minus without rib rotation; %zu of the transition's vertices on the chain loops "
              "it turns)\n",
              chain_vertices);
  std::printf("allocations per steady-state update      %8.2f (rib rotation on), %.2f (off)  0 (paper: n/a)  goal 0\n",
              double(alloc_on) / runs, double(alloc_off) / runs);
  std::printf("(the counter is live: one begin makes %zu allocations)\n", begin_allocations);
  std::printf("end (one journal step)                   %8.3f ms  (no paper figure)\n", 1e3 * median(ends));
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
  // Contour (§6: "The PAM structure makes it easy to find the rib loops
  // that are closest to the touch points and affected by the contouring"):
  // both sides at the brush centre's loop, the reach bisected for ~5000
  // vertices.
  ContourGesture contour;
  const Vec zero(0, 0, 0);
  // Whole loops join at once, so the reach is bisected at the brush centre
  // and at every other rib loop, and the centre and reach with the count
  // nearest 5000 kept.
  std::uint32_t contour_centre = centre;
  ContourOptions contour_options;
  {
    std::vector<std::uint32_t> candidates{centre};
    for (std::uint32_t node = 0; node < sk.node_count(); node += 2)
      if (sk.node_kind[node] == NodeKind::Loop) candidates.push_back(vertex_of(node));
    double best_err = 1e300;
    for (std::uint32_t c : candidates) {
      double c_lo = 0, c_hi = r_hi;
      for (int i = 0; i < 30; ++i) {
        ContourOptions o;
        o.reach = 0.5 * (c_lo + c_hi);
        contour.begin(mesh, c, zero, zero, o);
        const std::size_t n = contour.affected().size();
        contour.cancel();
        (n < 5000 ? c_lo : c_hi) = o.reach;
        if (const double err = std::abs(double(n) - 5000); err < best_err)
          best_err = err, contour_centre = c, contour_options = o;
      }
    }
  }
  std::vector<double> contour_begin, contour_update;
  std::size_t contour_n = 0, contour_alloc = 0;
  for (int r = 0; r < runs; ++r) {
    t0 = clock_type::now();
    contour.begin(mesh, contour_centre, zero, zero, contour_options);
    contour_begin.push_back(seconds_since(t0));
    contour_n = contour.affected().size();
    contour.update(1.0);
    const std::size_t a = g_allocations.load();
    t0 = clock_type::now();
    contour.update(1 + 0.02 * (1 + r % 7));
    const double dt = seconds_since(t0);
    contour_alloc += g_allocations.load() - a;
    contour_update.push_back(dt);
    contour.cancel();
  }
  // Patting (§6 "A patting gesture is used for smoothing"): the touch form
  // under a camera looking at the brush centre along its normal, the pick
  // radius chosen so the brush holds about as many vertices as above.
  const Vec pc = mesh.point(VH(int(centre)));
  const Vec nc = vertex_normal(mesh, VH(int(centre)));
  const double eye_distance = 4 * radius;
  Camera camera;
  {
    const Vec eye = pc + eye_distance * nc, f = -nc;
    Vec up(0, 1, 0);
    if (std::abs(OpenMesh::dot(f, up)) > 0.9) up = Vec(0, 0, 1);
    const Vec sx = OpenMesh::cross(f, up).normalized(), u = OpenMesh::cross(sx, f);
    const std::array<double, 16> view{sx[0], sx[1], sx[2], -OpenMesh::dot(sx, eye), u[0], u[1], u[2],
                                      -OpenMesh::dot(u, eye), -f[0], -f[1], -f[2], OpenMesh::dot(f, eye),
                                      0, 0, 0, 1};
    const double t = 1 / std::tan(0.4), n = 0.01 * eye_distance, fa = 100 * eye_distance;
    const std::array<double, 16> projection{t / 1.25, 0, 0, 0, 0, t, 0, 0, 0, 0, (fa + n) / (n - fa),
                                            2 * fa * n / (n - fa), 0, 0, -1, 0};
    camera = make_camera(view, projection, 1000, 800);
  }
  PickIndex index;
  PatGesture pat;
  // Pixels for `radius` on the view plane through the centre.
  const double pixels = radius / (on_view_plane(camera, 501, 400, pc) - on_view_plane(camera, 500, 400, pc)).norm();
  std::vector<double> pat_begin, pat_update;
  std::size_t pat_n = 0, pat_alloc = 0;
  for (int r = 0; r < runs; ++r) {
    t0 = clock_type::now();
    pat.begin(mesh, index, camera, TouchSample{500, 400, 0}, pixels);
    pat_begin.push_back(seconds_since(t0));
    pat_n = pat.brush().affected().size();
    pat.update(1);
    const std::size_t a = g_allocations.load();
    t0 = clock_type::now();
    pat.update(std::uint32_t(2 + r % 5));
    const double dt = seconds_since(t0);
    pat_alloc += g_allocations.load() - a;
    pat_update.push_back(dt);
    pat.cancel();
  }

  const double brush_begin_s = median(brush_begin);
  std::printf("\nsculpt, contour, pat (median of %d)       pamesh       paper (iPad)    paper/pamesh   goal\n", runs);
  std::printf("brush: affected found (begin), %5zu     %8.3f ms  %8.1f ms      %8.0fx   < 0.7 ms\n", brush_n,
              1e3 * brush_begin_s, 20.0, 0.02 / brush_begin_s);
  std::printf("brush: bump update, %5zu vertices        %8.3f ms  %8.1f ms      %8.0fx\n", brush_n,
              1e3 * median(brush_update), 1e3 / 59, (1.0 / 59) / median(brush_update));
  std::printf("contour: loops found (begin), %5zu      %8.3f ms  %8.1f ms      %8.0fx\n", contour_n,
              1e3 * median(contour_begin), 20.0, 0.02 / median(contour_begin));
  std::printf("contour: update, %5zu vertices           %8.3f ms  %8.1f ms      %8.0fx\n", contour_n,
              1e3 * median(contour_update), 1e3 / 59, (1.0 / 59) / median(contour_update));
  std::printf("pat: begin (pick + Taubin smoothing), %5zu %6.3f ms  %8.1f ms      %8.0fx\n", pat_n,
              1e3 * median(pat_begin), 20.0, 0.02 / median(pat_begin));
  std::printf("pat: update, %5zu vertices               %8.3f ms  %8.1f ms      %8.0fx\n", pat_n,
              1e3 * median(pat_update), 1e3 / 59, (1.0 / 59) / median(pat_update));
  std::printf("allocations per update: brush %.2f, contour %.2f, pat %.2f   0 (paper: n/a)  goal 0\n",
              double(brush_alloc) / runs, double(contour_alloc) / runs, double(pat_alloc) / runs);
  std::printf("(paper figures: \"5000 vertices affected by sculpting are determined within 0.02 sec.\", updates at "
              "1/59 s, the middle of 58-60 fps)\n");

  const bool ok = upd_on < 1e-3 && seg_s < 3e-3 && rib_s < 0.3e-3 && alloc_on == 0 && alloc_off == 0 &&
                  brush_alloc == 0 && contour_alloc == 0 && pat_alloc == 0 && brush_begin_s < 0.7e-3;
  std::printf("goals %s\n", ok ? "met" : "NOT met");
  return ok ? 0 : 1;
}
