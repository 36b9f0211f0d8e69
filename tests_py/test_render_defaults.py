"""What a user sees without asking: driver limits met with a warning, missing colors warned about once, point
clouds shaded, vertex and edge selections drawn (the selection mode alone too)."""
from __future__ import annotations

import logging
import re

import numpy as np
import pytest

import openflipper as of


def test_samples_above_the_driver_maximum_are_clamped_with_a_warning(scene, caplog):
    V = np.array([(-0.6, -0.4, 0), (0.7, -0.3, 0), (0.1, 0.7, 0)], dtype=np.float64)
    scene.add(of.TriangleMesh.from_arrays(V, np.array([(0, 1, 2)], dtype=np.int64)))
    v = scene.view(64, 48)
    v.samples = 16
    with caplog.at_level(logging.WARNING, logger="openflipper"):
        img = v.snapshot()  # "framebuffer incomplete" before, where the driver allows fewer
    assert np.any(img[..., :3] != 255)
    notes = [r.getMessage() for r in caplog.records if "exceeds this driver's maximum" in r.getMessage()]
    if notes:  # llvmpipe allows fewer than 16
        maximum = int(re.search(r"maximum of (\d+)", notes[0]).group(1))
        assert notes[0].startswith("samples=16 ") and 0 <= maximum < 16
        v.samples = maximum
        np.testing.assert_array_equal(v.snapshot(), img)  # the same as asking for the maximum itself


def test_color_modes_without_the_data_warn_once_per_object(scene, data_dir, caplog):
    mesh = scene.load(str(data_dir / "meshes" / "bunny.off"))  # no colors, no texture coordinates
    mesh.name = "bunny_warned_once"                  # warnings are once per process: a name no other test uses
    v = scene.view(64, 48)
    for mode, what in (("vertex_colors", "vertex colors"), ("face_colors", "face colors"), ("textured", "texture coordinates")):
        v.draw_mode = mode
        caplog.clear()
        with caplog.at_level(logging.WARNING, logger="openflipper"):
            img = v.snapshot()
            v.snapshot()
        notes = [r.getMessage() for r in caplog.records if "has no" in r.getMessage()]
        assert notes == [f"TriangleMesh '{mesh.name}' has no {what}: draw mode {mode} shows its base color"]
        assert np.any(img[..., :3] != 255)  # drawn in its base color, not left out


def blinn_phong(normal, base=(0.75, 0.75, 0.78)):
    """The shaded renderer's lighting (renderer.cpp default_lights, shader_gen.cpp) for a view along -z."""
    n = np.asarray(normal, dtype=np.float64)
    n /= np.linalg.norm(n)
    base, view_dir = np.asarray(base), np.array([0.0, 0.0, 1.0])
    lit = base * 0.15
    for d, c in (((0, 0, 1), 0.55), ((0.6, 0.7, 0.4), 0.30), ((-0.7, -0.2, 0.5), (0.20, 0.20, 0.22))):
        ld = np.asarray(d, dtype=np.float64) / np.linalg.norm(d)
        diffuse = max(n @ ld, 0.0)
        h = (ld + view_dir) / np.linalg.norm(ld + view_dir)
        spec = max(n @ h, 0.0) ** 32 if diffuse > 0 else 0.0
        lit = lit + np.asarray(c) * (base * diffuse + 0.3 * spec)
    return np.clip(lit, 0, 1) * 255


@pytest.mark.parametrize("normal", [(0, 0, 1), (0.6, 0.0, 0.8), (-0.3, 0.5, 0.81), (0, 0, -1)])
def test_point_clouds_are_lit_by_their_normals(scene, normal):
    pc = scene.add(of.PointCloud.from_arrays(np.zeros((1, 3)), normals=np.array([normal], dtype=np.float64)))
    v = scene.view(33, 33)
    v.camera.look_at((0, 0, 2), (0, 0, 0), (0, 1, 0))
    v.camera.orthographic()
    img = v.snapshot()[..., :3].astype(np.float64)
    sprite = np.any(img != 255, axis=-1)
    assert 4 <= sprite.sum() <= 25
    expected = blinn_phong(np.array(normal) * (1 if normal[2] >= 0 else -1))  # two-sided: a normal facing away turns
    assert np.abs(img[sprite] - expected).max() <= 2
    assert pc.n_vertices == 1


def test_point_clouds_without_normals_are_shaded_as_spheres(scene, data_dir):
    scene.add(of.PointCloud.from_arrays(np.zeros((1, 3))))
    v = scene.view(33, 33)
    v.camera.look_at((0, 0, 2), (0, 0, 0), (0, 1, 0))
    v.camera.orthographic()
    img = v.snapshot()[..., :3].astype(np.float64)
    sprite = img[np.any(img != 255, axis=-1)]
    assert len(np.unique(sprite, axis=0)) > 1  # not one flat color
    bunny = of.Scene()
    bunny.load(str(data_dir / "pointclouds" / "bun000.ply"))
    gray = bunny.view(160, 120).snapshot()[..., 0]
    assert len(np.unique(gray[gray != 255])) > 20  # shaded, not a flat silhouette


def grid_mesh(n=6):
    xs = np.linspace(-0.8, 0.8, n)
    P = np.array([(x, y, 0.0) for y in xs for x in xs])
    F = []
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            F += [(a, a + 1, a + n + 1), (a, a + n + 1, a + n)]
    return of.TriangleMesh.from_arrays(P, np.array(F, dtype=np.int64))


def is_selection_red(px):
    return (px[..., 0] > 200) & (px[..., 1] < 90) & (px[..., 2] < 90)


@pytest.mark.parametrize("mode", ["smooth", "wireframe", "flat+wireframe", "selection"])
def test_vertex_and_edge_selections_are_drawn(scene, mode):
    mesh = scene.add(grid_mesh())
    v = scene.view(96, 96)
    v.camera.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0))
    v.draw_mode = mode
    before = v.snapshot()
    assert not is_selection_red(before).any()
    assert np.any(before[..., :3] != 255)  # the selection mode alone draws the surface
    mesh.selection.vertices[[7, 20]] = True
    a, b = 14, 15  # vertices (0, 0) +- one step in x on the 6 x 6 grid: an edge between them
    edge = mesh.edge_index(a, b)
    assert edge >= 0
    mesh.selection.edges[edge] = True
    mesh.update(of.Update.SELECTION)
    img = v.snapshot()
    red = is_selection_red(img)
    P = mesh.points
    for i in (7, 20):  # each selected vertex shows at its projection
        x, y, _ = v.camera.project(P[i])
        assert red[int(y) - 1:int(y) + 2, int(x) - 1:int(x) + 2].all()
    for t in (0.3, 0.5, 0.7):  # and the selected edge along its projection
        x, y, _ = v.camera.project(P[a] * (1 - t) + P[b] * t)
        assert red[int(y), int(x)]
    assert red.sum() < 0.1 * red.size  # nothing else
