"""The glTF export as DCC tools read it: one vertex set, closed, coloured by
skeleton node; optional per-region materials; joints named after their
skeleton nodes; the optional sample animation. Read back with pygltflib."""

import numpy as np
import pytest

import pamesh

pygltflib = pytest.importorskip("pygltflib", reason="pygltflib is not installed (pip install pygltflib)")

_DTYPES = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def accessor(gltf, index):
    a = gltf.accessors[index]
    view = gltf.bufferViews[a.bufferView]
    blob = gltf.binary_blob()
    start = (view.byteOffset or 0) + (a.byteOffset or 0)
    count = a.count * _WIDTH[a.type]
    return np.frombuffer(blob, dtype=_DTYPES[a.componentType], count=count, offset=start).reshape(a.count, -1)


def edge_uses(triangles):
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return counts


def test_default_export_is_one_closed_vertex_set(pam, tmp_path):
    pam.export_gltf(tmp_path / "m.glb")
    gltf = pygltflib.GLTF2().load(str(tmp_path / "m.glb"))
    (primitive,) = gltf.meshes[0].primitives
    positions = accessor(gltf, primitive.attributes.POSITION)
    np.testing.assert_allclose(positions, pam.positions, rtol=1e-6, atol=1e-6)
    triangles = accessor(gltf, primitive.indices).reshape(-1, 3)
    counts = pam.counts
    assert len(triangles) == counts.triangles + 2 * counts.quads
    assert (edge_uses(triangles) == 2).all(), "every edge in two triangles: closed, one piece"
    colours = accessor(gltf, primitive.attributes.COLOR_0)
    nodes = pam.vertex_nodes
    # One colour per skeleton node, shared by its vertices.
    distinct = {tuple(c) for c in colours.tolist()}
    assert len(distinct) == counts.skeleton_nodes
    for node in range(counts.skeleton_nodes):
        assert len({tuple(c) for c in colours[nodes == node].tolist()}) == 1


def test_region_materials_share_the_vertex_set(pam, tmp_path):
    pam.export_gltf(tmp_path / "r.glb", region_materials=True)
    gltf = pygltflib.GLTF2().load(str(tmp_path / "r.glb"))
    primitives = gltf.meshes[0].primitives
    assert len(primitives) == pam.counts.regions == len(gltf.materials)
    assert len({p.attributes.POSITION for p in primitives}) == 1
    triangles = np.concatenate([accessor(gltf, p.indices).reshape(-1, 3) for p in primitives])
    assert (edge_uses(triangles) == 2).all()
    kinds = pam.region_kinds
    assert [m.name for m in gltf.materials] == [
        ("polar" if k == pamesh.RegionKind.POLAR else "annular") + f"_region{r}" for r, k in enumerate(kinds)]


def test_joints_are_named_after_their_nodes_and_the_sample_animation(pam, tmp_path):
    rig = pamesh.Rig(pam)
    pam.export_gltf(tmp_path / "rig.glb", rig=rig, sample_animation=True)
    gltf = pygltflib.GLTF2().load(str(tmp_path / "rig.glb"))
    kinds = {pamesh.NodeKind.POLE: "pole", pamesh.NodeKind.LOOP: "loop", pamesh.NodeKind.JUNCTION: "junction"}
    node_kinds = pam.skeleton_node_kinds
    expected = [("root_" if rig.parents[j] < 0 else "") + kinds[pamesh.NodeKind(node_kinds[n])] + str(n)
                for j, n in enumerate(rig.nodes.tolist())]
    assert [gltf.nodes[1 + j].name for j in range(rig.joint_count)] == expected
    (animation,) = gltf.animations
    (channel,) = animation.channels
    assert channel.target.path == "rotation"
    assert animation.name == "bend_" + gltf.nodes[channel.target.node].name
    rotations = accessor(gltf, animation.samplers[channel.sampler].output)
    assert rotations.shape == (3, 4) and np.allclose(rotations[[0, 2]], [0, 0, 0, 1])
    assert np.isclose(np.degrees(2 * np.arccos(rotations[1, 3])), 40, atol=1e-3)
    pam.export_gltf(tmp_path / "still.glb", rig=rig)
    assert not pygltflib.GLTF2().load(str(tmp_path / "still.glb")).animations
