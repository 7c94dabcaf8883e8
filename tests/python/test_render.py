"""Pictures: Mesh.render, the notebook repr and `pamesh render`, each read
back and checked (size, background, the model's region colours, poles)."""

import colorsys
import io
import os
import pathlib
import subprocess

import numpy as np
import pytest

import pamesh

pytest.importorskip("matplotlib", reason="matplotlib is not installed (pip install matplotlib)")
from matplotlib import image as mpimg  # noqa: E402

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def read_png(data):
    """(h, w, 3) floats in [0, 1] from PNG bytes."""
    assert data[:8] == PNG_SIGNATURE
    pixels = mpimg.imread(io.BytesIO(data), format="png")
    return pixels[..., :3]


def hue_bins(pixels, background):
    """The 12-bin hues of saturated pixels that are not the background."""
    flat = pixels.reshape(-1, 3)
    model = flat[np.abs(flat - background).max(axis=1) > 0.05]
    bins = set()
    for r, g, b in model[:: max(1, len(model) // 4000)]:
        h, s, v = colorsys.rgb_to_hsv(r, g, b)
        if s > 0.3 and v > 0.2:
            bins.add(int(h * 12) % 12)
    return bins, len(model) / len(flat)


def red_pixels(pixels):
    """Pixels of the pole marker colour (#d62728)."""
    target = np.array([0xD6, 0x27, 0x28]) / 255.0
    return int((np.abs(pixels - target).max(axis=2) < 0.04).sum())


def test_render_colours_regions_marks_poles_and_draws_the_skeleton(pam, tmp_path):
    path = tmp_path / "pam.png"
    data = pam.render(path, size=(400, 300))
    assert path.read_bytes() == data
    pixels = read_png(data)
    assert pixels.shape == (300, 400, 3)
    background = pixels[0, 0]
    np.testing.assert_allclose(background, np.array([0xF2, 0xF2, 0xF2]) / 255.0, atol=0.01)
    bins, cover = hue_bins(pixels, background)
    assert 0.1 < cover < 0.9, "the model should fill part of the picture, not all of it"
    assert len(bins) >= 6, f"region colours should span the hues, saw bins {sorted(bins)}"
    assert red_pixels(pixels) > 10, "the poles should be marked"
    black = int((pixels.max(axis=2) < 0.08).sum())
    assert black > 50, "the skeleton should be drawn"

    plain = read_png(pam.render(size=(400, 300), skeleton=False, poles=False))
    assert red_pixels(plain) == 0
    assert int((plain.max(axis=2) < 0.08).sum()) < black
    # Another view is another picture.
    assert not np.array_equal(read_png(pam.render(size=(400, 300), view=(80, 0))), pixels)


def test_render_checks_its_options(pam):
    with pytest.raises(ValueError, match="16"):
        pam.render(size=(8, 8))
    with pytest.raises(TypeError):
        pam.render(colour="red")
    with pytest.raises(ValueError, match="up"):
        pam.render(up="w")
    # Another up axis is another picture; z is the default.
    small = dict(size=(120, 90))
    assert pam.render(up="z", **small) == pam.render(**small)
    assert pam.render(up="y", **small) != pam.render(**small)


def test_notebook_repr_is_a_png():
    with pamesh.junction() as m:
        data = m._repr_png_()
        assert read_png(data).shape == (360, 480, 3)
    assert m._repr_png_() is None  # closed


def test_show_displays_the_picture_in_ipython(monkeypatch):
    ipython = pytest.importorskip("IPython", reason="IPython is not installed")
    from IPython import display as ipython_display

    shown = []
    monkeypatch.setattr(ipython, "get_ipython", lambda: object())
    monkeypatch.setattr(ipython_display, "display", lambda obj: shown.append(obj))
    with pamesh.capsule() as m:
        m.show(size=(200, 150))
    (image,) = shown
    assert read_png(image.data).shape == (150, 200, 3)


def _cli():
    configured = os.environ.get("PAMESH_CLI")
    if configured:
        return pathlib.Path(configured)
    # A build tree: <build>/python/pamesh/__init__.py and <build>/bin/pamesh.
    return pathlib.Path(pamesh.__file__).resolve().parents[2] / "bin" / "pamesh"


def _write_triangle_obj(path, positions, triangles):
    with open(path, "w") as out:
        for p in positions:
            out.write(f"v {p[0]:.17g} {p[1]:.17g} {p[2]:.17g}\n")
        for t in np.asarray(triangles) + 1:
            out.write(f"f {t[0]} {t[1]} {t[2]}\n")


def test_cli_render_of_a_pam_and_of_a_triangle_mesh(tmp_path, creature):
    cli = _cli()
    if not cli.is_file():
        pytest.skip(f"no pamesh command-line tool at {cli} (set PAMESH_CLI to test one)")
    pam_file = tmp_path / "capsule.obj"
    pamesh.capsule(rib_loops=5, spines=10).save(pam_file)
    triangle_file = tmp_path / "creature.obj"
    _write_triangle_obj(triangle_file, *creature)
    for source, converted in ((pam_file, False), (triangle_file, True)):
        out = tmp_path / (source.stem + ".png")
        run = subprocess.run([str(cli), "render", str(source), str(out), "--width", "320",
                              "--height", "240"], capture_output=True, text=True, timeout=300)
        assert run.returncode == 0, run.stderr
        assert ("converting" in run.stdout) == converted
        pixels = read_png(out.read_bytes())
        assert pixels.shape == (240, 320, 3)
        bins, cover = hue_bins(pixels, pixels[0, 0])
        assert 0.05 < cover < 0.9
        assert len(bins) >= 4, sorted(bins)
        assert red_pixels(pixels) > 10
    run = subprocess.run([str(cli), "render", str(tmp_path / "missing.obj"), str(tmp_path / "m.png")],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 1 and "no such file" in run.stderr
    assert not (tmp_path / "m.png").exists()
    run = subprocess.run([str(cli), "render", str(pam_file), str(tmp_path / "m.jpg")],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
