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
 *  - Conversion (pam_convert_run, pam_convert_run_file, pam_field_compute):
 *    pam_convert_options is a proxy whose scalar members are set as usual
 *    (axis as a sequence of 3 numbers). Its pointer members are Python
 *    attributes the proxy keeps a reference to: constraint_vertices (uint32)
 *    and constraint_values (float64), equally long (constraint_count is
 *    their length), field_values (float64, one per vertex) and progress, a
 *    callable progress(stage: int, fraction: float) whose true result
 *    cancels (PAM_ERR_CANCELLED). An exception raised by progress cancels
 *    the call too, and the wrapper raises it instead of returning a status.
 *    Ctrl-C during a conversion cancels it and raises KeyboardInterrupt.
 *    pam_convert_run_file refuses field_values (the call cannot bound them by
 *    the file's vertex count). A pam_convert_report whose struct_size is 0
 *    gets the size this module was built with.
 *  - pam_triangles_read(out_positions, out_triangles, path): float64 and
 *    uint32 rows of 3 (or None to query); returns [status, vertices,
 *    triangles].
 *  - pam_example_create_creature(out_positions, out_triangles, out_tips, legs,
 *    resolution): positions float64 and triangles uint32 in rows of 3 (or
 *    None); out_tips (None or float64) must hold legs + 2 rows of 3.
 *
 *  - Rigs (§5): pam_rig_create(mesh, options) returns [status, rig]; the
 *    rig is a plain pointer like a mesh handle (pamesh.Rig owns it).
 *    pam_rig_get_counts(rig) returns [status, joints, vertices].
 *    pam_rig_get_joints(out_positions, out_parents, out_nodes, rig) takes
 *    float64 rows of 3, int32 and uint32 buffers (or None), passes the
 *    smallest row count as the capacity and returns [status, joints];
 *    pam_rig_get_weights(out_joints, out_weights, rig) takes uint32 and
 *    float64 rows of 4 and returns [status, vertices];
 *    pam_rig_pose(out_positions, rig, rotations) takes float64 rows of 3
 *    out and rows of 4 (w, x, y, z) in and returns [status, vertices]. pam_gltf_options.rig is set from a
 *    rig pointer (or None); the proxy does not keep the rig alive, so keep
 *    a reference until the export has returned.
 *  - The kept source: pam_mesh_set_source(mesh, positions, triangles) with
 *    None, None to clear it; pam_mesh_get_source_counts(mesh) returns
 *    [status, vertices, triangles]; pam_mesh_get_source(out_positions,
 *    out_triangles, mesh) takes float64 and uint32 rows of 3 (or None) and
 *    returns [status, vertices, triangles].
 *  - Quad meshes: pam_quad_mesh_create(mesh, options) returns [status,
 *    quads] (free with pam_quad_mesh_destroy); pam_quad_mesh_get_counts(quads)
 *    returns [status, vertices, faces, indices];
 *    pam_quad_mesh_get_positions(out_positions, quads) returns [status,
 *    vertices]; pam_quad_mesh_get_faces(out_sizes, out_indices, quads)
 *    returns [status, faces, indices]; pam_quad_mesh_save(quads, path).
 *
 * Threads: the GIL is held during every call, so calls on one handle from
 * several Python threads are serialised, which is what the
 * one-handle-one-thread rule of pam.h requires. The exceptions are the calls
 * that touch no existing handle and may run long — the conversion calls,
 * pam_field_compute_harmonic and pam_example_create_creature: they release the GIL, so
 * other Python threads run meanwhile, and the progress trampoline takes it
 * back (PyGILState_Ensure) to call into Python. pam_mesh_subdivide_polar
 * can run long at high levels too, but it edits a handle, so it keeps the
 * GIL like every other call on a handle.
 */
%module(package="pamesh", threads="1") capi

/* Every wrapped function and struct gets a docstring with its C signature
 * and Python types (help(pamesh.capi.pam_mesh_refit)); pam.h explains
 * each call. */
%feature("autodoc", "2");

/* GIL released only where listed (see above). */
%nothread;
%thread pam_convert_run;
%thread pam_convert_run_file;
%thread pam_field_compute;
%thread pam_field_find_constraints;
%thread pam_field_compute_harmonic;
%thread pam_example_create_creature;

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

/* Scalars per row of each output buffer with a capacity (its own, or one
 * shared with a second buffer), by function and parameter. The capacity C
 * receives counts rows (vertices, edges, nodes, ...), so a missing entry
 * here must be a compile error rather than a silent guess: the typemaps
 * paste these names. */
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
#define PAMESH_ROWS_pam_mesh_get_edges__out_vertices 2
#define PAMESH_ROWS_pam_skeleton_get_nodes__out_positions 3
#define PAMESH_ROWS_pam_field_compute_harmonic__out_values 1
#define PAMESH_ROWS_pam_field_compute_coordinate__out_values 1
#define PAMESH_ROWS_pam_field_compute__out_values 1
#define PAMESH_ROWS_pam_field_find_constraints__out_vertices 1
#define PAMESH_ROWS_pam_field_find_constraints__out_values 1
#define PAMESH_ROWS_pam_example_create_creature__out_positions 3
#define PAMESH_ROWS_pam_example_create_creature__out_triangles 3
#define PAMESH_ROWS_pam_triangles_read__out_positions 3
#define PAMESH_ROWS_pam_triangles_read__out_triangles 3
#define PAMESH_ROWS_pam_mesh_get_source__out_positions 3
#define PAMESH_ROWS_pam_mesh_get_source__out_triangles 3
#define PAMESH_ROWS_pam_rig_get_joints__out_positions 3
#define PAMESH_ROWS_pam_rig_get_joints__out_parents 1
#define PAMESH_ROWS_pam_rig_get_joints__out_nodes 1
#define PAMESH_ROWS_pam_rig_get_weights__out_joints 4
#define PAMESH_ROWS_pam_rig_get_weights__out_weights 4
#define PAMESH_ROWS_pam_rig_pose__out_positions 3
#define PAMESH_ROWS_pam_quad_mesh_get_positions__out_positions 3
#define PAMESH_ROWS_pam_quad_mesh_get_faces__out_sizes 1
#define PAMESH_ROWS_pam_quad_mesh_get_faces__out_indices 1
#define PAMESH_ROWS_pam_branch_edit_get_vertices__out_vertices 1
#define PAMESH_ROWS_pam_gesture_get_changed__out_ids 1
#define PAMESH_ROWS_pam_gesture_get_changed__out_positions 3
#define PAMESH_ROWS_pam_gesture_get_changed__out_normals 3
#define PAMESH_ROWS_pam_mesh_get_render_buffer__out_triangles 3
#define PAMESH_ROWS_pam_mesh_get_render_buffer__out_normals 3
#define PAMESH_ROWS_pam_mesh_get_render_buffer__out_colors 3

/* --- conversion: options with Python-held arrays and a progress callback --- */

/* Everything one conversion call holds: the options copy C reads (first
 * member, so a pointer to it is a pointer to the whole record), the views of
 * the arrays it points into, the Python callback, and an exception the
 * callback raised, kept until the call has returned. */
typedef struct pamesh_convert_call {
    pam_convert_options options;
    Py_buffer constraint_vertices, constraint_values, field_values;
    size_t field_rows;
    PyObject* progress;
    PyObject* error_type;
    PyObject* error_value;
    PyObject* error_traceback;
} pamesh_convert_call;

static void pamesh_convert_call_clear(pamesh_convert_call* call) {
    memset(call, 0, sizeof(*call));
}

/* Stash the exception in flight, to be raised once C has returned. */
static void pamesh_convert_call_fetch(pamesh_convert_call* call) {
    if (call->error_type != NULL) {
        PyErr_Clear();
        return;
    }
#if PY_VERSION_HEX >= 0x030C0000
    call->error_value = PyErr_GetRaisedException();
    call->error_type = call->error_value != NULL ? (PyObject*)Py_TYPE(call->error_value) : NULL;
    Py_XINCREF(call->error_type);
#else
    PyErr_Fetch(&call->error_type, &call->error_value, &call->error_traceback);
    PyErr_NormalizeException(&call->error_type, &call->error_value, &call->error_traceback);
#endif
}

/* pam_progress_fn for every wrapped conversion. The wrapper may have
 * released the GIL around the C call, so take it for the Python work. An
 * exception (from the callback, from the truth test of its result, or a
 * pending signal such as Ctrl-C) cancels; later calls cancel at once. */
static int pamesh_progress_trampoline(pam_convert_stage stage, double fraction, void* user) {
    pamesh_convert_call* call = (pamesh_convert_call*)user;
    PyGILState_STATE gil;
    int cancel = 0;
    gil = PyGILState_Ensure();
    if (call->error_type != NULL) {
        cancel = 1;
    } else if (PyErr_CheckSignals() < 0) {
        pamesh_convert_call_fetch(call);
        cancel = 1;
    } else if (call->progress != NULL) {
        PyObject* result = PyObject_CallFunction(call->progress, "id", (int)stage, fraction);
        if (result == NULL) {
            pamesh_convert_call_fetch(call);
            cancel = 1;
        } else {
            const int truth = PyObject_IsTrue(result);
            Py_DECREF(result);
            if (truth < 0) {
                pamesh_convert_call_fetch(call);
                cancel = 1;
            } else {
                cancel = truth;
            }
        }
    }
    PyGILState_Release(gil);
    return cancel;
}

/* An attribute of the options proxy, None when absent; a new reference,
 * NULL with an exception set on failure. */
static PyObject* pamesh_held(PyObject* options, const char* name) {
    PyObject* value = PyObject_GetAttrString(options, name);
    if (value == NULL && PyErr_ExceptionMatches(PyExc_AttributeError)) {
        PyErr_Clear();
        Py_INCREF(Py_None);
        return Py_None;
    }
    return value;
}

/* Fill `call` from the Python argument: None (the defaults) or a
 * pam_convert_options proxy with its held arrays and callback. Returns 0,
 * or -1 with an exception set; pamesh_convert_call_end releases whatever
 * was acquired either way. */
static int pamesh_convert_call_begin(pamesh_convert_call* call, PyObject* input, swig_type_info* type) {
    PyObject* value;
    size_t vertex_rows = 0, value_rows = 0;
    int failed;
    if (input == Py_None) {
        pam_convert_options_init(&call->options);
    } else {
        void* pointer = NULL;
        if (!SWIG_IsOK(SWIG_ConvertPtr(input, &pointer, type, 0)) || pointer == NULL) {
            PyErr_Format(PyExc_TypeError, "argument 'options' must be None or a pam_convert_options, not %.100s",
                         Py_TYPE(input)->tp_name);
            return -1;
        }
        call->options = *(const pam_convert_options*)pointer;
        call->options.constraint_vertices = NULL;
        call->options.constraint_values = NULL;
        call->options.constraint_count = 0;
        call->options.field_values = NULL;

        if ((value = pamesh_held(input, "constraint_vertices")) == NULL) return -1;
        failed = pamesh_get_buffer(value, &call->constraint_vertices, PAMESH_UNSIGNED, sizeof(uint32_t), 0, 1,
                                   "constraint_vertices", &vertex_rows);
        Py_DECREF(value);
        if (failed < 0) return -1;
        if ((value = pamesh_held(input, "constraint_values")) == NULL) return -1;
        failed = pamesh_get_buffer(value, &call->constraint_values, PAMESH_FLOAT, sizeof(double), 0, 1,
                                   "constraint_values", &value_rows);
        Py_DECREF(value);
        if (failed < 0) return -1;
        if (vertex_rows != value_rows) {
            PyErr_Format(PyExc_ValueError, "%zu constraint_vertices but %zu constraint_values", vertex_rows,
                         value_rows);
            return -1;
        }
        call->options.constraint_vertices = (const uint32_t*)call->constraint_vertices.buf;
        call->options.constraint_values = (const double*)call->constraint_values.buf;
        call->options.constraint_count = vertex_rows;

        if ((value = pamesh_held(input, "field_values")) == NULL) return -1;
        failed = pamesh_get_buffer(value, &call->field_values, PAMESH_FLOAT, sizeof(double), 0, 1, "field_values",
                                   &call->field_rows);
        Py_DECREF(value);
        if (failed < 0) return -1;
        call->options.field_values = (const double*)call->field_values.buf;

        if ((value = pamesh_held(input, "progress")) == NULL) return -1;
        if (value == Py_None) {
            Py_DECREF(value);
        } else if (!PyCallable_Check(value)) {
            PyErr_Format(PyExc_TypeError, "options.progress must be None or callable, not %.100s",
                         Py_TYPE(value)->tp_name);
            Py_DECREF(value);
            return -1;
        } else {
            call->progress = value; /* the reference is the call's */
        }
    }
    /* Always through the trampoline, so Ctrl-C cancels a long conversion. */
    call->options.progress = pamesh_progress_trampoline;
    call->options.progress_user = call;
    return 0;
}

/* After the C call: raise the callback's exception, if any (1), else 0. */
static int pamesh_convert_call_raise(pamesh_convert_call* call) {
    if (call->error_type == NULL) return 0;
#if PY_VERSION_HEX >= 0x030C0000
    Py_CLEAR(call->error_type);
    PyErr_SetRaisedException(call->error_value);
#else
    PyErr_Restore(call->error_type, call->error_value, call->error_traceback);
    call->error_type = NULL;
#endif
    call->error_value = NULL;
    call->error_traceback = NULL;
    return 1;
}

static void pamesh_convert_call_end(pamesh_convert_call* call) {
    pamesh_release_buffer(&call->constraint_vertices);
    pamesh_release_buffer(&call->constraint_values);
    pamesh_release_buffer(&call->field_values);
    Py_CLEAR(call->progress);
    Py_CLEAR(call->error_type);
    Py_CLEAR(call->error_value);
    Py_CLEAR(call->error_traceback);
}

/* --- refit and polar subdivision: options with a pam_fraction_fn --------- */

/* One refit or subdivision call: the options copy C reads and the Python
 * callback (the proxy's held `progress`), with the exception it raised kept
 * until the call has returned. The GIL is held through these calls (they
 * edit a handle); the trampoline still takes it the documented way. */
typedef struct pamesh_fraction_call {
    union {
        pam_refit_options refit;
        pam_subdivide_options subdivide;
    } options;
    PyObject* progress;
    PyObject* error;
} pamesh_fraction_call;

static int pamesh_fraction_trampoline(double fraction, void* user) {
    pamesh_fraction_call* call = (pamesh_fraction_call*)user;
    PyGILState_STATE gil = PyGILState_Ensure();
    int cancel = 1;
    if (call->error == NULL) {
        PyObject* result = PyObject_CallFunction(call->progress, "d", fraction);
        const int truth = result != NULL ? PyObject_IsTrue(result) : -1;
        Py_XDECREF(result);
        if (truth < 0) {
            PyObject *type, *value, *traceback;
            PyErr_Fetch(&type, &value, &traceback);
            PyErr_NormalizeException(&type, &value, &traceback);
            if (traceback != NULL) PyException_SetTraceback(value, traceback);
            Py_XDECREF(type);
            Py_XDECREF(traceback);
            call->error = value;
        } else {
            cancel = truth;
        }
    }
    PyGILState_Release(gil);
    return cancel;
}

/* Copies the options proxy `input` (not None) of `size` bytes into `out`
 * and takes its held progress callable. 0, or -1 with an exception set. */
static int pamesh_fraction_call_begin(pamesh_fraction_call* call, PyObject* input, swig_type_info* type,
                                      void* out, size_t size) {
    void* pointer = NULL;
    PyObject* value;
    if (!SWIG_IsOK(SWIG_ConvertPtr(input, &pointer, type, 0)) || pointer == NULL) {
        PyErr_Format(PyExc_TypeError, "argument 'options' must be None or a %.100s, not %.100s",
                     type->str, Py_TYPE(input)->tp_name);
        return -1;
    }
    memcpy(out, pointer, size);
    if ((value = pamesh_held(input, "progress")) == NULL) return -1;
    if (value == Py_None) {
        Py_DECREF(value);
    } else if (!PyCallable_Check(value)) {
        PyErr_Format(PyExc_TypeError, "options.progress must be None or callable, not %.100s",
                     Py_TYPE(value)->tp_name);
        Py_DECREF(value);
        return -1;
    } else {
        call->progress = value; /* the reference is the call's */
    }
    return 0;
}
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

/* New quad meshes. The Python layer frees them with pam_quad_mesh_destroy. */
%typemap(in, numinputs=0) pam_quad_mesh** out (pam_quad_mesh* handle = NULL) {
    $1 = &handle;
}
%typemap(argout) pam_quad_mesh** out {
    %append_output(handle$argnum != NULL
                       ? SWIG_NewPointerObj(SWIG_as_voidptr(handle$argnum), $descriptor(pam_quad_mesh*), 0)
                       : SWIG_Py_Void());
}

/* New rigs. The Python layer (pamesh.Rig) owns them and calls pam_rig_destroy. */
%typemap(in, numinputs=0) pam_rig** out (pam_rig* handle = NULL) {
    $1 = &handle;
}
%typemap(argout) pam_rig** out {
    %append_output(handle$argnum != NULL
                       ? SWIG_NewPointerObj(SWIG_as_voidptr(handle$argnum), $descriptor(pam_rig*), 0)
                       : SWIG_Py_Void());
}

%typemap(in, numinputs=0) size_t* PAMESH_OUT_SIZE (size_t value = 0) {
    $1 = &value;
}
%typemap(argout) size_t* PAMESH_OUT_SIZE {
    %append_output(PyLong_FromSize_t(value$argnum));
}
%apply size_t* PAMESH_OUT_SIZE { size_t* out_count, size_t* out_face_count,
                                 size_t* out_index_count, size_t* out_length,
                                 size_t* out_new_vertex_count, size_t* out_loop_count,
                                 size_t* out_vertex_count, size_t* out_node_count,
                                 size_t* out_triangle_count, size_t* out_joint_count };

%typemap(in, numinputs=0) uint32_t* PAMESH_OUT_ID (uint32_t value = 0) {
    $1 = &value;
}
%typemap(argout) uint32_t* PAMESH_OUT_ID {
    %append_output(PyLong_FromUnsignedLong((unsigned long)value$argnum));
}
%apply uint32_t* PAMESH_OUT_ID { uint32_t* out_edge, uint32_t* out_first_new_vertex,
                                uint32_t* out_pole, uint32_t* out_loop, uint32_t* out_removed };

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
%define PAMESH_OUT_ROWS(CTYPE, KIND, NAME)
%typemap(in) CTYPE* NAME (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, KIND, sizeof(CTYPE), 1, PAMESH_ROWS($symname, NAME), "NAME", &rows) < 0)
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

PAMESH_OUT_ROWS(uint32_t, PAMESH_UNSIGNED, out_vertices)
PAMESH_OUT_ROWS(double, PAMESH_FLOAT, out_positions)

/* pam_field_find_constraints: vertices and values share one capacity. */
%apply (double* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) { (double* out_values, size_t capacity) };
%typemap(check) (uint32_t* out_vertices, double* out_values, size_t capacity) {
    if ($1 != NULL && ($2 == NULL || rows$argnum < $3)) $3 = rows$argnum;
}

/* pam_rig_get_weights(out_joints, out_weights, capacity): rows of 4, one
 * capacity in vertices, the smaller of the two buffers given. */
PAMESH_OUT_ROWS(uint32_t, PAMESH_UNSIGNED, out_joints)
%apply (double* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) { (double* out_weights, size_t capacity) };
%typemap(check) (uint32_t* out_joints, double* out_weights, size_t capacity) {
    if ($1 != NULL && ($2 == NULL || rows$argnum < $3)) $3 = rows$argnum;
}

/* pam_rig_get_joints(out_positions, out_parents, out_nodes, capacity): three
 * buffers (rows of 3, 1 and 1) sharing one capacity in joints. out_nodes
 * brings the capacity through the (out_nodes, capacity) typemap; the check
 * lowers it to the smallest buffer given. The rows of out_positions and
 * out_parents are the typemap locals of arguments 1 and 2, the positions
 * these parameters have in pam_rig_get_joints (the only function with this
 * parameter sequence). */
PAMESH_OUT_ROWS(int32_t, PAMESH_SIGNED, out_parents)
%typemap(check) (double* out_positions, int32_t* out_parents, uint32_t* out_nodes, size_t capacity) {
    size_t cap = (size_t)-1;
    if ($3 != NULL) cap = $4;
    if ($1 != NULL && rows1 < cap) cap = rows1;
    if ($2 != NULL && rows2 < cap) cap = rows2;
    $4 = cap == (size_t)-1 ? 0 : cap;
}

/* pam_mesh_get_source: positions with their own
 * capacity in vertices (the triangles, sizes and indices buffers reuse the
 * typemaps above). */
%apply (double* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) { (double* out_positions, size_t vertex_capacity) };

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

/* pam_rig_pose: quaternions (w, x, y, z) as float64 rows of 4, their count
 * from the buffer. */
PAMESH_IN_BUFFER(double, PAMESH_FLOAT, 4, rotations, joint_count)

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
/* Scalar fields and conversion (§4)                                  */
/* ------------------------------------------------------------------ */

/* Triangle meshes: triangles as uint32 rows of 3, their count from the buffer. */
PAMESH_IN_BUFFER(uint32_t, PAMESH_UNSIGNED, 3, triangles, triangle_count)

/* pam_field_compute_harmonic(..., constraint_vertices, constraint_values, count):
 * Python passes the two arrays (uint32 and float64, equally long); the
 * count is their length. */
%typemap(in) const uint32_t* constraint_vertices (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, PAMESH_UNSIGNED, sizeof(uint32_t), 0, 1, "constraint_vertices",
                          &rows) < 0)
        SWIG_fail;
    $1 = ($1_ltype)view.buf;
}
%typemap(arginit) const uint32_t* constraint_vertices {
    view$argnum.obj = NULL;
}
%typemap(freearg) const uint32_t* constraint_vertices {
    pamesh_release_buffer(&view$argnum);
}
PAMESH_IN_BUFFER(double, PAMESH_FLOAT, 1, constraint_values, constraint_count)
%typemap(check) (const uint32_t* constraint_vertices, const double* constraint_values, size_t constraint_count) {
    if (rows$argnum != $3) {
        PyErr_Format(PyExc_ValueError, "%zu constraint_vertices but %zu constraint_values", rows$argnum, $3);
        SWIG_fail;
    }
}

/* The axis of pam_field_compute_coordinate: exactly 3 float64 (or None). */
%typemap(in) const double axis[3] (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, PAMESH_FLOAT, sizeof(double), 0, 3, "axis", &rows) < 0)
        SWIG_fail;
    if (view.obj != NULL && rows != 1) {
        PyErr_SetString(PyExc_ValueError, "argument 'axis' must be None or hold exactly 3 float64");
        SWIG_fail;
    }
    $1 = ($1_ltype)view.buf;
}
%typemap(arginit) const double axis[3] {
    view$argnum.obj = NULL;
}
%typemap(freearg) const double axis[3] {
    pamesh_release_buffer(&view$argnum);
}

/* pam_example_create_creature's buffers: rows of 3, capacities in vertices and
 * triangles. */
%apply (double* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) { (double* out_positions, size_t position_capacity) };
%apply (uint32_t* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) {
    (uint32_t* out_triangles, size_t triangle_capacity)
};

/* The creature's tips: None, or float64 rows of 3, at least legs + 2 of them
 * (the call writes that many and takes no capacity). */
%typemap(in) double* out_tips (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, PAMESH_FLOAT, sizeof(double), 1, 3, "out_tips", &rows) < 0) SWIG_fail;
    $1 = ($1_ltype)view.buf;
}
%typemap(arginit) double* out_tips {
    view$argnum.obj = NULL;
}
%typemap(freearg) double* out_tips {
    pamesh_release_buffer(&view$argnum);
}
%typemap(check) (double* out_tips, uint32_t legs) {
    if ($1 != NULL && rows$argnum < (size_t)$2 + 2) {
        PyErr_Format(PyExc_ValueError, "argument 'out_tips' holds %zu rows of 3; legs + 2 = %zu are written",
                     rows$argnum, (size_t)$2 + 2);
        SWIG_fail;
    }
}

/* The conversion options: see the header comment of this file. */
%typemap(in) const pam_convert_options* options (pamesh_convert_call call) {
    if (pamesh_convert_call_begin(&call, $input, $descriptor(pam_convert_options*)) < 0) SWIG_fail;
    $1 = &call.options;
}
%typemap(arginit) const pam_convert_options* options {
    pamesh_convert_call_clear(&call$argnum);
}
%typemap(argout) const pam_convert_options* options {
    if (pamesh_convert_call_raise(&call$argnum)) {
        Py_XDECREF($result);
        $result = NULL;
        SWIG_fail;
    }
}
%typemap(freearg) const pam_convert_options* options {
    pamesh_convert_call_end(&call$argnum);
}
/* pam_refit_options and pam_subdivide_options: None is NULL (the defaults);
 * a proxy is copied, its held `progress` called as progress(fraction); an
 * exception it raises cancels and is raised from the call. */
%define PAMESH_FRACTION_OPTIONS(TYPE, MEMBER)
%typemap(in) const TYPE* options (pamesh_fraction_call call) {
    if ($input == Py_None) {
        $1 = NULL;
    } else {
        if (pamesh_fraction_call_begin(&call, $input, $descriptor(TYPE*), &call.options.MEMBER,
                                       sizeof(TYPE)) < 0)
            SWIG_fail;
        call.options.MEMBER.progress = call.progress != NULL ? pamesh_fraction_trampoline : NULL;
        call.options.MEMBER.progress_user = &call;
        $1 = &call.options.MEMBER;
    }
}
%typemap(arginit) const TYPE* options {
    memset(&call$argnum, 0, sizeof(call$argnum));
}
%typemap(argout) const TYPE* options {
    if (call$argnum.error != NULL) {
        Py_XDECREF($result);
        $result = NULL;
        PyErr_SetObject((PyObject*)Py_TYPE(call$argnum.error), call$argnum.error);
        SWIG_fail;
    }
}
%typemap(freearg) const TYPE* options {
    Py_CLEAR(call$argnum.progress);
    Py_CLEAR(call$argnum.error);
}
%ignore TYPE::progress;
%ignore TYPE::progress_user;
%extend TYPE {
%pythoncode %{
    progress = property(lambda self: self.__dict__.get("_held_progress"),
                        lambda self, value: self.__dict__.__setitem__("_held_progress", value),
                        doc="None or progress(fraction: float); a true result cancels")
%}
}
%enddef
PAMESH_FRACTION_OPTIONS(pam_refit_options, refit)
PAMESH_FRACTION_OPTIONS(pam_subdivide_options, subdivide)
/* A given field must hold one value per vertex: C reads vertex_count of
 * them. $5 points to the first member of the call record. */
%typemap(check) (const double* positions, size_t vertex_count, const uint32_t* triangles, size_t triangle_count,
                 const pam_convert_options* options) {
    if ($5->field == PAM_FIELD_GIVEN && $5->field_values != NULL &&
        ((const pamesh_convert_call*)$5)->field_rows != $2) {
        PyErr_Format(PyExc_ValueError, "options.field_values holds %zu values for %zu vertices",
                     ((const pamesh_convert_call*)$5)->field_rows, $2);
        SWIG_fail;
    }
}
%typemap(check) (const char* path, const pam_convert_options* options) {
    if ($2->field == PAM_FIELD_GIVEN && $2->field_values != NULL) {
        PyErr_SetString(PyExc_ValueError,
                        "pam_convert_run_file cannot check field_values against the file's vertex count; "
                        "read the mesh and call pam_convert_run");
        SWIG_fail;
    }
}

/* Output structs: a struct_size of 0 (a proxy Python made) means the size
 * this module was built with; the C ABI itself requires struct_size. */
%typemap(check) pam_convert_report* report {
    if ($1 != NULL && $1->struct_size == 0) $1->struct_size = sizeof(pam_convert_report);
}
%typemap(check) pam_counts* out {
    if ($1 != NULL && $1->struct_size == 0) $1->struct_size = sizeof(pam_counts);
}
%typemap(check) pam_journal_info* out {
    if ($1 != NULL && $1->struct_size == 0) $1->struct_size = sizeof(pam_journal_info);
}
%typemap(check) pam_violation* violation {
    if ($1 != NULL && $1->struct_size == 0) $1->struct_size = sizeof(pam_violation);
}

/* ------------------------------------------------------------------ */
/* Structs                                                            */
/* ------------------------------------------------------------------ */

/* pam_convert_options: the pointer members are Python attributes (see the
 * header comment); the proxy keeps the objects, the call reads them. */
%ignore pam_convert_options::constraint_vertices;
%ignore pam_convert_options::constraint_values;
%ignore pam_convert_options::constraint_count;
%ignore pam_convert_options::field_values;
%ignore pam_convert_options::progress;
%ignore pam_convert_options::progress_user;
%extend pam_convert_options {
%pythoncode %{
    def _held(name, doc):
        key = "_held_" + name
        return property(lambda self: self.__dict__.get(key),
                        lambda self, value: self.__dict__.__setitem__(key, value),
                        doc=doc)

    constraint_vertices = _held("constraint_vertices", "PAM_FIELD_HARMONIC: uint32 vertex ids, or None")
    constraint_values = _held("constraint_values", "PAM_FIELD_HARMONIC: float64 values, as many as the ids")
    field_values = _held("field_values", "PAM_FIELD_GIVEN: float64, one per vertex, or None")
    progress = _held("progress", "None or progress(stage: int, fraction: float); a true result cancels")
    del _held
%}
}

/* The coordinate axis: read as a tuple, set from any 3 numbers. */
%typemap(out) double axis[ANY] {
    $result = Py_BuildValue("(ddd)", $1[0], $1[1], $1[2]);
    if ($result == NULL) SWIG_fail;
}
%typemap(in) double axis[3] (double temp[3]) {
    PyObject* sequence = PySequence_Fast($input, "axis must be a sequence of 3 numbers");
    Py_ssize_t i;
    if (sequence == NULL) SWIG_fail;
    if (PySequence_Fast_GET_SIZE(sequence) != 3) {
        Py_DECREF(sequence);
        PyErr_SetString(PyExc_ValueError, "axis must be a sequence of 3 numbers");
        SWIG_fail;
    }
    for (i = 0; i < 3; ++i) {
        temp[i] = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(sequence, i));
        if (temp[i] == -1.0 && PyErr_Occurred()) {
            Py_DECREF(sequence);
            SWIG_fail;
        }
    }
    Py_DECREF(sequence);
    $1 = temp;
}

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


/* ------------------------------------------------------------------ */
/* Sculpting (§6)                                                     */
/* ------------------------------------------------------------------ */

/* Curves: float64 rows of 3 (points), radii: float64, counts from the buffers. */
PAMESH_IN_BUFFER(double, PAMESH_FLOAT, 3, points, point_count)
PAMESH_IN_BUFFER(double, PAMESH_FLOAT, 1, radii, radius_count)

/* Touch tracks: float64 rows of (x, y, t), the layout of pam_touch. */
%define PAMESH_IN_TOUCHES(NAME, COUNT)
%typemap(in) (const pam_touch* NAME, size_t COUNT) (Py_buffer view, size_t rows = 0) {
    if (pamesh_get_buffer($input, &view, PAMESH_FLOAT, sizeof(double), 0, 3, "NAME", &rows) < 0)
        SWIG_fail;
    $1 = (pam_touch*)view.buf;
    $2 = rows;
}
%typemap(arginit) (const pam_touch* NAME, size_t COUNT) {
    view$argnum.obj = NULL;
}
%typemap(freearg) (const pam_touch* NAME, size_t COUNT) {
    pamesh_release_buffer(&view$argnum);
}
%enddef
PAMESH_IN_TOUCHES(stroke, stroke_count)
PAMESH_IN_TOUCHES(first, first_count)
PAMESH_IN_TOUCHES(second, second_count)
PAMESH_IN_TOUCHES(swipe, swipe_count)

/* Fixed-size float64 inputs: a buffer of exactly N values (or None for the
 * optional ones), read into a local. */
%define PAMESH_IN_FIXED(TYPE, NAME, N, OPTIONAL)
%typemap(in) const TYPE* NAME (Py_buffer view, size_t rows = 0, TYPE temp) {
    if (pamesh_get_buffer($input, &view, PAMESH_FLOAT, sizeof(double), 0, N, "NAME", &rows) < 0)
        SWIG_fail;
    if (view.obj == NULL) {
        if (!OPTIONAL) {
            PyErr_SetString(PyExc_ValueError, "argument 'NAME' must hold N float64");
            SWIG_fail;
        }
        $1 = NULL;
    } else {
        if (rows != 1) {
            PyErr_SetString(PyExc_ValueError, "argument 'NAME' must hold exactly N float64");
            SWIG_fail;
        }
        memcpy(&temp, view.buf, sizeof temp);
        $1 = &temp;
    }
}
%typemap(arginit) const TYPE* NAME {
    view$argnum.obj = NULL;
}
%typemap(freearg) const TYPE* NAME {
    pamesh_release_buffer(&view$argnum);
}
%enddef
/* pam_touch pin: (x, y, t). pam_plane mirror: point then normal, or None. */
PAMESH_IN_FIXED(pam_touch, pin, 3, 0)
PAMESH_IN_FIXED(pam_plane, mirror, 6, 1)

/* The camera: 34 float64 (view 16, projection 16, width, height), row-major. */
%typemap(in) const pam_camera* camera (Py_buffer cambuf, size_t rows = 0, pam_camera temp) {
    if (pamesh_get_buffer($input, &cambuf, PAMESH_FLOAT, sizeof(double), 0, 34, "camera", &rows) < 0)
        SWIG_fail;
    if (cambuf.obj == NULL || rows != 1) {
        PyErr_SetString(PyExc_ValueError, "argument 'camera' must hold 34 float64: view (16), projection (16), width, height");
        SWIG_fail;
    }
    temp.struct_size = sizeof temp;
    memcpy(temp.view, cambuf.buf, 16 * sizeof(double));
    memcpy(temp.projection, (const double*)cambuf.buf + 16, 16 * sizeof(double));
    temp.width = ((const double*)cambuf.buf)[32];
    temp.height = ((const double*)cambuf.buf)[33];
    $1 = &temp;
}
%typemap(arginit) const pam_camera* camera {
    cambuf$argnum.obj = NULL;
}
%typemap(freearg) const pam_camera* camera {
    pamesh_release_buffer(&cambuf$argnum);
}

/* 3-vectors: the same as pam_skeleton_find_nearest_loop's point. */
%apply const double point[3] { const double side[3], const double origin[3], const double direction[3] };

%apply uint32_t* PAMESH_OUT_ID { uint32_t* out_vertex };
%typemap(in, numinputs=0) int* out_found (int value = 0) {
    $1 = &value;
}
%typemap(argout) int* out_found {
    %append_output(PyBool_FromLong(value$argnum));
}

/* New branch edits. The Python layer (pamesh.BranchEdit) owns them. */
%typemap(in, numinputs=0) pam_branch_edit** out (pam_branch_edit* handle = NULL) {
    $1 = &handle;
}
%typemap(argout) pam_branch_edit** out {
    %append_output(handle$argnum != NULL
                       ? SWIG_NewPointerObj(SWIG_as_voidptr(handle$argnum), $descriptor(pam_branch_edit*), 0)
                       : SWIG_Py_Void());
}

%typemap(check) pam_sculpt_result* out_result {
    if ($1 != NULL && $1->struct_size == 0) $1->struct_size = sizeof(pam_sculpt_result);
}
%typemap(check) pam_hit* out_hit {
    if ($1 != NULL && $1->struct_size == 0) $1->struct_size = sizeof(pam_hit);
}
/* Result arrays read as tuples (the structs are filled by the library). */
%define PAMESH_OUT_TUPLE(CTYPE, NAME, MAKE)
%typemap(out) CTYPE NAME[ANY] {
    size_t i;
    $result = PyTuple_New($1_dim0);
    if ($result == NULL) SWIG_fail;
    for (i = 0; i < $1_dim0; ++i) {
        PyObject* item = MAKE($1[i]);
        if (item == NULL) SWIG_fail;
        PyTuple_SET_ITEM($result, i, item);
    }
}
%enddef
PAMESH_OUT_TUPLE(uint32_t, poles, PyLong_FromUnsignedLong)
PAMESH_OUT_TUPLE(uint32_t, corners, PyLong_FromUnsignedLong)
PAMESH_OUT_TUPLE(double, weights, PyFloat_FromDouble)
PAMESH_OUT_TUPLE(double, point, PyFloat_FromDouble)
/* ------------------------------------------------------------------ */
/* Gestures (§6)                                                      */
/* ------------------------------------------------------------------ */

/* New gestures. The Python layer (pamesh.Gesture) owns them. */
%typemap(in, numinputs=0) pam_gesture** out (pam_gesture* gesture_handle = NULL) {
    $1 = &gesture_handle;
}
%typemap(argout) pam_gesture** out {
    %append_output(gesture_handle$argnum != NULL
                       ? SWIG_NewPointerObj(SWIG_as_voidptr(gesture_handle$argnum), $descriptor(pam_gesture*), 0)
                       : SWIG_Py_Void());
}

/* Touches: pin_touch (x, y, t) or None, pivot_touch and tap (x, y, t). */
PAMESH_IN_FIXED(pam_touch, pin_touch, 3, 1)
PAMESH_IN_FIXED(pam_touch, pivot_touch, 3, 0)
PAMESH_IN_FIXED(pam_touch, tap, 3, 0)

/* The two fingers: float64 rows of (x, y, t), exactly two. */
%typemap(in) const pam_touch fingers[2] (Py_buffer fingerbuf, size_t finger_rows = 0, pam_touch finger_pair[2]) {
    if (pamesh_get_buffer($input, &fingerbuf, PAMESH_FLOAT, sizeof(double), 0, 3, "fingers", &finger_rows) < 0)
        SWIG_fail;
    if (fingerbuf.obj == NULL) {
        $1 = NULL;
    } else {
        if (finger_rows != 2) {
            PyErr_SetString(PyExc_ValueError, "argument 'fingers' must hold two rows of (x, y, t) float64");
            SWIG_fail;
        }
        memcpy(finger_pair, fingerbuf.buf, sizeof finger_pair);
        $1 = finger_pair;
    }
}
%typemap(arginit) const pam_touch fingers[2] {
    fingerbuf$argnum.obj = NULL;
}
%typemap(freearg) const pam_touch fingers[2] {
    pamesh_release_buffer(&fingerbuf$argnum);
}

/* pam_gesture_get_changed(out_ids, out_positions, out_normals, gesture,
 * since): uint32, float64 rows of 3 and float64 rows of 3 (each or None)
 * sharing one capacity, the smallest buffer given. out_ids and
 * out_positions come through the row typemaps above; out_normals brings
 * the capacity. */
PAMESH_OUT_ROWS(uint32_t, PAMESH_UNSIGNED, out_ids)
%apply (double* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) { (double* out_normals, size_t capacity) };
%typemap(check) (uint32_t* out_ids, double* out_positions, double* out_normals, size_t capacity) {
    size_t changed_cap = (size_t)-1;
    if ($3 != NULL) changed_cap = $4;
    if ($1 != NULL && rows1 < changed_cap) changed_cap = rows1;
    if ($2 != NULL && rows2 < changed_cap) changed_cap = rows2;
    $4 = changed_cap == (size_t)-1 ? 0 : changed_cap;
}
%typemap(in, numinputs=0) uint64_t* out_stamp (uint64_t stamp_value = 0) {
    $1 = &stamp_value;
}
%typemap(argout) uint64_t* out_stamp {
    %append_output(PyLong_FromUnsignedLongLong((unsigned long long)stamp_value$argnum));
}
%typemap(in, numinputs=0) int* out_kind (int kind_value = 0) {
    $1 = &kind_value;
}
%typemap(argout) int* out_kind {
    %append_output(PyLong_FromLong(kind_value$argnum));
}
%typemap(in, numinputs=0) int* out_active (int active_value = 0) {
    $1 = &active_value;
}
%typemap(argout) int* out_active {
    %append_output(PyBool_FromLong(active_value$argnum));
}
/* The mirror plane of pam_gesture_options is set through set_mirror(point
 * x, y, z, normal x, y, z), which also sets use_mirror (pam_plane itself is
 * not wrapped). */
%ignore pam_gesture_options::mirror;
%extend pam_gesture_options {
    void set_mirror(double px, double py, double pz, double nx, double ny, double nz) {
        $self->use_mirror = 1;
        $self->mirror.point[0] = px, $self->mirror.point[1] = py, $self->mirror.point[2] = pz;
        $self->mirror.normal[0] = nx, $self->mirror.normal[1] = ny, $self->mirror.normal[2] = nz;
    }
}
%typemap(check) pam_gesture_result* out_result {
    if ($1 != NULL && $1->struct_size == 0) $1->struct_size = sizeof(pam_gesture_result);
}

/* pam_mesh_get_render_buffer(out_triangles, out_normals, out_colors, mesh):
 * uint32 rows of 3 (capacity in triangles), float64 rows of 3 for normals
 * and colours (or None) sharing the vertex capacity, the smaller given. */
PAMESH_OUT_ROWS(double, PAMESH_FLOAT, out_normals)
%apply (double* PAMESH_OUT_BUFFER, size_t PAMESH_CAPACITY) { (double* out_colors, size_t vertex_capacity) };
%typemap(check) (double* out_normals, double* out_colors, size_t vertex_capacity) {
    if ($1 != NULL && ($2 == NULL || rows$argnum < $3)) $3 = rows$argnum;
}

%ignore pam_camera;
%ignore pam_camera_init;
%ignore pam_plane;
%ignore pam_touch;

%include "pam.h"

/* pam.h defines PAM_RIG_ROOT_CENTRE as UINT32_MAX, a value SWIG's own
 * preprocessor cannot evaluate, so it would be left out: state it here
 * (undefined first, or SWIG would expand the name itself). */
#undef PAM_RIG_ROOT_CENTRE
%constant unsigned int PAM_RIG_ROOT_CENTRE = 0xFFFFFFFFu;
#undef PAM_GESTURE_INFERRED_PIN
%constant unsigned int PAM_GESTURE_INFERRED_PIN = 0xFFFFFFFFu;
