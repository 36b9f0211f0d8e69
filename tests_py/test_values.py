"""Values crossing the function registry keep their types: ints stay ints,
numpy arrays arrive exactly, masks are never read as indices."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of


@pytest.fixture()
def cube(tmp_path):
    scene = of.Scene()
    mesh = scene.add(of.TriangleMesh.from_arrays(
        np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float),
        np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                  [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])))
    return scene, mesh


def test_counts_in_results_are_ints(cube):
    scene, mesh = cube
    r = scene.plugins.repair.merge_duplicate_vertices(mesh)
    assert r["vertices"] == 8 and type(r["vertices"]) is int, r
    assert all(type(v) is int for k, v in r.items()), r


def test_int_parameter_bounds_are_ints():
    of.plugins.ensure_loaded()
    for spec in of._core.functions(""):
        for p in spec["params"]:
            if p["type"] == "int":
                for bound in (p["min"], p["max"]):
                    assert bound is None or type(bound) is int, (spec["plugin"], spec["name"], p)


def test_numpy_index_arrays_select_exactly_and_masks_are_refused(cube):
    scene, mesh = cube
    scene.plugins.selection.select_vertices(mesh, np.array([1, 6], dtype=np.int32))
    assert np.flatnonzero(mesh.selection.vertices).tolist() == [1, 6]
    mask = mesh.points[:, 2] > 0.5
    with pytest.raises(ValueError, match="bool mask"):
        scene.plugins.selection.select_vertices(mesh, mask)
    with pytest.raises(ValueError, match="bool mask"):
        scene.plugins.selection.select_vertices(mesh, [True, False])
    assert np.flatnonzero(mesh.selection.vertices).tolist() == [1, 6]


def test_huge_ints_get_a_message_naming_the_range(cube):
    scene, mesh = cube
    with pytest.raises(ValueError, match="64 bits"):
        scene.plugins.selection.select_vertices(mesh, [2**70])


def test_array_literal_round_trips_bit_for_bit():
    a = np.array([[0.1, -2.0, 1e-300], [np.pi, 7.0, -0.0]])
    b = of.array("float64", (2, 3), __import__("base64").b64encode(a.tobytes()).decode())
    assert b.dtype == a.dtype and b.shape == a.shape and b.tobytes() == a.tobytes()
    with pytest.raises(ValueError, match="needs 48 bytes"):
        of.array("float64", (2, 3), "AAAA")
