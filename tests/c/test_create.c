/*
 * tests/c — pam_mesh_create_from_polygons: labelling (with and without a
 * seed), ids equal to input ids, and every documented rejection; and
 * pam_mesh_clone.
 */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The kind of the edge between two vertices, or -1 (and a failed check). */
static int kind_between(const pam_mesh* m, uint32_t a, uint32_t b) {
    uint32_t e = 0;
    pam_edge_kind k = PAM_EDGE_RIB;
    if (!CHECK_OK(pam_mesh_find_edge(&e, m, a, b))) return -1;
    if (!CHECK_OK(pam_mesh_get_edge_kind(&k, m, e))) return -1;
    return (int)k;
}

static void label_seed(pam_label_options* o, int64_t a, int64_t b, pam_edge_kind kind) {
    pam_label_options_init(o);
    o->seed_vertex_a = a;
    o->seed_vertex_b = b;
    o->seed_kind = kind;
}

/* The mesh's positions and faces are the input's (ids equal input ids). */
static void check_same_as_input(const pam_mesh* m, const poly* p) {
    mesh_state s;
    if (!state_capture(&s, m)) return;
    CHECK_EQ(s.vertex_count, p->vertex_count);
    CHECK_EQ(s.face_count, p->face_count);
    CHECK_EQ(s.index_count, p->index_count);
    if (s.vertex_count == p->vertex_count)
        CHECK(memcmp(s.positions, p->positions, 3 * p->vertex_count * sizeof(double)) == 0,
              "positions differ from the input");
    if (s.face_count == p->face_count && s.index_count == p->index_count) {
        mesh_state in;
        memset(&in, 0, sizeof in);
        in.face_count = p->face_count;
        in.index_count = p->index_count;
        in.sizes = p->sizes;
        in.indices = p->indices;
        CHECK(faces_equal_cyclic(&s, &in), "faces differ from the input");
    }
    state_free(&s);
}

void test_create_from_polygons_capsule(void) {
    const uint32_t R = 3, S = 5;
    poly p = poly_capsule(R, S, 1.0, 4.0);
    pam_violation v;
    pam_violation_init(&v);
    pam_mesh* m = NULL;
    /* Triangles and quads together label without a seed (and NULL options). */
    if (CHECK_OK(poly_create(&m, &v, &p, NULL))) {
        check_same_as_input(m, &p);
        check_pam_structure(m, "capsule from polygons", 2);
        const pam_counts c = get_counts(m);
        CHECK_EQ(c.rib_loops, R);
        CHECK_EQ(c.coregions, S);
        CHECK_EQ(c.regions, R + 1);
        const uint32_t south = R * S, north = R * S + 1;
        uint32_t poles[2] = {0, 0};
        size_t n = 0;
        CHECK_OK(pam_mesh_get_poles(poles, 2, &n, m));
        CHECK(n == 2 && poles[0] == south && poles[1] == north, "poles %u %u, expected %u %u", poles[0],
              poles[1], south, north);
        size_t wrong = 0;
        for (uint32_t k = 0; k < R; ++k) {
            for (uint32_t j = 0; j < S; ++j) {
                wrong += kind_between(m, k * S + j, k * S + (j + 1) % S) != PAM_EDGE_RIB;
                if (k + 1 < R) wrong += kind_between(m, k * S + j, (k + 1) * S + j) != PAM_EDGE_SPINE;
            }
        }
        for (uint32_t j = 0; j < S; ++j) {
            wrong += kind_between(m, south, j) != PAM_EDGE_SPINE;
            wrong += kind_between(m, north, (R - 1) * S + j) != PAM_EDGE_SPINE;
        }
        CHECK_EQ(wrong, 0);
        /* Rib loop k holds ring k: its vertices share one node, the node's
         * position is the ring's centre on the z axis. */
        uint32_t vertex_node[17];
        double nodes[3 * 5];
        uint8_t kinds[5];
        CHECK_OK(pam_skeleton_get_vertex_nodes(vertex_node, 17, &n, m));
        CHECK_OK(pam_skeleton_get_nodes(nodes, kinds, 5, &n, m));
        for (uint32_t k = 0; k < R; ++k) {
            const uint32_t node = vertex_node[k * S];
            for (uint32_t j = 1; j < S; ++j) CHECK_EQ(vertex_node[k * S + j], node);
            if (node < 5) {
                CHECK_NEAR(nodes[3 * node], 0.0, 1e-12);
                CHECK_NEAR(nodes[3 * node + 1], 0.0, 1e-12);
                CHECK_NEAR(nodes[3 * node + 2], p.positions[3 * (k * S) + 2], 1e-12);
                CHECK_EQ(kinds[node], PAM_NODE_LOOP);
            }
        }
        CHECK_EQ(vertex_node[south], R);
        CHECK_EQ(vertex_node[north], R + 1);
    }
    pam_mesh_destroy(m);

    /* A seed consistent with the mesh is accepted. */
    pam_label_options o;
    label_seed(&o, 0, 1, PAM_EDGE_RIB);
    m = NULL;
    if (CHECK_OK(poly_create(&m, &v, &p, &o))) CHECK_EQ(kind_between(m, 0, 1), PAM_EDGE_RIB);
    pam_mesh_destroy(m);
    /* ... in either vertex order. */
    label_seed(&o, S, 0, PAM_EDGE_SPINE);
    m = NULL;
    if (CHECK_OK(poly_create(&m, &v, &p, &o))) CHECK_EQ(kind_between(m, 0, S), PAM_EDGE_SPINE);
    pam_mesh_destroy(m);

    /* Seeds that cannot hold are refused, whatever the status. */
    pam_mesh* out = MESH_SENTINEL;
    label_seed(&o, 0, 1, PAM_EDGE_SPINE); /* a rib forced by the triangles */
    CHECK_FAILS(poly_create(&out, &v, &p, &o));
    label_seed(&o, 0, 2, PAM_EDGE_RIB); /* not an edge */
    CHECK_FAILS(poly_create(&out, &v, &p, &o));
    label_seed(&o, 0, (int64_t)p.vertex_count + 10, PAM_EDGE_RIB); /* not a vertex */
    CHECK_FAILS(poly_create(&out, &v, &p, &o));
    label_seed(&o, 0, -1, PAM_EDGE_RIB); /* half a seed */
    CHECK_FAILS(poly_create(&out, &v, &p, &o));
    label_seed(&o, 0, 1, (pam_edge_kind)7); /* bad enum */
    CHECK_STATUS(poly_create(&out, &v, &p, &o), PAM_ERR_INVALID_ARGUMENT);
    pam_label_options_init(&o);
    o.struct_size = 0;
    CHECK_STATUS(poly_create(&out, &v, &p, &o), PAM_ERR_INVALID_ARGUMENT);
    pam_label_options_init(&o);
    o.struct_size = sizeof(size_t);
    CHECK_STATUS(poly_create(&out, &v, &p, &o), PAM_ERR_INVALID_ARGUMENT);
    CHECK(out == MESH_SENTINEL, "a failed create wrote *out");
    poly_free(&p);
}

void test_create_from_polygons_torus(void) {
    const uint32_t M = 6, N = 4;
    poly p = poly_torus(M, N, 2.0, 0.5);
    pam_violation v;
    pam_violation_init(&v);
    pam_mesh* out = MESH_SENTINEL;
    pam_label_options o;
    pam_label_options_init(&o);
    CHECK_STATUS(poly_create(&out, &v, &p, NULL), PAM_ERR_AMBIGUOUS_LABELLING);
    CHECK_STATUS(poly_create(&out, &v, &p, &o), PAM_ERR_AMBIGUOUS_LABELLING);
    CHECK(out == MESH_SENTINEL, "a failed create wrote *out");

    /* (seed a, seed b, kind) -> the number of rib loops. Edge (0, 1) lies on a
     * small circle around the tube, edge (0, N) on a circle around z. */
    const struct {
        uint32_t a, b;
        pam_edge_kind kind;
        size_t loops;
    } cases[] = {
        {0, 1, PAM_EDGE_RIB, M},   {0, 1, PAM_EDGE_SPINE, N}, {0, N, PAM_EDGE_RIB, N},
        {0, N, PAM_EDGE_SPINE, M}, {N + 1, N, PAM_EDGE_RIB, M},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        label_seed(&o, cases[i].a, cases[i].b, cases[i].kind);
        pam_mesh* m = NULL;
        if (!CHECK_OK(poly_create(&m, &v, &p, &o))) continue;
        check_same_as_input(m, &p);
        check_pam_structure(m, "torus from polygons", 0);
        const pam_counts c = get_counts(m);
        CHECK_EQ(c.rib_loops, cases[i].loops);
        CHECK_EQ(c.skeleton_nodes, cases[i].loops);
        CHECK_EQ(c.skeleton_arcs, cases[i].loops);
        CHECK_EQ(c.coregions, cases[i].loops == M ? N : M);
        CHECK_EQ(c.poles, 0);
        CHECK_EQ(kind_between(m, cases[i].a, cases[i].b), cases[i].kind);
        /* A cycle: every node has degree 2. */
        size_t nodes = 0;
        uint32_t* degree = skeleton_degrees(m, &nodes);
        CHECK_EQ(nodes, cases[i].loops);
        for (size_t k = 0; k < nodes; ++k) CHECK_EQ(degree[k], 2);
        free(degree);
        pam_mesh_destroy(m);
    }
    poly_free(&p);
}

void test_create_from_polygons_octahedron(void) {
    poly p = poly_octahedron(1.0);
    pam_violation v;
    pam_violation_init(&v);
    pam_mesh* out = MESH_SENTINEL;
    pam_label_options o;
    CHECK_STATUS(poly_create(&out, &v, &p, NULL), PAM_ERR_AMBIGUOUS_LABELLING);
    /* A spine on (+x, +y) leaves two labellings (poles on x or on y). */
    label_seed(&o, 0, 2, PAM_EDGE_SPINE);
    CHECK_STATUS(poly_create(&out, &v, &p, &o), PAM_ERR_AMBIGUOUS_LABELLING);
    CHECK(out == MESH_SENTINEL, "a failed create wrote *out");

    /* A rib on an equator edge puts the poles on the other axis. */
    const struct {
        uint32_t a, b, pole0, pole1;
    } cases[] = {{0, 2, 4, 5}, {2, 1, 4, 5}, {0, 4, 2, 3}, {4, 2, 0, 1}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        label_seed(&o, cases[i].a, cases[i].b, PAM_EDGE_RIB);
        pam_mesh* m = NULL;
        if (!CHECK_OK(poly_create(&m, &v, &p, &o))) continue;
        check_same_as_input(m, &p);
        check_pam_structure(m, "octahedron from polygons", 2);
        uint32_t poles[2] = {0, 0};
        size_t n = 0;
        CHECK_OK(pam_mesh_get_poles(poles, 2, &n, m));
        CHECK(n == 2 && poles[0] == cases[i].pole0 && poles[1] == cases[i].pole1,
              "seed (%u,%u): poles %u %u, expected %u %u", cases[i].a, cases[i].b, poles[0], poles[1],
              cases[i].pole0, cases[i].pole1);
        const pam_counts c = get_counts(m);
        CHECK_EQ(c.rib_edges, 4);
        CHECK_EQ(c.rib_loops, 1);
        pam_mesh_destroy(m);
    }
    poly_free(&p);
}

/* Expects create_from_polygons to fail with `status` and `rule`
 * (PAM_RULE_NONE: any rule); the violation is filled and *out untouched. */
static void expect_rejected(const poly* p, pam_status status, pam_rule rule, const char* what) {
    pam_violation v;
    pam_violation_init(&v);
    pam_mesh* out = MESH_SENTINEL;
    const int ok = CHECK_STATUS(poly_create(&out, &v, p, NULL), status);
    CHECK(out == MESH_SENTINEL, "%s: a failed create wrote *out", what);
    if (!ok) return;
    if (rule == PAM_RULE_NONE) /* any rule, but one must be named */
        CHECK(v.rule != PAM_RULE_NONE, "%s: rejected without a rule (\"%s\")", what, v.message);
    else
        CHECK(v.rule == rule, "%s: violation rule %s, expected %s (\"%s\")", what, pam_rule_name(v.rule),
              pam_rule_name(rule), v.message);
    CHECK(v.message[0] != '\0', "%s: empty violation message", what);
    CHECK(memchr(v.message, '\0', sizeof v.message) != NULL, "%s: message not NUL-terminated", what);
    /* A NULL violation is allowed and gives the same status. */
    CHECK_STATUS(poly_create(&out, NULL, p, NULL), status);
}

void test_create_from_polygons_errors(void) {
    poly cap = poly_capsule(3, 5, 1.0, 4.0);
    pam_violation v;
    pam_mesh* out = MESH_SENTINEL;

    /* The cube's quads cannot alternate around its valence-3 vertices. */
    poly cube = poly_cube();
    expect_rejected(&cube, PAM_ERR_NOT_PAM, PAM_RULE_NONE, "cube");
    poly_free(&cube);

    /* An open capsule (one triangle, then one quad removed). */
    poly open = poly_without_face(&cap, 0);
    expect_rejected(&open, PAM_ERR_INVALID_MESH, PAM_RULE_OPEN_BOUNDARY, "capsule without a triangle");
    poly_free(&open);
    open = poly_without_face(&cap, 7);
    expect_rejected(&open, PAM_ERR_INVALID_MESH, PAM_RULE_OPEN_BOUNDARY, "capsule without a quad");
    poly_free(&open);

    /* A pentagon, named by its face id. */
    poly pyramid = poly_pentagonal_pyramid();
    expect_rejected(&pyramid, PAM_ERR_INVALID_MESH, PAM_RULE_FACE_DEGREE, "pentagonal pyramid");
    pam_violation_init(&v);
    if (poly_create(&out, &v, &pyramid, NULL) == PAM_ERR_INVALID_MESH) {
        CHECK_EQ(v.element, PAM_ELEMENT_FACE);
        CHECK_EQ(v.ids[0], 0);
    }
    poly_free(&pyramid);

    /* An index past the vertices, named by its face id. */
    poly bad_index = poly_copy(&cap);
    bad_index.indices[poly_face_offset(&bad_index, 6) + 1] = (uint32_t)bad_index.vertex_count + 3;
    expect_rejected(&bad_index, PAM_ERR_INVALID_MESH, PAM_RULE_DEGENERATE_FACE, "index >= vertex_count");
    pam_violation_init(&v);
    if (poly_create(&out, &v, &bad_index, NULL) == PAM_ERR_INVALID_MESH) {
        CHECK_EQ(v.element, PAM_ELEMENT_FACE);
        CHECK_EQ(v.ids[0], 6);
    }
    poly_free(&bad_index);

    /* A face repeating a vertex. */
    poly repeat = poly_copy(&cap);
    const size_t at = poly_face_offset(&repeat, 8);
    repeat.indices[at + 1] = repeat.indices[at];
    expect_rejected(&repeat, PAM_ERR_INVALID_MESH, PAM_RULE_DEGENERATE_FACE, "repeated vertex");
    poly_free(&repeat);

    /* One quad turned inside out. */
    poly flipped = poly_copy(&cap);
    const size_t q = poly_face_offset(&flipped, 9);
    const uint32_t t = flipped.indices[q + 1];
    flipped.indices[q + 1] = flipped.indices[q + 3];
    flipped.indices[q + 3] = t;
    expect_rejected(&flipped, PAM_ERR_INVALID_MESH, PAM_RULE_NON_MANIFOLD_EDGE, "flipped quad");
    poly_free(&flipped);

    /* Two octahedra sharing a vertex. */
    poly bowtie = poly_bowtie();
    expect_rejected(&bowtie, PAM_ERR_INVALID_MESH, PAM_RULE_NON_MANIFOLD_VERTEX, "two octahedra at a vertex");
    poly_free(&bowtie);

    /* A vertex no face uses. */
    poly extra = poly_copy(&cap);
    extra.vertex_count += 1;
    double* grown = (double*)realloc(extra.positions, 3 * extra.vertex_count * sizeof(double));
    if (grown) {
        extra.positions = grown;
        extra.positions[3 * extra.vertex_count - 3] = 5;
        extra.positions[3 * extra.vertex_count - 2] = 5;
        extra.positions[3 * extra.vertex_count - 1] = 5;
        expect_rejected(&extra, PAM_ERR_INVALID_MESH, PAM_RULE_ISOLATED_VERTEX, "isolated vertex");
        pam_violation_init(&v);
        if (poly_create(&out, &v, &extra, NULL) == PAM_ERR_INVALID_MESH) {
            CHECK_EQ(v.element, PAM_ELEMENT_VERTEX);
            CHECK_EQ(v.ids[0], extra.vertex_count - 1);
        }
    } else {
        extra.vertex_count -= 1;
    }
    poly_free(&extra);

    /* No faces at all (a mesh-level or PAM-level failure, named EMPTY). */
    {
        const double one[3] = {0, 0, 0};
        const uint32_t none[1] = {0};
        pam_violation_init(&v);
        const pam_status s = pam_mesh_create_from_polygons(&out, &v, one, 0, none, 0, none, 0, NULL);
        CHECK(s == PAM_ERR_INVALID_MESH || s == PAM_ERR_NOT_PAM, "empty mesh: %s", pam_status_name(s));
        if (s == PAM_ERR_INVALID_MESH || s == PAM_ERR_NOT_PAM)
            CHECK(v.rule == PAM_RULE_EMPTY, "empty mesh: rule %s", pam_rule_name(v.rule));
    }

    /* Array sizes that disagree: invalid arguments, not meshes. */
    pam_violation_init(&v);
    CHECK_STATUS(pam_mesh_create_from_polygons(&out, &v, cap.positions, cap.vertex_count, cap.sizes,
                                               cap.face_count, cap.indices, cap.index_count - 1, NULL),
                 PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_create_from_polygons(&out, &v, cap.positions, cap.vertex_count, cap.sizes,
                                               cap.face_count - 1, cap.indices, cap.index_count, NULL),
                 PAM_ERR_INVALID_ARGUMENT);

    /* Non-finite coordinates. */
    const double bad_values[3] = {NAN, INFINITY, -INFINITY};
    for (int i = 0; i < 3; ++i) {
        poly nan = poly_copy(&cap);
        nan.positions[3 * 4 + i] = bad_values[i];
        pam_violation_init(&v);
        CHECK_STATUS(poly_create(&out, &v, &nan, NULL), PAM_ERR_NON_FINITE);
        poly_free(&nan);
    }
    CHECK(out == MESH_SENTINEL, "a failed create wrote *out");

    /* The original arrays still make a mesh: nothing above was sticky. */
    pam_mesh* m = NULL;
    if (CHECK_OK(poly_create(&m, NULL, &cap, NULL))) check_pam_structure(m, "capsule after errors", 2);
    pam_mesh_destroy(m);
    poly_free(&cap);
}

void test_clone(void) {
    pam_torus_options o;
    pam_torus_options_init(&o);
    o.major_segments = 5;
    o.minor_segments = 3;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_torus(&m, &o))) return;
    const double shift[16] = {1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    CHECK_OK(pam_mesh_transform(m, shift));
    mesh_state original;
    state_capture(&original, m);
    pam_mesh* copy = NULL;
    if (CHECK_OK(pam_mesh_clone(&copy, m))) {
        CHECK(state_matches(&original, copy), "the clone differs from the original");
        check_pam_structure(copy, "clone", 0);
        const pam_counts a = get_counts(m), b = get_counts(copy);
        CHECK(memcmp(&a, &b, sizeof a) == 0, "clone counts differ");
        /* The clone's journal is empty; the original's is not. */
        pam_journal_info info;
        memset(&info, 0, sizeof info);
        info.struct_size = sizeof info;
        CHECK_OK(pam_journal_get_info(&info, copy));
        CHECK_EQ(info.undo_steps, 0);
        CHECK_EQ(info.redo_steps, 0);
        CHECK_STATUS(pam_journal_undo(copy), PAM_ERR_NOTHING_TO_UNDO);
        CHECK_OK(pam_journal_get_info(&info, m));
        CHECK_EQ(info.undo_steps, 1);
        /* Independent: editing the clone leaves the original alone. */
        const double p[3] = {9, 9, 9};
        const uint32_t id = 0;
        CHECK_OK(pam_mesh_set_positions(copy, &id, 1, p));
        CHECK(state_matches(&original, m), "editing the clone changed the original");
        pam_mesh_destroy(copy);
        CHECK(state_matches(&original, m), "destroying the clone changed the original");
    }
    state_free(&original);
    pam_mesh_destroy(m);
}
