"""The rig, skinned glTF, the kept source mesh and quad export (§5).

On the converted built-in creature: a rig rooted at the skeleton's centre
has every pole as a leaf (one fewer when rooted at a pole), its weights are
sorted, bounded and sum to one, the identity pose is the rest pose and
bending one limb moves only what is weighted to it. A skinned .glb read
back with pygltflib (a reader independent of the exporter's tinygltf) has
the rig's joints, hierarchy, weights and inverse bind matrices. Conversion
keeps its input as the source refit() uses; pole quadrangulation leaves
fewer triangles and Catmull-Clark none. On the SMPL man (from the shared
data folder, when present) the rig has one leaf per hand, foot and the
head, and bending an elbow moves only that forearm and hand.
"""

import os
import pathlib

import numpy as np
import pytest

import pamesh
from pam_helpers import assert_same_state, snapshot


def check_weights(rig):
    joints, weights = rig.weights
    assert joints.shape == weights.shape == (rig.vertex_count, 4)
    assert joints.dtype == np.int64 and weights.dtype == np.float64
    assert np.all(weights >= 0)
    assert np.all(np.diff(weights, axis=1) <= 0), "weights are not sorted by decreasing weight"
    assert np.allclose(weights.sum(axis=1), 1, atol=1e-6, rtol=0)
    used = np.count_nonzero(weights > 0, axis=1)
    assert used.min() >= 1 and used.max() <= 4
    assert np.all(joints < rig.joint_count)
    return joints, weights


def check_tree(rig):
    parents = rig.parents
    assert parents.dtype == np.int64 and parents.shape == (rig.joint_count,)
    assert parents[0] == -1
    assert np.all(parents[1:] >= 0) and np.all(parents[1:] < np.arange(1, rig.joint_count)), "parents come first"
    return parents


def subtree(parents, top):
    inside = np.zeros(parents.shape[0], dtype=bool)
    for j in range(parents.shape[0]):
        k = j
        while k >= 0 and k != top:
            k = parents[k]
        inside[j] = k == top
    return inside


def quaternion(axis, angle):
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis)
    return np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis])


def test_rig_on_the_creature(pam):
    legs = 4
    with pamesh.Rig(pam) as rig:
        assert rig.vertex_count == pam.counts.vertices
        assert rig.joint_count > legs
        check_tree(rig)
        check_weights(rig)
        assert len(rig.leaves) == pam.counts.poles == legs + 2
        # Every leaf is a pole's node; node ids are the mesh's skeleton nodes.
        kinds = pam.skeleton_node_kinds
        assert np.all(kinds[rig.nodes[rig.leaves]] == pamesh.NodeKind.POLE)
        assert np.allclose(rig.joint_positions, pam.skeleton_nodes[rig.nodes])
    with pamesh.Rig(pam, root_vertex=int(pam.poles[0])) as rig:
        assert len(rig.leaves) == legs + 1
        check_weights(rig)
    with pamesh.Rig(pam, straight_angle=179.9) as many, pamesh.Rig(pam) as few:
        assert many.joint_count > few.joint_count


def test_pose(pam):
    rest = pam.positions
    rig = pamesh.Rig(pam)
    pam.close()  # the rig keeps what it needs
    q = rig.identity_rotations()
    assert np.abs(rig.pose(q) - rest).max() <= 1e-9
    parents = rig.parents
    leaf = int(rig.leaves[0])
    children = np.bincount(parents[parents >= 0], minlength=rig.joint_count)
    limb = leaf
    while parents[limb] >= 0 and children[parents[limb]] == 1:
        limb = int(parents[limb])
    assert parents[limb] >= 0
    inside = subtree(parents, limb)
    q[limb] = 2.5 * quaternion((1, 0, 0), 0.7)  # not normalised: the rig normalises
    posed = rig.pose(q)
    moved = np.abs(posed - rest).max(axis=1)
    joints, weights = rig.weights
    on_limb = np.where(inside[joints], weights, 0).sum(axis=1)
    assert np.count_nonzero(moved > 1e-6) > 10
    assert np.all(moved[on_limb == 0] <= 1e-12), "a vertex weighted off the limb moved"
    # Vertices weighted to the limb alone turn rigidly about the limb joint.
    rigid = np.abs(on_limb - 1) < 1e-12
    assert np.count_nonzero(rigid) > 10
    c = rig.joint_positions[limb]
    angle = 0.7
    rotation = np.array([[1, 0, 0], [0, np.cos(angle), -np.sin(angle)], [0, np.sin(angle), np.cos(angle)]])
    expected = (rest[rigid] - c) @ rotation.T + c
    assert np.abs(posed[rigid] - expected).max() <= 1e-9
    rig.close()
    with pytest.raises(ValueError):
        rig.pose(q)


def test_rig_errors(pam, tmp_path):
    with pytest.raises(TypeError):
        pamesh.Rig("mesh")
    with pytest.raises(pamesh.OutOfRangeError) as caught:
        pamesh.Rig(pam, root_vertex=pam.counts.vertices)
    assert "root_vertex" in str(caught.value)
    with pytest.raises(pamesh.OutOfRangeError):
        pamesh.Rig(pam, root_vertex=-1)
    for angle in (0, -5, 181, float("nan")):
        with pytest.raises(pamesh.InvalidArgumentError) as caught:
            pamesh.Rig(pam, straight_angle=angle)
        assert "straight_angle_degrees" in str(caught.value)
    opened = pamesh.capsule()
    opened.incise([9, 10, 11])
    with pytest.raises(pamesh.NotPamError):
        pamesh.Rig(opened)
    rig = pamesh.Rig(pam)
    q = rig.identity_rotations()
    with pytest.raises(ValueError):
        rig.pose(q[:-1])
    with pytest.raises(ValueError):
        rig.pose(q[:, :3])
    with pytest.raises(TypeError):
        rig.pose(q.astype(str))
    bad = q.copy()
    bad[-1, 2] = np.nan
    with pytest.raises(pamesh.NonFiniteError):
        rig.pose(bad)
    bad[-1] = 0
    with pytest.raises(pamesh.InvalidArgumentError) as caught:
        rig.pose(bad)
    assert "zero quaternion" in str(caught.value)
    # The mirror checks the count too.
    out = np.empty((rig.vertex_count, 3))
    assert pamesh.capi.pam_rig_pose(out, rig._h, q[:-1].copy())[0] == pamesh.capi.PAM_ERR_INVALID_ARGUMENT
    # A rig of another mesh: refused, nothing written.
    with pamesh.capsule() as other, pamesh.Rig(other) as wrong:
        path = tmp_path / "wrong.glb"
        before = snapshot(pam)
        with pytest.raises(pamesh.InvalidArgumentError) as caught:
            pam.export_gltf(path, rig=wrong)
        assert "vertices" in str(caught.value)
        assert not path.exists()
        assert_same_state(snapshot(pam), before)
    with pytest.raises(TypeError):
        pam.export_gltf(tmp_path / "x.glb", rig="rig")


# --- glTF read back with pygltflib ------------------------------------------------------

_COMPONENTS = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def read_accessor(gltf, index):
    accessor = gltf.accessors[index]
    view = gltf.bufferViews[accessor.bufferView]
    dtype = np.dtype(_COMPONENTS[accessor.componentType])
    width = _WIDTH[accessor.type]
    start = (view.byteOffset or 0) + (accessor.byteOffset or 0)
    stride = view.byteStride or dtype.itemsize * width
    assert stride == dtype.itemsize * width, "interleaved accessors are not expected"
    blob = gltf.binary_blob()
    data = np.frombuffer(blob, dtype=dtype, count=accessor.count * width, offset=start)
    return data.reshape(accessor.count, width)


def check_skinned_glb(path, mesh, rig):
    """Reads `path` with pygltflib and compares it with the mesh and rig."""
    pygltflib = pytest.importorskip("pygltflib", reason="pygltflib is not installed (scripts/setup.sh installs it)")
    gltf = pygltflib.GLTF2().load(str(path))
    assert len(gltf.skins) == 1
    skin = gltf.skins[0]
    joint_count = rig.joint_count
    assert len(skin.joints) == joint_count
    parents = rig.parents
    # The hierarchy: joint j's node has the nodes of joint j's children.
    node_of = {j: skin.joints[j] for j in range(joint_count)}
    joint_of = {n: j for j, n in node_of.items()}
    for j in range(joint_count):
        children = sorted(joint_of[c] for c in (gltf.nodes[node_of[j]].children or []))
        assert children == sorted(np.flatnonzero(parents == j).tolist()), f"joint {j}"
    roots = [joint_of[n] for n in gltf.scenes[gltf.scene or 0].nodes if n in joint_of]
    assert sorted(roots) == np.flatnonzero(parents < 0).tolist()
    # World rest positions by walking the glTF tree, and the inverse binds.
    world = np.zeros((joint_count, 3))
    for j in range(joint_count):  # parents come first
        t = gltf.nodes[node_of[j]].translation or [0, 0, 0]
        world[j] = np.asarray(t) + (world[parents[j]] if parents[j] >= 0 else 0)
    assert np.allclose(world, rig.joint_positions, atol=1e-5, rtol=0)
    ibm = read_accessor(gltf, skin.inverseBindMatrices).reshape(joint_count, 4, 4).transpose(0, 2, 1)
    undone = np.einsum("jab,jb->ja", ibm.astype(np.float64), np.hstack([world, np.ones((joint_count, 1))]))
    assert np.allclose(undone, np.tile([0, 0, 0, 1], (joint_count, 1)), atol=1e-5, rtol=0)
    # Per vertex: joints and weights, matched by position (the exporter
    # numbers vertices in order of first use).
    skinned = [n for n in gltf.nodes if n.skin is not None]
    assert len(skinned) == 1 and skinned[0].skin == 0
    primitive = gltf.meshes[skinned[0].mesh].primitives[0]
    positions = read_accessor(gltf, primitive.attributes.POSITION)
    joints_0 = read_accessor(gltf, primitive.attributes.JOINTS_0)
    weights_0 = read_accessor(gltf, primitive.attributes.WEIGHTS_0)
    mesh_positions = mesh.positions.astype(np.float32)
    assert positions.shape[0] == mesh_positions.shape[0]
    index = {tuple(p): v for v, p in enumerate(mesh_positions.tolist())}
    assert len(index) == mesh_positions.shape[0], "two vertices share a float32 position"
    order = np.array([index[tuple(p)] for p in positions.tolist()])
    assert sorted(order.tolist()) == list(range(mesh_positions.shape[0]))
    rig_joints, rig_weights = rig.weights
    rig_joints, rig_weights = rig_joints[order], rig_weights[order]
    used = rig_weights > 0
    assert np.array_equal(joints_0[used], rig_joints[used])
    assert np.allclose(weights_0, rig_weights, atol=1e-6, rtol=0)
    assert np.allclose(weights_0.sum(axis=1), 1, atol=1e-6)


def test_skinned_gltf_round_trip(pam, tmp_path):
    with pamesh.Rig(pam) as rig:
        path = tmp_path / "creature.glb"
        pam.export_gltf(path, region_colors=False, rig=rig)
        check_skinned_glb(path, pam, rig)


# --- the kept source ----------------------------------------------------------------------


def test_source_kept_and_refit(creature, pam):
    positions, triangles = creature
    kept = pam.source
    assert kept is not None
    assert np.array_equal(kept[0], positions) and np.array_equal(kept[1], triangles)
    twin = pam.clone()
    assert twin.source is not None and np.array_equal(twin.source[1], triangles)
    before = snapshot(pam)
    pam.refit()
    after = snapshot(pam)
    for key in ("face_sizes", "face_indices", "edges", "edge_kinds", "poles", "face_regions"):
        assert np.array_equal(after[key], before[key]), key
    assert not np.array_equal(after["positions"], before["positions"])
    twin.refit(positions, triangles)
    assert_same_state(snapshot(twin), after, "kept versus given source")
    pam.undo()
    assert_same_state(snapshot(pam), before, "undo of refit")
    assert pam.source is not None, "undo dropped the source"

    # A rejected source keeps the old one.
    with pytest.raises(pamesh.InvalidMeshError) as caught:
        pam.set_source(positions, triangles[:-1])
    assert "open" in str(caught.value)
    with pytest.raises(ValueError):
        pam.set_source(positions, None)
    assert np.array_equal(pam.source[1], triangles)

    # It survives topology edits.
    pam.subdivide_polar()
    vertices = pam.counts.vertices
    pam.refit(iterations=3)
    assert pam.counts.vertices == vertices and pam.validate() is None

    # Removed: refit() needs a source then.
    pam.source = None
    assert pam.source is None
    state = snapshot(pam)
    with pytest.raises(pamesh.InvalidArgumentError) as caught:
        pam.refit()
    assert "no source mesh kept; pass one or call pam_mesh_set_source" in str(caught.value)
    assert_same_state(snapshot(pam), state)
    with pytest.raises(pamesh.InvalidArgumentError):
        pam.set_source(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.uint32))
    assert twin.source is not None, "removing one mesh's source removed its clone's"
    pam.source = (positions, triangles)
    assert np.array_equal(pam.source[0], positions)
    with pamesh.capsule() as capsule:
        assert capsule.source is None
        with pytest.raises(pamesh.InvalidArgumentError):
            capsule.refit()
    twin.close()


# --- quads ----------------------------------------------------------------------------


def read_obj(path):
    positions, sizes, indices = [], [], []
    for line in pathlib.Path(path).read_text().splitlines():
        if line.startswith("v "):
            positions.append([float(x) for x in line.split()[1:]])
        elif line.startswith("f "):
            corners = [int(x) - 1 for x in line.split()[1:]]
            sizes.append(len(corners))
            indices.extend(corners)
    return np.array(positions), np.array(sizes), np.array(indices)


def test_quad_mesh(pam, tmp_path):
    before = snapshot(pam)
    counts = pam.counts
    p0, s0, i0 = pam.quad_mesh(levels=0)
    assert np.count_nonzero(s0 == 3) < counts.triangles
    assert np.array_equal(p0[: counts.vertices], pam.positions), "original vertices moved"
    p1, s1, i1 = pam.quad_mesh()
    p2, s2, _ = pam.quad_mesh(levels=2)
    assert np.all(s1 == 4) and np.all(s2 == 4)
    assert s1.shape[0] == i0.shape[0] and s2.shape[0] == 4 * s1.shape[0]
    assert i1.max() < p1.shape[0]
    l1, ls, li = pam.quad_mesh(levels=1, limit=True)
    assert np.array_equal(ls, s1) and np.array_equal(li, i1)
    assert l1.shape == p1.shape and not np.array_equal(l1, p1)
    assert_same_state(snapshot(pam), before, "quad_mesh changed the mesh")

    path = tmp_path / "quads.obj"
    pam.export_quads(path, levels=1, limit=True)
    positions, sizes, indices = read_obj(path)
    assert np.array_equal(positions, l1)  # written exactly
    assert np.array_equal(sizes, s1) and np.array_equal(indices, i1)
    pam.export_quads(tmp_path / "quads.ply", levels=0)
    assert f"element face {s0.shape[0]}" in (tmp_path / "quads.ply").read_text()
    pam.export_quads(tmp_path / "quads.off", levels=2)
    assert (tmp_path / "quads.off").read_text().splitlines()[1].split()[:2] == [str(p2.shape[0]), str(s2.shape[0])]

    for levels, limit in ((5, False), (0, True), (-1, False)):
        with pytest.raises(pamesh.InvalidArgumentError):
            pam.quad_mesh(levels=levels, limit=limit)
    with pytest.raises(pamesh.PamIOError):
        pam.export_quads(tmp_path / "quads.stl")
    assert not (tmp_path / "quads.stl").exists()
    opened = pamesh.capsule()
    opened.incise([9, 10, 11])
    with pytest.raises(pamesh.NotPamError):
        opened.quad_mesh()


# --- the SMPL man -----------------------------------------------------------------------

_DATA = pathlib.Path(os.environ.get("PAMESH_DATA", pathlib.Path(__file__).resolve().parents[2].parent / "shared" / "data"))
_MAN = _DATA / "human_man_smpl.obj"


@pytest.fixture(scope="module")
def man():
    if not _MAN.is_file():
        pytest.skip(f"{_MAN} is not there: the shared test data folder is absent")
    # One pole per main limb: a persistence asks for the single-extremity tip
    # finder (the default finder also gives the thumbs a pole each).
    mesh, report = pamesh.convert_file(_MAN, report_distance=False, persistence=0.07)
    with mesh:
        yield mesh


def test_man_rig(man, tmp_path):
    positions, triangles = man.source
    lo, hi = positions.min(axis=0), positions.max(axis=0)
    diagonal = float(np.linalg.norm(hi - lo))
    # The man stands along +y in a T pose: his hands are the extremes in x
    # (the arms span more than the height's half), the head the top.
    assert hi[0] - lo[0] > 0.9 * (hi[1] - lo[1])
    rig = pamesh.Rig(man)
    parents = check_tree(rig)
    check_weights(rig)
    leaves = rig.leaves
    assert len(leaves) == 5, f"leaves at {rig.joint_positions[leaves]}"
    tips = {
        "head": positions[np.argmax(positions[:, 1])],
        "left hand": positions[np.argmax(positions[:, 0])],
        "right hand": positions[np.argmin(positions[:, 0])],
    }
    feet = positions[positions[:, 1] < lo[1] + 0.05 * (hi[1] - lo[1])]
    tips["left foot"] = feet[np.argmax(feet[:, 0])]
    tips["right foot"] = feet[np.argmin(feet[:, 0])]
    leaf_positions = rig.joint_positions[leaves]
    nearest = {name: int(leaves[np.argmin(np.linalg.norm(leaf_positions - p, axis=1))]) for name, p in tips.items()}
    assert len(set(nearest.values())) == 5, f"two tips share a leaf: {nearest}"
    for name, p in tips.items():
        assert np.linalg.norm(rig.joint_positions[nearest[name]] - p) < 0.1 * diagonal, name

    # The glb round trip.
    path = tmp_path / "man.glb"
    man.export_gltf(path, region_colors=False, rig=rig)
    check_skinned_glb(path, man, rig)

    # Bend the left arm at the joint about halfway between the hand's leaf
    # and the shoulder's branch joint, 45 degrees about an axis
    # perpendicular to the arm. The straight arm of the T pose keeps no
    # joint along it with the default threshold (164 degrees), so the
    # joint nearest halfway is at the wrist; with a threshold of 179
    # degrees the arm keeps its slight bends and the joint found is an
    # elbow, within the middle third of the arm.
    hand_tip = tips["left hand"]
    bend_arm(man, rig, hand_tip, diagonal)
    with pamesh.Rig(man, straight_angle=179) as detailed:
        fraction = bend_arm(man, detailed, hand_tip, diagonal)
        assert 1 / 3 < fraction < 2 / 3, f"the elbow is {fraction:.2f} of the way from the shoulder"
    rig.close()


def bend_arm(mesh, rig, hand_tip, diagonal):
    """Bends the arm whose tip is `hand_tip` at its middle joint and checks
    that only the arm moves; returns how far along the arm (shoulder 0,
    hand 1) the bent joint is."""
    parents = rig.parents
    joints_xyz = rig.joint_positions
    children = np.bincount(parents[parents >= 0], minlength=rig.joint_count)
    leaves = rig.leaves
    hand = int(leaves[np.argmin(np.linalg.norm(joints_xyz[leaves] - hand_tip, axis=1))])
    chain = [hand]
    while children[parents[chain[-1]]] == 1:
        chain.append(int(parents[chain[-1]]))
    shoulder = int(parents[chain[-1]])  # the branch joint the arm hangs from
    to_hand = np.linalg.norm(joints_xyz[chain] - hand_tip, axis=1)
    to_shoulder = np.linalg.norm(joints_xyz[chain] - joints_xyz[shoulder], axis=1)
    elbow = chain[int(np.argmin(np.abs(to_hand - to_shoulder)))]
    assert elbow not in (hand, shoulder)
    arm = hand_tip - joints_xyz[shoulder]
    axis = np.cross(arm, [0.0, 0.0, 1.0])
    if np.linalg.norm(axis) < 1e-6 * np.linalg.norm(arm):
        axis = np.cross(arm, [0.0, 1.0, 0.0])
    q = rig.identity_rotations()
    q[elbow] = quaternion(axis, np.pi / 4)
    rest = mesh.positions
    moved = np.linalg.norm(rig.pose(q) - rest, axis=1)
    assert np.count_nonzero(moved > 0.01 * diagonal) > 0
    reach = np.linalg.norm(joints_xyz[shoulder] - hand_tip) + 0.02 * diagonal
    far = (moved > 1e-6) & (np.linalg.norm(rest - hand_tip, axis=1) >= reach)
    assert not np.any(far), f"{np.count_nonzero(far)} vertices beyond the shoulder moved"
    # Nothing on the other side of the body moves.
    assert not np.any(moved[rest[:, 0] < 0] > 1e-6)
    return float(np.dot(joints_xyz[elbow] - joints_xyz[shoulder], arm) / np.dot(arm, arm))
