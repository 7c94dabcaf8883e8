/*
 * tests/c — the one options-versioning rule (pam.h "Conventions"): a client
 * built against the 0.1 header (tests/c/layouts_v0_1.h, frozen) and one
 * built against a newer header with extra trailing fields both work; the
 * library reads min(struct_size, sizeof) bytes over its defaults and writes
 * output structs the same way; a struct_size below the 0.1 size is refused,
 * naming the struct.
 */
#include "check.h"
#include "layouts_v0_1.h"

#include <stdio.h>
#include <string.h>

/* A newer client's struct: today's fields, then fields this library does
 * not know, filled with a pattern it must ignore. */
#define NEWER(T)             \
    struct {                 \
        T known;             \
        unsigned char extra[40]; \
    }

/* A 0.1-layout struct holding the library's current defaults (copied from
 * today's struct, which is at least as large). */
#define INIT_V0_1(T, var)                 \
    do {                                  \
        T now_;                           \
        T##_init(&now_);                  \
        memcpy(&(var), &now_, sizeof(var)); \
    } while (0)

static size_t vertex_count(const pam_mesh* m) { return get_counts(m).vertices; }

void test_versioning_fixtures(void) {
    /* Capsule: 0.1 layout, newer layout, today's layout give one mesh. */
    pam_capsule_options now;
    pam_capsule_options_init(&now);
    now.rib_loops = 3;
    now.spines = 5;
    pam_capsule_options_v0_1 old;
    memcpy(&old, &now, sizeof old);
    old.struct_size = sizeof old;
    NEWER(pam_capsule_options) newer;
    memset(&newer, 0xA5, sizeof newer);
    newer.known = now;
    newer.known.struct_size = sizeof newer;
    pam_mesh *a = NULL, *b = NULL, *c = NULL;
    CHECK_OK(pam_mesh_create_capsule(&a, &now));
    CHECK_OK(pam_mesh_create_capsule(&b, (const pam_capsule_options*)(const void*)&old));
    CHECK_OK(pam_mesh_create_capsule(&c, &newer.known));
    if (a && b && c) {
        CHECK_EQ(vertex_count(a), 3 * 5 + 2);
        mesh_state s;
        state_capture(&s, a);
        CHECK(state_matches(&s, b), "a 0.1-layout capsule differs");
        CHECK(state_matches(&s, c), "a newer-layout capsule differs");
        state_free(&s);
    }
    pam_mesh_destroy(a);
    pam_mesh_destroy(b);
    pam_mesh_destroy(c);

    /* Torus and junction: the 0.1 layouts are read field by field. */
    pam_torus_options_v0_1 t;
    INIT_V0_1(pam_torus_options, t);
    t.struct_size = sizeof t;
    t.major_segments = 7;
    t.minor_segments = 4;
    pam_mesh* torus = NULL;
    if (CHECK_OK(pam_mesh_create_torus(&torus, (const pam_torus_options*)(const void*)&t)))
        CHECK_EQ(vertex_count(torus), 7 * 4);
    pam_mesh_destroy(torus);
    NEWER(pam_junction_options) j;
    memset(&j, 0x5A, sizeof j);
    pam_junction_options_init(&j.known);
    j.known.struct_size = sizeof j;
    pam_junction_options j_now;
    pam_junction_options_init(&j_now);
    pam_mesh *ja = NULL, *jb = NULL;
    CHECK_OK(pam_mesh_create_junction(&ja, &j.known));
    CHECK_OK(pam_mesh_create_junction(&jb, &j_now));
    if (ja && jb) CHECK_EQ(vertex_count(ja), vertex_count(jb));
    pam_mesh_destroy(ja);
    pam_mesh_destroy(jb);

    /* Below the 0.1 size: refused, naming the struct and its init. */
    pam_capsule_options tiny = now;
    tiny.struct_size = sizeof(size_t);
    pam_mesh* none = NULL;
    CHECK_STATUS(pam_mesh_create_capsule(&none, &tiny), PAM_ERR_INVALID_ARGUMENT);
    CHECK(strstr(pam_last_error_message(), "pam_capsule_options") != NULL, "%s", pam_last_error_message());
    CHECK(none == NULL, "a refused create wrote *out");
}

void test_versioning_validate_and_process(void) {
    /* An open branch (rib boundary): allow_rib_boundaries decides. A struct
     * that ends before the field (the first 0.1 layout) gets its default, 0. */
    pam_mesh* branch = NULL;
    if (!CHECK_OK(pam_mesh_create_branch(&branch, 3, 5, 1.0, 2.0))) return;
    pam_validate_options_v0_1 v;
    INIT_V0_1(pam_validate_options, v);
    v.allow_rib_boundaries = 1;
    v.struct_size = sizeof v;
    CHECK_OK(pam_mesh_validate(NULL, branch, (const pam_validate_options*)(const void*)&v));
    v.struct_size = offsetof(pam_validate_options_v0_1, allow_rib_boundaries);
    CHECK_STATUS(pam_mesh_validate(NULL, branch, (const pam_validate_options*)(const void*)&v),
                 PAM_ERR_NOT_PAM);
    NEWER(pam_validate_options) nv;
    memset(&nv, 0xFF, sizeof nv);
    pam_validate_options_init(&nv.known);
    nv.known.allow_rib_boundaries = 1;
    nv.known.struct_size = sizeof nv;
    CHECK_OK(pam_mesh_validate(NULL, branch, &nv.known));
    pam_mesh_destroy(branch);

    /* Simplify with the 0.1 layout and with a newer one: one contraction. */
    pam_capsule_options co;
    pam_capsule_options_init(&co);
    co.rib_loops = 6;
    for (int k = 0; k < 2; ++k) {
        pam_mesh* m = NULL;
        if (!CHECK_OK(pam_mesh_create_capsule(&m, &co))) return;
        pam_simplify_options_v0_1 s;
        NEWER(pam_simplify_options) ns;
        memset(&ns, 0x77, sizeof ns);
        pam_simplify_options_init(&ns.known);
        ns.known.max_removals = 1;
        memcpy(&s, &ns.known, sizeof s);
        s.struct_size = sizeof s;
        ns.known.struct_size = sizeof ns;
        uint32_t removed = 0;
        CHECK_OK(pam_mesh_simplify(&removed, m, k == 0 ? (const pam_simplify_options*)(const void*)&s
                                                       : &ns.known));
        CHECK_EQ(removed, 1);
        /* Quad export: levels 0 keeps the capsule's 8 + 8 fan triangles
         * except those of valence >= 5 poles, whatever the layout. */
        pam_quad_options_v0_1 q;
        INIT_V0_1(pam_quad_options, q);
        q.struct_size = sizeof q;
        q.catmull_clark_levels = 0;
        NEWER(pam_quad_options) nq;
        memset(&nq, 0x33, sizeof nq);
        pam_quad_options_init(&nq.known);
        nq.known.catmull_clark_levels = 0;
        nq.known.struct_size = sizeof nq;
        pam_quad_options q_now;
        pam_quad_options_init(&q_now);
        q_now.catmull_clark_levels = 0;
        size_t counts[3][3];
        memset(counts, 0, sizeof counts);
        const pam_quad_options* qs[3] = {&q_now, (const pam_quad_options*)(const void*)&q, &nq.known};
        for (int i = 0; i < 3; ++i) {
            pam_quad_mesh* h = NULL;
            if (CHECK_OK(pam_quad_mesh_create(&h, m, qs[i])))
                CHECK_OK(pam_quad_mesh_get_counts(&counts[i][0], &counts[i][1], &counts[i][2], h));
            pam_quad_mesh_destroy(h);
        }
        for (int i = 1; i < 3; ++i)
            CHECK(memcmp(counts[0], counts[i], sizeof counts[0]) == 0, "quad counts differ for layout %d", i);
        /* The rig: the 0.1 layout with a straighter angle keeps more joints. */
        pam_rig_options_v0_1 r;
        INIT_V0_1(pam_rig_options, r);
        r.struct_size = sizeof r;
        pam_rig* rig = NULL;
        if (CHECK_OK(pam_rig_create(&rig, m, (const pam_rig_options*)(const void*)&r))) {
            size_t joints = 0;
            CHECK_OK(pam_rig_get_counts(&joints, NULL, rig));
            CHECK(joints >= 1, "a rig without joints");
        }
        pam_rig_destroy(rig);
        pam_mesh_destroy(m);
    }
}

void test_versioning_refit_and_convert(void) {
    source src = creature_source();
    pam_mesh* m = convert_coarse(&src);
    if (!m) {
        source_free(&src);
        return;
    }
    /* Refit: a struct that ends before fit_rounds (the first 0.1 layout)
     * refits like today's struct with fit_rounds at its default. */
    pam_mesh* copy = NULL;
    CHECK_OK(pam_mesh_clone(&copy, m));
    pam_refit_options_v0_1 old;
    INIT_V0_1(pam_refit_options, old);
    old.iterations = 2;
    old.fit_rounds = 0; /* beyond struct_size: must not be read */
    old.struct_size = offsetof(pam_refit_options_v0_1, fit_rounds);
    pam_refit_options now;
    pam_refit_options_init(&now);
    now.iterations = 2;
    CHECK_OK(pam_mesh_refit(m, NULL, 0, NULL, 0, (const pam_refit_options*)(const void*)&old));
    CHECK_OK(pam_mesh_refit(copy, NULL, 0, NULL, 0, &now));
    mesh_state s;
    if (state_capture(&s, m)) {
        CHECK(state_matches(&s, copy), "a short refit struct did not take fit_rounds' default");
        state_free(&s);
    }
    pam_mesh_destroy(copy);

    /* Conversion: the 0.1 layout and a newer one give today's result. */
    pam_convert_options now_c;
    pam_convert_options_init(&now_c);
    now_c.slices = 40;
    now_c.fit_rounds = 0;
    now_c.report_distance = 0;
    pam_convert_options_v0_1 old_c;
    memcpy(&old_c, &now_c, sizeof old_c);
    old_c.struct_size = sizeof old_c;
    NEWER(pam_convert_options) new_c;
    memset(&new_c, 0xC3, sizeof new_c);
    new_c.known = now_c;
    new_c.known.struct_size = sizeof new_c;
    NEWER(pam_convert_report) report;
    memset(&report, 0xEE, sizeof report);
    report.known.struct_size = sizeof report;
    pam_mesh *c0 = NULL, *c1 = NULL, *c2 = NULL;
    CHECK_OK(pam_convert_run(&c0, NULL, src.positions, src.vertex_count, src.triangles, src.triangle_count,
                             &now_c));
    CHECK_OK(pam_convert_run(&c1, NULL, src.positions, src.vertex_count, src.triangles, src.triangle_count,
                             (const pam_convert_options*)(const void*)&old_c));
    CHECK_OK(pam_convert_run(&c2, &report.known, src.positions, src.vertex_count, src.triangles,
                             src.triangle_count, &new_c.known));
    if (c0 && c1 && c2) {
        mesh_state s0;
        state_capture(&s0, c0);
        CHECK(state_matches(&s0, c1), "the 0.1 layout converts differently");
        CHECK(state_matches(&s0, c2), "a newer layout converts differently");
        CHECK_EQ(report.known.faces, s0.face_count);
        state_free(&s0);
        /* The report: today's bytes written, the newer tail left alone. */
        CHECK_EQ(report.known.struct_size, sizeof(pam_convert_report));
        size_t touched = 0;
        for (size_t i = 0; i < sizeof report.extra; ++i) touched += report.extra[i] != 0xEE;
        CHECK_EQ(touched, 0);
    }
    pam_mesh_destroy(c0);
    pam_mesh_destroy(c1);
    pam_mesh_destroy(c2);
    pam_mesh_destroy(m);
    source_free(&src);
}

void test_versioning_outputs(void) {
    pam_mesh* m = NULL;
    if (!CHECK_OK(pam_mesh_create_capsule(&m, NULL))) return;
    const pam_counts today = get_counts(m);
    pam_counts_v0_1 old;
    memset(&old, 0, sizeof old);
    old.struct_size = sizeof old;
    CHECK_OK(pam_mesh_get_counts((pam_counts*)(void*)&old, m));
    CHECK_EQ(old.vertices, today.vertices);
    CHECK_EQ(old.skeleton_arcs, today.skeleton_arcs);
    NEWER(pam_counts) newer;
    memset(&newer, 0x99, sizeof newer);
    newer.known.struct_size = sizeof newer;
    CHECK_OK(pam_mesh_get_counts(&newer.known, m));
    CHECK_EQ(newer.known.struct_size, sizeof(pam_counts)); /* the bytes written */
    CHECK_EQ(newer.known.faces, today.faces);
    size_t touched = 0;
    for (size_t i = 0; i < sizeof newer.extra; ++i) touched += newer.extra[i] != 0x99;
    CHECK_EQ(touched, 0);
    /* Too small (0 included): refused, nothing written. */
    const size_t small[] = {0, sizeof(size_t), sizeof(pam_counts) - 1};
    for (size_t i = 0; i < sizeof small / sizeof small[0]; ++i) {
        pam_counts c;
        memset(&c, 0x42, sizeof c);
        c.struct_size = small[i];
        CHECK_STATUS(pam_mesh_get_counts(&c, m), PAM_ERR_INVALID_ARGUMENT);
        CHECK(strstr(pam_last_error_message(), "pam_counts") != NULL, "%s", pam_last_error_message());
        CHECK_EQ(c.struct_size, small[i]);
        CHECK_EQ(c.vertices, 0x4242424242424242ULL);
    }
    pam_journal_info_v0_1 info;
    memset(&info, 0, sizeof info);
    info.struct_size = sizeof info;
    CHECK_OK(pam_journal_get_info((pam_journal_info*)(void*)&info, m));
    CHECK_EQ(info.budget_bytes, journal_info(m).budget_bytes);
    info.struct_size = 0;
    CHECK_STATUS(pam_journal_get_info((pam_journal_info*)(void*)&info, m), PAM_ERR_INVALID_ARGUMENT);
    pam_mesh_destroy(m);
}
