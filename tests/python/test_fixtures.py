"""The Figure 4 fixtures: counts, validity and the derived structure."""

import numpy as np
import pytest

import pamesh
from pamesh import EdgeKind, NodeKind, RegionKind
from pam_helpers import FIXTURES, node_degrees


@pytest.mark.parametrize("rib_loops,spines", [(4, 8), (1, 5), (2, 3), (7, 12)])
def test_capsule_counts(rib_loops, spines):
    with pamesh.capsule(rib_loops=rib_loops, spines=spines) as mesh:
        c = mesh.counts
        assert c.vertices == rib_loops * spines + 2
        assert c.triangles == 2 * spines
        assert c.quads == (rib_loops - 1) * spines
        assert c.faces == c.triangles + c.quads
        assert c.edges == (2 * rib_loops + 1) * spines  # genus 0: V - E + F = 2
        assert c.rib_edges == rib_loops * spines
        assert c.spine_edges == (rib_loops + 1) * spines
        assert c.poles == 2
        assert c.rib_loops == rib_loops
        assert c.polar_regions == 2
        assert c.annular_regions == rib_loops - 1
        assert c.regions == rib_loops + 1
        assert c.coregions == spines  # one column of faces from pole to pole per spine
        assert c.skeleton_nodes == rib_loops + 2
        assert c.skeleton_arcs == rib_loops + 1
        assert mesh.validate() is None


def test_capsule_geometry():
    with pamesh.capsule(rib_loops=3, spines=6, radius=1.5, length=5.0) as mesh:
        p = mesh.positions
        assert p.shape == (3 * 6 + 2, 3) and p.dtype == np.float64
        # The poles sit on the z axis at +-length/2; the loops inside the radius.
        poles = mesh.poles
        assert sorted(p[poles, 2].tolist()) == pytest.approx([-2.5, 2.5])
        assert np.allclose(p[poles, :2], 0)
        assert np.all(np.hypot(p[:, 0], p[:, 1]) <= 1.5 + 1e-12)
        assert np.all(np.abs(p[:, 2]) <= 2.5 + 1e-12)


@pytest.mark.parametrize("major,minor", [(16, 8), (3, 3), (5, 7)])
@pytest.mark.parametrize("ribs_around_tube", [True, False])
def test_torus_counts(major, minor, ribs_around_tube):
    with pamesh.torus(major, minor, ribs_around_tube=ribs_around_tube) as mesh:
        c = mesh.counts
        assert (c.vertices, c.faces, c.edges) == (major * minor, major * minor, 2 * major * minor)
        assert (c.triangles, c.quads, c.poles, c.polar_regions) == (0, major * minor, 0, 0)
        assert c.rib_edges == c.spine_edges == major * minor
        loops = major if ribs_around_tube else minor
        assert c.rib_loops == loops
        assert c.annular_regions == c.regions == loops
        assert c.coregions == (minor if ribs_around_tube else major)
        # The skeleton is one cycle through every rib loop.
        assert c.skeleton_nodes == c.skeleton_arcs == loops
        assert np.all(node_degrees(mesh) == 2)
        assert mesh.validate() is None


def test_torus_rib_direction():
    # Rib loops around the tube are small circles: each one keeps a constant
    # angle around z. Rib loops along z keep a constant height instead.
    with pamesh.torus(8, 6, major_radius=3.0, minor_radius=1.0, ribs_around_tube=True) as mesh:
        p = mesh.positions
        rib = mesh.edges[mesh.edge_kinds == EdgeKind.RIB]
        angle = np.arctan2(p[:, 1], p[:, 0])
        assert np.allclose(angle[rib[:, 0]], angle[rib[:, 1]])
    with pamesh.torus(8, 6, major_radius=3.0, minor_radius=1.0, ribs_around_tube=False) as mesh:
        p = mesh.positions
        rib = mesh.edges[mesh.edge_kinds == EdgeKind.RIB]
        assert np.allclose(p[rib[:, 0], 2], p[rib[:, 1], 2])


@pytest.mark.parametrize("pole_axis", [0, 1, 2])
def test_octahedron(pole_axis):
    with pamesh.octahedron(size=2.0, pole_axis=pole_axis) as mesh:
        c = mesh.counts
        assert (c.vertices, c.edges, c.faces, c.triangles, c.quads) == (6, 12, 8, 8, 0)
        assert (c.poles, c.rib_loops, c.polar_regions, c.annular_regions) == (2, 1, 2, 0)
        assert (c.skeleton_nodes, c.skeleton_arcs, c.coregions) == (3, 2, 4)
        p = mesh.positions
        poles = p[mesh.poles]
        # The poles are the two vertices on pole_axis, at +-size.
        assert sorted(poles[:, pole_axis].tolist()) == [-2.0, 2.0]
        assert np.all(np.delete(poles, pole_axis, axis=1) == 0)
        assert mesh.validate() is None


def test_junction_skeleton():
    with pamesh.junction(arc_vertices=3, loops_per_branch=3) as mesh:
        c = mesh.counts
        assert mesh.validate() is None
        assert c.poles == 3 and c.polar_regions == 3
        kinds = mesh.skeleton_node_kinds
        degrees = node_degrees(mesh)
        junctions = np.flatnonzero(kinds == NodeKind.JUNCTION)
        assert junctions.size == 1
        assert degrees[junctions[0]] == 3
        pole_nodes = np.flatnonzero(kinds == NodeKind.POLE)
        assert pole_nodes.size == 3
        assert np.all(degrees[pole_nodes] == 1)
        assert np.all(degrees[kinds == NodeKind.LOOP] == 2)
        # Three branches of loops_per_branch loops around one junction loop;
        # the skeleton is a tree.
        assert c.rib_loops == 1 + 3 * 3
        assert c.skeleton_nodes == c.rib_loops + c.poles
        assert c.skeleton_arcs == c.skeleton_nodes - 1
        # Nodes list the rib loops first, then the poles.
        assert np.all(kinds[: c.rib_loops] != NodeKind.POLE)
        assert np.all(kinds[c.rib_loops :] == NodeKind.POLE)


@pytest.mark.parametrize("name", sorted(FIXTURES))
def test_derived_structure_is_consistent(name):
    with FIXTURES[name]() as mesh:
        c = mesh.counts
        sizes, indices = mesh.face_sizes, mesh.face_indices
        edges, kinds = mesh.edges, mesh.edge_kinds
        assert sizes.shape == (c.faces,) and indices.shape == (int(sizes.sum()),)
        assert edges.shape == (c.edges, 2) and kinds.shape == (c.edges,)
        assert (edges.dtype, kinds.dtype) == (np.int64, np.uint8)
        assert np.count_nonzero(kinds == EdgeKind.RIB) == c.rib_edges
        assert np.count_nonzero(kinds == EdgeKind.SPINE) == c.spine_edges
        assert np.count_nonzero(sizes == 3) == c.triangles
        assert np.count_nonzero(sizes == 4) == c.quads

        # Rib loops label exactly the rib edges.
        loops = mesh.edge_rib_loops
        assert loops.dtype == np.int64 and loops.shape == (c.edges,)
        assert np.array_equal(loops >= 0, kinds == EdgeKind.RIB)
        assert set(loops[loops >= 0].tolist()) == set(range(c.rib_loops))

        # Only spines touch a pole.
        poles = mesh.poles
        assert poles.shape == (c.poles,) and np.all(np.diff(poles.astype(np.int64)) > 0)
        at_pole = np.isin(edges, poles).any(axis=1)
        assert np.all(kinds[at_pole] == EdgeKind.SPINE)

        # Polar regions hold the triangles, annular regions the quads.
        regions, region_kinds = mesh.face_regions, mesh.region_kinds
        assert regions.shape == (c.faces,) and region_kinds.shape == (c.regions,)
        assert np.array_equal(region_kinds[regions] == RegionKind.POLAR, sizes == 3)
        assert np.count_nonzero(region_kinds == RegionKind.POLAR) == c.polar_regions
        coregions = mesh.face_coregions
        assert set(coregions.tolist()) == set(range(c.coregions))

        # Every vertex belongs to one node, and a node sits at the barycentre
        # of its vertices.
        positions = mesh.positions
        vertex_nodes = mesh.vertex_nodes
        node_positions = mesh.skeleton_nodes
        assert vertex_nodes.shape == (c.vertices,)
        assert node_positions.shape == (c.skeleton_nodes, 3)
        for node in range(c.skeleton_nodes):
            members = positions[vertex_nodes == node]
            assert members.shape[0] > 0
            assert np.allclose(node_positions[node], members.mean(axis=0))
        assert np.array_equal(vertex_nodes[poles], np.arange(c.rib_loops, c.skeleton_nodes))

        # Arc i is region i and joins the nodes of that region's vertices.
        arcs = mesh.skeleton_arcs
        assert arcs.shape == (c.regions, 2) and np.all(arcs[:, 0] < arcs[:, 1])
        starts = np.concatenate([[0], np.cumsum(sizes, dtype=np.int64)[:-1]]).astype(np.int64)
        for region in range(c.regions):
            corners = np.concatenate(
                [indices[s : s + n] for s, n, r in zip(starts, sizes, regions) if r == region]
            )
            assert set(vertex_nodes[corners].tolist()) == set(arcs[region].tolist())


def test_fixture_options_are_checked():
    with pytest.raises(pamesh.InvalidArgumentError) as info:
        pamesh.capsule(spines=2)
    assert info.value.status == pamesh.Status.INVALID_ARGUMENT and info.value.message
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.torus(major_radius=1.0, minor_radius=2.0)
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.octahedron(pole_axis=3)
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.junction(radius=-1.0)
    # Values C types cannot hold are rejected before the call.
    with pytest.raises(ValueError):
        pamesh.capsule(spines=-3)
    with pytest.raises(ValueError):
        pamesh.capsule(rib_loops=2**32)
    with pytest.raises(TypeError):
        pamesh.capsule(spines=3.5)
    with pytest.raises(TypeError):
        pamesh.capsule(radius="wide")


def test_clone_is_independent():
    with pamesh.capsule() as mesh:
        mesh.transform(np.diag([2.0, 2.0, 2.0, 1.0]))
        copy = mesh.clone()
        with copy:
            assert np.array_equal(copy.positions, mesh.positions)
            assert copy.faces == mesh.faces
            assert np.array_equal(copy.edge_kinds, mesh.edge_kinds)
            # The copy's journal is empty, and editing it leaves the original.
            assert copy.journal_info.undo_steps == 0
            copy.set_positions([0], [[9.0, 9.0, 9.0]])
            assert not np.array_equal(copy.positions, mesh.positions)
            assert mesh.journal_info.undo_steps == 1
