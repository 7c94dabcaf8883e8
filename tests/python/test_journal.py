"""The undo journal: bit-identical undo/redo, groups, budget and names."""

import numpy as np
import pytest

import pamesh
from pam_helpers import assert_same_state, snapshot


def random_rigid_motion(rng):
    """A random rotation, uniform scale and translation as a 4x4 matrix."""
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    matrix = np.eye(4)
    matrix[:3, :3] = q * rng.uniform(0.5, 2.0)
    matrix[:3, 3] = rng.normal(size=3)
    return matrix


def test_undo_redo_of_100_mixed_edits_is_bit_identical(tmp_path, rng):
    # Files for the whole-mesh steps, with other topologies than the start.
    files = []
    for name, make in (("junction.off", lambda: pamesh.junction(2, 2)),
                       ("capsule.ply", lambda: pamesh.capsule(5, 6)),
                       ("capsule.obj", lambda: pamesh.capsule(2, 9))):
        with make() as mesh:
            mesh.save(tmp_path / name)
        files.append(tmp_path / name)

    with pamesh.capsule(rib_loops=4, spines=8) as mesh:
        states = [snapshot(mesh)]
        kinds = []
        for step in range(100):
            n = mesh.counts.vertices
            kind = ["subset", "transform", "all", "group", "load"][step % 5] if step < 10 else \
                rng.choice(["subset", "subset", "transform", "all", "group", "load"])
            if kind == "subset":
                ids = rng.choice(n, size=int(rng.integers(1, n + 1)), replace=False)
                mesh.set_positions(ids, rng.normal(size=(ids.size, 3)))
            elif kind == "transform":
                mesh.transform(random_rigid_motion(rng))
            elif kind == "all":
                mesh.positions = mesh.positions + rng.normal(scale=0.1, size=(n, 3))
            elif kind == "group":
                with mesh.group(f"pair {step}"):
                    ids = rng.choice(n, size=3, replace=False)
                    mesh.set_positions(ids, rng.normal(size=(3, 3)))
                    mesh.transform(random_rigid_motion(rng))
            else:
                mesh.load_into(files[int(rng.integers(len(files)))])
            kinds.append(kind)
            states.append(snapshot(mesh))
            info = mesh.journal_info
            assert (info.undo_steps, info.redo_steps, info.group_depth) == (step + 1, 0, 0)
        assert set(kinds) == {"subset", "transform", "all", "group", "load"}
        assert mesh.journal_info.bytes > 0

        for step in range(100, 0, -1):
            mesh.undo()
            assert_same_state(snapshot(mesh), states[step - 1], f"after undoing step {step} ({kinds[step - 1]})")
        with pytest.raises(pamesh.NothingToUndoError):
            mesh.undo()
        assert mesh.journal_info.redo_steps == 100

        for step in range(1, 101):
            mesh.redo()
            assert_same_state(snapshot(mesh), states[step], f"after redoing step {step} ({kinds[step - 1]})")
        with pytest.raises(pamesh.NothingToRedoError):
            mesh.redo()
        assert mesh.journal_info.undo_steps == 100


def test_a_group_is_one_step_and_survives_exceptions():
    with pamesh.capsule() as mesh:
        start = snapshot(mesh)
        with mesh.group("drag") as same:
            assert same is mesh
            assert mesh.journal_info.group_depth == 1
            mesh.set_positions([0], [[0.0, 0.0, -5.0]])
            mesh.set_positions([1], [[3.0, 0.0, 0.0]])
            with mesh.group("inner"):
                mesh.transform(np.diag([1.0, 1.0, 2.0, 1.0]))
            assert mesh.journal_info.group_depth == 1
        info = mesh.journal_info
        assert (info.undo_steps, info.group_depth) == (1, 0)
        assert mesh.undo_name == "drag"
        edited = snapshot(mesh)
        mesh.undo()
        assert_same_state(snapshot(mesh), start)
        mesh.redo()
        assert_same_state(snapshot(mesh), edited)

        # An exception inside the block still closes the group, and the
        # edits made before it stay as one step.
        with pytest.raises(RuntimeError):
            with mesh.group("interrupted"):
                mesh.set_positions([2], [[1.0, 1.0, 1.0]])
                raise RuntimeError("stop")
        info = mesh.journal_info
        assert (info.undo_steps, info.group_depth) == (2, 0)
        assert mesh.undo_name == "interrupted"
        # A failing call inside a group raises its own error after closing.
        with pytest.raises(pamesh.OutOfRangeError):
            with mesh.group("failing"):
                mesh.set_positions([10**6], [[0.0, 0.0, 0.0]])
        assert mesh.journal_info.group_depth == 0
        # An empty group leaves no step.
        with mesh.group("empty"):
            pass
        assert mesh.journal_info.undo_steps == 2


def test_new_edits_clear_redo_and_names():
    with pamesh.capsule() as mesh:
        assert mesh.undo_name is None
        assert not mesh.can_undo and not mesh.can_redo
        mesh.set_positions([0], [[0.0, 0.0, -3.0]])
        name = mesh.undo_name
        assert isinstance(name, str)
        mesh.undo()
        assert mesh.can_redo and not mesh.can_undo
        mesh.transform(np.eye(4))
        info = mesh.journal_info
        assert (info.undo_steps, info.redo_steps) == (1, 0)
        with pytest.raises(pamesh.NothingToRedoError):
            mesh.redo()


def test_clear_and_budget():
    with pamesh.capsule(rib_loops=6, spines=16) as mesh:
        for _ in range(5):
            mesh.transform(np.diag([1.01, 1.0, 1.0, 1.0]))
        assert mesh.journal_info.undo_steps == 5
        mesh.clear_journal()
        info = mesh.journal_info
        assert (info.undo_steps, info.redo_steps) == (0, 0)
        with pytest.raises(pamesh.NothingToUndoError):
            mesh.undo()

        assert mesh.journal_budget == 256 * 1024 * 1024
        # A budget of one whole-position step keeps only the newest step.
        one_step = mesh.counts.vertices * 3 * 8
        mesh.journal_budget = one_step * 3 // 2
        assert mesh.journal_budget == one_step * 3 // 2
        for _ in range(4):
            mesh.positions = mesh.positions * 1.5
        info = mesh.journal_info
        assert 1 <= info.undo_steps < 4
        assert info.bytes <= info.budget_bytes
        # Budget 0 disables undo.
        mesh.journal_budget = 0
        mesh.transform(np.eye(4))
        assert mesh.journal_info.undo_steps == 0
        with pytest.raises(pamesh.NothingToUndoError):
            mesh.undo()
