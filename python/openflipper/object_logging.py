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
        if self.in_scene:
            if what & _GEOMETRY and hasattr(self, "set_points"):
                self._log(f"{_expr(self)}.set_points({encode_array(np.asarray(self.points))})")
            if what & _GEOMETRY and isinstance(self, _SPLINES):
                _log_spline_arrays(self)
            if what & _COLOR and getattr(self, "vertex_colors", None) is not None:
                self._log(f"{_expr(self)}.set_vertex_colors({encode_array(np.asarray(self.vertex_colors))})")
            if what & _SELECTION and isinstance(self, _SPLINES):
                for part in _spline_masks(self):
                    idx = np.flatnonzero(getattr(self.selection, part)).tolist()
                    self._log(f"{_expr(self)}.selection.{part} = of._mask({getattr(self.selection, part).size}, {idx})")
            if what & _SELECTION and isinstance(self, (_core.TriangleMesh, _core.PolyMesh)):
                sel = self.selection
                for part in ("vertices", "edges", "faces"):
                    idx = np.flatnonzero(getattr(sel, part)).tolist()
                    self._log(f"{_expr(self)}.selection.{part} = of._mask({getattr(self, 'n_' + part)}, {idx})")
            rest = what & ~(_GEOMETRY | _COLOR | _SELECTION)
            if rest:
                self._log(f"{_expr(self)}.update({rest})")
        raw(self, what)

    cls.update = update


_SPLINES = (_core.BSplineCurve, _core.BSplineSurface)


def _spline_masks(obj) -> tuple[str, ...]:
    return ("control_points", "knots") if isinstance(obj, _core.BSplineCurve) else ("control_points", "knots_u", "knots_v")


def _log_spline_arrays(obj) -> None:
    # Knots first: the control points' setter checks them.
    for name in ("knots",) if isinstance(obj, _core.BSplineCurve) else ():
        obj._log(f"{_expr(obj)}.set_{name}({encode_array(np.asarray(getattr(obj, name)))})")
    obj._log(f"{_expr(obj)}.set_control_points({encode_array(np.asarray(obj.control_points))})")
    if obj.weights is not None:
        obj._log(f"{_expr(obj)}.set_weights({encode_array(np.asarray(obj.weights))})")


def _wrap_setter(cls: type, name: str) -> None:
    raw = getattr(cls, name)
    setattr(cls, f"_{name}_raw", raw)

    def setter(self, values):
        if values is None:  # set_weights(None): back to a polynomial spline
            if self.in_scene:
                self._log(f"{_expr(self)}.{name}(None)")
            return raw(self, None)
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
    for name in ("set_control_points", "set_knots", "set_weights"):
        _wrap_setter(_core.BSplineCurve, name)
    for name in ("set_control_points", "set_weights"):
        _wrap_setter(_core.BSplineSurface, name)
