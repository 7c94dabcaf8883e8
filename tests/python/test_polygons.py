"""Building meshes from polygon arrays: labelling, seeds and the rules."""

import numpy as np
import pytest

import pamesh
from pamesh import EdgeKind, Element, Rule
from pam_helpers import FIXTURES, quad_torus


def polygons_of(mesh):
    return mesh.positions.copy(), [list(face) for face in mesh.faces]


@pytest.mark.parametrize("name", ["capsule", "capsule 6x3", "junction", "junction 1x1"])
def test_fixture_polygons_rebuild_the_same_pam(name):
    # Capsules with two or more loops and junctions mix triangles and quads,
    # so their labelling is unique and needs no seed.
    with FIXTURES[name]() as original:
        positions, faces = polygons_of(original)
        with pamesh.from_polygons(positions, faces) as rebuilt:
            assert rebuilt.counts == original.counts
            assert np.array_equal(rebuilt.positions, positions)
            assert rebuilt.faces == original.faces
            assert rebuilt.validate() is None


def test_faces_as_arrays_or_lists():
    with pamesh.capsule(rib_loops=3, spines=5) as capsule:
        positions = capsule.positions
        sizes, indices = capsule.face_sizes, capsule.face_indices
        faces = capsule.faces
    assert all(isinstance(f, tuple) and len(f) in (3, 4) for f in faces)
    assert [len(f) for f in faces] == sizes.tolist()
    assert [v for f in faces for v in f] == indices.tolist()
    # Tuples, lists, numpy rows and int64 arrays are all accepted.
    as_lists = [list(f) for f in faces]
    as_rows = [np.array(f, dtype=np.int64) for f in faces]
    for variant in (faces, as_lists, as_rows):
        with pamesh.Mesh.from_polygons(positions.tolist(), variant) as mesh:
            assert mesh.faces == faces
    with pamesh.from_arrays(positions, sizes, indices) as mesh:
        assert mesh.faces == faces


def test_torus_from_polygons_needs_a_seed():
    positions, faces = quad_torus(major=6, minor=4)
    with pytest.raises(pamesh.AmbiguousLabellingError) as info:
        pamesh.from_polygons(positions, faces)
    assert info.value.status == pamesh.Status.AMBIGUOUS_LABELLING
    assert info.value.message


@pytest.mark.parametrize("kind", [EdgeKind.RIB, "rib", 0])
def test_torus_seeded_with_rib_around_the_tube(kind):
    positions, faces = quad_torus(major=6, minor=4)
    # Edge (0, 1) lies on the small circle at angle 0 around z.
    with pamesh.from_polygons(positions, faces, seed=(0, 1, kind)) as mesh:
        c = mesh.counts
        assert mesh.validate() is None
        assert (c.rib_loops, c.skeleton_nodes, c.skeleton_arcs) == (6, 6, 6)
        assert mesh.edge_kind(mesh.find_edge(0, 1)) == EdgeKind.RIB
        assert mesh.edge_kind(mesh.find_edge(0, 4)) == EdgeKind.SPINE


@pytest.mark.parametrize("kind", [EdgeKind.SPINE, "SPINE", 1])
def test_torus_seeded_with_spine_around_the_tube(kind):
    positions, faces = quad_torus(major=6, minor=4)
    with pamesh.from_polygons(positions, faces, seed=(0, 1, kind)) as mesh:
        c = mesh.counts
        assert mesh.validate() is None
        assert (c.rib_loops, c.skeleton_nodes, c.skeleton_arcs) == (4, 4, 4)
        assert mesh.edge_kind(mesh.find_edge(0, 1)) == EdgeKind.SPINE
        assert mesh.edge_kind(mesh.find_edge(0, 4)) == EdgeKind.RIB
        # The rib loops now run around z: each keeps one height.
        p = mesh.positions
        rib = mesh.edges[mesh.edge_kinds == EdgeKind.RIB]
        assert np.allclose(p[rib[:, 0], 2], p[rib[:, 1], 2])


def test_octahedron_from_polygons_needs_a_seed():
    with pamesh.octahedron() as octahedron:
        positions, faces = polygons_of(octahedron)
    faces = np.array(faces, dtype=np.uint32)  # an (8, 3) array
    with pytest.raises(pamesh.AmbiguousLabellingError):
        pamesh.from_polygons(positions, faces)
    # Vertices 0..3 are +-x and +-y: a rib between 0 and 2 puts the poles on z.
    with pamesh.from_polygons(positions, faces, seed=(0, 2, EdgeKind.RIB)) as mesh:
        assert mesh.poles.tolist() == [4, 5]
        assert mesh.validate() is None


def test_a_split_quad_is_a_triangle_outside_any_fan():
    with pamesh.capsule(rib_loops=4, spines=8) as capsule:
        positions, faces = polygons_of(capsule)
    split = next(i for i, f in enumerate(faces) if len(f) == 4)
    a, b, c, d = faces[split]
    broken = faces[:split] + [[a, b, c], [a, c, d]] + faces[split + 1 :]
    with pytest.raises(pamesh.NotPamError) as info:
        pamesh.from_polygons(positions, broken)
    error = info.value
    assert error.status == pamesh.Status.NOT_PAM
    assert error.status_name == "PAM_ERR_NOT_PAM"
    assert error.message
    violation = error.violation
    assert violation is not None
    assert violation.rule == Rule.TRIANGLE_NOT_IN_FAN
    assert violation.rule_name == "PAM_RULE_TRIANGLE_NOT_IN_FAN"
    assert violation.element == Element.FACE
    # The ids are input face indices: one of the two new triangles.
    assert violation.ids[0] in (split, split + 1)
    assert violation.message
    assert "PAM_RULE_TRIANGLE_NOT_IN_FAN" in str(violation)


def test_an_open_mesh_is_not_a_closed_manifold():
    with pamesh.capsule() as capsule:
        positions, faces = polygons_of(capsule)
    with pytest.raises(pamesh.InvalidMeshError) as info:
        pamesh.from_polygons(positions, faces[:-1])
    error = info.value
    assert error.status == pamesh.Status.INVALID_MESH
    assert error.violation.rule == Rule.OPEN_BOUNDARY
    # Input arrays have no edge ids: the edge is named by its two vertices,
    # which belong to the face left out.
    assert error.violation.element == Element.VERTEX
    assert set(error.violation.ids) <= set(faces[-1])
    assert error.message


def test_faces_that_are_not_triangles_or_quads():
    spines = 4
    with pamesh.capsule(rib_loops=3, spines=spines) as capsule:
        positions, faces = polygons_of(capsule)

    def at(i, j):  # the capsule's vertex numbering (see libpam's fixtures)
        return 1 + i * spines + j % spines

    # Merge the first two quads of the first ring into a hexagon: the mesh
    # stays closed and manifold, but one face has six corners.
    first, second = spines, spines + 1
    assert faces[first] == [at(0, 0), at(0, 1), at(1, 1), at(1, 0)]
    assert faces[second] == [at(0, 1), at(0, 2), at(1, 2), at(1, 1)]
    hexagon = [at(0, 0), at(0, 1), at(0, 2), at(1, 2), at(1, 1), at(1, 0)]
    broken = faces[:first] + [hexagon] + faces[second + 1 :]
    with pytest.raises(pamesh.InvalidMeshError) as info:
        pamesh.from_polygons(positions, broken)
    assert info.value.violation.rule == Rule.FACE_DEGREE
    assert info.value.violation.element == Element.FACE
    assert info.value.violation.ids[0] == first


def test_bad_vertex_indices_and_empty_meshes():
    with pamesh.capsule() as capsule:
        positions, faces = polygons_of(capsule)
    too_big = [list(f) for f in faces]
    too_big[3][0] = len(positions) + 10
    with pytest.raises(pamesh.InvalidMeshError) as info:
        pamesh.from_polygons(positions, too_big)
    assert info.value.violation.rule == Rule.DEGENERATE_FACE
    assert info.value.violation.ids[0] == 3
    repeated = [list(f) for f in faces]
    repeated[0][1] = repeated[0][0]
    with pytest.raises(pamesh.InvalidMeshError) as info:
        pamesh.from_polygons(positions, repeated)
    assert info.value.violation.rule == Rule.DEGENERATE_FACE
    with pytest.raises(pamesh.InvalidMeshError) as info:
        pamesh.from_polygons(positions, [])
    assert info.value.violation.rule == Rule.EMPTY
    # A vertex no face uses.
    extra = np.vstack([positions, [[5.0, 5.0, 5.0]]])
    with pytest.raises(pamesh.InvalidMeshError) as info:
        pamesh.from_polygons(extra, faces)
    assert info.value.violation.rule == Rule.ISOLATED_VERTEX
    assert info.value.violation.element == Element.VERTEX
    assert info.value.violation.ids[0] == len(positions)


def test_non_finite_input_positions():
    with pamesh.capsule() as capsule:
        positions, faces = polygons_of(capsule)
    positions[5, 1] = np.nan
    with pytest.raises(pamesh.NonFiniteError) as info:
        pamesh.from_polygons(positions, faces)
    assert "vertex 5" in info.value.message


def test_python_side_input_checks():
    with pamesh.capsule() as capsule:
        positions, faces = polygons_of(capsule)
    with pytest.raises(ValueError):
        pamesh.from_polygons(positions[:, :2], faces)  # not (n, 3)
    with pytest.raises(ValueError):
        pamesh.from_polygons(positions.reshape(-1), faces)
    with pytest.raises(TypeError):
        pamesh.from_polygons(positions.astype(str), faces)
    with pytest.raises(TypeError):
        pamesh.from_polygons(positions, [[0.0, 1.0, 2.0]])  # float indices
    with pytest.raises(ValueError):
        pamesh.from_polygons(positions, [[0, -1, 2]])
    with pytest.raises(ValueError):
        pamesh.from_polygons(positions, [[0, 2**33, 2]])
    with pytest.raises(ValueError):
        pamesh.from_polygons(positions, np.zeros((2, 2, 3), dtype=np.int32))
    with pytest.raises(ValueError):
        pamesh.from_arrays(positions, [3, 3], [0, 1, 2])  # sizes add up to 6
    with pytest.raises(TypeError):
        pamesh.from_polygons(positions, faces, seed=(0, 1))
    with pytest.raises(ValueError):
        pamesh.from_polygons(positions, faces, seed=(0, 1, "diagonal"))
    with pytest.raises(ValueError):
        pamesh.from_polygons(positions, faces, seed=(0, 1, 7))
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.from_polygons(positions, faces, seed=(-1, 1, "rib"))


def test_a_seed_naming_no_edge_is_rejected():
    positions, faces = quad_torus(major=6, minor=4)
    # Vertices 0 and 13 are not adjacent; 1000 does not exist.
    with pytest.raises(pamesh.InvalidArgumentError) as info:
        pamesh.from_polygons(positions, faces, seed=(0, 13, "rib"))
    assert "0" in info.value.message and "13" in info.value.message
    with pytest.raises(pamesh.InvalidArgumentError) as info:
        pamesh.from_polygons(positions, faces, seed=(0, 1000, "rib"))
    assert "1000" in info.value.message
