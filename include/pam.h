/*
 * pam.h — the C ABI of pamesh, a library for Polar-Annular Meshes (PAMs).
 *
 * A PAM is a closed manifold mesh of triangles and quads in which every quad
 * belongs to one ring of quads (an annular region) and every triangle to one
 * fan of triangles around a pole (a polar region); its rib loops embed a line
 * skeleton in the connectivity (Bærentzen, Abdrashitov, Singh, §3).
 *
 * Conventions (this header is the whole public API):
 *  - Handles are opaque, created by pam_*_create* and freed by pam_*_destroy
 *    (destroying NULL is a no-op). One handle is used by one thread at a time;
 *    distinct handles are independent.
 *  - Every fallible call returns a pam_status: PAM_OK (0) or a negative error
 *    code whose numeric value never changes between releases. After an error,
 *    pam_last_error_message() returns a thread-local, human-readable reason.
 *  - Out-parameters come first. Arrays are caller-allocated: pass a buffer and
 *    its capacity; the call stores the required count in *out_count (which
 *    must not be NULL; capacities count elements, e.g. vertices for
 *    positions, not doubles). Passing a
 *    NULL buffer (with capacity 0) only queries the count and returns PAM_OK;
 *    a non-NULL buffer that is too small returns PAM_ERR_BUFFER_TOO_SMALL and
 *    writes nothing.
 *  - Positions are double[3*n] (x0,y0,z0,x1,...). Faces cross as one size per
 *    face plus the flat list of vertex indices, counter-clockwise seen from
 *    outside.
 *  - Element ids are dense indices 0..n-1 of the current mesh. Calls that may
 *    renumber say so.
 *  - Mutating calls are transactions: they succeed completely, or fail and
 *    leave the mesh (positions, connectivity, labels, ids, journal) exactly
 *    as it was. Each successful mutating call appends one undo journal step.
 *  - Structs are versioned by their first field, struct_size, and grow only
 *    by appending fields. One rule for every options (input) struct:
 *    initialise it with the matching pam_*_options_init(), which sets
 *    struct_size = sizeof and the library's defaults; the library starts
 *    from its own defaults and reads min(struct_size, its sizeof) bytes of
 *    yours, so a client built against an older pam.h keeps working (fields
 *    it does not know take their defaults) and one built against a newer
 *    pam.h works too (fields this library does not know are ignored). NULL
 *    options mean all defaults. A struct_size below the struct's size in
 *    pamesh 0.1 is PAM_ERR_INVALID_ARGUMENT, naming the struct. Output
 *    structs (pam_counts, pam_journal_info, pam_convert_report,
 *    pam_violation) follow the same rule: set struct_size = sizeof first
 *    (0 is refused); the library writes min(struct_size, its sizeof) bytes
 *    and stores that count in struct_size.
 *  - Defaults are defined once, in the library; the values the comments
 *    below give are what pam_*_options_init() reports at run time.
 */
#ifndef PAMESH_PAM_H
#define PAMESH_PAM_H

#include <stddef.h>
#include <stdint.h>

/* PAM_API marks the functions libpamesh exports. A shared libpamesh exports
 * them (default visibility; dllexport while building it and dllimport for its
 * users on Windows). For a static libpamesh.a, define PAM_STATIC (the CMake
 * target pamesh::pamesh and the static pamesh.pc do it for you): PAM_API is
 * then empty, so nothing is imported from a DLL and a shared library that
 * embeds the archive does not re-export the pam_* functions. Empty for SWIG. */
#if defined(SWIG) || defined(PAM_STATIC)
#define PAM_API
#elif defined(_WIN32)
#if defined(PAMESH_BUILDING)
#define PAM_API __declspec(dllexport)
#else
#define PAM_API __declspec(dllimport)
#endif
#else
#define PAM_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------ */
/* Version                                                            */
/* ------------------------------------------------------------------ */

#define PAM_VERSION_MAJOR 0
#define PAM_VERSION_MINOR 1
#define PAM_VERSION_PATCH 0
/* PAM_VERSION_MAJOR * 10000 + PAM_VERSION_MINOR * 100 + PAM_VERSION_PATCH */
#define PAM_VERSION_NUMBER 100

/* The version of the library loaded at run time, e.g. "0.1.0". Never NULL;
 * the string is static. Compare with PAM_VERSION_* to detect a mismatch
 * between header and library. Cost O(1); cannot fail. */
PAM_API const char* pam_version(void);

/* The run-time version as PAM_VERSION_NUMBER encodes it. */
PAM_API int pam_version_number(void);

/* ------------------------------------------------------------------ */
/* Status codes and errors                                            */
/* ------------------------------------------------------------------ */

/* Stable numbers: new codes are appended, none is ever renumbered. The names
 * avoid Linux-PAM's macros (PAM_SUCCESS, PAM_*_ERR, PAM_ERROR_MSG, ...) so
 * both headers can be included in one translation unit. */
typedef enum pam_status {
    PAM_OK = 0,
    PAM_ERR_INVALID_ARGUMENT = -1,    /* NULL handle or pointer, bad enum, bad option */
    PAM_ERR_OUT_OF_RANGE = -2,        /* an element id or index that does not exist */
    PAM_ERR_BUFFER_TOO_SMALL = -3,    /* capacity below *out_count; nothing written */
    PAM_ERR_INVALID_MESH = -4,        /* not a closed manifold tri/quad mesh */
    PAM_ERR_NOT_PAM = -5,             /* violates Definition 1 (see pam_violation) */
    PAM_ERR_AMBIGUOUS_LABELLING = -6, /* more than one rib/spine labelling: give a seed */
    PAM_ERR_NON_FINITE = -7,          /* NaN or infinite coordinate */
    PAM_ERR_IO = -8,                  /* file missing, unreadable, unwritable, bad format */
    PAM_ERR_NOTHING_TO_UNDO = -9,
    PAM_ERR_NOTHING_TO_REDO = -10,
    PAM_ERR_GROUP_STATE = -11,        /* end_group without begin_group; undo inside a group */
    PAM_ERR_CANCELLED = -12,          /* a progress callback asked to stop; nothing changed */
    PAM_ERR_OUT_OF_MEMORY = -13,
    PAM_ERR_CONVERSION_FAILED = -14,  /* the field cannot be sliced into a PAM (see message) */
    PAM_ERR_INTERNAL = -99            /* a bug in pamesh: please report it */
} pam_status;

/* The reason for the last failed call on this thread, naming the offending
 * argument or element. Never NULL ("" when no call failed yet). Valid until
 * the next pamesh call on this thread. Successful calls do not clear it. */
PAM_API const char* pam_last_error_message(void);

/* The constant name of a status code, e.g. "PAM_ERR_NOT_PAM". Never NULL. */
PAM_API const char* pam_status_name(pam_status status);

/* ------------------------------------------------------------------ */
/* Core types                                                         */
/* ------------------------------------------------------------------ */

/* A PAM with its derived structure and its undo journal. */
typedef struct pam_mesh pam_mesh;

/* An animation skeleton with skin weights made from a PAM (§5); see
 * pam_rig_create. Added in 0.1. */
typedef struct pam_rig pam_rig;

/* §3: rib edges bound regions; spine edges run in the generator direction. */
typedef enum pam_edge_kind { PAM_EDGE_RIB = 0, PAM_EDGE_SPINE = 1 } pam_edge_kind;

/* A region is a maximal set of faces connected across spine edges. */
typedef enum pam_region_kind { PAM_REGION_POLAR = 0, PAM_REGION_ANNULAR = 1 } pam_region_kind;

/* Skeleton node kinds: a pole, a simple rib loop, or a complex rib loop where
 * three or more regions meet (a junction, Figure 4d). */
typedef enum pam_node_kind {
    PAM_NODE_POLE = 0,
    PAM_NODE_LOOP = 1,
    PAM_NODE_JUNCTION = 2
} pam_node_kind;

/* The rules of Definition 1 and their §3 consequences, as validate reports
 * them. Stable numbers. */
typedef enum pam_rule {
    PAM_RULE_NONE = 0,
    PAM_RULE_FACE_DEGREE = 1,           /* a face that is neither triangle nor quad */
    PAM_RULE_DEGENERATE_FACE = 2,       /* a face repeating a vertex or with a bad index */
    PAM_RULE_OPEN_BOUNDARY = 3,         /* an edge with one face: not closed (also t-junctions) */
    PAM_RULE_NON_MANIFOLD_EDGE = 4,     /* an edge with more than two faces, or flipped faces */
    PAM_RULE_NON_MANIFOLD_VERTEX = 5,   /* (iii) the faces at a vertex do not form a disc */
    PAM_RULE_QUAD_NOT_IN_RING = 6,      /* (i) a quad that is not in a ring of quads */
    PAM_RULE_TRIANGLE_NOT_IN_FAN = 7,   /* (ii) a triangle that is not in a fan around a pole */
    PAM_RULE_QUAD_TRIANGLE_SPINE = 8,   /* §3: the edge shared by a quad and a triangle must be a rib */
    PAM_RULE_RIB_AT_POLE = 9,           /* §3: only spine edges touch a pole */
    PAM_RULE_NOT_ALTERNATING = 10,      /* §3: edges at a non-pole vertex alternate rib/spine */
    PAM_RULE_NON_FINITE_POSITION = 11,  /* a NaN or infinite coordinate */
    PAM_RULE_ISOLATED_VERTEX = 12,      /* a vertex used by no face */
    PAM_RULE_EMPTY = 13,                /* no faces at all */
    PAM_RULE_UNLABELLED_EDGE = 14       /* an edge without a rib/spine label */
} pam_rule;

/* Which kind of element pam_violation.ids name. */
typedef enum pam_element {
    PAM_ELEMENT_NONE = 0,
    PAM_ELEMENT_VERTEX = 1,
    PAM_ELEMENT_EDGE = 2,
    PAM_ELEMENT_FACE = 3
} pam_element;

/* The first violation validate found. ids[1] is -1 when one id suffices.
 * For meshes built from arrays, ids are input vertex/face indices. */
typedef struct pam_violation {
    size_t struct_size;
    pam_rule rule;
    pam_element element;
    int64_t ids[2];
    char message[256]; /* NUL-terminated, English */
} pam_violation;

/* Initialise a violation record before passing it to a call. */
PAM_API void pam_violation_init(pam_violation* violation);

/* The constant name of a rule, e.g. "PAM_RULE_QUAD_NOT_IN_RING". Never NULL. */
PAM_API const char* pam_rule_name(pam_rule rule);

/* ------------------------------------------------------------------ */
/* Creating meshes                                                    */
/* ------------------------------------------------------------------ */

/* How rib/spine labels are found (§3). Triangles disambiguate a PAM that has
 * both polar and annular regions; pure-quad meshes (a torus, Figure 4a) and
 * pure-triangle bipyramids (the octahedron, Figure 4c) need a seed edge. */
typedef struct pam_label_options {
    size_t struct_size;
    /* The seed edge by its two end vertices, or -1, -1 for no seed. */
    int64_t seed_vertex_a;
    int64_t seed_vertex_b;
    pam_edge_kind seed_kind;
} pam_label_options;

PAM_API void pam_label_options_init(pam_label_options* options);

/* Build a PAM from polygon arrays and label it.
 * positions: double[3*vertex_count]; face_sizes: face_count entries (3 or 4);
 * face_indices: index_count = sum(face_sizes) vertex indices.
 * options may be NULL (no seed).
 * On PAM_ERR_INVALID_MESH or PAM_ERR_NOT_PAM, *violation (if not NULL) names
 * the first broken rule; PAM_ERR_AMBIGUOUS_LABELLING asks for a seed.
 * *out is set only on success. Cost O(n log n) in the number of corners. */
PAM_API pam_status pam_mesh_create_from_polygons(pam_mesh** out,
                                                 pam_violation* violation,
                                                 const double* positions,
                                                 size_t vertex_count,
                                                 const uint32_t* face_sizes,
                                                 size_t face_count,
                                                 const uint32_t* face_indices,
                                                 size_t index_count,
                                                 const pam_label_options* options);

/* Load OBJ, PLY or OFF (chosen by extension) and label it (options may be NULL).
 * Errors: PAM_ERR_IO for a missing or unreadable file, otherwise as
 * pam_mesh_create_from_polygons. */
PAM_API pam_status pam_mesh_create_from_file(pam_mesh** out,
                                             pam_violation* violation,
                                             const char* path,
                                             const pam_label_options* options);

/* A deep copy of positions, connectivity and labels; the copy's journal is
 * empty. The copy shares the kept source mesh (pam_mesh_set_source). */
PAM_API pam_status pam_mesh_clone(pam_mesh** out, const pam_mesh* mesh);

/* An empty mesh (no vertices), the canvas of pam_sculpt_create_shape. */
PAM_API pam_status pam_mesh_create_empty(pam_mesh** out);

/* Free a mesh and its journal. NULL is a no-op. */
PAM_API void pam_mesh_destroy(pam_mesh* mesh);

/* The fixtures below take NULL options for the defaults; out-of-range
 * parameters return PAM_ERR_INVALID_ARGUMENT. */

/* The capsule of Figure 4b: `rib_loops` rib loops of `spines` vertices each
 * along the z axis, capped by two polar fans. */
typedef struct pam_capsule_options {
    size_t struct_size;
    uint32_t rib_loops; /* >= 1, default 4 */
    uint32_t spines;    /* vertices per rib loop, >= 3, default 8 */
    double radius;      /* > 0, default 1 */
    double length;      /* > 0, distance between the poles, default 4 */
} pam_capsule_options;
PAM_API void pam_capsule_options_init(pam_capsule_options* options);
/* Faces: 2*spines triangles + (rib_loops-1)*spines quads. Cost O(faces). */
PAM_API pam_status pam_mesh_create_capsule(pam_mesh** out, const pam_capsule_options* options);

/* A quad torus (Figure 4a) around the z axis. The torus is labelled from a
 * seed: with ribs_around_tube = 1 the rib loops are the small circles around
 * the tube (the skeleton is a cycle of major_segments nodes), with 0 the rib
 * loops run around the z axis (a cycle of minor_segments nodes). */
typedef struct pam_torus_options {
    size_t struct_size;
    uint32_t major_segments; /* >= 3, default 16 */
    uint32_t minor_segments; /* >= 3, default 8 */
    double major_radius;     /* default 2 */
    double minor_radius;     /* 0 < minor < major, default 0.5 */
    int ribs_around_tube;    /* default 1 */
} pam_torus_options;
PAM_API void pam_torus_options_init(pam_torus_options* options);
PAM_API pam_status pam_mesh_create_torus(pam_mesh** out, const pam_torus_options* options);

/* The octahedron of Figure 4c with half-diagonal `size`, poles on axis
 * `pole_axis` (0 = x, 1 = y, 2 = z). */
PAM_API pam_status pam_mesh_create_octahedron(pam_mesh** out, double size, int pole_axis);

/* Three branches meeting at a junction (Figure 4d). The junction's rib edges
 * form a complex loop (a theta graph); each branch has `loops_per_branch`
 * rib loops of 2*(arc_vertices+1) vertices and a polar cap. The skeleton has
 * one junction node of degree 3 and three pole leaves. */
typedef struct pam_junction_options {
    size_t struct_size;
    uint32_t arc_vertices;     /* >= 1, default 3 */
    uint32_t loops_per_branch; /* >= 1, default 3 */
    double branch_length;      /* > 0, default 3 */
    double radius;             /* > 0, default 0.6 */
} pam_junction_options;
PAM_API void pam_junction_options_init(pam_junction_options* options);
PAM_API pam_status pam_mesh_create_junction(pam_mesh** out, const pam_junction_options* options);

/* A PAM feature to attach (§3.1, Figure 5c): an open capsule, its base rib
 * loop of `spines` edges (vertices 0..spines-1) left open, `rib_loops` loops
 * in all and a polar cap; base centred at the origin in z = 0, along +z.
 * spines >= 3, rib_loops >= 1, radius and length > 0. */
PAM_API pam_status pam_mesh_create_branch(pam_mesh** out, uint32_t rib_loops, uint32_t spines,
                                          double radius, double length);

/* ------------------------------------------------------------------ */
/* Reading meshes                                                     */
/* ------------------------------------------------------------------ */

typedef struct pam_counts {
    size_t struct_size;
    size_t vertices, edges, faces;
    size_t triangles, quads;
    size_t rib_edges, spine_edges;
    size_t poles;
    size_t regions, polar_regions, annular_regions;
    size_t coregions;
    size_t rib_loops;
    size_t skeleton_nodes, skeleton_arcs;
} pam_counts;

/* Fill *out (set out->struct_size = sizeof(pam_counts) first; see the
 * struct rule above). Cost O(1) when the
 * derived structure is cached, O(n) after a topology change. */
PAM_API pam_status pam_mesh_get_counts(pam_counts* out, const pam_mesh* mesh);

/* Vertex positions, double[3*n]; capacity and *out_count count vertices
 * (3 doubles each), not doubles. */
PAM_API pam_status pam_mesh_get_positions(double* out_positions, size_t capacity,
                                          size_t* out_count, const pam_mesh* mesh);

/* Faces as sizes (face_capacity entries) and flat indices (index_capacity
 * entries). Either buffer may be NULL to query; *out_face_count and
 * *out_index_count receive the totals. */
PAM_API pam_status pam_mesh_get_faces(uint32_t* out_sizes, size_t face_capacity,
                                      uint32_t* out_indices, size_t index_capacity,
                                      size_t* out_face_count, size_t* out_index_count,
                                      const pam_mesh* mesh);

/* Edges as vertex pairs (uint32_t[2*n]) with their kinds (uint8_t[n],
 * pam_edge_kind values); either buffer may be NULL. */
PAM_API pam_status pam_mesh_get_edges(uint32_t* out_vertices, uint8_t* out_kinds,
                                      size_t capacity, size_t* out_count,
                                      const pam_mesh* mesh);

/* The kind of one edge. PAM_ERR_OUT_OF_RANGE for a bad id. */
PAM_API pam_status pam_mesh_get_edge_kind(pam_edge_kind* out, const pam_mesh* mesh,
                                          uint32_t edge);

/* The edge joining two vertices; PAM_ERR_OUT_OF_RANGE if either id is bad or
 * they are not adjacent. Cost O(valence). */
PAM_API pam_status pam_mesh_find_edge(uint32_t* out_edge, const pam_mesh* mesh,
                                      uint32_t vertex_a, uint32_t vertex_b);

/* Pole vertex ids, ascending. */
PAM_API pam_status pam_mesh_get_poles(uint32_t* out_poles, size_t capacity,
                                      size_t* out_count, const pam_mesh* mesh);

/* The region id of every face (uint32_t[faces]). */
PAM_API pam_status pam_mesh_get_face_regions(uint32_t* out_regions, size_t capacity,
                                             size_t* out_count, const pam_mesh* mesh);

/* The kind of every region (uint8_t[regions], pam_region_kind values). */
PAM_API pam_status pam_mesh_get_region_kinds(uint8_t* out_kinds, size_t capacity,
                                             size_t* out_count, const pam_mesh* mesh);

/* The co-region id of every face (faces connected across rib edges). */
PAM_API pam_status pam_mesh_get_face_coregions(uint32_t* out_coregions, size_t capacity,
                                               size_t* out_count, const pam_mesh* mesh);

/* The rib loop of every edge (int32_t[edges]; -1 for spine edges). A rib loop
 * is a connected set of rib edges, possibly complex at a junction. */
PAM_API pam_status pam_mesh_get_edge_rib_loops(int32_t* out_loops, size_t capacity,
                                               size_t* out_count, const pam_mesh* mesh);

/* ------------------------------------------------------------------ */
/* Validation                                                         */
/* ------------------------------------------------------------------ */

typedef struct pam_validate_options {
    size_t struct_size;
    int check_positions; /* also reject NaN/infinite coordinates; default 1 */
    /* Accept an open PAM (after pam_mesh_incise): boundary loops made of rib
     * edges, and nothing else that is open. Default 0. Added in 0.1. */
    int allow_rib_boundaries;
} pam_validate_options;
PAM_API void pam_validate_options_init(pam_validate_options* options);

/* Check every rule of Definition 1 and its §3 consequences. Returns PAM_OK
 * for a valid PAM, PAM_ERR_NOT_PAM with *violation filled (if not NULL) for
 * the first violation found. options may be NULL. Cost O(n). */
PAM_API pam_status pam_mesh_validate(pam_violation* violation, const pam_mesh* mesh,
                                     const pam_validate_options* options);

/* ------------------------------------------------------------------ */
/* The line skeleton (§3)                                             */
/* ------------------------------------------------------------------ */

/* Skeleton nodes; capacity and *out_count count nodes (positions take 3
 * doubles per node). Nodes: rib loops first (node i is rib loop i; loops are numbered in order
 * of their smallest vertex id), then poles in ascending
 * vertex order. Positions are barycentres of the node's vertices
 * (double[3*n]); kinds are pam_node_kind values (uint8_t[n]). Either buffer
 * may be NULL. */
PAM_API pam_status pam_skeleton_get_nodes(double* out_positions, uint8_t* out_kinds,
                                          size_t capacity, size_t* out_count,
                                          const pam_mesh* mesh);

/* Arcs (capacity and *out_count count arcs, 2 uint32_t each): one per
 * region, joining the nodes on its two sides (uint32_t[2*n],
 * smaller node first); arc i is region i. */
PAM_API pam_status pam_skeleton_get_arcs(uint32_t* out_nodes, size_t capacity,
                                         size_t* out_count, const pam_mesh* mesh);

/* The skeleton node of every vertex (uint32_t[vertices]). */
PAM_API pam_status pam_skeleton_get_vertex_nodes(uint32_t* out_nodes, size_t capacity,
                                                 size_t* out_count, const pam_mesh* mesh);

/* The rib loops joined to rib loop `loop` by an arc (poles excluded),
 * ascending. PAM_ERR_OUT_OF_RANGE for a bad loop id. O(arcs). */
PAM_API pam_status pam_skeleton_get_adjacent_loops(uint32_t* out_loops, size_t capacity,
                                                   size_t* out_count, const pam_mesh* mesh,
                                                   uint32_t loop);

/* The branch on one side of a rib loop: the skeleton nodes reached from the
 * face of rib edge vertex_a -> vertex_b without passing that edge's loop,
 * and their faces and vertices (ascending ids; the loop itself excluded).
 * Each buffer is query-then-fill with its own capacity and count.
 * Errors: PAM_ERR_OUT_OF_RANGE (bad ids, not adjacent),
 * PAM_ERR_INVALID_ARGUMENT (a spine, or a boundary half-edge). O(n). */
PAM_API pam_status pam_skeleton_get_branch(uint32_t* out_nodes, size_t node_capacity,
                                           uint32_t* out_faces, size_t face_capacity,
                                           uint32_t* out_vertices, size_t vertex_capacity,
                                           size_t* out_node_count, size_t* out_face_count,
                                           size_t* out_vertex_count, const pam_mesh* mesh,
                                           uint32_t vertex_a, uint32_t vertex_b);

/* The chain of spine edges from `vertex` to rib loop `loop` along the
 * skeleton's shortest path, as vertex ids (vertex first, a loop vertex
 * last; count 0 when the vertex is on the loop). PAM_ERR_OUT_OF_RANGE for
 * bad ids; PAM_ERR_NOT_PAM when no spine chain leads there. */
PAM_API pam_status pam_skeleton_get_spine_chain(uint32_t* out_vertices, size_t capacity,
                                                size_t* out_count, const pam_mesh* mesh,
                                                uint32_t vertex, uint32_t loop);

/* The rib loop whose barycentre is nearest `point` (double[3], finite).
 * PAM_ERR_NOT_PAM when the mesh has no rib loop. O(vertices). */
PAM_API pam_status pam_skeleton_find_nearest_loop(uint32_t* out_loop, const pam_mesh* mesh,
                                                  const double point[3]);

/* ------------------------------------------------------------------ */
/* Editing (journaled)                                                */
/* ------------------------------------------------------------------ */

/* Move vertices. ids: `count` vertex ids, or NULL to set all vertices (then
 * count must equal the vertex count). positions: double[3*count], finite.
 * Errors: PAM_ERR_OUT_OF_RANGE (bad id), PAM_ERR_NON_FINITE,
 * PAM_ERR_INVALID_ARGUMENT (NULL, count mismatch). One journal step storing
 * the ids and old positions. Cost O(count). */
PAM_API pam_status pam_mesh_set_positions(pam_mesh* mesh, const uint32_t* ids, size_t count,
                                          const double* positions);

/* Apply the affine map p' = A p + t given as a row-major 4x4 matrix whose
 * last row must be 0 0 0 1; A must be invertible and all entries finite.
 * One journal step. Cost O(vertices). */
PAM_API pam_status pam_mesh_transform(pam_mesh* mesh, const double matrix[16]);

/* Replace the mesh by the contents of a file (OBJ/PLY/OFF), labelled with
 * options (may be NULL). On failure the mesh is unchanged. One journal step
 * (a snapshot of the previous mesh); ids are renumbered. */
PAM_API pam_status pam_mesh_load(pam_mesh* mesh, pam_violation* violation, const char* path,
                                 const pam_label_options* options);

/* ------------------------------------------------------------------ */
/* Primitive operations (§3.1, journaled)                             */
/* ------------------------------------------------------------------ */

/* Refine the region (polar fan or annular ring) containing `face`
 * (Figure 5a): a vertex on every spine edge of the region at parameter t in
 * (0, 1) — measured from the rib loop of a polar region, and from the side
 * holding the region's smallest vertex id of an annular one — joined into a
 * new rib loop. The n new vertices are appended (ids first..first+n-1, n =
 * faces of the region); existing ids keep their numbers.
 * out_first_new_vertex and out_new_vertex_count may be NULL.
 * Errors: PAM_ERR_OUT_OF_RANGE (bad face), PAM_ERR_INVALID_ARGUMENT (t),
 * PAM_ERR_NOT_PAM (the face's region is not a ring or fan); the mesh is
 * then unchanged. One journal step. Cost O(region), independent of the
 * mesh size. */
PAM_API pam_status pam_mesh_refine_region(uint32_t* out_first_new_vertex,
                                          size_t* out_new_vertex_count, pam_mesh* mesh,
                                          uint32_t face, double t);

/* Refine the co-region containing `face` (Figure 5b): every rib edge of the
 * co-region is split at parameter t in (0, 1), measured from the co-region's
 * side holding its smallest vertex id, and its faces are split by new spine
 * edges (a fan triangle by a spine to its pole). New vertices are appended
 * as for pam_mesh_refine_region. Same errors, journal and cost rules. */
PAM_API pam_status pam_mesh_refine_coregion(uint32_t* out_first_new_vertex,
                                            size_t* out_new_vertex_count, pam_mesh* mesh,
                                            uint32_t face, double t);

/* Contract the region containing `face` (the inverse of refinement, §3.1):
 * every spine edge of an annular region collapses to its midpoint, merging
 * its two rib loops; a polar region's loop merges into its pole (at the
 * midpoint of pole and loop barycentre) and the ring beyond becomes the fan.
 * Renumbers: freed vertex, edge and face ids are filled by moving the last
 * elements of each kind into them.
 * Errors: PAM_ERR_OUT_OF_RANGE (bad face); PAM_ERR_NOT_PAM when the result
 * would break Definition 1 or the manifold (the message says which: the
 * region's sides are one loop, a double edge, no ring beyond a fan, a fan at
 * a junction); the mesh is then unchanged. One journal step; cost O(region). */
PAM_API pam_status pam_mesh_contract_region(pam_mesh* mesh, uint32_t face);

/* Contract the co-region containing `face`: every rib edge of it collapses
 * to its midpoint, so the spines on its two sides merge; the poles at its
 * ends lose one spine. Renumbers as pam_mesh_contract_region. Refused
 * (PAM_ERR_NOT_PAM, mesh unchanged) when a rib loop would drop below three
 * vertices, a pole below three spines, or a double edge would form. */
PAM_API pam_status pam_mesh_contract_coregion(pam_mesh* mesh, uint32_t face);

/* Open a PAM (Figure 5c): cut along the rib path path[0] - ... - path[n]
 * (path_count = n + 1 >= 2 vertex ids, consecutive ones joined by rib edges,
 * no vertex repeated). The faces to the left of the walked direction (seen
 * from outside) keep the path's vertices; those to the right get copies of
 * the n - 1 interior vertices, appended at first..first+n-2. The result is an
 * open PAM with one more boundary loop, of 2n rib edges; validate it with
 * allow_rib_boundaries, close it with pam_mesh_cap_boundary. A closed path
 * (path[n] == path[0], n >= 3) cuts a whole rib loop: all n vertices are
 * copied and two boundary loops of n edges remain (two pieces when the
 * loop separates the model).
 * out_first_new_vertex may be NULL. Errors: PAM_ERR_INVALID_ARGUMENT naming
 * the bad vertex or edge (a spine, not adjacent, repeated, already on a
 * boundary), PAM_ERR_OUT_OF_RANGE (bad id); mesh unchanged. One journal step. */
PAM_API pam_status pam_mesh_incise(uint32_t* out_first_new_vertex, pam_mesh* mesh,
                                   const uint32_t* path, size_t path_count);

/* Boundary loops of an open PAM. For each loop, the vertex ids in order
 * (each loop's vertices are the origins of its boundary half-edges, walking
 * with the hole on the left); out_sizes[i] is the length of loop i.
 * Query-then-fill for both buffers, as pam_mesh_get_faces. Cost O(n). */
PAM_API pam_status pam_mesh_get_boundary_loops(uint32_t* out_sizes, size_t loop_capacity,
                                               uint32_t* out_vertices, size_t vertex_capacity,
                                               size_t* out_loop_count, size_t* out_vertex_count,
                                               const pam_mesh* mesh);

/* Close the boundary loop through boundary edge (vertex_a -> vertex_b, in
 * the loop's order as pam_mesh_get_boundary_loops lists it) with a polar
 * region: a new pole joined to every loop vertex by a spine. position:
 * double[3] or NULL for the loop's centroid. The pole's id is appended.
 * Errors: PAM_ERR_INVALID_ARGUMENT (not a boundary edge in that direction,
 * a loop shorter than 3 or with a spine), PAM_ERR_NON_FINITE; unchanged.
 * One journal step. */
PAM_API pam_status pam_mesh_cap_boundary(uint32_t* out_pole, pam_mesh* mesh, uint32_t vertex_a,
                                         uint32_t vertex_b, const double* position);

/* Close the boundary loop through boundary edge vertex_a -> vertex_b (in
 * loop order) with a PAM feature: `feature` (not modified) must be an open
 * PAM with exactly one boundary loop, of rib edges. Feature loop vertex i
 * (its loop order as pam_mesh_get_boundary_loops lists it) meets target
 * loop vertex (rotation - i) mod n. When the rib counts differ, a copy of
 * the feature is adjusted first: co-regions reaching its loop are refined
 * (feature smaller) or contracted (feature larger), one loop edge per step,
 * so odd differences work too. Feature positions are used as given. New
 * ids are appended.
 * Errors: PAM_ERR_INVALID_ARGUMENT naming the problem (not a boundary edge,
 * feature not an open PAM with one loop, counts that cannot be matched);
 * mesh and journal unchanged. One journal step. Cost O(feature + loop). */
PAM_API pam_status pam_mesh_attach_feature(pam_mesh* mesh, uint32_t vertex_a, uint32_t vertex_b,
                                           const pam_mesh* feature, int32_t rotation);

/* Stitch two boundary loops of one mesh (§3.1): the loop through boundary
 * edge a1 -> b1 and the loop through a2 -> b2 (each in its loop order) must
 * differ, have equal lengths and only rib edges. Vertex i of the first
 * loop (counting from a1) meets vertex (rotation - i) mod n of the second
 * (counting from a2); merged pairs move to their midpoints and keep the
 * first loop's ids; the second loop's vertices and edges are removed (ids
 * renumbered by moving last elements). Errors: PAM_ERR_INVALID_ARGUMENT
 * (not boundary edges, the same loop, different lengths, spines),
 * PAM_ERR_NOT_PAM (the stitch would make a double edge or pinch a vertex);
 * mesh unchanged. One journal step. */
PAM_API pam_status pam_mesh_stitch_boundaries(pam_mesh* mesh, uint32_t a1, uint32_t b1, uint32_t a2,
                                              uint32_t b2, int32_t rotation);

/* Take the connected piece containing `face` out of `mesh` into a new
 * handle *out_piece (labels kept; it may be an open PAM; its journal is
 * empty) — after a closed pam_mesh_incise the model is in two pieces and
 * either can be kept. The piece is deleted from `mesh` (ids renumbered by
 * moving last elements; one journal step). Errors: PAM_ERR_OUT_OF_RANGE
 * (bad face), PAM_ERR_INVALID_ARGUMENT (the piece is the whole mesh);
 * nothing changes then. Cost O(piece). */
PAM_API pam_status pam_mesh_split_component(pam_mesh** out_piece, pam_mesh* mesh, uint32_t face);

/* Remove a feature (§3.1): cut at the rib loop through rib edge vertex_a ->
 * vertex_b, delete the side that the face of a -> b lies on, and cap the
 * kept side with a new polar region (pole at the loop centroid; its id in
 * *out_pole, which may be NULL). When the loop is part of a junction
 * (Figure 4d) the cut follows the ring of the face's region, and the hole
 * is stitched shut along its two arcs between the two junction vertices, so
 * the other branches join; *out_pole is then UINT32_MAX. The kept side
 * keeps its ids except where deleted slots are refilled by moving last
 * elements. Errors: PAM_ERR_INVALID_ARGUMENT (not an interior rib edge),
 * PAM_ERR_NOT_PAM (the cut does not separate the model, or a junction hole
 * whose two arcs differ in length); mesh unchanged.
 * One journal step. Cost O(removed side + loop). */
PAM_API pam_status pam_mesh_remove_feature(uint32_t* out_pole, pam_mesh* mesh, uint32_t vertex_a,
                                           uint32_t vertex_b);

/* ------------------------------------------------------------------ */
/* The undo journal                                                   */
/* ------------------------------------------------------------------ */

/* Undo the newest step. PAM_ERR_NOTHING_TO_UNDO when empty,
 * PAM_ERR_GROUP_STATE inside an open group. Restores bit-identical state. */
PAM_API pam_status pam_journal_undo(pam_mesh* mesh);

/* Redo the newest undone step. Any new edit clears the redo list. */
PAM_API pam_status pam_journal_redo(pam_mesh* mesh);

/* Fold every step until the matching end_group into one step named `name`
 * (may be NULL). Groups nest; only the outermost makes a step. */
PAM_API pam_status pam_journal_begin_group(pam_mesh* mesh, const char* name);

/* Close the innermost group. PAM_ERR_GROUP_STATE without an open group. An
 * empty group leaves no step. */
PAM_API pam_status pam_journal_end_group(pam_mesh* mesh);

typedef struct pam_journal_info {
    size_t struct_size;
    size_t undo_steps;
    size_t redo_steps;
    size_t bytes;        /* memory held by all steps */
    size_t budget_bytes; /* oldest steps are dropped beyond this */
    size_t group_depth;  /* open groups */
} pam_journal_info;
PAM_API pam_status pam_journal_get_info(pam_journal_info* out, const pam_mesh* mesh);

/* Set the memory budget; the oldest undo steps, then the redo steps farthest
 * from the present, are dropped until the journal fits. The newest undo step
 * and the next redo step are never dropped (so the last change can always be
 * undone, and bytes may exceed the budget by them); 0 disables undo: every
 * step is dropped. Open groups count while open. Default 256 MiB. */
PAM_API pam_status pam_journal_set_budget(pam_mesh* mesh, size_t bytes);

/* Drop every step (undo and redo). Not allowed inside a group. */
PAM_API pam_status pam_journal_clear(pam_mesh* mesh);

/* The name of the step undo would revert, as a NUL-terminated string in
 * out_name (capacity bytes); *out_length receives strlen. Query with NULL.
 * PAM_ERR_NOTHING_TO_UNDO when the journal is empty. */
PAM_API pam_status pam_journal_get_undo_name(char* out_name, size_t capacity,
                                             size_t* out_length, const pam_mesh* mesh);

/* ------------------------------------------------------------------ */
/* Scalar fields for conversion (§4)                                  */
/* ------------------------------------------------------------------ */

/* The harmonic field Δf = 0 with mean-value weights (Floater 2003) on a
 * closed triangle mesh (positions double[3*vertex_count], triangles
 * uint32_t[3*triangle_count]), with f fixed to constraint_values[i] at
 * constraint_vertices[i]; a loop constraint is the same value given for
 * every vertex of the loop. Solved by a sparse LU factorisation (below
 * 20000 free vertices) or algebraic multigrid to the same residual (above,
 * with the LU as its fallback). Writes
 * vertex_count values (query with NULL). Errors: PAM_ERR_INVALID_ARGUMENT
 * naming the problem (bad index, a zero-length edge, no constraints, one
 * value only, a vertex given two values, a connected part without a
 * constraint), PAM_ERR_NON_FINITE (positions or values). */
PAM_API pam_status pam_field_compute_harmonic(double* out_values, size_t capacity, size_t* out_count,
                                      const double* positions, size_t vertex_count,
                                      const uint32_t* triangles, size_t triangle_count,
                                      const uint32_t* constraint_vertices,
                                      const double* constraint_values, size_t constraint_count);

/* The coordinate field f(v) = <x_v, axis / |axis|> (axis double[3], finite,
 * non-zero). Writes vertex_count values (query with NULL). */
PAM_API pam_status pam_field_compute_coordinate(double* out_values, size_t capacity, size_t* out_count,
                                        const double* positions, size_t vertex_count,
                                        const double axis[3]);

/* ------------------------------------------------------------------ */
/* Triangle mesh -> PAM conversion (§4)                               */
/* ------------------------------------------------------------------ */

/* Stages reported to a progress callback, in order. */
typedef enum pam_convert_stage {
    PAM_CONVERT_FIELD = 0,    /* constraints and the scalar field */
    PAM_CONVERT_EMBED = 1,    /* level-set embedding, levels inserted at critical points */
    PAM_CONVERT_FRONT = 2,    /* counts and samples of every level curve (the marching front) */
    PAM_CONVERT_DUAL = 3,     /* the dual: PAM vertices and faces */
    PAM_CONVERT_VALIDATE = 4, /* labelling and Definition 1 */
    PAM_CONVERT_REPORT = 5    /* distance to the input */
} pam_convert_stage;

/* Called with a stage and a fraction in [0, 1]; return nonzero to cancel
 * (the call then returns PAM_ERR_CANCELLED and creates nothing). */
typedef int (*pam_progress_fn)(pam_convert_stage stage, double fraction, void* user);

/* The progress callback of single-stage long calls (refit, polar
 * subdivision): a fraction in [0, 1] that only grows; return nonzero to
 * cancel (the call then returns PAM_ERR_CANCELLED and changes nothing). Like
 * pam_progress_fn it is called at least every 20 ms of work or so, so a
 * cancel takes effect within about that. */
typedef int (*pam_fraction_fn)(double fraction, void* user);

/* Which scalar field drives the conversion. */
typedef enum pam_field_kind {
    PAM_FIELD_AUTOMATIC = 0,  /* harmonic, constraints found by pamesh (protrusion tips = 1, one root = 0) */
    PAM_FIELD_HARMONIC = 1,   /* harmonic from constraint_vertices / constraint_values */
    PAM_FIELD_COORDINATE = 2, /* <x, axis> */
    PAM_FIELD_GIVEN = 3       /* field_values, one per vertex */
} pam_field_kind;

typedef struct pam_convert_options {
    size_t struct_size;
    uint32_t slices;             /* levels over each part's range of f; default 100 */
    double target_edge;          /* > 0: edge length along the level curves; 0 (default): square quads */
    uint32_t zero_level_samples; /* > 0: samples on the longest middle-level curve (the paper's control) */
    int adaptive_sampling;       /* 1 (default): counts per branch from its perimeter; 0: one count */
    int surface_spacing;         /* 1 (default): levels evenly spaced on the surface; 0: equal steps in f */
    double fit_tolerance;        /* insert levels where the PAM strays further (fraction of the
                                    bounding-box diagonal); default 0.012; 0 disables */
    uint32_t fit_rounds;         /* at most this many refits by slicing; default 6 */
    int report_distance;         /* 1 (default): measure the two-sided distance for the report */
    pam_field_kind field;        /* default PAM_FIELD_AUTOMATIC */
    const uint32_t* constraint_vertices; /* PAM_FIELD_HARMONIC: constraint_count vertices ... */
    const double* constraint_values;     /* ... and their values (a loop: one value on many vertices) */
    size_t constraint_count;
    double axis[3];              /* PAM_FIELD_COORDINATE; default (0, 1, 0) */
    const double* field_values;  /* PAM_FIELD_GIVEN: vertex_count finite values */
    double persistence;          /* PAM_FIELD_AUTOMATIC: the default 0.06 keeps the default tip finder
                                    (maxima of the average geodesic distance plus 0.4 x the
                                    distance from the part's centroid that protrude at least
                                    1.8 % of the diagonal); any other value selects the earlier
                                    single-extremity finder, keeping tips that protrude this fraction
                                    of the longest geodesic distance */
    pam_progress_fn progress;    /* may be NULL */
    void* progress_user;
    size_t field_value_count;    /* PAM_FIELD_GIVEN: the length of field_values; 0 trusts it to hold
                                    vertex_count values (pam_convert_run_file requires it) */
    int strict_orientation;      /* 0 (default): a closed part facing inward (negative signed volume)
                                    is converted as if flipped; 1: it is PAM_ERR_INVALID_MESH */
} pam_convert_options;
PAM_API void pam_convert_options_init(pam_convert_options* options);

typedef struct pam_convert_report {
    size_t struct_size;
    uint32_t triangles_in, components, genus;
    uint32_t levels, inserted_levels;      /* levels used; of them, added at critical points or strays */
    uint32_t faces, quads, triangles, poles, regions, skeleton_nodes;
    double diagonal;                       /* bounding-box diagonal of the input */
    double max_distance, rms_distance;     /* two-sided, as fractions of the diagonal (0 if not measured) */
    double field_seconds, convert_seconds; /* wall-clock time of the field and of the rest */
    uint32_t folded_edges;                 /* PAM edges whose faces' normals are more than 120° apart */
    uint32_t input_folded_edges;           /* the same count on the input triangles */
    double worst_scaled_jacobian;          /* min over quads and corners (1 square, < 0 folded) */
    uint32_t flipped_parts;                /* closed parts that faced inward, converted as if flipped */
    uint32_t dropped_vertices;             /* input vertices no face uses, left out */
    uint32_t split_faces;                  /* input polygons of 4+ corners split into triangles */
} pam_convert_report;

/* Convert a closed triangle mesh (positions double[3*vertex_count],
 * triangles uint32_t[3*triangle_count], counter-clockwise from outside)
 * into a new, labelled and validated PAM with the input's genus and parts
 * (*out; its journal starts empty; it keeps a copy of the input as its
 * source mesh, see pam_mesh_set_source: without the vertices no face uses,
 * and with inward parts flipped). options may be NULL (defaults);
 * report may be NULL (set report->struct_size first). Vertices no face
 * uses are dropped (report->dropped_vertices; constraint ids still refer to
 * the caller's vertices, and a constraint on a dropped one is refused).
 * Each closed part is checked by its signed volume: one facing inward is
 * converted as if flipped, so the PAM faces outward (report->flipped_parts),
 * or refused under options->strict_orientation.
 * Errors: PAM_ERR_INVALID_MESH with one message listing every problem
 * class with its count and first instance (open edges and their boundary
 * loops, non-manifold edges and vertices, inconsistent orientation,
 * degenerate and duplicate faces),
 * PAM_ERR_NON_FINITE (coordinates, field or constraint values),
 * PAM_ERR_INVALID_ARGUMENT (array sizes, bad index, conflicting or missing
 * constraints, a field constant on a part, options), PAM_ERR_CANCELLED,
 * PAM_ERR_CONVERSION_FAILED (a degenerate critical point no level can
 * separate). On error *out is untouched. Cost O(m log m + output). */
PAM_API pam_status pam_convert_run(pam_mesh** out, pam_convert_report* report, const double* positions,
                                   size_t vertex_count, const uint32_t* triangles,
                                   size_t triangle_count, const pam_convert_options* options);

/* As pam_convert_run, reading the mesh from an OBJ, PLY or OFF file
 * (PAM_ERR_IO if unreadable); polygons as in pam_convert_run_polygons. */
PAM_API pam_status pam_convert_run_file(pam_mesh** out, pam_convert_report* report, const char* path,
                                    const pam_convert_options* options);

/* As pam_convert_run for a polygon mesh (face_sizes[face_count] corner
 * counts, face_indices their sum of vertex ids): quads are split along the
 * diagonal that keeps both halves facing the quad's normal (the shorter if
 * both do), convex polygons by cutting off their shortest diagonals; the PAM
 * keeps no trace of it (report->split_faces counts them). A face of fewer
 * than 3 corners or a non-convex polygon of 5+ corners is
 * PAM_ERR_INVALID_ARGUMENT naming the face. */
PAM_API pam_status pam_convert_run_polygons(pam_mesh** out, pam_convert_report* report,
                                            const double* positions, size_t vertex_count,
                                            const uint32_t* face_sizes, size_t face_count,
                                            const uint32_t* face_indices,
                                            const pam_convert_options* options);

/* The per-vertex field pam_convert_run would use with these options
 * (vertex_count values; query with NULL), so callers can inspect it or edit
 * it and pass it back as PAM_FIELD_GIVEN. Errors as pam_convert_run. */
PAM_API pam_status pam_field_compute(double* out_values, size_t capacity, size_t* out_count,
                                     const double* positions, size_t vertex_count,
                                     const uint32_t* triangles, size_t triangle_count,
                                     const pam_convert_options* options);

/* The automatic constraints: vertex ids (and their values, 0 for each
 * part's root, 1 for protrusion tips) written to out_vertices/out_values
 * (either may be NULL; query with both NULL). persistence <= 0: the
 * default tip finder (average geodesic distance); > 0: the single-extremity
 * finder with that persistence (see pam_convert_options.persistence).
 * Errors as pam_convert_run. O(n log n). */
PAM_API pam_status pam_field_find_constraints(uint32_t* out_vertices, double* out_values, size_t capacity,
                                                size_t* out_count, const double* positions,
                                                size_t vertex_count, const uint32_t* triangles,
                                                size_t triangle_count, double persistence);

/* The built-in example: a branching creature (body, head, tail and `legs`
 * legs, 0..8) polygonised from an implicit surface at `resolution` grid
 * cells along its length (24..2000: coarser grids break the legs apart;
 * about 6 r^2 triangles). Fills positions (3 doubles per vertex; capacity
 * in vertices) and triangles (3 indices per triangle; capacity in
 * triangles); query the counts with NULL buffers. Its tips (head,
 * tail, feet; 3 doubles each, legs + 2) go to out_tips if not NULL.
 * PAM_ERR_INVALID_ARGUMENT for options out of range. Cost O(resolution^3). */
PAM_API pam_status pam_example_create_creature(double* out_positions, size_t position_capacity,
                                        size_t* out_vertex_count, uint32_t* out_triangles,
                                        size_t triangle_capacity, size_t* out_triangle_count,
                                        double* out_tips, uint32_t legs, uint32_t resolution);

/* ------------------------------------------------------------------ */
/* Auxiliary methods (§5)                                             */
/* ------------------------------------------------------------------ */

/* Polar subdivision, `levels` times (1..6): Catmull-Clark on the annular
 * regions while every pole keeps its fan with its valence doubled; the line
 * skeleton of the result is the subdivided skeleton (a new rib loop inside
 * every region, same topology). Original vertices keep their ids; new ones
 * follow (edge midpoints, then face points). Each level multiplies the face
 * count by about 4. One journal step (a snapshot). Errors:
 * PAM_ERR_INVALID_ARGUMENT (levels out of range), PAM_ERR_NOT_PAM (an open
 * or invalid PAM); mesh unchanged. Cost O(result). */
PAM_API pam_status pam_mesh_subdivide_polar(pam_mesh* mesh, uint32_t levels);

typedef struct pam_subdivide_options {
    size_t struct_size;
    uint32_t levels;          /* 1..6; default 1 */
    pam_fraction_fn progress; /* may be NULL */
    void* progress_user;
} pam_subdivide_options;
PAM_API void pam_subdivide_options_init(pam_subdivide_options* options);

/* pam_mesh_subdivide_polar with options (NULL: the defaults), which can report
 * progress and be cancelled (PAM_ERR_CANCELLED, mesh and journal unchanged).
 * Same effects, errors and cost. */
PAM_API pam_status pam_mesh_subdivide_polar_with_options(pam_mesh* mesh, const pam_subdivide_options* options);

typedef struct pam_simplify_options {
    size_t struct_size;
    uint32_t target_faces; /* stop at or below this many faces; 0: no face target (default) */
    uint32_t max_removals; /* stop after this many contractions; default UINT32_MAX */
    int regions;           /* contract annular regions; default 1 */
    int coregions;         /* contract co-regions; default 1 */
} pam_simplify_options;
PAM_API void pam_simplify_options_init(pam_simplify_options* options);

/* Simplification (§5, Figure 9 bottom): contract annular regions and
 * co-regions, the one with the shortest longest spine (region) or rib
 * (co-region) first, until the face target or the removal count is
 * reached. Polar regions are never contracted, so no branch of the skeleton
 * vanishes; a contraction that would break the PAM is skipped. Writes the
 * number of contractions to *out_removed (may be NULL). Renumbers ids. One
 * journal step (a snapshot). Errors: PAM_ERR_INVALID_ARGUMENT (options),
 * PAM_ERR_NOT_PAM (an open or invalid PAM); mesh unchanged.
 * Cost O(rounds * n log n). */
PAM_API pam_status pam_mesh_simplify(uint32_t* out_removed, pam_mesh* mesh, const pam_simplify_options* options);

typedef struct pam_refit_options {
    size_t struct_size;
    uint32_t iterations; /* default 5 */
    double step;         /* fraction of the way to the neighbours' mean per iteration, (0, 1]; default 0.5 */
    int keep_poles;      /* poles are neither moved nor projected; default 1 */
    uint32_t fit_rounds; /* least-squares fit along the normals after the relaxation (0..10000; 0: the
                            paper's on-surface refit); default 4. Its 0.1 struct_size may end
                            before this field (then the default applies) */
    pam_fraction_fn progress; /* may be NULL; nonzero cancels (PAM_ERR_CANCELLED, nothing changed) */
    void* progress_user;
} pam_refit_options;
PAM_API void pam_refit_options_init(pam_refit_options* options);

/* Refit (§5, Figure 9): move every free vertex onto the source triangle
 * mesh (positions double[3*vertex_count], triangles uint32_t[3*triangle_count],
 * closed) and relax it in its tangent plane, putting it back on the source
 * by closest-point queries after each iteration; then fit_rounds rounds of a
 * least-squares fit along the vertex normals pull the faces onto the source
 * (vertices end up to half a chord's sag off it, which lowers the two-sided
 * distance below that of the on-surface mesh). Positions only change. One
 * journal step. With no source given (vertex_count and triangle_count
 * both 0; positions and triangles may then be NULL) it refits to the source
 * mesh kept with the PAM (see pam_mesh_set_source). Errors:
 * PAM_ERR_INVALID_ARGUMENT (options, indices, no source given and none
 * kept), PAM_ERR_INVALID_MESH / PAM_ERR_NON_FINITE (the source),
 * PAM_ERR_NOT_PAM; mesh unchanged. Cost O((iterations + fit_rounds) * (V + m) log(V + m)). */
PAM_API pam_status pam_mesh_refit(pam_mesh* mesh, const double* positions, size_t vertex_count,
                                  const uint32_t* triangles, size_t triangle_count,
                                  const pam_refit_options* options);

/* ------------------------------------------------------------------ */
/* The kept source mesh (§5: refit after any edit)                    */
/* ------------------------------------------------------------------ */

/* A PAM may keep the triangle mesh it was made from, so that it can be
 * refitted to it after any edit (pam_mesh_refit with no source given).
 * pam_convert_run and pam_convert_run_file keep their input; pam_mesh_clone
 * shares it with the copy; pam_mesh_split_component's piece has none. The
 * source is not part of the mesh's state as the journal sees it: undo and
 * redo leave it as it is, and it survives every edit, including those
 * that change the connectivity (pam_mesh_subdivide_polar, pam_mesh_simplify,
 * pam_mesh_load, ...). */

/* Keep (a copy of) the closed triangle mesh positions double[3*vertex_count],
 * triangles uint32_t[3*triangle_count] as the mesh's source, replacing any
 * previous one; both counts 0 (positions and triangles may then be NULL)
 * removes it. Checked like pam_mesh_refit's source. No journal step.
 * Errors: PAM_ERR_INVALID_ARGUMENT (NULL mesh or arrays, bad index),
 * PAM_ERR_INVALID_MESH (open, non-manifold, inconsistently oriented,
 * degenerate, unused vertex), PAM_ERR_NON_FINITE; the kept source is then
 * unchanged. Cost O(m log m). */
PAM_API pam_status pam_mesh_set_source(pam_mesh* mesh, const double* positions, size_t vertex_count,
                                       const uint32_t* triangles, size_t triangle_count);

/* The kept source's vertex and triangle counts (0, 0 when there is none).
 * Either out-pointer may be NULL. O(1). */
PAM_API pam_status pam_mesh_get_source_counts(size_t* out_vertex_count, size_t* out_triangle_count,
                                              const pam_mesh* mesh);

/* The kept source: positions (3 doubles per vertex, vertex_capacity in
 * vertices) and triangles (3 indices each, triangle_capacity in triangles),
 * as pam_triangles_read fills them; either buffer may be NULL (a query).
 * *out_vertex_count and *out_triangle_count (not NULL) receive the counts
 * (0, 0 with no source). PAM_ERR_BUFFER_TOO_SMALL (nothing written) when a
 * given buffer is too small. Cost O(n + m). */
PAM_API pam_status pam_mesh_get_source(double* out_positions, size_t vertex_capacity,
                                       size_t* out_vertex_count, uint32_t* out_triangles,
                                       size_t triangle_capacity, size_t* out_triangle_count,
                                       const pam_mesh* mesh);

/* ------------------------------------------------------------------ */
/* Quad export (§5 "Pole Quadrangulation", Figure 10)                 */
/* ------------------------------------------------------------------ */

typedef struct pam_quad_options {
    size_t struct_size;
    uint32_t catmull_clark_levels; /* 0..4; default 1 (from 1 on, no triangle is left) */
    int limit_positions;           /* put the vertices on the limit surface (levels >= 1); default 0 */
} pam_quad_options;
PAM_API void pam_quad_options_init(pam_quad_options* options);

/* A quad mesh made from a PAM, computed once and then read (the PAM is not
 * referenced: it may change or go away). Added in 0.1. */
typedef struct pam_quad_mesh pam_quad_mesh;

/* The mesh for tools that dislike poles: every pole's fan of valence >= 5
 * rebuilt from quads around a short chain of new vertices (at most two
 * triangles per such pole remain; poles of valence 3 and 4 keep their fans;
 * original vertices keep their ids, new ones follow), then catmull_clark_levels
 * uniform Catmull-Clark levels, after which every face is a quad. The mesh
 * is not changed; *out receives the result (free it with
 * pam_quad_mesh_destroy). options may be NULL. Errors:
 * PAM_ERR_INVALID_ARGUMENT (NULL out or mesh, options: levels above 4,
 * limit with 0 levels), PAM_ERR_NOT_PAM (an open or invalid PAM); *out is
 * untouched then. Cost O(4^levels * faces), once. */
PAM_API pam_status pam_quad_mesh_create(pam_quad_mesh** out, const pam_mesh* mesh,
                                        const pam_quad_options* options);

/* Free a quad mesh. NULL is a no-op. */
PAM_API void pam_quad_mesh_destroy(pam_quad_mesh* quads);

/* Its vertex, face and index counts; each out-pointer may be NULL. O(1). */
PAM_API pam_status pam_quad_mesh_get_counts(size_t* out_vertex_count, size_t* out_face_count,
                                            size_t* out_index_count, const pam_quad_mesh* quads);

/* Its positions (3 doubles per vertex; capacity and *out_count in
 * vertices), query-then-fill. O(vertices). */
PAM_API pam_status pam_quad_mesh_get_positions(double* out_positions, size_t capacity,
                                               size_t* out_count, const pam_quad_mesh* quads);

/* Its faces as sizes and flat indices, as pam_mesh_get_faces. O(indices). */
PAM_API pam_status pam_quad_mesh_get_faces(uint32_t* out_sizes, size_t face_capacity,
                                           uint32_t* out_indices, size_t index_capacity,
                                           size_t* out_face_count, size_t* out_index_count,
                                           const pam_quad_mesh* quads);

/* Write it as OBJ, PLY or OFF (by extension), like pam_mesh_save (through
 * `<path>.partial`, so a failure leaves any previous file intact).
 * PAM_ERR_IO (extension, unwritable path). O(indices). */
PAM_API pam_status pam_quad_mesh_save(const pam_quad_mesh* quads, const char* path);

/* ------------------------------------------------------------------ */
/* Files                                                              */
/* ------------------------------------------------------------------ */

/* Read a mesh file (OBJ, PLY or OFF, by extension) as a triangle mesh, the
 * arrays pam_mesh_refit, pam_mesh_set_source and pam_convert_run take:
 * positions (3 doubles per vertex; capacity in vertices) and triangles (3
 * indices each; capacity in triangles), every polygon split into a fan from
 * its first corner. Query with NULL buffers; *out_vertex_count and
 * *out_triangle_count (not NULL) receive the totals; each call reads the
 * file. The mesh is not checked for being closed or manifold: the function
 * it is passed to does that and names the problem. Errors:
 * PAM_ERR_INVALID_ARGUMENT (NULL path or counts), PAM_ERR_IO (missing,
 * unreadable or malformed file, unknown extension, no faces),
 * PAM_ERR_BUFFER_TOO_SMALL (nothing written). Cost O(file size). */
PAM_API pam_status pam_triangles_read(double* out_positions, size_t vertex_capacity, size_t* out_vertex_count,
                                      uint32_t* out_triangles, size_t triangle_capacity,
                                      size_t* out_triangle_count, const char* path);

/* Save as OBJ, PLY or OFF (by extension), keeping triangles and quads.
 * Labels are not stored; they are recomputed on load. PAM_ERR_IO on failure. */
PAM_API pam_status pam_mesh_save(const pam_mesh* mesh, const char* path);

typedef struct pam_gltf_options {
    size_t struct_size;
    int region_colors; /* COLOR_0: each vertex the colour of its skeleton node; default 1 */
    int binary;        /* -1: by extension (.glb binary, .gltf text with embedded buffer); 0; 1 */
    /* A rig (pam_rig_create) to export as a glTF skin, or NULL (default).
     * Added in 0.1; read only when struct_size covers it. */
    const pam_rig* rig;
    /* Added in 0.2 (read only when struct_size covers them): one triangle
     * primitive and material per region ("annular_region<r>",
     * "polar_region<r>", base colour by region) over the one vertex set;
     * viewers that keep shared accessors show one surface, Blender's importer
     * splits the primitives unless its "merge vertices" option is on; default 0. */
    int region_materials;
    /* With rig: a 2-second animation "bend_<joint>" that bends one joint (the
     * parent of the first leaf) by 40 degrees and back, to check the rig in
     * any viewer; default 0. */
    int sample_animation;
} pam_gltf_options;
PAM_API void pam_gltf_options_init(pam_gltf_options* options);

/* Export glTF 2.0 through tinygltf: one mesh over one vertex set (glTF
 * vertex i is mesh vertex i), triangulated (quads along the shorter
 * diagonal), smooth normals, so it imports as one connected, closed surface
 * (Blender: one piece, no open edges); with region_colors, COLOR_0 gives
 * every vertex its skeleton node's colour (rib loops saturated, poles
 * paler), showing the loops as bands and each region as the blend of its
 * two nodes. options may be NULL. With options->rig, the
 * file also holds the rig as a skin: joint j is node 1 + j (translated from
 * its parent joint; root joints are scene roots; named after its skeleton
 * node: "root_loop12" for the root, "loop5", "junction3", "pole40"), the skin's inverse bind
 * matrices undo each joint's rest position, and every vertex carries
 * JOINTS_0 (uint16) and WEIGHTS_0 (float, renormalised to sum to 1). The
 * mesh's current positions are the bind pose; the rig need not be made from
 * this very mesh, but it must have as many vertices. Errors: PAM_ERR_IO
 * (path, extension, write failure), PAM_ERR_INVALID_ARGUMENT (options, a
 * rig with another vertex count: nothing is written). */
PAM_API pam_status pam_mesh_export_gltf(const pam_mesh* mesh, const char* path,
                                        const pam_gltf_options* options);

/* ------------------------------------------------------------------ */
/* Rig: animation skeleton and skin weights (§5)                      */
/* ------------------------------------------------------------------ */

/* pam_rig_options.root_vertex for the default root: the centre of the line
 * skeleton (the rib loop whose largest distance along the skeleton to any
 * other node is smallest; for a figure, its torso). */
#define PAM_RIG_ROOT_CENTRE UINT32_MAX

typedef struct pam_rig_options {
    size_t struct_size;
    uint32_t root_vertex;          /* a vertex of the root's node, or PAM_RIG_ROOT_CENTRE (default) */
    double straight_angle_degrees; /* joints straighter than this collapse, (0, 180]; default 164 */
    uint32_t branch_collapses;     /* how far a branching joint moves towards the root; default 2 */
} pam_rig_options;
PAM_API void pam_rig_options_init(pam_rig_options* options);

/* Build the rig of §5 from a closed, valid PAM: the joint hierarchy S (every
 * skeleton node, a breadth-first tree from the root's node; regions closing
 * a cycle are left out), the animation skeleton A (S with the joints
 * straighter than straight_angle_degrees collapsed, branch joints moved up
 * to branch_collapses nodes towards the root) and skin weights (up to 4
 * joints per vertex, from arc length along the bones). Joints are numbered
 * parents first, the root joint 0; on a model without handles every leaf
 * joint is a pole (with the centre root, every pole is a leaf). The rig
 * copies what it needs (rest positions included): it is independent of the
 * mesh, which may be edited or destroyed afterwards. options may be NULL.
 * Errors: PAM_ERR_INVALID_ARGUMENT (NULL out or mesh, options, an angle
 * outside (0, 180]), PAM_ERR_OUT_OF_RANGE (root_vertex is not a vertex),
 * PAM_ERR_NOT_PAM (an open or invalid PAM); *out untouched then.
 * Cost O(V + nodes log nodes). */
PAM_API pam_status pam_rig_create(pam_rig** out, const pam_mesh* mesh, const pam_rig_options* options);

/* Free a rig. NULL is a no-op. */
PAM_API void pam_rig_destroy(pam_rig* rig);

/* The number of joints of A and of vertices the rig was made for. Either
 * out-pointer may be NULL. O(1). */
PAM_API pam_status pam_rig_get_counts(size_t* out_joint_count, size_t* out_vertex_count,
                                      const pam_rig* rig);

/* Per joint (capacity counts joints; each buffer may be NULL): its rest
 * position (3 doubles, the barycentre of its skeleton node), its parent
 * joint (-1 for a root; parents come first) and its skeleton node id (as
 * pam_skeleton_get_nodes numbers them in the mesh the rig was made from).
 * *out_count (not NULL) receives the joint count; query with NULL buffers.
 * PAM_ERR_BUFFER_TOO_SMALL (nothing written) when a buffer is given and
 * capacity is below the joint count. O(joints). */
PAM_API pam_status pam_rig_get_joints(double* out_positions, int32_t* out_parents, uint32_t* out_nodes,
                                      size_t capacity, size_t* out_count, const pam_rig* rig);

/* Skin weights per vertex (capacity counts vertices; either buffer may be
 * NULL): 4 joint ids and 4 weights, sorted by decreasing weight, summing to
 * 1; unused slots hold joint 0 with weight 0. *out_count (not NULL)
 * receives the vertex count. PAM_ERR_BUFFER_TOO_SMALL as
 * pam_rig_get_joints. O(V). */
PAM_API pam_status pam_rig_get_weights(uint32_t* out_joints, double* out_weights, size_t capacity,
                                       size_t* out_count, const pam_rig* rig);

/* Linear blend skinning of the rest positions (Figure 3 right): rotations
 * holds joint_count = the joint count quaternions (w, x, y, z), each the
 * joint's local rotation about its rest position, composed parent first;
 * vertex v goes to sum_k w_k T_{j_k} x_v. Quaternions are normalised;
 * (1, 0, 0, 0) everywhere gives the rest positions. Writes 3 doubles per
 * vertex (capacity in vertices; *out_count, not NULL, receives the vertex
 * count; a NULL buffer queries it). Errors: PAM_ERR_INVALID_ARGUMENT (NULL,
 * joint_count not the joint count, a zero quaternion),
 * PAM_ERR_NON_FINITE (a quaternion component), PAM_ERR_BUFFER_TOO_SMALL;
 * nothing is written then. O(V + joints). */
PAM_API pam_status pam_rig_pose(double* out_positions, size_t capacity, size_t* out_count,
                                const pam_rig* rig, const double* rotations, size_t joint_count);

/* ------------------------------------------------------------------ */
/* Sculpting (§6): touch input, picking, shape from a stroke, branch   */
/* creation and extension, delete, detach/paste, copy/clone, mirror    */
/* ------------------------------------------------------------------ */

/* One touch sample: pixels from the viewport's top-left corner, y down (the
 * UIKit convention), and time in seconds. */
typedef struct pam_touch {
    double x, y, t;
} pam_touch;

/* The camera that maps the model to the screen: row-major 4x4 view and
 * projection matrices (the layout of pam_mesh_transform: clip = projection *
 * view * point) and the viewport in pixels. Perspective and orthographic
 * projections, in OpenGL's or Metal's clip-depth convention, both work. */
typedef struct pam_camera {
    size_t struct_size;
    double view[16];
    double projection[16];
    double width, height;
} pam_camera;
/* Identity matrices and a 1 x 1 viewport. */
PAM_API void pam_camera_init(pam_camera* camera);

/* A mirror plane (a point on it and its normal, any non-zero length): mirror
 * mode applies a tool at the reflected place too, in the same undo step. */
typedef struct pam_plane {
    double point[3];
    double normal[3];
} pam_plane;

/* Where a ray or a touch meets the mesh. found is 0 for a miss (then nothing
 * else is set). weights are those of the face's corners (the order of
 * pam_mesh_get_faces; they sum to 1); rib_loop and node are the rib loop of
 * the face's rib edge nearest the point and the skeleton node of its nearest
 * corner. */
typedef struct pam_hit {
    size_t struct_size;
    int found;
    uint32_t face;
    double distance; /* along the ray */
    double point[3];
    uint32_t corners[4];
    double weights[4];
    uint32_t corner_count;
    uint32_t rib_loop;
    uint32_t node;
    uint32_t vertex; /* the face corner nearest the point */
} pam_hit;

/* What a sculpting tool created: new vertices are [first_vertex,
 * first_vertex + vertex_count), the poles it made are poles[0..pole_count).
 * Tools that delete report how much went; tools may renumber existing ids
 * (deleting moves last elements into freed slots; extending moves the last
 * vertex into the removed pole's id). Skeleton nodes of the new vertices:
 * pam_skeleton_get_vertex_nodes. */
typedef struct pam_sculpt_result {
    size_t struct_size;
    uint32_t first_vertex;
    uint32_t vertex_count;
    uint32_t poles[4];
    uint32_t pole_count;
    uint32_t moved_count;        /* existing vertices that moved (the opening) */
    uint64_t removed_vertices;
    uint64_t removed_faces;
    int extended;                /* a branch grew from a pole */
    int mirrored;                /* the mirrored twin was made too */
    int at_new_place;            /* a pasted branch left its place (the hole was capped) */
} pam_sculpt_result;

/* Picking keeps a spatial index (a BVH over the faces) in the mesh handle: it
 * is rebuilt after a connectivity change and refitted after vertex moves,
 * once, at the next pick; a pick itself costs O(log F). */

/* The visible non-pole vertex whose projection is nearest (x, y), within
 * max_pixels: front-facing and not occluded (a ray cast). *out_found is 0
 * when there is none. Errors: PAM_ERR_INVALID_ARGUMENT (NULL, a singular
 * camera or empty viewport), PAM_ERR_NON_FINITE (a coordinate). */
PAM_API pam_status pam_sculpt_pick_vertex(uint32_t* out_vertex, int* out_found, pam_mesh* mesh,
                                          const pam_camera* camera, double x, double y, double max_pixels);
/* The visible pole nearest (x, y) on screen, within max_pixels. As above. */
PAM_API pam_status pam_sculpt_pick_pole(uint32_t* out_pole, int* out_found, pam_mesh* mesh,
                                        const pam_camera* camera, double x, double y, double max_pixels);
/* The surface under (x, y): the ray through it cast against the mesh. */
PAM_API pam_status pam_sculpt_pick_surface(pam_hit* out_hit, pam_mesh* mesh, const pam_camera* camera,
                                           double x, double y);
/* 3D form: the first hit of the ray origin + t direction (t > 0). */
PAM_API pam_status pam_sculpt_cast_ray(pam_hit* out_hit, pam_mesh* mesh, const double origin[3],
                                       const double direction[3]);
/* 3D form: the non-pole vertex / the pole nearest a point (*out_found 0 on a
 * mesh without one). O(V) / O(poles). */
PAM_API pam_status pam_sculpt_nearest_vertex(uint32_t* out_vertex, int* out_found, const pam_mesh* mesh,
                                             const double point[3]);
PAM_API pam_status pam_sculpt_nearest_pole(uint32_t* out_pole, int* out_found, const pam_mesh* mesh,
                                           const double point[3]);

typedef struct pam_shape_options {
    size_t struct_size;
    uint32_t spines;          /* vertices per rib loop (>= 3); default 24 */
    double loop_spacing;      /* distance between rib loops; 0 (default): square quads */
    int32_t smoothing_rounds; /* smoothing of the averaged touch track; default 8 */
} pam_shape_options;
PAM_API void pam_shape_options_init(pam_shape_options* options);

/* Initial shape (§6): a skeletal polyline (points: 3 per point) with a
 * radius per point, resampled at the loop spacing, swept into rib loops with
 * poles at the first and last point. Appended to the mesh as a new
 * component (an empty mesh from pam_mesh_create_empty becomes the shape).
 * One journal step; cost O(new elements). Errors (mesh unchanged):
 * PAM_ERR_INVALID_ARGUMENT (NULL, count < 2, a radius not positive, bad
 * options), PAM_ERR_NON_FINITE. */
PAM_API pam_status pam_sculpt_create_shape(pam_sculpt_result* out_result, pam_mesh* mesh, const double* points,
                                           size_t point_count, const double* radii, size_t radius_count,
                                           const pam_shape_options* options);
/* Touch form: two finger tracks, averaged and smoothed into the skeletal
 * curve on the view plane at depth (view-space distance in front of the eye;
 * <= 0: the depth of the model-space origin); the radius is half the
 * fingers' distance there. Errors as above, and for tracks of < 2 samples,
 * times that decrease, or fingers that touch. */
PAM_API pam_status pam_sculpt_create_shape_from_touches(pam_sculpt_result* out_result, pam_mesh* mesh,
                                                        const pam_camera* camera, const pam_touch* first,
                                                        size_t first_count, const pam_touch* second,
                                                        size_t second_count, double depth,
                                                        const pam_shape_options* options);

typedef struct pam_branch_options {
    size_t struct_size;
    /* Touch form: the width is width_fraction (default 0.25) of the picked
     * vertex's rib loop perimeter at reference_speed (pixels/s, default 800),
     * proportional to the stroke's speed, clamped to [min_fraction,
     * max_fraction] (defaults 0.1, 0.45). */
    double width_fraction;
    double reference_speed;
    double min_fraction, max_fraction;
    double normal_falloff; /* arc-length fraction over which the curve turns from the normal; default 1/3 */
    double loop_spacing;   /* distance between new rib loops; 0 (default): square quads */
    int round_tip;         /* round the end onto the pole; default 1 */
    double pick_pixels;    /* touch form: pick radius; default 40 */
} pam_branch_options;
PAM_API void pam_branch_options_init(pam_branch_options* options);

/* Branch creation (§6) at non-pole vertex `vertex` along a curve (points: 3
 * per point; the first is moved onto the vertex), `width` wide: rib edges
 * around the vertex of about that length are incised, opened along their
 * spines, and a tube of radius width/2 with as many rib edges is grown along
 * the curve (its tangent turned onto the surface normal with a smooth
 * fall-off) and stitched in; a pole ends it. mirror (may be NULL): the twin
 * branch at the reflected vertex too. Existing ids are kept. One journal
 * step; cost O(new + loop). Errors (mesh and journal unchanged):
 * PAM_ERR_OUT_OF_RANGE (vertex), PAM_ERR_INVALID_ARGUMENT (a pole, a width
 * not positive or wider than the loop, a loop through a junction, a curve
 * of < 2 points or zero length, a zero mirror normal), PAM_ERR_NON_FINITE,
 * PAM_ERR_NOT_PAM (the result would break Definition 1). */
PAM_API pam_status pam_sculpt_create_branch(pam_sculpt_result* out_result, pam_mesh* mesh, uint32_t vertex,
                                            const double* points, size_t point_count, double width,
                                            const pam_branch_options* options, const pam_plane* mirror);
/* Branch extension (§6) at pole `pole`: the pole is removed and the branch
 * continued along the curve with its rib loop's radius and size. Errors as
 * pam_sculpt_create_branch (PAM_ERR_INVALID_ARGUMENT when not a pole). */
PAM_API pam_status pam_sculpt_extend_branch(pam_sculpt_result* out_result, pam_mesh* mesh, uint32_t pole,
                                            const double* points, size_t point_count,
                                            const pam_branch_options* options, const pam_plane* mirror);
/* Touch form of both: the first sample picks the visible vertex (or a pole
 * nearer on screen: extend) within options->pick_pixels, the stroke lies on
 * the view plane through it, the width follows its speed. Errors as above;
 * PAM_ERR_INVALID_ARGUMENT when the stroke misses the model. */
PAM_API pam_status pam_sculpt_branch_from_stroke(pam_sculpt_result* out_result, pam_mesh* mesh,
                                                 const pam_camera* camera, const pam_touch* stroke, size_t stroke_count,
                                                 const pam_branch_options* options, const pam_plane* mirror);

/* Branch delete (§6) at pin vertex `pin`: the branch beyond the pin's rib
 * loop on the side of `side` (a point on the branch; NULL: the smaller side)
 * is removed and the hole capped with a polar region, or stitched shut when
 * the loop is part of a junction. mirror: the twin at the pin's reflection
 * too. Ids stay dense (moves). One journal step; cost O(removed + loop).
 * Errors (unchanged): PAM_ERR_OUT_OF_RANGE (pin), PAM_ERR_INVALID_ARGUMENT
 * (the pin is a pole, no side at a junction), PAM_ERR_NON_FINITE,
 * PAM_ERR_NOT_PAM (the loop does not separate the model). */
PAM_API pam_status pam_sculpt_delete_branch(pam_sculpt_result* out_result, pam_mesh* mesh, uint32_t pin,
                                            const double side[3], const pam_plane* mirror);
/* Touch form: the pin is the visible vertex nearest `pin` within
 * pick_pixels, the side is the surface under the swipe (the smaller side
 * when it misses). */
PAM_API pam_status pam_sculpt_delete_branch_at(pam_sculpt_result* out_result, pam_mesh* mesh,
                                               const pam_camera* camera, const pam_touch* pin,
                                               const pam_touch* swipe, size_t swipe_count, double pick_pixels,
                                               const pam_plane* mirror);

/* A branch edit (§6 "Branch cut-copy-and-paste"): detach or copy a branch,
 * rotate it about its axis, move it to other places, paste it — one gesture,
 * one journal step (a journal group is open from the first change to the
 * paste; pam_journal_undo is refused meanwhile). Cancel restores the mesh bit
 * for bit. One edit works on one mesh: destroy it before the mesh. */
typedef struct pam_branch_edit pam_branch_edit;

/* Detach the branch beyond the rib loop through `pin` on the side of `side`
 * (NULL: the smaller side): the loop is cut whole, the branch hangs loose and
 * the body keeps a hole (an open PAM until the paste). Errors (nothing
 * changes, *out untouched): as pam_sculpt_delete_branch, and
 * PAM_ERR_INVALID_ARGUMENT for a loop through a junction. O(branch + loop). */
PAM_API pam_status pam_branch_edit_detach(pam_branch_edit** out, pam_mesh* mesh, uint32_t pin,
                                          const double side[3]);
/* Copy the branch (the mesh does not change); clones are made by
 * pam_branch_edit_move_to + pam_branch_edit_paste, any number of times. */
PAM_API pam_status pam_branch_edit_copy(pam_branch_edit** out, pam_mesh* mesh, uint32_t pin,
                                        const double side[3]);
/* Spin the branch about its first skeletal segment to `angle` radians from
 * how it was detached or copied (a placed branch is placed again). */
PAM_API pam_status pam_branch_edit_rotate(pam_branch_edit* edit, double angle);
/* Attach the branch at non-pole vertex `target` by the branch-creation
 * procedure (an incision of as many rib edges as its base needs, the branch
 * moved so its axis follows the surface normal, stitched); a copy adds a
 * clone. Placing again replaces the last place. mirror (copies only): a
 * mirrored clone at the reflected place too. Errors leave the edit as it
 * was: PAM_ERR_OUT_OF_RANGE, PAM_ERR_INVALID_ARGUMENT (a pole, a vertex of
 * the branch itself, a loop too short or through a junction). */
PAM_API pam_status pam_branch_edit_move_to(pam_branch_edit* edit, uint32_t target, const pam_plane* mirror);
/* Finish: a detached branch not moved is stitched back; one moved stays and
 * the hole it left is capped (out_result->poles). A copy must be placed; it
 * stays, and the edit can make further clones. out_result may be NULL.
 * PAM_ERR_INVALID_ARGUMENT for an unplaced copy or a finished edit. */
PAM_API pam_status pam_branch_edit_paste(pam_sculpt_result* out_result, pam_branch_edit* edit);
/* Undo everything the edit did since its group opened (bit-exact). */
PAM_API pam_status pam_branch_edit_cancel(pam_branch_edit* edit);
/* The branch's vertices in the mesh now (detached), for drawing; count 0
 * once placed or for an unplaced copy. Query-then-fill. */
PAM_API pam_status pam_branch_edit_get_vertices(uint32_t* out_vertices, size_t capacity, size_t* out_count,
                                                const pam_branch_edit* edit);
/* Cancels an unfinished edit, then frees it. NULL is a no-op. */
PAM_API void pam_branch_edit_destroy(pam_branch_edit* edit);

/* ------------------------------------------------------------------ */
/* Gestures (§6 "Branch deformation", "Sculpting and Smoothing"):     */
/* begin -> update ... -> end (one undo step) or cancel (bit-exact)   */
/* ------------------------------------------------------------------ */

/* A gesture: one interactive edit of one mesh. begin does the analysis once
 * (segmentation, the affected vertices and their weights) and captures their
 * positions; every update writes them from those captured positions (never
 * accumulating error), costs O(affected vertices), allocates nothing and
 * writes no journal step; end commits exactly one journal step (joining an
 * open journal group of the caller's, if any); cancel restores every vertex
 * bit for bit. While a gesture is active, every call that takes the mesh as
 * a non-const pam_mesh* (edits, picks, journal undo/redo/groups, another
 * gesture) is refused with PAM_ERR_GROUP_STATE and changes nothing; calls
 * that read the mesh (const pam_mesh*) work and see the gesture's current
 * positions. A gesture is refused while a branch edit is open; should a
 * branch edit's copy made before the gesture place a clone meanwhile (a
 * connectivity change), the gesture's next call returns PAM_ERR_GROUP_STATE
 * and the gesture ends there, without an undo step, keeping the positions it
 * last wrote. Destroy the gesture before its mesh (destroy cancels an active
 * gesture); after end or cancel the handle only answers queries. One thread
 * at a time per mesh. */
typedef struct pam_gesture pam_gesture;

/* What a gesture does (pam_gesture_get_kind). */
typedef enum pam_gesture_kind {
    PAM_GESTURE_POSE = 0,        /* branch posing (pin, pivot, an affine transform) */
    PAM_GESTURE_SCULPT = 1,      /* displacement along the normals: bump (> 0) or dent (< 0) */
    PAM_GESTURE_SMOOTH_RIBS = 2, /* Laplacian smoothing along the rib loops */
    PAM_GESTURE_SMOOTH = 3,      /* umbrella smoothing with Taubin's volume compensation */
    PAM_GESTURE_CONTOUR = 4,     /* rib loops scaled about their centres (one or both sides) */
    PAM_GESTURE_PAT = 5          /* patting: each pat smooths the spot a little more */
} pam_gesture_kind;

/* pam_gesture_begin_brush_at's mode. */
typedef enum pam_brush_mode {
    PAM_BRUSH_DISPLACE = 0,    /* update_amount: model units at the centre, > 0 bump, < 0 dent */
    PAM_BRUSH_SMOOTH_RIBS = 1, /* update_amount: the fraction in [0, 1] at the centre */
    PAM_BRUSH_SMOOTH = 2       /* as SMOOTH_RIBS, over all neighbours, volume kept (Taubin) */
} pam_brush_mode;

/* pam_gesture_begin_pose_at's pin for "inferred from the pivot". */
#define PAM_GESTURE_INFERRED_PIN UINT32_MAX

typedef struct pam_gesture_options {
    size_t struct_size;
    /* Pose: turn the transition's rib loops against shearing (§6); default 1. */
    int rotate_ribs;
    /* Pose with an inferred pin: the pin loop lies this many pivot-loop radii
     * back along the skeleton, towards the larger side; default 2. */
    double inferred_pin_radii;
    /* Touch forms: how far (pixels) a touch may be from the vertex it picks;
     * default 40. */
    double pick_pixels;
    /* Smoothing brushes: iterations computed at begin (amount 1); default 3. */
    uint32_t smooth_iterations;
    /* Dynamic resolution at end, inside the gesture's one journal step:
     * spine or rib edges of the changed area longer than target_edge_length
     * get their region or co-region refined (§3.1), regions or co-regions
     * whose edges there are all shorter than min_edge_length are contracted
     * (0: none), at most resolution_rounds refinement rounds. 0 (default):
     * off. min_edge_length must be below target_edge_length / 2. */
    double target_edge_length;
    double min_edge_length;
    uint32_t resolution_rounds; /* default 16 */
    /* Patting: the fraction of the way to the smoothed shape each pat goes,
     * (0, 1]; default 0.35. */
    double pat_fraction;
    /* Contouring: scale only along the axis (projected into each loop's
     * plane) instead of uniformly; default 0. */
    int anisotropic;
    /* Contouring: the fall-off's reach along the skeleton (model units); 0
     * (default): 1.5 times the touched loop's mean radius. */
    double contour_reach;
    /* Sculpting with both fingers off the model: the centre loop is that of
     * the visible vertex nearest the fingers' midpoint within this many
     * pixels; 0 (default): the fingers' spread. */
    double contour_pick_pixels;
    /* Mirror mode: the same gesture also at the reflection across `mirror`
     * (pose, brushes, contour, pat), in the same undo step; there is no twin
     * when it would overlap the first (pam_gesture_result.mirrored). */
    int use_mirror;
    pam_plane mirror;
} pam_gesture_options;
PAM_API void pam_gesture_options_init(pam_gesture_options* options);

/* What end committed. With dynamic resolution, new vertices are
 * [first_new_vertex, first_new_vertex + new_vertices); a contraction
 * removes vertices and renumbers (renumbered 1: re-read ids and faces). */
typedef struct pam_gesture_result {
    size_t struct_size;
    uint32_t kind;            /* pam_gesture_kind */
    uint64_t moved_vertices;  /* vertices the gesture wrote (its affected set) */
    uint64_t updates;         /* updates applied between begin and end */
    uint32_t first_new_vertex;
    uint32_t new_vertices;
    uint64_t removed_vertices;
    uint32_t refined;         /* regions and co-regions refined */
    uint32_t contracted;      /* regions and co-regions contracted */
    int renumbered;
    int converged;            /* 0: an edge of the area is still longer than the target */
    int mirrored;             /* the mirrored twin was part of the gesture */
} pam_gesture_result;

/* Posing, touch form (§6 "Branch deformation"): the pivot is the visible
 * vertex nearest `pivot_touch` within options->pick_pixels, the pin that
 * nearest `pin_touch` (the long press; NULL: inferred from the pivot);
 * fingers[0..1] are the two fingers' first samples. Updates
 * (pam_gesture_update_touches) twist about the view vector, spread/gather
 * to scale and pan to translate, about the pivot's rib-loop centre; the
 * pin's far side never moves, the transition between the pin and pivot
 * loops falls off smoothly. options may be NULL. Cost: two picks, O(V)
 * segmentation and O(affected) captures. Errors (nothing changes, *out
 * untouched): PAM_ERR_INVALID_ARGUMENT (NULL out, mesh, camera,
 * pivot_touch or fingers; a singular camera or empty viewport; fingers
 * less than a pixel apart; pin and pivot on one rib loop; a pole; bad
 * options), PAM_ERR_NON_FINITE (a touch or camera entry), PAM_ERR_NOT_PAM
 * (no visible vertex under a touch; a pin loop that does not separate the
 * model), PAM_ERR_GROUP_STATE (a gesture or branch edit is active on the
 * mesh). */
PAM_API pam_status pam_gesture_begin_pose(pam_gesture** out, pam_mesh* mesh, const pam_camera* camera,
                                          const pam_touch* pin_touch, const pam_touch* pivot_touch,
                                          const pam_touch fingers[2], const pam_gesture_options* options);
/* Posing, 3D form: pin and pivot are non-pole vertices of different rib
 * loops (pin PAM_GESTURE_INFERRED_PIN: inferred); update with
 * pam_gesture_update_transform. Errors as the touch form, and
 * PAM_ERR_OUT_OF_RANGE for an id that is not a vertex. */
PAM_API pam_status pam_gesture_begin_pose_at(pam_gesture** out, pam_mesh* mesh, uint32_t pin, uint32_t pivot,
                                             const pam_gesture_options* options);
/* Sculpting, touch form (§6 "Sculpting and Smoothing"), chosen by what the
 * fingers touch (a ray cast each): both on the model, a bump/dent brush
 * (PAM_GESTURE_SCULPT) centred at the visible vertex under their midpoint,
 * reaching their spread: gathering (pam_gesture_update_touches) raises a
 * bump, spreading makes a dent. Both off the model, contouring
 * (PAM_GESTURE_CONTOUR) of the rib loop nearest their midpoint on screen,
 * both sides: spreading widens, gathering narrows the loops by the ratio
 * of the fingers' spread; one on and one off, the contour of the loop under
 * the model finger on the outside finger's side only. pam_gesture_get_kind
 * says which. Errors as pam_gesture_begin_pose (PAM_ERR_NOT_PAM when no
 * visible vertex is where one is needed). */
PAM_API pam_status pam_gesture_begin_sculpt(pam_gesture** out, pam_mesh* mesh, const pam_camera* camera,
                                            const pam_touch fingers[2], const pam_gesture_options* options);
/* A brush, 3D form: at non-pole vertex `centre` with reach `radius` (model
 * units; the vertices joined to the centre by rib and spine edges within
 * that distance, weight (1 - (d / radius)^2)^2), mode a pam_brush_mode;
 * update with pam_gesture_update_amount. Cost O(affected * valence), and
 * smoothing's O(iterations * affected). Errors: PAM_ERR_OUT_OF_RANGE,
 * PAM_ERR_INVALID_ARGUMENT (a pole, a radius not positive, a bad mode),
 * PAM_ERR_NON_FINITE, PAM_ERR_GROUP_STATE. */
PAM_API pam_status pam_gesture_begin_brush_at(pam_gesture** out, pam_mesh* mesh, uint32_t centre, double radius,
                                              int mode, const pam_gesture_options* options);

/* Patting, touch form (§6 "A patting gesture is used for smoothing"): the
 * spot is the visible vertex under `tap`, its reach radius_pixels on the
 * view plane there; after n pats (pam_gesture_update_pats) the spot is
 * 1 - (1 - options->pat_fraction)^n of the way to its smoothed shape
 * (umbrella smoothing, volume kept). Errors as pam_gesture_begin_pose, and
 * PAM_ERR_INVALID_ARGUMENT for radius_pixels not positive or a
 * pat_fraction outside (0, 1]. */
PAM_API pam_status pam_gesture_begin_pat(pam_gesture** out, pam_mesh* mesh, const pam_camera* camera,
                                         const pam_touch* tap, double radius_pixels,
                                         const pam_gesture_options* options);
/* Contouring, 3D form: the rib loop of non-pole vertex `loop_vertex` and
 * the loops within options->contour_reach along the skeleton, scaled about
 * their barycentres by pam_gesture_update_amount(scale) at the centre loop
 * (1: unchanged; > 0), falling off smoothly to 1 at the reach. side (NULL:
 * both sides): only vertices on that side of their loop move, smoothly
 * weighted to 0 at the perpendicular; axis (NULL: none): the direction of
 * anisotropic scaling (needed when options->anisotropic). Errors:
 * PAM_ERR_OUT_OF_RANGE, PAM_ERR_INVALID_ARGUMENT (a pole, a zero or missing
 * axis when anisotropic, a reach negative), PAM_ERR_NON_FINITE,
 * PAM_ERR_GROUP_STATE. Cost O(affected * valence + loops log loops). */
PAM_API pam_status pam_gesture_begin_contour_at(pam_gesture** out, pam_mesh* mesh, uint32_t loop_vertex,
                                                const double side[3], const double axis[3],
                                                const pam_gesture_options* options);

/* The fingers now (touch forms: pose, sculpt). Errors (nothing changes):
 * PAM_ERR_INVALID_ARGUMENT (NULL, fingers on one point, a gesture of a 3D
 * form), PAM_ERR_NON_FINITE (a sample), PAM_ERR_GROUP_STATE (the gesture has
 * ended). O(affected), allocates nothing. */
PAM_API pam_status pam_gesture_update_touches(pam_gesture* gesture, const pam_touch fingers[2]);
/* Pose, 3D form: matrix is a row-major 4x4 affine matrix [L t; 0 0 0 1] in
 * coordinates centred at the pivot loop's centre (identity: the begin
 * pose). Errors: PAM_ERR_NON_FINITE, PAM_ERR_INVALID_ARGUMENT (not affine,
 * det L <= 0, not a pose gesture), PAM_ERR_GROUP_STATE. O(affected). */
PAM_API pam_status pam_gesture_update_transform(pam_gesture* gesture, const double matrix[16]);
/* Brushes, 3D form: the amount (see pam_brush_mode); contour, 3D form:
 * the scale at the centre loop (> 0). Errors as above
 * (PAM_ERR_INVALID_ARGUMENT for a scale <= 0). */
PAM_API pam_status pam_gesture_update_amount(pam_gesture* gesture, double amount);
/* Patting: the number of pats so far (0: the begin shape). Errors:
 * PAM_ERR_INVALID_ARGUMENT (not a pat gesture), PAM_ERR_GROUP_STATE. */
PAM_API pam_status pam_gesture_update_pats(pam_gesture* gesture, uint32_t pats);

/* The gesture's kind (pam_gesture_kind) and whether it is still active. */
PAM_API pam_status pam_gesture_get_kind(int* out_kind, int* out_active, const pam_gesture* gesture);
/* The change stamp: it grows with every update and with cancel. O(1). */
PAM_API pam_status pam_gesture_get_stamp(uint64_t* out_stamp, const pam_gesture* gesture);
/* The vertices the gesture wrote after stamp `since` (0: since begin), for
 * re-uploading only those: their ids, positions (3 doubles) and unit
 * normals (3 doubles, area-weighted over each vertex's faces as they are
 * now; a vertex's unmoved neighbours keep the normals they had only up to
 * the moved faces' share, which the brushes' fall-off keeps small at the
 * border). Each buffer may be NULL; capacity counts vertices for all three;
 * *out_count (not NULL) receives the count, *out_stamp (may be NULL) the
 * stamp now, to pass as `since` next time. Query with NULL buffers.
 * PAM_ERR_BUFFER_TOO_SMALL (nothing written), PAM_ERR_GROUP_STATE (the
 * mesh's connectivity changed since begin: the ids are stale, e.g. after a
 * dynamic-resolution end). Cost O(changed * valence), independent of the
 * mesh size; no allocation. After cancel the restored vertices are listed. */
PAM_API pam_status pam_gesture_get_changed(uint32_t* out_ids, double* out_positions, double* out_normals,
                                           size_t capacity, size_t* out_count, uint64_t* out_stamp,
                                           const pam_gesture* gesture, uint64_t since);
/* Commit: exactly one journal step over the moved vertices (also when
 * nothing moved), holding the dynamic resolution's refinements and
 * contractions when options->target_edge_length is set (then the mesh may
 * gain, lose and renumber vertices: see pam_gesture_result). out_result
 * may be NULL. Errors: PAM_ERR_GROUP_STATE (the gesture is not active),
 * PAM_ERR_INVALID_ARGUMENT (out_result->struct_size): nothing changes and
 * the gesture stays active; should the resampling fail, the gesture is
 * cancelled (the mesh as at begin, bit for bit, no journal step) and its
 * status returned. O(affected log affected), plus the resampling's
 * O(area + new elements). */
PAM_API pam_status pam_gesture_end(pam_gesture_result* out_result, pam_gesture* gesture);
/* Restore the begin positions bit for bit; no journal step. A finished
 * gesture: no-op. O(affected). */
PAM_API pam_status pam_gesture_cancel(pam_gesture* gesture);
/* Cancels an active gesture, then frees it. NULL is a no-op. */
PAM_API void pam_gesture_destroy(pam_gesture* gesture);

/* A whole-mesh render buffer: every face as triangles (a triangle as is, a
 * quad split along its shorter diagonal: the triangulation of
 * pam_mesh_export_gltf), 3 vertex ids each; per vertex the unit
 * area-weighted normal (3 doubles; +z for a vertex whose faces have no
 * area) and, when out_colors is given, the colour of its skeleton node (3
 * doubles, linear RGB in [0, 1], the glTF export's COLOR_0). Positions are
 * pam_mesh_get_positions. Any buffer may be NULL; triangle_capacity counts
 * triangles, vertex_capacity vertices (normals and colours);
 * *out_triangle_count and *out_vertex_count (not NULL) receive the counts.
 * Query with NULL buffers. Errors: PAM_ERR_INVALID_ARGUMENT (NULL mesh or
 * counts), PAM_ERR_BUFFER_TOO_SMALL (nothing written), PAM_ERR_NOT_PAM
 * (colours of a mesh without labels). O(V + F). */
PAM_API pam_status pam_mesh_get_render_buffer(uint32_t* out_triangles, size_t triangle_capacity,
                                              size_t* out_triangle_count, double* out_normals, double* out_colors,
                                              size_t vertex_capacity, size_t* out_vertex_count,
                                              const pam_mesh* mesh);

#ifdef __cplusplus
}
#endif

#endif /* PAMESH_PAM_H */
