#!/usr/bin/env python3
"""Mesh loading at about 1M triangles: openflipper against OpenMesh's
read_mesh (C++), trimesh, Open3D and a raw read of the file's bytes.

The mesh is ../shared/data/meshes/igea.ply after one Loop subdivision
(about 1.07M triangles), saved as binary PLY, ASCII OBJ, binary STL and OFF.
Each measurement runs in its own subprocess (fresh heap, warmed up on a
small file first); the time is the fastest of --repeat loads, the memory
is the growth of the process's peak RSS (VmHWM) during the loads, per
triangle. `openflipper` is scene.load (parse and validate; the halfedge
mesh is built on first use), `of+build` adds that first use (m.points). Targets (issue 2): at least 2x faster than the fastest peer and
within 3x of the raw read, for every format.

The fastest of --repeat loads runs on a warm heap: from the second load on,
the raw read gets its buffer back from malloc already faulted in (igea_loop.ply:
2 ms, against 12 ms for its first read; files over 32 MB are mapped afresh
each time), and our readers get their big arrays back from recycled_blocks
(cpp/memory/recycled_blocks.h). `x raw cold` compares first loads instead
(the load a script does once): the median over --cold fresh processes, each
warmed up on the small file only, of our first scene.load and of the first
raw read. The memory column counts the blocks kept for reuse.

    PYTHONPATH=<build>/pydev python bench/bench_io.py [--repeat 5] [--dir DIR]
"""
from __future__ import annotations

import argparse
import json
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT.parent / "shared" / "data"
FORMATS = ["ply", "obj", "stl", "off"]
READERS = ["openflipper", "of+build", "openmesh", "open3d", "trimesh", "raw"]

# Runs in a subprocess: python -c MEASURE reader path repeat warmup
MEASURE = r"""
import json, sys, time
reader, path, repeat, warm = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
if reader in ("openflipper", "of+build"):
    import openflipper as of
    scene = of.Scene()
    build = reader == "of+build"
    def load(p):
        m = scene.load(p)
        n = m.n_faces
        if build:  # first use: the halfedge structure, normals, the points view
            m.points
        scene.remove(m)
        return n
elif reader == "trimesh":
    import trimesh
    def load(p):
        return len(trimesh.load(p, process=False, force="mesh").faces)
elif reader == "open3d":
    import open3d as o3d
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    def load(p):
        return len(o3d.io.read_triangle_mesh(p).triangles)
elif reader == "raw":
    from pathlib import Path
    def load(p):
        return len(Path(p).read_bytes())
def status(key):
    for line in open("/proc/self/status"):
        if line.startswith(key):
            return int(line.split()[1]) * 1024
load(warm)
# The peak RSS survives fork+exec (it would be the parent's): reset it.
with open("/proc/self/clear_refs", "w") as f:
    f.write("5")
base = status("VmRSS:")
best, n = float("inf"), 0
for _ in range(repeat):
    t = time.perf_counter()
    n = load(path)
    best = min(best, time.perf_counter() - t)
print(json.dumps({"seconds": best, "peak_bytes": status("VmHWM:") - base, "faces": n}))
"""


def import_error(module: str) -> str:
    """Why module cannot be imported ("" when it can)."""
    r = subprocess.run([sys.executable, "-c", f"import {module}"], capture_output=True, text=True)
    return "" if r.returncode == 0 else (r.stderr.strip().splitlines() or ["import failed"])[-1]


def build_openmesh_bench(workdir: Path) -> Path | None:
    exe = workdir / "openmesh_read_bench"
    if exe.exists():
        return exe
    cxx = shutil.which("c++") or shutil.which("g++")
    if not cxx:
        return None
    src = ROOT / "bench" / "openmesh_read_bench.cpp"
    r = subprocess.run([cxx, "-O2", "-std=c++17", str(src), "-lOpenMeshCore", "-o", str(exe)], capture_output=True, text=True)
    if r.returncode != 0:
        print("note: could not build the OpenMesh bench:", r.stderr.strip()[:300])
        return None
    return exe


def make_meshes(workdir: Path) -> dict[str, Path]:
    files = {f: workdir / f"igea_loop.{f}" for f in FORMATS}
    if all(p.exists() for p in files.values()):
        return files
    import numpy as np
    import trimesh

    import openflipper as of

    scene = of.Scene()  # kept: a scene owns its objects
    m = scene.load(str(DATA / "meshes" / "igea.ply"))  # tristrips: trimesh cannot read it
    v, f = trimesh.remesh.subdivide_loop(np.asarray(m.points), np.asarray(m.faces), iterations=1)
    mesh = trimesh.Trimesh(v, f, process=False)
    files["ply"].write_bytes(trimesh.exchange.ply.export_ply(mesh, encoding="binary"))
    files["stl"].write_bytes(trimesh.exchange.stl.export_stl(mesh))
    files["off"].write_text(trimesh.exchange.off.export_off(mesh))
    files["obj"].write_text(trimesh.exchange.obj.export_obj(mesh, include_normals=False, include_color=False, include_texture=False))
    return files


def ply_face_count(path: Path) -> int:
    head = path.read_bytes()[:1000].split(b"end_header")[0].decode()
    return next(int(line.split()[2]) for line in head.splitlines() if line.startswith("element face"))


def measure(reader: str, path: Path, repeat: int, warm: Path, om_exe: Path | None) -> dict | None:
    if reader == "openmesh":
        if om_exe is None:
            return None
        cmd = [str(om_exe), str(path), str(repeat)]
    else:
        cmd = [sys.executable, "-c", MEASURE, reader, str(path), str(repeat), str(warm)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        print(f"note: {reader} failed on {path.name}: {r.stderr.strip()[-300:]}")
        return None
    return json.loads(r.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=5, help="loads per measurement (the fastest counts)")
    ap.add_argument("--dir", type=Path, help="where the test meshes are made and kept (default: a temporary folder)")
    ap.add_argument("--readers", default=",".join(READERS), help="comma-separated subset of " + ",".join(READERS))
    ap.add_argument("--cold", type=int, default=7, help="fresh processes for the first-load comparison with the raw read")
    args = ap.parse_args()
    workdir = args.dir or Path(tempfile.mkdtemp(prefix="of_bench_io_"))
    workdir.mkdir(parents=True, exist_ok=True)

    readers = []
    for r in args.readers.split(","):
        if r not in READERS:
            ap.error(f"unknown reader {r!r} (known: {', '.join(READERS)})")
        err = "" if r in ("openflipper", "of+build", "openmesh", "raw") else import_error(r)
        if err:
            print(f"note: {r} skipped, it cannot be imported (pip install {r}): {err}")
        else:
            readers.append(r)
    om_exe = build_openmesh_bench(workdir)
    files = make_meshes(workdir)

    results: dict[str, dict[str, dict]] = {}
    for fmt, path in files.items():
        warm = workdir / f"warm.{fmt}"
        if not warm.exists():
            subprocess.run([sys.executable, "-c", "import trimesh; trimesh.creation.icosphere(2).export(%r)" % str(warm)], check=True)
        results[fmt] = {}
        for reader in readers:
            res = measure(reader, path, args.repeat, warm, om_exe)
            if res:
                results[fmt][reader] = res
        for reader in ("openflipper", "raw"):
            if reader in results[fmt] and args.cold > 0:
                firsts = [measure(reader, path, 1, warm, om_exe) for _ in range(args.cold)]
                results[fmt][reader]["cold"] = statistics.median(r["seconds"] for r in firsts if r)

    tris = ply_face_count(files["ply"])
    print(f"\nLoad time at {tris:,} triangles (fastest of {args.repeat}; memory = peak RSS growth per triangle)\n")
    print(f"{'format':6} {'reader':12} {'MB':>7} {'ms':>9} {'x ours':>8} {'B/tri':>7}")
    summary = []
    for fmt, res in results.items():
        size = files[fmt].stat().st_size / 1e6
        ours = res.get("openflipper", {}).get("seconds")
        for reader, r in res.items():
            ratio = r["seconds"] / ours if ours else float("nan")
            per_tri = r["peak_bytes"] / tris
            print(f"{fmt:6} {reader:12} {size:7.1f} {1000 * r['seconds']:9.1f} {ratio:8.2f} {per_tri:7.0f}")
        peers = {k: v["seconds"] for k, v in res.items() if k not in ("openflipper", "of+build", "raw")}
        if ours and peers:
            fastest = min(peers, key=peers.get)
            raw = res["raw"]["seconds"] if "raw" in res else float("nan")
            built = res.get("of+build", {}).get("seconds", float("nan"))
            cold = res["openflipper"].get("cold", float("nan")) / res.get("raw", {}).get("cold", float("nan"))
            summary.append((fmt, fastest, peers[fastest] / ours, ours / raw, cold, peers[fastest] / built))
        print()
    print("speedup: the fastest peer's time / our load; built: the same with our first use (halfedges + normals) added;")
    print(f"x raw cold: first loads, median of {args.cold} processes each (see the top of this file)")
    print(f"{'format':6} {'fastest peer':12} {'speedup':>8} {'target':>7} {'x raw':>7} {'x raw cold':>11} {'target':>7} {'built':>7}")
    for fmt, peer, speedup, vs_raw, cold, vs_built in summary:
        print(f"{fmt:6} {peer:12} {speedup:8.2f} {'>=2':>7} {vs_raw:7.2f} {cold:11.2f} {'<=3':>7} {vs_built:7.2f}")
    if not args.dir:
        shutil.rmtree(workdir, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
