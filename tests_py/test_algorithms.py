"""Algorithm plug-ins against independent references (hand-computed Loop
positions, brute-force Hausdorff distances, OpenMesh's command-line tools)."""
from __future__ import annotations

import shutil
import subprocess
import time

import numpy as np
import pytest

import openflipper as of
from test_algorithms_reference import loop_reference, match_sets

MESHES = "meshes"


def arrays(m):
    return np.array(m.points, copy=True), np.array(m.faces, copy=True)


def hausdorff(scene, a, b):
    """Symmetric Hausdorff distance at the vertices of both meshes, by meshcompare with samples=0: the
    measure test_meshcompare checks against the brute-force numpy reference (which takes ~20 s here)."""
    return scene.plugins.meshcompare.compare(a, b, samples=0)["hausdorff"]


def tetrahedron(scene):
    V = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], float)
    F = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], np.int32)
    return scene.add(of.TriangleMesh.from_arrays(V, F))


def cube(scene):
    V = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    Q = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    F = np.array([t for a, b, c, d in Q for t in ([a, b, c], [a, c, d])], np.int32)
    return scene.add(of.TriangleMesh.from_arrays(V, F))


# -- decimater ---------------------------------------------------------------

def test_decimate_reaches_exact_vertex_count_within_hausdorff_bound(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    ref = scene.add(of.TriangleMesh.from_arrays(*arrays(m)))
    bound = 0.0015  # about 1% of the bounding box
    r = scene.plugins.decimater.decimate(m, vertices=1200, hausdorff=bound)
    assert m.n_vertices == 1200 and r["vertices"] == 1200
    assert m.info()["boundary_loops"] == 0 and m.info()["non_manifold_edges"] == 0
    assert hausdorff(scene, m, ref) <= bound * 1.001


def test_decimate_exact_face_count(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    scene.plugins.decimater.decimate(m, faces=2000)
    assert m.n_faces == 2000


def test_decimate_max_error_only(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    n0 = m.n_vertices
    scene.plugins.decimater.decimate(m, max_error=0.0005)
    assert 0 < m.n_vertices < n0


def test_decimate_locks_selected_vertices(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    V0 = np.array(m.points, copy=True)
    m.selection.vertices[:200] = True
    scene.plugins.decimater.decimate(m, vertices=500, lock_selected=True)
    V1 = np.array(m.points)
    # every locked vertex survives at its position
    d = np.linalg.norm(V0[:200, None] - V1[None], axis=-1).min(1)
    assert d.max() == 0


def test_decimate_agrees_with_openmesh_commandline(scene, data_dir, tmp_path):
    exe = shutil.which("OpenMesh-commandlineDecimater") or shutil.which("commandlineDecimater")
    if exe is None:
        pytest.skip("OpenMesh command-line decimater not installed")
    src = data_dir / MESHES / "bunny.off"
    out = tmp_path / "ref.off"
    subprocess.run([exe, "-M", "Q", "-n", "-1000", "-i", str(src), "-o", str(out)], check=True, capture_output=True)
    ref = scene.load(out)
    m = scene.load(src)
    scene.plugins.decimater.decimate(m, vertices=1000, method="openmesh", prevent_flips=False)
    assert m.n_vertices == ref.n_vertices == 1000
    diag = np.linalg.norm(np.subtract(*m.bounding_box()))
    assert hausdorff(scene, m, ref) < 0.01 * diag


def triangle_shape(m):
    """Per face: the smallest angle (degrees) and longest edge^2 / (2 area), ModAspectRatio's measure."""
    V, F = arrays(m)
    P = V[F]
    ang = []
    for i in range(3):
        a, b = P[:, (i + 1) % 3] - P[:, i], P[:, (i + 2) % 3] - P[:, i]
        ang.append(np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), (a * b).sum(1))))
    e2 = (np.linalg.norm(P - np.roll(P, -1, axis=1), axis=-1) ** 2).max(1)
    return np.min(ang, axis=0), e2 / np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)


def test_decimate_shape_modules_improve_triangles(scene, data_dir):
    plain = scene.load(data_dir / MESHES / "bunny.off")
    _, aspect0 = triangle_shape(plain)
    scene.plugins.decimater.decimate(plain, vertices=500, placement="vertex")  # as the modules need
    min_angle, aspect = triangle_shape(plain)
    m = scene.load(data_dir / MESHES / "bunny.off")
    assert scene.plugins.decimater.decimate(m, vertices=500, aspect_ratio=3.0)["vertices"] == 500
    assert (triangle_shape(m)[1] > 3).mean() <= min((aspect0 > 3).mean(), 0.2 * (aspect > 3).mean())
    r = scene.load(data_dir / MESHES / "bunny.off")
    res = scene.plugins.decimater.decimate(r, vertices=500, roundness=20.0)
    assert res["vertices"] > 500  # slivers would be needed to go further
    assert (triangle_shape(r)[0] < 20).mean() < 0.75 * (min_angle < 20).mean()


def test_decimate_normal_deviation_and_edge_length_stop_early(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    assert scene.plugins.decimater.decimate(m, vertices=500, normal_deviation=15.0)["vertices"] > 1000
    m = scene.load(data_dir / MESHES / "bunny.off")
    V, F = arrays(m)
    shortest = np.linalg.norm(V[F] - V[np.roll(F, 1, axis=1)], axis=-1).min()
    r = scene.plugins.decimater.decimate(m, vertices=500, edge_length=0.5 * shortest)  # no edge is short enough
    assert r["collapses"] == 0 and m.n_vertices == len(V)


def test_decimate_multiple_choice_reaches_the_count(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    ref = scene.add(of.TriangleMesh.from_arrays(*arrays(m)))
    r = scene.plugins.decimater.decimate(m, faces=2000, method="openmesh_multiple_choice", samples=8,
                                         hausdorff=0.002)
    assert r["faces"] == m.n_faces == 2000 and m.info()["non_manifold_edges"] == 0
    assert hausdorff(scene, m, ref) <= 0.002 * 1.001
    with pytest.raises(ValueError, match="method"):
        scene.plugins.decimater.decimate(m, faces=100, method="random")


def test_decimate_independent_sets_reaches_the_target_in_rounds(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    r = scene.plugins.decimater.decimate(m, vertices=700, independent_sets=True)
    assert r["vertices"] == m.n_vertices == 700 and m.info()["non_manifold_edges"] == 0


@pytest.mark.parametrize("name, kwargs", [
    ("bunny.off", {"faces": 700}),
    ("bunny.off", {"vertices": 400, "prevent_flips": False}),
    ("bunny.off", {"max_error": 0.0005}),
    ("bunny.off", {"vertices": 300, "aspect_ratio": 4.0, "normal_deviation": 60.0}),
    ("bunny.off", {"vertices": 500, "independent_sets": True}),
    ("bunny.off", {"vertices": 500, "lock_selected": True}),
    ("mesh_with_border.off", {"faces": 60}),
    ("elephant-with-holes.off", {"vertices": 150}),
    ("camelhead.off", {"faces": 500}),
])
def test_decimate_heap_makes_the_collapses_of_openmesh_decimater(scene, data_dir, name, kwargs):
    """method='heap' with placement='vertex' (our engine on BaseDecimaterT) against method='openmesh'
    (OpenMesh's DecimaterT): the same collapses in the same order, so bit-identical results, on closed meshes,
    boundaries and holes, with modules and locks."""
    out = []
    for method in ("heap", "openmesh"):
        m = scene.load(data_dir / MESHES / name)
        m.selection.vertices[::7] = True
        r = scene.plugins.decimater.decimate(m, method=method, placement="vertex", **kwargs)
        out.append((r, *arrays(m)))
    (r0, V0, F0), (r1, V1, F1) = out
    assert r0 == r1 and r0["collapses"] > 0
    assert np.array_equal(V0, V1) and np.array_equal(F0, F1)


def boundary_points(m):
    """Positions of the vertices on boundary edges (edges used by one face)."""
    V, F = arrays(m)
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    u, count = np.unique(E, axis=0, return_counts=True)
    return V[np.unique(u[count == 1])]


@pytest.mark.parametrize("method", ["heap", "sweeps"])
@pytest.mark.parametrize("name, target", [("bunny.off", 1000), ("camelhead.off", 800), ("fandisk.obj", 1200)])
def test_decimate_optimal_placement_exact_count_and_smaller_error(scene, data_dir, name, target, method):
    """placement='optimal' reaches the exact count with a manifold result; measured on surface samples both
    ways (meshcompare), its mean distance to the input is well below that of the halfedge collapse (the vertex
    stays put) and its Hausdorff distance not above it by more than 5% (at this size the largest error sits
    where both keep vertices, e.g. camelhead's boundary), and under 2% of the diagonal."""
    err = {}
    for placement in ("vertex", "optimal"):
        m = scene.load(data_dir / MESHES / name)
        ref = scene.add(of.TriangleMesh.from_arrays(*arrays(m)))
        r = scene.plugins.decimater.decimate(m, faces=target, placement=placement,
                                             method="heap" if placement == "vertex" else method)
        assert r["faces"] == m.n_faces == target
        info = m.info()
        assert info["non_manifold_edges"] == 0 and info["non_manifold_vertices"] == 0
        assert info["boundary_loops"] == ref.info()["boundary_loops"]
        err[placement] = scene.plugins.meshcompare.compare(m, ref, samples=50000)
        diag = np.linalg.norm(np.subtract(*ref.bounding_box()))
    assert err["optimal"]["mean"] < 0.8 * err["vertex"]["mean"]
    assert err["optimal"]["hausdorff"] < min(1.05 * err["vertex"]["hausdorff"], 0.02 * diag)


@pytest.mark.parametrize("method", ["heap", "sweeps"])
def test_decimate_optimal_placement_keeps_boundaries_and_locks(scene, data_dir, method):
    m = scene.load(data_dir / MESHES / "camelhead.off")
    V0, _ = arrays(m)
    B0 = boundary_points(m)
    m.selection.vertices[:300] = True
    r = scene.plugins.decimater.decimate(m, vertices=1000, method=method, placement="optimal", lock_selected=True)
    assert r["vertices"] == m.n_vertices == 1000
    V1, _ = arrays(m)
    rows = lambda A: set(map(tuple, A))  # noqa: E731 (exact positions)
    # locked vertices survive at their positions; boundary vertices are input boundary vertices, unmoved
    assert rows(V0[:300]) <= rows(V1)
    B1 = boundary_points(m)
    assert len(B1) > 0 and rows(B1) <= rows(B0)
    # interior vertices did move (otherwise this would be the halfedge collapse)
    assert len(rows(V1) - rows(V0)) > 100


@pytest.mark.parametrize("kwargs, needs", [
    ({"method": "openmesh_multiple_choice"}, "method='heap'"),
    ({"method": "openmesh"}, "method='heap'"),
    ({"aspect_ratio": 3.0}, "aspect_ratio"),
    ({"hausdorff": 0.01}, "hausdorff"),
    ({"independent_sets": True}, "independent_sets"),
    ({"placement": "centroid"}, "placement"),
    ({"method": "sweeps", "placement": "vertex"}, "sweeps"),
    ({"method": "sweeps", "placement": "auto", "roundness": 10.0}, "roundness"),
])
def test_decimate_optimal_placement_bad_combinations_raise(scene, data_dir, kwargs, needs):
    m = scene.load(data_dir / MESHES / "bunny.off")
    V0, F0 = arrays(m)
    with pytest.raises(ValueError, match=needs):
        scene.plugins.decimater.decimate(m, vertices=500, **{"placement": "optimal", **kwargs})
    V1, F1 = arrays(m)
    assert np.array_equal(V0, V1) and np.array_equal(F0, F1) and scene.undo_count(m) == 0


@pytest.mark.parametrize("method", ["heap", "sweeps"])
def test_decimate_optimal_placement_undo_redo(scene, data_dir, method):
    m = scene.load(data_dir / MESHES / "bunny.off")
    V0, F0 = arrays(m)
    scene.plugins.decimater.decimate(m, faces=900, method=method, placement="optimal")
    V1, F1 = arrays(m)
    scene.undo(m)
    assert np.array_equal(np.array(m.points), V0) and np.array_equal(np.array(m.faces), F0)
    scene.redo(m)
    assert np.array_equal(np.array(m.points), V1) and np.array_equal(np.array(m.faces), F1)


def test_decimate_sweeps_exact_counts_with_boundaries_and_max_error(scene, data_dir):
    """method='sweeps' (optimal placement by default): exact face counts, odd ones too on a mesh with a boundary
    (one boundary collapse lands on them), exact vertex counts, and a max_error target that stops it early."""
    for name, kwargs, key, want in [("mesh_with_border.off", {"faces": 51}, "faces", 51),
                                    ("mesh_with_border.off", {"faces": 500}, "faces", 500),
                                    ("camelhead.off", {"vertices": 777}, "vertices", 777),
                                    ("bunny.off", {"faces": 2000}, "faces", 2000)]:
        m = scene.load(data_dir / MESHES / name)
        loops = m.info()["boundary_loops"]
        r = scene.plugins.decimater.decimate(m, method="sweeps", **kwargs)
        assert r[key] == want and getattr(m, "n_" + key) == want, (name, kwargs, r)
        assert m.info()["non_manifold_edges"] == 0 and m.info()["boundary_loops"] == loops
    m = scene.load(data_dir / MESHES / "bunny.off")
    n0 = m.n_vertices
    assert 0 < scene.plugins.decimater.decimate(m, method="sweeps", max_error=0.0005)["vertices"] < n0


@pytest.mark.parametrize("method, placement", [
    ("heap", "vertex"), ("heap", "auto"), ("sweeps", "auto"), ("openmesh", "vertex"), ("openmesh_multiple_choice", "vertex")])
def test_decimate_cancel_mid_job_leaves_the_input_untouched(scene, data_dir, method, placement):
    m = scene.load(data_dir / MESHES / "bunny.off")
    scene.plugins.subdivider.subdivide(m, steps=2)  # ~112k faces: long enough to cancel halfway
    V0, F0 = arrays(m)
    undo0, n_log = scene.undo_count(m), len(scene.script_log())
    job = scene.plugins.decimater.decimate(m, faces=1000, method=method, placement=placement, background=True)
    deadline = time.monotonic() + 30
    while job.progress == 0 and time.monotonic() < deadline:
        time.sleep(0.002)
    assert 0 < job.progress < 1
    job.cancel()
    with pytest.raises(of.Cancelled):
        job.result()
    V1, F1 = arrays(m)
    assert np.array_equal(V0, V1) and np.array_equal(F0, F1)
    assert scene.undo_count(m) == undo0 and len(scene.script_log()) == n_log


@pytest.mark.parametrize("kwargs, needs", [
    ({}, "at least one target"),
    ({"vertices": -5}, "vertices"),
    ({"vertices": 10**6}, "above the current count"),
    ({"faces": 10**6}, "above the current count"),
    ({"vertices": 100, "lock_selected": True}, "no vertex is selected"),
    ({"vertices": 100, "roundness": 75.0}, "roundness"),
])
def test_decimate_bad_parameters_raise_and_change_nothing(scene, data_dir, kwargs, needs):
    m = scene.load(data_dir / MESHES / "bunny.off")
    V0, F0 = arrays(m)
    with pytest.raises(ValueError, match=needs):
        scene.plugins.decimater.decimate(m, **kwargs)
    V1, F1 = arrays(m)
    assert np.array_equal(V0, V1) and np.array_equal(F0, F1)
    assert scene.undo_count(m) == 0


def test_decimate_rejects_poly_mesh(scene, data_dir):
    m = scene.load(data_dir / MESHES / "torus_quad.off")
    assert m.type_name == "PolyMesh"
    with pytest.raises(ValueError, match="TriangleMesh"):
        scene.plugins.decimater.decimate(m, vertices=10)


# -- subdivider --------------------------------------------------------------

@pytest.mark.parametrize("build", [tetrahedron, cube])
def test_loop_matches_hand_computed_positions(scene, build):
    m = build(scene)
    V, F = arrays(m)
    expected = loop_reference(V, F)
    scene.plugins.subdivider.subdivide(m, algorithm="loop", steps=1)
    assert m.n_vertices == len(expected) and m.n_faces == 4 * len(F)
    assert match_sets(np.array(m.points), expected) < 1e-12


@pytest.mark.parametrize("algorithm, factor", [("sqrt3", 3), ("interpolating_sqrt3", 3),
                                               ("modified_butterfly", 4), ("loop", 4)])
def test_subdivision_face_counts(scene, algorithm, factor):
    m = cube(scene)
    scene.plugins.subdivider.subdivide(m, algorithm=algorithm, steps=2)
    assert m.n_faces == 12 * factor**2
    assert m.info()["boundary_loops"] == 0


def test_midpoint_keeps_mesh_closed(scene):
    m = cube(scene)
    scene.plugins.subdivider.subdivide(m, algorithm="midpoint")
    assert m.n_faces > 12 and m.info()["boundary_loops"] == 0


def test_interpolating_schemes_keep_old_vertices(scene):
    m = cube(scene)
    V0 = np.array(m.points, copy=True)
    scene.plugins.subdivider.subdivide(m, algorithm="modified_butterfly")
    assert np.array_equal(np.array(m.points)[:8], V0)


def test_catmull_clark_needs_poly_and_quadruples_quads(scene, data_dir):
    tri = cube(scene)
    with pytest.raises(ValueError, match="PolyMesh"):
        scene.plugins.subdivider.subdivide(tri, algorithm="catmull_clark")
    m = scene.load(data_dir / MESHES / "torus_quad.off")
    nf = m.n_faces
    scene.plugins.subdivider.subdivide(m, algorithm="catmull_clark")
    assert m.n_faces == 4 * nf


def test_longest_edge_splits_until_short(scene):
    m = cube(scene)
    scene.plugins.subdivider.subdivide(m, algorithm="longest_edge", max_edge_length=0.5, steps=10)
    V, F = arrays(m)
    e = np.linalg.norm(V[F] - V[np.roll(F, 1, axis=1)], axis=-1)
    assert e.max() <= 0.5 + 1e-12


def test_loop_agrees_with_openmesh_commandline(scene, data_dir, tmp_path):
    exe = shutil.which("OpenMesh-commandlineSubdivider") or shutil.which("commandlineSubdivider")
    if exe is None:
        pytest.skip("OpenMesh command-line subdivider not installed")
    src = data_dir / MESHES / "bunny.off"
    out = tmp_path / "ref.obj"
    subprocess.run([exe, "-l", "1", str(src), str(out)], check=True, capture_output=True)
    ref = scene.load(out)
    m = scene.load(src)
    scene.plugins.subdivider.subdivide(m, algorithm="loop")
    assert (m.n_vertices, m.n_faces) == (ref.n_vertices, ref.n_faces)
    diag = np.linalg.norm(np.subtract(*m.bounding_box()))
    # same algorithm, same vertex order; the tool works in float
    assert np.abs(np.array(m.points) - np.array(ref.points)).max() < 1e-5 * diag


# -- smoother ----------------------------------------------------------------

def noisy_sphere(scene, seed=1):
    m = cube(scene)
    scene.plugins.subdivider.subdivide(m, algorithm="loop", steps=4, update_points=False)
    V, F = arrays(m)
    V = V - 0.5
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    V += np.random.default_rng(seed).normal(scale=0.01, size=V.shape)
    s = of.TriangleMesh.from_arrays(V, F)
    return scene.add(s)


def radial_noise(m):
    """Mean |r_i - mean of r over the neighbours of i|: high-frequency radial noise."""
    V, F = arrays(m)
    r = np.linalg.norm(V, axis=1)
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    total, count = np.zeros(len(V)), np.zeros(len(V))
    np.add.at(total, E[:, 0], r[E[:, 1]])
    np.add.at(count, E[:, 0], 1)
    return np.abs(r - total / count).mean()


@pytest.mark.parametrize("continuity", ["C0", "C1", "C2"])
@pytest.mark.parametrize("component", ["tangential_normal", "normal"])
def test_smoothing_reduces_noise_keeps_volume(scene, component, continuity):
    m = noisy_sphere(scene)
    noise0, vol0 = radial_noise(m), m.info()["volume"]
    scene.plugins.smoother.smooth(m, iterations=5, component=component, continuity=continuity)
    assert radial_noise(m) < 0.5 * noise0
    assert abs(m.info()["volume"] - vol0) < 0.05 * vol0


@pytest.mark.parametrize("continuity", ["C0", "C1", "C2"])
def test_tangential_smoothing_keeps_the_noise_and_the_shape(scene, continuity):
    m = noisy_sphere(scene)
    noise0, vol0 = radial_noise(m), m.info()["volume"]
    V0 = np.array(m.points, copy=True)
    scene.plugins.smoother.smooth(m, iterations=5, component="tangential", continuity=continuity)
    assert 0.9 * noise0 < radial_noise(m) < 1.2 * noise0 and not np.array_equal(np.array(m.points), V0)
    assert abs(m.info()["volume"] - vol0) < 0.01 * vol0


def test_c2_selection_only_moves_selected(scene):
    m = noisy_sphere(scene)
    V0 = np.array(m.points, copy=True)
    m.selection.vertices[:300] = True
    scene.plugins.smoother.smooth(m, iterations=3, continuity="C2", selection_only=True)
    V1 = np.array(m.points)
    assert np.array_equal(V0[300:], V1[300:]) and not np.array_equal(V0[:300], V1[:300])


def test_smoothing_max_distance_bounds_the_normal_motion(scene):
    m = noisy_sphere(scene)
    m.update_normals()  # the smoother measures along these (OpenMesh's own normals)
    V0, N0 = np.array(m.points, copy=True), np.array(m.vertex_normals, copy=True)
    scene.plugins.smoother.smooth(m, iterations=20, max_distance=1e-3)
    moved = np.einsum("ij,ij->i", np.array(m.points) - V0, N0)
    assert np.abs(moved).max() <= 1e-3 * (1 + 1e-9) and np.abs(moved).max() > 0.9e-3


def test_smoothing_selection_only_moves_selected(scene):
    m = noisy_sphere(scene)
    V0 = np.array(m.points, copy=True)
    m.selection.vertices[:100] = True
    scene.plugins.smoother.smooth(m, iterations=3, selection_only=True)
    V1 = np.array(m.points)
    assert np.array_equal(V0[100:], V1[100:]) and not np.array_equal(V0[:100], V1[:100])


def test_smoothing_bad_parameters(scene):
    m = noisy_sphere(scene)
    with pytest.raises(ValueError):
        scene.plugins.smoother.smooth(m, iterations=-1)
    with pytest.raises(ValueError):
        scene.plugins.smoother.smooth(m, continuity="C7")
    with pytest.raises(ValueError, match="no face or vertex is selected"):
        scene.plugins.smoother.smooth(m, selection_only=True)
    assert scene.undo_count(m) == 0


# -- undo / redo ----------------------------------------------------------------

def test_undo_restores_bit_identical_arrays_and_redo_reapplies(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    oid = m.id
    V0, F0 = arrays(m)
    scene.plugins.decimater.decimate(m, vertices=800)
    V1, F1 = arrays(m)
    scene.plugins.smoother.smooth(m, iterations=3)
    V2, F2 = arrays(m)
    assert scene.undo_count(m) == 2
    scene.undo(m)
    assert np.array_equal(np.array(m.points), V1) and np.array_equal(np.array(m.faces), F1)
    scene.undo(m)
    assert np.array_equal(np.array(m.points), V0) and np.array_equal(np.array(m.faces), F0)
    assert m.id == oid and scene.object(oid).n_vertices == len(V0)
    with pytest.raises(ValueError, match="nothing to undo"):
        scene.undo(m)
    scene.redo(m)
    scene.redo(m)
    assert np.array_equal(np.array(m.points), V2) and np.array_equal(np.array(m.faces), F2)
    with pytest.raises(ValueError, match="nothing to redo"):
        scene.redo(m)
    log = scene.script_log()
    assert f"scene.undo(scene.object({oid}))" in log and f"scene.redo(scene.object({oid}))" in log


def test_undo_history_is_memory_bounded(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    scene.set_undo_limits(10**9, 2)
    for _ in range(4):
        scene.plugins.smoother.smooth(m, iterations=1)
    assert scene.undo_count(m) == 2
    scene.set_undo_limits(1, 32)
    assert scene.undo_count(m) == 0 and scene.undo_memory() == 0


def test_replaying_the_log_with_undo_reproduces_the_result(scene, data_dir):
    m = scene.load(data_dir / MESHES / "bunny.off")
    scene.plugins.decimater.decimate(m, vertices=900)
    scene.plugins.subdivider.subdivide(m)
    scene.undo(m)
    other = of.Scene()
    other.replay(scene.script_log())
    assert np.array_equal(np.array(other.object(m.id).points), np.array(m.points))


# -- primitives ----------------------------------------------------------------

@pytest.mark.parametrize("fn, kwargs, volume, genus", [
    ("cube", {"size": 2.0}, 8.0, 0),
    ("sphere", {"radius": 1.0, "subdivisions": 4}, 4 / 3 * np.pi, 0),
    ("sphere", {"kind": "uv", "segments": 64, "rings": 32}, 4 / 3 * np.pi, 0),
    ("torus", {"major_radius": 1.0, "minor_radius": 0.25, "segments": 96, "tube_segments": 48}, 2 * np.pi**2 * 0.0625, 1),
    ("cylinder", {"radius": 0.5, "height": 1.0, "segments": 128}, np.pi * 0.25, 0),
    ("cone", {"radius": 0.5, "height": 1.0, "segments": 128}, np.pi * 0.25 / 3, 0),
])
def test_primitives_are_closed_with_expected_volume(scene, fn, kwargs, volume, genus):
    m = getattr(scene.plugins.primitives, fn)(**kwargs)
    assert scene.contains(m.id)
    info = m.info()
    assert info["boundary_loops"] == 0 and info["non_manifold_edges"] == 0 and info["genus"] == genus
    assert info["volume"] == pytest.approx(volume, rel=0.01)


def test_plane_grid(scene):
    m = scene.plugins.primitives.plane(width=2.0, height=1.0, x_segments=4, y_segments=2)
    assert (m.n_vertices, m.n_faces) == (15, 16) and m.info()["area"] == pytest.approx(2.0)
    with pytest.raises(ValueError):
        scene.plugins.primitives.plane(x_segments=0)


@pytest.mark.parametrize("name", ["bunny.off", "elephant-with-holes.off"])
def test_normals_after_an_algorithm_match_numpy(scene, data_dir, name):
    """Algorithms finish with a parallel normal update: it must give OpenMesh's normals (face: normalized
    (p2 - p1) x (p0 - p1); vertex: normalized sum of the adjacent face normals), checked against numpy."""
    m = scene.load(data_dir / "meshes" / name)
    scene.plugins.smoother.smooth(m, iterations=3, progress=False)
    P, F = np.asarray(m.points), np.asarray(m.faces)
    fn = np.cross(P[F[:, 2]] - P[F[:, 1]], P[F[:, 0]] - P[F[:, 1]])
    fn /= np.linalg.norm(fn, axis=1, keepdims=True)
    vn = np.zeros_like(P)
    for k in range(3):
        np.add.at(vn, F[:, k], fn)
    vn /= np.linalg.norm(vn, axis=1, keepdims=True)
    assert np.abs(np.asarray(m.face_normals) - fn).max() < 1e-12
    assert np.abs(np.asarray(m.vertex_normals) - vn).max() < 1e-12
