"""The §6 modelling tools: picking, shape from a stroke, branch creation and
extension, delete, detach/rotate/move/paste, copy and clone, mirror mode.

Touch input is what a screen gives: samples ``(x, y, t)`` in pixels from the
viewport's top-left corner (y down) and seconds, and a :class:`Camera`
(row-major 4x4 view and projection matrices, the viewport size). Every tool
also has a plain 3D form (points, radii, vertex ids) for scripts.

    >>> import numpy as np, pamesh
    >>> mesh = pamesh.empty()
    >>> curve = np.c_[np.linspace(-2, 2, 9), np.zeros(9), np.zeros(9)]
    >>> shape = pamesh.create_shape(mesh, curve, np.full(9, 0.5), spines=16)
    >>> len(shape.poles), mesh.counts.poles
    (2, 2)

Each tool is one undo step (a :class:`BranchEdit` gesture too, from its
first change to its paste); a refused call raises and changes nothing.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Optional, Sequence, Tuple

import numpy as np

from . import capi as _c
from ._errors import _check
from ._handle import _OwnedHandle
from ._inputs import _float_array, _point3, _real, _u32
from ._mesh import Mesh

__all__ = [
    "Camera",
    "Hit",
    "SculptResult",
    "BranchEdit",
    "empty",
    "pick_vertex",
    "pick_pole",
    "pick_surface",
    "cast_ray",
    "nearest_vertex",
    "nearest_pole",
    "create_shape",
    "create_shape_from_touches",
    "create_branch",
    "extend_branch",
    "branch_from_stroke",
    "delete_branch",
    "delete_branch_at",
]

Plane = Tuple[Sequence[float], Sequence[float]]  # (point, normal)


@dataclass(frozen=True)
class Camera:
    """View and projection (row-major 4x4, ``clip = projection @ view @ p``)
    and the viewport in pixels. OpenGL- and Metal-style projections work."""

    view: np.ndarray
    projection: np.ndarray
    width: float
    height: float

    @classmethod
    def look_at(cls, eye, target=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0), *, fov_y: float = 0.8,
                width: float = 1000.0, height: float = 800.0, near: float = 0.1, far: float = 1000.0) -> "Camera":
        """A perspective camera at `eye` looking at `target` (OpenGL convention)."""
        eye, target, up = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
        f = target - eye
        f /= np.linalg.norm(f)
        if abs(float(f @ up)) > 0.99 * np.linalg.norm(up):
            up = np.array([0.0, 0.0, 1.0]) if abs(f[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
        s = np.cross(f, up)
        s /= np.linalg.norm(s)
        u = np.cross(s, f)
        view = np.eye(4)
        view[0, :3], view[1, :3], view[2, :3] = s, u, -f
        view[:3, 3] = -view[:3, :3] @ eye
        t = 1.0 / math.tan(fov_y / 2)
        proj = np.zeros((4, 4))
        proj[0, 0], proj[1, 1] = t * height / width, t
        proj[2, 2], proj[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
        proj[3, 2] = -1.0
        return cls(view, proj, float(width), float(height))

    def _packed(self) -> np.ndarray:
        view = np.asarray(self.view, dtype=np.float64)
        proj = np.asarray(self.projection, dtype=np.float64)
        if view.shape != (4, 4) or proj.shape != (4, 4):
            raise ValueError("camera view and projection must be 4x4 matrices")
        return np.ascontiguousarray(np.concatenate([view.ravel(), proj.ravel(), [self.width, self.height]]))

    def project(self, point) -> Tuple[float, float]:
        """Screen position (pixels, y down) of a model-space point."""
        q = np.asarray(self.projection) @ np.asarray(self.view) @ np.append(np.asarray(point, float), 1.0)
        return ((q[0] / q[3] + 1) * 0.5 * self.width, (1 - q[1] / q[3]) * 0.5 * self.height)


@dataclass(frozen=True)
class Hit:
    """Where a ray met the mesh: the face, its corners and their weights,
    the rib loop and skeleton node there, the nearest corner."""

    face: int
    distance: float
    point: np.ndarray
    corners: Tuple[int, ...]
    weights: Tuple[float, ...]
    rib_loop: int
    node: int
    vertex: int


@dataclass(frozen=True)
class SculptResult:
    """What a tool made: new vertex ids ``range(first_vertex, first_vertex +
    vertex_count)``, its new poles, and for deletes how much went. Tools that
    delete or extend renumber some existing ids (dense ids)."""

    first_vertex: int
    vertex_count: int
    poles: Tuple[int, ...]
    moved_count: int = 0
    removed_vertices: int = 0
    removed_faces: int = 0
    extended: bool = False
    mirrored: bool = False
    at_new_place: bool = False

    @property
    def new_vertices(self) -> range:
        return range(self.first_vertex, self.first_vertex + self.vertex_count)


def _result(r) -> SculptResult:
    return SculptResult(
        int(r.first_vertex), int(r.vertex_count), tuple(int(p) for p in r.poles[: r.pole_count]),
        int(r.moved_count), int(r.removed_vertices), int(r.removed_faces), bool(r.extended),
        bool(r.mirrored), bool(r.at_new_place))


def _new_result():
    r = _c.pam_sculpt_result()
    r.struct_size = 0  # the typemap fills in this module's size
    return r


def _plane(mirror: Optional[Plane]) -> Optional[np.ndarray]:
    if mirror is None:
        return None
    point, normal = mirror
    return np.concatenate([_point3(point, "mirror point"), _point3(normal, "mirror normal")])


def _touches(samples, name: str) -> np.ndarray:
    """(n, 3) float64 rows of (x, y, t); (n, 2) rows get t = 0.02 s apart."""
    array = np.asarray(samples, dtype=np.float64)
    if array.ndim == 2 and array.shape[1] == 2:
        array = np.c_[array, 0.02 * np.arange(len(array))]
    return _float_array(array, name, 3)


def _hit(h) -> Optional[Hit]:
    if not h.found:
        return None
    n = int(h.corner_count)
    return Hit(int(h.face), float(h.distance), np.array(h.point[:3], dtype=np.float64),
               tuple(int(c) for c in h.corners[:n]), tuple(float(w) for w in h.weights[:n]),
               int(h.rib_loop), int(h.node), int(h.vertex))


def _branch_options(**given) -> "_c.pam_branch_options":
    o = _c.pam_branch_options()
    _c.pam_branch_options_init(o)
    for name, value in given.items():
        if value is None:
            continue
        if not hasattr(o, name):
            raise TypeError(f"unknown branch option {name!r}")
        setattr(o, name, int(bool(value)) if name == "round_tip" else _real(value, name))
    return o


def _shape_options(spines, loop_spacing, smoothing_rounds) -> "_c.pam_shape_options":
    o = _c.pam_shape_options()
    _c.pam_shape_options_init(o)
    if spines is not None:
        o.spines = _u32(spines, "spines")
    if loop_spacing is not None:
        o.loop_spacing = _real(loop_spacing, "loop_spacing")
    if smoothing_rounds is not None:
        o.smoothing_rounds = int(smoothing_rounds)
    return o


def empty() -> Mesh:
    """An empty mesh: the canvas of :func:`create_shape`."""
    status, handle = _c.pam_mesh_create_empty()
    _check(status)
    return Mesh._adopt(handle)


# --- picking -------------------------------------------------------------------


def _pick_pixels(value: Optional[float]) -> float:
    """A pick radius; None: the library's (pam_branch_options.pick_pixels)."""
    return _branch_options().pick_pixels if value is None else _real(value, "max_pixels")


def pick_vertex(mesh: Mesh, camera: Camera, x: float, y: float, max_pixels: Optional[float] = None) -> Optional[int]:
    """The visible non-pole vertex nearest (x, y) on screen, within
    `max_pixels` (None: the library's pick radius), or None. O(log F) after
    the first pick following an edit."""
    status, vertex, found = _c.pam_sculpt_pick_vertex(mesh._h, camera._packed(), float(x), float(y),
                                                      _pick_pixels(max_pixels))
    _check(status)
    return int(vertex) if found else None


def pick_pole(mesh: Mesh, camera: Camera, x: float, y: float, max_pixels: Optional[float] = None) -> Optional[int]:
    """The visible pole nearest (x, y) on screen, within `max_pixels`, or None."""
    status, pole, found = _c.pam_sculpt_pick_pole(mesh._h, camera._packed(), float(x), float(y),
                                                  _pick_pixels(max_pixels))
    _check(status)
    return int(pole) if found else None


def pick_surface(mesh: Mesh, camera: Camera, x: float, y: float) -> Optional[Hit]:
    """The surface under (x, y), or None."""
    h = _c.pam_hit()
    h.struct_size = 0
    _check(_c.pam_sculpt_pick_surface(h, mesh._h, camera._packed(), float(x), float(y)))
    return _hit(h)


def cast_ray(mesh: Mesh, origin, direction) -> Optional[Hit]:
    """The first hit of the ray origin + t direction (t > 0), or None."""
    h = _c.pam_hit()
    h.struct_size = 0
    _check(_c.pam_sculpt_cast_ray(h, mesh._h, _point3(origin, "origin"), _point3(direction, "direction")))
    return _hit(h)


def nearest_vertex(mesh: Mesh, point) -> Optional[int]:
    """The non-pole vertex nearest a 3D point, or None. O(V)."""
    status, vertex, found = _c.pam_sculpt_nearest_vertex(mesh._h, _point3(point, "point"))
    _check(status)
    return int(vertex) if found else None


def nearest_pole(mesh: Mesh, point) -> Optional[int]:
    """The pole nearest a 3D point, or None."""
    status, pole, found = _c.pam_sculpt_nearest_pole(mesh._h, _point3(point, "point"))
    _check(status)
    return int(pole) if found else None


# --- shapes and branches ---------------------------------------------------------


def create_shape(mesh: Mesh, points, radii, *, spines: Optional[int] = None, loop_spacing: Optional[float] = None) -> SculptResult:
    """§6 initial shape: a skeletal polyline ((n, 3)) with a radius per point
    swept into rib loops, poles at its ends; appended to `mesh` (use
    :func:`empty` for a new model). Defaults from pam_shape_options_init."""
    r = _new_result()
    pts = _float_array(points, "points", 3)
    rad = np.ascontiguousarray(np.asarray(radii, dtype=np.float64).reshape(-1))
    _check(_c.pam_sculpt_create_shape(r, mesh._h, pts, rad, _shape_options(spines, loop_spacing, None)))
    return _result(r)


def create_shape_from_touches(mesh: Mesh, camera: Camera, first, second, depth: float = 0.0, *,
                              spines: Optional[int] = None, loop_spacing: Optional[float] = None,
                              smoothing_rounds: Optional[int] = None) -> SculptResult:
    """§6 initial shape from two finger tracks ((n, 3) rows of x, y, t):
    averaged and smoothed on the view plane at `depth` (0: through the
    origin), the radius half the fingers' distance."""
    r = _new_result()
    _check(_c.pam_sculpt_create_shape_from_touches(
        r, mesh._h, camera._packed(), _touches(first, "first"), _touches(second, "second"), float(depth),
        _shape_options(spines, loop_spacing, smoothing_rounds)))
    return _result(r)


def create_branch(mesh: Mesh, vertex: int, curve, width: float, *, mirror: Optional[Plane] = None,
                  **options) -> SculptResult:
    """§6 branch creation at non-pole `vertex` along `curve` ((n, 3); its
    first point moves onto the vertex), `width` wide. `mirror` = (point,
    normal) also grows the twin at the reflected vertex. Options: the fields
    of pam_branch_options (normal_falloff, loop_spacing, round_tip, ...)."""
    r = _new_result()
    _check(_c.pam_sculpt_create_branch(r, mesh._h, _u32(vertex, "vertex"), _float_array(curve, "curve", 3),
                                       _real(width, "width"), _branch_options(**options), _plane(mirror)))
    return _result(r)


def extend_branch(mesh: Mesh, pole: int, curve, *, mirror: Optional[Plane] = None, **options) -> SculptResult:
    """§6 branch extension: remove `pole` and continue its branch along `curve`."""
    r = _new_result()
    _check(_c.pam_sculpt_extend_branch(r, mesh._h, _u32(pole, "pole"), _float_array(curve, "curve", 3),
                                       _branch_options(**options), _plane(mirror)))
    return _result(r)


def branch_from_stroke(mesh: Mesh, camera: Camera, stroke, *, mirror: Optional[Plane] = None, **options) -> SculptResult:
    """§6 touch form: the stroke's first sample picks the vertex (or a pole:
    extend), the width follows its speed. Raises InvalidArgumentError when
    the stroke misses the model."""
    r = _new_result()
    _check(_c.pam_sculpt_branch_from_stroke(r, mesh._h, camera._packed(), _touches(stroke, "stroke"),
                                            _branch_options(**options), _plane(mirror)))
    return _result(r)


def delete_branch(mesh: Mesh, pin: int, side=None, *, mirror: Optional[Plane] = None) -> SculptResult:
    """§6 delete: the branch beyond the rib loop through `pin` on the side of
    the point `side` (None: the smaller side); the hole is capped, or
    stitched at a junction."""
    r = _new_result()
    _check(_c.pam_sculpt_delete_branch(r, mesh._h, _u32(pin, "pin"), None if side is None else _point3(side, "side"),
                                       _plane(mirror)))
    return _result(r)


def delete_branch_at(mesh: Mesh, camera: Camera, pin, swipe, *, pick_pixels: Optional[float] = None,
                     mirror: Optional[Plane] = None) -> SculptResult:
    """Touch form of :func:`delete_branch`: `pin` is a touch (x, y, t), the
    side the surface under the swipe's samples."""
    r = _new_result()
    _check(_c.pam_sculpt_delete_branch_at(r, mesh._h, camera._packed(), _point3(pin, "pin"), _touches(swipe, "swipe"),
                                          _pick_pixels(pick_pixels), _plane(mirror)))
    return _result(r)


class BranchEdit(_OwnedHandle):
    """A detach-or-copy gesture (§6 "Branch cut-copy-and-paste"): rotate the
    branch about its axis, move it to other vertices, paste it. A detached
    branch's gesture is one undo step; each clone of a copy is one. Closing
    (or garbage collection) cancels what is not pasted.

        >>> edit = pamesh.BranchEdit.detach(mesh, pin, side=tip)  # doctest: +SKIP
        >>> edit.rotate(0.5); edit.move_to(target); edit.paste()   # doctest: +SKIP
    """

    __slots__ = ("_handle", "_mesh")
    _destroy = "pam_branch_edit_destroy"

    def __init__(self, handle, mesh: Mesh) -> None:
        self._handle = handle
        self._mesh = mesh  # the mesh must outlive the edit

    @classmethod
    def detach(cls, mesh: Mesh, pin: int, side=None) -> "BranchEdit":
        status, handle = _c.pam_branch_edit_detach(mesh._h, _u32(pin, "pin"),
                                                   None if side is None else _point3(side, "side"))
        _check(status)
        return cls(handle, mesh)

    @classmethod
    def copy(cls, mesh: Mesh, pin: int, side=None) -> "BranchEdit":
        status, handle = _c.pam_branch_edit_copy(mesh._h, _u32(pin, "pin"),
                                                 None if side is None else _point3(side, "side"))
        _check(status)
        return cls(handle, mesh)

    def rotate(self, angle: float) -> None:
        """Spin to `angle` radians about the branch's first skeletal segment."""
        _check(_c.pam_branch_edit_rotate(self._h, _real(angle, "angle")))

    def move_to(self, target: int, *, mirror: Optional[Plane] = None) -> None:
        """Attach at non-pole vertex `target` (a copy: a clone there)."""
        _check(_c.pam_branch_edit_move_to(self._h, _u32(target, "target"), _plane(mirror)))

    def paste(self) -> SculptResult:
        r = _new_result()
        _check(_c.pam_branch_edit_paste(r, self._h))
        return _result(r)

    def cancel(self) -> None:
        _check(_c.pam_branch_edit_cancel(self._h))

    @property
    def vertices(self) -> np.ndarray:
        """The detached branch's vertex ids (int64, read-only); empty once placed."""
        status, n = _c.pam_branch_edit_get_vertices(None, self._h)
        _check(status)
        out = np.empty(n, dtype=np.uint32)
        status, n = _c.pam_branch_edit_get_vertices(out, self._h)
        _check(status)
        ids = out[:n].astype(np.int64)
        ids.flags.writeable = False
        return ids
