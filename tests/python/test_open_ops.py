"""Opening and closing PAMs (§3.1, Figure 5c): pamesh.branch, Mesh.incise,
Mesh.boundary_loops, Mesh.cap_boundary, Mesh.attach_feature,
Mesh.remove_feature and Mesh.validate(allow_rib_boundaries=True).

Open results fail default validation with Rule.OPEN_BOUNDARY and pass the
open mode; closed results validate. Every operation is one journal step,
undone and redone bit for bit; rejected calls change nothing.

Capsule ids: vertex 0 is the south pole, vertex j of rib loop i (from the
south) is 1 + i*spines + j, the north pole 1 + rib_loops*spines; the
half-edge (1+i*S+j) -> (1+i*S+j+1) lies on the quad north of loop i."""

import numpy as np
import pytest

import pamesh
from pam_helpers import assert_same_state, node_degrees, snapshot


def loop_vertex(spines, loop, j):
    return 1 + loop * spines + j % spines


def assert_open(mesh):
    problem = mesh.validate()
    assert problem is not None and problem.rule == pamesh.Rule.OPEN_BOUNDARY, problem
    assert mesh.validate(allow_rib_boundaries=True) is None


def assert_closed(mesh):
    assert mesh.validate() is None, mesh.validate()
    assert mesh.boundary_loops == []


def junctions(mesh):
    return int(np.count_nonzero(mesh.skeleton_node_kinds == pamesh.NodeKind.JUNCTION))


def journal_state(mesh):
    info = mesh.journal_info
    return info.undo_steps, info.redo_steps, info.bytes


def assert_undo_redo(mesh, states):
    """states[0] .. states[-1] are the snapshots before and after each step."""
    for i in range(len(states) - 1, 0, -1):
        mesh.undo()
        assert_same_state(snapshot(mesh), states[i - 1], f"undo to {i - 1}")
    for i in range(1, len(states)):
        mesh.redo()
        assert_same_state(snapshot(mesh), states[i], f"redo to {i}")


# --- the branch fixture ----------------------------------------------------------------


@pytest.mark.parametrize("rib_loops,spines", [(1, 3), (3, 6), (2, 8)])
def test_branch_is_an_open_pam(rib_loops, spines):
    with pamesh.branch(rib_loops, spines) as b:
        assert_open(b)
        c = b.counts
        assert (c.vertices, c.faces, c.poles, c.rib_loops) == (
            rib_loops * spines + 1, rib_loops * spines, 1, rib_loops)
        loops = b.boundary_loops
        assert len(loops) == 1 and loops[0].dtype == np.int64
        assert sorted(loops[0].tolist()) == list(range(spines))
        p = b.positions
        assert np.allclose(p[:spines, 2], 0.0)
        assert np.allclose(np.hypot(p[:spines, 0], p[:spines, 1]), 0.5)
        assert p[-1, 2] == pytest.approx(2.0)
    with pamesh.Mesh.branch(2, 4, radius=1.5, length=3.0) as b:
        assert np.allclose(np.hypot(*b.positions[:4, :2].T), 1.5)
        assert b.positions[-1, 2] == pytest.approx(3.0)


def test_branch_bad_parameters():
    for args in [(0, 6), (3, 2), (3, 6, 0.0), (3, 6, 0.5, -1.0), (3, 6, float("nan"))]:
        with pytest.raises(pamesh.InvalidArgumentError):
            pamesh.branch(*args)
    with pytest.raises(ValueError):
        pamesh.branch(-1, 6)
    with pytest.raises(TypeError):
        pamesh.branch(3, 6, "wide")
    with pytest.raises(TypeError):
        pamesh.branch()  # rib_loops and spines are required


def test_validate_keeps_check_positions_positional():
    with pamesh.capsule() as m:
        assert m.validate(True) is None
        assert m.validate(False, allow_rib_boundaries=True) is None


# --- incise + cap -------------------------------------------------------------------------


@pytest.mark.parametrize("n", [2, 3, 4])
def test_incise_a_path_and_cap_it(n):
    with pamesh.capsule(rib_loops=3, spines=8) as m:
        before = m.counts
        states = [snapshot(m)]
        path = [loop_vertex(8, 1, j) for j in range(n + 1)]
        new = m.incise(path)
        assert new.dtype == np.int64
        assert new.tolist() == list(range(before.vertices, before.vertices + n - 1))
        assert_open(m)
        opened = m.counts
        assert opened.vertices == before.vertices + n - 1 and opened.faces == before.faces
        loops = m.boundary_loops
        assert len(loops) == 1 and len(loops[0]) == 2 * n
        assert sorted(loops[0].tolist()) == sorted(path + new.tolist())
        # The copies sit exactly on interior path vertices.
        p = m.positions
        for v in new:
            assert any(np.array_equal(p[v], p[w]) for w in path[1:-1])
        states.append(snapshot(m))
        loop = loops[0]
        with pytest.raises(pamesh.InvalidArgumentError):
            m.cap_boundary(int(loop[1]), int(loop[0]))  # against the loop's direction
        assert_same_state(snapshot(m), states[-1])
        pole = m.cap_boundary(int(loop[0]), int(loop[1]))
        assert pole == opened.vertices
        assert_closed(m)
        c = m.counts
        assert c.faces == before.faces + 2 * n and c.triangles == before.triangles + 2 * n
        assert c.poles == before.poles + 1 and pole in m.poles.tolist()
        assert junctions(m) == 1
        assert np.allclose(m.positions[pole], p[loop].mean(axis=0), atol=1e-12)
        edges = m.edges
        at_pole = np.any(edges == pole, axis=1)
        assert at_pole.sum() == 2 * n
        assert np.all(m.edge_kinds[at_pole] == pamesh.EdgeKind.SPINE)
        assert m.journal_info.undo_steps == 2
        states.append(snapshot(m))
        assert_undo_redo(m, states)


def test_cap_at_a_given_position():
    with pamesh.capsule(rib_loops=3, spines=6) as m:
        m.incise([loop_vertex(6, 1, j) for j in range(3)])
        a, b = m.boundary_loops[0][:2]
        pole = m.cap_boundary(a, b, position=(0.125, -3.5, 1e-3))
        assert m.positions[pole].tolist() == [0.125, -3.5, 1e-3]
        assert m.validate() is None


def test_cutting_a_whole_loop_gives_two_capsules():
    with pamesh.capsule(rib_loops=4, spines=6) as m:
        states = [snapshot(m)]
        ring = [loop_vertex(6, 1, j) for j in range(6)]
        new = m.incise(ring + ring[:1])
        assert len(new) == 6
        assert_open(m)
        states.append(snapshot(m))
        loops = m.boundary_loops
        assert [len(loop) for loop in loops] == [6, 6]
        originals = [set(loop.tolist()) == set(ring) for loop in loops]
        assert sorted(originals) == [False, True]
        for loop in loops:
            m.cap_boundary(loop[0], loop[1])
            states.append(snapshot(m))
        assert_closed(m)
        c = m.counts
        assert (c.poles, c.rib_loops, c.skeleton_nodes - c.skeleton_arcs) == (4, 5, 2)
        assert_undo_redo(m, states)


def test_boundary_loops_of_a_closed_mesh_are_empty():
    with pamesh.torus() as t:
        assert t.boundary_loops == []


def test_incise_and_cap_errors_change_nothing():
    with pamesh.capsule(rib_loops=3, spines=8) as m:
        a, b, c = (loop_vertex(8, 1, j) for j in range(3))
        state, journal = snapshot(m), journal_state(m)
        bad_paths = [
            ([a], pamesh.InvalidArgumentError),
            ([], pamesh.InvalidArgumentError),
            ([0, loop_vertex(8, 0, 0)], pamesh.InvalidArgumentError),  # a spine
            ([a, b, loop_vertex(8, 2, 1)], pamesh.InvalidArgumentError),  # then a spine
            ([a, loop_vertex(8, 2, 4)], pamesh.InvalidArgumentError),  # not adjacent
            ([a, b, c, b], pamesh.InvalidArgumentError),  # repeated
            ([a, b, a], pamesh.InvalidArgumentError),  # a closed path of two edges
            ([a, m.counts.vertices], pamesh.OutOfRangeError),
            ([a, -1], pamesh.OutOfRangeError),
        ]
        for path, error in bad_paths:
            with pytest.raises(error) as info:
                m.incise(path)
            assert info.value.message
            assert_same_state(snapshot(m), state, f"path {path}")
            assert journal_state(m) == journal
        with pytest.raises(TypeError):
            m.incise([1.0, 2.0])
        # Capping a closed mesh: no boundary edge.
        with pytest.raises(pamesh.InvalidArgumentError):
            m.cap_boundary(a, b)
        with pytest.raises(pamesh.OutOfRangeError):
            m.cap_boundary(a, 10**6)
        with pytest.raises(pamesh.OutOfRangeError):
            m.cap_boundary(-1, a)
        assert_same_state(snapshot(m), state)
        assert journal_state(m) == journal
        # A one-edge incision opens a two-edge loop: too short to cap.
        assert m.incise([a, b]).size == 0
        opened, journal = snapshot(m), journal_state(m)
        loop = m.boundary_loops[0]
        assert len(loop) == 2
        for x, y in [(loop[0], loop[1]), (loop[1], loop[0])]:
            with pytest.raises(pamesh.InvalidArgumentError):
                m.cap_boundary(x, y)
        with pytest.raises(pamesh.InvalidArgumentError):
            m.incise([a, b])  # already on the boundary
        assert_same_state(snapshot(m), opened)
        assert journal_state(m) == journal
        m.undo()
        assert_same_state(snapshot(m), state)
        # Bad positions on a cappable loop.
        m.incise([a, b, c])
        opened, journal = snapshot(m), journal_state(m)
        x, y = m.boundary_loops[0][:2]
        with pytest.raises(pamesh.NonFiniteError):
            m.cap_boundary(x, y, position=[0.0, float("nan"), 0.0])
        with pytest.raises(pamesh.NonFiniteError):
            m.cap_boundary(x, y, position=np.array([np.inf, 0, 0]))
        with pytest.raises(ValueError):
            m.cap_boundary(x, y, position=[0.0, 0.0])
        with pytest.raises(TypeError):
            m.cap_boundary(x, y, position=["a", "b", "c"])
        with pytest.raises(pamesh.InvalidArgumentError):
            m.cap_boundary(loop_vertex(8, 1, 5), loop_vertex(8, 1, 6))  # an interior rib
        assert_same_state(snapshot(m), opened)
        assert journal_state(m) == journal


# --- attach --------------------------------------------------------------------------------


@pytest.mark.parametrize("spines", [4, 5, 3, 7, 8])
def test_incise_and_attach_a_branch(spines):
    with pamesh.capsule(rib_loops=4, spines=8) as m, pamesh.branch(3, spines) as b:
        before = m.counts
        feature = snapshot(b)
        states = [snapshot(m)]
        m.incise([loop_vertex(8, 1, j) for j in range(3)])  # a loop of four edges
        states.append(snapshot(m))
        a, c = m.boundary_loops[0][:2]
        m.attach_feature(a, c, b, rotation=1)
        assert_closed(m)
        assert m.counts.poles == before.poles + 1
        assert junctions(m) == 1
        degrees = node_degrees(m)
        kinds = m.skeleton_node_kinds
        assert degrees[kinds == pamesh.NodeKind.JUNCTION].tolist() == [3]
        # A copy of the feature was refined or contracted to four loop edges:
        # three loops of four and a pole, the base merged with the target's
        # loop, whose vertices keep their ids and positions.
        opened = states[1]
        assert m.counts.vertices == opened["positions"].shape[0] + 2 * 4 + 1
        assert m.counts.faces == opened["face_sizes"].shape[0] + 3 * 4
        old = opened["positions"].shape[0]
        assert np.array_equal(m.positions[:old].view(np.uint64), opened["positions"].view(np.uint64))
        # The feature is untouched; when it was only refined (not contracted),
        # its off-boundary vertices keep their positions in the result.
        assert_same_state(snapshot(b), feature)
        assert b.journal_info.undo_steps == 0
        if spines <= 4:
            rim = set(b.boundary_loops[0].tolist())
            added = m.positions[old:]
            for v, p in enumerate(b.positions):
                if v not in rim:
                    assert np.any(np.all(added == p, axis=1)), f"feature vertex {v} moved"
        assert m.journal_info.undo_steps == 2
        states.append(snapshot(m))
        assert_undo_redo(m, states)


def test_cut_and_attach_both_sides():
    with pamesh.capsule(rib_loops=4, spines=6) as m:
        states = [snapshot(m)]
        ring = [loop_vertex(6, 3, j) for j in range(6)]
        m.incise(ring + ring[:1])
        states.append(snapshot(m))
        for rib_loops in (4, 2):
            loop = m.boundary_loops[0]
            with pamesh.branch(rib_loops, 6) as b:
                m.attach_feature(loop[0], loop[1], b)
            states.append(snapshot(m))
        assert_closed(m)
        c = m.counts
        assert c.poles == 4 and c.skeleton_nodes - c.skeleton_arcs == 2
        assert_undo_redo(m, states)


def test_attach_errors_change_nothing():
    with pamesh.capsule(rib_loops=4, spines=8) as m, pamesh.branch(2, 4) as b, \
            pamesh.capsule(rib_loops=2, spines=4) as closed, pamesh.capsule(rib_loops=3, spines=4) as tube:
        path = [loop_vertex(8, 1, j) for j in range(3)]
        with pytest.raises(pamesh.InvalidArgumentError):
            m.attach_feature(path[0], path[1], b)  # a closed target
        m.incise(path)
        tube.incise([loop_vertex(4, 0, j) for j in (0, 1, 2, 3, 0)])  # two boundary loops
        state, journal, feature = snapshot(m), journal_state(m), snapshot(b)
        a, c = (int(v) for v in m.boundary_loops[0][:2])
        cases = [
            ((c, a, b), pamesh.InvalidArgumentError),  # the wrong direction
            ((loop_vertex(8, 2, 4), loop_vertex(8, 2, 5), b), pamesh.InvalidArgumentError),
            ((a, c, closed), pamesh.InvalidArgumentError),
            ((a, c, tube), pamesh.InvalidArgumentError),
            ((a, c, m), pamesh.InvalidArgumentError),  # itself
            ((a, 10**6, b), pamesh.OutOfRangeError),
            ((-3, c, b), pamesh.OutOfRangeError),
        ]
        for args, error in cases:
            with pytest.raises(error) as info:
                m.attach_feature(*args)
            assert info.value.message
            assert_same_state(snapshot(m), state, f"attach_feature{args[:2]}")
            assert journal_state(m) == journal
        with pytest.raises(TypeError):
            m.attach_feature(a, c, "branch")
        with pytest.raises(ValueError):
            m.attach_feature(a, c, b, rotation=2**40)
        closed_branch = pamesh.branch(2, 4)
        closed_branch.close()
        with pytest.raises(ValueError):
            m.attach_feature(a, c, closed_branch)
        assert_same_state(snapshot(b), feature)
        m.attach_feature(a, c, b, rotation=-5)
        assert m.validate() is None


def test_rotations_n_apart_are_the_same():
    results = {}
    with pamesh.branch(2, 5) as b:
        for rotation in range(-5, 10):
            with pamesh.capsule(rib_loops=3, spines=5) as m:
                ring = [loop_vertex(5, 2, j) for j in range(5)]
                m.incise(ring + ring[:1])
                loop = next(l for l in m.boundary_loops if set(l.tolist()) == set(ring))
                m.attach_feature(loop[0], loop[1], b, rotation=rotation)
                assert_open(m)  # the cut-off north fan stays open
                s = snapshot(m)
                key = rotation % 5
                if key in results:
                    assert_same_state(s, results[key], f"rotation {rotation}")
                else:
                    results[key] = s
    faces = {k: v["face_indices"].tolist() for k, v in results.items()}
    assert len({tuple(f) for f in faces.values()}) == 5


# --- remove_feature -------------------------------------------------------------------------


@pytest.mark.parametrize("north", [True, False])
def test_remove_feature_of_a_capsule(north):
    with pamesh.capsule(rib_loops=5, spines=6) as m:
        state = snapshot(m)
        a, b = loop_vertex(6, 3, 0), loop_vertex(6, 3, 1)
        centroid = m.positions[[loop_vertex(6, 3, j) for j in range(6)]].mean(axis=0)
        pole = m.remove_feature(a, b) if north else m.remove_feature(b, a)
        assert_closed(m)
        c = m.counts
        assert c.poles == 2 and pole in m.poles.tolist()
        assert (c.skeleton_nodes, c.rib_loops, c.faces) == ((6, 4, 30) if north else (4, 2, 18))
        assert np.allclose(m.positions[pole], centroid, atol=1e-12)
        if north:  # the south side keeps its ids and positions
            kept = loop_vertex(6, 3, 5) + 1
            assert np.array_equal(m.positions[:kept], state["positions"][:kept])
        assert_undo_redo(m, [state, snapshot(m)])


def test_remove_a_junction_branch():
    with pamesh.junction(loops_per_branch=3) as m:
        state = snapshot(m)
        vertex_nodes, kinds = m.vertex_nodes, m.skeleton_node_kinds
        removed = refused = 0
        for (a, b), kind in zip(m.edges.tolist(), m.edge_kinds.tolist()):
            if kind != pamesh.EdgeKind.RIB:
                continue
            if kinds[vertex_nodes[a]] == pamesh.NodeKind.JUNCTION:
                # At the junction the hole is stitched: two branches join.
                m.remove_feature(a, b)
                assert m.validate() is None
                c = m.counts
                assert c.poles == 2 and junctions(m) == 0
                assert c.skeleton_nodes == c.skeleton_arcs + 1
                m.undo()
                assert_same_state(snapshot(m), state)
                refused += 1
                continue
            if removed >= 6:
                continue
            m.remove_feature(a, b)
            assert m.validate() is None
            c = m.counts
            assert c.skeleton_nodes == c.skeleton_arcs + 1
            assert c.poles in (2, 3) and junctions(m) == (1 if c.poles == 3 else 0)
            m.undo()
            assert_same_state(snapshot(m), state)
            removed += 1
        assert removed == 6 and refused > 0


def test_remove_feature_errors_change_nothing():
    with pamesh.torus() as t:
        state, journal = snapshot(t), journal_state(t)
        rib = int(np.flatnonzero(t.edge_kinds == pamesh.EdgeKind.RIB)[0])
        a, b = t.edges[rib]
        with pytest.raises(pamesh.NotPamError) as info:
            t.remove_feature(a, b)
        assert "separate" in info.value.message
        assert_same_state(snapshot(t), state)
        assert journal_state(t) == journal
    with pamesh.capsule(rib_loops=4, spines=6) as m:
        state, journal = snapshot(m), journal_state(m)
        a, b = loop_vertex(6, 1, 0), loop_vertex(6, 1, 1)
        for args, error in [
            ((0, loop_vertex(6, 0, 0)), pamesh.InvalidArgumentError),  # a spine
            ((a, loop_vertex(6, 1, 3)), pamesh.InvalidArgumentError),  # not adjacent
            ((a, 10**6), pamesh.OutOfRangeError),
            ((-1, b), pamesh.OutOfRangeError),
        ]:
            with pytest.raises(error):
                m.remove_feature(*args)
            assert_same_state(snapshot(m), state)
            assert journal_state(m) == journal
        m.incise([a, b, loop_vertex(6, 1, 2)])
        opened, journal = snapshot(m), journal_state(m)
        x, y = m.boundary_loops[0][:2]
        with pytest.raises(pamesh.InvalidArgumentError):
            m.remove_feature(x, y)  # a boundary rib
        assert_same_state(snapshot(m), opened)
        assert journal_state(m) == journal


# --- a seeded random sequence ------------------------------------------------------------------


def straight_rib_paths(mesh):
    """(a, b, c) for rib edges a-b, b-c along one rib loop, with b of valence 4."""
    table = {}
    for (a, b), kind in zip(mesh.edges.tolist(), mesh.edge_kinds.tolist()):
        if kind == pamesh.EdgeKind.RIB:
            table.setdefault(a, []).append(b)
            table.setdefault(b, []).append(a)
    return table


def simple_loop_through(ribs, a, b):
    """The rib loop a, b, ... when every vertex on it has exactly two ribs."""
    loop, prev, v = [a], a, b
    while v != a:
        if len(ribs[v]) != 2 or len(loop) > len(ribs):
            return None
        loop.append(v)
        prev, v = v, next(w for w in ribs[v] if w != prev)
    return loop if len(loop) >= 3 and len(ribs[a]) == 2 else None


def test_seeded_random_incise_cap_cut_attach_undo_redo_exactly(rng):
    with pamesh.capsule(rib_loops=6, spines=8) as m:
        states = [snapshot(m)]
        done = {"incise+cap": 0, "cut+attach": 0}
        refused = 0
        for step in range(60):
            ribs = straight_rib_paths(m)
            a = int(rng.choice(list(ribs)))
            b = int(rng.choice(ribs[a]))
            before, journal = states[-1], journal_state(m)
            if rng.random() < 0.5:
                others = [c for c in ribs[b] if c != a]
                path = [a, b, int(rng.choice(others))]
                try:
                    m.incise(path)
                except pamesh.InvalidArgumentError:
                    assert_same_state(snapshot(m), before, f"step {step}")
                    assert journal_state(m) == journal
                    refused += 1
                    continue
                assert m.validate(allow_rib_boundaries=True) is None, f"step {step}"
                states.append(snapshot(m))
                (loop,) = m.boundary_loops
                assert len(loop) == 4
                m.cap_boundary(loop[0], loop[1])
                done["incise+cap"] += 1
            else:
                ring = simple_loop_through(ribs, a, b)
                if ring is None:
                    continue
                m.incise(ring + ring[:1])
                assert m.validate(allow_rib_boundaries=True) is None, f"step {step}"
                states.append(snapshot(m))
                for side in range(2):
                    loops = m.boundary_loops
                    assert len(loops) == 2 - side
                    with pamesh.branch(int(rng.integers(1, 4)), int(rng.integers(3, 11))) as f:
                        m.attach_feature(loops[0][0], loops[0][1], f, rotation=int(rng.integers(-8, 8)))
                    if side == 0:
                        states.append(snapshot(m))
                done["cut+attach"] += 1
            assert m.validate() is None, f"step {step}: {m.validate()}"
            states.append(snapshot(m))
        assert all(done.values()), done
        assert m.journal_info.undo_steps == len(states) - 1
        assert_undo_redo(m, states)
        with pytest.raises(pamesh.NothingToRedoError):
            m.redo()
