#!/usr/bin/env python3
"""Volume meshes at about 1M tetrahedra: reading and writing Gmsh .msh and
legacy VTK .vtk (ASCII and binary) against meshio and a raw read of the
file's bytes, and boundary extraction against a numpy face-hashing
implementation, in one run.

The mesh is generated here: an n x n x n grid of jittered cubes, each split
into 6 tets (Kuhn), n = 55 by default (998,250 tets, 175,616 vertices),
written by meshio (the reference writer researchers use). Each time is the
fastest of --repeat runs in this process; `openflipper` is scene.load (the
file parsed and checked; faces and edges are built on first use), the
boundary timing starts from a freshly loaded mesh, so it includes building
the faces. Targets (issue 21): a read at least 5x faster than meshio, within
3x of the raw read.

    PYTHONPATH=<build>/pydev python bench/bench_volume.py [--n 55] [--repeat 3] [--dir DIR]
"""
from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import meshio
import numpy as np

import openflipper as of


def tet_grid(n: int, seed: int = 1) -> tuple[np.ndarray, np.ndarray]:
    g = np.arange(n + 1, dtype=float) / n
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    points += np.random.default_rng(seed).uniform(-0.2 / n, 0.2 / n, points.shape)  # full-length digits
    i, j, k = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    i, j, k = i.ravel(), j.ravel(), k.ravel()
    corner = lambda a, b, c: (i + a) + (n + 1) * ((j + b) + (n + 1) * (k + c))  # noqa: E731
    v = [corner(a, b, c) for c in (0, 1) for b in (0, 1) for a in (0, 1)]  # v[x + 2y + 4z]
    # The six tets around the diagonal 0-7, each a path x, y, z in some order.
    paths = [(1, 3), (1, 5), (2, 3), (2, 6), (4, 5), (4, 6)]
    tets = np.concatenate([np.stack([v[0], v[a], v[b], v[7]], axis=1) for a, b in paths])
    p = points[tets]
    det = np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]))
    tets[det < 0] = tets[det < 0][:, [0, 1, 3, 2]]
    return points, tets.astype(np.int64)


def numpy_boundary(tets: np.ndarray, n_vertices: int) -> np.ndarray:
    """Boundary triangles by hashing: each face's sorted vertices packed into one int64, kept when unique."""
    faces = np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 3, 2]], tets[:, [0, 1, 3]], tets[:, [0, 2, 1]]])
    s = np.sort(faces, axis=1).astype(np.int64)
    bits = int(np.ceil(np.log2(max(n_vertices, 2))))
    key = (s[:, 0] << (2 * bits)) | (s[:, 1] << bits) | s[:, 2]
    _, first, counts = np.unique(key, return_index=True, return_counts=True)
    return faces[first[counts == 1]]


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=55, help="cubes per side (6 n^3 tets)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--dir", type=Path, default=None, help="where to write the files (default: a temporary folder)")
    args = ap.parse_args()

    load_before = os.getloadavg()
    points, tets = tet_grid(args.n)
    print(f"mesh: {len(tets):,} tets, {len(points):,} vertices; {os.cpu_count()} CPUs, "
          f"load average {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f} before the run")
    ref_mesh = meshio.Mesh(points, [("tetra", tets)])
    scene = of.Scene()
    tmp = tempfile.TemporaryDirectory() if args.dir is None else None
    folder = args.dir or Path(tmp.name)
    folder.mkdir(parents=True, exist_ok=True)

    print(f"\n{'file':<22}{'size MB':>9}{'raw ms':>9}{'of ms':>9}{'meshio ms':>11}{'meshio/of':>11}{'of/raw':>8}"
          f"{'write of':>10}{'write meshio':>14}{'meshio/of':>11}")
    cases = [("msh 4.1 ascii", "msh", dict(file_format="gmsh", binary=False)),
             ("msh 4.1 binary", "msh", dict(file_format="gmsh", binary=True)),
             ("vtk ascii", "vtk", dict(file_format="vtk", binary=False)),
             ("vtk binary", "vtk", dict(file_format="vtk", binary=True))]
    for label, ext, options in cases:
        path = folder / f"grid_{label.replace(' ', '_').replace('.', '')}.{ext}"
        meshio.write(path, ref_mesh, **options)
        size = path.stat().st_size / 1e6
        raw = best(lambda: path.read_bytes(), args.repeat)

        def ours():
            vm = scene.load(path)
            assert vm.n_cells == len(tets)
            scene.remove(vm)

        t_of = best(ours, args.repeat)
        t_meshio = best(lambda: meshio.read(path), max(1, args.repeat - 1))
        vm = scene.load(path)
        np.testing.assert_array_equal(vm.cells, tets)
        out_of = folder / f"out_of.{ext}"
        out_meshio = folder / f"out_meshio.{ext}"
        w_of = best(lambda: scene.save(vm, out_of, binary=options["binary"]), args.repeat)
        w_meshio = best(lambda: meshio.write(out_meshio, ref_mesh, **options), max(1, args.repeat - 1))
        scene.remove(vm)
        print(f"{label:<22}{size:>9.1f}{raw * 1e3:>9.1f}{t_of * 1e3:>9.1f}{t_meshio * 1e3:>11.1f}{t_meshio / t_of:>10.1f}x"
              f"{t_of / raw:>7.1f}x{w_of * 1e3:>10.1f}{w_meshio * 1e3:>14.1f}{w_meshio / w_of:>10.1f}x")

    # Boundary extraction from a freshly loaded mesh (faces built inside the timing).
    path = folder / "grid_msh_41_binary.msh"
    ref_boundary = numpy_boundary(tets, len(points))

    def ours_boundary():
        vm = scene.load(path)
        b = vm.boundary_faces()
        scene.remove(vm)
        return b

    t_numpy = best(lambda: numpy_boundary(tets, len(points)), args.repeat)
    t_ours = best(ours_boundary, args.repeat)
    b = ours_boundary()
    assert len(b) == len(ref_boundary) == 12 * args.n * args.n
    np.testing.assert_array_equal(np.unique(np.sort(b, axis=1), axis=0), np.unique(np.sort(ref_boundary, axis=1), axis=0))
    vm = scene.load(path)
    t_load = best(lambda: None, 1)
    t0 = time.perf_counter()
    vm.n_faces
    t_faces = time.perf_counter() - t0
    t0 = time.perf_counter()
    vm.n_edges
    t_edges = time.perf_counter() - t0
    t0 = time.perf_counter()
    surf = scene.plugins.volume.boundary(vm)
    t_mesh = time.perf_counter() - t0
    assert surf.n_faces == len(ref_boundary)
    del t_load
    print(f"\nboundary of {len(tets):,} tets ({len(ref_boundary):,} triangles):")
    print(f"  numpy face hashing       {t_numpy * 1e3:9.1f} ms")
    print(f"  openflipper (load+faces) {t_ours * 1e3:9.1f} ms   numpy/of {t_numpy / t_ours:5.1f}x")
    print(f"  faces alone {t_faces * 1e3:.1f} ms, edges {t_edges * 1e3:.1f} ms; "
          f"scene.plugins.volume.boundary (an OpenMesh TriangleMesh) {t_mesh * 1e3:.1f} ms")
    load_after = os.getloadavg()
    print(f"\nload average {load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f} after the run")
    if tmp:
        tmp.cleanup()


if __name__ == "__main__":
    main()
