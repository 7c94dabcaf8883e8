"""Blender, headless through the bpy wheel (Blender as a Python module): the
default glTF of a converted model imports as one closed piece, the skinned
one with bones named after their skeleton nodes, and the add-on in
python/blender runs every operator. Skips, saying why, where bpy cannot be
imported (it is published for one Python version at a time)."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

import pamesh

HERE = pathlib.Path(__file__).resolve().parent
ADDON = HERE.parents[1] / "python" / "blender"


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    probe = subprocess.run([sys.executable, "-c", "import bpy"], capture_output=True, text=True,
                           timeout=300)
    if probe.returncode != 0:
        last = (probe.stderr.strip().splitlines() or ["no message"])[-1]
        pytest.skip(f"bpy cannot be imported by {sys.executable} ({last}); "
                    "`pip install bpy` provides it for the Python version Blender uses")
    work = tmp_path_factory.mktemp("blender")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(pathlib.Path(pamesh.__file__).resolve().parents[1])] + env.get("PYTHONPATH", "").split(os.pathsep))
    run = subprocess.run([sys.executable, str(HERE / "blender_session.py"), str(ADDON), str(work)],
                         capture_output=True, text=True, timeout=1500, env=env)
    lines = [line for line in run.stdout.splitlines() if line.startswith("RESULT ")]
    assert run.returncode == 0 and lines, f"exit {run.returncode}\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}"
    return json.loads(lines[-1][len("RESULT "):])


def test_default_gltf_imports_as_one_closed_piece(session):
    g = session["gltf"]
    assert g["objects"] == 1
    assert g["vertices"] == g["pam_vertices"], "one vertex per PAM vertex: nothing split"
    assert g["parts"] == 1 and g["open_edges"] == 0
    assert g["colors"], "the skeleton-node colours come in as a colour attribute"


def test_skinned_gltf_bones_are_named_after_their_nodes(session):
    g = session["gltf_rig"]
    assert g["bones"] == g["expected"]
    assert any(name.startswith("root_") for name in g["bones"])
    assert all(name.rstrip("0123456789").removeprefix("root_") in ("pole", "loop", "junction")
               for name in g["bones"])
    assert g["parts"] == 1 and g["open_edges"] == 0


def test_sample_animation_bends_only_its_joints_branch(session):
    a = session["gltf_animation"]
    assert a["name"].startswith("bend_") and a["frames"][1] > a["frames"][0]
    assert a["moved"] > 0 and a["moved_outside"] == 0
    assert a["back_at_end"] < 1e-4


def test_addon_convert_refit_subdivide_simplify(session):
    c = session["convert"]
    assert c["result"] == ["FINISHED"] and c["valid"] and c["poles"] == 6
    assert c["quads"] > c["triangles"] > 0
    r = session["refit"]
    assert r["result"] == ["FINISHED"] and r["same_topology"] and r["moved"] > 0
    s = session["subdivide"]
    assert s["result"] == ["FINISHED"] and s["valid"] and 3 * s["before"] < s["after"] <= 4 * s["before"]
    s = session["simplify"]
    assert s["result"] == ["FINISHED"] and s["valid"] and s["after"] < s["before"]
    k = session["skeleton"]
    assert k["result"] == ["FINISHED"] and k["vertices"] == k["nodes"] and k["edges"] > 0


def test_addon_rig_weights_and_posing_moves_only_the_branch(session):
    r = session["rig"]
    assert r["result"] == ["FINISHED"] and r["bones"] == r["joints"] and r["groups_match_bones"]
    assert abs(r["weight_sum_min"] - 1) < 1e-5 and abs(r["weight_sum_max"] - 1) < 1e-5
    assert r["modifier"] == ["ARMATURE"]
    p = session["pose"]
    assert p["moved"] > 0 and p["moved"] < p["vertices"]
    assert p["moved_outside"] == 0, "a vertex outside the posed branch moved"
    assert p["unmoved_inside"] == 0, "a vertex weighted to the posed branch did not move"
