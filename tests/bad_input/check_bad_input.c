/*
 * tests/bad_input — every class of bad mesh file gets its status, rule and
 * message through the C ABI, and changes nothing.
 *
 * One file per class: the text files next to this one (each starts with a
 * comment saying what is wrong with it), and two binary ones written here
 * at test time from fixed bytes (garbage, a truncated binary PLY). For each
 * file the table gives what pam_mesh_create_from_file must return (status,
 * violated rule or none, a phrase of the message) and what
 * pam_triangles_read must return (PAM_ERR_IO for files that do not parse,
 * PAM_OK for files that parse but are no PAM: it does not validate).
 * pam_mesh_load of the file into an existing mesh must fail the same way
 * and leave that mesh and its journal as they were.
 *
 * Usage: pamesh_bad_input CORPUS_DIR OUTPUT_DIR. Exit status 0 when every
 * check passed.
 */
#define _POSIX_C_SOURCE 200809L

#include "pam.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

typedef struct expectation {
    const char* file;
    pam_status status;
    int rule; /* a pam_rule, or -1 when there is no violation */
    const char* phrase;
    pam_status triangles; /* what pam_triangles_read returns */
} expectation;

static const expectation k_corpus[] = {
    {"open.obj", PAM_ERR_INVALID_MESH, PAM_RULE_OPEN_BOUNDARY, "has a face only on one side", PAM_OK},
    {"nonmanifold_edge.obj", PAM_ERR_INVALID_MESH, PAM_RULE_NON_MANIFOLD_EDGE,
     "edge 0-1 is used twice in the same direction", PAM_OK},
    {"nonmanifold_vertex.obj", PAM_ERR_INVALID_MESH, PAM_RULE_NON_MANIFOLD_VERTEX,
     "the faces at vertex 0 do not form a single disc", PAM_OK},
    {"unused_vertex.obj", PAM_ERR_INVALID_MESH, PAM_RULE_ISOLATED_VERTEX, "vertex 6 is used by no face", PAM_OK},
    {"degenerate_face.obj", PAM_ERR_INVALID_MESH, PAM_RULE_DEGENERATE_FACE, "face 0 repeats vertex 2", PAM_OK},
    {"duplicate_face.obj", PAM_ERR_INVALID_MESH, PAM_RULE_NON_MANIFOLD_EDGE, "(faces 0 and 1)", PAM_OK},
    {"short_face.obj", PAM_ERR_IO, -1, "(line 16): a face with 2 corners (fewer than 3)", PAM_ERR_IO},
    {"short_face.off", PAM_ERR_IO, -1, "(line 7): a face with 1 corners (fewer than 3)", PAM_ERR_IO},
    {"huge_count.off", PAM_ERR_IO, -1, "too many vertices", PAM_ERR_IO},
    {"huge_face_count.ply", PAM_ERR_IO, -1, "the file ends inside element 'face' 1 of 99999999999", PAM_ERR_IO},
    {"huge_list_count.ply", PAM_ERR_IO, -1, "bad list length in element 'face' 0", PAM_ERR_IO},
    {"nan.obj", PAM_ERR_NON_FINITE, -1, "vertex 3 has a non-finite coordinate", PAM_OK},
    {"inconsistent_orientation.obj", PAM_ERR_INVALID_MESH, PAM_RULE_NON_MANIFOLD_EDGE,
     "edge 0-5 is used twice in the same direction (faces 4 and 7): more than two faces or inconsistent "
     "orientation",
     PAM_OK},
    /* Written by write_generated below. */
    {"garbage.obj", PAM_ERR_INVALID_MESH, PAM_RULE_EMPTY, "the mesh has no faces", PAM_ERR_IO},
    {"garbage.ply", PAM_ERR_IO, -1, "not a PLY file", PAM_ERR_IO},
    {"truncated_binary.ply", PAM_ERR_IO, -1, "the file ends inside element 'face' 5 of 8", PAM_ERR_IO},
};

static int g_checks, g_failures;

static int check(int ok, const char* file, const char* fmt, const char* a, const char* b) {
    ++g_checks;
    if (ok) return 1;
    ++g_failures;
    fprintf(stderr, "%s: ", file);
    fprintf(stderr, fmt, a, b);
    fputc('\n', stderr);
    return 0;
}

static int write_bytes(const char* path, const unsigned char* bytes, size_t n) {
    FILE* f = fopen(path, "wb");
    if (!f) return 0;
    const int ok = fwrite(bytes, 1, n, f) == n;
    return fclose(f) == 0 && ok;
}

/* garbage.obj / garbage.ply: 4 KiB of bytes 0x80..0xff from a fixed LCG (no
 * ASCII, so no line can start an OBJ statement); truncated_binary.ply: the
 * octahedron as binary little-endian PLY, its body cut inside face 5. */
static int write_generated(const char* dir) {
    char path[4096];
    unsigned char junk[4096];
    unsigned long long x = 0x9e3779b97f4a7c15ULL;
    for (size_t i = 0; i < sizeof junk; ++i) {
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        junk[i] = (unsigned char)(0x80u | (unsigned)(x >> 57));
    }
    snprintf(path, sizeof path, "%s/garbage.obj", dir);
    if (!write_bytes(path, junk, sizeof junk)) return 0;
    snprintf(path, sizeof path, "%s/garbage.ply", dir);
    if (!write_bytes(path, junk, sizeof junk)) return 0;

    static const char header[] =
        "ply\nformat binary_little_endian 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
        "property float z\nelement face 8\nproperty list uchar int vertex_indices\nend_header\n";
    static const float v[18] = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
    static const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    unsigned char body[sizeof header + sizeof v + 8 * 13];
    size_t n = 0;
    memcpy(body, header, sizeof header - 1);
    n += sizeof header - 1;
    memcpy(body + n, v, sizeof v); /* the test machines are little-endian (checked in main) */
    n += sizeof v;
    for (int i = 0; i < 8; ++i) {
        body[n++] = 3;
        memcpy(body + n, f[i], sizeof f[i]);
        n += sizeof f[i];
    }
    snprintf(path, sizeof path, "%s/truncated_binary.ply", dir);
    /* Five whole faces and 7 bytes of the sixth. */
    return write_bytes(path, body, n - 3 * 13 + 7);
}

static void check_file(const expectation* e, const char* path, pam_mesh* target) {
    const char* name = e->file;
    /* Creating from the file. */
    pam_mesh* out = NULL;
    pam_violation v;
    pam_violation_init(&v);
    pam_status st = pam_mesh_create_from_file(&out, &v, path, NULL);
    const char* msg = pam_last_error_message();
    check(st == e->status, name, "pam_mesh_create_from_file returned %s, expected %s", pam_status_name(st),
          pam_status_name(e->status));
    check(strstr(msg, e->phrase) != NULL, name, "message \"%s\" lacks \"%s\"", msg, e->phrase);
    check(out == NULL, name, "%s%sa failed creation set *out", "", "");
    if (e->rule >= 0)
        check(v.rule == (pam_rule)e->rule, name, "violation %s, expected %s", pam_rule_name(v.rule),
              pam_rule_name((pam_rule)e->rule));
    pam_mesh_destroy(out);

    /* Loading into an existing mesh: same error, nothing changed. */
    size_t nv = 0, nv_after = 0;
    pam_mesh_get_positions(NULL, 0, &nv, target);
    double* before = calloc(3 * nv, sizeof *before);
    double* after = calloc(3 * nv, sizeof *after);
    pam_journal_info j0, j1;
    j0.struct_size = j1.struct_size = sizeof j0;
    if (!before || !after) exit(2);
    pam_mesh_get_positions(before, nv, &nv, target);
    pam_journal_get_info(&j0, target);
    st = pam_mesh_load(target, NULL, path, NULL);
    check(st == e->status, name, "pam_mesh_load returned %s, expected %s", pam_status_name(st),
          pam_status_name(e->status));
    pam_mesh_get_positions(NULL, 0, &nv_after, target);
    if (check(nv_after == nv, name, "%s%spam_mesh_load changed the vertex count", "", "")) {
        pam_mesh_get_positions(after, nv, &nv, target);
        check(memcmp(before, after, 3 * nv * sizeof *before) == 0, name, "%s%spam_mesh_load moved vertices", "",
              "");
    }
    pam_journal_get_info(&j1, target);
    check(j0.undo_steps == j1.undo_steps && j0.redo_steps == j1.redo_steps && j0.bytes == j1.bytes, name,
          "%s%spam_mesh_load changed the journal", "", "");
    free(before);
    free(after);

    /* Reading as triangles. */
    size_t vc = 0, tc = 0;
    st = pam_triangles_read(NULL, 0, &vc, NULL, 0, &tc, path);
    check(st == e->triangles, name, "pam_triangles_read returned %s, expected %s", pam_status_name(st),
          pam_status_name(e->triangles));
    if (e->triangles == PAM_ERR_IO && e->status == PAM_ERR_IO)
        check(strstr(pam_last_error_message(), e->phrase) != NULL, name, "pam_triangles_read: \"%s\" lacks \"%s\"",
              pam_last_error_message(), e->phrase);
}

int main(int argc, char** argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s CORPUS_DIR OUTPUT_DIR\n", argv[0]);
        return 2;
    }
    const unsigned one = 1;
    if (*(const unsigned char*)&one != 1) {
        fprintf(stderr, "the generated binary PLY assumes a little-endian machine\n");
        return 2;
    }
    if (mkdir(argv[2], 0777) != 0 && errno != EEXIST) {
        perror(argv[2]);
        return 2;
    }
    if (!write_generated(argv[2])) {
        fprintf(stderr, "cannot write the generated files into %s\n", argv[2]);
        return 2;
    }
    pam_mesh* target = NULL;
    if (pam_mesh_create_capsule(&target, NULL) != PAM_OK) {
        fprintf(stderr, "cannot create the capsule: %s\n", pam_last_error_message());
        return 2;
    }
    const size_t n = sizeof k_corpus / sizeof k_corpus[0];
    for (size_t i = 0; i < n; ++i) {
        const expectation* e = &k_corpus[i];
        const int generated = i >= n - 3;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", generated ? argv[2] : argv[1], e->file);
        struct stat st;
        if (!check(stat(path, &st) == 0, e->file, "%s%sthe corpus file is missing", "", "")) continue;
        check_file(e, path, target);
    }
    /* A file added to the corpus without an expectation is an error too. */
    DIR* dir = opendir(argv[1]);
    if (!check(dir != NULL, argv[1], "%s%scannot list the corpus folder", "", "")) return 1;
    for (struct dirent* d; (d = readdir(dir)) != NULL;) {
        const char* dot = strrchr(d->d_name, '.');
        if (!dot || (strcmp(dot, ".obj") && strcmp(dot, ".ply") && strcmp(dot, ".off"))) continue;
        int listed = 0;
        for (size_t i = 0; i < n; ++i) listed |= strcmp(k_corpus[i].file, d->d_name) == 0;
        check(listed, d->d_name, "%s%sis in the corpus folder but has no expectation", "", "");
    }
    closedir(dir);
    pam_mesh_destroy(target);
    printf("bad-input corpus: %zu files, %d checks, %d failed\n", n, g_checks, g_failures);
    return g_failures ? 1 : 0;
}
