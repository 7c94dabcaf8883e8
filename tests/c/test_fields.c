/*
 * tests/c — the scalar fields of §4 through the C ABI: pam_field_compute_harmonic
 * and pam_field_compute_coordinate, on the octahedron (a closed triangle mesh whose
 * symmetry fixes the harmonic field between its poles) and their errors.
 */
#include "check.h"

#include <math.h>
#include <string.h>

void test_field_harmonic_octahedron(void) {
    poly p = poly_octahedron(1.0);
    double f[6];
    size_t n = 0;
    /* Query, then fill. */
    CHECK_OK(pam_field_compute_harmonic(NULL, 0, &n, p.positions, 6, p.indices, 8, NULL, NULL, 0));
    CHECK_EQ(n, 6);
    const uint32_t cv[2] = {4, 5}; /* +z and -z */
    const double cx[2] = {1.0, -1.0};
    if (CHECK_OK(pam_field_compute_harmonic(f, 6, &n, p.positions, 6, p.indices, 8, cv, cx, 2))) {
        CHECK(f[4] == 1.0 && f[5] == -1.0, "constraints kept: %g %g", f[4], f[5]);
        for (int v = 0; v < 4; ++v) CHECK_NEAR(f[v], 0.0, 1e-12); /* the equator, by symmetry */
    }
    /* A loop constraint: every equator vertex at 0.25 (with both poles). */
    const uint32_t lv[6] = {4, 5, 0, 1, 2, 3};
    const double lx[6] = {1.0, -1.0, 0.25, 0.25, 0.25, 0.25};
    if (CHECK_OK(pam_field_compute_harmonic(f, 6, &n, p.positions, 6, p.indices, 8, lv, lx, 6)))
        for (int v = 0; v < 4; ++v) CHECK(f[v] == 0.25, "equator %d = %g", v, f[v]);
    poly_free(&p);
}

void test_field_harmonic_errors(void) {
    poly p = poly_octahedron(1.0);
    double f[6];
    size_t n = 0;
    const uint32_t cv[2] = {4, 5};
    const double cx[2] = {1.0, -1.0};
    fill_sentinel(f, sizeof f);
    CHECK_STATUS(pam_field_compute_harmonic(f, 5, &n, p.positions, 6, p.indices, 8, cv, cx, 2), PAM_ERR_BUFFER_TOO_SMALL);
    CHECK(is_sentinel(f, sizeof f), "a short buffer was written");
    CHECK_EQ(n, 6);
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, NULL, p.positions, 6, p.indices, 8, cv, cx, 2), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, NULL, 6, p.indices, 8, cv, cx, 2), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, p.positions, 6, NULL, 8, cv, cx, 2), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, p.positions, 6, p.indices, 8, NULL, cx, 2), PAM_ERR_INVALID_ARGUMENT);
    /* No constraints, one value only, a vertex given two values, a bad id. */
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, p.positions, 6, p.indices, 8, NULL, NULL, 0), PAM_ERR_INVALID_ARGUMENT);
    const double same[2] = {1.0, 1.0};
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, p.positions, 6, p.indices, 8, cv, same, 2), PAM_ERR_INVALID_ARGUMENT);
    CHECK(strstr(pam_last_error_message(), "same value") != NULL, "%s", pam_last_error_message());
    const uint32_t twice[2] = {4, 4};
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, p.positions, 6, p.indices, 8, twice, cx, 2), PAM_ERR_INVALID_ARGUMENT);
    const uint32_t bad[2] = {4, 60};
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, p.positions, 6, p.indices, 8, bad, cx, 2), PAM_ERR_INVALID_ARGUMENT);
    /* A triangle using a vertex that does not exist. */
    poly q = poly_copy(&p);
    q.indices[0] = 99;
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, q.positions, 6, q.indices, 8, cv, cx, 2), PAM_ERR_INVALID_ARGUMENT);
    /* Non-finite input. */
    const double nan_value[2] = {1.0, NAN};
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, p.positions, 6, p.indices, 8, cv, nan_value, 2), PAM_ERR_NON_FINITE);
    poly r = poly_copy(&p);
    r.positions[4] = INFINITY;
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, r.positions, 6, r.indices, 8, cv, cx, 2), PAM_ERR_NON_FINITE);
    /* A zero-length edge: vertex 0 moved onto vertex 2. */
    poly z = poly_copy(&p);
    z.positions[0] = z.positions[6];
    z.positions[1] = z.positions[7];
    z.positions[2] = z.positions[8];
    CHECK_STATUS(pam_field_compute_harmonic(f, 6, &n, z.positions, 6, z.indices, 8, cv, cx, 2), PAM_ERR_INVALID_ARGUMENT);
    poly_free(&q);
    poly_free(&r);
    poly_free(&z);
    poly_free(&p);
}

void test_field_coordinate(void) {
    poly p = poly_octahedron(2.0);
    double f[6];
    size_t n = 0;
    const double axis[3] = {0, 0, 5};
    CHECK_OK(pam_field_compute_coordinate(NULL, 0, &n, p.positions, 6, axis));
    CHECK_EQ(n, 6);
    if (CHECK_OK(pam_field_compute_coordinate(f, 6, &n, p.positions, 6, axis))) {
        CHECK_NEAR(f[4], 2.0, 1e-15);
        CHECK_NEAR(f[5], -2.0, 1e-15);
        CHECK_NEAR(f[0], 0.0, 1e-15);
    }
    const double zero[3] = {0, 0, 0}, nan_axis[3] = {0, NAN, 1};
    CHECK_STATUS(pam_field_compute_coordinate(f, 6, &n, p.positions, 6, zero), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_field_compute_coordinate(f, 6, &n, p.positions, 6, nan_axis), PAM_ERR_NON_FINITE);
    CHECK_STATUS(pam_field_compute_coordinate(f, 6, &n, p.positions, 6, NULL), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_field_compute_coordinate(f, 6, NULL, p.positions, 6, axis), PAM_ERR_INVALID_ARGUMENT);
    CHECK_STATUS(pam_field_compute_coordinate(f, 2, &n, p.positions, 6, axis), PAM_ERR_BUFFER_TOO_SMALL);
    poly_free(&p);
}
