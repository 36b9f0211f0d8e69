"""Rendering benchmark, second part (not a test): prints ratios.

    PYTHONPATH=build/pydev python bench/bench_render2.py [--tris 1000000] [--points 2000000] [--size 800x600] [--repeat 5]

(1) dual depth peeling, 4 peel passes forced (plus its depth pass), of a frame of --tris triangles of which
    30% are translucent, against the same frame opaque: the cost per geometry pass over the opaque frame;
    weighted blended OIT on the same frame;
(2) an anaglyph frame against two mono frames of the same scene;
(3) splats of a --points cloud (a sampled sphere with normals and radii) against the same cloud as round
    point sprites ("shaded"), and the one-time k-nearest-neighbour radius estimate of it;
(4) the --tris frame in flat+wireframe (lines faded by density) against flat alone.
Each time is the median of --repeat frames after one warm-up frame (shaders compiled, buffers uploaded).
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

import openflipper as of


def uv_sphere(n_tris: int, radius: float, center=(0.0, 0.0, 0.0)):
    """A UV sphere with about n_tris triangles."""
    k = max(int(np.sqrt(n_tris / 4)), 4)
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 2 * k + 1), np.linspace(0, np.pi, k + 1))
    P = np.c_[np.cos(u.ravel()) * np.sin(v.ravel()), np.cos(v.ravel()), np.sin(u.ravel()) * np.sin(v.ravel())] * radius
    P += np.asarray(center)
    cols = 2 * k + 1
    i, j = np.meshgrid(np.arange(k), np.arange(2 * k), indexing="ij")
    a, b = (i * cols + j).ravel(), (i * cols + j + 1).ravel()
    c, d = a + cols, b + cols
    F = np.r_[np.c_[a, c, b], np.c_[b, c, d]]
    return of.TriangleMesh.from_arrays(P, F.astype(np.int64))


def timed(view, repeat: int, **snap) -> float:
    view.snapshot(**snap)
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        view.snapshot(**snap)
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tris", type=int, default=1_000_000)
    ap.add_argument("--points", type=int, default=2_000_000)
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    w, h = (int(x) for x in args.size.split("x"))
    print(f"load average {os.getloadavg()[0]:.2f} (1 min), {os.cpu_count()} CPUs; {of._core.render_context_info()['description']}")

    scene = of.Scene()
    opaque = [scene.add(uv_sphere(args.tris * 0.7 / 3, 0.3, (x, 0, 0))) for x in (-0.7, 0.0, 0.7)]
    translucent = [scene.add(uv_sphere(args.tris * 0.3 / 2, 0.55, (x, 0, 0))) for x in (-0.35, 0.35)]
    for o in translucent:
        o.base_color = (0.3, 0.6, 0.9)
    n = sum(len(o.faces) for o in opaque + translucent)
    print(f"{n} triangles, {sum(len(o.faces) for o in translucent) / n:.0%} translucent, {w}x{h}")

    view = scene.view(w, h)
    view.camera.look_at((0.4, 0.5, 3.0), (0, 0, 0))
    view.draw_mode = "smooth"
    view.renderer = "shaded"
    t_opaque = timed(view, args.repeat)
    for o in translucent:
        o.opacity = 0.5
    view.renderer = "dual_depth_peeling"
    view.renderer_options = {"passes": 4, "occlusion_query": 0}
    t_ddp = timed(view, args.repeat)
    passes = view.stats()["passes"]
    view.renderer = "weighted_oit"
    view.renderer_options = {}
    t_oit = timed(view, args.repeat)
    per_pass = t_ddp / (passes + 1) / t_opaque
    print(f"(1) opaque frame {t_opaque * 1e3:.1f} ms; dual depth peeling, {passes} peel passes + depth pass: "
          f"{t_ddp * 1e3:.1f} ms = {t_ddp / t_opaque:.2f}x the opaque frame, {per_pass:.2f}x per geometry pass; "
          f"weighted OIT {t_oit * 1e3:.1f} ms = {t_oit / t_opaque:.2f}x")

    view.renderer = "shaded"
    view.renderer_options = {}
    t_mono = timed(view, args.repeat)
    view.stereo = "anaglyph"
    t_anaglyph = timed(view, args.repeat)
    print(f"(2) mono frame {t_mono * 1e3:.1f} ms; anaglyph {t_anaglyph * 1e3:.1f} ms = {t_anaglyph / t_mono:.2f}x one mono frame "
          f"({t_anaglyph / (2 * t_mono):.2f}x two)")
    view.stereo = "off"
    for o in translucent:
        o.opacity = 1.0
    view.draw_mode = "flat"
    t_flat = timed(view, args.repeat)
    view.draw_mode = "flat+wireframe"
    t_wire = timed(view, args.repeat)

    clouds = of.Scene()
    rng = np.random.default_rng(0)
    normals = rng.normal(size=(args.points, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    cloud = clouds.add(of.PointCloud.from_arrays(normals * 0.5, normals=normals))
    t0 = time.perf_counter()
    radii = cloud.estimate_radii(k=8)
    t_knn = time.perf_counter() - t0
    with_radii = clouds.add(of.PointCloud.from_arrays(normals * 0.5, normals=normals, radii=radii))
    clouds.remove(cloud)
    sv = clouds.view(w, h)
    sv.view_all()
    sv.renderer = "shaded"
    t_sprites = timed(sv, args.repeat)
    sv.renderer = "splats"
    t_splats = timed(sv, args.repeat)
    print(f"(3) {len(with_radii.points)} points: round point sprites {t_sprites * 1e3:.1f} ms; splats (3 passes) "
          f"{t_splats * 1e3:.1f} ms = {t_splats / t_sprites:.2f}x; kNN radii (k = 8, once per cloud) {t_knn * 1e3:.0f} ms")
    print(f"(4) flat frame {t_flat * 1e3:.1f} ms; flat+wireframe, lines faded by density, {t_wire * 1e3:.1f} ms = "
          f"{t_wire / t_flat:.2f}x")


if __name__ == "__main__":
    main()
