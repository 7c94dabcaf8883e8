"""pamesh.Mesh: a PAM handle with numpy arrays in and out.

Array properties (positions, face_sizes, poles, ...) return read-only
arrays, so an in-place edit that could never reach the mesh raises
(``mesh.positions[0] += 1``: ValueError, assignment destination is
read-only); assign a whole array or call set_positions instead, or take
``.copy()`` to edit freely. Ids and counts are int64 whatever the C type,
so they mix with Python ints without turning into float64; any integer
dtype is accepted on input. Arrays that methods compute (refine_region's
new ids, quad_mesh, ...) are ordinary writeable arrays. Inputs are
converted and checked by _inputs (shapes, element types, index ranges that
C types cannot hold) so that bad input raises ValueError, TypeError or the
matching pamesh error and never reaches C malformed. An option given as
None keeps the library's default (pam_<x>_options_init; see pam.h).
"""

from __future__ import annotations

import operator
import os
from typing import List, Optional, Tuple

import numpy as np

from . import capi as _c
from ._errors import AmbiguousLabellingError, Error, InvalidArgumentError, InvalidMeshError, NotPamError, OutOfRangeError, _check
from . import _render, _trimesh
from ._handle import _OwnedHandle, _RigHandle
from ._progress import StageProgress, stage_progress
from ._inputs import (
    _U32_MAX,
    PathLike,
    Seed,
    _c_int,
    _faces_arrays,
    _flag,
    _float_array,
    _frozen,
    _ids,
    _index_array,
    _label_options,
    _mesh_arrays,
    _path,
    _point3,
    _real,
    _u32,
)
from ._types import Branch, Counts, EdgeKind, JournalInfo, Violation


def _violation_of(record) -> Optional[Violation]:
    return None if record.rule == _c.PAM_RULE_NONE else Violation._from_c(record)


def _new_violation():
    record = _c.pam_violation()
    _c.pam_violation_init(record)
    return record


# --- the mesh ------------------------------------------------------------------------


class Mesh(_OwnedHandle):
    """A Polar-Annular Mesh with its derived structure and undo journal.

    Create one with Mesh.from_polygons, Mesh.from_arrays, Mesh.load or the
    fixtures (Mesh.capsule, torus, octahedron, junction, branch). The handle is
    freed by close(), by leaving a ``with`` block, or when the object is
    garbage collected. A Mesh is used by one thread at a time.
    """

    __slots__ = ("_handle", "__weakref__")
    _destroy = "pam_mesh_destroy"

    def __init__(self, positions=None, faces=None, seed: Seed = None) -> None:
        """Mesh(positions, faces, seed=None) is Mesh.from_polygons(positions,
        faces, seed); see there. Other constructors: Mesh.from_arrays,
        Mesh.from_trimesh, Mesh.load, the fixtures (pamesh.capsule(), ...)
        and pamesh.convert for triangle meshes that are not PAMs."""
        self._handle = None
        if positions is None or faces is None:
            raise TypeError(
                "Mesh(positions, faces) takes the vertices and faces of a PAM; other meshes come "
                "from Mesh.load, Mesh.from_trimesh, a fixture such as pamesh.capsule(), or "
                "pamesh.convert for a triangle mesh"
            )
        built = Mesh.from_polygons(positions, faces, seed=seed)
        self._handle, built._handle = built._handle, None

    # --- trimesh, pickling and pictures ------------------------------------------

    @classmethod
    def from_trimesh(cls, mesh, seed: Seed = None) -> "Mesh":
        """The PAM a trimesh.Trimesh holds: quads are rebuilt from the
        'pam_face' face attribute that to_trimesh writes (so
        ``Mesh.from_trimesh(m.to_trimesh())`` has m's faces, ids and
        labels); without it the triangles are taken as they are (a triangle
        PAM such as the octahedron). An ordinary triangle mesh is not a PAM:
        NotPamError says so, and pamesh.convert(mesh) makes one from it.
        Raises as from_polygons; ValueError for a bad 'pam_face' attribute."""
        positions, sizes, indices = _trimesh.polygons_of(mesh)
        try:
            return cls.from_arrays(positions, sizes, indices, seed=seed)
        except (NotPamError, InvalidMeshError) as error:
            if (sizes == 3).all():
                error.message = (f"{error.message}; this triangle mesh is not a PAM: "
                                 "pamesh.convert(mesh) converts it into one")
                error.args = (error.message,)
            raise

    def to_trimesh(self):
        """This mesh as a trimesh.Trimesh (process=False, so vertex ids are
        kept): quads split into two triangles along the shorter diagonal,
        faces in order; face_attributes 'pam_face' (the PAM face of each
        triangle), 'pam_region' and 'pam_coregion'; vertex_attributes
        'pam_skeleton_node'; metadata['pam'] with poles, region kinds and
        the skeleton (nodes, node kinds, arcs). Needs trimesh. O(faces)."""
        return _trimesh.to_trimesh(self)

    def __reduce__(self):
        # Pickled through its arrays: positions, faces, one seed edge with
        # its kind (so the labelling is the same), every edge's kind to check
        # it, and the kept source. The journal is not pickled.
        sizes, indices = self._faces_both()
        edges, kinds = self._edges_both()
        seed = (int(edges[0, 0]), int(edges[0, 1]), int(kinds[0])) if edges.shape[0] else None
        state = {
            "positions": np.array(self.positions),
            "face_sizes": sizes,
            "face_indices": indices,
            "seed": seed,
            "edges": edges,
            "edge_kinds": kinds,
            "source": None if self.source is None else tuple(np.array(a) for a in self.source),
        }
        return (_unpickle_mesh, (state,))

    def render(self, path: Optional[PathLike] = None, **options) -> bytes:
        """A PNG picture of the mesh: faces coloured by region (polar caps
        paler), rib loops and the line skeleton drawn, poles marked; headless
        (matplotlib's Agg backend). Writes it to `path` when given and
        returns the PNG bytes. Options: size=(width, height) in pixels
        (default (800, 600)), view=(elevation, azimuth) in degrees, up
        ("x", "y" or "z", default "z"; many scanned models are "y"), skeleton,
        poles (bools, default True), ribs (draw rib edges over the faces,
        default False), background (a colour), title.
        Needs matplotlib. Cost O(faces log faces)."""
        return _render.render_png(self, path, **options)

    def show(self, **options) -> None:
        """Show render(**options): inline in a notebook (IPython's display),
        otherwise in a matplotlib window. Needs matplotlib."""
        _render.show(self, **options)

    def _repr_png_(self) -> Optional[bytes]:
        """The notebook picture (a small render); None when closed or when
        matplotlib is missing, so the text repr is shown instead."""
        if self._handle is None:
            return None
        try:
            return self.render(size=(480, 360))
        except ImportError:
            return None

    @classmethod
    def _adopt(cls, handle) -> "Mesh":
        mesh = object.__new__(cls)
        mesh._handle = handle
        return mesh

    @classmethod
    def _create(cls, result) -> "Mesh":
        status, handle = result
        _check(status)
        return cls._adopt(handle)

    # --- construction ------------------------------------------------------------

    @classmethod
    def from_polygons(cls, positions, faces, seed: Seed = None) -> "Mesh":
        """Build and label a PAM from vertex positions and faces.

        positions: (n, 3) real numbers. faces: an (m, 3) or (m, 4) integer
        array, or a sequence of vertex-index sequences (triangles and quads,
        counter-clockwise seen from outside). seed: None, or an edge
        (vertex_a, vertex_b, kind) with kind an EdgeKind, 0/1 or
        "rib"/"spine" — needed for pure-quad and pure-triangle meshes.

        Raises InvalidMeshError (not a closed manifold) or NotPamError
        (breaks Definition 1), both with ``violation`` set;
        AmbiguousLabellingError when a seed is needed; NonFiniteError.
        """
        sizes, indices = _faces_arrays(faces)
        return cls.from_arrays(positions, sizes, indices, seed=seed)

    @classmethod
    def from_arrays(cls, positions, face_sizes, face_indices, seed: Seed = None) -> "Mesh":
        """Like from_polygons, with faces as one size per face plus the flat
        list of their vertex indices (the layout of pam.h)."""
        positions = _float_array(positions, "positions", 3)
        sizes = _index_array(face_sizes, "face_sizes")
        indices = _index_array(face_indices, "face_indices")
        if int(sizes.sum(dtype=np.uint64)) != indices.size:
            raise ValueError(
                f"face sizes add up to {int(sizes.sum(dtype=np.uint64))} "
                f"but {indices.size} face indices were given"
            )
        options = _label_options(seed)
        violation = _new_violation()
        status, handle = _c.pam_mesh_create_from_polygons(violation, positions, sizes, indices, options)
        _check(status, _violation_of(violation))
        return cls._adopt(handle)

    @classmethod
    def load(cls, path: PathLike, seed: Seed = None) -> "Mesh":
        """Load an OBJ, PLY or OFF file (by extension) and label it.

        Raises PamIOError for a missing or unreadable file, otherwise as
        from_polygons; a file that is not a PAM (an ordinary triangle mesh)
        raises NotPamError whose message points to pamesh.convert_file."""
        options = _label_options(seed)
        violation = _new_violation()
        status, handle = _c.pam_mesh_create_from_file(violation, _path(path), options)
        try:
            _check(status, _violation_of(violation))
        except (NotPamError, InvalidMeshError, AmbiguousLabellingError) as error:
            if status == _c.PAM_ERR_NOT_PAM or status == _c.PAM_ERR_AMBIGUOUS_LABELLING:
                error.message = (f"{error.message}; '{os.fsdecode(path)}' is not a PAM — to turn a "
                                 "closed triangle mesh into one, use pamesh.convert_file(path)")
                error.args = (error.message,)
            raise
        return cls._adopt(handle)

    @classmethod
    def capsule(cls, rib_loops: Optional[int] = None, spines: Optional[int] = None,
                radius: Optional[float] = None, length: Optional[float] = None) -> "Mesh":
        """The capsule of Figure 4b along the z axis: `rib_loops` loops of
        `spines` vertices between two polar fans, `length` between the poles.
        Each option None is the library's default (pam_capsule_options_init,
        see pam.h). InvalidArgumentError for rib_loops < 1, spines < 3 or a
        radius or length that is not positive."""
        options = _c.pam_capsule_options()
        _c.pam_capsule_options_init(options)
        options.rib_loops = _u32(rib_loops, "rib_loops", default=options.rib_loops)
        options.spines = _u32(spines, "spines", default=options.spines)
        options.radius = _real(radius, "radius", default=options.radius)
        options.length = _real(length, "length", default=options.length)
        return cls._create(_c.pam_mesh_create_capsule(options))

    @classmethod
    def torus(cls, major_segments: Optional[int] = None, minor_segments: Optional[int] = None,
              major_radius: Optional[float] = None, minor_radius: Optional[float] = None,
              ribs_around_tube: Optional[bool] = None) -> "Mesh":
        """A quad torus around the z axis (Figure 4a). With ribs_around_tube
        the rib loops are the small circles around the tube (a skeleton cycle
        of major_segments nodes), otherwise they run around the z axis. Each
        option None is the library's default (pam_torus_options_init, see
        pam.h). InvalidArgumentError for fewer than 3 segments or radii
        outside 0 < minor_radius < major_radius."""
        options = _c.pam_torus_options()
        _c.pam_torus_options_init(options)
        options.major_segments = _u32(major_segments, "major_segments", default=options.major_segments)
        options.minor_segments = _u32(minor_segments, "minor_segments", default=options.minor_segments)
        options.major_radius = _real(major_radius, "major_radius", default=options.major_radius)
        options.minor_radius = _real(minor_radius, "minor_radius", default=options.minor_radius)
        options.ribs_around_tube = _flag(ribs_around_tube, options.ribs_around_tube)
        return cls._create(_c.pam_mesh_create_torus(options))

    @classmethod
    def octahedron(cls, size: float = 1.0, pole_axis: int = 2) -> "Mesh":
        """The octahedron of Figure 4c with half-diagonal `size` and its
        poles on axis `pole_axis` (0 = x, 1 = y, 2 = z)."""
        return cls._create(
            _c.pam_mesh_create_octahedron(_real(size, "size"), _c_int(pole_axis, "pole_axis"))
        )

    @classmethod
    def junction(cls, arc_vertices: Optional[int] = None, loops_per_branch: Optional[int] = None,
                 branch_length: Optional[float] = None, radius: Optional[float] = None) -> "Mesh":
        """Three capped branches meeting at a junction (Figure 4d), each with
        `loops_per_branch` rib loops of 2 * (arc_vertices + 1) vertices. Each
        option None is the library's default (pam_junction_options_init, see
        pam.h). InvalidArgumentError for counts below 1 or a length or radius
        that is not positive."""
        options = _c.pam_junction_options()
        _c.pam_junction_options_init(options)
        options.arc_vertices = _u32(arc_vertices, "arc_vertices", default=options.arc_vertices)
        options.loops_per_branch = _u32(loops_per_branch, "loops_per_branch",
                                        default=options.loops_per_branch)
        options.branch_length = _real(branch_length, "branch_length", default=options.branch_length)
        options.radius = _real(radius, "radius", default=options.radius)
        return cls._create(_c.pam_mesh_create_junction(options))

    @classmethod
    def branch(cls, rib_loops: int, spines: int, radius: float = 0.5,
               length: float = 2.0) -> "Mesh":
        """A PAM feature to attach (§3.1, Figure 5c): an open capsule whose
        base rib loop of `spines` edges (vertices 0..spines-1) is left open,
        with `rib_loops` loops in all and a polar cap; the base is centred at
        the origin in z = 0 and the branch extends along +z. It is an open
        PAM: validate it with allow_rib_boundaries=True, attach it with
        attach_feature. InvalidArgumentError for spines < 3, rib_loops < 1
        or a radius or length that is not positive."""
        return cls._create(
            _c.pam_mesh_create_branch(
                _u32(rib_loops, "rib_loops"), _u32(spines, "spines"),
                _real(radius, "radius"), _real(length, "length"),
            )
        )

    def clone(self) -> "Mesh":
        """A deep copy of positions, connectivity and labels, with an empty journal."""
        return self._create(_c.pam_mesh_clone(self._h))

    __copy__ = clone

    def __deepcopy__(self, memo) -> "Mesh":
        return self.clone()

    # --- lifetime: close(), with, closed (_handle._OwnedHandle) -------------------

    def __repr__(self) -> str:
        if self._handle is None:
            return "<pamesh.Mesh (closed)>"
        c = self.counts
        return (
            f"<pamesh.Mesh {c.vertices} vertices, {c.faces} faces "
            f"({c.triangles} triangles, {c.quads} quads), {c.poles} poles, "
            f"{c.rib_loops} rib loops>"
        )

    # --- reading -----------------------------------------------------------------

    def _fetch(self, function, dtype, row: Tuple[int, ...] = ()) -> np.ndarray:
        """Query-then-fill one array."""
        handle = self._h
        status, count = function(None, handle)
        _check(status)
        out = np.empty((count,) + row, dtype=dtype)
        status, count = function(out, handle)
        _check(status)
        return _frozen(out[:count])

    @property
    def counts(self) -> Counts:
        """Element counts (vertices, faces, poles, regions, rib loops, ...)."""
        record = _c.pam_counts()
        record.struct_size = 0  # 0: the size this module was built with
        _check(_c.pam_mesh_get_counts(record, self._h))
        return Counts._from_c(record)

    @property
    def positions(self) -> np.ndarray:
        """Vertex positions, an (n, 3) float64 read-only copy. Assigning an
        (n, 3) array moves every vertex (one journal step); edit a
        ``.copy()`` and assign it back."""
        return self._fetch(_c.pam_mesh_get_positions, np.float64, (3,))

    @positions.setter
    def positions(self, positions) -> None:
        self.set_positions(None, positions)

    def set_positions(self, ids, positions) -> None:
        """Move vertices `ids` (None: all, in order) to `positions` ((k, 3)).

        Raises OutOfRangeError for a bad id, NonFiniteError for NaN/inf,
        ValueError when the shapes disagree. One journal step."""
        positions = _float_array(positions, "positions", 3)
        if ids is not None:
            ids = _index_array(ids, "ids", negative=OutOfRangeError)
            if ids.shape[0] != positions.shape[0]:
                raise ValueError(f"{ids.shape[0]} ids but {positions.shape[0]} positions")
        _check(_c.pam_mesh_set_positions(self._h, ids, positions))

    @property
    def face_sizes(self) -> np.ndarray:
        """The corner count (3 or 4) of every face, int64 (read-only)."""
        handle = self._h
        status, faces, _ = _c.pam_mesh_get_faces(None, None, handle)
        _check(status)
        sizes = np.empty(faces, dtype=np.uint32)
        status, faces, _ = _c.pam_mesh_get_faces(sizes, None, handle)
        _check(status)
        return _frozen(sizes[:faces])

    @property
    def face_indices(self) -> np.ndarray:
        """The vertex indices of all faces, flat and in face order, int64 (read-only)."""
        handle = self._h
        status, _, count = _c.pam_mesh_get_faces(None, None, handle)
        _check(status)
        indices = np.empty(count, dtype=np.uint32)
        status, _, count = _c.pam_mesh_get_faces(None, indices, handle)
        _check(status)
        return _frozen(indices[:count])

    def _faces_both(self) -> Tuple[np.ndarray, np.ndarray]:
        handle = self._h
        status, faces, count = _c.pam_mesh_get_faces(None, None, handle)
        _check(status)
        sizes = np.empty(faces, dtype=np.uint32)
        indices = np.empty(count, dtype=np.uint32)
        status, faces, count = _c.pam_mesh_get_faces(sizes, indices, handle)
        _check(status)
        return sizes[:faces], indices[:count]

    @property
    def faces(self) -> List[Tuple[int, ...]]:
        """Every face as a tuple of vertex ids, counter-clockwise from outside."""
        sizes, indices = self._faces_both()
        ends = np.cumsum(sizes, dtype=np.int64)
        flat = indices.tolist()
        starts = [0] + ends[:-1].tolist()
        return [tuple(flat[s:e]) for s, e in zip(starts, ends.tolist())]

    def _edges_both(self) -> Tuple[np.ndarray, np.ndarray]:
        handle = self._h
        status, count = _c.pam_mesh_get_edges(None, None, handle)
        _check(status)
        vertices = np.empty((count, 2), dtype=np.uint32)
        kinds = np.empty(count, dtype=np.uint8)
        status, count = _c.pam_mesh_get_edges(vertices, kinds, handle)
        _check(status)
        return vertices[:count], kinds[:count]

    @property
    def edges(self) -> np.ndarray:
        """The end vertices of every edge, (m, 2) int64."""
        return _frozen(self._edges_both()[0])

    @property
    def edge_kinds(self) -> np.ndarray:
        """The kind of every edge (EdgeKind values), uint8."""
        return _frozen(self._edges_both()[1])

    def edge_kind(self, edge: int) -> EdgeKind:
        """The kind of one edge; OutOfRangeError for a bad id."""
        status, kind = _c.pam_mesh_get_edge_kind(self._h, self._id(edge, "edge"))
        _check(status)
        return EdgeKind(kind)

    def find_edge(self, vertex_a: int, vertex_b: int) -> int:
        """The id of the edge joining two vertices; OutOfRangeError if there is none."""
        status, edge = _c.pam_mesh_find_edge(
            self._h, self._id(vertex_a, "vertex_a"), self._id(vertex_b, "vertex_b")
        )
        _check(status)
        return edge

    @staticmethod
    def _id(value, name: str) -> int:
        value = operator.index(value)
        if not 0 <= value <= _U32_MAX:
            raise OutOfRangeError(f"{name} {value} is not an element id")
        return value

    @property
    def poles(self) -> np.ndarray:
        """Pole vertex ids, ascending, int64."""
        return self._fetch(_c.pam_mesh_get_poles, np.uint32)

    @property
    def face_regions(self) -> np.ndarray:
        """The region id of every face, int64."""
        return self._fetch(_c.pam_mesh_get_face_regions, np.uint32)

    @property
    def region_kinds(self) -> np.ndarray:
        """The kind of every region (RegionKind values), uint8."""
        return self._fetch(_c.pam_mesh_get_region_kinds, np.uint8)

    @property
    def face_coregions(self) -> np.ndarray:
        """The co-region id of every face (faces connected across ribs), int64."""
        return self._fetch(_c.pam_mesh_get_face_coregions, np.uint32)

    @property
    def edge_rib_loops(self) -> np.ndarray:
        """The rib loop of every edge, -1 for spine edges, int32."""
        return self._fetch(_c.pam_mesh_get_edge_rib_loops, np.int32)

    # --- the skeleton --------------------------------------------------------------

    def _nodes_both(self) -> Tuple[np.ndarray, np.ndarray]:
        handle = self._h
        status, count = _c.pam_skeleton_get_nodes(None, None, handle)
        _check(status)
        positions = np.empty((count, 3), dtype=np.float64)
        kinds = np.empty(count, dtype=np.uint8)
        status, count = _c.pam_skeleton_get_nodes(positions, kinds, handle)
        _check(status)
        return positions[:count], kinds[:count]

    @property
    def skeleton_nodes(self) -> np.ndarray:
        """Skeleton node positions (barycentres), (k, 3) float64: rib loops
        first (node i is rib loop i), then poles in ascending vertex order."""
        return _frozen(self._nodes_both()[0])

    @property
    def skeleton_node_kinds(self) -> np.ndarray:
        """The kind of every skeleton node (NodeKind values), uint8."""
        return _frozen(self._nodes_both()[1])

    @property
    def skeleton_arcs(self) -> np.ndarray:
        """One arc per region joining its two nodes, smaller first, (a, 2) int64."""
        return self._fetch(_c.pam_skeleton_get_arcs, np.uint32, (2,))

    @property
    def vertex_nodes(self) -> np.ndarray:
        """The skeleton node of every vertex, int64."""
        return self._fetch(_c.pam_skeleton_get_vertex_nodes, np.uint32)

    def adjacent_loops(self, loop: int) -> np.ndarray:
        """The rib loops joined to rib loop `loop` by a skeleton arc (poles
        excluded), ascending, int64. Loop i is skeleton node i. Raises
        OutOfRangeError for an id that is not a rib loop. Cost O(arcs)."""
        loop = self._id(loop, "loop")
        return self._fetch(
            lambda out, handle: _c.pam_skeleton_get_adjacent_loops(out, handle, loop), np.uint32
        )

    def branch_on_side(self, vertex_a: int, vertex_b: int) -> Branch:
        """The branch on one side of a rib loop: the skeleton nodes reached
        from the face of rib half-edge vertex_a -> vertex_b without crossing
        that edge's loop, with their faces and vertices (a Branch of three
        ascending int64 arrays; the loop itself is in none of them). The
        opposite half-edge gives the other side.

        Raises OutOfRangeError (bad ids, vertices not adjacent) and
        InvalidArgumentError (a spine edge, or a boundary half-edge, which
        has no face). Cost O(n). (Mesh.branch is the open-feature fixture.)"""
        handle = self._h
        a, b = self._id(vertex_a, "vertex_a"), self._id(vertex_b, "vertex_b")
        status, nodes, faces, vertices = _c.pam_skeleton_get_branch(None, None, None, handle, a, b)
        _check(status)
        out = [np.empty(n, dtype=np.uint32) for n in (nodes, faces, vertices)]
        status, nodes, faces, vertices = _c.pam_skeleton_get_branch(*out, handle, a, b)
        _check(status)
        return Branch(_frozen(out[0][:nodes]), _frozen(out[1][:faces]), _frozen(out[2][:vertices]))

    def spine_chain(self, vertex: int, loop: int) -> np.ndarray:
        """The chain of spine edges from `vertex` to rib loop `loop` along
        the skeleton's shortest path, as vertex ids (int64): `vertex`
        first, a vertex of the loop last; empty when `vertex` is on the
        loop. Raises OutOfRangeError for bad ids and NotPamError when no
        spine chain leads there (e.g. the loop is in another piece)."""
        vertex, loop = self._id(vertex, "vertex"), self._id(loop, "loop")
        return self._fetch(
            lambda out, handle: _c.pam_skeleton_get_spine_chain(out, handle, vertex, loop), np.uint32
        )

    def nearest_loop(self, point) -> int:
        """The rib loop whose barycentre (skeleton_nodes[loop]) is nearest
        `point` (3 real numbers). Raises NonFiniteError for a NaN or
        infinite coordinate and NotPamError when the mesh has no rib loop.
        Cost O(vertices)."""
        status, loop = _c.pam_skeleton_find_nearest_loop(self._h, _point3(point, "point"))
        _check(status)
        return loop

    # --- validation ------------------------------------------------------------------

    def validate(self, check_positions: Optional[bool] = None, *,
                 allow_rib_boundaries: Optional[bool] = None) -> Optional[Violation]:
        """None for a valid PAM, else the first Violation found. With
        check_positions, NaN/infinite coordinates count as violations. With
        allow_rib_boundaries, an open PAM (after incise, or a branch) is
        accepted: boundary loops of rib edges and nothing else open; without
        it an open mesh reports Rule.OPEN_BOUNDARY. None is the library's
        default (pam_validate_options_init, see pam.h)."""
        options = _c.pam_validate_options()
        _c.pam_validate_options_init(options)
        options.check_positions = _flag(check_positions, options.check_positions)
        options.allow_rib_boundaries = _flag(allow_rib_boundaries, options.allow_rib_boundaries)
        violation = _new_violation()
        status = _c.pam_mesh_validate(violation, self._h, options)
        if status == _c.PAM_ERR_NOT_PAM:
            return Violation._from_c(violation)
        _check(status)
        return None

    # --- editing ---------------------------------------------------------------------

    def transform(self, matrix) -> None:
        """Apply the affine map given as a 4x4 matrix (last row 0 0 0 1,
        invertible, finite) to every vertex. One journal step."""
        matrix = np.asarray(matrix)
        if matrix.dtype.kind not in "biuf":
            raise TypeError(f"matrix must hold real numbers, not {matrix.dtype}")
        if matrix.shape != (4, 4):
            raise ValueError(f"matrix must have shape (4, 4), not {matrix.shape}")
        _check(_c.pam_mesh_transform(self._h, np.ascontiguousarray(matrix, dtype=np.float64).reshape(16)))

    # --- primitive operations (§3.1) ---------------------------------------------------

    def _refine(self, function, face, t) -> np.ndarray:
        status, first, count = function(self._h, self._id(face, "face"), _real(t, "t"))
        _check(status)
        return np.arange(first, first + count, dtype=np.int64)

    def refine_region(self, face: int, t: float = 0.5) -> np.ndarray:
        """Refine the region (polar fan or annular ring) containing `face`
        (Figure 5a): a new vertex on every spine of the region at parameter
        t in (0, 1) — from the rib loop of a polar region, from the side
        holding the smallest vertex id of an annular one — joined into a new
        rib loop. The region becomes two; the skeleton gains a node.

        Returns the ids of the new vertices (one per face of the region), a
        int64 array; they are appended, so existing ids keep their numbers.
        Raises OutOfRangeError for a bad face, InvalidArgumentError for t
        outside (0, 1) or NaN; the mesh is then unchanged. One journal step;
        cost O(region)."""
        return self._refine(_c.pam_mesh_refine_region, face, t)

    def refine_coregion(self, face: int, t: float = 0.5) -> np.ndarray:
        """Refine the co-region containing `face` (Figure 5b): every rib of
        the co-region is split at parameter t in (0, 1), measured from the
        co-region's side holding its smallest vertex id, and its faces are
        split by new spines (a fan triangle by a spine to its pole). The
        co-region becomes two; the skeleton's nodes and arcs are unchanged.

        Returns the ids of the new vertices (one per rib of the co-region),
        appended as for refine_region. Errors, journal and cost as
        refine_region."""
        return self._refine(_c.pam_mesh_refine_coregion, face, t)

    def contract_region(self, face: int) -> None:
        """Contract the region containing `face`, the inverse of
        refine_region: every spine of an annular region collapses to its
        midpoint, merging its two rib loops; a polar region's loop merges
        into its pole (moved halfway to the loop's barycentre) and the ring
        beyond becomes the fan. The region's n faces and n vertices go; the
        skeleton loses a node and an arc.

        Ids are renumbered: each freed vertex, edge and face id is filled by
        moving the last element of its kind into it. Raises OutOfRangeError
        for a bad face and NotPamError (with the library's reason) when the
        result would not be a PAM, e.g. a fan with no ring of quads beyond
        it; the mesh and journal are then unchanged. One journal step; cost
        O(region)."""
        _check(_c.pam_mesh_contract_region(self._h, self._id(face, "face")))

    def contract_coregion(self, face: int) -> None:
        """Contract the co-region containing `face`, the inverse of
        refine_coregion: every rib of it collapses to its midpoint, so the
        spines on its two sides merge and the poles at its ends lose one
        spine. Its faces and one vertex per rib go; the skeleton keeps its
        nodes and arcs. Renumbers as contract_region. Raises OutOfRangeError
        for a bad face and NotPamError when a rib loop would drop below
        three vertices, a pole below three spines, or a double edge would
        form; the mesh and journal are then unchanged. One journal step;
        cost O(co-region)."""
        _check(_c.pam_mesh_contract_coregion(self._h, self._id(face, "face")))

    # --- opening and closing (§3.1, Figure 5c) ---------------------------------------

    @property
    def _vertex_count(self) -> int:
        status, count = _c.pam_mesh_get_positions(None, self._h)
        _check(status)
        return count

    def incise(self, path) -> np.ndarray:
        """Cut along the rib path path[0] - ... - path[n] (n + 1 >= 2 vertex
        ids, consecutive ones joined by rib edges, none repeated). The faces
        to the left of the walked direction keep the path's vertices; those
        to the right get copies of the n - 1 interior vertices. The mesh is
        then an open PAM with one more boundary loop, of 2n rib edges
        (validate with allow_rib_boundaries=True; close with cap_boundary or
        attach_feature). A closed path (path[-1] == path[0], n >= 3) cuts a
        whole rib loop: all n vertices are copied and two boundary loops of
        n edges remain (two pieces when the loop separates the model).

        Returns the ids of the copies, an int64 array; they are appended.
        Raises InvalidArgumentError naming the bad vertex or edge (a spine,
        not adjacent, repeated, already on a boundary, fewer than two
        vertices) and OutOfRangeError for a bad id; the mesh is then
        unchanged. One journal step."""
        path = _index_array(path, "path", negative=OutOfRangeError)
        status, first = _c.pam_mesh_incise(self._h, path)
        _check(status)
        return np.arange(first, self._vertex_count, dtype=np.int64)

    @property
    def boundary_loops(self) -> List[np.ndarray]:
        """The boundary loops of an open PAM (empty for a closed one): for
        each loop its vertex ids in order, an int64 array, walking with the
        hole on the left; consecutive ids (cyclically) are boundary edges
        in the direction cap_boundary and attach_feature expect."""
        handle = self._h
        status, loops, total = _c.pam_mesh_get_boundary_loops(None, None, handle)
        _check(status)
        sizes = np.empty(loops, dtype=np.uint32)
        vertices = np.empty(total, dtype=np.uint32)
        status, loops, total = _c.pam_mesh_get_boundary_loops(sizes, vertices, handle)
        _check(status)
        ends = np.cumsum(sizes[:loops], dtype=np.int64)
        return [_frozen(a.copy()) for a in np.split(vertices[:total], ends[:-1])] if loops else []

    def cap_boundary(self, vertex_a: int, vertex_b: int, position=None) -> int:
        """Close the boundary loop through boundary edge vertex_a -> vertex_b
        (in the loop's order, as boundary_loops lists it) with a polar
        region: a new pole joined to every loop vertex by a spine, at
        `position` (3 real numbers) or, with None, at the loop's centroid.

        Returns the pole's id (appended). Raises InvalidArgumentError (not a
        boundary edge in that direction, a loop shorter than 3 or with a
        spine), OutOfRangeError (bad id), NonFiniteError (NaN or infinite
        position); the mesh is then unchanged. One journal step."""
        if position is not None:
            position = _point3(position, "position")
        status, pole = _c.pam_mesh_cap_boundary(
            self._h, self._id(vertex_a, "vertex_a"), self._id(vertex_b, "vertex_b"), position
        )
        _check(status)
        return pole

    def attach_feature(self, vertex_a: int, vertex_b: int, feature: "Mesh", rotation: int = 0) -> None:
        """Close the boundary loop through boundary edge vertex_a -> vertex_b
        (in loop order) with a copy of `feature`, an open PAM with exactly
        one boundary loop of rib edges (e.g. pamesh.branch()); `feature` is
        not modified. Feature loop vertex i (in its boundary_loops order)
        meets target loop vertex (rotation - i) mod n. When the rib counts
        differ, co-regions reaching the smaller loop are refined until they
        match. Feature positions are used as given; new ids are appended.

        Raises InvalidArgumentError naming the problem (not a boundary edge,
        a feature that is not an open PAM with one loop, the mesh itself as
        feature) and OutOfRangeError (bad id); mesh and journal are then
        unchanged. One journal step."""
        if not isinstance(feature, Mesh):
            raise TypeError(f"feature must be a pamesh.Mesh, not {type(feature).__name__}")
        _check(
            _c.pam_mesh_attach_feature(
                self._h, self._id(vertex_a, "vertex_a"), self._id(vertex_b, "vertex_b"),
                feature._h, _c_int(rotation, "rotation"),
            )
        )

    def remove_feature(self, vertex_a: int, vertex_b: int) -> Optional[int]:
        """Remove a feature (§3.1): cut at the rib loop through rib edge
        vertex_a -> vertex_b, delete the side the face of that half-edge lies
        on, and cap the kept side with a new pole at the loop's centroid. At
        a junction the branch is cut along its ring and the hole stitched
        shut, so the other branches join and no pole is made.

        Returns the new pole's id, or None when the hole was stitched at a
        junction. The kept side keeps its ids except where deleted slots are
        refilled by moving last elements. Raises InvalidArgumentError (not an
        interior rib edge), OutOfRangeError (bad id), NotPamError (the cut
        does not separate the model, as on a torus, or a junction hole with
        arcs of unequal length); the mesh is then unchanged. One journal
        step."""
        status, pole = _c.pam_mesh_remove_feature(
            self._h, self._id(vertex_a, "vertex_a"), self._id(vertex_b, "vertex_b")
        )
        _check(status)
        return None if pole == 0xFFFFFFFF else pole

    def stitch_boundaries(self, a1: int, b1: int, a2: int, b2: int, rotation: int = 0) -> None:
        """Stitch two boundary loops of this mesh (§3.1): the loop through
        boundary edge a1 -> b1 and the loop through a2 -> b2 (each in its
        boundary_loops order) must differ, have equal lengths and only rib
        edges. Vertex i of the first loop (counting from a1) meets vertex
        (rotation - i) mod n of the second (counting from a2); merged pairs
        move to their midpoints and keep the first loop's ids. The second
        loop's vertices and edges are removed and ids renumbered by moving
        the last elements into the freed slots.

        Raises InvalidArgumentError (not boundary edges in loop order, the
        same loop, different lengths, spines), OutOfRangeError (bad id),
        NotPamError (the stitch would make a double edge or pinch a
        vertex); the mesh and journal are then unchanged. One journal step."""
        _check(
            _c.pam_mesh_stitch_boundaries(
                self._h, self._id(a1, "a1"), self._id(b1, "b1"), self._id(a2, "a2"),
                self._id(b2, "b2"), _c_int(rotation, "rotation"),
            )
        )

    def split_component(self, face: int) -> "Mesh":
        """Take the connected piece containing `face` out of this mesh and
        return it as a new Mesh (labels kept; it may be an open PAM; its
        journal is empty). After incise() along a whole rib loop that
        separates the model, either piece can be kept this way. The piece is
        deleted from this mesh, ids renumbered by moving the last elements
        into the freed slots; one journal step, so undo() restores the
        piece here (the returned Mesh stays independent).

        Raises OutOfRangeError (bad face) and InvalidArgumentError (the
        piece is the whole mesh); nothing changes then. Cost O(piece)."""
        return self._create(_c.pam_mesh_split_component(self._h, self._id(face, "face")))

    def load_into(self, path: PathLike, seed: Seed = None) -> None:
        """Replace this mesh by a file's contents (ids are renumbered); on
        failure it is unchanged. One journal step, so undo() restores it."""
        options = _label_options(seed)
        violation = _new_violation()
        status = _c.pam_mesh_load(self._h, violation, _path(path), options)
        _check(status, _violation_of(violation))

    # --- auxiliary methods (§5) ---------------------------------------------------------

    def subdivide_polar(self, levels: Optional[int] = None, progress=None) -> None:
        """Polar subdivision, `levels` times (1 to 6): Catmull-Clark on the
        annular regions while every pole keeps its fan, its valence doubled.
        Each level splits a quad into four quads and a fan triangle into two
        triangles and two quads (about 4x the faces) and adds a rib loop in
        the middle of every region, so the skeleton is the subdivided one
        with the same topology.

        Original vertices keep their ids (and move a little); the new ones
        follow, per level one per edge (in edge order), then one per face
        (in face order). Raises InvalidArgumentError for levels outside
        1..6 and NotPamError for an open or invalid PAM; the mesh and
        journal are then unchanged. levels None is the library's default
        (pam_subdivide_options_init, see pam.h). One journal step (a
        snapshot), so one undo() restores the input bit for bit. progress:
        None, True (a tqdm bar) or progress(stage, fraction) called with
        stage "subdivide"; a true result cancels (CancelledError, nothing
        changed). Cost O(result)."""
        options = _c.pam_subdivide_options()
        _c.pam_subdivide_options_init(options)
        if levels is not None:
            levels = operator.index(levels)
            if not 0 <= levels <= _U32_MAX:
                # The library's own check names the range; C cannot hold these.
                raise InvalidArgumentError(f"subdivide_polar: levels must be between 1 and 6, not {levels}")
            options.levels = levels
        with _single_stage_progress(options, progress, "subdivide"):
            _check(_c.pam_mesh_subdivide_polar_with_options(self._h, options))

    def simplify(self, target_faces: Optional[int] = None, max_removals: Optional[int] = None,
                 regions: Optional[bool] = None, coregions: Optional[bool] = None) -> int:
        """Simplification (§5): contract annular regions (`regions`) and
        co-regions (`coregions`), the one with the shortest longest spine
        (region) or rib (co-region) first, until at most `target_faces`
        faces remain (0: no face target) or `max_removals` contractions are
        done. Polar regions are never contracted, so no branch of the
        skeleton vanishes; a contraction that would break the PAM is
        skipped. Returns the number of contractions done. Each option None
        is the library's default (pam_simplify_options_init, see pam.h).

        Ids are renumbered. Raises InvalidArgumentError for bad options and
        NotPamError for an open or invalid PAM; the mesh and journal are
        then unchanged. One journal step (a snapshot), so one undo()
        restores the input bit for bit. Cost O(rounds * n log n)."""
        options = _c.pam_simplify_options()
        _c.pam_simplify_options_init(options)
        options.target_faces = _u32(target_faces, "target_faces", default=options.target_faces)
        options.max_removals = _u32(max_removals, "max_removals", default=options.max_removals)
        options.regions = _flag(regions, options.regions)
        options.coregions = _flag(coregions, options.coregions)
        status, removed = _c.pam_mesh_simplify(self._h, options)
        _check(status)
        return removed

    def refit(self, positions=None, triangles=None, iterations: Optional[int] = None,
              step: Optional[float] = None, keep_poles: Optional[bool] = None,
              fit_rounds: Optional[int] = None, progress=None) -> None:
        """Refit (§5): move every free vertex onto the closed source triangle
        mesh (positions (n, 3) real numbers, triangles (m, 3) integer vertex
        indices; both None: the source kept with the mesh, see `source`) and
        relax it in its tangent plane `iterations` times, each time moving it
        `step` (in (0, 1]) of the way to its neighbours' mean and putting it
        back on the source by a closest-point query; then `fit_rounds`
        rounds of a least-squares fit along the vertex normals pull the faces
        onto the source (0: the paper's on-surface refit). With `keep_poles`
        the poles are neither moved nor projected. Only positions change.
        Each option None is the library's default (pam_refit_options_init,
        see pam.h). progress: None, True (a tqdm bar) or progress(stage,
        fraction) called with stage "refit"; a true result cancels
        (CancelledError, nothing changed).

        Raises TypeError/ValueError for arrays of the wrong type or shape
        (before the library is called), InvalidArgumentError (options,
        indices, no source given and none kept), InvalidMeshError or
        NonFiniteError (the source), NotPamError (an open or invalid PAM);
        the mesh and journal are then unchanged. One journal step. Cost
        O((iterations + fit_rounds) * (V + m) log(V + m))."""
        if (positions is None) != (triangles is None):
            raise ValueError("refit takes both positions and triangles, or neither (the kept source)")
        if positions is not None:
            positions, triangles = _mesh_arrays(positions, triangles)
        options = _c.pam_refit_options()
        _c.pam_refit_options_init(options)
        options.iterations = _u32(iterations, "iterations", default=options.iterations)
        options.step = _real(step, "step", default=options.step)
        options.keep_poles = _flag(keep_poles, options.keep_poles)
        options.fit_rounds = _u32(fit_rounds, "fit_rounds", default=options.fit_rounds)
        with _single_stage_progress(options, progress, "refit"):
            _check(_c.pam_mesh_refit(self._h, positions, triangles, options))

    # --- the kept source mesh ------------------------------------------------------------

    @property
    def source(self) -> Optional[Tuple[np.ndarray, np.ndarray]]:
        """The triangle mesh kept with the PAM for refit() without a source,
        as (positions (n, 3) float64, triangles (m, 3) int64), or None.
        pamesh.convert keeps its input; clone() shares it; undo and redo do
        not change it. Assign (positions, triangles) or None to replace or
        remove it (see set_source)."""
        handle = self._h
        status, vertices, triangles = _c.pam_mesh_get_source_counts(handle)
        _check(status)
        if vertices == 0 and triangles == 0:
            return None
        positions = np.empty((vertices, 3), dtype=np.float64)
        corners = np.empty((triangles, 3), dtype=np.uint32)
        _check(_c.pam_mesh_get_source(positions, corners, handle)[0])
        return _frozen(positions), _frozen(corners)

    @source.setter
    def source(self, value) -> None:
        if value is None:
            self.set_source(None, None)
            return
        try:
            positions, triangles = value
        except (TypeError, ValueError):
            raise TypeError("source must be None or a pair (positions, triangles)") from None
        self.set_source(positions, triangles)

    def set_source(self, positions, triangles) -> None:
        """Keep (a copy of) the closed triangle mesh positions (n, 3),
        triangles (m, 3) as this mesh's source, replacing any previous one;
        None, None removes it. Checked like refit's source: raises
        InvalidMeshError (open, non-manifold, ...), NonFiniteError,
        InvalidArgumentError (indices), TypeError/ValueError (shapes); the
        kept source is then unchanged. No journal step."""
        if positions is None and triangles is None:
            _check(_c.pam_mesh_set_source(self._h, None, None))
            return
        if positions is None or triangles is None:
            raise ValueError("set_source takes both positions and triangles, or neither (to remove it)")
        positions, triangles = _mesh_arrays(positions, triangles)
        if positions.shape[0] == 0 and triangles.shape[0] == 0:
            # The library reads two empty arrays as "remove"; an empty mesh
            # given on purpose is refused as the library refuses one in refit.
            raise InvalidArgumentError("set_source: the source mesh is empty")
        _check(_c.pam_mesh_set_source(self._h, positions, triangles))

    # --- quad export (§5, Figure 10) ------------------------------------------------------

    @staticmethod
    def _quad_options(levels: Optional[int], limit: Optional[bool]):
        options = _c.pam_quad_options()
        _c.pam_quad_options_init(options)
        if levels is not None:
            levels = operator.index(levels)
            if not 0 <= levels <= _U32_MAX:
                raise InvalidArgumentError(f"catmull_clark_levels must be between 0 and 4, not {levels}")
            options.catmull_clark_levels = levels
        options.limit_positions = _flag(limit, options.limit_positions)
        return options

    def quad_mesh(self, levels: Optional[int] = None,
                  limit: Optional[bool] = None) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The mesh for tools that dislike poles (§5, Figure 10): every pole
        fan of valence >= 5 rebuilt from quads (at most two triangles per
        such pole remain; original vertices keep their ids), then `levels`
        (0 to 4) Catmull-Clark levels, after which no triangle is left; with
        `limit` (levels >= 1) the vertices lie on the limit surface.

        Returns (positions (n, 3) float64, face sizes (f,) int64, flat
        indices int64). This mesh is not changed. Raises
        InvalidArgumentError (levels, limit with 0 levels) and NotPamError
        (an open or invalid PAM). levels and limit None are the library's
        defaults (pam_quad_options_init, see pam.h). Cost O(4^levels * faces)."""
        status, quads = _c.pam_quad_mesh_create(self._h, self._quad_options(levels, limit))
        _check(status)
        try:  # computed once, then read
            status, vertices, faces, indices = _c.pam_quad_mesh_get_counts(quads)
            _check(status)
            positions = np.empty((vertices, 3), dtype=np.float64)
            sizes = np.empty(faces, dtype=np.uint32)
            corners = np.empty(indices, dtype=np.uint32)
            _check(_c.pam_quad_mesh_get_positions(positions, quads)[0])
            _check(_c.pam_quad_mesh_get_faces(sizes, corners, quads)[0])
        finally:
            _c.pam_quad_mesh_destroy(quads)
        return positions, _ids(sizes), _ids(corners)

    def export_quads(self, path: PathLike, levels: Optional[int] = None, limit: Optional[bool] = None) -> None:
        """Write quad_mesh(levels, limit) as OBJ, PLY or OFF (by extension);
        a failure leaves any previous file intact. Raises as quad_mesh, and
        PamIOError (extension, unwritable path)."""
        status, quads = _c.pam_quad_mesh_create(self._h, self._quad_options(levels, limit))
        _check(status)
        try:
            _check(_c.pam_quad_mesh_save(quads, _path(path)))
        finally:
            _c.pam_quad_mesh_destroy(quads)

    # --- files -----------------------------------------------------------------------

    def save(self, path: PathLike) -> None:
        """Save as OBJ, PLY or OFF (by extension). Labels are recomputed on load."""
        _check(_c.pam_mesh_save(self._h, _path(path)))

    def export_gltf(self, path: PathLike, region_colors: Optional[bool] = None,
                    binary: Optional[bool] = None, rig=None, region_materials: Optional[bool] = None,
                    sample_animation: Optional[bool] = None) -> None:
        """Export glTF 2.0: one connected, closed mesh over one vertex set
        (vertex i is mesh vertex i; quads split along the shorter diagonal;
        smooth normals), so DCC tools import it whole. region_colors: COLOR_0
        gives each vertex its skeleton node's colour; region_materials: one
        primitive and material per region over the same vertex set (Blender
        splits such primitives unless its importer merges vertices). binary
        None chooses by extension (.glb binary, .gltf text). Each option None
        is the library's default (pam_gltf_options_init, see pam.h).

        With a pamesh.Rig the file also holds a skin: joint j is node 1 + j
        (translated from its parent, named after its skeleton node:
        "root_loop12", "loop5", "junction3", "pole40"), inverse bind
        matrices undo the rest positions, and every vertex has JOINTS_0 and
        WEIGHTS_0; sample_animation adds "bend_<joint>", one joint bent by
        40 degrees and back over 2 s, to check the rig in any viewer. Raises
        InvalidArgumentError (a rig with another vertex count; nothing is
        written) and PamIOError."""
        options = _c.pam_gltf_options()
        _c.pam_gltf_options_init(options)
        options.region_colors = _flag(region_colors, options.region_colors)
        options.binary = _flag(binary, options.binary)
        options.region_materials = _flag(region_materials, options.region_materials)
        options.sample_animation = _flag(sample_animation, options.sample_animation)
        if rig is not None:
            if not isinstance(rig, _RigHandle):
                raise TypeError(f"rig must be None or a pamesh.Rig, not {type(rig).__name__}")
            # `rig` stays referenced here until the call returns.
            options.rig = rig._h
        _check(_c.pam_mesh_export_gltf(self._h, _path(path), options))

    # --- the undo journal ---------------------------------------------------------------

    def undo(self) -> None:
        """Undo the newest step: NothingToUndoError when there is none,
        GroupStateError inside an open group."""
        _check(_c.pam_journal_undo(self._h))

    def redo(self) -> None:
        """Redo the newest undone step: NothingToRedoError when there is none."""
        _check(_c.pam_journal_redo(self._h))

    def begin_group(self, name: Optional[str] = None) -> None:
        """Open a group: steps until the matching end_group become one step."""
        if name is not None:
            if not isinstance(name, str):
                raise TypeError(f"group name must be a str or None, not {type(name).__name__}")
            if "\0" in name:
                raise ValueError("group name contains a NUL character")
        _check(_c.pam_journal_begin_group(self._h, name))

    def end_group(self) -> None:
        """Close the innermost group; GroupStateError if none is open."""
        _check(_c.pam_journal_end_group(self._h))

    def group(self, name: Optional[str] = None) -> "_Group":
        """A context manager folding the edits of its block into one journal
        step; the group is closed even when the block raises."""
        return _Group(self, name)

    @property
    def journal_info(self) -> JournalInfo:
        record = _c.pam_journal_info()
        record.struct_size = 0
        _check(_c.pam_journal_get_info(record, self._h))
        return JournalInfo._from_c(record)

    @property
    def journal_budget(self) -> int:
        """The journal's memory budget in bytes; the oldest steps are
        dropped beyond it (0 disables undo)."""
        return self.journal_info.budget_bytes

    @journal_budget.setter
    def journal_budget(self, budget: int) -> None:
        budget = operator.index(budget)
        if budget < 0 or budget > 2**64 - 1:
            raise ValueError(f"journal budget must be a byte count, not {budget}")
        _check(_c.pam_journal_set_budget(self._h, budget))

    def clear_journal(self) -> None:
        """Drop every undo and redo step (not allowed inside a group)."""
        _check(_c.pam_journal_clear(self._h))

    @property
    def can_undo(self) -> bool:
        return self.journal_info.undo_steps > 0

    @property
    def can_redo(self) -> bool:
        return self.journal_info.redo_steps > 0

    @property
    def undo_name(self) -> Optional[str]:
        """The name of the step undo() would revert, or None when there is none."""
        handle = self._h
        status, length = _c.pam_journal_get_undo_name(None, handle)
        if status == _c.PAM_ERR_NOTHING_TO_UNDO:
            return None
        _check(status)
        buffer = bytearray(length + 1)
        status, length = _c.pam_journal_get_undo_name(buffer, handle)
        _check(status)
        return bytes(buffer[:length]).decode("utf-8", errors="replace")


class _Group:
    """with mesh.group(name): ... — see Mesh.group."""

    __slots__ = ("_mesh", "_name")

    def __init__(self, mesh: Mesh, name: Optional[str]) -> None:
        self._mesh = mesh
        self._name = name

    def __enter__(self) -> Mesh:
        self._mesh.begin_group(self._name)
        return self._mesh

    def __exit__(self, exc_type, exc, traceback) -> bool:
        try:
            self._mesh.end_group()
        except Error:
            # Closing failed while the block's own exception is in flight:
            # that exception is the one to report.
            if exc_type is None:
                raise
        return False


def _single_stage_progress(options, progress, stage: str) -> StageProgress:
    """Attach `progress` (None, True or a callable taking (stage, fraction))
    to a refit or subdivision options proxy; the returned StageProgress is
    the context to make the call in (it closes the bar)."""
    bar = stage_progress(progress)
    callback = bar.callback
    if callback is not None:
        options.progress = lambda fraction: callback(stage, fraction)
    return bar


def _unpickle_mesh(state) -> Mesh:
    """Mesh.__reduce__'s inverse: rebuild and check the labelling."""
    mesh = Mesh.from_arrays(state["positions"], state["face_sizes"], state["face_indices"],
                            seed=state["seed"])
    edges, kinds = mesh._edges_both()
    if edges.shape[0] != state["edges"].shape[0]:
        raise NotPamError("the unpickled mesh has another edge count than the pickled one")
    def by_pair(e, k):
        e = np.sort(np.asarray(e, dtype=np.int64), axis=1)
        order = np.lexsort((e[:, 1], e[:, 0]))
        return e[order], np.asarray(k)[order]
    e1, k1 = by_pair(edges, kinds)
    e2, k2 = by_pair(state["edges"], state["edge_kinds"])
    if not (np.array_equal(e1, e2) and np.array_equal(k1, k2)):
        raise NotPamError("the pickled rib/spine labels cannot be rebuilt from one seed edge "
                          "(several ambiguous parts)")
    if state["source"] is not None:
        mesh.set_source(*state["source"])
    return mesh


# Module-level spellings of the constructors.
def from_polygons(positions, faces, seed: Seed = None) -> Mesh:
    """See Mesh.from_polygons."""
    return Mesh.from_polygons(positions, faces, seed=seed)


def from_arrays(positions, face_sizes, face_indices, seed: Seed = None) -> Mesh:
    """See Mesh.from_arrays."""
    return Mesh.from_arrays(positions, face_sizes, face_indices, seed=seed)


def load(path: PathLike, seed: Seed = None) -> Mesh:
    """See Mesh.load."""
    return Mesh.load(path, seed=seed)


def capsule(rib_loops: Optional[int] = None, spines: Optional[int] = None, radius: Optional[float] = None,
            length: Optional[float] = None) -> Mesh:
    """See Mesh.capsule."""
    return Mesh.capsule(rib_loops, spines, radius, length)


def torus(major_segments: Optional[int] = None, minor_segments: Optional[int] = None,
          major_radius: Optional[float] = None, minor_radius: Optional[float] = None,
          ribs_around_tube: Optional[bool] = None) -> Mesh:
    """See Mesh.torus."""
    return Mesh.torus(major_segments, minor_segments, major_radius, minor_radius, ribs_around_tube)


def octahedron(size: float = 1.0, pole_axis: int = 2) -> Mesh:
    """See Mesh.octahedron."""
    return Mesh.octahedron(size, pole_axis)


def branch(rib_loops: int, spines: int, radius: float = 0.5, length: float = 2.0) -> Mesh:
    """See Mesh.branch."""
    return Mesh.branch(rib_loops, spines, radius, length)


def junction(arc_vertices: Optional[int] = None, loops_per_branch: Optional[int] = None,
             branch_length: Optional[float] = None, radius: Optional[float] = None) -> Mesh:
    """See Mesh.junction."""
    return Mesh.junction(arc_vertices, loops_per_branch, branch_length, radius)
