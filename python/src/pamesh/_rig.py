"""pamesh.Rig: the animation skeleton and skin weights of §5.

A rig is made from a closed PAM: the joint hierarchy over its line
skeleton, the animation skeleton with the straight joints collapsed, and
up to four skin weights per vertex. It copies the rest positions, so it
stays valid when the mesh is edited or closed. Arrays come out as fresh
numpy copies.
"""

from __future__ import annotations

import operator
from typing import Optional, Tuple

import numpy as np

from . import capi as _c
from ._errors import OutOfRangeError, _check
from ._handle import _RigHandle
from ._inputs import _U32_MAX, _frozen, _real, _u32
from ._mesh import Mesh


class Rig(_RigHandle):
    """The rig of a PAM (§5): joints, their hierarchy and the skin weights.

    Rig(mesh, root_vertex=None, straight_angle=None, branch_collapses=None)
    roots the joint hierarchy at the skeleton node holding `root_vertex`
    (None: the skeleton's centre, so every tip is a leaf), collapses joints
    straighter than `straight_angle` degrees (in (0, 180]) and moves each
    branching joint up to `branch_collapses` nodes towards the root; None
    for either is the library's default (pam_rig_options_init, see pam.h;
    the paper's threshold for the angle). Joints are numbered parents first;
    joint 0 is the root.

    Raises TypeError (not a Mesh), OutOfRangeError (root_vertex is not a
    vertex), InvalidArgumentError (straight_angle outside (0, 180]) and
    NotPamError (an open or invalid PAM). The handle is freed by close(),
    by leaving a ``with`` block, or when the object is garbage collected.
    """

    __slots__ = ("_handle", "__weakref__")

    def __init__(self, mesh: Mesh, root_vertex: Optional[int] = None, straight_angle: Optional[float] = None,
                 branch_collapses: Optional[int] = None) -> None:
        self._handle = None
        if not isinstance(mesh, Mesh):
            raise TypeError(f"mesh must be a pamesh.Mesh, not {type(mesh).__name__}")
        options = _c.pam_rig_options()
        _c.pam_rig_options_init(options)
        if root_vertex is not None:
            root = operator.index(root_vertex)
            # UINT32_MAX is the C API's "centre" marker, never a vertex here.
            if not 0 <= root < _U32_MAX:
                raise OutOfRangeError(f"root_vertex {root} is not a vertex id")
            options.root_vertex = root
        options.straight_angle_degrees = _real(straight_angle, "straight_angle",
                                               default=options.straight_angle_degrees)
        options.branch_collapses = _u32(branch_collapses, "branch_collapses", default=options.branch_collapses)
        status, handle = _c.pam_rig_create(mesh._h, options)
        _check(status)
        self._handle = handle

    # --- lifetime: close(), with, closed (_handle._OwnedHandle) -------------------

    def __repr__(self) -> str:
        if self._handle is None:
            return "<pamesh.Rig (closed)>"
        return f"<pamesh.Rig {self.joint_count} joints, {len(self.leaves)} leaves, {self.vertex_count} vertices>"

    # --- reading -----------------------------------------------------------------

    def _counts(self) -> Tuple[int, int]:
        status, joints, vertices = _c.pam_rig_get_counts(self._h)
        _check(status)
        return joints, vertices

    @property
    def joint_count(self) -> int:
        return self._counts()[0]

    @property
    def vertex_count(self) -> int:
        """The vertex count of the mesh the rig was made from."""
        return self._counts()[1]

    @property
    def joint_positions(self) -> np.ndarray:
        """Rest positions of the joints (skeleton node barycentres), (J, 3) float64."""
        out = np.empty((self.joint_count, 3), dtype=np.float64)
        _check(_c.pam_rig_get_joints(out, None, None, self._h)[0])
        return _frozen(out)

    @property
    def parents(self) -> np.ndarray:
        """The parent joint of every joint, -1 for a root, (J,) int64 (read-only); parents come first."""
        out = np.empty(self.joint_count, dtype=np.int32)
        _check(_c.pam_rig_get_joints(None, out, None, self._h)[0])
        return _frozen(out)

    @property
    def nodes(self) -> np.ndarray:
        """The skeleton node of every joint (Mesh.skeleton_nodes numbering), (J,) int64 (read-only)."""
        out = np.empty(self.joint_count, dtype=np.uint32)
        _check(_c.pam_rig_get_joints(None, None, out, self._h)[0])
        return _frozen(out)

    @property
    def leaves(self) -> np.ndarray:
        """The joints without children, ascending, int64."""
        parents = self.parents
        has_child = np.zeros(parents.shape[0], dtype=bool)
        has_child[parents[parents >= 0]] = True
        return _frozen(np.flatnonzero(~has_child))

    @property
    def weights(self) -> Tuple[np.ndarray, np.ndarray]:
        """The skin weights: (joints (V, 4) int64, weights (V, 4) float64), read-only,
        each row sorted by decreasing weight and summing to 1; unused slots
        hold joint 0 with weight 0."""
        vertices = self.vertex_count
        joints = np.empty((vertices, 4), dtype=np.uint32)
        weights = np.empty((vertices, 4), dtype=np.float64)
        _check(_c.pam_rig_get_weights(joints, weights, self._h)[0])
        return _frozen(joints), _frozen(weights)

    # --- posing ------------------------------------------------------------------

    def pose(self, rotations) -> np.ndarray:
        """Linear blend skinning of the rest positions: `rotations` holds one
        quaternion (w, x, y, z) per joint, (J, 4) real numbers, each the
        joint's local rotation about its rest position, composed parent first
        (normalised here; (1, 0, 0, 0) is no rotation). Returns the posed
        vertex positions, (V, 3) float64.

        Raises TypeError/ValueError (not (J, 4) real numbers),
        NonFiniteError (NaN or infinite), InvalidArgumentError (a zero
        quaternion). Cost O(V + J)."""
        array = np.asarray(rotations)
        if array.dtype.kind not in "biuf":
            raise TypeError(f"rotations must hold real numbers, not {array.dtype}")
        joints = self.joint_count
        if array.shape != (joints, 4):
            raise ValueError(f"rotations must have shape ({joints}, 4), one quaternion per joint, not {array.shape}")
        array = np.ascontiguousarray(array, dtype=np.float64)
        out = np.empty((self.vertex_count, 3), dtype=np.float64)
        _check(_c.pam_rig_pose(out, self._h, array)[0])
        return out

    def identity_rotations(self) -> np.ndarray:
        """(J, 4) float64 rows (1, 0, 0, 0): the rest pose, to edit and pass to pose()."""
        q = np.zeros((self.joint_count, 4), dtype=np.float64)
        q[:, 0] = 1
        return q
