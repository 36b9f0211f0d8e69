"""Script-log lines for changes made to objects from Python.

Writes through numpy views are announced with ``obj.update(...)``; that call
logs the new data (exactly, as encoded arrays), so replaying the script log
reproduces the change bit for bit. The setters log themselves the same way.
"""
from __future__ import annotations

import numpy as np

from . import _core
from .serialize import encode_array

_GEOMETRY = int(_core.Update.GEOMETRY)
_COLOR = int(_core.Update.COLOR)
_SELECTION = int(_core.Update.SELECTION)


def _expr(obj: _core.DataObject) -> str:
    return f"scene.object({obj.id})"


def _wrap_update(cls: type) -> None:
    raw = cls.update

    def update(self, what=_core.Update.ALL):
        """Announces a change made through a numpy view (Update.GEOMETRY, ...) and logs it for replay."""
        what = int(what)
        if self.in_scene and isinstance(self, _core.ArrayObject):
            _log_arrays(self, what)
        elif self.in_scene:
            if what & _GEOMETRY and hasattr(self, "set_points"):
                self._log(f"{_expr(self)}.set_points({encode_array(np.asarray(self.points))})")
            if what & _COLOR and getattr(self, "vertex_colors", None) is not None:
                self._log(f"{_expr(self)}.set_vertex_colors({encode_array(np.asarray(self.vertex_colors))})")
            if what & _SELECTION and hasattr(self, "selection") and not isinstance(self, _core.PointCloud):
                sel = self.selection
                for part in ("vertices", "edges", "faces"):
                    idx = np.flatnonzero(getattr(sel, part)).tolist()
                    self._log(f"{_expr(self)}.selection.{part} = of._mask({getattr(self, 'n_' + part)}, {idx})")
            rest = what & ~(_GEOMETRY | _COLOR | _SELECTION)
            if rest:
                self._log(f"{_expr(self)}.update({rest})")
        raw(self, what)

    cls.update = update


def _log_arrays(obj: _core.ArrayObject, what: int) -> None:
    """The arrays an update of an ArrayObject stands for, logged as set_array lines with their data."""
    covered = 0
    for name, update in obj.array_updates.items():
        if update & what:
            obj._log(f"{_expr(obj)}.set_array({name!r}, {encode_array(np.asarray(obj.array(name)))})")
            covered |= update
    if what & ~covered:
        obj._log(f"{_expr(obj)}.update({what & ~covered})")


def _wrap_setter(cls: type, name: str) -> None:
    raw = getattr(cls, name)
    setattr(cls, f"_{name}_raw", raw)

    def setter(self, values):
        values = np.asarray(values)
        if self.in_scene:
            self._log(f"{_expr(self)}.{name}({encode_array(values)})")
        raw(self, values)

    setter.__doc__ = raw.__doc__
    setter.__name__ = name
    setattr(cls, name, setter)


def mask(n: int, indices: list[int]) -> np.ndarray:
    """A bool mask of length n with the given indices set (script-log helper)."""
    m = np.zeros(n, dtype=bool)
    m[indices] = True
    return m


def install() -> None:
    _wrap_update(_core.DataObject)
    for cls in (_core.TriangleMesh, _core.PolyMesh):
        for name in ("set_points", "set_vertex_colors", "set_face_colors", "set_texcoords", "set_corner_texcoords"):
            _wrap_setter(cls, name)
    _wrap_setter(_core.PointCloud, "set_points")
    _wrap_array_setter(_core.ArrayObject)


def _wrap_array_setter(cls: type) -> None:
    raw = cls.set_array

    def set_array(self, name, values):
        values = np.asarray(values)
        raw(self, name, values)
        if self.in_scene:
            self._log(f"{_expr(self)}.set_array({name!r}, {encode_array(np.asarray(self.array(name)))})")

    set_array.__doc__ = raw.__doc__
    cls.set_array = set_array
