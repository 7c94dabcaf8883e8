"""pamesh: Polar-Annular Meshes (PAMs) from Python.

A PAM is a closed triangle/quad mesh whose quads form rings (annular
regions) and whose triangles form fans around poles (polar regions); its
rib loops embed a line skeleton in the connectivity.

    >>> import pamesh
    >>> with pamesh.capsule(rib_loops=4, spines=8) as mesh:
    ...     mesh.counts.poles
    2

Arrays go in and out as numpy arrays (positions (n, 3) float64, ids
uint32). Failures raise subclasses of pamesh.Error carrying the library's
status code and message. The one-to-one mirror of the C API is
pamesh.capi.
"""

from . import capi
from ._errors import (
    AmbiguousLabellingError,
    BufferTooSmallError,
    CancelledError,
    Error,
    GroupStateError,
    InternalError,
    InvalidArgumentError,
    InvalidMeshError,
    NonFiniteError,
    NothingToRedoError,
    NothingToUndoError,
    NotPamError,
    OutOfMemoryError,
    OutOfRangeError,
    PamIOError,
    error_class,
)
from ._mesh import (
    Mesh,
    branch,
    capsule,
    from_arrays,
    from_polygons,
    junction,
    load,
    octahedron,
    torus,
)
from ._types import (
    Branch,
    Counts,
    EdgeKind,
    Element,
    JournalInfo,
    NodeKind,
    RegionKind,
    Rule,
    Status,
    Violation,
)

#: Short spelling of OutOfMemoryError.
OutOfMemory = OutOfMemoryError

#: The version of the loaded library, e.g. "0.1.0".
__version__: str = capi.pam_version()

# The extension was compiled against one pam.h; a library of another major
# version has a different ABI and must not be called through it.
if capi.pam_version_number() // 10000 != capi.PAM_VERSION_MAJOR:
    raise ImportError(
        f"pamesh: the loaded library is version {__version__}, but the module was built "
        f"for major version {capi.PAM_VERSION_MAJOR}"
    )

__all__ = [
    "AmbiguousLabellingError",
    "Branch",
    "BufferTooSmallError",
    "CancelledError",
    "Counts",
    "EdgeKind",
    "Element",
    "Error",
    "GroupStateError",
    "InternalError",
    "InvalidArgumentError",
    "InvalidMeshError",
    "JournalInfo",
    "Mesh",
    "NodeKind",
    "NonFiniteError",
    "NotPamError",
    "NothingToRedoError",
    "NothingToUndoError",
    "OutOfMemory",
    "OutOfMemoryError",
    "OutOfRangeError",
    "PamIOError",
    "RegionKind",
    "Rule",
    "Status",
    "Violation",
    "branch",
    "capi",
    "capsule",
    "error_class",
    "from_arrays",
    "from_polygons",
    "junction",
    "load",
    "octahedron",
    "torus",
]
