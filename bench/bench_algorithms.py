#!/usr/bin/env python3
"""Geometry processing at about 1M triangles: openflipper's plug-ins against
Open3D, fast-simplification, pymeshlab and trimesh, in one run.

Input: ../shared/data/meshes/igea.ply after one Loop step (our subdivider),
1.07M triangles. Tasks:
  decimate  to 100k faces: decimater.decimate (each --methods entry) vs Open3D
            simplify_quadric_decimation, fast_simplification.simplify,
            pymeshlab meshing_decimation_quadric_edge_collapse
  decimate_small
            each of --small-meshes (../shared/data/meshes) to --small-faces
            (2000) faces: every decimater method and the same peers; the
            error and time of each, to choose the default (the most
            accurate) and see what each costs
  loop      one Loop step of igea (269k -> 1.07M triangles): subdivider vs
            Open3D subdivide_loop, trimesh.remesh.subdivide_loop
  smooth    10 Laplacian iterations, lambda 0.5 (uniform weights):
            smoother.smooth (C0, both components; our parallel kernel, and
            method='openmesh', OpenMesh's JacobiLaplaceSmootherT: same bits)
            vs Open3D filter_smooth_laplacian, trimesh.smoothing.filter_laplacian

Our decimation rows: method[:placement] of decimater.decimate: heap (the
default: DecimaterT's vertex-heap algorithm in our engine, optimal
placement), heap:vertex (halfedge collapses: DecimaterT's result), sweeps
(the same quadrics in threshold sweeps), openmesh (OpenMesh's DecimaterT
itself: heap:vertex's result, slower: the row that shows why the engine
inlines OpenMesh's legality test) and openmesh_multiple_choice.
fast-simplification runs at several aggressiveness values (--fs-agg; 7 is its
default, lower values trade a little time for a much smaller error).

Times are the fastest of --repeat runs (our calls include the copy kept for
undo). Quality is meshcompare.compare of each result against the task's
input (hausdorff / mean, sampled both ways, relative to the bounding-box
diagonal); for Loop, the result against ours. time ratio = peer time / our
time (> 1: we are faster); error ratio = peer hausdorff / our hausdorff (> 1:
ours is closer to the input); "ours" is the first --methods entry. Not a test: needs the optional peers, none of which
the test suite requires (pip install open3d fast-simplification pymeshlab;
Open3D's wheel needs libusb-1.0-0 from apt).

    PYTHONPATH=<build>/pydev python bench/bench_algorithms.py [--repeat 1] [--samples 200000]
        [--tasks loop,decimate,smooth,decimate_small] [--methods heap,sweeps] [--fs-agg 7,1]
        [--small-meshes bunny.off,fandisk.obj] [--small-faces 2000]
"""
from __future__ import annotations

import argparse
import importlib
import importlib.metadata
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
os.environ.setdefault("OPENFLIPPER_PROGRESS", "0")

import openflipper as of  # noqa: E402


def try_import(name: str):
    """(module, None) or (None, why it cannot be imported)."""
    try:
        return importlib.import_module(name), None
    except Exception as exc:  # ImportError, OSError from a missing shared library...
        return None, f"{type(exc).__name__}: {exc}".splitlines()[0]


def best_of(repeat: int, fn):
    """(fastest seconds, result of the last run)."""
    best, out = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


class Bench:
    def __init__(self, repeat: int, samples: int):
        self.repeat, self.samples = repeat, samples
        self.scene = of.Scene()
        self.rows: list[tuple] = []

    def mesh(self, V, F, name="result"):
        m = self.scene.add(of.TriangleMesh.from_arrays(np.ascontiguousarray(V, dtype=np.float64),
                                                       np.ascontiguousarray(F, dtype=np.int32)))
        m.name = name
        return m

    def quality(self, result, reference, diag):
        c = self.scene.plugins.meshcompare.compare(result, reference, samples=self.samples, progress=False)
        return c["hausdorff"] / diag, c["mean"] / diag

    def row(self, task, who, seconds, faces, quality, ours_seconds=None, note="", ours_quality=None):
        ratio = "" if ours_seconds is None else f"{seconds / ours_seconds:.2f}"
        h, mean = quality if quality else (float("nan"), float("nan"))
        err_ratio = "" if not ours_quality or not ours_quality[0] else f"{h / ours_quality[0]:.2f}"
        self.rows.append((task, who, f"{seconds:.3f}", ratio, str(faces), f"{h:.2e}", f"{mean:.2e}", err_ratio, note))
        print(f"  {task:9s} {who:28s} {seconds:8.3f} s  time ratio {ratio or '-':>6}  faces {faces:>8}  "
              f"hausdorff {h:.2e}  mean {mean:.2e}  error ratio {err_ratio or '-':>6}  {note}", flush=True)

    def skip(self, task, who, why):
        self.rows.append((task, who, "-", "-", "-", "-", "-", "-", f"skipped: {why}"))
        print(f"  {task:9s} {who:22s} skipped: {why}", flush=True)


def bench_decimate(b, task, V, F, reference, diag, target, methods, args, peers):
    """Our methods (the first is the reference of the ratios) and the peers, same input, same target.
    methods: METHOD[:PLACEMENT] comma-separated; peers: (module, why missing) of open3d, fast-simplification,
    pymeshlab."""
    sc = b.scene
    print(f"{task}: {len(F)} -> {target} faces", flush=True)
    t_ref = q_ref = None
    for spec in methods.split(","):
        method, _, placement = spec.partition(":")
        t = float("inf")
        for _ in range(args.repeat):
            m = b.mesh(V, F, "decimated")
            start = time.perf_counter()
            sc.plugins.decimater.decimate(m, faces=target, method=method, placement=placement or "auto",
                                          progress=False)
            t = min(t, time.perf_counter() - start)
        q = b.quality(m, reference, diag)
        b.row(task, f"openflipper {spec}", t, m.n_faces, q, t_ref, ours_quality=q_ref)
        if t_ref is None:
            t_ref, q_ref = t, q
        sc.remove(m)

    def peer(name, pair, run):
        module, err = pair
        if module is None:
            b.skip(task, name, err)
            return
        t, (v, f) = best_of(args.repeat, lambda: run(module))
        res = b.mesh(v, f)
        b.row(task, name, t, len(f), b.quality(res, reference, diag), t_ref, ours_quality=q_ref)
        sc.remove(res)

    def open3d(o3d):
        src = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(V), o3d.utility.Vector3iVector(F))
        r = src.simplify_quadric_decimation(target_number_of_triangles=target)
        return np.asarray(r.vertices), np.asarray(r.triangles)

    def meshlab(pml):
        ms = pml.MeshSet()
        ms.add_mesh(pml.Mesh(V, F))
        ms.meshing_decimation_quadric_edge_collapse(targetfacenum=target)
        out = ms.current_mesh()
        return out.vertex_matrix(), out.face_matrix()

    o3d_pair, fs_pair, pml_pair = peers
    peer("open3d", o3d_pair, open3d)
    for agg in args.fs_agg.split(","):
        peer(f"fast-simplification agg={agg}", fs_pair,
             lambda fs, a=float(agg): fs.simplify(V, F, target_reduction=1 - target / len(F), agg=a))
    peer("pymeshlab", pml_pair, meshlab)


def bench_decimate_small(b, args, peers):
    """Each small mesh to --small-faces faces by every method and the peers; ratios against the first method."""
    for name in args.small_meshes.split(","):
        src = b.scene.load(str(DATA / "meshes" / name))
        V, F = np.array(src.points), np.array(src.faces)
        diag = float(np.linalg.norm(V.max(0) - V.min(0)))
        bench_decimate(b, f"dec {name}", V, F, src, diag, args.small_faces, args.small_methods, args, peers)
        b.scene.remove(src)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--samples", type=int, default=200000, help="meshcompare samples per mesh")
    ap.add_argument("--faces", type=int, default=100000, help="decimation target")
    ap.add_argument("--tasks", default="loop,decimate,smooth",
                    help="comma-separated subset of loop,decimate,smooth (the Loop step always runs: it makes the input)")
    ap.add_argument("--small-meshes", default="bunny.off,fandisk.obj,cheburashka.off,armadillo.obj",
                    help="decimate_small: meshes of ../shared/data/meshes")
    ap.add_argument("--small-faces", type=int, default=2000, help="decimate_small: target faces")
    ap.add_argument("--small-methods", default="heap,heap:vertex,sweeps,openmesh,openmesh_multiple_choice",
                    help="decimate_small: our methods, METHOD[:PLACEMENT]; the first is the reference of the ratios")
    ap.add_argument("--methods", default="heap,sweeps,heap:vertex,openmesh,openmesh_multiple_choice",
                    help="our decimater methods to time, METHOD[:PLACEMENT] comma-separated; the first is the "
                         "reference of the decimation ratios")
    ap.add_argument("--fs-agg", default="7,1,0.5",
                    help="fast-simplification aggressiveness values to time (7 is its default; lower: smaller error)")
    args = ap.parse_args()
    tasks = set(args.tasks.split(","))

    o3d, o3d_err = try_import("open3d")
    fs, fs_err = try_import("fast_simplification")
    pml, pml_err = try_import("pymeshlab")
    trimesh, tm_err = try_import("trimesh")
    if o3d is not None:
        o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    b = Bench(args.repeat, args.samples)
    sc = b.scene
    def version(module, dist, err):
        if module is None:
            return f"missing ({err})"
        try:
            return importlib.metadata.version(dist)
        except importlib.metadata.PackageNotFoundError:
            return "?"
    print(f"machine: {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f} (timings of one run share it); "
          f"peers: open3d {version(o3d, 'open3d', o3d_err)}, fast-simplification {version(fs, 'fast-simplification', fs_err)}, "
          f"pymeshlab {version(pml, 'pymeshlab', pml_err)}, trimesh {version(trimesh, 'trimesh', tm_err)}", flush=True)

    if "decimate_small" in tasks:
        bench_decimate_small(b, args, ((o3d, o3d_err), (fs, fs_err), (pml, pml_err)))
    if not tasks & {"loop", "decimate", "smooth"}:
        print_table(b)
        return 0

    igea = sc.load(str(DATA / "meshes" / "igea.ply"))
    V0, F0 = np.array(igea.points), np.array(igea.faces)
    diag0 = float(np.linalg.norm(V0.max(0) - V0.min(0)))

    # -- Loop subdivision: igea -> ~1.07M triangles (also the input of the other tasks)
    print("loop subdivision of igea", flush=True)
    work = [None]

    def ours_loop():
        work[0] = b.mesh(V0, F0, "igea")
        t = time.perf_counter()
        sc.plugins.subdivider.subdivide(work[0], algorithm="loop", steps=1, progress=False)
        return time.perf_counter() - t
    t_loop = min(ours_loop() for _ in range(args.repeat))
    big = work[0]
    V1, F1 = np.array(big.points), np.array(big.faces)
    diag1 = float(np.linalg.norm(V1.max(0) - V1.min(0)))
    b.row("loop", "openflipper", t_loop, len(F1), (0.0, 0.0))
    if "loop" in tasks:
        if o3d is not None:
            src = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(V0), o3d.utility.Vector3iVector(F0))
            t, r = best_of(args.repeat, lambda: src.subdivide_loop(number_of_iterations=1))
            res = b.mesh(np.asarray(r.vertices), np.asarray(r.triangles))
            b.row("loop", "open3d", t, len(r.triangles), b.quality(res, big, diag1), t_loop, "vs ours")
        else:
            b.skip("loop", "open3d", o3d_err)
        if trimesh is not None:
            t, (v, f) = best_of(args.repeat, lambda: trimesh.remesh.subdivide_loop(V0, F0, iterations=1))
            res = b.mesh(v, f)
            b.row("loop", "trimesh", t, len(f), b.quality(res, big, diag1), t_loop, "vs ours")
        else:
            b.skip("loop", "trimesh", tm_err)

    # -- Decimation of the 1M mesh to 100k faces
    if "decimate" in tasks:
        bench_decimate(b, "decimate", V1, F1, big, diag1, args.faces, args.methods, args,
                       ((o3d, o3d_err), (fs, fs_err), (pml, pml_err)))

    # -- Laplacian smoothing of the 1M mesh
    if "smooth" in tasks:
        print("laplacian smoothing, 10 iterations, lambda 0.5", flush=True)
        def ours_smooth(method):
            t = float("inf")
            for _ in range(args.repeat):
                m = b.mesh(V1, F1, "smoothed")
                start = time.perf_counter()
                sc.plugins.smoother.smooth(m, iterations=10, component="tangential_normal", continuity="C0",
                                           method=method, progress=False)
                t = min(t, time.perf_counter() - start)
            return t, m

        t_smooth, m = ours_smooth("parallel")
        b.row("smooth", "openflipper", t_smooth, m.n_faces, b.quality(m, big, diag1), None, "distance to the input")
        t, m_om = ours_smooth("openmesh")
        same = np.array_equal(np.asarray(m_om.points), np.asarray(m.points))
        b.row("smooth", "openflipper method=openmesh", t, m_om.n_faces, b.quality(m_om, big, diag1), t_smooth,
              "same points" if same else "POINTS DIFFER")
        if o3d is not None:
            src = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(V1), o3d.utility.Vector3iVector(F1))
            t, r = best_of(args.repeat, lambda: src.filter_smooth_laplacian(number_of_iterations=10, lambda_filter=0.5))
            res = b.mesh(np.asarray(r.vertices), np.asarray(r.triangles))
            b.row("smooth", "open3d", t, len(r.triangles), b.quality(res, big, diag1), t_smooth, "distance to the input")
        else:
            b.skip("smooth", "open3d", o3d_err)
        if trimesh is not None:
            def tm_smooth():
                tm = trimesh.Trimesh(V1, F1, process=False)
                trimesh.smoothing.filter_laplacian(tm, lamb=0.5, iterations=10, implicit_time_integration=False,
                                                   volume_constraint=False)
                return tm
            try:
                t, tm = best_of(args.repeat, tm_smooth)
                b.row("smooth", "trimesh", t, len(tm.faces), b.quality(b.mesh(tm.vertices, tm.faces), big, diag1),
                      t_smooth, "distance to the input")
            except Exception as exc:  # its Laplacian needs scipy, an optional trimesh dependency
                b.skip("smooth", "trimesh", f"{type(exc).__name__}: {exc}".splitlines()[0])
        else:
            b.skip("smooth", "trimesh", tm_err)

    print_table(b)
    print(f"input: igea {len(F0)} triangles -> Loop {len(F1)}; diag {diag1:.4g}")
    return 0


def print_table(b) -> None:
    print()
    print("| task | implementation | seconds | time ratio (peer/ours) | faces | hausdorff / diag | mean / diag "
          "| error ratio (peer/ours) | note |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in b.rows:
        print("| " + " | ".join(r) + " |")
    print(f"\nmeshcompare samples {b.samples}; load average now {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    sys.exit(main())
