/*
 * tests/c — a tiny check framework and shared fixtures for the C ABI tests.
 *
 * The C tests use nothing but pam.h and the C standard library (plus mkdir):
 * they are what a C user of libpamesh sees. Every check is counted; a failed
 * check prints file:line, the test name, the expression and a message, and
 * the run goes on so one bug does not hide the next.
 */
#ifndef PAMESH_TESTS_C_CHECK_H
#define PAMESH_TESTS_C_CHECK_H

#include "pam.h"

#include <stddef.h>
#include <stdint.h>

/* ---- checks ------------------------------------------------------------ */

/* Counts one check; on failure prints the location, `expr` and the printf
 * message. Returns `ok`. */
int check_record(int ok, const char* file, int line, const char* expr, const char* fmt, ...)
    __attribute__((format(printf, 5, 6)));

/* Checks that a call returned `expected`; for an expected error also checks
 * that pam_last_error_message() is non-empty. Returns 1 when both hold. */
int check_status(pam_status got, pam_status expected, const char* file, int line,
                 const char* expr);

/* Checks that a call failed (any error) with a non-empty message. */
int check_fails(pam_status got, const char* file, int line, const char* expr);

/* Checks a == b for integers, printing both values. */
int check_eq_i64(long long a, long long b, const char* file, int line, const char* expr_a,
                 const char* expr_b);

/* Checks |a - b| <= tol, printing both values. */
int check_near(double a, double b, double tol, const char* file, int line, const char* expr_a,
               const char* expr_b);

/* Always give a message: CHECK(cond, "fmt", ...). */
#define CHECK(cond, ...) check_record((cond) ? 1 : 0, __FILE__, __LINE__, #cond, __VA_ARGS__)
#define CHECK_STATUS(expr, expected) check_status((expr), (expected), __FILE__, __LINE__, #expr)
#define CHECK_OK(expr) CHECK_STATUS(expr, PAM_OK)
#define CHECK_FAILS(expr) check_fails((expr), __FILE__, __LINE__, #expr)
#define CHECK_EQ(a, b) check_eq_i64((long long)(a), (long long)(b), __FILE__, __LINE__, #a, #b)
#define CHECK_NEAR(a, b, tol) check_near((a), (b), (tol), __FILE__, __LINE__, #a, #b)

/* The output folder given on the command line (exists when tests run). */
extern const char* g_output_dir;

/* buf = OUTPUT_DIR/name. */
void output_path(char* buf, size_t capacity, const char* name);

/* ---- deterministic random numbers (the run is reproducible) ------------- */

void rng_seed(uint64_t seed);
uint32_t rng_u32(void);
uint32_t rng_below(uint32_t n); /* uniform in [0, n), n > 0 */
double rng_range(double lo, double hi);

/* ---- shared helpers ----------------------------------------------------- */

/* calloc that never returns NULL (exits with status 2 when memory runs out). */
void* test_calloc(size_t n, size_t size);
/* The journal's counters (checked to succeed). */
pam_journal_info journal_info(const pam_mesh* m);
/* Same undo/redo counts, bytes and group depth. */
int journal_same(const pam_journal_info* a, const pam_journal_info* b);
/* The call must fail with `status` and leave state and journal as they were. */
#define CHECK_REJECTED_UNCHANGED(call, status, state, mesh)                                  \
    do {                                                                                     \
        const pam_journal_info before_ = journal_info(mesh);                                 \
        CHECK_STATUS(call, status);                                                          \
        CHECK(state_matches(state, mesh), "a rejected call changed the mesh");               \
        const pam_journal_info after_ = journal_info(mesh);                                  \
        CHECK(journal_same(&before_, &after_),                                               \
              "a rejected call changed the journal (%zu/%zu/%zu -> %zu/%zu/%zu)",            \
              before_.undo_steps, before_.redo_steps, before_.bytes, after_.undo_steps,      \
              after_.redo_steps, after_.bytes);                                              \
    } while (0)


/* ---- open PAMs and their boundary loops -------------------------------- */

/* A capsule fixture with the given loops and spines (checked to succeed). */
pam_mesh* capsule_mesh(uint32_t rib_loops, uint32_t spines);
/* Capsule vertex j of rib loop i (pam_mesh_create_capsule's ids). */
uint32_t cap_vertex(uint32_t spines, uint32_t loop, uint32_t j);
/* Validation status with allow_rib_boundaries set or not. */
pam_status validate_with(const pam_mesh* m, int allow_rib_boundaries, pam_violation* v);
/* An open PAM: default validation reports an open boundary, the open mode accepts it. */
void check_open_pam(const pam_mesh* m, const char* what);
/* The boundary loops of a mesh, read (and checked) through the C ABI. */
typedef struct loops {
    size_t count, total;
    uint32_t* sizes;
    uint32_t* vertices;
    size_t* start; /* first vertex of loop i in vertices */
} loops;
loops get_loops(const pam_mesh* m);
void loops_free(loops* L);
/* Vertex k of loop i (cyclic). */
uint32_t loop_at(const loops* L, size_t i, size_t k);

/* ---- sentinel buffers: "writes nothing" is checked byte by byte -------- */

#define SENTINEL_BYTE 0xA5
void fill_sentinel(void* buffer, size_t bytes);
int is_sentinel(const void* buffer, size_t bytes);

/* A pointer value the library cannot produce, to prove *out was not written. */
extern pam_mesh* const MESH_SENTINEL;

/* ---- polygon arrays built in C ------------------------------------------ */

typedef struct poly {
    double* positions;
    size_t vertex_count;
    uint32_t* sizes;
    size_t face_count;
    uint32_t* indices;
    size_t index_count;
} poly;

/* Capsule (Figure 4b) with known ids: vertex k*spines + j is vertex j of rib
 * loop k (z increasing with k); vertex rings*spines is the pole at
 * z = -length/2 and rings*spines + 1 the pole at +length/2. Faces: the lower
 * fan, the rings of quads, the upper fan. */
poly poly_capsule(uint32_t rings, uint32_t spines, double radius, double length);
/* Quad torus: vertex i*minor + j has angle i around z and j around the tube;
 * the edge (i*minor, i*minor + 1) lies on a small circle around the tube. */
poly poly_torus(uint32_t major, uint32_t minor, double major_radius, double minor_radius);
/* Octahedron: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z (times size). */
poly poly_octahedron(double size);
/* Two octahedra sharing one vertex: closed, but that vertex's star is two discs. */
poly poly_bowtie(void);
poly poly_cube(void);
/* A pentagon base and five triangles: closed and manifold, one 5-gon (face 0). */
poly poly_pentagonal_pyramid(void);
poly poly_copy(const poly* p);
poly poly_without_face(const poly* p, size_t face);
/* Index of face f's first corner in p->indices. */
size_t poly_face_offset(const poly* p, size_t face);
void poly_free(poly* p);
pam_status poly_create(pam_mesh** out, pam_violation* violation, const poly* p,
                       const pam_label_options* options);
/* The built-in creature as a conversion/refit source (pam_example_create_creature,
 * 4 legs, resolution 32); free with source_free. */
typedef struct source {
    double* positions;
    uint32_t* triangles;
    size_t vertex_count, triangle_count;
} source;
source creature_source(void);
void source_free(source* s);
/* Its coarse PAM (40 slices, no refit by slicing, no distance report);
 * NULL, after a failed check, if the conversion fails. */
pam_mesh* convert_coarse(const source* s);
/* Writes an OBJ (1-based, %.17g); returns 1 on success. */
int poly_write_obj(const poly* p, const char* path);
/* Writes `text` to path; returns 1 on success. */
int write_text_file(const char* path, const char* text);
/* Reads a whole file (NUL-terminated; *size excludes the NUL); NULL on error. */
char* read_whole_file(const char* path, size_t* size);

/* ---- mesh state: everything a caller can see of a mesh ----------------- */

typedef struct mesh_state {
    size_t vertex_count, face_count, index_count, edge_count;
    double* positions;
    uint32_t* sizes;
    uint32_t* indices;
    uint32_t* edge_vertices;
    uint8_t* edge_kinds;
} mesh_state;

/* Captures positions, faces, edges and labels; returns 1 on success. */
int state_capture(mesh_state* s, const pam_mesh* mesh);
/* Bit-identical (memcmp) comparison of two captured states. */
int state_equal(const mesh_state* a, const mesh_state* b);
/* Captures the mesh now and compares with s. */
int state_matches(const mesh_state* s, const pam_mesh* mesh);
void state_free(mesh_state* s);

/* Faces equal up to the rotation of each face's vertex cycle. */
int faces_equal_cyclic(const mesh_state* a, const mesh_state* b);

/* ---- the PAM structure, checked from the outside ----------------------- */

/* Validates `mesh` and checks every derived array against the rules of §3
 * and against each other (counts, labels per face, regions across spines,
 * co-regions across ribs, rib loops, node ids, arcs per region, barycentres,
 * the Euler characteristic `euler`). `what` names the mesh in messages. */
void check_pam_structure(const pam_mesh* mesh, const char* what, long long euler);

/* Node degrees from the arcs (a self-loop counts twice); caller frees. */
uint32_t* skeleton_degrees(const pam_mesh* mesh, size_t* node_count);

/* pam_mesh_get_counts or zeroes (and a failed check). */
pam_counts get_counts(const pam_mesh* mesh);

/* ---- the tests (one function per concern; main runs them all) --------- */

void test_error_message_initially_empty(void);
void test_version(void);
void test_status_and_rule_names(void);
void test_names_of_any_int(void);
void test_options_init(void);
void test_null_arguments(void);
void test_capsule_fixture(void);
void test_capsule_bad_options(void);
void test_torus_fixture(void);
void test_octahedron_fixture(void);
void test_junction_fixture(void);
void test_create_from_polygons_capsule(void);
void test_create_from_polygons_torus(void);
void test_create_from_polygons_octahedron(void);
void test_create_from_polygons_errors(void);
void test_clone(void);
void test_getter_buffers(void);
void test_faces_edges_nodes_buffers(void);
void test_edges_and_find_edge(void);
void test_validate(void);
void test_set_positions(void);
void test_transform(void);
void test_transform_any_scale(void);
void test_versioning_fixtures(void);
void test_versioning_validate_and_process(void);
void test_versioning_refit_and_convert(void);
void test_versioning_outputs(void);
void test_journal_errors(void);
void test_journal_groups_and_info(void);
void test_journal_budget(void);
void test_journal_undo_name(void);
void test_journal_round_trip_100_edits(void);
void test_file_round_trip(void);
void test_file_errors(void);
void test_read_triangles(void);
void test_load(void);
void test_gltf_export(void);
void test_refine_region_every_region(void);
void test_refine_coregion_every_coregion(void);
void test_refine_sequences_undo_redo(void);
void test_refine_null_out_pointers(void);
void test_refine_errors_change_nothing(void);
void test_refine_in_group(void);
void test_contract_region_every_region(void);
void test_contract_coregion_every_coregion(void);
void test_contract_until_refused(void);
void test_contract_after_refine(void);
void test_contract_errors_change_nothing(void);
void test_contract_random_sequence_undo_redo(void);
void test_contract_region_junction_side_twice(void);
void test_branch_fixture(void);
void test_validate_open_options(void);
void test_incise_path_and_cap(void);
void test_cap_position_and_null_out(void);
void test_incise_whole_loop_two_capsules(void);
void test_boundary_loops_buffers(void);
void test_incise_and_cap_errors_change_nothing(void);
void test_incise_and_attach_branch(void);
void test_cut_and_attach_both_sides(void);
void test_attach_errors_change_nothing(void);
void test_attach_rotations(void);
void test_remove_feature_capsule(void);
void test_remove_feature_junction_branch(void);
void test_remove_feature_errors_change_nothing(void);
void test_open_close_random_sequence_undo_redo(void);
void test_sculpt_shape_and_picking(void);
void test_sculpt_branch_create_extend_delete(void);
void test_sculpt_strokes_on_screen(void);
void test_sculpt_detach_move_paste_and_clones(void);
void test_sculpt_null_and_bad_arguments(void);
void test_adjacent_loops(void);
void test_branch_capsule_sides(void);
void test_branch_junction_fans(void);
void test_branch_errors_change_nothing(void);
void test_spine_chain_capsule(void);
void test_nearest_loop(void);
void test_stitch_restores_cut(void);
void test_stitch_errors_change_nothing(void);
void test_split_component_after_cut(void);
void test_split_component_errors_change_nothing(void);
void test_field_harmonic_octahedron(void);
void test_field_harmonic_errors(void);
void test_field_coordinate(void);
void test_convert_options_init(void);
void test_example_creature(void);
void test_convert_creature(void);
void test_convert_distance(void);
void test_convert_two_parts(void);
void test_convert_harmonic_constraints(void);
void test_convert_coordinate_field(void);
void test_convert_given_field(void);
void test_convert_auto_constraints(void);
void test_convert_progress(void);
void test_convert_cancel(void);
void test_convert_bad_input(void);
void test_convert_file(void);
void test_convert_input_types(void);
void test_subdivide_capsule(void);
void test_subdivide_other_fixtures(void);
void test_subdivide_levels_compose(void);
void test_subdivide_level_range(void);
void test_subdivide_undo_redo(void);
void test_subdivide_errors_change_nothing(void);
void test_simplify_halves_and_undoes(void);
void test_refit_moves_positions_only(void);
void test_process_errors_change_nothing(void);
void test_rig_creature(void);
void test_rig_pose(void);
void test_rig_gltf(void);
void test_rig_errors_change_nothing(void);
void test_source_kept_and_refit(void);
void test_quad_export(void);
void test_refit_progress_and_cancel(void);
void test_subdivide_progress_and_cancel(void);

#endif /* PAMESH_TESTS_C_CHECK_H */
