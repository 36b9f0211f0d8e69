"""The desktop app under Xvfb: start it with a mesh and a script that drives
it through of.app and QTest input, then check what it wrote.

One app run (module fixture) covers the viewport image (against a stored
reference and a headless render of the same camera), the presentation in
the window, mouse navigation, lasso and sphere selection by QTest mouse
events (against numpy and the selection kernel), a toolbox job, the console
and a clean exit. Nothing here is skipped: without Xvfb or the app the
tests fail, CI has both.
"""
from __future__ import annotations

import json
import os
import select
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import openflipper as of
from openflipper.testing import assert_image_matches
from gl_qt_loaded import DEFINE_GL_OR_QT_LOADED

REFERENCES = Path(__file__).parent / "references" / "app"
VIEW_SIZE = (480, 360)
LASSO = [(150, 110), (330, 95), (360, 250), (240, 300), (120, 240)]  # viewport pixels, a pentagon
SURFACE_LASSO = [(200, 140), (300, 140), (300, 230), (200, 230)]


def app_executable() -> Path:
    """openflipper-app beside the interpreter (pip install .) or in the dev build (build-X/bin beside build-X/pydev)."""
    candidates = [Path(of.__file__).parent.parent.parent / "bin" / "openflipper-app",  # dev: build-X/pydev/openflipper
                  Path(sys.executable).parent / "openflipper-app"]
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return c
    found = shutil.which("openflipper-app")
    if found:
        return Path(found)
    pytest.fail(f"openflipper-app not found (looked at {', '.join(map(str, candidates))} and PATH); is Qt 6 installed "
                "(Debian: qt6-base-dev) and the package built?")


@pytest.fixture(scope="module")
def display():
    """A private X server (Xvfb -displayfd picks a free display number)."""
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.fail("Xvfb is not installed (Debian: xvfb); the app tests need it")
    r, w = os.pipe()
    proc = subprocess.Popen([xvfb, "-displayfd", str(w), "-screen", "0", "1600x1200x24", "-nolisten", "tcp"],
                            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    number = b""
    while not number.endswith(b"\n"):
        ready, _, _ = select.select([r], [], [], 20)
        if not ready:
            proc.kill()
            pytest.fail("Xvfb did not report its display within 20 s")
        chunk = os.read(r, 16)
        if not chunk:
            pytest.fail(f"Xvfb exited (code {proc.wait()})")
        number += chunk
    os.close(r)
    yield ":" + number.decode().strip()
    proc.terminate()
    proc.wait(10)


def run_app(display, tmp_path, files, script, *extra, timeout=180):
    env = dict(os.environ, DISPLAY=display, QT_QPA_PLATFORM="xcb", XDG_CONFIG_HOME=str(tmp_path / "config"),
               XDG_RUNTIME_DIR=str(tmp_path / "runtime"), OPENFLIPPER_PROGRESS="0")
    (tmp_path / "runtime").mkdir(mode=0o700, exist_ok=True)
    script_path = tmp_path / "drive.py"
    script_path.write_text(textwrap.dedent(script))
    out = tmp_path / "result.json"
    cmd = [str(app_executable()), *map(str, files), "--size", "1100x800", "--script", str(script_path), "--quit", *extra,
           "--", str(out)]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout)
    result = json.loads(out.read_text()) if out.exists() else None
    return proc, result


# What run_app_script puts around a test's code: `np`, `of`, `app` (of.app) and `out` bound, and `out`
# written as JSON to argv[1] at the end, with an exception's traceback as out["exception"].
_HARNESS_HEAD = """import json, sys, traceback
import numpy as np
import openflipper as of

app = of.app
out = {}
try:
"""
_HARNESS_TAIL = """
except Exception:
    out["exception"] = traceback.format_exc()
finally:
    with open(sys.argv[1], "w") as f:
        json.dump(out, f)
"""


def run_app_script(display, tmp_path, files, body, *extra, timeout=180) -> dict:
    """Runs `body` (top-level code filling `out`) in the app inside the harness above; returns `out` after
    asserting the app wrote it and nothing raised."""
    script = _HARNESS_HEAD + textwrap.indent(textwrap.dedent(body), "    ") + _HARNESS_TAIL
    proc, result = run_app(display, tmp_path, files, script, *extra, timeout=timeout)
    assert result is not None, f"the app wrote no result (exit {proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    assert "exception" not in result, result["exception"] + "\n" + proc.stderr
    return result


# The script the app runs: everything it learns goes to the JSON file argv[1].
DRIVE = r"""
import json, sys, traceback
import numpy as np
import openflipper as of

app = of.app
out = {}


def _in_thread(fn):
    import threading
    box = {}

    def run():
        try:
            fn()
        except Exception as exc:
            box["exc"] = exc

    t = threading.Thread(target=run)
    t.start()
    while t.is_alive():
        app.process_events(0.01)
    if "exc" in box:
        raise box["exc"]


try:
    scene = app.scene
    mesh = scene.objects[0]
    out["objects"] = [o.name for o in scene.objects]
    out["app_scene_is_default"] = app.scene is of.default_scene()
    out["python"] = {"prefix": sys.prefix, "package": of.__file__, "executable": sys.executable}
    app.window.view_size = VIEW_SIZE
    app.process_events(0.2)
    v = app.view.viewports[0]
    out["view_size"] = [v.width, v.height]

    # -- the viewport image, with a camera the test can reproduce headless
    v.camera.look_at((0, 0, 1), (0, 0, 0), (0, 1, 0))
    v.view_all()
    out["view_matrix"] = v.view_matrix.tolist()
    out["projection_matrix"] = v.projection_matrix.tolist()
    np.save(OUT_DIR + "/view.npy", v.snapshot())
    app.process_events(0.2)
    win = app.window.snapshot(OUT_DIR + "/window.png")
    np.save(OUT_DIR + "/window.npy", win)
    np.save(OUT_DIR + "/screen.npy", app.window.snapshot(from_screen=True))
    out["view_origin"] = list(app.window.view_origin)

    # -- navigation by mouse: orbit drag, wheel zoom, A = view all
    eye0 = np.array(v.camera.eye)
    app.test.drag(0, [(240, 180), (260, 180), (300, 190)], "left")
    out["orbit_moved_eye"] = float(np.linalg.norm(np.array(v.camera.eye) - eye0))
    d0 = np.linalg.norm(np.array(v.camera.eye) - np.array(v.camera.center))
    app.test.wheel(0, 240, 180, 2)
    d1 = np.linalg.norm(np.array(v.camera.eye) - np.array(v.camera.center))
    out["wheel_distance_ratio"] = float(d1 / d0)
    c0 = np.array(v.camera.center)
    app.test.drag(0, [(240, 180), (200, 160)], "middle")
    out["pan_moved_center"] = float(np.linalg.norm(np.array(v.camera.center) - c0))
    app.test.key("A")
    lo, hi = scene.bounding_box()
    out["view_all_center_px"] = list(v.camera.project((np.array(lo) + np.array(hi)) / 2)[:2])
    v.camera.look_at((0, 0, 1), (0, 0, 0), (0, 1, 0))
    v.view_all()

    # -- volume lasso on faces by QTest mouse events
    out["primitives"] = app.window.selection_primitives
    app.window.set_selection_tool("face", "volume_lasso")
    out["metaphors"] = app.window.selection_metaphors
    app.test.lasso(0, LASSO)
    out["lasso_faces"] = np.flatnonzero(mesh.selection.faces).tolist()
    out["log_after_lasso"] = scene.script_log()[-1]
    last = scene.commands()[-1]
    out["command_after_lasso"] = [last.label, last.args["obj"], np.asarray(last.args["indices"]).tolist()]
    app.test.lasso(0, LASSO, modifiers="ctrl")  # ctrl: the same lasso deselects
    out["faces_after_ctrl_lasso"] = int(mesh.selection.faces.sum())

    # -- toggle by clicks: the face under the cursor, twice
    app.window.set_selection_tool("face", "toggle", mode="toggle")
    app.test.click(0, 250, 190)
    out["toggle_once"] = np.flatnonzero(mesh.selection.faces).tolist()
    out["picked_face"] = v.pick(250, 190).face
    app.test.click(0, 250, 190)
    out["toggle_twice"] = int(mesh.selection.faces.sum())

    # -- surface lasso on vertices, compared with the selection kernel in the app
    app.window.set_selection_tool("vertex", "surface_lasso")
    app.test.lasso(0, SURFACE_LASSO)
    got = np.flatnonzero(mesh.selection.vertices)
    kernel = of._core._compute_selection(mesh, "surface_lasso", "vertex", v.view_matrix, v.projection_matrix,
                                         v.width, v.height, np.array(SURFACE_LASSO, float))
    out["surface_lasso"] = {"got": got.tolist(), "kernel": np.asarray(kernel).tolist()}

    # -- sphere: the wheel sets the radius, a click selects around the hit
    app.window.set_selection_tool("vertex", "sphere", radius=0.01)
    app.test.wheel(0, 240, 180, 2)
    out["sphere_radius"] = app.window.selection_tool["radius"]
    scene.plugins.selection.clear_selection(mesh, primitive="vertex")
    app.test.click(0, 240, 180)
    kernel = of._core._compute_selection(mesh, "sphere", "vertex", v.view_matrix, v.projection_matrix, v.width, v.height,
                                         None, (240.0, 180.0), out["sphere_radius"])
    out["sphere"] = {"got": np.flatnonzero(mesh.selection.vertices).tolist(), "kernel": np.asarray(kernel).tolist()}
    out["log_after_sphere"] = scene.script_log()[-1]
    app.window.set_selection_tool("face", "")

    # -- a toolbox job: decimate to 2000 vertices through the generated form
    out["toolbox_functions"] = app.window.toolbox_functions
    out["toolbox_forms"] = {f: app.test.toolbox_form(*f.split(".")) for f in ("decimater.decimate", "smoother.smooth")}
    out["registry"] = {f"{s['plugin']}.{s['name']}": s for s in of._core.functions("")}
    out["selectors"] = scene.selectors()
    r = app.test.run_toolbox("decimater", "decimate", {"vertices": "2000"})
    out["toolbox"] = r
    out["vertices_after_toolbox"] = mesh.n_vertices
    out["commands"] = app.window.script_commands()

    # -- the console: statements, a block, output capture, an exception, completion
    app.test.console_type("scene.objects[0].name = 'renamed in console'")
    app.test.console_type("for o in scene.objects:\n    o.visible = True\n")
    app.test.console_type("print('count', len(scene.objects))")
    app.test.console_type("1/0")
    out["completion"] = app.test.console_complete("scene.objec")
    out["history_up"] = [app.test.console_key("Up"), app.test.console_key("Up")]
    out["name_after_console"] = mesh.name
    out["console_output"] = app.window.console_output
    app.process_events(0.1)
    out["object_list"] = app.window.object_list()
    app.test.object_list_check(mesh.id, "target", False)
    out["primitives_without_target"] = app.window.selection_primitives
    app.test.object_list_check(mesh.id, "target", True)
    out["primitives_with_target"] = app.window.selection_primitives
    # misuse from scripts: clear errors, nothing breaks
    errors = {}
    for name, fn in [("view index", lambda: app.view.viewports[7]), ("layout", lambda: setattr(app.window, "layout", "triple")),
                     ("renderer", lambda: setattr(app.view.viewports[0], "renderer", "nope")),
                     ("draw mode", lambda: setattr(app.view.viewports[0], "draw_mode", "glow")),
                     ("resize", lambda: app.view.resize(10, 10)),
                     ("tool", lambda: app.window.set_selection_tool("face", "lasso")),
                     ("toolbox", lambda: app.test.run_toolbox("decimater", "decimate", {"vertices": "-5"})),
                     ("thread", lambda: _in_thread(lambda: app.view.viewports[0].snapshot()))]:
        try:
            fn()
            errors[name] = None
        except Exception as exc:
            errors[name] = f"{type(exc).__name__}: {exc}"
    out["misuse"] = errors

    out["errors"] = app.window.log_records(40)
except Exception:
    out["exception"] = traceback.format_exc()
finally:
    with open(sys.argv[1], "w") as f:
        json.dump(out, f)
    app.quit(0)
"""


@pytest.fixture(scope="module")
def bunny_run(display, tmp_path_factory, data_dir):
    tmp = tmp_path_factory.mktemp("app")
    script = (DRIVE.replace("VIEW_SIZE", repr(VIEW_SIZE)).replace("SURFACE_LASSO", repr(SURFACE_LASSO))
              .replace("LASSO", repr(LASSO)).replace("OUT_DIR", repr(str(tmp))))
    proc, result = run_app(display, tmp, [data_dir / "meshes" / "bunny.off"], script)
    assert result is not None, f"the app wrote no result (exit {proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    assert "exception" not in result, result["exception"] + "\n" + proc.stderr
    return proc, result, tmp


def headless_view(path, size):
    scene = of.Scene()
    mesh = scene.load(path)
    v = scene.view(*size)
    v.camera.look_at((0, 0, 1), (0, 0, 0), (0, 1, 0))
    v.view_all()
    return scene, mesh, v


def test_app_starts_with_the_file_in_the_default_scene(bunny_run):
    _, result, _ = bunny_run
    assert result["objects"] == ["bunny.off"]
    assert result["app_scene_is_default"] is True
    assert result["view_size"] == list(VIEW_SIZE)


def test_embedded_interpreter_uses_this_environment_and_package(bunny_run):
    _, result, _ = bunny_run
    py = result["python"]
    assert py["prefix"] == sys.prefix  # the venv's site-packages
    assert py["package"] == of.__file__  # the same openflipper this test imports
    assert Path(py["executable"]).name.startswith("python")  # subprocesses get an interpreter, not the app


def test_viewport_image_matches_reference_and_headless_render(bunny_run, data_dir):
    _, result, tmp = bunny_run
    img = np.load(tmp / "view.npy")
    assert img.shape == (VIEW_SIZE[1], VIEW_SIZE[0], 4)
    _, _, v = headless_view(data_dir / "meshes" / "bunny.off", VIEW_SIZE)
    np.testing.assert_allclose(np.array(result["view_matrix"]), v.view_matrix, rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.array(result["projection_matrix"]), v.projection_matrix, rtol=0, atol=1e-12)
    headless = v.snapshot()
    covered = np.any(img[..., :3] != 255, axis=-1)
    assert 0.15 < covered.mean() < 0.8  # the bunny fills a good part of the view
    # Same renderer, same camera, another context (Qt's GLX vs our EGL): at most rounding differences.
    assert np.abs(img.astype(int) - headless.astype(int)).max() <= 2
    assert_image_matches(img, REFERENCES / "bunny_view.png")


def test_window_shows_the_rendered_viewport(bunny_run):
    _, result, tmp = bunny_run
    view = np.load(tmp / "view.npy")
    win = np.load(tmp / "window.npy")
    assert (tmp / "window.png").stat().st_size > 1000
    np.testing.assert_array_equal(of.read_png(str(tmp / "window.png")), win)
    x, y = result["view_origin"]
    h, w = view.shape[:2]
    shown = win[y:y + h, x:x + w]
    # The widget blits the render target: orientation and pixels as rendered,
    # both painted again for the grab and as the X server displays the window.
    np.testing.assert_array_equal(shown[..., :3], view[..., :3])
    screen = np.load(tmp / "screen.npy")
    np.testing.assert_array_equal(screen[y:y + h, x:x + w, :3], view[..., :3])


def test_mouse_navigation_moves_the_camera(bunny_run):
    _, result, _ = bunny_run
    assert result["orbit_moved_eye"] > 1e-3
    assert result["wheel_distance_ratio"] == pytest.approx(1 / 1.15 ** 2, rel=1e-9)
    assert result["pan_moved_center"] > 1e-4
    # A: view all centers the scene's bounding box in the viewport
    np.testing.assert_allclose(result["view_all_center_px"], [VIEW_SIZE[0] / 2, VIEW_SIZE[1] / 2], atol=0.5)


def point_in_polygon(pts, poly):
    """Even-odd rule, vectorized (independent of the C++ kernel)."""
    x, y = pts[:, 0][:, None], pts[:, 1][:, None]
    x0, y0 = poly[:, 0][None, :], poly[:, 1][None, :]
    x1, y1 = np.roll(poly[:, 0], -1)[None, :], np.roll(poly[:, 1], -1)[None, :]
    crosses = ((y0 > y) != (y1 > y)) & (x < (x1 - x0) * (y - y0) / np.where(y1 == y0, 1, y1 - y0) + x0)
    return crosses.sum(axis=1) % 2 == 1


def test_selection_toolbar_offers_what_the_selectors_registered_for_targets(bunny_run):
    _, result, _ = bunny_run
    mesh_selector = result["selectors"]["TriangleMesh"]
    assert set(result["primitives"]) == set(mesh_selector)
    assert set(result["metaphors"]) == set(mesh_selector["face"])
    assert result["primitives_without_target"] == []  # nothing to select when no object is a target
    assert set(result["primitives_with_target"]) == set(mesh_selector)


def test_lasso_by_mouse_selects_the_faces_inside(bunny_run, data_dir):
    _, result, _ = bunny_run
    scene = of.Scene()
    mesh = scene.load(data_dir / "meshes" / "bunny.off")
    centroids = mesh.points[mesh.faces].mean(axis=1)
    vm, pm = np.array(result["view_matrix"]), np.array(result["projection_matrix"])
    clip = np.c_[centroids, np.ones(len(centroids))] @ (pm @ vm).T
    ndc = clip[:, :3] / clip[:, 3:4]
    w, h = VIEW_SIZE
    px = np.c_[(ndc[:, 0] + 1) * 0.5 * w, (1 - ndc[:, 1]) * 0.5 * h]
    expected = np.flatnonzero(point_in_polygon(px, np.array(LASSO, float)))
    assert len(expected) > 200
    assert result["lasso_faces"] == expected.tolist()
    # Recorded as the explicit, replayable indices (an encoded array, not the lasso).
    assert result["log_after_lasso"].startswith("scene.plugins.selection.select_faces(obj=scene.object(1), indices=of.array('int64', ")
    assert result["command_after_lasso"] == ["selection.select_faces", 1, expected.tolist()]
    replayed = of.Scene()
    replayed.replay(["scene.load(" + repr(str(data_dir / "meshes" / "bunny.off")) + ")", result["log_after_lasso"]])
    assert np.flatnonzero(replayed.object(1).selection.faces).tolist() == expected.tolist()


def test_ctrl_lasso_deselects_and_clicks_toggle_the_picked_face(bunny_run):
    _, result, _ = bunny_run
    assert result["faces_after_ctrl_lasso"] == 0
    assert result["toggle_once"] == [result["picked_face"]]
    assert result["toggle_twice"] == 0


def test_surface_lasso_by_mouse_equals_the_kernel(bunny_run):
    _, result, _ = bunny_run
    got, kernel = result["surface_lasso"]["got"], result["surface_lasso"]["kernel"]
    assert len(kernel) > 20
    assert got == kernel


def test_sphere_radius_by_wheel_and_click(bunny_run):
    _, result, _ = bunny_run
    assert result["sphere_radius"] == pytest.approx(0.01 * 1.1 ** 2)
    got, kernel = result["sphere"]["got"], result["sphere"]["kernel"]
    assert len(kernel) > 3
    assert got == kernel
    assert result["log_after_sphere"].startswith("scene.plugins.selection.select_vertices(obj=scene.object(1), indices=of.array('int64', ")


def test_toolbox_widgets_follow_the_registry(bunny_run):
    _, result, _ = bunny_run
    for name, form in result["toolbox_forms"].items():
        spec = result["registry"][name]
        assert [p["name"] for p in form] == [p["name"] for p in spec["params"]]
        for w, p in zip(form, spec["params"]):
            expected = {"int": "QSpinBox", "float": "QDoubleSpinBox", "bool": "QCheckBox", "object": "QComboBox",
                        "str": "QComboBox" if p["choices"] else "QLineEdit"}[p["type"]]
            assert w["widget"] == expected, (name, p["name"])
            if p["choices"]:
                assert w["choices"] == p["choices"] and w["text"] == p["default"]
            if p["type"] in ("int", "float"):
                lo, hi = w["range"]
                assert lo == (p["min"] if p["min"] is not None else lo) and hi == (p["max"] if p["max"] is not None else hi)
                assert (p["min"] is None or lo == p["min"]) and (p["max"] is None or hi == p["max"])
                assert w["given"] == (p["default"] is not None)
                if p["default"] is not None:
                    assert float(w["text"]) == p["default"]
            if p["type"] == "bool":
                assert w["text"] == ("true" if p["default"] else "false")
    assert result["toolbox_forms"]["decimater.decimate"][0]["text"] == "bunny.off (TriangleMesh, id 1)"


def test_toolbox_runs_a_job_and_logs_it(bunny_run):
    _, result, _ = bunny_run
    assert "decimater.decimate" in result["toolbox_functions"]
    assert result["toolbox"]["state"] == "finished", result["toolbox"]
    assert result["vertices_after_toolbox"] == 2000
    line = "scene.plugins.decimater.decimate(obj=scene.object(1), vertices=2000"
    assert any(c.startswith(line) for c in result["commands"]), result["commands"]


def test_console_changes_the_scene_and_captures_output(bunny_run):
    _, result, _ = bunny_run
    assert result["name_after_console"] == "renamed in console"
    out = result["console_output"]
    assert ">>> for o in scene.objects:" in out and "...     o.visible = True" in out
    assert "count 1" in out
    assert "ZeroDivisionError" in out
    assert result["completion"] in ("scene.object", "scene.objects")
    assert result["history_up"] == ["1/0", "print('count', len(scene.objects))"]
    assert result["object_list"][0][0] == "renamed in console"


def test_misuse_from_scripts_raises_clear_errors(bunny_run):
    _, result, _ = bunny_run
    m = result["misuse"]
    assert m["view index"].startswith("IndexError")
    assert m["layout"].startswith("ValueError") and "quad" in m["layout"]
    assert m["renderer"].startswith("ValueError") and "shaded" in m["renderer"]
    assert m["draw mode"].startswith("ValueError") and "wireframe" in m["draw mode"]
    assert m["resize"].startswith("AttributeError") and "window" in m["resize"]
    assert m["tool"].startswith("ValueError") and "lasso" in m["tool"]
    assert m["toolbox"].startswith("ValueError") and "outside" in m["toolbox"]
    assert m["thread"].startswith("RuntimeError") and "main thread" in m["thread"]


def test_app_closes_cleanly_without_errors(bunny_run):
    proc, result, _ = bunny_run
    assert result["errors"] == []
    assert proc.returncode == 0, proc.stderr
    assert "error(s) were logged" not in proc.stderr
    assert "Traceback" not in proc.stderr


# A second run: split views, menus, the object list, the editor, files, a cancelled job.
FEATURES = r"""
import json, os, sys, traceback
import numpy as np
import openflipper as of

app = of.app
out = {}
tmp = OUT_DIR
try:
    scene = app.scene
    mesh = scene.objects[0]
    app.window.view_size = (480, 360)

    # -- quad split: each viewport its own camera, renderer and draw mode
    app.window.layout = "quad"
    app.process_events(0.1)
    views = app.view.viewports
    out["quad_sizes"] = [[v.width, v.height] for v in views]
    for v in views:
        v.camera.look_at((0, 0, 1), (0, 0, 0), (0, 1, 0))
        v.view_all()
    views[1].camera.orbit(60, 20)
    views[2].renderer = "normals"
    views[3].draw_mode = "flat+wireframe"
    cams = []
    for i, v in enumerate(views):
        np.save(f"{tmp}/quad{i}.npy", v.snapshot())
        c = v.camera
        cams.append({"eye": c.eye, "center": c.center, "up": c.up, "fovy": c.fovy_deg, "near": c.near, "far": c.far,
                     "renderer": v.renderer, "draw_mode": v.draw_mode})
    out["quad_cameras"] = cams
    app.process_events(0.1)
    np.save(f"{tmp}/quad_window.npy", app.window.snapshot())
    out["view_origin"] = list(app.window.view_origin)
    out["quad_rects"] = [list(v.rect) for v in views]
    # -- one model: of.app.view is an of.View like scene.view()'s, its viewports the window's
    headless = of.Scene().view(16, 16, layout="quad")
    out["one_model"] = {"view": type(app.view) is type(headless), "viewport": type(views[1]) is type(headless.viewports[1]),
                        "layout": app.view.layout, "same_objects": app.view.viewports[2] is views[2],
                        "size": [app.view.width, app.view.height]}
    x, y, w, h = views[3].rect
    hit, local = app.view.pick(x + w / 2, y + h / 2), views[3].pick(w / 2, h / 2)
    out["one_model"]["pick"] = [None if p is None else p.face for p in (hit, local)]

    # -- menus act on the active viewport
    app.window.active_view = 0
    app.test.menu("View/Draw modes/wireframe")
    out["menu_draw_mode"] = views[0].draw_mode
    app.test.menu("View/Renderer/classic")
    out["menu_renderer"] = views[0].renderer
    app.test.menu("View/Projection/Orthographic")
    out["menu_ortho"] = views[0].camera.is_orthographic
    app.test.menu("View/Layout: single")
    out["layout_after_menu"] = app.window.layout
    out["views_after_single"] = len(app.view.viewports)
    stale = views[3]
    try:
        stale.snapshot()
        out["stale_view"] = "no error"
    except IndexError as exc:
        out["stale_view"] = str(exc)

    # -- the object list: rename, hide, group, delete (all logged)
    app.test.object_list_rename(mesh.id, "bunny renamed")
    app.test.object_list_check(mesh.id, "visible", False)
    out["hidden_image_max"] = int(255 - app.view.viewports[0].snapshot()[..., :3].min())
    app.test.object_list_check(mesh.id, "visible", True)
    app.test.drop_files([DROPPED])
    out["after_drop"] = [o.name for o in scene.objects]
    second = scene.objects[1]
    app.test.select_objects([mesh.id, second.id])
    app.test.object_list_action("group", "pair")
    out["object_list_grouped"] = app.window.object_list()
    app.test.select_objects([second.id])
    app.test.object_list_action("delete")
    out["after_delete"] = [o.name for o in scene.objects]

    # -- a type defined wholly in Python (plugins_py/polyline.py): listed with its type name and drawn
    view = app.view.viewports[0]
    without = view.snapshot()
    line = scene.plugins.polyline.circle(n=24, radius=0.05)
    app.process_events(0.1)
    out["object_types"] = app.window.object_types()
    out["mesh_type"] = mesh.type_name
    out["polyline_pixels"] = int(np.any(view.snapshot() != without, axis=-1).sum())
    scene.remove(line)

    # -- save / save as, recent files
    saved = f"{tmp}/saved.ply"
    out["saved"] = app.window.save(mesh, saved)
    out["recent"] = app.window.recent_files

    # -- a long job, cancelled from its form; the progress bar moves meanwhile
    points_before = mesh.points.copy()
    app.test.start_toolbox("smoother", "smooth", {"iterations": "100000"})
    seen = []
    for _ in range(2000):
        app.process_events(0.01)
        st = app.test.toolbox_status("smoother", "smooth")
        seen.append(st["progress"])
        if st["progress"] > 0 and len(set(seen)) >= 3:
            break
    out["progress_seen"] = sorted(set(seen))
    app.test.cancel_toolbox("smoother", "smooth")
    for _ in range(3000):
        if not app.test.toolbox_status("smoother", "smooth")["busy"]:
            break
        app.process_events(0.01)
    out["cancelled"] = app.test.toolbox_status("smoother", "smooth")
    out["points_unchanged"] = bool(np.array_equal(points_before, mesh.points))

    # -- a Python plug-in loaded at run time gets a toolbox; its function runs as a job (GIL on the worker)
    with open(f"{tmp}/tiny.py", "w") as f:
        f.write(TINY_PLUGIN)
    of.plugins.load(f"{tmp}/tiny.py")
    app.process_events(0.4)
    out["tiny_in_toolbox"] = "tiny.stretch" in app.window.toolbox_functions
    out["tiny_form"] = app.test.toolbox_form("tiny", "stretch")
    x_before = float(mesh.points[:, 0].max())
    out["tiny_run"] = app.test.run_toolbox("tiny", "stretch", {"factor": "3", "axis": "x"})
    out["tiny_x"] = [x_before, float(mesh.points[:, 0].max())]

    # -- the script editor: commands from the log, save, reopen, run
    app.window.editor_text = ""
    app.window.log_to_editor()
    out["editor_from_log"] = app.window.editor_text
    app.window.editor_text = "scene.objects[0].name = 'set by the editor'\nprint('editor ran')\n"
    script = f"{tmp}/edited.py"
    out["editor_saved"] = app.window.save_script(script)
    app.window.editor_text = ""
    out["editor_opened"] = app.window.open_script(script)
    out["editor_ran"] = app.window.run_editor()
    out["name_after_editor"] = mesh.name
    out["script_log"] = scene.script_log()
    out["warnings"] = app.window.log_records(30)
    out["log_shown"] = {level: app.window.log_shown(level) for level in (20, 25, 30)}
except Exception:
    out["exception"] = traceback.format_exc()
finally:
    with open(sys.argv[1], "w") as f:
        json.dump(out, f)
    app.quit(0)
"""


TINY_PLUGIN = """
import openflipper as of


class Tiny(of.Plugin):
    name = "tiny"
    interfaces = ("Algorithm",)

    @of.function
    def stretch(self, scene, obj: of.DataObject, factor: float = of.Param(2.0, min=0.5, max=4.0, doc="scale"),
                axis: str = of.Param("x", choices=("x", "y", "z"))) -> float:
        \"\"\"Scales one coordinate of the points; returns the new maximum.\"\"\"
        k = "xyz".index(axis)
        obj.points[:, k] *= factor
        obj.update(of.Update.GEOMETRY)
        return float(obj.points[:, k].max())
"""


@pytest.fixture(scope="module")
def features_run(display, tmp_path_factory, data_dir):
    tmp = tmp_path_factory.mktemp("app_features")
    script = (FEATURES.replace("OUT_DIR", repr(str(tmp))).replace("DROPPED", repr(str(data_dir / "meshes" / "3holes.off")))
              .replace("TINY_PLUGIN", repr(TINY_PLUGIN)))
    proc, result = run_app(display, tmp, [data_dir / "meshes" / "bunny.off"], script)
    assert result is not None, f"the app wrote no result (exit {proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    assert "exception" not in result, result["exception"] + "\n" + proc.stderr
    return proc, result, tmp


def test_quad_views_have_their_own_camera_renderer_and_draw_mode(features_run, data_dir):
    _, result, tmp = features_run
    # Four equal viewports filling the 480x360 area but for the dividers between them (the split views' handles).
    (w, h), rects = result["quad_sizes"][0], result["quad_rects"]
    assert result["quad_sizes"] == [[w, h]] * 4
    gap_x, gap_y = rects[1][0] - w, rects[2][1] - h
    assert 0 < gap_x <= 10 and 2 * w + gap_x == 480 and 0 < gap_y <= 10 and 2 * h + gap_y == 360, rects
    images = [np.load(tmp / f"quad{i}.npy") for i in range(4)]
    for a in range(4):
        for b in range(a + 1, 4):
            assert np.abs(images[a].astype(int) - images[b].astype(int)).max() > 50, (a, b)
    scene = of.Scene()
    scene.load(data_dir / "meshes" / "bunny.off")
    for img, cam in zip(images, result["quad_cameras"]):
        v = scene.view(w, h)
        v.camera.perspective(cam["fovy"])
        v.camera.look_at(cam["eye"], cam["center"], cam["up"])
        v.camera.set_near_far(cam["near"], cam["far"])
        v.renderer, v.draw_mode = cam["renderer"], cam["draw_mode"]
        assert np.abs(img.astype(int) - v.snapshot().astype(int)).max() <= 2, cam


def test_quad_window_shows_each_viewport(features_run):
    _, result, tmp = features_run
    win = np.load(tmp / "quad_window.npy")
    ox, oy = result["view_origin"]
    for i, (x, y, w, h) in enumerate(result["quad_rects"]):
        shown = win[oy + y + 2:oy + y + h - 2, ox + x + 2:ox + x + w - 2, :3]  # inside the 1-2 px viewport frames
        np.testing.assert_array_equal(shown, np.load(tmp / f"quad{i}.npy")[2:-2, 2:-2, :3])


def test_the_app_view_is_the_headless_view_model(features_run):
    _, result, _ = features_run
    m = result["one_model"]
    assert m["view"] and m["viewport"] and m["same_objects"] and m["layout"] == "quad"
    assert m["size"] == [480, 360]
    assert m["pick"][0] is not None and m["pick"][0] == m["pick"][1]


def test_view_menus_act_on_the_active_viewport(features_run):
    _, result, _ = features_run
    assert result["menu_draw_mode"] == "wireframe+smooth"  # the menu adds a mode to the viewport's
    assert result["menu_renderer"] == "classic"
    assert result["menu_ortho"] is True
    assert result["layout_after_menu"] == "single" and result["views_after_single"] == 1
    assert "no longer exists" in result["stale_view"]


def test_object_list_edits_are_logged(features_run):
    _, result, _ = features_run
    assert result["hidden_image_max"] == 0  # hidden: only background
    assert result["after_drop"] == ["bunny renamed", "3holes.off"]
    rows = {name: (visible, target, parent) for name, visible, target, parent in result["object_list_grouped"]}
    assert rows["bunny renamed"] == (True, True, "pair") and rows["3holes.off"][2] == "pair"
    assert result["after_delete"] == ["bunny renamed", "pair"]
    log = result["script_log"]
    for line in ["scene.object(1).name = 'bunny renamed'", "scene.object(1).visible = False", "scene.object(1).visible = True",
                 "scene.set_parent(scene.object(1), scene.object(3))", "scene.remove(scene.object(2))"]:
        assert line in log, line
    assert any(line.startswith("scene.load(") and line.split("  # creates ")[0].endswith("3holes.off')") for line in log)


def test_object_list_shows_a_type_defined_in_python_and_the_view_draws_it(features_run):
    _, result, _ = features_run
    assert ["circle", "Polyline"] in result["object_types"]
    assert ["bunny renamed", result["mesh_type"]] in result["object_types"]
    assert result["polyline_pixels"] > 20


def test_save_as_writes_the_object_and_records_recent_files(features_run, data_dir):
    _, result, tmp = features_run
    assert result["saved"] is True
    saved = of.Scene().load(tmp / "saved.ply")
    assert (saved.n_vertices, saved.n_faces) == (of.Scene().load(data_dir / "meshes" / "bunny.off").n_vertices, 6966)
    assert result["recent"][0] == str(tmp / "saved.ply")
    assert os.path.normpath(data_dir / "meshes" / "3holes.off") in result["recent"]


def test_cancelled_job_kept_the_ui_responsive_and_the_mesh(features_run):
    _, result, _ = features_run
    seen = result["progress_seen"]
    assert len([p for p in seen if 0 < p < 1]) >= 2, seen  # progress reached the bar while the job ran
    assert result["cancelled"]["state"] == "cancelled", result["cancelled"]
    assert result["points_unchanged"] is True
    assert any("smoother.smooth cancelled" in w[2] for w in result["warnings"])
    assert not any(line.startswith("scene.plugins.smoother") for line in result["script_log"])


def test_python_plugin_loaded_at_run_time_gets_a_toolbox_and_runs_as_a_job(features_run):
    _, result, _ = features_run
    assert result["tiny_in_toolbox"] is True
    factor, axis = result["tiny_form"][1:]
    assert factor["widget"] == "QDoubleSpinBox" and factor["range"] == [0.5, 4.0] and float(factor["text"]) == 2.0
    assert axis["widget"] == "QComboBox" and axis["choices"] == ["x", "y", "z"]
    assert result["tiny_run"]["state"] == "finished", result["tiny_run"]
    before, after = result["tiny_x"]
    assert after == pytest.approx(3 * before)
    assert float(result["tiny_run"]["message"]) == pytest.approx(after)
    assert "scene.plugins.tiny.stretch(obj=scene.object(1), factor=3.0, axis='x')" in result["script_log"]


def test_editor_takes_log_commands_saves_opens_and_runs(features_run):
    _, result, _ = features_run
    assert "scene.object(1).name = 'bunny renamed'" in result["editor_from_log"].splitlines()
    assert result["editor_saved"] and result["editor_opened"] and result["editor_ran"]
    assert result["name_after_editor"] == "set by the editor"


def test_log_widget_filters_by_level(features_run):
    _, result, _ = features_run
    shown = {int(k): v for k, v in result["log_shown"].items()}
    assert any(line.startswith("[info] ") for line in shown[20])
    assert not any(line.startswith("[info] ") for line in shown[25])
    assert any(line.startswith("scene.plugins.tiny.stretch(") for line in shown[25])  # commands as plain Python lines
    assert shown[30] and all(line.startswith(("[warning] ", "[error] ")) for line in shown[30])
    assert any("smoother.smooth cancelled" in line for line in shown[30])


def test_features_run_closes_cleanly(features_run):
    proc, result, _ = features_run
    assert proc.returncode == 0, proc.stderr
    assert "error(s) were logged" not in proc.stderr
    assert [w for w in result["warnings"] if w[0] >= 40] == []


def test_openflipper_app_subcommand_starts_the_app(display, tmp_path, data_dir):
    env = dict(os.environ, DISPLAY=display, QT_QPA_PLATFORM="xcb", XDG_CONFIG_HOME=str(tmp_path / "config"),
               XDG_RUNTIME_DIR=str(tmp_path / "runtime"))
    (tmp_path / "runtime").mkdir(mode=0o700)
    script = tmp_path / "s.py"
    script.write_text("import json, sys\nimport openflipper as of\n"
                      "json.dump({'objects': [o.name for o in of.app.scene.objects], 'layout': of.app.window.layout,\n"
                      "           'views': len(of.app.view.viewports), 'argv': sys.argv}, open(sys.argv[1], 'w'))\n")
    out = tmp_path / "out.json"
    cmd = [sys.executable, "-m", "openflipper", "app", str(data_dir / "meshes" / "bunny.off"), "--layout", "horizontal",
           "--script", str(script), "--quit", "--", str(out)]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert json.loads(out.read_text()) == {"objects": ["bunny.off"], "layout": "horizontal", "views": 2,
                                           "argv": [str(script), str(out)]}


def test_bad_file_and_failing_script_are_reported(display, tmp_path, data_dir):
    proc, _ = run_app(display, tmp_path, [tmp_path / "missing.off", data_dir / "meshes" / "bunny.off"],
                      "import openflipper as of\nassert len(of.app.scene.objects) == 1\nraise RuntimeError('script says no')\n")
    assert proc.returncode == 1  # --quit: the script raised
    assert "missing.off" in proc.stderr and "does not exist" in proc.stderr
    assert "RuntimeError: script says no" in proc.stderr
    assert "2 error(s) were logged" in proc.stderr


def test_app_module_outside_the_app_loads_no_qt_and_says_where_it_works():
    code = DEFINE_GL_OR_QT_LOADED + (
            "import openflipper as of, openflipper.app\n"
            "assert not gl_or_qt_loaded(), gl_or_qt_loaded()\n"
            "assert not of.app.running()\n"
            "try:\n    of.app.scene\nexcept RuntimeError as e:\n    print(e)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "not running inside the desktop app" in r.stdout and "openflipper-app" in r.stdout


def test_without_a_display_the_app_says_so_instead_of_aborting(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    r = subprocess.run([str(app_executable())], env=env, capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert "no display" in r.stderr and "xvfb" in r.stderr
