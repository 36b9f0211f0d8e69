#!/usr/bin/env python3
"""B-spline evaluation: openflipper against geomdl, splipy and a vectorized
numpy de Boor (written here), in one run.

Tasks:
  surface  a bicubic B-spline surface (20 x 20 control net, clamped uniform
           knots) on a 1000 x 1000 parameter grid: BSplineSurface.evaluate_grid
           vs splipy Surface(u, v), numpy (basis matrices from a vectorized
           Cox-de Boor triangle, then one einsum), geomdl evaluate_list
  curve    a cubic B-spline curve (50 control points) at 1,000,000 sorted
           parameters: BSplineCurve.evaluate vs splipy Curve(t), numpy
           (vectorized de Boor: searchsorted spans, the triangular scheme
           over all points at once), geomdl evaluate_list

geomdl is pure Python and runs a sample (--geomdl-points) of the
parameters; its time is scaled to the full count (it is linear in the
points) and marked so. Every result is checked against ours first (max
difference printed). Times are the fastest of --repeat runs. ratio = peer
time / our time (> 1: we are faster); the target is >= 10 against the
fastest peer. The machine's load average is printed before and after:
time when no build runs.

    PYTHONPATH=<build>/pydev python bench/bench_bspline.py [--repeat 5] [--grid 1000] [--points 1000000]
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

import openflipper as of


def clamped_knots(n: int, p: int) -> np.ndarray:
    return np.concatenate([np.zeros(p), np.linspace(0, 1, n - p + 1), np.ones(p)])


def best(fn, repeat: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def numpy_basis(U: np.ndarray, p: int, n: int, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Spans (m,) and the p + 1 nonzero basis functions (m, p + 1) at t, vectorized (P&T A2.2)."""
    span = np.clip(np.searchsorted(U, t, side="right") - 1, p, n - 1)
    N = np.zeros((len(t), p + 1))
    N[:, 0] = 1.0
    left = np.empty((len(t), p + 1))
    right = np.empty((len(t), p + 1))
    for j in range(1, p + 1):
        left[:, j] = t - U[span + 1 - j]
        right[:, j] = U[span + j] - t
        saved = np.zeros(len(t))
        for r in range(j):
            temp = N[:, r] / (right[:, r + 1] + left[:, j - r])
            N[:, r] = saved + right[:, r + 1] * temp
            saved = left[:, j - r] * temp
        N[:, j] = saved
    return span, N


def numpy_curve(U, p, P, t):
    """Vectorized de Boor: the triangular scheme on all parameters at once."""
    n = len(P)
    k = np.clip(np.searchsorted(U, t, side="right") - 1, p, n - 1)
    d = P[k[:, None] - p + np.arange(p + 1)[None, :]]  # (m, p + 1, 3)
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            lo = U[j + k - p]
            alpha = (t - lo) / (U[j + 1 + k - r] - lo)
            d[:, j] = (1 - alpha)[:, None] * d[:, j - 1] + alpha[:, None] * d[:, j]
    return d[:, p]


def numpy_grid(U, V, p, q, P, u, v):
    """Dense basis matrices from numpy_basis, contracted with the net in one einsum."""
    def matrix(K, deg, n, t):
        span, N = numpy_basis(K, deg, n, t)
        B = np.zeros((len(t), n))
        rows = np.repeat(np.arange(len(t)), deg + 1)
        B[rows, (span[:, None] - deg + np.arange(deg + 1)).ravel()] = N.ravel()
        return B

    Bu, Bv = matrix(U, p, P.shape[0], u), matrix(V, q, P.shape[1], v)
    return np.einsum("ai,ijk,bj->abk", Bu, P, Bv, optimize=True)


def report(task: str, rows: list[tuple[str, float, str]], ours: float) -> None:
    print(f"\n{task}")
    print(f"  {'implementation':32s} {'time [s]':>10s} {'ratio':>9s}  note")
    print(f"  {'openflipper':32s} {ours:10.4f} {1.0:9.2f}")
    for name, t, note in rows:
        print(f"  {name:32s} {t:10.4f} {t / ours:9.2f}  {note}")
    fastest = min(rows, key=lambda r: r[1])
    print(f"  fastest peer: {fastest[0]}, {fastest[1] / ours:.1f}x slower than ours (target >= 10x)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--grid", type=int, default=1000)
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--geomdl-points", type=int, default=20_000)
    args = ap.parse_args()
    print(f"load average before: {os.getloadavg()}, cores: {os.cpu_count()}")
    import geomdl
    import splipy
    from geomdl import BSpline

    rng = np.random.default_rng(0)

    # Surface.
    p = q = 3
    nu = nv = 20
    P = np.zeros((nu, nv, 3))
    P[..., 0], P[..., 1] = np.meshgrid(np.linspace(0, 1, nu), np.linspace(0, 1, nv), indexing="ij")
    P[..., 2] = rng.uniform(-0.2, 0.2, (nu, nv))
    U, V = clamped_knots(nu, p), clamped_knots(nv, q)
    s = of.BSplineSurface(degree=(p, q), control_points=P, knots=(U, V))
    u = v = np.linspace(0, 1, args.grid)
    ours, ref = best(lambda: s.evaluate_grid(u, v), args.repeat)
    rows = []
    basis_u, basis_v = splipy.BSplineBasis(p + 1, U), splipy.BSplineBasis(q + 1, V)
    # splipy stores the net with the first index running fastest.
    sp = splipy.Surface(basis_u, basis_v, P.transpose(1, 0, 2).reshape(-1, 3))
    t, out = best(lambda: sp(u, v), args.repeat)
    rows.append((f"splipy {splipy.__version__}", t, f"max diff {np.abs(out - ref).max():.1e}"))
    t, out = best(lambda: numpy_grid(U, V, p, q, P, u, v), args.repeat)
    rows.append((f"numpy {np.__version__} (basis + einsum)", t, f"max diff {np.abs(out - ref).max():.1e}"))
    g = BSpline.Surface()
    g.degree_u, g.degree_v = p, q
    g.ctrlpts_size_u, g.ctrlpts_size_v = nu, nv
    g.ctrlpts = P.reshape(-1, 3).tolist()
    g.knotvector_u, g.knotvector_v = U.tolist(), V.tolist()
    side = max(2, int(np.sqrt(args.geomdl_points)))
    pairs = [(float(a), float(b)) for a in u[:: max(1, args.grid // side)][:side] for b in v[:: max(1, args.grid // side)][:side]]
    t0 = time.perf_counter()
    gout = np.array(g.evaluate_list(pairs))
    tg = (time.perf_counter() - t0) * (args.grid * args.grid) / len(pairs)
    gref = s.evaluate(np.array([a for a, _ in pairs]), np.array([b for _, b in pairs]))
    rows.append((f"geomdl {geomdl.__version__}", tg, f"{len(pairs)} points, scaled; max diff {np.abs(gout - gref).max():.1e}"))
    report(f"surface: bicubic {nu}x{nv} net on a {args.grid}x{args.grid} grid", rows, ours)

    # Curve.
    n = 50
    Pc = rng.uniform(-1, 1, (n, 3))
    Uc = clamped_knots(n, 3)
    c = of.BSplineCurve(degree=3, control_points=Pc, knots=Uc)
    tt = np.linspace(0, 1, args.points)
    ours, ref = best(lambda: c.evaluate(tt), args.repeat)
    rows = []
    spc = splipy.Curve(splipy.BSplineBasis(4, Uc), Pc)
    t, out = best(lambda: spc(tt), args.repeat)
    rows.append((f"splipy {splipy.__version__}", t, f"max diff {np.abs(out - ref).max():.1e}"))
    t, out = best(lambda: numpy_curve(Uc, 3, Pc, tt), args.repeat)
    rows.append((f"numpy {np.__version__} (de Boor)", t, f"max diff {np.abs(out - ref).max():.1e}"))
    gc = BSpline.Curve()
    gc.degree = 3
    gc.ctrlpts = Pc.tolist()
    gc.knotvector = Uc.tolist()
    sample = tt[:: max(1, args.points // args.geomdl_points)]
    t0 = time.perf_counter()
    gout = np.array(gc.evaluate_list(sample.tolist()))
    tg = (time.perf_counter() - t0) * args.points / len(sample)
    rows.append((f"geomdl {geomdl.__version__}", tg, f"{len(sample)} points, scaled; max diff {np.abs(gout - c.evaluate(sample)).max():.1e}"))
    report(f"curve: cubic, {n} control points, {args.points:,} parameters", rows, ours)
    print(f"\nload average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
