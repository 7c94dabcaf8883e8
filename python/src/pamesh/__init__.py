"""pamesh: Polar-Annular Meshes (PAMs) from Python.

A PAM is a closed triangle/quad mesh whose quads form rings (annular
regions) and whose triangles form fans around poles (polar regions); its
rib loops embed a line skeleton in the connectivity.

    >>> import pamesh
    >>> with pamesh.capsule(rib_loops=4, spines=8) as mesh:
    ...     mesh.counts.poles
    2

Triangle meshes become PAMs by slicing a scalar field (§4):

    >>> positions, triangles, tips = pamesh.example_creature(legs=4, resolution=32)
    >>> mesh, report = pamesh.convert(positions, triangles, slices=40)
    >>> report["poles"]
    6

The rig of §5 (animation skeleton and skin weights) poses it and goes
into a skinned glTF:

    >>> rig = pamesh.Rig(mesh)
    >>> len(rig.leaves)
    6

Arrays go in and out as numpy arrays (positions (n, 3) float64, ids and
counts int64, so they never promote to float; any integer dtype is taken on
input). Array properties are read-only, so ``mesh.positions[0] += 1``
raises instead of editing a copy; assign ``mesh.positions = p`` instead.
Meshes pickle (through their arrays and labels), convert to and from
trimesh (Mesh.to_trimesh, Mesh.from_trimesh, pamesh.convert(trimesh_mesh))
and draw themselves (Mesh.render, and as a picture in a notebook).
Failures raise subclasses of pamesh.Error carrying the library's status
code and message. The one-to-one mirror of the C API is pamesh.capi.
"""

from . import capi
from ._errors import (
    AmbiguousLabellingError,
    BufferTooSmallError,
    CancelledError,
    ConversionFailedError,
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
from ._rig import Rig
from . import _sculpt as sculpt
from ._sculpt import (
    BranchEdit,
    Camera,
    Hit,
    SculptResult,
    branch_from_stroke,
    cast_ray,
    create_branch,
    create_shape,
    create_shape_from_touches,
    delete_branch,
    delete_branch_at,
    empty,
    extend_branch,
    nearest_pole,
    nearest_vertex,
    pick_pole,
    pick_surface,
    pick_vertex,
)
from . import _gesture as gestures
from ._gesture import (
    Changed,
    Gesture,
    GestureResult,
    Recording,
    RenderBuffer,
    brush_at,
    contour_at,
    pat,
    pose,
    pose_at,
    render_buffer,
    replay,
    sculpt as sculpt_gesture,
)
from ._convert import (
    REPORT_FIELDS,
    auto_constraints,
    convert,
    convert_field,
    convert_file,
    example_creature,
    read_triangles,
    field_coordinate,
    field_harmonic,
)
from ._types import (
    Branch,
    ConvertStage,
    Counts,
    EdgeKind,
    Element,
    FieldKind,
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
    "sculpt",
    "gestures",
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
    "sculpt_gesture",
    "BranchEdit",
    "Camera",
    "Hit",
    "SculptResult",
    "branch_from_stroke",
    "cast_ray",
    "create_branch",
    "create_shape",
    "create_shape_from_touches",
    "delete_branch",
    "delete_branch_at",
    "empty",
    "extend_branch",
    "nearest_pole",
    "nearest_vertex",
    "pick_pole",
    "pick_surface",
    "pick_vertex",
    "AmbiguousLabellingError",
    "Branch",
    "BufferTooSmallError",
    "CancelledError",
    "ConversionFailedError",
    "ConvertStage",
    "Counts",
    "EdgeKind",
    "Element",
    "Error",
    "FieldKind",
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
    "REPORT_FIELDS",
    "RegionKind",
    "Rig",
    "Rule",
    "Status",
    "Violation",
    "auto_constraints",
    "branch",
    "capi",
    "capsule",
    "convert",
    "convert_field",
    "convert_file",
    "error_class",
    "example_creature",
    "read_triangles",
    "field_coordinate",
    "field_harmonic",
    "from_arrays",
    "from_polygons",
    "junction",
    "load",
    "octahedron",
    "torus",
]
