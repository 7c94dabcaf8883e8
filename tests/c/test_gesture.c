/*
 * tests/c — the §6 gestures through the C ABI (pam.h "Gestures"): posing
 * (touch and 3D forms), sculpting (touch) and brushes (3D). For each: an
 * update writes no journal step and the changed-vertex query lists exactly
 * the vertices that moved, with the positions pam_mesh_get_positions gives
 * and unit normals; end adds one undo step, undone and redone bit for bit;
 * cancel restores bit for bit; bad input (NaN touches, a singular camera,
 * pin and pivot on one loop, NULL, a mutating call during an active
 * gesture) is refused with a status and changes nothing. The render buffer:
 * 2 triangles per quad, 1 per triangle, unit normals.
 */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A capsule along z: 21 rib loops of 12 vertices, radius 1, poles at z = +-6. */
static pam_mesh* tube(void) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = 21;
    o.spines = 12;
    o.radius = 1;
    o.length = 12;
    pam_mesh* m = NULL;
    return CHECK_OK(pam_mesh_create_capsule(&m, &o)) ? m : NULL;
}

/* A 1000 x 800 perspective camera at eye looking at target, z up. */
static pam_camera camera_at(const double e[3], const double target[3]) {
    pam_camera c;
    pam_camera_init(&c);
    double f[3] = {target[0] - e[0], target[1] - e[1], target[2] - e[2]}, up[3] = {0, 0, 1};
    const double fl = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (int i = 0; i < 3; ++i) f[i] /= fl;
    double s[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
    const double sl = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int i = 0; i < 3; ++i) s[i] /= sl;
    const double u[3] = {s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
    const double view[16] = {s[0], s[1], s[2], -(s[0] * e[0] + s[1] * e[1] + s[2] * e[2]),
                             u[0], u[1], u[2], -(u[0] * e[0] + u[1] * e[1] + u[2] * e[2]),
                             -f[0], -f[1], -f[2], f[0] * e[0] + f[1] * e[1] + f[2] * e[2],
                             0, 0, 0, 1};
    const double n = 0.1, far = 100, t = 1 / tan(0.4), aspect = 1.25;
    const double proj[16] = {t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (far + n) / (n - far), 2 * far * n / (n - far),
                             0, 0, -1, 0};
    memcpy(c.view, view, sizeof view);
    memcpy(c.projection, proj, sizeof proj);
    c.width = 1000;
    c.height = 800;
    return c;
}

/* Screen position (pixels, y down) of a model point. */
static pam_touch project(const pam_camera* c, const double p[3], double t) {
    double v[4], q[4];
    for (int r = 0; r < 4; ++r) v[r] = c->view[4 * r] * p[0] + c->view[4 * r + 1] * p[1] + c->view[4 * r + 2] * p[2] + c->view[4 * r + 3];
    for (int r = 0; r < 4; ++r)
        q[r] = c->projection[4 * r] * v[0] + c->projection[4 * r + 1] * v[1] + c->projection[4 * r + 2] * v[2] +
               c->projection[4 * r + 3] * v[3];
    pam_touch s = {(q[0] / q[3] + 1) * 0.5 * c->width, (1 - q[1] / q[3]) * 0.5 * c->height, t};
    return s;
}

static double* positions_of(const pam_mesh* m, size_t* n) {
    CHECK_OK(pam_mesh_get_positions(NULL, 0, n, m));
    double* p = (double*)test_calloc(3 * *n + 3, sizeof(double));
    CHECK_OK(pam_mesh_get_positions(p, *n, n, m));
    return p;
}

static uint32_t vertex_near(const pam_mesh* m, double x, double y, double z) {
    const double p[3] = {x, y, z};
    uint32_t v = 0;
    int found = 0;
    CHECK_OK(pam_sculpt_nearest_vertex(&v, &found, m, p));
    CHECK(found, "a vertex near (%g, %g, %g)", x, y, z);
    return v;
}

static pam_gesture_result result(void) {
    pam_gesture_result r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    return r;
}

/* The changed-vertex query of g since `since` against the mesh now and the
 * positions `before` it had at that stamp: every vertex that moved is
 * listed, once; the listed positions are the mesh's, the normals unit.
 * Returns how many were listed and sets *stamp to the stamp now. */
static size_t check_changed(const pam_gesture* g, const pam_mesh* m, const double* before, uint64_t since,
                            uint64_t* stamp, const char* what) {
    size_t count = 0, n = 0;
    if (!CHECK_OK(pam_gesture_get_changed(NULL, NULL, NULL, 0, &count, stamp, g, since))) return 0;
    double* now = positions_of(m, &n);
    uint32_t* ids = (uint32_t*)test_calloc(count + 1, sizeof(uint32_t));
    double* pos = (double*)test_calloc(3 * count + 3, sizeof(double));
    double* nrm = (double*)test_calloc(3 * count + 3, sizeof(double));
    char* listed = (char*)test_calloc(n + 1, 1);
    size_t got = 0;
    if (count > 0) {
        CHECK_STATUS(pam_gesture_get_changed(ids, pos, nrm, count - 1, &got, NULL, g, since), PAM_ERR_BUFFER_TOO_SMALL);
    }
    CHECK_OK(pam_gesture_get_changed(ids, pos, nrm, count, &got, stamp, g, since));
    CHECK_EQ(got, count);
    int bad_id = 0, twice = 0, wrong_position = 0, not_unit = 0, missing = 0;
    for (size_t i = 0; i < count; ++i) {
        if (ids[i] >= n) {
            bad_id = 1;
            continue;
        }
        if (listed[ids[i]]) twice = 1;
        listed[ids[i]] = 1;
        if (memcmp(pos + 3 * i, now + 3 * ids[i], 3 * sizeof(double)) != 0) wrong_position = 1;
        const double len = sqrt(nrm[3 * i] * nrm[3 * i] + nrm[3 * i + 1] * nrm[3 * i + 1] + nrm[3 * i + 2] * nrm[3 * i + 2]);
        if (fabs(len - 1) > 1e-9) not_unit = 1;
    }
    for (size_t v = 0; v < n; ++v)
        if (!listed[v] && memcmp(before + 3 * v, now + 3 * v, 3 * sizeof(double)) != 0) missing = 1;
    CHECK(!bad_id, "%s: a changed id is not a vertex", what);
    CHECK(!twice, "%s: a changed vertex is listed twice", what);
    CHECK(!wrong_position, "%s: a changed position differs from pam_mesh_get_positions", what);
    CHECK(!not_unit, "%s: a changed normal is not unit length", what);
    CHECK(!missing, "%s: a vertex moved but is not listed as changed", what);
    free(now);
    free(ids);
    free(pos);
    free(nrm);
    free(listed);
    return count;
}

/* The moved vertices between two position arrays. */
static size_t moved_between(const double* a, const double* b, size_t n) {
    size_t k = 0;
    for (size_t v = 0; v < n; ++v) k += memcmp(a + 3 * v, b + 3 * v, 3 * sizeof(double)) != 0;
    return k;
}

/* End g and check: one undo step more, undo gives `before`, redo the ended state. */
static void check_end_undo_redo(pam_gesture* g, pam_mesh* m, const mesh_state* before, const char* what) {
    const size_t steps = journal_info(m).undo_steps;
    pam_gesture_result r = result();
    CHECK_OK(pam_gesture_end(&r, g));
    CHECK_EQ(journal_info(m).undo_steps, steps + 1);
    CHECK(r.moved_vertices > 0, "%s: the result counts the moved vertices", what);
    mesh_state after;
    state_capture(&after, m);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(before, m), "%s: undo is not bit-exact", what);
    CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&after, m), "%s: redo is not bit-exact", what);
    state_free(&after);
    int active = 1;
    CHECK_OK(pam_gesture_get_kind(NULL, &active, g));
    CHECK(!active, "%s: an ended gesture is not active", what);
    CHECK_STATUS(pam_gesture_end(NULL, g), PAM_ERR_GROUP_STATE);
    CHECK_STATUS(pam_gesture_update_amount(g, 0.1), PAM_ERR_GROUP_STATE);
}

/* While g is active, calls that change the mesh are refused and change nothing. */
static void check_mutations_refused(pam_mesh* m) {
    mesh_state s;
    state_capture(&s, m);
    const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    CHECK_REJECTED_UNCHANGED(pam_journal_undo(m), PAM_ERR_GROUP_STATE, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_transform(m, identity), PAM_ERR_GROUP_STATE, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_journal_begin_group(m, "during"), PAM_ERR_GROUP_STATE, &s, m);
    pam_gesture* other = NULL;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_brush_at(&other, m, 30, 1.0, PAM_BRUSH_DISPLACE, NULL),
                             PAM_ERR_GROUP_STATE, &s, m);
    CHECK(other == NULL, "a refused begin hands out no gesture");
    /* Reading calls still work. */
    CHECK_EQ(get_counts(m).vertices, s.vertex_count);
    state_free(&s);
}

void test_gesture_pose_3d(void) {
    pam_mesh* m = tube();
    if (!m) return;
    const uint32_t pin = vertex_near(m, 1, 0, -2), pivot = vertex_near(m, 1, 0, 2);
    mesh_state before;
    state_capture(&before, m);
    size_t n = 0;
    double* p0 = positions_of(m, &n);
    const size_t steps = journal_info(m).undo_steps;

    pam_gesture* g = NULL;
    if (!CHECK_OK(pam_gesture_begin_pose_at(&g, m, pin, pivot, NULL))) goto done;
    int kind = -1, active = 0;
    CHECK_OK(pam_gesture_get_kind(&kind, &active, g));
    CHECK(kind == PAM_GESTURE_POSE && active, "an active pose gesture (kind %d)", kind);
    check_mutations_refused(m);
    /* Bend 30 degrees about x. */
    const double a = 30 * 3.14159265358979323846 / 180;
    const double bend[16] = {1, 0, 0, 0, 0, cos(a), -sin(a), 0, 0, sin(a), cos(a), 0, 0, 0, 0, 1};
    CHECK_OK(pam_gesture_update_transform(g, bend));
    CHECK_EQ(journal_info(m).undo_steps, steps);
    uint64_t stamp = 0;
    const size_t changed = check_changed(g, m, p0, 0, &stamp, "pose update");
    double* p1 = positions_of(m, &n);
    CHECK(changed >= moved_between(p0, p1, n) && moved_between(p0, p1, n) > 12,
          "the pose moves the tip side (%zu moved, %zu listed)", moved_between(p0, p1, n), changed);
    /* The pin's far side does not move: the pole at z = -6. */
    const uint32_t far = vertex_near(m, 0.3, 0, -5.5);
    CHECK(memcmp(p0 + 3 * far, p1 + 3 * far, 3 * sizeof(double)) == 0, "the pin's far side stays");
    /* Nothing written since the stamp: an empty list. */
    size_t none = 99;
    CHECK_OK(pam_gesture_get_changed(NULL, NULL, NULL, 0, &none, NULL, g, stamp));
    CHECK_EQ(none, 0);
    /* A bad update is refused and changes nothing. */
    mesh_state mid;
    state_capture(&mid, m);
    double nan_m[16];
    memcpy(nan_m, bend, sizeof bend);
    nan_m[5] = NAN;
    CHECK_REJECTED_UNCHANGED(pam_gesture_update_transform(g, nan_m), PAM_ERR_NON_FINITE, &mid, m);
    double mirror_m[16] = {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    CHECK_REJECTED_UNCHANGED(pam_gesture_update_transform(g, mirror_m), PAM_ERR_INVALID_ARGUMENT, &mid, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_update_amount(g, 0.5), PAM_ERR_INVALID_ARGUMENT, &mid, m);
    const pam_touch two[2] = {{1, 1, 0}, {9, 9, 0}};
    CHECK_REJECTED_UNCHANGED(pam_gesture_update_touches(g, two), PAM_ERR_INVALID_ARGUMENT, &mid, m);
    state_free(&mid);
    /* A second update starts again from the begin positions. */
    CHECK_OK(pam_gesture_update_transform(g, bend));
    double* p2 = positions_of(m, &n);
    CHECK(memcmp(p1, p2, 3 * n * sizeof(double)) == 0, "the same transform gives the same bits");
    check_end_undo_redo(g, m, &before, "pose");
    pam_gesture_destroy(g);
    free(p1);
    free(p2);

    /* Cancel is bit-exact; an inferred pin works. */
    state_capture(&mid, m);
    g = NULL;
    if (CHECK_OK(pam_gesture_begin_pose_at(&g, m, PAM_GESTURE_INFERRED_PIN, vertex_near(m, 1, 0, 3.5), NULL))) {
        CHECK_OK(pam_gesture_update_transform(g, bend));
        CHECK(!state_matches(&mid, m), "the inferred-pin pose moves the mesh");
        const size_t steps_now = journal_info(m).undo_steps;
        CHECK_OK(pam_gesture_cancel(g));
        CHECK(state_matches(&mid, m), "cancel is bit-exact");
        CHECK_EQ(journal_info(m).undo_steps, steps_now);
        CHECK_OK(pam_gesture_cancel(g)); /* a finished gesture: no-op */
        /* The mesh accepts edits again. */
        CHECK_OK(pam_journal_undo(m));
        CHECK_OK(pam_journal_redo(m));
    }
    pam_gesture_destroy(g);
    /* destroy cancels an active gesture. */
    g = NULL;
    if (CHECK_OK(pam_gesture_begin_pose_at(&g, m, pin, pivot, NULL))) {
        CHECK_OK(pam_gesture_update_transform(g, bend));
        pam_gesture_destroy(g);
        CHECK(state_matches(&mid, m), "destroy cancels");
        CHECK_OK(pam_journal_undo(m));
        CHECK(state_matches(&before, m), "after destroy the mesh is free again");
    }
    state_free(&mid);

    /* Errors: nothing changes, no handle. */
    mesh_state s;
    state_capture(&s, m);
    g = NULL;
    const uint32_t same_loop = vertex_near(m, -1, 0, -2);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose_at(&g, m, pin, same_loop, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose_at(&g, m, pin, 100000, NULL), PAM_ERR_OUT_OF_RANGE, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose_at(&g, m, 0, pivot, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose_at(NULL, m, pin, pivot, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK_STATUS(pam_gesture_begin_pose_at(&g, NULL, pin, pivot, NULL), PAM_ERR_INVALID_ARGUMENT);
    pam_gesture_options o;
    pam_gesture_options_init(&o);
    o.inferred_pin_radii = -1;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose_at(&g, m, pin, pivot, &o), PAM_ERR_INVALID_ARGUMENT, &s, m);
    o.struct_size = 4;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose_at(&g, m, pin, pivot, &o), PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK(g == NULL, "refused begins hand out no gesture");
    CHECK_STATUS(pam_gesture_update_transform(NULL, bend), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_gesture_end(NULL, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_gesture_cancel(NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_gesture_get_stamp(NULL, NULL), PAM_ERR_INVALID_ARGUMENT);
    pam_gesture_destroy(NULL);
    state_free(&s);
done:
    free(p0);
    state_free(&before);
    pam_mesh_destroy(m);
}

void test_gesture_pose_touch(void) {
    pam_mesh* m = tube();
    if (!m) return;
    size_t n = 0;
    double* p0 = positions_of(m, &n);
    const uint32_t pin = vertex_near(m, 0, -1, -2), pivot = vertex_near(m, 0, -1, 2);
    const double eye[3] = {0, -14, p0[3 * pivot + 2]}, at[3] = {0, 0, p0[3 * pivot + 2]};
    const pam_camera c = camera_at(eye, at);
    const pam_touch tpin = project(&c, p0 + 3 * pin, 0), tpiv = project(&c, p0 + 3 * pivot, 0);
    const pam_touch f0[2] = {{tpiv.x - 60, tpiv.y, 0}, {tpiv.x + 60, tpiv.y, 0}};
    mesh_state before;
    state_capture(&before, m);

    /* Errors first: NaN touch, singular camera, a touch off the model, pin and pivot on one loop. */
    pam_gesture* g = NULL;
    pam_touch nan_touch = tpiv;
    nan_touch.x = NAN;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose(&g, m, &c, &tpin, &nan_touch, f0, NULL), PAM_ERR_NON_FINITE,
                             &before, m);
    pam_touch nan_fingers[2] = {f0[0], f0[1]};
    nan_fingers[1].y = NAN;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose(&g, m, &c, &tpin, &tpiv, nan_fingers, NULL), PAM_ERR_NON_FINITE,
                             &before, m);
    pam_camera singular = c;
    memset(singular.projection, 0, sizeof singular.projection);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose(&g, m, &singular, &tpin, &tpiv, f0, NULL),
                             PAM_ERR_INVALID_ARGUMENT, &before, m);
    const pam_touch corner = {2, 2, 0};
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose(&g, m, &c, &tpin, &corner, f0, NULL), PAM_ERR_NOT_PAM, &before, m);
    const pam_touch near_pin = {tpin.x + 1, tpin.y, 0};
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose(&g, m, &c, &tpin, &near_pin, f0, NULL), PAM_ERR_INVALID_ARGUMENT,
                             &before, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose(&g, m, NULL, &tpin, &tpiv, f0, NULL), PAM_ERR_INVALID_ARGUMENT,
                             &before, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose(&g, m, &c, &tpin, NULL, f0, NULL), PAM_ERR_INVALID_ARGUMENT,
                             &before, m);
    CHECK(g == NULL, "refused begins hand out no gesture");

    if (!CHECK_OK(pam_gesture_begin_pose(&g, m, &c, &tpin, &tpiv, f0, NULL))) goto done;
    check_mutations_refused(m);
    /* Twist 25 degrees on screen. */
    const double tw = 25 * 3.14159265358979323846 / 180;
    const pam_touch f1[2] = {{tpiv.x - 60 * cos(tw), tpiv.y - 60 * sin(tw), 0.1},
                             {tpiv.x + 60 * cos(tw), tpiv.y + 60 * sin(tw), 0.1}};
    CHECK_OK(pam_gesture_update_touches(g, f1));
    uint64_t stamp = 0;
    CHECK(check_changed(g, m, p0, 0, &stamp, "pose touch update") > 12, "the twist moves the tip side");
    double* p1 = positions_of(m, &n);
    /* A NaN sample mid-gesture is refused and changes nothing. */
    mesh_state mid;
    state_capture(&mid, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_update_touches(g, nan_fingers), PAM_ERR_NON_FINITE, &mid, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_update_touches(g, NULL), PAM_ERR_INVALID_ARGUMENT, &mid, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_update_transform(g, p0), PAM_ERR_INVALID_ARGUMENT, &mid, m);
    state_free(&mid);
    /* Pan: the changes since the twist's stamp are listed against the twist's positions. */
    const pam_touch f2[2] = {{f0[0].x + 40, f0[0].y - 30, 0.2}, {f0[1].x + 40, f0[1].y - 30, 0.2}};
    CHECK_OK(pam_gesture_update_touches(g, f2));
    check_changed(g, m, p1, stamp, &stamp, "pose pan");
    check_end_undo_redo(g, m, &before, "pose touch");
    pam_gesture_destroy(g);
    free(p1);
done:
    free(p0);
    state_free(&before);
    pam_mesh_destroy(m);
}

void test_gesture_sculpt_touch(void) {
    pam_mesh* m = tube();
    if (!m) return;
    size_t n = 0;
    double* p0 = positions_of(m, &n);
    const double eye[3] = {0, -10, 0}, at[3] = {0, 0, 0};
    const pam_camera c = camera_at(eye, at);
    const double front[3] = {0, -1, 0};
    const pam_touch mid = project(&c, front, 0);
    const pam_touch f0[2] = {{mid.x - 50, mid.y, 0}, {mid.x + 50, mid.y, 0}};
    const uint32_t centre = vertex_near(m, 0, -1, 0);
    mesh_state before;
    state_capture(&before, m);
    const size_t steps = journal_info(m).undo_steps;

    pam_gesture* g = NULL;
    if (!CHECK_OK(pam_gesture_begin_sculpt(&g, m, &c, f0, NULL))) goto done;
    int kind = -1;
    CHECK_OK(pam_gesture_get_kind(&kind, NULL, g));
    CHECK_EQ(kind, PAM_GESTURE_SCULPT);
    check_mutations_refused(m);
    /* Gather the fingers: a bump; the vertex under them moves outwards (-y). */
    const pam_touch f1[2] = {{mid.x - 30, mid.y, 0.1}, {mid.x + 30, mid.y, 0.1}};
    CHECK_OK(pam_gesture_update_touches(g, f1));
    uint64_t stamp = 0;
    CHECK(check_changed(g, m, p0, 0, &stamp, "sculpt update") > 1, "the bump moves vertices");
    double* p1 = positions_of(m, &n);
    CHECK(p1[3 * centre + 1] < p0[3 * centre + 1] - 1e-3, "gathering raises a bump (y %g -> %g)",
          p0[3 * centre + 1], p1[3 * centre + 1]);
    CHECK_EQ(journal_info(m).undo_steps, steps);
    /* Cancel is bit-exact, then a new gesture ends as one step. */
    CHECK_OK(pam_gesture_cancel(g));
    CHECK(state_matches(&before, m), "cancel is bit-exact");
    size_t restored = 0;
    CHECK_OK(pam_gesture_get_changed(NULL, NULL, NULL, 0, &restored, NULL, g, stamp));
    CHECK(restored > 0, "cancel lists the restored vertices");
    CHECK_STATUS(pam_gesture_update_touches(g, f1), PAM_ERR_GROUP_STATE);
    pam_gesture_destroy(g);
    g = NULL;
    /* Spread: a dent. */
    if (CHECK_OK(pam_gesture_begin_sculpt(&g, m, &c, f0, NULL))) {
        const pam_touch f2[2] = {{mid.x - 70, mid.y, 0.1}, {mid.x + 70, mid.y, 0.1}};
        CHECK_OK(pam_gesture_update_touches(g, f2));
        double* p2 = positions_of(m, &n);
        CHECK(p2[3 * centre + 1] > p0[3 * centre + 1] + 1e-3, "spreading makes a dent");
        check_changed(g, m, p0, 0, &stamp, "dent");
        free(p2);
        check_end_undo_redo(g, m, &before, "sculpt touch");
    }
    pam_gesture_destroy(g);
    /* Errors: fingers on one point, off the model, NaN, singular camera. */
    mesh_state s;
    state_capture(&s, m);
    g = NULL;
    const pam_touch same[2] = {f0[0], f0[0]};
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_sculpt(&g, m, &c, same, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    const pam_touch off[2] = {{2, 2, 0}, {40, 2, 0}};
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_sculpt(&g, m, &c, off, NULL), PAM_ERR_NOT_PAM, &s, m);
    pam_touch nan_f[2] = {f0[0], f0[1]};
    nan_f[0].t = NAN;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_sculpt(&g, m, &c, nan_f, NULL), PAM_ERR_NON_FINITE, &s, m);
    pam_camera singular = c;
    memset(singular.view, 0, sizeof singular.view);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_sculpt(&g, m, &singular, f0, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_sculpt(&g, m, &c, NULL, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK(g == NULL, "refused begins hand out no gesture");
    state_free(&s);
    free(p1);
done:
    free(p0);
    state_free(&before);
    pam_mesh_destroy(m);
}

void test_gesture_brush_3d(void) {
    pam_mesh* m = tube();
    if (!m) return;
    size_t n = 0;
    double* p0 = positions_of(m, &n);
    const uint32_t centre = vertex_near(m, 1, 0, 0);
    mesh_state before;
    state_capture(&before, m);
    pam_gesture* g = NULL;
    if (CHECK_OK(pam_gesture_begin_brush_at(&g, m, centre, 1.5, PAM_BRUSH_DISPLACE, NULL))) {
        CHECK_OK(pam_gesture_update_amount(g, 0.3));
        double* p1 = positions_of(m, &n);
        CHECK_NEAR(p1[3 * centre], p0[3 * centre] + 0.3, 1e-2);
        uint64_t stamp = 0;
        check_changed(g, m, p0, 0, &stamp, "brush");
        mesh_state mid;
        state_capture(&mid, m);
        CHECK_REJECTED_UNCHANGED(pam_gesture_update_amount(g, NAN), PAM_ERR_NON_FINITE, &mid, m);
        state_free(&mid);
        check_end_undo_redo(g, m, &before, "brush");
        free(p1);
    }
    pam_gesture_destroy(g);
    g = NULL;
    /* Rib smoothing after a bump flattens it again. */
    mesh_state bumped;
    state_capture(&bumped, m);
    double* pb = positions_of(m, &n);
    if (CHECK_OK(pam_gesture_begin_brush_at(&g, m, centre, 1.5, PAM_BRUSH_SMOOTH_RIBS, NULL))) {
        int kind = -1;
        CHECK_OK(pam_gesture_get_kind(&kind, NULL, g));
        CHECK_EQ(kind, PAM_GESTURE_SMOOTH_RIBS);
        CHECK_OK(pam_gesture_update_amount(g, 1.0));
        double* ps = positions_of(m, &n);
        CHECK(ps[3 * centre] < pb[3 * centre] - 1e-3, "smoothing pulls the bump back (x %g -> %g)", pb[3 * centre],
              ps[3 * centre]);
        uint64_t stamp = 0;
        check_changed(g, m, pb, 0, &stamp, "smooth ribs");
        check_end_undo_redo(g, m, &bumped, "smooth ribs");
        free(ps);
    }
    pam_gesture_destroy(g);
    /* Umbrella smoothing (volume kept) flattens the bump too (the rib smoothing undone first). */
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&bumped, m), "undo gives the bump back");
    g = NULL;
    if (CHECK_OK(pam_gesture_begin_brush_at(&g, m, centre, 1.5, PAM_BRUSH_SMOOTH, NULL))) {
        int kind = -1;
        CHECK_OK(pam_gesture_get_kind(&kind, NULL, g));
        CHECK_EQ(kind, PAM_GESTURE_SMOOTH);
        CHECK_OK(pam_gesture_update_amount(g, 1.0));
        double* ps = positions_of(m, &n);
        CHECK(ps[3 * centre] < pb[3 * centre] - 1e-3, "umbrella smoothing pulls the bump back (x %g -> %g)",
              pb[3 * centre], ps[3 * centre]);
        uint64_t stamp = 0;
        check_changed(g, m, pb, 0, &stamp, "smooth");
        CHECK_OK(pam_gesture_cancel(g));
        CHECK(state_matches(&bumped, m), "cancel is bit-exact");
        free(ps);
    }
    pam_gesture_destroy(g);
    free(pb);
    state_free(&bumped);
    /* Errors: a pole, a radius not positive or NaN, a bad mode, a bad id. */
    mesh_state s;
    state_capture(&s, m);
    g = NULL;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_brush_at(&g, m, 0, 1.0, PAM_BRUSH_DISPLACE, NULL),
                             PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_brush_at(&g, m, centre, 0.0, PAM_BRUSH_DISPLACE, NULL),
                             PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_brush_at(&g, m, centre, NAN, PAM_BRUSH_DISPLACE, NULL),
                             PAM_ERR_NON_FINITE, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_brush_at(&g, m, centre, 1.0, 7, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_brush_at(&g, m, 100000, 1.0, PAM_BRUSH_DISPLACE, NULL),
                             PAM_ERR_OUT_OF_RANGE, &s, m);
    CHECK(g == NULL, "refused begins hand out no gesture");
    /* A gesture is refused while a branch edit is open. */
    pam_branch_edit* e = NULL;
    const double tip[3] = {0, 0, 6};
    if (CHECK_OK(pam_branch_edit_detach(&e, m, vertex_near(m, 1, 0, 3), tip))) {
        mesh_state detached;
        state_capture(&detached, m);
        CHECK_REJECTED_UNCHANGED(pam_gesture_begin_brush_at(&g, m, centre, 1.0, PAM_BRUSH_DISPLACE, NULL),
                                 PAM_ERR_GROUP_STATE, &detached, m);
        state_free(&detached);
        CHECK_OK(pam_branch_edit_cancel(e));
        CHECK(state_matches(&s, m), "the cancelled edit restores the mesh");
    }
    pam_branch_edit_destroy(e);
    state_free(&s);
    free(p0);
    state_free(&before);
    pam_mesh_destroy(m);
}

void test_gesture_render_buffer(void) {
    pam_mesh* m = tube();
    if (!m) return;
    const pam_counts k = get_counts(m);
    size_t faces = 0, indices = 0;
    CHECK_OK(pam_mesh_get_faces(NULL, 0, NULL, 0, &faces, &indices, m));
    uint32_t* sizes = (uint32_t*)test_calloc(faces, sizeof(uint32_t));
    uint32_t* idx = (uint32_t*)test_calloc(indices, sizeof(uint32_t));
    CHECK_OK(pam_mesh_get_faces(sizes, faces, idx, indices, &faces, &indices, m));
    size_t quads = 0, tris = 0;
    for (size_t f = 0; f < faces; ++f) quads += sizes[f] == 4, tris += sizes[f] == 3;
    CHECK(quads > 0 && tris > 0, "the capsule has quads and triangles");

    size_t nt = 0, nv = 0;
    CHECK_OK(pam_mesh_get_render_buffer(NULL, 0, &nt, NULL, NULL, 0, &nv, m));
    CHECK_EQ(nt, 2 * quads + tris);
    CHECK_EQ(nv, k.vertices);
    uint32_t* t = (uint32_t*)test_calloc(3 * nt, sizeof(uint32_t));
    double* normals = (double*)test_calloc(3 * nv, sizeof(double));
    double* colors = (double*)test_calloc(3 * nv, sizeof(double));
    CHECK_STATUS(pam_mesh_get_render_buffer(t, nt - 1, &nt, normals, NULL, nv, &nv, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK_STATUS(pam_mesh_get_render_buffer(t, nt, &nt, normals, colors, nv - 1, &nv, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK_STATUS(pam_mesh_get_render_buffer(t, nt, NULL, normals, colors, nv, &nv, m), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_get_render_buffer(t, nt, &nt, normals, colors, nv, &nv, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_OK(pam_mesh_get_render_buffer(t, nt, &nt, normals, colors, nv, &nv, m));
    int bad_index = 0, not_unit = 0, bad_color = 0, outward = 1;
    size_t np = 0;
    double* p = positions_of(m, &np);
    for (size_t i = 0; i < 3 * nt; ++i) bad_index |= t[i] >= nv;
    for (size_t v = 0; v < nv; ++v) {
        const double* x = normals + 3 * v;
        if (fabs(sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1) > 1e-12) not_unit = 1;
        for (int a = 0; a < 3; ++a) bad_color |= !(colors[3 * v + a] >= 0 && colors[3 * v + a] <= 1);
        /* On the convex capsule every normal points away from the centre. */
        if (x[0] * p[3 * v] + x[1] * p[3 * v + 1] + x[2] * p[3 * v + 2] <= 0) outward = 0;
    }
    CHECK(!bad_index, "render triangle indices are vertices");
    CHECK(!not_unit, "render normals are unit length");
    CHECK(!bad_color, "render colours are in [0, 1]");
    CHECK(outward, "render normals point outwards on the capsule");
    /* Two vertices of one rib loop share a colour; a pole's differs. */
    const uint32_t a = vertex_near(m, 1, 0, 0), b = vertex_near(m, -1, 0, 0);
    CHECK(memcmp(colors + 3 * a, colors + 3 * b, 3 * sizeof(double)) == 0, "a rib loop has one colour");
    CHECK(memcmp(colors + 3 * a, colors, 3 * sizeof(double)) != 0, "the pole's colour differs");
    free(p);
    free(t);
    free(normals);
    free(colors);
    free(sizes);
    free(idx);
    pam_mesh_destroy(m);
}

/* Dynamic resolution at end: a pose that stretches the tip side to twice
 * its length refines the stretched regions inside the one journal step;
 * undo gives the begin state back bit for bit, redo the refined mesh. */
void test_gesture_dynamic_resolution(void) {
    pam_mesh* m = tube();
    if (!m) return;
    const uint32_t pin = vertex_near(m, 1, 0, -1), pivot = vertex_near(m, 1, 0, 1);
    mesh_state before;
    state_capture(&before, m);
    const size_t v0 = get_counts(m).vertices;
    const size_t steps = journal_info(m).undo_steps;
    pam_gesture_options o;
    pam_gesture_options_init(&o);
    CHECK_EQ(o.target_edge_length, 0);
    CHECK_EQ(o.resolution_rounds, 16);
    /* Bad resolution options are refused at begin. */
    pam_gesture* g = NULL;
    o.target_edge_length = 0.8;
    o.min_edge_length = 0.5;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose_at(&g, m, pin, pivot, &o), PAM_ERR_INVALID_ARGUMENT, &before, m);
    o.min_edge_length = NAN;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pose_at(&g, m, pin, pivot, &o), PAM_ERR_INVALID_ARGUMENT, &before, m);
    o.min_edge_length = 0;
    if (!CHECK_OK(pam_gesture_begin_pose_at(&g, m, pin, pivot, &o))) goto done;
    /* Stretch along z (the skeleton) by 2. */
    const double stretch[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
    CHECK_OK(pam_gesture_update_transform(g, stretch));
    CHECK_EQ(get_counts(m).vertices, v0);
    pam_gesture_result r = result();
    CHECK_OK(pam_gesture_end(&r, g));
    CHECK(r.new_vertices > 0 && r.refined > 0, "the stretched part is refined (%u new vertices, %u refined)",
          r.new_vertices, r.refined);
    CHECK_EQ(r.first_new_vertex, v0);
    CHECK_EQ(get_counts(m).vertices, v0 + r.new_vertices);
    CHECK_EQ(journal_info(m).undo_steps, steps + 1);
    pam_violation v;
    pam_violation_init(&v);
    CHECK(pam_mesh_validate(&v, m, NULL) == PAM_OK, "the refined mesh is a valid PAM: %s", v.message);
    mesh_state after;
    state_capture(&after, m);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&before, m), "one undo takes back the pose and the refinement");
    CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&after, m), "redo is bit-exact");
    state_free(&after);
    pam_gesture_destroy(g);
    /* Without a target the same pose adds no vertices. */
    g = NULL;
    if (CHECK_OK(pam_gesture_begin_pose_at(&g, m, pin, pivot, NULL))) {
        const size_t v1 = get_counts(m).vertices;
        CHECK_OK(pam_gesture_update_transform(g, stretch));
        r = result();
        CHECK_OK(pam_gesture_end(&r, g));
        CHECK_EQ(r.new_vertices, 0);
        CHECK_EQ(get_counts(m).vertices, v1);
    }
    pam_gesture_destroy(g);
done:
    state_free(&before);
    pam_mesh_destroy(m);
}

/* Radius of vertex v about the z axis. */
static double radius_of(const double* p, uint32_t v) { return sqrt(p[3 * v] * p[3 * v] + p[3 * v + 1] * p[3 * v + 1]); }

void test_gesture_contour(void) {
    pam_mesh* m = tube();
    if (!m) return;
    size_t n = 0;
    double* p0 = positions_of(m, &n);
    const uint32_t right = vertex_near(m, 1, 0, 0), left = vertex_near(m, -1, 0, 0);
    mesh_state before;
    state_capture(&before, m);
    /* Both sides: the loop widens by the scale at the centre. */
    pam_gesture* g = NULL;
    if (CHECK_OK(pam_gesture_begin_contour_at(&g, m, right, NULL, NULL, NULL))) {
        int kind = -1;
        CHECK_OK(pam_gesture_get_kind(&kind, NULL, g));
        CHECK_EQ(kind, PAM_GESTURE_CONTOUR);
        check_mutations_refused(m);
        CHECK_OK(pam_gesture_update_amount(g, 1.3));
        double* p1 = positions_of(m, &n);
        CHECK_NEAR(radius_of(p1, right), 1.3 * radius_of(p0, right), 1e-9);
        CHECK_NEAR(radius_of(p1, left), 1.3 * radius_of(p0, left), 1e-9);
        uint64_t stamp = 0;
        check_changed(g, m, p0, 0, &stamp, "contour");
        mesh_state mid;
        state_capture(&mid, m);
        CHECK_REJECTED_UNCHANGED(pam_gesture_update_amount(g, 0.0), PAM_ERR_INVALID_ARGUMENT, &mid, m);
        CHECK_REJECTED_UNCHANGED(pam_gesture_update_amount(g, NAN), PAM_ERR_NON_FINITE, &mid, m);
        CHECK_REJECTED_UNCHANGED(pam_gesture_update_pats(g, 2), PAM_ERR_INVALID_ARGUMENT, &mid, m);
        state_free(&mid);
        check_end_undo_redo(g, m, &before, "contour");
        free(p1);
    }
    pam_gesture_destroy(g);
    CHECK_OK(pam_journal_undo(m));
    /* One side: towards +x only; the -x side stays bit-identical. Cancel restores. */
    g = NULL;
    const double side[3] = {1, 0, 0};
    if (CHECK_OK(pam_gesture_begin_contour_at(&g, m, right, side, NULL, NULL))) {
        CHECK_OK(pam_gesture_update_amount(g, 0.7));
        double* p1 = positions_of(m, &n);
        CHECK(radius_of(p1, right) < radius_of(p0, right) - 0.1, "the +x side narrows");
        CHECK(memcmp(p1 + 3 * left, p0 + 3 * left, 3 * sizeof(double)) == 0, "the other side stays");
        uint64_t stamp = 0;
        check_changed(g, m, p0, 0, &stamp, "one-sided contour");
        CHECK_OK(pam_gesture_cancel(g));
        CHECK(state_matches(&before, m), "cancel is bit-exact");
        free(p1);
    }
    pam_gesture_destroy(g);
    /* Mirror mode: a contour at z = 3 mirrored across z = 0 also scales the loop at z = -3. */
    pam_gesture_options o;
    pam_gesture_options_init(&o);
    o.use_mirror = 1;
    o.mirror.normal[0] = 0, o.mirror.normal[2] = 1;
    const uint32_t up = vertex_near(m, 1, 0, 3), down = vertex_near(m, 1, 0, -3);
    g = NULL;
    if (CHECK_OK(pam_gesture_begin_contour_at(&g, m, up, NULL, NULL, &o))) {
        CHECK_OK(pam_gesture_update_amount(g, 1.2));
        double* p1 = positions_of(m, &n);
        CHECK_NEAR(radius_of(p1, down), radius_of(p1, up), 1e-9);
        CHECK(radius_of(p1, down) > radius_of(p0, down) + 0.1, "the twin loop widens too");
        pam_gesture_result r = result();
        CHECK_OK(pam_gesture_end(&r, g));
        CHECK(r.mirrored, "the result says the twin was made");
        CHECK_OK(pam_journal_undo(m));
        CHECK(state_matches(&before, m), "one undo takes back both contours");
        free(p1);
    }
    pam_gesture_destroy(g);
    /* Errors. */
    g = NULL;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_contour_at(&g, m, 0, NULL, NULL, NULL), PAM_ERR_INVALID_ARGUMENT,
                             &before, m);
    o.use_mirror = 0;
    o.anisotropic = 1;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_contour_at(&g, m, right, NULL, NULL, &o), PAM_ERR_INVALID_ARGUMENT,
                             &before, m);
    const double nan3[3] = {NAN, 0, 0};
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_contour_at(&g, m, right, nan3, NULL, NULL), PAM_ERR_NON_FINITE,
                             &before, m);
    o.anisotropic = 0;
    o.use_mirror = 1;
    o.mirror.normal[0] = o.mirror.normal[1] = o.mirror.normal[2] = 0;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_contour_at(&g, m, right, NULL, NULL, &o), PAM_ERR_INVALID_ARGUMENT,
                             &before, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_contour_at(&g, m, 100000, NULL, NULL, NULL), PAM_ERR_OUT_OF_RANGE,
                             &before, m);
    CHECK(g == NULL, "refused begins hand out no gesture");
    free(p0);
    state_free(&before);
    pam_mesh_destroy(m);
}

void test_gesture_sculpt_contour_and_pat(void) {
    pam_mesh* m = tube();
    if (!m) return;
    size_t n = 0;
    double* p0 = positions_of(m, &n);
    const double eye[3] = {0, -14, 0}, at[3] = {0, 0, 0}, front[3] = {0, -1, 0};
    const pam_camera c = camera_at(eye, at);
    const pam_touch mid = project(&c, front, 0);
    const uint32_t centre = vertex_near(m, 0, -1, 0), back = vertex_near(m, 0, 1, 0);
    mesh_state before;
    state_capture(&before, m);
    /* Both fingers beside the tube: contour both sides; spreading widens. */
    pam_gesture* g = NULL;
    const pam_touch off0[2] = {{mid.x - 150, mid.y, 0}, {mid.x + 150, mid.y, 0}};
    if (CHECK_OK(pam_gesture_begin_sculpt(&g, m, &c, off0, NULL))) {
        int kind = -1;
        CHECK_OK(pam_gesture_get_kind(&kind, NULL, g));
        CHECK_EQ(kind, PAM_GESTURE_CONTOUR);
        const pam_touch off1[2] = {{mid.x - 200, mid.y, 0.1}, {mid.x + 200, mid.y, 0.1}};
        CHECK_OK(pam_gesture_update_touches(g, off1));
        double* p1 = positions_of(m, &n);
        CHECK(radius_of(p1, centre) > radius_of(p0, centre) + 0.1 && radius_of(p1, back) > radius_of(p0, back) + 0.1,
              "both sides widen");
        uint64_t stamp = 0;
        check_changed(g, m, p0, 0, &stamp, "sculpt contour");
        check_end_undo_redo(g, m, &before, "sculpt contour");
        free(p1);
    }
    pam_gesture_destroy(g);
    CHECK_OK(pam_journal_undo(m));
    /* One finger on the model, one beside it: a one-sided contour. */
    g = NULL;
    const pam_touch one[2] = {{mid.x - 20, mid.y, 0}, {mid.x + 150, mid.y, 0}};
    if (CHECK_OK(pam_gesture_begin_sculpt(&g, m, &c, one, NULL))) {
        int kind = -1;
        CHECK_OK(pam_gesture_get_kind(&kind, NULL, g));
        CHECK_EQ(kind, PAM_GESTURE_CONTOUR);
        const pam_touch one1[2] = {{mid.x - 20, mid.y, 0.1}, {mid.x + 250, mid.y, 0.1}};
        CHECK_OK(pam_gesture_update_touches(g, one1));
        double* p1 = positions_of(m, &n);
        const uint32_t far_side = vertex_near(m, -1, 0, 0);
        CHECK(memcmp(p1 + 3 * far_side, p0 + 3 * far_side, 3 * sizeof(double)) == 0,
              "the side away from the outside finger stays");
        uint64_t stamp = 0;
        check_changed(g, m, p0, 0, &stamp, "one-sided sculpt contour");
        CHECK_OK(pam_gesture_cancel(g));
        CHECK(state_matches(&before, m), "cancel is bit-exact");
        free(p1);
    }
    pam_gesture_destroy(g);

    /* Patting smooths a bump made first. */
    g = NULL;
    if (CHECK_OK(pam_gesture_begin_brush_at(&g, m, centre, 1.2, PAM_BRUSH_DISPLACE, NULL))) {
        CHECK_OK(pam_gesture_update_amount(g, 0.4));
        CHECK_OK(pam_gesture_end(NULL, g));
    }
    pam_gesture_destroy(g);
    mesh_state bumped;
    state_capture(&bumped, m);
    double* pb = positions_of(m, &n);
    const pam_touch tap = project(&c, pb + 3 * centre, 0);
    g = NULL;
    if (CHECK_OK(pam_gesture_begin_pat(&g, m, &c, &tap, 80, NULL))) {
        int kind = -1;
        CHECK_OK(pam_gesture_get_kind(&kind, NULL, g));
        CHECK_EQ(kind, PAM_GESTURE_PAT);
        CHECK_OK(pam_gesture_update_pats(g, 1));
        double* p1 = positions_of(m, &n);
        CHECK_OK(pam_gesture_update_pats(g, 4));
        double* p4 = positions_of(m, &n);
        CHECK(radius_of(p1, centre) < radius_of(pb, centre) && radius_of(p4, centre) < radius_of(p1, centre),
              "each pat flattens the bump more (%g, %g, %g)", radius_of(pb, centre), radius_of(p1, centre),
              radius_of(p4, centre));
        uint64_t stamp = 0;
        check_changed(g, m, pb, 0, &stamp, "pat");
        mesh_state mid_state;
        state_capture(&mid_state, m);
        CHECK_REJECTED_UNCHANGED(pam_gesture_update_amount(g, 0.5), PAM_ERR_INVALID_ARGUMENT, &mid_state, m);
        state_free(&mid_state);
        check_end_undo_redo(g, m, &bumped, "pat");
        free(p1);
        free(p4);
    }
    pam_gesture_destroy(g);
    /* Errors. */
    mesh_state s;
    state_capture(&s, m);
    g = NULL;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pat(&g, m, &c, &tap, 0, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    pam_touch nan_tap = tap;
    nan_tap.y = NAN;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pat(&g, m, &c, &nan_tap, 80, NULL), PAM_ERR_NON_FINITE, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pat(&g, m, &c, NULL, 80, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    pam_gesture_options o;
    pam_gesture_options_init(&o);
    CHECK_NEAR(o.pat_fraction, 0.35, 1e-12);
    o.pat_fraction = 0;
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pat(&g, m, &c, &tap, 80, &o), PAM_ERR_INVALID_ARGUMENT, &s, m);
    pam_camera singular = c;
    memset(singular.projection, 0, sizeof singular.projection);
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pat(&g, m, &singular, &tap, 80, NULL), PAM_ERR_INVALID_ARGUMENT, &s, m);
    const pam_touch corner = {2, 2, 0};
    CHECK_REJECTED_UNCHANGED(pam_gesture_begin_pat(&g, m, &c, &corner, 80, NULL), PAM_ERR_NOT_PAM, &s, m);
    CHECK(g == NULL, "refused begins hand out no gesture");
    state_free(&s);
    free(pb);
    state_free(&bumped);
    free(p0);
    state_free(&before);
    pam_mesh_destroy(m);
}

/* Mirror mode on a brush: the twin at the reflected vertex gets the mirrored bump. */
void test_gesture_mirror_brush(void) {
    pam_mesh* m = tube();
    if (!m) return;
    size_t n = 0;
    double* p0 = positions_of(m, &n);
    const uint32_t a = vertex_near(m, 1, 0, 0), b = vertex_near(m, -1, 0, 0);
    mesh_state before;
    state_capture(&before, m);
    pam_gesture_options o;
    pam_gesture_options_init(&o);
    o.use_mirror = 1; /* the plane x = 0 */
    pam_gesture* g = NULL;
    if (CHECK_OK(pam_gesture_begin_brush_at(&g, m, a, 1.0, PAM_BRUSH_DISPLACE, &o))) {
        CHECK_OK(pam_gesture_update_amount(g, 0.3));
        double* p1 = positions_of(m, &n);
        CHECK_NEAR(p1[3 * a], p0[3 * a] + 0.3, 1e-9);
        CHECK_NEAR(p1[3 * b], p0[3 * b] - 0.3, 1e-9);
        uint64_t stamp = 0;
        check_changed(g, m, p0, 0, &stamp, "mirrored brush");
        pam_gesture_result r = result();
        CHECK_OK(pam_gesture_end(&r, g));
        CHECK(r.mirrored, "the twin brush was part of the gesture");
        CHECK_OK(pam_journal_undo(m));
        CHECK(state_matches(&before, m), "one undo takes back both");
        free(p1);
    }
    pam_gesture_destroy(g);
    free(p0);
    state_free(&before);
    pam_mesh_destroy(m);
}

/* A gesture inside the caller's own journal group joins it: the group is
 * one undo step holding the gesture's move; the group can only be closed
 * once the gesture has ended. */
void test_gesture_inside_a_journal_group(void) {
    pam_mesh* m = tube();
    if (!m) return;
    mesh_state before;
    state_capture(&before, m);
    CHECK_OK(pam_journal_begin_group(m, "app"));
    const double scale[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1.3, 0, 0, 0, 0, 1};
    pam_gesture* g = NULL;
    if (CHECK_OK(pam_gesture_begin_pose_at(&g, m, vertex_near(m, 1, 0, -2), vertex_near(m, 1, 0, 2), NULL))) {
        CHECK_OK(pam_gesture_update_transform(g, scale));
        CHECK_STATUS(pam_journal_end_group(m), PAM_ERR_GROUP_STATE); /* the gesture is active */
        CHECK_OK(pam_gesture_end(NULL, g));
    }
    pam_gesture_destroy(g);
    g = NULL;
    if (CHECK_OK(pam_gesture_begin_brush_at(&g, m, vertex_near(m, 1, 0, 0), 1.0, PAM_BRUSH_DISPLACE, NULL))) {
        CHECK_OK(pam_gesture_update_amount(g, 0.2));
        CHECK_OK(pam_gesture_end(NULL, g));
    }
    pam_gesture_destroy(g);
    CHECK_EQ(journal_info(m).undo_steps, 0);
    CHECK_OK(pam_journal_end_group(m));
    CHECK_EQ(journal_info(m).undo_steps, 1);
    mesh_state after;
    state_capture(&after, m);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&before, m), "one undo takes back both gestures of the group");
    CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&after, m), "redo is bit-exact");
    state_free(&after);
    state_free(&before);
    pam_mesh_destroy(m);
}

/* A branch edit's copy made before a gesture can still place a clone (a
 * connectivity change) while the gesture is active: the gesture's next call
 * is refused with PAM_ERR_GROUP_STATE and the gesture ends without an undo
 * step instead of working on stale ids. */
void test_gesture_ends_after_a_connectivity_change(void) {
    pam_capsule_options co;
    pam_capsule_options_init(&co);
    co.rib_loops = 10, co.spines = 16, co.radius = 1, co.length = 8;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &co))) return;
    const uint32_t v = vertex_near(m, 1.2, 0, 0.3);
    size_t n = 0;
    double* p = positions_of(m, &n);
    double curve[3 * 8];
    for (int i = 0; i < 8; ++i) curve[3 * i] = p[3 * v] + 0.45 * i, curve[3 * i + 1] = p[3 * v + 1], curve[3 * i + 2] = p[3 * v + 2];
    pam_sculpt_result r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    CHECK_OK(pam_sculpt_create_branch(&r, m, v, curve, 8, 1.4, NULL, NULL));
    double* q = positions_of(m, &n);
    const uint32_t pin = vertex_near(m, p[3 * v] + 1.5, p[3 * v + 1], p[3 * v + 2]);
    const uint32_t target = vertex_near(m, 0, 1.0, 2.5);
    pam_branch_edit* e = NULL;
    pam_gesture* g = NULL;
    if (CHECK_OK(pam_branch_edit_copy(&e, m, pin, q + 3 * r.poles[0])) &&
        CHECK_OK(pam_gesture_begin_brush_at(&g, m, vertex_near(m, -1, 0, -2), 1.0, PAM_BRUSH_DISPLACE, NULL))) {
        CHECK_OK(pam_gesture_update_amount(g, 0.2));
        CHECK_OK(pam_branch_edit_move_to(e, target, NULL)); /* the clone: new vertices and faces */
        CHECK_STATUS(pam_gesture_update_amount(g, 0.3), PAM_ERR_GROUP_STATE);
        int active = 1;
        CHECK_OK(pam_gesture_get_kind(NULL, &active, g));
        CHECK(!active, "the gesture has ended");
        size_t count = 0;
        CHECK_STATUS(pam_gesture_get_changed(NULL, NULL, NULL, 0, &count, NULL, g, 0), PAM_ERR_GROUP_STATE);
        CHECK_STATUS(pam_gesture_end(NULL, g), PAM_ERR_GROUP_STATE);
        CHECK_OK(pam_branch_edit_paste(NULL, e));
        CHECK(pam_mesh_validate(NULL, m, NULL) == PAM_OK, "the mesh is a valid PAM");
    }
    pam_gesture_destroy(g);
    pam_branch_edit_destroy(e);
    free(p);
    free(q);
    pam_mesh_destroy(m);
}
