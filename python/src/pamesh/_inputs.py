"""Input conversion and checking shared by every pamesh module.

Arrays become C-contiguous numpy arrays of the element type pam.h takes,
and scalars Python ints or floats in the range of their C type, so that
bad input raises ValueError, TypeError or the matching pamesh error here
and never reaches C malformed. Everything about the mesh itself (indices
beyond the vertex count, open boundaries, NaN) is left to the library,
whose message the raised pamesh.Error carries.

Option defaults are defined once, in libpam: a keyword argument that is
None keeps the value pam_<x>_options_init put into the options struct,
which is what the `default=` parameter of the scalar helpers below is for.

This module imports only the C mirror, _errors and _types, so the
modules that use it (_mesh, _rig, _convert) import it one way.
"""

from __future__ import annotations

import operator
import os
from typing import List, Optional, Tuple, Union

import numpy as np

from . import capi as _c
from ._errors import InvalidArgumentError
from ._types import EdgeKind

_U32_MAX = 0xFFFFFFFF
_I32_MIN, _I32_MAX = -(2**31), 2**31 - 1
_I64_MAX = 2**63 - 1

PathLike = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]
Seed = Optional[Tuple[int, int, Union[EdgeKind, int, str]]]

# Marks a scalar without a library default: None is then refused like any
# other value of the wrong type.
_REQUIRED = object()


# --- scalars -------------------------------------------------------------------


def _u32(value, name: str, default=_REQUIRED) -> int:
    """value as an int in the uint32_t range; None gives `default` when one is given."""
    if value is None and default is not _REQUIRED:
        return default
    value = operator.index(value)
    if not 0 <= value <= _U32_MAX:
        raise ValueError(f"{name} must be in [0, {_U32_MAX}], not {value}")
    return value


def _c_int(value, name: str) -> int:
    value = operator.index(value)
    if not _I32_MIN <= value <= _I32_MAX:
        raise ValueError(f"{name} must fit a C int, not {value}")
    return value


def _real(value, name: str, default=_REQUIRED) -> float:
    """value as a float; None gives `default` when one is given."""
    if value is None and default is not _REQUIRED:
        return default
    try:
        return float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a real number, not {type(value).__name__}") from None


def _flag(value, default: int) -> int:
    """A C int flag: 1 or 0 by truth value; None gives `default`."""
    if value is None:
        return default
    return 1 if value else 0


def _point3(values, name: str) -> np.ndarray:
    """values as a C-contiguous float64 array of shape (3,)."""
    point = np.asarray(values)
    if point.dtype.kind not in "biuf":
        raise TypeError(f"{name} must hold real numbers, not {point.dtype}")
    if point.shape != (3,):
        raise ValueError(f"{name} must have shape (3,), not {point.shape}")
    return np.ascontiguousarray(point, dtype=np.float64)


def _path(path: PathLike):
    path = os.fspath(path)
    if (b"\0" if isinstance(path, bytes) else "\0") in path:
        raise ValueError("path contains a NUL character")
    return path


# --- arrays --------------------------------------------------------------------


def _float_array(values, name: str, columns: int) -> np.ndarray:
    """values as a C-contiguous float64 array of shape (n, columns)."""
    array = np.asarray(values)
    if array.size == 0 and array.dtype == object:
        array = array.astype(np.float64)
    if array.dtype.kind not in "biuf":
        raise TypeError(f"{name} must hold real numbers, not {array.dtype}")
    array = np.ascontiguousarray(array, dtype=np.float64)
    if array.size == 0 and array.ndim == 1:
        array = array.reshape(0, columns)
    if array.ndim != 2 or array.shape[1] != columns:
        raise ValueError(f"{name} must have shape (n, {columns}), not {array.shape}")
    return array


def _values(values, name: str) -> np.ndarray:
    """values as a C-contiguous 1-D float64 array."""
    array = np.asarray(values)
    if array.size == 0 and array.dtype == object:
        array = array.astype(np.float64)
    if array.dtype.kind not in "biuf":
        raise TypeError(f"{name} must hold real numbers, not {array.dtype}")
    if array.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, not of shape {array.shape}")
    return np.ascontiguousarray(array, dtype=np.float64)


def _index_array(values, name: str, *, negative=ValueError) -> np.ndarray:
    """values as a C-contiguous 1-D uint32 array of ids.

    Negative entries raise `negative` (a ValueError or OutOfRangeError
    class); entries above the uint32 range raise the same.
    """
    array = np.asarray(values)
    if array.size == 0:
        return np.zeros(0, dtype=np.uint32)
    if array.dtype.kind not in "iu":
        raise TypeError(f"{name} must hold integers, not {array.dtype}")
    if array.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, not of shape {array.shape}")
    low, high = int(array.min()), int(array.max())
    if low < 0:
        raise negative(f"{name} holds the negative id {low}")
    if high > _U32_MAX:
        raise negative(f"{name} holds the id {high}, beyond the uint32 range")
    return np.ascontiguousarray(array, dtype=np.uint32)


def _faces_arrays(faces) -> Tuple[np.ndarray, np.ndarray]:
    """Face sizes and flat indices from an (m, k) integer array or a
    sequence of vertex-index sequences."""
    if isinstance(faces, np.ndarray) and faces.ndim == 2:
        if faces.dtype.kind not in "iu":
            raise TypeError(f"faces must hold integers, not {faces.dtype}")
        sizes = np.full(faces.shape[0], faces.shape[1], dtype=np.uint32)
        return sizes, _index_array(faces.reshape(-1), "faces")
    if isinstance(faces, np.ndarray) and faces.ndim != 1:
        raise ValueError(f"a face array must have shape (m, 3) or (m, 4), not {faces.shape}")
    if isinstance(faces, (str, bytes)):
        raise TypeError("faces must be a sequence of vertex-index sequences")
    sizes: List[int] = []
    flat: List[np.ndarray] = []
    for i, face in enumerate(faces):
        corners = np.asarray(face)
        if corners.ndim != 1:
            raise ValueError(f"face {i} must be a sequence of vertex indices")
        sizes.append(corners.size)
        flat.append(_index_array(corners, f"face {i}"))
    indices = np.concatenate(flat) if flat else np.zeros(0, dtype=np.uint32)
    return np.asarray(sizes, dtype=np.uint32), np.ascontiguousarray(indices, dtype=np.uint32)


def _triangles(values, name: str = "triangles") -> np.ndarray:
    """values as a C-contiguous (m, 3) uint32 array of vertex indices.

    Indices that uint32 cannot hold (negative or too large) raise
    InvalidArgumentError, as the library does for indices beyond the
    vertex count."""
    array = np.asarray(values)
    if array.size == 0 and array.ndim <= 1:
        return np.zeros((0, 3), dtype=np.uint32)
    if array.dtype.kind not in "iu":
        raise TypeError(f"{name} must hold integers, not {array.dtype}")
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"{name} must have shape (m, 3), not {array.shape}")
    if array.size:
        low, high = int(array.min()), int(array.max())
        if low < 0:
            raise InvalidArgumentError(f"{name} hold the negative vertex index {low}")
        if high > _U32_MAX:
            raise InvalidArgumentError(f"{name} hold the vertex index {high}, beyond the uint32 range")
    return np.ascontiguousarray(array, dtype=np.uint32)


def _mesh_arrays(positions, triangles) -> Tuple[np.ndarray, np.ndarray]:
    """A triangle mesh as (positions (n, 3) float64, triangles (m, 3) uint32)."""
    return _float_array(positions, "positions", 3), _triangles(triangles)


# --- outputs -----------------------------------------------------------------------


def _ids(array: np.ndarray) -> np.ndarray:
    """An id or count array as int64, the integer type that mixes with
    Python ints and with other numpy integers without becoming float64
    (uint32 + int64 gives float64 under numpy's promotion rules)."""
    if array.dtype.kind in "iu" and array.dtype != np.int64 and array.dtype.itemsize >= 2:
        return array.astype(np.int64)
    return array


def _frozen(array: np.ndarray) -> np.ndarray:
    """What an array property returns: ids as int64 (see _ids), and read-only,
    so that an in-place edit such as ``mesh.positions[0] += 1``, which could
    never reach the mesh, raises instead of being silently lost."""
    array = _ids(array)
    array.flags.writeable = False
    return array


# --- option structs --------------------------------------------------------------


def _label_options(seed: Seed):
    """A pam_label_options for a seed (a, b, kind), or None for no seed."""
    if seed is None:
        return None
    try:
        a, b, kind = seed
    except (TypeError, ValueError):
        raise TypeError("seed must be None or a tuple (vertex_a, vertex_b, kind)") from None
    a, b = operator.index(a), operator.index(b)
    for name, vertex in (("vertex_a", a), ("vertex_b", b)):
        if not 0 <= vertex <= _I64_MAX:
            # The library reports seeds naming no vertex the same way.
            raise InvalidArgumentError(f"seed {name} {vertex} is not a vertex id")
    if isinstance(kind, str):
        try:
            kind = EdgeKind[kind.upper()]
        except KeyError:
            raise ValueError(f"seed kind must be 'rib' or 'spine', not {kind!r}") from None
    kind = EdgeKind(operator.index(kind))
    options = _c.pam_label_options()
    _c.pam_label_options_init(options)
    options.seed_vertex_a = a
    options.seed_vertex_b = b
    options.seed_kind = int(kind)
    return options
