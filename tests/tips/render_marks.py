#!/usr/bin/env python3
"""Pictures of the hand-marked protrusion tips (tests/tips/shared_tips.txt).

For every mesh named in the marks file, renders three orthographic views
(front, side, top: the model's own axes) of the shaded surface with each
marked vertex as a labelled dot: filled red where the vertex faces the
viewer, an open grey ring where it faces away (behind the surface). Saves
tests/tips/pictures/<mesh stem>.png (small: a 64-colour palette, about 40 KB).

Usage: render_marks.py [--data DIR] [--marks FILE] [--out DIR] [--found FILE] [mesh ...]
--found FILE (same format, e.g. written by `bench_tips --dump FILE`) adds the
finder's tips as blue crosses, to check them against the marks.
The data directory defaults to ../shared/data beside the repository (the
tests' path) or $PAMESH_DATA. Needs numpy, matplotlib and Pillow.
"""
import argparse
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def load_mesh(path):
    """Vertices (n x 3) and triangles (m x 3, fans of polygons) of an OBJ or OFF
    file, vertex ids as in the file (0-based), like pamesh's reader."""
    verts, faces = [], []
    if path.endswith(".off"):
        with open(path) as f:
            words = [w for line in f for w in line.split("#")[0].split()]
        assert words[0] == "OFF"
        nv, nf = int(words[1]), int(words[2])
        k = 4
        for _ in range(nv):
            verts.append([float(w) for w in words[k:k + 3]])
            k += 3
        for _ in range(nf):
            n = int(words[k])
            faces.append([int(w) for w in words[k + 1:k + 1 + n]])
            k += 1 + n
    else:
        with open(path) as f:
            for line in f:
                w = line.split()
                if not w:
                    continue
                if w[0] == "v":
                    verts.append([float(x) for x in w[1:4]])
                elif w[0] == "f":
                    faces.append([int(x.split("/")[0]) - 1 for x in w[1:]])
    tris = [[p[0], p[i], p[i + 1]] for p in faces for i in range(1, len(p) - 1)]
    return np.array(verts), np.array(tris, dtype=np.int64)


def vertex_normals(v, t):
    fn = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
    n = np.zeros_like(v)
    for c in range(3):
        np.add.at(n, t[:, c], fn)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)


def read_marks(path):
    marks = {}
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if not line:
                continue
            w = line.split()
            marks.setdefault(w[0], []).append((int(w[1]), " ".join(w[2:])))
    return marks


# View directions (towards the viewer) and the screen's up axis.
VIEWS = [("front +z", np.array([0, 0, 1.0]), np.array([0, 1.0, 0])),
         ("side +x", np.array([1.0, 0, 0]), np.array([0, 1.0, 0])),
         ("top +y", np.array([0, 1.0, 0]), np.array([0, 0, -1.0]))]


def draw_view(ax, v, t, marks, toward, up, title, found=()):
    right = np.cross(up, toward)
    x, y, depth = v @ right, v @ up, v @ toward
    fn = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
    fn /= np.maximum(np.linalg.norm(fn, axis=1, keepdims=True), 1e-30)
    facing = fn @ toward > 0
    tt = t[facing]
    order = np.argsort(depth[tt].mean(axis=1))  # painter's order: far first
    tt = tt[order]
    light = np.clip(fn[facing][order] @ (toward + 0.4 * up + 0.3 * right) / 1.17, 0, 1)
    colours = np.outer(0.25 + 0.7 * light, [0.85, 0.85, 0.9])
    polys = np.stack([x[tt], y[tt]], axis=-1)
    ax.add_collection(PolyCollection(polys, facecolors=colours, edgecolors="none", antialiased=False))
    n = vertex_normals(v, t)
    span = max(np.ptp(x), np.ptp(y))
    for vid, label in marks:
        seen = n[vid] @ toward > -0.2
        ax.plot(x[vid], y[vid], "o", ms=5 if seen else 6, mfc="red" if seen else "none",
                mec="red" if seen else "0.45", mew=1.2)
        ax.annotate(label, (x[vid], y[vid]), xytext=(3, 3), textcoords="offset points", fontsize=6,
                    color="darkred" if seen else "0.4")
    for vid, label in found:
        seen = n[vid] @ toward > -0.2
        ax.plot(x[vid], y[vid], "x" if seen else "+", ms=7, mec="blue" if seen else "0.55", mew=1.5)
    ax.set_xlim(x.min() - 0.05 * span, x.max() + 0.05 * span)
    ax.set_ylim(y.min() - 0.05 * span, y.max() + 0.05 * span)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=7)
    ax.axis("off")


def render(mesh_path, marks, out_path, size=(10.5, 3.7), found=()):
    v, t = load_mesh(mesh_path)
    fig, axes = plt.subplots(1, 3, figsize=size, dpi=80)
    for ax, (title, toward, up) in zip(axes, VIEWS):
        draw_view(ax, v, t, marks, toward, up, title, found)
    title = f"{os.path.basename(mesh_path)}: {len(marks)} marked tips"
    if found:
        title += f" (red), {len(found)} found by the finder (blue crosses)"
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    fig.savefig(out_path, dpi=80)
    plt.close(fig)
    # A 64-colour palette keeps each picture well under 100 KB.
    from PIL import Image
    Image.open(out_path).convert("RGB").quantize(64).save(out_path, optimize=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default=os.environ.get("PAMESH_DATA", os.path.join(REPO, "..", "shared", "data")))
    ap.add_argument("--marks", default=os.path.join(HERE, "shared_tips.txt"))
    ap.add_argument("--out", default=os.path.join(HERE, "pictures"))
    ap.add_argument("--found", help="a second marks file (bench_tips --dump): drawn as blue crosses; "
                    "the pictures then go to --out, by default the working directory")
    ap.add_argument("meshes", nargs="*")
    a = ap.parse_args()
    marks = read_marks(a.marks)
    found = read_marks(a.found) if a.found else {}
    if a.found and a.out == os.path.join(HERE, "pictures"):
        a.out = os.getcwd()  # the committed pictures show the marks alone
    os.makedirs(a.out, exist_ok=True)
    for name, m in sorted(marks.items()):
        if a.meshes and name not in a.meshes:
            continue
        path = os.path.join(a.data, name)
        if not os.path.exists(path):
            print(f"{name}: skipped, not in {a.data}", file=sys.stderr)
            continue
        out = os.path.join(a.out, os.path.splitext(name)[0] + ".png")
        render(path, m, out, found=found.get(name, ()))
        print(out, os.path.getsize(out), "bytes")


if __name__ == "__main__":
    main()
