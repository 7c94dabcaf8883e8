/*
 * tests/c — pam_mesh_set_positions and pam_mesh_transform: what they do,
 * and that every rejected call leaves the mesh and its journal untouched.
 */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void test_set_positions(void) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = 3;
    o.spines = 5;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &o))) return;
    mesh_state s0;
    state_capture(&s0, m);
    const size_t V = s0.vertex_count;

    /* Some vertices. */
    const uint32_t ids[3] = {4, 0, 16};
    const double p[9] = {1.25, -2.5, 3.0, 0.1, 0.2, 0.3, -7, 8, -9};
    if (CHECK_OK(pam_mesh_set_positions(m, ids, 3, p))) {
        mesh_state s1;
        state_capture(&s1, m);
        for (size_t v = 0; v < V; ++v) {
            const double* want = s0.positions + 3 * v;
            for (int i = 0; i < 3; ++i)
                if (ids[i] == v) want = p + 3 * i;
            CHECK(memcmp(s1.positions + 3 * v, want, 3 * sizeof(double)) == 0, "vertex %zu position", v);
        }
        /* Connectivity and labels unchanged; still a valid PAM. */
        CHECK(memcmp(s1.indices, s0.indices, s0.index_count * sizeof(uint32_t)) == 0 &&
                  memcmp(s1.edge_kinds, s0.edge_kinds, s0.edge_count) == 0,
              "moving vertices changed connectivity or labels");
        check_pam_structure(m, "capsule after set_positions", 2);
        CHECK_EQ(journal_info(m).undo_steps, 1);
        state_free(&s1);
    }

    /* All vertices (ids NULL, count = vertex count). */
    double* all = (double*)malloc(3 * V * sizeof(double));
    for (size_t i = 0; i < 3 * V; ++i) all[i] = (double)i * 0.125 - 1.0;
    if (CHECK_OK(pam_mesh_set_positions(m, NULL, V, all))) {
        mesh_state s2;
        state_capture(&s2, m);
        CHECK(memcmp(s2.positions, all, 3 * V * sizeof(double)) == 0, "set all positions");
        state_free(&s2);
    }
    CHECK_EQ(journal_info(m).undo_steps, 2);

    /* Rejections: nothing moves, no journal step, the redo list survives. */
    CHECK_OK(pam_journal_undo(m));
    mesh_state cur;
    state_capture(&cur, m);
    double bad[9];
    memcpy(bad, p, sizeof bad);
    bad[4] = NAN;
    CHECK_REJECTED_UNCHANGED(pam_mesh_set_positions(m, ids, 3, bad), PAM_ERR_NON_FINITE, &cur, m);
    bad[4] = INFINITY;
    CHECK_REJECTED_UNCHANGED(pam_mesh_set_positions(m, ids, 3, bad), PAM_ERR_NON_FINITE, &cur, m);
    const double last = all[3 * V - 1];
    all[3 * V - 1] = -INFINITY;
    CHECK_REJECTED_UNCHANGED(pam_mesh_set_positions(m, NULL, V, all), PAM_ERR_NON_FINITE, &cur, m);
    all[3 * V - 1] = last;
    const uint32_t bad_ids[3] = {1, 2, (uint32_t)V};
    CHECK_REJECTED_UNCHANGED(pam_mesh_set_positions(m, bad_ids, 3, p), PAM_ERR_OUT_OF_RANGE, &cur, m);
    const uint32_t huge_ids[1] = {UINT32_MAX};
    CHECK_REJECTED_UNCHANGED(pam_mesh_set_positions(m, huge_ids, 1, p), PAM_ERR_OUT_OF_RANGE, &cur, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_set_positions(m, NULL, V - 1, all), PAM_ERR_INVALID_ARGUMENT, &cur, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_set_positions(m, NULL, V + 1, all), PAM_ERR_INVALID_ARGUMENT, &cur, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_set_positions(m, ids, 3, NULL), PAM_ERR_INVALID_ARGUMENT, &cur, m);
    CHECK_EQ(journal_info(m).redo_steps, 1);
    if (CHECK_OK(pam_journal_redo(m))) {
        mesh_state s3;
        state_capture(&s3, m);
        CHECK(memcmp(s3.positions, all, 3 * V * sizeof(double)) == 0, "redo after rejected edits");
        state_free(&s3);
    }
    state_free(&cur);
    free(all);
    state_free(&s0);
    pam_mesh_destroy(m);
}

void test_transform(void) {
    pam_junction_options o;
    pam_junction_options_init(&o);
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_junction(&m, &o))) return;
    mesh_state s0;
    state_capture(&s0, m);
    const size_t V = s0.vertex_count;

    /* A rotation about z by 30 degrees, scaled by 2, then moved. */
    const double c = cos(3.14159265358979323846 / 6), s = sin(3.14159265358979323846 / 6);
    const double A[16] = {2 * c, -2 * s, 0, 1.5, 2 * s, 2 * c, 0, -0.25, 0, 0, 2, 3, 0, 0, 0, 1};
    if (CHECK_OK(pam_mesh_transform(m, A))) {
        mesh_state s1;
        state_capture(&s1, m);
        size_t wrong = 0;
        for (size_t v = 0; v < V; ++v) {
            const double* x = s0.positions + 3 * v;
            for (int r = 0; r < 3; ++r) {
                const double want = A[4 * r] * x[0] + A[4 * r + 1] * x[1] + A[4 * r + 2] * x[2] + A[4 * r + 3];
                wrong += fabs(s1.positions[3 * v + r] - want) > 1e-12;
            }
        }
        CHECK_EQ(wrong, 0);
        CHECK(memcmp(s1.indices, s0.indices, s0.index_count * sizeof(uint32_t)) == 0 &&
                  memcmp(s1.edge_kinds, s0.edge_kinds, s0.edge_count) == 0,
              "a transform changed connectivity or labels");
        check_pam_structure(m, "junction after transform", 2);
        /* Undo restores the exact positions. */
        CHECK_OK(pam_journal_undo(m));
        CHECK(state_matches(&s0, m), "undo of a transform is not bit-identical");
        CHECK_OK(pam_journal_redo(m));
        CHECK(state_matches(&s1, m), "redo of a transform is not bit-identical");
        state_free(&s1);
    }

    /* Bad matrices leave everything as it was. */
    mesh_state cur;
    state_capture(&cur, m);
    double bad[16];
    memcpy(bad, A, sizeof bad);
    bad[12] = 0.5; /* last row not 0 0 0 1 */
    CHECK_REJECTED_UNCHANGED(pam_mesh_transform(m, bad), PAM_ERR_INVALID_ARGUMENT, &cur, m);
    memcpy(bad, A, sizeof bad);
    bad[15] = 2.0;
    CHECK_REJECTED_UNCHANGED(pam_mesh_transform(m, bad), PAM_ERR_INVALID_ARGUMENT, &cur, m);
    const double singular[16] = {1, 2, 3, 0, 2, 4, 6, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    CHECK_REJECTED_UNCHANGED(pam_mesh_transform(m, singular), PAM_ERR_INVALID_ARGUMENT, &cur, m);
    const double zero[16] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    CHECK_REJECTED_UNCHANGED(pam_mesh_transform(m, zero), PAM_ERR_INVALID_ARGUMENT, &cur, m);
    /* A non-finite entry: the header asks for finite entries without naming
     * the status, so either rejection code is accepted, but nothing may change. */
    memcpy(bad, A, sizeof bad);
    bad[5] = NAN;
    {
        const pam_journal_info before = journal_info(m);
        const pam_status st = pam_mesh_transform(m, bad);
        CHECK(st == PAM_ERR_INVALID_ARGUMENT || st == PAM_ERR_NON_FINITE, "NaN matrix: %s", pam_status_name(st));
        CHECK(state_matches(&cur, m), "a NaN matrix changed the mesh");
        CHECK_EQ(journal_info(m).undo_steps, before.undo_steps);
    }
    memcpy(bad, A, sizeof bad);
    bad[3] = INFINITY;
    {
        const pam_status st = pam_mesh_transform(m, bad);
        CHECK(st == PAM_ERR_INVALID_ARGUMENT || st == PAM_ERR_NON_FINITE, "inf matrix: %s", pam_status_name(st));
        CHECK(state_matches(&cur, m), "an infinite matrix changed the mesh");
    }
    state_free(&cur);
    state_free(&s0);
    pam_mesh_destroy(m);
}

/* Issue #10, defect 6a: invertibility must not depend on the matrix's scale.
 * A uniform scale by 1e200 (determinant 1e600, which overflows) or by
 * 1e-101 (determinant 1e-303) is as invertible as the identity, and so is
 * a per-axis scale that spans 300 orders of magnitude; a rank-deficient
 * matrix stays singular whatever its scale. */
void test_transform_any_scale(void) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &o))) return;
    mesh_state s0;
    state_capture(&s0, m);
    const size_t V = s0.vertex_count;
    const double scales[][3] = {{1e200, 1e200, 1e200}, {1e-101, 1e-101, 1e-101},
                                {1e150, 1.0, 1e-150}};
    for (size_t k = 0; k < sizeof scales / sizeof scales[0]; ++k) {
        const double* d = scales[k];
        const double A[16] = {d[0], 0, 0, 0, 0, d[1], 0, 0, 0, 0, d[2], 0, 0, 0, 0, 1};
        if (!CHECK_OK(pam_mesh_transform(m, A))) continue;
        mesh_state s1;
        state_capture(&s1, m);
        size_t wrong = 0;
        for (size_t v = 0; v < V; ++v)
            for (int c = 0; c < 3; ++c) {
                const double want = d[c] * s0.positions[3 * v + c];
                wrong += fabs(s1.positions[3 * v + c] - want) > 1e-15 * fabs(want);
            }
        CHECK(wrong == 0, "scale %g %g %g: %zu coordinates off", d[0], d[1], d[2], wrong);
        state_free(&s1);
        CHECK_OK(pam_journal_undo(m));
        CHECK(state_matches(&s0, m), "undo of a scale by %g is not bit-identical", d[0]);
    }
    const double big = 1e200, tiny = 1e-101;
    const double singular_big[16] = {big, 2 * big, 3 * big, 0, 2 * big, 4 * big, 6 * big, 0,
                                     0, 0, big, 0, 0, 0, 0, 1};
    const double singular_tiny[16] = {tiny, 0, 0, 0, 0, tiny, tiny, 0, 0, tiny, tiny, 0, 0, 0, 0, 1};
    CHECK_REJECTED_UNCHANGED(pam_mesh_transform(m, singular_big), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_transform(m, singular_tiny), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    state_free(&s0);
    pam_mesh_destroy(m);
}
