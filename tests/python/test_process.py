"""Simplification and refitting (§5): Mesh.simplify and Mesh.refit.

On the converted built-in creature, simplifying to half the faces keeps a
valid PAM with as many skeleton leaves (polar regions are never contracted)
and one undo restores the input exactly; max_removals bounds the number of
contractions. Refitting to the creature's own triangles changes positions
only, keeps the poles where they were, and undoes bit for bit. Rejected
calls name the problem and change neither mesh nor journal."""

import numpy as np
import pytest

import pamesh
from pam_helpers import assert_same_state, node_degrees, snapshot


def leaves(mesh):
    return int(np.count_nonzero(node_degrees(mesh) == 1))


def journal_state(mesh):
    info = mesh.journal_info
    return info.undo_steps, info.redo_steps, info.bytes


def test_simplify_to_half_and_undo(pam):
    assert pam.validate() is None
    before, c0, leaves0 = snapshot(pam), pam.counts, leaves(pam)
    undo_steps = pam.journal_info.undo_steps
    removed = pam.simplify(target_faces=c0.faces // 2)
    c1 = pam.counts
    assert removed > 0
    assert c1.faces <= c0.faces // 2
    assert pam.validate() is None, pam.validate()
    assert leaves(pam) == leaves0
    assert c1.poles == c0.poles
    assert pam.journal_info.undo_steps == undo_steps + 1

    pam.undo()
    assert pam.counts == c0
    assert_same_state(snapshot(pam), before, "undo of simplify")


def test_simplify_max_removals(pam):
    faces = pam.counts.faces
    assert pam.simplify(max_removals=3) == 3
    assert pam.counts.faces < faces
    assert pam.validate() is None


def test_simplify_only_coregions_keeps_rib_loops(pam):
    # A co-region contraction merges spines, never rib loops.
    loops = pam.counts.rib_loops
    assert pam.simplify(max_removals=2, regions=False) == 2
    assert pam.counts.rib_loops == loops
    assert pam.validate() is None


def test_refit_moves_positions_only(creature, pam):
    before = snapshot(pam)
    c0 = pam.counts
    poles = pam.poles
    pam.refit(*creature, iterations=5, step=0.5)
    after = snapshot(pam)
    assert pam.counts == c0
    for key in ("face_sizes", "face_indices", "edges", "edge_kinds", "poles", "face_regions"):
        assert np.array_equal(after[key], before[key]), key
    moved = np.any(after["positions"] != before["positions"], axis=1)
    assert np.count_nonzero(moved) > 0
    assert not np.any(moved[poles]), "keep_poles moved a pole"
    assert pam.validate() is None

    pam.undo()
    assert_same_state(snapshot(pam), before, "undo of refit")
    pam.redo()
    assert_same_state(snapshot(pam), after, "redo of refit")


def assert_rejected(mesh, error, call):
    before, journal = snapshot(mesh), journal_state(mesh)
    with pytest.raises(error) as caught:
        call()
    assert_same_state(snapshot(mesh), before, f"rejected {error.__name__}")
    assert journal_state(mesh) == journal
    return caught.value


def test_refit_errors_change_nothing(creature, pam):
    positions, triangles = creature
    e = assert_rejected(pam, pamesh.InvalidArgumentError, lambda: pam.refit(positions, triangles, step=0))
    assert "step" in str(e)
    e = assert_rejected(pam, pamesh.InvalidArgumentError, lambda: pam.refit(positions, triangles, fit_rounds=10001))
    assert "fit_rounds" in str(e)
    e = assert_rejected(pam, pamesh.InvalidMeshError, lambda: pam.refit(positions, triangles[:-1]))
    assert "open" in str(e)
    # Shapes are refused in Python, before the library is called.
    e = assert_rejected(pam, ValueError, lambda: pam.refit(positions[:, :2], triangles))
    assert not isinstance(e, pamesh.Error) and "positions" in str(e) and "(n, 3)" in str(e)
    e = assert_rejected(pam, ValueError, lambda: pam.refit(positions, triangles.reshape(-1)))
    assert not isinstance(e, pamesh.Error) and "triangles" in str(e) and "(m, 3)" in str(e)
    assert_rejected(pam, TypeError, lambda: pam.refit(positions, triangles.astype(np.float64)))
    bad = triangles.copy()
    bad[0, 0] = len(positions)
    assert_rejected(pam, pamesh.InvalidArgumentError, lambda: pam.refit(positions, bad))


def test_simplify_bad_arguments_change_nothing(pam):
    assert_rejected(pam, ValueError, lambda: pam.simplify(target_faces=-1))
    assert_rejected(pam, ValueError, lambda: pam.simplify(max_removals=2**32))
