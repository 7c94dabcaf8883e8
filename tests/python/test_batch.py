"""Batch work: `pamesh convert INPUT... --output-dir DIR -j N` and the
documented concurrent.futures recipe, on generated creatures."""

import concurrent.futures
import os
import pathlib
import subprocess

import numpy as np
import pytest

import pamesh

LEGS = (2, 3, 4)
OPTIONS = dict(slices=30, fit_tolerance=0, report_distance=False)


def _cli():
    configured = os.environ.get("PAMESH_CLI")
    if configured:
        return pathlib.Path(configured)
    return pathlib.Path(pamesh.__file__).resolve().parents[2] / "bin" / "pamesh"


def _write_obj(path, positions, triangles):
    with open(path, "w") as out:
        out.writelines(f"v {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n" for p in positions)
        out.writelines(f"f {t[0]} {t[1]} {t[2]}\n" for t in np.asarray(triangles) + 1)


@pytest.fixture(scope="module")
def creatures():
    return {legs: pamesh.example_creature(legs=legs, resolution=28)[:2] for legs in LEGS}


def test_threads_convert_in_parallel_as_they_would_one_by_one(creatures):
    def convert(legs):
        mesh, report = pamesh.convert(*creatures[legs], **OPTIONS)
        return legs, mesh, report

    alone = {legs: convert(legs)[1] for legs in LEGS}
    with concurrent.futures.ThreadPoolExecutor(max_workers=3) as pool:
        results = list(pool.map(convert, LEGS))
    for legs, mesh, report in results:
        assert report["poles"] == legs + 2
        assert mesh.faces == alone[legs].faces
        np.testing.assert_array_equal(mesh.positions, alone[legs].positions)


def test_cli_converts_many_inputs_with_workers(tmp_path, creatures):
    cli = _cli()
    if not cli.is_file():
        pytest.skip(f"no pamesh command-line tool at {cli} (set PAMESH_CLI to test one)")
    inputs = []
    for legs in LEGS:
        path = tmp_path / f"legs{legs}.obj"
        _write_obj(path, *creatures[legs])
        inputs.append(str(path))
    out = tmp_path / "out"
    out.mkdir()
    run = subprocess.run([str(cli), "convert", *inputs, "--output-dir", str(out), "-j", "2",
                          "--slices", "30"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert run.stdout.count(" -> ") == len(LEGS) and "converted 3 of 3 inputs" in run.stdout
    for legs in LEGS:
        mesh = pamesh.load(out / f"legs{legs}.obj")
        assert mesh.validate() is None and mesh.counts.poles == legs + 2

    # One bad input fails on its own: the others are still written, exit 1.
    for f in out.iterdir():
        f.unlink()
    run = subprocess.run([str(cli), "convert", inputs[0], str(tmp_path / "missing.obj"), inputs[1],
                          "--output-dir", str(out), "-j", "3"], capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 1 and "missing.obj" in run.stderr and "no such file" in run.stderr
    assert sorted(p.name for p in out.iterdir()) == ["legs2.obj", "legs3.obj"]

    # Usage errors: two inputs with one output name, a single-file option, -j alone.
    for args in ([inputs[0], inputs[0], "--output-dir", str(out)],
                 [inputs[0], "--output-dir", str(out), "--gltf", str(tmp_path / "x.glb")],
                 [inputs[0], str(tmp_path / "x.obj"), "-j", "2"],
                 ["creature", "--output-dir", str(out)]):
        run = subprocess.run([str(cli), "convert", *args], capture_output=True, text=True, timeout=60)
        assert run.returncode == 2, (args, run.stderr)
