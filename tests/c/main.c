/*
 * tests/c — the check framework and the test runner of the C ABI tests.
 * Usage: pamesh_c_tests OUTPUT_DIR (created if missing; the only place the
 * tests write files). Exit status 0 when every check passed.
 */
#define _POSIX_C_SOURCE 200809L

#include "check.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static size_t g_checks;
static size_t g_failures;
static const char* g_test = "";
const char* g_output_dir = NULL;

static char g_sentinel_object;
pam_mesh* const MESH_SENTINEL = (pam_mesh*)(void*)&g_sentinel_object;

int check_record(int ok, const char* file, int line, const char* expr, const char* fmt, ...) {
    ++g_checks;
    if (ok) return 1;
    ++g_failures;
    fprintf(stderr, "%s:%d: [%s] CHECK failed: %s: ", file, line, g_test, expr);
    va_list args;
    va_start(args, fmt);
    vfprintf(stderr, fmt, args);
    va_end(args);
    fputc('\n', stderr);
    return 0;
}

int check_status(pam_status got, pam_status expected, const char* file, int line,
                 const char* expr) {
    /* Read the message right after the call (the argument was evaluated
     * before this function ran, and nothing else called pamesh since). */
    const char* message = pam_last_error_message();
    if (got != expected) {
        return check_record(0, file, line, expr, "returned %s (%d), expected %s (%d); last error: \"%s\"",
                            pam_status_name(got), (int)got, pam_status_name(expected),
                            (int)expected, message ? message : "(NULL)");
    }
    if (expected != PAM_OK) {
        return check_record(message != NULL && message[0] != '\0', file, line, expr,
                            "returned %s as expected, but pam_last_error_message() is empty",
                            pam_status_name(got));
    }
    return check_record(1, file, line, expr, "ok");
}

int check_fails(pam_status got, const char* file, int line, const char* expr) {
    const char* message = pam_last_error_message();
    if (got == PAM_OK) return check_record(0, file, line, expr, "succeeded, expected an error");
    return check_record(message != NULL && message[0] != '\0', file, line, expr,
                        "returned %s, but pam_last_error_message() is empty", pam_status_name(got));
}

int check_eq_i64(long long a, long long b, const char* file, int line, const char* expr_a,
                 const char* expr_b) {
    return check_record(a == b, file, line, expr_a, "%lld, expected %s = %lld", a, expr_b, b);
}

int check_near(double a, double b, double tol, const char* file, int line, const char* expr_a,
               const char* expr_b) {
    const double d = a > b ? a - b : b - a;
    return check_record(d <= tol, file, line, expr_a, "%.17g, expected %s = %.17g (tolerance %g)",
                        a, expr_b, b, tol);
}

void output_path(char* buf, size_t capacity, const char* name) {
    const int n = snprintf(buf, capacity, "%s/%s", g_output_dir, name);
    if (n < 0 || (size_t)n >= capacity) {
        fprintf(stderr, "output path too long: %s/%s\n", g_output_dir, name);
        exit(2);
    }
}

/* mkdir -p */
static int make_dirs(const char* path) {
    char buf[4096];
    const size_t n = strlen(path);
    if (n == 0 || n >= sizeof buf) return -1;
    memcpy(buf, path, n + 1);
    for (char* p = buf + 1; *p; ++p) {
        if (*p != '/') continue;
        *p = '\0';
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
        *p = '/';
    }
    if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
    struct stat st;
    return stat(buf, &st) == 0 && S_ISDIR(st.st_mode) ? 0 : -1;
}

/* ---- random numbers: a 64-bit LCG, enough for reproducible edit scripts -- */

static uint64_t g_rng = 0x853c49e6748fea9bULL;

void rng_seed(uint64_t seed) { g_rng = seed * 2 + 1; }

uint32_t rng_u32(void) {
    g_rng = g_rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (uint32_t)(g_rng >> 32);
}

uint32_t rng_below(uint32_t n) { return (uint32_t)(((uint64_t)rng_u32() * n) >> 32); }

double rng_range(double lo, double hi) { return lo + (hi - lo) * (rng_u32() / 4294967296.0); }

void fill_sentinel(void* buffer, size_t bytes) { memset(buffer, SENTINEL_BYTE, bytes); }

int is_sentinel(const void* buffer, size_t bytes) {
    const unsigned char* p = (const unsigned char*)buffer;
    for (size_t i = 0; i < bytes; ++i)
        if (p[i] != SENTINEL_BYTE) return 0;
    return 1;
}

/* ---- the runner ---------------------------------------------------------- */

typedef struct test_case {
    const char* name;
    void (*run)(void);
} test_case;

#define TEST(fn) {#fn, fn}

/* tests/c/test_gesture.c */
void test_gesture_pose_3d(void);
void test_gesture_pose_touch(void);
void test_gesture_sculpt_touch(void);
void test_gesture_brush_3d(void);
void test_gesture_render_buffer(void);
void test_gesture_dynamic_resolution(void);
void test_gesture_contour(void);
void test_gesture_sculpt_contour_and_pat(void);
void test_gesture_mirror_brush(void);
void test_gesture_inside_a_journal_group(void);
void test_gesture_ends_after_a_connectivity_change(void);

static const test_case k_tests[] = {
    /* First: nothing has failed yet, so the message must still be "". */
    TEST(test_error_message_initially_empty),
    TEST(test_version),
    TEST(test_status_and_rule_names),
    TEST(test_names_of_any_int),
    TEST(test_options_init),
    TEST(test_null_arguments),
    TEST(test_capsule_fixture),
    TEST(test_capsule_bad_options),
    TEST(test_torus_fixture),
    TEST(test_octahedron_fixture),
    TEST(test_junction_fixture),
    TEST(test_create_from_polygons_capsule),
    TEST(test_create_from_polygons_torus),
    TEST(test_create_from_polygons_octahedron),
    TEST(test_create_from_polygons_errors),
    TEST(test_clone),
    TEST(test_getter_buffers),
    TEST(test_faces_edges_nodes_buffers),
    TEST(test_edges_and_find_edge),
    TEST(test_validate),
    TEST(test_set_positions),
    TEST(test_transform),
    TEST(test_transform_any_scale),
    TEST(test_versioning_fixtures),
    TEST(test_versioning_validate_and_process),
    TEST(test_versioning_refit_and_convert),
    TEST(test_versioning_outputs),
    TEST(test_journal_errors),
    TEST(test_journal_groups_and_info),
    TEST(test_journal_budget),
    TEST(test_journal_undo_name),
    TEST(test_journal_round_trip_100_edits),
    TEST(test_file_round_trip),
    TEST(test_file_errors),
    TEST(test_read_triangles),
    TEST(test_load),
    TEST(test_gltf_export),
    TEST(test_refine_region_every_region),
    TEST(test_refine_coregion_every_coregion),
    TEST(test_refine_sequences_undo_redo),
    TEST(test_refine_null_out_pointers),
    TEST(test_refine_errors_change_nothing),
    TEST(test_refine_in_group),
    TEST(test_contract_region_every_region),
    TEST(test_contract_coregion_every_coregion),
    TEST(test_contract_until_refused),
    TEST(test_contract_after_refine),
    TEST(test_contract_errors_change_nothing),
    TEST(test_contract_random_sequence_undo_redo),
    TEST(test_contract_region_junction_side_twice),
    TEST(test_branch_fixture),
    TEST(test_validate_open_options),
    TEST(test_incise_path_and_cap),
    TEST(test_cap_position_and_null_out),
    TEST(test_incise_whole_loop_two_capsules),
    TEST(test_boundary_loops_buffers),
    TEST(test_incise_and_cap_errors_change_nothing),
    TEST(test_incise_and_attach_branch),
    TEST(test_cut_and_attach_both_sides),
    TEST(test_attach_errors_change_nothing),
    TEST(test_attach_rotations),
    TEST(test_remove_feature_capsule),
    TEST(test_remove_feature_junction_branch),
    TEST(test_remove_feature_errors_change_nothing),
    TEST(test_open_close_random_sequence_undo_redo),
    TEST(test_sculpt_shape_and_picking),
    TEST(test_sculpt_branch_create_extend_delete),
    TEST(test_sculpt_strokes_on_screen),
    TEST(test_sculpt_detach_move_paste_and_clones),
    TEST(test_sculpt_null_and_bad_arguments),
    TEST(test_gesture_pose_3d),
    TEST(test_gesture_pose_touch),
    TEST(test_gesture_sculpt_touch),
    TEST(test_gesture_brush_3d),
    TEST(test_gesture_render_buffer),
    TEST(test_gesture_dynamic_resolution),
    TEST(test_gesture_contour),
    TEST(test_gesture_sculpt_contour_and_pat),
    TEST(test_gesture_mirror_brush),
    TEST(test_gesture_inside_a_journal_group),
    TEST(test_gesture_ends_after_a_connectivity_change),
    TEST(test_adjacent_loops),
    TEST(test_branch_capsule_sides),
    TEST(test_branch_junction_fans),
    TEST(test_branch_errors_change_nothing),
    TEST(test_spine_chain_capsule),
    TEST(test_nearest_loop),
    TEST(test_stitch_restores_cut),
    TEST(test_stitch_errors_change_nothing),
    TEST(test_split_component_after_cut),
    TEST(test_split_component_errors_change_nothing),
    TEST(test_field_harmonic_octahedron),
    TEST(test_field_harmonic_errors),
    TEST(test_field_coordinate),
    TEST(test_convert_options_init),
    TEST(test_example_creature),
    TEST(test_convert_creature),
    TEST(test_convert_distance),
    TEST(test_convert_two_parts),
    TEST(test_convert_harmonic_constraints),
    TEST(test_convert_coordinate_field),
    TEST(test_convert_given_field),
    TEST(test_convert_auto_constraints),
    TEST(test_convert_progress),
    TEST(test_convert_cancel),
    TEST(test_convert_bad_input),
    TEST(test_convert_file),
    TEST(test_convert_input_types),
    TEST(test_subdivide_capsule),
    TEST(test_subdivide_other_fixtures),
    TEST(test_subdivide_levels_compose),
    TEST(test_subdivide_level_range),
    TEST(test_subdivide_undo_redo),
    TEST(test_subdivide_errors_change_nothing),
    TEST(test_simplify_halves_and_undoes),
    TEST(test_refit_moves_positions_only),
    TEST(test_process_errors_change_nothing),
    TEST(test_rig_creature),
    TEST(test_rig_pose),
    TEST(test_rig_gltf),
    TEST(test_rig_errors_change_nothing),
    TEST(test_source_kept_and_refit),
    TEST(test_quad_export),
    TEST(test_refit_progress_and_cancel),
    TEST(test_subdivide_progress_and_cancel),
};

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUTPUT_DIR\n", argc > 0 ? argv[0] : "pamesh_c_tests");
        return 2;
    }
    g_output_dir = argv[1];
    if (make_dirs(g_output_dir) != 0) {
        fprintf(stderr, "cannot create output folder '%s': %s\n", g_output_dir, strerror(errno));
        return 2;
    }
    const size_t n = sizeof k_tests / sizeof k_tests[0];
    size_t failed_tests = 0;
    for (size_t i = 0; i < n; ++i) {
        g_test = k_tests[i].name;
        const size_t checks_before = g_checks, failures_before = g_failures;
        k_tests[i].run();
        const size_t failures = g_failures - failures_before;
        if (failures) ++failed_tests;
        printf("%-44s %6zu checks  %s\n", k_tests[i].name, g_checks - checks_before,
               failures ? "FAILED" : "ok");
        fflush(stdout);
    }
    printf("%zu tests, %zu failed; %zu checks, %zu failed\n", n, failed_tests, g_checks,
           g_failures);
    return g_failures ? 1 : 0;
}
