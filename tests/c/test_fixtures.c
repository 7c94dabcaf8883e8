/*
 * tests/c — the procedural fixtures of Figure 4: capsule, torus,
 * octahedron and junction, their counts, skeletons and option checks.
 */
#include "check.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The counts of a capsule with R rib loops of S vertices (Figure 4b). */
static void check_capsule_counts(const pam_mesh* m, size_t R, size_t S) {
    const pam_counts c = get_counts(m);
    CHECK_EQ(c.vertices, R * S + 2);
    CHECK_EQ(c.faces, 2 * S + (R - 1) * S);
    CHECK_EQ(c.triangles, 2 * S);
    CHECK_EQ(c.quads, (R - 1) * S);
    CHECK_EQ(c.edges, R * S + (R + 1) * S);
    CHECK_EQ(c.rib_edges, R * S);
    CHECK_EQ(c.spine_edges, (R + 1) * S);
    CHECK_EQ(c.poles, 2);
    CHECK_EQ(c.regions, R + 1);
    CHECK_EQ(c.polar_regions, 2);
    CHECK_EQ(c.annular_regions, R - 1);
    CHECK_EQ(c.rib_loops, R);
    CHECK_EQ(c.skeleton_nodes, R + 2);
    CHECK_EQ(c.skeleton_arcs, R + 1);
    CHECK_EQ(c.coregions, S);
}

void test_capsule_fixture(void) {
    static const uint32_t shapes[][2] = {{1, 3}, {2, 3}, {4, 8}, {5, 7}, {9, 16}};
    for (size_t i = 0; i < sizeof shapes / sizeof shapes[0]; ++i) {
        pam_capsule_options o;
        pam_capsule_options_init(&o);
        o.rib_loops = shapes[i][0];
        o.spines = shapes[i][1];
        o.radius = 0.75;
        o.length = 5.0;
        pam_mesh* m = NULL;
        if (!CHECK_OK(pam_mesh_create_capsule(&m, &o))) continue;
        check_capsule_counts(m, o.rib_loops, o.spines);
        check_pam_structure(m, "capsule", 2);

        /* The skeleton is a path: pole, R loops, pole. */
        size_t nodes = 0;
        uint32_t* degree = skeleton_degrees(m, &nodes);
        size_t ends = 0, middles = 0;
        for (size_t k = 0; k < nodes; ++k) {
            ends += degree[k] == 1;
            middles += degree[k] == 2;
        }
        CHECK(ends == 2 && middles == o.rib_loops, "capsule skeleton: %zu ends, %zu middles", ends, middles);
        free(degree);

        /* The poles lie on the z axis, `length` apart. */
        uint32_t poles[2];
        size_t n = 0;
        double* pos = (double*)calloc(3 * ((size_t)o.rib_loops * o.spines + 2), sizeof(double));
        CHECK_OK(pam_mesh_get_poles(poles, 2, &n, m));
        CHECK_OK(pam_mesh_get_positions(pos, (size_t)o.rib_loops * o.spines + 2, &n, m));
        if (n == (size_t)o.rib_loops * o.spines + 2) {
            for (int p = 0; p < 2; ++p) {
                CHECK_NEAR(pos[3 * poles[p]], 0.0, 1e-12);
                CHECK_NEAR(pos[3 * poles[p] + 1], 0.0, 1e-12);
            }
            CHECK_NEAR(fabs(pos[3 * poles[0] + 2] - pos[3 * poles[1] + 2]), o.length, 1e-12);
        }
        free(pos);
        pam_mesh_destroy(m);
    }
    /* Defaults: 4 loops of 8. */
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    pam_mesh* m = NULL;
    if (CHECK_OK(pam_mesh_create_capsule(&m, &o))) check_capsule_counts(m, 4, 8);
    pam_mesh_destroy(m);
}

void test_capsule_bad_options(void) {
    const pam_status bad = PAM_ERR_INVALID_ARGUMENT;
    pam_mesh* out = MESH_SENTINEL;
    pam_capsule_options o;

    pam_capsule_options_init(&o);
    o.spines = 2;
    CHECK_STATUS(pam_mesh_create_capsule(&out, &o), bad);
    pam_capsule_options_init(&o);
    o.rib_loops = 0;
    CHECK_STATUS(pam_mesh_create_capsule(&out, &o), bad);
    pam_capsule_options_init(&o);
    o.radius = 0;
    CHECK_STATUS(pam_mesh_create_capsule(&out, &o), bad);
    pam_capsule_options_init(&o);
    o.radius = -1;
    CHECK_STATUS(pam_mesh_create_capsule(&out, &o), bad);
    pam_capsule_options_init(&o);
    o.length = 0;
    CHECK_STATUS(pam_mesh_create_capsule(&out, &o), bad);
    pam_capsule_options_init(&o);
    o.struct_size = 0;
    CHECK_STATUS(pam_mesh_create_capsule(&out, &o), bad);
    pam_capsule_options_init(&o);
    o.struct_size = sizeof(size_t); /* only the size field: older than any release */
    CHECK_STATUS(pam_mesh_create_capsule(&out, &o), bad);

    pam_torus_options t;
    pam_torus_options_init(&t);
    t.major_segments = 2;
    CHECK_STATUS(pam_mesh_create_torus(&out, &t), bad);
    pam_torus_options_init(&t);
    t.minor_segments = 2;
    CHECK_STATUS(pam_mesh_create_torus(&out, &t), bad);
    pam_torus_options_init(&t);
    t.minor_radius = t.major_radius;
    CHECK_STATUS(pam_mesh_create_torus(&out, &t), bad);
    pam_torus_options_init(&t);
    t.minor_radius = 0;
    CHECK_STATUS(pam_mesh_create_torus(&out, &t), bad);
    pam_torus_options_init(&t);
    t.struct_size = 0;
    CHECK_STATUS(pam_mesh_create_torus(&out, &t), bad);
    pam_torus_options_init(&t);
    t.struct_size = sizeof(size_t);
    CHECK_STATUS(pam_mesh_create_torus(&out, &t), bad);

    CHECK_STATUS(pam_mesh_create_octahedron(&out, 1.0, 3), bad);
    CHECK_STATUS(pam_mesh_create_octahedron(&out, 1.0, -1), bad);

    pam_junction_options j;
    pam_junction_options_init(&j);
    j.arc_vertices = 0;
    CHECK_STATUS(pam_mesh_create_junction(&out, &j), bad);
    pam_junction_options_init(&j);
    j.loops_per_branch = 0;
    CHECK_STATUS(pam_mesh_create_junction(&out, &j), bad);
    pam_junction_options_init(&j);
    j.branch_length = 0;
    CHECK_STATUS(pam_mesh_create_junction(&out, &j), bad);
    pam_junction_options_init(&j);
    j.radius = -0.5;
    CHECK_STATUS(pam_mesh_create_junction(&out, &j), bad);
    pam_junction_options_init(&j);
    j.struct_size = 0;
    CHECK_STATUS(pam_mesh_create_junction(&out, &j), bad);
    pam_junction_options_init(&j);
    j.struct_size = sizeof(size_t);
    CHECK_STATUS(pam_mesh_create_junction(&out, &j), bad);

    CHECK(out == MESH_SENTINEL, "a failed create wrote *out");
}

void test_torus_fixture(void) {
    for (int ribs_around_tube = 0; ribs_around_tube <= 1; ++ribs_around_tube) {
        pam_torus_options o;
        pam_torus_options_init(&o);
        o.major_segments = 7;
        o.minor_segments = 5;
        o.ribs_around_tube = ribs_around_tube;
        pam_mesh* m = NULL;
        if (!CHECK_OK(pam_mesh_create_torus(&m, &o))) continue;
        check_pam_structure(m, "torus", 0);
        const pam_counts c = get_counts(m);
        const size_t loops = ribs_around_tube ? 7 : 5, other = ribs_around_tube ? 5 : 7;
        CHECK_EQ(c.vertices, 35);
        CHECK_EQ(c.faces, 35);
        CHECK_EQ(c.quads, 35);
        CHECK_EQ(c.triangles, 0);
        CHECK_EQ(c.poles, 0);
        CHECK_EQ(c.rib_loops, loops);
        CHECK_EQ(c.skeleton_nodes, loops);
        CHECK_EQ(c.skeleton_arcs, loops); /* a cycle */
        CHECK_EQ(c.regions, loops);
        CHECK_EQ(c.annular_regions, loops);
        CHECK_EQ(c.coregions, other);
        size_t n = 99;
        CHECK_OK(pam_mesh_get_poles(NULL, 0, &n, m));
        CHECK_EQ(n, 0);
        uint32_t pole_buffer[1] = {7};
        CHECK_OK(pam_mesh_get_poles(pole_buffer, 0, &n, m)); /* capacity 0 is enough for 0 */
        CHECK_EQ(pole_buffer[0], 7);
        pam_mesh_destroy(m);
    }
}

void test_octahedron_fixture(void) {
    for (int axis = 0; axis < 3; ++axis) {
        pam_mesh* m = NULL;
        if (!CHECK_OK(pam_mesh_create_octahedron(&m, 1.5, axis))) continue;
        check_pam_structure(m, "octahedron", 2);
        const pam_counts c = get_counts(m);
        CHECK_EQ(c.vertices, 6);
        CHECK_EQ(c.edges, 12);
        CHECK_EQ(c.faces, 8);
        CHECK_EQ(c.triangles, 8);
        CHECK_EQ(c.poles, 2);
        CHECK_EQ(c.rib_edges, 4);
        CHECK_EQ(c.polar_regions, 2);
        CHECK_EQ(c.annular_regions, 0);
        CHECK_EQ(c.rib_loops, 1);
        CHECK_EQ(c.skeleton_nodes, 3);
        CHECK_EQ(c.skeleton_arcs, 2);
        CHECK_EQ(c.coregions, 4);
        uint32_t poles[2] = {0, 0};
        double pos[18];
        size_t n = 0;
        CHECK_OK(pam_mesh_get_poles(poles, 2, &n, m));
        CHECK_OK(pam_mesh_get_positions(pos, 6, &n, m));
        for (int p = 0; p < 2 && n == 6; ++p) {
            for (int k = 0; k < 3; ++k) {
                const double x = pos[3 * poles[p] + k];
                if (k == axis) CHECK_NEAR(fabs(x), 1.5, 1e-12);
                else CHECK_NEAR(x, 0.0, 1e-12);
            }
        }
        if (n == 6)
            CHECK_NEAR(pos[3 * poles[0] + axis] + pos[3 * poles[1] + axis], 0.0, 1e-12);
        pam_mesh_destroy(m);
    }
}

static void check_junction(uint32_t arc_vertices, uint32_t loops_per_branch) {
    pam_junction_options o;
    pam_junction_options_init(&o);
    o.arc_vertices = arc_vertices;
    o.loops_per_branch = loops_per_branch;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_junction(&m, &o))) return;
    check_pam_structure(m, "junction", 2);
    const pam_counts c = get_counts(m);
    CHECK_EQ(c.poles, 3);
    CHECK_EQ(c.polar_regions, 3);
    CHECK_EQ(c.skeleton_arcs + 1, c.skeleton_nodes); /* a tree */
    size_t nodes = 0, n = 0;
    uint32_t* degree = skeleton_degrees(m, &nodes);
    uint8_t* kinds = (uint8_t*)calloc(nodes ? nodes : 1, 1);
    CHECK_OK(pam_skeleton_get_nodes(NULL, kinds, nodes, &n, m));
    size_t junctions = 0, pole_nodes = 0, loops = 0, junction_node = nodes;
    for (size_t i = 0; i < nodes; ++i) {
        if (kinds[i] == PAM_NODE_JUNCTION) {
            ++junctions;
            junction_node = i;
            CHECK_EQ(degree[i], 3);
        } else if (kinds[i] == PAM_NODE_POLE) {
            ++pole_nodes;
            CHECK_EQ(degree[i], 1);
        } else {
            ++loops;
            CHECK_EQ(degree[i], 2);
        }
    }
    CHECK_EQ(junctions, 1);
    CHECK_EQ(pole_nodes, 3);
    CHECK_EQ(loops, 3 * (size_t)loops_per_branch);

    /* Branch loops have 2*(arc_vertices+1) vertices; the junction's theta
     * graph has three arcs of arc_vertices between two branch points. */
    uint32_t* vertex_node = (uint32_t*)calloc(c.vertices, sizeof(uint32_t));
    uint32_t* members = (uint32_t*)calloc(nodes ? nodes : 1, sizeof(uint32_t));
    CHECK_OK(pam_skeleton_get_vertex_nodes(vertex_node, c.vertices, &n, m));
    for (size_t v = 0; v < c.vertices; ++v)
        if (vertex_node[v] < nodes) ++members[vertex_node[v]];
    for (size_t i = 0; i < nodes; ++i) {
        if (kinds[i] == PAM_NODE_LOOP) CHECK_EQ(members[i], 2 * (arc_vertices + 1));
        if (kinds[i] == PAM_NODE_JUNCTION) CHECK_EQ(members[i], 3 * arc_vertices + 2);
    }
    uint32_t* edges = (uint32_t*)calloc(2 * c.edges, sizeof(uint32_t));
    uint8_t* edge_kinds = (uint8_t*)calloc(c.edges, 1);
    uint32_t* rib_valence = (uint32_t*)calloc(c.vertices, sizeof(uint32_t));
    CHECK_OK(pam_mesh_get_edges(edges, edge_kinds, c.edges, &n, m));
    for (size_t e = 0; e < c.edges; ++e) {
        if (edge_kinds[e] != PAM_EDGE_RIB) continue;
        ++rib_valence[edges[2 * e]];
        ++rib_valence[edges[2 * e + 1]];
    }
    size_t branch_points = 0;
    for (size_t v = 0; v < c.vertices; ++v)
        if (vertex_node[v] == junction_node) branch_points += rib_valence[v] == 3;
    CHECK_EQ(branch_points, 2);
    free(edges);
    free(edge_kinds);
    free(rib_valence);
    free(vertex_node);
    free(members);
    free(kinds);
    free(degree);
    pam_mesh_destroy(m);
}

void test_junction_fixture(void) {
    check_junction(3, 3); /* the defaults */
    check_junction(1, 1);
    check_junction(2, 4);
    pam_junction_options o;
    pam_junction_options_init(&o);
    pam_mesh* m = NULL;
    if (CHECK_OK(pam_mesh_create_junction(&m, &o))) {
        const pam_counts c = get_counts(m);
        CHECK_EQ(c.poles, 3);
    }
    pam_mesh_destroy(m);
}
