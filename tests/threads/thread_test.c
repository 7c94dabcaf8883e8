/*
 * tests/threads — the C ABI's thread promise (DESIGN.md: one handle, one
 * thread at a time; different handles are independent; the error message is
 * per thread), exercised by several threads at once, each on meshes of its
 * own doing real work: building fixtures, refining, contracting, moving
 * vertices, subdividing, simplifying, undo and redo, rigging, validating,
 * saving and reloading a file. Between rounds the threads meet at a barrier
 * right after each has made a call fail with an error naming its own
 * numbers, and each then checks that its message is still its own.
 *
 * Built by the sanitizer build (tests/fuzz/CMakeLists.txt); under TSan any
 * shared state the library touches without synchronisation is a report.
 * Usage: pamesh_thread_test [THREADS] (default 4). Exit status 0 on success.
 */
#define _POSIX_C_SOURCE 200809L

#include "pam.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define ROUNDS 12
#define MAX_THREADS 16

static pthread_barrier_t g_barrier;
static char g_dir[256];

typedef struct worker {
    int index;
    int failures;
} worker;

static int expect(worker* w, int ok, const char* what, pam_status status) {
    if (ok) return 1;
    fprintf(stderr, "thread %d: %s (%s: %s)\n", w->index, what, pam_status_name(status),
            pam_last_error_message());
    ++w->failures;
    return 0;
}
#define MUST(call)                                                    \
    do {                                                              \
        const pam_status s_ = (call);                                 \
        if (!expect(w, s_ == PAM_OK, #call, s_)) goto done;           \
    } while (0)

static size_t vertex_count(const pam_mesh* m) {
    size_t n = 0;
    pam_mesh_get_positions(NULL, 0, &n, m);
    return n;
}

/* Positions bit for bit. */
static double* positions_of(const pam_mesh* m, size_t* n) {
    *n = vertex_count(m);
    double* p = calloc(3 * *n + 1, sizeof *p);
    if (p) pam_mesh_get_positions(p, *n, n, m);
    return p;
}

static int same_positions(const pam_mesh* a, const pam_mesh* b) {
    size_t na = 0, nb = 0;
    double* pa = positions_of(a, &na);
    double* pb = positions_of(b, &nb);
    const int same = pa && pb && na == nb && memcmp(pa, pb, 3 * na * sizeof *pa) == 0;
    free(pa);
    free(pb);
    return same;
}

static void* run(void* arg) {
    worker* w = arg;
    pam_mesh* m = NULL;
    pam_mesh* copy = NULL;
    pam_mesh* back = NULL;
    pam_rig* rig = NULL;
    char path[512];
    snprintf(path, sizeof path, "%s/thread%d.obj", g_dir, w->index);
    for (int round = 0; round < ROUNDS; ++round) {
        pam_capsule_options co;
        pam_capsule_options_init(&co);
        co.rib_loops = 2 + (uint32_t)(w->index % 3);
        co.spines = 4 + (uint32_t)w->index;
        MUST(pam_mesh_create_capsule(&m, &co));
        MUST(pam_mesh_clone(&copy, m));

        /* Local edits with undo and redo. */
        for (uint32_t f = 0; f < 6; ++f) MUST(pam_mesh_refine_region(NULL, NULL, m, f, 0.5));
        MUST(pam_mesh_refine_coregion(NULL, NULL, m, 1, 0.25));
        MUST(pam_mesh_contract_region(m, 0));
        const uint32_t id = 0;
        const double p[3] = {0.1 * w->index, 0.2, 0.3 * round};
        MUST(pam_mesh_set_positions(m, &id, 1, p));
        MUST(pam_mesh_subdivide_polar(m, 1));
        pam_simplify_options so;
        pam_simplify_options_init(&so);
        so.max_removals = 3;
        MUST(pam_mesh_simplify(NULL, m, &so));
        MUST(pam_mesh_validate(NULL, m, NULL));
        for (int k = 0; k < 4; ++k) MUST(pam_journal_undo(m));
        for (int k = 0; k < 4; ++k) MUST(pam_journal_redo(m));
        MUST(pam_mesh_validate(NULL, m, NULL));

        /* A rig and a file round trip. */
        MUST(pam_rig_create(&rig, m, NULL));
        size_t joints = 0, rig_vertices = 0;
        MUST(pam_rig_get_counts(&joints, &rig_vertices, rig));
        expect(w, rig_vertices == vertex_count(m) && joints > 0, "rig counts", PAM_OK);
        pam_rig_destroy(rig);
        rig = NULL;
        MUST(pam_mesh_save(m, path));
        MUST(pam_mesh_create_from_file(&back, NULL, path, NULL));
        expect(w, same_positions(m, back), "reloaded positions differ", PAM_OK);
        pam_mesh_destroy(back);
        back = NULL;

        /* The untouched copy is still the fixture (handles are independent). */
        pam_mesh* fresh = NULL;
        MUST(pam_mesh_create_capsule(&fresh, &co));
        expect(w, same_positions(copy, fresh), "the clone changed", PAM_OK);
        pam_mesh_destroy(fresh);

        /* A failure naming this thread's numbers; then all threads meet, so
         * every other thread's failure happens in between; the message must
         * still be this thread's. */
        const uint32_t bad_face = 1000000u + 1000u * (uint32_t)w->index + (uint32_t)round;
        const pam_status st = pam_mesh_contract_region(m, bad_face);
        expect(w, st == PAM_ERR_OUT_OF_RANGE, "an out-of-range face was accepted", st);
        char mine[64];
        snprintf(mine, sizeof mine, "%u", bad_face);
        pthread_barrier_wait(&g_barrier);
        expect(w, strstr(pam_last_error_message(), mine) != NULL,
               "the error message is not this thread's", st);
        pthread_barrier_wait(&g_barrier);

        pam_mesh_destroy(copy);
        copy = NULL;
        pam_mesh_destroy(m);
        m = NULL;
    }
done:
    pam_rig_destroy(rig);
    pam_mesh_destroy(back);
    pam_mesh_destroy(copy);
    pam_mesh_destroy(m);
    if (w->failures) {
        /* Keep the others from waiting at a barrier this thread left. */
        fprintf(stderr, "thread %d failed\n", w->index);
        exit(1);
    }
    return NULL;
}

int main(int argc, char** argv) {
    const int threads = argc > 1 ? atoi(argv[1]) : 4;
    if (threads < 2 || threads > MAX_THREADS) {
        fprintf(stderr, "usage: %s [THREADS, 2..%d]\n", argv[0], MAX_THREADS);
        return 2;
    }
    const char* tmp = getenv("TMPDIR");
    snprintf(g_dir, sizeof g_dir, "%s/pamesh-threads-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(g_dir)) {
        perror("mkdtemp");
        return 2;
    }
    pthread_barrier_init(&g_barrier, NULL, (unsigned)threads);
    pthread_t ids[MAX_THREADS];
    worker workers[MAX_THREADS];
    for (int i = 0; i < threads; ++i) {
        workers[i].index = i;
        workers[i].failures = 0;
        if (pthread_create(&ids[i], NULL, run, &workers[i]) != 0) {
            perror("pthread_create");
            return 2;
        }
    }
    for (int i = 0; i < threads; ++i) pthread_join(ids[i], NULL);
    pthread_barrier_destroy(&g_barrier);
    char file[512];
    for (int i = 0; i < threads; ++i) {
        snprintf(file, sizeof file, "%s/thread%d.obj", g_dir, i);
        remove(file);
    }
    rmdir(g_dir);
    printf("%d threads x %d rounds: ok\n", threads, ROUNDS);
    return 0;
}
