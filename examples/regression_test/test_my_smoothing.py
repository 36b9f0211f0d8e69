"""Image-regression tests for your own algorithm with openflipper.testing (a pytest plug-in, installed
with the package): the fixtures give a scene and the data folder; assert_image_matches compares a snapshot
with the accepted references of a case.

    pytest examples/regression_test --of-data-dir=../shared/data --of-reference-dir=my_references
    pytest ... --of-accept                # the first run: accept the pictures as references
"""
from __future__ import annotations

import numpy as np

from openflipper.testing import assert_image_matches


def my_smoothing(scene, mesh, strength: int) -> None:
    """The algorithm under test: here, the smoother plug-in with a strength of our own."""
    scene.plugins.smoother.smooth(mesh, iterations=5 * strength)


def test_my_smoothing_looks_as_accepted(of_scene, of_data_dir):
    mesh = of_scene.load(str(of_data_dir / "meshes" / "bunny.off"))
    my_smoothing(of_scene, mesh, strength=4)
    image = of_scene.snapshot(240, 180, draw_mode="flat")
    # A case of the reference pool (<reference dir>/my_smoothing/bunny/<n>.png): any accepted image matches.
    assert_image_matches(image, "my_smoothing/bunny", max_differing_fraction=0.005)


def test_my_smoothing_moves_vertices_but_keeps_the_count(of_scene, of_data_dir):
    mesh = of_scene.load(str(of_data_dir / "meshes" / "bunny.off"))
    before = mesh.points.copy()
    my_smoothing(of_scene, mesh, strength=1)
    assert mesh.n_vertices == len(before) and not np.array_equal(mesh.points, before)
