"""Polyline: a data type defined wholly in Python (no C++), through of.register_type.

Implements "Type", "Selection" and "Algorithm": a polyline is points (n, 3) float64 and
segments (m, 2) int32 (pairs of point indices; any graph of segments, open
or closed), with vertex and segment selections. It draws as lines in its
points' colors (selected vertices and the ends of selected segments red),
picks and selects vertices and segments (toggle, lassos, sphere), logs and
replays like any object, and offers two functions: ``polyline.circle`` (a
new closed polyline) and ``polyline.smooth`` (undoable Laplacian smoothing
along the segments).
"""
from __future__ import annotations

import numpy as np

import openflipper as of

TYPE = "Polyline"
LINE_COLOR = (0.10, 0.20, 0.60)
SELECTED_COLOR = (1.00, 0.10, 0.10)


def geometry(line: of.ArrayObject) -> dict:
    points, segments = line.points, line.segments
    selected = line.selection.vertices.copy()
    selected[segments[line.selection.segments].reshape(-1)] = True
    colors = np.where(selected[:, None], SELECTED_COLOR, LINE_COLOR)
    return {"points": points, "lines": segments, "colors": colors}


def info(line: of.ArrayObject) -> dict:
    p, s = line.points, line.segments
    return {
        "vertices": len(p),
        "segments": len(s),
        "length": float(np.linalg.norm(p[s[:, 1]] - p[s[:, 0]], axis=1).sum()) if len(s) else 0.0,
        "selected_vertices": int(line.selection.vertices.sum()),
        "selected_segments": int(line.selection.segments.sum()),
    }


class PolylinePlugin(of.Plugin):
    name = "polyline"
    description = "Polylines: a data type written in Python"
    interfaces = ("Type", "Selection", "Algorithm")

    def init(self) -> None:
        of.register_type(
            TYPE,
            description="points joined by segments (a type defined in Python)",
            arrays={"points": ("float64", (3,)), "segments": ("int32", (2,)),
                    "selection.vertices": ("bool", ()), "selection.segments": ("bool", ())},
            geometry=geometry,
            selection={"vertex": {"positions": "points", "mask": "selection.vertices"},
                       "segment": {"positions": "points", "elements": "segments", "mask": "selection.segments"}},
            draw_modes=["wireframe", "points"],
            info=info,
        )

    def shutdown(self) -> None:
        of.object_type(TYPE).unregister()

    @of.function
    def circle(self, scene, n: int = of.Param(32, min=3, doc="number of vertices"),
               radius: float = of.Param(1.0, min=0.0, doc="radius")) -> of.DataObject:
        """Adds a closed polyline of n points on a circle in the xy plane."""
        a = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
        points = np.stack([radius * np.cos(a), radius * np.sin(a), np.zeros(n)], axis=1)
        segments = np.stack([np.arange(n), (np.arange(n) + 1) % n], axis=1)
        return scene.add(of.object_type(TYPE)(points=points, segments=segments, name="circle"))

    @of.function
    def smooth(self, scene, obj: of.DataObject = of.Param(object_type=TYPE, doc="the polyline"),
               iterations: int = of.Param(1, min=1, doc="smoothing steps")) -> None:
        """Moves each vertex halfway to the mean of its segment neighbours (undoable: the plug-in manager backs obj up)."""
        p, s = obj.points, obj.segments
        for _ in range(iterations):
            total = np.zeros_like(p)
            count = np.zeros(len(p))
            for a, b in ((0, 1), (1, 0)):
                np.add.at(total, s[:, a], p[s[:, b]])
                np.add.at(count, s[:, a], 1)
            moved = count > 0
            p[moved] = 0.5 * p[moved] + 0.5 * total[moved] / count[moved, None]
        obj.update(of.Update.GEOMETRY)
