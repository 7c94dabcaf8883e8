/*
 * tests/c — version, status and rule names, options initialisers, and the
 * NULL-argument contract of every entry point.
 */
#include "check.h"

#include <limits.h>

#include <stdio.h>
#include <string.h>

void test_error_message_initially_empty(void) {
    const char* message = pam_last_error_message();
    CHECK(message != NULL, "pam_last_error_message() returned NULL");
    if (message) CHECK(strcmp(message, "") == 0, "no call failed yet, but the message is \"%s\"", message);
    /* A successful call does not set it either. */
    pam_mesh* m = NULL;
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    CHECK_OK(pam_mesh_create_capsule(&m, &o));
    message = pam_last_error_message();
    CHECK(message != NULL && message[0] == '\0', "message after a success: \"%s\"", message ? message : "(NULL)");
    pam_mesh_destroy(m);
    /* After a failure it is set, and a later success does not clear it. */
    CHECK_STATUS(pam_mesh_create_capsule(NULL, &o), PAM_ERR_INVALID_ARGUMENT);
    char saved[512];
    snprintf(saved, sizeof saved, "%s", pam_last_error_message());
    CHECK_OK(pam_mesh_create_capsule(&m, &o));
    CHECK(strcmp(pam_last_error_message(), saved) == 0, "a successful call changed the message to \"%s\"",
          pam_last_error_message());
    pam_mesh_destroy(m);
}

void test_version(void) {
    char expected[64];
    snprintf(expected, sizeof expected, "%d.%d.%d", PAM_VERSION_MAJOR, PAM_VERSION_MINOR, PAM_VERSION_PATCH);
    const char* v = pam_version();
    CHECK(v != NULL, "pam_version() returned NULL");
    if (v) CHECK(strcmp(v, expected) == 0, "pam_version() = \"%s\", header says \"%s\"", v, expected);
    CHECK_EQ(pam_version_number(), PAM_VERSION_NUMBER);
    CHECK_EQ(PAM_VERSION_NUMBER, PAM_VERSION_MAJOR * 10000 + PAM_VERSION_MINOR * 100 + PAM_VERSION_PATCH);
    CHECK(pam_version() == v, "pam_version() should return the same static string each time");
}

#define NAMED(x) {x, #x}

void test_status_and_rule_names(void) {
    static const struct {
        pam_status code;
        const char* name;
    } statuses[] = {
        NAMED(PAM_OK),
        NAMED(PAM_ERR_INVALID_ARGUMENT),
        NAMED(PAM_ERR_OUT_OF_RANGE),
        NAMED(PAM_ERR_BUFFER_TOO_SMALL),
        NAMED(PAM_ERR_INVALID_MESH),
        NAMED(PAM_ERR_NOT_PAM),
        NAMED(PAM_ERR_AMBIGUOUS_LABELLING),
        NAMED(PAM_ERR_NON_FINITE),
        NAMED(PAM_ERR_IO),
        NAMED(PAM_ERR_NOTHING_TO_UNDO),
        NAMED(PAM_ERR_NOTHING_TO_REDO),
        NAMED(PAM_ERR_GROUP_STATE),
        NAMED(PAM_ERR_CANCELLED),
        NAMED(PAM_ERR_OUT_OF_MEMORY),
        NAMED(PAM_ERR_INTERNAL),
    };
    const size_t n_status = sizeof statuses / sizeof statuses[0];
    for (size_t i = 0; i < n_status; ++i) {
        const char* got = pam_status_name(statuses[i].code);
        CHECK(got != NULL, "pam_status_name(%d) returned NULL", (int)statuses[i].code);
        if (got) CHECK(strcmp(got, statuses[i].name) == 0, "pam_status_name(%d) = \"%s\", expected \"%s\"",
                       (int)statuses[i].code, got, statuses[i].name);
    }
    /* The numbers are part of the ABI. */
    CHECK_EQ(PAM_ERR_INVALID_ARGUMENT, -1);
    CHECK_EQ(PAM_ERR_OUT_OF_MEMORY, -13);
    CHECK_EQ(PAM_ERR_INTERNAL, -99);
    const int unknown_statuses[] = {1, -14, -50, -98, -100, 12345};
    for (size_t i = 0; i < sizeof unknown_statuses / sizeof unknown_statuses[0]; ++i) {
        const char* got = pam_status_name((pam_status)unknown_statuses[i]);
        CHECK(got != NULL, "pam_status_name(%d) returned NULL", unknown_statuses[i]);
        if (!got) continue;
        for (size_t k = 0; k < n_status; ++k)
            CHECK(strcmp(got, statuses[k].name) != 0, "pam_status_name(%d) = \"%s\" names a real code",
                  unknown_statuses[i], got);
    }

    static const struct {
        pam_rule code;
        const char* name;
    } rules[] = {
        NAMED(PAM_RULE_NONE),
        NAMED(PAM_RULE_FACE_DEGREE),
        NAMED(PAM_RULE_DEGENERATE_FACE),
        NAMED(PAM_RULE_OPEN_BOUNDARY),
        NAMED(PAM_RULE_NON_MANIFOLD_EDGE),
        NAMED(PAM_RULE_NON_MANIFOLD_VERTEX),
        NAMED(PAM_RULE_QUAD_NOT_IN_RING),
        NAMED(PAM_RULE_TRIANGLE_NOT_IN_FAN),
        NAMED(PAM_RULE_QUAD_TRIANGLE_SPINE),
        NAMED(PAM_RULE_RIB_AT_POLE),
        NAMED(PAM_RULE_NOT_ALTERNATING),
        NAMED(PAM_RULE_NON_FINITE_POSITION),
        NAMED(PAM_RULE_ISOLATED_VERTEX),
        NAMED(PAM_RULE_EMPTY),
    };
    const size_t n_rule = sizeof rules / sizeof rules[0];
    for (size_t i = 0; i < n_rule; ++i) {
        CHECK_EQ(rules[i].code, i); /* stable, dense numbers */
        const char* got = pam_rule_name(rules[i].code);
        CHECK(got != NULL, "pam_rule_name(%d) returned NULL", (int)rules[i].code);
        if (got) CHECK(strcmp(got, rules[i].name) == 0, "pam_rule_name(%d) = \"%s\", expected \"%s\"",
                       (int)rules[i].code, got, rules[i].name);
    }
    const int unknown_rules[] = {-1, 14, 99, 100000};
    for (size_t i = 0; i < sizeof unknown_rules / sizeof unknown_rules[0]; ++i) {
        const char* got = pam_rule_name((pam_rule)unknown_rules[i]);
        CHECK(got != NULL, "pam_rule_name(%d) returned NULL", unknown_rules[i]);
        if (!got) continue;
        for (size_t k = 0; k < n_rule; ++k)
            CHECK(strcmp(got, rules[k].name) != 0, "pam_rule_name(%d) = \"%s\" names a real rule",
                  unknown_rules[i], got);
    }
}

/* Issue #10, defect 4a: the name functions take any int a C caller passes
 * (C enums are ints), including the extremes, without loading it as the
 * C++ enum (undefined behaviour outside its range, reported by UBSan). */
void test_names_of_any_int(void) {
    const int values[] = {INT_MIN, INT_MIN + 1, -1000, -129, 128, 1000, INT_MAX - 1, INT_MAX};
    for (size_t i = 0; i < sizeof values / sizeof values[0]; ++i) {
        const char* s = pam_status_name((pam_status)values[i]);
        CHECK(s != NULL && strcmp(s, "PAM_STATUS_UNKNOWN") == 0, "pam_status_name(%d) = %s", values[i],
              s ? s : "NULL");
        const char* r = pam_rule_name((pam_rule)values[i]);
        CHECK(r != NULL && strcmp(r, "PAM_RULE_UNKNOWN") == 0, "pam_rule_name(%d) = %s", values[i],
              r ? r : "NULL");
    }
    CHECK(strcmp(pam_status_name(PAM_ERR_INTERNAL), "PAM_ERR_INTERNAL") == 0, "PAM_ERR_INTERNAL's name");
    CHECK(strcmp(pam_rule_name(PAM_RULE_UNLABELLED_EDGE), "PAM_RULE_UNLABELLED_EDGE") == 0,
          "PAM_RULE_UNLABELLED_EDGE's name");
}

void test_options_init(void) {
    pam_violation v;
    fill_sentinel(&v, sizeof v);
    pam_violation_init(&v);
    CHECK_EQ(v.struct_size, sizeof(pam_violation));
    CHECK_EQ(v.rule, PAM_RULE_NONE);
    CHECK_EQ(v.element, PAM_ELEMENT_NONE);
    CHECK_EQ(v.message[0], '\0');

    pam_label_options l;
    fill_sentinel(&l, sizeof l);
    pam_label_options_init(&l);
    CHECK_EQ(l.struct_size, sizeof(pam_label_options));
    CHECK_EQ(l.seed_vertex_a, -1);
    CHECK_EQ(l.seed_vertex_b, -1);

    pam_capsule_options c;
    fill_sentinel(&c, sizeof c);
    pam_capsule_options_init(&c);
    CHECK_EQ(c.struct_size, sizeof(pam_capsule_options));
    CHECK_EQ(c.rib_loops, 4);
    CHECK_EQ(c.spines, 8);
    CHECK(c.radius == 1.0 && c.length == 4.0, "capsule defaults radius %g length %g", c.radius, c.length);

    pam_torus_options t;
    fill_sentinel(&t, sizeof t);
    pam_torus_options_init(&t);
    CHECK_EQ(t.struct_size, sizeof(pam_torus_options));
    CHECK_EQ(t.major_segments, 16);
    CHECK_EQ(t.minor_segments, 8);
    CHECK(t.major_radius == 2.0 && t.minor_radius == 0.5, "torus default radii %g %g", t.major_radius,
          t.minor_radius);
    CHECK_EQ(t.ribs_around_tube, 1);

    pam_junction_options j;
    fill_sentinel(&j, sizeof j);
    pam_junction_options_init(&j);
    CHECK_EQ(j.struct_size, sizeof(pam_junction_options));
    CHECK_EQ(j.arc_vertices, 3);
    CHECK_EQ(j.loops_per_branch, 3);
    CHECK(j.branch_length == 3.0 && j.radius == 0.6, "junction defaults %g %g", j.branch_length, j.radius);

    pam_validate_options val;
    fill_sentinel(&val, sizeof val);
    pam_validate_options_init(&val);
    CHECK_EQ(val.struct_size, sizeof(pam_validate_options));
    CHECK_EQ(val.check_positions, 1);

    pam_gltf_options g;
    fill_sentinel(&g, sizeof g);
    pam_gltf_options_init(&g);
    CHECK_EQ(g.struct_size, sizeof(pam_gltf_options));
    CHECK_EQ(g.region_colors, 1);
    CHECK_EQ(g.binary, -1);
    CHECK(g.rig == NULL, "glTF rig default");
    CHECK_EQ(g.region_materials, 0);
    CHECK_EQ(g.sample_animation, 0);
}

/* Every entry point that takes a handle or an out-pointer rejects NULL with
 * PAM_ERR_INVALID_ARGUMENT and a message, and writes nothing. */
void test_null_arguments(void) {
    pam_mesh* m = NULL;
    pam_capsule_options co;
    pam_capsule_options_init(&co);
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &co))) return;
    const pam_status bad = PAM_ERR_INVALID_ARGUMENT;
    size_t n = 12345, n2 = 12345;
    /* Buffers large enough for the default capsule, so a call that wrongly
     * succeeds cannot overflow them. */
    enum { CAP = 256 };
    double d[3 * CAP];
    uint32_t u[2 * CAP];
    uint8_t k[CAP];
    int32_t i32[CAP];
    char name[64];
    pam_violation v;
    pam_violation_init(&v);
    /* Paths under OUTPUT_DIR, in case a call wrongly went ahead. */
    char obj_path[4096], glb_path[4096];
    output_path(obj_path, sizeof obj_path, "null_arguments.obj");
    output_path(glb_path, sizeof glb_path, "null_arguments.glb");

    pam_mesh_destroy(NULL); /* a no-op */

    /* Creation: NULL out. */
    poly cap = poly_capsule(2, 4, 1, 3);
    CHECK_STATUS(poly_create(NULL, &v, &cap, NULL), bad);
    pam_mesh* out = MESH_SENTINEL;
    CHECK_STATUS(pam_mesh_create_from_polygons(&out, &v, NULL, cap.vertex_count, cap.sizes, cap.face_count,
                                               cap.indices, cap.index_count, NULL),
                 bad);
    CHECK_STATUS(pam_mesh_create_from_polygons(&out, &v, cap.positions, cap.vertex_count, NULL, cap.face_count,
                                               cap.indices, cap.index_count, NULL),
                 bad);
    CHECK_STATUS(pam_mesh_create_from_polygons(&out, &v, cap.positions, cap.vertex_count, cap.sizes,
                                               cap.face_count, NULL, cap.index_count, NULL),
                 bad);
    CHECK(out == MESH_SENTINEL, "a failed create wrote *out");
    poly_free(&cap);
    CHECK_STATUS(pam_mesh_create_from_file(NULL, &v, obj_path, NULL), bad);
    CHECK_STATUS(pam_mesh_create_from_file(&out, &v, NULL, NULL), bad);
    CHECK_STATUS(pam_mesh_clone(NULL, m), bad);
    CHECK_STATUS(pam_mesh_clone(&out, NULL), bad);
    CHECK_STATUS(pam_mesh_create_capsule(NULL, &co), bad);
    pam_torus_options to;
    pam_torus_options_init(&to);
    CHECK_STATUS(pam_mesh_create_torus(NULL, &to), bad);
    CHECK_STATUS(pam_mesh_create_octahedron(NULL, 1.0, 2), bad);
    pam_junction_options jo;
    pam_junction_options_init(&jo);
    CHECK_STATUS(pam_mesh_create_junction(NULL, &jo), bad);
    CHECK(out == MESH_SENTINEL, "a failed create wrote *out");

    /* Reading. */
    pam_counts counts;
    memset(&counts, 0, sizeof counts);
    CHECK_STATUS(pam_mesh_get_counts(NULL, m), bad);
    CHECK_STATUS(pam_mesh_get_counts(&counts, NULL), bad);
    CHECK_STATUS(pam_mesh_get_positions(d, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_mesh_get_positions(d, CAP, NULL, m), bad);
    CHECK_STATUS(pam_mesh_get_faces(u, CAP, u + CAP, CAP, &n, &n2, NULL), bad);
    CHECK_STATUS(pam_mesh_get_faces(NULL, 0, NULL, 0, NULL, &n2, m), bad);
    CHECK_STATUS(pam_mesh_get_faces(NULL, 0, NULL, 0, &n, NULL, m), bad);
    CHECK_STATUS(pam_mesh_get_edges(u, k, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_mesh_get_edges(NULL, NULL, 0, NULL, m), bad);
    pam_edge_kind kind = PAM_EDGE_RIB;
    uint32_t edge = 0;
    CHECK_STATUS(pam_mesh_get_edge_kind(NULL, m, 0), bad);
    CHECK_STATUS(pam_mesh_get_edge_kind(&kind, NULL, 0), bad);
    CHECK_STATUS(pam_mesh_find_edge(NULL, m, 0, 1), bad);
    CHECK_STATUS(pam_mesh_find_edge(&edge, NULL, 0, 1), bad);
    CHECK_STATUS(pam_mesh_get_poles(u, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_mesh_get_poles(u, CAP, NULL, m), bad);
    CHECK_STATUS(pam_mesh_get_face_regions(u, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_mesh_get_face_regions(u, CAP, NULL, m), bad);
    CHECK_STATUS(pam_mesh_get_region_kinds(k, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_mesh_get_region_kinds(k, CAP, NULL, m), bad);
    CHECK_STATUS(pam_mesh_get_face_coregions(u, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_mesh_get_face_coregions(u, CAP, NULL, m), bad);
    CHECK_STATUS(pam_mesh_get_edge_rib_loops(i32, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_mesh_get_edge_rib_loops(i32, CAP, NULL, m), bad);
    CHECK_STATUS(pam_mesh_validate(&v, NULL, NULL), bad);
    CHECK_STATUS(pam_skeleton_get_nodes(d, k, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_skeleton_get_nodes(NULL, NULL, 0, NULL, m), bad);
    CHECK_STATUS(pam_skeleton_get_arcs(u, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_skeleton_get_arcs(u, CAP, NULL, m), bad);
    CHECK_STATUS(pam_skeleton_get_vertex_nodes(u, CAP, &n, NULL), bad);
    CHECK_STATUS(pam_skeleton_get_vertex_nodes(u, CAP, NULL, m), bad);

    /* Editing. */
    mesh_state before;
    state_capture(&before, m);
    const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    const uint32_t ids[1] = {0};
    const double p[3] = {0, 0, 0};
    CHECK_STATUS(pam_mesh_set_positions(NULL, ids, 1, p), bad);
    CHECK_STATUS(pam_mesh_set_positions(m, ids, 1, NULL), bad);
    CHECK_STATUS(pam_mesh_transform(NULL, identity), bad);
    CHECK_STATUS(pam_mesh_transform(m, NULL), bad);
    CHECK_STATUS(pam_mesh_load(NULL, &v, obj_path, NULL), bad);
    CHECK_STATUS(pam_mesh_load(m, &v, NULL, NULL), bad);
    CHECK(state_matches(&before, m), "a rejected edit changed the mesh");
    state_free(&before);

    /* Files. */
    CHECK_STATUS(pam_mesh_save(NULL, obj_path), bad);
    CHECK_STATUS(pam_mesh_save(m, NULL), bad);
    CHECK_STATUS(pam_mesh_export_gltf(NULL, glb_path, NULL), bad);
    CHECK_STATUS(pam_mesh_export_gltf(m, NULL, NULL), bad);

    /* Journal. */
    pam_journal_info info;
    memset(&info, 0, sizeof info);
    info.struct_size = sizeof info;
    CHECK_STATUS(pam_journal_undo(NULL), bad);
    CHECK_STATUS(pam_journal_redo(NULL), bad);
    CHECK_STATUS(pam_journal_begin_group(NULL, "g"), bad);
    CHECK_STATUS(pam_journal_end_group(NULL), bad);
    CHECK_STATUS(pam_journal_get_info(NULL, m), bad);
    CHECK_STATUS(pam_journal_get_info(&info, NULL), bad);
    CHECK_STATUS(pam_journal_set_budget(NULL, 1000), bad);
    CHECK_STATUS(pam_journal_clear(NULL), bad);
    CHECK_STATUS(pam_journal_get_undo_name(name, sizeof name, &n, NULL), bad);
    CHECK_STATUS(pam_journal_get_undo_name(name, sizeof name, NULL, m), bad);
    /* None of the rejected calls left a journal step. */
    CHECK_OK(pam_journal_get_info(&info, m));
    CHECK_EQ(info.undo_steps, 0);
    CHECK_EQ(info.group_depth, 0);
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
    pam_mesh_destroy(m);
}
