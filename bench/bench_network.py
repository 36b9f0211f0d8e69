#!/usr/bin/env python3
"""Scale-out and network benchmark, on this machine only (loopback).

batch     40 meshes from ../shared/data/meshes (the medium ones, repeated),
          each loaded, smoothed (10 iterations) and saved as PLY by
          `openflipper batch`'s run_batch: 1 and 2 workers on the local
          process pool and on a dask.distributed LocalCluster (1 thread per
          worker). Wall time includes starting the pool or connecting to the
          cluster (the LocalCluster itself is started before the clock).
          Printed: files/s and the 2-worker / 1-worker ratio (target >= 1.7x
          on 2 cores), and local pool / Dask at each worker count.
view      view-sync updates per second between two instances in one process
          over CURVE on loopback: the sender changes its camera every loop,
          both call process_events; at max_rate=1000 the rate shows the
          link's capacity, at 60 the coalescing to the frame rate.

Other helpers' builds share the 2 cores: note `uptime` with the figures.

    PYTHONPATH=<build>/pydev python bench/bench_network.py [--tasks batch,view] [--files 40] [--iterations 10]
"""
from __future__ import annotations

import argparse
import os
import shutil
import tempfile
import time
from pathlib import Path

DATA = Path(__file__).resolve().parents[2] / "shared" / "data" / "meshes"
MESHES = ["bunny.off", "fertility.off", "3holes.off", "cheburashka.off", "fandisk.obj", "rocker-arm.off",
          "spot_triangulated.obj", "blub_triangulated.obj", "camelhead.off", "ChineseDragon-10kv.off"]

SCRIPT = """
import os
mesh = scene.load(input_path, force_triangles=True)
scene.plugins.smoother.smooth(mesh, iterations=int(argv[1]), progress=False)
scene.save(mesh, os.path.join(output_dir, "smoothed.ply"))
result = mesh.n_vertices
"""


def bench_batch(files: int, iterations: int) -> None:
    from distributed import LocalCluster

    from openflipper.batch import run_batch

    work = Path(tempfile.mkdtemp(prefix="of_bench_batch_"))
    try:
        inputs = []
        for i in range(files):
            src = DATA / MESHES[i % len(MESHES)]
            link = work / "in" / f"{i:02d}_{src.name}"
            link.parent.mkdir(exist_ok=True)
            link.symlink_to(src)
            inputs.append(str(link))
        script = work / "smooth.py"
        script.write_text(SCRIPT)
        times = {}
        for workers in (1, 2):
            out = work / f"local{workers}"
            t = time.perf_counter()
            s = run_batch(str(script), inputs, str(out), workers=workers, threads=1, progress=False,
                          args=[str(iterations)])
            times["local", workers] = time.perf_counter() - t
            assert not s.failed, s.failed
            with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as c:
                out = work / f"dask{workers}"
                t = time.perf_counter()
                s = run_batch(str(script), inputs, str(out), scheduler=c.scheduler_address, threads=1,
                              progress=False, args=[str(iterations)])
                times["dask", workers] = time.perf_counter() - t
                assert not s.failed, s.failed
        print(f"batch: {files} meshes, smooth x{iterations} + save PLY; load {os.getloadavg()[0]:.1f}")
        print(f"  {'executor':10s} {'1 worker':>12s} {'2 workers':>12s} {'2w / 1w':>8s}")
        for ex in ("local", "dask"):
            r1, r2 = files / times[ex, 1], files / times[ex, 2]
            print(f"  {ex:10s} {r1:9.2f} f/s {r2:9.2f} f/s {r2 / r1:7.2f}x")
        print(f"  local / dask: 1 worker {times['dask', 1] / times['local', 1]:.2f}x, "
              f"2 workers {times['dask', 2] / times['local', 2]:.2f}x (> 1: the local pool is faster)")
    finally:
        shutil.rmtree(work, ignore_errors=True)


def bench_view(seconds: float) -> None:
    import openflipper as of
    from openflipper.net import Keys

    keydir = Path(tempfile.mkdtemp(prefix="of_bench_keys_"))
    try:
        keys = Keys.create(keydir, "bench")
        for rate in (1000.0, 60.0):
            a_scene, b_scene = of.Scene(), of.Scene()
            a = a_scene.network.start(role="both", bind="127.0.0.1:0", keys=keys, name="a")
            b = b_scene.network.start(role="both", connect=[a.address], keys=keys, name="b")
            b.wait_for_peers(1)
            a.wait_for_peers(1)
            va, vb = a_scene.view(64, 48), b_scene.view(64, 48)
            sa = a.share_view(va, follow=False, max_rate=rate)
            sb = b.share_view(vb, send=False, follow=True)
            start_received = sb.received
            t0 = time.perf_counter()
            while time.perf_counter() - t0 < seconds:
                va.camera.orbit(0.1)
                a.process_events()
                b.process_events()
            b.process_events(timeout=0.2)
            elapsed = time.perf_counter() - t0
            got = sb.received - start_received
            print(f"view sync, max_rate {rate:g}: {sa.sent / elapsed:8.1f} sent/s, {got / elapsed:8.1f} applied/s "
                  f"({got} of {sa.sent} in {elapsed:.1f} s)")
            b.stop()
            a.stop()
    finally:
        shutil.rmtree(keydir, ignore_errors=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tasks", default="batch,view")
    ap.add_argument("--files", type=int, default=40)
    ap.add_argument("--iterations", type=int, default=10)
    ap.add_argument("--seconds", type=float, default=3.0)
    args = ap.parse_args()
    tasks = args.tasks.split(",")
    if "batch" in tasks:
        bench_batch(args.files, args.iterations)
    if "view" in tasks:
        bench_view(args.seconds)


if __name__ == "__main__":
    main()
