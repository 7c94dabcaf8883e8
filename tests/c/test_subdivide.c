/*
 * tests/c — polar subdivision (§5) through the C ABI:
 * pam_mesh_subdivide_polar.
 *
 * One level of polar subdivision splits every quad into four quads and every
 * fan triangle into two triangles (at its pole) and two quads, so that every
 * pole keeps a fan of twice its valence and every region gets a new rib loop
 * in its middle. The checks below derive everything from what the mesh says
 * before the call: vertex count V + E + F (original ids first, then one
 * vertex per input edge in edge order, then one per input face in face
 * order), the halves of every input edge joined to its midpoint vertex and
 * labelled like it, face, pole, rib loop and skeleton counts, the skeleton's
 * leaves and cycle rank, and original vertices moved only within the input's
 * bounding box and the hull of their input star. levels = k equals k calls
 * of levels = 1 bit for bit; one call is one journal step that undoes and
 * redoes bit for bit; rejected calls (NULL, levels 0 and 7, an open PAM)
 * name the problem and change neither mesh nor journal.
 */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The call must fail with `status` and a message containing `substring`
 * (copied before any other pamesh call can replace it). */
#define CHECK_ERROR_MESSAGE(call, status, substring)                                           \
    do {                                                                                       \
        const pam_status got_ = (call);                                                        \
        char message_[512];                                                                    \
        snprintf(message_, sizeof message_, "%s", pam_last_error_message());                   \
        CHECK_STATUS(got_, status);                                                            \
        CHECK(strstr(message_, substring) != NULL, "message \"%s\" does not contain \"%s\"",   \
              message_, substring);                                                            \
    } while (0)

static pam_mesh* junction_mesh(void) {
    pam_mesh* m = NULL;
    return CHECK_OK(pam_mesh_create_junction(&m, NULL)) ? m : NULL;
}

static pam_mesh* torus_mesh(void) {
    pam_torus_options o;
    pam_torus_options_init(&o);
    o.major_segments = 8;
    o.minor_segments = 6;
    pam_mesh* m = NULL;
    return CHECK_OK(pam_mesh_create_torus(&m, &o)) ? m : NULL;
}

static pam_mesh* octahedron_mesh(void) {
    pam_mesh* m = NULL;
    return CHECK_OK(pam_mesh_create_octahedron(&m, 1.0, 2)) ? m : NULL;
}

static pam_mesh* clone_of(const pam_mesh* m) {
    pam_mesh* c = NULL;
    return CHECK_OK(pam_mesh_clone(&c, m)) ? c : NULL;
}

/* Pole ids (ascending, as pam_mesh_get_poles gives them); caller frees. */
static uint32_t* pole_ids(const pam_mesh* m, size_t* n) {
    *n = 0;
    CHECK_OK(pam_mesh_get_poles(NULL, 0, n, m));
    uint32_t* poles = (uint32_t*)test_calloc(*n, sizeof(uint32_t));
    CHECK_OK(pam_mesh_get_poles(poles, *n, n, m));
    return poles;
}

/* The number of edges at every vertex, from a captured state; caller frees. */
static uint32_t* vertex_valences(const mesh_state* s) {
    uint32_t* valence = (uint32_t*)test_calloc(s->vertex_count, sizeof(uint32_t));
    for (size_t i = 0; i < 2 * s->edge_count; ++i)
        if (s->edge_vertices[i] < s->vertex_count) ++valence[s->edge_vertices[i]];
    return valence;
}

/* Skeleton nodes of degree 1, and arcs - nodes + 1 (the cycle rank of a
 * connected skeleton). */
static void skeleton_shape(const pam_mesh* m, size_t* leaves, long long* cycle_rank) {
    size_t nodes = 0, arcs = 0;
    uint32_t* degree = skeleton_degrees(m, &nodes);
    CHECK_OK(pam_skeleton_get_arcs(NULL, 0, &arcs, m));
    *leaves = 0;
    for (size_t i = 0; i < nodes; ++i) *leaves += degree[i] == 1;
    *cycle_rank = (long long)arcs - (long long)nodes + 1;
    free(degree);
}

/* Checks `after` (the result of one level) against `before` (the input's
 * captured state and counts). `euler` is V - E + F of both. */
static void check_one_level(const mesh_state* before, const pam_counts* c0, const pam_mesh* before_mesh,
                            const pam_mesh* after, const char* what, long long euler) {
    check_pam_structure(after, what, euler);
    const pam_counts c1 = get_counts(after);
    const size_t V = before->vertex_count, E = before->edge_count, F = before->face_count;

    /* Faces: each quad -> 4 quads; each fan triangle -> 2 triangles + 2 quads. */
    CHECK(c1.faces == 4 * c0->quads + 4 * c0->triangles, "%s: %zu faces from %zu quads and %zu triangles",
          what, c1.faces, c0->quads, c0->triangles);
    CHECK(c1.quads == 4 * c0->quads + 2 * c0->triangles, "%s: %zu quads from %zu quads and %zu triangles",
          what, c1.quads, c0->quads, c0->triangles);
    CHECK(c1.triangles == 2 * c0->triangles, "%s: %zu triangles from %zu", what, c1.triangles, c0->triangles);
    CHECK(c1.vertices == V + E + F, "%s: %zu vertices, expected V + E + F = %zu", what, c1.vertices,
          V + E + F);

    /* Regions and the skeleton: a new rib loop inside every region, so each
     * region becomes two and each arc two, with the same topology. */
    CHECK(c1.rib_loops == c0->rib_loops + c0->regions, "%s: %zu rib loops, expected %zu + %zu", what,
          c1.rib_loops, c0->rib_loops, c0->regions);
    CHECK_EQ(c1.regions, 2 * c0->regions);
    CHECK_EQ(c1.polar_regions, c0->polar_regions);
    CHECK_EQ(c1.annular_regions, c0->annular_regions + c0->regions);
    CHECK_EQ(c1.skeleton_nodes, c0->skeleton_nodes + c0->regions);
    CHECK_EQ(c1.skeleton_arcs, 2 * c0->skeleton_arcs);
    size_t leaves0 = 0, leaves1 = 0;
    long long rank0 = 0, rank1 = 0;
    skeleton_shape(before_mesh, &leaves0, &rank0);
    skeleton_shape(after, &leaves1, &rank1);
    CHECK(leaves1 == leaves0, "%s: %zu skeleton leaves, the input had %zu", what, leaves1, leaves0);
    CHECK(rank1 == rank0, "%s: skeleton cycle rank %lld, the input had %lld", what, rank1, rank0);

    mesh_state s;
    if (!state_capture(&s, after)) return;

    /* Poles keep their ids and double their valence. */
    size_t np0 = 0, np1 = 0;
    uint32_t* poles0 = pole_ids(before_mesh, &np0);
    uint32_t* poles1 = pole_ids(after, &np1);
    CHECK(np1 == np0, "%s: %zu poles, the input had %zu", what, np1, np0);
    CHECK_EQ(c1.poles, c0->poles);
    uint32_t* valence0 = vertex_valences(before);
    uint32_t* valence1 = vertex_valences(&s);
    size_t pole_failures = 0;
    for (size_t i = 0; i < np0 && i < np1; ++i) {
        if (poles1[i] != poles0[i] || poles0[i] >= V || poles1[i] >= s.vertex_count) {
            ++pole_failures;
            continue;
        }
        if (valence1[poles1[i]] != 2 * valence0[poles0[i]]) {
            if (!pole_failures)
                CHECK(0, "%s: pole %u has valence %u, the input's %u", what, poles1[i], valence1[poles1[i]],
                      valence0[poles0[i]]);
            ++pole_failures;
        }
    }
    CHECK_EQ(pole_failures, 0);

    /* Input edge e = (a, b) of kind k: new vertex V + e is joined to a and b
     * by edges of kind k. Input face f: new vertex V + E + f is joined to the
     * midpoint vertex of every edge of f. */
    size_t half_failures = 0, face_point_failures = 0;
    if (s.vertex_count == V + E + F) {
        for (size_t e = 0; e < E; ++e) {
            const uint32_t mid = (uint32_t)(V + e);
            for (int k = 0; k < 2; ++k) {
                uint32_t half = UINT32_MAX;
                if (pam_mesh_find_edge(&half, after, before->edge_vertices[2 * e + k], mid) != PAM_OK ||
                    half >= s.edge_count || s.edge_kinds[half] != before->edge_kinds[e]) {
                    if (!half_failures)
                        CHECK(0, "%s: half %d of input edge %zu (%u-%u) is missing or relabelled", what, k, e,
                              before->edge_vertices[2 * e], before->edge_vertices[2 * e + 1]);
                    ++half_failures;
                }
            }
        }
        size_t corner = 0;
        for (size_t f = 0; f < F; ++f) {
            const uint32_t n = before->sizes[f];
            for (uint32_t i = 0; i < n; ++i) {
                uint32_t e = UINT32_MAX, spoke = UINT32_MAX;
                const uint32_t a = before->indices[corner + i], b = before->indices[corner + (i + 1) % n];
                if (pam_mesh_find_edge(&e, before_mesh, a, b) != PAM_OK ||
                    pam_mesh_find_edge(&spoke, after, (uint32_t)(V + E + f), (uint32_t)(V + e)) != PAM_OK) {
                    if (!face_point_failures)
                        CHECK(0, "%s: the point of face %zu is not joined to the midpoint of %u-%u", what,
                              f, a, b);
                    ++face_point_failures;
                }
            }
            corner += n;
        }
    }
    CHECK_EQ(half_failures, 0);
    CHECK_EQ(face_point_failures, 0);

    /* Original vertices move, but stay within the input's bounding box and
     * within their input star (the farthest vertex of a face they touch). */
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t v = 0; v < V; ++v)
        for (int k = 0; k < 3; ++k) {
            lo[k] = fmin(lo[k], before->positions[3 * v + k]);
            hi[k] = fmax(hi[k], before->positions[3 * v + k]);
        }
    const double diagonal = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                 (hi[2] - lo[2]) * (hi[2] - lo[2]));
    const double slack = 1e-12 * diagonal;
    double* reach = (double*)test_calloc(V, sizeof(double));
    size_t corner = 0;
    for (size_t f = 0; f < F; ++f) {
        const uint32_t n = before->sizes[f];
        for (uint32_t i = 0; i < n; ++i)
            for (uint32_t j = 0; j < n; ++j) {
                const uint32_t a = before->indices[corner + i], b = before->indices[corner + j];
                double d2 = 0;
                for (int k = 0; k < 3; ++k) {
                    const double d = before->positions[3 * a + k] - before->positions[3 * b + k];
                    d2 += d * d;
                }
                reach[a] = fmax(reach[a], sqrt(d2));
            }
        corner += n;
    }
    size_t outside_box = 0, too_far = 0, moved = 0;
    for (size_t v = 0; v < V && v < s.vertex_count; ++v) {
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
            const double x = s.positions[3 * v + k];
            outside_box += x < lo[k] - slack || x > hi[k] + slack;
            const double d = x - before->positions[3 * v + k];
            d2 += d * d;
        }
        too_far += sqrt(d2) > reach[v] + slack;
        moved += d2 > 0;
    }
    CHECK(outside_box == 0, "%s: %zu coordinates of original vertices left the input's bounding box", what,
          outside_box);
    CHECK(too_far == 0, "%s: %zu original vertices moved beyond their input star", what, too_far);
    CHECK(moved > 0, "%s: no original vertex moved (no smoothing)", what);
    /* The poles are smoothed too. */
    for (size_t i = 0; i < np0 && poles0[i] < V && poles0[i] < s.vertex_count; ++i)
        CHECK(memcmp(&s.positions[3 * poles0[i]], &before->positions[3 * poles0[i]], 3 * sizeof(double)) != 0,
              "%s: pole %u did not move", what, poles0[i]);

    free(reach);
    free(valence0);
    free(valence1);
    free(poles0);
    free(poles1);
    state_free(&s);
}

/* Subdivides a clone of `m` once and checks the result against `m`. */
static void check_subdivide_once(const pam_mesh* m, const char* what, long long euler) {
    mesh_state before;
    if (!state_capture(&before, m)) return;
    const pam_counts c0 = get_counts(m);
    pam_mesh* out = clone_of(m);
    if (out && CHECK_OK(pam_mesh_subdivide_polar(out, 1))) {
        check_one_level(&before, &c0, m, out, what, euler);
        CHECK_EQ(journal_info(out).undo_steps, 1);
    }
    pam_mesh_destroy(out);
    state_free(&before);
}

void test_subdivide_capsule(void) {
    static const uint32_t sizes[][2] = {{4, 8}, {1, 3}, {2, 5}};
    for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; ++i) {
        pam_mesh* m = capsule_mesh(sizes[i][0], sizes[i][1]);
        if (!m) continue;
        char what[64];
        snprintf(what, sizeof what, "capsule %ux%u subdivided once", sizes[i][0], sizes[i][1]);
        check_subdivide_once(m, what, 2);
        pam_mesh_destroy(m);
    }
    /* The 4x8 capsule in closed form: 16 triangles and 24 quads become 32
     * triangles and 128 quads; 2 poles of valence 16; 4 + 5 = 9 rib loops. */
    pam_mesh* m = capsule_mesh(4, 8);
    if (m && CHECK_OK(pam_mesh_subdivide_polar(m, 1))) {
        const pam_counts c = get_counts(m);
        CHECK_EQ(c.faces, 160);
        CHECK_EQ(c.triangles, 32);
        CHECK_EQ(c.quads, 128);
        CHECK_EQ(c.poles, 2);
        CHECK_EQ(c.rib_loops, 9);
        CHECK_EQ(c.regions, 10);
        CHECK_EQ(c.skeleton_nodes, 11);
        CHECK_EQ(c.skeleton_arcs, 10);
    }
    pam_mesh_destroy(m);
}

void test_subdivide_other_fixtures(void) {
    pam_mesh* j = junction_mesh();
    if (j) {
        CHECK_EQ(get_counts(j).poles, 3);
        check_subdivide_once(j, "junction subdivided once", 2);
    }
    pam_mesh_destroy(j);
    pam_mesh* t = torus_mesh();
    if (t) {
        check_subdivide_once(t, "torus subdivided once", 0);
        /* No poles, genus 1, still a cycle: also after two levels. */
        if (CHECK_OK(pam_mesh_subdivide_polar(t, 2))) {
            check_pam_structure(t, "torus subdivided twice", 0);
            const pam_counts c = get_counts(t);
            CHECK_EQ(c.poles, 0);
            CHECK_EQ(c.triangles, 0);
            CHECK_EQ(c.faces, 16 * 48);
            CHECK_EQ((long long)c.vertices - (long long)c.edges + (long long)c.faces, 0);
            CHECK_EQ(c.skeleton_arcs, c.skeleton_nodes);
        }
    }
    pam_mesh_destroy(t);
    /* No quads at all: the labelling of the result comes from its triangles. */
    pam_mesh* o = octahedron_mesh();
    if (o) check_subdivide_once(o, "octahedron subdivided once", 2);
    pam_mesh_destroy(o);
}

void test_subdivide_levels_compose(void) {
    pam_mesh* fixtures[2] = {capsule_mesh(4, 8), junction_mesh()};
    const char* names[2] = {"capsule 4x8", "junction"};
    for (int i = 0; i < 2; ++i) {
        pam_mesh* m = fixtures[i];
        if (!m) continue;
        pam_mesh* twice = clone_of(m);
        pam_mesh* at_once = clone_of(m);
        if (twice && at_once && CHECK_OK(pam_mesh_subdivide_polar(twice, 1)) &&
            CHECK_OK(pam_mesh_subdivide_polar(twice, 1)) && CHECK_OK(pam_mesh_subdivide_polar(at_once, 2))) {
            const pam_counts a = get_counts(twice), b = get_counts(at_once);
            CHECK(memcmp(&a, &b, sizeof a) == 0, "%s: levels = 2 and two calls give different counts",
                  names[i]);
            mesh_state sa, sb;
            if (state_capture(&sa, twice) && state_capture(&sb, at_once))
                CHECK(state_equal(&sa, &sb), "%s: levels = 2 is not bit-identical to two calls of levels = 1",
                      names[i]);
            state_free(&sa);
            state_free(&sb);
            CHECK_EQ(journal_info(twice).undo_steps, 2);
            CHECK_EQ(journal_info(at_once).undo_steps, 1);
            /* Face count grows by 4 per level. */
            const pam_counts c0 = get_counts(m);
            CHECK_EQ(b.faces, 16 * c0.faces);
            CHECK_EQ(b.poles, c0.poles);
            check_pam_structure(at_once, names[i], 2);
        }
        pam_mesh_destroy(twice);
        pam_mesh_destroy(at_once);
        pam_mesh_destroy(m);
    }
}

void test_subdivide_level_range(void) {
    /* levels = 6, the maximum, on the smallest capsule: 6 * 4^6 faces. */
    pam_mesh* m = capsule_mesh(1, 3);
    if (m && CHECK_OK(pam_mesh_subdivide_polar(m, 6))) {
        const pam_counts c = get_counts(m);
        CHECK_EQ(c.faces, 6 * 4096);
        CHECK_EQ(c.triangles, 6 * 64);
        CHECK_EQ(c.poles, 2);
        CHECK_EQ(c.rib_loops, 128 - 1); /* loops + regions per level: 1, 3, 7, ..., 127 */
        CHECK_EQ(journal_info(m).undo_steps, 1);
        CHECK_OK(pam_mesh_validate(NULL, m, NULL));
        size_t np = 0;
        uint32_t* poles = pole_ids(m, &np);
        mesh_state s;
        if (np == 2 && state_capture(&s, m)) {
            uint32_t* valence = vertex_valences(&s);
            CHECK_EQ(valence[poles[0]], 3 * 64);
            CHECK_EQ(valence[poles[1]], 3 * 64);
            free(valence);
            state_free(&s);
        }
        free(poles);
    }
    pam_mesh_destroy(m);
}

void test_subdivide_undo_redo(void) {
    pam_mesh* m = capsule_mesh(4, 8);
    if (!m) return;
    /* A step before, so undo has something to stop at. */
    const uint32_t id = 3;
    const double p[3] = {1.25, 0.5, -0.75};
    CHECK_OK(pam_mesh_set_positions(m, &id, 1, p));
    mesh_state s0, s1;
    const pam_counts c0 = get_counts(m);
    state_capture(&s0, m);
    if (CHECK_OK(pam_mesh_subdivide_polar(m, 1))) {
        state_capture(&s1, m);
        const pam_counts c1 = get_counts(m);
        CHECK_EQ(journal_info(m).undo_steps, 2);
        CHECK_OK(pam_journal_undo(m));
        CHECK(state_matches(&s0, m), "undo of a subdivision is not bit-identical");
        const pam_counts cu = get_counts(m);
        CHECK(memcmp(&cu, &c0, sizeof cu) == 0, "undo of a subdivision changed the counts");
        CHECK_EQ(journal_info(m).undo_steps, 1);
        CHECK_EQ(journal_info(m).redo_steps, 1);
        check_pam_structure(m, "capsule after undoing a subdivision", 2);
        CHECK_OK(pam_journal_redo(m));
        CHECK(state_matches(&s1, m), "redo of a subdivision is not bit-identical");
        const pam_counts cr = get_counts(m);
        CHECK(memcmp(&cr, &c1, sizeof cr) == 0, "redo of a subdivision changed the counts");
        CHECK_EQ(journal_info(m).redo_steps, 0);
        /* Twice round, and through the earlier step too. */
        CHECK_OK(pam_journal_undo(m));
        CHECK_OK(pam_journal_undo(m));
        CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
        CHECK_OK(pam_journal_redo(m));
        CHECK(state_matches(&s0, m), "second redo to the state before subdivision");
        CHECK_OK(pam_journal_redo(m));
        CHECK(state_matches(&s1, m), "second redo of the subdivision");
        /* A subdivision inside a group folds with the other edits. */
        CHECK_OK(pam_journal_begin_group(m, "refine and smooth"));
        CHECK_OK(pam_mesh_set_positions(m, &id, 1, p));
        CHECK_OK(pam_mesh_subdivide_polar(m, 1));
        CHECK_OK(pam_journal_end_group(m));
        CHECK_EQ(journal_info(m).undo_steps, 3);
        CHECK_OK(pam_journal_undo(m));
        CHECK(state_matches(&s1, m), "undo of a group holding a subdivision");
        state_free(&s1);
    }
    state_free(&s0);
    pam_mesh_destroy(m);
}

void test_subdivide_errors_change_nothing(void) {
    CHECK_ERROR_MESSAGE(pam_mesh_subdivide_polar(NULL, 1), PAM_ERR_INVALID_ARGUMENT, "mesh is NULL");
    CHECK_ERROR_MESSAGE(pam_mesh_subdivide_polar(NULL, 1), PAM_ERR_INVALID_ARGUMENT,
                        "pam_mesh_subdivide_polar");

    pam_mesh* m = capsule_mesh(4, 8);
    if (!m) return;
    mesh_state s;
    state_capture(&s, m);
    const uint32_t bad_levels[] = {0, 7, 100, UINT32_MAX};
    for (size_t i = 0; i < sizeof bad_levels / sizeof bad_levels[0]; ++i) {
        const pam_journal_info before = journal_info(m);
        CHECK_ERROR_MESSAGE(pam_mesh_subdivide_polar(m, bad_levels[i]), PAM_ERR_INVALID_ARGUMENT,
                            "levels must be between 1 and 6");
        CHECK(state_matches(&s, m), "levels = %u changed the mesh", bad_levels[i]);
        const pam_journal_info after = journal_info(m);
        CHECK(journal_same(&before, &after), "levels = %u changed the journal", bad_levels[i]);
    }
    state_free(&s);

    /* An open PAM (an incision of two rib edges on loop 1). */
    const uint32_t path[3] = {cap_vertex(8, 1, 0), cap_vertex(8, 1, 1), cap_vertex(8, 1, 2)};
    if (CHECK_OK(pam_mesh_incise(NULL, m, path, 3))) {
        check_open_pam(m, "incised capsule");
        state_capture(&s, m);
        const pam_counts c0 = get_counts(m);
        const pam_journal_info before = journal_info(m);
        CHECK_ERROR_MESSAGE(pam_mesh_subdivide_polar(m, 1), PAM_ERR_NOT_PAM, "needs a closed, valid PAM");
        CHECK_ERROR_MESSAGE(pam_mesh_subdivide_polar(m, 3), PAM_ERR_NOT_PAM, "pam_mesh_subdivide_polar");
        CHECK(state_matches(&s, m), "subdividing an open PAM changed it");
        const pam_counts c1 = get_counts(m);
        CHECK(memcmp(&c0, &c1, sizeof c0) == 0, "subdividing an open PAM changed its counts");
        const pam_journal_info after = journal_info(m);
        CHECK(journal_same(&before, &after), "subdividing an open PAM changed the journal");
        CHECK_EQ(after.undo_steps, 1);
        /* The incision still undoes to the closed capsule, which subdivides. */
        CHECK_OK(pam_journal_undo(m));
        CHECK_OK(pam_mesh_validate(NULL, m, NULL));
        CHECK_OK(pam_mesh_subdivide_polar(m, 1));
        state_free(&s);
    }
    pam_mesh_destroy(m);
}
