"""trimesh interop: a PAM as a trimesh.Trimesh and back.

Mesh.to_trimesh splits every quad into two triangles along its shorter
diagonal (as the glTF export does) and carries the PAM's labels as trimesh
attributes; Mesh.from_trimesh rebuilds the quads from those attributes, so
``Mesh.from_trimesh(m.to_trimesh())`` is the same PAM. A trimesh without
them is taken face for face (a triangle PAM such as the octahedron); an
ordinary triangle mesh is not a PAM and goes through pamesh.convert.
trimesh is imported only when these are called.
"""

from __future__ import annotations

from typing import Tuple

import numpy as np

#: The trimesh face attribute holding each triangle's PAM face id.
FACE_ATTRIBUTE = "pam_face"


def _trimesh_module():
    try:
        import trimesh
    except ImportError:
        raise ImportError("Mesh.to_trimesh needs trimesh: pip install trimesh") from None
    return trimesh


def triangulate(positions: np.ndarray, sizes: np.ndarray,
                indices: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Triangles (t, 3) int64 and the face of each (t,) int64 from faces of
    3 or 4 corners: a quad (c0, c1, c2, c3) becomes (c0, c1, c2), (c0, c2, c3)
    when its 0-2 diagonal is not longer than 1-3, else (c0, c1, c3),
    (c1, c2, c3); each face's first triangle starts at its first corner.
    Cost O(faces)."""
    sizes = np.asarray(sizes, dtype=np.int64)
    indices = np.asarray(indices, dtype=np.int64)
    if sizes.size and not np.isin(sizes, (3, 4)).all():
        raise ValueError("only triangles and quads can be triangulated here")
    starts = np.concatenate(([0], np.cumsum(sizes)[:-1])).astype(np.int64)
    tri_faces = np.flatnonzero(sizes == 3)
    quad_faces = np.flatnonzero(sizes == 4)
    tris = indices[starts[tri_faces, None] + np.arange(3)]
    quads = indices[starts[quad_faces, None] + np.arange(4)]
    p = positions
    d02 = np.einsum("ij,ij->i", p[quads[:, 0]] - p[quads[:, 2]], p[quads[:, 0]] - p[quads[:, 2]])
    d13 = np.einsum("ij,ij->i", p[quads[:, 1]] - p[quads[:, 3]], p[quads[:, 1]] - p[quads[:, 3]])
    along13 = d02 > d13
    first = np.where(along13[:, None], quads[:, [0, 1, 3]], quads[:, [0, 1, 2]])
    second = np.where(along13[:, None], quads[:, [1, 2, 3]], quads[:, [0, 2, 3]])
    # Interleave so every face's triangles are consecutive, in face order.
    count = len(tri_faces) + 2 * len(quad_faces)
    faces_of = np.concatenate((tri_faces, quad_faces, quad_faces))
    triangles = np.concatenate((tris, first, second)).reshape(-1, 3)
    rank = np.concatenate((np.zeros(len(tri_faces)), np.zeros(len(quad_faces)), np.ones(len(quad_faces))))
    order = np.lexsort((rank, faces_of))
    assert triangles.shape[0] == count
    return triangles[order].astype(np.int64), faces_of[order].astype(np.int64)


def merge_pairs(triangles: np.ndarray, face_of: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """The faces (sizes, flat indices) that `triangulate` split: triangles
    sharing a face id (consecutive or not) are joined again across their
    shared edge, starting at the first triangle's first corner. Raises
    ValueError when a face id holds more than two triangles or two that
    share no edge. Cost O(t log t)."""
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    face_of = np.asarray(face_of, dtype=np.int64).reshape(-1)
    if face_of.shape[0] != triangles.shape[0]:
        raise ValueError(f"the '{FACE_ATTRIBUTE}' attribute has {face_of.shape[0]} entries "
                         f"for {triangles.shape[0]} triangles")
    order = np.argsort(face_of, kind="stable")
    ids, first, counts = np.unique(face_of[order], return_index=True, return_counts=True)
    if counts.size and counts.max() > 2:
        raise ValueError(f"face {int(ids[np.argmax(counts)])} of '{FACE_ATTRIBUTE}' holds "
                         f"{int(counts.max())} triangles (at most 2, a split quad)")
    sizes = np.where(counts == 2, 4, 3)
    flat = []
    for start, count in zip(first.tolist(), counts.tolist()):
        a = triangles[order[start]].tolist()
        if count == 1:
            flat.extend(a)
            continue
        b = triangles[order[start + 1]].tolist()
        quad = None
        for k in range(3):
            x, y = a[k], a[(k + 1) % 3]
            for j in range(3):
                if b[j] == y and b[(j + 1) % 3] == x:
                    z = b[(j + 2) % 3]
                    # a's cycle with its edge x -> y replaced by x -> z -> y.
                    cycle = a[: k + 1] + [z] + a[k + 1:]
                    quad = cycle
                    break
            if quad is not None:
                break
        if quad is None:
            raise ValueError("two triangles of one face share no edge in opposite directions")
        flat.extend(quad)
    return sizes.astype(np.int64), np.asarray(flat, dtype=np.int64)


def to_trimesh(mesh):
    """See Mesh.to_trimesh."""
    trimesh = _trimesh_module()
    positions = np.array(mesh.positions)
    sizes, indices = mesh._faces_both()
    triangles, face_of = triangulate(positions, sizes, indices)
    regions = np.asarray(mesh.face_regions)
    coregions = np.asarray(mesh.face_coregions)
    result = trimesh.Trimesh(
        vertices=positions,
        faces=triangles,
        face_attributes={
            FACE_ATTRIBUTE: face_of,
            "pam_region": regions[face_of],
            "pam_coregion": coregions[face_of],
        },
        vertex_attributes={"pam_skeleton_node": np.array(mesh.vertex_nodes)},
        process=False,
        validate=False,
    )
    result.metadata["pam"] = {
        "poles": np.array(mesh.poles),
        "region_kinds": np.array(mesh.region_kinds),
        "skeleton_nodes": np.array(mesh.skeleton_nodes),
        "skeleton_node_kinds": np.array(mesh.skeleton_node_kinds),
        "skeleton_arcs": np.array(mesh.skeleton_arcs),
    }
    return result


def polygons_of(tm) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(positions, face sizes, flat indices) of a trimesh, quads rebuilt
    from its FACE_ATTRIBUTE when it has one."""
    if not (hasattr(tm, "vertices") and hasattr(tm, "faces")):
        raise TypeError(f"from_trimesh takes a trimesh.Trimesh, not {type(tm).__name__}")
    positions = np.asarray(tm.vertices, dtype=np.float64)
    faces = np.asarray(tm.faces)
    if faces.dtype.kind not in "iu":
        raise TypeError(f"the trimesh's faces must hold integers, not {faces.dtype}")
    faces = faces.astype(np.int64).reshape(-1, 3)
    attributes = getattr(tm, "face_attributes", None) or {}
    face_of = attributes.get(FACE_ATTRIBUTE)
    if face_of is None:
        return positions, np.full(faces.shape[0], 3, dtype=np.int64), faces.reshape(-1)
    sizes, flat = merge_pairs(faces, np.asarray(face_of))
    return positions, sizes, flat
