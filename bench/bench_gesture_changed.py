"""bench/bench_gesture_changed — the §6 gestures' per-frame path through the
C ABI (pam.h "Gestures"), as an app drives it: one brush update
(pam_gesture_update_amount) and the changed-vertex query with positions and
normals (pam_gesture_get_changed into preallocated buffers), on two tubes of
the same sampling (32 spines, loop spacing 0.2) but 40 times apart in size,
so the brush touches the same number of vertices. Issue #13's goal: the
query costs O(changed), independent of the mesh. The baselines measured in
the same run are the whole-mesh reads an app would otherwise re-upload:
pam_mesh_get_positions and pam_mesh_get_render_buffer (O(V + F)). Times are
medians of wall-clock per call, including the Python call overhead (about a
microsecond), over `runs` calls.

Usage: PYTHONPATH=<build>/python python3 bench/bench_gesture_changed.py [runs]
"""

import statistics
import sys
import time

import numpy as np

import pamesh
from pamesh import capi


def median_us(call, runs):
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        call()
        times.append(time.perf_counter() - t)
    return 1e6 * statistics.median(times)


def measure(rib_loops, runs):
    mesh = pamesh.capsule(rib_loops=rib_loops, spines=32, radius=1.0, length=0.2 * (rib_loops - 1))
    centre = pamesh.nearest_vertex(mesh, (1.0, 0.0, 0.0))
    g = pamesh.brush_at(mesh, centre, 1.0, "displace")
    h = g._h
    amounts = [0.1, 0.2]
    k = [0]

    def update():
        k[0] ^= 1
        capi.pam_gesture_update_amount(h, amounts[k[0]])

    update()
    status, n, _ = capi.pam_gesture_get_changed(None, None, None, h, 0)
    ids = np.empty(n, dtype=np.uint32)
    pos = np.empty((n, 3))
    nrm = np.empty((n, 3))
    vertices = mesh.counts.vertices
    all_pos = np.empty((vertices, 3))
    status, nt, nv = capi.pam_mesh_get_render_buffer(None, None, None, mesh._h)
    tri = np.empty((nt, 3), dtype=np.uint32)
    rn = np.empty((nv, 3))
    rc = np.empty((nv, 3))
    figures = {
        "update": median_us(update, runs),
        "changed": median_us(lambda: capi.pam_gesture_get_changed(ids, pos, nrm, h, 0), runs),
        "positions": median_us(lambda: capi.pam_mesh_get_positions(all_pos, mesh._h), runs),
        "render": median_us(lambda: capi.pam_mesh_get_render_buffer(tri, rn, rc, mesh._h), max(5, runs // 20)),
    }
    g.cancel()
    g.close()
    return vertices, n, figures


def main():
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 2001
    rows = [measure(101, runs), measure(4001, runs)]
    print("bench_gesture_changed: brush of radius 1 on tubes of 32 spines, loop spacing 0.2 (median per call, us)")
    print(f"{'vertices':>9} {'changed':>8} {'update':>9} {'get_changed':>12} {'get_positions':>14} {'render_buffer':>14}")
    for vertices, n, f in rows:
        print(f"{vertices:>9} {n:>8} {f['update']:>9.1f} {f['changed']:>12.1f} {f['positions']:>14.1f} "
              f"{f['render']:>14.1f}")
    (v0, n0, f0), (v1, n1, f1) = rows
    print(f"mesh {v1 / v0:.0f}x larger, same changed count ({n0} vs {n1}): get_changed x{f1['changed'] / f0['changed']:.2f}, "
          f"update x{f1['update'] / f0['update']:.2f}; the whole-mesh baselines x{f1['positions'] / f0['positions']:.1f} "
          f"(positions), x{f1['render'] / f0['render']:.1f} (render buffer)  goal: get_changed independent of V")


if __name__ == "__main__":
    main()
