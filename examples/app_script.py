"""Scripting the desktop app: the window's scene, views and toolboxes from a script.

    openflipper-app bunny.off --script examples/app_script.py -- OUTPUT_DIR      # add --quit to close after
    (or paste the body into the app's Python console, where `of` is already imported)
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import openflipper as of

out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)
app = of.app                                     # raises RuntimeError outside the app
scene = app.scene                                # the scene the window shows (of.default_scene())
mesh = scene.objects[0]

# The window's View: the same model as scene.view(); four viewports with their own draw modes.
app.view.layout = "quad"
for viewport, mode in zip(app.view.viewports, ("smooth", "wireframe", "flat+wireframe", "points")):
    viewport.draw_mode = mode
app.view.viewports[3].camera.orbit(90)

# Algorithms run through the same registry as the toolboxes (jobs; the app shows their progress).
faces_before = mesh.n_faces
scene.plugins.decimater.decimate(mesh, faces=faces_before // 2)
app.process_events()                             # let the window repaint before the snapshot
image = app.window.snapshot(str(out / "window.png"))   # the whole window, also returned as (H, W, 4)
(out / "app_script.json").write_text(json.dumps({
    "faces": [faces_before, mesh.n_faces], "layout": app.view.layout,
    "draw_modes": [vp.draw_mode for vp in app.view.viewports], "window": list(image.shape),
    "log": scene.script_log()[-1]}))
print("wrote", out / "window.png")
