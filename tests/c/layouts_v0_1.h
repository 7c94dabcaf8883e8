/*
 * tests/c — FROZEN copies of the pamesh 0.1 struct layouts, as a client
 * compiled against the 0.1 header sees them. Never edit these when pam.h
 * grows: they are what an old binary passes, and the library must keep
 * accepting them (pam.h "Conventions": struct_size versioning).
 */
#ifndef PAMESH_TESTS_C_LAYOUTS_V0_1_H
#define PAMESH_TESTS_C_LAYOUTS_V0_1_H

#include <stddef.h>
#include <stdint.h>

typedef struct pam_label_options_v0_1 {
    size_t struct_size;
    int64_t seed_vertex_a;
    int64_t seed_vertex_b;
    int seed_kind;
} pam_label_options_v0_1;

typedef struct pam_capsule_options_v0_1 {
    size_t struct_size;
    uint32_t rib_loops;
    uint32_t spines;
    double radius;
    double length;
} pam_capsule_options_v0_1;

typedef struct pam_torus_options_v0_1 {
    size_t struct_size;
    uint32_t major_segments;
    uint32_t minor_segments;
    double major_radius;
    double minor_radius;
    int ribs_around_tube;
} pam_torus_options_v0_1;

typedef struct pam_junction_options_v0_1 {
    size_t struct_size;
    uint32_t arc_vertices;
    uint32_t loops_per_branch;
    double branch_length;
    double radius;
} pam_junction_options_v0_1;

typedef struct pam_validate_options_v0_1 {
    size_t struct_size;
    int check_positions;
    int allow_rib_boundaries;
} pam_validate_options_v0_1;

typedef struct pam_gltf_options_v0_1 {
    size_t struct_size;
    int region_colors;
    int binary;
    const void* rig;
} pam_gltf_options_v0_1;

typedef struct pam_convert_options_v0_1 {
    size_t struct_size;
    uint32_t slices;
    double target_edge;
    uint32_t zero_level_samples;
    int adaptive_sampling;
    int surface_spacing;
    double fit_tolerance;
    uint32_t fit_rounds;
    int report_distance;
    int field;
    const uint32_t* constraint_vertices;
    const double* constraint_values;
    size_t constraint_count;
    double axis[3];
    const double* field_values;
    double persistence;
    int (*progress)(int stage, double fraction, void* user);
    void* progress_user;
    size_t field_value_count;
} pam_convert_options_v0_1;

typedef struct pam_simplify_options_v0_1 {
    size_t struct_size;
    uint32_t target_faces;
    uint32_t max_removals;
    int regions;
    int coregions;
} pam_simplify_options_v0_1;

typedef struct pam_refit_options_v0_1 {
    size_t struct_size;
    uint32_t iterations;
    double step;
    int keep_poles;
    uint32_t fit_rounds;
} pam_refit_options_v0_1;

typedef struct pam_rig_options_v0_1 {
    size_t struct_size;
    uint32_t root_vertex;
    double straight_angle_degrees;
    uint32_t branch_collapses;
} pam_rig_options_v0_1;

typedef struct pam_quad_options_v0_1 {
    size_t struct_size;
    uint32_t catmull_clark_levels;
    int limit_positions;
} pam_quad_options_v0_1;

typedef struct pam_counts_v0_1 {
    size_t struct_size;
    size_t vertices, edges, faces;
    size_t triangles, quads;
    size_t rib_edges, spine_edges;
    size_t poles;
    size_t regions, polar_regions, annular_regions;
    size_t coregions;
    size_t rib_loops;
    size_t skeleton_nodes, skeleton_arcs;
} pam_counts_v0_1;

typedef struct pam_journal_info_v0_1 {
    size_t struct_size;
    size_t undo_steps, redo_steps, bytes, budget_bytes, group_depth;
} pam_journal_info_v0_1;

#endif /* PAMESH_TESTS_C_LAYOUTS_V0_1_H */
