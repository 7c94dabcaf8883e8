"""The §6 modelling tools from Python: every tool once, with its undo, its
skeleton change and an error path that changes nothing."""

import numpy as np
import pytest

import pamesh


def _state(m):
    return (m.positions.copy(), m.face_sizes.copy(), m.face_indices.copy())


def _same(a, b):
    return all(np.array_equal(x, y) for x, y in zip(a, b))


def _tube():
    m = pamesh.empty()
    curve = np.c_[np.linspace(-3, 3, 13), np.zeros(13), np.zeros(13)]
    pamesh.create_shape(m, curve, np.full(13, 1.0), spines=16)
    return m


def test_shape_and_picking():
    m = pamesh.empty()
    assert m.counts.vertices == 0
    curve = np.c_[np.linspace(-2, 2, 9), 0.3 * np.sin(np.linspace(0, 3, 9)), np.zeros(9)]
    r = pamesh.create_shape(m, curve, np.full(9, 0.5), spines=16)
    assert m.validate() is None
    assert m.counts.poles == 2 and len(r.poles) == 2
    assert list(r.new_vertices) == list(range(m.counts.vertices))
    np.testing.assert_allclose(m.positions[r.poles[0]], curve[0])
    cam = pamesh.Camera.look_at((0, -10, 0))
    v = pamesh.pick_vertex(m, cam, 500, 400, max_pixels=80)
    assert v is not None and m.positions[v][1] < 0  # the side facing the camera
    hit = pamesh.pick_surface(m, cam, 500, 400)
    assert hit is not None and abs(sum(hit.weights) - 1) < 1e-12
    assert pamesh.pick_surface(m, cam, 2, 2) is None
    side = pamesh.Camera.look_at((10, 0, 0))
    assert pamesh.pick_pole(m, side, *side.project(curve[-1]), max_pixels=30) == r.poles[1]
    down = pamesh.cast_ray(m, (0, 0, 10), (0, 0, -1))
    assert down is not None and down.point[2] > 0
    assert pamesh.nearest_pole(m, (5, 0, 0)) == r.poles[1]
    before = _state(m)
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.create_shape(m, curve, np.full(9, -1.0))
    with pytest.raises(pamesh.NonFiniteError):
        pamesh.create_shape(m, np.full((3, 3), np.nan), np.ones(3))
    with pytest.raises(pamesh.InvalidArgumentError):  # singular camera
        bad = pamesh.Camera(np.zeros((4, 4)), np.eye(4), 100, 100)
        pamesh.pick_vertex(m, bad, 1, 1)
    assert _same(before, _state(m))


def test_shape_from_two_finger_tracks():
    m = pamesh.empty()
    cam = pamesh.Camera.look_at((0, 0, 20))
    xs = np.linspace(300, 700, 12)
    t = np.linspace(0, 0.4, 12)
    pamesh.create_shape_from_touches(m, cam, np.c_[xs, np.full(12, 380), t], np.c_[xs, np.full(12, 430), t])
    assert m.validate() is None and m.counts.poles == 2
    with pytest.raises(pamesh.InvalidArgumentError):  # fewer than 2 samples
        pamesh.create_shape_from_touches(m, cam, [[1, 1, 0]], [[2, 2, 0]])


def test_branches_mirror_extend_delete_and_undo():
    m = _tube()
    v = pamesh.nearest_vertex(m, (0.2, 1.5, 0.3))
    start = _state(m)
    p = m.positions[v]
    curve = p + np.c_[np.zeros(8), np.linspace(0, 2.5, 8), np.zeros(8)]
    r = pamesh.create_branch(m, v, curve, 1.0, mirror=((0, 0, 0), (0, 1, 0)))
    assert m.validate() is None
    assert r.mirrored and len(r.poles) == 2 and m.counts.poles == 4
    a, b = m.positions[list(r.poles)]
    assert abs(a[1] + b[1]) < 0.2  # twins differ by at most the rib edge the incision rounds to
    m.undo()
    assert _same(start, _state(m))
    m.redo()
    tip = m.positions[r.poles[0]]
    e = pamesh.extend_branch(m, r.poles[0], tip + np.c_[np.linspace(0, 1.5, 5), np.zeros(5), np.zeros(5)])
    assert e.extended and m.validate() is None and m.counts.poles == 4
    new_tip = m.positions[e.poles[0]]
    pin = pamesh.nearest_vertex(m, p + (0, 0.8, 0))
    d = pamesh.delete_branch(m, pin, side=new_tip)
    assert m.validate() is None and len(d.poles) == 1 and d.removed_vertices > 10
    before = _state(m)
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.create_branch(m, v, curve, 100.0)  # wider than the loop
    with pytest.raises(pamesh.OutOfRangeError):
        pamesh.create_branch(m, 10**6, curve, 1.0)
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.delete_branch(m, d.poles[0])  # a pole
    assert _same(before, _state(m))


def test_branch_from_a_stroke_and_delete_by_touch():
    m = _tube()
    cam = pamesh.Camera.look_at((0, -12, 0))
    x0, y0 = cam.project(m.positions[pamesh.nearest_vertex(m, (0.0, -1.0, 0.0))])
    stroke = np.c_[np.linspace(x0, x0 + 250, 16), np.full(16, y0), np.linspace(0, 0.3, 16)]
    r = pamesh.branch_from_stroke(m, cam, stroke)
    assert m.validate() is None and m.counts.poles == 3 and not r.extended
    with pytest.raises(pamesh.InvalidArgumentError):  # misses the model
        pamesh.branch_from_stroke(m, cam, np.c_[np.arange(5.0), np.zeros(5), 0.1 * np.arange(5)])
    tip = m.positions[r.poles[0]]
    base = m.positions[pamesh.nearest_vertex(m, (0.0, -1.0, 0.0))]
    px, py = cam.project(0.5 * (tip + base))
    sx, sy = cam.project(0.2 * base + 0.8 * tip)  # the swipe crosses the branch near its tip
    pamesh.delete_branch_at(m, cam, (px, py, 0), [(sx, sy - 15, 0), (sx, sy, 0.05), (sx, sy + 15, 0.1)], pick_pixels=60)
    assert m.validate() is None and m.counts.poles == 3


def test_detach_move_paste_copy_clone():
    m = _tube()
    v = pamesh.nearest_vertex(m, (0.2, 1.5, 0.3))
    p = m.positions[v]
    r = pamesh.create_branch(m, v, p + np.c_[np.zeros(8), np.linspace(0, 3, 8), np.zeros(8)], 1.2)
    tip = m.positions[r.poles[0]]
    pin = pamesh.nearest_vertex(m, p + (0, 1.6, 0))
    target = pamesh.nearest_vertex(m, (2.0, -1.0, 0.0))
    start = _state(m)
    steps = m.journal_info.undo_steps
    edit = pamesh.BranchEdit.detach(m, pin, side=tip)
    assert len(edit.vertices) > 8
    with pytest.raises(pamesh.GroupStateError):
        m.undo()
    edit.rotate(0.5)
    edit.move_to(target)
    result = edit.paste()
    assert result.at_new_place and len(result.poles) == 1
    assert m.validate() is None and m.journal_info.undo_steps == steps + 1
    m.undo()
    assert _same(start, _state(m))
    edit = pamesh.BranchEdit.detach(m, pin, side=tip)
    edit.move_to(target)
    edit.cancel()
    assert _same(start, _state(m))
    edit.close()
    poles = m.counts.poles
    clone = pamesh.BranchEdit.copy(m, pin, side=tip)
    with pytest.raises(pamesh.InvalidArgumentError):
        clone.paste()  # not placed yet
    clone.move_to(target)
    clone.paste()
    clone.move_to(pamesh.nearest_vertex(m, (-2.0, 0.3, 0.95)), mirror=((0, 0, 0), (1, 0, 0)))
    clone.paste()
    assert m.validate() is None and m.counts.poles == poles + 3
