"""Skeleton queries and piece operations (§3.1): Mesh.adjacent_loops,
Mesh.branch_on_side, Mesh.spine_chain, Mesh.nearest_loop,
Mesh.stitch_boundaries and Mesh.split_component.

Queries are checked against the other getters (arcs, node kinds, vertex
nodes, edge kinds) and, on the capsule, against ids known in closed form.
Stitching a closed incision back with the matching rotation restores the
start bit for bit; splitting it gives two open pieces that cap into closed
PAMs. Rejected calls change neither mesh nor journal.

Capsule ids: vertex 0 is the south pole, vertex j of rib loop i is
1 + i*spines + j, the north pole 1 + rib_loops*spines; rib loop i is
skeleton node i, the poles follow. The half-edge (1+i*S+j) -> (1+i*S+j+1)
lies on the face north of loop i."""

import numpy as np
import pytest

import pamesh
from pam_helpers import assert_same_state, snapshot


def loop_vertex(spines, loop, j):
    return 1 + loop * spines + j % spines


def journal_state(mesh):
    info = mesh.journal_info
    return info.undo_steps, info.redo_steps, info.bytes


def assert_rejected(mesh, error, call):
    """call() raises `error` and changes neither the mesh nor its journal."""
    before, journal = snapshot(mesh), journal_state(mesh)
    with pytest.raises(error) as info:
        call()
    assert info.value.message
    assert_same_state(snapshot(mesh), before, "after a rejected call")
    assert journal_state(mesh) == journal
    return info.value


def cut_whole_loop(mesh, spines, loop):
    path = [loop_vertex(spines, loop, j) for j in range(spines)]
    return mesh.incise(path + path[:1])


def is_spine(mesh, a, b):
    return mesh.edge_kind(mesh.find_edge(a, b)) == pamesh.EdgeKind.SPINE


# --- adjacent loops ---------------------------------------------------------------


def adjacent_by_arcs(mesh, loop):
    kinds = mesh.skeleton_node_kinds
    out = set()
    for u, v in mesh.skeleton_arcs.tolist():
        other = v if u == loop else u if v == loop else None
        if other is not None and kinds[other] != pamesh.NodeKind.POLE:
            out.add(other)
    return sorted(out)


def test_capsule_loops_form_a_path():
    with pamesh.capsule(4, 6) as m:
        ends = 0
        for loop in range(4):
            adj = m.adjacent_loops(loop)
            assert adj.dtype == np.int64
            expected = [k for k in (loop - 1, loop + 1) if 0 <= k < 4]
            assert adj.tolist() == expected
            ends += len(adj) == 1
        assert ends == 2


@pytest.mark.parametrize("make", [
    lambda: pamesh.junction(),
    lambda: pamesh.torus(5, 8),
    lambda: pamesh.capsule(1, 5),
])
def test_adjacent_loops_match_the_arcs(make):
    with make() as m:
        for loop in range(m.counts.rib_loops):
            assert m.adjacent_loops(loop).tolist() == adjacent_by_arcs(m, loop)


def test_adjacent_loops_errors():
    with pamesh.capsule(4, 6) as m:
        for bad in (4, 5, 2**32 - 1, -1, 2**40):
            assert_rejected(m, pamesh.OutOfRangeError, lambda: m.adjacent_loops(bad))
        with pytest.raises(TypeError):
            m.adjacent_loops(1.0)


# --- branches ------------------------------------------------------------------------


@pytest.mark.parametrize("loop", range(4))
def test_branch_sides_of_a_capsule_loop(loop):
    R, S = 4, 6
    with pamesh.capsule(R, S) as m:
        a, b = loop_vertex(S, loop, 2), loop_vertex(S, loop, 3)
        north, south = m.branch_on_side(a, b), m.branch_on_side(b, a)
        assert isinstance(north, pamesh.Branch)
        for part in (*north, *south):
            assert part.dtype == np.int64
            assert np.all(np.diff(part.astype(np.int64)) > 0)
        assert south.nodes.tolist() == list(range(loop)) + [R]
        assert north.nodes.tolist() == list(range(loop + 1, R)) + [R + 1]
        assert len(south.faces) == (loop + 1) * S
        assert len(north.faces) == (R - loop) * S
        assert len(south.faces) + len(north.faces) == m.counts.faces
        assert not set(south.faces.tolist()) & set(north.faces.tolist())
        nodes = m.vertex_nodes
        on_loop = set(np.flatnonzero(nodes == loop).tolist())
        assert set(south.vertices.tolist()) | set(north.vertices.tolist()) | on_loop == set(range(m.counts.vertices))
        assert set(nodes[south.vertices].tolist()) <= set(south.nodes.tolist())
        # The named fields are the tuple's items.
        nodes_, faces_, vertices_ = north
        assert nodes_ is north.nodes and faces_ is north.faces and vertices_ is north.vertices


def test_branch_on_the_fan_side_of_a_junction():
    with pamesh.junction() as m:
        poles = set(m.poles.tolist())
        kinds = m.skeleton_node_kinds
        nodes = m.vertex_nodes
        (junction,) = np.flatnonzero(kinds == pamesh.NodeKind.JUNCTION).tolist()
        faces = m.faces
        checked = 0
        for face in faces:
            if len(face) != 3:
                continue
            k = next(i for i in range(3) if face[i] in poles)
            pole, a, b = face[k], face[(k + 1) % 3], face[(k + 2) % 3]
            fan, rest = m.branch_on_side(a, b), m.branch_on_side(b, a)
            assert fan.nodes.tolist() == [nodes[pole]]
            assert kinds[fan.nodes[0]] == pamesh.NodeKind.POLE
            assert fan.vertices.tolist() == [pole]
            assert fan.faces.tolist() == [f for f, g in enumerate(faces) if pole in g]
            assert len(rest.nodes) + 2 == m.counts.skeleton_nodes
            assert len(rest.faces) + len(fan.faces) == m.counts.faces
            assert junction in rest.nodes.tolist()
            checked += 1
        assert checked == m.counts.triangles


def test_branch_errors():
    S = 6
    with pamesh.capsule(4, S) as m:
        a, b = loop_vertex(S, 1, 0), loop_vertex(S, 1, 1)
        assert_rejected(m, pamesh.InvalidArgumentError, lambda: m.branch_on_side(0, loop_vertex(S, 0, 0)))
        assert_rejected(m, pamesh.OutOfRangeError, lambda: m.branch_on_side(a, loop_vertex(S, 1, 3)))
        assert_rejected(m, pamesh.OutOfRangeError, lambda: m.branch_on_side(a, m.counts.vertices))
        assert_rejected(m, pamesh.OutOfRangeError, lambda: m.branch_on_side(-1, b))
        m.incise([a, b, loop_vertex(S, 1, 2)])
        x, y = m.boundary_loops[0][:2].tolist()
        error = assert_rejected(m, pamesh.InvalidArgumentError, lambda: m.branch_on_side(x, y))
        assert error.status == pamesh.Status.INVALID_ARGUMENT
        assert len(m.branch_on_side(y, x).faces) > 0


# --- spine chains ------------------------------------------------------------------------


def test_spine_chains_from_the_poles():
    R, S = 5, 8
    with pamesh.capsule(R, S) as m:
        nodes = m.vertex_nodes
        north = 1 + R * S
        for loop in range(R):
            for start, length in ((0, loop + 2), (north, R - loop + 1)):
                chain = m.spine_chain(start, loop)
                assert chain.dtype == np.int64
                assert len(chain) == length
                assert chain[0] == start and nodes[chain[-1]] == loop
                assert all(nodes[v] != loop for v in chain[:-1])
                assert all(is_spine(m, int(u), int(v)) for u, v in zip(chain[:-1], chain[1:]))
        assert m.spine_chain(loop_vertex(S, 2, 5), 2).tolist() == []


def test_spine_chain_errors():
    R, S = 5, 8
    with pamesh.capsule(R, S) as m:
        assert_rejected(m, pamesh.OutOfRangeError, lambda: m.spine_chain(m.counts.vertices, 0))
        assert_rejected(m, pamesh.OutOfRangeError, lambda: m.spine_chain(0, R))
        assert_rejected(m, pamesh.OutOfRangeError, lambda: m.spine_chain(0, -1))
        cut_whole_loop(m, S, 1)
        far = int(m.vertex_nodes[loop_vertex(S, 3, 0)])
        assert_rejected(m, pamesh.NotPamError, lambda: m.spine_chain(0, far))
        assert len(m.spine_chain(1 + R * S, far)) == 3


# --- nearest loop ----------------------------------------------------------------------------


@pytest.mark.parametrize("make", [lambda: pamesh.capsule(5, 8, length=6.0), lambda: pamesh.junction()])
def test_nearest_loop_to_each_barycentre(make):
    with make() as m:
        centres = m.skeleton_nodes
        for loop in range(m.counts.rib_loops):
            assert m.nearest_loop(centres[loop]) == loop
            assert m.nearest_loop(centres[loop] + [0.03, -0.02, 0.01]) == loop
            assert m.nearest_loop(centres[loop].tolist()) == loop


def test_nearest_loop_far_away_and_errors():
    with pamesh.capsule(5, 8) as m:
        assert m.nearest_loop([0, 0, -100]) == 0
        assert m.nearest_loop(np.array([0, 0, 100], dtype=np.int32)) == 4
        assert_rejected(m, pamesh.NonFiniteError, lambda: m.nearest_loop([0, np.nan, 0]))
        assert_rejected(m, pamesh.NonFiniteError, lambda: m.nearest_loop([np.inf, 0, 0]))
        with pytest.raises(ValueError):
            m.nearest_loop([0, 0])
        with pytest.raises(TypeError):
            m.nearest_loop(["a", "b", "c"])


# --- stitching ------------------------------------------------------------------------------


def matching_rotation(positions, first, second):
    """r with first[i] on the position of second[(r - i) mod n], or None."""
    n = len(first)
    bits = positions.view(np.uint64)
    for r in range(n):
        if all(np.array_equal(bits[first[i]], bits[second[(r - i) % n]]) for i in range(n)):
            return r
    return None


def test_stitch_undoes_a_closed_incision():
    R, S = 4, 6
    with pamesh.capsule(R, S) as m:
        start = snapshot(m)
        vertices = m.counts.vertices
        cut_whole_loop(m, S, 1)
        opened = snapshot(m)
        loops = m.boundary_loops
        assert len(loops) == 2
        # The loop keeping the original ids goes first, so the copies go.
        orig, copy = sorted(loops, key=lambda l: int(l.min()))
        assert orig.max() < vertices <= copy.min()
        r = matching_rotation(m.positions, orig, copy)
        assert r is not None
        m.stitch_boundaries(orig[0], orig[1], copy[0], copy[1], rotation=r)
        assert m.validate() is None
        assert m.boundary_loops == []
        assert m.counts.vertices == vertices
        stitched = snapshot(m)
        assert np.array_equal(stitched["positions"].view(np.uint64), start["positions"].view(np.uint64))
        m.undo()
        assert_same_state(snapshot(m), opened, "undo of the stitch")
        m.undo()
        assert_same_state(snapshot(m), start, "undo of the cut")
        m.redo()
        m.redo()
        assert_same_state(snapshot(m), stitched, "redo of both")
        m.undo()
        # Another rotation twists the model but closes it.
        m.stitch_boundaries(orig[0], orig[1], copy[0], copy[1], (r + 1) % S)
        assert m.validate() is None
        assert m.counts.vertices == vertices


def test_stitch_errors_change_nothing():
    S = 6
    with pamesh.capsule(4, S) as m:
        a, b = loop_vertex(S, 1, 0), loop_vertex(S, 1, 1)
        assert_rejected(m, pamesh.InvalidArgumentError,
                        lambda: m.stitch_boundaries(a, b, loop_vertex(S, 2, 0), loop_vertex(S, 2, 1)))
        cut_whole_loop(m, S, 1)
        m.incise([loop_vertex(S, 3, k) for k in range(3)])
        loops = m.boundary_loops
        six = [l for l in loops if len(l) == S]
        (four,) = [l for l in loops if len(l) == 4]
        p, q = six
        bad = [
            (pamesh.InvalidArgumentError, (p[0], p[1], p[0], p[1])),   # the same loop
            (pamesh.InvalidArgumentError, (p[0], p[1], p[2], p[3])),   # the same loop
            (pamesh.InvalidArgumentError, (p[0], p[1], four[0], four[1])),  # 6 vs 4
            (pamesh.InvalidArgumentError, (p[1], p[0], q[0], q[1])),   # against loop order
            (pamesh.OutOfRangeError, (p[0], p[1], q[0], m.counts.vertices)),
            (pamesh.OutOfRangeError, (-1, p[1], q[0], q[1])),
        ]
        for error, args in bad:
            assert_rejected(m, error, lambda: m.stitch_boundaries(*args))
        with pytest.raises(ValueError):
            m.stitch_boundaries(p[0], p[1], q[0], q[1], rotation=2**31)
        m.stitch_boundaries(p[0], p[1], q[0], q[1])
        assert len(m.boundary_loops) == 1


# --- splitting -------------------------------------------------------------------------------


def cap_only_loop(mesh):
    (loop,) = mesh.boundary_loops
    mesh.cap_boundary(loop[0], loop[1])
    assert mesh.validate() is None, mesh.validate()


@pytest.mark.parametrize("north", [False, True])
def test_split_the_pieces_of_a_closed_incision(north):
    R, S = 5, 6
    with pamesh.capsule(R, S) as m:
        cut_whole_loop(m, S, 1)
        opened = snapshot(m)
        total = m.counts.faces
        pole = 1 + R * S if north else 0
        face = next(f for f, g in enumerate(m.faces) if pole in g)
        piece = m.split_component(face)
        with piece:
            assert isinstance(piece, pamesh.Mesh)
            assert piece.counts.faces + m.counts.faces == total
            assert piece.counts.faces == (total - 2 * S if north else 2 * S)
            assert piece.journal_info.undo_steps == 0
            for part in (m, piece):
                assert part.validate().rule == pamesh.Rule.OPEN_BOUNDARY
                assert part.validate(allow_rib_boundaries=True) is None
                assert [len(l) for l in part.boundary_loops] == [S]
            after = snapshot(m)
            m.undo()
            assert_same_state(snapshot(m), opened, "undo of the split")
            m.redo()
            assert_same_state(snapshot(m), after, "redo of the split")
            cap_only_loop(m)
            cap_only_loop(piece)
            assert len(m.poles) + len(piece.poles) == 4
        m.undo()
        m.undo()
        assert_same_state(snapshot(m), opened, "undo of cap and split")


def test_split_errors_change_nothing():
    with pamesh.capsule(3, 6) as m:
        error = assert_rejected(m, pamesh.InvalidArgumentError, lambda: m.split_component(0))
        assert error.status == pamesh.Status.INVALID_ARGUMENT
        assert_rejected(m, pamesh.OutOfRangeError, lambda: m.split_component(m.counts.faces))
        assert_rejected(m, pamesh.OutOfRangeError, lambda: m.split_component(-1))
        m.incise([loop_vertex(6, 1, k) for k in range(3)])
        assert_rejected(m, pamesh.InvalidArgumentError, lambda: m.split_component(0))


def test_a_piece_outlives_its_source():
    m = pamesh.capsule(4, 6)
    cut_whole_loop(m, 6, 2)
    piece = m.split_component(0)
    m.close()
    assert piece.validate(allow_rib_boundaries=True) is None
    cap_only_loop(piece)
    piece.close()
