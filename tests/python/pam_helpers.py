"""Meshes and checks shared by the Python tests."""

import math

import numpy as np

import pamesh


def quad_torus(major=6, minor=4, major_radius=2.0, minor_radius=0.5):
    """Positions and quads of a torus around z, built here independently of
    the library. Vertex i*minor + j sits at angle i around z and j around
    the tube, so edge (0, 1) lies on the small circle of i = 0."""
    positions = []
    for i in range(major):
        u = 2 * math.pi * i / major
        for j in range(minor):
            v = 2 * math.pi * j / minor
            rho = major_radius + minor_radius * math.cos(v)
            positions.append((rho * math.cos(u), rho * math.sin(u), minor_radius * math.sin(v)))

    def at(i, j):
        return (i % major) * minor + (j % minor)

    # Increasing u then increasing v is counter-clockwise seen from outside.
    faces = [
        [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]
        for i in range(major)
        for j in range(minor)
    ]
    return np.array(positions), faces


def snapshot(mesh):
    """Everything undo/redo must restore, as arrays."""
    edges, kinds = mesh._edges_both()
    return {
        "positions": mesh.positions,
        "face_sizes": mesh.face_sizes,
        "face_indices": mesh.face_indices,
        "edges": edges,
        "edge_kinds": kinds,
        "poles": mesh.poles,
        "face_regions": mesh.face_regions,
    }


def assert_same_state(actual, expected, context=""):
    """Bit-identical equality of two snapshots (positions compared as bits,
    so -0.0 versus 0.0 or a changed last bit both fail)."""
    assert actual.keys() == expected.keys()
    for key in expected:
        a, e = actual[key], expected[key]
        assert a.dtype == e.dtype, f"{context}: {key} dtype {a.dtype} != {e.dtype}"
        assert a.shape == e.shape, f"{context}: {key} shape {a.shape} != {e.shape}"
        if a.dtype == np.float64:
            assert np.array_equal(a.view(np.uint64), e.view(np.uint64)), f"{context}: {key} bits differ"
        assert np.array_equal(a, e), f"{context}: {key} differs"


def node_degrees(mesh):
    """The degree of every skeleton node, counted from the arcs."""
    arcs = mesh.skeleton_arcs
    return np.bincount(arcs.reshape(-1), minlength=mesh.counts.skeleton_nodes)


FIXTURES = {
    "capsule": lambda: pamesh.capsule(),
    "capsule 1x5": lambda: pamesh.capsule(rib_loops=1, spines=5),
    "capsule 6x3": lambda: pamesh.capsule(rib_loops=6, spines=3, radius=0.5, length=7.0),
    "torus": lambda: pamesh.torus(),
    "torus along z": lambda: pamesh.torus(5, 7, ribs_around_tube=False),
    "octahedron": lambda: pamesh.octahedron(),
    "octahedron x": lambda: pamesh.octahedron(size=2.0, pole_axis=0),
    "junction": lambda: pamesh.junction(),
    "junction 1x1": lambda: pamesh.junction(arc_vertices=1, loops_per_branch=1),
}
"""A factory for every fixture, with default and non-default options."""
