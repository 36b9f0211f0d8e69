"""B-splines and primitive objects, as the README shows them.

    python examples/bspline_tour.py [DATA_DIR]     # DATA_DIR: ../shared/data by default
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import openflipper as of

data = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "shared" / "data"
scene = of.Scene()

# A cubic curve: control points, clamped uniform knots, no weights.
P = np.array([[0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 1, 0], [4, 0, 2], [5, 1, 1]], dtype=float)
U = [0, 0, 0, 0, 1 / 3, 2 / 3, 1, 1, 1, 1]
c = scene.add(of.BSplineCurve(degree=3, control_points=P, knots=U, weights=None))
t = np.linspace(0, 1, 1000)
points = c.evaluate(t)
d = c.derivatives(t, order=2)
print(f"curve: {points.shape} points, derivatives {d.shape}, length {c.arc_length():.6f}")
scene.plugins.bspline.insert_knot(c, u=0.5, times=1)
print(f"after insert_knot: {c.n_control_points} control points, same curve: {np.abs(c.evaluate(t) - points).max() < 1e-12}")
scene.plugins.bspline.elevate_degree(c)
print(f"after elevate_degree: degree {c.degree}, same curve: {np.abs(c.evaluate(t) - points).max() < 1e-12}")
params, near = c.closest_point(np.array([[2.0, 0.0, 0.0]]))
print(f"closest point to (2, 0, 0) at t = {params[0]:.6f}")

fit = scene.plugins.bspline.fit_curve(points[::10], degree=3, count=12)
print(f"fit: {fit.n_control_points} control points, max error {np.linalg.norm(fit.closest_point(points)[1] - points, axis=1).max():.2e}")

# The Utah teapot: 32 bicubic Bezier patches, tessellated into one mesh.
teapot = scene.load(data / "nurbs" / "teapot")
patches = [scene.object(i) for i in scene.children(teapot.id)]
grid = patches[0].evaluate_grid(np.linspace(0, 1, 5), np.linspace(0, 1, 5))
mesh = scene.plugins.bspline.to_mesh(teapot, tolerance=1e-3)
print(f"teapot: {len(patches)} patches, grid {grid.shape}, mesh of {mesh.n_faces} faces, area {mesh.info()['area']:.4f}")

light = scene.add(of.Light(kind="directional", direction=(0, -1, -1)))
camera = scene.add(of.Camera(position=(0, 2, 6), target=(0, 1, 0)))
print(f"light: {light.kind} {light.direction}; camera frustum corners {camera.frustum_corners().shape}")

other = of.Scene()
other.replay(scene.script_log())
same = np.asarray(other.object(c.id).control_points).tobytes() == np.asarray(c.control_points).tobytes()
print(f"replayed scene matches bit for bit: {same}")
