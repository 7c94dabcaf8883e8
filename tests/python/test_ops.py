"""Primitive operations of §3.1: Mesh.refine_region (Figure 5a) and
Mesh.refine_coregion (Figure 5b) on every fixture — validity, counts, the
returned vertex ids, where the new vertices sit, the skeleton, exact
undo/redo — and rejected calls that change nothing."""

import dataclasses
import math

import numpy as np
import pytest

import pamesh
from pam_helpers import FIXTURES, assert_same_state, snapshot

EULER = {name: (0 if name.startswith("torus") else 2) for name in FIXTURES}


def first_faces(labels):
    """The smallest face id of every label (region or co-region) value."""
    return [int(np.flatnonzero(labels == label)[0]) for label in range(int(labels.max()) + 1)]


def edge_table(mesh):
    """{(a, b) with a < b: kind} of every edge."""
    edges, kinds = mesh._edges_both()
    return {(int(min(a, b)), int(max(a, b))): int(k) for (a, b), k in zip(edges, kinds)}


def neighbours(table, v):
    """(spine neighbours, rib neighbours) of vertex v."""
    spines, ribs = [], []
    for (a, b), kind in table.items():
        if v in (a, b):
            (ribs if kind == pamesh.EdgeKind.RIB else spines).append(b if a == v else a)
    return sorted(spines), sorted(ribs)


def valences(mesh):
    return np.bincount(mesh.edges.reshape(-1), minlength=mesh.counts.vertices)


def placement(positions, a, b, p, t):
    """Which end of old edge (a, b) the new vertex at p sits t from: a, b,
    "both" (t = 1/2) or None."""
    pa, pb = positions[a], positions[b]
    scale = 1.0 + np.abs(pa) + np.abs(pb)
    from_a = np.all(np.abs(p - (pa + t * (pb - pa))) <= 1e-12 * scale)
    from_b = np.all(np.abs(p - (pb + t * (pa - pb))) <= 1e-12 * scale)
    if from_a and from_b:
        return "both"
    return a if from_a else b if from_b else None


def check_growth(before, after, **growth):
    """Every count grows by the given amount (0 when not named)."""
    for field in dataclasses.fields(pamesh.Counts):
        name = field.name
        expected = growth.get(name, 0)
        assert getattr(after, name) - getattr(before, name) == expected, (
            f"{name}: {getattr(before, name)} -> {getattr(after, name)}, expected {expected:+d}"
        )


def check_undo_redo(mesh, before_state, before_counts, before_journal):
    """One new journal step that undoes and redoes bit-identically."""
    after_state, after_counts = snapshot(mesh), mesh.counts
    info = mesh.journal_info
    assert info.undo_steps == before_journal.undo_steps + 1
    assert info.redo_steps == 0
    assert info.bytes > before_journal.bytes
    mesh.undo()
    assert_same_state(snapshot(mesh), before_state, "after undo")
    assert mesh.counts == before_counts
    mesh.redo()
    assert_same_state(snapshot(mesh), after_state, "after redo")
    assert mesh.counts == after_counts


def refine_region_and_check(mesh, face, t, euler):
    state, counts, journal = snapshot(mesh), mesh.counts, mesh.journal_info
    old_positions, old_table, old_valence = mesh.positions, edge_table(mesh), valences(mesh)
    old_nodes = mesh.vertex_nodes
    poles = set(mesh.poles.tolist())
    regions = mesh.face_regions
    members = np.flatnonzero(regions == regions[face])
    n = members.size
    polar = mesh.region_kinds[regions[face]] == pamesh.RegionKind.POLAR
    faces = mesh.faces
    smallest = min(v for f in members for v in faces[f])

    ids = mesh.refine_region(face, t)

    assert isinstance(ids, np.ndarray) and ids.dtype == np.uint32 and ids.ndim == 1
    assert np.array_equal(ids, np.arange(counts.vertices, counts.vertices + n))
    assert mesh.validate() is None
    after = mesh.counts
    assert after.vertices - after.edges + after.faces == euler
    check_growth(counts, after, vertices=n, edges=2 * n, faces=n, quads=n, rib_edges=n, spine_edges=n,
                 regions=1, annular_regions=1, rib_loops=1, skeleton_nodes=1, skeleton_arcs=1)
    positions = mesh.positions
    assert np.array_equal(positions[: counts.vertices].view(np.uint64), old_positions.view(np.uint64))
    assert np.array_equal(valences(mesh)[: counts.vertices], old_valence)
    assert np.array_equal(mesh.poles, state["poles"])

    # The new vertices split old spines of the region at t (from the rib
    # loop of a fan, from the smallest id's side of a ring) and form one new
    # simple rib loop.
    table, nodes = edge_table(mesh), mesh.vertex_nodes
    for v in ids.tolist():
        spines, ribs = neighbours(table, v)
        assert len(spines) == 2 and len(ribs) == 2, f"vertex {v}: spines {spines}, ribs {ribs}"
        assert all(w >= counts.vertices for w in ribs), f"vertex {v}: a rib to an old vertex"
        a, b = spines
        assert old_table.get((a, b)) == pamesh.EdgeKind.SPINE, f"vertex {v} is not on an old spine"
        end = placement(old_positions, a, b, positions[v], t)
        assert end is not None, f"vertex {v} is not at t = {t} along spine ({a}, {b})"
        if end != "both":
            other = b if end == a else a
            if polar:
                assert end not in poles and other in poles, f"vertex {v} measured from the pole"
            elif old_nodes[a] != old_nodes[b]:
                assert old_nodes[end] == old_nodes[smallest], f"vertex {v} measured from the wrong side"
    assert len(set(nodes[ids].tolist())) == 1, "the new vertices are not one rib loop"
    node = int(nodes[ids[0]])
    assert node < after.rib_loops and mesh.skeleton_node_kinds[node] == pamesh.NodeKind.LOOP

    check_undo_redo(mesh, state, counts, journal)
    return ids


def refine_coregion_and_check(mesh, face, t, euler):
    state, counts, journal = snapshot(mesh), mesh.counts, mesh.journal_info
    old_positions, old_table, old_valence = mesh.positions, edge_table(mesh), valences(mesh)
    arcs, node_kinds = mesh.skeleton_arcs, mesh.skeleton_node_kinds
    poles = set(mesh.poles.tolist())
    coregions = mesh.face_coregions
    members = np.flatnonzero(coregions == coregions[face])
    faces = mesh.faces
    ribs, tris_at = set(), {}
    for f in members.tolist():
        corners = faces[f]
        for i, v in enumerate(corners):
            w = corners[(i + 1) % len(corners)]
            key = (min(v, w), max(v, w))
            if old_table[key] == pamesh.EdgeKind.RIB:
                ribs.add(key)
            if v in poles:
                tris_at[v] = tris_at.get(v, 0) + 1
    tris = sum(len(faces[f]) == 3 for f in members.tolist())
    r, nf = len(ribs), members.size
    smallest = min(v for f in members.tolist() for v in faces[f])

    ids = mesh.refine_coregion(face, t)

    assert isinstance(ids, np.ndarray) and ids.dtype == np.uint32 and ids.ndim == 1
    assert np.array_equal(ids, np.arange(counts.vertices, counts.vertices + r))
    assert mesh.validate() is None
    after = mesh.counts
    assert after.vertices - after.edges + after.faces == euler
    check_growth(counts, after, vertices=r, edges=r + nf, faces=nf, triangles=tris, quads=nf - tris,
                 rib_edges=r, spine_edges=nf, coregions=1)
    assert np.array_equal(mesh.skeleton_arcs, arcs), "the skeleton's arcs changed"
    assert np.array_equal(mesh.skeleton_node_kinds, node_kinds), "the skeleton's nodes changed"
    positions = mesh.positions
    assert np.array_equal(positions[: counts.vertices].view(np.uint64), old_positions.view(np.uint64))
    # Each pole at an end of the co-region gains one spine per triangle
    # there; every other old vertex keeps its valence.
    expected = old_valence.copy()
    for pole, k in tris_at.items():
        expected[pole] += k
    assert np.array_equal(valences(mesh)[: counts.vertices], expected)
    assert np.array_equal(mesh.poles, state["poles"])

    # The new vertices split the co-region's ribs at t, all measured from
    # one side (the smallest vertex id's); their spines lead to new
    # vertices or poles.
    table = edge_table(mesh)
    froms, tos = set(), set()
    for v in ids.tolist():
        spines, new_ribs = neighbours(table, v)
        assert len(spines) == 2 and len(new_ribs) == 2, f"vertex {v}: spines {spines}, ribs {new_ribs}"
        assert all(w >= counts.vertices or w in poles for w in spines), f"vertex {v}: a spine to an old vertex"
        a, b = new_ribs
        assert (a, b) in ribs, f"vertex {v} is not on a rib of the co-region"
        end = placement(old_positions, a, b, positions[v], t)
        assert end is not None, f"vertex {v} is not at t = {t} along rib ({a}, {b})"
        if end != "both":
            froms.add(end)
            tos.add(b if end == a else a)
    assert not froms & tos, "the ribs are not all measured from one side"
    if froms and smallest not in poles:
        assert smallest in froms, "the ribs are not measured from the smallest id's side"

    check_undo_redo(mesh, state, counts, journal)
    return ids


PARAMETERS = (0.25, 0.5, 0.7)


@pytest.mark.parametrize("name", list(FIXTURES))
def test_refine_every_region(name):
    with FIXTURES[name]() as probe:
        faces = first_faces(probe.face_regions)
    assert faces
    for i, face in enumerate(faces):
        with FIXTURES[name]() as mesh:
            refine_region_and_check(mesh, face, PARAMETERS[i % 3], EULER[name])


@pytest.mark.parametrize("name", list(FIXTURES))
def test_refine_every_coregion(name):
    with FIXTURES[name]() as probe:
        faces = first_faces(probe.face_coregions)
    assert faces
    for i, face in enumerate(faces):
        with FIXTURES[name]() as mesh:
            refine_coregion_and_check(mesh, face, PARAMETERS[i % 3], EULER[name])


def test_default_parameter_is_one_half():
    with pamesh.capsule() as a, pamesh.capsule() as b:
        assert np.array_equal(a.refine_region(3), b.refine_region(3, 0.5))
        assert np.array_equal(a.refine_coregion(20), b.refine_coregion(20, t=0.5))
        assert_same_state(snapshot(a), snapshot(b))


@pytest.mark.parametrize("name", list(FIXTURES))
def test_errors_change_nothing(name):
    with FIXTURES[name]() as mesh:
        # An undo step and a redo step to keep intact.
        mesh.refine_region(0)
        mesh.refine_coregion(0)
        mesh.undo()
        state, journal = snapshot(mesh), mesh.journal_info
        assert (journal.undo_steps, journal.redo_steps) == (1, 1)
        faces = mesh.counts.faces

        def rejected(error, call):
            with pytest.raises(error) as info:
                call()
            assert_same_state(snapshot(mesh), state, f"after {info.value!r}")
            assert mesh.journal_info == journal
            return info.value

        for refine in (mesh.refine_region, mesh.refine_coregion):
            error = rejected(pamesh.OutOfRangeError, lambda: refine(faces))
            assert error.status == pamesh.Status.OUT_OF_RANGE and "face" in error.message
            rejected(pamesh.OutOfRangeError, lambda: refine(faces + 1000))
            rejected(pamesh.OutOfRangeError, lambda: refine(2**32 - 1))
            rejected(pamesh.OutOfRangeError, lambda: refine(-1))
            rejected(pamesh.OutOfRangeError, lambda: refine(2**40))
            for t in (0.0, 1.0, math.nan, -0.0, -0.25, 1.5, math.inf, -math.inf, np.nextafter(1.0, 2.0)):
                error = rejected(pamesh.InvalidArgumentError, lambda: refine(0, t))
                assert error.status == pamesh.Status.INVALID_ARGUMENT and error.message
                rejected(pamesh.InvalidArgumentError, lambda: refine(faces - 1, t=t))
            rejected(TypeError, lambda: refine(0, "half"))
            rejected(TypeError, lambda: refine(0.0))
        mesh.redo()
        assert mesh.validate() is None


def test_refinements_in_a_group_are_one_step():
    with pamesh.junction() as mesh:
        before = snapshot(mesh)
        with mesh.group("refine twice"):
            first = mesh.refine_region(0, 0.3)
            second = mesh.refine_coregion(mesh.counts.faces - 1, 0.6)
        assert second[0] == first[-1] + 1
        assert mesh.validate() is None
        after = snapshot(mesh)
        assert mesh.journal_info.undo_steps == 1
        mesh.undo()
        assert_same_state(snapshot(mesh), before, "after undoing the group")
        mesh.redo()
        assert_same_state(snapshot(mesh), after, "after redoing the group")


def test_50_random_refinements_undo_and_redo_exactly(rng):
    with pamesh.junction() as mesh:
        states = [snapshot(mesh)]
        kinds = []
        for step in range(50):
            counts = mesh.counts
            face = int(rng.integers(counts.faces))
            t = float(rng.uniform(0.05, 0.95))
            kind = "region" if rng.random() < 0.5 else "coregion"
            ids = mesh.refine_region(face, t) if kind == "region" else mesh.refine_coregion(face, t)
            kinds.append(kind)
            assert mesh.validate() is None, f"step {step}: {kind} of face {face}, t = {t}"
            assert ids.size > 0
            assert np.array_equal(ids, np.arange(counts.vertices, counts.vertices + ids.size))
            assert mesh.counts.vertices == counts.vertices + ids.size
            info = mesh.journal_info
            assert (info.undo_steps, info.redo_steps) == (step + 1, 0)
            states.append(snapshot(mesh))
        assert set(kinds) == {"region", "coregion"}

        for step in range(50, 0, -1):
            mesh.undo()
            assert_same_state(snapshot(mesh), states[step - 1], f"after undoing step {step} ({kinds[step - 1]})")
        with pytest.raises(pamesh.NothingToUndoError):
            mesh.undo()
        for step in range(1, 51):
            mesh.redo()
            assert_same_state(snapshot(mesh), states[step], f"after redoing step {step} ({kinds[step - 1]})")
        with pytest.raises(pamesh.NothingToRedoError):
            mesh.redo()
        assert mesh.validate() is None
