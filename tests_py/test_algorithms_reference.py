"""Independent geometric references for the algorithm tests (numpy only)."""
from __future__ import annotations

import numpy as np


def point_triangle_distance(P: np.ndarray, A: np.ndarray, B: np.ndarray, C: np.ndarray) -> np.ndarray:
    """Distances of points P (n,3) to triangles (A,B,C each (m,3)): (n,m), exact (Ericson 5.1.5)."""
    P = P[:, None, :]
    ab, ac, ap = B - A, C - A, P - A
    d1, d2 = (ab * ap).sum(-1), (ac * ap).sum(-1)
    bp = P - B
    d3, d4 = (ab * bp).sum(-1), (ac * bp).sum(-1)
    cp = P - C
    d5, d6 = (ab * cp).sum(-1), (ac * cp).sum(-1)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    denom = va + vb + vc
    denom = np.where(np.abs(denom) < 1e-300, 1e-300, denom)
    v, w = vb / denom, vc / denom
    Q = A + ab * v[..., None] + ac * w[..., None]  # interior
    def seg(X, Y, t):
        return X + (Y - X) * np.clip(t, 0, 1)[..., None]
    with np.errstate(divide="ignore", invalid="ignore"):
        t_ab = np.where(d1 - d3 != 0, d1 / (d1 - d3), 0)
        t_ac = np.where(d2 - d6 != 0, d2 / (d2 - d6), 0)
        t_bc = np.where((d4 - d3) + (d5 - d6) != 0, (d4 - d3) / ((d4 - d3) + (d5 - d6)), 0)
    regions = [
        ((d1 <= 0) & (d2 <= 0), np.broadcast_to(A, Q.shape)),
        ((d3 >= 0) & (d4 <= d3), np.broadcast_to(B, Q.shape)),
        ((d6 >= 0) & (d5 <= d6), np.broadcast_to(C, Q.shape)),
        ((vc <= 0) & (d1 >= 0) & (d3 <= 0), seg(A, B, t_ab)),
        ((vb <= 0) & (d2 >= 0) & (d6 <= 0), seg(A, C, t_ac)),
        ((va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0), seg(B, C, t_bc)),
    ]
    done = np.zeros(Q.shape[:2], bool)
    for mask, X in regions:
        m = mask & ~done
        Q = np.where(m[..., None], X, Q)
        done |= m
    return np.linalg.norm(P - Q, axis=-1)


def points_to_mesh(P: np.ndarray, V: np.ndarray, F: np.ndarray, chunk: int = 256) -> np.ndarray:
    """Distance of each point to the triangle mesh (V, F), brute force."""
    A, B, C = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    out = np.empty(len(P))
    for i in range(0, len(P), chunk):
        out[i:i + chunk] = point_triangle_distance(P[i:i + chunk], A, B, C).min(axis=1)
    return out


def hausdorff(V1, F1, V2, F2) -> float:
    """Symmetric Hausdorff distance measured at the vertices of each mesh."""
    return max(points_to_mesh(V1, V2, F2).max(), points_to_mesh(V2, V1, F1).max())


def loop_reference(V: np.ndarray, F: np.ndarray) -> np.ndarray:
    """One step of Loop subdivision of a closed mesh, by Loop's rules: the new
    vertex set (updated old vertices, then one point per edge), unordered."""
    n = len(V)
    nbrs = [set() for _ in range(n)]
    opposite: dict[tuple[int, int], list[int]] = {}
    for f in F:
        for k in range(3):
            a, b, c = int(f[k]), int(f[(k + 1) % 3]), int(f[(k + 2) % 3])
            nbrs[a] |= {b, c}
            opposite.setdefault((min(a, b), max(a, b)), []).append(c)
    out = []
    for i in range(n):
        k = len(nbrs[i])
        beta = (5 / 8 - (3 / 8 + np.cos(2 * np.pi / k) / 4) ** 2) / k
        out.append((1 - k * beta) * V[i] + beta * V[list(nbrs[i])].sum(0))
    for (a, b), (c, d) in opposite.items():
        out.append(3 / 8 * (V[a] + V[b]) + 1 / 8 * (V[c] + V[d]))
    return np.array(out)


def match_sets(X: np.ndarray, Y: np.ndarray) -> float:
    """Largest distance from a point of X to its nearest point of Y (and back)."""
    D = np.linalg.norm(X[:, None] - Y[None], axis=-1)
    return max(D.min(1).max(), D.min(0).max())
