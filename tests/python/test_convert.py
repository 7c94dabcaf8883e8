"""Triangle mesh -> PAM conversion (§4) and the scalar fields, from Python.

The inputs are the library's built-in creature at low resolution (a few
thousand triangles), so every conversion takes a fraction of a second.
"""

import inspect
import os
import signal
import threading
import time

import numpy as np
import pytest

import pamesh
from pamesh import capi

LEGS = 4
RESOLUTION = 32
SLICES = 40
STAGES = ["field", "embed", "front", "dual", "validate", "report"]


@pytest.fixture(scope="module")
def creature():
    return pamesh.example_creature(legs=LEGS, resolution=RESOLUTION)


@pytest.fixture(scope="module")
def auto_result(creature):
    positions, triangles, _ = creature
    return pamesh.convert(positions, triangles, slices=SLICES)


def nearest_vertex(positions, point):
    return int(np.argmin(np.linalg.norm(positions - point, axis=1)))


def state(mesh):
    return mesh.positions, mesh.face_sizes, mesh.face_indices


def assert_same_mesh(a, b):
    for x, y in zip(state(a), state(b)):
        assert x.dtype == y.dtype and x.shape == y.shape
        assert np.array_equal(x, y)


# --- the built-in example ------------------------------------------------------------


def test_example_creature_is_a_closed_triangle_mesh_with_its_tips():
    positions, triangles, tips = pamesh.example_creature(legs=3, resolution=24)
    assert positions.dtype == np.float64 and positions.ndim == 2 and positions.shape[1] == 3
    assert triangles.dtype == np.int64 and triangles.ndim == 2 and triangles.shape[1] == 3
    assert tips.shape == (3 + 2, 3) and tips.dtype == np.float64
    assert len(triangles) > 1000 and int(triangles.max()) == len(positions) - 1
    # Closed and consistently oriented: every directed edge once, and its
    # reverse once.
    directed = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    keys = directed[:, 0].astype(np.int64) * len(positions) + directed[:, 1]
    reverse = directed[:, 1].astype(np.int64) * len(positions) + directed[:, 0]
    assert len(np.unique(keys)) == len(keys)
    assert np.array_equal(np.sort(keys), np.sort(reverse))
    # The tips lie on the surface (within a grid cell or so).
    extent = np.linalg.norm(positions.max(axis=0) - positions.min(axis=0))
    for tip in tips:
        assert np.linalg.norm(positions - tip, axis=1).min() < 0.05 * extent
    # More resolution, more triangles; no legs, two tips.
    assert len(pamesh.example_creature(legs=3, resolution=32)[1]) > len(triangles)
    assert pamesh.example_creature(legs=0, resolution=24)[2].shape == (2, 3)


def test_example_creature_rejects_options_out_of_range():
    with pytest.raises(pamesh.InvalidArgumentError, match="legs"):
        pamesh.example_creature(legs=9, resolution=24)
    with pytest.raises(pamesh.InvalidArgumentError, match="resolution"):
        pamesh.example_creature(legs=2, resolution=4)
    with pytest.raises(ValueError):
        pamesh.example_creature(legs=-1)


# --- automatic conversion ---------------------------------------------------------------


@pytest.mark.parametrize("legs", [0, 2, LEGS])
def test_auto_conversion_gives_a_valid_pam_with_a_pole_per_tip(legs):
    positions, triangles, tips = pamesh.example_creature(legs=legs, resolution=RESOLUTION)
    mesh, report = pamesh.convert(positions, triangles, slices=SLICES)
    assert isinstance(mesh, pamesh.Mesh)
    assert mesh.validate() is None
    counts = mesh.counts
    assert report["poles"] == legs + 2 == counts.poles
    assert report["faces"] == counts.faces == len(mesh.faces)
    assert report["quads"] == counts.quads == int(np.count_nonzero(mesh.face_sizes == 4))
    assert report["triangles"] == counts.triangles
    assert report["regions"] == counts.regions
    assert report["skeleton_nodes"] == counts.skeleton_nodes
    assert report["triangles_in"] == len(triangles)
    assert report["components"] == 1 and report["genus"] == 0
    assert report["levels"] >= SLICES // 2
    # The surface is followed closely, and every tip got a pole.
    assert 0 < report["max_distance"] < 0.05 and 0 < report["rms_distance"] <= report["max_distance"]
    assert report["diagonal"] == pytest.approx(
        np.linalg.norm(positions.max(axis=0) - positions.min(axis=0))
    )
    poles = mesh.positions[mesh.poles]
    for tip in tips:
        assert np.linalg.norm(poles - tip, axis=1).min() < 0.08 * report["diagonal"]
    assert mesh.journal_info.undo_steps == 0


def test_report_has_every_field_of_the_c_record(auto_result):
    _, report = auto_result
    c_fields = {
        name for name, value in vars(capi.pam_convert_report).items()
        if isinstance(value, property) and name not in ("struct_size", "thisown")
    }
    assert list(report) == list(pamesh.REPORT_FIELDS)
    assert set(report) == c_fields
    # The double fields of pam_convert_report are floats, the others ints.
    floats = ("diagonal", "max_distance", "rms_distance", "field_seconds", "convert_seconds",
              "worst_scaled_jacobian")
    for name in floats:
        assert isinstance(report[name], float)
    assert all(isinstance(report[name], int) for name in report if name not in floats)
    assert report["field_seconds"] > 0 and report["convert_seconds"] > 0


def test_convert_file_takes_the_options_of_convert():
    # Their defaults (None: the library's) are checked in test_defaults.py.
    assert inspect.signature(pamesh.convert_file).parameters.keys() - {"path"} == \
        inspect.signature(pamesh.convert).parameters.keys() - {"positions", "triangles"}


def test_options_change_the_result(creature, auto_result):
    positions, triangles, _ = creature
    coarse, coarse_report = pamesh.convert(positions, triangles, slices=20, fit_tolerance=0,
                                           report_distance=False)
    assert coarse.validate() is None
    assert coarse_report["levels"] < auto_result[1]["levels"]
    assert coarse_report["max_distance"] == 0.0  # not measured
    fine_edge, _ = pamesh.convert(positions, triangles, slices=SLICES, target_edge=0.02,
                                  report_distance=False)
    assert fine_edge.validate() is None
    assert fine_edge.counts.faces > auto_result[0].counts.faces


# --- fields -----------------------------------------------------------------------------


def test_harmonic_constraints_fix_the_field_and_make_two_poles(creature):
    positions, triangles, tips = creature
    head = nearest_vertex(positions, tips[0])
    tail = nearest_vertex(positions, tips[1])
    constraints = {head: 1.0, tail: 0.0}
    mesh, report = pamesh.convert(positions, triangles, slices=SLICES, field="harmonic",
                                  constraints=constraints, report_distance=False)
    assert mesh.validate() is None
    # A harmonic field has no interior extrema: one pole at each constraint.
    assert report["poles"] == 2
    poles = mesh.positions[mesh.poles]
    for vertex in (head, tail):
        assert np.linalg.norm(poles - positions[vertex], axis=1).min() < 0.08 * report["diagonal"]

    f = pamesh.convert_field(positions, triangles, field="harmonic", constraints=constraints)
    assert f.shape == (len(positions),) and f.dtype == np.float64
    assert f[head] == 1.0 and f[tail] == 0.0
    assert f.min() >= -1e-9 and f.max() <= 1 + 1e-9
    # The same constraints as arrays, and through pam_field_compute_harmonic.
    as_arrays = pamesh.convert_field(positions, triangles, field=pamesh.FieldKind.HARMONIC,
                                     constraints=(np.array([head, tail]), [1.0, 0.0]))
    assert np.array_equal(as_arrays, f)
    assert np.allclose(pamesh.field_harmonic(positions, triangles, constraints), f, atol=1e-12)


def test_a_loop_constraint_gives_one_value_to_many_vertices(creature):
    positions, triangles, tips = creature
    head = nearest_vertex(positions, tips[0])
    tail = nearest_vertex(positions, tips[1])
    # A loop around the body between the front and the rear legs: the
    # vertices left of the plane x = 0.3 with an edge crossing it.
    left = positions[:, 0] < 0.3
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    loop = np.unique(edges[left[edges[:, 0]] & ~left[edges[:, 1]], 0])
    assert len(loop) > 10
    vertices = np.concatenate([[head, tail], loop])
    values = np.concatenate([[1.0, 0.0], np.full(len(loop), 0.5)])
    f = pamesh.field_harmonic(positions, triangles, (vertices, values))
    assert np.all(f[loop] == 0.5) and f[head] == 1.0 and f[tail] == 0.0
    # The head side lies above the loop's value, the tail side below.
    assert np.all(f[positions[:, 0] > 0.6] > 0.5) and np.all(f[positions[:, 0] < 0.0] < 0.5)
    mesh, report = pamesh.convert(positions, triangles, slices=SLICES, field="harmonic",
                                  constraints=(vertices, values), report_distance=False)
    assert mesh.validate() is None and report["poles"] == 2


def test_a_plateau_cannot_be_sliced(creature):
    positions, triangles, _ = creature
    x = positions[:, 0]
    plateau = np.maximum(x, np.median(x))  # constant on half the creature
    with pytest.raises(pamesh.ConversionFailedError, match="degenerate critical point") as info:
        pamesh.convert(positions, triangles, slices=SLICES, field="given", field_values=plateau)
    assert info.value.status == pamesh.Status.CONVERSION_FAILED == -14


def test_axis_field(creature):
    positions, triangles, _ = creature
    f = pamesh.convert_field(positions, triangles, field="axis", axis=(0, 2, 0))
    assert np.allclose(f, positions[:, 1], atol=1e-12)
    assert np.allclose(pamesh.field_coordinate(positions, (0, 2, 0)), positions[:, 1], atol=1e-12)
    diagonal = np.array([1.0, 1.0, 0.0])
    assert np.allclose(pamesh.field_coordinate(positions, diagonal),
                       positions @ diagonal / np.sqrt(2), atol=1e-12)
    mesh, report = pamesh.convert(positions, triangles, slices=SLICES, field="axis", axis=(0, 1, 0),
                                  report_distance=False)
    assert mesh.validate() is None
    assert report["poles"] >= 2
    # The lowest and highest vertices are extrema of the field: poles there.
    poles = mesh.positions[mesh.poles]
    for vertex in (int(np.argmin(positions[:, 1])), int(np.argmax(positions[:, 1]))):
        assert np.linalg.norm(poles - positions[vertex], axis=1).min() < 0.08 * report["diagonal"]


def test_given_field_round_trip_reproduces_the_automatic_conversion(creature, auto_result):
    positions, triangles, _ = creature
    f = pamesh.convert_field(positions, triangles)  # field="auto"
    assert f.shape == (len(positions),)
    assert f.min() == 0.0 and f.max() == 1.0
    mesh, report = pamesh.convert(positions, triangles, slices=SLICES, field="given", field_values=f)
    auto_mesh, auto_report = auto_result
    assert_same_mesh(mesh, auto_mesh)
    for name in pamesh.REPORT_FIELDS:
        if not name.endswith("seconds"):
            assert report[name] == auto_report[name], name
    # A given field's values are the field: the constraints get their values.
    vertices, values = pamesh.auto_constraints(positions, triangles)
    assert np.array_equal(f[vertices], values)


def test_auto_constraints_mark_one_root_and_the_other_tips(creature):
    positions, triangles, tips = creature
    vertices, values = pamesh.auto_constraints(positions, triangles)
    assert vertices.dtype == np.int64 and values.dtype == np.float64
    assert len(vertices) == len(values) == LEGS + 2
    assert len(np.unique(vertices)) == len(vertices)
    assert np.count_nonzero(values == 0.0) == 1 and np.count_nonzero(values == 1.0) == LEGS + 1
    extent = np.linalg.norm(positions.max(axis=0) - positions.min(axis=0))
    for tip in tips:
        assert np.linalg.norm(positions[vertices] - tip, axis=1).min() < 0.08 * extent
    # A persistence asks for the single-extremity finder: only the longest
    # protrusions survive a high one, each at one the default finder found.
    fewer, _ = pamesh.auto_constraints(positions, triangles, persistence=0.5)
    assert 2 <= len(fewer) < len(vertices)
    for v in fewer:
        assert np.linalg.norm(positions[vertices] - positions[v], axis=1).min() < 0.05 * extent


# --- progress and cancelling ---------------------------------------------------------------


def test_progress_reports_every_stage_in_order(creature):
    positions, triangles, _ = creature
    calls = []
    mesh, _ = pamesh.convert(positions, triangles, slices=SLICES,
                             progress=lambda stage, fraction: calls.append((stage, fraction)))
    assert mesh.validate() is None
    names = [stage for stage, _ in calls]
    assert set(names) <= set(STAGES)
    assert list(dict.fromkeys(names)) == STAGES  # first appearances in order
    assert calls[0] == ("field", 0.0) and calls[-1] == ("report", 1.0)
    assert all(isinstance(f, float) and 0.0 <= f <= 1.0 for _, f in calls)
    # Field first, validate and report last; embed/front/dual may repeat in
    # between (refits).
    # (the field stage may repeat: long steps call back at least every 20 ms)
    after_field = next(i for i, name in enumerate(names) if name != "field")
    assert after_field >= 2 and "field" not in names[after_field:]
    last_dual = len(names) - 1 - names[::-1].index("dual")
    assert set(names[last_dual + 1:]) == {"validate", "report"}

    # Without refits every stage comes once, in order.
    calls.clear()
    pamesh.convert(positions, triangles, slices=SLICES, fit_tolerance=0,
                   progress=lambda stage, fraction: calls.append((stage, fraction)))
    order = [STAGES.index(stage) for stage, _ in calls]
    assert order == sorted(order)


@pytest.mark.parametrize("stage", STAGES)
def test_returning_true_cancels(creature, stage):
    positions, triangles, _ = creature
    calls = []

    def progress(name, fraction):
        calls.append(name)
        return name == stage

    with pytest.raises(pamesh.CancelledError) as info:
        pamesh.convert(positions, triangles, slices=SLICES, progress=progress)
    assert info.value.status == pamesh.Status.CANCELLED
    assert "cancel" in info.value.message
    assert calls[-1] == stage and calls.count(stage) == 1  # not called again after cancelling


def test_falsy_results_do_not_cancel(creature):
    positions, triangles, _ = creature
    results = iter([None, False, 0, [], None] * 100)
    mesh, _ = pamesh.convert(positions, triangles, slices=SLICES, report_distance=False,
                             progress=lambda stage, fraction: next(results))
    assert mesh.validate() is None


def test_an_exception_in_the_callback_cancels_and_propagates(creature):
    positions, triangles, _ = creature

    class Stop(Exception):
        pass

    raised = Stop("from the callback")
    calls = []

    def progress(stage, fraction):
        calls.append(stage)
        if stage == "front":
            raise raised

    with pytest.raises(Stop) as info:
        pamesh.convert(positions, triangles, slices=SLICES, progress=progress)
    assert info.value is raised
    assert calls[-1] == "front" and calls.count("front") == 1
    # The traceback reaches into the callback.
    assert any(entry.name == "progress" for entry in info.traceback)
    # A callback whose result cannot be tested for truth fails the same way.

    class NoTruth:
        def __bool__(self):
            raise ZeroDivisionError("no truth value")

    with pytest.raises(ZeroDivisionError):
        pamesh.convert(positions, triangles, slices=SLICES, progress=lambda s, f: NoTruth())
    # Later calls work as before.
    assert pamesh.convert(positions, triangles, slices=SLICES, report_distance=False)[0].validate() is None


def test_ctrl_c_cancels_a_conversion_in_progress():
    # SIGINT while the library works: the trampoline runs the signal
    # handler, which raises; the conversion stops and the exception
    # propagates (with the default handler that is KeyboardInterrupt).
    positions, triangles, _ = pamesh.example_creature(legs=LEGS, resolution=80)

    class Interrupted(Exception):
        pass

    def handler(signum, frame):
        raise Interrupted()

    def interrupt_soon():
        time.sleep(0.02)
        os.kill(os.getpid(), signal.SIGINT)

    calls = []

    def progress(stage, fraction):
        if not calls:  # the conversion has started: interrupt it
            threading.Thread(target=interrupt_soon).start()
        calls.append(stage)

    previous = signal.signal(signal.SIGINT, handler)
    try:
        with pytest.raises(Interrupted):
            pamesh.convert(positions, triangles, progress=progress)
    finally:
        signal.signal(signal.SIGINT, previous)
    assert calls and calls[-1] != "report"  # it did not run to the end


def test_other_threads_run_while_a_conversion_works():
    # The conversion releases the GIL: the main thread keeps running while
    # another thread converts. Held, it would stall for the whole call.
    positions, triangles, _ = pamesh.example_creature(legs=LEGS, resolution=80)
    span = {}

    def work():
        span["start"] = time.perf_counter()
        pamesh.convert(positions, triangles)
        span["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    inside = [t for t in ticks if span["start"] <= t <= span["end"]]
    duration = span["end"] - span["start"]
    edges = [span["start"]] + inside + [span["end"]]
    longest_stall = max(b - a for a, b in zip(edges, edges[1:]))
    assert duration > 0.05  # long enough to tell
    assert longest_stall < 0.5 * duration, (longest_stall, duration)


def test_conversions_with_callbacks_in_parallel_threads(creature, auto_result):
    positions, triangles, _ = creature
    results, errors = {}, []

    def work(index):
        try:
            seen = []
            mesh, _ = pamesh.convert(positions, triangles, slices=SLICES,
                                     progress=lambda stage, fraction: seen.append(stage))
            results[index] = (state(mesh), seen[0], seen[-1])
        except Exception as error:  # pragma: no cover - reported below
            errors.append(error)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(3)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert errors == []
    expected = state(auto_result[0])
    assert sorted(results) == [0, 1, 2]
    for arrays, first, last in results.values():
        assert (first, last) == ("field", "report")
        assert all(np.array_equal(a, e) for a, e in zip(arrays, expected))


# --- bad input ------------------------------------------------------------------------------


def test_wrong_shapes_and_types_raise_clear_errors(creature):
    positions, triangles, _ = creature
    with pytest.raises(ValueError, match=r"positions must have shape \(n, 3\)"):
        pamesh.convert(positions[:, :2], triangles)
    with pytest.raises(TypeError, match="positions must hold real numbers"):
        pamesh.convert(positions.astype(str), triangles)
    with pytest.raises(TypeError, match="triangles must hold integers, not float64"):
        pamesh.convert(positions, triangles.astype(np.float64))
    with pytest.raises(ValueError, match=r"triangles must have shape \(m, 3\)"):
        pamesh.convert(positions, triangles.reshape(-1))
    with pytest.raises(ValueError, match=r"triangles must have shape \(m, 3\)"):
        pamesh.convert(positions, triangles[:, :2])
    with pytest.raises(pamesh.InvalidArgumentError, match="negative vertex index -1"):
        bad = triangles.astype(np.int64)
        bad[3, 1] = -1
        pamesh.convert(positions, bad)
    with pytest.raises(ValueError, match="field_values holds 10 values for"):
        pamesh.convert(positions, triangles, field="given", field_values=np.zeros(10))
    with pytest.raises(pamesh.InvalidArgumentError, match="needs field_values"):
        pamesh.convert(positions, triangles, field="given")
    with pytest.raises(ValueError, match="2 constraint vertices but 1 constraint values"):
        pamesh.convert(positions, triangles, field="harmonic", constraints=([0, 1], [0.0]))
    with pytest.raises(TypeError, match="constraints must be a dict"):
        pamesh.convert(positions, triangles, field="harmonic", constraints=5)
    with pytest.raises(ValueError, match="field='harmonic' only"):
        pamesh.convert(positions, triangles, constraints={0: 0.0, 1: 1.0})
    with pytest.raises(ValueError, match="field='given' only"):
        pamesh.convert(positions, triangles, field="axis", field_values=np.zeros(len(positions)))
    with pytest.raises(ValueError, match="field must be"):
        pamesh.convert(positions, triangles, field="geodesic")
    with pytest.raises(ValueError, match=r"axis must have shape \(3,\)"):
        pamesh.convert(positions, triangles, field="axis", axis=(0, 1))
    with pytest.raises(TypeError, match="progress must be None or callable"):
        pamesh.convert(positions, triangles, progress="yes")
    with pytest.raises(ValueError, match="slices"):
        pamesh.convert(positions, triangles, slices=-3)


def test_open_mesh_is_an_invalid_mesh(creature):
    positions, triangles, _ = creature
    with pytest.raises(pamesh.InvalidMeshError) as info:
        pamesh.convert(positions, triangles[1:], slices=SLICES)
    assert info.value.status == pamesh.Status.INVALID_MESH
    assert "open" in info.value.message
    flipped = triangles.copy()
    flipped[3] = flipped[3][::-1]
    with pytest.raises(pamesh.InvalidMeshError, match="orientation"):
        pamesh.convert(positions, flipped, slices=SLICES)


def test_nan_position_is_non_finite(creature):
    positions, triangles, _ = creature
    bad = positions.copy()
    bad[5, 1] = np.nan
    with pytest.raises(pamesh.NonFiniteError, match="vertex 5") as info:
        pamesh.convert(bad, triangles, slices=SLICES)
    assert "finite" in info.value.message
    with pytest.raises(pamesh.NonFiniteError):
        pamesh.field_coordinate(bad, (0, 1, 0))
    with pytest.raises(pamesh.NonFiniteError):
        pamesh.convert(positions, triangles, field="given",
                       field_values=np.where(np.arange(len(positions)) == 7, np.inf, 0.5))


def test_out_of_range_index_names_the_triangle(creature):
    positions, triangles, _ = creature
    bad = triangles.copy()
    bad[7, 2] = len(positions) + 3
    with pytest.raises(pamesh.InvalidArgumentError,
                       match=f"triangle 7 uses vertex {len(positions) + 3} of {len(positions)}"):
        pamesh.convert(positions, bad, slices=SLICES)
    with pytest.raises(pamesh.InvalidArgumentError, match="triangle 7"):
        pamesh.auto_constraints(positions, bad)
    with pytest.raises(pamesh.InvalidArgumentError):
        pamesh.field_harmonic(positions, triangles, {len(positions) + 1: 1.0, 0: 0.0})


def test_constant_or_underconstrained_fields_are_rejected(creature):
    positions, triangles, _ = creature
    with pytest.raises(pamesh.InvalidArgumentError, match="constant") as info:
        pamesh.convert(positions, triangles, slices=SLICES, field="given",
                       field_values=np.full(len(positions), 0.25))
    assert info.value.status == pamesh.Status.INVALID_ARGUMENT
    with pytest.raises(pamesh.InvalidArgumentError, match="constraint"):
        pamesh.convert(positions, triangles, slices=SLICES, field="harmonic")
    with pytest.raises(pamesh.InvalidArgumentError, match="same value"):
        pamesh.convert(positions, triangles, slices=SLICES, field="harmonic", constraints={0: 1.0, 9: 1.0})
    with pytest.raises(pamesh.InvalidArgumentError, match="two values"):
        pamesh.field_harmonic(positions, triangles, ([3, 3], [0.0, 1.0]))
    with pytest.raises(pamesh.InvalidArgumentError, match="axis"):
        pamesh.convert(positions, triangles, slices=SLICES, field="axis", axis=(0, 0, 0))
    with pytest.raises(pamesh.InvalidArgumentError, match="slices"):
        pamesh.convert(positions, triangles, slices=1)


# --- files ---------------------------------------------------------------------------------


def write_obj(path, positions, triangles):
    with open(path, "w") as out:
        for p in positions:
            out.write("v %r %r %r\n" % (float(p[0]), float(p[1]), float(p[2])))
        for t in triangles:
            out.write(f"f {t[0] + 1} {t[1] + 1} {t[2] + 1}\n")


def test_convert_file_reads_an_obj(tmp_path, creature, auto_result):
    positions, triangles, _ = creature
    path = tmp_path / "creature.obj"
    write_obj(path, positions, triangles)
    mesh, report = pamesh.convert_file(path, slices=SLICES)  # os.PathLike
    assert mesh.validate() is None
    assert report["poles"] == LEGS + 2 and report["triangles_in"] == len(triangles)
    assert_same_mesh(mesh, auto_result[0])
    mesh, _ = pamesh.convert_file(str(path), slices=SLICES, field="axis", report_distance=False)
    assert mesh.validate() is None
    with pytest.raises(pamesh.PamIOError):
        pamesh.convert_file(tmp_path / "missing.obj")
    with pytest.raises(pamesh.InvalidArgumentError, match="given"):
        pamesh.convert_file(path, field="given", field_values=np.zeros(len(positions)))
    open_path = tmp_path / "open.obj"
    write_obj(open_path, positions, triangles[1:])
    with pytest.raises(pamesh.InvalidMeshError):
        pamesh.convert_file(open_path, slices=SLICES)


# --- the C mirror -------------------------------------------------------------------------------


def test_capi_conversion_mirror(creature):
    positions, triangles, _ = creature
    triangles = triangles.astype(np.uint32)  # the C mirror takes pam.h's element type
    options = capi.pam_convert_options()
    capi.pam_convert_options_init(options)
    assert options.axis == (0.0, 1.0, 0.0)
    options.axis = [1, 0, 0]
    assert options.axis == (1.0, 0.0, 0.0)
    with pytest.raises(ValueError):
        options.axis = (1, 0)
    options.field = capi.PAM_FIELD_GIVEN
    options.field_values = np.zeros(3)
    report = capi.pam_convert_report()
    report.struct_size = 0
    with pytest.raises(ValueError, match="3 values for"):
        capi.pam_convert_run(report, positions, triangles, options)
    with pytest.raises(ValueError, match="pam_convert_run_file"):
        capi.pam_convert_run_file(report, "x.obj", options)
    options.field = capi.PAM_FIELD_HARMONIC
    options.field_values = None
    options.constraint_vertices = np.array([0, 1], dtype=np.uint32)
    options.constraint_values = np.array([0.0])
    with pytest.raises(ValueError, match="2 constraint_vertices but 1 constraint_values"):
        capi.pam_convert_run(report, positions, triangles, options)
    options.constraint_values = np.array([0.0, 1.0], dtype=np.float32)
    with pytest.raises(TypeError, match="float64"):
        capi.pam_convert_run(report, positions, triangles, options)
    options.constraint_values = np.array([0.0, 1.0])
    options.progress = 3
    with pytest.raises(TypeError, match="callable"):
        capi.pam_convert_run(report, positions, triangles, options)
    stages = []
    options.progress = lambda stage, fraction: stages.append(stage)
    options.slices = SLICES
    options.report_distance = 0
    status, handle = capi.pam_convert_run(report, positions, triangles, options)
    assert status == capi.PAM_OK
    try:
        assert report.struct_size > 0  # 0 became the module's size
        assert report.poles >= 2 and stages[0] == capi.PAM_CONVERT_FIELD
    finally:
        capi.pam_mesh_destroy(handle)
    options.progress = lambda stage, fraction: True
    assert capi.pam_convert_run(None, positions, triangles, options) == [capi.PAM_ERR_CANCELLED, None]

    # The creature's buffers: rows of 3, one short is too small; the tips
    # are checked against legs.
    status, vertices, count = capi.pam_example_create_creature(None, None, None, 2, 24)
    assert status == capi.PAM_OK
    out_positions = np.full((vertices, 3), -7.0)
    out_triangles = np.zeros((count, 3), dtype=np.uint32)
    short_positions = np.full((vertices - 1, 3), -7.0)
    short_triangles = np.zeros((count - 1, 3), dtype=np.uint32)
    status, _, _ = capi.pam_example_create_creature(short_positions, out_triangles, None, 2, 24)
    assert status == capi.PAM_ERR_BUFFER_TOO_SMALL
    assert np.all(short_positions == -7.0)  # nothing written
    status, _, _ = capi.pam_example_create_creature(out_positions, short_triangles, None, 2, 24)
    assert status == capi.PAM_ERR_BUFFER_TOO_SMALL
    assert capi.pam_example_create_creature(out_positions, out_triangles, None, 2, 24) == [capi.PAM_OK, vertices, count]
    assert np.all(out_positions != -7.0) and int(out_triangles.max()) == vertices - 1
    with pytest.raises(ValueError, match="multiple of 3"):
        capi.pam_example_create_creature(np.empty(3 * vertices + 1), None, None, 2, 24)
    with pytest.raises(ValueError, match="legs \\+ 2 = 4"):
        capi.pam_example_create_creature(None, None, np.empty((3, 3)), 2, 24)
