/*
 * tests/c — triangle mesh -> PAM conversion (§4) through the C ABI:
 * pam_convert_options_init, pam_example_create_creature, pam_convert_run with each
 * kind of field, pam_field_compute, pam_field_find_constraints,
 * pam_convert_run_file, the progress callback and cancelling, and the rejection
 * of bad input (status, message, and *out left alone).
 *
 * The input is the built-in creature at a coarse grid (resolution 32, about
 * 6k triangles) sliced into 40 levels, so that every conversion takes a few
 * hundredths of a second; the distance to the input is only measured where
 * it is the point of the test.
 */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { kLegs = 4, kResolution = 32, kSlices = 40 };

/* ---- helpers ------------------------------------------------------------ */

/* A triangle mesh built in the test (the creature, or edits of it). */
typedef struct tri_mesh {
    double* positions; /* 3 per vertex */
    size_t vertex_count;
    uint32_t* triangles; /* 3 per triangle */
    size_t triangle_count;
    double tips[3 * 10]; /* the creature's tips: head, tail, feet */
    size_t tip_count;
} tri_mesh;

static void tri_free(tri_mesh* t) {
    free(t->positions);
    free(t->triangles);
    memset(t, 0, sizeof *t);
}

/* The built-in creature through query-then-fill (checked to succeed). Room
 * for `spare_vertices` and `spare_triangles` more is allocated so tests can
 * append elements. The capacities passed are the array lengths in doubles
 * and indices (3 per element), which satisfies the call however it counts. */
static tri_mesh creature_spare(uint32_t legs, uint32_t resolution, size_t spare_vertices,
                               size_t spare_triangles) {
    tri_mesh t;
    memset(&t, 0, sizeof t);
    size_t nv = 0, nt = 0;
    CHECK_OK(pam_example_create_creature(NULL, 0, &nv, NULL, 0, &nt, NULL, legs, resolution));
    t.positions = (double*)test_calloc(3 * (nv + spare_vertices), sizeof(double));
    t.triangles = (uint32_t*)test_calloc(3 * (nt + spare_triangles), sizeof(uint32_t));
    size_t nv2 = 0, nt2 = 0;
    CHECK_OK(pam_example_create_creature(t.positions, 3 * nv, &nv2, t.triangles, 3 * nt, &nt2, t.tips, legs,
                                  resolution));
    CHECK(nv2 == nv && nt2 == nt, "counts changed between query and fill: %zu/%zu then %zu/%zu", nv, nt,
          nv2, nt2);
    t.vertex_count = nv;
    t.triangle_count = nt;
    t.tip_count = (size_t)legs + 2;
    return t;
}

static tri_mesh creature(uint32_t legs, uint32_t resolution) {
    return creature_spare(legs, resolution, 0, 0);
}

/* The defaults with the fast settings of this file. */
static pam_convert_options fast_options(void) {
    pam_convert_options o;
    pam_convert_options_init(&o);
    o.slices = kSlices;
    o.report_distance = 0;
    return o;
}

static pam_convert_report empty_report(void) {
    pam_convert_report r;
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    return r;
}

static pam_status convert(pam_mesh** out, pam_convert_report* report, const tri_mesh* t,
                          const pam_convert_options* o) {
    return pam_convert_run(out, report, t->positions, t->vertex_count, t->triangles, t->triangle_count, o);
}

static double bbox_diagonal(const tri_mesh* t) {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t v = 0; v < t->vertex_count; ++v)
        for (int c = 0; c < 3; ++c) {
            const double x = t->positions[3 * v + c];
            if (x < lo[c]) lo[c] = x;
            if (x > hi[c]) hi[c] = x;
        }
    double d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += (hi[c] - lo[c]) * (hi[c] - lo[c]);
    return sqrt(d2);
}

static double distance3(const double* a, const double* b) {
    double d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += (a[c] - b[c]) * (a[c] - b[c]);
    return sqrt(d2);
}

static uint32_t nearest_vertex(const tri_mesh* t, const double* p) {
    uint32_t best = 0;
    double best_d = INFINITY;
    for (size_t v = 0; v < t->vertex_count; ++v) {
        const double d = distance3(t->positions + 3 * v, p);
        if (d < best_d) {
            best_d = d;
            best = (uint32_t)v;
        }
    }
    return best;
}

/* Connected parts of a mesh's faces, read through the ABI (union-find). */
static uint32_t find_root(uint32_t* parent, uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

static size_t mesh_parts(const pam_mesh* m) {
    size_t nv = 0, nf = 0, ni = 0;
    CHECK_OK(pam_mesh_get_positions(NULL, 0, &nv, m));
    CHECK_OK(pam_mesh_get_faces(NULL, 0, NULL, 0, &nf, &ni, m));
    uint32_t* sizes = (uint32_t*)test_calloc(nf, sizeof(uint32_t));
    uint32_t* indices = (uint32_t*)test_calloc(ni, sizeof(uint32_t));
    uint32_t* parent = (uint32_t*)test_calloc(nv, sizeof(uint32_t));
    size_t parts = 0;
    if (CHECK_OK(pam_mesh_get_faces(sizes, nf, indices, ni, &nf, &ni, m))) {
        for (uint32_t v = 0; v < nv; ++v) parent[v] = v;
        size_t c = 0;
        for (size_t f = 0; f < nf; ++f) {
            for (uint32_t k = 1; k < sizes[f]; ++k)
                parent[find_root(parent, indices[c + k])] = find_root(parent, indices[c]);
            c += sizes[f];
        }
        for (uint32_t v = 0; v < nv; ++v) parts += find_root(parent, v) == v;
    }
    free(sizes);
    free(indices);
    free(parent);
    return parts;
}

/* The call must fail with `want`, name the problem (`needle` in the
 * message) and leave *out alone (the caller passes MESH_SENTINEL). */
static void check_rejects(pam_status got, pam_mesh* out, pam_status want, const char* needle,
                          const char* expr, const char* file, int line) {
    char message[1024];
    snprintf(message, sizeof message, "%s", pam_last_error_message());
    check_status(got, want, file, line, expr);
    check_record(strstr(message, needle) != NULL, file, line, expr,
                 "the message \"%s\" does not mention \"%s\"", message, needle);
    check_record(out == MESH_SENTINEL, file, line, expr, "a failed call wrote *out");
    if (got == PAM_OK && out != MESH_SENTINEL) pam_mesh_destroy(out);
}
/* The call runs first (so `out` is read after it), then *out is reset. */
#define CHECK_REJECTS(call, out, want, needle)                                    \
    do {                                                                          \
        const pam_status status_ = (call);                                        \
        check_rejects(status_, (out), (want), (needle), #call, __FILE__, __LINE__); \
        (out) = MESH_SENTINEL;                                                    \
    } while (0)

/* ---- options and the example -------------------------------------------- */

void test_convert_options_init(void) {
    pam_convert_options o;
    fill_sentinel(&o, sizeof o);
    pam_convert_options_init(&o);
    CHECK_EQ(o.struct_size, sizeof(pam_convert_options));
    CHECK_EQ(o.slices, 100);
    CHECK(o.target_edge == 0, "target_edge %g", o.target_edge);
    CHECK_EQ(o.zero_level_samples, 0);
    CHECK_EQ(o.adaptive_sampling, 1);
    CHECK_EQ(o.surface_spacing, 1);
    CHECK_NEAR(o.fit_tolerance, 0.012, 1e-15);
    CHECK_EQ(o.fit_rounds, 6);
    CHECK_EQ(o.report_distance, 1);
    CHECK_EQ(o.field, PAM_FIELD_AUTOMATIC);
    CHECK(o.constraint_vertices == NULL && o.constraint_values == NULL, "constraint arrays not NULL");
    CHECK_EQ(o.constraint_count, 0);
    CHECK(o.axis[0] == 0 && o.axis[1] == 1 && o.axis[2] == 0, "axis (%g, %g, %g)", o.axis[0], o.axis[1],
          o.axis[2]);
    CHECK(o.field_values == NULL, "field_values not NULL");
    CHECK_NEAR(o.persistence, 0.06, 1e-15);
    CHECK(o.progress == NULL && o.progress_user == NULL, "progress callback not NULL");
    pam_convert_options_init(NULL); /* a no-op, not a crash */
}

void test_example_creature(void) {
    size_t nv = 0, nt = 0;
    CHECK_OK(pam_example_create_creature(NULL, 0, &nv, NULL, 0, &nt, NULL, kLegs, kResolution));
    CHECK(nv > 1000 && nt > 2000, "a tiny creature: %zu vertices, %zu triangles", nv, nt);
    /* Closed, genus 0: V - E + F = 2 with E = 3F/2. */
    CHECK_EQ((long long)nt, 2 * ((long long)nv - 2));

    tri_mesh t = creature(kLegs, kResolution);
    size_t bad_index = 0, bad_position = 0;
    for (size_t i = 0; i < 3 * t.triangle_count; ++i) bad_index += t.triangles[i] >= t.vertex_count;
    for (size_t i = 0; i < 3 * t.vertex_count; ++i) bad_position += !isfinite(t.positions[i]);
    CHECK_EQ(bad_index, 0);
    CHECK_EQ(bad_position, 0);
    /* legs + 2 tips, written and nothing after them; each on the surface's
     * outskirts: the nearest vertex is close compared with the size. */
    double tips[3 * (kLegs + 3)];
    fill_sentinel(tips, sizeof tips);
    size_t a = 0, b = 0;
    CHECK_OK(pam_example_create_creature(NULL, 0, &a, NULL, 0, &b, tips, kLegs, kResolution));
    CHECK(!is_sentinel(tips, 3 * (kLegs + 2) * sizeof(double)), "the tips were not written");
    CHECK(is_sentinel(tips + 3 * (kLegs + 2), 3 * sizeof(double)), "more than legs + 2 tips written");
    const double diagonal = bbox_diagonal(&t);
    for (size_t i = 0; i < t.tip_count; ++i) {
        const double d = distance3(t.positions + 3 * nearest_vertex(&t, t.tips + 3 * i), t.tips + 3 * i);
        CHECK(d < 0.03 * diagonal, "tip %zu is %g from the surface (diagonal %g)", i, d, diagonal);
    }

    /* Deterministic: the same call gives the same arrays. */
    tri_mesh u = creature(kLegs, kResolution);
    CHECK(u.vertex_count == t.vertex_count && u.triangle_count == t.triangle_count &&
              memcmp(u.positions, t.positions, 3 * t.vertex_count * sizeof(double)) == 0 &&
              memcmp(u.triangles, t.triangles, 3 * t.triangle_count * sizeof(uint32_t)) == 0,
          "two identical calls gave different creatures");
    tri_free(&u);
    /* Finer grids give more triangles (about 40 r^2). */
    size_t nv2 = 0, nt2 = 0;
    CHECK_OK(pam_example_create_creature(NULL, 0, &nv2, NULL, 0, &nt2, NULL, kLegs, 2 * kResolution));
    CHECK(nt2 > 3 * nt, "resolution %d: %zu triangles, %d: %zu", kResolution, nt, 2 * kResolution, nt2);

    /* Buffers too small (too small however the capacity is counted): an
     * error, nothing written, the counts still stored. */
    double* pos = (double*)test_calloc(3 * nv, sizeof(double));
    uint32_t* tri = (uint32_t*)test_calloc(3 * nt, sizeof(uint32_t));
    fill_sentinel(pos, 3 * nv * sizeof(double));
    fill_sentinel(tri, 3 * nt * sizeof(uint32_t));
    a = b = 0;
    CHECK_STATUS(pam_example_create_creature(pos, nv - 1, &a, tri, 3 * nt, &b, NULL, kLegs, kResolution),
                 PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(a == nv && b == nt, "counts after a short buffer: %zu %zu", a, b);
    CHECK_STATUS(pam_example_create_creature(pos, 3 * nv, &a, tri, nt - 1, &b, NULL, kLegs, kResolution),
                 PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(pos, 3 * nv * sizeof(double)) && is_sentinel(tri, 3 * nt * sizeof(uint32_t)),
          "a short buffer call wrote the buffers");
    /* Positions only, triangles only. */
    CHECK_OK(pam_example_create_creature(pos, 3 * nv, &a, NULL, 0, &b, NULL, kLegs, kResolution));
    CHECK(memcmp(pos, t.positions, 3 * nv * sizeof(double)) == 0, "positions alone differ");
    CHECK_OK(pam_example_create_creature(NULL, 0, &a, tri, 3 * nt, &b, NULL, kLegs, kResolution));
    CHECK(memcmp(tri, t.triangles, 3 * nt * sizeof(uint32_t)) == 0, "triangles alone differ");

    /* Options out of range. */
    CHECK_STATUS(pam_example_create_creature(NULL, 0, &a, NULL, 0, &b, NULL, 9, kResolution),
                 PAM_ERR_INVALID_ARGUMENT);
    CHECK(strstr(pam_last_error_message(), "legs") != NULL, "%s", pam_last_error_message());
    CHECK_STATUS(pam_example_create_creature(NULL, 0, &a, NULL, 0, &b, NULL, kLegs, 23), PAM_ERR_INVALID_ARGUMENT);
    CHECK(strstr(pam_last_error_message(), "resolution") != NULL, "%s", pam_last_error_message());
    CHECK_STATUS(pam_example_create_creature(NULL, 0, &a, NULL, 0, &b, NULL, kLegs, 2001), PAM_ERR_INVALID_ARGUMENT);
    CHECK(strstr(pam_last_error_message(), "resolution") != NULL, "%s", pam_last_error_message());
    CHECK_STATUS(pam_example_create_creature(NULL, 0, NULL, NULL, 0, &b, NULL, kLegs, kResolution),
                 PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_example_create_creature(NULL, 0, &a, NULL, 0, NULL, NULL, kLegs, kResolution),
                 PAM_ERR_INVALID_ARGUMENT);
    /* The extremes of the range are accepted. */
    CHECK_OK(pam_example_create_creature(NULL, 0, &a, NULL, 0, &b, NULL, 0, 24));
    CHECK_OK(pam_example_create_creature(NULL, 0, &a, NULL, 0, &b, NULL, 8, 24));
    free(pos);
    free(tri);
    tri_free(&t);
}

/* ---- conversions --------------------------------------------------------- */

void test_convert_creature(void) {
    tri_mesh t = creature(kLegs, kResolution);
    const pam_convert_options o = fast_options();
    pam_convert_report r = empty_report();
    pam_mesh* m = NULL;
    if (!CHECK_OK(convert(&m, &r, &t, &o)) || !CHECK(m != NULL, "no mesh")) {
        tri_free(&t);
        return;
    }
    check_pam_structure(m, "converted creature", 2); /* genus 0: V - E + F = 2 */
    const pam_counts c = get_counts(m);
    CHECK_EQ(r.struct_size, sizeof r);
    CHECK_EQ(r.triangles_in, t.triangle_count);
    CHECK_EQ(r.components, 1);
    CHECK_EQ(r.genus, 0);
    CHECK(r.levels >= kSlices / 2 && r.inserted_levels <= r.levels, "levels %u (%u inserted)", r.levels,
          r.inserted_levels);
    CHECK_EQ(r.faces, c.faces);
    CHECK_EQ(r.quads, c.quads);
    CHECK_EQ(r.triangles, c.triangles);
    CHECK_EQ(r.quads + r.triangles, r.faces);
    CHECK_EQ(r.poles, c.poles);
    CHECK_EQ(r.poles, kLegs + 2); /* one per tip: head, tail, feet */
    CHECK_EQ(r.regions, c.regions);
    CHECK_EQ(r.skeleton_nodes, c.skeleton_nodes);
    CHECK_EQ(mesh_parts(m), 1);
    /* Slicing gives rings of quads; triangles only fan around the poles. */
    CHECK(r.quads > 9 * r.triangles, "%u quads, %u triangles", r.quads, r.triangles);
    CHECK_NEAR(r.diagonal, bbox_diagonal(&t), 1e-12 * bbox_diagonal(&t));
    CHECK(r.max_distance == 0 && r.rms_distance == 0, "distance measured with report_distance 0: %g %g",
          r.max_distance, r.rms_distance);
    CHECK(isfinite(r.field_seconds) && r.field_seconds >= 0 && isfinite(r.convert_seconds) &&
              r.convert_seconds > 0,
          "times %g %g", r.field_seconds, r.convert_seconds);
    const pam_journal_info j = journal_info(m);
    CHECK(j.undo_steps == 0 && j.redo_steps == 0, "the new PAM's journal is not empty");

    /* report may be NULL; the result is the same. */
    pam_mesh* m2 = NULL;
    if (CHECK_OK(convert(&m2, NULL, &t, &o))) {
        const pam_counts c2 = get_counts(m2);
        CHECK(c2.vertices == c.vertices && c2.faces == c.faces && c2.poles == c.poles,
              "a second conversion differs: %zu/%zu/%zu vs %zu/%zu/%zu", c2.vertices, c2.faces, c2.poles,
              c.vertices, c.faces, c.poles);
    }
    pam_mesh_destroy(m2);

    /* options may be NULL: the defaults (100 slices, distance measured). */
    pam_convert_report d = empty_report();
    pam_mesh* m3 = NULL;
    if (CHECK_OK(convert(&m3, &d, &t, NULL))) {
        CHECK(d.levels > r.levels, "100 slices give %u levels, %d give %u", d.levels, kSlices, r.levels);
        CHECK(d.max_distance > 0 && d.rms_distance > 0, "default report without distance");
        CHECK_EQ(d.poles, kLegs + 2);
        pam_violation v;
        pam_violation_init(&v);
        CHECK_OK(pam_mesh_validate(&v, m3, NULL));
    }
    pam_mesh_destroy(m3);
    pam_mesh_destroy(m);
    tri_free(&t);
}

void test_convert_distance(void) {
    tri_mesh t = creature(kLegs, kResolution);
    pam_convert_options o = fast_options();
    o.report_distance = 1;
    pam_convert_report r = empty_report();
    pam_mesh* m = NULL;
    if (CHECK_OK(convert(&m, &r, &t, &o))) {
        CHECK(r.max_distance > 0 && r.max_distance < 0.02, "max distance %g of the diagonal", r.max_distance);
        CHECK(r.rms_distance > 0 && r.rms_distance < 0.005, "RMS distance %g of the diagonal",
              r.rms_distance);
        CHECK(r.rms_distance <= r.max_distance, "RMS %g above max %g", r.rms_distance, r.max_distance);
    }
    pam_mesh_destroy(m);
    /* Switching the fit off leaves the PAM further from the input. */
    o.fit_tolerance = 0;
    pam_convert_report unfit = empty_report();
    m = NULL;
    if (CHECK_OK(convert(&m, &unfit, &t, &o))) {
        CHECK_EQ(unfit.levels - unfit.inserted_levels, r.levels - r.inserted_levels);
        CHECK(unfit.inserted_levels < r.inserted_levels, "%u levels inserted without the fit, %u with",
              unfit.inserted_levels, r.inserted_levels);
        CHECK(unfit.max_distance > r.max_distance, "max distance %g without the fit, %g with",
              unfit.max_distance, r.max_distance);
    }
    pam_mesh_destroy(m);
    tri_free(&t);
}

void test_convert_two_parts(void) {
    tri_mesh t = creature(kLegs, kResolution);
    const size_t nv = t.vertex_count, nt = t.triangle_count;
    tri_mesh two;
    memset(&two, 0, sizeof two);
    two.vertex_count = 2 * nv;
    two.triangle_count = 2 * nt;
    two.positions = (double*)test_calloc(6 * nv, sizeof(double));
    two.triangles = (uint32_t*)test_calloc(6 * nt, sizeof(uint32_t));
    const double shift = 2 * bbox_diagonal(&t); /* far enough apart not to touch */
    memcpy(two.positions, t.positions, 3 * nv * sizeof(double));
    memcpy(two.triangles, t.triangles, 3 * nt * sizeof(uint32_t));
    for (size_t v = 0; v < nv; ++v) {
        two.positions[3 * (nv + v)] = t.positions[3 * v] + shift;
        two.positions[3 * (nv + v) + 1] = t.positions[3 * v + 1];
        two.positions[3 * (nv + v) + 2] = t.positions[3 * v + 2];
    }
    for (size_t i = 0; i < 3 * nt; ++i) two.triangles[3 * nt + i] = t.triangles[i] + (uint32_t)nv;

    const pam_convert_options o = fast_options();
    pam_convert_report r = empty_report();
    pam_mesh* m = NULL;
    if (CHECK_OK(convert(&m, &r, &two, &o))) {
        CHECK_EQ(r.components, 2);
        CHECK_EQ(r.genus, 0);
        CHECK_EQ(r.triangles_in, 2 * nt);
        CHECK_EQ(r.poles, 2 * (kLegs + 2));
        CHECK_EQ(mesh_parts(m), 2);
        check_pam_structure(m, "two creatures", 4); /* two spheres */
        const pam_counts c = get_counts(m);
        CHECK_EQ(r.faces, c.faces);
        CHECK_EQ(c.poles, 2 * (kLegs + 2));
    }
    pam_mesh_destroy(m);
    tri_free(&two);
    tri_free(&t);
}

void test_convert_harmonic_constraints(void) {
    tri_mesh t = creature(kLegs, kResolution);
    /* Head tip 0, first foot 1: a field with exactly these two extrema. */
    const uint32_t cv[2] = {nearest_vertex(&t, t.tips), nearest_vertex(&t, t.tips + 3 * 2)};
    const double cx[2] = {0.0, 1.0};
    pam_convert_options o = fast_options();
    o.field = PAM_FIELD_HARMONIC;
    o.constraint_vertices = cv;
    o.constraint_values = cx;
    o.constraint_count = 2;
    pam_convert_report r = empty_report();
    pam_mesh* m = NULL;
    if (CHECK_OK(convert(&m, &r, &t, &o))) {
        check_pam_structure(m, "harmonic creature", 2);
        CHECK_EQ(r.components, 1);
        /* A harmonic field has no extrema but its constraints: two poles. */
        CHECK_EQ(r.poles, 2);
        CHECK_EQ(get_counts(m).poles, 2);
    }
    pam_mesh_destroy(m);
    /* The field itself: the constraints kept, everything between (the
     * maximum principle of the mean-value Laplacian's positive weights). */
    double* f = (double*)test_calloc(t.vertex_count, sizeof(double));
    size_t n = 0;
    if (CHECK_OK(pam_field_compute(f, t.vertex_count, &n, t.positions, t.vertex_count, t.triangles,
                                   t.triangle_count, &o))) {
        CHECK_EQ(n, t.vertex_count);
        CHECK(f[cv[0]] == 0.0 && f[cv[1]] == 1.0, "constraints %g %g", f[cv[0]], f[cv[1]]);
        size_t outside = 0;
        for (size_t v = 0; v < n; ++v) outside += !(f[v] >= -1e-9 && f[v] <= 1 + 1e-9);
        CHECK_EQ(outside, 0);
    }
    free(f);
    tri_free(&t);
}

void test_convert_coordinate_field(void) {
    tri_mesh t = creature(kLegs, kResolution);
    pam_convert_options o = fast_options();
    o.field = PAM_FIELD_COORDINATE;
    o.axis[0] = 2; /* along x (head to tail); the length does not matter */
    o.axis[1] = 0;
    o.axis[2] = 0;
    pam_convert_report r = empty_report();
    pam_mesh* m = NULL;
    if (CHECK_OK(convert(&m, &r, &t, &o))) {
        check_pam_structure(m, "creature sliced along x", 2);
        CHECK_EQ(r.components, 1);
        CHECK(r.poles >= 2, "%u poles", r.poles);
        CHECK_EQ(r.poles, get_counts(m).poles);
    }
    pam_mesh_destroy(m);
    /* The field is pam_field_compute_coordinate's. */
    double* f = (double*)test_calloc(t.vertex_count, sizeof(double));
    double* g = (double*)test_calloc(t.vertex_count, sizeof(double));
    size_t n = 0, k = 0;
    if (CHECK_OK(pam_field_compute(f, t.vertex_count, &n, t.positions, t.vertex_count, t.triangles,
                                   t.triangle_count, &o)) &&
        CHECK_OK(pam_field_compute_coordinate(g, t.vertex_count, &k, t.positions, t.vertex_count, o.axis)))
        CHECK(n == k && memcmp(f, g, n * sizeof(double)) == 0, "the coordinate fields differ");
    /* A zero axis is refused. */
    o.axis[0] = 0;
    m = MESH_SENTINEL;
    CHECK_REJECTS(convert(&m, NULL, &t, &o), m, PAM_ERR_INVALID_ARGUMENT, "axis");
    free(f);
    free(g);
    tri_free(&t);
}

void test_convert_given_field(void) {
    tri_mesh t = creature(kLegs, kResolution);
    const pam_convert_options automatic = fast_options();
    size_t n = 0;
    CHECK_OK(pam_field_compute(NULL, 0, &n, t.positions, t.vertex_count, t.triangles, t.triangle_count,
                               &automatic));
    CHECK_EQ(n, t.vertex_count);
    double* f = (double*)test_calloc(t.vertex_count, sizeof(double));
    fill_sentinel(f, t.vertex_count * sizeof(double));
    CHECK_STATUS(pam_field_compute(f, t.vertex_count - 1, &n, t.positions, t.vertex_count, t.triangles,
                                   t.triangle_count, &automatic),
                 PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(f, t.vertex_count * sizeof(double)), "a short buffer was written");
    CHECK_STATUS(pam_field_compute(f, t.vertex_count, NULL, t.positions, t.vertex_count, t.triangles,
                                   t.triangle_count, &automatic),
                 PAM_ERR_INVALID_ARGUMENT);
    if (!CHECK_OK(pam_field_compute(f, t.vertex_count, &n, t.positions, t.vertex_count, t.triangles,
                                    t.triangle_count, &automatic))) {
        free(f);
        tri_free(&t);
        return;
    }
    /* The automatic field takes the automatic constraints' values. */
    uint32_t cv[16];
    double cx[16];
    size_t nc = 0;
    if (CHECK_OK(pam_field_find_constraints(cv, cx, 16, &nc, t.positions, t.vertex_count, t.triangles,
                                              t.triangle_count, 0)))
        for (size_t i = 0; i < nc; ++i)
            CHECK(f[cv[i]] == cx[i], "f[%u] = %g, constrained to %g", cv[i], f[cv[i]], cx[i]);

    pam_convert_report ra = empty_report(), rg = empty_report();
    pam_mesh *ma = NULL, *mg = NULL;
    pam_convert_options given = fast_options();
    given.field = PAM_FIELD_GIVEN;
    given.field_values = f;
    if (CHECK_OK(convert(&ma, &ra, &t, &automatic)) && CHECK_OK(convert(&mg, &rg, &t, &given))) {
        CHECK_EQ(rg.faces, ra.faces);
        CHECK_EQ(rg.levels, ra.levels);
        CHECK_EQ(rg.poles, ra.poles);
        CHECK_EQ(rg.regions, ra.regions);
        CHECK_EQ(get_counts(mg).vertices, get_counts(ma).vertices);
    }
    pam_mesh_destroy(ma);
    pam_mesh_destroy(mg);
    free(f);
    tri_free(&t);
}

void test_convert_auto_constraints(void) {
    const uint32_t legs_cases[2] = {kLegs, 0};
    for (int k = 0; k < 2; ++k) {
        const uint32_t legs = legs_cases[k];
        tri_mesh t = creature(legs, kResolution);
        size_t n = 0;
        CHECK_OK(pam_field_find_constraints(NULL, NULL, 0, &n, t.positions, t.vertex_count, t.triangles,
                                              t.triangle_count, 0));
        /* One root (0) and one tip (1) per other protrusion: the head,
         * tail and feet are legs + 2 protrusions in all. */
        CHECK_EQ(n, legs + 2);
        uint32_t cv[16];
        double cx[16];
        if (n > 16 || n == 0) {
            tri_free(&t);
            continue;
        }
        fill_sentinel(cv, sizeof cv);
        fill_sentinel(cx, sizeof cx);
        CHECK_STATUS(pam_field_find_constraints(cv, cx, n - 1, &n, t.positions, t.vertex_count, t.triangles,
                                                  t.triangle_count, 0),
                     PAM_ERR_BUFFER_TOO_SMALL);
        CHECK(is_sentinel(cv, sizeof cv) && is_sentinel(cx, sizeof cx), "a short buffer was written");
        if (!CHECK_OK(pam_field_find_constraints(cv, cx, 16, &n, t.positions, t.vertex_count, t.triangles,
                                                   t.triangle_count, 0))) {
            tri_free(&t);
            continue;
        }
        size_t roots = 0, tips = 0, bad_ids = 0, repeated = 0, tip_hits[10] = {0};
        const double diagonal = bbox_diagonal(&t);
        for (size_t i = 0; i < n; ++i) {
            roots += cx[i] == 0.0;
            tips += cx[i] == 1.0;
            if (cv[i] >= t.vertex_count) {
                ++bad_ids;
                continue;
            }
            for (size_t j = 0; j < i; ++j) repeated += cv[j] == cv[i];
            /* Each constraint sits at one of the creature's tips. */
            size_t best = 0;
            for (size_t q = 1; q < t.tip_count; ++q)
                if (distance3(t.positions + 3 * cv[i], t.tips + 3 * q) <
                    distance3(t.positions + 3 * cv[i], t.tips + 3 * best))
                    best = q;
            const double d = distance3(t.positions + 3 * cv[i], t.tips + 3 * best);
            CHECK(d < 0.06 * diagonal, "legs %u: constraint %zu (vertex %u) is %g from the nearest tip",
                  legs, i, cv[i], d);
            ++tip_hits[best];
        }
        CHECK_EQ(roots, 1);
        CHECK_EQ(tips, legs + 1);
        CHECK_EQ(bad_ids, 0);
        CHECK_EQ(repeated, 0);
        for (size_t q = 0; q < t.tip_count; ++q)
            CHECK(tip_hits[q] == 1, "legs %u: tip %zu has %zu constraints", legs, q, tip_hits[q]);
        /* Values only. */
        double values[16];
        CHECK_OK(pam_field_find_constraints(NULL, values, 16, &n, t.positions, t.vertex_count, t.triangles,
                                              t.triangle_count, 0));
        CHECK(memcmp(values, cx, n * sizeof(double)) == 0, "values alone differ");
        /* Errors. */
        CHECK_STATUS(pam_field_find_constraints(cv, cx, 16, NULL, t.positions, t.vertex_count, t.triangles,
                                                  t.triangle_count, 0),
                     PAM_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(pam_field_find_constraints(cv, cx, 16, &n, t.positions, t.vertex_count, t.triangles,
                                                  t.triangle_count, NAN),
                     PAM_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(pam_field_find_constraints(cv, cx, 16, &n, t.positions, t.vertex_count, t.triangles,
                                                  t.triangle_count - 1, 0),
                     PAM_ERR_INVALID_MESH);
        tri_free(&t);
    }
}

/* ---- progress and cancelling --------------------------------------------- */

typedef struct progress_log {
    const void* self;  /* progress_user must arrive unchanged */
    size_t calls;
    size_t cancel_at;  /* return nonzero on this call (1-based); 0: never; SIZE_MAX: the last (report, 1);
                          SIZE_MAX - 1: the first call of the front stage */
    int first_stage, last_stage;
    double last_fraction;
    size_t stage_decreases, fraction_decreases, fraction_out_of_range, wrong_user;
    unsigned stages_seen; /* bit per stage */
} progress_log;

static int record_progress(pam_convert_stage stage, double fraction, void* user) {
    progress_log* log = (progress_log*)user;
    if (log->self != log) {
        ++log->wrong_user; /* cannot happen unless user is garbage; counted, not trusted */
        return 0;
    }
    ++log->calls;
    const int s = (int)stage;
    if (log->calls == 1) log->first_stage = s;
    else if (s < log->last_stage) ++log->stage_decreases;
    else if (s == log->last_stage && fraction < log->last_fraction) ++log->fraction_decreases;
    if (!(fraction >= 0 && fraction <= 1)) ++log->fraction_out_of_range;
    if (s >= 0 && s < 32) log->stages_seen |= 1u << s;
    log->last_stage = s;
    log->last_fraction = fraction;
    if (log->cancel_at == SIZE_MAX) return stage == PAM_CONVERT_REPORT && fraction == 1.0;
    if (log->cancel_at == SIZE_MAX - 1) return stage == PAM_CONVERT_FRONT;
    return log->cancel_at != 0 && log->calls == log->cancel_at;
}

static void new_log(progress_log* log, size_t cancel_at) {
    memset(log, 0, sizeof *log);
    log->self = log;
    log->cancel_at = cancel_at;
    log->first_stage = log->last_stage = -1;
}

void test_convert_progress(void) {
    tri_mesh t = creature(kLegs, kResolution);
    pam_convert_options o = fast_options();
    o.report_distance = 1; /* so the report stage has work */
    progress_log log;
    new_log(&log, 0);
    o.progress = record_progress;
    o.progress_user = &log;
    pam_mesh* m = NULL;
    if (CHECK_OK(convert(&m, NULL, &t, &o))) {
        CHECK(log.calls >= 6, "%zu progress calls", log.calls);
        CHECK_EQ(log.wrong_user, 0);
        CHECK_EQ(log.stage_decreases, 0);
        CHECK_EQ(log.fraction_decreases, 0);
        CHECK_EQ(log.fraction_out_of_range, 0);
        CHECK_EQ(log.first_stage, PAM_CONVERT_FIELD);
        CHECK_EQ(log.last_stage, PAM_CONVERT_REPORT);
        CHECK(log.last_fraction == 1.0, "the last call reports %g", log.last_fraction);
        CHECK(log.stages_seen == (1u << (PAM_CONVERT_REPORT + 1)) - 1, "stages seen: %#x", log.stages_seen);
    }
    pam_mesh_destroy(m);
    /* The same with the refits switched off and without the distance. */
    o.report_distance = 0;
    o.fit_tolerance = 0;
    new_log(&log, 0);
    m = NULL;
    if (CHECK_OK(convert(&m, NULL, &t, &o))) {
        CHECK_EQ(log.stage_decreases, 0);
        CHECK_EQ(log.fraction_out_of_range, 0);
        CHECK_EQ(log.first_stage, PAM_CONVERT_FIELD);
    }
    pam_mesh_destroy(m);
    tri_free(&t);
}

void test_convert_cancel(void) {
    tri_mesh t = creature(kLegs, kResolution);
    pam_convert_options o = fast_options();
    progress_log log;
    new_log(&log, 0);
    o.progress = record_progress;
    o.progress_user = &log;
    pam_mesh* m = NULL;
    CHECK_OK(convert(&m, NULL, &t, &o));
    pam_mesh_destroy(m);
    const size_t total = log.calls;
    CHECK(total >= 3, "%zu progress calls", total);
    /* Cancel at the first call, the second, the middle and the very last:
     * always PAM_ERR_CANCELLED and no mesh. Long steps also call back every
     * 20 ms or so, so the count varies with the machine's speed: the last
     * calls are named by what they report (the front stage's first, the
     * report stage at 1). */
    const size_t at[4] = {1, 2, SIZE_MAX - 1, SIZE_MAX};
    for (int i = 0; i < 4; ++i) {
        new_log(&log, at[i]);
        m = NULL;
        pam_convert_report r = empty_report();
        const pam_status st = convert(&m, &r, &t, &o);
        char message[512];
        snprintf(message, sizeof message, "%s", pam_last_error_message());
        CHECK_STATUS(st, PAM_ERR_CANCELLED);
        CHECK(strstr(message, "cancel") != NULL, "cancelled at call %zu: \"%s\"", at[i], message);
        CHECK(m == NULL, "cancelled at call %zu, *out was written", at[i]);
        if (at[i] < SIZE_MAX - 1)
            CHECK(log.calls == at[i], "cancelled at call %zu, the callback ran %zu times", at[i], log.calls);
        else if (at[i] == SIZE_MAX - 1)
            CHECK(log.last_stage == PAM_CONVERT_FRONT, "cancelled in the front stage, the last call reported %d",
                  log.last_stage);
        else
            CHECK(log.last_stage == PAM_CONVERT_REPORT && log.last_fraction == 1.0,
                  "cancelled at the last call, which reported stage %d at %g", log.last_stage, log.last_fraction);
        if (st == PAM_OK) pam_mesh_destroy(m);
    }
    /* A non-NULL *out is left alone too. */
    new_log(&log, SIZE_MAX - 1);
    m = MESH_SENTINEL;
    CHECK_REJECTS(convert(&m, NULL, &t, &o), m, PAM_ERR_CANCELLED, "cancel");
    tri_free(&t);
}

/* ---- bad input ------------------------------------------------------------ */

void test_convert_bad_input(void) {
    tri_mesh t = creature_spare(kLegs, kResolution, 1, 1);
    const size_t nv = t.vertex_count, nt = t.triangle_count;
    const pam_convert_options o = fast_options();
    pam_mesh* m = MESH_SENTINEL;

    /* Arguments. */
    CHECK_REJECTS(pam_convert_run(NULL, NULL, t.positions, nv, t.triangles, nt, &o), m,
                  PAM_ERR_INVALID_ARGUMENT, "out");
    CHECK_REJECTS(pam_convert_run(&m, NULL, NULL, nv, t.triangles, nt, &o), m, PAM_ERR_INVALID_ARGUMENT,
                  "positions");
    CHECK_REJECTS(pam_convert_run(&m, NULL, t.positions, nv, NULL, nt, &o), m, PAM_ERR_INVALID_ARGUMENT,
                  "triangles");
    CHECK_REJECTS(pam_convert_run(&m, NULL, t.positions, 0, t.triangles, 0, &o), m, PAM_ERR_INVALID_MESH,
                  "empty");
    pam_convert_report short_report = empty_report();
    short_report.struct_size = 0;
    CHECK_REJECTS(convert(&m, &short_report, &t, &o), m, PAM_ERR_INVALID_ARGUMENT, "report");

    /* A triangle naming a vertex that does not exist. */
    const uint32_t kept_index = t.triangles[4];
    t.triangles[4] = (uint32_t)nv + 7;
    CHECK_REJECTS(convert(&m, NULL, &t, &o), m, PAM_ERR_INVALID_ARGUMENT, "uses vertex");
    t.triangles[4] = kept_index;

    /* A NaN coordinate. */
    const double kept_coordinate = t.positions[3 * 5 + 1];
    t.positions[3 * 5 + 1] = NAN;
    CHECK_REJECTS(convert(&m, NULL, &t, &o), m, PAM_ERR_NON_FINITE, "not finite");
    t.positions[3 * 5 + 1] = INFINITY;
    CHECK_REJECTS(convert(&m, NULL, &t, &o), m, PAM_ERR_NON_FINITE, "not finite");
    t.positions[3 * 5 + 1] = kept_coordinate;

    /* Open: the last triangle removed. */
    CHECK_REJECTS(pam_convert_run(&m, NULL, t.positions, nv, t.triangles, nt - 1, &o), m,
                  PAM_ERR_INVALID_MESH, "the mesh is open");

    /* Non-manifold edge: a third triangle on an edge a -> b of triangle 0.
     * It repeats the neighbour's direction b -> a; with b < a that is the
     * first problem the check meets (its other two edges are open). */
    {
        uint32_t a = 0, b = 0;
        for (int c = 0; c < 3; ++c) {
            const uint32_t from = t.triangles[c], to = t.triangles[(c + 1) % 3];
            if (from > to) {
                a = from;
                b = to;
            }
        }
        for (int c = 0; c < 3; ++c)
            t.positions[3 * nv + c] =
                0.5 * (t.positions[3 * a + c] + t.positions[3 * b + c]) + (c == 1 ? 0.3 : 0);
        t.triangles[3 * nt] = b;
        t.triangles[3 * nt + 1] = a;
        t.triangles[3 * nt + 2] = (uint32_t)nv;
        CHECK_REJECTS(pam_convert_run(&m, NULL, t.positions, nv + 1, t.triangles, nt + 1, &o), m,
                      PAM_ERR_INVALID_MESH, "more than two faces");
    }

    /* A duplicate face: triangle 0 twice ... */
    memcpy(t.triangles + 3 * nt, t.triangles, 3 * sizeof(uint32_t));
    CHECK_REJECTS(pam_convert_run(&m, NULL, t.positions, nv, t.triangles, nt + 1, &o), m,
                  PAM_ERR_INVALID_MESH, "twice");
    /* ... and two triangles on the same three vertices, one per side: closed
     * and consistently oriented, but the same face. */
    {
        const double pillow_positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        const uint32_t pillow[6] = {0, 1, 2, 0, 2, 1};
        CHECK_REJECTS(pam_convert_run(&m, NULL, pillow_positions, 3, pillow, 2, &o), m, PAM_ERR_INVALID_MESH,
                      "duplicates");
    }

    /* A zero-area face: the first corner of triangle 0 moved to the middle
     * of the other two (no edge gets zero length). */
    {
        double kept[3];
        const uint32_t v0 = t.triangles[0], v1 = t.triangles[1], v2 = t.triangles[2];
        memcpy(kept, t.positions + 3 * v0, sizeof kept);
        for (int c = 0; c < 3; ++c)
            t.positions[3 * v0 + c] = 0.5 * (t.positions[3 * v1 + c] + t.positions[3 * v2 + c]);
        CHECK_REJECTS(convert(&m, NULL, &t, &o), m, PAM_ERR_INVALID_MESH, "zero area");
        memcpy(t.positions + 3 * v0, kept, sizeof kept);
    }

    /* Constraints. */
    pam_convert_options h = o;
    h.field = PAM_FIELD_HARMONIC;
    const uint32_t twice[2] = {0, 0};
    const double values[2] = {0.0, 1.0};
    h.constraint_vertices = twice;
    h.constraint_values = values;
    h.constraint_count = 2;
    CHECK_REJECTS(convert(&m, NULL, &t, &h), m, PAM_ERR_INVALID_ARGUMENT, "two values");
    h.constraint_count = 0;
    CHECK_REJECTS(convert(&m, NULL, &t, &h), m, PAM_ERR_INVALID_ARGUMENT, "no constraints");
    const uint32_t far_away[2] = {0, (uint32_t)nv};
    h.constraint_vertices = far_away;
    h.constraint_count = 2;
    CHECK_REJECTS(convert(&m, NULL, &t, &h), m, PAM_ERR_INVALID_ARGUMENT, "out of range");
    const uint32_t pair[2] = {0, 1};
    const double same[2] = {0.5, 0.5}, nan_value[2] = {0.0, NAN};
    h.constraint_vertices = pair;
    h.constraint_values = same;
    CHECK_REJECTS(convert(&m, NULL, &t, &h), m, PAM_ERR_INVALID_ARGUMENT, "same value");
    h.constraint_values = nan_value;
    CHECK_REJECTS(convert(&m, NULL, &t, &h), m, PAM_ERR_NON_FINITE, "not finite");
    h.constraint_vertices = NULL;
    h.constraint_values = NULL;
    CHECK_REJECTS(convert(&m, NULL, &t, &h), m, PAM_ERR_INVALID_ARGUMENT, "NULL");

    /* Given fields. */
    double* f = (double*)test_calloc(nv, sizeof(double)); /* all zero */
    pam_convert_options g = o;
    g.field = PAM_FIELD_GIVEN;
    g.field_values = f;
    CHECK_REJECTS(convert(&m, NULL, &t, &g), m, PAM_ERR_INVALID_ARGUMENT, "constant");
    for (size_t v = 0; v < nv; ++v) f[v] = t.positions[3 * v];
    f[nv / 2] = NAN;
    CHECK_REJECTS(convert(&m, NULL, &t, &g), m, PAM_ERR_NON_FINITE, "not finite");
    g.field_values = NULL;
    CHECK_REJECTS(convert(&m, NULL, &t, &g), m, PAM_ERR_INVALID_ARGUMENT, "field_values");
    free(f);

    /* Options. */
    pam_convert_options bad = o;
    bad.slices = 1;
    CHECK_REJECTS(convert(&m, NULL, &t, &bad), m, PAM_ERR_INVALID_ARGUMENT, "slices");
    bad = o;
    bad.struct_size = 0;
    CHECK_REJECTS(convert(&m, NULL, &t, &bad), m, PAM_ERR_INVALID_ARGUMENT, "struct_size");
    bad = o;
    bad.struct_size = sizeof(size_t); /* only the size field: older than any release */
    CHECK_REJECTS(convert(&m, NULL, &t, &bad), m, PAM_ERR_INVALID_ARGUMENT, "struct_size");
    bad = o;
    bad.field = (pam_field_kind)7;
    CHECK_REJECTS(convert(&m, NULL, &t, &bad), m, PAM_ERR_INVALID_ARGUMENT, "pam_field_kind");
    bad = o;
    bad.target_edge = -1;
    CHECK_REJECTS(convert(&m, NULL, &t, &bad), m, PAM_ERR_INVALID_ARGUMENT, "target_edge");
    bad = o;
    bad.fit_tolerance = NAN;
    CHECK_REJECTS(convert(&m, NULL, &t, &bad), m, PAM_ERR_INVALID_ARGUMENT, "fit_tolerance");

    /* pam_field_compute reports the same problems. */
    size_t n = 0;
    CHECK_STATUS(pam_field_compute(NULL, 0, &n, t.positions, nv, t.triangles, nt - 1, &o),
                 PAM_ERR_INVALID_MESH);
    CHECK(strstr(pam_last_error_message(), "open") != NULL, "%s", pam_last_error_message());
    tri_free(&t);
}

/* ---- files ------------------------------------------------------------------ */

static int write_tri_obj(const tri_mesh* t, size_t triangle_count, const char* path) {
    FILE* f = fopen(path, "w");
    if (!f) return 0;
    for (size_t v = 0; v < t->vertex_count; ++v)
        fprintf(f, "v %.17g %.17g %.17g\n", t->positions[3 * v], t->positions[3 * v + 1],
                t->positions[3 * v + 2]);
    for (size_t i = 0; i < triangle_count; ++i)
        fprintf(f, "f %u %u %u\n", t->triangles[3 * i] + 1, t->triangles[3 * i + 1] + 1,
                t->triangles[3 * i + 2] + 1);
    return fclose(f) == 0;
}

void test_convert_file(void) {
    tri_mesh t = creature(kLegs, kResolution);
    char path[4096], open_path[4096];
    output_path(path, sizeof path, "convert_creature.obj");
    output_path(open_path, sizeof open_path, "convert_open.obj");
    if (!CHECK(write_tri_obj(&t, t.triangle_count, path) &&
                   write_tri_obj(&t, t.triangle_count - 1, open_path),
               "cannot write the OBJ files")) {
        tri_free(&t);
        return;
    }
    const pam_convert_options o = fast_options();
    pam_convert_report from_file = empty_report(), from_arrays = empty_report();
    pam_mesh *a = NULL, *b = NULL;
    /* The file holds the same mesh (%.17g), so the same PAM comes out. */
    if (CHECK_OK(pam_convert_run_file(&a, &from_file, path, &o)) && CHECK_OK(convert(&b, &from_arrays, &t, &o))) {
        CHECK_EQ(from_file.triangles_in, t.triangle_count);
        CHECK_EQ(from_file.faces, from_arrays.faces);
        CHECK_EQ(from_file.levels, from_arrays.levels);
        CHECK_EQ(from_file.poles, kLegs + 2);
        mesh_state sa, sb;
        if (state_capture(&sa, a) && state_capture(&sb, b)) {
            CHECK(state_equal(&sa, &sb), "the PAM from the file differs from the PAM from the arrays");
            state_free(&sa);
            state_free(&sb);
        }
    }
    pam_mesh_destroy(a);
    pam_mesh_destroy(b);
    pam_mesh* m = MESH_SENTINEL;
    CHECK_REJECTS(pam_convert_run_file(&m, NULL, open_path, &o), m, PAM_ERR_INVALID_MESH, "open");
    char missing[4096];
    output_path(missing, sizeof missing, "convert_no_such_file.obj");
    CHECK_REJECTS(pam_convert_run_file(&m, NULL, missing, &o), m, PAM_ERR_IO, "convert_no_such_file.obj");
    CHECK_REJECTS(pam_convert_run_file(&m, NULL, NULL, &o), m, PAM_ERR_INVALID_ARGUMENT, "path");
    CHECK_REJECTS(pam_convert_run_file(NULL, NULL, path, &o), m, PAM_ERR_INVALID_ARGUMENT, "out");
    tri_free(&t);
}

/* ---- input types: polygons, unused vertices, orientation, many problems ---- */

/* The signed volume of a PAM (its faces as fans), positive when outward. */
static double pam_signed_volume(const pam_mesh* m) {
    size_t nv = 0, nf = 0, ni = 0;
    double volume = 0;
    if (!CHECK_OK(pam_mesh_get_positions(NULL, 0, &nv, m)) ||
        !CHECK_OK(pam_mesh_get_faces(NULL, 0, NULL, 0, &nf, &ni, m)))
        return 0;
    double* p = (double*)test_calloc(3 * nv, sizeof(double));
    uint32_t* sizes = (uint32_t*)test_calloc(nf, sizeof(uint32_t));
    uint32_t* indices = (uint32_t*)test_calloc(ni, sizeof(uint32_t));
    if (CHECK_OK(pam_mesh_get_positions(p, nv, &nv, m)) &&
        CHECK_OK(pam_mesh_get_faces(sizes, nf, indices, ni, &nf, &ni, m))) {
        size_t at = 0;
        for (size_t f = 0; f < nf; at += sizes[f], ++f)
            for (uint32_t k = 1; k + 1 < sizes[f]; ++k) {
                const double* a = p + 3 * indices[at];
                const double* b = p + 3 * indices[at + k];
                const double* c = p + 3 * indices[at + k + 1];
                volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                           a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
            }
    }
    free(p);
    free(sizes);
    free(indices);
    return volume;
}

/* A capsule along x made of quads (rings x segments) closed by a triangle
 * fan at each end (counter-clockwise from outside): quad-dominant, as
 * modelling tools export. */
enum { kRings = 12, kSegments = 16 };
static void quad_capsule(double* positions, uint32_t* sizes, uint32_t* indices, size_t* nv, size_t* nf,
                         size_t* ni) {
    const double pi = 3.14159265358979323846;
    size_t v = 0, f = 0, i = 0;
    for (int r = 0; r < kRings; ++r) {
        const double a = pi * (r + 1) / (kRings + 1);
        for (int s = 0; s < kSegments; ++s, ++v) {
            const double b = 2 * pi * s / kSegments;
            positions[3 * v] = -2 * cos(a);
            positions[3 * v + 1] = sin(a) * cos(b);
            positions[3 * v + 2] = sin(a) * sin(b);
        }
    }
    const uint32_t first = (uint32_t)v, last = (uint32_t)v + 1;
    positions[3 * v] = -2, positions[3 * v + 1] = 0, positions[3 * v + 2] = 0, ++v;
    positions[3 * v] = 2, positions[3 * v + 1] = 0, positions[3 * v + 2] = 0, ++v;
    for (int r = 0; r + 1 < kRings; ++r)
        for (int s = 0; s < kSegments; ++s) {
            const uint32_t a = (uint32_t)(r * kSegments + s), b = (uint32_t)(r * kSegments + (s + 1) % kSegments);
            sizes[f++] = 4;
            indices[i++] = a, indices[i++] = b, indices[i++] = b + kSegments, indices[i++] = a + kSegments;
        }
    for (int s = 0; s < kSegments; ++s) {
        const uint32_t a = (uint32_t)s, b = (uint32_t)((s + 1) % kSegments);
        const uint32_t top = (uint32_t)((kRings - 1) * kSegments);
        sizes[f++] = 3;
        indices[i++] = first, indices[i++] = b, indices[i++] = a;
        sizes[f++] = 3;
        indices[i++] = last, indices[i++] = top + a, indices[i++] = top + b;
    }
    *nv = v, *nf = f, *ni = i;
}

void test_convert_input_types(void) {
    pam_convert_options o = fast_options();
    o.report_distance = 1;
    pam_convert_report r = empty_report();
    pam_mesh* m = NULL;

    /* Quad-dominant input converts; the quads were split, the PAM faces out. */
    double cap_positions[3 * (kRings * kSegments + 2)];
    uint32_t cap_sizes[(kRings - 1) * kSegments + 2 * kSegments];
    uint32_t cap_indices[4 * (kRings - 1) * kSegments + 6 * kSegments];
    size_t cnv = 0, cnf = 0, cni = 0;
    quad_capsule(cap_positions, cap_sizes, cap_indices, &cnv, &cnf, &cni);
    o.field = PAM_FIELD_COORDINATE;
    o.axis[0] = 1, o.axis[1] = 0, o.axis[2] = 0;
    if (CHECK_OK(pam_convert_run_polygons(&m, &r, cap_positions, cnv, cap_sizes, cnf, cap_indices, &o))) {
        CHECK_EQ(r.split_faces, (kRings - 1) * kSegments);
        CHECK_EQ(r.triangles_in, 2 * (kRings - 1) * kSegments + 2 * kSegments);
        CHECK_EQ(r.flipped_parts, 0);
        CHECK(pam_signed_volume(m) > 0, "the PAM of the quad capsule faces inward");
        CHECK(r.max_distance < 0.02, "max distance %g", r.max_distance);
        CHECK(r.worst_scaled_jacobian > 0 && r.worst_scaled_jacobian <= 1, "worst scaled Jacobian %g",
              r.worst_scaled_jacobian);
        CHECK_EQ(r.folded_edges, 0);
    }
    pam_mesh_destroy(m);
    m = MESH_SENTINEL;
    cap_sizes[0] = 2; /* a face of two corners is named */
    CHECK_REJECTS(pam_convert_run_polygons(&m, &r, cap_positions, cnv, cap_sizes, cnf, cap_indices, &o), m,
                  PAM_ERR_INVALID_ARGUMENT, "face 0 has 2 corners");
    cap_sizes[0] = 4;
    o = fast_options();

    /* An inward copy of the creature: converted as if flipped. */
    tri_mesh t = creature_spare(kLegs, kResolution, 2, 1);
    const size_t nv = t.vertex_count, nt = t.triangle_count;
    m = NULL;
    double outward = 0;
    if (CHECK_OK(convert(&m, &r, &t, &o))) outward = pam_signed_volume(m);
    pam_mesh_destroy(m);
    CHECK(outward > 0, "the creature's PAM has volume %g", outward);
    for (size_t i = 0; i < nt; ++i) {
        const uint32_t x = t.triangles[3 * i + 1];
        t.triangles[3 * i + 1] = t.triangles[3 * i + 2];
        t.triangles[3 * i + 2] = x;
    }
    m = NULL;
    r = empty_report();
    if (CHECK_OK(convert(&m, &r, &t, &o))) {
        CHECK_EQ(r.flipped_parts, 1);
        const double v = pam_signed_volume(m);
        CHECK(fabs(v - outward) < 1e-9 * outward, "the inward copy's PAM has volume %g, the outward's %g", v,
              outward);
    }
    pam_mesh_destroy(m);
    m = MESH_SENTINEL;
    o.strict_orientation = 1;
    CHECK_REJECTS(convert(&m, NULL, &t, &o), m, PAM_ERR_INVALID_MESH, "faces inward");
    o.strict_orientation = 0;

    /* Two unused vertices appended: dropped and reported. */
    for (int k = 0; k < 6; ++k) t.positions[3 * nv + (size_t)k] = 10.0 + k;
    t.vertex_count = nv + 2;
    m = NULL;
    r = empty_report();
    if (CHECK_OK(convert(&m, &r, &t, &o))) {
        CHECK_EQ(r.dropped_vertices, 2);
        CHECK_EQ(r.flipped_parts, 1);
    }
    pam_mesh_destroy(m);

    /* Several problems at once: a hole, a duplicate face and the unused
     * vertices; one message names every class with its count. */
    memcpy(t.triangles + 3 * nt, t.triangles + 3 * (nt / 2), 3 * sizeof(uint32_t));
    m = MESH_SENTINEL;
    const uint32_t* rest = t.triangles + 3;
    CHECK_REJECTS(pam_convert_run(&m, NULL, t.positions, t.vertex_count, rest, nt, &o), m, PAM_ERR_INVALID_MESH,
                  "3 open edges in 1 boundary loop");
    CHECK_REJECTS(pam_convert_run(&m, NULL, t.positions, t.vertex_count, rest, nt, &o), m, PAM_ERR_INVALID_MESH,
                  "1 duplicate face");
    CHECK_REJECTS(pam_convert_run(&m, NULL, t.positions, t.vertex_count, rest, nt, &o), m, PAM_ERR_INVALID_MESH,
                  "the triangle mesh has 4 problems");
    CHECK_REJECTS(pam_convert_run(&m, NULL, t.positions, t.vertex_count, rest, nt, &o), m, PAM_ERR_INVALID_MESH,
                  "2 unused vertices");
    tri_free(&t);
}
