#!/usr/bin/env python3
"""Large models (issue 26): time to the first picture against Polyscope, the
growth of each stage's cost with the triangle count, peak memory per triangle.

The meshes are ../shared/data/meshes/igea.ply after one and two Loop steps of
our subdivider (1.07M and 4.30M triangles; --levels 3 adds 17.2M), saved as
binary PLY in --dir (default: a temporary folder). Every measurement runs in
a fresh process and the fastest of --repeat processes counts (the machine is
shared: the fastest is the least disturbed run); runs of the two sides
alternate.

(1) first picture, 1280x960: ours is scene.load + the first view.snapshot();
    Polyscope's (2.6, EGL) is trimesh.load + register_surface_mesh + the first
    screenshot_to_buffer, ground plane off (ours draws none). Both GL contexts
    are made before the clock starts (ps.init; our render_context_info()), the
    context times are printed apart. Target: ours / Polyscope <= 0.5.
(2) stages, their growth per 4x triangles (target <= 4.6x): load, halfedge
    build (first use), first frame, a later frame, a volume lasso selection,
    decimation to half the faces.
(3) peak RSS growth per triangle (VmHWM, reset after import and context)
    after load, build and first frame. Target <= 130 B/triangle built.

    PYTHONPATH=<build>/pydev python bench/bench_large.py [--repeat 3] [--levels 2] [--dir DIR]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data" / "meshes"
W, H = 1280, 960

STATUS = r"""
def status(key):
    for line in open("/proc/self/status"):
        if line.startswith(key):
            return int(line.split()[1]) * 1024
def reset_peak():
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")
"""

# python -c OURS path stages(0/1)
OURS = STATUS + r"""
import json, sys, time
import numpy as np
import openflipper as of
from openflipper import _core
path, stages = sys.argv[1], sys.argv[2] == "1"
T = time.perf_counter
t = T(); _core.render_context_info(); context = T() - t
reset_peak(); base = status("VmRSS:")
r = {"context": context}
t0 = T()
scene = of.Scene()
m = scene.load(path)
r["load"] = T() - t0; r["peak_load"] = status("VmHWM:") - base
if stages:
    t = T(); m.points; r["build"] = T() - t; r["peak_build"] = status("VmHWM:") - base
t = T()
view = scene.view(%d, %d)
view.view_all()
img = view.snapshot()
r["first_frame"] = T() - t; r["first_picture"] = T() - t0; r["peak_first_frame"] = status("VmHWM:") - base
r["faces"] = m.n_faces
if stages:
    t = T(); view.snapshot(); r["later_frame"] = T() - t
    poly = [(0.3 * %d, 0.3 * %d), (0.7 * %d, 0.3 * %d), (0.7 * %d, 0.7 * %d), (0.3 * %d, 0.7 * %d)]
    t = T(); n = len(scene.select(m, "volume_lasso", "vertex", view=view, polygon=poly)); r["selection"] = T() - t
    r["selected"] = n
    t = T(); scene.plugins.decimater.decimate(m, faces=m.n_faces // 2); r["decimation"] = T() - t
print(json.dumps(r))
""" % (W, H, W, H, W, H, W, H, W, H)

POLYSCOPE = STATUS + r"""
import json, sys, time
T = time.perf_counter
import trimesh, polyscope as ps
ps.set_allow_headless_backends(True)
t = T(); ps.init("openGL3_egl"); context = T() - t
ps.set_window_size(%d, %d)
ps.set_ground_plane_mode("none")
reset_peak(); base = status("VmRSS:")
t0 = T()
tm = trimesh.load(sys.argv[1], process=False, force="mesh")
load = T() - t0
ps.register_surface_mesh("mesh", tm.vertices, tm.faces)
img = ps.screenshot_to_buffer(False)
first = T() - t0
t = T(); ps.screenshot_to_buffer(False); later = T() - t
print(json.dumps({"context": context, "load": load, "first_picture": first, "later_frame": later,
                  "peak_first_frame": status("VmHWM:") - base, "faces": len(tm.faces)}))
""" % (W, H)


# python -c MAKE igea.ply out1.ply [out2.ply ...]: one Loop step per file (in a process of its own,
# so the benchmark's own process does not keep the largest mesh's memory).
MAKE = r"""
import sys
import openflipper as of
scene = of.Scene()
mesh = scene.load(sys.argv[1], force_triangles=True)
for p in sys.argv[2:]:
    scene.plugins.subdivider.subdivide(mesh, algorithm="loop", steps=1)
    scene.save(mesh, p)
"""


def make_meshes(workdir: Path, levels: int) -> list[Path]:
    files = [workdir / f"igea_loop{k}.ply" for k in range(1, levels + 1)]
    if not all(p.exists() for p in files):
        subprocess.run([sys.executable, "-c", MAKE, str(DATA / "igea.ply"), *map(str, files)], check=True)
    return files


def run(script: str, *args: str, cwd: Path | None = None) -> dict | None:
    """The script's last stdout line as JSON; cwd: where Polyscope writes its imgui.ini."""
    r = subprocess.run([sys.executable, "-c", script, *args], capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        print(f"note: a run failed: {r.stderr.strip()[-400:]}")
        return None
    return json.loads(r.stdout.strip().splitlines()[-1])


def best(runs: list[dict]) -> dict:
    """Per key the fastest time (the least disturbed run), the smallest peak."""
    runs = [r for r in runs if r]
    return {k: min(r[k] for r in runs) for k in runs[0]} if runs else {}


def load_average() -> str:
    return " ".join(Path("/proc/loadavg").read_text().split()[:3]) + f" on {os.cpu_count()} cores"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3, help="fresh processes per measurement (the fastest counts)")
    ap.add_argument("--levels", type=int, default=2, help="Loop steps of igea: 1 (1.07M), 2 (4.30M), 3 (17.2M triangles)")
    ap.add_argument("--dir", type=Path, help="where the meshes are made and kept (default: a temporary folder)")
    ap.add_argument("--no-stages", action="store_true", help="only the first-picture comparison")
    args = ap.parse_args()
    workdir = args.dir or Path(tempfile.mkdtemp(prefix="of_bench_large_"))
    workdir.mkdir(parents=True, exist_ok=True)
    files = make_meshes(workdir, args.levels)
    have_polyscope = run("import polyscope, trimesh; print('{}')", cwd=workdir) is not None
    if not have_polyscope:
        print("note: polyscope/trimesh cannot be imported (pip install -r scripts/requirements-bench.txt): ours only")
    print(f"load average before: {load_average()}")

    rows = []
    for path in files:
        ours, peer, stages = [], [], []
        for _ in range(args.repeat):
            ours.append(run(OURS, str(path), "0"))
            if have_polyscope:
                peer.append(run(POLYSCOPE, str(path), cwd=workdir))
            if not args.no_stages:
                stages.append(run(OURS, str(path), "1"))
        rows.append((path, best(ours), best(peer), best(stages)))
    print(f"load average after: {load_average()}\n")

    print(f"(1) first picture ({W}x{H}), fastest of {args.repeat} fresh processes each; target ours / Polyscope <= 0.5")
    print(f"{'triangles':>11} {'ours s':>8} {'Polyscope s':>12} {'ratio':>7} {'later: ours':>12} {'Polyscope':>10}"
          f" {'context: ours':>14} {'Polyscope':>10}")
    for path, o, p, s in rows:
        ratio = o["first_picture"] / p["first_picture"] if p else float("nan")
        print(f"{o['faces']:>11,} {o['first_picture']:8.3f} {p.get('first_picture', float('nan')):12.3f} {ratio:7.2f}"
              f" {s.get('later_frame', float('nan')):12.3f} {p.get('later_frame', float('nan')):10.3f}"
              f" {o['context']:14.3f} {p.get('context', float('nan')):10.3f}")

    if not args.no_stages:
        keys = ["load", "build", "first_frame", "later_frame", "selection", "decimation"]
        print(f"\n(2) stages in seconds, and growth per 4x triangles (target <= 4.6x)")
        print(f"{'triangles':>11} " + " ".join(f"{k:>12}" for k in keys))
        for path, o, p, s in rows:
            print(f"{s['faces']:>11,} " + " ".join(f"{s[k]:12.3f}" for k in keys))
        for (_, _, _, a), (_, _, _, b) in zip(rows, rows[1:]):
            print(f"{'growth':>11} " + " ".join(f"{b[k] / a[k]:11.2f}x" for k in keys)
                  + f"   ({a['faces']:,} -> {b['faces']:,})")

        print(f"\n(3) peak RSS growth per triangle (bytes; target <= 130 built)")
        print(f"{'triangles':>11} {'load':>8} {'build':>8} {'first frame':>12} {'Polyscope':>10}")
        for path, o, p, s in rows:
            n = s["faces"]
            print(f"{n:>11,} {s['peak_load'] / n:8.0f} {s['peak_build'] / n:8.0f} {s['peak_first_frame'] / n:12.0f}"
                  f" {p.get('peak_first_frame', float('nan')) / n:10.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
