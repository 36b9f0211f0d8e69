"""The desktop app's Devices panel, its Python side: the device listing it shows
and the one mapping the window runs (loaded from / saved to a file, edited
binding by binding, started on a viewport). The panel (app/devices_panel.cpp)
calls these on the GUI thread; scripts may too (``of.devices.app_panel``).
"""
from __future__ import annotations

import json

from .mapping import Binding, Mapping
from .registry import listing

_state = {"mapping": Mapping(), "path": "", "running": False}


def mapping() -> Mapping:
    return _state["mapping"]


def device_rows() -> list[tuple[str, str, str, str]]:
    """(section, name, state, detail) rows: kinds, devices found, devices open."""
    info = listing()
    rows = [("kind", k["kind"], "available" if k["available"] else "unavailable", k["reason"] or k["description"])
            for k in info["kinds"]]
    rows += [("found", f"{d['kind']} {d['address']}", "", d["name"]) for d in info["discovered"]]
    rows += [("open", d["name"], d["state"], ", ".join(f"{k} {v}" for k, v in sorted(d["counters"].items())) +
              (f"; {d['last_error']}" if d["last_error"] else "")) for d in info["open"]]
    return rows


def binding_rows() -> list[tuple[str, str, str, str, str]]:
    """(device, kind, id, action, parameters as JSON) per binding."""
    out = []
    for b in mapping().bindings:
        params = b.action.params()
        out.append((b.device, b.kind or "", "" if b.id is None else str(b.id), b.action.name, json.dumps(params)))
    return out


def load(path: str) -> None:
    stop()
    _state["mapping"], _state["path"] = Mapping.load(path), path


def save(path: str) -> None:
    mapping().save(path)
    _state["path"] = path


def add_binding(text: str) -> None:
    """A binding as JSON: {"device": "pad", "kind": "button", "id": 304, "action": "mouse_button", "button": "left"}."""
    try:
        d = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(f"a binding is a JSON object ({exc})") from None
    if not isinstance(d, dict):
        raise ValueError("a binding is a JSON object with device, kind, id, action and the action's parameters")
    b = Binding.from_dict(d)
    m = mapping()
    m.bind(b.action, b.device, b.kind, b.id)


def remove_binding(index: int) -> None:
    m = mapping()
    m.unbind(m.bindings[index])


def start() -> int:
    """Opens the mapping's devices and attaches it to the window's view (each action acts on
    the viewport its ``viewport`` parameter names); returns how many devices opened."""
    from .. import app

    stop()
    m = mapping()
    m.attach(app.view)
    devs = m.open_devices()
    _state["running"] = True
    return len(devs)


def stop() -> None:
    m = mapping()
    m.detach()
    m.close_devices()
    _state["running"] = False


def running() -> bool:
    return _state["running"]


def tick() -> None:
    """Advances speed-controlled actions while a stick is held (the panel's timer)."""
    if running():
        mapping().tick()


def status() -> str:
    m = mapping()
    where = "running" if running() else "stopped"
    return f"{len(m.bindings)} bindings, {len(m.devices)} devices, {where}" + (f" ({_state['path']})" if _state["path"] else "")
