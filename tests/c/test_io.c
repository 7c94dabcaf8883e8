/*
 * tests/c — files: OBJ/PLY/OFF save and load round trips, IO errors,
 * pam_mesh_load as a transaction, and glTF export. Everything is written
 * under OUTPUT_DIR.
 */
#define _POSIX_C_SOURCE 200809L

#include "check.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static int file_exists(const char* path) {
    struct stat st;
    return stat(path, &st) == 0;
}

/* Same positions (bit for bit), same faces (up to each face's rotation), and
 * the same label on every edge (looked up by its vertices). */
static void check_same_mesh(const pam_mesh* a, const pam_mesh* b, const char* what) {
    mesh_state sa, sb;
    if (!state_capture(&sa, a)) return;
    if (!state_capture(&sb, b)) {
        state_free(&sa);
        return;
    }
    CHECK(sa.vertex_count == sb.vertex_count && sa.face_count == sb.face_count && sa.edge_count == sb.edge_count,
          "%s: %zu/%zu/%zu vertices/faces/edges, expected %zu/%zu/%zu", what, sb.vertex_count, sb.face_count,
          sb.edge_count, sa.vertex_count, sa.face_count, sa.edge_count);
    if (sa.vertex_count == sb.vertex_count)
        CHECK(memcmp(sa.positions, sb.positions, 3 * sa.vertex_count * sizeof(double)) == 0,
              "%s: positions differ after the round trip", what);
    CHECK(faces_equal_cyclic(&sa, &sb), "%s: faces differ after the round trip", what);
    size_t label_failures = 0;
    for (size_t e = 0; e < sa.edge_count && sa.vertex_count == sb.vertex_count; ++e) {
        uint32_t f = 0;
        pam_edge_kind k = PAM_EDGE_RIB;
        if (pam_mesh_find_edge(&f, b, sa.edge_vertices[2 * e], sa.edge_vertices[2 * e + 1]) != PAM_OK ||
            pam_mesh_get_edge_kind(&k, b, f) != PAM_OK || (int)k != sa.edge_kinds[e])
            ++label_failures;
    }
    CHECK(label_failures == 0, "%s: %zu edges lost or changed their label", what, label_failures);
    state_free(&sa);
    state_free(&sb);
}

/* Saves `m` in each format and loads it back. `seed` (may be NULL) labels
 * meshes that need one. */
static void round_trip(const pam_mesh* m, const char* stem, const pam_label_options* seed, long long euler) {
    static const char* const exts[3] = {"obj", "ply", "off"};
    for (int i = 0; i < 3; ++i) {
        char name[256], path[4096];
        snprintf(name, sizeof name, "%s.%s", stem, exts[i]);
        output_path(path, sizeof path, name);
        remove(path);
        if (!CHECK_OK(pam_mesh_save(m, path))) continue;
        size_t size = 0;
        char* text = read_whole_file(path, &size);
        CHECK(text != NULL && size > 0, "%s: empty file", path);
        free(text);
        pam_violation v;
        pam_violation_init(&v);
        pam_mesh* back = NULL;
        if (!CHECK_OK(pam_mesh_create_from_file(&back, &v, path, seed))) {
            CHECK(0, "%s: %s (%s)", path, v.message, pam_rule_name(v.rule));
            continue;
        }
        check_same_mesh(m, back, path);
        check_pam_structure(back, path, euler);
        pam_journal_info info = journal_info(back);
        CHECK_EQ(info.undo_steps, 0);
        pam_mesh_destroy(back);
    }
}

void test_file_round_trip(void) {
    rng_seed(7);
    /* A capsule moved so its coordinates use every bit of a double. */
    pam_capsule_options co;
    pam_capsule_options_init(&co);
    co.rib_loops = 3;
    co.spines = 7;
    pam_mesh* m = NULL;
    if (CHECK_OK(pam_mesh_create_capsule(&m, &co))) {
        const double a = 0.7345, c = cos(a), s = sin(a);
        const double M[16] = {c, 0, s, 0.1 / 3, 0, 1.0 / 3, 0, -2.0 / 7, -s, 0, c, 1e-5, 0, 0, 0, 1};
        CHECK_OK(pam_mesh_transform(m, M));
        round_trip(m, "capsule", NULL, 2);
    }
    pam_mesh_destroy(m);

    /* A torus needs its seed again; vertex ids survive the file. */
    pam_torus_options to;
    pam_torus_options_init(&to);
    to.major_segments = 6;
    to.minor_segments = 4;
    m = NULL;
    if (CHECK_OK(pam_mesh_create_torus(&m, &to))) {
        uint32_t ev[2];
        uint8_t ek[1];
        size_t n = 0;
        size_t ne = 0;
        CHECK_OK(pam_mesh_get_edges(NULL, NULL, 0, &ne, m));
        uint32_t* all_v = (uint32_t*)malloc(2 * ne * sizeof(uint32_t));
        uint8_t* all_k = (uint8_t*)malloc(ne);
        CHECK_OK(pam_mesh_get_edges(all_v, all_k, ne, &n, m));
        ev[0] = all_v[0];
        ev[1] = all_v[1];
        ek[0] = all_k[0];
        free(all_v);
        free(all_k);
        pam_label_options seed;
        pam_label_options_init(&seed);
        seed.seed_vertex_a = ev[0];
        seed.seed_vertex_b = ev[1];
        seed.seed_kind = (pam_edge_kind)ek[0];
        round_trip(m, "torus", &seed, 0);
        char path[4096];
        output_path(path, sizeof path, "torus.obj");
        pam_mesh* out = MESH_SENTINEL;
        CHECK_STATUS(pam_mesh_create_from_file(&out, NULL, path, NULL), PAM_ERR_AMBIGUOUS_LABELLING);
        CHECK(out == MESH_SENTINEL, "a failed create wrote *out");
    }
    pam_mesh_destroy(m);

    pam_junction_options jo;
    pam_junction_options_init(&jo);
    m = NULL;
    if (CHECK_OK(pam_mesh_create_junction(&m, &jo))) round_trip(m, "junction", NULL, 2);
    pam_mesh_destroy(m);
}

void test_file_errors(void) {
    char path[4096];
    pam_violation v;
    pam_mesh* out = MESH_SENTINEL;

    output_path(path, sizeof path, "does_not_exist.obj");
    remove(path);
    pam_violation_init(&v);
    CHECK_STATUS(pam_mesh_create_from_file(&out, &v, path, NULL), PAM_ERR_IO);
    output_path(path, sizeof path, "a_folder.obj");
    if (CHECK(mkdir(path, 0777) == 0 || errno == EEXIST, "cannot create %s", path))
        CHECK_STATUS(pam_mesh_create_from_file(&out, &v, path, NULL), PAM_ERR_IO);
    /* Unsupported extension, then truncated files. */
    output_path(path, sizeof path, "triangle.txt");
    CHECK(write_text_file(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "cannot write %s", path);
    CHECK_STATUS(pam_mesh_create_from_file(&out, &v, path, NULL), PAM_ERR_IO);
    output_path(path, sizeof path, "truncated.ply");
    CHECK(write_text_file(path, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"), "cannot write %s",
          path);
    CHECK_STATUS(pam_mesh_create_from_file(&out, &v, path, NULL), PAM_ERR_IO);
    output_path(path, sizeof path, "truncated.off");
    CHECK(write_text_file(path, "OFF\n4 4 0\n0 0 0\n1 0 0\n"), "cannot write %s", path);
    CHECK_STATUS(pam_mesh_create_from_file(&out, &v, path, NULL), PAM_ERR_IO);

    /* Files that read but are not PAMs. */
    poly cube = poly_cube();
    output_path(path, sizeof path, "cube.obj");
    if (CHECK(poly_write_obj(&cube, path), "cannot write %s", path)) {
        pam_violation_init(&v);
        if (CHECK_STATUS(pam_mesh_create_from_file(&out, &v, path, NULL), PAM_ERR_NOT_PAM))
            CHECK(v.rule != PAM_RULE_NONE && v.message[0], "cube file: no violation named");
    }
    poly_free(&cube);
    poly cap = poly_capsule(2, 5, 1, 3);
    poly open = poly_without_face(&cap, 2);
    output_path(path, sizeof path, "open_capsule.obj");
    if (CHECK(poly_write_obj(&open, path), "cannot write %s", path)) {
        pam_violation_init(&v);
        if (CHECK_STATUS(pam_mesh_create_from_file(&out, &v, path, NULL), PAM_ERR_INVALID_MESH))
            CHECK(v.rule == PAM_RULE_OPEN_BOUNDARY, "open capsule file: rule %s", pam_rule_name(v.rule));
    }
    poly_free(&open);
    CHECK(out == MESH_SENTINEL, "a failed create wrote *out");

    /* Unwritable paths. */
    pam_mesh* m = NULL;
    if (CHECK_OK(poly_create(&m, NULL, &cap, NULL))) {
        mesh_state before;
        state_capture(&before, m);
        output_path(path, sizeof path, "no_such_folder/capsule.obj");
        CHECK_STATUS(pam_mesh_save(m, path), PAM_ERR_IO);
        output_path(path, sizeof path, "capsule.txt");
        remove(path);
        CHECK_STATUS(pam_mesh_save(m, path), PAM_ERR_IO);
        output_path(path, sizeof path, "a_folder.obj"); /* a folder */
        CHECK_STATUS(pam_mesh_save(m, path), PAM_ERR_IO);
        output_path(path, sizeof path, "no_such_folder/capsule.glb");
        CHECK_STATUS(pam_mesh_export_gltf(m, path, NULL), PAM_ERR_IO);
        output_path(path, sizeof path, "no_such_folder/capsule.gltf");
        CHECK_STATUS(pam_mesh_export_gltf(m, path, NULL), PAM_ERR_IO);
        CHECK(state_matches(&before, m), "failed saves changed the mesh");
        CHECK_EQ(journal_info(m).undo_steps, 0);
        state_free(&before);
    }
    pam_mesh_destroy(m);
    poly_free(&cap);
}

/* pam_mesh_load fails with `status` and changes neither mesh nor journal. */
static void expect_load_fails(pam_mesh* m, const char* path, const pam_label_options* options,
                              pam_status status, const mesh_state* state, const char* undo_name) {
    const pam_journal_info before = journal_info(m);
    pam_violation v;
    pam_violation_init(&v);
    CHECK_STATUS(pam_mesh_load(m, &v, path, options), status);
    CHECK(state_matches(state, m), "a failed load of %s changed the mesh", path);
    const pam_journal_info after = journal_info(m);
    CHECK(before.undo_steps == after.undo_steps && before.redo_steps == after.redo_steps &&
              before.bytes == after.bytes,
          "a failed load of %s changed the journal", path);
    char name[256];
    size_t len = 0;
    if (CHECK_OK(pam_journal_get_undo_name(name, sizeof name, &len, m)))
        CHECK(strcmp(name, undo_name) == 0, "undo name became \"%s\"", name);
}

void test_load(void) {
    rng_seed(99);
    pam_mesh* m = NULL;
    pam_capsule_options co;
    pam_capsule_options_init(&co);
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &co))) return;
    /* Two edits, one undone: the journal has an undo and a redo step. */
    CHECK_OK(pam_journal_begin_group(m, "first edit"));
    const double t[16] = {1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    CHECK_OK(pam_mesh_transform(m, t));
    CHECK_OK(pam_journal_end_group(m));
    const double p[3] = {0.25, 0.5, 0.75};
    const uint32_t id = 3;
    CHECK_OK(pam_mesh_set_positions(m, &id, 1, p));
    CHECK_OK(pam_journal_undo(m));
    mesh_state before;
    state_capture(&before, m);
    CHECK_EQ(journal_info(m).redo_steps, 1);

    char path[4096];
    output_path(path, sizeof path, "load_missing.obj");
    remove(path);
    expect_load_fails(m, path, NULL, PAM_ERR_IO, &before, "first edit");
    output_path(path, sizeof path, "load_bad.off");
    CHECK(write_text_file(path, "OFF\n8 6 0\n0 0 0\n"), "cannot write %s", path);
    expect_load_fails(m, path, NULL, PAM_ERR_IO, &before, "first edit");
    poly cube = poly_cube();
    output_path(path, sizeof path, "load_cube.obj");
    if (CHECK(poly_write_obj(&cube, path), "cannot write %s", path))
        expect_load_fails(m, path, NULL, PAM_ERR_NOT_PAM, &before, "first edit");
    poly_free(&cube);
    poly cap = poly_capsule(3, 4, 1, 3);
    poly open = poly_without_face(&cap, 5);
    output_path(path, sizeof path, "load_open.obj");
    if (CHECK(poly_write_obj(&open, path), "cannot write %s", path))
        expect_load_fails(m, path, NULL, PAM_ERR_INVALID_MESH, &before, "first edit");
    poly_free(&open);
    poly_free(&cap);
    poly torus = poly_torus(5, 3, 2, 0.5);
    output_path(path, sizeof path, "load_torus.obj");
    const int torus_written = CHECK(poly_write_obj(&torus, path), "cannot write %s", path);
    if (torus_written) {
        expect_load_fails(m, path, NULL, PAM_ERR_AMBIGUOUS_LABELLING, &before, "first edit");
        pam_label_options bad;
        pam_label_options_init(&bad);
        bad.struct_size = 0;
        expect_load_fails(m, path, &bad, PAM_ERR_INVALID_ARGUMENT, &before, "first edit");
    }
    /* The redo step survived every failure. */
    CHECK_EQ(journal_info(m).redo_steps, 1);

    /* A successful load is one step that undo reverts exactly. */
    if (torus_written) {
        pam_label_options seed;
        pam_label_options_init(&seed);
        seed.seed_vertex_a = 0;
        seed.seed_vertex_b = 1;
        seed.seed_kind = PAM_EDGE_RIB;
        const size_t steps = journal_info(m).undo_steps;
        if (CHECK_OK(pam_mesh_load(m, NULL, path, &seed))) {
            const pam_counts c = get_counts(m);
            CHECK_EQ(c.vertices, 15);
            CHECK_EQ(c.rib_loops, 5);
            CHECK_EQ(c.poles, 0);
            check_pam_structure(m, "loaded torus", 0);
            mesh_state loaded;
            state_capture(&loaded, m);
            CHECK(memcmp(loaded.positions, torus.positions, 3 * torus.vertex_count * sizeof(double)) == 0,
                  "loaded positions differ from the file's");
            const pam_journal_info info = journal_info(m);
            CHECK_EQ(info.undo_steps, steps + 1);
            CHECK_EQ(info.redo_steps, 0);
            CHECK_OK(pam_journal_undo(m));
            CHECK(state_matches(&before, m), "undo of a load is not exact");
            CHECK_EQ(get_counts(m).poles, 2);
            check_pam_structure(m, "capsule after undoing a load", 2);
            CHECK_OK(pam_journal_redo(m));
            CHECK(state_matches(&loaded, m), "redo of a load is not exact");
            state_free(&loaded);
        }
    }
    poly_free(&torus);
    state_free(&before);
    pam_mesh_destroy(m);
}

static int has(const char* text, const char* needle) { return strstr(text, needle) != NULL; }

/* Reads a written glTF file; checks GLB framing or JSON text. */
static char* read_gltf(const char* path, int expect_binary, size_t* size) {
    char* data = read_whole_file(path, size);
    if (!CHECK(data != NULL && *size > 12, "%s missing or empty", path)) {
        free(data);
        return NULL;
    }
    if (expect_binary) {
        const unsigned char* b = (const unsigned char*)data;
        const unsigned long version = b[4] | (unsigned long)b[5] << 8 | (unsigned long)b[6] << 16 |
                                      (unsigned long)b[7] << 24;
        const unsigned long length = b[8] | (unsigned long)b[9] << 8 | (unsigned long)b[10] << 16 |
                                     (unsigned long)b[11] << 24;
        CHECK(memcmp(data, "glTF", 4) == 0, "%s: no GLB magic", path);
        CHECK_EQ(version, 2);
        CHECK_EQ(length, *size);
        CHECK(has(data + 20, "\"asset\""), "%s: no asset in the JSON chunk", path);
    } else {
        size_t i = 0;
        while (i < *size && (data[i] == ' ' || data[i] == '\n' || data[i] == '\r' || data[i] == '\t')) ++i;
        CHECK(i < *size && data[i] == '{', "%s: not JSON", path);
        CHECK(has(data, "\"asset\"") && has(data, "\"2.0\""), "%s: no asset version 2.0", path);
        CHECK(has(data, "data:"), "%s: buffer not embedded", path);
        CHECK(has(data, "POSITION") && has(data, "NORMAL"), "%s: no positions or normals", path);
    }
    return data;
}

void test_gltf_export(void) {
    pam_junction_options jo;
    pam_junction_options_init(&jo);
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_junction(&m, &jo))) return;
    mesh_state before;
    state_capture(&before, m);
    char path[4096];
    size_t size = 0;
    char* data;

    output_path(path, sizeof path, "junction.glb");
    remove(path);
    if (CHECK_OK(pam_mesh_export_gltf(m, path, NULL)) && (data = read_gltf(path, 1, &size)) != NULL) {
        CHECK(has(data + 20, "COLOR_0"), "default glb export without region colours");
        free(data);
    }
    output_path(path, sizeof path, "junction.gltf");
    remove(path);
    if (CHECK_OK(pam_mesh_export_gltf(m, path, NULL)) && (data = read_gltf(path, 0, &size)) != NULL) {
        CHECK(has(data, "COLOR_0"), "default gltf export without region colours");
        free(data);
    }
    pam_gltf_options o;
    pam_gltf_options_init(&o);
    o.region_colors = 0;
    output_path(path, sizeof path, "junction_plain.gltf");
    remove(path);
    if (CHECK_OK(pam_mesh_export_gltf(m, path, &o)) && (data = read_gltf(path, 0, &size)) != NULL) {
        CHECK(!has(data, "COLOR_0"), "region_colors = 0 still wrote COLOR_0");
        free(data);
    }
    /* binary overrides the extension. */
    pam_gltf_options_init(&o);
    o.binary = 1;
    output_path(path, sizeof path, "junction_binary.gltf");
    remove(path);
    if (CHECK_OK(pam_mesh_export_gltf(m, path, &o)) && (data = read_gltf(path, 1, &size)) != NULL) free(data);
    o.binary = 0;
    output_path(path, sizeof path, "junction_text.glb");
    remove(path);
    if (CHECK_OK(pam_mesh_export_gltf(m, path, &o)) && (data = read_gltf(path, 0, &size)) != NULL) free(data);

    /* Bad options: nothing written. */
    output_path(path, sizeof path, "junction_rejected.glb");
    remove(path);
    pam_gltf_options_init(&o);
    o.struct_size = 0;
    CHECK_STATUS(pam_mesh_export_gltf(m, path, &o), PAM_ERR_INVALID_ARGUMENT);
    o.struct_size = sizeof(size_t);
    CHECK_STATUS(pam_mesh_export_gltf(m, path, &o), PAM_ERR_INVALID_ARGUMENT);
    pam_gltf_options_init(&o);
    o.binary = 7;
    CHECK_STATUS(pam_mesh_export_gltf(m, path, &o), PAM_ERR_INVALID_ARGUMENT);
    CHECK(!file_exists(path), "a rejected export wrote %s", path);

    CHECK(state_matches(&before, m), "exporting changed the mesh");
    CHECK_EQ(journal_info(m).undo_steps, 0);
    state_free(&before);
    pam_mesh_destroy(m);
}

/* pam_triangles_read: a saved capsule (quads and fan triangles) comes back
 * as triangles, each quad as two, with the same positions; then the errors. */
void test_read_triangles(void) {
    pam_capsule_options co;
    pam_capsule_options_init(&co);
    co.rib_loops = 3;
    co.spines = 6;
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, &co))) return;
    char path[4096];
    output_path(path, sizeof path, "read_triangles.obj");
    CHECK_OK(pam_mesh_save(m, path));
    const pam_counts c = get_counts(m);
    size_t nv = 0, nt = 0;
    CHECK_OK(pam_triangles_read(NULL, 0, &nv, NULL, 0, &nt, path));
    CHECK_EQ(nv, c.vertices);
    CHECK_EQ(nt, 2 * c.quads + c.triangles);
    double* p = (double*)test_calloc(3 * nv, sizeof(double));
    uint32_t* t = (uint32_t*)test_calloc(3 * nt, sizeof(uint32_t));
    /* One triangle short: nothing written. */
    t[0] = 12345;
    CHECK_STATUS(pam_triangles_read(p, nv, &nv, t, nt - 1, &nt, path), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK_EQ(t[0], 12345);
    CHECK_OK(pam_triangles_read(p, nv, &nv, t, nt, &nt, path));
    double* q = (double*)test_calloc(3 * nv, sizeof(double));
    size_t n = 0;
    CHECK_OK(pam_mesh_get_positions(q, nv, &n, m));
    CHECK(memcmp(p, q, 3 * nv * sizeof(double)) == 0, "positions differ after the OBJ round trip");
    size_t bad = 0;
    for (size_t i = 0; i < 3 * nt; ++i) bad += t[i] >= nv;
    CHECK_EQ(bad, 0);
    /* The triangles are a source pam_mesh_refit accepts (closed, consistent). */
    CHECK_OK(pam_mesh_refit(m, p, nv, t, nt, NULL));
    CHECK_STATUS(pam_triangles_read(NULL, 0, &nv, NULL, 0, &nt, "no-such-dir/none.obj"), PAM_ERR_IO);
    CHECK(strstr(pam_last_error_message(), "none.obj") != NULL, "%s", pam_last_error_message());
    CHECK_STATUS(pam_triangles_read(NULL, 0, &nv, NULL, 0, &nt, "mesh.xyz"), PAM_ERR_IO);
    CHECK_STATUS(pam_triangles_read(NULL, 0, &nv, NULL, 0, &nt, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_triangles_read(NULL, 0, NULL, NULL, 0, &nt, path), PAM_ERR_INVALID_ARGUMENT);
    free(p);
    free(q);
    free(t);
    pam_mesh_destroy(m);
}
