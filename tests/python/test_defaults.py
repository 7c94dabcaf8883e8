"""Option defaults are defined once, in libpam.

Every Python keyword option that one of pam.h's options structs holds
defaults to None, and None means the value pam_<x>_options_init put into
the struct. The tests read that struct through the mirror (pamesh.capi),
pass its values explicitly and check that the call without them behaves
the same; a third call with another value shows the option is used at
all, so the equality cannot hold by accident. A signature scan checks that
no public function writes a default of its own, except for the listed
parameters the C calls take as plain arguments (no struct, so no library
default to read).
"""

import inspect

import numpy as np

import pamesh
from pamesh import capi
from pam_helpers import assert_same_state, snapshot


def library_defaults(kind):
    """The pam_<kind>_options struct as pam_<kind>_options_init fills it."""
    options = getattr(capi, f"pam_{kind}_options")()
    getattr(capi, f"pam_{kind}_options_init")(options)
    return options


# Parameters passed to C as plain function arguments: pam.h defines no
# default for them, so the binding's default is the only one.
PLAIN_C_ARGUMENTS = {
    ("Mesh.octahedron", "size"),
    ("Mesh.octahedron", "pole_axis"),
    ("octahedron", "size"),
    ("octahedron", "pole_axis"),
    ("Mesh.branch", "radius"),
    ("Mesh.branch", "length"),
    ("branch", "radius"),
    ("branch", "length"),
    ("Mesh.refine_region", "t"),
    ("Mesh.refine_coregion", "t"),
    ("Mesh.attach_feature", "rotation"),
    ("Mesh.stitch_boundaries", "rotation"),
    ("example_creature", "legs"),
    ("example_creature", "resolution"),
    ("create_shape_from_touches", "depth"),  # 0: the view plane through the origin
}


def public_callables():
    """(name, callable) for every public function of pamesh and method of Mesh and Rig."""
    for name in pamesh.__all__:
        value = getattr(pamesh, name)
        if inspect.isfunction(value):
            yield name, value
    for cls in (pamesh.Mesh, pamesh.Rig):
        for name, value in vars(cls).items():
            if name.startswith("_") and name != "__init__":
                continue
            function = value.__func__ if isinstance(value, (classmethod, staticmethod)) else value
            if inspect.isfunction(function):
                yield f"{cls.__name__}.{name}", function


def test_no_default_is_written_in_python():
    literal = {}
    for qualified, function in public_callables():
        for parameter in inspect.signature(function).parameters.values():
            default = parameter.default
            if default is inspect.Parameter.empty or default is None:
                continue
            literal[(qualified, parameter.name)] = default
    assert set(literal) == PLAIN_C_ARGUMENTS, (
        "keyword defaults other than None (the library's default) outside the plain C arguments: "
        f"{sorted(set(literal) - PLAIN_C_ARGUMENTS)}; listed but gone: {sorted(PLAIN_C_ARGUMENTS - set(literal))}"
    )


def mesh_arrays(mesh):
    return mesh.positions, mesh.face_sizes, mesh.face_indices


def assert_same_arrays(a, b):
    for x, y in zip(a, b):
        assert x.shape == y.shape
        assert np.array_equal(x, y)


def differs(a, b):
    return any(x.shape != y.shape or not np.array_equal(x, y) for x, y in zip(a, b))


def test_fixture_defaults_are_the_librarys():
    o = library_defaults("capsule")
    with pamesh.capsule() as implicit, \
            pamesh.capsule(o.rib_loops, o.spines, o.radius, o.length) as explicit, \
            pamesh.capsule(rib_loops=o.rib_loops + 1) as other:
        assert_same_arrays(mesh_arrays(implicit), mesh_arrays(explicit))
        assert differs(mesh_arrays(implicit), mesh_arrays(other))
    o = library_defaults("torus")
    with pamesh.torus() as implicit, \
            pamesh.torus(o.major_segments, o.minor_segments, o.major_radius, o.minor_radius,
                         bool(o.ribs_around_tube)) as explicit, \
            pamesh.torus(ribs_around_tube=not o.ribs_around_tube) as other:
        assert_same_arrays(mesh_arrays(implicit), mesh_arrays(explicit))
        assert np.array_equal(implicit.edge_kinds, explicit.edge_kinds)
        assert not np.array_equal(implicit.edge_kinds, other.edge_kinds)
    o = library_defaults("junction")
    with pamesh.junction() as implicit, \
            pamesh.Mesh.junction(o.arc_vertices, o.loops_per_branch, o.branch_length, o.radius) as explicit, \
            pamesh.junction(radius=2 * o.radius) as other:
        assert_same_arrays(mesh_arrays(implicit), mesh_arrays(explicit))
        assert differs(mesh_arrays(implicit), mesh_arrays(other))


def test_validate_defaults_are_the_librarys():
    o = library_defaults("validate")

    def explicit(mesh):
        return mesh.validate(bool(o.check_positions), allow_rib_boundaries=bool(o.allow_rib_boundaries))

    # An open branch is a violation only when rib boundaries are not
    # allowed. (No mesh the library builds holds a NaN, so check_positions
    # has no observable effect here; it is passed as the struct gives it.)
    with pamesh.capsule() as mesh, pamesh.branch(3, 6) as feature:
        for m in (mesh, feature):
            assert repr(m.validate()) == repr(explicit(m))
        assert mesh.validate() is None
        assert (feature.validate() is None) == bool(o.allow_rib_boundaries)
        assert (feature.validate(allow_rib_boundaries=not o.allow_rib_boundaries) is None) != \
            bool(o.allow_rib_boundaries)


def test_simplify_defaults_are_the_librarys(pam):
    o = library_defaults("simplify")
    implicit, explicit, other = pam.clone(), pam.clone(), pam.clone()
    removed = implicit.simplify()
    assert removed > 0
    assert explicit.simplify(o.target_faces, o.max_removals, bool(o.regions), bool(o.coregions)) == removed
    assert_same_state(snapshot(implicit), snapshot(explicit))
    assert other.simplify(max_removals=1) == 1 != removed


def test_refit_defaults_are_the_librarys(pam):
    o = library_defaults("refit")
    implicit, explicit, other = pam.clone(), pam.clone(), pam.clone()
    implicit.refit()
    explicit.refit(iterations=o.iterations, step=o.step, keep_poles=bool(o.keep_poles),
                   fit_rounds=o.fit_rounds)
    other.refit(iterations=o.iterations + 1)
    # Bit for bit: the same options give the same floating-point operations.
    assert implicit.positions.tobytes() == explicit.positions.tobytes()
    assert implicit.positions.tobytes() != other.positions.tobytes()
    assert implicit.positions.tobytes() != pam.positions.tobytes()
    # The source passed explicitly is the kept one, with the same defaults.
    given = pam.clone()
    given.refit(*pam.source)
    assert given.positions.tobytes() == implicit.positions.tobytes()


def test_subdivide_defaults_are_the_librarys():
    o = library_defaults("subdivide")
    with pamesh.capsule() as implicit, pamesh.capsule() as explicit, pamesh.capsule() as other:
        implicit.subdivide_polar()
        explicit.subdivide_polar(levels=o.levels)
        other.subdivide_polar(levels=o.levels + 1)
        assert_same_state(snapshot(implicit), snapshot(explicit))
        assert other.counts.faces > implicit.counts.faces


def test_rig_defaults_are_the_librarys(pam):
    o = library_defaults("rig")
    assert o.root_vertex == capi.PAM_RIG_ROOT_CENTRE
    with pamesh.Rig(pam) as implicit, \
            pamesh.Rig(pam, straight_angle=o.straight_angle_degrees,
                       branch_collapses=o.branch_collapses) as explicit, \
            pamesh.Rig(pam, straight_angle=180.0) as straighter:
        assert np.array_equal(implicit.parents, explicit.parents)
        assert np.array_equal(implicit.nodes, explicit.nodes)
        assert np.array_equal(implicit.weights[1], explicit.weights[1])
        # At 180 degrees only exactly straight joints collapse: more joints stay.
        assert straighter.joint_count > implicit.joint_count


def test_quad_defaults_are_the_librarys(pam, tmp_path):
    o = library_defaults("quad")
    implicit = pam.quad_mesh()
    explicit = pam.quad_mesh(levels=o.catmull_clark_levels, limit=bool(o.limit_positions))
    assert_same_arrays(implicit, explicit)
    assert differs(implicit, pam.quad_mesh(levels=o.catmull_clark_levels + 1))
    pam.export_quads(tmp_path / "implicit.obj")
    pam.export_quads(tmp_path / "explicit.obj", o.catmull_clark_levels, bool(o.limit_positions))
    assert (tmp_path / "implicit.obj").read_bytes() == (tmp_path / "explicit.obj").read_bytes()


def test_gltf_defaults_are_the_librarys(pam, tmp_path):
    o = library_defaults("gltf")
    assert o.binary == -1  # by extension: the only value None can stand for
    pam.export_gltf(tmp_path / "implicit.glb")
    pam.export_gltf(tmp_path / "explicit.glb", region_colors=bool(o.region_colors))
    pam.export_gltf(tmp_path / "other.glb", region_colors=not o.region_colors)
    implicit = (tmp_path / "implicit.glb").read_bytes()
    assert implicit == (tmp_path / "explicit.glb").read_bytes()
    assert implicit != (tmp_path / "other.glb").read_bytes()
    assert implicit[:4] == b"glTF"  # binary, chosen by the extension


def test_convert_defaults_are_the_librarys(creature):
    o = library_defaults("convert")
    positions, triangles = creature
    explicit_options = dict(
        slices=o.slices, target_edge=o.target_edge, zero_level_samples=o.zero_level_samples,
        adaptive_sampling=bool(o.adaptive_sampling), surface_spacing=bool(o.surface_spacing),
        fit_tolerance=o.fit_tolerance, fit_rounds=o.fit_rounds, report_distance=bool(o.report_distance),
        field=pamesh.FieldKind(o.field), axis=o.axis, persistence=o.persistence,
    )
    implicit, implicit_report = pamesh.convert(positions, triangles)
    explicit, explicit_report = pamesh.convert(positions, triangles, **explicit_options)
    with implicit, explicit:
        assert_same_state(snapshot(implicit), snapshot(explicit))
    timing = {"field_seconds", "convert_seconds"}
    assert {k: v for k, v in implicit_report.items() if k not in timing} == \
        {k: v for k, v in explicit_report.items() if k not in timing}
    assert implicit_report["levels"] >= o.slices // 2  # the slices option reached the library
    fewer, fewer_report = pamesh.convert(positions, triangles, slices=o.slices // 2)
    with fewer:
        assert fewer_report["levels"] < implicit_report["levels"]
    # The field options alone, and the automatic constraints' persistence.
    assert np.array_equal(pamesh.convert_field(positions, triangles),
                          pamesh.convert_field(positions, triangles, field=explicit_options["field"],
                                               axis=o.axis, persistence=o.persistence))
    assert_same_arrays(pamesh.auto_constraints(positions, triangles),
                       pamesh.auto_constraints(positions, triangles, persistence=o.persistence))

