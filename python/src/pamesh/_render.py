"""Pictures of a PAM: a PNG drawn with matplotlib (Agg, headless).

The mesh is seen in orthographic projection from a chosen elevation and
azimuth. Faces are coloured by region (hue by region id through the golden
ratio, as in the glTF export; polar caps paler than annular rings), shaded
by a headlight, drawn back to front; faces turned away are culled. The
rib edges (region borders) are drawn thin and dark, the line skeleton
(node barycentres joined by arcs) on top in black with white nodes, and
the poles as red dots where they face the viewer. matplotlib does all the
drawing (a PolyCollection and LineCollections on a Figure without pyplot,
so nothing global changes and no display is needed).
"""

from __future__ import annotations

import colorsys
import io
import os
from typing import Optional, Sequence, Tuple

import numpy as np

_INVERSE_PHI = 0.6180339887498949


def region_colors(region_kinds: np.ndarray) -> np.ndarray:
    """RGB in [0, 1] for every region: hue 0.13 + r / phi (mod 1), polar
    regions paler. (n, 3) float64."""
    r = np.arange(len(region_kinds))
    hue = np.mod(0.13 + _INVERSE_PHI * r, 1.0)
    polar = np.asarray(region_kinds) == 0
    out = np.empty((len(r), 3))
    for i in range(len(r)):
        out[i] = colorsys.hsv_to_rgb(hue[i], 0.35 if polar[i] else 0.75, 1.0 if polar[i] else 0.85)
    return out


_UP_AXES = {"x": (1, 2, 0), "y": (2, 0, 1), "z": (0, 1, 2)}


def _view_basis(elevation: float, azimuth: float, up_axis: str = "z") -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(right, up, towards-viewer) unit vectors; `up_axis` ("x", "y" or "z")
    is up, the azimuth turns about it from the axis after it (z up: from x)."""
    if up_axis not in _UP_AXES:
        raise ValueError(f"up must be 'x', 'y' or 'z', not {up_axis!r}")
    a_axis, b_axis, u_axis = (np.eye(3)[k] for k in _UP_AXES[up_axis])
    e, a = np.radians(elevation), np.radians(azimuth)
    toward = np.cos(e) * np.cos(a) * a_axis + np.cos(e) * np.sin(a) * b_axis + np.sin(e) * u_axis
    world_up = u_axis if abs(toward @ u_axis) < 0.999 else b_axis
    right = np.cross(world_up, toward)
    right /= np.linalg.norm(right)
    up = np.cross(toward, right)
    return right, up, toward


def show(mesh, **options) -> None:
    """Mesh.show: the picture inline where IPython displays (a notebook),
    otherwise in a matplotlib window (pyplot, the user's backend)."""
    data = render_png(mesh, **options)
    try:
        from IPython import get_ipython
        from IPython.display import Image, display
    except ImportError:
        get_ipython = None
    if get_ipython is not None and get_ipython() is not None:
        display(Image(data=data, format="png"))
        return
    from matplotlib import image as mpimg
    from matplotlib import pyplot

    figure = pyplot.figure()
    axes = figure.add_axes((0, 0, 1, 1))
    axes.imshow(mpimg.imread(io.BytesIO(data), format="png"))
    axes.set_axis_off()
    pyplot.show()


def render_png(mesh, path=None, *, size: Sequence[int] = (800, 600),
               view: Sequence[float] = (20.0, -60.0), up: str = "z", skeleton: bool = True,
               poles: bool = True,
               ribs: bool = False, background="#f2f2f2", title: Optional[str] = None) -> bytes:
    """See Mesh.render. Raises ValueError for a size below 16 pixels or a
    mesh without faces, ImportError without matplotlib."""
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.collections import LineCollection, PolyCollection
        from matplotlib.figure import Figure
    except ImportError:
        raise ImportError("Mesh.render needs matplotlib: pip install matplotlib") from None

    width, height = (int(v) for v in size)
    if width < 16 or height < 16:
        raise ValueError(f"size must be at least 16 x 16 pixels, not {width} x {height}")
    elevation, azimuth = (float(v) for v in view)

    positions = np.asarray(mesh.positions)
    sizes, indices = mesh._faces_both()
    if sizes.shape[0] == 0:
        raise ValueError("the mesh has no faces to render")
    sizes = sizes.astype(np.int64)
    indices = indices.astype(np.int64)
    # Faces as (f, 4) corner arrays, triangles repeating their last corner.
    starts = np.concatenate(([0], np.cumsum(sizes)[:-1]))
    corners = indices[starts[:, None] + np.minimum(np.arange(4), sizes[:, None] - 1)]

    right, up, toward = _view_basis(elevation, azimuth, up)
    centre = 0.5 * (positions.min(axis=0) + positions.max(axis=0))
    rel = positions - centre
    xy = np.stack((rel @ right, rel @ up), axis=1)
    depth = rel @ toward

    p = positions[corners]
    normals = np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 1])
    normals += np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]) * (sizes == 3)[:, None]
    lengths = np.linalg.norm(normals, axis=1)
    lengths[lengths == 0] = 1
    normals /= lengths[:, None]
    facing = normals @ toward
    visible = facing > 0
    order = np.flatnonzero(visible)
    order = order[np.argsort(depth[corners[order]].mean(axis=1), kind="stable")]

    regions = np.asarray(mesh.face_regions)
    base = region_colors(np.asarray(mesh.region_kinds))[regions]
    shade = 0.35 + 0.65 * np.clip(facing, 0, 1)
    colours = np.clip(base * shade[:, None], 0, 1)

    figure = Figure(figsize=(width / 100.0, height / 100.0), dpi=100, facecolor=background)
    FigureCanvasAgg(figure)
    axes = figure.add_axes((0, 0, 1, 1))
    axes.set_facecolor(background)
    axes.set_axis_off()
    axes.set_aspect("equal")
    polygons = xy[corners[order]]
    axes.add_collection(PolyCollection(polygons, facecolors=colours[order],
                                       edgecolors=colours[order], linewidths=0.3))
    if ribs:
        edges, kinds = mesh._edges_both()
        rib = edges[kinds == 0].astype(np.int64)
        vertex_visible = np.zeros(len(positions), bool)
        vertex_visible[corners[visible].reshape(-1)] = True
        keep = vertex_visible[rib].all(axis=1)
        axes.add_collection(LineCollection(xy[rib[keep]], colors=(0.1, 0.1, 0.1, 0.45),
                                           linewidths=0.5))
    if skeleton:
        nodes = np.asarray(mesh.skeleton_nodes)
        arcs = np.asarray(mesh.skeleton_arcs)
        if len(nodes):
            nxy = np.stack(((nodes - centre) @ right, (nodes - centre) @ up), axis=1)
            if len(arcs):
                axes.add_collection(LineCollection(nxy[arcs], colors="black", linewidths=1.6))
            axes.scatter(nxy[:, 0], nxy[:, 1], s=6, c="white", edgecolors="black",
                         linewidths=0.5, zorder=3)
    if poles:
        pole_ids = np.asarray(mesh.poles)
        if len(pole_ids):
            vertex_facing = np.zeros(len(positions))
            np.add.at(vertex_facing, corners.reshape(-1), np.repeat(facing, 4))
            shown = pole_ids[vertex_facing[pole_ids] > 0]
            axes.scatter(xy[shown, 0], xy[shown, 1], s=28, c="#d62728", edgecolors="white",
                         linewidths=0.8, zorder=4)
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    pad = 0.05 * max(hi - lo) + 1e-12
    axes.set_xlim(lo[0] - pad, hi[0] + pad)
    axes.set_ylim(lo[1] - pad, hi[1] + pad)
    if title:
        axes.set_title(title, fontsize=10, pad=-14)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=100, facecolor=background)
    data = buffer.getvalue()
    if path is not None:
        with open(os.fspath(path), "wb") as out:
            out.write(data)
    return data
