#!/usr/bin/env python3
"""Scale-out and network benchmark, on this machine only (loopback).

batch     40 meshes from ../shared/data/meshes (the medium ones, repeated),
          each loaded, smoothed (10 iterations) and saved as PLY by
          `openflipper batch`'s run_batch: 1 and 2 workers on the local
          process pool and on a dask.distributed LocalCluster (1 thread per
          worker), whose workers import openflipper in their first file or,
          "preloaded", when they start (--preload openflipper.batch). Wall
          time includes starting the pool or connecting to the cluster (the
          LocalCluster itself is started before the clock); the fixed cost
          printed is what of it the files' own time does not explain.
          Printed: files/s and the 2-worker / 1-worker ratio (target >= 1.7x
          on 2 cores), and local pool / Dask at each worker count.
view      view-sync updates per second between two instances in one process
          over CURVE on loopback: the sender changes its camera every loop,
          both call process_events; at max_rate=1000 the rate shows the
          link's capacity (updates the I/O thread had not sent yet when a
          newer one came are superseded), at 60 the coalescing to the frame
          rate; then how long the newest state took to arrive.

rtt       command round trip between two instances in one process: a sets
          its mesh's name, b applies it and answers by naming its own mesh the
          same, a applies that; p50 / p99 / max over 1000 round trips.
map       scene.network.map("smoother.smooth") over 8 grids (2000 iterations,
          ~0.4 s each): here alone, and with one worker instance (a
          subprocess, `openflipper run --accept-work`) plus here, once with
          the worker taking work only and once synchronized (it also replays
          every command: the adds, the local calls, the results); objects/s
          and the ratio. Only a machine with a free core for the worker can
          show a gain.

Other helpers' builds share the 2 cores: note `uptime` with the figures.

    PYTHONPATH=<build>/pydev python bench/bench_network.py [--tasks batch,view,rtt,map] [--files 40] [--iterations 10]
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
        times, busy = {}, {}
        executors = ("local", "dask", "dask, preloaded")
        for workers in (1, 2):
            out = work / f"local{workers}"
            t = time.perf_counter()
            s = run_batch(str(script), inputs, str(out), workers=workers, threads=1, progress=False,
                          args=[str(iterations)])
            times["local", workers] = time.perf_counter() - t
            busy["local", workers] = sum(r["seconds"] for r in s.records)
            assert not s.failed, s.failed
            for ex, preload in (("dask", []), ("dask, preloaded", ["openflipper.batch"])):
                with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                                  preload=preload) as c:
                    out = work / f"{ex}{workers}".replace(", ", "_")
                    t = time.perf_counter()
                    s = run_batch(str(script), inputs, str(out), scheduler=c.scheduler_address, threads=1,
                                  progress=False, args=[str(iterations)])
                    times[ex, workers] = time.perf_counter() - t
                    busy[ex, workers] = sum(r["seconds"] for r in s.records)
                    assert not s.failed, s.failed
        print(f"batch: {files} meshes, smooth x{iterations} + save PLY; load {os.getloadavg()[0]:.1f}")
        print(f"  {'executor':16s} {'1 worker':>12s} {'2 workers':>12s} {'2w / 1w':>8s}   fixed cost 1w / 2w")
        for ex in executors:
            r1, r2 = files / times[ex, 1], files / times[ex, 2]
            fixed = [times[ex, w] - busy[ex, w] / w for w in (1, 2)]
            print(f"  {ex:16s} {r1:9.2f} f/s {r2:9.2f} f/s {r2 / r1:7.2f}x   {fixed[0]:.2f} s / {fixed[1]:.2f} s")
        print(f"  local / dask: 1 worker {times['dask', 1] / times['local', 1]:.2f}x, "
              f"2 workers {times['dask', 2] / times['local', 2]:.2f}x (> 1: the local pool is faster)")
        print("  fixed cost: wall time less the files' own time per worker (starting workers, importing\n"
              "  openflipper, loading plug-ins, exiting, dispatch); 'preloaded': the Dask workers imported\n"
              "  openflipper.batch when they started (--preload), before the clock")
    finally:
        shutil.rmtree(work, ignore_errors=True)


def bench_view(seconds: float) -> None:
    import openflipper as of
    from openflipper.net import Keys
    from openflipper.net.view_sync import camera_state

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
            newest, t_end = camera_state(va.camera), time.perf_counter()
            while sb.remote_views.get("a:main") != newest and time.perf_counter() - t_end < 10:
                a.process_events()  # sends the newest state once 1 / max_rate passed
                b.process_events(timeout=0.001)
            caught_up = time.perf_counter() - t_end
            elapsed = time.perf_counter() - t0
            got = sb.received - start_received
            arrived = "arrived" if sb.remote_views.get("a:main") == newest else "DID NOT ARRIVE"
            print(f"view sync, max_rate {rate:g}: {sa.sent / elapsed:8.1f} sent/s, {got / elapsed:8.1f} applied/s "
                  f"({got} of {sa.sent} in {elapsed:.1f} s, {getattr(a.transport, 'superseded', 0)} superseded before sending); "
                  f"newest state {arrived} {caught_up * 1e3:.0f} ms after the loop; load {os.getloadavg()[0]:.1f}")
            b.stop()
            a.stop()
    finally:
        shutil.rmtree(keydir, ignore_errors=True)


def _keys(keydir: Path):
    from openflipper.net import Keys

    return Keys.create(keydir, "bench")


def _grid(n: int):
    import numpy as np

    import openflipper as of

    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    pts = np.c_[x.ravel(), y.ravel(), 0.1 * np.sin(3 * x.ravel()) * np.cos(2 * y.ravel())]
    i = np.arange(n * n).reshape(n, n)
    a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, :-1].ravel(), i[1:, 1:].ravel()
    return of.TriangleMesh.from_arrays(pts, np.r_[np.c_[a, b, d], np.c_[a, d, c]])


def bench_rtt(count: int) -> None:
    import numpy as np

    import openflipper as of

    keydir = Path(tempfile.mkdtemp(prefix="of_bench_keys_"))
    try:
        keys = _keys(keydir)
        a = of.Scene().network.start(role="both", bind="127.0.0.1:0", keys=keys, name="a")
        b = of.Scene().network.start(role="both", connect=[a.address], keys=keys, name="b")
        b.wait_for_peers(1)
        a.wait_for_peers(1)
        mine, theirs = a.scene.add(_grid(4)), b.scene.add(_grid(4))
        while len(a.scene.objects) < 2 or len(b.scene.objects) < 2:
            a.process_events(timeout=0.001)
            b.process_events(timeout=0.001)
        copy_of_mine = b.scene.network.ids.object(a.scene.network.ids.of(mine))      # paired by stable id
        copy_of_theirs = a.scene.network.ids.object(b.scene.network.ids.of(theirs))
        times = []
        for i in range(count):
            text = f"n{i}"
            t0 = time.perf_counter()
            mine.name = text
            while copy_of_mine.name != text:
                b.process_events(timeout=0.0002)
            theirs.name = text
            while copy_of_theirs.name != text:
                a.process_events(timeout=0.0002)
            times.append(time.perf_counter() - t0)
        ms = np.array(times) * 1e3
        print(f"command round trip over {count} (set name there and back, CURVE, loopback): p50 {np.percentile(ms, 50):.2f} ms, "
              f"p99 {np.percentile(ms, 99):.2f} ms, max {ms.max():.2f} ms; load {os.getloadavg()[0]:.1f}")
        b.stop()
        a.stop()
    finally:
        shutil.rmtree(keydir, ignore_errors=True)


WORKER = """
import time
import openflipper as of
net = of.default_scene().network.active
end = time.monotonic() + 120
while time.monotonic() < end and (net.peers or time.monotonic() < end - 110):
    net.process_events(timeout=0.01)
"""


def bench_map(objects: int, n: int, iterations: int) -> None:
    import subprocess
    import sys

    import openflipper as of

    keydir = Path(tempfile.mkdtemp(prefix="of_bench_keys_"))
    try:
        keys = _keys(keydir)
        alone = of.Scene()
        meshes = [alone.add(_grid(n)) for _ in range(objects)]
        t = time.perf_counter()
        alone.network.map("smoother.smooth", meshes, iterations=iterations)
        t_alone = time.perf_counter() - t
        a = of.Scene().network.start(role="both", bind="127.0.0.1:0", keys=keys, name="caller")
        script = keydir / "worker.py"
        script.write_text(WORKER)
        proc = subprocess.Popen([sys.executable, "-m", "openflipper", "run", "--connect", a.address, "--keys",
                                 str(keydir), "--net-name", "worker", "--accept-work", str(script)],
                                stderr=subprocess.DEVNULL)
        try:
            deadline = time.monotonic() + 30
            while not any("work" in p.accepts for p in a.transport.peers()):
                assert time.monotonic() < deadline, "the worker did not come"
                a.process_events(timeout=0.01)
            print(f"map: {objects} grids of {n * n} vertices, smooth x{iterations}; here alone {objects / t_alone:.2f} obj/s; "
                  f"load {os.getloadavg()[0]:.1f}")
            for label, send in (("worker takes work only (caller's filter send='work')", "work"),
                                ("worker synchronized (takes every command too)", "*")):
                a.filter("*", send=send)
                meshes = [a.scene.add(_grid(n)) for _ in range(objects)]
                t = time.perf_counter()
                results = a.map("smoother.smooth", meshes, iterations=iterations)
                t_two = time.perf_counter() - t
                by = {r.instance: 0 for r in results}
                for r in results:
                    by[r.instance] += 1
                print(f"  with one worker, {label}: {objects / t_two:.2f} obj/s ({t_alone / t_two:.2f}x; done by {by})")
        finally:
            a.stop()
            proc.wait(30)
    finally:
        shutil.rmtree(keydir, ignore_errors=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tasks", default="batch,view,rtt,map")
    ap.add_argument("--commands", type=int, default=1000, help="round trips for rtt (default 1000)")
    ap.add_argument("--map-objects", type=int, default=8)
    ap.add_argument("--map-iterations", type=int, default=2000, help="smoothing iterations per object (work per object)")
    ap.add_argument("--files", type=int, default=40)
    ap.add_argument("--iterations", type=int, default=10)
    ap.add_argument("--seconds", type=float, default=3.0)
    args = ap.parse_args()
    tasks = args.tasks.split(",")
    if "batch" in tasks:
        bench_batch(args.files, args.iterations)
    if "view" in tasks:
        bench_view(args.seconds)
    if "rtt" in tasks:
        bench_rtt(args.commands)
    if "map" in tasks:
        bench_map(args.map_objects, 100, args.map_iterations)


if __name__ == "__main__":
    main()
