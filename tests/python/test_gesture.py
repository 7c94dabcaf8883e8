"""The §6 gestures from Python: posing (touch and 3D), sculpting (touch),
brushes (3D), the changed-vertex query, the render buffer, and a recorded
modelling run replayed to the same bits; error paths change nothing."""

import json

import numpy as np
import pytest

import pamesh


def _tube():
    """21 rib loops of 12 vertices along z, radius 1, poles at z = +-6."""
    return pamesh.capsule(rib_loops=21, spines=12, radius=1.0, length=12.0)


def _state(m):
    return (m.positions.copy(), m.face_sizes.copy(), m.face_indices.copy())


def _bits(m):
    return tuple(a.tobytes() for a in _state(m))


def _camera(z=0.0, distance=14.0):
    return pamesh.Camera.look_at((0.0, -distance, z), (0.0, 0.0, z), (0.0, 0.0, 1.0))


def _check_changed(g, before, since=0):
    """Every moved vertex is listed once, with the mesh's position and a unit normal."""
    c = g.changed(since)
    now = g.mesh.positions
    moved = np.flatnonzero(np.any(now != before, axis=1))
    assert len(np.unique(c.ids)) == len(c.ids)
    assert set(moved.tolist()) <= set(c.ids.tolist())
    np.testing.assert_array_equal(c.positions, now[c.ids])
    np.testing.assert_allclose(np.linalg.norm(c.normals, axis=1), 1.0, atol=1e-12)
    assert c.stamp == g.stamp
    return c


def test_pose_3d_context_manager_undo_redo_and_cancel():
    m = _tube()
    before = _state(m)
    pin, pivot = pamesh.nearest_vertex(m, (1, 0, -2)), pamesh.nearest_vertex(m, (1, 0, 2))
    bend = np.eye(4)
    a = np.radians(30)
    bend[1:3, 1:3] = [[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]
    with pamesh.pose_at(m, pivot, pin=pin) as g:
        assert g.kind == "pose" and g.active
        g.update(bend)
        assert m.journal_info.undo_steps == 0  # updates write no step
        c = _check_changed(g, before[0])
        assert len(c.ids) > 12
        assert len(g.changed(c.stamp).ids) == 0  # nothing since the stamp
        # The mesh refuses edits meanwhile; reading works.
        with pytest.raises(pamesh.GroupStateError):
            m.transform(np.eye(4))
        with pytest.raises(pamesh.GroupStateError):
            m.undo()
        assert m.counts.vertices == len(before[0])
    assert not g.active and m.journal_info.undo_steps == 1
    after = _state(m)
    assert not np.array_equal(after[0], before[0])
    m.undo()
    assert _bits(m) == tuple(a.tobytes() for a in before)
    m.redo()
    assert _bits(m) == tuple(a.tobytes() for a in after)

    # An exception inside the block cancels, bit for bit.
    with pytest.raises(RuntimeError):
        with pamesh.pose_at(m, pivot) as g:  # inferred pin
            g.update(bend)
            assert not np.array_equal(m.positions, after[0])
            raise RuntimeError("stop")
    assert _bits(m) == tuple(a.tobytes() for a in after)
    assert m.journal_info.undo_steps == 1


def test_pose_by_touch_follows_the_fingers():
    m = _tube()
    pivot = pamesh.nearest_vertex(m, (0, -1, 2))
    pin = pamesh.nearest_vertex(m, (0, -1, -2))
    cam = _camera(z=m.positions[pivot][2])
    px, py = cam.project(m.positions[pivot])
    before = _state(m)
    g = pamesh.pose(m, cam, (px, py, 0), [(px - 60, py, 0), (px + 60, py, 0)], pin=cam.project(m.positions[pin]))
    tip = pamesh.nearest_pole(m, (0, 0, 10))
    t0 = np.array(cam.project(m.positions[tip]))
    g.update([(px - 60 + 40, py - 30, 0.1), (px + 60 + 40, py - 30, 0.1)])  # pan
    t1 = np.array(cam.project(m.positions[tip]))
    np.testing.assert_allclose(t1 - t0, (40, -30), atol=0.5)
    _check_changed(g, before[0])
    r = g.end()
    assert r.kind == "pose" and r.moved_vertices > 0 and r.updates == 1 and r.new_vertices == 0
    m.undo()
    assert _bits(m) == tuple(a.tobytes() for a in before)
    g.close()


def test_sculpt_bump_and_brushes():
    m = _tube()
    cam = _camera()
    x, y = cam.project((0, -1, 0))
    centre = pamesh.nearest_vertex(m, (0, -1, 0))
    before = _state(m)
    with pamesh.sculpt_gesture(m, cam, [(x - 50, y), (x + 50, y)]) as g:
        assert g.kind == "sculpt"
        g.update([(x - 30, y), (x + 30, y)])  # gather: a bump towards the camera
        assert m.positions[centre][1] < before[0][centre][1] - 1e-3
        _check_changed(g, before[0])
    bumped = _state(m)
    # Rib smoothing pulls it back; a displace brush at a vertex moves it along the normal.
    with pamesh.brush_at(m, centre, 1.5, "smooth_ribs") as g:
        assert g.kind == "smooth_ribs"
        g.update(1.0)
        assert m.positions[centre][1] > bumped[0][centre][1] + 1e-4
    side = pamesh.nearest_vertex(m, (1, 0, 0))
    x0 = m.positions[side][0]
    with pamesh.brush_at(m, side, 1.5, "displace") as g:
        g.update(0.3)
    assert m.positions[side][0] == pytest.approx(x0 + 0.3, abs=1e-2)
    assert m.journal_info.undo_steps == 3
    for _ in range(3):
        m.undo()
    assert _bits(m) == tuple(a.tobytes() for a in before)


def test_render_buffer():
    m = _tube()
    rb = pamesh.render_buffer(m)
    sizes = m.face_sizes
    assert rb.triangles.shape == (int(np.sum(sizes == 3) + 2 * np.sum(sizes == 4)), 3)
    assert rb.triangles.max() < m.counts.vertices
    np.testing.assert_allclose(np.linalg.norm(rb.normals, axis=1), 1.0, atol=1e-12)
    assert np.all(np.einsum("ij,ij->i", rb.normals, m.positions) > 0)  # outwards on the capsule
    assert rb.colors.shape == (m.counts.vertices, 3) and rb.colors.min() >= 0 and rb.colors.max() <= 1
    # The vertices of one rib loop share their node's colour.
    nodes = m.vertex_nodes
    loop = nodes[pamesh.nearest_vertex(m, (1, 0, 0))]
    assert len(np.unique(rb.colors[nodes == loop], axis=0)) == 1


def _modelling_run(m, rec):
    """pose (touch), bump (touch), rib smoothing and a pose (3D) with dynamic
    resolution, a cancelled brush, contours (touch, and 3D one-sided
    mirrored), patting, and a branch from a stroke: all recorded in `rec`."""
    cam = _camera()
    pivot = pamesh.nearest_vertex(m, (0, -1, 2.5))
    cam_p = _camera(z=m.positions[pivot][2])
    px, py = cam_p.project(m.positions[pivot])
    with pamesh.pose(m, cam_p, (px, py, 0), [(px - 60, py, 0), (px + 60, py, 0)], record=rec) as g:
        for k in range(1, 6):
            a = np.radians(4 * k)
            g.update([(px - 60 * np.cos(a), py - 60 * np.sin(a), 0.05 * k),
                      (px + 60 * np.cos(a), py + 60 * np.sin(a), 0.05 * k)])
    x, y = cam.project((0, -1, -1))
    with pamesh.sculpt_gesture(m, cam, [(x - 50, y, 0), (x + 50, y, 0)], record=rec) as g:
        for k in range(1, 4):
            g.update([(x - 50 + 6 * k, y, 0.1 * k), (x + 50 - 6 * k, y, 0.1 * k)])
    centre = pamesh.nearest_vertex(m, (0, -1, -1))
    with pamesh.brush_at(m, centre, 1.2, "smooth_ribs", smooth_iterations=4, record=rec) as g:
        g.update(0.5)
        g.update(0.8)
    with pamesh.pose_at(m, pamesh.nearest_vertex(m, (-1, 0, -3)), record=rec, target_edge_length=0.9) as g:
        g.update(np.diag([1.0, 1.0, 1.6, 1.0]))
    g = pamesh.brush_at(m, centre, 1.0, "displace", record=rec)
    g.update(0.4)
    g.cancel()
    g.close()
    # Contour by two fingers beside the tube, then in 3D on one side, mirrored.
    x, y = cam.project((0, -1, 1))
    with pamesh.sculpt_gesture(m, cam, [(x - 150, y, 0), (x + 150, y, 0)], record=rec) as g:
        assert g.kind == "contour"
        g.update([(x - 180, y, 0.1), (x + 180, y, 0.1)])
    with pamesh.contour_at(m, pamesh.nearest_vertex(m, (1, 0, 3.5)), side=(1, 0, 0), mirror=((0, 0, 0), (0, 0, 1)),
                           record=rec) as g:
        g.update(0.9)
    # Pat the bump.
    tap = cam.project(m.positions[pamesh.nearest_vertex(m, (0, -1, -1))])
    with pamesh.pat(m, cam, tap, 60, pat_fraction=0.5, record=rec) as g:
        for k in range(1, 4):
            g.update(k)
    x0, y0 = cam.project(m.positions[pamesh.nearest_vertex(m, (1, 0, 0.5))])
    stroke = np.c_[np.linspace(x0, x0 + 200, 12), np.full(12, y0), np.linspace(0, 0.3, 12)]
    rec.branch_from_stroke(m, cam, stroke)


def test_recorded_run_replays_to_identical_bits():
    live = _tube()
    rec = pamesh.Recording()
    _modelling_run(live, rec)
    assert live.validate() is None
    kinds = [e["event"] for e in rec.events]
    assert kinds.count("begin") == 8 and kinds.count("end") == 7 and kinds.count("cancel") == 1
    assert "branch_from_stroke" in kinds
    text = rec.to_json()
    a, b = _tube(), _tube()
    results = pamesh.replay(a, rec)
    assert len(results) == 8  # seven ends and the stroke
    assert [r.kind for r in results[:7]] == ["pose", "sculpt", "smooth_ribs", "pose", "contour", "contour", "pat"]
    assert results[3].new_vertices > 0  # the stretch was refined
    assert results[5].mirrored
    pamesh.replay(b, pamesh.Recording.from_json(text))
    assert _bits(a) == _bits(b) == _bits(live)
    assert a.journal_info.undo_steps == live.journal_info.undo_steps == 8
    # The recording is plain data: a JSON round trip changes nothing.
    assert json.loads(text) == rec.events
    c = _tube()
    pamesh.replay(c, json.loads(json.dumps(rec.events)))
    assert _bits(c) == _bits(live)


def test_mirror_contour_and_pat():
    m = _tube()
    before = _state(m)
    up, down = pamesh.nearest_vertex(m, (1, 0, 3)), pamesh.nearest_vertex(m, (1, 0, -3))
    with pamesh.contour_at(m, up, mirror=((0, 0, 0), (0, 0, 1))) as g:
        assert g.kind == "contour"
        g.update(1.25)
        _check_changed(g, before[0])
    r_up, r_down = (np.hypot(*m.positions[v][:2]) for v in (up, down))
    assert r_up == pytest.approx(r_down, abs=1e-9) and r_up > np.hypot(*before[0][up][:2]) + 0.1
    cam = _camera()
    centre = pamesh.nearest_vertex(m, (0, -1, 0))
    with pamesh.brush_at(m, centre, 1.2, "displace") as g:
        g.update(0.4)
    bumped = m.positions.copy()
    with pamesh.pat(m, cam, cam.project(bumped[centre]), 80) as g:
        assert g.kind == "pat"
        g.update(2)
        once = m.positions[centre].copy()
        g.update(5)
    assert np.linalg.norm(bumped[centre]) > np.linalg.norm(once) > np.linalg.norm(m.positions[centre])
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.contour_at(m, up, anisotropic=True)  # no axis
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.pat(m, cam, (500, 400), 0.0)
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.contour_at(m, up, mirror=((0, 0, 0), (0, 0, 0)))


def test_errors_change_nothing():
    m = _tube()
    before = _bits(m)
    cam = _camera()
    x, y = cam.project((0, -1, 0))
    with pytest.raises(pamesh.NonFiniteError):
        pamesh.sculpt_gesture(m, cam, [(x - 50, y), (np.nan, y)])
    singular = pamesh.Camera(cam.view, np.zeros((4, 4)), cam.width, cam.height)
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.sculpt_gesture(m, singular, [(x - 50, y), (x + 50, y)])
    pin = pamesh.nearest_vertex(m, (1, 0, -2))
    with pytest.raises(pamesh.InvalidArgumentError):  # pin and pivot on one loop
        pamesh.pose_at(m, pamesh.nearest_vertex(m, (-1, 0, -2)), pin=pin)
    with pytest.raises(pamesh.InvalidArgumentError):  # a pole
        pamesh.brush_at(m, 0, 1.0, "displace")
    with pytest.raises(ValueError):
        pamesh.brush_at(m, pin, 1.0, "twist")
    with pytest.raises(TypeError):
        pamesh.pose_at(m, pin, bogus=1)
    assert _bits(m) == before and m.journal_info.undo_steps == 0
    # A refused update leaves the gesture's positions; another gesture is refused.
    g = pamesh.brush_at(m, pin, 1.0, "displace")
    g.update(0.2)
    mid = _bits(m)
    with pytest.raises(pamesh.NonFiniteError):
        g.update(float("nan"))
    with pytest.raises(pamesh.GroupStateError):
        pamesh.brush_at(m, pin, 1.0, "displace")
    assert _bits(m) == mid
    g.close()  # cancels
    assert _bits(m) == before
    with pytest.raises(ValueError):
        g.update(0.1)  # closed
    # A gesture outliving an explicitly closed mesh is dropped without touching it.
    other = _tube()
    h = pamesh.brush_at(other, pin, 1.0, "displace")
    h.update(0.1)
    other.close()
    h.close()
    assert h.closed
    # Malformed recordings.
    with pytest.raises(ValueError):
        pamesh.replay(m, [{"event": "update", "amount": 1.0}])
    with pytest.raises(ValueError):
        pamesh.replay(m, [{"event": "begin", "tool": "teleport"}])
    assert _bits(m) == before


def test_render_buffer_is_what_the_gltf_export_writes(tmp_path):
    """One triangulation, normals and colours for a live view and a file:
    the glb holds the render buffer's arrays (as float32)."""
    pygltflib = pytest.importorskip("pygltflib", reason="pygltflib is not installed (pip install pygltflib)")
    m = _tube()
    with pamesh.brush_at(m, pamesh.nearest_vertex(m, (1, 0, 0)), 1.5, "displace") as g:
        g.update(0.4)  # uneven quads, so the diagonal choice matters
    m.export_gltf(tmp_path / "m.glb")
    gltf = pygltflib.GLTF2().load(str(tmp_path / "m.glb"))
    (primitive,) = gltf.meshes[0].primitives
    blob = gltf.binary_blob()

    def read(index, dtype, width):
        a = gltf.accessors[index]
        view = gltf.bufferViews[a.bufferView]
        start = (view.byteOffset or 0) + (a.byteOffset or 0)
        return np.frombuffer(blob, dtype=dtype, count=a.count * width, offset=start).reshape(-1, width)

    rb = pamesh.render_buffer(m)
    np.testing.assert_array_equal(read(primitive.indices, np.uint32, 1).reshape(-1, 3), rb.triangles)
    np.testing.assert_array_equal(read(primitive.attributes.NORMAL, np.float32, 3), rb.normals.astype(np.float32))
    np.testing.assert_array_equal(read(primitive.attributes.COLOR_0, np.float32, 3), rb.colors.astype(np.float32))
