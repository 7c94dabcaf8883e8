// cli/scripted_modelling.cpp — a creature grown by scripted touch strokes
// (§6), every step one journal step, all through pam.h.
#include "scripted_modelling.h"

#include "common.h"
#include "reports.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace pamesh::cli {

namespace {

// The app's camera: 1000 x 800 pixels at `eye`, looking at the origin, z up
// (row-major, OpenGL clip depth). The user turns it between strokes.
pam_camera make_camera(double ex, double ey, double ez) {
  pam_camera c;
  pam_camera_init(&c);
  double f[3] = {-ex, -ey, -ez};
  const double fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (double& x : f) x /= fl;
  double s[3] = {f[1], -f[0], 0};  // f x (0, 0, 1)
  const double sl = std::hypot(s[0], s[1]);
  for (double& x : s) x /= sl;
  const double u[3] = {s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
  const double e[3] = {ex, ey, ez};
  auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const double view[16] = {s[0],  s[1],  s[2],  -dot(s, e), u[0], u[1], u[2], -dot(u, e),
                           -f[0], -f[1], -f[2], dot(f, e),  0,    0,    0,    1};
  const double n = 0.1, far = 100, t = 1 / std::tan(0.4), aspect = 1.25;
  const double proj[16] = {t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (far + n) / (n - far), 2 * far * n / (n - far),
                           0, 0, -1, 0};
  for (int i = 0; i < 16; ++i) c.view[i] = view[i], c.projection[i] = proj[i];
  c.width = 1000;
  c.height = 800;
  return c;
}

// Screen position of a model point.
std::array<double, 2> project(const pam_camera& c, const double p[3]) {
  double v[4], q[4];
  for (int r = 0; r < 4; ++r) v[r] = c.view[4 * r] * p[0] + c.view[4 * r + 1] * p[1] + c.view[4 * r + 2] * p[2] + c.view[4 * r + 3];
  for (int r = 0; r < 4; ++r)
    q[r] = c.projection[4 * r] * v[0] + c.projection[4 * r + 1] * v[1] + c.projection[4 * r + 2] * v[2] + c.projection[4 * r + 3] * v[3];
  return {(q[0] / q[3] + 1) * 0.5 * c.width, (1 - q[1] / q[3]) * 0.5 * c.height};
}

// A stroke of n samples from (x0, y0) to (x1, y1) bending by `bend` pixels
// sideways at its middle, over `seconds`.
std::vector<pam_touch> stroke(double x0, double y0, double x1, double y1, double bend, double seconds, int n = 24) {
  std::vector<pam_touch> s;
  const double dx = x1 - x0, dy = y1 - y0, len = std::hypot(dx, dy);
  for (int i = 0; i < n; ++i) {
    const double a = double(i) / (n - 1), b = bend * 4 * a * (1 - a);
    s.push_back({x0 + a * dx - b * dy / len, y0 + a * dy + b * dx / len, a * seconds});
  }
  return s;
}

bool point_of(const pam_mesh* m, std::uint32_t v, double p[3]) {
  std::size_t n = 0;
  if (pam_mesh_get_positions(nullptr, 0, &n, m) != PAM_OK || v >= n) return false;
  std::vector<double> all(3 * n);
  if (pam_mesh_get_positions(all.data(), n, &n, m) != PAM_OK) return false;
  for (int k = 0; k < 3; ++k) p[k] = all[3 * v + k];
  return true;
}

bool step(const char* what, pam_status st, const pam_sculpt_result* r = nullptr) {
  if (st != PAM_OK) {
    print_error(std::string("scripted modelling: ") + what, st);
    return false;
  }
  std::printf("  %s", what);
  if (r && r->vertex_count) std::printf(": %u new vertices", r->vertex_count);
  if (r && r->pole_count) std::printf(", %u pole%s", r->pole_count, r->pole_count > 1 ? "s" : "");
  if (r && r->extended) std::printf(", extended a pole");
  if (r && r->removed_vertices) std::printf(": %llu vertices removed", (unsigned long long)r->removed_vertices);
  std::printf("\n");
  return true;
}

pam_sculpt_result result() {
  pam_sculpt_result r{};
  r.struct_size = sizeof r;
  return r;
}

struct GestureDeleter {
  void operator()(pam_gesture* g) const { pam_gesture_destroy(g); }
};
using GesturePtr = std::unique_ptr<pam_gesture, GestureDeleter>;

// Two fingers at frame i of n: each finger moves on a straight line from its
// first to its last sample, turned about their common midpoint by `twist`
// radians in all (screen y is down, so a positive twist turns clockwise).
std::array<pam_touch, 2> fingers_at(const std::array<pam_touch, 2>& first, const std::array<pam_touch, 2>& last,
                                    double twist, int i, int n) {
  const double a = double(i) / n;
  std::array<pam_touch, 2> f;
  for (int k = 0; k < 2; ++k)
    f[k] = {first[k].x + a * (last[k].x - first[k].x), first[k].y + a * (last[k].y - first[k].y),
            first[k].t + a * (last[k].t - first[k].t)};
  const double cx = 0.5 * (f[0].x + f[1].x), cy = 0.5 * (f[0].y + f[1].y), c = std::cos(a * twist),
               sn = std::sin(a * twist);
  for (pam_touch& t : f) {
    const double dx = t.x - cx, dy = t.y - cy;
    t.x = cx + c * dx - sn * dy;
    t.y = cy + sn * dx + c * dy;
  }
  return f;
}

// Drives a gesture as the app does: `begin` starts it, then one update per
// frame (n frames; `update` applies frame i), after each asking which
// vertices changed (what the app re-uploads), then end — one journal step.
template <class Begin, class Update>
bool run_gesture(const char* what, Begin begin, int frames, Update update) {
  pam_gesture* raw = nullptr;
  if (const pam_status begun = begin(&raw); begun != PAM_OK) {
    print_error(std::string("scripted modelling: ") + what, begun);
    return false;
  }
  GesturePtr gesture(raw);
  std::uint64_t stamp = 0;
  std::size_t most = 0;
  for (int i = 1; i <= frames; ++i) {
    pam_status st = update(gesture.get(), i);
    std::size_t changed = 0;
    if (st == PAM_OK) st = pam_gesture_get_changed(nullptr, nullptr, nullptr, 0, &changed, &stamp, gesture.get(), stamp);
    if (st != PAM_OK) {
      print_error(std::string("scripted modelling: ") + what, st);
      return false;  // the guard cancels: the mesh is as before the gesture
    }
    most = std::max(most, changed);
  }
  pam_gesture_result r{};
  r.struct_size = sizeof r;
  if (const pam_status st = pam_gesture_end(&r, gesture.get()); st != PAM_OK) {
    print_error(std::string("scripted modelling: ") + what, st);
    return false;
  }
  std::printf("  %s: %llu vertices moved over %d frames (at most %zu re-uploaded a frame)", what,
              (unsigned long long)r.moved_vertices, frames, most);
  if (r.mirrored) std::printf(", mirrored");
  if (r.refined) std::printf(", %u regions refined (%u new vertices)", r.refined, r.new_vertices);
  std::printf("\n");
  return true;
}

}  // namespace

bool demo_scripted_modelling(const std::filesystem::path& dir, std::size_t& written) {
  std::printf("\n== sculpted creature (§6 tools driven by scripted touch strokes)\n");
  const pam_camera cam = make_camera(0, -16, 0);
  pam_mesh* raw = nullptr;
  if (!step("empty canvas", pam_mesh_create_empty(&raw))) return false;
  MeshPtr mesh(raw);
  pam_mesh* m = mesh.get();

  // Body: two fingers drawn left to right, 70 pixels apart, a little arched.
  pam_shape_options shape;
  pam_shape_options_init(&shape);
  shape.spines = 24;
  const auto top = stroke(230, 370, 770, 370, -20, 0.8), bottom = stroke(230, 450, 770, 450, -20, 0.8);
  pam_sculpt_result r = result();
  if (!step("body from a two-finger stroke",
            pam_sculpt_create_shape_from_touches(&r, m, &cam, top.data(), top.size(), bottom.data(), bottom.size(), 0,
                                                 &shape),
            &r))
    return false;
  const std::uint32_t tail_pole = r.poles[0], head_pole = r.poles[1];
  double head[3], tail[3];
  if (!point_of(m, head_pole, head) || !point_of(m, tail_pole, tail)) return false;

  // Legs: strokes from the underside near each end, down the screen; the
  // mirror plane y = 0 grows the far-side twin of each.
  const pam_plane mirror = {{0, 0, 0}, {0, 1, 0}};
  pam_branch_options branch;
  pam_branch_options_init(&branch);
  branch.pick_pixels = 60;
  std::uint32_t front_leg_pole = 0;
  for (double x : {0.62, -0.62}) {
    const double body_x = x * 0.5 * (head[0] - tail[0]) + 0.5 * (head[0] + tail[0]);
    const double at[3] = {body_x, -0.62, -0.3};
    const auto s = project(cam, at);
    const auto leg = stroke(s[0], s[1], s[0] + (x > 0 ? 20 : -20), s[1] + 190, x > 0 ? 15 : -15, 0.25);
    if (!step(x > 0 ? "front legs (mirrored)" : "hind legs (mirrored)",
              pam_sculpt_branch_from_stroke(&r, m, &cam, leg.data(), leg.size(), &branch, &mirror), &r))
      return false;
    if (x > 0) front_leg_pole = r.poles[0];
  }

  // Head and tail: strokes that start on the poles extend the body; the
  // camera turns to face each end first.
  const pam_camera front = make_camera(9, -13, 2), rear = make_camera(-9, -13, 2);
  const auto h = project(front, head), t = project(rear, tail);
  const auto neck = stroke(h[0], h[1], h[0] + 60, h[1] - 140, 25, 0.3);
  if (!step("neck and head extended from the front pole",
            pam_sculpt_branch_from_stroke(&r, m, &front, neck.data(), neck.size(), &branch, nullptr), &r))
    return false;
  const auto tail_stroke = stroke(t[0], t[1], t[0] - 150, t[1] - 60, -30, 0.4);
  if (!step("tail extended from the back pole",
            pam_sculpt_branch_from_stroke(&r, m, &rear, tail_stroke.data(), tail_stroke.size(), &branch, nullptr),
            &r))
    return false;

  // A horn on the back, then deleted again (a long swipe across it).
  const double back[3] = {0.1 * (head[0] - tail[0]), -0.5, 0.45};
  const auto b = project(cam, back);
  const auto horn = stroke(b[0], b[1], b[0] + 10, b[1] - 120, 0, 0.2);
  if (!step("a horn on the back",
            pam_sculpt_branch_from_stroke(&r, m, &cam, horn.data(), horn.size(), &branch, nullptr), &r))
    return false;
  double horn_tip[3];
  if (!point_of(m, r.poles[0], horn_tip)) return false;
  const double horn_mid[3] = {0.75 * back[0] + 0.25 * horn_tip[0], 0.75 * back[1] + 0.25 * horn_tip[1],
                              0.75 * back[2] + 0.25 * horn_tip[2]};
  std::uint32_t pin = 0;
  int found = 0;
  if (!step("pin on the horn", pam_sculpt_nearest_vertex(&pin, &found, m, horn_mid)) || !found) return false;
  if (!step("horn deleted at the pin", pam_sculpt_delete_branch(&r, m, pin, horn_tip, nullptr), &r)) return false;

  // A second pair of legs cloned from the first front leg, in the middle.
  double leg_tip[3], leg_root[3];
  if (!point_of(m, front_leg_pole, leg_tip)) return false;
  const double front_x = 0.62 * 0.5 * (head[0] - tail[0]) + 0.5 * (head[0] + tail[0]);
  const double root_guess[3] = {front_x, -0.62, -0.3};
  std::uint32_t root = 0;
  if (pam_sculpt_nearest_vertex(&root, &found, m, root_guess) != PAM_OK || !point_of(m, root, leg_root)) return false;
  const double leg_mid[3] = {0.8 * leg_root[0] + 0.2 * leg_tip[0], 0.8 * leg_root[1] + 0.2 * leg_tip[1],
                             0.8 * leg_root[2] + 0.2 * leg_tip[2]};
  if (pam_sculpt_nearest_vertex(&pin, &found, m, leg_mid) != PAM_OK) return false;
  pam_branch_edit* edit = nullptr;
  if (!step("copy the front leg", pam_branch_edit_copy(&edit, m, pin, leg_tip))) return false;
  const double middle[3] = {0.5 * (head[0] + tail[0]) + 0.05, -0.62, -0.3};
  std::uint32_t target = 0;
  bool cloned = pam_sculpt_nearest_vertex(&target, &found, m, middle) == PAM_OK &&
                step("clone it in the middle (mirrored)", pam_branch_edit_move_to(edit, target, &mirror)) &&
                step("rotate the clone", pam_branch_edit_rotate(edit, 0.3)) &&
                step("paste the clones", pam_branch_edit_paste(&r, edit));
  pam_branch_edit_destroy(edit);
  if (!cloned) return false;

  // §6 "Branch deformation" and "Sculpting and Smoothing" as gestures, each
  // one journal step. The tail: a pivot at its root (the pin inferred on the
  // body), two fingers twisting and spreading raise and lengthen it; dynamic
  // resolution refines where its spine edges stretched.
  pam_gesture_options gopts;
  pam_gesture_options_init(&gopts);
  gopts.pick_pixels = 60;
  gopts.target_edge_length = 0.3;
  const auto root_px = project(cam, tail);
  const pam_touch pivot = {root_px[0] - 25, root_px[1], 0};
  const std::array<pam_touch, 2> tail_first = {pam_touch{pivot.x - 40, pivot.y, 0}, pam_touch{pivot.x + 40, pivot.y, 0}},
                                 tail_last = {pam_touch{pivot.x - 52, pivot.y, 0.5}, pam_touch{pivot.x + 52, pivot.y, 0.5}};
  if (!run_gesture("tail raised and lengthened (a two-finger twist and spread at its root)",
                   [&](pam_gesture** out) { return pam_gesture_begin_pose(out, m, &cam, nullptr, &pivot, tail_first.data(), &gopts); },
                   30,
                   [&](pam_gesture* gs, int i) {
                     const auto f = fingers_at(tail_first, tail_last, 0.45, i, 30);
                     return pam_gesture_update_touches(gs, f.data());
                   }))
    return false;
  gopts.target_edge_length = 0;

  // A bump on the near flank: both fingers on the model, gathering; mirror
  // mode (y = 0) raises its twin on the far flank in the same gesture.
  gopts.use_mirror = 1;
  gopts.mirror = mirror;
  const double back_spot[3] = {0.5 * (head[0] + tail[0]) + 0.15 * (head[0] - tail[0]), -0.5, 0.3};
  const auto bs = project(cam, back_spot);
  const std::array<pam_touch, 2> bump_first = {pam_touch{bs[0] - 22, bs[1], 0}, pam_touch{bs[0] + 22, bs[1], 0}},
                                 bump_last = {pam_touch{bs[0] - 8, bs[1], 0.4}, pam_touch{bs[0] + 8, bs[1], 0.4}};
  if (!run_gesture("bumps on both flanks (two fingers on the model, gathering; mirrored)",
                   [&](pam_gesture** out) { return pam_gesture_begin_sculpt(out, m, &cam, bump_first.data(), &gopts); }, 24,
                   [&](pam_gesture* gs, int i) {
                     const auto f = fingers_at(bump_first, bump_last, 0, i, 24);
                     return pam_gesture_update_touches(gs, f.data());
                   }))
    return false;

  // The belly widened: both fingers off the model, above and below the
  // body between the front and middle legs, spreading — the rib loops there
  // are scaled about their centres.
  const double belly[3] = {0.3 * 0.5 * (head[0] - tail[0]) + 0.5 * (head[0] + tail[0]), -0.62, 0};
  const auto bl = project(cam, belly);
  const std::array<pam_touch, 2> belly_first = {pam_touch{bl[0], bl[1] - 95, 0}, pam_touch{bl[0], bl[1] + 95, 0}},
                                 belly_last = {pam_touch{bl[0], bl[1] - 115, 0.4}, pam_touch{bl[0], bl[1] + 115, 0.4}};
  gopts.use_mirror = 0;
  if (!run_gesture("the belly widened (two fingers off the model, spreading)",
                   [&](pam_gesture** out) { return pam_gesture_begin_sculpt(out, m, &cam, belly_first.data(), &gopts); }, 24,
                   [&](pam_gesture* gs, int i) {
                     const auto f = fingers_at(belly_first, belly_last, 0, i, 24);
                     return pam_gesture_update_touches(gs, f.data());
                   }))
    return false;

  // Patting the bumps smoother again, four pats (mirrored too).
  gopts.use_mirror = 1;
  const pam_touch tap = {bs[0], bs[1], 0};
  if (!run_gesture(
          "the bumps patted smoother (four pats)",
          [&](pam_gesture** out) { return pam_gesture_begin_pat(out, m, &cam, &tap, 50, &gopts); }, 4,
          [](pam_gesture* gs, int i) { return pam_gesture_update_pats(gs, std::uint32_t(i)); }))
    return false;

  pam_violation v{};
  v.struct_size = sizeof v;
  if (pam_mesh_validate(&v, m, nullptr) != PAM_OK) {
    std::fprintf(stderr, "pamesh: the sculpted creature is not a valid PAM: %s\n", v.message);
    return false;
  }
  bool ok = print_summary(m, /*list_skeleton=*/false);
  for (const char* f : {"sculpted_creature.obj", "sculpted_creature.glb"}) {
    const std::string path = (dir / f).string();
    const std::string name(f);
    const pam_status ws = name.ends_with(".obj") ? pam_mesh_save(m, path.c_str())
                                                 : pam_mesh_export_gltf(m, path.c_str(), nullptr);
    if (ws != PAM_OK) {
      print_error("cannot write " + path, ws);
      ok = false;
    } else {
      ++written;
    }
  }
  return ok;
}

}  // namespace pamesh::cli
