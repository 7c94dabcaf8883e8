/*
 * tests/c — the query-then-fill contract of every array getter (NULL buffer
 * queries, short buffers write nothing, long buffers are written only up to
 * the count), edges and find_edge, and validation.
 */
#include "check.h"

#include <stdlib.h>
#include <string.h>

/* The single-buffer getters, through one signature. `per` is the number of
 * values per counted element, `bytes` the size of one value. */
typedef pam_status (*getter_fn)(void* out, size_t capacity, size_t* count, const pam_mesh* mesh);

static pam_status get_positions(void* o, size_t c, size_t* n, const pam_mesh* m) {
    return pam_mesh_get_positions((double*)o, c, n, m);
}
static pam_status get_poles(void* o, size_t c, size_t* n, const pam_mesh* m) {
    return pam_mesh_get_poles((uint32_t*)o, c, n, m);
}
static pam_status get_face_regions(void* o, size_t c, size_t* n, const pam_mesh* m) {
    return pam_mesh_get_face_regions((uint32_t*)o, c, n, m);
}
static pam_status get_region_kinds(void* o, size_t c, size_t* n, const pam_mesh* m) {
    return pam_mesh_get_region_kinds((uint8_t*)o, c, n, m);
}
static pam_status get_face_coregions(void* o, size_t c, size_t* n, const pam_mesh* m) {
    return pam_mesh_get_face_coregions((uint32_t*)o, c, n, m);
}
static pam_status get_edge_rib_loops(void* o, size_t c, size_t* n, const pam_mesh* m) {
    return pam_mesh_get_edge_rib_loops((int32_t*)o, c, n, m);
}
static pam_status get_arcs(void* o, size_t c, size_t* n, const pam_mesh* m) {
    return pam_skeleton_get_arcs((uint32_t*)o, c, n, m);
}
static pam_status get_vertex_nodes(void* o, size_t c, size_t* n, const pam_mesh* m) {
    return pam_skeleton_get_vertex_nodes((uint32_t*)o, c, n, m);
}

typedef struct getter {
    const char* name;
    getter_fn fn;
    size_t per, bytes;
} getter;

static void check_getter(const getter* g, const pam_mesh* m, size_t expected) {
    size_t n = 777;
    if (!CHECK_OK(g->fn(NULL, 0, &n, m))) return;
    CHECK(n == expected, "%s: query count %zu, expected %zu", g->name, n, expected);
    const size_t elem = g->per * g->bytes, extra = 3;
    unsigned char* buf = (unsigned char*)malloc((expected + extra) * elem + 1);
    unsigned char* again = (unsigned char*)malloc((expected + extra) * elem + 1);
    if (expected > 0) {
        /* One short, then nothing: BUFFER_TOO_SMALL, the buffer untouched, the count reported. */
        const size_t shorts[2] = {expected - 1, 0};
        for (int i = 0; i < 2; ++i) {
            fill_sentinel(buf, (expected + extra) * elem);
            n = 777;
            CHECK_STATUS(g->fn(buf, shorts[i], &n, m), PAM_ERR_BUFFER_TOO_SMALL);
            CHECK(is_sentinel(buf, (expected + extra) * elem), "%s: a too-small buffer (capacity %zu) was written",
                  g->name, shorts[i]);
            CHECK(n == expected, "%s: BUFFER_TOO_SMALL reported count %zu, expected %zu", g->name, n, expected);
        }
    }
    /* Exact capacity: filled. */
    fill_sentinel(buf, (expected + extra) * elem);
    n = 777;
    CHECK_OK(g->fn(buf, expected, &n, m));
    CHECK(n == expected, "%s: count %zu, expected %zu", g->name, n, expected);
    CHECK(is_sentinel(buf + expected * elem, extra * elem), "%s: wrote past the count", g->name);
    /* Larger capacity: the same values, nothing past the count. */
    fill_sentinel(again, (expected + extra) * elem);
    CHECK_OK(g->fn(again, expected + extra, &n, m));
    CHECK(n == expected, "%s: count %zu with a larger buffer", g->name, n);
    CHECK(memcmp(buf, again, expected * elem) == 0, "%s: results differ between calls", g->name);
    CHECK(is_sentinel(again + expected * elem, extra * elem), "%s: wrote past the count", g->name);
    free(buf);
    free(again);
}

void test_getter_buffers(void) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = 3;
    o.spines = 6;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &o))) return;
    const pam_counts c = get_counts(m);
    const getter getters[] = {
        {"pam_mesh_get_positions", get_positions, 3, sizeof(double)},
        {"pam_mesh_get_poles", get_poles, 1, sizeof(uint32_t)},
        {"pam_mesh_get_face_regions", get_face_regions, 1, sizeof(uint32_t)},
        {"pam_mesh_get_region_kinds", get_region_kinds, 1, sizeof(uint8_t)},
        {"pam_mesh_get_face_coregions", get_face_coregions, 1, sizeof(uint32_t)},
        {"pam_mesh_get_edge_rib_loops", get_edge_rib_loops, 1, sizeof(int32_t)},
        {"pam_skeleton_get_arcs", get_arcs, 2, sizeof(uint32_t)},
        {"pam_skeleton_get_vertex_nodes", get_vertex_nodes, 1, sizeof(uint32_t)},
    };
    const size_t expected[] = {c.vertices, c.poles, c.faces, c.regions,
                               c.faces,    c.edges, c.skeleton_arcs, c.vertices};
    CHECK_EQ(c.vertices, 3 * 6 + 2);
    for (size_t i = 0; i < sizeof getters / sizeof getters[0]; ++i) check_getter(&getters[i], m, expected[i]);

    /* Counts: struct_size must be set (0 is below every released size). */
    pam_counts zero, sized;
    memset(&zero, 0, sizeof zero);
    memset(&sized, 0, sizeof sized);
    sized.struct_size = sizeof sized;
    CHECK_STATUS(pam_mesh_get_counts(&zero, m), PAM_ERR_INVALID_ARGUMENT);
    CHECK_EQ(zero.vertices, 0);
    CHECK_OK(pam_mesh_get_counts(&sized, m));
    CHECK_EQ(sized.skeleton_arcs, 4);
    pam_mesh_destroy(m);
}

void test_faces_edges_nodes_buffers(void) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = 2;
    o.spines = 4;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &o))) return;
    const pam_counts c = get_counts(m);
    const size_t F = c.faces, I = 3 * c.triangles + 4 * c.quads, E = c.edges, N = c.skeleton_nodes;

    /* Faces: two buffers with their own capacities. */
    size_t nf = 0, ni = 0;
    CHECK_OK(pam_mesh_get_faces(NULL, 0, NULL, 0, &nf, &ni, m));
    CHECK_EQ(nf, F);
    CHECK_EQ(ni, I);
    uint32_t sizes[64], indices[256], sizes2[64], indices2[256];
    fill_sentinel(sizes, sizeof sizes);
    fill_sentinel(indices, sizeof indices);
    CHECK_STATUS(pam_mesh_get_faces(sizes, F - 1, indices, I, &nf, &ni, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(sizes, sizeof sizes) && is_sentinel(indices, sizeof indices),
          "get_faces wrote into buffers when sizes were too small");
    CHECK_STATUS(pam_mesh_get_faces(sizes, F, indices, I - 1, &nf, &ni, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(sizes, sizeof sizes) && is_sentinel(indices, sizeof indices),
          "get_faces wrote into buffers when indices were too small");
    CHECK(nf == F && ni == I, "BUFFER_TOO_SMALL counts %zu %zu", nf, ni);
    CHECK_OK(pam_mesh_get_faces(sizes, F, indices, I, &nf, &ni, m));
    CHECK(is_sentinel(sizes + F, sizeof sizes - F * sizeof *sizes), "get_faces wrote past the sizes");
    CHECK(is_sentinel(indices + I, sizeof indices - I * sizeof *indices), "get_faces wrote past the indices");
    size_t sum = 0;
    for (size_t f = 0; f < F; ++f) sum += sizes[f];
    CHECK_EQ(sum, I);
    /* Either buffer alone. */
    fill_sentinel(sizes2, sizeof sizes2);
    CHECK_OK(pam_mesh_get_faces(sizes2, F, NULL, 0, &nf, &ni, m));
    CHECK(memcmp(sizes, sizes2, F * sizeof *sizes) == 0, "get_faces(sizes only) differs");
    fill_sentinel(indices2, sizeof indices2);
    CHECK_OK(pam_mesh_get_faces(NULL, 0, indices2, I, &nf, &ni, m));
    CHECK(memcmp(indices, indices2, I * sizeof *indices) == 0, "get_faces(indices only) differs");
    for (size_t i = 0; i < I; ++i) CHECK(indices[i] < c.vertices, "face index %u out of range", indices[i]);

    /* Edges: one capacity (in edges) for both buffers. */
    size_t ne = 0;
    CHECK_OK(pam_mesh_get_edges(NULL, NULL, 0, &ne, m));
    CHECK_EQ(ne, E);
    uint32_t ev[128], ev2[128];
    uint8_t ek[64], ek2[64];
    fill_sentinel(ev, sizeof ev);
    fill_sentinel(ek, sizeof ek);
    CHECK_STATUS(pam_mesh_get_edges(ev, ek, E - 1, &ne, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(ev, sizeof ev) && is_sentinel(ek, sizeof ek), "get_edges wrote into short buffers");
    CHECK_EQ(ne, E);
    CHECK_OK(pam_mesh_get_edges(ev, ek, E, &ne, m));
    CHECK(is_sentinel(ev + 2 * E, sizeof ev - 2 * E * sizeof *ev) && is_sentinel(ek + E, sizeof ek - E),
          "get_edges wrote past the count");
    fill_sentinel(ev2, sizeof ev2);
    fill_sentinel(ek2, sizeof ek2);
    CHECK_OK(pam_mesh_get_edges(ev2, NULL, E, &ne, m));
    CHECK_OK(pam_mesh_get_edges(NULL, ek2, E, &ne, m));
    CHECK(memcmp(ev, ev2, 2 * E * sizeof *ev) == 0 && memcmp(ek, ek2, E) == 0,
          "get_edges with one buffer differs");
    for (size_t e = 0; e < E; ++e) {
        CHECK(ek[e] == PAM_EDGE_RIB || ek[e] == PAM_EDGE_SPINE, "edge %zu kind %u", e, ek[e]);
        CHECK(ev[2 * e] < c.vertices && ev[2 * e + 1] < c.vertices && ev[2 * e] != ev[2 * e + 1],
              "edge %zu vertices %u %u", e, ev[2 * e], ev[2 * e + 1]);
    }

    /* Skeleton nodes: one capacity (in nodes) for positions and kinds. */
    size_t nn = 0;
    CHECK_OK(pam_skeleton_get_nodes(NULL, NULL, 0, &nn, m));
    CHECK_EQ(nn, N);
    double np[32], np2[32];
    uint8_t nk[16], nk2[16];
    fill_sentinel(np, sizeof np);
    fill_sentinel(nk, sizeof nk);
    CHECK_STATUS(pam_skeleton_get_nodes(np, nk, N - 1, &nn, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(np, sizeof np) && is_sentinel(nk, sizeof nk), "get_nodes wrote into short buffers");
    CHECK_EQ(nn, N);
    CHECK_OK(pam_skeleton_get_nodes(np, nk, N, &nn, m));
    CHECK(is_sentinel(np + 3 * N, sizeof np - 3 * N * sizeof *np) && is_sentinel(nk + N, sizeof nk - N),
          "get_nodes wrote past the count");
    fill_sentinel(np2, sizeof np2);
    fill_sentinel(nk2, sizeof nk2);
    CHECK_OK(pam_skeleton_get_nodes(np2, NULL, N, &nn, m));
    CHECK_OK(pam_skeleton_get_nodes(NULL, nk2, N, &nn, m));
    CHECK(memcmp(np, np2, 3 * N * sizeof *np) == 0 && memcmp(nk, nk2, N) == 0,
          "get_nodes with one buffer differs");
    pam_mesh_destroy(m);
}

void test_edges_and_find_edge(void) {
    pam_junction_options o;
    pam_junction_options_init(&o);
    o.arc_vertices = 2;
    o.loops_per_branch = 2;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_junction(&m, &o))) return;
    mesh_state s;
    if (!state_capture(&s, m)) {
        pam_mesh_destroy(m);
        return;
    }
    const uint32_t V = (uint32_t)s.vertex_count, E = (uint32_t)s.edge_count;
    size_t find_failures = 0, kind_failures = 0;
    uint8_t* adjacent = (uint8_t*)calloc((size_t)V * V, 1);
    for (uint32_t e = 0; e < E; ++e) {
        const uint32_t a = s.edge_vertices[2 * e], b = s.edge_vertices[2 * e + 1];
        uint32_t got = UINT32_MAX, got_reverse = UINT32_MAX;
        find_failures += pam_mesh_find_edge(&got, m, a, b) != PAM_OK || got != e;
        find_failures += pam_mesh_find_edge(&got_reverse, m, b, a) != PAM_OK || got_reverse != e;
        pam_edge_kind k = (pam_edge_kind)99;
        kind_failures += pam_mesh_get_edge_kind(&k, m, e) != PAM_OK || (int)k != s.edge_kinds[e];
        adjacent[(size_t)a * V + b] = adjacent[(size_t)b * V + a] = 1;
    }
    CHECK_EQ(find_failures, 0);
    CHECK_EQ(kind_failures, 0);
    /* Every edge listed once. */
    size_t pairs = 0;
    for (size_t i = 0; i < (size_t)V * V; ++i) pairs += adjacent[i];
    CHECK_EQ(pairs, 2 * (size_t)E);

    /* Bad ids and non-adjacent pairs. */
    pam_edge_kind k = PAM_EDGE_SPINE;
    uint32_t out = 4242;
    CHECK_STATUS(pam_mesh_get_edge_kind(&k, m, E), PAM_ERR_OUT_OF_RANGE);
    CHECK_STATUS(pam_mesh_get_edge_kind(&k, m, UINT32_MAX), PAM_ERR_OUT_OF_RANGE);
    CHECK_EQ(k, PAM_EDGE_SPINE);
    CHECK_STATUS(pam_mesh_find_edge(&out, m, 0, V), PAM_ERR_OUT_OF_RANGE);
    CHECK_STATUS(pam_mesh_find_edge(&out, m, V + 7, 0), PAM_ERR_OUT_OF_RANGE);
    CHECK_STATUS(pam_mesh_find_edge(&out, m, 0, 0), PAM_ERR_OUT_OF_RANGE);
    uint32_t far = V;
    for (uint32_t b = 1; b < V && far == V; ++b)
        if (!adjacent[b]) far = b; /* row 0: not adjacent to vertex 0 */
    if (CHECK(far < V, "vertex 0 is adjacent to every vertex"))
        CHECK_STATUS(pam_mesh_find_edge(&out, m, 0, far), PAM_ERR_OUT_OF_RANGE);
    CHECK_EQ(out, 4242);
    free(adjacent);
    state_free(&s);
    pam_mesh_destroy(m);
}

void test_validate(void) {
    pam_mesh* meshes[4] = {NULL, NULL, NULL, NULL};
    pam_capsule_options co;
    pam_capsule_options_init(&co);
    pam_torus_options to;
    pam_torus_options_init(&to);
    pam_junction_options jo;
    pam_junction_options_init(&jo);
    CHECK_OK(pam_mesh_create_capsule(&meshes[0], &co));
    CHECK_OK(pam_mesh_create_torus(&meshes[1], &to));
    CHECK_OK(pam_mesh_create_octahedron(&meshes[2], 1.0, 1));
    CHECK_OK(pam_mesh_create_junction(&meshes[3], &jo));
    for (int i = 0; i < 4; ++i) {
        if (!meshes[i]) continue;
        pam_violation v;
        pam_violation_init(&v);
        pam_validate_options vo;
        pam_validate_options_init(&vo);
        CHECK_OK(pam_mesh_validate(&v, meshes[i], NULL));
        CHECK_OK(pam_mesh_validate(NULL, meshes[i], NULL));
        CHECK_OK(pam_mesh_validate(&v, meshes[i], &vo));
        vo.check_positions = 0;
        CHECK_OK(pam_mesh_validate(&v, meshes[i], &vo));
        pam_validate_options_init(&vo);
        vo.struct_size = 0;
        CHECK_STATUS(pam_mesh_validate(&v, meshes[i], &vo), PAM_ERR_INVALID_ARGUMENT);
        vo.struct_size = sizeof(size_t);
        CHECK_STATUS(pam_mesh_validate(&v, meshes[i], &vo), PAM_ERR_INVALID_ARGUMENT);
        pam_mesh_destroy(meshes[i]);
    }
}
