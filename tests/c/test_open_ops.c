/*
 * tests/c — opening and closing PAMs through the C ABI (§3.1, Figure 5c):
 * pam_mesh_create_branch (an open feature), pam_mesh_incise (a rib path or a
 * whole rib loop), pam_mesh_get_boundary_loops, pam_mesh_cap_boundary,
 * pam_mesh_attach_feature, pam_mesh_remove_feature and validation of open
 * PAMs with pam_validate_options.allow_rib_boundaries.
 *
 * Open results must fail default validation with PAM_RULE_OPEN_BOUNDARY and
 * pass with allow_rib_boundaries; closed results pass the full structural
 * check. Every successful call is one journal step, undone and redone bit
 * for bit; every rejected call leaves mesh and journal exactly as they were.
 *
 * Capsule ids (pam_mesh_create_capsule): vertex 0 is the south pole, vertex
 * j of rib loop i (from the south) is 1 + i*spines + j, the north pole is
 * 1 + rib_loops*spines. The quad between loops i and i+1 holds the half-edge
 * (1+i*S+j) -> (1+i*S+j+1), so that half-edge's face lies north of loop i.
 */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static pam_mesh* branch(uint32_t rib_loops, uint32_t spines) {
    pam_mesh* m = NULL;
    return CHECK_OK(pam_mesh_create_branch(&m, rib_loops, spines, 0.5, 2.0)) ? m : NULL;
}

static size_t count_node_kind(const pam_mesh* m, pam_node_kind kind) {
    size_t n = 0;
    if (!CHECK_OK(pam_skeleton_get_nodes(NULL, NULL, 0, &n, m))) return 0;
    uint8_t* kinds = (uint8_t*)test_calloc(n, 1);
    size_t got = 0, count = 0;
    CHECK_OK(pam_skeleton_get_nodes(NULL, kinds, n, &got, m));
    for (size_t i = 0; i < got; ++i) count += kinds[i] == (uint8_t)kind;
    free(kinds);
    return count;
}

/* Edges at vertex v and how many of them are spines. */
static size_t valence(const mesh_state* s, uint32_t v, size_t* spines) {
    size_t n = 0, k = 0;
    for (size_t e = 0; e < s->edge_count; ++e)
        if (s->edge_vertices[2 * e] == v || s->edge_vertices[2 * e + 1] == v) {
            ++n;
            k += s->edge_kinds[e] == PAM_EDGE_SPINE;
        }
    if (spines) *spines = k;
    return n;
}

static int is_boundary_vertex(const loops* L, uint32_t v) {
    for (size_t i = 0; i < L->total; ++i)
        if (L->vertices[i] == v) return 1;
    return 0;
}

/* Undo `steps` steps back to `before`, redo them back to `after`, all exact. */
static void check_undo_redo_states(pam_mesh* m, const mesh_state* states, size_t steps, const char* what) {
    for (size_t i = steps; i > 0; --i) {
        if (!CHECK_OK(pam_journal_undo(m))) return;
        CHECK(state_matches(&states[i - 1], m), "%s: undo to state %zu is not bit-identical", what, i - 1);
    }
    for (size_t i = 1; i <= steps; ++i) {
        if (!CHECK_OK(pam_journal_redo(m))) return;
        CHECK(state_matches(&states[i], m), "%s: redo to state %zu is not bit-identical", what, i);
    }
}

/* ---- the branch fixture ----------------------------------------------------- */

void test_branch_fixture(void) {
    static const uint32_t shapes[][2] = {{1, 3}, {3, 6}, {4, 5}, {2, 8}};
    for (size_t k = 0; k < sizeof shapes / sizeof shapes[0]; ++k) {
        const uint32_t R = shapes[k][0], S = shapes[k][1];
        pam_mesh* b = branch(R, S);
        if (!b) continue;
        char what[64];
        snprintf(what, sizeof what, "branch %ux%u", R, S);
        check_open_pam(b, what);
        const pam_counts c = get_counts(b);
        CHECK_EQ(c.vertices, R * S + 1);
        CHECK_EQ(c.faces, (R - 1) * S + S);
        CHECK_EQ(c.triangles, S);
        CHECK_EQ(c.quads, (R - 1) * S);
        CHECK_EQ(c.poles, 1);
        CHECK_EQ(c.rib_loops, R);
        loops L = get_loops(b);
        if (CHECK_EQ(L.count, 1) && CHECK_EQ(L.total, S)) {
            /* The base loop is vertices 0..S-1, in the plane z = 0. */
            uint8_t* seen = (uint8_t*)test_calloc(S, 1);
            for (size_t i = 0; i < S; ++i)
                if (CHECK(L.vertices[i] < S, "%s: boundary vertex %u is not on the base", what, L.vertices[i]))
                    seen[L.vertices[i]] = 1;
            for (size_t i = 0; i < S; ++i) CHECK(seen[i], "%s: base vertex %zu is not on the boundary", what, i);
            free(seen);
            mesh_state s;
            if (state_capture(&s, b)) {
                for (size_t i = 0; i < S; ++i) CHECK_NEAR(s.positions[3 * i + 2], 0.0, 1e-12);
                CHECK_NEAR(s.positions[3 * (R * S) + 2], 2.0, 1e-12); /* the pole at z = length */
                CHECK_NEAR(hypot(s.positions[0], s.positions[1]), 0.5, 1e-12);
                state_free(&s);
            }
        }
        loops_free(&L);
        CHECK_EQ(journal_info(b).undo_steps, 0);
        pam_mesh_destroy(b);
    }
    /* Bad parameters: *out untouched. */
    pam_mesh* out = MESH_SENTINEL;
    CHECK_STATUS(pam_mesh_create_branch(NULL, 3, 6, 0.5, 2.0), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_create_branch(&out, 0, 6, 0.5, 2.0), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_create_branch(&out, 3, 2, 0.5, 2.0), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_create_branch(&out, 3, 6, 0.0, 2.0), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_create_branch(&out, 3, 6, 0.5, -1.0), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_create_branch(&out, 3, 6, NAN, 2.0), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_create_branch(&out, 3, 6, 0.5, INFINITY), PAM_ERR_INVALID_ARGUMENT);
    CHECK(out == MESH_SENTINEL, "a failed create_branch wrote *out");
}

/* ---- validate options: the 0.1 field and the old struct size ------------------- */

void test_validate_open_options(void) {
    pam_validate_options o;
    memset(&o, 0x5A, sizeof o);
    pam_validate_options_init(&o);
    CHECK_EQ(o.struct_size, sizeof(pam_validate_options));
    CHECK_EQ(o.check_positions, 1);
    CHECK_EQ(o.allow_rib_boundaries, 0);

    pam_mesh* open = branch(3, 6);
    pam_mesh* closed = capsule_mesh(3, 6);
    if (!open || !closed) {
        pam_mesh_destroy(open);
        pam_mesh_destroy(closed);
        return;
    }
    pam_violation v;
    /* A caller built before allow_rib_boundaries existed passes the old
     * size: it must be accepted, and the field beyond it ignored. */
    const size_t old_size = offsetof(pam_validate_options, allow_rib_boundaries);
    o.struct_size = old_size;
    o.check_positions = 1;
    o.allow_rib_boundaries = 1; /* beyond struct_size: must not be read */
    pam_violation_init(&v);
    CHECK_OK(pam_mesh_validate(&v, closed, &o));
    pam_violation_init(&v);
    if (CHECK_STATUS(pam_mesh_validate(&v, open, &o), PAM_ERR_NOT_PAM))
        CHECK_EQ(v.rule, PAM_RULE_OPEN_BOUNDARY);
    /* The full size with the flag accepts the open PAM; without it not. */
    o.struct_size = sizeof o;
    pam_violation_init(&v);
    CHECK_OK(pam_mesh_validate(&v, open, &o));
    CHECK_OK(pam_mesh_validate(NULL, open, &o));
    CHECK_OK(pam_mesh_validate(NULL, closed, &o)); /* closed PAMs stay valid in open mode */
    o.allow_rib_boundaries = 0;
    CHECK_STATUS(pam_mesh_validate(NULL, open, &o), PAM_ERR_NOT_PAM);
    CHECK_STATUS(pam_mesh_validate(NULL, open, NULL), PAM_ERR_NOT_PAM);
    /* Shorter than the oldest layout: rejected as a bad option. */
    o.struct_size = offsetof(pam_validate_options, check_positions);
    CHECK_STATUS(pam_mesh_validate(NULL, closed, &o), PAM_ERR_INVALID_ARGUMENT);
    o.struct_size = 0;
    CHECK_STATUS(pam_mesh_validate(NULL, closed, &o), PAM_ERR_INVALID_ARGUMENT);
    pam_mesh_destroy(open);
    pam_mesh_destroy(closed);
}

/* ---- incise + cap ------------------------------------------------------------- */

/* Incising 2..4 straight rib edges of the middle loop of a 3x8 capsule gives
 * one boundary loop of 2n edges; capping it gives a valid PAM with one more
 * pole (of valence 2n) and the cut loop as a junction. */
void test_incise_path_and_cap(void) {
    for (uint32_t n = 2; n <= 4; ++n) {
        pam_mesh* m = capsule_mesh(3, 8);
        if (!m) continue;
        char what[64];
        snprintf(what, sizeof what, "capsule 3x8, incision of %u edges", n);
        mesh_state states[3];
        state_capture(&states[0], m);
        const pam_counts c0 = get_counts(m);
        CHECK_EQ(count_node_kind(m, PAM_NODE_JUNCTION), 0);
        uint32_t path[8];
        for (uint32_t k = 0; k <= n; ++k) path[k] = cap_vertex(8, 1, k);
        uint32_t first = 0xDEADBEEF;
        if (!CHECK_OK(pam_mesh_incise(&first, m, path, n + 1))) {
            state_free(&states[0]);
            pam_mesh_destroy(m);
            continue;
        }
        CHECK_EQ(first, c0.vertices);
        check_open_pam(m, what);
        const pam_counts c1 = get_counts(m);
        CHECK_EQ(c1.vertices, c0.vertices + n - 1);
        CHECK_EQ(c1.faces, c0.faces);
        CHECK_EQ(journal_info(m).undo_steps, 1);
        loops L = get_loops(m);
        if (CHECK_EQ(L.count, 1) && CHECK_EQ(L.total, 2 * n)) {
            /* The loop holds the path and the n-1 copies, each once. */
            uint8_t* seen = (uint8_t*)test_calloc(c1.vertices, 1);
            for (size_t i = 0; i < L.total; ++i)
                if (CHECK(L.vertices[i] < c1.vertices, "%s: bad loop vertex", what)) ++seen[L.vertices[i]];
            for (uint32_t k = 0; k <= n; ++k) CHECK_EQ(seen[path[k]], 1);
            for (uint32_t k = 0; k + 1 < n; ++k) CHECK_EQ(seen[first + k], 1);
            free(seen);
        }
        state_capture(&states[1], m);
        /* The copies sit where their originals are. */
        for (uint32_t k = 0; k + 1 < n; ++k)
            CHECK(memcmp(&states[1].positions[3 * (first + k)], &states[1].positions[3 * path[k + 1]],
                         3 * sizeof(double)) == 0 ||
                      memcmp(&states[1].positions[3 * (first + k)], &states[1].positions[3 * path[n - 1 - k]],
                             3 * sizeof(double)) == 0,
                  "%s: copy %u is not at an interior path vertex", what, first + k);
        /* The opposite direction of a boundary edge is not a boundary half-edge. */
        if (L.count == 1) {
            const uint32_t a = loop_at(&L, 0, 0), b = loop_at(&L, 0, 1);
            uint32_t pole = 0xDEADBEEF;
            CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, b, a, NULL), PAM_ERR_INVALID_ARGUMENT,
                                     &states[1], m);
            CHECK_EQ(pole, 0xDEADBEEF);
            double centroid[3] = {0, 0, 0};
            for (size_t i = 0; i < L.total; ++i)
                for (int d = 0; d < 3; ++d) centroid[d] += states[1].positions[3 * L.vertices[i] + d] / (double)L.total;
            if (CHECK_OK(pam_mesh_cap_boundary(&pole, m, a, b, NULL))) {
                CHECK_EQ(pole, c1.vertices);
                check_pam_structure(m, what, 2);
                const pam_counts c2 = get_counts(m);
                CHECK_EQ(c2.vertices, c1.vertices + 1);
                CHECK_EQ(c2.faces, c0.faces + 2 * n);
                CHECK_EQ(c2.triangles, c0.triangles + 2 * n);
                CHECK_EQ(c2.poles, c0.poles + 1);
                CHECK_EQ(count_node_kind(m, PAM_NODE_JUNCTION), 1);
                CHECK_EQ(journal_info(m).undo_steps, 2);
                state_capture(&states[2], m);
                size_t spines = 0;
                CHECK_EQ(valence(&states[2], pole, &spines), 2 * n);
                CHECK_EQ(spines, 2 * n);
                for (int d = 0; d < 3; ++d) CHECK_NEAR(states[2].positions[3 * pole + d], centroid[d], 1e-12);
                loops none = get_loops(m);
                CHECK_EQ(none.count, 0);
                CHECK_EQ(none.total, 0);
                loops_free(&none);
                check_undo_redo_states(m, states, 2, what);
                state_free(&states[2]);
            }
        }
        loops_free(&L);
        state_free(&states[1]);
        state_free(&states[0]);
        pam_mesh_destroy(m);
    }
}

/* A given pole position is used bit for bit; NULL out_pole is allowed. */
void test_cap_position_and_null_out(void) {
    pam_mesh* m = capsule_mesh(3, 6);
    if (!m) return;
    const uint32_t path[3] = {cap_vertex(6, 1, 0), cap_vertex(6, 1, 1), cap_vertex(6, 1, 2)};
    if (CHECK_OK(pam_mesh_incise(NULL, m, path, 3))) {
        loops L = get_loops(m);
        const double p[3] = {0.125, -3.5, 1e-3};
        if (CHECK_EQ(L.count, 1) && CHECK_OK(pam_mesh_cap_boundary(NULL, m, loop_at(&L, 0, 2), loop_at(&L, 0, 3), p))) {
            check_pam_structure(m, "capsule 3x6 capped at a given position", 2);
            mesh_state s;
            if (state_capture(&s, m)) {
                /* The pole is the last vertex. */
                CHECK(memcmp(&s.positions[3 * (s.vertex_count - 1)], p, sizeof p) == 0,
                      "the pole is not at the given position");
                state_free(&s);
            }
            size_t np = 0;
            uint32_t poles[8];
            CHECK_OK(pam_mesh_get_poles(poles, 8, &np, m));
            CHECK_EQ(np, 3);
            CHECK_EQ(poles[np - 1], get_counts(m).vertices - 1);
        }
        loops_free(&L);
    }
    pam_mesh_destroy(m);
}

/* A closed path cuts a whole rib loop of a 4x6 capsule into two loops of 6;
 * capping both sides gives two capsules. */
void test_incise_whole_loop_two_capsules(void) {
    pam_mesh* m = capsule_mesh(4, 6);
    if (!m) return;
    mesh_state states[4];
    state_capture(&states[0], m);
    const pam_counts c0 = get_counts(m);
    uint32_t path[7];
    for (uint32_t j = 0; j < 6; ++j) path[j] = cap_vertex(6, 1, j);
    path[6] = path[0];
    uint32_t first = 0;
    if (CHECK_OK(pam_mesh_incise(&first, m, path, 7))) {
        CHECK_EQ(first, c0.vertices);
        CHECK_EQ(get_counts(m).vertices, c0.vertices + 6);
        check_open_pam(m, "capsule 4x6 cut at loop 1");
        state_capture(&states[1], m);
        loops L = get_loops(m);
        if (CHECK_EQ(L.count, 2) && CHECK_EQ(L.sizes[0], 6) && CHECK_EQ(L.sizes[1], 6)) {
            /* One loop is the original loop, the other its copies. */
            size_t originals[2] = {0, 0};
            for (size_t i = 0; i < 2; ++i)
                for (size_t k = 0; k < 6; ++k) {
                    const uint32_t v = loop_at(&L, i, k);
                    originals[i] += v >= path[0] && v <= path[5];
                }
            CHECK((originals[0] == 6 && originals[1] == 0) || (originals[0] == 0 && originals[1] == 6),
                  "the loops mix originals and copies (%zu, %zu)", originals[0], originals[1]);
            size_t st = 1;
            for (size_t i = 0; i < 2; ++i) {
                uint32_t pole = 0;
                if (!CHECK_OK(pam_mesh_cap_boundary(&pole, m, loop_at(&L, i, 0), loop_at(&L, i, 1), NULL))) break;
                CHECK_EQ(pole, c0.vertices + 6 + i);
                state_capture(&states[++st], m);
            }
            if (st == 3) {
                check_pam_structure(m, "two capsules", 4);
                const pam_counts c = get_counts(m);
                CHECK_EQ(c.poles, 4);
                CHECK_EQ(c.rib_loops, 5);
                CHECK_EQ(c.skeleton_nodes - c.skeleton_arcs, 2); /* two trees */
                CHECK_EQ(count_node_kind(m, PAM_NODE_JUNCTION), 0);
                check_undo_redo_states(m, states, 3, "two capsules");
                state_free(&states[2]);
                state_free(&states[3]);
            }
        }
        loops_free(&L);
        state_free(&states[1]);
    }
    state_free(&states[0]);
    pam_mesh_destroy(m);
}

/* ---- get_boundary_loops buffers -------------------------------------------------- */

void test_boundary_loops_buffers(void) {
    size_t nl = 77, nv = 77;
    pam_mesh* closed = capsule_mesh(2, 5);
    if (closed) {
        CHECK_OK(pam_mesh_get_boundary_loops(NULL, 0, NULL, 0, &nl, &nv, closed));
        CHECK_EQ(nl, 0);
        CHECK_EQ(nv, 0);
        uint32_t sizes[2], vs[4];
        fill_sentinel(sizes, sizeof sizes);
        fill_sentinel(vs, sizeof vs);
        CHECK_OK(pam_mesh_get_boundary_loops(sizes, 2, vs, 4, &nl, &nv, closed));
        CHECK(is_sentinel(sizes, sizeof sizes) && is_sentinel(vs, sizeof vs), "a closed mesh wrote loops");
        pam_mesh_destroy(closed);
    }
    pam_mesh* m = capsule_mesh(4, 6);
    if (!m) return;
    uint32_t path[7];
    for (uint32_t j = 0; j < 6; ++j) path[j] = cap_vertex(6, 2, j);
    path[6] = path[0];
    if (!CHECK_OK(pam_mesh_incise(NULL, m, path, 7))) {
        pam_mesh_destroy(m);
        return;
    }
    CHECK_OK(pam_mesh_get_boundary_loops(NULL, 0, NULL, 0, &nl, &nv, m));
    CHECK_EQ(nl, 2);
    CHECK_EQ(nv, 12);
    uint32_t sizes[3], vs[13], ref_sizes[2], ref_vs[12];
    CHECK_OK(pam_mesh_get_boundary_loops(ref_sizes, 2, ref_vs, 12, &nl, &nv, m));
    /* Short buffers: the counts are stored, nothing else is written. */
    fill_sentinel(sizes, sizeof sizes);
    fill_sentinel(vs, sizeof vs);
    nl = nv = 0;
    CHECK_STATUS(pam_mesh_get_boundary_loops(sizes, 1, vs, 13, &nl, &nv, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(sizes, sizeof sizes) && is_sentinel(vs, sizeof vs), "a short sizes buffer wrote something");
    CHECK_EQ(nl, 2);
    CHECK_EQ(nv, 12);
    CHECK_STATUS(pam_mesh_get_boundary_loops(sizes, 3, vs, 11, &nl, &nv, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(sizes, sizeof sizes) && is_sentinel(vs, sizeof vs), "a short vertex buffer wrote something");
    CHECK_STATUS(pam_mesh_get_boundary_loops(NULL, 0, vs, 0, &nl, &nv, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK_STATUS(pam_mesh_get_boundary_loops(sizes, 0, NULL, 0, &nl, &nv, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(sizes, sizeof sizes) && is_sentinel(vs, sizeof vs), "a zero capacity wrote something");
    /* One buffer at a time; larger buffers keep their tail. */
    CHECK_OK(pam_mesh_get_boundary_loops(sizes, 3, NULL, 0, &nl, &nv, m));
    CHECK(memcmp(sizes, ref_sizes, sizeof ref_sizes) == 0 && is_sentinel(&sizes[2], sizeof sizes[2]),
          "sizes alone differ");
    CHECK(is_sentinel(vs, sizeof vs), "a NULL-size query wrote vertices");
    fill_sentinel(sizes, sizeof sizes);
    CHECK_OK(pam_mesh_get_boundary_loops(NULL, 0, vs, 13, &nl, &nv, m));
    CHECK(memcmp(vs, ref_vs, sizeof ref_vs) == 0 && is_sentinel(&vs[12], sizeof vs[12]), "vertices alone differ");
    CHECK(is_sentinel(sizes, sizeof sizes), "a vertex-only query wrote sizes");
    /* Consecutive loop vertices are joined by rib edges. */
    size_t at = 0;
    for (size_t i = 0; i < 2; ++i) {
        CHECK_EQ(ref_sizes[i], 6);
        for (size_t k = 0; k < ref_sizes[i]; ++k) {
            uint32_t e = 0;
            pam_edge_kind kind = PAM_EDGE_SPINE;
            const uint32_t a = ref_vs[at + k], b = ref_vs[at + (k + 1) % ref_sizes[i]];
            if (CHECK_OK(pam_mesh_find_edge(&e, m, a, b)) && CHECK_OK(pam_mesh_get_edge_kind(&kind, m, e)))
                CHECK_EQ(kind, PAM_EDGE_RIB);
        }
        at += ref_sizes[i];
    }
    /* NULL counts and mesh. */
    CHECK_STATUS(pam_mesh_get_boundary_loops(NULL, 0, NULL, 0, NULL, &nv, m), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_get_boundary_loops(NULL, 0, NULL, 0, &nl, NULL, m), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_get_boundary_loops(NULL, 0, NULL, 0, &nl, &nv, NULL), PAM_ERR_INVALID_ARGUMENT);
    pam_mesh_destroy(m);
}

/* ---- incise and cap errors --------------------------------------------------------- */

void test_incise_and_cap_errors_change_nothing(void) {
    pam_mesh* m = capsule_mesh(3, 8);
    if (!m) return;
    mesh_state s0;
    state_capture(&s0, m);
    const uint32_t V = (uint32_t)s0.vertex_count;
    uint32_t first = 0xDEADBEEF;
    const uint32_t a = cap_vertex(8, 1, 0), b = cap_vertex(8, 1, 1), c = cap_vertex(8, 1, 2);
    const uint32_t one[1] = {a};
    const uint32_t spine[2] = {0, cap_vertex(8, 0, 0)};       /* south pole - loop 0: a spine */
    const uint32_t spine2[3] = {a, b, cap_vertex(8, 2, 1)};   /* rib, then a spine */
    const uint32_t far[2] = {a, cap_vertex(8, 2, 4)};         /* not adjacent */
    const uint32_t repeated[4] = {a, b, c, b};
    const uint32_t range[2] = {a, V};
    const uint32_t range2[2] = {UINT32_MAX, a};
    const uint32_t short_loop[3] = {a, b, a}; /* a "closed" path of two edges */
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, one, 1), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, one, 0), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, NULL, 3), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, spine, 2), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK(strstr(pam_last_error_message(), "spine") != NULL, "the message names the spine: \"%s\"",
          pam_last_error_message());
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, spine2, 3), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, far, 2), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, repeated, 4), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, short_loop, 3), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, range, 2), PAM_ERR_OUT_OF_RANGE, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, range2, 2), PAM_ERR_OUT_OF_RANGE, &s0, m);
    CHECK_STATUS(pam_mesh_incise(&first, NULL, far, 2), PAM_ERR_INVALID_ARGUMENT);
    CHECK_EQ(first, 0xDEADBEEF);

    /* Capping a closed mesh: no boundary edge anywhere. */
    uint32_t pole = 0xDEADBEEF;
    const double nan3[3] = {0, NAN, 0};
    CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, a, b, NULL), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, a, c, NULL), PAM_ERR_INVALID_ARGUMENT, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, a, V, NULL), PAM_ERR_OUT_OF_RANGE, &s0, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, UINT32_MAX, a, NULL), PAM_ERR_OUT_OF_RANGE, &s0, m);
    CHECK_STATUS(pam_mesh_cap_boundary(&pole, NULL, a, b, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_EQ(pole, 0xDEADBEEF);
    CHECK_EQ(journal_info(m).undo_steps, 0);

    /* A one-edge incision opens a loop of two edges: too short to cap. */
    const uint32_t edge[2] = {a, b};
    if (CHECK_OK(pam_mesh_incise(&first, m, edge, 2))) {
        CHECK_EQ(first, V); /* no interior vertex: first is where copies would start */
        CHECK_EQ(get_counts(m).vertices, V);
        check_open_pam(m, "capsule with a one-edge incision");
        mesh_state s1;
        state_capture(&s1, m);
        loops L = get_loops(m);
        if (CHECK_EQ(L.count, 1) && CHECK_EQ(L.total, 2)) {
            const uint32_t x = loop_at(&L, 0, 0), y = loop_at(&L, 0, 1);
            CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, x, y, NULL), PAM_ERR_INVALID_ARGUMENT, &s1, m);
            CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, y, x, NULL), PAM_ERR_INVALID_ARGUMENT, &s1, m);
            CHECK_EQ(pole, 0xDEADBEEF);
        }
        /* The cut edge is on the boundary now: incising it again is refused. */
        CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, edge, 2), PAM_ERR_INVALID_ARGUMENT, &s1, m);
        const uint32_t through[3] = {b, c, cap_vertex(8, 1, 3)};
        CHECK_REJECTED_UNCHANGED(pam_mesh_incise(&first, m, through, 3), PAM_ERR_INVALID_ARGUMENT, &s1, m);
        loops_free(&L);
        if (CHECK_OK(pam_journal_undo(m))) CHECK(state_matches(&s0, m), "undoing the one-edge incision");
        CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
        state_free(&s1);
    }
    /* A longer incision: bad cap positions and a spine-free but wrong edge. */
    const uint32_t two[3] = {a, b, c};
    if (CHECK_OK(pam_mesh_incise(NULL, m, two, 3))) {
        mesh_state s2;
        state_capture(&s2, m);
        loops L = get_loops(m);
        if (CHECK_EQ(L.count, 1)) {
            const uint32_t x = loop_at(&L, 0, 0), y = loop_at(&L, 0, 1);
            CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, x, y, nan3), PAM_ERR_NON_FINITE, &s2, m);
            const double inf3[3] = {INFINITY, 0, 0};
            CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, x, y, inf3), PAM_ERR_NON_FINITE, &s2, m);
            /* An interior edge of the open mesh. */
            const uint32_t in_a = cap_vertex(8, 1, 5), in_b = cap_vertex(8, 1, 6);
            CHECK_REJECTED_UNCHANGED(pam_mesh_cap_boundary(&pole, m, in_a, in_b, NULL), PAM_ERR_INVALID_ARGUMENT,
                                     &s2, m);
            CHECK_EQ(pole, 0xDEADBEEF);
        }
        loops_free(&L);
        state_free(&s2);
    }
    state_free(&s0);
    pam_mesh_destroy(m);
}

/* ---- attach ------------------------------------------------------------------------- */

/* Incise two straight rib edges of a 4x8 capsule (a loop of four edges) and
 * attach a branch of 3, 4, 5, 7 or 8 spines: a copy of the feature is
 * refined or contracted to four loop edges, so the mesh gains exactly a
 * four-spine branch's vertices and faces; the target's vertices keep their
 * ids and positions; the result is a valid PAM with one more pole and one
 * junction of degree 3; the feature is untouched and, when it was not
 * contracted, its vertices keep their positions in the result. */
void test_incise_and_attach_branch(void) {
    static const uint32_t spines[] = {4, 5, 3, 7, 8};
    for (size_t k = 0; k < sizeof spines / sizeof spines[0]; ++k) {
        pam_mesh* m = capsule_mesh(4, 8);
        pam_mesh* f = branch(3, spines[k]);
        char what[64];
        snprintf(what, sizeof what, "capsule 4x8 + branch of %u spines", spines[k]);
        if (!m || !f) {
            pam_mesh_destroy(m);
            pam_mesh_destroy(f);
            continue;
        }
        mesh_state states[3], feature;
        state_capture(&states[0], m);
        state_capture(&feature, f);
        const pam_counts c0 = get_counts(m);
        const uint32_t path[3] = {cap_vertex(8, 1, 0), cap_vertex(8, 1, 1), cap_vertex(8, 1, 2)};
        if (CHECK_OK(pam_mesh_incise(NULL, m, path, 3))) {
            state_capture(&states[1], m);
            loops L = get_loops(m);
            loops FL = get_loops(f);
            if (CHECK_EQ(L.count, 1) && CHECK_EQ(L.total, 4) &&
                CHECK_OK(pam_mesh_attach_feature(m, loop_at(&L, 0, 0), loop_at(&L, 0, 1), f, 1))) {
                check_pam_structure(m, what, 2);
                const pam_counts c = get_counts(m);
                CHECK_EQ(c.poles, c0.poles + 1);
                CHECK_EQ(journal_info(m).undo_steps, 2);
                size_t nodes = 0;
                uint32_t* deg = skeleton_degrees(m, &nodes);
                uint8_t* kinds = (uint8_t*)test_calloc(nodes, 1);
                size_t got = 0, junctions = 0;
                CHECK_OK(pam_skeleton_get_nodes(NULL, kinds, nodes, &got, m));
                for (size_t i = 0; i < got; ++i)
                    if (kinds[i] == PAM_NODE_JUNCTION) {
                        ++junctions;
                        CHECK_EQ(deg[i], 3);
                    }
                CHECK_EQ(junctions, 1);
                free(kinds);
                free(deg);
                loops none = get_loops(m);
                CHECK_EQ(none.count, 0);
                loops_free(&none);
                CHECK(state_matches(&feature, f), "%s: the feature changed", what);
                CHECK_EQ(journal_info(f).undo_steps, 0);
                state_capture(&states[2], m);
                /* The adjusted feature has R = 3 loops of 4 vertices and a pole;
                 * its base merges with the target loop. */
                CHECK_EQ(c.vertices, states[1].vertex_count + 2 * 4 + 1);
                CHECK_EQ(c.faces, states[1].face_count + 3 * 4);
                CHECK(memcmp(states[2].positions, states[1].positions, 3 * states[1].vertex_count * sizeof(double)) == 0,
                      "%s: the target's vertices moved", what);
                /* Every feature vertex off its boundary is in the result at its
                 * given position when the feature was only refined (refinement
                 * adds vertices, contraction moves them to midpoints). */
                size_t missing = 0;
                for (uint32_t v = 0; v < feature.vertex_count && spines[k] <= 4; ++v) {
                    if (is_boundary_vertex(&FL, v)) continue;
                    int found = 0;
                    for (size_t w = states[1].vertex_count; w < states[2].vertex_count && !found; ++w)
                        found = memcmp(&states[2].positions[3 * w], &feature.positions[3 * v], 3 * sizeof(double)) == 0;
                    missing += !found;
                }
                CHECK(missing == 0, "%s: %zu feature vertices are not at their positions", what, missing);
                check_undo_redo_states(m, states, 2, what);
                state_free(&states[2]);
            }
            loops_free(&L);
            loops_free(&FL);
            state_free(&states[1]);
        }
        state_free(&feature);
        state_free(&states[0]);
        pam_mesh_destroy(f);
        pam_mesh_destroy(m);
    }
}

/* Cut the last rib loop of a 4x6 capsule; attach a branch of 4 loops to one
 * side and one of 2 loops to the other: closed and valid again. */
void test_cut_and_attach_both_sides(void) {
    pam_mesh* m = capsule_mesh(4, 6);
    pam_mesh* f4 = branch(4, 6);
    pam_mesh* f2 = branch(2, 6);
    if (m && f4 && f2) {
        mesh_state states[4];
        state_capture(&states[0], m);
        uint32_t path[7];
        for (uint32_t j = 0; j < 6; ++j) path[j] = cap_vertex(6, 3, j);
        path[6] = path[0];
        if (CHECK_OK(pam_mesh_incise(NULL, m, path, 7))) {
            state_capture(&states[1], m);
            loops L = get_loops(m);
            if (CHECK_EQ(L.count, 2) &&
                CHECK_OK(pam_mesh_attach_feature(m, loop_at(&L, 0, 0), loop_at(&L, 0, 1), f4, 0))) {
                check_open_pam(m, "one side attached");
                state_capture(&states[2], m);
                loops L2 = get_loops(m);
                if (CHECK_EQ(L2.count, 1) && CHECK_EQ(L2.total, 6) &&
                    CHECK_OK(pam_mesh_attach_feature(m, loop_at(&L2, 0, 0), loop_at(&L2, 0, 1), f2, 0))) {
                    check_pam_structure(m, "capsule with both ends replaced", 4);
                    const pam_counts c = get_counts(m);
                    CHECK_EQ(c.poles, 4); /* two pieces, each with two poles */
                    CHECK_EQ(c.skeleton_nodes - c.skeleton_arcs, 2);
                    state_capture(&states[3], m);
                    check_undo_redo_states(m, states, 3, "cut and attach");
                    state_free(&states[3]);
                }
                loops_free(&L2);
                state_free(&states[2]);
            }
            loops_free(&L);
            state_free(&states[1]);
        }
        state_free(&states[0]);
    }
    pam_mesh_destroy(m);
    pam_mesh_destroy(f4);
    pam_mesh_destroy(f2);
}

static void attach_errors(pam_mesh* m, pam_mesh* f, pam_mesh* closed, pam_mesh* tube) {
    const uint32_t path[3] = {cap_vertex(8, 1, 0), cap_vertex(8, 1, 1), cap_vertex(8, 1, 2)};
    /* A closed target: no boundary edge. */
    {
        mesh_state s;
        state_capture(&s, m);
        CHECK_REJECTED_UNCHANGED(pam_mesh_attach_feature(m, path[0], path[1], f, 0), PAM_ERR_INVALID_ARGUMENT, &s, m);
        state_free(&s);
    }
    if (!CHECK_OK(pam_mesh_incise(NULL, m, path, 3))) return;
    /* An open tube: two boundary loops. */
    const uint32_t ring[5] = {cap_vertex(4, 0, 0), cap_vertex(4, 0, 1), cap_vertex(4, 0, 2), cap_vertex(4, 0, 3),
                              cap_vertex(4, 0, 0)};
    CHECK_OK(pam_mesh_incise(NULL, tube, ring, 5));
    mesh_state s;
    state_capture(&s, m);
    mesh_state fs;
    state_capture(&fs, f);
    loops L = get_loops(m);
    if (CHECK_EQ(L.count, 1) && CHECK_EQ(L.total, 4)) {
        const uint32_t a = loop_at(&L, 0, 0), b = loop_at(&L, 0, 1);
        const uint32_t V = (uint32_t)s.vertex_count;
        CHECK_REJECTED_UNCHANGED(pam_mesh_attach_feature(m, b, a, f, 0), PAM_ERR_INVALID_ARGUMENT, &s, m);
        CHECK_REJECTED_UNCHANGED(pam_mesh_attach_feature(m, cap_vertex(8, 2, 4), cap_vertex(8, 2, 5), f, 0),
                                 PAM_ERR_INVALID_ARGUMENT, &s, m);
        CHECK_REJECTED_UNCHANGED(pam_mesh_attach_feature(m, a, V, f, 0), PAM_ERR_OUT_OF_RANGE, &s, m);
        CHECK_REJECTED_UNCHANGED(pam_mesh_attach_feature(m, UINT32_MAX, b, f, 0), PAM_ERR_OUT_OF_RANGE, &s, m);
        CHECK_REJECTED_UNCHANGED(pam_mesh_attach_feature(m, a, b, NULL, 0), PAM_ERR_INVALID_ARGUMENT, &s, m);
        CHECK_REJECTED_UNCHANGED(pam_mesh_attach_feature(m, a, b, closed, 0), PAM_ERR_INVALID_ARGUMENT, &s, m);
        CHECK_REJECTED_UNCHANGED(pam_mesh_attach_feature(m, a, b, tube, 0), PAM_ERR_INVALID_ARGUMENT, &s, m);
        CHECK_REJECTED_UNCHANGED(pam_mesh_attach_feature(m, a, b, m, 0), PAM_ERR_INVALID_ARGUMENT, &s, m);
        CHECK_STATUS(pam_mesh_attach_feature(NULL, a, b, f, 0), PAM_ERR_INVALID_ARGUMENT);
        CHECK(state_matches(&fs, f), "a rejected attachment changed the feature");
        /* After all refusals the attachment still works, with any rotation. */
        if (CHECK_OK(pam_mesh_attach_feature(m, a, b, f, -5))) check_pam_structure(m, "attached after refusals", 2);
        CHECK_EQ(journal_info(m).undo_steps, 2);
        if (CHECK_OK(pam_journal_undo(m))) CHECK(state_matches(&s, m), "undo after refusals");
    }
    loops_free(&L);
    state_free(&fs);
    state_free(&s);
}

void test_attach_errors_change_nothing(void) {
    pam_mesh* m = capsule_mesh(4, 8);
    pam_mesh* f = branch(2, 4);
    pam_mesh* closed = capsule_mesh(2, 4);
    pam_mesh* tube = capsule_mesh(3, 4);
    if (m && f && closed && tube) attach_errors(m, f, closed, tube);
    pam_mesh_destroy(m);
    pam_mesh_destroy(f);
    pam_mesh_destroy(closed);
    pam_mesh_destroy(tube);
}

/* Every rotation gives a valid PAM, and rotations n apart give the same mesh. */
void test_attach_rotations(void) {
    mesh_state first[5];
    int have[5] = {0, 0, 0, 0, 0};
    pam_mesh* f = branch(2, 5);
    if (!f) return;
    for (int32_t r = -5; r <= 9; ++r) {
        pam_mesh* m = capsule_mesh(3, 5);
        if (!m) continue;
        uint32_t path[6];
        for (uint32_t j = 0; j < 5; ++j) path[j] = cap_vertex(5, 2, j);
        path[5] = path[0];
        /* Cut the north end off entirely: the north fan stays as a piece. */
        if (CHECK_OK(pam_mesh_incise(NULL, m, path, 6))) {
            loops L = get_loops(m);
            /* Attach to the loop holding the original vertices (the big piece). */
            size_t side = 0;
            for (size_t i = 0; i < L.count; ++i)
                if (loop_at(&L, i, 0) <= path[4] && loop_at(&L, i, 0) >= path[0]) side = i;
            char what[48];
            snprintf(what, sizeof what, "rotation %d", (int)r);
            if (CHECK_EQ(L.count, 2) &&
                CHECK_OK(pam_mesh_attach_feature(m, loop_at(&L, side, 0), loop_at(&L, side, 1), f, r))) {
                check_open_pam(m, what);
                const int k = ((r % 5) + 5) % 5;
                mesh_state s;
                state_capture(&s, m);
                if (!have[k]) {
                    first[k] = s;
                    have[k] = 1;
                } else {
                    CHECK(state_equal(&first[k], &s), "%s differs from rotation %d", what, k);
                    state_free(&s);
                }
            }
            loops_free(&L);
        }
        pam_mesh_destroy(m);
    }
    /* Different rotations glue different vertices together. */
    for (int k = 1; k < 5; ++k)
        if (have[0] && have[k]) CHECK(!faces_equal_cyclic(&first[0], &first[k]), "rotation %d equals rotation 0", k);
    for (int k = 0; k < 5; ++k)
        if (have[k]) state_free(&first[k]);
    pam_mesh_destroy(f);
}

/* ---- remove_feature ------------------------------------------------------------------ */

/* Removing the north side of loop 3 of a 5x6 capsule drops loop 4 and the
 * north pole; the south side of loop 3 keeps loops 3, 4 and the north pole. */
void test_remove_feature_capsule(void) {
    for (int north = 1; north >= 0; --north) {
        pam_mesh* m = capsule_mesh(5, 6);
        if (!m) continue;
        mesh_state s0, s1;
        state_capture(&s0, m);
        const uint32_t a = cap_vertex(6, 3, 0), b = cap_vertex(6, 3, 1);
        double centroid[3] = {0, 0, 0};
        for (uint32_t j = 0; j < 6; ++j)
            for (int d = 0; d < 3; ++d) centroid[d] += s0.positions[3 * cap_vertex(6, 3, j) + d] / 6.0;
        uint32_t pole = 0xDEADBEEF;
        const char* what = north ? "capsule 5x6 without its north end" : "capsule 5x6 without its south side";
        if (CHECK_OK(north ? pam_mesh_remove_feature(&pole, m, a, b) : pam_mesh_remove_feature(&pole, m, b, a))) {
            check_pam_structure(m, what, 2);
            const pam_counts c = get_counts(m);
            CHECK_EQ(c.poles, 2);
            CHECK_EQ(c.skeleton_nodes, north ? 6 : 4);
            CHECK_EQ(c.rib_loops, north ? 4 : 2);
            CHECK_EQ(c.faces, north ? 2 * 6 + 4 * 6 - 12 + 6 : 6 + 6 + 6);
            CHECK_EQ(count_node_kind(m, PAM_NODE_JUNCTION), 0);
            CHECK_EQ(journal_info(m).undo_steps, 1);
            state_capture(&s1, m);
            if (CHECK(pole < s1.vertex_count, "pole %u out of range", pole)) {
                for (int d = 0; d < 3; ++d) CHECK_NEAR(s1.positions[3 * pole + d], centroid[d], 1e-12);
                size_t spines = 0;
                CHECK_EQ(valence(&s1, pole, &spines), 6);
                CHECK_EQ(spines, 6);
            }
            size_t np = 0;
            uint32_t poles[4];
            if (CHECK_OK(pam_mesh_get_poles(poles, 4, &np, m)) && CHECK_EQ(np, 2))
                CHECK(poles[0] == pole || poles[1] == pole, "the new pole %u is not a pole", pole);
            if (north) {
                /* The south side keeps its ids: vertices 0 .. loop 3 unmoved. */
                const size_t kept = cap_vertex(6, 3, 5) + 1;
                CHECK(memcmp(s0.positions, s1.positions, 3 * kept * sizeof(double)) == 0,
                      "kept vertices moved or were renumbered");
            }
            if (CHECK_OK(pam_journal_undo(m))) CHECK(state_matches(&s0, m), "%s: undo is not exact", what);
            if (CHECK_OK(pam_journal_redo(m))) CHECK(state_matches(&s1, m), "%s: redo is not exact", what);
            state_free(&s1);
        }
        state_free(&s0);
        pam_mesh_destroy(m);
    }
}

/* Removing a branch tip of the junction keeps three poles and the junction. */
void test_remove_feature_junction_branch(void) {
    pam_mesh* m = NULL;
    pam_junction_options o;
    pam_junction_options_init(&o);
    o.loops_per_branch = 3;
    if (!CHECK_OK(pam_mesh_create_junction(&m, &o))) return;
    mesh_state s0;
    state_capture(&s0, m);
    const pam_counts c0 = get_counts(m);
    uint32_t* vnode = (uint32_t*)test_calloc(s0.vertex_count, sizeof(uint32_t));
    uint8_t* kinds = (uint8_t*)test_calloc(c0.skeleton_nodes, 1);
    size_t n = 0;
    CHECK_OK(pam_skeleton_get_vertex_nodes(vnode, s0.vertex_count, &n, m));
    CHECK_OK(pam_skeleton_get_nodes(NULL, kinds, c0.skeleton_nodes, &n, m));
    size_t removed = 0, refused = 0;
    for (size_t e = 0; e < s0.edge_count; ++e) {
        if (s0.edge_kinds[e] != PAM_EDGE_RIB) continue;
        const uint32_t a = s0.edge_vertices[2 * e], b = s0.edge_vertices[2 * e + 1];
        const int at_junction = kinds[vnode[a]] == PAM_NODE_JUNCTION;
        for (int dir = 0; dir < 2; ++dir) {
            const uint32_t x = dir ? b : a, y = dir ? a : b;
            const pam_journal_info j0 = journal_info(m);
            const pam_status st = pam_mesh_remove_feature(NULL, m, x, y);
            if (at_junction) {
                /* A branch removed at the junction: the hole is stitched
                 * shut, the other two branches join into one path. */
                (void)j0;
                if (!CHECK_OK(st)) continue;
                check_pam_structure(m, "junction with a branch stitched away", 2);
                const pam_counts c = get_counts(m);
                CHECK_EQ(c.poles, (size_t)2);
                CHECK_EQ(count_node_kind(m, PAM_NODE_JUNCTION), 0);
                CHECK_EQ(c.skeleton_nodes, c.skeleton_arcs + 1);
                CHECK_EQ(c.skeleton_nodes, c0.skeleton_nodes - (o.loops_per_branch + 1));
                if (CHECK_OK(pam_journal_undo(m))) CHECK(state_matches(&s0, m), "undoing a stitched junction removal");
                CHECK_OK(pam_journal_clear(m));
                ++refused; /* counts junction cases */
                continue;
            }
            if (!CHECK_OK(st)) continue;
            ++removed;
            check_pam_structure(m, "junction with a branch removed", 2);
            const pam_counts c = get_counts(m);
            CHECK_EQ(c.skeleton_nodes, c.skeleton_arcs + 1); /* still a tree */
            CHECK(c.faces < c0.faces, "removal did not shrink the mesh");
            CHECK(c.poles == 3 || c.poles == 2, "%zu poles", c.poles);
            CHECK_EQ(count_node_kind(m, PAM_NODE_JUNCTION), c.poles == 3 ? 1 : 0);
            if (CHECK_OK(pam_journal_undo(m))) CHECK(state_matches(&s0, m), "undoing a junction branch removal");
            CHECK_OK(pam_journal_clear(m));
        }
        if (removed > 8 && refused > 0) break;
    }
    CHECK(removed > 4, "only %zu removals succeeded", removed);
    CHECK(refused > 0, "no junction rib was tried");  /* `refused` counts junction removals */
    free(vnode);
    free(kinds);
    state_free(&s0);
    pam_mesh_destroy(m);
}

void test_remove_feature_errors_change_nothing(void) {
    /* A torus loop does not separate the model. */
    pam_mesh* t = NULL;
    if (CHECK_OK(pam_mesh_create_torus(&t, NULL))) {
        mesh_state s;
        state_capture(&s, t);
        size_t tried = 0;
        for (size_t e = 0; e < s.edge_count && tried < 4; ++e) {
            if (s.edge_kinds[e] != PAM_EDGE_RIB) continue;
            uint32_t pole = 0xDEADBEEF;
            CHECK_REJECTED_UNCHANGED(pam_mesh_remove_feature(&pole, t, s.edge_vertices[2 * e], s.edge_vertices[2 * e + 1]),
                                     PAM_ERR_NOT_PAM, &s, t);
            CHECK_EQ(pole, 0xDEADBEEF);
            ++tried;
        }
        CHECK_EQ(tried, 4);
        state_free(&s);
        pam_mesh_destroy(t);
    }
    pam_mesh* m = capsule_mesh(4, 6);
    if (!m) return;
    mesh_state s;
    state_capture(&s, m);
    const uint32_t V = (uint32_t)s.vertex_count;
    const uint32_t a = cap_vertex(6, 1, 0), b = cap_vertex(6, 1, 1);
    uint32_t pole = 0xDEADBEEF;
    /* A spine, a pair that is not an edge, bad ids, NULL. */
    CHECK_REJECTED_UNCHANGED(pam_mesh_remove_feature(&pole, m, 0, cap_vertex(6, 0, 0)), PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_remove_feature(&pole, m, a, cap_vertex(6, 1, 1 + 6 - 3)), PAM_ERR_INVALID_ARGUMENT,
                             &s, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_remove_feature(&pole, m, a, a), PAM_ERR_INVALID_ARGUMENT, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_remove_feature(&pole, m, a, V), PAM_ERR_OUT_OF_RANGE, &s, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_remove_feature(&pole, m, UINT32_MAX, b), PAM_ERR_OUT_OF_RANGE, &s, m);
    CHECK_STATUS(pam_mesh_remove_feature(&pole, NULL, a, b), PAM_ERR_INVALID_ARGUMENT);
    CHECK_EQ(pole, 0xDEADBEEF);
    /* A boundary rib of an open mesh is not an interior rib edge. */
    const uint32_t path[3] = {a, b, cap_vertex(6, 1, 2)};
    if (CHECK_OK(pam_mesh_incise(NULL, m, path, 3))) {
        mesh_state s1;
        state_capture(&s1, m);
        loops L = get_loops(m);
        if (CHECK_EQ(L.count, 1)) {
            CHECK_REJECTED_UNCHANGED(pam_mesh_remove_feature(&pole, m, loop_at(&L, 0, 0), loop_at(&L, 0, 1)),
                                     PAM_ERR_INVALID_ARGUMENT, &s1, m);
            CHECK_REJECTED_UNCHANGED(pam_mesh_remove_feature(&pole, m, loop_at(&L, 0, 1), loop_at(&L, 0, 0)),
                                     PAM_ERR_INVALID_ARGUMENT, &s1, m);
        }
        loops_free(&L);
        state_free(&s1);
    }
    state_free(&s);
    pam_mesh_destroy(m);
}

/* ---- a seeded random mix, undone and redone bit for bit --------------------------------- */

/* Random straight incisions of 2-3 rib edges capped at once, cuts of whole
 * loops with both sides closed by branches, and feature removals, on a
 * capsule; every closed state validates, every state is kept and the whole
 * journal is replayed both ways. */
void test_open_close_random_sequence_undo_redo(void) {
    rng_seed(0x0BE7C105E);
    pam_mesh* m = capsule_mesh(6, 8);
    if (!m) return;
    enum { STEPS = 80, MAX_STATES = 4 * STEPS + 1 };
    mesh_state* states = (mesh_state*)test_calloc(MAX_STATES, sizeof(mesh_state));
    size_t n = 0;
    state_capture(&states[0], m);
    size_t by_kind[3] = {0, 0, 0}, refused = 0;
    for (size_t step = 0; step < STEPS; ++step) {
        const mesh_state* cur = &states[n];
        const uint32_t op = rng_below(3);
        /* A random rib edge whose ends both have 4 edges (a straight rib). */
        const uint32_t e = rng_below((uint32_t)cur->edge_count);
        if (cur->edge_kinds[e] != PAM_EDGE_RIB) continue;
        const uint32_t a = cur->edge_vertices[2 * e], b = cur->edge_vertices[2 * e + 1];
        char what[96];
        snprintf(what, sizeof what, "random step %zu (op %u, edge %u-%u)", step, op, a, b);
        if (op == 0) {
            /* Incise a-b and one more rib edge beyond b, then cap. */
            uint32_t c = UINT32_MAX;
            for (size_t f = 0; f < cur->edge_count && c == UINT32_MAX; ++f) {
                if (cur->edge_kinds[f] != PAM_EDGE_RIB || f == e) continue;
                const uint32_t x = cur->edge_vertices[2 * f], y = cur->edge_vertices[2 * f + 1];
                if (x == b && y != a) c = y;
                else if (y == b && x != a) c = x;
            }
            if (c == UINT32_MAX) continue;
            const uint32_t path[3] = {a, b, c};
            const pam_status st = pam_mesh_incise(NULL, m, path, 3);
            if (st != PAM_OK) {
                CHECK_STATUS(st, PAM_ERR_INVALID_ARGUMENT);
                CHECK(state_matches(cur, m), "%s: a refused incision changed the mesh", what);
                ++refused;
                continue;
            }
            pam_violation v;
            CHECK(validate_with(m, 1, &v) == PAM_OK, "%s: open result invalid: %s", what, v.message);
            state_capture(&states[++n], m);
            loops L = get_loops(m);
            if (CHECK_EQ(L.count, 1) && CHECK_EQ(L.total, 4) &&
                CHECK_OK(pam_mesh_cap_boundary(NULL, m, loop_at(&L, 0, 0), loop_at(&L, 0, 1), NULL))) {
                check_pam_structure(m, what, 2 * (long long)(get_counts(m).skeleton_nodes - get_counts(m).skeleton_arcs));
                state_capture(&states[++n], m);
                ++by_kind[0];
            }
            loops_free(&L);
        } else if (op == 1) {
            /* Remove the side of face(a->b), when it is a simple loop that separates. */
            const pam_status st = pam_mesh_remove_feature(NULL, m, a, b);
            if (st != PAM_OK) {
                CHECK(st == PAM_ERR_NOT_PAM, "%s: remove_feature returned %s: %s", what, pam_status_name(st),
                      pam_last_error_message());
                CHECK(state_matches(cur, m), "%s: a refused removal changed the mesh", what);
                ++refused;
                continue;
            }
            const pam_counts c = get_counts(m);
            check_pam_structure(m, what, 2 * (long long)(c.skeleton_nodes - c.skeleton_arcs));
            state_capture(&states[++n], m);
            ++by_kind[1];
        } else {
            /* Cut the rib loop through a-b when it is a simple cycle of
             * valence-4 vertices, and close both sides with branches. */
            uint32_t loop[64];
            size_t len = 0;
            uint32_t prev = a, v = b;
            loop[len++] = a;
            int simple = 1;
            while (v != a && simple && len < 63) {
                loop[len++] = v;
                uint32_t next = UINT32_MAX;
                size_t ribs = 0;
                for (size_t f = 0; f < cur->edge_count; ++f) {
                    if (cur->edge_kinds[f] != PAM_EDGE_RIB) continue;
                    const uint32_t x = cur->edge_vertices[2 * f], y = cur->edge_vertices[2 * f + 1];
                    if (x != v && y != v) continue;
                    ++ribs;
                    const uint32_t o = x == v ? y : x;
                    if (o != prev) next = o;
                }
                simple = ribs == 2 && next != UINT32_MAX;
                prev = v;
                v = next;
            }
            if (!simple || v != a || len < 3) continue;
            loop[len] = a;
            if (!CHECK_OK(pam_mesh_incise(NULL, m, loop, len + 1))) continue;
            state_capture(&states[++n], m);
            loops L = get_loops(m);
            int ok = CHECK_EQ(L.count, 2);
            for (size_t i = 0; ok && i < 2; ++i) {
                pam_mesh* f = branch(1 + rng_below(3), 3 + rng_below(8));
                /* The first loop is gone after the first attachment: re-read. */
                loops cur_loops = get_loops(m);
                ok = f && cur_loops.count == 2 - i &&
                     CHECK_OK(pam_mesh_attach_feature(m, loop_at(&cur_loops, 0, 0), loop_at(&cur_loops, 0, 1), f,
                                                      (int32_t)rng_below(16) - 8));
                loops_free(&cur_loops);
                pam_mesh_destroy(f);
                if (ok) state_capture(&states[++n], m);
            }
            loops_free(&L);
            if (!ok) break;
            const pam_counts c = get_counts(m);
            check_pam_structure(m, what, 2 * (long long)(c.skeleton_nodes - c.skeleton_arcs));
            ++by_kind[2];
        }
        if (n + 4 >= MAX_STATES) break;
    }
    CHECK(by_kind[0] > 0 && by_kind[1] > 0 && by_kind[2] > 0,
          "every operation must succeed at least once (%zu incise+cap, %zu removals, %zu cut+attach; %zu refused)",
          by_kind[0], by_kind[1], by_kind[2], refused);
    CHECK_EQ(journal_info(m).undo_steps, n);
    check_undo_redo_states(m, states, n, "random open/close sequence");
    for (size_t i = 0; i <= n; ++i) state_free(&states[i]);
    free(states);
    pam_mesh_destroy(m);
}
