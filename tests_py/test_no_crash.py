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


@pytest.mark.parametrize("ext", ["off", "obj", "ply", "stl", "xyz", "om", "vtk", "bvh"])
def test_loading_a_fifo_or_a_device_is_refused_without_opening_it(tmp_path, ext):
    import os

    fifo = tmp_path / f"pipe.{ext}"
    os.mkfifo(fifo)
    device = tmp_path / f"zero.{ext}"
    device.symlink_to("/dev/zero")
    r = run_isolated(f"""
        import openflipper as of
        s = of.Scene()
        for path in [{str(fifo)!r}, {str(device)!r}]:
            try:
                s.load(path)
                print("loaded")
            except of.FileFormatError as e:
                print(e)
    """, timeout=60)
    fifo_line, device_line = r.stdout.splitlines()
    assert str(fifo) in fifo_line and "not a regular file (a FIFO)" in fifo_line
    assert str(device) in device_line and "not a regular file (a character device)" in device_line


@pytest.mark.parametrize("ext", ["off", "obj", "ply"])
def test_a_file_truncated_and_rewritten_while_it_is_read_gives_a_mesh_or_file_format_error(of_data_dir, tmp_path, ext):
    """Another program rewrites the file while scene.load reads it (readers used to map files: SIGBUS)."""
    path = tmp_path / f"big.{ext}"
    r = run_isolated(f"""
        import threading, numpy as np, openflipper as of
        s = of.Scene()
        m = s.load({str(of_data_dir / 'meshes' / 'bunny.off')!r})
        s.plugins.subdivider.subdivide(m, steps=3)
        s.save(m, {str(path)!r}, binary={ext != 'obj'})
        data = open({str(path)!r}, "rb").read()
        stop = False
        def rewrite():
            while not stop:
                with open({str(path)!r}, "r+b") as f:
                    f.truncate(len(data) // 3)
                with open({str(path)!r}, "r+b") as f:
                    f.seek(len(data) // 3)
                    f.write(data[len(data) // 3:])
        t = threading.Thread(target=rewrite)
        t.start()
        outcomes = {{"loaded": 0, "refused": 0, "changed": 0}}
        try:
            for _ in range(25):
                try:
                    o = s.load({str(path)!r})
                    faces = np.asarray(o.faces)
                    assert faces.size == 0 or faces.max() < o.n_vertices
                    outcomes["loaded"] += 1
                except of.FileFormatError as e:
                    outcomes["changed" if "file changed while reading" in str(e) else "refused"] += 1
        finally:
            stop = True
            t.join()
        print(outcomes)
    """, timeout=300)
    outcomes = eval(r.stdout)
    assert sum(outcomes.values()) == 25


def test_rendering_and_picking_while_background_jobs_swap_results_in_and_undo_runs(of_data_dir):
    """What the app does while it shows a job's progress: snapshots and picks in a loop until the job is done,
    with undo between rounds (the GPU cache read a mesh swapped in under it: SIGSEGV)."""
    r = run_isolated(f"""
        import numpy as np, openflipper as of
        s = of.Scene()
        m = s.load({str(of_data_dir / 'meshes' / 'bunny.off')!r})
        view = of.View(s, 64, 64)
        frames = 0
        for round in range(6):
            job = (s.plugins.curvature.colorize(m, background=True) if round % 2 else
                   s.plugins.subdivider.subdivide(m, steps=1, background=True))
            while not job.done():
                view.snapshot()
                view.pick(32, 32)
                frames += 1
            job.result()
            view.snapshot()
            if round % 3 == 2:
                s.undo(m)
        f = np.asarray(m.faces)
        print(frames > 0, f.max() < m.n_vertices)
    """, timeout=300)
    assert r.stdout.split() == ["True", "True"]
