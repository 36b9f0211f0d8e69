"""Small meshes built in code for the integrity tests (issue 18)."""
from __future__ import annotations

import numpy as np

import openflipper as of


def grid_points_faces(n: int, bump: float = 0.1) -> tuple[np.ndarray, np.ndarray]:
    """An n x n vertex grid, curved by `bump`, of 2 (n-1)^2 triangles."""
    x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    pts = np.c_[x.ravel(), y.ravel(), bump * np.sin(3 * x.ravel()) * np.cos(2 * y.ravel())]
    i = np.arange(n * n).reshape(n, n)
    a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, :-1].ravel(), i[1:, 1:].ravel()
    return pts, np.r_[np.c_[a, b, d], np.c_[a, d, c]]


def grid_mesh(n: int, bump: float = 0.1) -> of.TriangleMesh:
    return of.TriangleMesh.from_arrays(*grid_points_faces(n, bump))
