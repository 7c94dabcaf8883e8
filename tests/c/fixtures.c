/*
 * tests/c — meshes built in C, captured mesh states, and the structural
 * checks every fixture goes through.
 *
 * The polygon arrays here are written independently of the library's own
 * fixtures so that labelling, ids and counts are checked against arrays whose
 * ids the test knows.
 */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double kPi = 3.14159265358979323846;

void* test_calloc(size_t n, size_t size) {
    void* p = calloc(n ? n : 1, size ? size : 1);
    if (!p) {
        fprintf(stderr, "out of memory\n");
        exit(2);
    }
    return p;
}

static poly poly_alloc(size_t vertices, size_t faces, size_t indices) {
    poly p;
    p.vertex_count = vertices;
    p.face_count = faces;
    p.index_count = indices;
    p.positions = (double*)test_calloc(3 * vertices, sizeof(double));
    p.sizes = (uint32_t*)test_calloc(faces, sizeof(uint32_t));
    p.indices = (uint32_t*)test_calloc(indices, sizeof(uint32_t));
    return p;
}

static void set_vertex(poly* p, size_t v, double x, double y, double z) {
    p->positions[3 * v] = x;
    p->positions[3 * v + 1] = y;
    p->positions[3 * v + 2] = z;
}

/* Appends a face; *face and *corner are the running counters. */
static void add_face(poly* p, size_t* face, size_t* corner, uint32_t n, const uint32_t* v) {
    p->sizes[(*face)++] = n;
    for (uint32_t i = 0; i < n; ++i) p->indices[(*corner)++] = v[i];
}

poly poly_capsule(uint32_t rings, uint32_t spines, double radius, double length) {
    const uint32_t R = rings, S = spines;
    poly p = poly_alloc((size_t)R * S + 2, (size_t)S * (R + 1), 6 * (size_t)S + 4 * (size_t)(R - 1) * S);
    const uint32_t south = R * S, north = R * S + 1;
    for (uint32_t k = 0; k < R; ++k) {
        const double z = -length / 2 + length * (k + 1) / (R + 1);
        for (uint32_t j = 0; j < S; ++j) {
            const double a = 2 * kPi * j / S;
            set_vertex(&p, (size_t)k * S + j, radius * cos(a), radius * sin(a), z);
        }
    }
    set_vertex(&p, south, 0, 0, -length / 2);
    set_vertex(&p, north, 0, 0, length / 2);
    size_t f = 0, c = 0;
    /* Counter-clockwise seen from outside: along the ring then up in z. */
    for (uint32_t j = 0; j < S; ++j) {
        const uint32_t t[3] = {south, (j + 1) % S, j};
        add_face(&p, &f, &c, 3, t);
    }
    for (uint32_t k = 0; k + 1 < R; ++k) {
        for (uint32_t j = 0; j < S; ++j) {
            const uint32_t q[4] = {k * S + j, k * S + (j + 1) % S, (k + 1) * S + (j + 1) % S,
                                   (k + 1) * S + j};
            add_face(&p, &f, &c, 4, q);
        }
    }
    for (uint32_t j = 0; j < S; ++j) {
        const uint32_t t[3] = {north, (R - 1) * S + j, (R - 1) * S + (j + 1) % S};
        add_face(&p, &f, &c, 3, t);
    }
    return p;
}

poly poly_torus(uint32_t major, uint32_t minor, double major_radius, double minor_radius) {
    const uint32_t M = major, N = minor;
    poly p = poly_alloc((size_t)M * N, (size_t)M * N, 4 * (size_t)M * N);
    for (uint32_t i = 0; i < M; ++i) {
        const double u = 2 * kPi * i / M;
        for (uint32_t j = 0; j < N; ++j) {
            const double v = 2 * kPi * j / N;
            const double r = major_radius + minor_radius * cos(v);
            set_vertex(&p, (size_t)i * N + j, r * cos(u), r * sin(u), minor_radius * sin(v));
        }
    }
    size_t f = 0, c = 0;
    for (uint32_t i = 0; i < M; ++i) {
        for (uint32_t j = 0; j < N; ++j) {
            const uint32_t i1 = (i + 1) % M, j1 = (j + 1) % N;
            /* d/du x d/dv points out of the tube. */
            const uint32_t q[4] = {i * N + j, i1 * N + j, i1 * N + j1, i * N + j1};
            add_face(&p, &f, &c, 4, q);
        }
    }
    return p;
}

static const uint32_t k_octahedron_faces[8][3] = {
    {0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5},
};

poly poly_octahedron(double size) {
    poly p = poly_alloc(6, 8, 24);
    set_vertex(&p, 0, size, 0, 0);
    set_vertex(&p, 1, -size, 0, 0);
    set_vertex(&p, 2, 0, size, 0);
    set_vertex(&p, 3, 0, -size, 0);
    set_vertex(&p, 4, 0, 0, size);
    set_vertex(&p, 5, 0, 0, -size);
    size_t f = 0, c = 0;
    for (int i = 0; i < 8; ++i) add_face(&p, &f, &c, 3, k_octahedron_faces[i]);
    return p;
}

poly poly_bowtie(void) {
    /* Octahedron B is octahedron A moved by 2 along x, with B's -x vertex
     * replaced by A's +x vertex (id 0). */
    poly p = poly_alloc(11, 16, 48);
    set_vertex(&p, 0, 1, 0, 0);
    set_vertex(&p, 1, -1, 0, 0);
    set_vertex(&p, 2, 0, 1, 0);
    set_vertex(&p, 3, 0, -1, 0);
    set_vertex(&p, 4, 0, 0, 1);
    set_vertex(&p, 5, 0, 0, -1);
    /* B: 6 = +x, 7 = +y, 8 = -y, 9 = +z, 10 = -z (all shifted by 2 in x). */
    set_vertex(&p, 6, 3, 0, 0);
    set_vertex(&p, 7, 2, 1, 0);
    set_vertex(&p, 8, 2, -1, 0);
    set_vertex(&p, 9, 2, 0, 1);
    set_vertex(&p, 10, 2, 0, -1);
    const uint32_t map_b[6] = {6, 0, 7, 8, 9, 10};
    size_t f = 0, c = 0;
    for (int i = 0; i < 8; ++i) add_face(&p, &f, &c, 3, k_octahedron_faces[i]);
    for (int i = 0; i < 8; ++i) {
        const uint32_t t[3] = {map_b[k_octahedron_faces[i][0]], map_b[k_octahedron_faces[i][1]],
                               map_b[k_octahedron_faces[i][2]]};
        add_face(&p, &f, &c, 3, t);
    }
    return p;
}

poly poly_cube(void) {
    poly p = poly_alloc(8, 6, 24);
    for (uint32_t i = 0; i < 8; ++i) set_vertex(&p, i, i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    static const uint32_t faces[6][4] = {
        {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5},
    };
    size_t f = 0, c = 0;
    for (int i = 0; i < 6; ++i) add_face(&p, &f, &c, 4, faces[i]);
    return p;
}

poly poly_pentagonal_pyramid(void) {
    poly p = poly_alloc(6, 6, 20);
    for (uint32_t i = 0; i < 5; ++i) {
        const double a = 2 * kPi * i / 5;
        set_vertex(&p, i, cos(a), sin(a), 0);
    }
    set_vertex(&p, 5, 0, 0, 1);
    size_t f = 0, c = 0;
    const uint32_t base[5] = {4, 3, 2, 1, 0}; /* seen from below */
    add_face(&p, &f, &c, 5, base);
    for (uint32_t i = 0; i < 5; ++i) {
        const uint32_t t[3] = {i, (i + 1) % 5, 5};
        add_face(&p, &f, &c, 3, t);
    }
    return p;
}

poly poly_copy(const poly* src) {
    poly p = poly_alloc(src->vertex_count, src->face_count, src->index_count);
    memcpy(p.positions, src->positions, 3 * src->vertex_count * sizeof(double));
    memcpy(p.sizes, src->sizes, src->face_count * sizeof(uint32_t));
    memcpy(p.indices, src->indices, src->index_count * sizeof(uint32_t));
    return p;
}

size_t poly_face_offset(const poly* p, size_t face) {
    size_t offset = 0;
    for (size_t f = 0; f < face; ++f) offset += p->sizes[f];
    return offset;
}

poly poly_without_face(const poly* src, size_t face) {
    const size_t removed = src->sizes[face];
    poly p = poly_alloc(src->vertex_count, src->face_count - 1, src->index_count - removed);
    memcpy(p.positions, src->positions, 3 * src->vertex_count * sizeof(double));
    size_t f = 0, c = 0, from = 0;
    for (size_t g = 0; g < src->face_count; ++g) {
        if (g != face) add_face(&p, &f, &c, src->sizes[g], src->indices + from);
        from += src->sizes[g];
    }
    return p;
}

void poly_free(poly* p) {
    free(p->positions);
    free(p->sizes);
    free(p->indices);
    memset(p, 0, sizeof *p);
}

pam_status poly_create(pam_mesh** out, pam_violation* violation, const poly* p,
                       const pam_label_options* options) {
    return pam_mesh_create_from_polygons(out, violation, p->positions, p->vertex_count, p->sizes,
                                         p->face_count, p->indices, p->index_count, options);
}

int poly_write_obj(const poly* p, const char* path) {
    FILE* f = fopen(path, "w");
    if (!f) return 0;
    fprintf(f, "# written by the pamesh C tests\n");
    for (size_t v = 0; v < p->vertex_count; ++v)
        fprintf(f, "v %.17g %.17g %.17g\n", p->positions[3 * v], p->positions[3 * v + 1],
                p->positions[3 * v + 2]);
    size_t c = 0;
    for (size_t face = 0; face < p->face_count; ++face) {
        fputc('f', f);
        for (uint32_t i = 0; i < p->sizes[face]; ++i) fprintf(f, " %u", p->indices[c++] + 1);
        fputc('\n', f);
    }
    return fclose(f) == 0;
}

int write_text_file(const char* path, const char* text) {
    FILE* f = fopen(path, "w");
    if (!f) return 0;
    const size_t n = strlen(text);
    const int ok = fwrite(text, 1, n, f) == n;
    return fclose(f) == 0 && ok;
}

char* read_whole_file(const char* path, size_t* size) {
    FILE* f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, n = 0;
    char* data = (char*)test_calloc(cap, 1);
    for (;;) {
        if (n + 1 >= cap) {
            char* bigger = (char*)realloc(data, cap * 2);
            if (!bigger) {
                free(data);
                fclose(f);
                return NULL;
            }
            data = bigger;
            cap *= 2;
        }
        const size_t got = fread(data + n, 1, cap - n - 1, f);
        n += got;
        if (got == 0) break;
    }
    fclose(f);
    data[n] = '\0';
    *size = n;
    return data;
}

/* ---- mesh states ----------------------------------------------------------- */

int state_capture(mesh_state* s, const pam_mesh* mesh) {
    memset(s, 0, sizeof *s);
    size_t n = 0, nf = 0, ni = 0, ne = 0;
    if (!CHECK_OK(pam_mesh_get_positions(NULL, 0, &n, mesh))) return 0;
    s->vertex_count = n;
    s->positions = (double*)test_calloc(3 * n, sizeof(double));
    if (!CHECK_OK(pam_mesh_get_positions(s->positions, n, &n, mesh))) return 0;
    if (!CHECK_OK(pam_mesh_get_faces(NULL, 0, NULL, 0, &nf, &ni, mesh))) return 0;
    s->face_count = nf;
    s->index_count = ni;
    s->sizes = (uint32_t*)test_calloc(nf, sizeof(uint32_t));
    s->indices = (uint32_t*)test_calloc(ni, sizeof(uint32_t));
    if (!CHECK_OK(pam_mesh_get_faces(s->sizes, nf, s->indices, ni, &nf, &ni, mesh))) return 0;
    if (!CHECK_OK(pam_mesh_get_edges(NULL, NULL, 0, &ne, mesh))) return 0;
    s->edge_count = ne;
    s->edge_vertices = (uint32_t*)test_calloc(2 * ne, sizeof(uint32_t));
    s->edge_kinds = (uint8_t*)test_calloc(ne, 1);
    if (!CHECK_OK(pam_mesh_get_edges(s->edge_vertices, s->edge_kinds, ne, &ne, mesh))) return 0;
    return 1;
}

int state_equal(const mesh_state* a, const mesh_state* b) {
    return a->vertex_count == b->vertex_count && a->face_count == b->face_count &&
           a->index_count == b->index_count && a->edge_count == b->edge_count &&
           memcmp(a->positions, b->positions, 3 * a->vertex_count * sizeof(double)) == 0 &&
           memcmp(a->sizes, b->sizes, a->face_count * sizeof(uint32_t)) == 0 &&
           memcmp(a->indices, b->indices, a->index_count * sizeof(uint32_t)) == 0 &&
           memcmp(a->edge_vertices, b->edge_vertices, 2 * a->edge_count * sizeof(uint32_t)) == 0 &&
           memcmp(a->edge_kinds, b->edge_kinds, a->edge_count) == 0;
}

int state_matches(const mesh_state* s, const pam_mesh* mesh) {
    mesh_state now;
    const int ok = state_capture(&now, mesh) && state_equal(s, &now);
    state_free(&now);
    return ok;
}

void state_free(mesh_state* s) {
    free(s->positions);
    free(s->sizes);
    free(s->indices);
    free(s->edge_vertices);
    free(s->edge_kinds);
    memset(s, 0, sizeof *s);
}

int faces_equal_cyclic(const mesh_state* a, const mesh_state* b) {
    if (a->face_count != b->face_count || a->index_count != b->index_count) return 0;
    if (memcmp(a->sizes, b->sizes, a->face_count * sizeof(uint32_t)) != 0) return 0;
    size_t c = 0;
    for (size_t f = 0; f < a->face_count; ++f) {
        const uint32_t n = a->sizes[f];
        int found = 0;
        for (uint32_t r = 0; r < n && !found; ++r) {
            found = 1;
            for (uint32_t i = 0; i < n; ++i)
                if (a->indices[c + i] != b->indices[c + (i + r) % n]) found = 0;
        }
        if (!found) return 0;
        c += n;
    }
    return 1;
}

pam_counts get_counts(const pam_mesh* mesh) {
    pam_counts c;
    memset(&c, 0, sizeof c);
    c.struct_size = sizeof c;
    if (!CHECK_OK(pam_mesh_get_counts(&c, mesh))) memset(&c, 0, sizeof c);
    return c;
}

uint32_t* skeleton_degrees(const pam_mesh* mesh, size_t* node_count) {
    size_t nodes = 0, arcs = 0;
    CHECK_OK(pam_skeleton_get_nodes(NULL, NULL, 0, &nodes, mesh));
    CHECK_OK(pam_skeleton_get_arcs(NULL, 0, &arcs, mesh));
    uint32_t* arc_nodes = (uint32_t*)test_calloc(2 * arcs, sizeof(uint32_t));
    uint32_t* degree = (uint32_t*)test_calloc(nodes, sizeof(uint32_t));
    CHECK_OK(pam_skeleton_get_arcs(arc_nodes, arcs, &arcs, mesh));
    for (size_t i = 0; i < 2 * arcs; ++i)
        if (arc_nodes[i] < nodes) ++degree[arc_nodes[i]];
    free(arc_nodes);
    *node_count = nodes;
    return degree;
}

/* ---- the structural check ------------------------------------------------- */

void check_pam_structure(const pam_mesh* mesh, const char* what, long long euler) {
    pam_violation violation;
    pam_violation_init(&violation);
    if (!CHECK_OK(pam_mesh_validate(&violation, mesh, NULL))) {
        CHECK(0, "%s does not validate: %s (%s)", what, violation.message,
              pam_rule_name(violation.rule));
        return;
    }
    const pam_counts c = get_counts(mesh);
    mesh_state s;
    if (!state_capture(&s, mesh)) return;
    const size_t V = s.vertex_count, E = s.edge_count, F = s.face_count;
    CHECK(c.vertices == V && c.edges == E && c.faces == F, "%s: counts %zu/%zu/%zu vs arrays %zu/%zu/%zu",
          what, c.vertices, c.edges, c.faces, V, E, F);
    CHECK((long long)V - (long long)E + (long long)F == euler, "%s: V - E + F = %lld, expected %lld",
          what, (long long)V - (long long)E + (long long)F, euler);

    size_t tris = 0, quads = 0, corners = 0;
    for (size_t f = 0; f < F; ++f) {
        tris += s.sizes[f] == 3;
        quads += s.sizes[f] == 4;
        corners += s.sizes[f];
    }
    CHECK(tris + quads == F, "%s: a face is neither triangle nor quad", what);
    CHECK(corners == s.index_count, "%s: index count %zu != sum of sizes %zu", what, s.index_count, corners);
    CHECK(c.triangles == tris && c.quads == quads, "%s: counts say %zu tris %zu quads, faces say %zu %zu",
          what, c.triangles, c.quads, tris, quads);
    size_t ribs = 0;
    for (size_t e = 0; e < E; ++e) ribs += s.edge_kinds[e] == PAM_EDGE_RIB;
    CHECK(c.rib_edges == ribs && c.spine_edges == E - ribs, "%s: rib/spine counts %zu/%zu vs edges %zu/%zu",
          what, c.rib_edges, c.spine_edges, ribs, E - ribs);
    CHECK(c.regions == c.polar_regions + c.annular_regions, "%s: regions %zu != %zu + %zu", what,
          c.regions, c.polar_regions, c.annular_regions);

    /* Poles: ascending, only spines touch them; elsewhere ribs and spines alternate,
     * so each non-pole vertex has as many ribs as spines. */
    size_t np = 0;
    CHECK_OK(pam_mesh_get_poles(NULL, 0, &np, mesh));
    CHECK_EQ(np, c.poles);
    uint32_t* poles = (uint32_t*)test_calloc(np, sizeof(uint32_t));
    CHECK_OK(pam_mesh_get_poles(poles, np, &np, mesh));
    int8_t* is_pole = (int8_t*)test_calloc(V, 1);
    for (size_t i = 0; i < np; ++i) {
        CHECK(poles[i] < V, "%s: pole id %u out of range", what, poles[i]);
        if (i > 0) CHECK(poles[i - 1] < poles[i], "%s: poles not ascending", what);
        if (poles[i] < V) is_pole[poles[i]] = 1;
    }
    int32_t* rib_at = (int32_t*)test_calloc(V, sizeof(int32_t));
    int32_t* spine_at = (int32_t*)test_calloc(V, sizeof(int32_t));
    for (size_t e = 0; e < E; ++e) {
        for (int k = 0; k < 2; ++k) {
            const uint32_t v = s.edge_vertices[2 * e + k];
            if (v >= V) continue;
            if (s.edge_kinds[e] == PAM_EDGE_RIB) ++rib_at[v];
            else ++spine_at[v];
        }
    }
    size_t alternation_failures = 0;
    for (size_t v = 0; v < V; ++v) {
        if (is_pole[v]) alternation_failures += rib_at[v] != 0 || spine_at[v] < 3;
        else alternation_failures += rib_at[v] != spine_at[v] || rib_at[v] < 2;
    }
    CHECK_EQ(alternation_failures, 0);

    /* Per face: a quad's opposite edges alike and adjacent ones different; a
     * triangle has one pole, one rib opposite it and two spines. Also builds
     * the two faces of every edge through find_edge. */
    int64_t* edge_faces = (int64_t*)test_calloc(2 * E, sizeof(int64_t));
    for (size_t i = 0; i < 2 * E; ++i) edge_faces[i] = -1;
    size_t face_failures = 0, find_failures = 0, c0 = 0;
    for (size_t f = 0; f < F; ++f) {
        const uint32_t n = s.sizes[f];
        uint8_t kind[4] = {0, 0, 0, 0};
        size_t pole_corners = 0;
        for (uint32_t i = 0; i < n && i < 4; ++i) {
            const uint32_t a = s.indices[c0 + i], b = s.indices[c0 + (i + 1) % n];
            uint32_t e = UINT32_MAX;
            if (pam_mesh_find_edge(&e, mesh, a, b) != PAM_OK || e >= E) {
                ++find_failures;
                continue;
            }
            kind[i] = s.edge_kinds[e];
            if (edge_faces[2 * e] < 0) edge_faces[2 * e] = (int64_t)f;
            else edge_faces[2 * e + 1] = (int64_t)f;
            if (a < V) pole_corners += is_pole[a];
        }
        if (n == 4) {
            face_failures += kind[0] != kind[2] || kind[1] != kind[3] || kind[0] == kind[1];
        } else if (n == 3) {
            size_t rib_count = 0;
            for (int i = 0; i < 3; ++i) rib_count += kind[i] == PAM_EDGE_RIB;
            face_failures += pole_corners != 1 || rib_count != 1;
        }
        c0 += n;
    }
    CHECK_EQ(find_failures, 0);
    CHECK_EQ(face_failures, 0);
    size_t unpaired = 0;
    for (size_t e = 0; e < E; ++e) unpaired += edge_faces[2 * e] < 0 || edge_faces[2 * e + 1] < 0;
    CHECK(unpaired == 0, "%s: %zu edges without two faces", what, unpaired);

    /* Regions: faces joined by spines share one; triangles polar, quads annular. */
    uint32_t* face_region = (uint32_t*)test_calloc(F, sizeof(uint32_t));
    uint32_t* face_coregion = (uint32_t*)test_calloc(F, sizeof(uint32_t));
    uint8_t* region_kind = (uint8_t*)test_calloc(c.regions, 1);
    int32_t* edge_loop = (int32_t*)test_calloc(E, sizeof(int32_t));
    size_t n = 0;
    CHECK_OK(pam_mesh_get_face_regions(face_region, F, &n, mesh));
    CHECK_EQ(n, F);
    CHECK_OK(pam_mesh_get_region_kinds(region_kind, c.regions, &n, mesh));
    CHECK_EQ(n, c.regions);
    CHECK_OK(pam_mesh_get_face_coregions(face_coregion, F, &n, mesh));
    CHECK_EQ(n, F);
    CHECK_OK(pam_mesh_get_edge_rib_loops(edge_loop, E, &n, mesh));
    CHECK_EQ(n, E);
    size_t polar = 0, annular = 0;
    for (size_t r = 0; r < c.regions; ++r) {
        polar += region_kind[r] == PAM_REGION_POLAR;
        annular += region_kind[r] == PAM_REGION_ANNULAR;
    }
    CHECK(polar == c.polar_regions && annular == c.annular_regions, "%s: region kinds %zu/%zu vs counts %zu/%zu",
          what, polar, annular, c.polar_regions, c.annular_regions);
    uint8_t* region_used = (uint8_t*)test_calloc(c.regions, 1);
    uint8_t* coregion_used = (uint8_t*)test_calloc(c.coregions, 1);
    size_t region_failures = 0;
    for (size_t f = 0; f < F; ++f) {
        const uint32_t r = face_region[f], q = face_coregion[f];
        if (r >= c.regions || q >= c.coregions) {
            ++region_failures;
            continue;
        }
        region_used[r] = coregion_used[q] = 1;
        const uint8_t want = s.sizes[f] == 3 ? PAM_REGION_POLAR : PAM_REGION_ANNULAR;
        region_failures += region_kind[r] != want;
    }
    for (size_t r = 0; r < c.regions; ++r) region_failures += !region_used[r];
    for (size_t q = 0; q < c.coregions; ++q) region_failures += !coregion_used[q];
    for (size_t e = 0; e < E && !unpaired; ++e) {
        const int64_t f0 = edge_faces[2 * e], f1 = edge_faces[2 * e + 1];
        if (s.edge_kinds[e] == PAM_EDGE_SPINE) region_failures += face_region[f0] != face_region[f1];
        else region_failures += face_coregion[f0] != face_coregion[f1];
    }
    CHECK_EQ(region_failures, 0);

    /* Rib loops: -1 on spines; all ribs at a vertex in one loop; ids dense. */
    uint8_t* loop_used = (uint8_t*)test_calloc(c.rib_loops, 1);
    int32_t* vertex_loop = (int32_t*)test_calloc(V, sizeof(int32_t));
    for (size_t v = 0; v < V; ++v) vertex_loop[v] = -1;
    size_t loop_failures = 0;
    for (size_t e = 0; e < E; ++e) {
        const int32_t L = edge_loop[e];
        if (s.edge_kinds[e] == PAM_EDGE_SPINE) {
            loop_failures += L != -1;
            continue;
        }
        if (L < 0 || (size_t)L >= c.rib_loops) {
            ++loop_failures;
            continue;
        }
        loop_used[L] = 1;
        for (int k = 0; k < 2; ++k) {
            const uint32_t v = s.edge_vertices[2 * e + k];
            if (vertex_loop[v] < 0) vertex_loop[v] = L;
            else loop_failures += vertex_loop[v] != L;
        }
    }
    for (size_t L = 0; L < c.rib_loops; ++L) loop_failures += !loop_used[L];
    CHECK_EQ(loop_failures, 0);

    /* Skeleton: rib loops first, then poles; node of every vertex; arcs per
     * region joining the nodes of its faces' vertices; barycentres. */
    size_t nodes = 0, arcs = 0;
    CHECK_OK(pam_skeleton_get_nodes(NULL, NULL, 0, &nodes, mesh));
    CHECK_EQ(nodes, c.skeleton_nodes);
    CHECK_EQ(nodes, c.rib_loops + c.poles);
    CHECK_OK(pam_skeleton_get_arcs(NULL, 0, &arcs, mesh));
    CHECK_EQ(arcs, c.skeleton_arcs);
    CHECK_EQ(arcs, c.regions);
    double* node_pos = (double*)test_calloc(3 * nodes, sizeof(double));
    uint8_t* node_kind = (uint8_t*)test_calloc(nodes, 1);
    uint32_t* arc_nodes = (uint32_t*)test_calloc(2 * arcs, sizeof(uint32_t));
    uint32_t* vertex_node = (uint32_t*)test_calloc(V, sizeof(uint32_t));
    CHECK_OK(pam_skeleton_get_nodes(node_pos, node_kind, nodes, &n, mesh));
    CHECK_OK(pam_skeleton_get_arcs(arc_nodes, arcs, &n, mesh));
    CHECK_OK(pam_skeleton_get_vertex_nodes(vertex_node, V, &n, mesh));
    CHECK_EQ(n, V);
    size_t node_failures = 0;
    for (size_t i = 0; i < nodes && nodes == c.rib_loops + np; ++i) {
        if (i < c.rib_loops) node_failures += node_kind[i] != PAM_NODE_LOOP && node_kind[i] != PAM_NODE_JUNCTION;
        else node_failures += node_kind[i] != PAM_NODE_POLE;
    }
    CHECK(node_failures == 0, "%s: %zu node kinds out of order", what, node_failures);
    size_t vertex_node_failures = 0;
    double* sum = (double*)test_calloc(3 * nodes, sizeof(double));
    uint32_t* members = (uint32_t*)test_calloc(nodes, sizeof(uint32_t));
    for (size_t v = 0; v < V; ++v) {
        uint32_t want = UINT32_MAX;
        if (is_pole[v]) {
            for (size_t i = 0; i < np; ++i)
                if (poles[i] == v) want = (uint32_t)(c.rib_loops + i);
        } else {
            want = (uint32_t)vertex_loop[v];
        }
        vertex_node_failures += vertex_node[v] != want;
        if (vertex_node[v] < nodes) {
            for (int k = 0; k < 3; ++k) sum[3 * vertex_node[v] + k] += s.positions[3 * v + k];
            ++members[vertex_node[v]];
        }
    }
    CHECK(vertex_node_failures == 0, "%s: %zu vertices in the wrong node", what, vertex_node_failures);
    size_t barycentre_failures = 0;
    for (size_t i = 0; i < nodes; ++i) {
        for (int k = 0; k < 3 && members[i]; ++k)
            barycentre_failures += fabs(node_pos[3 * i + k] - sum[3 * i + k] / members[i]) > 1e-9;
        barycentre_failures += members[i] == 0;
    }
    CHECK(barycentre_failures == 0, "%s: %zu node positions are not barycentres", what, barycentre_failures);
    size_t arc_failures = 0;
    for (size_t a = 0; a < arcs; ++a)
        arc_failures += arc_nodes[2 * a] > arc_nodes[2 * a + 1] || arc_nodes[2 * a + 1] >= nodes;
    c0 = 0;
    for (size_t f = 0; f < F; ++f) {
        const uint32_t r = face_region[f];
        for (uint32_t i = 0; i < s.sizes[f] && r < arcs; ++i) {
            const uint32_t node = vertex_node[s.indices[c0 + i]];
            arc_failures += node != arc_nodes[2 * r] && node != arc_nodes[2 * r + 1];
        }
        c0 += s.sizes[f];
    }
    CHECK(arc_failures == 0, "%s: %zu arc inconsistencies", what, arc_failures);
    size_t degree_nodes = 0;
    uint32_t* degree = skeleton_degrees(mesh, &degree_nodes);
    size_t degree_failures = 0;
    for (size_t i = 0; i < nodes && i < degree_nodes; ++i) {
        if (node_kind[i] == PAM_NODE_POLE) degree_failures += degree[i] != 1;
        else if (node_kind[i] == PAM_NODE_LOOP) degree_failures += degree[i] != 2;
        else degree_failures += degree[i] < 3;
    }
    CHECK(degree_failures == 0, "%s: %zu nodes whose kind does not match their degree", what, degree_failures);

    free(degree);
    free(sum);
    free(members);
    free(node_pos);
    free(node_kind);
    free(arc_nodes);
    free(vertex_node);
    free(loop_used);
    free(vertex_loop);
    free(region_used);
    free(coregion_used);
    free(face_region);
    free(face_coregion);
    free(region_kind);
    free(edge_loop);
    free(edge_faces);
    free(rib_at);
    free(spine_at);
    free(is_pole);
    free(poles);
    state_free(&s);
}

pam_journal_info journal_info(const pam_mesh* m) {
    pam_journal_info info;
    memset(&info, 0, sizeof info);
    info.struct_size = sizeof info;
    CHECK_OK(pam_journal_get_info(&info, m));
    return info;
}

int journal_same(const pam_journal_info* a, const pam_journal_info* b) {
    return a->undo_steps == b->undo_steps && a->redo_steps == b->redo_steps && a->bytes == b->bytes &&
           a->group_depth == b->group_depth;
}

/* ---- open PAMs and their boundary loops (declared in check.h) ---------- */

pam_mesh* capsule_mesh(uint32_t rib_loops, uint32_t spines) {
    pam_capsule_options o;
    pam_capsule_options_init(&o);
    o.rib_loops = rib_loops;
    o.spines = spines;
    pam_mesh* m = NULL;
    return CHECK_OK(pam_mesh_create_capsule(&m, &o)) ? m : NULL;
}


uint32_t cap_vertex(uint32_t spines, uint32_t loop, uint32_t j) { return 1 + loop * spines + j % spines; }

/* Validation status with allow_rib_boundaries set or not. */
pam_status validate_with(const pam_mesh* m, int allow_rib_boundaries, pam_violation* v) {
    pam_validate_options o;
    pam_validate_options_init(&o);
    o.allow_rib_boundaries = allow_rib_boundaries;
    pam_violation_init(v);
    return pam_mesh_validate(v, m, &o);
}

/* An open PAM: default validation reports an open boundary, the open mode accepts it. */
void check_open_pam(const pam_mesh* m, const char* what) {
    pam_violation v;
    pam_violation_init(&v);
    CHECK_STATUS(pam_mesh_validate(&v, m, NULL), PAM_ERR_NOT_PAM);
    CHECK(v.rule == PAM_RULE_OPEN_BOUNDARY, "%s: default validate says %s (%s)", what,
          pam_rule_name(v.rule), v.message);
    const pam_status s = validate_with(m, 1, &v);
    CHECK(s == PAM_OK, "%s: open validation fails: %s (%s)", what, pam_rule_name(v.rule), v.message);
}



loops get_loops(const pam_mesh* m) {
    loops L;
    memset(&L, 0, sizeof L);
    if (!CHECK_OK(pam_mesh_get_boundary_loops(NULL, 0, NULL, 0, &L.count, &L.total, m))) return L;
    L.sizes = (uint32_t*)test_calloc(L.count, sizeof(uint32_t));
    L.vertices = (uint32_t*)test_calloc(L.total, sizeof(uint32_t));
    L.start = (size_t*)test_calloc(L.count, sizeof(size_t));
    size_t nl = 0, nv = 0;
    CHECK_OK(pam_mesh_get_boundary_loops(L.sizes, L.count, L.vertices, L.total, &nl, &nv, m));
    CHECK_EQ(nl, L.count);
    CHECK_EQ(nv, L.total);
    size_t sum = 0;
    for (size_t i = 0; i < L.count; ++i) {
        L.start[i] = sum;
        sum += L.sizes[i];
    }
    CHECK_EQ(sum, L.total);
    return L;
}

void loops_free(loops* L) {
    free(L->sizes);
    free(L->vertices);
    free(L->start);
    memset(L, 0, sizeof *L);
}

/* Vertex k of loop i (cyclic). */
uint32_t loop_at(const loops* L, size_t i, size_t k) { return L->vertices[L->start[i] + k % L->sizes[i]]; }

source creature_source(void) {
    source s;
    memset(&s, 0, sizeof s);
    CHECK_OK(pam_example_create_creature(NULL, 0, &s.vertex_count, NULL, 0, &s.triangle_count, NULL, 4, 32));
    s.positions = (double*)test_calloc(3 * s.vertex_count, sizeof(double));
    s.triangles = (uint32_t*)test_calloc(3 * s.triangle_count, sizeof(uint32_t));
    CHECK_OK(pam_example_create_creature(s.positions, s.vertex_count, &s.vertex_count, s.triangles, s.triangle_count,
                                  &s.triangle_count, NULL, 4, 32));
    return s;
}

void source_free(source* s) {
    free(s->positions);
    free(s->triangles);
}

pam_mesh* convert_coarse(const source* s) {
    pam_convert_options o;
    pam_convert_options_init(&o);
    o.slices = 40;
    o.report_distance = 0;
    o.fit_tolerance = 0;
    pam_mesh* m = NULL;
    CHECK_OK(pam_convert_run(&m, NULL, s->positions, s->vertex_count, s->triangles, s->triangle_count, &o));
    return m;
}
