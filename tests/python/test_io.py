"""Files: OBJ/PLY/OFF round trips, glTF export, loading into a mesh."""

import json
import struct

import numpy as np
import pytest

import pamesh
from pamesh import EdgeKind


@pytest.mark.parametrize("extension", ["obj", "ply", "off"])
@pytest.mark.parametrize("fixture", ["capsule", "junction"])
def test_round_trip_keeps_everything(tmp_path, extension, fixture):
    make = {"capsule": lambda: pamesh.capsule(3, 7), "junction": lambda: pamesh.junction(2, 2)}[fixture]
    with make() as mesh:
        # Coordinates that need all 17 significant digits.
        mesh.transform(np.array([[1 / 3, 0, 0, np.pi], [0, 2 / 7, 0, -1e-9], [0, 0, 1.1, 1e6], [0, 0, 0, 1]]))
        path = tmp_path / f"mesh.{extension}"
        mesh.save(path)
        assert path.stat().st_size > 0
        with pamesh.load(path) as loaded:
            assert loaded.counts == mesh.counts
            assert np.array_equal(loaded.positions, mesh.positions)
            assert loaded.faces == mesh.faces
            assert np.array_equal(loaded.edge_kinds, mesh.edge_kinds)
            assert loaded.validate() is None
        # str and bytes paths work as well as pathlib ones.
        with pamesh.Mesh.load(str(path)) as loaded:
            assert loaded.counts == mesh.counts
        with pamesh.Mesh.load(bytes(path)) as loaded:
            assert loaded.counts == mesh.counts


def test_a_saved_torus_needs_its_seed_again(tmp_path):
    path = tmp_path / "torus.off"
    with pamesh.torus(6, 4, ribs_around_tube=False) as torus:
        torus.save(path)
        expected = torus.counts
    with pytest.raises(pamesh.AmbiguousLabellingError):
        pamesh.load(path)
    # Vertices 0 and 1 lie on the small circle at angle 0: a spine there
    # makes the rib loops run around z, as saved.
    with pamesh.load(path, seed=(0, 1, EdgeKind.SPINE)) as loaded:
        assert loaded.counts == expected


def test_load_into_replaces_and_undo_restores(tmp_path):
    path = tmp_path / "junction.ply"
    with pamesh.junction() as junction:
        junction.save(path)
        junction_counts = junction.counts
    with pamesh.capsule() as mesh:
        before = mesh.positions, mesh.faces
        mesh.load_into(path)
        assert mesh.counts == junction_counts
        assert mesh.journal_info.undo_steps == 1
        mesh.undo()
        assert np.array_equal(mesh.positions, before[0]) and mesh.faces == before[1]
        mesh.redo()
        assert mesh.counts == junction_counts


def test_load_into_a_broken_file_changes_nothing(tmp_path):
    path = tmp_path / "open.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n")
    with pamesh.capsule() as mesh:
        before = mesh.positions
        with pytest.raises(pamesh.InvalidMeshError) as info:
            mesh.load_into(path)
        assert info.value.violation.rule == pamesh.Rule.OPEN_BOUNDARY
        assert np.array_equal(mesh.positions, before)
        assert mesh.journal_info.undo_steps == 0
    garbage = tmp_path / "garbage.off"
    garbage.write_bytes(b"\x00\xffnot a mesh at all")
    with pytest.raises(pamesh.PamIOError):
        pamesh.load(garbage)


def _glb_json(data: bytes) -> dict:
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    assert (magic, version, length) == (b"glTF", 2, len(data))
    chunk_length, chunk_type = struct.unpack_from("<I4s", data, 12)
    assert chunk_type == b"JSON"
    return json.loads(data[20 : 20 + chunk_length])


def test_gltf_export(tmp_path):
    with pamesh.junction() as mesh:
        triangles = mesh.counts.triangles + 2 * mesh.counts.quads
        glb = tmp_path / "junction.glb"
        mesh.export_gltf(glb)
        document = _glb_json(glb.read_bytes())
        assert document["asset"]["version"] == "2.0"
        primitive = document["meshes"][0]["primitives"][0]
        assert {"POSITION", "NORMAL", "COLOR_0"} <= set(primitive["attributes"])
        indices = document["accessors"][primitive["indices"]]
        assert indices["count"] == 3 * triangles

        gltf = tmp_path / "junction.gltf"
        mesh.export_gltf(gltf, region_colors=False)
        document = json.loads(gltf.read_text())
        primitive = document["meshes"][0]["primitives"][0]
        assert "COLOR_0" not in primitive["attributes"]
        assert document["buffers"][0]["uri"].startswith("data:")

        # The binary flag overrides the extension.
        forced = tmp_path / "forced.gltf"
        mesh.export_gltf(forced, binary=True)
        assert forced.read_bytes()[:4] == b"glTF"

        with pytest.raises(pamesh.PamIOError):
            mesh.export_gltf(tmp_path / "missing" / "x.glb")


@pytest.mark.parametrize("extension", ["obj", "ply", "off"])
def test_read_triangles_splits_quads_and_feeds_refit(tmp_path, extension):
    m = pamesh.capsule(rib_loops=3, spines=6)
    path = tmp_path / f"capsule.{extension}"
    m.save(path)
    positions, triangles = pamesh.read_triangles(path)
    counts = m.counts
    assert positions.shape == (counts.vertices, 3) and positions.dtype == np.float64
    assert triangles.shape == (2 * counts.quads + counts.triangles, 3) and triangles.dtype == np.int64
    np.testing.assert_array_equal(positions, m.positions)
    assert triangles.max() < counts.vertices
    m.refit(positions, triangles)  # a closed, consistently oriented source
    with pytest.raises(pamesh.PamIOError, match="nothing.obj"):
        pamesh.read_triangles(tmp_path / "nothing.obj")
    with pytest.raises(pamesh.PamIOError, match="extension"):
        pamesh.read_triangles(tmp_path / "capsule.xyz")
