// libpam/capi — the §6 gestures (pam.h "Gestures"): one pam_gesture handle
// over libpam/sculpt's posing, sculpting, contouring and patting gestures
// (each with its mirror mode and the dynamic resolution at end), the
// changed-vertex query and the whole-mesh render buffer. It checks and
// translates; libpam/sculpt and libpam/io compute.
#include "capi/boundary.h"

#include "io/render_buffer.h"
#include "mesh/normals.h"
#include "sculpt/brush_gesture.h"
#include "sculpt/camera.h"
#include "sculpt/contour_gesture.h"
#include "sculpt/dynamic_resolution.h"
#include "sculpt/pose_gesture.h"
#include "sculpt/sculpt_touch_gesture.h"

#include <array>
#include <optional>
#include <variant>

using namespace pam::capi;

namespace {

using Vec = OpenMesh::Vec3d;

// The gestures a handle can hold: the 3D and touch forms of each tool.
using Core = std::variant<pam::PoseGesture, pam::PoseTouchGesture, pam::BrushGesture, pam::SculptTouchGesture,
                          pam::PatGesture, pam::ContourGesture>;

// The gesture that owns the positions, the stamp and the changed list.
const pam::PoseGesture& base(const pam::PoseGesture& g) { return g; }
const pam::PoseGesture& base(const pam::PoseTouchGesture& g) { return g.pose(); }
const pam::BrushGesture& base(const pam::BrushGesture& g) { return g; }
const pam::SculptTouchGesture& base(const pam::SculptTouchGesture& g) { return g; }
const pam::BrushGesture& base(const pam::PatGesture& g) { return g.brush(); }
const pam::ContourGesture& base(const pam::ContourGesture& g) { return g; }

// Whether the mirrored twin is part of the gesture.
bool mirrored(const pam::PoseGesture& g) { return g.mirrored(); }
bool mirrored(const pam::BrushGesture& g) { return g.mirrored(); }
bool mirrored(const pam::ContourGesture& g) { return g.mirrored(); }
bool mirrored(const pam::SculptTouchGesture& g) {
  return g.kind() == pam::SculptKind::Bump ? g.brush().brush().mirrored() : g.contour().mirrored();
}

}  // namespace

struct pam_gesture {
  pam_mesh* mesh = nullptr;
  pam_gesture_kind kind = PAM_GESTURE_POSE;
  bool active = false;
  std::uint64_t updates = 0;
  std::uint64_t moved = 0;  // the affected count, kept for the result after end
  pam::ResolutionOptions resolution;  // target_length 0: off
  // The mesh's connectivity at begin. Mutating calls on the mesh are
  // refused while the gesture is active, but a branch edit's copy made
  // before it can still place a clone; the ids would then be stale.
  std::uint64_t topology_revision = 0;
  Core core;
};

namespace {

pam::TouchSample touch_of(const pam_touch* t, const char* name) {
  PAM_REQUIRE(t, std::string(name) + " is NULL");
  if (!std::isfinite(t->x) || !std::isfinite(t->y) || !std::isfinite(t->t))
    raise(PAM_ERR_NON_FINITE, std::string(name) + " is not finite");
  return {t->x, t->y, t->t};
}

std::array<pam::TouchSample, 2> fingers_of(const pam_touch* f) {
  PAM_REQUIRE(f, "fingers is NULL");
  return {touch_of(&f[0], "fingers[0]"), touch_of(&f[1], "fingers[1]")};
}

pam_gesture_options gesture_options(const pam_gesture_options* given) {
  const pam_gesture_options o = read_options(given);
  PAM_REQUIRE(std::isfinite(o.inferred_pin_radii) && o.inferred_pin_radii > 0,
              "options->inferred_pin_radii must be positive");
  PAM_REQUIRE(std::isfinite(o.pick_pixels) && o.pick_pixels > 0, "options->pick_pixels must be positive");
  PAM_REQUIRE(o.smooth_iterations <= 1000, "options->smooth_iterations must be at most 1000");
  PAM_REQUIRE(std::isfinite(o.target_edge_length) && o.target_edge_length >= 0 && std::isfinite(o.min_edge_length) &&
                  o.min_edge_length >= 0,
              "options->target_edge_length and min_edge_length must be 0 or positive");
  PAM_REQUIRE(o.target_edge_length == 0 || o.min_edge_length < o.target_edge_length / 2,
              "options->min_edge_length must be below target_edge_length / 2");
  PAM_REQUIRE(o.resolution_rounds >= 1 && o.resolution_rounds <= 64, "options->resolution_rounds must be 1..64");
  PAM_REQUIRE(std::isfinite(o.pat_fraction) && o.pat_fraction > 0 && o.pat_fraction <= 1,
              "options->pat_fraction must be in (0, 1]");
  PAM_REQUIRE(std::isfinite(o.contour_reach) && o.contour_reach >= 0, "options->contour_reach must be 0 or positive");
  PAM_REQUIRE(std::isfinite(o.contour_pick_pixels) && o.contour_pick_pixels >= 0,
              "options->contour_pick_pixels must be 0 or positive");
  if (o.use_mirror) {
    check_finite(o.mirror.point, 3, "options->mirror.point");
    check_finite(o.mirror.normal, 3, "options->mirror.normal");
    PAM_REQUIRE(Vec(o.mirror.normal[0], o.mirror.normal[1], o.mirror.normal[2]).norm() > 0,
                "options->mirror.normal is zero");
  }
  return o;
}

std::optional<pam::MirrorPlane> mirror_of(const pam_gesture_options& o) {
  if (!o.use_mirror) return std::nullopt;
  return pam::MirrorPlane{Vec(o.mirror.point[0], o.mirror.point[1], o.mirror.point[2]),
                          Vec(o.mirror.normal[0], o.mirror.normal[1], o.mirror.normal[2])};
}

pam::ContourOptions contour_options(const pam_gesture_options& o) {
  pam::ContourOptions c;
  c.anisotropic = o.anisotropic != 0;
  c.reach = o.contour_reach;
  c.pick_pixels = o.pick_pixels;
  c.mirror = mirror_of(o);
  return c;
}

pam::PoseOptions pose_options(const pam_gesture_options& o) {
  pam::PoseOptions p;
  p.rotate_ribs = o.rotate_ribs != 0;
  p.inferred_pin_radii = o.inferred_pin_radii;
  p.pick_pixels = o.pick_pixels;
  p.mirror = mirror_of(o);
  return p;
}

pam::BrushOptions brush_options(const pam_gesture_options& o, pam::BrushMode mode) {
  pam::BrushOptions b;
  b.mode = mode;
  b.smooth_iterations = o.smooth_iterations;
  b.pick_pixels = o.pick_pixels;
  b.pat_fraction = o.pat_fraction;
  b.mirror = mirror_of(o);
  return b;
}

// The mesh a new gesture works on: no other gesture (need) and no open
// branch edit, whose journal groups a gesture's step would join.
pam_mesh& gesture_mesh(pam_mesh* mesh) {
  pam_mesh& m = PAM_NEED_MESH();
  if (m.open_edits > 0)
    raise(PAM_ERR_GROUP_STATE, "a gesture cannot start while a branch edit is open; paste or cancel it first");
  return m;
}

// Runs `start` on a new handle holding a default-constructed T, marks the
// mesh busy and hands the handle out; a throw frees it (nothing changed).
template <class T, class Start>
void begin_gesture(pam_gesture** out, pam_mesh& m, pam_gesture_kind kind, const pam_gesture_options& o,
                   Start&& start) {
  PAM_REQUIRE(out, "out is NULL");
  auto g = std::make_unique<pam_gesture>();
  g->mesh = &m;
  g->kind = kind;
  g->resolution = pam::ResolutionOptions{o.target_edge_length, o.min_edge_length, o.resolution_rounds};
  T& core = g->core.emplace<T>();
  start(core);
  g->moved = base(core).affected().size();
  g->topology_revision = m.mesh.topology_revision();
  g->active = true;
  m.gesture_active = true;
  *out = g.release();
}

void finish(pam_gesture& g);

// The gesture, active and on the connectivity it began on. After a
// connectivity change (a clone placed by a branch edit copied before the
// gesture) it ends without a journal step (the core's cancel then only
// ends it: its ids may name other vertices) and the call is refused.
pam_gesture& active_gesture(pam_gesture* gesture) {
  pam_gesture& g = need(gesture, "gesture");
  if (!g.active) raise(PAM_ERR_GROUP_STATE, "the gesture has ended (end or cancel); begin a new one");
  if (g.mesh->mesh.topology_revision() != g.topology_revision) {
    std::visit([](auto& c) { c.cancel(); }, g.core);
    finish(g);
    raise(PAM_ERR_GROUP_STATE, "the mesh's connectivity changed during the gesture (a branch edit placed a clone); "
                               "the gesture has ended without an undo step");
  }
  return g;
}

// The journal step's name of a gesture of `kind`.
const char* kind_name(pam_gesture_kind kind) {
  switch (kind) {
    case PAM_GESTURE_POSE: return "pose";
    case PAM_GESTURE_SCULPT: return "sculpt";
    case PAM_GESTURE_SMOOTH_RIBS: return "smooth";
    case PAM_GESTURE_SMOOTH: return "smooth";
    case PAM_GESTURE_CONTOUR: return "contour";
    case PAM_GESTURE_PAT: return "pat";
  }
  return "gesture";
}

void finish(pam_gesture& g) {
  g.active = false;
  g.mesh->gesture_active = false;
}

}  // namespace

extern "C" {

void pam_gesture_options_init(pam_gesture_options* o) {
  if (!o) return;
  const pam::PoseOptions p;
  const pam::BrushOptions b;
  *o = pam_gesture_options{};
  o->struct_size = sizeof(pam_gesture_options);
  o->rotate_ribs = p.rotate_ribs ? 1 : 0;
  o->inferred_pin_radii = p.inferred_pin_radii;
  o->pick_pixels = b.pick_pixels;
  o->smooth_iterations = b.smooth_iterations;
  const pam::ResolutionOptions r;
  o->target_edge_length = r.target_length;
  o->min_edge_length = r.min_length;
  o->resolution_rounds = r.max_rounds;
  o->pat_fraction = b.pat_fraction;
  const pam::ContourOptions c;
  o->anisotropic = c.anisotropic ? 1 : 0;
  o->contour_reach = c.reach;
  o->contour_pick_pixels = pam::SculptTouchOptions{}.contour_pick_pixels;
  o->use_mirror = 0;
  o->mirror.normal[0] = 1;
}

pam_status pam_gesture_begin_pose(pam_gesture** out, pam_mesh* mesh, const pam_camera* camera,
                                  const pam_touch* pin_touch, const pam_touch* pivot_touch, const pam_touch fingers[2],
                                  const pam_gesture_options* options) {
  return guarded("pam_gesture_begin_pose", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    pam_mesh& m = gesture_mesh(mesh);
    const pam::Camera c = camera_of(camera);
    std::optional<pam::TouchSample> p;
    if (pin_touch) p = touch_of(pin_touch, "pin_touch");
    const pam::TouchSample q = touch_of(pivot_touch, "pivot_touch");
    const auto f = fingers_of(fingers);
    const pam_gesture_options go = gesture_options(options);
    const pam::PoseOptions o = pose_options(go);
    begin_gesture<pam::PoseTouchGesture>(out, m, PAM_GESTURE_POSE, go, [&](pam::PoseTouchGesture& g) {
      g.begin(m.mesh, m.picks, c, p, q, f[0], f[1], o);
    });
    return PAM_OK;
  });
}

pam_status pam_gesture_begin_pose_at(pam_gesture** out, pam_mesh* mesh, uint32_t pin, uint32_t pivot,
                                     const pam_gesture_options* options) {
  return guarded("pam_gesture_begin_pose_at", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    pam_mesh& m = gesture_mesh(mesh);
    check_vertices(m.mesh, {pivot});
    if (pin != PAM_GESTURE_INFERRED_PIN) check_vertices(m.mesh, {pin});
    const pam_gesture_options go = gesture_options(options);
    const pam::PoseOptions o = pose_options(go);
    begin_gesture<pam::PoseGesture>(out, m, PAM_GESTURE_POSE, go, [&](pam::PoseGesture& g) {
      if (pin == PAM_GESTURE_INFERRED_PIN) g.begin(m.mesh, pivot, o);
      else g.begin(m.mesh, pin, pivot, o);
    });
    return PAM_OK;
  });
}

pam_status pam_gesture_begin_sculpt(pam_gesture** out, pam_mesh* mesh, const pam_camera* camera,
                                    const pam_touch fingers[2], const pam_gesture_options* options) {
  return guarded("pam_gesture_begin_sculpt", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    pam_mesh& m = gesture_mesh(mesh);
    const pam::Camera c = camera_of(camera);
    const auto f = fingers_of(fingers);
    const pam_gesture_options go = gesture_options(options);
    pam::SculptTouchOptions o;
    o.brush = brush_options(go, pam::BrushMode::Displace);
    o.contour = contour_options(go);
    o.contour_pick_pixels = go.contour_pick_pixels;
    begin_gesture<pam::SculptTouchGesture>(out, m, PAM_GESTURE_SCULPT, go, [&](pam::SculptTouchGesture& g) {
      g.begin(m.mesh, m.picks, c, f[0], f[1], o);
    });
    // What the fingers touched chose the tool.
    if (std::get<pam::SculptTouchGesture>((*out)->core).kind() != pam::SculptKind::Bump)
      (*out)->kind = PAM_GESTURE_CONTOUR;
    return PAM_OK;
  });
}

pam_status pam_gesture_begin_pat(pam_gesture** out, pam_mesh* mesh, const pam_camera* camera, const pam_touch* tap,
                                 double radius_pixels, const pam_gesture_options* options) {
  return guarded("pam_gesture_begin_pat", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    pam_mesh& m = gesture_mesh(mesh);
    const pam::Camera c = camera_of(camera);
    const pam::TouchSample t = touch_of(tap, "tap");
    if (!std::isfinite(radius_pixels)) raise(PAM_ERR_NON_FINITE, "radius_pixels is not finite");
    PAM_REQUIRE(radius_pixels > 0, "radius_pixels must be positive");
    const pam_gesture_options go = gesture_options(options);
    const pam::BrushOptions o = brush_options(go, pam::BrushMode::Smooth);
    begin_gesture<pam::PatGesture>(out, m, PAM_GESTURE_PAT, go, [&](pam::PatGesture& g) {
      g.begin(m.mesh, m.picks, c, t, radius_pixels, o);
    });
    return PAM_OK;
  });
}

pam_status pam_gesture_begin_contour_at(pam_gesture** out, pam_mesh* mesh, uint32_t loop_vertex, const double side[3],
                                        const double axis[3], const pam_gesture_options* options) {
  return guarded("pam_gesture_begin_contour_at", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    pam_mesh& m = gesture_mesh(mesh);
    check_vertices(m.mesh, {loop_vertex});
    Vec s(0, 0, 0), a(0, 0, 0);
    if (side) check_finite(side, 3, "side"), s = Vec(side[0], side[1], side[2]);
    if (axis) check_finite(axis, 3, "axis"), a = Vec(axis[0], axis[1], axis[2]);
    const pam_gesture_options go = gesture_options(options);
    PAM_REQUIRE(!go.anisotropic || a.norm() > 0, "an anisotropic contour needs a non-zero axis");
    const pam::ContourOptions o = contour_options(go);
    begin_gesture<pam::ContourGesture>(out, m, PAM_GESTURE_CONTOUR, go,
                                       [&](pam::ContourGesture& g) { g.begin(m.mesh, loop_vertex, s, a, o); });
    return PAM_OK;
  });
}

pam_status pam_gesture_begin_brush_at(pam_gesture** out, pam_mesh* mesh, uint32_t centre, double radius, int mode,
                                      const pam_gesture_options* options) {
  return guarded("pam_gesture_begin_brush_at", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    pam_mesh& m = gesture_mesh(mesh);
    check_vertices(m.mesh, {centre});
    if (!std::isfinite(radius)) raise(PAM_ERR_NON_FINITE, "radius is not finite");
    PAM_REQUIRE(radius > 0, "radius must be positive");
    PAM_REQUIRE(mode == PAM_BRUSH_DISPLACE || mode == PAM_BRUSH_SMOOTH_RIBS || mode == PAM_BRUSH_SMOOTH,
                "mode " + std::to_string(mode) + " is not a pam_brush_mode");
    const pam::BrushMode bm = mode == PAM_BRUSH_DISPLACE     ? pam::BrushMode::Displace
                              : mode == PAM_BRUSH_SMOOTH_RIBS ? pam::BrushMode::SmoothRibs
                                                              : pam::BrushMode::Smooth;
    const pam_gesture_options go = gesture_options(options);
    const pam::BrushOptions o = brush_options(go, bm);
    const pam_gesture_kind kind = mode == PAM_BRUSH_DISPLACE     ? PAM_GESTURE_SCULPT
                                  : mode == PAM_BRUSH_SMOOTH_RIBS ? PAM_GESTURE_SMOOTH_RIBS
                                                                  : PAM_GESTURE_SMOOTH;
    begin_gesture<pam::BrushGesture>(out, m, kind, go,
                                     [&](pam::BrushGesture& g) { g.begin(m.mesh, centre, radius, o); });
    return PAM_OK;
  });
}

pam_status pam_gesture_update_touches(pam_gesture* gesture, const pam_touch fingers[2]) {
  return guarded("pam_gesture_update_touches", [&]() -> pam_status {
    pam_gesture& g = active_gesture(gesture);
    const auto f = fingers_of(fingers);
    if (auto* p = std::get_if<pam::PoseTouchGesture>(&g.core)) p->update(f[0], f[1]);
    else if (auto* b = std::get_if<pam::SculptTouchGesture>(&g.core)) b->update(f[0], f[1]);
    else raise(PAM_ERR_INVALID_ARGUMENT, "pam_gesture_update_touches needs a gesture begun with "
                                         "pam_gesture_begin_pose or pam_gesture_begin_sculpt");
    ++g.updates;
    return PAM_OK;
  });
}

pam_status pam_gesture_update_transform(pam_gesture* gesture, const double matrix[16]) {
  return guarded("pam_gesture_update_transform", [&]() -> pam_status {
    pam_gesture& g = active_gesture(gesture);
    PAM_REQUIRE(matrix, "matrix is NULL");
    auto* p = std::get_if<pam::PoseGesture>(&g.core);
    PAM_REQUIRE(p, "pam_gesture_update_transform needs a pose gesture begun with pam_gesture_begin_pose_at");
    Eigen::Matrix4d t;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) t(r, c) = matrix[4 * r + c];
    p->update(t);
    ++g.updates;
    return PAM_OK;
  });
}

pam_status pam_gesture_update_amount(pam_gesture* gesture, double amount) {
  return guarded("pam_gesture_update_amount", [&]() -> pam_status {
    pam_gesture& g = active_gesture(gesture);
    if (auto* b = std::get_if<pam::BrushGesture>(&g.core)) b->update(amount);
    else if (auto* c = std::get_if<pam::ContourGesture>(&g.core)) c->update(amount);
    else raise(PAM_ERR_INVALID_ARGUMENT, "pam_gesture_update_amount needs a gesture begun with "
                                         "pam_gesture_begin_brush_at or pam_gesture_begin_contour_at");
    ++g.updates;
    return PAM_OK;
  });
}

pam_status pam_gesture_update_pats(pam_gesture* gesture, uint32_t pats) {
  return guarded("pam_gesture_update_pats", [&]() -> pam_status {
    pam_gesture& g = active_gesture(gesture);
    auto* p = std::get_if<pam::PatGesture>(&g.core);
    PAM_REQUIRE(p, "pam_gesture_update_pats needs a gesture begun with pam_gesture_begin_pat");
    p->update(pats);
    ++g.updates;
    return PAM_OK;
  });
}

pam_status pam_gesture_get_kind(int* out_kind, int* out_active, const pam_gesture* gesture) {
  return guarded("pam_gesture_get_kind", [&]() -> pam_status {
    const pam_gesture& g = need(gesture, "gesture");
    if (out_kind) *out_kind = g.kind;
    if (out_active) *out_active = g.active ? 1 : 0;
    return PAM_OK;
  });
}

pam_status pam_gesture_get_stamp(uint64_t* out_stamp, const pam_gesture* gesture) {
  return guarded("pam_gesture_get_stamp", [&]() -> pam_status {
    PAM_REQUIRE(out_stamp, "out_stamp is NULL");
    const pam_gesture& g = need(gesture, "gesture");
    *out_stamp = std::visit([](const auto& c) { return base(c).stamp(); }, g.core);
    return PAM_OK;
  });
}

pam_status pam_gesture_get_changed(uint32_t* out_ids, double* out_positions, double* out_normals, size_t capacity,
                                   size_t* out_count, uint64_t* out_stamp, const pam_gesture* gesture,
                                   uint64_t since) {
  return guarded("pam_gesture_get_changed", [&]() -> pam_status {
    const pam_gesture& g = need(gesture, "gesture");
    if (g.mesh->mesh.topology_revision() != g.topology_revision)
      raise(PAM_ERR_GROUP_STATE, "the mesh's connectivity changed since the gesture began; its ids are stale");
    const std::span<const std::uint32_t> ids =
        std::visit([since](const auto& c) { return base(c).changed_since(since); }, g.core);
    const std::uint64_t stamp = std::visit([](const auto& c) { return base(c).stamp(); }, g.core);
    set_count(out_count, ids.size());
    if (check_buffers({{out_ids, capacity, ids.size(), "ids"},
                       {out_positions, capacity, ids.size(), "positions"},
                       {out_normals, capacity, ids.size(), "normals"}})) {
      const pam::Mesh& mesh = g.mesh->mesh;
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const pam::VH v{int(ids[i])};
        if (out_ids) out_ids[i] = ids[i];
        if (out_positions) {
          const Vec& p = mesh.point(v);
          for (int a = 0; a < 3; ++a) out_positions[3 * i + a] = p[a];
        }
        if (out_normals) {
          // O(valence): the changed vertex's faces only. +z where they have
          // no area, as the render buffer.
          Vec n = pam::vertex_normal(mesh, v);
          if (!(n.sqrnorm() > 0)) n = Vec(0, 0, 1);
          for (int a = 0; a < 3; ++a) out_normals[3 * i + a] = n[a];
        }
      }
    }
    if (out_stamp) *out_stamp = stamp;
    return PAM_OK;
  });
}

pam_status pam_gesture_end(pam_gesture_result* out_result, pam_gesture* gesture) {
  return guarded("pam_gesture_end", [&]() -> pam_status {
    check_output(out_result, "out_result");
    pam_gesture& g = active_gesture(gesture);
    pam_mesh& m = *g.mesh;
    pam::ResolutionReport report;
    const bool twin = std::visit([](const auto& c) { return mirrored(base(c)); }, g.core);
    if (g.resolution.target_length > 0) {
      // One journal step: the gesture's move and the resampling of its area
      // in one group. A failure cancels the group, which swaps the
      // positions back to those at begin: the gesture ends cancelled.
      const std::span<const std::uint32_t> affected =
          std::visit([](const auto& c) { return base(c).affected(); }, g.core);
      const std::vector<std::uint32_t> area(affected.begin(), affected.end());
      pam::check_resolution_input(m.mesh, area, g.resolution);
      m.journal.begin_group(kind_name(g.kind));
      try {
        std::visit([&](auto& c) { c.end(m.journal); }, g.core);
        report = pam::resample_gesture_area(m.mesh, &m.journal, area, g.resolution);
        m.journal.end_group();
      } catch (...) {
        m.journal.cancel_group(m.mesh);
        finish(g);
        throw;
      }
    } else {
      std::visit([&](auto& c) { c.end(m.journal); }, g.core);
    }
    finish(g);
    if (out_result) {
      pam_gesture_result r{};
      r.kind = std::uint32_t(g.kind);
      r.moved_vertices = g.moved;
      r.updates = g.updates;
      r.first_new_vertex = report.new_vertices ? report.first_new_vertex : std::uint32_t(m.mesh.n_vertices());
      r.new_vertices = report.new_vertices;
      r.removed_vertices = report.removed_vertices.size();
      r.refined = report.refined_regions + report.refined_coregions;
      r.contracted = report.contracted_regions + report.contracted_coregions;
      r.renumbered = report.renumbered ? 1 : 0;
      r.converged = report.converged ? 1 : 0;
      r.mirrored = twin ? 1 : 0;
      write_output(out_result, r);
    }
    return PAM_OK;
  });
}

pam_status pam_gesture_cancel(pam_gesture* gesture) {
  return guarded("pam_gesture_cancel", [&]() -> pam_status {
    pam_gesture& g = need(gesture, "gesture");
    if (!g.active) return PAM_OK;
    std::visit([](auto& c) { c.cancel(); }, g.core);
    finish(g);
    return PAM_OK;
  });
}

void pam_gesture_destroy(pam_gesture* gesture) {
  if (!gesture) return;
  pam_gesture_cancel(gesture);
  delete gesture;
}

pam_status pam_mesh_get_render_buffer(uint32_t* out_triangles, size_t triangle_capacity, size_t* out_triangle_count,
                                      double* out_normals, double* out_colors, size_t vertex_capacity,
                                      size_t* out_vertex_count, const pam_mesh* mesh) {
  return guarded("pam_mesh_get_render_buffer", [&]() -> pam_status {
    const pam::Mesh& mesh_ = PAM_NEED_MESH().mesh;
    PAM_REQUIRE(out_triangle_count, "out_triangle_count is NULL");
    PAM_REQUIRE(out_vertex_count, "out_vertex_count is NULL");
    // Counting the triangles is O(F) without building them.
    std::size_t triangles = 0;
    for (const pam::FH f : mesh_.poly().faces()) triangles += mesh_.poly().valence(f) - 2;
    const std::size_t n = mesh_.n_vertices();
    *out_triangle_count = triangles;
    *out_vertex_count = n;
    if (!check_buffers({{out_triangles, triangle_capacity, triangles, "triangles"},
                        {out_normals, vertex_capacity, n, "normals"},
                        {out_colors, vertex_capacity, n, "colors"}}))
      return PAM_OK;
    const pam::Skeleton* skeleton = out_colors ? &mesh_.structure().skeleton : nullptr;
    if (out_triangles) {
      const std::vector<std::uint32_t> t = pam::render_triangles(mesh_);
      std::copy(t.begin(), t.end(), out_triangles);
    }
    if (out_normals) {
      const std::vector<Vec> normals = pam::render_normals(mesh_);
      for (std::size_t v = 0; v < n; ++v)
        for (int a = 0; a < 3; ++a) out_normals[3 * v + a] = normals[v][a];
    }
    if (skeleton) {
      const std::vector<std::array<float, 3>> node_color = pam::node_colors(*skeleton);
      for (std::size_t v = 0; v < n; ++v) {
        const auto& c = node_color[skeleton->vertex_node[v]];
        for (int a = 0; a < 3; ++a) out_colors[3 * v + a] = c[a];
      }
    }
    return PAM_OK;
  });
}

}  // extern "C"
