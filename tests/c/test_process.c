/*
 * tests/c — simplification and refitting (§5) through the C ABI:
 * pam_mesh_simplify and pam_mesh_refit on a converted creature.
 *
 * Simplification to half the faces keeps a valid PAM with as many skeleton
 * leaves, reports its contractions, and undoes to the exact input in one
 * step. Refitting changes positions only (faces, edges and labels stay),
 * keeps poles where they were, puts free vertices on the source, and undoes
 * bit for bit. Rejected calls name the problem and change neither the mesh
 * nor its journal.
 */
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <stddef.h>
#include <string.h>

static size_t leaf_count(const pam_mesh* m) {
    size_t n = 0, leaves = 0;
    uint32_t* d = skeleton_degrees(m, &n);
    for (size_t i = 0; i < n; ++i) leaves += d[i] == 1;
    free(d);
    return leaves;
}

void test_simplify_halves_and_undoes(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    if (!m) return;
    mesh_state before;
    CHECK(state_capture(&before, m), "capture");
    const pam_counts c0 = get_counts(m);
    const size_t leaves = leaf_count(m);
    pam_simplify_options o;
    pam_simplify_options_init(&o);
    CHECK_EQ(o.struct_size, sizeof o);
    CHECK_EQ(o.target_faces, 0);
    CHECK_EQ(o.max_removals, UINT32_MAX);
    o.target_faces = (uint32_t)(c0.faces / 2);
    uint32_t removed = 0;
    CHECK_OK(pam_mesh_simplify(&removed, m, &o));
    const pam_counts c1 = get_counts(m);
    CHECK(c1.faces <= c0.faces / 2, "%zu faces after simplifying %zu to half", (size_t)c1.faces, (size_t)c0.faces);
    CHECK(removed > 0, "no contraction reported");
    CHECK_OK(pam_mesh_validate(NULL, m, NULL));
    CHECK_EQ(leaf_count(m), leaves);
    CHECK_EQ(journal_info(m).undo_steps, 1);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&before, m), "undo did not restore the input");
    /* A removal limit. */
    pam_simplify_options_init(&o);
    o.max_removals = 3;
    CHECK_OK(pam_mesh_simplify(&removed, m, &o));
    CHECK_EQ(removed, 3);
    CHECK_OK(pam_mesh_simplify(NULL, m, NULL)); /* defaults: no target, contracts while it can */
    CHECK_OK(pam_mesh_validate(NULL, m, NULL));
    state_free(&before);
    pam_mesh_destroy(m);
    free(s.positions);
    free(s.triangles);
}

void test_refit_moves_positions_only(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    if (!m) return;
    mesh_state before, after;
    CHECK(state_capture(&before, m), "capture");
    pam_refit_options o;
    pam_refit_options_init(&o);
    CHECK_EQ(o.iterations, 5);
    CHECK_NEAR(o.step, 0.5, 0);
    CHECK_EQ(o.keep_poles, 1);
    CHECK_EQ(o.fit_rounds, 4);
    CHECK_OK(pam_mesh_refit(m, s.positions, s.vertex_count, s.triangles, s.triangle_count, &o));
    CHECK(state_capture(&after, m), "capture");
    CHECK_EQ(after.vertex_count, before.vertex_count);
    CHECK(after.index_count == before.index_count &&
              memcmp(after.indices, before.indices, before.index_count * sizeof(uint32_t)) == 0,
          "refit changed the faces");
    CHECK(memcmp(after.edge_kinds, before.edge_kinds, before.edge_count) == 0, "refit changed labels");
    CHECK(memcmp(after.positions, before.positions, 3 * before.vertex_count * sizeof(double)) != 0,
          "refit moved nothing");
    /* Poles stay where they were. */
    size_t np = 0;
    CHECK_OK(pam_mesh_get_poles(NULL, 0, &np, m));
    uint32_t* poles = (uint32_t*)test_calloc(np, sizeof(uint32_t));
    CHECK_OK(pam_mesh_get_poles(poles, np, &np, m));
    for (size_t i = 0; i < np; ++i)
        CHECK(memcmp(after.positions + 3 * poles[i], before.positions + 3 * poles[i], 3 * sizeof(double)) == 0,
              "pole %u moved", poles[i]);
    free(poles);
    CHECK_OK(pam_mesh_validate(NULL, m, NULL));
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&before, m), "undo did not restore the positions");
    CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&after, m), "redo did not give the refitted positions back");
    state_free(&before);
    state_free(&after);
    pam_mesh_destroy(m);
    free(s.positions);
    free(s.triangles);
}

void test_process_errors_change_nothing(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    if (!m) return;
    mesh_state st;
    CHECK(state_capture(&st, m), "capture");
    CHECK_STATUS(pam_mesh_simplify(NULL, NULL, NULL), PAM_ERR_INVALID_ARGUMENT);
    pam_simplify_options so;
    pam_simplify_options_init(&so);
    so.struct_size = 0;
    CHECK_REJECTED_UNCHANGED(pam_mesh_simplify(NULL, m, &so), PAM_ERR_INVALID_ARGUMENT, &st, m);
    CHECK(strstr(pam_last_error_message(), "struct_size") != NULL, "%s", pam_last_error_message());
    pam_refit_options ro;
    pam_refit_options_init(&ro);
    ro.step = 0;
    CHECK_REJECTED_UNCHANGED(pam_mesh_refit(m, s.positions, s.vertex_count, s.triangles, s.triangle_count, &ro),
                             PAM_ERR_INVALID_ARGUMENT, &st, m);
    CHECK(strstr(pam_last_error_message(), "step") != NULL, "%s", pam_last_error_message());
    pam_refit_options_init(&ro);
    ro.fit_rounds = 10001;
    CHECK_REJECTED_UNCHANGED(pam_mesh_refit(m, s.positions, s.vertex_count, s.triangles, s.triangle_count, &ro),
                             PAM_ERR_INVALID_ARGUMENT, &st, m);
    CHECK(strstr(pam_last_error_message(), "fit_rounds") != NULL, "%s", pam_last_error_message());
    /* A caller built against the options before fit_rounds: accepted, the default used. */
    pam_refit_options_init(&ro);
    ro.struct_size = offsetof(pam_refit_options, fit_rounds);
    ro.fit_rounds = 10001; /* beyond the caller's struct: never read */
    CHECK_OK(pam_mesh_refit(m, s.positions, s.vertex_count, s.triangles, s.triangle_count, &ro));
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&st, m), "undo after the older-struct refit");
    /* An open source: drop its last triangle. */
    CHECK_REJECTED_UNCHANGED(pam_mesh_refit(m, s.positions, s.vertex_count, s.triangles, s.triangle_count - 1, NULL),
                             PAM_ERR_INVALID_MESH, &st, m);
    CHECK(strstr(pam_last_error_message(), "open") != NULL, "%s", pam_last_error_message());
    /* A bad index. */
    const uint32_t keep = s.triangles[0];
    s.triangles[0] = (uint32_t)s.vertex_count;
    CHECK_REJECTED_UNCHANGED(pam_mesh_refit(m, s.positions, s.vertex_count, s.triangles, s.triangle_count, NULL),
                             PAM_ERR_INVALID_ARGUMENT, &st, m);
    s.triangles[0] = keep;
    CHECK_STATUS(pam_mesh_refit(NULL, s.positions, s.vertex_count, s.triangles, s.triangle_count, NULL),
                 PAM_ERR_INVALID_ARGUMENT);
    state_free(&st);
    pam_mesh_destroy(m);
    free(s.positions);
    free(s.triangles);
}
