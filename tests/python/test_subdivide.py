"""Polar subdivision (§5): Mesh.subdivide_polar.

One level splits every quad into four quads and every fan triangle into two
triangles (at its pole) and two quads; poles keep their ids and double their
valence; every region gets a new rib loop, so the skeleton keeps its leaves
and cycle rank. Original vertices keep their ids and stay within the
input's bounding box; new vertices follow, one per input edge (in edge
order), then one per input face (in face order). levels=k equals k calls of
levels=1 bit for bit; one call is one journal step; rejected calls name the
problem and change neither mesh nor journal."""

import numpy as np
import pytest

import pamesh
from pam_helpers import assert_same_state, node_degrees, snapshot


def valences(mesh):
    return np.bincount(mesh.edges.reshape(-1), minlength=mesh.counts.vertices)


def skeleton_shape(mesh):
    """(leaves, cycle rank) of the connected skeleton."""
    c = mesh.counts
    return int(np.count_nonzero(node_degrees(mesh) == 1)), c.skeleton_arcs - c.skeleton_nodes + 1


def journal_state(mesh):
    info = mesh.journal_info
    return info.undo_steps, info.redo_steps, info.bytes


def check_one_level(before, after):
    """`after` is `before` subdivided once (before is left as it was)."""
    assert after.validate() is None, after.validate()
    c0, c1 = before.counts, after.counts
    assert c1.faces == 4 * c0.quads + 4 * c0.triangles
    assert c1.quads == 4 * c0.quads + 2 * c0.triangles
    assert c1.triangles == 2 * c0.triangles
    assert c1.vertices == c0.vertices + c0.edges + c0.faces
    assert c1.vertices - c1.edges + c1.faces == c0.vertices - c0.edges + c0.faces

    # Poles: the same ids, twice the valence.
    assert np.array_equal(after.poles, before.poles)
    assert c1.poles == c0.poles
    assert np.array_equal(valences(after)[after.poles], 2 * valences(before)[before.poles])

    # The skeleton: a new rib loop inside every region, same topology.
    assert c1.rib_loops == c0.rib_loops + c0.regions
    assert c1.regions == 2 * c0.regions
    assert c1.polar_regions == c0.polar_regions
    assert c1.skeleton_nodes == c0.skeleton_nodes + c0.regions
    assert c1.skeleton_arcs == 2 * c0.skeleton_arcs
    assert skeleton_shape(after) == skeleton_shape(before)

    # Input edge e = (a, b): vertex V + e is joined to a and b by edges of e's kind.
    V, edges0, kinds0 = c0.vertices, before.edges, before.edge_kinds
    kinds1 = after.edge_kinds
    for e, (a, b) in enumerate(edges0):
        for end in (a, b):
            assert kinds1[after.find_edge(int(end), V + e)] == kinds0[e], f"half of edge {e}"
    # Input face f: vertex V + E + f is joined to the midpoint of each of its edges.
    for f, face in enumerate(before.faces):
        for i in range(len(face)):
            e = before.find_edge(face[i], face[(i + 1) % len(face)])
            after.find_edge(V + c0.edges + f, V + e)  # raises OutOfRangeError if not adjacent

    # Original vertices move, but stay within the input's bounding box.
    p0, p1 = before.positions, after.positions[:V]
    lo, hi = p0.min(axis=0), p0.max(axis=0)
    slack = 1e-12 * np.linalg.norm(hi - lo)
    assert np.all(p1 >= lo - slack) and np.all(p1 <= hi + slack)
    assert np.any(p1 != p0)
    assert np.all(np.any(p1[before.poles] != p0[before.poles], axis=1)), "poles are smoothed too"


@pytest.mark.parametrize("rib_loops,spines", [(4, 8), (1, 3), (2, 5)])
def test_capsule_once(rib_loops, spines):
    with pamesh.capsule(rib_loops, spines) as before, before.clone() as after:
        after.subdivide_polar()
        check_one_level(before, after)
        assert after.journal_info.undo_steps == 1


def test_capsule_4x8_in_closed_form():
    with pamesh.capsule(4, 8) as mesh:
        assert mesh.subdivide_polar(1) is None
        c = mesh.counts
        # 16 triangles and 24 quads -> 32 triangles and 96 + 32 quads.
        assert (c.faces, c.triangles, c.quads) == (160, 32, 128)
        assert (c.poles, c.rib_loops, c.regions, c.skeleton_nodes, c.skeleton_arcs) == (2, 9, 10, 11, 10)
        assert valences(mesh)[mesh.poles].tolist() == [16, 16]


@pytest.mark.parametrize("make,euler", [
    (lambda: pamesh.junction(), 2),
    (lambda: pamesh.junction(arc_vertices=1, loops_per_branch=1), 2),
    (lambda: pamesh.torus(8, 6), 0),
    (lambda: pamesh.torus(5, 7, ribs_around_tube=False), 0),
    (lambda: pamesh.octahedron(), 2),
])
def test_other_fixtures_once(make, euler):
    with make() as before, before.clone() as after:
        after.subdivide_polar()
        check_one_level(before, after)
        c = after.counts
        assert c.vertices - c.edges + c.faces == euler


def test_junction_keeps_its_junction_and_leaves():
    with pamesh.junction() as mesh:
        mesh.subdivide_polar(2)
        assert mesh.validate() is None
        kinds = mesh.skeleton_node_kinds
        assert np.count_nonzero(kinds == pamesh.NodeKind.JUNCTION) == 1
        assert np.count_nonzero(kinds == pamesh.NodeKind.POLE) == 3
        assert skeleton_shape(mesh) == (3, 0)


def test_torus_stays_genus_one():
    with pamesh.torus(8, 6) as mesh:
        mesh.subdivide_polar(2)
        assert mesh.validate() is None
        c = mesh.counts
        assert (c.poles, c.triangles, c.faces) == (0, 0, 16 * 48)
        assert c.vertices - c.edges + c.faces == 0
        assert len(mesh.poles) == 0
        assert skeleton_shape(mesh) == (0, 1)


@pytest.mark.parametrize("make", [lambda: pamesh.capsule(4, 8), lambda: pamesh.junction()])
def test_two_levels_equal_two_calls(make):
    with make() as twice:
        with twice.clone() as at_once:
            faces0 = twice.counts.faces
            twice.subdivide_polar(1)
            twice.subdivide_polar(1)
            at_once.subdivide_polar(levels=2)
            assert twice.counts == at_once.counts
            assert_same_state(snapshot(at_once), snapshot(twice), "levels=2 vs two calls")
            assert at_once.counts.faces == 16 * faces0
            assert twice.journal_info.undo_steps == 2
            assert at_once.journal_info.undo_steps == 1


def test_six_levels_are_allowed():
    with pamesh.capsule(1, 3) as mesh:
        mesh.subdivide_polar(6)
        c = mesh.counts
        assert (c.faces, c.triangles, c.poles, c.rib_loops) == (6 * 4096, 6 * 64, 2, 127)
        assert valences(mesh)[mesh.poles].tolist() == [192, 192]
        assert mesh.validate() is None


def test_undo_and_redo_are_exact():
    with pamesh.capsule(4, 8) as mesh:
        mesh.set_positions([3], [[1.25, 0.5, -0.75]])
        s0, c0 = snapshot(mesh), mesh.counts
        mesh.subdivide_polar()
        s1, c1 = snapshot(mesh), mesh.counts
        assert mesh.journal_info.undo_steps == 2
        mesh.undo()
        assert_same_state(snapshot(mesh), s0, "undo")
        assert mesh.counts == c0
        assert (mesh.journal_info.undo_steps, mesh.journal_info.redo_steps) == (1, 1)
        mesh.redo()
        assert_same_state(snapshot(mesh), s1, "redo")
        assert mesh.counts == c1
        assert not mesh.can_redo
        # Round again, through the earlier step.
        mesh.undo()
        mesh.undo()
        assert not mesh.can_undo
        mesh.redo()
        mesh.redo()
        assert_same_state(snapshot(mesh), s1, "second redo")
        # Inside a group it folds with the other edits.
        with mesh.group("smooth"):
            mesh.set_positions([3], [[1.0, 0.0, 0.0]])
            mesh.subdivide_polar()
        assert mesh.undo_name == "smooth"
        mesh.undo()
        assert_same_state(snapshot(mesh), s1, "undo of a group")


def test_null_mesh_through_capi():
    assert pamesh.capi.pam_mesh_subdivide_polar(None, 1) == pamesh.Status.INVALID_ARGUMENT
    message = pamesh.capi.pam_last_error_message()
    assert "pam_mesh_subdivide_polar" in message and "mesh is NULL" in message


@pytest.mark.parametrize("levels", [0, 7, 100, 2**32 - 1])
def test_bad_levels_change_nothing(levels):
    with pamesh.capsule(4, 8) as mesh:
        before, journal = snapshot(mesh), journal_state(mesh)
        with pytest.raises(pamesh.InvalidArgumentError) as info:
            mesh.subdivide_polar(levels)
        assert info.value.status == pamesh.Status.INVALID_ARGUMENT
        assert "levels must be between 1 and 6" in info.value.message
        assert_same_state(snapshot(mesh), before, f"levels={levels}")
        assert journal_state(mesh) == journal


def test_levels_outside_the_c_range_and_wrong_types():
    with pamesh.capsule(2, 4) as mesh:
        before = snapshot(mesh)
        for levels in (-1, 2**32, 2**70):
            with pytest.raises(pamesh.InvalidArgumentError, match="levels must be between 1 and 6"):
                mesh.subdivide_polar(levels)
        # (None is the library's default level count: see test_defaults.py.)
        for levels in (1.0, "1"):
            with pytest.raises(TypeError):
                mesh.subdivide_polar(levels)
        assert_same_state(snapshot(mesh), before, "rejected levels")
        assert mesh.journal_info.undo_steps == 0
    mesh.close()
    with pytest.raises(ValueError, match="closed"):
        mesh.subdivide_polar()


def test_open_pam_is_refused_and_unchanged():
    with pamesh.capsule(4, 8) as mesh:
        mesh.incise([9, 10, 11])
        assert mesh.validate().rule == pamesh.Rule.OPEN_BOUNDARY
        before, counts, journal = snapshot(mesh), mesh.counts, journal_state(mesh)
        for levels in (1, 3):
            with pytest.raises(pamesh.NotPamError) as info:
                mesh.subdivide_polar(levels)
            assert info.value.status == pamesh.Status.NOT_PAM
            assert "needs a closed, valid PAM" in info.value.message
        assert_same_state(snapshot(mesh), before, "open PAM")
        assert mesh.counts == counts
        assert journal_state(mesh) == journal == (1, 0, journal[2])
        # Undoing the incision gives back a closed PAM, which subdivides.
        mesh.undo()
        mesh.subdivide_polar()
        assert mesh.validate() is None
