/*
 * tests/c — the rig, skinned glTF, the kept source mesh and quad export
 * (§5) through the C ABI, on the converted built-in creature.
 *
 * The rig: a tree of joints, parents first, whose leaves are the poles when
 * it is rooted at the skeleton's centre (one fewer when rooted at a pole);
 * skin weights sorted, summing to one, at most four per vertex; posing with
 * identity rotations gives the rest positions, and bending one limb moves
 * only the vertices weighted to that limb. The kept source: conversion keeps
 * its input, refit uses it when no source is given, also after polar
 * subdivision; a rejected source keeps the old one. Quads: pole
 * quadrangulation leaves fewer triangles, Catmull-Clark none; the exported
 * file has the faces the arrays have. Rejected calls name the problem and
 * change nothing.
 */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The vertex count pam_rig_pose reports (checked where it matters). */
static size_t pose_count;

/* Everything a rig exposes, read through the C ABI. */
typedef struct rig_data {
    uint32_t joints, vertices;
    double* positions; /* 3 per joint */
    int32_t* parents;
    uint32_t* nodes;
    uint32_t* weight_joints; /* 4 per vertex */
    double* weights;
    uint32_t* children; /* per joint */
} rig_data;

static rig_data read_rig(const pam_rig* rig) {
    rig_data d;
    memset(&d, 0, sizeof d);
    size_t joints = 0, vertices = 0;
    CHECK_OK(pam_rig_get_counts(&joints, &vertices, rig));
    d.joints = (uint32_t)joints;
    d.vertices = (uint32_t)vertices;
    d.positions = (double*)test_calloc(3 * (size_t)d.joints + 1, sizeof(double));
    d.parents = (int32_t*)test_calloc((size_t)d.joints + 1, sizeof(int32_t));
    d.nodes = (uint32_t*)test_calloc((size_t)d.joints + 1, sizeof(uint32_t));
    d.children = (uint32_t*)test_calloc((size_t)d.joints + 1, sizeof(uint32_t));
    d.weight_joints = (uint32_t*)test_calloc(4 * (size_t)d.vertices + 1, sizeof(uint32_t));
    d.weights = (double*)test_calloc(4 * (size_t)d.vertices + 1, sizeof(double));
    size_t nj = 0, nw = 0;
    CHECK_OK(pam_rig_get_joints(d.positions, d.parents, d.nodes, d.joints, &nj, rig));
    CHECK_OK(pam_rig_get_weights(d.weight_joints, d.weights, d.vertices, &nw, rig));
    CHECK_EQ(nj, d.joints);
    CHECK_EQ(nw, d.vertices);
    for (size_t j = 0; j < d.joints; ++j)
        if (d.parents[j] >= 0 && (uint32_t)d.parents[j] < d.joints) ++d.children[d.parents[j]];
    return d;
}

static void rig_data_free(rig_data* d) {
    free(d->positions);
    free(d->parents);
    free(d->nodes);
    free(d->children);
    free(d->weight_joints);
    free(d->weights);
}

static size_t leaf_count(const rig_data* d) {
    size_t leaves = 0;
    for (uint32_t j = 0; j < d->joints; ++j) leaves += d->children[j] == 0;
    return leaves;
}

static size_t pole_count(const pam_mesh* m) {
    size_t n = 0;
    CHECK_OK(pam_mesh_get_poles(NULL, 0, &n, m));
    return n;
}

static double* mesh_positions(const pam_mesh* m, size_t* n) {
    CHECK_OK(pam_mesh_get_positions(NULL, 0, n, m));
    double* p = (double*)test_calloc(3 * *n + 1, sizeof(double));
    CHECK_OK(pam_mesh_get_positions(p, *n, n, m));
    return p;
}

/* Is joint j in the subtree of joint top (top included)? */
static int in_subtree(const rig_data* d, uint32_t j, uint32_t top) {
    for (int32_t k = (int32_t)j; k >= 0; k = d->parents[k])
        if ((uint32_t)k == top) return 1;
    return 0;
}

static void check_rig_shape(const rig_data* d, const pam_mesh* m, const char* what) {
    size_t nodes = 0;
    CHECK_OK(pam_skeleton_get_nodes(NULL, NULL, 0, &nodes, m));
    uint8_t* kinds = (uint8_t*)test_calloc(nodes + 1, 1);
    CHECK_OK(pam_skeleton_get_nodes(NULL, kinds, nodes, &nodes, m));
    CHECK_EQ(d->parents[0], -1);
    for (uint32_t j = 1; j < d->joints; ++j)
        CHECK(d->parents[j] >= 0 && (uint32_t)d->parents[j] < j, "%s: joint %u has parent %d (parents come first)",
              what, j, d->parents[j]);
    for (uint32_t j = 0; j < d->joints; ++j) {
        CHECK(d->nodes[j] < nodes, "%s: joint %u names node %u of %zu", what, j, d->nodes[j], nodes);
        if (d->children[j] == 0 && d->nodes[j] < nodes)
            CHECK(kinds[d->nodes[j]] == PAM_NODE_POLE, "%s: leaf joint %u is not a pole", what, j);
    }
    free(kinds);
    /* Weights: sorted, non-negative, summing to one, valid joints. */
    size_t bad = 0, blended = 0;
    for (uint32_t v = 0; v < d->vertices; ++v) {
        const double* w = d->weights + 4 * (size_t)v;
        const uint32_t* jv = d->weight_joints + 4 * (size_t)v;
        double sum = 0;
        int used = 0;
        for (int k = 0; k < 4; ++k) {
            if (w[k] < 0 || (k > 0 && w[k] > w[k - 1]) || jv[k] >= d->joints) ++bad;
            sum += w[k];
            used += w[k] > 0;
        }
        if (fabs(sum - 1) > 1e-6 || used < 1 || used > 4) ++bad;
        blended += used > 1;
    }
    CHECK_EQ(bad, 0);
    CHECK(blended > 0 && blended < d->vertices, "%s: %zu of %u vertices blend joints", what, blended, d->vertices);
}

void test_rig_creature(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    if (!m) {
        source_free(&s);
        return;
    }
    const uint32_t legs = 4;
    pam_rig_options o;
    pam_rig_options_init(&o);
    CHECK_EQ(o.struct_size, sizeof o);
    CHECK_EQ(o.root_vertex, PAM_RIG_ROOT_CENTRE);
    CHECK_NEAR(o.straight_angle_degrees, 164, 0);
    CHECK_EQ(o.branch_collapses, 2);

    /* Rooted at the skeleton's centre: every tip is a leaf. */
    pam_rig* rig = NULL;
    if (CHECK_OK(pam_rig_create(&rig, m, NULL))) {
        rig_data d = read_rig(rig);
        CHECK(d.joints > legs, "%u joints for %u legs", d.joints, legs);
        CHECK_EQ(d.vertices, get_counts(m).vertices);
        CHECK_EQ(leaf_count(&d), pole_count(m));
        CHECK_EQ(leaf_count(&d), legs + 2);
        check_rig_shape(&d, m, "centre root");
        /* Buffers: a NULL buffer set reads nothing, one too small writes nothing. */
        size_t n = 0;
        CHECK_OK(pam_rig_get_joints(NULL, NULL, NULL, 0, &n, rig));
        CHECK_EQ(n, d.joints);
        CHECK_OK(pam_rig_get_weights(NULL, NULL, 0, &n, rig));
        CHECK_EQ(n, d.vertices);
        CHECK_STATUS(pam_rig_get_joints(NULL, NULL, NULL, 0, NULL, rig), PAM_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(pam_rig_get_weights(NULL, NULL, 0, NULL, rig), PAM_ERR_INVALID_ARGUMENT);
        CHECK_OK(pam_rig_get_counts(NULL, NULL, rig));
        int32_t* small = (int32_t*)test_calloc(d.joints, sizeof(int32_t));
        fill_sentinel(small, d.joints * sizeof(int32_t));
        CHECK_STATUS(pam_rig_get_joints(NULL, small, NULL, d.joints - 1, &n, rig), PAM_ERR_BUFFER_TOO_SMALL);
        CHECK(is_sentinel(small, d.joints * sizeof(int32_t)), "a too-small buffer was written");
        free(small);
        double* w = (double*)test_calloc(4 * (size_t)d.vertices, sizeof(double));
        fill_sentinel(w, 4 * (size_t)d.vertices * sizeof(double));
        CHECK_STATUS(pam_rig_get_weights(NULL, w, d.vertices - 1, &n, rig), PAM_ERR_BUFFER_TOO_SMALL);
        CHECK(is_sentinel(w, 4 * (size_t)d.vertices * sizeof(double)), "a too-small buffer was written");
        free(w);
        rig_data_free(&d);
        pam_rig_destroy(rig);
    }
    /* Rooted at a pole: that tip is the root, the other poles are leaves. */
    size_t np = pole_count(m);
    uint32_t* poles = (uint32_t*)test_calloc(np + 1, sizeof(uint32_t));
    CHECK_OK(pam_mesh_get_poles(poles, np, &np, m));
    o.root_vertex = poles[0];
    free(poles);
    rig = NULL;
    if (CHECK_OK(pam_rig_create(&rig, m, &o))) {
        rig_data d = read_rig(rig);
        CHECK_EQ(leaf_count(&d), legs + 1);
        check_rig_shape(&d, m, "pole root");
        rig_data_free(&d);
        pam_rig_destroy(rig);
    }
    /* A straighter threshold keeps more joints. */
    pam_rig_options_init(&o);
    o.straight_angle_degrees = 179.9;
    rig = NULL;
    pam_rig* standard = NULL;
    if (CHECK_OK(pam_rig_create(&rig, m, &o)) && CHECK_OK(pam_rig_create(&standard, m, NULL))) {
        size_t many = 0, few = 0;
        CHECK_OK(pam_rig_get_counts(&many, NULL, rig));
        CHECK_OK(pam_rig_get_counts(&few, NULL, standard));
        CHECK(many > few, "179.9 degrees kept %zu joints, the default kept %zu", many, few);
    }
    pam_rig_destroy(rig);
    pam_rig_destroy(standard);
    pam_rig_destroy(NULL);
    pam_mesh_destroy(m);
    source_free(&s);
}

void test_rig_pose(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    pam_rig* rig = NULL;
    if (!m || !CHECK_OK(pam_rig_create(&rig, m, NULL))) {
        pam_mesh_destroy(m);
        source_free(&s);
        return;
    }
    size_t nv = 0;
    double* rest = mesh_positions(m, &nv);
    /* The rig is independent of the mesh: pose after the mesh is gone. */
    pam_mesh_destroy(m);
    rig_data d = read_rig(rig);
    double* q = (double*)test_calloc(4 * (size_t)d.joints, sizeof(double));
    for (size_t j = 0; j < d.joints; ++j) q[4 * j] = 1;
    double* posed = (double*)test_calloc(3 * nv, sizeof(double));
    CHECK_OK(pam_rig_pose(posed, nv, &pose_count, rig, q, d.joints));
    double worst = 0;
    for (size_t i = 0; i < 3 * nv; ++i) worst = fmax(worst, fabs(posed[i] - rest[i]));
    CHECK(worst <= 1e-9, "identity pose moved a vertex by %g", worst);

    /* A limb: from a leaf up to the child of the first branching joint. */
    uint32_t leaf = 0;
    while (leaf < d.joints && d.children[leaf] != 0) ++leaf;
    uint32_t limb = leaf;
    while (d.parents[limb] >= 0 && d.children[d.parents[limb]] == 1) limb = (uint32_t)d.parents[limb];
    CHECK(d.parents[limb] >= 0, "the limb reaches the root");
    /* 0.8 rad about the x axis, given unnormalised (scaled by 3). */
    q[4 * limb] = 3 * cos(0.4);
    q[4 * limb + 1] = 3 * sin(0.4);
    CHECK_OK(pam_rig_pose(posed, nv, &pose_count, rig, q, d.joints));
    /* Vertices weighted only to the limb turn rigidly about the limb joint. */
    const double* c0 = d.positions + 3 * (size_t)limb;
    const double cs = cos(0.8), sn = sin(0.8);
    size_t moved = 0, outside_moved = 0, rigid = 0, not_rigid = 0;
    for (size_t v = 0; v < nv; ++v) {
        double dv = 0;
        for (int c = 0; c < 3; ++c) dv = fmax(dv, fabs(posed[3 * v + c] - rest[3 * v + c]));
        double on_limb = 0;
        for (int k = 0; k < 4; ++k)
            if (in_subtree(&d, d.weight_joints[4 * v + k], limb)) on_limb += d.weights[4 * v + k];
        if (on_limb == 0 && dv > 1e-12) ++outside_moved;
        if (fabs(on_limb - 1) < 1e-12) {
            const double* x = rest + 3 * v;
            const double y = x[1] - c0[1], z = x[2] - c0[2];
            const double want[3] = {x[0], c0[1] + cs * y - sn * z, c0[2] + sn * y + cs * z};
            double e = 0;
            for (int c = 0; c < 3; ++c) e = fmax(e, fabs(posed[3 * v + c] - want[c]));
            ++rigid;
            not_rigid += e > 1e-9;
        }
        moved += dv > 1e-6;
    }
    CHECK(moved > 10, "bending the limb moved %zu vertices", moved);
    CHECK_EQ(outside_moved, 0);
    CHECK(rigid > 10, "only %zu vertices are weighted to the limb alone", rigid);
    CHECK_EQ(not_rigid, 0);
    /* The normalised quaternion gives the same pose. */
    double* again = (double*)test_calloc(3 * nv, sizeof(double));
    q[4 * limb] = cos(0.4);
    q[4 * limb + 1] = sin(0.4);
    CHECK_OK(pam_rig_pose(again, nv, &pose_count, rig, q, d.joints));
    worst = 0;
    for (size_t i = 0; i < 3 * nv; ++i) worst = fmax(worst, fabs(posed[i] - again[i]));
    CHECK(worst <= 1e-12, "normalisation changed the pose by %g", worst);
    free(again);
    free(q);
    free(posed);
    free(rest);
    rig_data_free(&d);
    pam_rig_destroy(rig);
    source_free(&s);
}

/* A glb's JSON chunk, NUL-terminated (NULL if the file is not glTF). */
static char* glb_json(const char* path) {
    size_t size = 0;
    char* data = read_whole_file(path, &size);
    if (!data) return NULL;
    if (size < 20 || memcmp(data, "glTF", 4) != 0) {
        free(data);
        return NULL;
    }
    uint32_t length = 0;
    memcpy(&length, data + 12, 4);
    if (20 + (size_t)length > size) {
        free(data);
        return NULL;
    }
    char* json = (char*)test_calloc(length + 1, 1);
    memcpy(json, data + 20, length);
    free(data);
    return json;
}

static int file_exists(const char* path) {
    FILE* f = fopen(path, "rb");
    if (f) fclose(f);
    return f != NULL;
}

void test_rig_gltf(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    pam_rig* rig = NULL;
    pam_mesh* capsule = capsule_mesh(4, 8);
    pam_rig* other = NULL;
    if (!m || !capsule || !CHECK_OK(pam_rig_create(&rig, m, NULL)) || !CHECK_OK(pam_rig_create(&other, capsule, NULL)))
        goto done;
    mesh_state before;
    CHECK(state_capture(&before, m), "capture");
    char path[4096];
    output_path(path, sizeof path, "creature_rig.glb");
    remove(path);
    pam_gltf_options o;
    pam_gltf_options_init(&o);
    CHECK(o.rig == NULL, "pam_gltf_options_init leaves a rig");
    o.rig = rig;
    if (CHECK_OK(pam_mesh_export_gltf(m, path, &o))) {
        char* json = glb_json(path);
        CHECK(json != NULL, "%s is not a binary glTF", path);
        if (json) {
            CHECK(strstr(json, "\"skins\"") != NULL, "no skins in %s", path);
            CHECK(strstr(json, "\"inverseBindMatrices\"") != NULL, "no inverse bind matrices");
            CHECK(strstr(json, "\"JOINTS_0\"") != NULL && strstr(json, "\"WEIGHTS_0\"") != NULL,
                  "no JOINTS_0 / WEIGHTS_0");
            free(json);
        }
    }
    /* Without a rig (and with a struct from before the rig field): no skin. */
    output_path(path, sizeof path, "creature_plain.glb");
    remove(path);
    o.rig = rig;
    o.struct_size = offsetof(pam_gltf_options, rig);
    if (CHECK_OK(pam_mesh_export_gltf(m, path, &o))) {
        char* json = glb_json(path);
        CHECK(json != NULL && strstr(json, "\"skins\"") == NULL, "a short options struct exported the rig");
        free(json);
    }
    /* A rig made for another vertex count: refused, nothing written (a
     * new file is not created, an old one is left as it was). */
    pam_gltf_options_init(&o);
    o.rig = other;
    output_path(path, sizeof path, "creature_wrong_rig.glb");
    remove(path);
    CHECK_REJECTED_UNCHANGED(pam_mesh_export_gltf(m, path, &o), PAM_ERR_INVALID_ARGUMENT, &before, m);
    CHECK(strstr(pam_last_error_message(), "vertices") != NULL && strstr(pam_last_error_message(), "rig") != NULL,
          "%s", pam_last_error_message());
    CHECK(!file_exists(path), "a refused export wrote %s", path);
    CHECK(write_text_file(path, "previous"), "cannot write %s", path);
    CHECK_REJECTED_UNCHANGED(pam_mesh_export_gltf(m, path, &o), PAM_ERR_INVALID_ARGUMENT, &before, m);
    size_t size = 0;
    char* text = read_whole_file(path, &size);
    CHECK(text != NULL && strcmp(text, "previous") == 0, "a refused export changed %s", path);
    free(text);
    state_free(&before);
done:
    pam_rig_destroy(rig);
    pam_rig_destroy(other);
    pam_mesh_destroy(capsule);
    pam_mesh_destroy(m);
    source_free(&s);
}

void test_rig_errors_change_nothing(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    pam_rig* rig = NULL;
    if (!m || !CHECK_OK(pam_rig_create(&rig, m, NULL))) goto done;
    mesh_state st;
    CHECK(state_capture(&st, m), "capture");
    static char sentinel_object;
    pam_rig* const RIG_SENTINEL = (pam_rig*)(void*)&sentinel_object;
    pam_rig* out = RIG_SENTINEL;
    pam_rig_options o;
    CHECK_STATUS(pam_rig_create(NULL, m, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_rig_create(&out, NULL, NULL), PAM_ERR_INVALID_ARGUMENT);
    pam_rig_options_init(&o);
    o.root_vertex = (uint32_t)get_counts(m).vertices;
    CHECK_REJECTED_UNCHANGED(pam_rig_create(&out, m, &o), PAM_ERR_OUT_OF_RANGE, &st, m);
    CHECK(strstr(pam_last_error_message(), "root_vertex") != NULL, "%s", pam_last_error_message());
    const double bad_angles[] = {0, -10, 180.5, NAN, INFINITY};
    for (size_t i = 0; i < sizeof bad_angles / sizeof bad_angles[0]; ++i) {
        pam_rig_options_init(&o);
        o.straight_angle_degrees = bad_angles[i];
        CHECK_REJECTED_UNCHANGED(pam_rig_create(&out, m, &o), PAM_ERR_INVALID_ARGUMENT, &st, m);
        CHECK(strstr(pam_last_error_message(), "straight_angle_degrees") != NULL, "%s", pam_last_error_message());
    }
    pam_rig_options_init(&o);
    o.struct_size = 0;
    CHECK_REJECTED_UNCHANGED(pam_rig_create(&out, m, &o), PAM_ERR_INVALID_ARGUMENT, &st, m);
    CHECK(out == RIG_SENTINEL, "a failed pam_rig_create wrote *out");
    /* 180 degrees is allowed (nothing is straighter). */
    pam_rig_options_init(&o);
    o.straight_angle_degrees = 180;
    out = NULL;
    CHECK_OK(pam_rig_create(&out, m, &o));
    pam_rig_destroy(out);
    /* An open PAM has no rig. */
    pam_mesh* open = capsule_mesh(4, 8);
    if (open) {
        const uint32_t path[3] = {cap_vertex(8, 1, 0), cap_vertex(8, 1, 1), cap_vertex(8, 1, 2)};
        CHECK_OK(pam_mesh_incise(NULL, open, path, 3));
        out = RIG_SENTINEL;
        CHECK_STATUS(pam_rig_create(&out, open, NULL), PAM_ERR_NOT_PAM);
        CHECK(out == RIG_SENTINEL, "a failed pam_rig_create wrote *out");
        pam_mesh_destroy(open);
    }
    /* Getters and pose. */
    size_t joints = 0, vertices = 0;
    CHECK_OK(pam_rig_get_counts(&joints, &vertices, rig));
    CHECK_STATUS(pam_rig_get_counts(&joints, &vertices, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_rig_get_joints(NULL, NULL, NULL, 0, &pose_count, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_rig_get_weights(NULL, NULL, 0, &pose_count, NULL), PAM_ERR_INVALID_ARGUMENT);
    double* q = (double*)test_calloc(4 * (size_t)joints + 4, sizeof(double));
    for (size_t j = 0; j <= joints; ++j) q[4 * j] = 1;
    const size_t bytes = 3 * (size_t)vertices * sizeof(double);
    double* posed = (double*)test_calloc(3 * (size_t)vertices, sizeof(double));
    fill_sentinel(posed, bytes);
    CHECK_STATUS(pam_rig_pose(posed, vertices, &pose_count, rig, q, joints - 1), PAM_ERR_INVALID_ARGUMENT);
    CHECK(strstr(pam_last_error_message(), "joint") != NULL, "%s", pam_last_error_message());
    CHECK_STATUS(pam_rig_pose(posed, vertices, &pose_count, rig, q, joints + 1), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_rig_pose(posed, vertices, &pose_count, NULL, q, joints), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_rig_pose(posed, vertices, &pose_count, rig, NULL, joints), PAM_ERR_INVALID_ARGUMENT);
    /* A NULL buffer queries the vertex count; a NULL count is refused. */
    pose_count = 0;
    CHECK_OK(pam_rig_pose(NULL, 0, &pose_count, rig, q, joints));
    CHECK_EQ(pose_count, vertices);
    CHECK_STATUS(pam_rig_pose(posed, vertices, NULL, rig, q, joints), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_rig_pose(posed, vertices - 1, &pose_count, rig, q, joints), PAM_ERR_BUFFER_TOO_SMALL);
    q[4 * (joints - 1) + 2] = NAN;
    CHECK_STATUS(pam_rig_pose(posed, vertices, &pose_count, rig, q, joints), PAM_ERR_NON_FINITE);
    CHECK(strstr(pam_last_error_message(), "rotations") != NULL, "%s", pam_last_error_message());
    q[4 * (joints - 1) + 2] = INFINITY;
    CHECK_STATUS(pam_rig_pose(posed, vertices, &pose_count, rig, q, joints), PAM_ERR_NON_FINITE);
    q[4 * (joints - 1) + 2] = 0;
    q[4 * (joints - 1)] = 0;
    CHECK_STATUS(pam_rig_pose(posed, vertices, &pose_count, rig, q, joints), PAM_ERR_INVALID_ARGUMENT);
    CHECK(strstr(pam_last_error_message(), "zero quaternion") != NULL, "%s", pam_last_error_message());
    CHECK(is_sentinel(posed, bytes), "a rejected pose wrote positions");
    /* A tiny but non-zero quaternion is a rotation like any other. */
    q[4 * (joints - 1)] = 1e-200;
    CHECK_OK(pam_rig_pose(posed, vertices, &pose_count, rig, q, joints));
    CHECK(state_matches(&st, m), "rig calls changed the mesh");
    free(q);
    free(posed);
    state_free(&st);
done:
    pam_rig_destroy(rig);
    pam_mesh_destroy(m);
    source_free(&s);
}

static void source_counts(const pam_mesh* m, size_t* nv, size_t* nt) {
    *nv = *nt = 12345;
    CHECK_OK(pam_mesh_get_source_counts(nv, nt, m));
}

void test_source_kept_and_refit(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    if (!m) {
        source_free(&s);
        return;
    }
    size_t nv = 0, nt = 0;
    source_counts(m, &nv, &nt);
    CHECK_EQ(nv, s.vertex_count);
    CHECK_EQ(nt, s.triangle_count);
    /* The kept source is the input, bit for bit. */
    double* p = (double*)test_calloc(3 * nv, sizeof(double));
    uint32_t* t = (uint32_t*)test_calloc(3 * nt, sizeof(uint32_t));
    size_t gv = 0, gt = 0;
    CHECK_OK(pam_mesh_get_source(p, nv, &gv, t, nt, &gt, m));
    CHECK(gv == nv && gt == nt, "pam_mesh_get_source counts %zu, %zu", gv, gt);
    CHECK(memcmp(p, s.positions, 3 * nv * sizeof(double)) == 0, "kept positions differ from the input");
    CHECK(memcmp(t, s.triangles, 3 * nt * sizeof(uint32_t)) == 0, "kept triangles differ from the input");
    fill_sentinel(p, 3 * nv * sizeof(double));
    CHECK_STATUS(pam_mesh_get_source(p, nv - 1, &gv, NULL, 0, &gt, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK_STATUS(pam_mesh_get_source(p, nv, &gv, t, nt - 1, &gt, m), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(p, 3 * nv * sizeof(double)), "a too-small call wrote positions");
    CHECK_OK(pam_mesh_get_source(NULL, 0, &gv, NULL, 0, &gt, m));
    CHECK(gv == nv && gt == nt, "a query of the source counts %zu, %zu", gv, gt);
    CHECK_STATUS(pam_mesh_get_source(NULL, 0, NULL, NULL, 0, &gt, m), PAM_ERR_INVALID_ARGUMENT);
    CHECK_OK(pam_mesh_get_source_counts(NULL, NULL, m));
    free(p);
    free(t);

    /* Refit without a source uses the kept one: the same as passing it. */
    pam_mesh* twin = NULL;
    CHECK_OK(pam_mesh_clone(&twin, m));
    size_t tv = 0, tt = 0;
    source_counts(twin, &tv, &tt);
    CHECK(tv == nv && tt == nt, "the clone does not share the source (%zu, %zu)", tv, tt);
    mesh_state before, after, explicit_state;
    CHECK(state_capture(&before, m), "capture");
    CHECK_OK(pam_mesh_refit(m, NULL, 0, NULL, 0, NULL));
    CHECK(state_capture(&after, m), "capture");
    CHECK(after.index_count == before.index_count &&
              memcmp(after.indices, before.indices, before.index_count * sizeof(uint32_t)) == 0 &&
              memcmp(after.edge_kinds, before.edge_kinds, before.edge_count) == 0,
          "refit to the kept source changed the connectivity");
    CHECK(memcmp(after.positions, before.positions, 3 * before.vertex_count * sizeof(double)) != 0,
          "refit to the kept source moved nothing");
    CHECK_OK(pam_mesh_refit(twin, s.positions, s.vertex_count, s.triangles, s.triangle_count, NULL));
    CHECK(state_capture(&explicit_state, twin), "capture");
    CHECK(state_equal(&after, &explicit_state), "the kept source refits differently from the same source given");
    /* Undo and redo leave the source as it is. */
    CHECK_OK(pam_journal_undo(m));
    CHECK(state_matches(&before, m), "undo of the refit");
    source_counts(m, &tv, &tt);
    CHECK(tv == nv && tt == nt, "undo changed the kept source");

    /* A rejected source keeps the old one. */
    CHECK_STATUS(pam_mesh_set_source(m, s.positions, s.vertex_count, s.triangles, s.triangle_count - 1),
                 PAM_ERR_INVALID_MESH);
    CHECK(strstr(pam_last_error_message(), "open") != NULL, "%s", pam_last_error_message());
    const double keep = s.positions[4];
    s.positions[4] = NAN;
    CHECK_STATUS(pam_mesh_set_source(m, s.positions, s.vertex_count, s.triangles, s.triangle_count),
                 PAM_ERR_NON_FINITE);
    s.positions[4] = keep;
    const uint32_t keep_index = s.triangles[5];
    s.triangles[5] = (uint32_t)s.vertex_count;
    CHECK_STATUS(pam_mesh_set_source(m, s.positions, s.vertex_count, s.triangles, s.triangle_count),
                 PAM_ERR_INVALID_ARGUMENT);
    s.triangles[5] = keep_index;
    CHECK_STATUS(pam_mesh_set_source(NULL, s.positions, s.vertex_count, s.triangles, s.triangle_count),
                 PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_mesh_set_source(m, NULL, s.vertex_count, s.triangles, s.triangle_count),
                 PAM_ERR_INVALID_ARGUMENT);
    source_counts(m, &tv, &tt);
    CHECK(tv == nv && tt == nt, "a rejected source replaced the kept one (%zu, %zu)", tv, tt);

    /* The source survives a topology edit: subdivide, then refit to it. */
    CHECK_OK(pam_mesh_subdivide_polar(m, 1));
    const size_t subdivided = get_counts(m).vertices;
    CHECK(subdivided > before.vertex_count, "subdivision added no vertices");
    CHECK_OK(pam_mesh_refit(m, NULL, 0, NULL, 0, NULL));
    CHECK_EQ(get_counts(m).vertices, subdivided);
    CHECK_OK(pam_mesh_validate(NULL, m, NULL));

    /* Clearing it: refit without a source then fails and changes nothing. */
    CHECK_OK(pam_mesh_set_source(m, NULL, 0, NULL, 0));
    source_counts(m, &tv, &tt);
    CHECK(tv == 0 && tt == 0, "the source was not cleared");
    mesh_state cleared;
    CHECK(state_capture(&cleared, m), "capture");
    CHECK_REJECTED_UNCHANGED(pam_mesh_refit(m, NULL, 0, NULL, 0, NULL), PAM_ERR_INVALID_ARGUMENT, &cleared, m);
    CHECK(strstr(pam_last_error_message(), "no source mesh kept; pass one or call pam_mesh_set_source") != NULL,
          "%s", pam_last_error_message());
    {
        size_t cv = 1, ct = 1;
        CHECK_OK(pam_mesh_get_source(NULL, 0, &cv, NULL, 0, &ct, m));
        CHECK(cv == 0 && ct == 0, "no source, but counts %zu, %zu", cv, ct);
    }
    /* The clone still has its own reference to the source. */
    source_counts(twin, &tv, &tt);
    CHECK(tv == nv && tt == nt, "clearing one mesh's source cleared its clone's");
    /* Setting it again. */
    CHECK_OK(pam_mesh_set_source(m, s.positions, s.vertex_count, s.triangles, s.triangle_count));
    source_counts(m, &tv, &tt);
    CHECK(tv == nv && tt == nt, "set_source did not keep the source");
    state_free(&cleared);
    state_free(&before);
    state_free(&after);
    state_free(&explicit_state);

    /* A fixture has no source. */
    pam_mesh* capsule = capsule_mesh(4, 8);
    if (capsule) {
        mesh_state cs;
        CHECK(state_capture(&cs, capsule), "capture");
        source_counts(capsule, &tv, &tt);
        CHECK(tv == 0 && tt == 0, "a fixture has a source");
        CHECK_REJECTED_UNCHANGED(pam_mesh_refit(capsule, NULL, 0, NULL, 0, NULL), PAM_ERR_INVALID_ARGUMENT, &cs,
                                 capsule);
        CHECK(strstr(pam_last_error_message(), "no source mesh kept") != NULL, "%s", pam_last_error_message());
        state_free(&cs);
        pam_mesh_destroy(capsule);
    }
    CHECK_STATUS(pam_mesh_get_source_counts(&tv, &tt, NULL), PAM_ERR_INVALID_ARGUMENT);
    pam_mesh_destroy(twin);
    pam_mesh_destroy(m);
    source_free(&s);
}

typedef struct quads {
    size_t vertices, faces, indices;
    double* positions;
    uint32_t* sizes;
    uint32_t* corners;
} quads;

static quads get_quads(const pam_mesh* m, uint32_t levels, int limit) {
    quads q;
    memset(&q, 0, sizeof q);
    pam_quad_options o;
    pam_quad_options_init(&o);
    o.catmull_clark_levels = levels;
    o.limit_positions = limit;
    pam_quad_mesh* h = NULL;
    if (!CHECK_OK(pam_quad_mesh_create(&h, m, &o))) return q;
    CHECK_OK(pam_quad_mesh_get_counts(&q.vertices, &q.faces, &q.indices, h));
    q.positions = (double*)test_calloc(3 * q.vertices + 1, sizeof(double));
    q.sizes = (uint32_t*)test_calloc(q.faces + 1, sizeof(uint32_t));
    q.corners = (uint32_t*)test_calloc(q.indices + 1, sizeof(uint32_t));
    size_t nv = 0, nf = 0, ni = 0;
    CHECK_OK(pam_quad_mesh_get_positions(q.positions, q.vertices, &nv, h));
    CHECK_OK(pam_quad_mesh_get_faces(q.sizes, q.faces, q.corners, q.indices, &nf, &ni, h));
    CHECK(nv == q.vertices && nf == q.faces && ni == q.indices, "quad counts disagree");
    pam_quad_mesh_destroy(h);
    return q;
}

static size_t quads_triangles(const quads* q) {
    size_t n = 0;
    for (size_t f = 0; f < q->faces; ++f) n += q->sizes[f] == 3;
    return n;
}

static void quads_free(quads* q) {
    free(q->positions);
    free(q->sizes);
    free(q->corners);
}

/* pam_quad_mesh_create + pam_quad_mesh_save. */
static pam_status export_quads(const pam_mesh* m, const char* path, const pam_quad_options* o) {
    pam_quad_mesh* h = NULL;
    pam_status st = pam_quad_mesh_create(&h, m, o);
    if (st == PAM_OK) st = pam_quad_mesh_save(h, path);
    pam_quad_mesh_destroy(h);
    return st;
}

/* Lines of a text file starting with `prefix`. */
static size_t count_lines(const char* path, const char* prefix) {
    size_t size = 0, n = 0;
    char* text = read_whole_file(path, &size);
    if (!text) return (size_t)-1;
    const size_t len = strlen(prefix);
    for (const char* line = text; line && *line; line = strchr(line, '\n'), line = line ? line + 1 : NULL)
        n += strncmp(line, prefix, len) == 0;
    free(text);
    return n;
}

void test_quad_export(void) {
    source s = creature_source();
    pam_mesh* m = convert_coarse(&s);
    if (!m) {
        source_free(&s);
        return;
    }
    mesh_state st;
    CHECK(state_capture(&st, m), "capture");
    const pam_counts c = get_counts(m);
    pam_quad_options o;
    pam_quad_options_init(&o);
    CHECK_EQ(o.struct_size, sizeof o);
    CHECK_EQ(o.catmull_clark_levels, 1);
    CHECK_EQ(o.limit_positions, 0);

    quads q0 = get_quads(m, 0, 0), q1 = get_quads(m, 1, 0), q2 = get_quads(m, 2, 0), l1 = get_quads(m, 1, 1);
    CHECK(quads_triangles(&q0) < c.triangles, "pole quadrangulation left %zu of %zu triangles",
          quads_triangles(&q0), (size_t)c.triangles);
    CHECK(q0.vertices >= c.vertices, "quadrangulation lost vertices");
    /* Original vertices keep their ids and positions. */
    CHECK(memcmp(q0.positions, st.positions, 3 * st.vertex_count * sizeof(double)) == 0,
          "quadrangulation moved an original vertex");
    CHECK_EQ(quads_triangles(&q1), 0);
    CHECK_EQ(quads_triangles(&q2), 0);
    CHECK_EQ(q1.faces, q0.indices); /* one quad per corner */
    CHECK_EQ(q2.faces, 4 * q1.faces);
    CHECK_EQ(q1.indices, 4 * q1.faces);
    /* Limit positions: same mesh, vertices moved onto the limit surface. */
    CHECK(l1.vertices == q1.vertices && l1.faces == q1.faces && l1.indices == q1.indices &&
              memcmp(l1.corners, q1.corners, q1.indices * sizeof(uint32_t)) == 0,
          "limit positions changed the connectivity");
    CHECK(memcmp(l1.positions, q1.positions, 3 * q1.vertices * sizeof(double)) != 0,
          "limit positions equal the refined positions");
    for (size_t i = 0; i < q1.indices; ++i)
        if (q1.corners[i] >= q1.vertices) {
            CHECK(0, "index %u of %zu vertices", q1.corners[i], q1.vertices);
            break;
        }
    CHECK(state_matches(&st, m), "pam_quad_mesh_create changed the mesh");

    /* Files: the faces the arrays have. */
    char path[4096];
    output_path(path, sizeof path, "creature_quads.obj");
    remove(path);
    if (CHECK_OK(export_quads(m, path, NULL))) {
        CHECK_EQ(count_lines(path, "f "), q1.faces);
        CHECK_EQ(count_lines(path, "v "), q1.vertices);
    }
    output_path(path, sizeof path, "creature_quads_l0.obj");
    if (CHECK_OK(export_quads(m, path, &(pam_quad_options){sizeof(pam_quad_options), 0, 0}))) {
        CHECK_EQ(count_lines(path, "f "), q0.faces);
    }
    output_path(path, sizeof path, "creature_quads.off");
    o.catmull_clark_levels = 2;
    if (CHECK_OK(export_quads(m, path, &o))) {
        char header[128];
        snprintf(header, sizeof header, "%zu %zu %zu", q2.vertices, q2.faces, q2.indices / 2);
        CHECK_EQ(count_lines(path, header), 1);
        CHECK_EQ(count_lines(path, "4 "), q2.faces);
    }
    output_path(path, sizeof path, "creature_quads.ply");
    o.catmull_clark_levels = 1;
    if (CHECK_OK(export_quads(m, path, &o))) {
        char header[128];
        snprintf(header, sizeof header, "element face %zu", q1.faces);
        CHECK_EQ(count_lines(path, header), 1);
    }

    /* Rejected calls. */
    size_t nv, nf, ni;
    pam_quad_mesh* none = NULL;
    pam_quad_options_init(&o);
    o.catmull_clark_levels = 5;
    CHECK_STATUS(pam_quad_mesh_create(&none, m, &o), PAM_ERR_INVALID_ARGUMENT);
    CHECK(strstr(pam_last_error_message(), "catmull_clark_levels") != NULL, "%s", pam_last_error_message());
    o.catmull_clark_levels = 0;
    o.limit_positions = 1;
    CHECK_STATUS(pam_quad_mesh_create(&none, m, &o), PAM_ERR_INVALID_ARGUMENT);
    CHECK(strstr(pam_last_error_message(), "limit_positions") != NULL, "%s", pam_last_error_message());
    pam_quad_options_init(&o);
    o.struct_size = 0;
    CHECK_STATUS(pam_quad_mesh_create(&none, m, &o), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_quad_mesh_create(NULL, m, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_quad_mesh_create(&none, NULL, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK(none == NULL, "a refused pam_quad_mesh_create wrote *out");
    CHECK_STATUS(pam_quad_mesh_get_counts(&nv, &nf, &ni, NULL), PAM_ERR_INVALID_ARGUMENT);
    pam_quad_mesh* h = NULL;
    if (CHECK_OK(pam_quad_mesh_create(&h, m, NULL))) {
        uint32_t* small = (uint32_t*)test_calloc(q1.faces, sizeof(uint32_t));
        fill_sentinel(small, q1.faces * sizeof(uint32_t));
        CHECK_STATUS(pam_quad_mesh_get_faces(small, q1.faces - 1, NULL, 0, &nf, &ni, h), PAM_ERR_BUFFER_TOO_SMALL);
        CHECK(is_sentinel(small, q1.faces * sizeof(uint32_t)), "a too-small buffer was written");
        CHECK_EQ(nf, q1.faces);
        CHECK_STATUS(pam_quad_mesh_get_faces(NULL, 0, NULL, 0, NULL, &ni, h), PAM_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(pam_quad_mesh_get_positions(NULL, 0, NULL, h), PAM_ERR_INVALID_ARGUMENT);
        CHECK_STATUS(pam_quad_mesh_save(h, NULL), PAM_ERR_INVALID_ARGUMENT);
        free(small);
    }
    pam_quad_mesh_destroy(h);
    pam_quad_mesh_destroy(NULL);
    output_path(path, sizeof path, "creature_quads.stl");
    remove(path);
    CHECK_STATUS(export_quads(m, path, NULL), PAM_ERR_IO);
    CHECK(!file_exists(path), "a refused export wrote %s", path);
    CHECK_STATUS(export_quads(m, NULL, NULL), PAM_ERR_INVALID_ARGUMENT);
    output_path(path, sizeof path, "creature_quads_bad.obj");
    remove(path);
    CHECK_STATUS(export_quads(m, path, &(pam_quad_options){sizeof(pam_quad_options), 9, 0}),
                 PAM_ERR_INVALID_ARGUMENT);
    CHECK(!file_exists(path), "a refused export wrote %s", path);
    /* An open PAM is refused. */
    pam_mesh* open = capsule_mesh(4, 8);
    if (open) {
        const uint32_t cut[3] = {cap_vertex(8, 1, 0), cap_vertex(8, 1, 1), cap_vertex(8, 1, 2)};
        CHECK_OK(pam_mesh_incise(NULL, open, cut, 3));
        CHECK_STATUS(pam_quad_mesh_create(&none, open, NULL), PAM_ERR_NOT_PAM);
        pam_mesh_destroy(open);
    }
    CHECK(state_matches(&st, m), "quad export changed the mesh");
    quads_free(&q0);
    quads_free(&q1);
    quads_free(&q2);
    quads_free(&l1);
    state_free(&st);
    pam_mesh_destroy(m);
    source_free(&s);
}
