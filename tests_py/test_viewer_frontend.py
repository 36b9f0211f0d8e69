"""The notebook viewer in a real front end: JupyterLab in headless Chromium (selenium + chromedriver).

A notebook shows scene.show(); the canvas the browser displays is compared with the frame the kernel
rendered (assert_image_matches), then a mouse drag on it in the browser orbits the kernel's camera and the
canvas shows the new frame. Needs chromium, chromium-driver (scripts/install_deps.sh), jupyterlab and
selenium (scripts/requirements-dev.txt).
"""
from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import numpy as np
import pytest
from nbformat.v4 import new_code_cell, new_notebook

import openflipper as of
from openflipper.testing import assert_image_matches

CELLS = [
    "import json\nimport openflipper as of\nscene = of.Scene()\nmesh = scene.load(of.sample_path())\n"
    "viewer = scene.show(320, 240)\nof.write_png('kernel_frame.png', viewer.frame())\nviewer",
    "of.write_png('kernel_after.png', viewer.frame())\n"
    "json.dump({'eye': list(viewer.view.camera.eye)}, open('after.json', 'w'))",
]

RUN = """
const [cell, done] = [arguments[0], arguments[arguments.length - 1]];
(async () => {
  for (let i = 0; i < 900; i++) {
    const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
    if (w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel) {
      await w.sessionContext.ready;
      w.content.activeCellIndex = cell;
      await window.jupyterapp.commands.execute('notebook:run-cell');
      return 'ran';
    }
    await new Promise(r => setTimeout(r, 200));
  }
  return 'no kernel';
})().then(done, e => done('error ' + e));
"""


def _wait_for(predicate, timeout: float, what: str):
    end = time.time() + timeout
    while time.time() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.25)
    pytest.fail(f"timed out after {timeout:.0f} s waiting for {what}")


@pytest.fixture
def lab(tmp_path):
    for tool in ("chromium", "chromedriver"):
        if not shutil.which(tool):
            pytest.fail(f"{tool} is not installed (Debian: chromium chromium-driver; scripts/install_deps.sh)")
    nbformat.write(new_notebook(cells=[new_code_cell(c) for c in CELLS],
                                metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}}),
                   tmp_path / "viewer.ipynb")
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    log = open(tmp_path / "lab.log", "w")
    proc = subprocess.Popen([sys.executable, "-m", "jupyterlab", "--no-browser", "--allow-root", f"--port={port}",
                             "--ip=127.0.0.1", "--ServerApp.token=of-test", f"--ServerApp.root_dir={tmp_path}",
                             "--LabApp.expose_app_in_browser=True", "--LabApp.news_url=", "--LabApp.check_for_updates_class="
                             "jupyterlab.NeverCheckForUpdate"], stdout=log, stderr=subprocess.STDOUT, cwd=tmp_path,
                            env=dict(os.environ, JUPYTER_CONFIG_DIR=str(tmp_path / "config"),
                                     JUPYTERLAB_SETTINGS_DIR=str(tmp_path / "settings"),
                                     JUPYTERLAB_WORKSPACES_DIR=str(tmp_path / "workspaces")))

    def listening():
        try:
            socket.create_connection(("127.0.0.1", port), 1).close()
            return True
        except OSError:
            return proc.poll() is not None
    _wait_for(listening, 120, "JupyterLab to listen")
    assert proc.poll() is None, (tmp_path / "lab.log").read_text()[-3000:]
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = shutil.which("chromium")
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1200,900", "--disable-dev-shm-usage"):
        opts.add_argument(arg)
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=opts)
    driver.set_script_timeout(240)
    try:
        driver.get(f"http://127.0.0.1:{port}/lab/tree/viewer.ipynb?token=of-test")
        yield driver, tmp_path
    finally:
        driver.quit()
        proc.terminate()
        proc.wait(30)
        log.close()


def _canvas_image(driver, path: Path) -> np.ndarray:
    img = driver.find_element("css selector", ".renderview-wrapper img")
    img.screenshot(str(path))
    return of.read_png(str(path))


def _assert_shows(shot: np.ndarray, frame: np.ndarray, name: str) -> None:
    """The element's screenshot shows the kernel's frame: inside the element's border (when the browser's resize
    made the frame smaller than the element by it), and but for the outermost 2 pixels."""
    dy, dx = (shot.shape[0] - frame.shape[0]) // 2, (shot.shape[1] - frame.shape[1]) // 2
    assert dy >= 0 and dx >= 0 and dy <= 2 and dx <= 2, (shot.shape, frame.shape)
    shot = shot[dy:shot.shape[0] - dy, dx:shot.shape[1] - dx]
    # Silhouette pixels may differ a little (the browser's scaling of a frame rendered before the resize): 2 % at most.
    assert_image_matches(shot[2:-2, 2:-2, :3], frame[2:-2, 2:-2, :3], max_differing_fraction=0.02, name=name)


def test_jupyterlab_shows_the_kernels_frames_and_a_drag_orbits(lab):
    driver, work = lab
    assert driver.execute_async_script(RUN, 0) == "ran"
    canvas = _wait_for(lambda: [e for e in driver.find_elements("css selector", ".renderview-wrapper img")
                                if e.get_attribute("src") and e.size["width"] >= 300], 180, "the viewer's canvas")[0]
    assert (canvas.size["width"], canvas.size["height"]) == (320, 240)
    kernel = of.read_png(str(work / "kernel_frame.png"))
    time.sleep(1.5)   # jupyter_rfb sends a lossless PNG once the view rests
    shown = _canvas_image(driver, work / "shown.png")
    assert shown.shape[:2] == (240, 320)
    _assert_shows(shown, kernel, "frontend/first_frame")

    from selenium.webdriver.common.action_chains import ActionChains

    ActionChains(driver).move_to_element_with_offset(canvas, 0, 0).click_and_hold().move_by_offset(30, 0) \
        .move_by_offset(30, 0).release().perform()
    changed = lambda: not np.array_equal(_canvas_image(driver, work / "moved.png")[..., :3], shown[..., :3])
    _wait_for(changed, 60, "the canvas to show the orbited camera")
    assert driver.execute_async_script(RUN, 1) == "ran"
    _wait_for(lambda: (work / "after.json").exists(), 120, "the second cell")
    eye = json.loads((work / "after.json").read_text())["eye"]
    first = of.Scene()
    first.load(of.sample_path())
    assert not np.allclose(eye, first.view(320, 240).view_all().camera.eye)      # the kernel's camera moved
    time.sleep(1.5)
    _assert_shows(_canvas_image(driver, work / "rest.png"), of.read_png(str(work / "kernel_after.png")), "frontend/after_drag")
