"""A desktop-app session in one JSON file, and back.

What it holds: every object's whole data through its type's encode hook
(points, faces, colors and selection masks alike, exact), its properties
(name, visibility, target/source, color, opacity, transform), the viewport
layout with its dividers' positions and a maximized viewport, the active
viewport and, per viewport, the camera, renderer, draw
mode, post-processors and background. Groups are not kept yet: their
members are restored at the top level. Written atomically (a temporary file,
then a rename), so a failed save leaves the old session whole.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from . import _core
from .serialize import decode_array, decode_object, encode_array

FORMAT = "openflipper-session"
VERSION = 1


def _jsonable(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, tuple):
        return list(value)
    return value


def state(app) -> dict:
    """The session of the running app (of.app) as a JSON-safe dict."""
    objects = []
    for obj in app.scene.objects:
        if obj.type_name == "Group":
            continue
        enc = _core._type_encode(obj)
        objects.append({
            "type": enc["type"],
            "arrays": {name: encode_array(a) for name, a in enc["arrays"].items()},
            "attributes": enc["attributes"],
            "properties": {p: _jsonable(getattr(obj, p)) for p in _core.object_property_names()},
        })
    viewports = []
    for vp in app.view.viewports:
        cam = vp.camera
        viewports.append({"eye": list(cam.eye), "center": list(cam.center), "up": list(cam.up), "fovy_deg": cam.fovy_deg,
                          "orthographic": bool(cam.is_orthographic), "renderer": vp.renderer, "draw_mode": vp.draw_mode,
                          "post_processors": list(vp.post_processors), "background": list(vp.background)})
    return {"format": FORMAT, "version": VERSION, "objects": objects, "layout": app.view.layout,
            "split_sizes": app.window.split_sizes, "maximized": app.window.maximized,
            "active_view": app.window.active_view, "viewports": viewports}


def save(app, path: str | os.PathLike) -> None:
    """Writes the session of the running app (of.app) to path (JSON)."""
    data = json.dumps(state(app))
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(data)
    os.replace(tmp, path)


def restore(app, path: str | os.PathLike) -> None:
    """Replaces the running app's (of.app's) objects and views with the session in path. A file that is not a
    session raises ValueError naming what is wrong, before anything changes."""
    try:
        data = json.loads(Path(path).read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not a session file (not JSON: {exc})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ValueError(f"{path}: not an openflipper session (no format {FORMAT!r})")
    if data.get("version") != VERSION:
        raise ValueError(f"{path}: session version {data.get('version')!r}; this app reads version {VERSION}")
    built = []
    for i, o in enumerate(data["objects"]):  # decode them all first: a bad one changes nothing
        props = {k: v for k, v in o["properties"].items() if v is not None}
        if "transform" in props:
            props["transform"] = np.asarray(props["transform"], dtype=np.float64)
        try:
            built.append(decode_object(o["type"], {k: decode_array(a) for k, a in o["arrays"].items()}, o["attributes"], **props))
        except (ValueError, TypeError, KeyError) as exc:
            raise ValueError(f"{path}: object {i} ({o.get('type')!r}): {exc}") from None
    scene = app.scene
    scene.clear()
    for obj in built:
        scene.add(obj)
    app.process_events()  # the window frames new objects on their first arrival: before the cameras are set
    app.view.layout = data["layout"]
    app.window.split_sizes = data["split_sizes"]
    app.window.maximized = data["maximized"]
    app.process_events()  # the viewports take their sizes before the cameras frame anything
    for vp, s in zip(app.view.viewports, data["viewports"]):
        vp.renderer = s["renderer"]
        vp.draw_mode = s["draw_mode"]
        vp.post_processors = s["post_processors"]
        vp.background = s["background"]
        if s["orthographic"]:
            vp.camera.orthographic()
        else:
            vp.camera.perspective(s["fovy_deg"])
        vp.camera.look_at(s["eye"], s["center"], s["up"])
    app.window.active_view = data["active_view"]
    app.process_events()
