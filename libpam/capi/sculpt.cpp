// libpam/capi — the §6 modelling tools (pam.h "Sculpting"): touch and camera
// input, picking through the handle's PickIndex, the branch tools and the
// pam_branch_edit gesture. It checks and translates; libpam/sculpt computes.
#include "capi/boundary.h"

#include "sculpt/branch_create.h"
#include "sculpt/branch_delete.h"
#include "sculpt/branch_edit.h"
#include "sculpt/camera.h"
#include "sculpt/pick.h"
#include "sculpt/shape_from_stroke.h"

#include <array>
#include <optional>

using namespace pam::capi;

struct pam_branch_edit {
  pam_mesh* mesh;
  pam::BranchEdit edit;
};


namespace {

using Vec = OpenMesh::Vec3d;

std::vector<pam::TouchSample> touches(const pam_touch* t, std::size_t n, const char* name) {
  PAM_REQUIRE(t || n == 0, std::string(name) + " is NULL");
  std::vector<pam::TouchSample> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {t[i].x, t[i].y, t[i].t};
  return out;
}

std::vector<Vec> points_of(const double* p, std::size_t n, const char* name) {
  PAM_REQUIRE(p || n == 0, std::string(name) + " is NULL");
  check_finite(p, 3 * n, name);
  std::vector<Vec> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = Vec(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
  return out;
}

std::optional<Vec> point_or_none(const double* p, const char* name) {
  if (!p) return std::nullopt;
  check_finite(p, 3, name);
  return Vec(p[0], p[1], p[2]);
}

std::optional<pam::MirrorPlane> plane_of(const pam_plane* p) {
  if (!p) return std::nullopt;
  check_finite(p->point, 3, "mirror->point");
  check_finite(p->normal, 3, "mirror->normal");
  PAM_REQUIRE(Vec(p->normal[0], p->normal[1], p->normal[2]).norm() > 0, "mirror->normal is zero");
  return pam::MirrorPlane{Vec(p->point[0], p->point[1], p->point[2]), Vec(p->normal[0], p->normal[1], p->normal[2])};
}

pam::ShapeOptions shape_options(const pam_shape_options* given) {
  const pam_shape_options o = read_options(given);
  PAM_REQUIRE(o.spines >= 3, "options->spines must be at least 3, got " + std::to_string(o.spines));
  PAM_REQUIRE(std::isfinite(o.loop_spacing) && o.loop_spacing >= 0, "options->loop_spacing must be 0 or positive");
  PAM_REQUIRE(o.smoothing_rounds >= 0 && o.smoothing_rounds <= 1000, "options->smoothing_rounds must be 0..1000");
  return pam::ShapeOptions{o.spines, o.loop_spacing, o.smoothing_rounds};
}

pam::BranchOptions branch_options(const pam_branch_options* given, const pam_plane* mirror) {
  const pam_branch_options o = read_options(given);
  for (double v : {o.width_fraction, o.reference_speed, o.min_fraction, o.max_fraction, o.pick_pixels})
    PAM_REQUIRE(std::isfinite(v) && v > 0, "options: width_fraction, reference_speed, min_fraction, max_fraction "
                                           "and pick_pixels must be positive");
  PAM_REQUIRE(o.min_fraction <= o.max_fraction && o.max_fraction < 1,
              "options: min_fraction <= max_fraction < 1 must hold");
  PAM_REQUIRE(std::isfinite(o.normal_falloff) && o.normal_falloff >= 0, "options->normal_falloff must be 0 or positive");
  PAM_REQUIRE(std::isfinite(o.loop_spacing) && o.loop_spacing >= 0, "options->loop_spacing must be 0 or positive");
  pam::BranchOptions b;
  b.width_fraction = o.width_fraction;
  b.reference_speed = o.reference_speed;
  b.min_fraction = o.min_fraction;
  b.max_fraction = o.max_fraction;
  b.normal_falloff = o.normal_falloff;
  b.loop_spacing = o.loop_spacing;
  b.round_tip = o.round_tip != 0;
  b.pick_pixels = o.pick_pixels;
  b.mirror = plane_of(mirror);
  return b;
}

void write_hit(pam_hit* out, const pam::Mesh& mesh, const std::optional<pam::RayHit>& h) {
  pam_hit r{};
  r.struct_size = sizeof(pam_hit);
  if (h) {
    r.found = 1;
    r.face = h->face;
    r.distance = h->t;
    for (int a = 0; a < 3; ++a) r.point[a] = h->point[a];
    r.corner_count = h->corner_count;
    for (std::uint32_t k = 0; k < 4; ++k) r.corners[k] = h->corners[k], r.weights[k] = h->weights[k];
    const pam::LoopPick lp = pam::loop_at(mesh, h->face, h->point);
    r.rib_loop = lp.rib_loop;
    r.node = lp.node;
    r.vertex = lp.vertex;
  }
  write_output(out, r);
}

template <class R>
void write_result(pam_sculpt_result* out, const R& fill) {
  if (!out) return;
  pam_sculpt_result r{};
  fill(r);
  write_output(out, r);
}

void put_poles(pam_sculpt_result& r, const std::vector<std::uint32_t>& poles) {
  r.pole_count = std::uint32_t(std::min<std::size_t>(poles.size(), 4));
  for (std::uint32_t i = 0; i < r.pole_count; ++i) r.poles[i] = poles[i];
}

void branch_result(pam_sculpt_result* out, const pam::BranchResult& b) {
  write_result(out, [&](pam_sculpt_result& r) {
    r.first_vertex = b.first_vertex;
    r.vertex_count = b.vertex_count;
    put_poles(r, b.poles);
    r.moved_count = std::uint32_t(b.moved_vertices.size());
    r.extended = b.extended;
    r.mirrored = b.mirrored;
  });
}

// The picking index brought up to date with the mesh (O(1) when nothing
// changed since the last pick).
const pam::PickIndex& synced(pam_mesh& m) {
  m.picks.sync(m.mesh);
  return m.picks;
}

// The edit's own groups must be the innermost open ones when it acts.
void require_edit_groups_innermost(const pam_mesh& m) {
  if (m.open_edits > 0 && m.journal.group_depth() != m.edit_group_depth)
    raise(PAM_ERR_GROUP_STATE, "a journal group opened during the branch edit is still open; end it first");
}

void require_no_edit(const pam_mesh& m, const char* what) {
  if (m.open_edits > 0)
    raise(PAM_ERR_GROUP_STATE, std::string(what) + " while a branch edit is open; paste or cancel it first");
}

}  // namespace

extern "C" {

void pam_camera_init(pam_camera* c) {
  if (!c) return;
  *c = pam_camera{};
  c->struct_size = sizeof(pam_camera);
  for (int i = 0; i < 4; ++i) c->view[5 * i] = c->projection[5 * i] = 1;
  c->width = c->height = 1;
}

void pam_shape_options_init(pam_shape_options* o) {
  if (!o) return;
  const pam::ShapeOptions d;
  *o = pam_shape_options{sizeof(pam_shape_options), d.spines, d.loop_spacing, d.smoothing_rounds};
}

void pam_branch_options_init(pam_branch_options* o) {
  if (!o) return;
  const pam::BranchOptions d;
  *o = pam_branch_options{};
  o->struct_size = sizeof(pam_branch_options);
  o->width_fraction = d.width_fraction;
  o->reference_speed = d.reference_speed;
  o->min_fraction = d.min_fraction;
  o->max_fraction = d.max_fraction;
  o->normal_falloff = d.normal_falloff;
  o->loop_spacing = d.loop_spacing;
  o->round_tip = d.round_tip;
  o->pick_pixels = d.pick_pixels;
}

pam_status pam_sculpt_pick_vertex(uint32_t* out_vertex, int* out_found, pam_mesh* mesh, const pam_camera* camera,
                                  double x, double y, double max_pixels) {
  return guarded("pam_sculpt_pick_vertex", [&]() -> pam_status {
    PAM_REQUIRE(out_vertex && out_found, "out_vertex or out_found is NULL");
    pam_mesh& m = PAM_NEED_MESH();
    PAM_REQUIRE(std::isfinite(max_pixels) && max_pixels >= 0, "max_pixels must be 0 or positive");
    const pam::Camera c = camera_of(camera);
    const auto v = pam::pick_vertex(m.mesh, synced(m), c, x, y, max_pixels);
    *out_found = v ? 1 : 0;
    if (v) *out_vertex = v->vertex;
    return PAM_OK;
  });
}

pam_status pam_sculpt_pick_pole(uint32_t* out_pole, int* out_found, pam_mesh* mesh, const pam_camera* camera,
                                double x, double y, double max_pixels) {
  return guarded("pam_sculpt_pick_pole", [&]() -> pam_status {
    PAM_REQUIRE(out_pole && out_found, "out_pole or out_found is NULL");
    pam_mesh& m = PAM_NEED_MESH();
    PAM_REQUIRE(std::isfinite(max_pixels) && max_pixels >= 0, "max_pixels must be 0 or positive");
    PAM_REQUIRE(std::isfinite(x) && std::isfinite(y), "the screen point is not finite");
    const pam::Camera c = camera_of(camera);
    const auto v = pam::pick_pole(m.mesh, synced(m), c, x, y, max_pixels);
    *out_found = v ? 1 : 0;
    if (v) *out_pole = v->vertex;
    return PAM_OK;
  });
}

pam_status pam_sculpt_pick_surface(pam_hit* out_hit, pam_mesh* mesh, const pam_camera* camera, double x, double y) {
  return guarded("pam_sculpt_pick_surface", [&]() -> pam_status {
    PAM_REQUIRE(out_hit, "out_hit is NULL");
    check_output(out_hit, "out_hit");
    pam_mesh& m = PAM_NEED_MESH();
    const pam::Camera c = camera_of(camera);
    write_hit(out_hit, m.mesh, pam::pick_surface(m.mesh, synced(m), c, x, y));
    return PAM_OK;
  });
}

pam_status pam_sculpt_cast_ray(pam_hit* out_hit, pam_mesh* mesh, const double origin[3], const double direction[3]) {
  return guarded("pam_sculpt_cast_ray", [&]() -> pam_status {
    PAM_REQUIRE(out_hit && origin && direction, "out_hit, origin or direction is NULL");
    check_output(out_hit, "out_hit");
    pam_mesh& m = PAM_NEED_MESH();
    check_finite(origin, 3, "origin");
    check_finite(direction, 3, "direction");
    const Vec d(direction[0], direction[1], direction[2]);
    PAM_REQUIRE(d.norm() > 0, "direction is zero");
    write_hit(out_hit, m.mesh, synced(m).cast(m.mesh, pam::Ray{Vec(origin[0], origin[1], origin[2]), d / d.norm()}));
    return PAM_OK;
  });
}

pam_status pam_sculpt_nearest_vertex(uint32_t* out_vertex, int* out_found, const pam_mesh* mesh, const double point[3]) {
  return guarded("pam_sculpt_nearest_vertex", [&]() -> pam_status {
    PAM_REQUIRE(out_vertex && out_found && point, "out_vertex, out_found or point is NULL");
    const pam_mesh& m = PAM_NEED_MESH();
    check_finite(point, 3, "point");
    const auto v = pam::nearest_vertex(m.mesh, Vec(point[0], point[1], point[2]));
    *out_found = v ? 1 : 0;
    if (v) *out_vertex = *v;
    return PAM_OK;
  });
}

pam_status pam_sculpt_nearest_pole(uint32_t* out_pole, int* out_found, const pam_mesh* mesh, const double point[3]) {
  return guarded("pam_sculpt_nearest_pole", [&]() -> pam_status {
    PAM_REQUIRE(out_pole && out_found && point, "out_pole, out_found or point is NULL");
    const pam_mesh& m = PAM_NEED_MESH();
    check_finite(point, 3, "point");
    const auto v = m.mesh.n_vertices() ? pam::nearest_pole(m.mesh, Vec(point[0], point[1], point[2])) : std::nullopt;
    *out_found = v ? 1 : 0;
    if (v) *out_pole = *v;
    return PAM_OK;
  });
}

pam_status pam_sculpt_create_shape(pam_sculpt_result* out_result, pam_mesh* mesh, const double* points,
                                   size_t point_count, const double* radii, size_t radius_count,
                                   const pam_shape_options* options) {
  return guarded("pam_sculpt_create_shape", [&]() -> pam_status {
    check_output(out_result, "out_result");
    pam_mesh& m = PAM_NEED_MESH();
    require_no_edit(m, "creating a shape");
    const auto curve = points_of(points, point_count, "points");
    PAM_REQUIRE(radii || radius_count == 0, "radii is NULL");
    PAM_REQUIRE(radius_count == point_count, std::to_string(point_count) + " points but " +
                                                 std::to_string(radius_count) + " radii");
    const pam::ShapeOptions o = shape_options(options);
    const pam::ShapeResult s = pam::create_shape(m.mesh, &m.journal, curve, {radii, radius_count}, o);
    write_result(out_result, [&](pam_sculpt_result& r) {
      r.first_vertex = s.first_vertex;
      r.vertex_count = s.vertex_count;
      put_poles(r, {s.start_pole, s.end_pole});
    });
    return PAM_OK;
  });
}

pam_status pam_sculpt_create_shape_from_touches(pam_sculpt_result* out_result, pam_mesh* mesh,
                                                const pam_camera* camera, const pam_touch* first, size_t first_count,
                                                const pam_touch* second, size_t second_count, double depth,
                                                const pam_shape_options* options) {
  return guarded("pam_sculpt_create_shape_from_touches", [&]() -> pam_status {
    check_output(out_result, "out_result");
    pam_mesh& m = PAM_NEED_MESH();
    require_no_edit(m, "creating a shape");
    const pam::Camera c = camera_of(camera);
    const auto a = touches(first, first_count, "first"), b = touches(second, second_count, "second");
    const pam::ShapeOptions o = shape_options(options);
    const pam::ShapeResult s = pam::create_shape_from_touches(m.mesh, &m.journal, c, a, b, depth, o);
    write_result(out_result, [&](pam_sculpt_result& r) {
      r.first_vertex = s.first_vertex;
      r.vertex_count = s.vertex_count;
      put_poles(r, {s.start_pole, s.end_pole});
    });
    return PAM_OK;
  });
}

pam_status pam_sculpt_create_branch(pam_sculpt_result* out_result, pam_mesh* mesh, uint32_t vertex,
                                    const double* points, size_t point_count, double width,
                                    const pam_branch_options* options, const pam_plane* mirror) {
  return guarded("pam_sculpt_create_branch", [&]() -> pam_status {
    check_output(out_result, "out_result");
    pam_mesh& m = PAM_NEED_MESH();
    require_no_edit(m, "creating a branch");
    check_vertices(m.mesh, {vertex});
    const auto curve = points_of(points, point_count, "points");
    if (!std::isfinite(width)) raise(PAM_ERR_NON_FINITE, "width is not finite");
    const pam::BranchOptions o = branch_options(options, mirror);
    branch_result(out_result, pam::create_branch(m.mesh, &m.journal, pam::VH(int(vertex)), curve, width, o));
    return PAM_OK;
  });
}

pam_status pam_sculpt_extend_branch(pam_sculpt_result* out_result, pam_mesh* mesh, uint32_t pole,
                                    const double* points, size_t point_count, const pam_branch_options* options,
                                    const pam_plane* mirror) {
  return guarded("pam_sculpt_extend_branch", [&]() -> pam_status {
    check_output(out_result, "out_result");
    pam_mesh& m = PAM_NEED_MESH();
    require_no_edit(m, "extending a branch");
    check_vertices(m.mesh, {pole});
    const auto curve = points_of(points, point_count, "points");
    const pam::BranchOptions o = branch_options(options, mirror);
    branch_result(out_result, pam::extend_branch(m.mesh, &m.journal, pam::VH(int(pole)), curve, o));
    return PAM_OK;
  });
}

pam_status pam_sculpt_branch_from_stroke(pam_sculpt_result* out_result, pam_mesh* mesh, const pam_camera* camera,
                                         const pam_touch* stroke, size_t stroke_count, const pam_branch_options* options,
                                         const pam_plane* mirror) {
  return guarded("pam_sculpt_branch_from_stroke", [&]() -> pam_status {
    check_output(out_result, "out_result");
    pam_mesh& m = PAM_NEED_MESH();
    require_no_edit(m, "creating a branch");
    const pam::Camera c = camera_of(camera);
    const auto s = touches(stroke, stroke_count, "stroke");
    const pam::BranchOptions o = branch_options(options, mirror);
    branch_result(out_result, pam::branch_from_stroke(m.mesh, &m.journal, synced(m), c, s, o));
    return PAM_OK;
  });
}

pam_status pam_sculpt_delete_branch(pam_sculpt_result* out_result, pam_mesh* mesh, uint32_t pin, const double side[3],
                                    const pam_plane* mirror) {
  return guarded("pam_sculpt_delete_branch", [&]() -> pam_status {
    check_output(out_result, "out_result");
    pam_mesh& m = PAM_NEED_MESH();
    require_no_edit(m, "deleting a branch");
    check_vertices(m.mesh, {pin});
    const pam::DeleteResult d =
        pam::delete_branch(m.mesh, &m.journal, pam::VH(int(pin)), point_or_none(side, "side"), plane_of(mirror));
    write_result(out_result, [&](pam_sculpt_result& r) {
      r.first_vertex = std::uint32_t(m.mesh.n_vertices());
      put_poles(r, d.poles);
      r.removed_vertices = d.removed_vertices;
      r.removed_faces = d.removed_faces;
      r.mirrored = d.mirrored;
    });
    return PAM_OK;
  });
}

pam_status pam_sculpt_delete_branch_at(pam_sculpt_result* out_result, pam_mesh* mesh, const pam_camera* camera,
                                       const pam_touch* pin, const pam_touch* swipe, size_t swipe_count,
                                       double pick_pixels, const pam_plane* mirror) {
  return guarded("pam_sculpt_delete_branch_at", [&]() -> pam_status {
    check_output(out_result, "out_result");
    pam_mesh& m = PAM_NEED_MESH();
    require_no_edit(m, "deleting a branch");
    PAM_REQUIRE(pin, "pin is NULL");
    PAM_REQUIRE(std::isfinite(pick_pixels) && pick_pixels > 0, "pick_pixels must be positive");
    const pam::Camera c = camera_of(camera);
    const auto s = touches(swipe, swipe_count, "swipe");
    const pam::DeleteResult d = pam::delete_branch_at(m.mesh, &m.journal, synced(m), c, {pin->x, pin->y, pin->t}, s,
                                                      pick_pixels, plane_of(mirror));
    write_result(out_result, [&](pam_sculpt_result& r) {
      r.first_vertex = std::uint32_t(m.mesh.n_vertices());
      put_poles(r, d.poles);
      r.removed_vertices = d.removed_vertices;
      r.removed_faces = d.removed_faces;
      r.mirrored = d.mirrored;
    });
    return PAM_OK;
  });
}

pam_status pam_branch_edit_detach(pam_branch_edit** out, pam_mesh* mesh, uint32_t pin, const double side[3]) {
  return guarded("pam_branch_edit_detach", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    pam_mesh& m = PAM_NEED_MESH();
    require_no_edit(m, "detaching a branch");
    check_vertices(m.mesh, {pin});
    const auto s = point_or_none(side, "side");
    auto* e = new pam_branch_edit{mesh, pam::BranchEdit::detach(m.mesh, m.journal, pam::VH(int(pin)), s)};
    ++m.open_edits;
    m.edit_group_depth = m.journal.group_depth();
    *out = e;
    return PAM_OK;
  });
}

pam_status pam_branch_edit_copy(pam_branch_edit** out, pam_mesh* mesh, uint32_t pin, const double side[3]) {
  return guarded("pam_branch_edit_copy", [&]() -> pam_status {
    PAM_REQUIRE(out, "out is NULL");
    pam_mesh& m = PAM_NEED_MESH();
    check_vertices(m.mesh, {pin});
    const auto s = point_or_none(side, "side");
    *out = new pam_branch_edit{mesh, pam::BranchEdit::copy(m.mesh, pam::VH(int(pin)), s)};
    return PAM_OK;
  });
}

pam_status pam_branch_edit_rotate(pam_branch_edit* edit, double angle) {
  return guarded("pam_branch_edit_rotate", [&]() -> pam_status {
    pam_branch_edit& e = need(edit, "edit");
    require_edit_groups_innermost(*e.mesh);
    e.edit.rotate(e.mesh->mesh, e.mesh->journal, angle);
    return PAM_OK;
  });
}

pam_status pam_branch_edit_move_to(pam_branch_edit* edit, uint32_t target, const pam_plane* mirror) {
  return guarded("pam_branch_edit_move_to", [&]() -> pam_status {
    pam_branch_edit& e = need(edit, "edit");
    check_vertices(e.mesh->mesh, {target});
    const bool was_open = e.edit.kind() == pam::BranchEdit::Kind::Copy && !e.edit.placed();
    if (!was_open) require_edit_groups_innermost(*e.mesh);
    else require_no_edit(*e.mesh, "placing a clone");
    e.edit.move_to(e.mesh->mesh, e.mesh->journal, pam::VH(int(target)), plane_of(mirror));
    if (was_open) ++e.mesh->open_edits;  // a clone's group is open until its paste
    e.mesh->edit_group_depth = e.mesh->journal.group_depth();  // outer group + placement
    return PAM_OK;
  });
}

pam_status pam_branch_edit_paste(pam_sculpt_result* out_result, pam_branch_edit* edit) {
  return guarded("pam_branch_edit_paste", [&]() -> pam_status {
    check_output(out_result, "out_result");
    pam_branch_edit& e = need(edit, "edit");
    if (e.edit.placed() || e.edit.kind() == pam::BranchEdit::Kind::Detached) require_edit_groups_innermost(*e.mesh);
    const pam::PasteResult p = e.edit.paste(e.mesh->mesh, e.mesh->journal);
    if (--e.mesh->open_edits == 0) e.mesh->edit_group_depth = 0;
    write_result(out_result, [&](pam_sculpt_result& r) {
      r.first_vertex = p.first_vertex;
      r.vertex_count = p.vertex_count;
      put_poles(r, p.poles);
      r.at_new_place = p.at_new_place;
    });
    return PAM_OK;
  });
}

pam_status pam_branch_edit_cancel(pam_branch_edit* edit) {
  return guarded("pam_branch_edit_cancel", [&]() -> pam_status {
    pam_branch_edit& e = need(edit, "edit");
    const bool open = e.edit.kind() == pam::BranchEdit::Kind::Detached ? !e.edit.finished() : e.edit.placed();
    if (open) require_edit_groups_innermost(*e.mesh);
    e.edit.cancel(e.mesh->mesh, e.mesh->journal);
    if (open && --e.mesh->open_edits == 0) e.mesh->edit_group_depth = 0;
    return PAM_OK;
  });
}

pam_status pam_branch_edit_get_vertices(uint32_t* out_vertices, size_t capacity, size_t* out_count,
                                        const pam_branch_edit* edit) {
  return guarded("pam_branch_edit_get_vertices", [&]() -> pam_status {
    const pam_branch_edit& e = need(edit, "edit");
    return copy_array(out_vertices, capacity, out_count, e.edit.branch_vertices());
  });
}

void pam_branch_edit_destroy(pam_branch_edit* edit) {
  if (!edit) return;
  pam_branch_edit_cancel(edit);
  delete edit;
}

}  // extern "C"
