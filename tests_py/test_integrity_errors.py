"""Errors that say what happened (issue 18): each names the parameter, the value and what is accepted, or the
function whose result could not be passed on; bad camera and view calls are refused at the call; broken Python
plug-ins are logged and skipped; replay keeps the original exception type."""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import openflipper as of
from integrity_meshes import arrays_of, grid_mesh


def test_an_int_beyond_64_bits_names_the_parameter_the_value_and_the_range():
    s = of.Scene()
    m = s.add(grid_mesh(5))
    before = arrays_of(m)
    for call in (lambda: s.plugins.smoother.smooth(m, iterations=2**63),
                 lambda: s.plugins.smoother.smooth(m, iterations=2**63, background=True)):
        with pytest.raises(ValueError, match=r"smoother\.smooth: parameter 'iterations'.*9223372036854775808.*2\*\*63"):
            call()
    assert arrays_of(m) == before


def test_a_color_name_for_base_color_names_the_property_and_the_value():
    s = of.Scene()
    m = s.add(grid_mesh(3))
    with pytest.raises(TypeError, match=r"base_color must be numbers, got .red. \(an RGB or RGBA sequence in 0..1, or None\)"):
        m.base_color = "red"
    assert m.base_color is None


def test_a_float_beyond_the_int64_range_is_not_converted_to_some_index():
    s = of.Scene()
    m = s.add(grid_mesh(5))
    with pytest.raises(ValueError, match=r"holefiller\.fill_hole\(halfedge=\.\.\.\).*beyond the 64-bit integer range"):
        s.plugins.holefiller.fill_hole(m, halfedge=1e300)


@pytest.fixture
def result_probe():
    """A Python plug-in whose results cannot all be passed on; defined here and stopped
    afterwards, so tests that list every plug-in never see it."""

    class ResultProbe(of.Plugin):
        name = "integrity_results"

        @of.function(changes_scene=False)
        def huge(self, scene) -> int:
            return 2**70

        @of.function(changes_scene=False)
        def thing(self, scene) -> int:
            return object()

        @of.function(changes_scene=False)
        def words(self, scene) -> dict:
            return {"a": "b", "n": 3}

        @of.function
        def decode(self, scene, obj: of.DataObject) -> None:
            b"\xff".decode("utf-8")

    yield ResultProbe
    of.plugins._stop("integrity_results")


def test_a_result_that_cannot_be_passed_on_names_the_function_and_says_it_is_its_result(result_probe):
    s = of.Scene()
    with pytest.raises(ValueError, match=r"integrity_results\.huge returned .*1180591620717411303424.*64 bits"):
        s.plugins.integrity_results.huge()
    with pytest.raises(TypeError, match=r"integrity_results\.thing returned a value of type 'object', which a plug-in function cannot return"):
        s.plugins.integrity_results.thing()
    assert s.plugins.integrity_results.words() == {"a": "b", "n": 3}


def test_replay_keeps_the_original_exception_type_and_names_the_line(result_probe):
    s = of.Scene()
    m = s.add(grid_mesh(3))
    with pytest.raises(UnicodeDecodeError):
        s.plugins.integrity_results.decode(m)
    log = s.script_log() + [f"scene.plugins.integrity_results.decode(obj=scene.object({m.id}))"]
    with pytest.raises(UnicodeDecodeError, match="replaying line 2"):
        of.Scene().replay(log)


@pytest.mark.parametrize("call, words", [
    (lambda c: c.orbit(math.nan), "orbit: yaw_deg must be finite"),
    (lambda c: c.orbit(10, math.inf), "orbit: pitch_deg must be finite"),
    (lambda c: c.look_at((math.nan, 0, 0), (0, 0, 0)), "look_at: eye must be finite"),
    (lambda c: c.look_at((0, 0, 5), (0, 0, 0), (0, math.inf, 0)), "look_at: up must be finite"),
    (lambda c: c.look_at((1e300, 0, 0), (-1e300, 0, 0)), "too far apart"),
    (lambda c: c.zoom(math.inf), "zoom: factor must be finite"),
    (lambda c: c.zoom(1e-320), "range of doubles"),
    (lambda c: c.pan(math.nan, 0), "pan: dx_px must be finite"),
    (lambda c: c.set_near_far(0.1, math.inf), "set_near_far: far must be finite"),
])
def test_camera_calls_with_nan_or_inf_are_refused_at_the_call_and_change_nothing(call, words):
    s = of.Scene()
    s.add(grid_mesh(4))
    view = s.view(32, 32)
    view.camera.look_at((0.5, 0.5, 3), (0.5, 0.5, 0))
    before = (view.camera.view_matrix.copy(), view.camera.projection_matrix.copy())
    with pytest.raises(ValueError, match=words):
        call(view.camera)
    np.testing.assert_array_equal(view.camera.view_matrix, before[0])
    np.testing.assert_array_equal(view.camera.projection_matrix, before[1])


def test_a_view_larger_than_any_driver_takes_is_refused_at_the_call():
    s = of.Scene()
    view = s.view(64, 48)
    with pytest.raises(ValueError, match=r"100000x100000 exceeds the largest side a view takes \(16384"):
        view.resize(100000, 100000)
    with pytest.raises(ValueError, match="exceeds"):
        s.view(20000, 10)
    assert (view.width, view.height) == (64, 48)


def test_wrong_subjects_point_cloud_radii_as_a_scalar():
    with pytest.raises(ValueError, match=r"radii must have 5 rows of width 1 \(one per point\), got a scalar"):
        of.PointCloud.from_arrays(np.zeros((5, 3)), radii=1.0)


@pytest.mark.parametrize("timeout", [math.nan, -1.0])
def test_job_timeouts_must_be_seconds(timeout):
    s = of.Scene()
    m = s.add(grid_mesh(5))
    job = s.plugins.smoother.smooth(m, iterations=1, background=True)
    with pytest.raises(ValueError, match="timeout must be None or a number of seconds"):
        job.result(timeout=timeout)
    with pytest.raises(ValueError, match="timeout"):
        job.wait(timeout)
    assert job.wait(math.inf) and job.result(timeout=math.inf) is m


BROKEN_PLUGINS = {
    "a_version.py": """
        import openflipper as of
        class WithVersionFunction(of.Plugin):
            name = "a_version"
            @of.function(changes_scene=False)
            def version(self, scene) -> int:
                return 1
        """,
    "b_exits.py": "import sys\nsys.exit(3)\n",
    "c_number_name.py": """
        import openflipper as of
        class NumberName(of.Plugin):
            name = 123
        """,
    "d_good.py": """
        import openflipper as of
        class Good(of.Plugin):
            name = "d_good"
            @of.function(changes_scene=False)
            def answer(self, scene) -> int:
                return 42
        """,
}


def test_broken_python_plugins_are_logged_and_skipped_and_the_rest_load(tmp_path, of_data_dir):
    for name, text in BROKEN_PLUGINS.items():
        (tmp_path / name).write_text(textwrap.dedent(text))
    env = {**os.environ, "OPENFLIPPER_PLUGIN_PATH": str(tmp_path), "PYTHONPATH": os.pathsep.join(sys.path)}
    code = textwrap.dedent(f"""
        import json, openflipper as of
        s = of.Scene()
        m = s.load({str(of_data_dir / 'meshes' / 'bunny.off')!r})
        records = {{r["name"]: r for r in of.plugins.list()}}
        print(json.dumps({{"vertices": m.n_vertices, "answer": s.plugins.d_good.answer(),
                           "failed": {{n: r.get("reason", "") for n, r in records.items() if r["status"] == "failed"}}}}))
        """)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    got = json.loads(r.stdout.splitlines()[-1])
    assert got["vertices"] == 3485 and got["answer"] == 42
    failed = got["failed"]
    assert "'version' must be a str, got a method" in failed["withversionfunction"]
    assert "SystemExit: 3" in failed["b_exits"]
    assert "'name' must be a str, got int 123" in failed["numbername"]
    for command in (["plugins"], ["info", str(of_data_dir / "meshes" / "bunny.off")]):
        r = subprocess.run([sys.executable, "-m", "openflipper", *command], capture_output=True, text=True, env=env,
                           timeout=300)
        assert r.returncode == 0, (command, r.stderr[-3000:])
        assert ("d_good" if command == ["plugins"] else "3485") in r.stdout


def test_a_plugin_class_with_a_bad_attribute_defined_in_a_script_raises_naming_it():
    with pytest.raises(TypeError, match="'version' must be a str, got a method"):
        class Shadowed(of.Plugin):
            name = "integrity_shadowed"

            @of.function(changes_scene=False)
            def version(self, scene) -> int:
                return 1


def test_samples_beyond_the_drivers_maximum_render_with_the_maximum_and_say_so(caplog):
    """16 samples: the most a view takes (more is refused at the call), beyond llvmpipe's 4 and some GPUs' 8."""
    s = of.Scene()
    s.add(grid_mesh(6))
    with pytest.raises(ValueError, match="samples"):
        s.view(48, 32, samples=4096)
    view = s.view(48, 32, samples=16)
    view.camera.look_at((0.5, 0.5, 3), (0.5, 0.5, 0))
    with caplog.at_level("WARNING", logger="openflipper.render"):
        image = view.snapshot()  # was: "framebuffer incomplete"
    assert image.shape == (32, 48, 4) and image[..., :3].any()  # the mesh is drawn
    if "exceeds" in caplog.text:  # a driver with fewer samples names its maximum
        assert "samples=16 exceeds this driver's maximum of" in caplog.text and "rendering with" in caplog.text


def test_uint64_indices_are_taken_where_they_fit_and_the_largest_is_named_not_read_as_minus_one():
    s = of.Scene()
    m = s.add(grid_mesh(5))
    s.plugins.selection.select_faces(m, np.array([1, 4], np.uint64))
    assert np.flatnonzero(m.selection.faces).tolist() == [1, 4]
    with pytest.raises(ValueError, match=r"uint64 array holds 18446744073709551615 \(element 1\)"):
        s.plugins.selection.select_faces(m, np.array([0, 2**64 - 1], np.uint64))
    assert np.flatnonzero(m.selection.faces).tolist() == [1, 4]
