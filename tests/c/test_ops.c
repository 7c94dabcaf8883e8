/*
 * tests/c — the primitive operations of §3.1 through the C ABI:
 * pam_mesh_refine_region (Figure 5a) and pam_mesh_refine_coregion
 * (Figure 5b). Every region and every co-region of every fixture is refined
 * on a fresh mesh and checked from the outside: validity and the full
 * structural check, the exact growth of every count, the appended vertex
 * range, where each new vertex sits, an unchanged skeleton shape (co-region),
 * pole valences, one journal step, and bit-identical undo/redo. Rejected
 * calls must leave the mesh and the journal untouched.
 *
 * Their inverses, pam_mesh_contract_region and pam_mesh_contract_coregion,
 * are run on every region and co-region too: each call either contracts
 * (then the result is predicted from the old mesh — which vertices merge
 * where, every face and edge, the renumbering of faces — and undo/redo are
 * exact) or is refused with PAM_ERR_NOT_PAM and changes nothing.
 */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef pam_status (*refine_fn)(uint32_t*, size_t*, pam_mesh*, uint32_t, double);

/* ---- the fixtures --------------------------------------------------------- */

typedef struct fixture {
    const char* name;
    long long euler; /* V - E + F */
    pam_status (*make)(pam_mesh** out);
    /* How many regions and co-regions contraction must refuse (each tried on
     * a fresh mesh), from §3.1: a fan with no ring of quads beyond it has
     * nothing to become the new fan, and a co-region crossing a rib loop of
     * three vertices would leave a loop of two. */
    size_t refused_regions, refused_coregions;
} fixture;

static pam_status make_capsule(pam_mesh** out) { return pam_mesh_create_capsule(out, NULL); }

static pam_status make_capsule_1x5(pam_mesh** out) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = 1;
    o.spines = 5;
    return pam_mesh_create_capsule(out, &o);
}

/* Two rib loops: the fans have a ring beyond them. */
static pam_status make_capsule_2x8(pam_mesh** out) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = 2;
    o.spines = 8;
    return pam_mesh_create_capsule(out, &o);
}

/* Three spines: every rib loop has three vertices, the fewest allowed. */
static pam_status make_capsule_3x3(pam_mesh** out) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = 3;
    o.spines = 3;
    return pam_mesh_create_capsule(out, &o);
}

static pam_status make_torus(pam_mesh** out) { return pam_mesh_create_torus(out, NULL); }

static pam_status make_torus_along_z(pam_mesh** out) {
    pam_torus_options o;
    pam_torus_options_init(&o);
    o.major_segments = 5;
    o.minor_segments = 7;
    o.ribs_around_tube = 0;
    return pam_mesh_create_torus(out, &o);
}

static pam_status make_octahedron(pam_mesh** out) { return pam_mesh_create_octahedron(out, 1.0, 2); }

static pam_status make_octahedron_x(pam_mesh** out) { return pam_mesh_create_octahedron(out, 2.0, 0); }

static pam_status make_junction(pam_mesh** out) { return pam_mesh_create_junction(out, NULL); }

static pam_status make_junction_1x1(pam_mesh** out) {
    pam_junction_options o;
    pam_junction_options_init(&o);
    o.arc_vertices = 1;
    o.loops_per_branch = 1;
    return pam_mesh_create_junction(out, &o);
}

static const fixture k_fixtures[] = {
    /* 4 loops of 8: every ring and fan merges, every co-region leaves 7 spines. */
    {"capsule", 2, make_capsule, 0, 0},
    /* One loop: both fans face each other, no ring beyond. */
    {"capsule 1x5", 2, make_capsule_1x5, 2, 0},
    {"capsule 2x8", 2, make_capsule_2x8, 0, 0},
    /* Loops of 3 vertices: no co-region can go. */
    {"capsule 3x3", 2, make_capsule_3x3, 0, 3},
    /* 16 rib loops of 8 vertices; along z 7 loops of 5. */
    {"torus", 0, make_torus, 0, 0},
    {"torus along z", 0, make_torus_along_z, 0, 0},
    /* One loop of 4 between two fans: the fans are refused; a co-region
     * leaves the triangular bipyramid. */
    {"octahedron", 2, make_octahedron, 2, 0},
    {"octahedron x", 2, make_octahedron_x, 2, 0},
    {"junction", 2, make_junction, 0, 0},
    {"junction 1x1", 2, make_junction_1x1, 0, 0},
};
#define FIXTURE_COUNT (sizeof k_fixtures / sizeof k_fixtures[0])

/* ---- everything the checks need to know about a mesh ----------------------- */

typedef struct layout {
    mesh_state s;
    pam_counts c;
    size_t* face_offset;     /* [F] first corner of each face in s.indices */
    uint32_t* face_region;   /* [F] */
    uint32_t* face_coregion; /* [F] */
    uint8_t* region_kind;    /* [regions] */
    uint8_t* is_pole;        /* [V] */
    uint32_t* poles;         /* [poles] */
    uint32_t* valence;       /* [V] edges at each vertex */
    uint32_t* vertex_node;   /* [V] */
    uint8_t* node_kind;      /* [nodes] */
    uint32_t* arcs;          /* [2 * arcs] */
} layout;

static void layout_free(layout* L) {
    state_free(&L->s);
    free(L->face_offset);
    free(L->face_region);
    free(L->face_coregion);
    free(L->region_kind);
    free(L->is_pole);
    free(L->poles);
    free(L->valence);
    free(L->vertex_node);
    free(L->node_kind);
    free(L->arcs);
    memset(L, 0, sizeof *L);
}

static int layout_capture(layout* L, const pam_mesh* m) {
    memset(L, 0, sizeof *L);
    if (!state_capture(&L->s, m)) return 0;
    L->c = get_counts(m);
    const size_t V = L->s.vertex_count, F = L->s.face_count, E = L->s.edge_count;
    size_t n = 0;
    L->face_offset = (size_t*)test_calloc(F, sizeof(size_t));
    for (size_t f = 1; f < F; ++f) L->face_offset[f] = L->face_offset[f - 1] + L->s.sizes[f - 1];
    L->face_region = (uint32_t*)test_calloc(F, sizeof(uint32_t));
    L->face_coregion = (uint32_t*)test_calloc(F, sizeof(uint32_t));
    L->region_kind = (uint8_t*)test_calloc(L->c.regions, 1);
    L->is_pole = (uint8_t*)test_calloc(V, 1);
    L->poles = (uint32_t*)test_calloc(L->c.poles, sizeof(uint32_t));
    L->valence = (uint32_t*)test_calloc(V, sizeof(uint32_t));
    L->vertex_node = (uint32_t*)test_calloc(V, sizeof(uint32_t));
    L->node_kind = (uint8_t*)test_calloc(L->c.skeleton_nodes, 1);
    L->arcs = (uint32_t*)test_calloc(2 * L->c.skeleton_arcs, sizeof(uint32_t));
    int ok = CHECK_OK(pam_mesh_get_face_regions(L->face_region, F, &n, m)) &&
             CHECK_OK(pam_mesh_get_face_coregions(L->face_coregion, F, &n, m)) &&
             CHECK_OK(pam_mesh_get_region_kinds(L->region_kind, L->c.regions, &n, m)) &&
             CHECK_OK(pam_mesh_get_poles(L->poles, L->c.poles, &n, m)) &&
             CHECK_OK(pam_skeleton_get_vertex_nodes(L->vertex_node, V, &n, m)) &&
             CHECK_OK(pam_skeleton_get_nodes(NULL, L->node_kind, L->c.skeleton_nodes, &n, m)) &&
             CHECK_OK(pam_skeleton_get_arcs(L->arcs, L->c.skeleton_arcs, &n, m));
    for (size_t i = 0; ok && i < L->c.poles; ++i)
        if (L->poles[i] < V) L->is_pole[L->poles[i]] = 1;
    for (size_t e = 0; e < E; ++e)
        for (int k = 0; k < 2; ++k)
            if (L->s.edge_vertices[2 * e + k] < V) ++L->valence[L->s.edge_vertices[2 * e + k]];
    return ok;
}

/* The edge (a, b) of a captured state, or -1. */
static long long state_edge(const mesh_state* s, uint32_t a, uint32_t b) {
    for (size_t e = 0; e < s->edge_count; ++e) {
        const uint32_t x = s->edge_vertices[2 * e], y = s->edge_vertices[2 * e + 1];
        if ((x == a && y == b) || (x == b && y == a)) return (long long)e;
    }
    return -1;
}

/* The neighbours of v across edges of `kind` (at most `capacity`); returns
 * how many there are. */
static size_t neighbours(const mesh_state* s, uint32_t v, uint8_t kind, uint32_t* out, size_t capacity) {
    size_t n = 0;
    for (size_t e = 0; e < s->edge_count; ++e) {
        if (s->edge_kinds[e] != kind) continue;
        const uint32_t x = s->edge_vertices[2 * e], y = s->edge_vertices[2 * e + 1];
        if (x != v && y != v) continue;
        if (n < capacity) out[n] = x == v ? y : x;
        ++n;
    }
    return n;
}

/* Which end of the old edge (a, b) a new vertex at p sits t from: 0 for a
 * (p = a + t (b - a)), 1 for b, 2 when both fit (t = 1/2), -1 for neither. */
static int placement(const double* positions, uint32_t a, uint32_t b, const double* p, double t) {
    const double* pa = positions + 3 * (size_t)a;
    const double* pb = positions + 3 * (size_t)b;
    int from_a = 1, from_b = 1;
    for (int k = 0; k < 3; ++k) {
        const double scale = 1.0 + fabs(pa[k]) + fabs(pb[k]);
        from_a &= fabs(p[k] - (pa[k] + t * (pb[k] - pa[k]))) <= 1e-12 * scale;
        from_b &= fabs(p[k] - (pb[k] + t * (pa[k] - pb[k]))) <= 1e-12 * scale;
    }
    return from_a && from_b ? 2 : from_a ? 0 : from_b ? 1 : -1;
}

static int counts_equal(const pam_counts* a, const pam_counts* b) {
    return a->vertices == b->vertices && a->edges == b->edges && a->faces == b->faces &&
           a->triangles == b->triangles && a->quads == b->quads && a->rib_edges == b->rib_edges &&
           a->spine_edges == b->spine_edges && a->poles == b->poles && a->regions == b->regions &&
           a->polar_regions == b->polar_regions && a->annular_regions == b->annular_regions &&
           a->coregions == b->coregions && a->rib_loops == b->rib_loops &&
           a->skeleton_nodes == b->skeleton_nodes && a->skeleton_arcs == b->skeleton_arcs;
}

/* Expected growth of every count. */
typedef struct growth {
    long long vertices, edges, faces, triangles, quads, rib_edges, spine_edges, regions,
        polar_regions, annular_regions, coregions, rib_loops, skeleton_nodes, skeleton_arcs;
} growth;

static void check_growth(const pam_counts* b, const pam_counts* a, const growth* g, const char* what) {
#define GROW(field)                                                                            \
    CHECK((long long)a->field - (long long)b->field == g->field, "%s: " #field " %zu -> %zu, expected %+lld", \
          what, b->field, a->field, g->field)
    GROW(vertices);
    GROW(edges);
    GROW(faces);
    GROW(triangles);
    GROW(quads);
    GROW(rib_edges);
    GROW(spine_edges);
    GROW(regions);
    GROW(polar_regions);
    GROW(annular_regions);
    GROW(coregions);
    GROW(rib_loops);
    GROW(skeleton_nodes);
    GROW(skeleton_arcs);
#undef GROW
    CHECK(a->poles == b->poles, "%s: poles %zu -> %zu", what, b->poles, a->poles);
}

/* After a successful refinement from state `b` to `a` (one journal step on
 * top of `j0`): undo gives b exactly, redo gives a exactly. */
static void check_undo_redo(pam_mesh* m, const layout* b, const layout* a, const pam_journal_info* j0,
                            const char* what) {
    const pam_journal_info j1 = journal_info(m);
    CHECK(j1.undo_steps == j0->undo_steps + 1 && j1.redo_steps == 0,
          "%s: journal %zu/%zu -> %zu/%zu, expected one new step and no redo", what, j0->undo_steps,
          j0->redo_steps, j1.undo_steps, j1.redo_steps);
    CHECK(j1.bytes > j0->bytes, "%s: the step holds no bytes (%zu -> %zu)", what, j0->bytes, j1.bytes);
    if (!CHECK_OK(pam_journal_undo(m))) return;
    CHECK(state_matches(&b->s, m), "%s: undo is not bit-identical", what);
    pam_counts c = get_counts(m);
    CHECK(counts_equal(&c, &b->c), "%s: undo did not restore the counts", what);
    CHECK_EQ(journal_info(m).redo_steps, 1);
    if (!CHECK_OK(pam_journal_redo(m))) return;
    CHECK(state_matches(&a->s, m), "%s: redo is not bit-identical", what);
    c = get_counts(m);
    CHECK(counts_equal(&c, &a->c), "%s: redo did not restore the counts", what);
    check_pam_structure(m, what, (long long)a->s.vertex_count - (long long)a->s.edge_count +
                                     (long long)a->s.face_count);
}

/* ---- region refinement ----------------------------------------------------- */

/* Refines the region of `face` and checks everything; returns 1 when the
 * call succeeded. */
static int check_refine_region(pam_mesh* m, uint32_t face, double t, const char* what, long long euler) {
    layout b, a;
    if (!layout_capture(&b, m)) {
        layout_free(&b);
        return 0;
    }
    const size_t V0 = b.s.vertex_count, F0 = b.s.face_count;
    const uint32_t region = b.face_region[face];
    const int polar = b.region_kind[region] == PAM_REGION_POLAR;
    size_t n = 0;
    uint32_t smallest = UINT32_MAX; /* the region's smallest vertex id */
    for (size_t f = 0; f < F0; ++f) {
        if (b.face_region[f] != region) continue;
        ++n;
        for (uint32_t i = 0; i < b.s.sizes[f]; ++i) {
            const uint32_t v = b.s.indices[b.face_offset[f] + i];
            if (v < smallest) smallest = v;
        }
    }
    const pam_journal_info j0 = journal_info(m);

    uint32_t first = UINT32_MAX;
    size_t count = (size_t)-1;
    const int ok = CHECK_OK(pam_mesh_refine_region(&first, &count, m, face, t));
    if (!ok) {
        CHECK(state_matches(&b.s, m), "%s: a failed refinement changed the mesh", what);
        layout_free(&b);
        return 0;
    }
    CHECK(first == V0, "%s: first new vertex %u, expected %zu (appended)", what, first, V0);
    CHECK(count == n, "%s: %zu new vertices, expected one per face of the region (%zu)", what, count, n);
    check_pam_structure(m, what, euler);
    if (!layout_capture(&a, m)) {
        layout_free(&a);
        layout_free(&b);
        return 1;
    }
    const growth g = {
        .vertices = (long long)n, .edges = 2 * (long long)n, .faces = (long long)n, .triangles = 0,
        .quads = (long long)n, .rib_edges = (long long)n, .spine_edges = (long long)n, .regions = 1,
        .polar_regions = 0, .annular_regions = 1, .coregions = 0, .rib_loops = 1,
        .skeleton_nodes = 1, .skeleton_arcs = 1,
    };
    check_growth(&b.c, &a.c, &g, what);
    CHECK(a.s.vertex_count == V0 + count, "%s: %zu vertices after adding %zu to %zu", what,
          a.s.vertex_count, count, V0);
    CHECK(memcmp(a.s.positions, b.s.positions, 3 * V0 * sizeof(double)) == 0,
          "%s: an existing vertex moved", what);
    CHECK(a.c.poles == b.c.poles && memcmp(a.poles, b.poles, b.c.poles * sizeof(uint32_t)) == 0,
          "%s: the poles changed", what);
    /* Old vertices keep their valence: the end of a split spine trades it
     * for the half leading to the new vertex. */
    size_t valence_failures = 0;
    for (size_t v = 0; v < V0; ++v) valence_failures += a.valence[v] != b.valence[v];
    CHECK(valence_failures == 0, "%s: %zu old vertices changed valence", what, valence_failures);

    /* Each new vertex splits an old spine of the region at t, measured from
     * the rib loop (polar) or from the side holding the region's smallest
     * vertex id (annular); its two ribs join it to other new vertices, and
     * all of them form one new simple rib loop. */
    size_t placement_failures = 0, link_failures = 0, loop_failures = 0;
    const uint32_t new_node = count ? a.vertex_node[first] : 0;
    for (size_t i = 0; i < count && first == V0; ++i) {
        const uint32_t v = (uint32_t)(V0 + i);
        uint32_t sp[8], rb[8];
        const size_t ns = neighbours(&a.s, v, PAM_EDGE_SPINE, sp, 8);
        const size_t nr = neighbours(&a.s, v, PAM_EDGE_RIB, rb, 8);
        if (ns != 2 || nr != 2 || sp[0] >= V0 || sp[1] >= V0 || rb[0] < V0 || rb[1] < V0) {
            ++link_failures;
            continue;
        }
        const long long old = state_edge(&b.s, sp[0], sp[1]);
        if (old < 0 || b.s.edge_kinds[old] != PAM_EDGE_SPINE) {
            ++link_failures;
            continue;
        }
        const int end = placement(b.s.positions, sp[0], sp[1], a.s.positions + 3 * (size_t)v, t);
        if (end < 0) {
            ++placement_failures;
            continue;
        }
        if (end == 2) continue; /* t = 1/2: both ends fit */
        const uint32_t from = sp[end], to = sp[1 - end];
        if (polar) {
            placement_failures += b.is_pole[from] || !b.is_pole[to];
        } else if (b.vertex_node[sp[0]] != b.vertex_node[sp[1]]) {
            placement_failures += b.vertex_node[from] != b.vertex_node[smallest];
        }
    }
    CHECK(link_failures == 0, "%s: %zu new vertices not on an old spine between two new ribs", what,
          link_failures);
    CHECK(placement_failures == 0, "%s: %zu new vertices not at t = %g from the right side", what,
          placement_failures, t);
    for (size_t i = 0; i < count && first == V0; ++i)
        loop_failures += a.vertex_node[V0 + i] != new_node;
    CHECK(loop_failures == 0, "%s: the new vertices are not one rib loop", what);
    CHECK(new_node < a.c.rib_loops && a.node_kind[new_node] == PAM_NODE_LOOP,
          "%s: the new rib loop is node %u of kind %u", what, new_node,
          new_node < a.c.skeleton_nodes ? a.node_kind[new_node] : 255u);

    check_undo_redo(m, &b, &a, &j0, what);
    layout_free(&a);
    layout_free(&b);
    return 1;
}

/* ---- co-region refinement -------------------------------------------------- */

static int check_refine_coregion(pam_mesh* m, uint32_t face, double t, const char* what, long long euler) {
    layout b, a;
    if (!layout_capture(&b, m)) {
        layout_free(&b);
        return 0;
    }
    const size_t V0 = b.s.vertex_count, F0 = b.s.face_count, E0 = b.s.edge_count;
    const uint32_t coregion = b.face_coregion[face];
    /* Faces, triangles, ribs, and the triangles at each pole of the co-region. */
    size_t faces = 0, tris = 0, ribs = 0;
    uint8_t* rib_in = (uint8_t*)test_calloc(E0, 1);
    uint32_t* pole_tris = (uint32_t*)test_calloc(V0, sizeof(uint32_t));
    uint32_t smallest = UINT32_MAX; /* the co-region's smallest vertex id */
    for (size_t f = 0; f < F0; ++f) {
        if (b.face_coregion[f] != coregion) continue;
        ++faces;
        tris += b.s.sizes[f] == 3;
        const uint32_t k = b.s.sizes[f];
        for (uint32_t i = 0; i < k; ++i) {
            const uint32_t v = b.s.indices[b.face_offset[f] + i];
            const uint32_t w = b.s.indices[b.face_offset[f] + (i + 1) % k];
            if (v < smallest) smallest = v;
            if (b.is_pole[v]) ++pole_tris[v];
            const long long e = state_edge(&b.s, v, w);
            if (e >= 0 && b.s.edge_kinds[e] == PAM_EDGE_RIB && !rib_in[e]) {
                rib_in[e] = 1;
                ++ribs;
            }
        }
    }
    const pam_journal_info j0 = journal_info(m);

    uint32_t first = UINT32_MAX;
    size_t count = (size_t)-1;
    if (!CHECK_OK(pam_mesh_refine_coregion(&first, &count, m, face, t))) {
        CHECK(state_matches(&b.s, m), "%s: a failed refinement changed the mesh", what);
        free(rib_in);
        free(pole_tris);
        layout_free(&b);
        return 0;
    }
    CHECK(first == V0, "%s: first new vertex %u, expected %zu (appended)", what, first, V0);
    CHECK(count == ribs, "%s: %zu new vertices, expected one per rib of the co-region (%zu)", what, count,
          ribs);
    check_pam_structure(m, what, euler);
    if (!layout_capture(&a, m)) {
        layout_free(&a);
        layout_free(&b);
        free(rib_in);
        free(pole_tris);
        return 1;
    }
    const growth g = {
        .vertices = (long long)ribs, .edges = (long long)(ribs + faces), .faces = (long long)faces,
        .triangles = (long long)tris, .quads = (long long)(faces - tris), .rib_edges = (long long)ribs,
        .spine_edges = (long long)faces, .regions = 0, .polar_regions = 0, .annular_regions = 0,
        .coregions = 1, .rib_loops = 0, .skeleton_nodes = 0, .skeleton_arcs = 0,
    };
    check_growth(&b.c, &a.c, &g, what);
    CHECK(a.s.vertex_count == V0 + count, "%s: %zu vertices after adding %zu to %zu", what,
          a.s.vertex_count, count, V0);
    CHECK(memcmp(a.s.positions, b.s.positions, 3 * V0 * sizeof(double)) == 0,
          "%s: an existing vertex moved", what);
    /* The skeleton keeps its nodes and arcs. */
    CHECK(a.c.skeleton_nodes == b.c.skeleton_nodes &&
              memcmp(a.node_kind, b.node_kind, b.c.skeleton_nodes) == 0,
          "%s: the skeleton's node kinds changed", what);
    CHECK(a.c.skeleton_arcs == b.c.skeleton_arcs &&
              memcmp(a.arcs, b.arcs, 2 * b.c.skeleton_arcs * sizeof(uint32_t)) == 0,
          "%s: the skeleton's arcs changed", what);
    CHECK(a.c.poles == b.c.poles && memcmp(a.poles, b.poles, b.c.poles * sizeof(uint32_t)) == 0,
          "%s: the poles changed", what);
    /* Each pole gains one spine per co-region triangle at it. Every other
     * old vertex keeps its valence: the end of a split rib trades that rib
     * for the half leading to the new vertex, and new spines only join new
     * vertices to each other or to a pole. */
    size_t valence_failures = 0;
    for (size_t v = 0; v < V0; ++v) {
        const uint32_t want = b.valence[v] + (b.is_pole[v] ? pole_tris[v] : 0);
        valence_failures += a.valence[v] != want;
    }
    CHECK(valence_failures == 0, "%s: %zu old vertices with an unexpected valence", what, valence_failures);

    /* Each new vertex splits an old rib of the co-region at t, all measured
     * from one side (the one holding the smallest vertex id); its two spines
     * lead to other new vertices or to a pole. */
    size_t placement_failures = 0, link_failures = 0;
    uint8_t* side = (uint8_t*)test_calloc(V0, 1); /* 1: a `from` end, 2: a `to` end */
    for (size_t i = 0; i < count && first == V0; ++i) {
        const uint32_t v = (uint32_t)(V0 + i);
        uint32_t sp[8], rb[8];
        const size_t ns = neighbours(&a.s, v, PAM_EDGE_SPINE, sp, 8);
        const size_t nr = neighbours(&a.s, v, PAM_EDGE_RIB, rb, 8);
        if (ns != 2 || nr != 2 || rb[0] >= V0 || rb[1] >= V0) {
            ++link_failures;
            continue;
        }
        for (int k = 0; k < 2; ++k) link_failures += sp[k] < V0 && !b.is_pole[sp[k]];
        const long long old = state_edge(&b.s, rb[0], rb[1]);
        if (old < 0 || !rib_in[old]) {
            ++link_failures;
            continue;
        }
        const int end = placement(b.s.positions, rb[0], rb[1], a.s.positions + 3 * (size_t)v, t);
        if (end < 0) {
            ++placement_failures;
            continue;
        }
        if (end == 2) continue;
        const uint32_t from = rb[end], to = rb[1 - end];
        placement_failures += side[from] == 2 || side[to] == 1;
        side[from] = 1;
        side[to] = 2;
    }
    if (t != 0.5 && smallest < V0 && !b.is_pole[smallest])
        placement_failures += side[smallest] != 1;
    CHECK(link_failures == 0, "%s: %zu new vertices not on an old rib of the co-region", what,
          link_failures);
    CHECK(placement_failures == 0, "%s: %zu new vertices not at t = %g from the smallest id's side", what,
          placement_failures, t);

    check_undo_redo(m, &b, &a, &j0, what);
    free(side);
    free(rib_in);
    free(pole_tris);
    layout_free(&a);
    layout_free(&b);
    return 1;
}

/* ---- the tests -------------------------------------------------------------- */

/* The first face of every region (regions == 1) or co-region (0) of a mesh;
 * caller frees. */
static uint32_t* first_faces(const pam_mesh* m, int regions, size_t* out_count) {
    const pam_counts c = get_counts(m);
    const size_t groups = regions ? c.regions : c.coregions;
    uint32_t* ids = (uint32_t*)test_calloc(c.faces, sizeof(uint32_t));
    uint32_t* first = (uint32_t*)test_calloc(groups, sizeof(uint32_t));
    size_t n = 0;
    if (regions) CHECK_OK(pam_mesh_get_face_regions(ids, c.faces, &n, m));
    else CHECK_OK(pam_mesh_get_face_coregions(ids, c.faces, &n, m));
    for (size_t g = 0; g < groups; ++g) first[g] = UINT32_MAX;
    for (size_t f = c.faces; f-- > 0;)
        if (ids[f] < groups) first[ids[f]] = (uint32_t)f;
    free(ids);
    *out_count = groups;
    return first;
}

static const double k_params[3] = {0.25, 0.5, 0.7};

void test_refine_region_every_region(void) {
    for (size_t fx = 0; fx < FIXTURE_COUNT; ++fx) {
        pam_mesh* probe = NULL;
        if (!CHECK_OK(k_fixtures[fx].make(&probe))) continue;
        size_t groups = 0;
        uint32_t* faces = first_faces(probe, 1, &groups);
        pam_mesh_destroy(probe);
        CHECK(groups > 0, "%s has no regions", k_fixtures[fx].name);
        for (size_t g = 0; g < groups; ++g) {
            pam_mesh* m = NULL;
            if (!CHECK_OK(k_fixtures[fx].make(&m))) break;
            char what[128];
            const double t = k_params[g % 3];
            snprintf(what, sizeof what, "%s, region %zu (face %u), t = %g", k_fixtures[fx].name, g, faces[g], t);
            CHECK(faces[g] != UINT32_MAX, "%s: region without faces", what);
            if (faces[g] != UINT32_MAX) check_refine_region(m, faces[g], t, what, k_fixtures[fx].euler);
            pam_mesh_destroy(m);
        }
        free(faces);
    }
}

void test_refine_coregion_every_coregion(void) {
    for (size_t fx = 0; fx < FIXTURE_COUNT; ++fx) {
        pam_mesh* probe = NULL;
        if (!CHECK_OK(k_fixtures[fx].make(&probe))) continue;
        size_t groups = 0;
        uint32_t* faces = first_faces(probe, 0, &groups);
        pam_mesh_destroy(probe);
        CHECK(groups > 0, "%s has no co-regions", k_fixtures[fx].name);
        for (size_t g = 0; g < groups; ++g) {
            pam_mesh* m = NULL;
            if (!CHECK_OK(k_fixtures[fx].make(&m))) break;
            char what[128];
            const double t = k_params[g % 3];
            snprintf(what, sizeof what, "%s, co-region %zu (face %u), t = %g", k_fixtures[fx].name, g,
                     faces[g], t);
            CHECK(faces[g] != UINT32_MAX, "%s: co-region without faces", what);
            if (faces[g] != UINT32_MAX) check_refine_coregion(m, faces[g], t, what, k_fixtures[fx].euler);
            pam_mesh_destroy(m);
        }
        free(faces);
    }
}

/* Refinements stacked on one mesh (on new faces too), then all undone and
 * redone, comparing every intermediate state exactly. A refinement after an
 * undo clears the redo list. */
void test_refine_sequences_undo_redo(void) {
    rng_seed(0x0D5);
    for (size_t fx = 0; fx < FIXTURE_COUNT; ++fx) {
        pam_mesh* m = NULL;
        if (!CHECK_OK(k_fixtures[fx].make(&m))) continue;
        enum { STEPS = 8 };
        mesh_state states[STEPS + 1];
        size_t done = 0;
        state_capture(&states[0], m);
        for (size_t i = 0; i < STEPS; ++i) {
            const size_t F = states[i].face_count;
            /* Alternate with a random kind; half of the faces are new ones. */
            const uint32_t face = rng_below(2) ? (uint32_t)(F - 1 - rng_below((uint32_t)(F / 4 + 1)))
                                               : rng_below((uint32_t)F);
            const double t = rng_range(0.1, 0.9);
            char what[128];
            const int region = (int)rng_below(2);
            snprintf(what, sizeof what, "%s, step %zu: %s of face %u, t = %.3f", k_fixtures[fx].name, i,
                     region ? "region" : "co-region", face, t);
            const int ok = region ? check_refine_region(m, face, t, what, k_fixtures[fx].euler)
                                  : check_refine_coregion(m, face, t, what, k_fixtures[fx].euler);
            if (!ok) break;
            state_capture(&states[i + 1], m);
            ++done;
        }
        CHECK_EQ(journal_info(m).undo_steps, done);
        for (size_t i = done; i > 0; --i) {
            if (!CHECK_OK(pam_journal_undo(m))) break;
            CHECK(state_matches(&states[i - 1], m), "%s: undo to step %zu is not bit-identical",
                  k_fixtures[fx].name, i - 1);
        }
        CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
        for (size_t i = 1; i <= done; ++i) {
            if (!CHECK_OK(pam_journal_redo(m))) break;
            CHECK(state_matches(&states[i], m), "%s: redo to step %zu is not bit-identical",
                  k_fixtures[fx].name, i);
        }
        CHECK_STATUS(pam_journal_redo(m), PAM_ERR_NOTHING_TO_REDO);
        /* Undo two steps, refine: the redo list is gone. */
        if (done >= 2) {
            CHECK_OK(pam_journal_undo(m));
            CHECK_OK(pam_journal_undo(m));
            CHECK_EQ(journal_info(m).redo_steps, 2);
            CHECK_OK(pam_mesh_refine_region(NULL, NULL, m, 0, 0.5));
            CHECK_EQ(journal_info(m).redo_steps, 0);
            CHECK_EQ(journal_info(m).undo_steps, done - 1);
            CHECK_STATUS(pam_journal_redo(m), PAM_ERR_NOTHING_TO_REDO);
            CHECK_OK(pam_journal_undo(m));
            CHECK(state_matches(&states[done - 2], m), "%s: undo after a new refinement", k_fixtures[fx].name);
        }
        for (size_t i = 0; i <= done; ++i) state_free(&states[i]);
        pam_mesh_destroy(m);
    }
}

/* Both out-pointers may be NULL, alone or together; the result is the same
 * mesh as with them. */
void test_refine_null_out_pointers(void) {
    static const refine_fn fns[2] = {pam_mesh_refine_region, pam_mesh_refine_coregion};
    static const char* names[2] = {"refine_region", "refine_coregion"};
    for (size_t fx = 0; fx < FIXTURE_COUNT; ++fx) {
        for (int k = 0; k < 2; ++k) {
            pam_mesh* ref = NULL;
            if (!CHECK_OK(k_fixtures[fx].make(&ref))) continue;
            const uint32_t face = (uint32_t)(get_counts(ref).faces / 2);
            uint32_t first = 0;
            size_t count = 0;
            CHECK_OK(fns[k](&first, &count, ref, face, 0.4));
            mesh_state want;
            state_capture(&want, ref);
            CHECK(count > 0 && first + count == want.vertex_count, "%s %s: [%u, +%zu) of %zu vertices",
                  k_fixtures[fx].name, names[k], first, count, want.vertex_count);
            for (int variant = 0; variant < 3; ++variant) {
                pam_mesh* m = NULL;
                if (!CHECK_OK(k_fixtures[fx].make(&m))) continue;
                uint32_t f2 = UINT32_MAX;
                size_t c2 = (size_t)-1;
                if (variant == 0) {
                    CHECK_OK(fns[k](NULL, NULL, m, face, 0.4));
                } else if (variant == 1) {
                    CHECK_OK(fns[k](&f2, NULL, m, face, 0.4));
                    CHECK_EQ(f2, first);
                } else {
                    CHECK_OK(fns[k](NULL, &c2, m, face, 0.4));
                    CHECK_EQ(c2, count);
                }
                CHECK(state_matches(&want, m), "%s %s: NULL out-pointers (variant %d) gave another mesh",
                      k_fixtures[fx].name, names[k], variant);
                CHECK_EQ(journal_info(m).undo_steps, 1);
                CHECK_OK(pam_journal_undo(m));
                CHECK_EQ(get_counts(m).vertices, first);
                pam_mesh_destroy(m);
            }
            state_free(&want);
            pam_mesh_destroy(ref);
        }
    }
}

/* Bad faces, bad parameters and a NULL mesh are rejected with the stated
 * status, and nothing changes: not the mesh, not the undo or redo list, not
 * the journal's size. */
void test_refine_errors_change_nothing(void) {
    static const refine_fn fns[2] = {pam_mesh_refine_region, pam_mesh_refine_coregion};
    const double bad_t[] = {0.0, 1.0, NAN, -0.0, -0.25, 1.5, INFINITY, -INFINITY, -NAN, nextafter(1.0, 2.0)};
    for (size_t fx = 0; fx < FIXTURE_COUNT; ++fx) {
        pam_mesh* m = NULL;
        if (!CHECK_OK(k_fixtures[fx].make(&m))) continue;
        /* A journal with an undo and a redo step to keep intact. */
        CHECK_OK(pam_mesh_refine_region(NULL, NULL, m, 0, 0.5));
        CHECK_OK(pam_mesh_refine_coregion(NULL, NULL, m, 0, 0.5));
        CHECK_OK(pam_journal_undo(m));
        const pam_journal_info j = journal_info(m);
        CHECK(j.undo_steps == 1 && j.redo_steps == 1, "%s: journal %zu/%zu", k_fixtures[fx].name,
              j.undo_steps, j.redo_steps);
        mesh_state cur;
        state_capture(&cur, m);
        const uint32_t F = (uint32_t)cur.face_count;
        for (int k = 0; k < 2; ++k) {
            uint32_t first = 7;
            size_t count = 7;
            CHECK_REJECTED_UNCHANGED(fns[k](&first, &count, m, F, 0.5), PAM_ERR_OUT_OF_RANGE, &cur, m);
            {
                const char* msg = pam_last_error_message();
                CHECK(strstr(msg, "face") != NULL, "the message names the face: \"%s\"", msg);
            }
            CHECK_REJECTED_UNCHANGED(fns[k](&first, &count, m, F + 1000, 0.5), PAM_ERR_OUT_OF_RANGE, &cur, m);
            CHECK_REJECTED_UNCHANGED(fns[k](&first, &count, m, UINT32_MAX, 0.5), PAM_ERR_OUT_OF_RANGE, &cur, m);
            CHECK_REJECTED_UNCHANGED(fns[k](NULL, NULL, m, F, 0.5), PAM_ERR_OUT_OF_RANGE, &cur, m);
            for (size_t i = 0; i < sizeof bad_t / sizeof bad_t[0]; ++i) {
                CHECK_REJECTED_UNCHANGED(fns[k](&first, &count, m, 0, bad_t[i]), PAM_ERR_INVALID_ARGUMENT,
                                         &cur, m);
                CHECK_REJECTED_UNCHANGED(fns[k](NULL, NULL, m, F - 1, bad_t[i]), PAM_ERR_INVALID_ARGUMENT,
                                         &cur, m);
            }
            CHECK_STATUS(fns[k](&first, &count, NULL, 0, 0.5), PAM_ERR_INVALID_ARGUMENT);
            CHECK_STATUS(fns[k](NULL, NULL, NULL, 0, 0.5), PAM_ERR_INVALID_ARGUMENT);
            CHECK(state_matches(&cur, m), "a call on a NULL mesh changed another mesh");
        }
        /* The redo step survived every rejection. */
        if (CHECK_OK(pam_journal_redo(m))) check_pam_structure(m, k_fixtures[fx].name, k_fixtures[fx].euler);
        state_free(&cur);
        pam_mesh_destroy(m);
    }
}

/* Inside a journal group the refinements fold into the group's one step; a
 * rejected refinement inside the group adds nothing to it. */
void test_refine_in_group(void) {
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_junction(&m, NULL))) return;
    mesh_state s0;
    state_capture(&s0, m);
    CHECK_OK(pam_journal_begin_group(m, "refine twice"));
    uint32_t first = 0;
    size_t count = 0;
    CHECK_OK(pam_mesh_refine_region(&first, &count, m, 0, 0.3));
    CHECK_EQ(first, s0.vertex_count);
    mesh_state s1;
    state_capture(&s1, m);
    CHECK_STATUS(pam_mesh_refine_coregion(NULL, NULL, m, (uint32_t)s1.face_count, 0.5), PAM_ERR_OUT_OF_RANGE);
    CHECK(state_matches(&s1, m), "a rejected refinement in a group changed the mesh");
    uint32_t first2 = 0;
    CHECK_OK(pam_mesh_refine_coregion(&first2, &count, m, (uint32_t)(s1.face_count - 1), 0.6));
    CHECK_EQ(first2, s1.vertex_count);
    CHECK_OK(pam_journal_end_group(m));
    check_pam_structure(m, "junction after a group of refinements", 2);
    mesh_state s2;
    state_capture(&s2, m);
    CHECK_EQ(journal_info(m).undo_steps, 1);
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&s0, m), "undo of a refinement group is not bit-identical");
    CHECK_OK(pam_journal_redo(m));
    CHECK(state_matches(&s2, m), "redo of a refinement group is not bit-identical");
    state_free(&s0);
    state_free(&s1);
    state_free(&s2);
    pam_mesh_destroy(m);
}

/* ---- contraction ------------------------------------------------------------ */

typedef pam_status (*contract_fn)(pam_mesh*, uint32_t);

static const contract_fn k_contract[2] = {pam_mesh_contract_region, pam_mesh_contract_coregion};
static const char* const k_contract_name[2] = {"contract_region", "contract_coregion"};

/* What a contraction call did. */
typedef enum contract_outcome { CONTRACTED, REFUSED, BROKEN } contract_outcome;

static uint32_t uf_find(uint32_t* parent, uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
}

/* Union keeping the smaller id as the root, so a class is named by its
 * smallest old vertex. */
static void uf_union(uint32_t* parent, uint32_t a, uint32_t b) {
    a = uf_find(parent, a);
    b = uf_find(parent, b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
}

/* A face as a cycle of vertex classes, rotated to start at its smallest
 * class (orientation kept), with consecutive repeats dropped. */
typedef struct cycle {
    uint32_t n;
    uint32_t v[4];
} cycle;

static cycle make_cycle(const uint32_t* corners, uint32_t k, const uint32_t* cls) {
    uint32_t raw[8];
    uint32_t n = 0;
    for (uint32_t i = 0; i < k && i < 8; ++i) {
        const uint32_t c = cls[corners[i]];
        if (n == 0 || raw[n - 1] != c) raw[n++] = c;
    }
    while (n > 1 && raw[n - 1] == raw[0]) --n;
    cycle out;
    memset(&out, 0xFF, sizeof out);
    out.n = n;
    if (n > 4) return out; /* not a triangle or quad: never equal to a real face */
    uint32_t start = 0;
    for (uint32_t i = 1; i < n; ++i)
        if (raw[i] < raw[start]) start = i;
    for (uint32_t i = 0; i < n; ++i) out.v[i] = raw[(start + i) % n];
    return out;
}

static int cycle_equal(const cycle* a, const cycle* b) {
    if (a->n != b->n) return 0;
    for (uint32_t i = 0; i < a->n && i < 4; ++i)
        if (a->v[i] != b->v[i]) return 0;
    return 1;
}

/* An edge between two classes with its kind; sorted by (a, b). */
typedef struct class_edge {
    uint32_t a, b;
    uint8_t kind;
} class_edge;

static int class_edge_cmp(const void* x, const void* y) {
    const class_edge* p = (const class_edge*)x;
    const class_edge* q = (const class_edge*)y;
    if (p->a != q->a) return p->a < q->a ? -1 : 1;
    if (p->b != q->b) return p->b < q->b ? -1 : 1;
    return (int)p->kind - (int)q->kind;
}

/* The edges of a state mapped to classes, sorted, without self-loops. */
static class_edge* class_edges(const mesh_state* s, const uint32_t* cls, size_t* out_n) {
    class_edge* out = (class_edge*)test_calloc(s->edge_count, sizeof(class_edge));
    size_t n = 0;
    for (size_t e = 0; e < s->edge_count; ++e) {
        const uint32_t x = cls[s->edge_vertices[2 * e]], y = cls[s->edge_vertices[2 * e + 1]];
        if (x == y) continue;
        out[n].a = x < y ? x : y;
        out[n].b = x < y ? y : x;
        out[n].kind = s->edge_kinds[e];
        ++n;
    }
    qsort(out, n, sizeof(class_edge), class_edge_cmp);
    *out_n = n;
    return out;
}

/* Checks the contracted mesh `a` against the old mesh `b`:
 *  - the vertices of each collapsing edge (spines of an annular region, ribs
 *    of a co-region) or of a polar region (its loop and pole) form one class,
 *    every other old vertex a class of its own; the new mesh has exactly one
 *    vertex per class;
 *  - an untouched vertex keeps its exact position, and its id if that id is
 *    still below the vertex count (only the last vertices move, into freed
 *    slots); a merged class sits at the midpoint of its edge, or, for a fan,
 *    halfway between the pole and its loop's barycentre;
 *  - every face outside the removed ones survives with its classes (a quad
 *    beyond a fan loses its loop rib and becomes a triangle), at the id
 *    predicted by filling each freed face slot, from the highest, with the
 *    current last face;
 *  - the edges are the old ones mapped to classes, merged pairwise, with
 *    their kinds. */
static void check_contracted_shape(const layout* b, const layout* a, const uint8_t* dead_face,
                                   uint32_t* parent, int polar_pole, const char* what) {
    const size_t V0 = b->s.vertex_count, F0 = b->s.face_count, V1 = a->s.vertex_count,
                 F1 = a->s.face_count;
    uint32_t* cls_b = (uint32_t*)test_calloc(V0, sizeof(uint32_t));
    uint32_t* members = (uint32_t*)test_calloc(V0, sizeof(uint32_t));
    double* centre = (double*)test_calloc(3 * V0, sizeof(double)); /* per root */
    for (uint32_t v = 0; v < V0; ++v) {
        const uint32_t r = uf_find(parent, v);
        cls_b[v] = r;
        ++members[r];
        if (polar_pole < 0 || v != (uint32_t)polar_pole)
            for (int k = 0; k < 3; ++k) centre[3 * r + k] += b->s.positions[3 * v + k];
    }
    size_t classes = 0;
    for (uint32_t v = 0; v < V0; ++v) {
        if (cls_b[v] != v) continue;
        ++classes;
        if (members[v] < 2) continue;
        if (polar_pole >= 0 && uf_find(parent, (uint32_t)polar_pole) == v) {
            /* The pole moves halfway to its loop's barycentre. */
            for (int k = 0; k < 3; ++k)
                centre[3 * v + k] = 0.5 * (b->s.positions[3 * (size_t)polar_pole + k] +
                                           centre[3 * v + k] / (double)(members[v] - 1));
        } else {
            for (int k = 0; k < 3; ++k) centre[3 * v + k] /= (double)members[v];
        }
    }
    CHECK(classes == V1, "%s: %zu vertices after contraction, expected %zu (one per merged class)", what,
          V1, classes);

    /* Each new vertex to its class. */
    uint32_t* cls_a = (uint32_t*)test_calloc(V1, sizeof(uint32_t));
    uint8_t* used = (uint8_t*)test_calloc(V0, 1);
    size_t kept_failures = 0, match_failures = 0, repeat_failures = 0;
    for (uint32_t w = 0; w < V1; ++w) {
        const double* p = a->s.positions + 3 * (size_t)w;
        uint32_t found = UINT32_MAX;
        if (w < V0 && members[cls_b[w]] == 1) {
            /* Untouched and below the new count: same id, same bits. */
            if (memcmp(p, b->s.positions + 3 * (size_t)w, 3 * sizeof(double)) == 0) found = w;
            else ++kept_failures;
        } else {
            size_t hits = 0;
            for (uint32_t v = 0; v < V0; ++v) {
                if (cls_b[v] != v) continue;
                int hit;
                if (members[v] == 1) {
                    /* An untouched vertex may only move down from the top. */
                    hit = v >= V1 && memcmp(p, b->s.positions + 3 * (size_t)v, 3 * sizeof(double)) == 0;
                } else {
                    hit = 1;
                    for (int k = 0; k < 3; ++k)
                        hit &= fabs(p[k] - centre[3 * v + k]) <= 1e-12 * (1.0 + fabs(centre[3 * v + k]));
                }
                if (hit) {
                    found = v;
                    ++hits;
                }
            }
            if (hits != 1) {
                ++match_failures;
                found = UINT32_MAX;
            }
        }
        if (found == UINT32_MAX) {
            cls_a[w] = (uint32_t)(V0 + w); /* a class no old vertex has */
            continue;
        }
        repeat_failures += used[found];
        used[found] = 1;
        cls_a[w] = found;
    }
    CHECK(kept_failures == 0, "%s: %zu untouched vertices below the new vertex count moved or changed id",
          what, kept_failures);
    CHECK(match_failures == 0,
          "%s: %zu vertices are neither a merged edge at its midpoint nor an untouched vertex moved down from "
          "the top", what, match_failures);
    CHECK(repeat_failures == 0, "%s: %zu classes appear twice", what, repeat_failures);

    /* Faces: old face slot[i] now has id i. */
    size_t* slot = (size_t*)test_calloc(F0, sizeof(size_t));
    size_t live = F0;
    for (size_t f = 0; f < F0; ++f) slot[f] = f;
    for (size_t f = F0; f-- > 0;) {
        if (!dead_face[f]) continue;
        --live;
        if (f != live) slot[f] = slot[live];
    }
    CHECK(live == F1, "%s: %zu faces, expected %zu", what, F1, live);
    size_t face_failures = 0;
    for (size_t i = 0; i < F1 && i < live; ++i) {
        const size_t f = slot[i];
        const cycle want = make_cycle(b->s.indices + b->face_offset[f], b->s.sizes[f], cls_b);
        const cycle got = make_cycle(a->s.indices + a->face_offset[i], a->s.sizes[i], cls_a);
        if (!cycle_equal(&want, &got) || want.n < 3 || got.n != a->s.sizes[i]) {
            if (face_failures == 0)
                fprintf(stderr, "  %s: face %zu (old face %zu) is not the old face with merged vertices\n",
                        what, i, f);
            ++face_failures;
        }
    }
    CHECK(face_failures == 0, "%s: %zu faces differ from the prediction", what, face_failures);

    /* Edges: the old ones between classes, each merged pair once. */
    size_t nb = 0, na = 0;
    class_edge* eb = class_edges(&b->s, cls_b, &nb);
    class_edge* ea = class_edges(&a->s, cls_a, &na);
    size_t unique = 0, kind_conflicts = 0;
    for (size_t i = 0; i < nb; ++i) {
        if (unique > 0 && eb[unique - 1].a == eb[i].a && eb[unique - 1].b == eb[i].b) {
            kind_conflicts += eb[unique - 1].kind != eb[i].kind;
            continue;
        }
        eb[unique++] = eb[i];
    }
    CHECK(kind_conflicts == 0, "%s: %zu merging edge pairs have different kinds", what, kind_conflicts);
    CHECK(na == a->s.edge_count, "%s: %zu edges join a vertex to itself", what, a->s.edge_count - na);
    int edges_ok = na == unique;
    for (size_t i = 0; edges_ok && i < na; ++i)
        edges_ok = ea[i].a == eb[i].a && ea[i].b == eb[i].b && ea[i].kind == eb[i].kind;
    CHECK(edges_ok, "%s: the edges (%zu) are not the old ones merged (%zu)", what, na, unique);

    free(eb);
    free(ea);
    free(slot);
    free(used);
    free(cls_a);
    free(centre);
    free(members);
    free(cls_b);
}

/* Contracts the region (coregion = 0) or co-region (1) of `face` and checks
 * the result. A refusal must be PAM_ERR_NOT_PAM with a message and leave the
 * mesh and journal as they were. */
static contract_outcome check_contract(pam_mesh* m, uint32_t face, int coregion, const char* what,
                                       long long euler) {
    layout b, a;
    if (!layout_capture(&b, m)) {
        layout_free(&b);
        return BROKEN;
    }
    const size_t V0 = b.s.vertex_count, F0 = b.s.face_count;
    const uint32_t label = coregion ? b.face_coregion[face] : b.face_region[face];
    const int polar = !coregion && b.region_kind[label] == PAM_REGION_POLAR;
    uint8_t* dead_face = (uint8_t*)test_calloc(F0, 1);
    uint32_t* parent = (uint32_t*)test_calloc(V0, sizeof(uint32_t));
    uint8_t* rib_seen = (uint8_t*)test_calloc(b.s.edge_count, 1);
    for (uint32_t v = 0; v < V0; ++v) parent[v] = v;
    size_t nf = 0, tris = 0, ribs = 0;
    int pole = -1;
    for (size_t f = 0; f < F0; ++f) {
        if ((coregion ? b.face_coregion[f] : b.face_region[f]) != label) continue;
        dead_face[f] = 1;
        ++nf;
        tris += b.s.sizes[f] == 3;
        const uint32_t k = b.s.sizes[f];
        const uint32_t* c = b.s.indices + b.face_offset[f];
        for (uint32_t i = 0; i < k; ++i) {
            const uint32_t v = c[i], w = c[(i + 1) % k];
            if (polar) {
                /* The fan's loop and pole become one vertex. */
                uf_union(parent, v, w);
                if (b.is_pole[v]) pole = (int)v;
                continue;
            }
            const long long e = state_edge(&b.s, v, w);
            if (e < 0) continue;
            const uint8_t kind = b.s.edge_kinds[e];
            if (kind == PAM_EDGE_RIB && !rib_seen[e]) {
                rib_seen[e] = 1;
                ++ribs;
            }
            /* A region's spines collapse; a co-region's ribs collapse. */
            if (kind == (coregion ? PAM_EDGE_RIB : PAM_EDGE_SPINE)) uf_union(parent, v, w);
        }
    }
    free(rib_seen);
    if (polar) CHECK(pole >= 0, "%s: a polar region without a pole", what);
    const pam_journal_info j0 = journal_info(m);

    const pam_status status = k_contract[coregion](m, face);
    if (status != PAM_OK) {
        char message[512];
        snprintf(message, sizeof message, "%s", pam_last_error_message());
        CHECK_STATUS(status, PAM_ERR_NOT_PAM);
        CHECK(strstr(message, k_contract_name[coregion]) != NULL, "%s: the refusal does not name %s: \"%s\"",
              what, k_contract_name[coregion], message);
        CHECK(state_matches(&b.s, m), "%s: a refused contraction changed the mesh (%s)", what, message);
        const pam_journal_info j1 = journal_info(m);
        CHECK(journal_same(&j0, &j1), "%s: a refused contraction changed the journal", what);
        pam_counts c = get_counts(m);
        CHECK(counts_equal(&c, &b.c), "%s: a refused contraction changed the counts", what);
        free(dead_face);
        free(parent);
        layout_free(&b);
        return status == PAM_ERR_NOT_PAM ? REFUSED : BROKEN;
    }
    check_pam_structure(m, what, euler);
    if (!layout_capture(&a, m)) {
        layout_free(&a);
        layout_free(&b);
        free(dead_face);
        free(parent);
        return BROKEN;
    }
    const long long n = (long long)nf;
    growth g;
    if (!coregion) {
        /* A ring's quads go and its two loops merge; a fan's triangles go and
         * the quads of the ring beyond become the fan. Either way one loop,
         * one annular region and n quads fewer. */
        const growth r = {
            .vertices = -n, .edges = -2 * n, .faces = -n, .triangles = 0, .quads = -n, .rib_edges = -n,
            .spine_edges = -n, .regions = -1, .polar_regions = 0, .annular_regions = -1, .coregions = 0,
            .rib_loops = -1, .skeleton_nodes = -1, .skeleton_arcs = -1,
        };
        g = r;
    } else {
        /* One vertex per rib; the spines on the two sides merge (one per face). */
        const long long rr = (long long)ribs, t3 = (long long)tris;
        const growth r = {
            .vertices = -rr, .edges = -(rr + n), .faces = -n, .triangles = -t3, .quads = -(n - t3),
            .rib_edges = -rr, .spine_edges = -n, .regions = 0, .polar_regions = 0, .annular_regions = 0,
            .coregions = -1, .rib_loops = 0, .skeleton_nodes = 0, .skeleton_arcs = 0,
        };
        g = r;
    }
    check_growth(&b.c, &a.c, &g, what);
    CHECK(a.c.poles == b.c.poles, "%s: poles %zu -> %zu", what, b.c.poles, a.c.poles);
    if (coregion) {
        /* The skeleton keeps its nodes: as many of each kind (loops are
         * numbered by their smallest vertex, which renumbering may change). */
        size_t kinds_b[3] = {0, 0, 0}, kinds_a[3] = {0, 0, 0};
        for (size_t i = 0; i < b.c.skeleton_nodes; ++i) kinds_b[b.node_kind[i] % 3]++;
        for (size_t i = 0; i < a.c.skeleton_nodes; ++i) kinds_a[a.node_kind[i] % 3]++;
        CHECK(memcmp(kinds_a, kinds_b, sizeof kinds_a) == 0,
              "%s: nodes (poles, loops, junctions) %zu/%zu/%zu -> %zu/%zu/%zu", what, kinds_b[0], kinds_b[1],
              kinds_b[2], kinds_a[0], kinds_a[1], kinds_a[2]);
    }
    check_contracted_shape(&b, &a, dead_face, parent, polar ? pole : -1, what);
    /* Inside an open group the step folds into the group; the caller checks
     * the group's undo. */
    if (j0.group_depth == 0) check_undo_redo(m, &b, &a, &j0, what);
    free(dead_face);
    free(parent);
    layout_free(&a);
    layout_free(&b);
    return CONTRACTED;
}

/* Every region (coregion = 0) or co-region (1) of every fixture, each on a
 * fresh mesh: the fixture's expected number of refusals, and the named ones
 * (see k_fixtures) in particular. */
static void contract_every_group(int coregion) {
    for (size_t fx = 0; fx < FIXTURE_COUNT; ++fx) {
        const fixture* F = &k_fixtures[fx];
        pam_mesh* probe = NULL;
        if (!CHECK_OK(F->make(&probe))) continue;
        size_t groups = 0;
        uint32_t* faces = first_faces(probe, !coregion, &groups);
        const pam_counts c = get_counts(probe);
        uint8_t* kinds = (uint8_t*)test_calloc(c.regions, 1);
        size_t n = 0;
        CHECK_OK(pam_mesh_get_region_kinds(kinds, c.regions, &n, probe));
        uint32_t* face_region = (uint32_t*)test_calloc(c.faces, sizeof(uint32_t));
        CHECK_OK(pam_mesh_get_face_regions(face_region, c.faces, &n, probe));
        pam_mesh_destroy(probe);
        size_t refused = 0, contracted = 0, refused_annular = 0;
        for (size_t g = 0; g < groups; ++g) {
            if (!CHECK(faces[g] != UINT32_MAX, "%s: group %zu without faces", F->name, g)) continue;
            pam_mesh* m = NULL;
            if (!CHECK_OK(F->make(&m))) break;
            char what[160];
            snprintf(what, sizeof what, "%s, %s %zu (face %u)", F->name, coregion ? "co-region" : "region", g,
                     faces[g]);
            const contract_outcome r = check_contract(m, faces[g], coregion, what, F->euler);
            CHECK(r != BROKEN, "%s: the contraction failed unexpectedly", what);
            if (r == REFUSED) {
                ++refused;
                refused_annular += !coregion && kinds[face_region[faces[g]]] != PAM_REGION_POLAR;
            }
            contracted += r == CONTRACTED;
            pam_mesh_destroy(m);
        }
        const size_t want = coregion ? F->refused_coregions : F->refused_regions;
        CHECK(refused == want, "%s: %zu of %zu %s refused, expected %zu", F->name, refused, groups,
              coregion ? "co-regions" : "regions", want);
        CHECK(contracted + refused == groups, "%s: %zu contracted + %zu refused of %zu", F->name, contracted,
              refused, groups);
        /* The fixtures' refusals are all fans without a ring beyond. */
        CHECK(refused_annular == 0, "%s: %zu rings refused", F->name, refused_annular);
        free(face_region);
        free(kinds);
        free(faces);
    }
}

void test_contract_region_every_region(void) { contract_every_group(0); }

void test_contract_coregion_every_coregion(void) { contract_every_group(1); }

/* Contracting over and over on one mesh until the library refuses: the
 * refusal comes exactly where §3.1 says the result would stop being a PAM,
 * and the whole chain undoes and redoes exactly. */
void test_contract_until_refused(void) {
    typedef struct chain {
        const char* name;
        pam_status (*make)(pam_mesh**);
        long long euler;
        int coregion;
        int annular_first; /* contract the first annular region, else face 0's region */
        size_t steps;      /* contractions that must succeed before the refusal */
    } chain;
    static const chain chains[] = {
        /* 4 loops -> 1; then each fan faces the other fan: no ring beyond. */
        {"capsule, rings", make_capsule, 2, 0, 1, 3},
        /* The lower fan eats the rings one by one, then faces the upper fan. */
        {"capsule, lower fan", make_capsule, 2, 0, 0, 3},
        /* 8 spines -> 3; a fourth would leave loops of two vertices. */
        {"capsule, co-regions", make_capsule, 2, 1, 0, 5},
        /* 7 loops -> 3; 2 would make two rings between the same loops, whose
         * spines would be double edges. */
        {"torus along z, regions", make_torus_along_z, 0, 0, 0, 4},
        /* 5 spines around each loop -> 3. */
        {"torus along z, co-regions", make_torus_along_z, 0, 1, 0, 2},
        /* A branch is eaten until its fan reaches the junction loop. */
        {"junction, face 0", make_junction, 2, 0, 0, 4},
        {"octahedron, co-regions", make_octahedron, 2, 1, 0, 1},
    };
    for (size_t c = 0; c < sizeof chains / sizeof chains[0]; ++c) {
        const chain* C = &chains[c];
        pam_mesh* m = NULL;
        if (!CHECK_OK(C->make(&m))) continue;
        enum { MAX_STEPS = 16 };
        mesh_state states[MAX_STEPS + 1];
        state_capture(&states[0], m);
        size_t done = 0;
        contract_outcome r = CONTRACTED;
        while (done < MAX_STEPS) {
            uint32_t face = 0;
            if (C->annular_first) {
                const pam_counts k = get_counts(m);
                uint8_t* kinds = (uint8_t*)test_calloc(k.regions, 1);
                uint32_t* regions = (uint32_t*)test_calloc(k.faces, sizeof(uint32_t));
                size_t n = 0;
                CHECK_OK(pam_mesh_get_region_kinds(kinds, k.regions, &n, m));
                CHECK_OK(pam_mesh_get_face_regions(regions, k.faces, &n, m));
                for (size_t f = 0; f < k.faces; ++f)
                    if (kinds[regions[f]] == PAM_REGION_ANNULAR) {
                        face = (uint32_t)f;
                        break;
                    }
                free(kinds);
                free(regions);
            }
            char what[160];
            snprintf(what, sizeof what, "%s, step %zu (face %u)", C->name, done, face);
            r = check_contract(m, face, C->coregion, what, C->euler);
            if (r != CONTRACTED) break;
            state_capture(&states[++done], m);
        }
        CHECK(r == REFUSED, "%s: the chain ended with %s", C->name, r == BROKEN ? "an error" : "no refusal");
        CHECK(done == C->steps, "%s: %zu contractions before the refusal, expected %zu", C->name, done, C->steps);
        CHECK_EQ(journal_info(m).undo_steps, done);
        for (size_t i = done; i > 0; --i) {
            if (!CHECK_OK(pam_journal_undo(m))) break;
            CHECK(state_matches(&states[i - 1], m), "%s: undo to step %zu is not bit-identical", C->name, i - 1);
        }
        for (size_t i = 1; i <= done; ++i) {
            if (!CHECK_OK(pam_journal_redo(m))) break;
            CHECK(state_matches(&states[i], m), "%s: redo to step %zu is not bit-identical", C->name, i);
        }
        CHECK_STATUS(pam_journal_redo(m), PAM_ERR_NOTHING_TO_REDO);
        for (size_t i = 0; i <= done; ++i) state_free(&states[i]);
        pam_mesh_destroy(m);
    }
}

/* A refinement followed by contracting the part it created gives back the
 * old counts (§3.1: the operations are inverses up to positions), and both
 * in one journal group undo as one exact step. */
void test_contract_after_refine(void) {
    static const refine_fn refine[2] = {pam_mesh_refine_region, pam_mesh_refine_coregion};
    for (size_t fx = 0; fx < FIXTURE_COUNT; ++fx) {
        const fixture* F = &k_fixtures[fx];
        for (int k = 0; k < 2; ++k) {
            pam_mesh* m = NULL;
            if (!CHECK_OK(F->make(&m))) continue;
            mesh_state s0;
            state_capture(&s0, m);
            const pam_counts c0 = get_counts(m);
            const uint32_t face = (uint32_t)(c0.faces / 3);
            CHECK_OK(pam_journal_begin_group(m, "refine and contract"));
            CHECK_OK(refine[k](NULL, NULL, m, face, 0.4));
            /* The new faces are appended; the first one lies in the new part. */
            char what[160];
            snprintf(what, sizeof what, "%s, %s after refining face %u", F->name, k_contract_name[k], face);
            const contract_outcome r = check_contract(m, (uint32_t)c0.faces, k, what, F->euler);
            CHECK(r == CONTRACTED, "%s: refused or failed", what);
            CHECK_OK(pam_journal_end_group(m));
            const pam_counts c1 = get_counts(m);
            CHECK(counts_equal(&c0, &c1), "%s: the counts did not come back", what);
            check_pam_structure(m, what, F->euler);
            mesh_state s1;
            state_capture(&s1, m);
            CHECK_EQ(journal_info(m).undo_steps, 1);
            CHECK_OK(pam_journal_undo(m));
            CHECK(state_matches(&s0, m), "%s: undo of the group is not bit-identical", what);
            CHECK_OK(pam_journal_redo(m));
            CHECK(state_matches(&s1, m), "%s: redo of the group is not bit-identical", what);
            state_free(&s1);
            state_free(&s0);
            pam_mesh_destroy(m);
        }
    }
}

/* A NULL mesh, a face out of range and refusals change nothing: not the
 * mesh, not the undo or redo list. */
void test_contract_errors_change_nothing(void) {
    for (size_t fx = 0; fx < FIXTURE_COUNT; ++fx) {
        pam_mesh* m = NULL;
        if (!CHECK_OK(k_fixtures[fx].make(&m))) continue;
        CHECK_OK(pam_mesh_refine_region(NULL, NULL, m, 0, 0.5));
        CHECK_OK(pam_mesh_refine_coregion(NULL, NULL, m, 0, 0.5));
        CHECK_OK(pam_journal_undo(m));
        mesh_state cur;
        state_capture(&cur, m);
        const uint32_t F = (uint32_t)cur.face_count;
        for (int k = 0; k < 2; ++k) {
            CHECK_REJECTED_UNCHANGED(k_contract[k](m, F), PAM_ERR_OUT_OF_RANGE, &cur, m);
            {
                const char* msg = pam_last_error_message();
                CHECK(strstr(msg, "face") != NULL, "the message names the face: \"%s\"", msg);
            }
            CHECK_REJECTED_UNCHANGED(k_contract[k](m, F + 1000), PAM_ERR_OUT_OF_RANGE, &cur, m);
            CHECK_REJECTED_UNCHANGED(k_contract[k](m, UINT32_MAX), PAM_ERR_OUT_OF_RANGE, &cur, m);
            CHECK_STATUS(k_contract[k](NULL, 0), PAM_ERR_INVALID_ARGUMENT);
            CHECK_STATUS(k_contract[k](NULL, UINT32_MAX), PAM_ERR_INVALID_ARGUMENT);
            CHECK(state_matches(&cur, m), "a call on a NULL mesh changed another mesh");
        }
        CHECK_EQ(journal_info(m).redo_steps, 1);
        if (CHECK_OK(pam_journal_redo(m))) check_pam_structure(m, k_fixtures[fx].name, k_fixtures[fx].euler);
        state_free(&cur);
        pam_mesh_destroy(m);
    }
    /* A refusal keeps a pending redo step. */
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_octahedron(&m, 1.0, 2))) return;
    CHECK_OK(pam_mesh_refine_coregion(NULL, NULL, m, 0, 0.5));
    CHECK_OK(pam_journal_undo(m));
    mesh_state cur;
    state_capture(&cur, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_contract_region(m, 0), PAM_ERR_NOT_PAM, &cur, m);
    CHECK_REJECTED_UNCHANGED(pam_mesh_contract_region(m, 7), PAM_ERR_NOT_PAM, &cur, m);
    CHECK_EQ(journal_info(m).redo_steps, 1);
    CHECK_OK(pam_journal_redo(m));
    check_pam_structure(m, "octahedron after a refused contraction and a redo", 2);
    state_free(&cur);
    pam_mesh_destroy(m);
}

/* 100 random refinements and contractions of both kinds on the junction,
 * each checked (refusals must change nothing), then all undone and redone
 * comparing every state exactly. */
void test_contract_random_sequence_undo_redo(void) {
    rng_seed(0xC0A7AC7);
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_junction(&m, NULL))) return;
    enum { CALLS = 100 };
    mesh_state* states = (mesh_state*)test_calloc(CALLS + 1, sizeof(mesh_state));
    state_capture(&states[0], m);
    size_t done = 0, refused = 0, ok_by_op[4] = {0, 0, 0, 0};
    static const char* op_names[4] = {"refine region", "refine co-region", "contract region",
                                      "contract co-region"};
    for (size_t i = 0; i < CALLS; ++i) {
        const uint32_t F = (uint32_t)states[done].face_count;
        const uint32_t face = rng_below(F);
        const uint32_t op = rng_below(4);
        const double t = rng_range(0.1, 0.9);
        char what[160];
        snprintf(what, sizeof what, "junction, call %zu: %s of face %u (t = %.3f)", i, op_names[op], face, t);
        int ok = 0;
        if (op == 0) ok = check_refine_region(m, face, t, what, 2);
        else if (op == 1) ok = check_refine_coregion(m, face, t, what, 2);
        else {
            const contract_outcome r = check_contract(m, face, (int)(op - 2), what, 2);
            CHECK(r != BROKEN, "%s: failed unexpectedly", what);
            ok = r == CONTRACTED;
            refused += r == REFUSED;
            if (r == REFUSED)
                CHECK(state_matches(&states[done], m), "%s: the refusal changed the mesh", what);
        }
        if (!ok) continue;
        ++ok_by_op[op];
        state_capture(&states[++done], m);
        CHECK_EQ(journal_info(m).undo_steps, done);
    }
    CHECK(ok_by_op[0] > 0 && ok_by_op[1] > 0 && ok_by_op[2] > 0 && ok_by_op[3] > 0,
          "every operation must succeed at least once (%zu, %zu, %zu, %zu)", ok_by_op[0], ok_by_op[1],
          ok_by_op[2], ok_by_op[3]);
    CHECK(refused > 0, "the sequence never met a refusal");
    CHECK_EQ(done + refused, CALLS);
    for (size_t i = done; i > 0; --i) {
        if (!CHECK_OK(pam_journal_undo(m))) break;
        CHECK(state_matches(&states[i - 1], m), "undo to step %zu is not bit-identical", i - 1);
    }
    CHECK_STATUS(pam_journal_undo(m), PAM_ERR_NOTHING_TO_UNDO);
    for (size_t i = 1; i <= done; ++i) {
        if (!CHECK_OK(pam_journal_redo(m))) break;
        CHECK(state_matches(&states[i], m), "redo to step %zu is not bit-identical", i);
    }
    CHECK_STATUS(pam_journal_redo(m), PAM_ERR_NOTHING_TO_REDO);
    check_pam_structure(m, "junction after the random sequence", 2);
    for (size_t i = 0; i <= done; ++i) state_free(&states[i]);
    free(states);
    pam_mesh_destroy(m);
}

/* An annular region between a simple loop and a junction loop whose
 * junction side passes through one vertex twice (two of the region's spines
 * end at it), reached from junction 1x1 by 13 operations (t = 1/2). Merging
 * the spines identifies two vertices of the simple loop with that vertex;
 * the contraction must either be refused or give exactly that mesh. */
void test_contract_region_junction_side_twice(void) {
    typedef struct step {
        int op; /* 0 refine region, 1 refine co-region, 2 contract region, 3 contract co-region */
        uint32_t face;
    } step;
    static const step steps[] = {{0, 22}, {0, 11}, {3, 25}, {1, 6}, {0, 2}, {2, 5}, {2, 20},
                                 {1, 20}, {2, 3}, {3, 19}, {1, 10}, {0, 5}, {3, 18}};
    pam_mesh* m = NULL;
    if (!CHECK_OK(make_junction_1x1(&m))) return;
    for (size_t i = 0; i < sizeof steps / sizeof steps[0]; ++i) {
        const step* s = &steps[i];
        pam_status st;
        if (s->op == 0) st = pam_mesh_refine_region(NULL, NULL, m, s->face, 0.5);
        else if (s->op == 1) st = pam_mesh_refine_coregion(NULL, NULL, m, s->face, 0.5);
        else st = k_contract[s->op - 2](m, s->face);
        if (!CHECK(st == PAM_OK, "step %zu (op %d, face %u): %s: %s", i, s->op, s->face, pam_status_name(st),
                   pam_last_error_message())) {
            pam_mesh_destroy(m);
            return;
        }
    }
    check_pam_structure(m, "junction 1x1 after 13 steps", 2);
    /* Face 27's region: 6 quads, 6 spines, but only 5 distinct vertices on
     * its junction side. */
    layout L;
    if (layout_capture(&L, m)) {
        const uint32_t region = L.face_region[27];
        uint32_t* spine_ends = (uint32_t*)test_calloc(L.s.vertex_count, sizeof(uint32_t));
        size_t spines = 0, shared = 0;
        for (size_t e = 0; e < L.s.edge_count; ++e) {
            if (L.s.edge_kinds[e] != PAM_EDGE_SPINE) continue;
            const uint32_t x = L.s.edge_vertices[2 * e], y = L.s.edge_vertices[2 * e + 1];
            int in_region = 0;
            for (size_t f = 0; f < L.s.face_count && !in_region; ++f) {
                if (L.face_region[f] != region) continue;
                int hx = 0, hy = 0;
                for (uint32_t i = 0; i < L.s.sizes[f]; ++i) {
                    hx |= L.s.indices[L.face_offset[f] + i] == x;
                    hy |= L.s.indices[L.face_offset[f] + i] == y;
                }
                in_region = hx && hy;
            }
            if (!in_region) continue;
            ++spines;
            shared += ++spine_ends[x] == 2;
            shared += ++spine_ends[y] == 2;
        }
        CHECK(spines == 6 && shared == 1, "the set-up changed: %zu spines, %zu vertices on two of them", spines,
              shared);
        free(spine_ends);
    }
    layout_free(&L);
    const contract_outcome r = check_contract(m, 27, 0, "junction 1x1, region of face 27", 2);
    CHECK(r != BROKEN, "contracting the region of face 27 failed unexpectedly");
    pam_mesh_destroy(m);
}
