/* Progress and cancelling of the single-stage long calls: pam_mesh_refit and
 * pam_mesh_subdivide_polar_with_options. The callback sees growing fractions
 * ending at 1 and its user pointer unchanged; a nonzero return at any call
 * gives PAM_ERR_CANCELLED and leaves the mesh and its journal exactly as
 * they were. */
#include "check.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct fraction_log {
    const void* self;
    size_t calls, cancel_at; /* cancel on call cancel_at (1-based); 0: never */
    double last;
    size_t decreases, out_of_range, wrong_user;
} fraction_log;

static int record_fraction(double fraction, void* user) {
    fraction_log* log = (fraction_log*)user;
    if (log->self != log) {
        ++log->wrong_user;
        return 0;
    }
    ++log->calls;
    if (log->calls > 1 && fraction < log->last) ++log->decreases;
    if (!(fraction >= 0 && fraction <= 1)) ++log->out_of_range;
    log->last = fraction;
    return log->cancel_at != 0 && log->calls == log->cancel_at;
}

static void new_log(fraction_log* log, size_t cancel_at) {
    memset(log, 0, sizeof *log);
    log->self = log;
    log->cancel_at = cancel_at;
}

static void check_log(const fraction_log* log, const char* what) {
    CHECK(log->calls >= 2, "%s: %zu progress calls", what, log->calls);
    CHECK_EQ(log->decreases, 0);
    CHECK_EQ(log->out_of_range, 0);
    CHECK_EQ(log->wrong_user, 0);
    CHECK(log->last == 1.0, "%s: the last call reports %g", what, log->last);
}

/* Cancelling at the first, the second and the last call changes nothing. */
static void check_cancels(pam_mesh* m, size_t total, const char* what,
                          pam_status (*call)(pam_mesh*, fraction_log*, void*), void* context) {
    const size_t at[3] = {1, 2, total};
    mesh_state before;
    CHECK(state_capture(&before, m), "capture");
    const pam_journal_info journal = journal_info(m);
    for (int i = 0; i < 3; ++i) {
        fraction_log log;
        new_log(&log, at[i]);
        const pam_status st = call(m, &log, context);
        char message[512];
        snprintf(message, sizeof message, "%s", pam_last_error_message());
        if (log.calls < at[i]) {
            /* Fewer calls this time (they follow elapsed time): it ran to the end. */
            CHECK_OK(st);
            CHECK_OK(pam_journal_undo(m));
            continue;
        }
        CHECK_STATUS(st, PAM_ERR_CANCELLED);
        CHECK(strstr(message, "cancel") != NULL, "%s cancelled at call %zu: \"%s\"", what, at[i], message);
        CHECK(log.calls == at[i], "%s: called %zu times after cancelling at %zu", what, log.calls, at[i]);
        CHECK(state_matches(&before, m), "%s cancelled at call %zu changed the mesh", what, at[i]);
        const pam_journal_info now = journal_info(m);
        CHECK(journal_same(&journal, &now), "%s cancelled at call %zu changed the journal", what, at[i]);
    }
    state_free(&before);
}

static pam_status refit_call(pam_mesh* m, fraction_log* log, void* context) {
    const source* s = (const source*)context;
    pam_refit_options o;
    pam_refit_options_init(&o);
    CHECK(o.progress == NULL && o.progress_user == NULL, "refit progress defaults to NULL");
    o.progress = record_fraction;
    o.progress_user = log;
    return pam_mesh_refit(m, s->positions, s->vertex_count, s->triangles, s->triangle_count, &o);
}

static pam_status subdivide_call(pam_mesh* m, fraction_log* log, void* context) {
    (void)context;
    pam_subdivide_options o;
    pam_subdivide_options_init(&o);
    CHECK_EQ(o.levels, 1);
    CHECK(o.progress == NULL && o.progress_user == NULL, "subdivision progress defaults to NULL");
    o.levels = 2;
    o.progress = record_fraction;
    o.progress_user = log;
    return pam_mesh_subdivide_polar_with_options(m, &o);
}

void test_refit_progress_and_cancel(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    if (!m) return;
    fraction_log log;
    new_log(&log, 0);
    CHECK_OK(refit_call(m, &log, &s));
    check_log(&log, "refit");
    /* 1 (projection) + 5 iterations + 4 fit rounds + the end: at least 11. */
    CHECK(log.calls >= 11, "refit: %zu progress calls", log.calls);
    const size_t total = log.calls;
    CHECK_OK(pam_journal_undo(m));
    check_cancels(m, total, "refit", refit_call, &s);
    pam_mesh_destroy(m);
    source_free(&s);
}

void test_subdivide_progress_and_cancel(void) {
    pam_mesh* m = NULL;
    pam_capsule_options c;
    pam_capsule_options_init(&c);
    CHECK_OK(pam_mesh_create_capsule(&m, &c));
    if (!m) return;
    const pam_counts c0 = get_counts(m);
    fraction_log log;
    new_log(&log, 0);
    CHECK_OK(subdivide_call(m, &log, NULL));
    check_log(&log, "subdivision");
    /* The same result as the plain call with two levels. */
    mesh_state with_options, plain;
    CHECK(state_capture(&with_options, m), "capture");
    CHECK_OK(pam_journal_undo(m));
    CHECK_EQ(get_counts(m).faces, c0.faces);
    CHECK_OK(pam_mesh_subdivide_polar(m, 2));
    CHECK(state_capture(&plain, m), "capture");
    CHECK(state_equal(&with_options, &plain), "options and plain calls differ");
    CHECK_OK(pam_journal_undo(m));
    check_cancels(m, log.calls, "subdivision", subdivide_call, NULL);
    /* Options are checked like every other struct. */
    pam_subdivide_options bad;
    pam_subdivide_options_init(&bad);
    bad.levels = 7;
    CHECK_STATUS(pam_mesh_subdivide_polar_with_options(m, &bad), PAM_ERR_INVALID_ARGUMENT);
    bad.levels = 1;
    bad.struct_size = 4;
    CHECK_STATUS(pam_mesh_subdivide_polar_with_options(m, &bad), PAM_ERR_INVALID_ARGUMENT);
    CHECK_OK(pam_mesh_subdivide_polar_with_options(m, NULL)); /* defaults: one level */
    CHECK(get_counts(m).faces > c0.faces, "NULL options subdivide once");
    state_free(&with_options);
    state_free(&plain);
    pam_mesh_destroy(m);
}
