"""Triangle mesh -> PAM conversion (§4) and the scalar fields that drive it.

A closed triangle mesh goes in as numpy arrays (positions (n, 3) real,
triangles (m, 3) integer, counter-clockwise seen from outside); a labelled,
validated pamesh.Mesh comes out, with a report of what was done. Inputs are
checked here for shape and element type; everything about the mesh itself
(open boundaries, NaN, indices beyond the vertex count, a constant field) is
checked by the library, whose message the raised pamesh.Error carries.

The conversion calls release the GIL while they run, so other Python
threads keep going; a progress callback runs in the converting thread.
"""

from __future__ import annotations

import operator
from typing import Any, Callable, Dict, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import capi as _c
from ._errors import InvalidArgumentError, _check
from ._inputs import (
    PathLike,
    _flag,
    _float_array,
    _ids,
    _index_array,
    _mesh_arrays,
    _path,
    _point3,
    _real,
    _u32,
    _values,
)
from ._mesh import Mesh
from ._progress import stage_progress
from ._types import ConvertStage, FieldKind

#: The fields of the report dict, in the order of pam_convert_report.
REPORT_FIELDS: Tuple[str, ...] = (
    "triangles_in",
    "components",
    "genus",
    "levels",
    "inserted_levels",
    "faces",
    "quads",
    "triangles",
    "poles",
    "regions",
    "skeleton_nodes",
    "diagonal",
    "max_distance",
    "rms_distance",
    "field_seconds",
    "convert_seconds",
    "folded_edges",
    "input_folded_edges",
    "worst_scaled_jacobian",
    "flipped_parts",
    "dropped_vertices",
    "split_faces",
)
_FLOAT_REPORT_FIELDS = frozenset(
    (
        "diagonal",
        "max_distance",
        "rms_distance",
        "field_seconds",
        "convert_seconds",
        "worst_scaled_jacobian",
    )
)

_FIELD_NAMES = {
    "auto": FieldKind.AUTOMATIC,
    "automatic": FieldKind.AUTOMATIC,
    "harmonic": FieldKind.HARMONIC,
    "axis": FieldKind.COORDINATE,
    "coordinate": FieldKind.COORDINATE,
    "given": FieldKind.GIVEN,
}


Constraints = Union[None, Mapping[int, float], Tuple[Any, Any]]
Progress = Union[None, bool, Callable[[str, float], Optional[bool]]]
Field = Union[None, str, FieldKind]


# --- input conversion ----------------------------------------------------------


def _constraints(constraints: Constraints) -> Tuple[np.ndarray, np.ndarray]:
    """Vertex ids (uint32, for the C call) and values (float64) from a dict {vertex: value}
    or a pair (vertices, values); a loop constraint is one value given for
    every vertex of the loop."""
    if constraints is None:
        return np.zeros(0, dtype=np.uint32), np.zeros(0, dtype=np.float64)
    if isinstance(constraints, Mapping):
        vertices = list(constraints.keys())
        values = list(constraints.values())
    else:
        try:
            vertices, values = constraints
        except (TypeError, ValueError):
            raise TypeError(
                "constraints must be a dict {vertex: value} or a pair (vertices, values)"
            ) from None
    vertex_ids = _index_array(vertices, "constraint vertices", negative=InvalidArgumentError)
    value_array = _values(values, "constraint values")
    if vertex_ids.shape[0] != value_array.shape[0]:
        raise ValueError(
            f"{vertex_ids.shape[0]} constraint vertices but {value_array.shape[0]} constraint values"
        )
    return vertex_ids, value_array


def _field_kind(field) -> FieldKind:
    if isinstance(field, str):
        try:
            return _FIELD_NAMES[field.lower()]
        except KeyError:
            raise ValueError(
                f"field must be 'auto', 'harmonic', 'axis' or 'given', not {field!r}"
            ) from None
    try:
        return FieldKind(operator.index(field))
    except (TypeError, ValueError):
        raise ValueError(
            f"field must be 'auto', 'harmonic', 'axis', 'given' or a FieldKind, not {field!r}"
        ) from None


def _stage_name(stage: int) -> str:
    try:
        return ConvertStage(stage).name.lower()
    except ValueError:  # a stage newer than this module
        return f"stage {stage}"


def _progress_adapter(progress: Progress):
    """The mirror's progress(stage: int, fraction) around a callback taking
    the stage's name; a true result cancels, an exception cancels and is
    raised from the conversion call."""
    if progress is None or progress is False:
        return None
    if not callable(progress):
        raise TypeError(f"progress must be None or callable, not {type(progress).__name__}")

    def call(stage: int, fraction: float) -> bool:
        return bool(progress(_stage_name(stage), fraction))

    return call


def _options(
    *,
    slices=None,
    target_edge=None,
    zero_level_samples=None,
    adaptive_sampling=None,
    surface_spacing=None,
    fit_tolerance=None,
    fit_rounds=None,
    report_distance=None,
    field: Field = None,
    constraints: Constraints = None,
    axis=None,
    field_values=None,
    persistence=None,
    progress: Progress = None,
    vertex_count: Optional[int] = None,
):
    """A pam_convert_options (with its held arrays) for the keyword options;
    each one None keeps the value pam_convert_options_init gave it."""
    options = _c.pam_convert_options()
    _c.pam_convert_options_init(options)
    kind = FieldKind(options.field) if field is None else _field_kind(field)
    if constraints is not None and kind != FieldKind.HARMONIC:
        raise ValueError(f"constraints are used with field='harmonic' only, not with {_field_label(kind)}")
    if field_values is not None and kind != FieldKind.GIVEN:
        raise ValueError(f"field_values are used with field='given' only, not with {_field_label(kind)}")
    options.slices = _u32(slices, "slices", default=options.slices)
    options.target_edge = _real(target_edge, "target_edge", default=options.target_edge)
    options.zero_level_samples = _u32(zero_level_samples, "zero_level_samples",
                                      default=options.zero_level_samples)
    options.adaptive_sampling = _flag(adaptive_sampling, options.adaptive_sampling)
    options.surface_spacing = _flag(surface_spacing, options.surface_spacing)
    options.fit_tolerance = _real(fit_tolerance, "fit_tolerance", default=options.fit_tolerance)
    options.fit_rounds = _u32(fit_rounds, "fit_rounds", default=options.fit_rounds)
    options.report_distance = _flag(report_distance, options.report_distance)
    options.field = int(kind)
    if axis is not None:
        options.axis = tuple(_point3(axis, "axis"))
    options.persistence = _real(persistence, "persistence", default=options.persistence)
    if kind == FieldKind.HARMONIC:
        options.constraint_vertices, options.constraint_values = _constraints(constraints)
    if kind == FieldKind.GIVEN:
        if field_values is None:
            raise InvalidArgumentError("field='given' needs field_values, one value per vertex")
        values = _values(field_values, "field_values")
        if vertex_count is not None and values.shape[0] != vertex_count:
            raise ValueError(f"field_values holds {values.shape[0]} values for {vertex_count} vertices")
        options.field_values = values
    options.progress = _progress_adapter(progress)
    return options


def _field_label(kind: FieldKind) -> str:
    return {
        FieldKind.AUTOMATIC: "field='auto'",
        FieldKind.HARMONIC: "field='harmonic'",
        FieldKind.COORDINATE: "field='axis'",
        FieldKind.GIVEN: "field='given'",
    }[kind]


def _new_report():
    report = _c.pam_convert_report()
    report.struct_size = 0  # 0: the size this module was built with
    return report


def _report_dict(report) -> Dict[str, Union[int, float]]:
    return {
        name: (float if name in _FLOAT_REPORT_FIELDS else int)(getattr(report, name))
        for name in REPORT_FIELDS
    }


# --- conversion -------------------------------------------------------------------


def _triangle_mesh(mesh) -> Tuple[Any, Any]:
    """(positions, triangles) of what convert takes as one argument: a
    trimesh.Trimesh (or anything with `vertices` and `faces`, e.g. the
    result of Mesh.to_trimesh) or a (positions, triangles) pair."""
    if isinstance(mesh, Mesh):
        raise TypeError("convert takes a triangle mesh; this is already a pamesh.Mesh (a PAM)")
    if hasattr(mesh, "vertices") and hasattr(mesh, "faces"):
        return mesh.vertices, mesh.faces
    if isinstance(mesh, (tuple, list)) and len(mesh) == 2:
        return mesh[0], mesh[1]
    raise TypeError(
        "convert takes (positions, triangles), a (positions, triangles) pair or a "
        f"trimesh.Trimesh, not {type(mesh).__name__}"
    )


def convert(
    positions,
    triangles=None,
    *,
    slices: Optional[int] = None,
    target_edge: Optional[float] = None,
    zero_level_samples: Optional[int] = None,
    adaptive_sampling: Optional[bool] = None,
    surface_spacing: Optional[bool] = None,
    fit_tolerance: Optional[float] = None,
    fit_rounds: Optional[int] = None,
    report_distance: Optional[bool] = None,
    field: Field = None,
    constraints: Constraints = None,
    axis: Optional[Sequence[float]] = None,
    field_values=None,
    persistence: Optional[float] = None,
    progress: Progress = None,
) -> Tuple[Mesh, Dict[str, Union[int, float]]]:
    """Convert a closed triangle mesh into a labelled, validated PAM (§4).

    positions: (n, 3) real numbers; triangles: (m, 3) integer vertex
    indices (any integer dtype), counter-clockwise seen from outside.
    Instead of the two arrays, one argument may be a trimesh.Trimesh (or
    any object with `vertices` and `faces`) or a (positions, triangles)
    pair: ``pamesh.convert(trimesh.load("bunny.obj"))``. The result has the
    input's genus and connected parts; its journal is empty.

    Options (pam_convert_options; each one None is the library's default,
    from pam_convert_options_init, see pam.h): `slices` levels over
    each part's range of the field; `target_edge` > 0 sets the edge length along level
    curves (0: square quads); `zero_level_samples` > 0 sets the sample count
    on the longest middle-level curve; `adaptive_sampling` chooses counts
    per branch; `surface_spacing` spaces levels evenly on the surface
    (False: equal steps in the field); levels are inserted where the PAM
    strays further than `fit_tolerance` (a fraction of the bounding-box
    diagonal; 0 disables), for at most `fit_rounds` refits;
    `report_distance` measures the two-sided distance for the report.

    The field (None: the library's default kind): "auto" (harmonic,
    constraints found by pamesh: protrusion tips 1, one root 0; tips are
    the maxima of the average geodesic distance plus 0.4 x the distance
    from the part's centroid protruding at least 1.8 % of the diagonal, or, with a `persistence` other than the default 0.06,
    those of the earlier single-extremity finder protruding that fraction
    of the longest geodesic distance),
    "harmonic" with `constraints` ({vertex: value} or (vertices, values)),
    "axis" (the coordinate along `axis`) or "given" (`field_values`, one
    per vertex, e.g. from convert_field).

    progress: None; True for a progress bar on stderr (tqdm, one bar per
    stage, see pamesh.progress_bar); or progress(stage_name, fraction)
    with fraction in [0, 1] and stage names as in ConvertStage; a true
    result cancels (CancelledError), an exception raised in it cancels and
    propagates.

    Returns (mesh, report) where report is a dict of every
    pam_convert_report field (REPORT_FIELDS). Raises InvalidMeshError (open
    boundary, non-manifold, inconsistent orientation, degenerate or
    duplicate face, unused vertex), NonFiniteError, InvalidArgumentError
    (bad index, conflicting or missing constraints, a field constant on a
    part, bad options), CancelledError, ConversionFailedError (a degenerate
    critical point no level can separate); TypeError and ValueError for
    arrays of the wrong type or shape.
    """
    if triangles is None:
        positions, triangles = _triangle_mesh(positions)
    positions, triangles = _mesh_arrays(positions, triangles)
    bar = stage_progress(progress)
    options = _options(
        slices=slices, target_edge=target_edge, zero_level_samples=zero_level_samples,
        adaptive_sampling=adaptive_sampling, surface_spacing=surface_spacing,
        fit_tolerance=fit_tolerance, fit_rounds=fit_rounds, report_distance=report_distance,
        field=field, constraints=constraints, axis=axis, field_values=field_values,
        persistence=persistence, progress=bar.callback, vertex_count=positions.shape[0],
    )
    report = _new_report()
    with bar:
        status, handle = _c.pam_convert_run(report, positions, triangles, options)
    _check(status)
    return Mesh._adopt(handle), _report_dict(report)


def convert_file(
    path: PathLike,
    *,
    slices: Optional[int] = None,
    target_edge: Optional[float] = None,
    zero_level_samples: Optional[int] = None,
    adaptive_sampling: Optional[bool] = None,
    surface_spacing: Optional[bool] = None,
    fit_tolerance: Optional[float] = None,
    fit_rounds: Optional[int] = None,
    report_distance: Optional[bool] = None,
    field: Field = None,
    constraints: Constraints = None,
    axis: Optional[Sequence[float]] = None,
    field_values=None,
    persistence: Optional[float] = None,
    progress: Progress = None,
) -> Tuple[Mesh, Dict[str, Union[int, float]]]:
    """As convert, reading the triangle mesh from an OBJ, PLY or OFF file
    (faces must be triangles). Raises PamIOError for a missing or
    unreadable file. field="given" is refused (InvalidArgumentError): the
    C call cannot check field_values against the file's vertex count, so
    read the mesh and call convert."""
    if field is not None and _field_kind(field) == FieldKind.GIVEN:
        raise InvalidArgumentError(
            "convert_file cannot take field='given' (the values cannot be checked against the "
            "file's vertex count); read the mesh and call convert"
        )
    bar = stage_progress(progress)
    options = _options(
        slices=slices, target_edge=target_edge, zero_level_samples=zero_level_samples,
        adaptive_sampling=adaptive_sampling, surface_spacing=surface_spacing,
        fit_tolerance=fit_tolerance, fit_rounds=fit_rounds, report_distance=report_distance,
        field=field, constraints=constraints, axis=axis, field_values=field_values,
        persistence=persistence, progress=bar.callback,
    )
    report = _new_report()
    with bar:
        status, handle = _c.pam_convert_run_file(report, _path(path), options)
    _check(status)
    return Mesh._adopt(handle), _report_dict(report)


def convert_field(
    positions,
    triangles,
    *,
    field: Field = None,
    constraints: Constraints = None,
    axis: Optional[Sequence[float]] = None,
    field_values=None,
    persistence: Optional[float] = None,
) -> np.ndarray:
    """The per-vertex field convert would use with these field options, an
    (n,) float64 array: inspect or edit it and pass it back with
    field="given". Errors as convert. Costs a field solve."""
    positions, triangles = _mesh_arrays(positions, triangles)
    options = _options(
        field=field, constraints=constraints, axis=axis, field_values=field_values,
        persistence=persistence, vertex_count=positions.shape[0],
    )
    out = np.empty(positions.shape[0], dtype=np.float64)
    status, count = _c.pam_field_compute(out, positions, triangles, options)
    _check(status)
    return out[:count]


def auto_constraints(positions, triangles,
                     persistence: Optional[float] = None) -> Tuple[np.ndarray, np.ndarray]:
    """The constraints field="auto" uses: (vertices, values), an int64 and a
    float64 array of equal length, 0 at each part's root and 1 at each
    protrusion tip. persistence None or <= 0: the default tip finder (that
    of convert); > 0: the earlier single-extremity finder with that
    persistence. Errors as convert. O(n log n)."""
    positions, triangles = _mesh_arrays(positions, triangles)
    # 0 is the C call's "default" marker (pam.h), so no value is repeated here.
    persistence = _real(persistence, "persistence", default=0.0)
    # Every constraint names a distinct vertex, so n entries always suffice;
    # the retry only guards against a library that thinks otherwise.
    capacity = positions.shape[0]
    while True:
        vertices = np.empty(capacity, dtype=np.uint32)
        values = np.empty(capacity, dtype=np.float64)
        status, count = _c.pam_field_find_constraints(vertices, values, positions, triangles, persistence)
        if status == _c.PAM_ERR_BUFFER_TOO_SMALL and count > capacity:
            capacity = count
            continue
        _check(status)
        return _ids(vertices[:count].copy()), values[:count].copy()


def example_creature(legs: int = 4, resolution: int = 64) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The built-in example: a branching creature (body, head, tail and
    `legs` legs, 0..8) polygonised from an implicit surface at `resolution`
    grid cells along its length (24..2000).

    Returns (positions (n, 3) float64, triangles (m, 3) int64, tips
    (legs + 2, 3) float64: head, tail, feet). InvalidArgumentError for
    options out of range. Cost O(resolution^3), paid twice (query, fill)."""
    legs, resolution = _u32(legs, "legs"), _u32(resolution, "resolution")
    status, vertex_count, triangle_count = _c.pam_example_create_creature(None, None, None, legs, resolution)
    _check(status)
    positions = np.empty((vertex_count, 3), dtype=np.float64)
    triangles = np.empty((triangle_count, 3), dtype=np.uint32)
    tips = np.empty((legs + 2, 3), dtype=np.float64)
    status, vertex_count, triangle_count = _c.pam_example_create_creature(
        positions, triangles, tips, legs, resolution
    )
    _check(status)
    return positions[:vertex_count], _ids(triangles[:triangle_count]), tips


def read_triangles(path: PathLike) -> Tuple[np.ndarray, np.ndarray]:
    """Read a mesh file (OBJ, PLY or OFF, by extension) as a triangle mesh,
    every polygon split into a fan: (positions (n, 3) float64, triangles
    (m, 3) int64), ready for `convert`, `Mesh.refit` or `Mesh.set_source`.
    The mesh is not checked here (those calls check it and name the problem).
    PamIOError for a missing, unreadable or malformed file or an unknown
    extension. Cost O(file size), paid twice (query, fill)."""
    path = _path(path)
    status, vertex_count, triangle_count = _c.pam_triangles_read(None, None, path)
    _check(status)
    positions = np.empty((vertex_count, 3), dtype=np.float64)
    triangles = np.empty((triangle_count, 3), dtype=np.uint32)
    status, vertex_count, triangle_count = _c.pam_triangles_read(positions, triangles, path)
    _check(status)
    return positions[:vertex_count], _ids(triangles[:triangle_count])


# --- scalar fields ------------------------------------------------------------------


def field_harmonic(positions, triangles, constraints: Constraints) -> np.ndarray:
    """The harmonic field (mean-value Laplacian; sparse LU, multigrid on large meshes) on a closed
    triangle mesh with f fixed at the constraints ({vertex: value} or
    (vertices, values); a loop constraint gives one value to every vertex of
    the loop). Returns an (n,) float64 array. Raises InvalidArgumentError
    (bad index, a zero-length edge, no constraints or one value only, a
    vertex given two values, a part without a constraint) and
    NonFiniteError."""
    positions, triangles = _mesh_arrays(positions, triangles)
    vertices, values = _constraints(constraints)
    out = np.empty(positions.shape[0], dtype=np.float64)
    status, count = _c.pam_field_compute_harmonic(out, positions, triangles, vertices, values)
    _check(status)
    return out[:count]


def field_coordinate(positions, axis: Sequence[float]) -> np.ndarray:
    """f(v) = <x_v, axis / |axis|> for (n, 3) positions, an (n,) float64
    array. Raises InvalidArgumentError for a zero axis, NonFiniteError for
    NaN or infinite input."""
    positions = _float_array(positions, "positions", 3)
    out = np.empty(positions.shape[0], dtype=np.float64)
    status, count = _c.pam_field_compute_coordinate(out, positions, _point3(axis, "axis"))
    _check(status)
    return out[:count]
