"""numpy and trimesh conventions: read-only int64 arrays, trimesh in and
out, convert taking a trimesh or a pair, load pointing to convert_file,
pickling, messages without C function names, py.typed."""

import concurrent.futures
import multiprocessing
import pathlib
import pickle

import numpy as np
import pytest

import pamesh

trimesh = pytest.importorskip("trimesh", reason="trimesh is not installed (pip install trimesh)")


def test_array_properties_are_read_only_so_lost_edits_raise():
    with pamesh.capsule(rib_loops=3, spines=6) as m:
        before = m.positions.copy()
        with pytest.raises(ValueError, match="read-only"):
            m.positions[0] += 1
        np.testing.assert_array_equal(m.positions, before)
        for name in ("face_sizes", "face_indices", "edges", "edge_kinds", "poles", "face_regions",
                     "region_kinds", "face_coregions", "edge_rib_loops", "skeleton_nodes",
                     "skeleton_node_kinds", "skeleton_arcs", "vertex_nodes"):
            array = getattr(m, name)
            assert not array.flags.writeable, name
        # Editing a copy and assigning it back is the way to move vertices.
        p = m.positions.copy()
        p[0] += 1
        m.positions = p
        np.testing.assert_array_equal(m.positions[0], before[0] + 1)


def test_ids_and_counts_are_int64_and_do_not_promote_to_float():
    with pamesh.junction() as m:
        for name in ("face_sizes", "face_indices", "edges", "poles", "face_regions",
                     "face_coregions", "edge_rib_loops", "skeleton_arcs", "vertex_nodes"):
            assert getattr(m, name).dtype == np.int64, name
        offsets = np.concatenate([[0], np.cumsum(m.face_sizes)])
        assert offsets.dtype == np.int64
        first = m.face_indices[offsets[0]:offsets[1]]  # slicing with it works
        assert tuple(first.tolist()) == m.faces[0]
        assert (m.poles + 1).dtype == np.int64
        rig = pamesh.Rig(m)
        assert rig.parents.dtype == np.int64 and rig.nodes.dtype == np.int64
        assert rig.weights[0].dtype == np.int64 and not rig.weights[1].flags.writeable


@pytest.mark.parametrize("dtype", [np.int8, np.uint16, np.int32, np.uint32, np.int64, np.uint64])
def test_any_integer_dtype_is_accepted_for_faces(dtype):
    m = pamesh.octahedron()
    faces = np.array(m.faces, dtype=dtype)
    again = pamesh.Mesh(m.positions, faces, seed=(int(m.edges[0, 0]), int(m.edges[0, 1]), int(m.edge_kinds[0])))
    assert again.faces == m.faces


def test_mesh_constructor_takes_vertices_and_faces():
    m = pamesh.capsule(rib_loops=2, spines=5)
    again = pamesh.Mesh(m.positions, m.faces)
    assert again.faces == m.faces and again.counts == m.counts
    with pytest.raises(TypeError, match="Mesh.load"):
        pamesh.Mesh()


def test_trimesh_round_trip_keeps_positions_faces_and_labels():
    m = pamesh.junction()
    tm = m.to_trimesh()
    assert isinstance(tm, trimesh.Trimesh)
    counts = m.counts
    assert tm.faces.shape == (counts.triangles + 2 * counts.quads, 3)
    assert tm.is_watertight and tm.is_winding_consistent
    np.testing.assert_array_equal(tm.vertices, m.positions)
    # Labels as attributes: each triangle's PAM face and region.
    face_of = tm.face_attributes["pam_face"]
    np.testing.assert_array_equal(tm.face_attributes["pam_region"], m.face_regions[face_of])
    np.testing.assert_array_equal(tm.vertex_attributes["pam_skeleton_node"], m.vertex_nodes)
    np.testing.assert_array_equal(tm.metadata["pam"]["poles"], m.poles)
    # Every triangle's corners are corners of its PAM face.
    faces = m.faces
    for t, f in zip(tm.faces.tolist(), face_of.tolist()):
        assert set(t) <= set(faces[f])

    back = pamesh.Mesh.from_trimesh(tm)
    assert back.faces == m.faces
    np.testing.assert_array_equal(back.positions, m.positions)
    np.testing.assert_array_equal(back.face_regions, m.face_regions)
    again = back.to_trimesh()
    np.testing.assert_array_equal(again.vertices, tm.vertices)
    np.testing.assert_array_equal(again.faces, tm.faces)


def test_from_trimesh_of_a_plain_triangle_pam_and_of_a_non_pam(creature):
    octa = pamesh.octahedron()
    tm = trimesh.Trimesh(octa.positions, np.array(octa.faces), process=False)
    seed = (int(octa.edges[0, 0]), int(octa.edges[0, 1]), int(octa.edge_kinds[0]))
    back = pamesh.Mesh.from_trimesh(tm, seed=seed)
    np.testing.assert_array_equal(back.to_trimesh().faces, tm.faces)
    with pytest.raises(pamesh.NotPamError, match=r"pamesh\.convert"):
        pamesh.Mesh.from_trimesh(trimesh.Trimesh(*creature, process=False))


def test_convert_takes_a_trimesh_or_a_pair(creature):
    positions, triangles = creature
    options = dict(slices=30, fit_tolerance=0, report_distance=False)
    reference, _ = pamesh.convert(positions, triangles, **options)
    from_trimesh, _ = pamesh.convert(trimesh.Trimesh(positions, triangles, process=False), **options)
    from_pair, _ = pamesh.convert((positions, triangles.astype(np.int32)), **options)
    for m in (from_trimesh, from_pair):
        assert m.faces == reference.faces
        np.testing.assert_array_equal(m.positions, reference.positions)
    with pytest.raises(TypeError, match="trimesh"):
        pamesh.convert("not a mesh")
    with pytest.raises(TypeError, match="already a pamesh.Mesh"):
        pamesh.convert(reference)


def test_load_of_a_triangle_mesh_names_convert_file(tmp_path, creature):
    path = tmp_path / "creature.obj"
    trimesh.Trimesh(*creature, process=False).export(path)
    with pytest.raises(pamesh.NotPamError, match="convert_file") as caught:
        pamesh.load(path)
    assert str(path) in str(caught.value)
    converted, _ = pamesh.convert_file(path, slices=30, fit_tolerance=0, report_distance=False)
    assert converted.validate() is None


def test_messages_carry_no_c_function_names(tmp_path):
    m = pamesh.capsule()
    with pytest.raises(pamesh.OutOfRangeError) as caught:
        m.refine_region(10**6)
    assert "out of range" in str(caught.value) and "pam_" not in str(caught.value)
    with pytest.raises(pamesh.PamIOError) as caught:
        m.export_gltf(tmp_path / "missing" / "x.glb")
    assert "no such directory" in str(caught.value) and "pam_" not in str(caught.value)
    with pytest.raises(pamesh.NonFiniteError) as caught:
        m.set_positions([0], [[np.nan, 0, 0]])
    assert not str(caught.value).startswith("pam_")


def _snapshot(m):
    edges = np.sort(np.asarray(m.edges), axis=1)
    order = np.lexsort((edges[:, 1], edges[:, 0]))
    return {
        "positions": m.positions, "faces": m.faces, "face_regions": m.face_regions,
        "region_kinds": m.region_kinds, "poles": m.poles, "edges": edges[order],
        "edge_kinds": m.edge_kinds[order], "skeleton_arcs": m.skeleton_arcs,
        "vertex_nodes": m.vertex_nodes,
    }


def _assert_same(a, b):
    sa, sb = _snapshot(a), _snapshot(b)
    for key in sa:
        if key == "faces":
            assert sa[key] == sb[key]
        else:
            assert np.array_equal(sa[key], sb[key]), key
    assert a.positions.tobytes() == b.positions.tobytes()


@pytest.mark.parametrize("make", [pamesh.capsule, pamesh.junction,
                                  lambda: pamesh.torus(ribs_around_tube=False)])
def test_pickle_round_trip(make):
    m = make()
    m.refine_region(0)
    copy = pickle.loads(pickle.dumps(m))
    _assert_same(copy, m)
    assert copy.validate() is None


def test_pickle_keeps_the_source_of_a_converted_mesh(creature):
    m, _ = pamesh.convert(*creature, slices=30, fit_tolerance=0, report_distance=False)
    copy = pickle.loads(pickle.dumps(m))
    _assert_same(copy, m)
    for a, b in zip(copy.source, m.source):
        np.testing.assert_array_equal(a, b)
    copy.refit()  # the kept source came along


def _convert_one(legs):
    positions, triangles, _ = pamesh.example_creature(legs=legs, resolution=28)
    mesh, report = pamesh.convert(positions, triangles, slices=30, fit_tolerance=0,
                                  report_distance=False)
    return legs, mesh, report["poles"]


def test_meshes_go_through_a_process_pool():
    context = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=2, mp_context=context) as pool:
        results = list(pool.map(_convert_one, [2, 3, 4]))
    for legs, mesh, poles in results:
        assert poles == legs + 2
        assert mesh.validate() is None and mesh.counts.poles == legs + 2


def test_the_package_is_typed():
    package = pathlib.Path(pamesh.__file__).parent
    assert (package / "py.typed").is_file()
