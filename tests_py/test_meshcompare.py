"""meshcompare against a brute-force numpy point-to-triangle reference and
against known offsets (translated and rotated grids, scaled spheres)."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from test_algorithms_reference import points_to_mesh


def arrays(m):
    return np.array(m.points, copy=True), np.array(m.faces, copy=True)


def test_vertex_only_distances_match_brute_force(scene, data_dir):
    a = scene.load(data_dir / "meshes" / "decimated-knight.off")
    V, F = arrays(a)
    rng = np.random.default_rng(3)
    b = scene.add(of.TriangleMesh.from_arrays(V * 1.03 + rng.normal(scale=2e-3, size=V.shape), F))
    r = scene.plugins.meshcompare.compare(a, b, samples=0)
    d_ab, d_ba = points_to_mesh(V, *arrays(b)), points_to_mesh(np.array(b.points), V, F)
    assert r["a_samples"] == r["b_samples"] == len(V)
    assert r["a_to_b_max"] == pytest.approx(d_ab.max(), rel=1e-12, abs=1e-15)
    assert r["b_to_a_max"] == pytest.approx(d_ba.max(), rel=1e-12, abs=1e-15)
    assert r["hausdorff"] == pytest.approx(max(d_ab.max(), d_ba.max()), rel=1e-12)
    assert r["mean"] == pytest.approx((d_ab.mean() + d_ba.mean()) / 2, rel=1e-12)
    vd = scene.plugins.meshcompare.vertex_distances(a, b)
    assert vd.shape == (len(V),) and np.allclose(vd, d_ab, rtol=1e-12, atol=1e-15)


def test_surface_samples_add_distance_and_stay_below_the_true_bound(scene, data_dir):
    a = scene.load(data_dir / "meshes" / "decimated-knight.off")
    b = scene.add(of.TriangleMesh.from_arrays(np.array(a.points) * 1.02, np.array(a.faces)))
    r0 = scene.plugins.meshcompare.compare(a, b, samples=0)
    r1 = scene.plugins.meshcompare.compare(a, b, samples=20000, seed=5)
    assert r1["a_samples"] == len(a.points) + 20000
    assert r1["hausdorff"] >= r0["hausdorff"]
    # the true Hausdorff distance of x and 1.02 x is at most 0.02 |x|max
    assert r1["hausdorff"] <= 0.02 * np.linalg.norm(np.array(a.points), axis=1).max() + 1e-12
    assert scene.plugins.meshcompare.compare(a, b, samples=20000, seed=5) == r1  # deterministic


def test_identical_meshes_are_at_zero(scene):
    a = scene.plugins.primitives.torus()
    r = scene.plugins.meshcompare.compare(a, a, samples=5000)
    assert r["hausdorff"] < 1e-12 and r["normal_deviation_max"] < 1e-5


def test_translated_grid_is_at_its_offset_and_rotated_grid_at_its_angle(scene):
    a = scene.plugins.primitives.plane(width=2.0, height=2.0, x_segments=8, y_segments=8)
    V, F = arrays(a)
    b = scene.add(of.TriangleMesh.from_arrays(V + [0, 0, 0.3], F))
    r = scene.plugins.meshcompare.compare(a, b, samples=5000)
    assert r["hausdorff"] == pytest.approx(0.3, abs=1e-12) and r["mean"] == pytest.approx(0.3, abs=1e-12)
    assert r["normal_deviation_max"] < 1e-6
    angle = np.radians(10)
    R = np.array([[1, 0, 0], [0, np.cos(angle), -np.sin(angle)], [0, np.sin(angle), np.cos(angle)]])
    c = scene.add(of.TriangleMesh.from_arrays(V @ R.T * 0.5, F))  # inside a's extent: every normal pair at 10 deg
    r = scene.plugins.meshcompare.compare(c, a, samples=5000)
    assert r["a_to_b_max"] == pytest.approx(0.5 * np.sin(angle), rel=1e-9)  # the tilted edge's height
    assert r["normal_deviation"] == pytest.approx(10.0, abs=1e-6)


def test_sphere_against_scaled_sphere(scene):
    a = scene.plugins.primitives.sphere(radius=1.0, subdivisions=4)
    b = scene.plugins.primitives.sphere(radius=1.1, subdivisions=4)
    r = scene.plugins.meshcompare.compare(a, b, samples=20000)
    # tessellation: edges of about 0.077 radians, chord sag below r (1 - cos(0.077 / 2)) < 1e-3
    assert r["hausdorff"] == pytest.approx(0.1, abs=1e-3)
    assert r["mean"] == pytest.approx(0.1, abs=1e-3)


def test_poly_meshes_and_bad_arguments(scene, data_dir, tmp_path):
    q = scene.load(data_dir / "meshes" / "torus_quad.off")
    assert q.type_name == "PolyMesh"
    assert scene.plugins.meshcompare.compare(q, q, samples=1000)["hausdorff"] < 1e-12
    with pytest.raises(ValueError, match="samples"):
        scene.plugins.meshcompare.compare(q, q, samples=-1)
    empty = scene.add(of.TriangleMesh.from_arrays(np.zeros((3, 3)), np.zeros((0, 3), np.int32)))
    with pytest.raises(ValueError, match="no faces"):
        scene.plugins.meshcompare.compare(q, empty)
    flat = scene.add(of.TriangleMesh.from_arrays(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0.0]]),
                                                 np.array([[0, 1, 2], [1, 3, 2]], np.int32)))  # zero area
    r = scene.plugins.meshcompare.compare(flat, flat, samples=1000)
    assert r["a_samples"] == 4 and r["hausdorff"] == 0  # no area to sample: the vertices only
    V = np.array(q.points, copy=True)
    V[0, 0] = np.nan
    with pytest.raises(ValueError, match="non-finite"):  # refused where it is set
        of.PolyMesh.from_csr(V, np.array(q.face_indices), np.array(q.face_offsets))
    nan_file = tmp_path / "nan_corner.off"  # a reader keeps such data (with a warning): the function refuses it
    nan_file.write_text("OFF\n4 2 0\nnan 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 2 3\n")
    bad = scene.load(nan_file)
    with pytest.raises(ValueError, match="non-finite"):
        scene.plugins.meshcompare.compare(q, bad)
    cloud = scene.add(of.PointCloud.from_arrays(np.zeros((4, 3))))
    with pytest.raises(ValueError, match="TriangleMesh or PolyMesh"):
        scene.plugins.meshcompare.compare(q, cloud)
    assert not any("meshcompare" in line for line in scene.script_log())  # measures, changes nothing


def test_compare_runs_as_a_cancellable_job(scene, data_dir):
    a = scene.load(data_dir / "meshes" / "bunny.off")
    job = scene.plugins.meshcompare.compare(a, a, samples=10**8, background=True)
    while job.progress <= 0.05 and not job.done():  # past building the trees, into the distances
        job.wait(0.005)
    assert not job.done()
    job.cancel()
    with pytest.raises(of.Cancelled):
        job.result()
