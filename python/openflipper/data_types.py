"""Data types defined wholly in Python: ``of.register_type``.

A type is a set of named, typed arrays (its objects are
:class:`openflipper.ArrayObject`, owned by C++, each array a writable numpy
view) plus Python hooks, registered in the same type table as the C++
types, so the scene graph draws it, selection selects on it, the script
log records it and the app lists it, with no C++ written for it::

    Polyline = of.register_type(
        "Polyline",
        arrays={"points": ("float64", (3,)), "segments": ("int32", (2,)),
                "selection.vertices": ("bool", ()), "selection.segments": ("bool", ())},
        geometry=lambda line: {"points": line.points, "lines": line.segments},
        selection={"vertex": {"positions": "points", "mask": "selection.vertices"},
                   "segment": {"positions": "points", "elements": "segments",
                               "mask": "selection.segments"}},
        draw_modes=["wireframe", "points"],
        info=lambda line: {"vertices": len(line.points), "segments": len(line.segments)})
    line = Polyline(points=P, segments=S, name="outline")   # then scene.add(line)

``arrays``: name -> (dtype, row shape[, update]); dtype one of bool, uint8,
int32, uint32, int64, float32, float64; the row shape is the shape of one
row ((3,) for points, () for one value per row); update the Update a write
through its view stands for (default: SELECTION for selection masks,
TOPOLOGY for arrays of element rows, GEOMETRY otherwise). An array named
"points" of (3,) floats gives the bounding box.

``geometry(obj)`` returns what to draw: a dict with "points" ((n, 3)
floats), optionally "lines" ((m, 2) point indices), "triangles" ((k, 3)),
"colors" ((n, 3|4) floats in 0..1 or uint8) and "normals" ((n, 3)). It is
called when the object changed (after ``obj.update(...)``).

``selection``: primitive name -> {"positions": array of (n, 3) float64,
"elements": array of index rows into them (omit: one primitive per
point), "mask": bool array}; metaphors toggle, surface_lasso, volume_lasso
and sphere. ``occluder``: a primitive of triangles that hides what is
behind it from the surface lasso.

``draw_modes``: the modes the type draws, the first drawn when a view asks
for none of them (a view asking for a mode the type lacks logs one warning).

``info(obj)`` returns a dict of None, bool, int, float or str values
(``obj.info()``).
"""
from __future__ import annotations

from typing import Any, Callable, Mapping, Sequence

import numpy as np

from . import _core

_DTYPES = ("bool", "uint8", "int32", "uint32", "int64", "float32", "float64")
_registered: dict[str, "ObjectType"] = {}


class ObjectType:
    """A registered type; calling it makes an object: ``Polyline(points=P, segments=S)``."""

    def __init__(self, name: str, arrays: dict[str, tuple], selection: dict[str, dict]):
        self.name = name
        self.arrays = arrays
        self._selection = selection

    def __call__(self, *, name: str = "", **arrays: Any) -> _core.ArrayObject:
        """A new object with the given arrays (copied, cast to their dtypes without loss); selection masks not
        given start cleared, one entry per primitive."""
        unknown = set(arrays) - set(self.arrays)
        if unknown:
            raise ValueError(f"{self.name} has no array {sorted(unknown)[0]!r} (has: {', '.join(self.arrays)})")
        obj = _core._create_object(self.name)
        for key, values in arrays.items():
            obj.set_array(key, values)
        for prim in self._selection.values():
            if prim["mask"] not in arrays:
                rows = len(obj.array(prim.get("elements") or prim["positions"]))
                obj.set_array(prim["mask"], np.zeros(rows, dtype=bool))
        if name:
            obj.name = name
        return obj

    def info(self) -> dict:
        """The type's entry in the type table: name, description, draw modes, the hooks it fills."""
        return _core._type_info(self.name)

    def unregister(self) -> None:
        _core._unregister_type(self.name)
        _registered.pop(self.name, None)

    def __repr__(self) -> str:
        return f"<openflipper type {self.name!r}: {', '.join(self.arrays)}>"


def _update_of(name: str, spec: tuple, masks: set[str], element_arrays: set[str]) -> int:
    if len(spec) > 2:
        update = spec[2]
        return int(getattr(_core.Update, update) if isinstance(update, str) else update)
    if name in masks:
        return int(_core.Update.SELECTION)
    if name in element_arrays:
        return int(_core.Update.TOPOLOGY)
    return int(_core.Update.GEOMETRY)


def register_type(name: str, *, arrays: Mapping[str, tuple], geometry: Callable | None = None,
                  selection: Mapping[str, Mapping[str, str]] | None = None, occluder: str = "",
                  draw_modes: Sequence[str] = ("points",), info: Callable | None = None,
                  description: str = "") -> ObjectType:
    """Registers a data type made of named arrays with Python hooks; returns its :class:`ObjectType`.

    See the module documentation for the arguments. Raises PluginError if the name is taken,
    ValueError / TypeError for a malformed description (naming the array or primitive)."""
    if not isinstance(name, str) or not name:
        raise ValueError("a type needs a non-empty name")
    selection = {k: dict(v) for k, v in (selection or {}).items()}
    for prim, spec in selection.items():
        missing = {"positions", "mask"} - set(spec)
        if missing:
            raise ValueError(f"{name} primitive {prim!r} needs {' and '.join(sorted(missing))}")
        for key in ("positions", "elements", "mask"):
            if spec.get(key) and spec[key] not in arrays:
                raise ValueError(f"{name} primitive {prim!r}: {key} {spec[key]!r} is not one of its arrays ({', '.join(arrays)})")
    masks = {s["mask"] for s in selection.values()}
    element_arrays = {s["elements"] for s in selection.values() if s.get("elements")}
    schema = []
    for array_name, spec in arrays.items():
        spec = tuple(spec)
        if len(spec) < 2 or spec[0] not in _DTYPES:
            raise ValueError(f"{name} array {array_name!r} must be (dtype, row shape[, update]) with dtype one of {', '.join(_DTYPES)}")
        row = tuple(int(d) for d in spec[1])
        schema.append((array_name, spec[0], list(row), _update_of(array_name, spec, masks, element_arrays)))
    prims = [(p, s["positions"], s.get("elements") or "", s["mask"]) for p, s in selection.items()]
    if not draw_modes:
        raise ValueError(f"{name} needs at least one draw mode")
    _core._register_type(name, description, schema, list(draw_modes), info, geometry, prims, occluder)
    _registered[name] = ObjectType(name, {k: tuple(v) for k, v in arrays.items()}, selection)
    return _registered[name]


def object_type(name: str) -> ObjectType:
    """The type registered in Python under this name (plug-ins load first): ``of.object_type("Polyline")(points=P)``."""
    from .plugin_manager import plugins as _plugin_manager

    _plugin_manager.ensure_loaded()
    if name not in _registered:
        raise KeyError(f"no type {name!r} was registered in Python (registered: {', '.join(sorted(_registered)) or 'none'})")
    return _registered[name]
