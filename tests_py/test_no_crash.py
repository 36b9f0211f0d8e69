"""Reproducers of issue 17 ("nothing a script does may crash the process"), each in its own process with a
timeout (tests_py/isolated.py): each now ends with a clear exception or a correct result."""
from __future__ import annotations

import pytest

from isolated import run_isolated


def test_a_cancelled_background_subdivision_fails_the_job_not_the_process(of_data_dir):
    r = run_isolated(f"""
        import numpy as np, openflipper as of
        s = of.Scene()
        tri = s.load({str(of_data_dir / 'meshes' / 'bunny.off')!r})
        poly = s.load({str(of_data_dir / 'meshes' / 'horse_quad.obj')!r})
        for algorithm in ["loop", "sqrt3", "interpolating_sqrt3", "modified_butterfly", "midpoint", "longest_edge",
                          "catmull_clark"]:
            m = poly if algorithm == "catmull_clark" else tri
            before = (m.n_faces, np.array(m.points))
            j = s.plugins.subdivider.subdivide(m, algorithm=algorithm, steps=3, background=True)
            j.cancel()
            try:
                j.result()
                print(algorithm, "finished")
            except of.Cancelled:
                print(algorithm, j.state)
            assert j.state == "finished" or (m.n_faces == before[0] and np.array_equal(m.points, before[1]))
        print("alive")
    """)
    lines = r.stdout.split()
    assert lines[-1] == "alive"
    assert "cancelled" in lines, r.stdout  # at least the slow ones were cancelled before their last step


def test_ctrl_c_during_a_foreground_subdivision_cancels_it(of_data_dir):
    r = run_isolated(f"""
        import os, signal, threading, numpy as np, openflipper as of
        s = of.Scene()
        m = s.load({str(of_data_dir / 'meshes' / 'bunny.off')!r})
        faces = np.array(m.faces)
        threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT)).start()
        try:
            s.plugins.subdivider.subdivide(m, steps=5)
            print("finished")
        except KeyboardInterrupt:
            print("interrupted", np.array_equal(np.array(m.faces), faces), s.undo_count(m))
    """)
    assert r.stdout.split() == ["interrupted", "True", "0"]


@pytest.mark.parametrize("x, y", [(float("nan"), 3.0), (3.0, float("inf")), (-1e300, 0.0), (1e30, 1e30),
                                  (float(2**70), 5.0)])
def test_picking_refuses_points_that_are_not_finite_or_beyond_any_window(of_data_dir, x, y):
    r = run_isolated(f"""
        import openflipper as of
        s = of.Scene()
        m = s.load({str(of_data_dir / 'meshes' / 'bunny.off')!r})
        v = of.View(s, 64, 64)
        toggle = lambda x, y: s.select(m, "toggle", "face", view=v, point=(x, y))
        for pick in (v.pick, v.viewports[0].pick, v.pick_gpu, toggle):
            try:
                pick(float({str(x)!r}), float({str(y)!r}))
                print("picked")
            except ValueError as e:
                print("ValueError:", e)
        print(v.pick(32, 32).object.name)
    """)
    out = r.stdout.splitlines()
    assert out[-1] == "bunny.off"
    assert all(line.startswith("ValueError: window point (") for line in out[:-1]) and len(out) == 5, r.stdout
