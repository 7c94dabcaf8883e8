"""Progress: the fractions long calls report (recorded through a callback),
the tqdm bars of progress=True, and cancelling from the callback."""

import os
import pathlib

import numpy as np
import pytest

import pamesh

DATA = pathlib.Path(os.environ.get("PAMESH_DATA", pathlib.Path(__file__).resolve().parents[2].parent / "shared" / "data"))
ARMADILLO = DATA / "armadillo_29170_odedstein.obj"


def stage_runs(record):
    """[(stage, [fractions])] for each run of consecutive reports of one stage."""
    runs = []
    for stage, fraction in record:
        if not runs or runs[-1][0] != stage:
            runs.append((stage, []))
        runs[-1][1].append(fraction)
    return runs


def check_runs_rise(runs):
    for stage, fractions in runs:
        assert all(0.0 <= f <= 1.0 for f in fractions), (stage, fractions)
        assert all(b >= a for a, b in zip(fractions, fractions[1:])), (stage, fractions)


def test_conversion_fractions_rise_within_every_stage(creature):
    record = []
    pamesh.convert(*creature, slices=40, progress=lambda stage, f: record.append((stage, f)))
    runs = stage_runs(record)
    stages = [stage for stage, _ in runs]
    assert stages[0] == "field" and stages[-1] == "report"
    assert set(stages) <= {s.name.lower() for s in pamesh.ConvertStage}
    check_runs_rise(runs)
    assert runs[-1][1][-1] == 1.0


def test_progress_true_draws_a_bar_per_stage(creature, capsys):
    pamesh.convert(*creature, slices=40, progress=True)
    err = capsys.readouterr().err
    assert "field" in err and "report" in err and "%" in err


@pytest.mark.parametrize("call", ["refit", "subdivide_polar"])
def test_refit_and_subdivision_report_fractions_to_one(pam, call):
    record = []
    getattr(pam, call)(progress=lambda stage, f: record.append((stage, f)))
    runs = stage_runs(record)
    assert [stage for stage, _ in runs] == [{"refit": "refit", "subdivide_polar": "subdivide"}[call]]
    check_runs_rise(runs)
    assert runs[0][1][0] == 0.0 and runs[0][1][-1] == 1.0


@pytest.mark.parametrize("call", ["refit", "subdivide_polar"])
def test_cancelling_refit_or_subdivision_changes_nothing(pam, call):
    before, counts = pam.positions.copy(), pam.counts
    with pytest.raises(pamesh.CancelledError):
        getattr(pam, call)(progress=lambda stage, f: True)
    np.testing.assert_array_equal(pam.positions, before)
    assert pam.counts == counts

    class Stop(Exception):
        pass

    def stop(stage, fraction):
        raise Stop(stage)

    with pytest.raises(Stop):
        getattr(pam, call)(progress=stop)
    np.testing.assert_array_equal(pam.positions, before)
    with pytest.raises(TypeError, match="callable"):
        getattr(pam, call)(progress="yes")


def test_armadillo_fractions_reach_one_in_every_stage():
    if not ARMADILLO.is_file():
        pytest.skip(f"{ARMADILLO} is not there: the shared test data folder is absent")
    record = []
    pamesh.convert_file(ARMADILLO, progress=lambda stage, f: record.append((stage, f)))
    runs = stage_runs(record)
    check_runs_rise(runs)
    for stage, fractions in runs:
        assert fractions[0] == 0.0 and fractions[-1] == 1.0, (stage, fractions)
