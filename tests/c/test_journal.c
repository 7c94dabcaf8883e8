/*
 * tests/c — the undo journal: error states, groups, info, the memory
 * budget, step names, and a 100-edit script undone and redone bit-identically.
 */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static pam_mesh* capsule(uint32_t rings, uint32_t spines) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = rings;
    o.spines = spines;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &o))) return NULL;
    return m;
}

static size_t vertex_count(const pam_mesh* m) {
    size_t n = 0;
    CHECK_OK(pam_mesh_get_positions(NULL, 0, &n, m));
    return n;
}

/* Moves `k` distinct random vertices (all when k == 0 and ids NULL). */
static pam_status move_random(pam_mesh* m, size_t k) {
    const size_t V = vertex_count(m);
    if (k > V) k = V;
    uint32_t* ids = (uint32_t*)malloc((V ? V : 1) * sizeof(uint32_t));
    double* p = (double*)malloc(3 * (V ? V : 1) * sizeof(double));
    for (size_t i = 0; i < V; ++i) ids[i] = (uint32_t)i;
    for (size_t i = 0; i < k; ++i) { /* partial Fisher-Yates: distinct ids */
        const size_t j = i + rng_below((uint32_t)(V - i));
        const uint32_t t = ids[i];
        ids[i] = ids[j];
        ids[j] = t;
    }
    const size_t n = k ? k : V;
    for (size_t i = 0; i < 3 * n; ++i) p[i] = rng_range(-2.0, 2.0);
    const pam_status s = pam_mesh_set_positions(m, k ? ids : NULL, n, p);
    free(ids);
    free(p);
    return s;
}

/* A random rotation about a coordinate axis, scale and translation. */
static pam_status transform_random(pam_mesh* m) {
    const double a = rng_range(-3.0, 3.0), c = cos(a), s = sin(a), k = rng_range(0.8, 1.25);
    double M[16] = {0};
    const int axis = (int)rng_below(3), i = (axis + 1) % 3, j = (axis + 2) % 3;
    M[4 * axis + axis] = k;
    M[4 * i + i] = k * c;
    M[4 * i + j] = -k * s;
    M[4 * j + i] = k * s;
    M[4 * j + j] = k * c;
    M[3] = rng_range(-0.5, 0.5);
    M[7] = rng_range(-0.5, 0.5);
    M[11] = rng_range(-0.5, 0.5);
    M[15] = 1;
    return pam_mesh_transform(m, M);
}

void test_journal_errors(void) {
    pam_mesh* m = capsule(2, 4);
    if (!m) return;
    mesh_state s0;
    state_capture(&s0, m);
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
    CHECK_STATUS(pam_journal_redo(m), PAM_ERR_NOTHING_TO_REDO);
    CHECK_STATUS(pam_journal_end_group(m), PAM_ERR_GROUP_STATE);
    char name[16];
    size_t len = 99;
    fill_sentinel(name, sizeof name);
    CHECK_STATUS(pam_journal_get_undo_name(name, sizeof name, &len, m), PAM_ERR_NOTHING_TO_UNDO);
    CHECK_STATUS(pam_journal_get_undo_name(NULL, 0, &len, m), PAM_ERR_NOTHING_TO_UNDO);
    CHECK(is_sentinel(name, sizeof name), "get_undo_name wrote a name for an empty journal");
    CHECK(state_matches(&s0, m), "journal errors changed the mesh");

    /* Inside an open group: undo is refused and changes nothing. */
    CHECK_OK(move_random(m, 2));
    mesh_state s1;
    state_capture(&s1, m);
    CHECK_OK(pam_journal_begin_group(m, "open"));
    CHECK_OK(move_random(m, 3));
    mesh_state s2;
    state_capture(&s2, m);
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_GROUP_STATE);
    CHECK(state_matches(&s2, m), "a refused undo changed the mesh");
    CHECK_EQ(journal_info(m).group_depth, 1);
    CHECK_STATUS(pam_journal_clear(m), PAM_ERR_GROUP_STATE);
    CHECK_EQ(journal_info(m).group_depth, 1);
    CHECK_OK(pam_journal_end_group(m));
    CHECK_STATUS(pam_journal_end_group(m), PAM_ERR_GROUP_STATE);
    CHECK_EQ(journal_info(m).undo_steps, 2);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&s1, m), "undo of the group");
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&s0, m), "undo to the start");
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
    CHECK(state_matches(&s0, m), "a refused undo changed the mesh");
    CHECK_OK(pam_journal_redo(m));
    CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&s2, m), "redo of both");
    CHECK_STATUS(pam_journal_redo(m), PAM_ERR_NOTHING_TO_REDO);
    CHECK(state_matches(&s2, m), "a refused redo changed the mesh");

    /* A new edit clears the redo list. */
    CHECK_OK(pam_journal_undo(m));
    CHECK_EQ(journal_info(m).redo_steps, 1);
    CHECK_OK(move_random(m, 1));
    CHECK_EQ(journal_info(m).redo_steps, 0);
    CHECK_STATUS(pam_journal_redo(m), PAM_ERR_NOTHING_TO_REDO);

    /* clear drops everything but keeps the mesh. */
    mesh_state s3;
    state_capture(&s3, m);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&s1, m), "undo of the newest edit");
    CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&s3, m), "redo of the newest edit");
    CHECK_OK(pam_journal_undo(m));
    CHECK_OK(pam_journal_clear(m));
    const pam_journal_info cleared = journal_info(m);
    CHECK_EQ(cleared.undo_steps, 0);
    CHECK_EQ(cleared.redo_steps, 0);
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
    CHECK_STATUS(pam_journal_redo(m), PAM_ERR_NOTHING_TO_REDO);
    CHECK(state_matches(&s1, m), "clear changed the mesh");
    state_free(&s0);
    state_free(&s1);
    state_free(&s2);
    state_free(&s3);
    pam_mesh_destroy(m);
}

void test_journal_groups_and_info(void) {
    pam_mesh* m = capsule(3, 6);
    if (!m) return;
    pam_journal_info prev = journal_info(m);
    CHECK_EQ(prev.undo_steps, 0);
    CHECK_EQ(prev.redo_steps, 0);
    CHECK_EQ(prev.group_depth, 0);
    CHECK_EQ(prev.budget_bytes, (size_t)256 << 20);
    /* Each step adds one undo step and bytes. */
    for (int i = 0; i < 5; ++i) {
        CHECK_OK(i % 2 ? move_random(m, 3) : transform_random(m));
        const pam_journal_info now = journal_info(m);
        CHECK_EQ(now.undo_steps, prev.undo_steps + 1);
        CHECK(now.bytes > prev.bytes, "journal bytes did not grow: %zu -> %zu", prev.bytes, now.bytes);
        prev = now;
    }
    /* Undo moves steps to redo. */
    CHECK_OK(pam_journal_undo(m));
    pam_journal_info now = journal_info(m);
    CHECK_EQ(now.undo_steps, 4);
    CHECK_EQ(now.redo_steps, 1);
    CHECK_OK(pam_journal_redo(m));

    /* Nested groups: only the outermost makes a step. */
    mesh_state before;
    state_capture(&before, m);
    CHECK_OK(pam_journal_begin_group(m, "outer"));
    CHECK_EQ(journal_info(m).group_depth, 1);
    CHECK_OK(move_random(m, 2));
    CHECK_OK(pam_journal_begin_group(m, "inner"));
    CHECK_EQ(journal_info(m).group_depth, 2);
    CHECK_OK(transform_random(m));
    CHECK_OK(move_random(m, 0));
    CHECK_OK(pam_journal_end_group(m));
    CHECK_EQ(journal_info(m).group_depth, 1);
    CHECK_OK(move_random(m, 4));
    CHECK_OK(pam_journal_end_group(m));
    now = journal_info(m);
    CHECK_EQ(now.group_depth, 0);
    CHECK_EQ(now.undo_steps, 6);
    mesh_state after;
    state_capture(&after, m);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&before, m), "undo of a nested group");
    CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&after, m), "redo of a nested group");

    /* An empty group leaves no step; a NULL name is allowed. */
    CHECK_OK(pam_journal_begin_group(m, NULL));
    CHECK_OK(pam_journal_end_group(m));
    CHECK_EQ(journal_info(m).undo_steps, 6);
    CHECK_OK(pam_journal_begin_group(m, NULL));
    CHECK_OK(move_random(m, 1));
    CHECK_OK(pam_journal_end_group(m));
    CHECK_EQ(journal_info(m).undo_steps, 7);
    /* A failed call inside a group adds nothing to it. */
    CHECK_OK(pam_journal_begin_group(m, "with a failure"));
    const double nan3[3] = {NAN, 0, 0};
    const uint32_t id0 = 0;
    CHECK_STATUS(pam_mesh_set_positions(m, &id0, 1, nan3), PAM_ERR_NON_FINITE);
    CHECK_OK(pam_journal_end_group(m));
    CHECK_EQ(journal_info(m).undo_steps, 7);

    state_free(&before);
    state_free(&after);
    pam_mesh_destroy(m);
}

void test_journal_budget(void) {
    pam_mesh* m = capsule(4, 8);
    if (!m) return;
    const int steps = 10;
    mesh_state states[11];
    size_t bytes[11];
    state_capture(&states[0], m);
    bytes[0] = journal_info(m).bytes;
    for (int i = 1; i <= steps; ++i) {
        CHECK_OK(move_random(m, 0)); /* all vertices: steps of equal size */
        state_capture(&states[i], m);
        bytes[i] = journal_info(m).bytes;
    }
    CHECK_EQ(journal_info(m).undo_steps, steps);
    /* A budget of about five steps keeps the newest ones. */
    const size_t budget = bytes[10] - bytes[5];
    CHECK_OK(pam_journal_set_budget(m, budget));
    pam_journal_info info = journal_info(m);
    CHECK_EQ(info.budget_bytes, budget);
    CHECK(info.bytes <= budget, "journal holds %zu bytes over a budget of %zu", info.bytes, budget);
    CHECK(info.undo_steps >= 1 && info.undo_steps <= 5, "%zu steps kept under a five-step budget",
          info.undo_steps);
    CHECK(state_matches(&states[10], m), "setting the budget changed the mesh");
    const size_t kept = info.undo_steps;
    for (size_t k = 0; k < kept; ++k) {
        CHECK_OK(pam_journal_undo(m));
        CHECK(state_matches(&states[10 - 1 - k], m), "undo %zu under a budget", k + 1);
    }
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
    for (size_t k = 0; k < kept; ++k) CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&states[10], m), "redo under a budget");

    /* A tiny budget drops every step but the newest: the last change can
     * always be undone. */
    CHECK_OK(pam_journal_set_budget(m, 1));
    info = journal_info(m);
    CHECK_EQ(info.undo_steps, 1);
    CHECK_EQ(info.redo_steps, 0);
    CHECK(info.bytes == bytes[10] - bytes[9], "journal holds %zu bytes, one step is %zu", info.bytes,
          bytes[10] - bytes[9]);
    CHECK_OK(move_random(m, 2));
    CHECK_EQ(journal_info(m).undo_steps, 1);
    CHECK_OK(pam_journal_undo(m));
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
    CHECK_EQ(journal_info(m).redo_steps, 1);
    /* 0 disables undo. */
    CHECK_OK(pam_journal_set_budget(m, 0));
    CHECK_OK(move_random(m, 2));
    CHECK_EQ(journal_info(m).undo_steps, 0);
    /* Back to the default: undo works again. */
    CHECK_OK(pam_journal_set_budget(m, (size_t)256 << 20));
    mesh_state before;
    state_capture(&before, m);
    CHECK_OK(move_random(m, 2));
    CHECK_EQ(journal_info(m).undo_steps, 1);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&before, m), "undo after restoring the budget");
    state_free(&before);
    for (int i = 0; i <= steps; ++i) state_free(&states[i]);
    pam_mesh_destroy(m);
}

void test_journal_undo_name(void) {
    pam_mesh* m = capsule(2, 5);
    if (!m) return;
    const char* gesture = "drag branch";
    const size_t L = strlen(gesture);
    CHECK_OK(pam_journal_begin_group(m, gesture));
    CHECK_OK(move_random(m, 2));
    CHECK_OK(transform_random(m));
    CHECK_OK(pam_journal_end_group(m));
    size_t len = 0;
    CHECK_OK(pam_journal_get_undo_name(NULL, 0, &len, m));
    CHECK_EQ(len, L);
    char unused[64];
    CHECK_STATUS(pam_journal_get_undo_name(unused, sizeof unused, NULL, m), PAM_ERR_INVALID_ARGUMENT);
    char buf[64];
    fill_sentinel(buf, sizeof buf);
    len = 0;
    CHECK_STATUS(pam_journal_get_undo_name(buf, L, &len, m), PAM_ERR_BUFFER_TOO_SMALL); /* no room for NUL */
    CHECK(is_sentinel(buf, sizeof buf), "a too-small name buffer was written");
    CHECK_EQ(len, L);
    CHECK_STATUS(pam_journal_get_undo_name(buf, 3, &len, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(buf, sizeof buf), "a too-small name buffer was written");
    CHECK_OK(pam_journal_get_undo_name(buf, L + 1, &len, m));
    CHECK(strcmp(buf, gesture) == 0, "undo name \"%.*s\", expected \"%s\"", (int)L, buf, gesture);
    CHECK(is_sentinel(buf + L + 1, sizeof buf - L - 1), "wrote past the name");
    CHECK_OK(pam_journal_get_undo_name(buf, sizeof buf, &len, m));
    CHECK(strcmp(buf, gesture) == 0, "undo name with a large buffer");

    /* Nested groups are named by the outermost. */
    CHECK_OK(pam_journal_begin_group(m, "pose"));
    CHECK_OK(pam_journal_begin_group(m, "inner part"));
    CHECK_OK(move_random(m, 1));
    CHECK_OK(pam_journal_end_group(m));
    CHECK_OK(pam_journal_end_group(m));
    CHECK_OK(pam_journal_get_undo_name(buf, sizeof buf, &len, m));
    CHECK(strcmp(buf, "pose") == 0, "nested group name \"%s\"", buf);
    CHECK_EQ(len, 4);

    /* An ungrouped step has some name; after undoing, the group's again. */
    CHECK_OK(move_random(m, 1));
    CHECK_OK(pam_journal_get_undo_name(buf, sizeof buf, &len, m));
    CHECK_EQ(strlen(buf), len);
    CHECK_OK(pam_journal_undo(m));
    CHECK_OK(pam_journal_undo(m));
    CHECK_OK(pam_journal_get_undo_name(buf, sizeof buf, &len, m));
    CHECK(strcmp(buf, gesture) == 0, "after two undos the name is \"%s\"", buf);
    pam_mesh_destroy(m);
}

/* Writes OUTPUT_DIR/name from polygon arrays; returns 1 on success. */
static int write_fixture(const char* name, const poly* p, char* path, size_t capacity) {
    output_path(path, capacity, name);
    return CHECK(poly_write_obj(p, path), "cannot write %s", path);
}

void test_journal_round_trip_100_edits(void) {
    rng_seed(20240601);
    pam_mesh* m = capsule(6, 10);
    if (!m) return;
    /* Two files to load in the middle of the script (whole-mesh steps). */
    char capsule_path[4096], octa_path[4096];
    poly small = poly_capsule(2, 7, 0.5, 2.0), octa = poly_octahedron(1.25);
    const int have_files = write_fixture("journal_capsule.obj", &small, capsule_path, sizeof capsule_path) &&
                           write_fixture("journal_octahedron.obj", &octa, octa_path, sizeof octa_path);
    poly_free(&small);
    poly_free(&octa);
    pam_label_options seed;
    pam_label_options_init(&seed);
    seed.seed_vertex_a = 0;
    seed.seed_vertex_b = 2;
    seed.seed_kind = PAM_EDGE_RIB;

    enum { EDITS = 100 };
    mesh_state states[EDITS + 1];
    size_t n_states = 0;
    state_capture(&states[n_states++], m);
    size_t failures_in_script = 0;
    for (int edit = 0; edit < EDITS; ++edit) {
        const uint32_t r = rng_below(10);
        pam_status s = PAM_OK;
        if (have_files && edit == 30) {
            s = pam_mesh_load(m, NULL, capsule_path, NULL);
        } else if (have_files && edit == 60) {
            s = pam_mesh_load(m, NULL, octa_path, &seed);
        } else if (r < 3) {
            s = move_random(m, 1 + rng_below(5));
        } else if (r < 5) {
            s = move_random(m, 0);
        } else if (r < 7) {
            s = transform_random(m);
        } else if (r < 9) {
            /* A gesture: 2-4 edits, sometimes with a nested group. */
            s = pam_journal_begin_group(m, "gesture");
            const uint32_t parts = 2 + rng_below(3);
            for (uint32_t k = 0; k < parts && s == PAM_OK; ++k) {
                if (k == 1 && r == 8) {
                    s = pam_journal_begin_group(m, "nested");
                    if (s == PAM_OK) s = move_random(m, 3);
                    if (s == PAM_OK) s = transform_random(m);
                    if (s == PAM_OK) s = pam_journal_end_group(m);
                } else {
                    s = k % 2 ? transform_random(m) : move_random(m, 2);
                }
            }
            const pam_status e = pam_journal_end_group(m);
            if (s == PAM_OK) s = e;
        } else {
            /* A rejected edit: no step, no change. */
            const uint32_t id = (uint32_t)vertex_count(m);
            const double p[3] = {0, 0, 0};
            if (pam_mesh_set_positions(m, &id, 1, p) != PAM_ERR_OUT_OF_RANGE) ++failures_in_script;
            if (!state_matches(&states[n_states - 1], m)) ++failures_in_script;
            if (journal_info(m).undo_steps != n_states - 1) ++failures_in_script;
            continue;
        }
        if (s != PAM_OK) {
            CHECK(0, "edit %d failed: %s (%s)", edit, pam_status_name(s), pam_last_error_message());
            ++failures_in_script;
            break;
        }
        state_capture(&states[n_states++], m);
        if (journal_info(m).undo_steps != n_states - 1) ++failures_in_script;
    }
    CHECK_EQ(failures_in_script, 0);
    const size_t steps = n_states - 1;
    CHECK(steps > 60, "only %zu journal steps in the script", steps);
    CHECK_EQ(journal_info(m).undo_steps, steps);
    check_pam_structure(m, "mesh after the edit script", 2);

    /* Undo everything, checking each state on the way; then redo it all. */
    size_t undo_mismatch = 0, redo_mismatch = 0;
    for (size_t k = steps; k > 0; --k) {
        if (!CHECK_OK(pam_journal_undo(m))) break;
        if (!state_matches(&states[k - 1], m)) {
            if (!undo_mismatch) CHECK(0, "undo to state %zu is not bit-identical", k - 1);
            ++undo_mismatch;
        }
    }
    CHECK_EQ(undo_mismatch, 0);
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
    CHECK_EQ(journal_info(m).redo_steps, steps);
    check_pam_structure(m, "mesh after undoing the script", 2);
    for (size_t k = 1; k <= steps; ++k) {
        if (!CHECK_OK(pam_journal_redo(m))) break;
        if (!state_matches(&states[k], m)) {
            if (!redo_mismatch) CHECK(0, "redo to state %zu is not bit-identical", k);
            ++redo_mismatch;
        }
    }
    CHECK_EQ(redo_mismatch, 0);
    CHECK_STATUS(pam_journal_redo(m), PAM_ERR_NOTHING_TO_REDO);
    CHECK_EQ(journal_info(m).undo_steps, steps);
    for (size_t k = 0; k < n_states; ++k) state_free(&states[k]);
    pam_mesh_destroy(m);
}
