"""Selection benchmark (not a test): ~1M-vertex real mesh (igea.ply,
subdivided), volume lasso vs a vectorized numpy baseline, the public
scene.select (kernel + applying + recording the command) vs its kernel on
the same lasso, the log's bytes per selected element, surface lasso, BVH
build, one pick, flood fill over ~1M+ faces. Prints times and ratios.

    PYTHONPATH=build/pydev python bench/bench_selection.py [--vertices N]
"""
from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np
import trimesh

import openflipper as of
from openflipper import _core
from openflipper.selection import MatrixView

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data", "meshes")
W, H = 1280, 960
TARGETS = {"volume_lasso": 0.020, "surface_lasso": 0.060, "bvh_build": 0.5, "pick": 50e-6, "flood_fill": 0.200,
           "select_ratio": 1.3}


def numpy_volume_lasso(pts, view, poly):
    """The same kernel, vectorized numpy: project, then even-odd crossings per edge."""
    mvp = view.projection_matrix @ view.view_matrix
    h = pts @ mvp[:3, :3].T + mvp[:3, 3]
    w = pts @ mvp[3, :3] + mvp[3, 3]
    x = (h[:, 0] / w + 1) * 0.5 * W
    y = (1 - h[:, 1] / w) * 0.5 * H
    inside = np.zeros(len(pts), bool)
    for (ax, ay), (bx, by) in zip(poly, np.roll(poly, -1, axis=0)):
        if ay == by:
            continue
        inside ^= ((ay > y) != (by > y)) & (x < (bx - ax) * (y - ay) / (by - ay) + ax)
    return np.flatnonzero(inside & (w > 0))


def timed(fn, repeat=5):
    times = []
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vertices", type=int, default=1_000_000)
    args = ap.parse_args()
    src_scene = of.Scene()  # kept: a scene owns its objects
    src = src_scene.load(os.path.join(DATA, "igea.ply"), force_triangles=True)  # tristrips: our PLY reader
    v, f = np.asarray(src.points, float), np.asarray(src.faces)
    # Flood fill needs a crack-free mesh: one full subdivision (~1.07M faces).
    v1, f1 = trimesh.remesh.subdivide(v, f)
    while len(v) < args.vertices:
        # subdivide just enough faces (each split adds ~1.5 vertices per face)
        need = int((args.vertices - len(v)) / 1.5) + 1
        idx = None if need >= len(f) else np.arange(need)
        v, f = trimesh.remesh.subdivide(v, f, face_index=idx)
    s = of.Scene()
    m = s.add(of.TriangleMesh.from_arrays(v, f))
    print(f"mesh: igea.ply subdivided, {m.n_vertices} vertices, {m.n_faces} faces")
    lo, hi = v.min(0), v.max(0)
    c, d = (lo + hi) / 2, np.linalg.norm(hi - lo)
    cam = s.view(width=W, height=H).camera  # the package's camera math; no GL until a snapshot
    cam.look_at(c + np.array([0.2, 0.1, 1.0]) * 1.1 * d, c).perspective(45).set_near_far(0.05 * d, 5 * d)
    view = MatrixView(s, cam.view_matrix, cam.projection_matrix, W, H)
    vm, pm = view.view_matrix, view.projection_matrix
    ang = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    rad = 300 + 120 * np.sin(5 * ang)
    poly = np.c_[W / 2 + rad * np.cos(ang), H / 2 + rad * np.sin(ang)]

    results = {}
    # BVH build: a geometry update invalidates it; the next pick rebuilds.
    pick_t, _ = timed(lambda: view.pick(W / 2 + 0.5, H / 2 + 0.5), repeat=50)
    builds = []
    for _ in range(3):
        s.updated(m, _core.Update.GEOMETRY)
        t0 = time.perf_counter()
        view.pick(W / 2 + 0.5, H / 2 + 0.5)
        builds.append(time.perf_counter() - t0 - pick_t)
    results["bvh_build"] = statistics.median(builds)
    # one pick, through the C++ entry point (Python wrapper overhead shown separately)
    n = 2000
    t0 = time.perf_counter()
    for i in range(n):
        _core._pick(s, vm, pm, W, H, W / 2 + (i % 7), H / 2 + (i % 5))
    results["pick"] = (time.perf_counter() - t0) / n
    print(f"  (view.pick incl. Python wrapper: {pick_t * 1e6:.1f} us)")

    t_np, ref = timed(lambda: numpy_volume_lasso(v, view, poly))
    t_vl, got = timed(lambda: _core._compute_selection(m, "volume_lasso", "vertex", vm, pm, W, H, poly))
    assert len(np.setxor1d(ref, got)) <= 2, "volume lasso disagrees with numpy"
    results["volume_lasso"] = t_vl
    # The public call: the same lasso through scene.select, which applies the indices with the
    # selection plug-in and records the command (indices as an array, encoded only when written out).
    t_pub, pub = timed(lambda: s.select(m, "volume_lasso", "vertex", view=view, polygon=poly))
    assert np.array_equal(pub, got)
    command = s.commands()[-1]
    json_bytes = len(command.to_json_text())
    line_bytes = len(s.script_log()[-1])
    old_line_bytes = len(", ".join(map(str, got.tolist())))  # the old log's decimal index list
    results["select_ratio"] = t_pub / t_vl
    t_sl, vis = timed(lambda: _core._compute_selection(m, "surface_lasso", "vertex", vm, pm, W, H, poly))
    results["surface_lasso"] = t_sl
    m1 = s.add(of.TriangleMesh.from_arrays(v1, f1))
    m.visible = False
    t_ff, ff = timed(lambda: _core._compute_selection(m1, "flood_fill", "face", vm, pm, W, H, None,
                                                      (W / 2 + 0.5, H / 2 + 0.5), None, 90.0), repeat=3)
    print(f"  (flood fill mesh: {m1.n_faces} faces, crack-free)")
    results["flood_fill"] = t_ff

    print(f"volume lasso: {t_vl * 1e3:8.2f} ms ({len(got)} vertices), numpy {t_np * 1e3:.1f} ms, "
          f"ratio {t_np / t_vl:.1f}x (target <= 20 ms, >= 10x)")
    print(f"scene.select: {t_pub * 1e3:8.2f} ms, its kernel {t_vl * 1e3:.2f} ms, ratio {t_pub / t_vl:.2f} (target <= 1.3)")
    print(f"  log of that selection: {json_bytes} bytes of JSON, {line_bytes} of script line = "
          f"{json_bytes / len(got):.4f} / {line_bytes / len(got):.4f} bytes per selected element "
          f"(the old decimal list: {old_line_bytes / len(got):.2f})")
    print(f"surface lasso: {t_sl * 1e3:7.2f} ms ({len(vis)} visible)   (target <= 60 ms)")
    print(f"BVH build:    {results['bvh_build'] * 1e3:8.2f} ms                 (target <= 500 ms)")
    print(f"one pick:     {results['pick'] * 1e6:8.2f} us                 (target <= 50 us)")
    print(f"flood fill:   {t_ff * 1e3:8.2f} ms ({len(ff)} faces)  (target <= 200 ms)")
    for k, t in TARGETS.items():
        print(f"  {k:14s} {'ok' if results[k] <= t else 'OVER'}  ({results[k] / t:.2f} of budget)")
    print(f"cores: {os.cpu_count()}, load average: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
