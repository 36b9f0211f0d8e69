"""Discrete curvature against analytic values (sphere, torus) and the
discrete Gauss-Bonnet theorem on real meshes."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of


@pytest.mark.parametrize("r", [0.5, 2.0])
def test_sphere_has_h_one_over_r_and_k_one_over_r2(scene, r):
    m = scene.plugins.primitives.sphere(radius=r, subdivisions=4)
    H, K = scene.plugins.curvature.mean(m), scene.plugins.curvature.gaussian(m)
    assert H.shape == K.shape == (m.n_vertices,)
    assert np.abs(H * r - 1).max() < 1e-3 and np.abs(K * r * r - 1).max() < 2e-3
    k1, k2 = scene.plugins.curvature.principal(m, which="max"), scene.plugins.curvature.principal(m, which="min")
    assert np.abs(k1 * r - 1).max() < 0.05 and np.all(k1 >= k2)


def test_torus_matches_analytic_curvatures(scene):
    R, r = 1.0, 0.3
    m = scene.plugins.primitives.torus(major_radius=R, minor_radius=r, segments=160, tube_segments=80)
    V = np.array(m.points)
    cos_v = (np.hypot(V[:, 0], V[:, 1]) - R) / r
    H_ref = (R + 2 * r * cos_v) / (2 * r * (R + r * cos_v))
    K_ref = cos_v / (r * (R + r * cos_v))
    H, K = scene.plugins.curvature.mean(m), scene.plugins.curvature.gaussian(m)
    assert np.abs(H - H_ref).max() < 1e-3 * np.abs(H_ref).max()
    assert np.abs(K - K_ref).max() < 1e-3 * np.abs(K_ref).max()
    assert (K > 0).sum() == pytest.approx((cos_v > 0).sum(), abs=2 * 160)  # outer half elliptic, inner hyperbolic


def euler_characteristic(m):
    F = np.array(m.faces)
    E = np.unique(np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    return len(np.unique(F)) - len(E) + len(F)


@pytest.mark.parametrize("name", ["bunny.off", "fertility.off", "3holes.off", "camelhead.off", "mech-holes-shark.off"])
def test_gauss_bonnet_on_real_meshes(scene, data_dir, name):
    m = scene.load(data_dir / "meshes" / name)
    K, A = scene.plugins.curvature.gaussian(m), scene.plugins.curvature.vertex_areas(m)
    assert A.sum() == pytest.approx(m.info()["area"], rel=1e-9)
    assert (K * A).sum() == pytest.approx(2 * np.pi * euler_characteristic(m), abs=1e-6)


def test_flat_grid_has_zero_interior_curvature(scene):
    m = scene.plugins.primitives.plane(x_segments=6, y_segments=6)
    V = np.array(m.points)
    inner = (np.abs(V[:, 0]) < 0.49) & (np.abs(V[:, 1]) < 0.49)
    assert np.abs(scene.plugins.curvature.mean(m)[inner]).max() < 1e-12
    assert np.abs(scene.plugins.curvature.gaussian(m)[inner]).max() < 1e-9


def test_colorize_sets_colors_and_undo_removes_them(scene):
    m = scene.plugins.primitives.torus()
    assert m.vertex_colors is None
    limit = scene.plugins.curvature.colorize(m, kind="gaussian")
    K = scene.plugins.curvature.gaussian(m)
    assert limit == pytest.approx(np.percentile(np.abs(K), 95, method="lower"))
    C = np.array(m.vertex_colors)
    assert np.all(C[K > limit / 2, 2] < 1) and np.all(C[K > 0, 0] == 1)  # positive: red
    assert np.all(C[K < -limit / 2, 0] < 1) and np.all(C[K < 0, 2] == 1)  # negative: blue
    assert "scene.plugins.curvature.colorize(" in scene.script_log()[-1]
    scene.undo(m)
    assert m.vertex_colors is None


def test_bad_input_raises_and_changes_nothing(scene, data_dir):
    q = scene.load(data_dir / "meshes" / "torus_quad.off")
    with pytest.raises(ValueError, match="TriangleMesh"):
        scene.plugins.curvature.mean(q)
    m = scene.plugins.primitives.sphere()
    with pytest.raises(ValueError, match="limit"):
        scene.plugins.curvature.colorize(m, limit=-1.0)
    with pytest.raises(ValueError):
        scene.plugins.curvature.colorize(m, kind="median")
    assert m.vertex_colors is None and scene.undo_count(m) == 0
