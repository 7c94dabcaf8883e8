/*
 * pam.i — the SWIG interface of the pamesh C ABI for Python.
 *
 * It wraps include/pam.h and nothing else: the generated module
 * `pamesh.capi` is a one-to-one mirror of the C functions, enums and structs.
 * The Pythonic API (`pamesh.Mesh`, exceptions, numpy arrays) is written in
 * pure Python on top of it; use this module directly only for what that
 * layer does not cover.
 *
 * Calling conventions of the mirror:
 *  - Every function returns its pam_status as an int. Out-parameters are not
 *    arguments: a call with out-parameters returns the list
 *    [status, out1, out2, ...] in the C order (pam_mesh** → a handle or None,
 *    size_t*, uint32_t* and pam_edge_kind* → int).
 *  - A buffer and its capacity are one Python argument: a C-contiguous object
 *    supporting the buffer protocol (a numpy array, bytearray, array.array)
 *    whose element type must match the C type exactly (float64 for double,
 *    uint32 for uint32_t, ...), or None for the C NULL. The capacity passed to
 *    C is derived from the buffer's length, so C can never write past it.
 *    Two buffers sharing one capacity (edges, skeleton nodes) are two
 *    arguments; the smaller capacity is passed. pam_mesh_set_positions
 *    takes (mesh, ids or None, positions), pam_mesh_incise (mesh, path)
 *    with path a uint32 buffer, and pam_mesh_cap_boundary's position is
 *    exactly 3 float64 or None.
 *  - Paths accept str, bytes and os.PathLike (file-system encoding).
 *  - Structs (options, counts, violations, journal info) are proxy classes;
 *    call the matching *_init function before use, as in C.
 *  - Handles are plain pointers, not owned by Python: as in C, a destroyed
 *    handle must not be used again. pamesh.Mesh is the safe owner.
 *
 * The module is built without -threads: the GIL is held during every call,
 * so calls on one handle from several Python threads are serialised, which
 * is what the one-handle-one-thread rule of pam.h requires.
 */
%module(package="pamesh") capi

%{
#include <stdint.h>
#include <string.h>
#include "pam.h"

/* Element classes a buffer's format character may belong to. */
#define PAMESH_FLOAT 'f'
#define PAMESH_UNSIGNED 'u'
#define PAMESH_SIGNED 'i'

/* Does the struct-module format string of a buffer describe one scalar of
 * class `kind` in native byte order? The size is checked separately through
 * Py_buffer.itemsize, which is authoritative for every prefix. */
static int pamesh_format_matches(const char* format, char kind) {
    const uint16_t probe = 1;
    const int little = *(const unsigned char*)&probe == 1;
    if (format == NULL) {
        /* PEP 3118: a NULL format means unsigned bytes. */
        return kind == PAMESH_UNSIGNED;
    }
    switch (format[0]) {
    case '@':
    case '=':
        ++format;
        break;
    case '<':
        if (!little) return 0;
        ++format;
        break;
    case '>':
    case '!':
        if (little) return 0;
        ++format;
        break;
    default:
        break;
    }
    if (format[0] == '\0' || format[1] != '\0') return 0;
    switch (kind) {
    case PAMESH_FLOAT:
        return strchr("efd", format[0]) != NULL;
    case PAMESH_UNSIGNED:
        return strchr("BHILQN", format[0]) != NULL;
    case PAMESH_SIGNED:
        return strchr("bhilqn", format[0]) != NULL;
    default:
        return 0;
    }
}

static const char* pamesh_kind_name(char kind, size_t itemsize) {
    switch (kind) {
    case PAMESH_FLOAT:
        return itemsize == 8 ? "float64" : "float";
    case PAMESH_UNSIGNED:
        return itemsize == 1 ? "uint8" : itemsize == 4 ? "uint32" : "unsigned";
    default:
        return itemsize == 4 ? "int32" : itemsize == 8 ? "int64" : "signed";
    }
}

/* Acquire `obj` as a C-contiguous buffer of `itemsize`-byte scalars of class
 * `kind` (writable when `writable`), holding a whole number of rows of `row`
 * scalars. None leaves view->obj NULL and *out_rows 0. On success returns 0
 * and stores the number of rows; on failure returns -1 with a TypeError or
 * ValueError set naming the argument. The caller releases the view with
 * pamesh_release_buffer, also after a failure. */
static int pamesh_get_buffer(PyObject* obj, Py_buffer* view, char kind, size_t itemsize,
                             int writable, size_t row, const char* what, size_t* out_rows) {
    size_t elements;
    *out_rows = 0;
    view->obj = NULL;
    view->buf = NULL;
    if (obj == Py_None) return 0;
    if (PyObject_GetBuffer(obj, view,
                           PyBUF_C_CONTIGUOUS | PyBUF_FORMAT | (writable ? PyBUF_WRITABLE : 0)) < 0) {
        view->obj = NULL;
        view->buf = NULL;
        PyErr_Clear();
        PyErr_Format(PyExc_TypeError,
                     "argument '%s' must be None or a C-contiguous%s buffer of %s, not %.100s",
                     what, writable ? ", writable" : "", pamesh_kind_name(kind, itemsize),
                     Py_TYPE(obj)->tp_name);
        return -1;
    }
    if ((size_t)view->itemsize != itemsize || !pamesh_format_matches(view->format, kind)) {
        PyErr_Format(PyExc_TypeError, "argument '%s' must hold %s elements, not format '%s'",
                     what, pamesh_kind_name(kind, itemsize),
                     view->format != NULL ? view->format : "B");
        return -1;
    }
    elements = (size_t)view->len / itemsize;
    if (elements % row != 0) {
        PyErr_Format(PyExc_ValueError,
                     "argument '%s' must hold a multiple of %zu elements, not %zu",
                     what, row, elements);
        return -1;
    }
    *out_rows = elements / row;
    return 0;
}

static void pamesh_release_buffer(Py_buffer* view) {
    if (view->obj != NULL) PyBuffer_Release(view);
}

/* Scalars per row of each output buffer that is passed with its own
 * capacity, by function and parameter. The capacity C receives counts rows
 * (vertices, edges, nodes, ...), so a missing entry here must be a compile
 * error rather than a silent guess: the typemaps paste these names. */
#define PAMESH_ROWS(function, parameter) PAMESH_ROWS_##function##__##parameter
#define PAMESH_ROWS_pam_mesh_get_positions__out_positions 3
#define PAMESH_ROWS_pam_mesh_get_faces__out_sizes 1
#define PAMESH_ROWS_pam_mesh_get_faces__out_indices 1
#define PAMESH_ROWS_pam_mesh_get_poles__out_poles 1
#define PAMESH_ROWS_pam_mesh_get_face_regions__out_regions 1
#define PAMESH_ROWS_pam_mesh_get_edges__out_kinds 1
#define PAMESH_ROWS_pam_mesh_get_region_kinds__out_kinds 1
#define PAMESH_ROWS_pam_mesh_get_face_coregions__out_coregions 1
#define PAMESH_ROWS_pam_mesh_get_edge_rib_loops__out_loops 1
#define PAMESH_ROWS_pam_skeleton_get_nodes__out_kinds 1
#define PAMESH_ROWS_pam_skeleton_get_arcs__out_nodes 2
#define PAMESH_ROWS_pam_skeleton_get_vertex_nodes__out_nodes 1
#define PAMESH_ROWS_pam_journal_get_undo_name__out_name 1
#define PAMESH_ROWS_pam_mesh_get_boundary_loops__out_sizes 1
#define PAMESH_ROWS_pam_mesh_get_boundary_loops__out_vertices 1
#define PAMESH_ROWS_pam_skeleton_get_adjacent_loops__out_loops 1
#define PAMESH_ROWS_pam_skeleton_get_branch__out_nodes 1
#define PAMESH_ROWS_pam_skeleton_get_branch__out_faces 1
#define PAMESH_ROWS_pam_skeleton_get_branch__out_vertices 1
#define PAMESH_ROWS_pam_skeleton_get_spine_chain__out_vertices 1
%}

%include "stdint.i"

/* ------------------------------------------------------------------ */
/* Out-parameters become extra return values                          */
/* ------------------------------------------------------------------ */

/* New handles. The Python layer owns them and calls pam_mesh_destroy. */
%typemap(in, numinputs=0) pam_mesh** out (pam_mesh* handle = NULL) {
    $1 = &handle;
}
%typemap(argout) pam_mesh** out {
    %append_output(handle$argnum != NULL
                       ? SWIG_NewPointerObj(SWIG_as_voidptr(handle$argnum), $descriptor(pam_mesh*), 0)
                       : SWIG_Py_Void());
}
%apply pam_mesh** out { pam_mesh** out_piece };

%typemap(in, numinputs=0) size_t* PAMESH_OUT_SIZE (size_t value = 0) {
    $1 = &value;
}
%typemap(argout) size_t* PAMESH_OUT_SIZE {
    %append_output(PyLong_FromSize_t(value$argnum));
}
%apply size_t* PAMESH_OUT_SIZE { size_t* out_count, size_t* out_face_count,
                                 size_t* out_index_count, size_t* out_length,
                                 size_t* out_new_vertex_count, size_t* out_loop_count,
                                 size_t* out_vertex_count, size_t* out_node_count };

%typemap(in, numinputs=0) uint32_t* PAMESH_OUT_ID (uint32_t value = 0) {
    $1 = &value;
}
%typemap(argout) uint32_t* PAMESH_OUT_ID {
    %append_output(PyLong_FromUnsignedLong((unsigned long)value$argnum));
}
%apply uint32_t* PAMESH_OUT_ID { uint32_t* out_edge, uint32_t* out_first_new_vertex,
                                uint32_t* out_pole, uint32_t* out_loop };

%typemap(in, numinputs=0) pam_edge_kind* out (pam_edge_kind value = PAM_EDGE_RIB) {
    $1 = &value;
}
%typemap(argout) pam_edge_kind* out {
    %append_output(PyLong_FromLong((long)value$argnum));
}

/* ------------------------------------------------------------------ */
/* Output buffers with their capacity                                 */
/* ------------------------------------------------------------------ */

%define PAMESH_OUT_BUFFER(CTYPE, KIND)
%typemap(in) (CTYPE* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, KIND, sizeof(CTYPE), 1,
                          PAMESH_ROWS($symname, $1_name), "$1_name", &rows) < 0) SWIG_fail;
    $1 = ($1_ltype)view.buf;
    $2 = rows;
}
%typemap(arginit) (CTYPE* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) {
    view$argnum.obj = NULL;
}
%typemap(freearg) (CTYPE* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) {
    pamesh_release_buffer(&view$argnum);
}
%enddef

PAMESH_OUT_BUFFER(double, PAMESH_FLOAT)
PAMESH_OUT_BUFFER(uint32_t, PAMESH_UNSIGNED)
PAMESH_OUT_BUFFER(int32_t, PAMESH_SIGNED)
PAMESH_OUT_BUFFER(uint8_t, PAMESH_UNSIGNED)
PAMESH_OUT_BUFFER(char, PAMESH_UNSIGNED)

%apply (double* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) {
    (double* out_positions, size_t capacity)
};
%apply (uint32_t* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) {
    (uint32_t* out_sizes, size_t face_capacity),
    (uint32_t* out_indices, size_t index_capacity),
    (uint32_t* out_poles, size_t capacity),
    (uint32_t* out_regions, size_t capacity),
    (uint32_t* out_coregions, size_t capacity),
    (uint32_t* out_nodes, size_t capacity),
    (uint32_t* out_sizes, size_t loop_capacity),
    (uint32_t* out_vertices, size_t vertex_capacity),
    (uint32_t* out_loops, size_t capacity),
    (uint32_t* out_nodes, size_t node_capacity),
    (uint32_t* out_faces, size_t face_capacity),
    (uint32_t* out_vertices, size_t capacity)
};
%apply (uint8_t* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) { (uint8_t* out_kinds, size_t capacity) };
%apply (int32_t* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) { (int32_t* out_loops, size_t capacity) };
%apply (char* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) { (char* out_name, size_t capacity) };

/* pam_mesh_get_boundary_loops, pam_skeleton_get_branch and
 * pam_skeleton_get_spine_chain give out_vertices its own capacity, so they
 * take the multi-argument typemaps above (SWIG matches the longest parameter
 * sequence first), not the shared-row out_vertices typemap below, which
 * belongs to pam_mesh_get_edges. */

/* Two buffers sharing one capacity in rows (pam_mesh_get_edges,
 * pam_skeleton_get_nodes). The first buffer has its own typemap, the kinds
 * buffer brings the capacity, and a check typemap, which runs after every
 * argument is converted, lowers the capacity to the smaller of the two
 * buffers given. */
%define PAMESH_OUT_ROWS(CTYPE, KIND, ROW, NAME)
%typemap(in) CTYPE* NAME (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, KIND, sizeof(CTYPE), 1, ROW, "NAME", &rows) < 0)
        SWIG_fail;
    $1 = ($1_ltype)view.buf;
}
%typemap(arginit) CTYPE* NAME {
    view$argnum.obj = NULL;
}
%typemap(freearg) CTYPE* NAME {
    pamesh_release_buffer(&view$argnum);
}
%typemap(check) (CTYPE* NAME, uint8_t* out_kinds, size_t capacity) {
    if ($1 != NULL && ($2 == NULL || rows$argnum < $3)) $3 = rows$argnum;
}
%enddef

PAMESH_OUT_ROWS(uint32_t, PAMESH_UNSIGNED, 2, out_vertices)
PAMESH_OUT_ROWS(double, PAMESH_FLOAT, 3, out_positions)

/* ------------------------------------------------------------------ */
/* Input buffers                                                      */
/* ------------------------------------------------------------------ */

%define PAMESH_IN_BUFFER(CTYPE, KIND, ROW, NAME, COUNT)
%typemap(in) (const CTYPE* NAME, size_t COUNT) (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, KIND, sizeof(CTYPE), 0, ROW, "NAME", &rows) < 0)
        SWIG_fail;
    $1 = ($1_ltype)view.buf;
    $2 = rows;
}
%typemap(arginit) (const CTYPE* NAME, size_t COUNT) {
    view$argnum.obj = NULL;
}
%typemap(freearg) (const CTYPE* NAME, size_t COUNT) {
    pamesh_release_buffer(&view$argnum);
}
%enddef

/* The same with the count first, as pam_mesh_set_positions has it. */
%define PAMESH_IN_BUFFER_REVERSED(CTYPE, KIND, ROW, NAME, COUNT)
%typemap(in) (size_t COUNT, const CTYPE* NAME) (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, KIND, sizeof(CTYPE), 0, ROW, "NAME", &rows) < 0)
        SWIG_fail;
    $1 = rows;
    $2 = ($2_ltype)view.buf;
}
%typemap(arginit) (size_t COUNT, const CTYPE* NAME) {
    view$argnum.obj = NULL;
}
%typemap(freearg) (size_t COUNT, const CTYPE* NAME) {
    pamesh_release_buffer(&view$argnum);
}
%enddef

PAMESH_IN_BUFFER(double, PAMESH_FLOAT, 3, positions, vertex_count)
PAMESH_IN_BUFFER(uint32_t, PAMESH_UNSIGNED, 1, face_sizes, face_count)
PAMESH_IN_BUFFER(uint32_t, PAMESH_UNSIGNED, 1, face_indices, index_count)

/* pam_mesh_incise: the path's vertex ids, uint32, its length from the buffer. */
PAMESH_IN_BUFFER(uint32_t, PAMESH_UNSIGNED, 1, path, path_count)

/* pam_mesh_set_positions(mesh, ids, count, positions): Python passes
 * (mesh, ids or None, positions). count is the number of position rows; ids,
 * when given, must name exactly that many vertices (checked once both
 * arguments are converted, so C never reads past either buffer). */
%typemap(in) const uint32_t* ids (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, PAMESH_UNSIGNED, sizeof(uint32_t), 0, 1, "ids", &rows) < 0)
        SWIG_fail;
    $1 = ($1_ltype)view.buf;
}
%typemap(arginit) const uint32_t* ids {
    view$argnum.obj = NULL;
}
%typemap(freearg) const uint32_t* ids {
    pamesh_release_buffer(&view$argnum);
}
PAMESH_IN_BUFFER_REVERSED(double, PAMESH_FLOAT, 3, positions, count)
%typemap(check) (const uint32_t* ids, size_t count, const double* positions) {
    if ($1 != NULL && rows$argnum != $2) {
        PyErr_Format(PyExc_ValueError, "%zu ids but %zu positions", rows$argnum, $2);
        SWIG_fail;
    }
}

/* The 4x4 row-major matrix of pam_mesh_transform: exactly 16 float64 (or None). */
%typemap(in) const double matrix[16] (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, PAMESH_FLOAT, sizeof(double), 0, 16, "matrix", &rows) < 0)
        SWIG_fail;
    if (view.obj != NULL && rows != 1) {
        PyErr_SetString(PyExc_ValueError, "argument 'matrix' must be None or hold exactly 16 float64");
        SWIG_fail;
    }
    $1 = ($1_ltype)view.buf;
}
%typemap(arginit) const double matrix[16] {
    view$argnum.obj = NULL;
}
%typemap(freearg) const double matrix[16] {
    pamesh_release_buffer(&view$argnum);
}

/* The pole position of pam_mesh_cap_boundary: exactly 3 float64, or None
 * for the C NULL (the loop's centroid). */
%typemap(in) const double* position (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, PAMESH_FLOAT, sizeof(double), 0, 3, "position", &rows) < 0)
        SWIG_fail;
    if (view.obj != NULL && rows != 1) {
        PyErr_SetString(PyExc_ValueError, "argument 'position' must be None or hold exactly 3 float64");
        SWIG_fail;
    }
    $1 = ($1_ltype)view.buf;
}
%typemap(arginit) const double* position {
    view$argnum.obj = NULL;
}
%typemap(freearg) const double* position {
    pamesh_release_buffer(&view$argnum);
}

/* The query point of pam_skeleton_find_nearest_loop: exactly 3 float64 (or None). */
%typemap(in) const double point[3] (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, PAMESH_FLOAT, sizeof(double), 0, 3, "point", &rows) < 0)
        SWIG_fail;
    if (view.obj != NULL && rows != 1) {
        PyErr_SetString(PyExc_ValueError, "argument 'point' must be None or hold exactly 3 float64");
        SWIG_fail;
    }
    $1 = ($1_ltype)view.buf;
}
%typemap(arginit) const double point[3] {
    view$argnum.obj = NULL;
}
%typemap(freearg) const double point[3] {
    pamesh_release_buffer(&view$argnum);
}

/* File paths: str, bytes or os.PathLike, encoded like the os module does. */
%typemap(in) const char* path (PyObject* encoded = NULL) {
    if ($input == Py_None) {
        $1 = NULL;
    } else {
        if (!PyUnicode_FSConverter($input, &encoded)) SWIG_fail;
        $1 = PyBytes_AS_STRING(encoded);
    }
}
%typemap(freearg) const char* path {
    Py_XDECREF(encoded$argnum);
}

/* ------------------------------------------------------------------ */
/* Structs                                                            */
/* ------------------------------------------------------------------ */

/* Violations are filled by the library; Python only reads them. */
%immutable pam_violation::rule;
%immutable pam_violation::element;
%immutable pam_violation::ids;
%immutable pam_violation::message;
%typemap(out) int64_t ids[ANY] {
    size_t i;
    $result = PyTuple_New($1_dim0);
    if ($result == NULL) SWIG_fail;
    for (i = 0; i < $1_dim0; ++i) {
        PyObject* item = PyLong_FromLongLong((long long)$1[i]);
        if (item == NULL) {
            Py_DECREF($result);
            $result = NULL;
            SWIG_fail;
        }
        PyTuple_SET_ITEM($result, (Py_ssize_t)i, item);
    }
}

%include "pam.h"
