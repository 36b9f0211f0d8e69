"""The positions policy (README "Non-finite positions"): positions are finite. NaN and inf are refused where they
are set, readers keep such files' data with a warning, and plug-in functions refuse an object that holds them, so
no kernel sees one (they used to abort: OpenMesh assertions, Embree, a remesher taking 55 s and 1.4 GiB)."""
from __future__ import annotations

import logging

import numpy as np
import pytest

import openflipper as of
from isolated import run_isolated

TETRA = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
TETRA_FACES = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])


def test_from_arrays_refuses_non_finite_positions_naming_how_many_and_the_first():
    bad = TETRA.copy()
    bad[2, 1] = np.nan
    bad[3, 0] = np.inf
    with pytest.raises(ValueError, match=r"2 of 4 vertices have non-finite positions \(the first: vertex 2 at \(0, nan, 0\)\)"):
        of.TriangleMesh.from_arrays(bad, TETRA_FACES)
    with pytest.raises(ValueError, match=r"1 of 4 vertices has a non-finite position \(the first: vertex 3"):
        of.PointCloud.from_arrays(np.where(np.arange(12).reshape(4, 3) == 9, -np.inf, TETRA))


def test_set_points_and_update_refuse_non_finite_positions(scene):
    m = scene.add(of.TriangleMesh.from_arrays(TETRA, TETRA_FACES))
    bad = TETRA.copy()
    bad[1] = [np.inf, 0, 0]
    n_log = len(scene.script_log())
    with pytest.raises(ValueError, match=r"1 of 4 vertices has a non-finite position \(the first: vertex 1 at \(inf, 0, 0\)\)"):
        m.set_points(bad)
    assert np.array_equal(m.points, TETRA)  # nothing changed
    m.points[3, 2] = np.nan  # a write through the view: refused when announced
    with pytest.raises(ValueError, match=r"update\(GEOMETRY\) of TriangleMesh .* refused: 1 of 4 vertices .*vertex 3"):
        m.update(of.Update.GEOMETRY)
    log = scene.script_log()[n_log:]
    assert not any("set_points" in line or ".update(" in line for line in log), log  # neither was recorded
    with pytest.raises(ValueError, match=r"smoother.smooth: parameter 'obj': TriangleMesh .*vertex 3 at \(0, 0, nan\)"):
        scene.plugins.smoother.smooth(m, iterations=1)
    m.points[3, 2] = 1.0
    m.update(of.Update.GEOMETRY)
    scene.plugins.smoother.smooth(m, iterations=1)  # fixed: accepted again
    assert np.isfinite(m.points).all()


def test_a_file_with_nan_coordinates_loads_with_a_warning_and_functions_refuse_it(tmp_path, caplog):
    path = tmp_path / "nan.off"
    path.write_text("OFF\n5 2 0\n0 0 0\n1 0 0\nnan 1 0\n0 1 nan\n1 1 0\n3 0 1 2\n3 1 4 3\n")
    s = of.Scene()
    with caplog.at_level(logging.WARNING):
        m = s.load(path)
    assert m.n_vertices == 5 and np.isnan(m.points[2, 0])  # the file's data, kept
    assert any("2 of 5 vertices have non-finite positions" in r.getMessage() and str(path) in r.getMessage()
               for r in caplog.records)
    for call in (lambda: s.plugins.repair.remove_degenerate_faces(m), lambda: s.plugins.subdivider.subdivide(m),
                 lambda: s.plugins.remesher.isotropic(m)):
        with pytest.raises(ValueError, match="positions must be finite"):
            call()


def test_the_reproducers_end_with_value_errors_in_their_own_process(of_data_dir, tmp_path):
    """repair on two NaN corners (an OpenMesh assertion), a cube of infinite size, subdividing one NaN vertex."""
    r = run_isolated(f"""
        import numpy as np, openflipper as of
        s = of.Scene()
        m = s.load({str(of_data_dir / 'meshes' / 'bunny.off')!r})
        m.points[[3, 7]] = np.nan
        for name, call in [("update", lambda: m.update(of.Update.GEOMETRY)),
                           ("repair", lambda: s.plugins.repair.remove_degenerate_faces(m)),
                           ("subdivide", lambda: s.plugins.subdivider.subdivide(m, steps=2)),
                           ("remesh", lambda: s.plugins.remesher.isotropic(m)),
                           ("cube", lambda: s.plugins.primitives.cube(size=float("inf")))]:
            try:
                call()
                print(name, "accepted")
            except ValueError as e:
                print(name, "refused", "finite" in str(e))
    """)
    assert r.stdout.split("\n")[:-1] == [f"{n} refused True" for n in ("update", "repair", "subdivide", "remesh", "cube")]
