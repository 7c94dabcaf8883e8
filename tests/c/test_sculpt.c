/*
 * tests/c — the §6 modelling tools through the C ABI (pam.h "Sculpting"):
 * picking, shape from a stroke, branch creation and extension, delete,
 * detach/rotate/move/paste, copy and clone, mirror mode. Each success is
 * one journal step, valid, undone and redone bit for bit; each refusal
 * leaves mesh and journal as they were.
 */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A 1000 x 800 perspective camera at eye looking at target, y up. */
static pam_camera camera_at(double ex, double ey, double ez, double tx, double ty, double tz) {
    pam_camera c;
    pam_camera_init(&c);
    double f[3] = {tx - ex, ty - ey, tz - ez}, up[3] = {0, 0, 1};
    double fl = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (int i = 0; i < 3; ++i) f[i] /= fl;
    if (fabs(f[2]) > 0.9) up[1] = 1, up[2] = 0;
    double s[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
    double sl = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int i = 0; i < 3; ++i) s[i] /= sl;
    double u[3] = {s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
    double e[3] = {ex, ey, ez};
    double view[16] = {s[0], s[1], s[2], -(s[0] * e[0] + s[1] * e[1] + s[2] * e[2]),
                       u[0], u[1], u[2], -(u[0] * e[0] + u[1] * e[1] + u[2] * e[2]),
                       -f[0], -f[1], -f[2], f[0] * e[0] + f[1] * e[1] + f[2] * e[2],
                       0, 0, 0, 1};
    const double n = 0.1, far = 100, t = 1 / tan(0.4), aspect = 1.25;
    double proj[16] = {t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (far + n) / (n - far), 2 * far * n / (n - far), 0, 0, -1, 0};
    memcpy(c.view, view, sizeof view);
    memcpy(c.projection, proj, sizeof proj);
    c.width = 1000;
    c.height = 800;
    return c;
}

static pam_sculpt_result result(void) {
    pam_sculpt_result r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    return r;
}

static void get_point(const pam_mesh* m, uint32_t v, double p[3]) {
    size_t n = 0;
    CHECK_OK(pam_mesh_get_positions(NULL, 0, &n, m));
    double* all = (double*)test_calloc(3 * n, sizeof(double));
    CHECK_OK(pam_mesh_get_positions(all, n, &n, m));
    if (v < n) memcpy(p, all + 3 * v, 3 * sizeof(double));
    free(all);
}

static void check_valid(const pam_mesh* m, const char* what) {
    pam_violation v;
    memset(&v, 0, sizeof v);
    v.struct_size = sizeof v;
    CHECK(pam_mesh_validate(&v, m, NULL) == PAM_OK, "%s is not a valid PAM: %s", what, v.message);
}

static size_t poles_of(const pam_mesh* m) { return get_counts(m).poles; }

/* Undo then redo must give back the state after and before, bit for bit. */
static void check_undo_redo(pam_mesh* m, const mesh_state* before, const char* what) {
    mesh_state after;
    state_capture(&after, m);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(before, m), "%s: undo is not bit-exact", what);
    CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&after, m), "%s: redo is not bit-exact", what);
    state_free(&after);
}

void test_sculpt_shape_and_picking(void) {
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_empty(&m))) return;
    CHECK_EQ(get_counts(m).vertices, 0);
    /* A straight tube along x, 1 thick. */
    double pts[3 * 9], radii[9];
    for (int i = 0; i < 9; ++i) {
        pts[3 * i] = -2 + 0.5 * i, pts[3 * i + 1] = 0, pts[3 * i + 2] = 0;
        radii[i] = 0.5;
    }
    pam_shape_options so;
    pam_shape_options_init(&so);
    CHECK_EQ(so.spines, 24);
    so.spines = 16;
    pam_sculpt_result r = result();
    CHECK_OK(pam_sculpt_create_shape(&r, m, pts, 9, radii, 9, &so));
    check_valid(m, "the shape");
    CHECK_EQ(r.first_vertex, 0);
    CHECK_EQ(r.vertex_count, get_counts(m).vertices);
    CHECK_EQ(r.pole_count, 2);
    CHECK_EQ(poles_of(m), 2);
    CHECK_EQ(journal_info(m).undo_steps, 1);

    /* Picking from the front (+y looks at the tube's side). */
    const pam_camera c = camera_at(0, -10, 0, 0, 0, 0);
    pam_hit hit;
    memset(&hit, 0, sizeof hit);
    hit.struct_size = sizeof hit;
    CHECK_OK(pam_sculpt_pick_surface(&hit, m, &c, 500, 400));
    CHECK(hit.found, "the centre of the screen hits the tube");
    CHECK_NEAR(hit.point[1], -0.5, 0.05);
    CHECK_NEAR(hit.weights[0] + hit.weights[1] + hit.weights[2] + hit.weights[3], 1.0, 1e-12);
    uint32_t v = 0, pole = 0;
    int found = 0;
    CHECK_OK(pam_sculpt_pick_vertex(&v, &found, m, &c, 500, 400, 80));
    CHECK(found, "a vertex near the centre");
    double p[3];
    get_point(m, v, p);
    CHECK(p[1] < 0, "the picked vertex faces the camera (y = %g)", p[1]);
    CHECK_OK(pam_sculpt_pick_vertex(&v, &found, m, &c, 2, 2, 10));
    CHECK(!found, "nothing in the corner");
    /* The right end's pole, seen from +x. */
    const pam_camera side = camera_at(10, 0, 0, 0, 0, 0);
    CHECK_OK(pam_sculpt_pick_pole(&pole, &found, m, &side, 500, 400, 60));
    CHECK(found, "the pole facing +x");
    get_point(m, pole, p);
    CHECK_NEAR(p[0], 2.0, 1e-9);
    const double origin[3] = {0, 0, 10}, down[3] = {0, 0, -1}, at[3] = {3, 0, 0};
    CHECK_OK(pam_sculpt_cast_ray(&hit, m, origin, down));
    CHECK(hit.found && fabs(hit.point[2] - 0.5) < 0.05, "a ray from above meets the top (z = %g)", hit.point[2]);
    CHECK_OK(pam_sculpt_nearest_pole(&pole, &found, m, at));
    CHECK(found && pole == r.poles[1], "the pole nearest +x is the end pole");

    /* Errors: a singular camera, NaN, NULL; nothing changes. */
    mesh_state s;
    state_capture(&s, m);
    pam_camera bad = c;
    memset(bad.projection, 0, sizeof bad.projection);
    CHECK_STATUS(pam_sculpt_pick_vertex(&v, &found, m, &bad, 500, 400, 10), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_sculpt_pick_surface(&hit, m, &c, NAN, 400), PAM_ERR_NON_FINITE);
    CHECK_STATUS(pam_sculpt_pick_vertex(&v, &found, NULL, &c, 1, 1, 1), PAM_ERR_INVALID_ARGUMENT);
    radii[3] = -1;
    CHECK_REJECTED_UNCHANGED(pam_sculpt_create_shape(&r, m, pts, 9, radii, 9, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    radii[3] = NAN;
    CHECK_REJECTED_UNCHANGED(pam_sculpt_create_shape(&r, m, pts, 9, radii, 9, NULL), PAM_ERR_NON_FINITE, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_sculpt_create_shape(&r, m, pts, 1, radii, 1, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);

    /* Two finger tracks add a second component. */
    pam_touch a[10], b[10];
    for (int i = 0; i < 10; ++i) {
        a[i] = (pam_touch){300 + 40.0 * i, 200, 0.03 * i};
        b[i] = (pam_touch){300 + 40.0 * i, 260, 0.03 * i};
    }
    CHECK_OK(pam_sculpt_create_shape_from_touches(&r, m, &c, a, 10, b, 10, 0, NULL));
    check_valid(m, "two shapes");
    CHECK_EQ(poles_of(m), 4);
    check_undo_redo(m, &s, "shape from touches");
    a[4].x = NAN;
    mesh_state s2;
    state_capture(&s2, m);
    CHECK_REJECTED_UNCHANGED(pam_sculpt_create_shape_from_touches(&r, m, &c, a, 10, b, 10, 0, NULL),
                             PAM_ERR_NON_FINITE, &s2, m);
    state_free(&s2);
    state_free(&s);
    pam_mesh_destroy(m);
}

/* The capsule (10 loops of 16, radius 1, length 8) and a vertex of its
 * middle loop facing +x. */
static pam_mesh* sculpt_capsule(uint32_t* side_vertex) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = 10, o.spines = 16, o.radius = 1, o.length = 8;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &o))) return NULL;
    const double at[3] = {1.2, 0, 0.3};
    int found = 0;
    CHECK_OK(pam_sculpt_nearest_vertex(side_vertex, &found, m, at));
    return m;
}

void test_sculpt_branch_create_extend_delete(void) {
    uint32_t v = 0;
    pam_mesh* m = sculpt_capsule(&v);
    if (!m) return;
    double p[3];
    get_point(m, v, p);
    double curve[3 * 8];
    for (int i = 0; i < 8; ++i) curve[3 * i] = p[0] + 0.4 * i, curve[3 * i + 1] = p[1], curve[3 * i + 2] = p[2];
    mesh_state s0;
    state_capture(&s0, m);
    pam_branch_options bo;
    pam_branch_options_init(&bo);
    CHECK_NEAR(bo.normal_falloff, 1.0 / 3.0, 1e-15);
    pam_sculpt_result r = result();
    /* Refusals first: too wide, a pole, NaN, a bad id, a zero mirror normal. */
    CHECK_REJECTED_UNCHANGED(pam_sculpt_create_branch(&r, m, v, curve, 8, 50.0, NULL, NULL), PAM_ERR_INVALID_ARGUMENT,
                             &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_sculpt_create_branch(&r, m, 0, curve, 8, 1.0, NULL, NULL), PAM_ERR_INVALID_ARGUMENT,
                             &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_sculpt_create_branch(&r, m, 100000, curve, 8, 1.0, NULL, NULL), PAM_ERR_OUT_OF_RANGE,
                             &s0, m);
    const pam_plane zero = {{0, 0, 0}, {0, 0, 0}};
    CHECK_REJECTED_UNCHANGED(pam_sculpt_create_branch(&r, m, v, curve, 8, 1.0, NULL, &zero), PAM_ERR_INVALID_ARGUMENT,
                             &s0, m);
    curve[7] = NAN;
    CHECK_REJECTED_UNCHANGED(pam_sculpt_create_branch(&r, m, v, curve, 8, 1.0, NULL, NULL), PAM_ERR_NON_FINITE, &s0, m);
    curve[7] = p[1];
    CHECK_REJECTED_UNCHANGED(pam_sculpt_extend_branch(&r, m, v, curve, 8, NULL, NULL), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_sculpt_delete_branch(&r, m, 0, NULL, NULL), PAM_ERR_INVALID_ARGUMENT, &s0, m);

    /* Mirrored creation: two branches, one step. */
    const pam_plane yz = {{0, 0, 0}, {1, 0, 0}};
    CHECK_OK(pam_sculpt_create_branch(&r, m, v, curve, 8, 1.2, &bo, &yz));
    check_valid(m, "a mirrored pair of branches");
    CHECK(r.mirrored, "the twin was made");
    CHECK_EQ(r.pole_count, 2);
    CHECK_EQ(poles_of(m), 4);
    CHECK_EQ(journal_info(m).undo_steps, 1);
    check_undo_redo(m, &s0, "mirrored branches");
    double tip[3], twin[3];
    get_point(m, r.poles[0], tip);
    get_point(m, r.poles[1], twin);
    CHECK_NEAR(tip[0], -twin[0], 0.05);

    /* Extend the first branch's pole. */
    mesh_state s1;
    state_capture(&s1, m);
    double more[3 * 5];
    for (int i = 0; i < 5; ++i) more[3 * i] = tip[0] + 0.4 * i, more[3 * i + 1] = tip[1], more[3 * i + 2] = tip[2] + 0.2 * i;
    CHECK_OK(pam_sculpt_extend_branch(&r, m, r.poles[0], more, 5, NULL, NULL));
    check_valid(m, "the extended branch");
    CHECK(r.extended, "grew from the pole");
    CHECK_EQ(poles_of(m), 4);
    check_undo_redo(m, &s1, "extension");
    get_point(m, r.poles[0], tip);
    CHECK(tip[0] > 4.0, "the tip moved out (x = %g)", tip[0]);

    /* Delete it: pin a vertex halfway out, side towards the tip. */
    const double mid[3] = {0.5 * (p[0] + tip[0]), p[1], 0.5 * (p[2] + tip[2])};
    uint32_t pin = 0;
    int found = 0;
    CHECK_OK(pam_sculpt_nearest_vertex(&pin, &found, m, mid));
    mesh_state s2;
    state_capture(&s2, m);
    CHECK_OK(pam_sculpt_delete_branch(&r, m, pin, tip, NULL));
    check_valid(m, "after delete");
    CHECK_EQ(r.pole_count, 1);
    CHECK(r.removed_vertices > 10, "removed %llu vertices", (unsigned long long)r.removed_vertices);
    CHECK_EQ(poles_of(m), 4);
    check_undo_redo(m, &s2, "delete");
    state_free(&s0);
    state_free(&s1);
    state_free(&s2);
    pam_mesh_destroy(m);
}

void test_sculpt_strokes_on_screen(void) {
    uint32_t v = 0;
    pam_mesh* m = sculpt_capsule(&v);
    if (!m) return;
    const pam_camera c = camera_at(0, -12, 0, 0, 0, 0);
    pam_touch stroke[16];
    for (int i = 0; i < 16; ++i) stroke[i] = (pam_touch){500 + 15.0 * i, 400 + 2.0 * i, 0.02 * i};
    mesh_state s;
    state_capture(&s, m);
    pam_branch_options bo;
    pam_branch_options_init(&bo);
    bo.pick_pixels = 80;
    pam_sculpt_result r = result();
    CHECK_OK(pam_sculpt_branch_from_stroke(&r, m, &c, stroke, 16, &bo, NULL));
    check_valid(m, "a branch from a stroke");
    CHECK_EQ(poles_of(m), 3);
    check_undo_redo(m, &s, "branch from a stroke");
    /* A stroke in the empty corner misses the model. */
    mesh_state s1;
    state_capture(&s1, m);
    for (int i = 0; i < 16; ++i) stroke[i].x = 5 + i, stroke[i].y = 5;
    CHECK_REJECTED_UNCHANGED(pam_sculpt_branch_from_stroke(&r, m, &c, stroke, 16, &bo, NULL), PAM_ERR_INVALID_ARGUMENT,
                             &s1, m);
    stroke[3].t = -1; /* time runs backwards */
    CHECK_REJECTED_UNCHANGED(pam_sculpt_branch_from_stroke(&r, m, &c, stroke, 16, &bo, NULL), PAM_ERR_INVALID_ARGUMENT,
                             &s1, m);
    /* Delete it again by touch: the pin on the branch, the swipe across it. */
    double tip[3];
    get_point(m, r.poles[0], tip);
    pam_hit h;
    memset(&h, 0, sizeof h);
    h.struct_size = sizeof h;
    const pam_touch pin = {600, 402, 0};
    pam_touch swipe[3] = {{660, 380, 0}, {660, 402, 0.05}, {660, 420, 0.1}};
    CHECK_OK(pam_sculpt_delete_branch_at(&r, m, &c, &pin, swipe, 3, 60, NULL));
    check_valid(m, "after a touch delete");
    CHECK_EQ(poles_of(m), 3);
    state_free(&s);
    state_free(&s1);
    pam_mesh_destroy(m);
}

void test_sculpt_detach_move_paste_and_clones(void) {
    uint32_t v = 0;
    pam_mesh* m = sculpt_capsule(&v);
    if (!m) return;
    double p[3];
    get_point(m, v, p);
    double curve[3 * 8];
    for (int i = 0; i < 8; ++i) curve[3 * i] = p[0] + 0.45 * i, curve[3 * i + 1] = p[1], curve[3 * i + 2] = p[2];
    pam_sculpt_result r = result();
    CHECK_OK(pam_sculpt_create_branch(&r, m, v, curve, 8, 1.4, NULL, NULL));
    double tip[3];
    get_point(m, r.poles[0], tip);
    const double mid[3] = {p[0] + 1.5, p[1], p[2]};
    uint32_t pin = 0, target = 0;
    int found = 0;
    CHECK_OK(pam_sculpt_nearest_vertex(&pin, &found, m, mid));
    const double up[3] = {0, 1.0, 2.5};
    CHECK_OK(pam_sculpt_nearest_vertex(&target, &found, m, up));
    const size_t poles = poles_of(m);
    mesh_state s;
    state_capture(&s, m);
    const pam_journal_info j0 = journal_info(m);

    /* Detach, rotate, move, paste: one step; the old place is capped. */
    pam_branch_edit* e = NULL;
    CHECK_OK(pam_branch_edit_detach(&e, m, pin, tip));
    size_t n = 0;
    CHECK_OK(pam_branch_edit_get_vertices(NULL, 0, &n, e));
    CHECK(n > 8, "the detached branch has %zu vertices", n);
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_GROUP_STATE);
    pam_sculpt_result r2 = result();
    CHECK_STATUS(pam_sculpt_create_branch(&r2, m, v, curve, 8, 1.0, NULL, NULL), PAM_ERR_GROUP_STATE);
    /* The edit's group cannot be closed from outside; a group opened inside
     * it must be closed before the edit goes on. */
    CHECK_STATUS(pam_journal_end_group(m), PAM_ERR_GROUP_STATE);
    CHECK_OK(pam_journal_begin_group(m, "inside"));
    CHECK_STATUS(pam_branch_edit_rotate(e, 0.6), PAM_ERR_GROUP_STATE);
    CHECK_OK(pam_journal_end_group(m));
    CHECK_OK(pam_branch_edit_rotate(e, 0.6));
    CHECK_STATUS(pam_branch_edit_move_to(e, 0, NULL), PAM_ERR_INVALID_ARGUMENT); /* a pole */
    CHECK_STATUS(pam_branch_edit_rotate(e, NAN), PAM_ERR_NON_FINITE);
    CHECK_OK(pam_branch_edit_move_to(e, target, NULL));
    CHECK_OK(pam_branch_edit_paste(&r2, e));
    CHECK(r2.at_new_place && r2.pole_count == 1, "moved, the hole capped");
    pam_branch_edit_destroy(e);
    check_valid(m, "after reposition");
    CHECK_EQ(poles_of(m), poles + 1);
    CHECK_EQ(journal_info(m).undo_steps, j0.undo_steps + 1);
    check_undo_redo(m, &s, "detach-rotate-move-paste");

    /* A cancelled edit restores bit for bit. */
    mesh_state s1;
    state_capture(&s1, m);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&s, m), "back before the move");
    CHECK_OK(pam_branch_edit_detach(&e, m, pin, tip));
    CHECK_OK(pam_branch_edit_move_to(e, target, NULL));
    CHECK_OK(pam_branch_edit_cancel(e));
    pam_branch_edit_destroy(e);
    CHECK(state_matches(&s, m), "cancel restores the mesh");
    CHECK_EQ(journal_info(m).group_depth, 0);

    /* Copy and two clones (one mirrored pair). */
    const size_t poles0 = poles_of(m);
    CHECK_OK(pam_branch_edit_copy(&e, m, pin, tip));
    CHECK(state_matches(&s, m), "a copy changes nothing");
    CHECK_STATUS(pam_branch_edit_paste(&r2, e), PAM_ERR_INVALID_ARGUMENT); /* not placed */
    CHECK_OK(pam_branch_edit_move_to(e, target, NULL));
    CHECK_OK(pam_branch_edit_paste(&r2, e));
    const double low[3] = {0.95, 0.3, -2.5};
    CHECK_OK(pam_sculpt_nearest_vertex(&target, &found, m, low));
    const pam_plane yz = {{0, 0, 0}, {1, 0, 0}};
    CHECK_OK(pam_branch_edit_move_to(e, target, &yz));
    CHECK_OK(pam_branch_edit_paste(&r2, e));
    pam_branch_edit_destroy(e);
    check_valid(m, "after cloning");
    CHECK_EQ(poles_of(m), poles0 + 3);
    state_free(&s);
    state_free(&s1);
    pam_mesh_destroy(m);
}

void test_sculpt_null_and_bad_arguments(void) {
    pam_sculpt_result r = result();
    CHECK_STATUS(pam_sculpt_create_shape(&r, NULL, NULL, 0, NULL, 0, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_branch_edit_rotate(NULL, 0), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_branch_edit_paste(NULL, NULL), PAM_ERR_INVALID_ARGUMENT);
    pam_branch_edit_destroy(NULL);
    uint32_t v = 0;
    pam_mesh* m = sculpt_capsule(&v);
    if (!m) return;
    pam_sculpt_result small = result();
    small.struct_size = 4;
    double pts[6] = {0, 0, 0, 1, 0, 0}, radii[2] = {1, 1};
    CHECK_STATUS(pam_sculpt_create_shape(&small, m, pts, 2, radii, 2, NULL), PAM_ERR_INVALID_ARGUMENT);
    pam_shape_options so;
    pam_shape_options_init(&so);
    so.spines = 2;
    CHECK_STATUS(pam_sculpt_create_shape(&r, m, pts, 2, radii, 2, &so), PAM_ERR_INVALID_ARGUMENT);
    pam_branch_edit* e = NULL;
    CHECK_STATUS(pam_branch_edit_detach(&e, m, 0, NULL), PAM_ERR_INVALID_ARGUMENT); /* a pole */
    CHECK(e == NULL, "no edit on failure");
    pam_torus_options to;
    pam_torus_options_init(&to);
    pam_mesh* t = NULL;
    CHECK_OK(pam_mesh_create_torus(&t, &to));
    CHECK_STATUS(pam_sculpt_delete_branch(&r, t, 0, NULL, NULL), PAM_ERR_NOT_PAM); /* no loop separates it */
    pam_mesh_destroy(t);
    pam_mesh_destroy(m);
}
