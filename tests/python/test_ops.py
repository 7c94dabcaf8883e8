"""Primitive operations of §3.1: Mesh.refine_region (Figure 5a) and
Mesh.refine_coregion (Figure 5b) on every fixture — validity, counts, the
returned vertex ids, where the new vertices sit, the skeleton, exact
undo/redo — and rejected calls that change nothing. Their inverses
Mesh.contract_region and Mesh.contract_coregion either contract (the result
is predicted from the old mesh: merged vertices, faces, edges, renumbering)
or raise NotPamError and change nothing."""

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

    assert isinstance(ids, np.ndarray) and ids.dtype == np.int64 and ids.ndim == 1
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

    assert isinstance(ids, np.ndarray) and ids.dtype == np.int64 and ids.ndim == 1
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


# --- contraction ---------------------------------------------------------------------

CONTRACT_FIXTURES = dict(FIXTURES)
CONTRACT_FIXTURES["capsule 2x8"] = lambda: pamesh.capsule(rib_loops=2, spines=8)
CONTRACT_FIXTURES["capsule 3x3"] = lambda: pamesh.capsule(rib_loops=3, spines=3)
CONTRACT_EULER = {name: (0 if name.startswith("torus") else 2) for name in CONTRACT_FIXTURES}

# (regions, co-regions) that contraction must refuse, each tried on a fresh
# mesh. A fan needs a ring of quads beyond it to become the new fan (one rib
# loop: the two fans face each other); a co-region crossing rib loops of
# three vertices would leave loops of two.
REFUSALS = {
    "capsule": (0, 0),
    "capsule 1x5": (2, 0),
    "capsule 6x3": (0, 3),
    "torus": (0, 0),
    "torus along z": (0, 0),
    "octahedron": (2, 0),
    "octahedron x": (2, 0),
    "junction": (0, 0),
    "junction 1x1": (0, 0),
    "capsule 2x8": (0, 0),
    "capsule 3x3": (0, 3),
}


class _Classes:
    """Union-find over old vertex ids; a class is named by its smallest id."""

    def __init__(self, n):
        self.parent = list(range(n))

    def find(self, v):
        while self.parent[v] != v:
            self.parent[v] = self.parent[self.parent[v]]
            v = self.parent[v]
        return v

    def union(self, a, b):
        a, b = self.find(a), self.find(b)
        if a != b:
            self.parent[max(a, b)] = min(a, b)


def cycle_of(corners, cls):
    """A face as classes, consecutive repeats dropped, rotated to start at
    its smallest class (orientation kept)."""
    raw = []
    for v in corners:
        c = cls[v]
        if not raw or raw[-1] != c:
            raw.append(c)
    while len(raw) > 1 and raw[-1] == raw[0]:
        raw.pop()
    start = raw.index(min(raw))
    return tuple(raw[start:] + raw[:start])


def expected_growth(coregion, members, faces, table):
    n = len(members)
    if not coregion:
        # A ring's quads go and its loops merge; a fan's triangles go and the
        # ring beyond becomes the fan: one loop, annular region, n quads fewer.
        return dict(vertices=-n, edges=-2 * n, faces=-n, quads=-n, rib_edges=-n, spine_edges=-n, regions=-1,
                    annular_regions=-1, rib_loops=-1, skeleton_nodes=-1, skeleton_arcs=-1)
    ribs = set()
    for f in members:
        corners = faces[f]
        for i, v in enumerate(corners):
            w = corners[(i + 1) % len(corners)]
            if table[(min(v, w), max(v, w))] == pamesh.EdgeKind.RIB:
                ribs.add((min(v, w), max(v, w)))
    tris = sum(len(faces[f]) == 3 for f in members)
    r = len(ribs)
    # One vertex per rib; the spines on the two sides merge, one per face.
    return dict(vertices=-r, edges=-(r + n), faces=-n, triangles=-tris, quads=-(n - tris), rib_edges=-r,
                spine_edges=-n, coregions=-1)


def check_contracted(before, after, dead, classes, pole):
    """The contracted mesh is the old one with each class merged: one vertex
    per class (untouched vertices keep their exact position, and their id
    when it is below the new count; a merged class sits at its edge's
    midpoint, a fan's pole halfway to its loop's barycentre), the surviving
    faces at the ids given by moving the last face into each freed slot
    (from the highest), and the old edges merged pairwise with their kinds."""
    old_pos, new_pos = before["positions"], after["positions"]
    V0, V1 = len(old_pos), len(new_pos)
    cls_b = [classes.find(v) for v in range(V0)]
    groups = {}
    for v, c in enumerate(cls_b):
        groups.setdefault(c, []).append(v)
    assert len(groups) == V1, f"{V1} vertices, expected one per class ({len(groups)})"
    centre = {}
    for c, vs in groups.items():
        if len(vs) < 2:
            continue
        if pole is not None and c == classes.find(pole):
            loop = [v for v in vs if v != pole]
            centre[c] = 0.5 * (old_pos[pole] + old_pos[loop].mean(axis=0))
        else:
            centre[c] = old_pos[vs].mean(axis=0)
    old_bits, new_bits = old_pos.view(np.uint64), new_pos.view(np.uint64)
    cls_a = []
    for w in range(V1):
        if w < V0 and len(groups[cls_b[w]]) == 1:
            assert np.array_equal(new_bits[w], old_bits[w]), f"untouched vertex {w} moved or changed id"
            cls_a.append(w)
            continue
        hits = [c for c, p in centre.items() if np.all(np.abs(new_pos[w] - p) <= 1e-12 * (1 + np.abs(p)))]
        hits += [v for v in range(V1, V0) if len(groups[cls_b[v]]) == 1 and np.array_equal(new_bits[w], old_bits[v])]
        assert len(hits) == 1, f"vertex {w} at {new_pos[w]} matches {hits}: not a merged class or a moved vertex"
        cls_a.append(hits[0])
    assert len(set(cls_a)) == V1, "a class appears twice"

    old_faces, new_faces = before["faces"], after["faces"]
    slot = list(range(len(old_faces)))
    live = len(old_faces)
    for f in sorted(dead, reverse=True):
        live -= 1
        if f != live:
            slot[f] = slot[live]
    assert len(new_faces) == live
    for i, corners in enumerate(new_faces):
        want = cycle_of(old_faces[slot[i]], cls_b)
        assert len(want) >= 3 and len(corners) == len(want), f"face {i}: {corners}, expected {want}"
        assert cycle_of(corners, cls_a) == want, f"face {i} (old face {slot[i]}) is not the old face merged"

    def merged_edges(edges, kinds, cls):
        out = {}
        for (a, b), k in zip(edges.tolist(), kinds.tolist()):
            x, y = cls[a], cls[b]
            if x != y:
                key = (min(x, y), max(x, y))
                assert out.setdefault(key, k) == k, f"edges merging into {key} have different kinds"
        return out

    want = merged_edges(before["edges"], before["edge_kinds"], cls_b)
    got = merged_edges(after["edges"], after["edge_kinds"], cls_a)
    assert len(after["edges"]) == len(got), "an edge joins a vertex to itself, or two edges coincide"
    assert got == want, "the edges are not the old ones merged"


def contract_and_check(mesh, face, coregion, euler):
    """Contract the region (or co-region) of `face`: True when it contracted
    (and everything checked), False when it was refused (NotPamError with the
    library's message, nothing changed)."""
    state, counts, journal = snapshot(mesh), mesh.counts, mesh.journal_info
    table = edge_table(mesh)
    faces = mesh.faces
    labels = mesh.face_coregions if coregion else mesh.face_regions
    members = np.flatnonzero(labels == labels[face]).tolist()
    polar = not coregion and mesh.region_kinds[labels[face]] == pamesh.RegionKind.POLAR
    poles = set(mesh.poles.tolist())
    classes = _Classes(counts.vertices)
    pole = None
    for f in members:
        corners = faces[f]
        for i, v in enumerate(corners):
            w = corners[(i + 1) % len(corners)]
            if polar:
                classes.union(v, w)  # the fan's loop and pole become one vertex
                if v in poles:
                    pole = v
            elif table[(min(v, w), max(v, w))] == (pamesh.EdgeKind.RIB if coregion else pamesh.EdgeKind.SPINE):
                classes.union(v, w)
    old = {"positions": mesh.positions, "faces": faces, "edges": state["edges"], "edge_kinds": state["edge_kinds"]}
    node_kinds = sorted(mesh.skeleton_node_kinds.tolist())
    contract = mesh.contract_coregion if coregion else mesh.contract_region
    try:
        result = contract(face)
    except pamesh.NotPamError as error:
        assert error.status == pamesh.Status.NOT_PAM
        assert ("contract_coregion" if coregion else "contract_region") in error.message, error.message
        assert_same_state(snapshot(mesh), state, f"after the refusal {error.message!r}")
        assert mesh.journal_info == journal
        assert mesh.counts == counts
        return False
    assert result is None
    assert mesh.validate() is None
    after = mesh.counts
    assert after.vertices - after.edges + after.faces == euler
    check_growth(counts, after, **expected_growth(coregion, members, faces, table))
    if coregion:
        assert sorted(mesh.skeleton_node_kinds.tolist()) == node_kinds, "the skeleton's nodes changed"
    new_state = snapshot(mesh)
    new = {"positions": mesh.positions, "faces": mesh.faces, "edges": new_state["edges"],
           "edge_kinds": new_state["edge_kinds"]}
    check_contracted(old, new, set(members), classes, pole if polar else None)
    if journal.group_depth == 0:
        check_undo_redo(mesh, state, counts, journal)
    return True


def contract_every_group(name, coregion):
    with CONTRACT_FIXTURES[name]() as probe:
        labels = probe.face_coregions if coregion else probe.face_regions
        faces = first_faces(labels)
        kinds = probe.region_kinds
        regions = probe.face_regions
    refused = []
    for group, face in enumerate(faces):
        with CONTRACT_FIXTURES[name]() as mesh:
            if not contract_and_check(mesh, face, coregion, CONTRACT_EULER[name]):
                refused.append(face)
    assert len(refused) == REFUSALS[name][1 if coregion else 0], f"refused groups at faces {refused}"
    if not coregion:
        # The fixtures' refused regions are fans without a ring beyond.
        assert all(kinds[regions[f]] == pamesh.RegionKind.POLAR for f in refused)


@pytest.mark.parametrize("name", list(CONTRACT_FIXTURES))
def test_contract_every_region(name):
    contract_every_group(name, coregion=False)


@pytest.mark.parametrize("name", list(CONTRACT_FIXTURES))
def test_contract_every_coregion(name):
    contract_every_group(name, coregion=True)


def test_contract_refusals():
    def refused(mesh, contract, face):
        state, journal = snapshot(mesh), mesh.journal_info
        with pytest.raises(pamesh.NotPamError) as info:
            contract(face)
        assert info.value.status == pamesh.Status.NOT_PAM and info.value.message
        assert str(info.value) == info.value.message
        assert_same_state(snapshot(mesh), state, "after a refusal")
        assert mesh.journal_info == journal
        return info.value

    # Either fan of the octahedron: the other fan is beyond its loop.
    with pamesh.octahedron() as mesh:
        for face in first_faces(mesh.face_regions):
            error = refused(mesh, mesh.contract_region, face)
            assert "contract_region" in error.message
    # Two rib loops: a fan has the ring of quads beyond it, and goes.
    with pamesh.capsule(rib_loops=2) as mesh:
        fans = [f for f in first_faces(mesh.face_regions)
                if mesh.region_kinds[mesh.face_regions[f]] == pamesh.RegionKind.POLAR]
        assert len(fans) == 2
        mesh.contract_region(fans[0])
        assert mesh.validate() is None
        assert (mesh.counts.rib_loops, mesh.counts.regions, mesh.counts.poles) == (1, 2, 2)
        # Now one loop is left: both fans face each other.
        for face in first_faces(mesh.face_regions):
            refused(mesh, mesh.contract_region, face)
    # Three spines: every rib loop would drop to two vertices.
    with pamesh.capsule(rib_loops=3, spines=3) as mesh:
        for face in first_faces(mesh.face_coregions):
            error = refused(mesh, mesh.contract_coregion, face)
            assert "contract_coregion" in error.message
    # Eight spines go down to three, then stop.
    with pamesh.capsule() as mesh:
        for _ in range(5):
            mesh.contract_coregion(0)
            assert mesh.validate() is None
        assert mesh.counts.coregions == 3
        refused(mesh, mesh.contract_coregion, 0)
        assert mesh.journal_info.undo_steps == 5


@pytest.mark.parametrize("name", list(CONTRACT_FIXTURES))
def test_contract_errors_change_nothing(name):
    with CONTRACT_FIXTURES[name]() as mesh:
        mesh.refine_region(0)
        mesh.refine_coregion(0)
        mesh.undo()
        state, journal = snapshot(mesh), mesh.journal_info
        faces = mesh.counts.faces

        def rejected(error, call):
            with pytest.raises(error) as info:
                call()
            assert_same_state(snapshot(mesh), state, f"after {info.value!r}")
            assert mesh.journal_info == journal
            return info.value

        for contract in (mesh.contract_region, mesh.contract_coregion):
            error = rejected(pamesh.OutOfRangeError, lambda: contract(faces))
            assert error.status == pamesh.Status.OUT_OF_RANGE and "face" in error.message
            rejected(pamesh.OutOfRangeError, lambda: contract(faces + 1000))
            rejected(pamesh.OutOfRangeError, lambda: contract(2**32 - 1))
            rejected(pamesh.OutOfRangeError, lambda: contract(-1))
            rejected(pamesh.OutOfRangeError, lambda: contract(2**40))
            rejected(TypeError, lambda: contract(0.0))
            rejected(TypeError, lambda: contract("0"))
        mesh.redo()
        assert mesh.validate() is None


def test_contract_on_a_closed_mesh():
    mesh = pamesh.capsule()
    mesh.close()
    for contract in (mesh.contract_region, mesh.contract_coregion):
        with pytest.raises(ValueError, match="closed"):
            contract(0)


@pytest.mark.parametrize("name", list(CONTRACT_FIXTURES))
def test_contract_after_refine_in_a_group(name):
    """Contracting what a refinement created gives back the old counts; both
    in one group undo as one exact step."""
    for coregion in (False, True):
        with CONTRACT_FIXTURES[name]() as mesh:
            before, counts = snapshot(mesh), mesh.counts
            with mesh.group("refine and contract"):
                (mesh.refine_coregion if coregion else mesh.refine_region)(counts.faces // 3, 0.4)
                # New faces are appended: the first lies in the new part.
                assert contract_and_check(mesh, counts.faces, coregion, CONTRACT_EULER[name])
            assert mesh.counts == counts
            after = snapshot(mesh)
            assert mesh.journal_info.undo_steps == 1
            mesh.undo()
            assert_same_state(snapshot(mesh), before, "after undoing the group")
            mesh.redo()
            assert_same_state(snapshot(mesh), after, "after redoing the group")


def test_60_random_refinements_and_contractions_undo_and_redo_exactly(rng):
    names = ("refine region", "refine co-region", "contract region", "contract co-region")
    # The small junction, so contractions soon reach the limits of §3.1.
    with pamesh.junction(arc_vertices=1, loops_per_branch=1) as mesh:
        states = [snapshot(mesh)]
        done, refused = [], 0
        for call in range(60):
            counts = mesh.counts
            face = int(rng.integers(counts.faces))
            op = int(rng.integers(4))
            t = float(rng.uniform(0.05, 0.95))
            context = f"call {call}: {names[op]} of face {face}"
            if op < 2:
                ids = mesh.refine_region(face, t) if op == 0 else mesh.refine_coregion(face, t)
                assert ids.size > 0, context
                assert mesh.validate() is None, context
            elif not contract_and_check(mesh, face, op == 3, 2):
                refused += 1
                assert_same_state(snapshot(mesh), states[-1], f"{context}: refused")
                continue
            done.append(op)
            states.append(snapshot(mesh))
            info = mesh.journal_info
            assert (info.undo_steps, info.redo_steps) == (len(done), 0), context
        assert set(done) == {0, 1, 2, 3}, "every operation succeeds at least once"
        assert refused > 0, "the sequence never met a refusal"
        assert len(done) + refused == 60

        for step in range(len(done), 0, -1):
            mesh.undo()
            assert_same_state(snapshot(mesh), states[step - 1], f"after undoing step {step} ({names[done[step - 1]]})")
        with pytest.raises(pamesh.NothingToUndoError):
            mesh.undo()
        for step in range(1, len(done) + 1):
            mesh.redo()
            assert_same_state(snapshot(mesh), states[step], f"after redoing step {step} ({names[done[step - 1]]})")
        with pytest.raises(pamesh.NothingToRedoError):
            mesh.redo()
        assert mesh.validate() is None
