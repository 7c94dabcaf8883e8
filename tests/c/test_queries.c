/*
 * tests/c — the skeleton queries and the piece operations of §3.1 through
 * the C ABI: pam_skeleton_get_adjacent_loops, pam_skeleton_get_branch,
 * pam_skeleton_get_spine_chain, pam_skeleton_find_nearest_loop,
 * pam_mesh_stitch_boundaries and pam_mesh_split_component.
 *
 * The queries are checked against what the other getters say (arcs, node
 * kinds, vertex nodes, edge kinds, faces) and, on the capsule, against ids
 * known in closed form. Stitching the two loops of a closed incision with
 * the rotation that meets every vertex with its own copy must give back the
 * starting mesh; splitting the two pieces of a closed incision must give
 * two open PAMs that cap into two valid closed PAMs. Every rejected call
 * leaves mesh and journal exactly as they were, and buffers untouched.
 *
 * Capsule ids (pam_mesh_create_capsule): vertex 0 is the south pole, vertex
 * j of rib loop i (from the south) is 1 + i*spines + j, the north pole is
 * 1 + rib_loops*spines. Rib loop i is skeleton node i; the poles follow
 * (south pole node rib_loops, north pole node rib_loops + 1). The half-edge
 * (1+i*S+j) -> (1+i*S+j+1) lies on the face north of loop i, its reverse on
 * the face south of it.
 */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static pam_mesh* junction(void) {
    pam_mesh* m = NULL;
    return CHECK_OK(pam_mesh_create_junction(&m, NULL)) ? m : NULL;
}

/* A whole uint32 array from a query-then-fill getter of the (buf, cap, count, mesh) shape. */
typedef pam_status (*u32_getter)(uint32_t*, size_t, size_t*, const pam_mesh*);
static uint32_t* get_u32(u32_getter f, const pam_mesh* m, size_t* n) {
    *n = 0;
    if (!CHECK_OK(f(NULL, 0, n, m))) return (uint32_t*)test_calloc(1, sizeof(uint32_t));
    uint32_t* out = (uint32_t*)test_calloc(*n, sizeof(uint32_t));
    CHECK_OK(f(out, *n, n, m));
    return out;
}

static uint8_t* node_kinds(const pam_mesh* m, size_t* n) {
    *n = 0;
    CHECK_OK(pam_skeleton_get_nodes(NULL, NULL, 0, n, m));
    uint8_t* kinds = (uint8_t*)test_calloc(*n, 1);
    CHECK_OK(pam_skeleton_get_nodes(NULL, kinds, *n, n, m));
    return kinds;
}

static double* node_positions(const pam_mesh* m, size_t* n) {
    *n = 0;
    CHECK_OK(pam_skeleton_get_nodes(NULL, NULL, 0, n, m));
    double* p = (double*)test_calloc(3 * *n, sizeof(double));
    CHECK_OK(pam_skeleton_get_nodes(p, NULL, *n, n, m));
    return p;
}

static int strictly_ascending(const uint32_t* a, size_t n) {
    for (size_t i = 1; i < n; ++i)
        if (a[i - 1] >= a[i]) return 0;
    return 1;
}

static int contains(const uint32_t* a, size_t n, uint32_t x) {
    for (size_t i = 0; i < n; ++i)
        if (a[i] == x) return 1;
    return 0;
}

static int is_spine(const pam_mesh* m, uint32_t a, uint32_t b) {
    uint32_t e = 0;
    pam_edge_kind kind = PAM_EDGE_RIB;
    return pam_mesh_find_edge(&e, m, a, b) == PAM_OK && pam_mesh_get_edge_kind(&kind, m, e) == PAM_OK &&
           kind == PAM_EDGE_SPINE;
}

/* One branch query result. */
typedef struct branch_side {
    pam_status status;
    size_t node_count, face_count, vertex_count;
    uint32_t *nodes, *faces, *vertices;
} branch_side;

static branch_side get_branch(const pam_mesh* m, uint32_t a, uint32_t b) {
    branch_side s;
    memset(&s, 0, sizeof s);
    s.status = pam_skeleton_get_branch(NULL, 0, NULL, 0, NULL, 0, &s.node_count, &s.face_count, &s.vertex_count,
                                       m, a, b);
    if (s.status != PAM_OK) return s;
    s.nodes = (uint32_t*)test_calloc(s.node_count, sizeof(uint32_t));
    s.faces = (uint32_t*)test_calloc(s.face_count, sizeof(uint32_t));
    s.vertices = (uint32_t*)test_calloc(s.vertex_count, sizeof(uint32_t));
    size_t nn = 0, nf = 0, nv = 0;
    s.status = pam_skeleton_get_branch(s.nodes, s.node_count, s.faces, s.face_count, s.vertices, s.vertex_count,
                                       &nn, &nf, &nv, m, a, b);
    CHECK(nn == s.node_count && nf == s.face_count && nv == s.vertex_count,
          "branch %u -> %u: the fill call reports other counts", a, b);
    return s;
}

static void branch_free(branch_side* s) {
    free(s->nodes);
    free(s->faces);
    free(s->vertices);
    memset(s, 0, sizeof *s);
}

/* ---- adjacent loops ------------------------------------------------------------- */

/* The loops adjacent to `loop` as the arcs say: non-pole nodes joined by an arc. */
static void check_adjacent_against_arcs(const pam_mesh* m, const char* what) {
    const pam_counts c = get_counts(m);
    size_t nodes = 0, arcs = 0;
    uint8_t* kinds = node_kinds(m, &nodes);
    uint32_t* arc_nodes = NULL;
    CHECK_OK(pam_skeleton_get_arcs(NULL, 0, &arcs, m));
    arc_nodes = (uint32_t*)test_calloc(2 * arcs, sizeof(uint32_t));
    CHECK_OK(pam_skeleton_get_arcs(arc_nodes, arcs, &arcs, m));
    uint8_t* expect = (uint8_t*)test_calloc(c.rib_loops, 1);
    for (uint32_t l = 0; l < c.rib_loops; ++l) {
        memset(expect, 0, c.rib_loops);
        size_t expected = 0;
        for (size_t a = 0; a < arcs; ++a) {
            const uint32_t u = arc_nodes[2 * a], v = arc_nodes[2 * a + 1];
            uint32_t other = u == l ? v : v == l ? u : UINT32_MAX;
            if (other == UINT32_MAX || other >= c.rib_loops || kinds[other] == PAM_NODE_POLE) continue;
            if (!expect[other]) ++expected;
            expect[other] = 1;
        }
        size_t n = 0;
        if (!CHECK_OK(pam_skeleton_get_adjacent_loops(NULL, 0, &n, m, l))) continue;
        CHECK(n == expected, "%s: loop %u has %zu adjacent loops, the arcs say %zu", what, l, n, expected);
        uint32_t* got = (uint32_t*)test_calloc(n + 1, sizeof(uint32_t));
        fill_sentinel(got, (n + 1) * sizeof(uint32_t));
        size_t n2 = 0;
        CHECK_OK(pam_skeleton_get_adjacent_loops(got, n + 1, &n2, m, l));
        CHECK_EQ(n2, n);
        CHECK(is_sentinel(&got[n], sizeof(uint32_t)), "%s: adjacent loops wrote past the count", what);
        CHECK(strictly_ascending(got, n), "%s: adjacent loops of %u are not ascending", what, l);
        for (size_t i = 0; i < n; ++i)
            CHECK(got[i] < c.rib_loops && expect[got[i]], "%s: loop %u is not adjacent to %u by the arcs", what,
                  got[i], l);
        free(got);
    }
    free(expect);
    free(arc_nodes);
    free(kinds);
}

void test_adjacent_loops(void) {
    pam_mesh* m = capsule_mesh(4, 6);
    if (!m) return;
    /* The capsule's loops form a path with two ends: loop i touches i - 1 and i + 1. */
    size_t ends = 0;
    for (uint32_t l = 0; l < 4; ++l) {
        uint32_t adj[4];
        size_t n = 0;
        if (!CHECK_OK(pam_skeleton_get_adjacent_loops(adj, 4, &n, m, l))) continue;
        CHECK(n == 1 || n == 2, "capsule loop %u has %zu adjacent loops", l, n);
        ends += n == 1;
        size_t k = 0;
        if (l > 0) CHECK(k < n && adj[k++] == l - 1, "capsule loop %u does not touch loop %u", l, l - 1);
        if (l < 3) CHECK(k < n && adj[k++] == l + 1, "capsule loop %u does not touch loop %u", l, l + 1);
        CHECK_EQ(k, n);
    }
    CHECK_EQ(ends, 2);
    check_adjacent_against_arcs(m, "capsule 4x6");

    /* A one-loop capsule: its loop touches only poles. */
    pam_mesh* single = capsule_mesh(1, 5);
    if (single) {
        size_t n = 9;
        CHECK_OK(pam_skeleton_get_adjacent_loops(NULL, 0, &n, single, 0));
        CHECK_EQ(n, 0);
        pam_mesh_destroy(single);
    }
    pam_mesh* j = junction();
    if (j) {
        check_adjacent_against_arcs(j, "junction");
        /* The junction loop touches one loop of each branch. */
        size_t nodes = 0;
        uint8_t* kinds = node_kinds(j, &nodes);
        size_t junctions = 0;
        for (uint32_t v = 0; v < nodes; ++v) {
            if (kinds[v] != PAM_NODE_JUNCTION) continue;
            ++junctions;
            size_t n = 0;
            CHECK_OK(pam_skeleton_get_adjacent_loops(NULL, 0, &n, j, v));
            CHECK_EQ(n, 3);
        }
        CHECK_EQ(junctions, 1);
        free(kinds);
        pam_mesh_destroy(j);
    }
    pam_torus_options to;
    pam_torus_options_init(&to);
    to.major_segments = 5;
    pam_mesh* t = NULL;
    if (CHECK_OK(pam_mesh_create_torus(&t, &to))) {
        /* A cycle of five loops: each has two neighbours. */
        for (uint32_t l = 0; l < 5; ++l) {
            size_t n = 0;
            CHECK_OK(pam_skeleton_get_adjacent_loops(NULL, 0, &n, t, l));
            CHECK_EQ(n, 2);
        }
        check_adjacent_against_arcs(t, "torus 5x8");
        pam_mesh_destroy(t);
    }

    /* Errors: mesh, journal and buffers untouched. */
    mesh_state s0;
    if (state_capture(&s0, m)) {
        uint32_t buf[4];
        size_t n = 77;
        fill_sentinel(buf, sizeof buf);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_adjacent_loops(buf, 4, &n, m, 4), PAM_ERR_OUT_OF_RANGE, &s0, m);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_adjacent_loops(buf, 4, &n, m, 5), PAM_ERR_OUT_OF_RANGE, &s0, m);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_adjacent_loops(buf, 4, &n, m, UINT32_MAX), PAM_ERR_OUT_OF_RANGE,
                                 &s0, m);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_adjacent_loops(buf, 4, NULL, m, 1), PAM_ERR_INVALID_ARGUMENT, &s0,
                                 m);
        CHECK_STATUS(pam_skeleton_get_adjacent_loops(buf, 4, &n, NULL, 1), PAM_ERR_INVALID_ARGUMENT);
        CHECK(is_sentinel(buf, sizeof buf), "a failed adjacent-loops call wrote the buffer");
        /* Loop 1 has two neighbours: a buffer of one is too small. */
        n = 0;
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_adjacent_loops(buf, 1, &n, m, 1), PAM_ERR_BUFFER_TOO_SMALL, &s0,
                                 m);
        CHECK_EQ(n, 2);
        CHECK_STATUS(pam_skeleton_get_adjacent_loops(buf, 0, &n, m, 1), PAM_ERR_BUFFER_TOO_SMALL);
        CHECK(is_sentinel(buf, sizeof buf), "a short adjacent-loops buffer was written");
        state_free(&s0);
    }
    pam_mesh_destroy(m);
}

/* ---- branches ------------------------------------------------------------------ */

/* Both sides of a rib of a capsule loop, known in closed form. */
void test_branch_capsule_sides(void) {
    const uint32_t R = 4, S = 6;
    pam_mesh* m = capsule_mesh(R, S);
    if (!m) return;
    const pam_counts c = get_counts(m);
    size_t nv = 0;
    uint32_t* vnode = get_u32(pam_skeleton_get_vertex_nodes, m, &nv);
    for (uint32_t i = 0; i < R; ++i) {
        const uint32_t a = cap_vertex(S, i, 2), b = cap_vertex(S, i, 3);
        /* a -> b lies on the face north of loop i, b -> a south. */
        branch_side north = get_branch(m, a, b), south = get_branch(m, b, a);
        if (CHECK_OK(north.status) && CHECK_OK(south.status)) {
            CHECK_EQ(south.node_count, i + 1);
            for (uint32_t k = 0; k < i && k < south.node_count; ++k) CHECK_EQ(south.nodes[k], k);
            CHECK(south.node_count > 0 && south.nodes[south.node_count - 1] == R,
                  "south of loop %u: the south pole node %u is missing", i, R);
            CHECK_EQ(south.face_count, (i + 1) * S);
            CHECK_EQ(south.vertex_count, 1 + i * S);
            CHECK_EQ(north.node_count, R - i);
            for (uint32_t k = 0; k + 1 < north.node_count; ++k) CHECK_EQ(north.nodes[k], i + 1 + k);
            CHECK(north.node_count > 0 && north.nodes[north.node_count - 1] == R + 1,
                  "north of loop %u: the north pole node is missing", i);
            CHECK_EQ(north.face_count, (R - i) * S);
            CHECK_EQ(north.vertex_count, 1 + (R - 1 - i) * S);
            /* Each side's vertices are exactly those of its nodes; with the
             * loop's vertices the two sides cover the mesh once. */
            uint8_t* seen = (uint8_t*)test_calloc(c.vertices, 1);
            const branch_side* sides[2] = {&south, &north};
            for (int k = 0; k < 2; ++k) {
                CHECK(strictly_ascending(sides[k]->nodes, sides[k]->node_count), "nodes not ascending");
                CHECK(strictly_ascending(sides[k]->faces, sides[k]->face_count), "faces not ascending");
                CHECK(strictly_ascending(sides[k]->vertices, sides[k]->vertex_count), "vertices not ascending");
                for (size_t x = 0; x < sides[k]->vertex_count; ++x) {
                    const uint32_t v = sides[k]->vertices[x];
                    if (!CHECK(v < c.vertices, "bad vertex %u", v)) continue;
                    ++seen[v];
                    CHECK(contains(sides[k]->nodes, sides[k]->node_count, vnode[v]),
                          "loop %u: vertex %u of node %u is on a side without that node", i, v, vnode[v]);
                }
            }
            for (uint32_t v = 0; v < c.vertices; ++v)
                CHECK(seen[v] == (vnode[v] == i ? 0 : 1), "loop %u: vertex %u is on %u sides", i, v, seen[v]);
            free(seen);
        }
        branch_free(&north);
        branch_free(&south);
    }
    free(vnode);
    pam_mesh_destroy(m);
}

/* Junction: the fan side of a fan-adjacent rib is the pole alone with its
 * fan; the other side holds every other face and the junction node. */
void test_branch_junction_fans(void) {
    pam_mesh* m = junction();
    if (!m) return;
    const pam_counts c = get_counts(m);
    mesh_state s;
    if (!state_capture(&s, m)) {
        pam_mesh_destroy(m);
        return;
    }
    size_t np = 0, nodes = 0, nv = 0;
    uint32_t* poles = get_u32(pam_mesh_get_poles, m, &np);
    uint32_t* vnode = get_u32(pam_skeleton_get_vertex_nodes, m, &nv);
    uint8_t* kinds = node_kinds(m, &nodes);
    uint32_t junction_node = UINT32_MAX;
    for (uint32_t k = 0; k < nodes; ++k)
        if (kinds[k] == PAM_NODE_JUNCTION) junction_node = k;
    CHECK(junction_node != UINT32_MAX, "the junction fixture has no junction node");
    size_t checked = 0, offset = 0;
    for (size_t f = 0; f < s.face_count; offset += s.sizes[f], ++f) {
        if (s.sizes[f] != 3) continue;
        const uint32_t* t = &s.indices[offset];
        int k = -1;
        for (int q = 0; q < 3; ++q)
            if (contains(poles, np, t[q])) k = q;
        if (!CHECK(k >= 0, "triangle %zu has no pole", f)) continue;
        const uint32_t pole = t[k], a = t[(k + 1) % 3], b = t[(k + 2) % 3];
        /* a -> b is the triangle's rib, walked as the triangle holds it. */
        branch_side fan = get_branch(m, a, b), rest = get_branch(m, b, a);
        if (CHECK_OK(fan.status) && CHECK_OK(rest.status)) {
            ++checked;
            if (CHECK_EQ(fan.node_count, 1)) {
                CHECK_EQ(fan.nodes[0], vnode[pole]);
                CHECK(fan.nodes[0] < nodes && kinds[fan.nodes[0]] == PAM_NODE_POLE, "the fan side is not a pole");
            }
            if (CHECK_EQ(fan.vertex_count, 1)) CHECK_EQ(fan.vertices[0], pole);
            /* The fan's faces: every face holding the pole, ascending. */
            size_t expected = 0, at = 0, off2 = 0;
            for (size_t g = 0; g < s.face_count; off2 += s.sizes[g], ++g) {
                int has = 0;
                for (uint32_t q = 0; q < s.sizes[g]; ++q) has |= s.indices[off2 + q] == pole;
                if (!has) continue;
                ++expected;
                CHECK(at < fan.face_count && fan.faces[at] == g, "fan of pole %u: face %zu missing or out of order",
                      pole, g);
                ++at;
            }
            CHECK_EQ(fan.face_count, expected);
            CHECK_EQ(rest.node_count + fan.node_count + 1, nodes);
            CHECK_EQ(rest.face_count + fan.face_count, c.faces);
            CHECK(contains(rest.nodes, rest.node_count, junction_node), "the other side lacks the junction node");
            CHECK(!contains(rest.nodes, rest.node_count, vnode[a]), "the loop itself is on a side");
            CHECK(!contains(rest.nodes, rest.node_count, vnode[pole]), "the pole is on both sides");
            for (size_t x = 0; x < fan.face_count; ++x)
                CHECK(!contains(rest.faces, rest.face_count, fan.faces[x]), "face %u on both sides", fan.faces[x]);
        }
        branch_free(&fan);
        branch_free(&rest);
    }
    CHECK_EQ(checked, c.triangles);
    free(kinds);
    free(vnode);
    free(poles);
    state_free(&s);
    pam_mesh_destroy(m);
}

void test_branch_errors_change_nothing(void) {
    const uint32_t S = 6;
    pam_mesh* m = capsule_mesh(4, S);
    if (!m) return;
    mesh_state s0;
    state_capture(&s0, m);
    const uint32_t V = (uint32_t)s0.vertex_count;
    const uint32_t a = cap_vertex(S, 1, 0), b = cap_vertex(S, 1, 1);
    uint32_t nodes[16], faces[64], verts[64];
    size_t nn = 77, nf = 77, nvc = 77;
    fill_sentinel(nodes, sizeof nodes);
    fill_sentinel(faces, sizeof faces);
    fill_sentinel(verts, sizeof verts);
#define BRANCH(x, y) pam_skeleton_get_branch(nodes, 16, faces, 64, verts, 64, &nn, &nf, &nvc, m, (x), (y))
    CHECK_REJECTED_UNCHANGED(BRANCH(0, cap_vertex(S, 0, 0)), PAM_ERR_INVALID_ARGUMENT, &s0, m); /* a spine */
    CHECK_REJECTED_UNCHANGED(BRANCH(a, cap_vertex(S, 2, 0)), PAM_ERR_INVALID_ARGUMENT, &s0, m); /* a spine */
    CHECK_REJECTED_UNCHANGED(BRANCH(a, cap_vertex(S, 1, 3)), PAM_ERR_OUT_OF_RANGE, &s0, m);     /* not adjacent */
    CHECK_REJECTED_UNCHANGED(BRANCH(a, a), PAM_ERR_OUT_OF_RANGE, &s0, m);
    CHECK_REJECTED_UNCHANGED(BRANCH(a, V), PAM_ERR_OUT_OF_RANGE, &s0, m);
    CHECK_REJECTED_UNCHANGED(BRANCH(UINT32_MAX, b), PAM_ERR_OUT_OF_RANGE, &s0, m);
#undef BRANCH
    CHECK_REJECTED_UNCHANGED(pam_skeleton_get_branch(nodes, 16, faces, 64, verts, 64, NULL, &nf, &nvc, m, a, b),
                             PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_skeleton_get_branch(nodes, 16, faces, 64, verts, 64, &nn, NULL, &nvc, m, a, b),
                             PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_skeleton_get_branch(nodes, 16, faces, 64, verts, 64, &nn, &nf, NULL, m, a, b),
                             PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_STATUS(pam_skeleton_get_branch(nodes, 16, faces, 64, verts, 64, &nn, &nf, &nvc, NULL, a, b),
                 PAM_ERR_INVALID_ARGUMENT);
    CHECK(is_sentinel(nodes, sizeof nodes) && is_sentinel(faces, sizeof faces) && is_sentinel(verts, sizeof verts),
          "a failed branch query wrote a buffer");

    /* a -> b is north of loop 1: nodes {2, 3, north pole}, 18 faces, 13 vertices.
     * Each buffer one short: BUFFER_TOO_SMALL, counts stored, nothing written. */
    branch_side ref = get_branch(m, a, b);
    if (CHECK_OK(ref.status) && CHECK_EQ(ref.node_count, 3) && CHECK_EQ(ref.face_count, 18) &&
        CHECK_EQ(ref.vertex_count, 13)) {
        const size_t caps[3][3] = {{2, 18, 13}, {3, 17, 13}, {3, 18, 12}};
        for (int k = 0; k < 3; ++k) {
            nn = nf = nvc = 0;
            CHECK_REJECTED_UNCHANGED(pam_skeleton_get_branch(nodes, caps[k][0], faces, caps[k][1], verts, caps[k][2],
                                                             &nn, &nf, &nvc, m, a, b),
                                     PAM_ERR_BUFFER_TOO_SMALL, &s0, m);
            CHECK(nn == 3 && nf == 18 && nvc == 13, "short buffer %d: counts %zu/%zu/%zu", k, nn, nf, nvc);
            CHECK(is_sentinel(nodes, sizeof nodes) && is_sentinel(faces, sizeof faces) &&
                      is_sentinel(verts, sizeof verts),
                  "short buffer %d: something was written", k);
        }
        /* A zero capacity with a non-NULL buffer is short too. */
        CHECK_STATUS(pam_skeleton_get_branch(nodes, 0, NULL, 0, NULL, 0, &nn, &nf, &nvc, m, a, b),
                     PAM_ERR_BUFFER_TOO_SMALL);
        CHECK(is_sentinel(nodes, sizeof nodes), "a zero capacity wrote nodes");
        /* One buffer at a time; larger buffers keep their tail. */
        CHECK_OK(pam_skeleton_get_branch(NULL, 0, faces, 64, NULL, 0, &nn, &nf, &nvc, m, a, b));
        CHECK(memcmp(faces, ref.faces, 18 * sizeof(uint32_t)) == 0 && is_sentinel(&faces[18], 46 * sizeof(uint32_t)),
              "faces alone differ from the full query");
        CHECK(is_sentinel(nodes, sizeof nodes) && is_sentinel(verts, sizeof verts), "NULL buffers were written");
    }
    branch_free(&ref);

    /* After an incision: the boundary half-edges have no face. */
    const uint32_t path[3] = {a, b, cap_vertex(S, 1, 2)};
    if (CHECK_OK(pam_mesh_incise(NULL, m, path, 3))) {
        mesh_state s1;
        state_capture(&s1, m);
        loops L = get_loops(m);
        if (CHECK_EQ(L.count, 1)) {
            const uint32_t x = loop_at(&L, 0, 0), y = loop_at(&L, 0, 1);
            CHECK_REJECTED_UNCHANGED(pam_skeleton_get_branch(NULL, 0, NULL, 0, NULL, 0, &nn, &nf, &nvc, m, x, y),
                                     PAM_ERR_INVALID_ARGUMENT, &s1, m);
            /* The reverse is an interior half-edge with a face. */
            CHECK_OK(pam_skeleton_get_branch(NULL, 0, NULL, 0, NULL, 0, &nn, &nf, &nvc, m, y, x));
        }
        loops_free(&L);
        state_free(&s1);
    }
    state_free(&s0);
    pam_mesh_destroy(m);
}

/* ---- spine chains --------------------------------------------------------------- */

static void check_chain(const pam_mesh* m, uint32_t from, uint32_t loop, const uint32_t* vnode, size_t expected_len,
                        const char* what) {
    size_t n = 0;
    if (!CHECK_OK(pam_skeleton_get_spine_chain(NULL, 0, &n, m, from, loop))) return;
    CHECK(n == expected_len, "%s: chain from %u to loop %u has %zu vertices, expected %zu", what, from, loop, n,
          expected_len);
    if (n == 0) return;
    uint32_t* chain = (uint32_t*)test_calloc(n, sizeof(uint32_t));
    size_t n2 = 0;
    if (CHECK_OK(pam_skeleton_get_spine_chain(chain, n, &n2, m, from, loop)) && CHECK_EQ(n2, n)) {
        CHECK_EQ(chain[0], from);
        CHECK(vnode[chain[n - 1]] == loop, "%s: the chain to loop %u ends at vertex %u of node %u", what, loop,
              chain[n - 1], vnode[chain[n - 1]]);
        for (size_t i = 0; i + 1 < n; ++i) {
            CHECK(is_spine(m, chain[i], chain[i + 1]), "%s: %u - %u is not a spine edge", what, chain[i], chain[i + 1]);
            /* Only the last vertex is on the loop. */
            CHECK(vnode[chain[i]] != loop, "%s: the chain reaches loop %u early", what, loop);
        }
    }
    free(chain);
}

void test_spine_chain_capsule(void) {
    const uint32_t R = 5, S = 8;
    pam_mesh* m = capsule_mesh(R, S);
    if (!m) return;
    size_t nv = 0;
    uint32_t* vnode = get_u32(pam_skeleton_get_vertex_nodes, m, &nv);
    const uint32_t north = 1 + R * S;
    for (uint32_t l = 0; l < R; ++l) {
        check_chain(m, 0, l, vnode, l + 2, "from the south pole");
        check_chain(m, north, l, vnode, R - l + 1, "from the north pole");
        check_chain(m, cap_vertex(S, 0, 3), l, vnode, l == 0 ? 0 : l + 1, "from loop 0");
    }
    /* A vertex on the loop needs no chain: count 0, nothing written. */
    uint32_t buf[8];
    fill_sentinel(buf, sizeof buf);
    size_t n = 77;
    CHECK_OK(pam_skeleton_get_spine_chain(buf, 8, &n, m, cap_vertex(S, 2, 5), 2));
    CHECK_EQ(n, 0);
    CHECK(is_sentinel(buf, sizeof buf), "an empty chain wrote the buffer");

    mesh_state s0;
    if (state_capture(&s0, m)) {
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_spine_chain(buf, 8, &n, m, (uint32_t)nv, 0), PAM_ERR_OUT_OF_RANGE,
                                 &s0, m);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_spine_chain(buf, 8, &n, m, 0, R), PAM_ERR_OUT_OF_RANGE, &s0, m);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_spine_chain(buf, 8, &n, m, 0, UINT32_MAX), PAM_ERR_OUT_OF_RANGE,
                                 &s0, m);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_spine_chain(buf, 8, NULL, m, 0, 1), PAM_ERR_INVALID_ARGUMENT, &s0,
                                 m);
        CHECK_STATUS(pam_skeleton_get_spine_chain(buf, 8, &n, NULL, 0, 1), PAM_ERR_INVALID_ARGUMENT);
        /* The chain from the south pole to loop 3 has 5 vertices. */
        n = 0;
        CHECK_REJECTED_UNCHANGED(pam_skeleton_get_spine_chain(buf, 4, &n, m, 0, 3), PAM_ERR_BUFFER_TOO_SMALL, &s0, m);
        CHECK_EQ(n, 5);
        CHECK_STATUS(pam_skeleton_get_spine_chain(buf, 0, &n, m, 0, 3), PAM_ERR_BUFFER_TOO_SMALL);
        CHECK(is_sentinel(buf, sizeof buf), "a failed chain query wrote the buffer");
        state_free(&s0);
    }
    /* Cut in two at loop 1: no chain leads from the south pole to the north part. */
    uint32_t path[9];
    for (uint32_t j = 0; j < S; ++j) path[j] = cap_vertex(S, 1, j);
    path[S] = path[0];
    if (CHECK_OK(pam_mesh_incise(NULL, m, path, S + 1))) {
        free(vnode);
        vnode = get_u32(pam_skeleton_get_vertex_nodes, m, &nv);
        const uint32_t far_loop = vnode[cap_vertex(S, 3, 0)];
        mesh_state s1;
        if (state_capture(&s1, m)) {
            CHECK_REJECTED_UNCHANGED(pam_skeleton_get_spine_chain(NULL, 0, &n, m, 0, far_loop), PAM_ERR_NOT_PAM, &s1,
                                     m);
            state_free(&s1);
        }
        check_chain(m, north, far_loop, vnode, R - 3 + 1, "from the north pole after the cut");
    }
    free(vnode);
    pam_mesh_destroy(m);
}

/* ---- nearest loop --------------------------------------------------------------- */

void test_nearest_loop(void) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = 5;
    o.spines = 8;
    o.length = 6.0;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &o))) return;
    pam_mesh* j = junction();
    pam_mesh* meshes[2] = {m, j};
    for (int k = 0; k < 2; ++k) {
        if (!meshes[k]) continue;
        const pam_counts c = get_counts(meshes[k]);
        size_t nodes = 0;
        double* p = node_positions(meshes[k], &nodes);
        for (uint32_t l = 0; l < c.rib_loops; ++l) {
            uint32_t got = UINT32_MAX;
            if (CHECK_OK(pam_skeleton_find_nearest_loop(&got, meshes[k], &p[3 * l])))
                CHECK(got == l, "%s: nearest loop to barycentre %u is %u", k ? "junction" : "capsule", l, got);
            /* A point near the barycentre, too. */
            const double q[3] = {p[3 * l] + 0.03, p[3 * l + 1] - 0.02, p[3 * l + 2] + 0.01};
            got = UINT32_MAX;
            if (CHECK_OK(pam_skeleton_find_nearest_loop(&got, meshes[k], q))) CHECK_EQ(got, l);
        }
        free(p);
    }
    /* Far along the axis: the end loops. */
    uint32_t got = UINT32_MAX;
    const double below[3] = {0, 0, -100}, above[3] = {0, 0, 100};
    if (CHECK_OK(pam_skeleton_find_nearest_loop(&got, m, below))) CHECK_EQ(got, 0);
    if (CHECK_OK(pam_skeleton_find_nearest_loop(&got, m, above))) CHECK_EQ(got, 4);

    mesh_state s0;
    if (state_capture(&s0, m)) {
        const double nan3[3] = {0, NAN, 0}, inf3[3] = {0, 0, -INFINITY}, ok3[3] = {0, 0, 0};
        got = 0xDEADBEEF;
        CHECK_REJECTED_UNCHANGED(pam_skeleton_find_nearest_loop(&got, m, nan3), PAM_ERR_NON_FINITE, &s0, m);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_find_nearest_loop(&got, m, inf3), PAM_ERR_NON_FINITE, &s0, m);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_find_nearest_loop(&got, m, NULL), PAM_ERR_INVALID_ARGUMENT, &s0, m);
        CHECK_REJECTED_UNCHANGED(pam_skeleton_find_nearest_loop(NULL, m, ok3), PAM_ERR_INVALID_ARGUMENT, &s0, m);
        CHECK_STATUS(pam_skeleton_find_nearest_loop(&got, NULL, ok3), PAM_ERR_INVALID_ARGUMENT);
        CHECK_EQ(got, 0xDEADBEEF);
        state_free(&s0);
    }
    pam_mesh_destroy(j);
    pam_mesh_destroy(m);
}

/* ---- stitching ------------------------------------------------------------------- */

/* Closed incision of loop `loop` of a capsule; returns 0 on failure. */
static int cut_whole_loop(pam_mesh* m, uint32_t spines, uint32_t loop) {
    uint32_t path[64];
    if (spines + 1 > 64) return 0;
    for (uint32_t j = 0; j < spines; ++j) path[j] = cap_vertex(spines, loop, j);
    path[spines] = path[0];
    return CHECK_OK(pam_mesh_incise(NULL, m, path, spines + 1));
}

/* The rotation r with vertex i of loop `first` (from its vertex 0) on the
 * position of vertex (r - i) mod n of loop `second`, or -1. */
static int32_t matching_rotation(const mesh_state* s, const loops* L, size_t first, size_t second) {
    const size_t n = L->sizes[first];
    if (L->sizes[second] != n) return -1;
    for (size_t r = 0; r < n; ++r) {
        int all = 1;
        for (size_t i = 0; i < n && all; ++i) {
            const uint32_t u = loop_at(L, first, i), v = loop_at(L, second, (r + n - i) % n);
            all = memcmp(&s->positions[3 * u], &s->positions[3 * v], 3 * sizeof(double)) == 0;
        }
        if (all) return (int32_t)r;
    }
    return -1;
}

void test_stitch_restores_cut(void) {
    const uint32_t R = 4, S = 6;
    pam_mesh* m = capsule_mesh(R, S);
    if (!m) return;
    mesh_state states[3];
    state_capture(&states[0], m);
    const pam_counts c0 = get_counts(m);
    if (!cut_whole_loop(m, S, 1)) {
        state_free(&states[0]);
        pam_mesh_destroy(m);
        return;
    }
    state_capture(&states[1], m);
    loops L = get_loops(m);
    if (CHECK_EQ(L.count, 2) && CHECK_EQ(L.sizes[0], S) && CHECK_EQ(L.sizes[1], S)) {
        /* The first loop must be the one keeping the original ids, so that
         * removing the second (the copies, the last ids) restores the numbering. */
        const size_t orig = loop_at(&L, 0, 0) < c0.vertices ? 0 : 1, copy = 1 - orig;
        CHECK(loop_at(&L, copy, 0) >= c0.vertices, "neither loop holds the copies");
        const int32_t r = matching_rotation(&states[1], &L, orig, copy);
        if (CHECK(r >= 0, "no rotation meets every vertex with its copy")) {
            const uint32_t a1 = loop_at(&L, orig, 0), b1 = loop_at(&L, orig, 1);
            const uint32_t a2 = loop_at(&L, copy, 0), b2 = loop_at(&L, copy, 1);
            if (CHECK_OK(pam_mesh_stitch_boundaries(m, a1, b1, a2, b2, r))) {
                check_pam_structure(m, "capsule cut and stitched", 2);
                const pam_counts c = get_counts(m);
                CHECK_EQ(c.vertices, c0.vertices);
                CHECK_EQ(c.faces, c0.faces);
                CHECK_EQ(c.edges, c0.edges);
                CHECK_EQ(c.rib_loops, c0.rib_loops);
                CHECK_EQ(c.skeleton_nodes, c0.skeleton_nodes);
                loops none = get_loops(m);
                CHECK_EQ(none.count, 0);
                loops_free(&none);
                CHECK_EQ(journal_info(m).undo_steps, 2);
                state_capture(&states[2], m);
                CHECK(memcmp(states[2].positions, states[0].positions, 3 * c0.vertices * sizeof(double)) == 0,
                      "the stitched positions are not bit-identical to the start");
                CHECK(faces_equal_cyclic(&states[2], &states[0]), "the stitched faces differ from the start");
                /* Undo: the opened mesh, then the start; redo both. */
                if (CHECK_OK(pam_journal_undo(m))) CHECK(state_matches(&states[1], m), "undo of the stitch");
                if (CHECK_OK(pam_journal_undo(m))) CHECK(state_matches(&states[0], m), "undo of the cut");
                if (CHECK_OK(pam_journal_redo(m))) CHECK(state_matches(&states[1], m), "redo of the cut");
                if (CHECK_OK(pam_journal_redo(m))) CHECK(state_matches(&states[2], m), "redo of the stitch");
                state_free(&states[2]);
                CHECK_OK(pam_journal_undo(m));
            }
            /* Any other rotation twists the model but still closes it. */
            const int32_t twisted = (r + 1) % (int32_t)S;
            if (CHECK_OK(pam_mesh_stitch_boundaries(m, a1, b1, a2, b2, twisted))) {
                check_pam_structure(m, "capsule stitched with a twist", 2);
                CHECK_EQ(get_counts(m).vertices, c0.vertices);
                CHECK_OK(pam_journal_undo(m));
                CHECK(state_matches(&states[1], m), "undo of the twisted stitch");
            }
            /* Rotations are taken mod n, negative ones too. */
            if (CHECK_OK(pam_mesh_stitch_boundaries(m, a1, b1, a2, b2, r - (int32_t)S))) {
                mesh_state s;
                if (state_capture(&s, m)) {
                    CHECK(memcmp(s.positions, states[0].positions, 3 * c0.vertices * sizeof(double)) == 0,
                          "rotation r - n differs from r");
                    state_free(&s);
                }
                CHECK_OK(pam_journal_undo(m));
            }
        }
    }
    loops_free(&L);
    state_free(&states[1]);
    state_free(&states[0]);
    pam_mesh_destroy(m);
}

void test_stitch_errors_change_nothing(void) {
    const uint32_t R = 4, S = 6;
    pam_mesh* m = capsule_mesh(R, S);
    if (!m) return;
    mesh_state s0;
    state_capture(&s0, m);
    const uint32_t a = cap_vertex(S, 1, 0), b = cap_vertex(S, 1, 1);
    /* A closed mesh has no boundary edge. */
    CHECK_REJECTED_UNCHANGED(pam_mesh_stitch_boundaries(m, a, b, cap_vertex(S, 2, 0), cap_vertex(S, 2, 1), 0),
                             PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_STATUS(pam_mesh_stitch_boundaries(NULL, a, b, a, b, 0), PAM_ERR_INVALID_ARGUMENT);
    state_free(&s0);

    /* Loop 1 cut whole (two loops of 6), two edges of loop 3 cut (a loop of 4). */
    const uint32_t open_path[3] = {cap_vertex(S, 3, 0), cap_vertex(S, 3, 1), cap_vertex(S, 3, 2)};
    if (cut_whole_loop(m, S, 1) && CHECK_OK(pam_mesh_incise(NULL, m, open_path, 3))) {
        mesh_state s1;
        state_capture(&s1, m);
        const uint32_t V = (uint32_t)s1.vertex_count;
        loops L = get_loops(m);
        size_t six[2] = {9, 9}, four = 9, k6 = 0;
        for (size_t i = 0; i < L.count; ++i) {
            if (L.sizes[i] == S && k6 < 2) six[k6++] = i;
            if (L.sizes[i] == 4) four = i;
        }
        if (CHECK_EQ(L.count, 3) && CHECK_EQ(k6, 2) && CHECK(four < 3, "no loop of 4")) {
            const uint32_t p0 = loop_at(&L, six[0], 0), p1 = loop_at(&L, six[0], 1);
            const uint32_t q0 = loop_at(&L, six[1], 0), q1 = loop_at(&L, six[1], 1);
            const uint32_t f0 = loop_at(&L, four, 0), f1 = loop_at(&L, four, 1);
            const uint32_t p2 = loop_at(&L, six[0], 2), p3 = loop_at(&L, six[0], 3);
            /* A loop to itself, by the same or another edge of it. */
            CHECK_REJECTED_UNCHANGED(pam_mesh_stitch_boundaries(m, p0, p1, p0, p1, 0), PAM_ERR_INVALID_ARGUMENT, &s1,
                                     m);
            CHECK_REJECTED_UNCHANGED(pam_mesh_stitch_boundaries(m, p0, p1, p2, p3, 0), PAM_ERR_INVALID_ARGUMENT, &s1,
                                     m);
            /* Loops of 6 and 4, either order. */
            CHECK_REJECTED_UNCHANGED(pam_mesh_stitch_boundaries(m, p0, p1, f0, f1, 0), PAM_ERR_INVALID_ARGUMENT, &s1,
                                     m);
            CHECK_REJECTED_UNCHANGED(pam_mesh_stitch_boundaries(m, f0, f1, q0, q1, 0), PAM_ERR_INVALID_ARGUMENT, &s1,
                                     m);
            /* Against the loop order, and an interior rib. */
            CHECK_REJECTED_UNCHANGED(pam_mesh_stitch_boundaries(m, p1, p0, q0, q1, 0), PAM_ERR_INVALID_ARGUMENT, &s1,
                                     m);
            CHECK_REJECTED_UNCHANGED(pam_mesh_stitch_boundaries(m, p0, p1, q1, q0, 0), PAM_ERR_INVALID_ARGUMENT, &s1,
                                     m);
            CHECK_REJECTED_UNCHANGED(
                pam_mesh_stitch_boundaries(m, p0, p1, cap_vertex(S, 2, 0), cap_vertex(S, 2, 1), 0),
                PAM_ERR_INVALID_ARGUMENT, &s1, m);
            /* Not even adjacent, and bad ids. */
            CHECK_FAILS(pam_mesh_stitch_boundaries(m, p0, p2, q0, q1, 0));
            CHECK(state_matches(&s1, m), "a stitch of non-adjacent vertices changed the mesh");
            CHECK_REJECTED_UNCHANGED(pam_mesh_stitch_boundaries(m, p0, p1, q0, V, 0), PAM_ERR_OUT_OF_RANGE, &s1, m);
            CHECK_REJECTED_UNCHANGED(pam_mesh_stitch_boundaries(m, UINT32_MAX, p1, q0, q1, 0), PAM_ERR_OUT_OF_RANGE,
                                     &s1, m);
            CHECK_EQ(journal_info(m).undo_steps, 2);
            /* The two loops of 6 do stitch (a sanity check of the ids above). */
            if (CHECK_OK(pam_mesh_stitch_boundaries(m, p0, p1, q0, q1, 0))) {
                check_open_pam(m, "stitched loop 1, loop 3 still open");
                CHECK_OK(pam_journal_undo(m));
                CHECK(state_matches(&s1, m), "undo of the stitch");
            }
        }
        loops_free(&L);
        state_free(&s1);
    }
    pam_mesh_destroy(m);
}

/* ---- splitting ------------------------------------------------------------------- */

/* The first face holding vertex v, or UINT32_MAX. */
static uint32_t face_with_vertex(const mesh_state* s, uint32_t v) {
    size_t off = 0;
    for (size_t f = 0; f < s->face_count; off += s->sizes[f], ++f)
        for (uint32_t k = 0; k < s->sizes[f]; ++k)
            if (s->indices[off + k] == v) return (uint32_t)f;
    return UINT32_MAX;
}

/* An open piece with one boundary loop of `n` ribs, capped into a closed PAM. */
static void check_piece_caps(pam_mesh* piece, size_t n, const char* what) {
    check_open_pam(piece, what);
    loops L = get_loops(piece);
    if (CHECK_EQ(L.count, 1) && CHECK_EQ(L.total, n)) {
        const pam_counts c = get_counts(piece);
        uint32_t pole = 0;
        if (CHECK_OK(pam_mesh_cap_boundary(&pole, piece, loop_at(&L, 0, 0), loop_at(&L, 0, 1), NULL))) {
            CHECK_EQ(pole, c.vertices);
            check_pam_structure(piece, what, 2);
            CHECK_EQ(get_counts(piece).poles, 2);
        }
    }
    loops_free(&L);
}

void test_split_component_after_cut(void) {
    const uint32_t R = 5, S = 6;
    for (int side = 0; side < 2; ++side) {
        pam_mesh* m = capsule_mesh(R, S);
        if (!m) continue;
        const char* what = side ? "north piece" : "south piece";
        if (!cut_whole_loop(m, S, 1)) {
            pam_mesh_destroy(m);
            continue;
        }
        mesh_state opened;
        state_capture(&opened, m);
        const size_t total = opened.face_count;
        /* South: the fan and the ring below loop 1; north: the rest. */
        const size_t south_faces = 2 * S, north_faces = total - south_faces;
        const uint32_t face = face_with_vertex(&opened, side ? 1 + R * S : 0);
        pam_mesh* piece = MESH_SENTINEL;
        if (CHECK(face != UINT32_MAX, "no face at the pole") && CHECK_OK(pam_mesh_split_component(&piece, m, face)) &&
            CHECK(piece != NULL && piece != MESH_SENTINEL, "no piece")) {
            const pam_counts cm = get_counts(m), cp = get_counts(piece);
            CHECK_EQ(cm.faces + cp.faces, total);
            CHECK_EQ(cp.faces, side ? north_faces : south_faces);
            CHECK_EQ(cm.vertices + cp.vertices, opened.vertex_count);
            CHECK_EQ(cp.poles, 1);
            CHECK_EQ(cm.poles, 1);
            CHECK_EQ(journal_info(piece).undo_steps, 0);
            CHECK_EQ(journal_info(m).undo_steps, 2);
            mesh_state after_split;
            state_capture(&after_split, m);
            /* Undo of the split: exactly the opened mesh; redo: the kept piece again. */
            if (CHECK_OK(pam_journal_undo(m))) CHECK(state_matches(&opened, m), "%s: undo of the split", what);
            if (CHECK_OK(pam_journal_redo(m))) CHECK(state_matches(&after_split, m), "%s: redo of the split", what);
            state_free(&after_split);
            check_piece_caps(m, S, side ? "kept south piece" : "kept north piece");
            check_piece_caps(piece, S, what);
            /* Undo cap and split: the opened mesh, whatever the piece did. */
            CHECK_OK(pam_journal_undo(m));
            if (CHECK_OK(pam_journal_undo(m))) CHECK(state_matches(&opened, m), "%s: undo of cap and split", what);
            pam_mesh_destroy(piece);
        }
        state_free(&opened);
        pam_mesh_destroy(m);
    }
}

void test_split_component_errors_change_nothing(void) {
    pam_mesh* m = capsule_mesh(3, 6);
    if (!m) return;
    mesh_state s0;
    state_capture(&s0, m);
    const uint32_t F = (uint32_t)s0.face_count;
    pam_mesh* piece = MESH_SENTINEL;
    /* The whole (closed, connected) mesh. */
    CHECK_REJECTED_UNCHANGED(pam_mesh_split_component(&piece, m, 0), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_split_component(&piece, m, F - 1), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_split_component(&piece, m, F), PAM_ERR_OUT_OF_RANGE, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_split_component(&piece, m, UINT32_MAX), PAM_ERR_OUT_OF_RANGE, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_split_component(NULL, m, 0), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_STATUS(pam_mesh_split_component(&piece, NULL, 0), PAM_ERR_INVALID_ARGUMENT);
    CHECK(piece == MESH_SENTINEL, "a failed split wrote *out_piece");
    /* An open path leaves one piece: still the whole mesh. */
    const uint32_t path[3] = {cap_vertex(6, 1, 0), cap_vertex(6, 1, 1), cap_vertex(6, 1, 2)};
    if (CHECK_OK(pam_mesh_incise(NULL, m, path, 3))) {
        mesh_state s1;
        state_capture(&s1, m);
        CHECK_REJECTED_UNCHANGED(pam_mesh_split_component(&piece, m, 0), PAM_ERR_INVALID_ARGUMENT, &s1, m);
        CHECK(piece == MESH_SENTINEL, "a failed split wrote *out_piece");
        state_free(&s1);
    }
    /* A split piece stays usable after its source is destroyed. */
    pam_mesh* two = capsule_mesh(4, 6);
    if (two && cut_whole_loop(two, 6, 2)) {
        pam_mesh* p = NULL;
        if (CHECK_OK(pam_mesh_split_component(&p, two, 0))) {
            pam_mesh_destroy(two);
            two = NULL;
            check_open_pam(p, "piece outliving its source");
            pam_mesh_destroy(p);
        }
    }
    pam_mesh_destroy(two);
    state_free(&s0);
    pam_mesh_destroy(m);
}
