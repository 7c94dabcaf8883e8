"""The §6 gestures: posing ("Branch deformation"), sculpting, contouring,
smoothing and patting ("Sculpting and Smoothing") as interactive edits, the
render buffer, and recording and replaying a modelling run.

A gesture is begun once (the analysis: segmentation, affected vertices,
weights), updated any number of times (each update rewrites the affected
vertices from their positions at begin, writes no undo step and costs
O(affected)), then ended (exactly one undo step) or cancelled (bit-exact
restore). A :class:`Gesture` is a context manager that ends on a normal exit
and cancels when the block raises:

    >>> import numpy as np, pamesh
    >>> mesh = pamesh.capsule(rib_loops=21, spines=12, radius=1.0, length=12.0)
    >>> pivot = pamesh.nearest_vertex(mesh, (1, 0, 2))
    >>> with pamesh.pose_at(mesh, pivot) as g:
    ...     g.update(np.diag([1.0, 1.0, 2.0, 1.0]))   # stretch along z
    ...     changed = g.changed()                      # ids, positions, normals
    >>> mesh.journal_info.undo_steps
    1

While a gesture is active its mesh refuses every edit (GroupStateError);
reading the mesh works. Touch forms take samples ``(x, y, t)`` (pixels, y
down, seconds) and a :class:`pamesh.Camera`; 3D forms take vertex ids,
matrices and amounts.

A :class:`Recording` captures the begin/update/end/cancel events of the
gestures given it (``record=``), with their cameras and touch samples, as
plain JSON-serialisable lists and dicts; :func:`replay` drives the same
calls on another mesh, which gives the same bits.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np

from . import capi as _c
from ._errors import _check
from ._handle import _OwnedHandle
from ._inputs import _point3, _real, _u32
from ._mesh import Mesh
from ._sculpt import Camera, SculptResult, _touches, branch_from_stroke

__all__ = [
    "Changed",
    "Gesture",
    "GestureResult",
    "Recording",
    "RenderBuffer",
    "brush_at",
    "contour_at",
    "pat",
    "pose",
    "pose_at",
    "render_buffer",
    "replay",
    "sculpt",
]

#: pam_gesture_kind by name.
_KINDS = {_c.PAM_GESTURE_POSE: "pose", _c.PAM_GESTURE_SCULPT: "sculpt", _c.PAM_GESTURE_SMOOTH_RIBS: "smooth_ribs",
          _c.PAM_GESTURE_SMOOTH: "smooth", _c.PAM_GESTURE_CONTOUR: "contour", _c.PAM_GESTURE_PAT: "pat"}
#: pam_brush_mode by name.
_BRUSH_MODES = {"displace": _c.PAM_BRUSH_DISPLACE, "smooth_ribs": _c.PAM_BRUSH_SMOOTH_RIBS,
                "smooth": _c.PAM_BRUSH_SMOOTH}
_INT_OPTIONS = {"smooth_iterations", "resolution_rounds"}
_FLAG_OPTIONS = {"rotate_ribs", "anisotropic"}


@dataclass(frozen=True)
class Changed:
    """The vertices a gesture wrote after a stamp: ids (uint32), their
    positions and unit normals ((n, 3) float64), and the stamp now (pass it
    as `since` next time to get only what changed after it)."""

    ids: np.ndarray
    positions: np.ndarray
    normals: np.ndarray
    stamp: int


@dataclass(frozen=True)
class GestureResult:
    """What :meth:`Gesture.end` committed (one undo step). With dynamic
    resolution the new vertices are ``range(first_new_vertex,
    first_new_vertex + new_vertices)``; ``renumbered`` says a contraction
    renumbered ids."""

    kind: str
    moved_vertices: int
    updates: int
    first_new_vertex: int = 0
    new_vertices: int = 0
    removed_vertices: int = 0
    refined: int = 0
    contracted: int = 0
    renumbered: bool = False
    converged: bool = True
    mirrored: bool = False


@dataclass(frozen=True)
class RenderBuffer:
    """A whole mesh for drawing: triangles ((T, 3) uint32; quads split along
    their shorter diagonal, as the glTF export), unit vertex normals ((V, 3)
    float64) and the vertices' skeleton-node colours ((V, 3) linear RGB, the
    glTF export's COLOR_0). Positions: ``mesh.positions``."""

    triangles: np.ndarray
    normals: np.ndarray
    colors: np.ndarray


def render_buffer(mesh: Mesh) -> RenderBuffer:
    """The render buffer of `mesh` (O(V + F))."""
    status, nt, nv = _c.pam_mesh_get_render_buffer(None, None, None, mesh._h)
    _check(status)
    triangles = np.empty((nt, 3), dtype=np.uint32)
    normals = np.empty((nv, 3), dtype=np.float64)
    colors = np.empty((nv, 3), dtype=np.float64)
    status, nt, nv = _c.pam_mesh_get_render_buffer(triangles, normals, colors, mesh._h)
    _check(status)
    return RenderBuffer(triangles, normals, colors)


def _options(**given) -> "_c.pam_gesture_options":
    """pam_gesture_options from keyword options (None: the library's
    default); mirror = (point, normal) turns mirror mode on."""
    o = _c.pam_gesture_options()
    _c.pam_gesture_options_init(o)
    for name, value in given.items():
        if value is None:
            continue
        if name == "mirror":
            point, normal = value
            o.set_mirror(*(float(x) for x in _point3(point, "mirror point")),
                         *(float(x) for x in _point3(normal, "mirror normal")))
        elif not hasattr(o, name) or name in ("struct_size", "use_mirror"):
            raise TypeError(f"unknown gesture option {name!r}")
        elif name in _FLAG_OPTIONS:
            setattr(o, name, int(bool(value)))
        elif name in _INT_OPTIONS:
            setattr(o, name, _u32(value, name))
        else:
            setattr(o, name, _real(value, name))
    return o


def _plain_options(given: Dict[str, Any]) -> Dict[str, Any]:
    """The options as JSON values (after the same checks _options makes)."""
    out: Dict[str, Any] = {}
    for name, value in given.items():
        if value is None:
            continue
        if name == "mirror":
            out[name] = [_point3(value[0], "mirror point").tolist(), _point3(value[1], "mirror normal").tolist()]
        elif name in _FLAG_OPTIONS:
            out[name] = bool(value)
        else:
            out[name] = int(value) if name in _INT_OPTIONS else float(value)
    return out


def _camera_dict(camera: Camera) -> Dict[str, Any]:
    packed = camera._packed()
    return {"view": packed[:16].tolist(), "projection": packed[16:32].tolist(),
            "width": float(packed[32]), "height": float(packed[33])}


def _camera_from(d: Dict[str, Any]) -> Camera:
    return Camera(np.asarray(d["view"], dtype=np.float64).reshape(4, 4),
                  np.asarray(d["projection"], dtype=np.float64).reshape(4, 4), float(d["width"]), float(d["height"]))


def _fingers(fingers) -> np.ndarray:
    """Two finger samples as a (2, 3) float64 array of (x, y, t); (x, y)
    pairs get t = 0."""
    array = np.asarray(fingers, dtype=np.float64)
    if array.shape == (2, 2):
        array = np.c_[array, np.zeros(2)]
    if array.shape != (2, 3):
        raise ValueError(f"fingers must be two samples (x, y[, t]), got shape {array.shape}")
    return np.ascontiguousarray(array)


def _touch(sample, name: str) -> np.ndarray:
    array = np.asarray(sample, dtype=np.float64).reshape(-1)
    if array.shape == (2,):
        array = np.append(array, 0.0)
    if array.shape != (3,):
        raise ValueError(f"{name} must be one sample (x, y[, t])")
    return np.ascontiguousarray(array)


class Gesture(_OwnedHandle):
    """One interactive edit of one mesh (pam_gesture). Made by
    :func:`pose`, :func:`pose_at`, :func:`sculpt` or :func:`brush_at`.
    :meth:`update` takes what the gesture's form takes: two finger samples
    (touch forms), a 4x4 matrix (:func:`pose_at`) or an amount
    (:func:`brush_at`). Closing (or garbage collection) cancels an active
    gesture; as a context manager it ends on a normal exit and cancels on an
    exception (the handle then only answers queries until it is closed)."""

    __slots__ = ("_handle", "_mesh", "_form", "_recording")
    _destroy = "pam_gesture_destroy"

    def __init__(self, handle, mesh: Mesh, form: str, recording: Optional["Recording"]) -> None:
        self._handle = handle
        self._mesh = mesh  # the mesh must outlive the gesture
        self._form = form  # "touches", "transform", "amount" or "pats"
        self._recording = recording

    def close(self) -> None:
        """Free the handle (cancelling an active gesture). After its mesh
        was closed the handle cannot be touched any more (the C gesture
        points into the mesh): it is then dropped without a call."""
        handle, self._handle = self._handle, None
        if handle is not None and not self._mesh.closed:
            _c.pam_gesture_destroy(handle)

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # interpreter shutdown: the module may be gone
            pass

    def _log(self, event: Dict[str, Any]) -> None:
        if self._recording is not None:
            self._recording.events.append(event)

    @property
    def mesh(self) -> Mesh:
        return self._mesh

    @property
    def kind(self) -> str:
        """"pose", "sculpt" (bump or dent), "contour", "smooth_ribs",
        "smooth" or "pat"."""
        status, kind, _ = _c.pam_gesture_get_kind(self._h)
        _check(status)
        return _KINDS.get(kind, str(kind))

    @property
    def active(self) -> bool:
        status, _, active = _c.pam_gesture_get_kind(self._h)
        _check(status)
        return bool(active)

    @property
    def stamp(self) -> int:
        """Grows with every update and with cancel."""
        status, stamp = _c.pam_gesture_get_stamp(self._h)
        _check(status)
        return int(stamp)

    def update(self, value) -> None:
        """One frame: fingers ((2, 3) or (2, 2)), a 4x4 matrix, an amount (a
        brush's, a contour's scale) or a pat count, by the gesture's form.
        O(affected)."""
        if self._form == "touches":
            self.update_touches(value)
        elif self._form == "transform":
            self.update_transform(value)
        elif self._form == "pats":
            self.update_pats(value)
        else:
            self.update_amount(value)

    def update_touches(self, fingers) -> None:
        f = _fingers(fingers)
        _check(_c.pam_gesture_update_touches(self._h, f))
        self._log({"event": "update", "fingers": f.tolist()})

    def update_transform(self, matrix) -> None:
        """Pose, 3D form: a row-major 4x4 affine matrix about the pivot
        loop's centre."""
        m = np.ascontiguousarray(np.asarray(matrix, dtype=np.float64))
        if m.shape != (4, 4):
            raise ValueError(f"matrix must be 4x4, got shape {m.shape}")
        _check(_c.pam_gesture_update_transform(self._h, m.reshape(-1)))
        self._log({"event": "update", "matrix": m.reshape(-1).tolist()})

    def update_amount(self, amount: float) -> None:
        """Brushes, 3D form: displacement at the centre (model units; > 0 a
        bump) or the smoothing fraction in [0, 1]."""
        a = float(amount)
        _check(_c.pam_gesture_update_amount(self._h, a))
        self._log({"event": "update", "amount": a})

    def update_pats(self, pats: int) -> None:
        """Patting: the number of pats so far (0: the begin shape)."""
        n = _u32(pats, "pats")
        _check(_c.pam_gesture_update_pats(self._h, n))
        self._log({"event": "update", "pats": n})

    def changed(self, since: int = 0) -> Changed:
        """The vertices written after stamp `since` (0: since begin), their
        positions and normals. O(changed)."""
        status, n, _ = _c.pam_gesture_get_changed(None, None, None, self._h, int(since))
        _check(status)
        ids = np.empty(n, dtype=np.uint32)
        positions = np.empty((n, 3), dtype=np.float64)
        normals = np.empty((n, 3), dtype=np.float64)
        status, n, stamp = _c.pam_gesture_get_changed(ids, positions, normals, self._h, int(since))
        _check(status)
        return Changed(ids, positions, normals, int(stamp))

    def end(self) -> GestureResult:
        """Commit as one undo step (with dynamic resolution inside it when
        target_edge_length was set)."""
        r = _c.pam_gesture_result()
        r.struct_size = 0  # the typemap fills in this module's size
        _check(_c.pam_gesture_end(r, self._h))
        self._log({"event": "end"})
        return GestureResult(_KINDS.get(r.kind, str(r.kind)), int(r.moved_vertices), int(r.updates),
                             int(r.first_new_vertex), int(r.new_vertices), int(r.removed_vertices), int(r.refined),
                             int(r.contracted), bool(r.renumbered), bool(r.converged), bool(r.mirrored))

    def cancel(self) -> None:
        """Restore the positions at begin, bit for bit; no undo step."""
        active = self.active
        _check(_c.pam_gesture_cancel(self._h))
        if active:
            self._log({"event": "cancel"})

    def __exit__(self, exc_type, exc, traceback) -> None:
        # End on a normal exit, cancel on an exception; the handle stays
        # open for queries (changed(), stamp) until close() or collection.
        if self._handle is not None and self.active:
            if exc_type is None:
                self.end()
            else:
                self.cancel()


def _begun(result, mesh: Mesh, form: str, record: Optional["Recording"], event: Dict[str, Any]) -> Gesture:
    status, handle = result
    _check(status)
    if record is not None:
        record.events.append(event)
    return Gesture(handle, mesh, form, record)


def pose(mesh: Mesh, camera: Camera, pivot, fingers, *, pin=None, record: Optional["Recording"] = None,
         **options) -> Gesture:
    """§6 two-finger posing: `pivot` (and the long-press `pin`, None:
    inferred) are touches picking the visible vertices under them;
    `fingers` are the two fingers' first samples. Updates take the fingers
    now: twist rotates about the view vector, spread scales, pan moves.
    Options: rotate_ribs, inferred_pin_radii, pick_pixels, mirror = (point,
    normal) (the same pose at the reflected place too), and the dynamic
    resolution at end: target_edge_length, min_edge_length,
    resolution_rounds."""
    f, q = _fingers(fingers), _touch(pivot, "pivot")
    p = None if pin is None else _touch(pin, "pin")
    result = _c.pam_gesture_begin_pose(mesh._h, camera._packed(), p, q, f, _options(**options))
    return _begun(result, mesh, "touches", record,
                  {"event": "begin", "tool": "pose", "camera": _camera_dict(camera), "pivot": q.tolist(),
                   "pin": None if p is None else p.tolist(), "fingers": f.tolist(), "options": _plain_options(options)})


def pose_at(mesh: Mesh, pivot: int, *, pin: Optional[int] = None, record: Optional["Recording"] = None,
            **options) -> Gesture:
    """§6 posing, 3D form: `pin` and `pivot` vertex ids on different rib
    loops (pin None: inferred from the pivot). Updates take a 4x4 matrix
    about the pivot loop's centre."""
    q = _u32(pivot, "pivot")
    p = _c.PAM_GESTURE_INFERRED_PIN if pin is None else _u32(pin, "pin")
    result = _c.pam_gesture_begin_pose_at(mesh._h, p, q, _options(**options))
    return _begun(result, mesh, "transform", record,
                  {"event": "begin", "tool": "pose_at", "pivot": q, "pin": None if pin is None else p,
                   "options": _plain_options(options)})


def sculpt(mesh: Mesh, camera: Camera, fingers, *, record: Optional["Recording"] = None, **options) -> Gesture:
    """§6 two-finger sculpting, chosen by what the fingers touch: both on
    the model, a bump (gather) or dent (spread) under their midpoint with
    their spread as the reach; both beside it, contouring of the rib loops
    there (spread widens, gather narrows); one on and one off, contouring
    on the outside finger's side only (``kind`` says which). Updates take
    the fingers now. Options: pick_pixels, anisotropic, contour_reach,
    contour_pick_pixels, mirror = (point, normal), and the dynamic
    resolution's."""
    f = _fingers(fingers)
    result = _c.pam_gesture_begin_sculpt(mesh._h, camera._packed(), f, _options(**options))
    return _begun(result, mesh, "touches", record,
                  {"event": "begin", "tool": "sculpt", "camera": _camera_dict(camera), "fingers": f.tolist(),
                   "options": _plain_options(options)})


def brush_at(mesh: Mesh, centre: int, radius: float, mode: str, *,
             record: Optional["Recording"] = None, **options) -> Gesture:
    """A brush at vertex `centre` reaching `radius` (model units): mode
    "displace" (update(amount): a bump > 0 or dent < 0 at the centre),
    "smooth_ribs" (update(fraction in [0, 1]): along the rib loops) or
    "smooth" (all neighbours, volume kept). Options: smooth_iterations,
    mirror = (point, normal), and the dynamic resolution's."""
    if mode not in _BRUSH_MODES:
        raise ValueError(f"mode must be one of {sorted(_BRUSH_MODES)}, not {mode!r}")
    c, r = _u32(centre, "centre"), float(radius)
    result = _c.pam_gesture_begin_brush_at(mesh._h, c, r, _BRUSH_MODES[mode], _options(**options))
    return _begun(result, mesh, "amount", record,
                  {"event": "begin", "tool": "brush_at", "centre": c, "radius": r, "mode": mode,
                   "options": _plain_options(options)})


def pat(mesh: Mesh, camera: Camera, tap, radius_pixels: float, *, record: Optional["Recording"] = None,
        **options) -> Gesture:
    """§6 patting: the spot under the touch `tap` (x, y[, t]), reaching
    `radius_pixels` on screen; update(n) after n pats brings it
    1 - (1 - pat_fraction)^n of the way to its smoothed shape."""
    t, r = _touch(tap, "tap"), float(radius_pixels)
    result = _c.pam_gesture_begin_pat(mesh._h, camera._packed(), t, r, _options(**options))
    return _begun(result, mesh, "pats", record,
                  {"event": "begin", "tool": "pat", "camera": _camera_dict(camera), "tap": t.tolist(), "radius_pixels": r,
                   "options": _plain_options(options)})


def contour_at(mesh: Mesh, loop_vertex: int, *, side=None, axis=None, record: Optional["Recording"] = None,
               **options) -> Gesture:
    """§6 contouring, 3D form: the rib loop of `loop_vertex` and those within
    contour_reach along the skeleton scaled about their centres by
    update(scale) at the centre loop (1: unchanged), falling off to 1 at the
    reach. `side` (a direction, None: both sides) moves only that side;
    `axis` is the direction of anisotropic=True scaling."""
    v = _u32(loop_vertex, "loop_vertex")
    s = None if side is None else _point3(side, "side")
    a = None if axis is None else _point3(axis, "axis")
    result = _c.pam_gesture_begin_contour_at(mesh._h, v, s, a, _options(**options))
    return _begun(result, mesh, "amount", record,
                  {"event": "begin", "tool": "contour_at", "loop_vertex": v,
                   "side": None if s is None else s.tolist(), "axis": None if a is None else a.tolist(),
                   "options": _plain_options(options)})


class Recording:
    """The events of a modelling run as plain lists and dicts (``events``),
    JSON-serialisable: pass ``record=recording`` to the gesture functions,
    and use :meth:`branch_from_stroke` for §6 branch strokes. A float
    survives :meth:`to_json` / :meth:`from_json` exactly, so a replayed
    recording gives the same bits."""

    def __init__(self, events: Optional[List[Dict[str, Any]]] = None) -> None:
        self.events: List[Dict[str, Any]] = [] if events is None else list(events)

    def __len__(self) -> int:
        return len(self.events)

    def to_json(self) -> str:
        return json.dumps(self.events)

    @classmethod
    def from_json(cls, text: str) -> "Recording":
        return cls(json.loads(text))

    def branch_from_stroke(self, mesh: Mesh, camera: Camera, stroke, **options) -> SculptResult:
        """:func:`pamesh.branch_from_stroke`, recorded."""
        s = _touches(stroke, "stroke")
        result = branch_from_stroke(mesh, camera, s, **options)
        self.events.append({"event": "branch_from_stroke", "camera": _camera_dict(camera), "stroke": s.tolist(),
                            "options": _plain_options(options)})
        return result


def replay(mesh: Mesh, recording: Union[Recording, Sequence[Dict[str, Any]]]) -> List[Any]:
    """Drive the recorded calls on `mesh`, in order: each gesture's begin,
    updates and end or cancel, and the recorded branch strokes. Returns the
    results of the ends and strokes. A gesture left active at the end of the
    recording is cancelled. Raises ValueError for a malformed event and the
    library's error for a refused call (the mesh keeps what was done
    before it; an active gesture is cancelled)."""
    events = recording.events if isinstance(recording, Recording) else recording
    results: List[Any] = []
    g: Optional[Gesture] = None
    try:
        for i, e in enumerate(events):
            kind = e.get("event") if isinstance(e, dict) else None
            if kind == "begin":
                if g is not None and g.active:
                    raise ValueError(f"event {i}: a gesture begins while another is active")
                g = _replay_begin(mesh, e, i)
            elif kind in ("update", "end", "cancel"):
                if g is None or not g.active:
                    raise ValueError(f"event {i}: {kind} without an active gesture")
                if kind == "end":
                    results.append(g.end())
                elif kind == "cancel":
                    g.cancel()
                elif "fingers" in e:
                    g.update_touches(e["fingers"])
                elif "matrix" in e:
                    g.update_transform(np.asarray(e["matrix"], dtype=np.float64).reshape(4, 4))
                elif "amount" in e:
                    g.update_amount(e["amount"])
                elif "pats" in e:
                    g.update_pats(e["pats"])
                else:
                    raise ValueError(f"event {i}: an update without fingers, matrix, amount or pats")
            elif kind == "branch_from_stroke":
                results.append(branch_from_stroke(mesh, _camera_from(e["camera"]),
                                                  np.asarray(e["stroke"], dtype=np.float64), **e.get("options", {})))
            else:
                raise ValueError(f"event {i}: unknown event {kind!r}")
    finally:
        if g is not None:
            g.close()
    return results


def _replay_begin(mesh: Mesh, e: Dict[str, Any], i: int) -> Gesture:
    tool, options = e.get("tool"), e.get("options", {})
    if tool == "pose":
        return pose(mesh, _camera_from(e["camera"]), e["pivot"], e["fingers"], pin=e.get("pin"), **options)
    if tool == "pose_at":
        return pose_at(mesh, e["pivot"], pin=e.get("pin"), **options)
    if tool == "sculpt":
        return sculpt(mesh, _camera_from(e["camera"]), e["fingers"], **options)
    if tool == "brush_at":
        return brush_at(mesh, e["centre"], e["radius"], e["mode"], **options)
    if tool == "pat":
        return pat(mesh, _camera_from(e["camera"]), e["tap"], e["radius_pixels"], **options)
    if tool == "contour_at":
        return contour_at(mesh, e["loop_vertex"], side=e.get("side"), axis=e.get("axis"), **options)
    raise ValueError(f"event {i}: unknown tool {tool!r}")
