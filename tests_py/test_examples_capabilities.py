"""The examples of examples/ that show one capability each run and say what they show (the tour and the
older examples: test_examples.py). Notebooks are executed with nbclient in a real kernel; their committed
copies carry no outputs (nbstripout --verify)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import nbformat
import numpy as np
import pytest
from nbclient import NotebookClient

import openflipper as of
from test_app import app_executable, display  # noqa: F401  (display: the Xvfb fixture of the app tests)

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"


def run(*args, cwd=ROOT, timeout=300) -> str:
    r = subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, timeout=timeout, cwd=cwd)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-3000:]
    return r.stdout


def test_load_inspect(data_dir):
    out = run(EXAMPLES / "load_inspect.py", data_dir)
    assert "meshes/bunny.off: TriangleMesh, vertices 3485, faces 6966" in out
    assert "pointclouds/kitten.xyz: PointCloud, vertices 5210" in out
    assert "volume/bunny_tet.mesh: TetrahedralMesh" in out and "cells 34055" in out
    assert "refused assimp_OutOfMemory.off: " in out and "scene holds 4 objects" in out


def test_numpy_roundtrip():
    out = run(EXAMPLES / "numpy_roundtrip.py")
    assert "built: 9 vertices, 8 faces, 16 edges" in out
    assert "shares memory: True" in out and "selected vertices: [0, 8]" in out
    assert "faces equal: True, scaled: True" in out and "replayed points identical: True" in out


def test_render_snapshots(tmp_path):
    out = run(EXAMPLES / "render_snapshots.py", tmp_path)
    assert "wrote 6 PNG files" in out and "right's part equals its snapshot: True" in out
    images = {p.stem: of.read_png(str(p)) for p in tmp_path.glob("*.png")}
    assert images["split"].shape == (180, 480, 4)
    assert len({img.tobytes() for name, img in images.items() if name != "split"}) == 5   # all different


def test_selection_metaphors(data_dir, tmp_path):
    out = run(EXAMPLES / "selection_metaphors.py", data_dir, tmp_path)
    counts = {line.split()[0]: int(line.split("->")[1].split()[0]) for line in out.splitlines() if "->" in line}
    assert set(counts) == {"toggle", "surface_lasso", "volume_lasso", "sphere", "flood_fill", "boundary", "component"}
    assert counts["toggle"] == 1 and all(n > 0 for n in counts.values())
    assert counts["volume_lasso"] > 0 and counts["surface_lasso"] > 0
    assert len(list(tmp_path.glob("*.png"))) == 7


def test_python_plugin_edits_and_reloads(tmp_path):
    out = run(EXAMPLES / "python_plugin.py", tmp_path)
    assert "signature: (obj: openflipper._core.DataObject, amount: float = 0.5" in out
    before, half = (float(x) for x in out.split("depth ")[1].splitlines()[0].split(" -> "))
    assert half == pytest.approx(before / 2, abs=1.5e-3)
    assert f"undone: depth {before:.3f}" in out
    after_reload = float(out.split("after reload: depth ")[1].split(" -> ")[1].split()[0])
    assert after_reload == pytest.approx(before / 4, abs=1.5e-3)          # the edited code ran
    assert "scene.plugins.flatten.flatten(obj=scene.object(1), amount=0.5)" in out


def test_regression_test_example_fails_then_accepts_then_passes(data_dir, tmp_path):
    refs = tmp_path / "refs"
    base = ["-m", "pytest", "-q", "-p", "no:cacheprovider", str(EXAMPLES / "regression_test"), f"--of-data-dir={data_dir}",
            f"--of-reference-dir={refs}", f"--of-results-dir={tmp_path / 'results'}"]
    first = subprocess.run([sys.executable, *base], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert first.returncode == 1 and "no reference image for 'my_smoothing/bunny'" in first.stdout
    run(*base, "--of-accept")
    assert (refs / "my_smoothing" / "bunny" / "0.png").exists()
    assert "2 passed" in run(*base)


def test_batch_folder(data_dir, tmp_path):
    out = run(EXAMPLES / "batch_folder.py", data_dir / "meshes", tmp_path / "out")
    assert "4 files: 4 ok, 0 skipped (complete), 0 failed" in out
    assert "rerun: {'ok': 0, 'skipped': 4, 'error': 0}" in out
    faces = [int(line.split(": ")[1].split()[0]) for line in out.splitlines() if line.endswith(" faces")]
    originals = [of.Scene().load(p).n_faces for p in sorted((data_dir / "meshes").glob("*.off"))[:4]]
    assert all(t - 2 <= n <= t for n, t in zip(faces, [max(n // 4, 4) for n in originals]))   # a collapse removes 2
    assert len(faces) == 4


def test_app_script(tmp_path, data_dir, display):   # display: test_app's private Xvfb
    env = dict(os.environ, DISPLAY=display, QT_QPA_PLATFORM="xcb", XDG_RUNTIME_DIR=str(tmp_path), OPENFLIPPER_PROGRESS="0")
    r = subprocess.run([str(app_executable()), str(data_dir / "meshes" / "bunny.off"), "--script",
                        str(EXAMPLES / "app_script.py"), "--quit", "--", str(tmp_path / "out")],
                       capture_output=True, text=True, timeout=180, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    result = json.loads((tmp_path / "out" / "app_script.json").read_text())
    assert result["faces"][0] == 6966 and 3481 <= result["faces"][1] <= 3483 and result["layout"] == "quad"
    assert [set(m.split("+")) for m in result["draw_modes"]] == [{"smooth"}, {"wireframe"}, {"flat", "wireframe"}, {"points"}]
    window = of.read_png(str(tmp_path / "out" / "window.png"))
    assert list(window.shape) == result["window"] and window.shape[1] > 600
    assert result["log"].startswith("scene.plugins.decimater.decimate(obj=scene.object(1)")


NOTEBOOKS = sorted(EXAMPLES.glob("*.ipynb"))


def test_there_are_notebooks():
    assert {p.name for p in NOTEBOOKS} >= {"algorithms.ipynb", "notebook_viewer.ipynb"}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_committed_notebooks_carry_no_outputs(path):
    r = subprocess.run([sys.executable, "-m", "nbstripout", "--verify", str(path)], capture_output=True, text=True)
    assert r.returncode == 0, f"{path.name} has outputs: run `nbstripout {path}`\n{r.stdout}{r.stderr}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_runs_without_errors_and_shows_pictures(path, data_dir):
    nb = nbformat.read(path, as_version=4)
    env_before = os.environ.get("OPENFLIPPER_DATA")
    os.environ["OPENFLIPPER_DATA"] = str(data_dir)
    try:
        NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(EXAMPLES)}}).execute()
    finally:
        if env_before is None:
            os.environ.pop("OPENFLIPPER_DATA")
        else:
            os.environ["OPENFLIPPER_DATA"] = env_before
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    assert not [o for o in outputs if o.output_type == "stream" and o.name == "stderr" and "Traceback" in o.text]
    pngs = [o.data["image/png"] for o in outputs if "image/png" in o.get("data", {})]
    assert len(pngs) >= 3
    import base64
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:   # every picture decodes and is not blank
        for i, data in enumerate(pngs):
            p = Path(tmp) / f"{i}.png"
            p.write_bytes(base64.b64decode(data))
            img = of.read_png(str(p))
            assert (img[..., :3] < 240).any()
    if path.name == "notebook_viewer.ipynb":   # in a kernel the viewer is the jupyter_rfb widget, with the PNG beside it
        viewers = [o for o in outputs if "application/vnd.jupyter.widget-view+json" in o.get("data", {}) and "image/png" in o.data]
        assert len(viewers) >= 3
        text = "".join(o.text for o in outputs if o.output_type == "stream")
        assert "faces selected; recorded as scene.plugins.selection.select_faces" in text


def test_cpp_plugin_builds_out_of_tree_and_loads(tmp_path):
    import shutil

    lib_dir = Path(of.__file__).resolve().parent / "lib"
    if not (lib_dir / "libof_core.so").exists():
        lib_dir = Path(of.__file__).parent / "lib"
    build = tmp_path / "build"
    cmake = shutil.which("cmake")
    assert cmake, "cmake is needed to build the C++ plug-in example"
    r = subprocess.run([cmake, "-S", str(EXAMPLES / "cpp_plugin"), "-B", str(build), f"-DOPENFLIPPER_ROOT={ROOT}",
                        f"-DOPENFLIPPER_LIB_DIR={lib_dir}"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    r = subprocess.run([cmake, "--build", str(build)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    assert (build / "of_plugin_lift.so").exists()
    code = """
import json, numpy as np, openflipper as of
s = of.Scene(); m = s.load(of.sample_path())
size = s.plugins.lift.bbox_size(m)
s.plugins.lift.lift(m, dz=2.0)
moved = np.asarray(m.transform).tolist()
log = s.script_log()
again = of.Scene(); again.replay(log)
print(json.dumps({"size": list(size), "moved": moved, "log": log[-1], "replayed": np.asarray(again.objects[0].transform).tolist(),
                  "extent": (m.points.max(0) - m.points.min(0)).tolist()}))
"""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ, OPENFLIPPER_PLUGIN_PATH=str(build)))
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout.strip().splitlines()[-1])
    assert np.allclose(got["size"], got["extent"])
    assert np.allclose(np.asarray(got["moved"])[:3, 3], (0, 2, 0))
    assert got["replayed"] == got["moved"]
    assert got["log"] == "scene.plugins.lift.lift(obj=scene.object(1), dz=2.0)"
