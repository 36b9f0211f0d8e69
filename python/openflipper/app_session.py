"""A desktop-app session in one JSON file, and back.

What it holds: every object's whole data through its type's encode hook
(points, faces, colors and selection masks alike, exact), its properties
(name, visibility, target/source, color, opacity, transform), its group
(groups are objects too, written before their members), the viewport
layout with its dividers' positions and a maximized viewport, the active
viewport and, per viewport, the camera (an orthographic one with its zoom,
the visible half height), renderer, draw mode, post-processors and
background. Written atomically (a temporary file, then a rename), so a
failed save leaves the old session whole.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from . import _core
from .serialize import decode_array, decode_object, encode_array

FORMAT = "openflipper-session"
VERSION = 2
READS = (1, 2)  # version 1: no groups, orthographic zoom not kept


def _jsonable(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, tuple):
        return list(value)
    return value


def _parents_first(objects: list) -> list:
    """The scene's objects ordered so that every group comes before its members (as they are added back)."""
    by_id = {o.id: o for o in objects}
    ordered, placed = [], set()

    def place(o):
        if o.id in placed:
            return
        if o.parent_id in by_id:
            place(by_id[o.parent_id])
        placed.add(o.id)
        ordered.append(o)

    for o in objects:
        place(o)
    return ordered


def _camera_state(cam) -> dict:
    return {"eye": list(cam.eye), "center": list(cam.center), "up": list(cam.up), "fovy_deg": cam.fovy_deg,
            "orthographic": bool(cam.is_orthographic), "ortho_half_height": cam.ortho_half_height}


def _restore_camera(cam, s: dict) -> None:
    cam.perspective(s["fovy_deg"])  # an orthographic camera keeps its field of view for a switch back
    cam.look_at(s["eye"], s["center"], s["up"])
    if s["orthographic"]:
        cam.orthographic()  # the half height of the perspective view at the center, then the zoom saved
        if "ortho_half_height" in s:
            cam.zoom(cam.ortho_half_height / s["ortho_half_height"])


def state(app) -> dict:
    """The session of the running app (of.app) as a JSON-safe dict."""
    objects = []
    ordered = _parents_first(list(app.scene.objects))
    index = {o.id: i for i, o in enumerate(ordered)}
    for obj in ordered:
        enc = _core._type_encode(obj)
        objects.append({
            "type": enc["type"],
            "arrays": {name: encode_array(a) for name, a in enc["arrays"].items()},
            "attributes": enc["attributes"],
            "properties": {p: _jsonable(getattr(obj, p)) for p in _core.object_property_names()},
            "parent": index.get(obj.parent_id),  # an earlier entry (a Group), or None at the top level
        })
    viewports = []
    for vp in app.view.viewports:
        viewports.append({**_camera_state(vp.camera), "renderer": vp.renderer, "draw_mode": vp.draw_mode,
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
    if data.get("version") not in READS:
        raise ValueError(f"{path}: session version {data.get('version')!r}; this app reads versions {READS}")
    built, parents = [], []
    for i, o in enumerate(data["objects"]):  # decode them all first: a bad one changes nothing
        parent = o.get("parent")
        if parent is not None and not (isinstance(parent, int) and 0 <= parent < i and data["objects"][parent]["type"] == "Group"):
            raise ValueError(f"{path}: object {i} ({o.get('type')!r}): parent {parent!r} is not an earlier Group of the session")
        parents.append(parent)
        props = {k: v for k, v in o["properties"].items() if v is not None}
        if "transform" in props:
            props["transform"] = np.asarray(props["transform"], dtype=np.float64)
        try:
            built.append(decode_object(o["type"], {k: decode_array(a) for k, a in o["arrays"].items()}, o["attributes"], **props))
        except (ValueError, TypeError, KeyError) as exc:
            raise ValueError(f"{path}: object {i} ({o.get('type')!r}): {exc}") from None
    for i, s in enumerate(data["viewports"]):
        h = s.get("ortho_half_height", 1.0)
        if not (isinstance(h, (int, float)) and h > 0):
            raise ValueError(f"{path}: viewport {i}: ortho_half_height must be a positive number, got {h!r}")
    scene = app.scene
    scene.clear()
    for obj, parent in zip(built, parents):
        scene.add(obj, None if parent is None else built[parent])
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
        _restore_camera(vp.camera, s)
    app.window.active_view = data["active_view"]
    app.process_events()
