"""Selection: every metaphor on real meshes through a view, the operations, replay, and a highlight snapshot."""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from _results import DATA, Results  # noqa: E402

r = Results(argv)  # noqa: F821 (`argv`, `scene` and `of` are bound by `openflipper run`)
bunny = scene.load(str(DATA / "meshes" / "bunny.off"))  # noqa: F821
view = scene.view(200, 150)  # noqa: F821
view.camera.look_at((0.0, 0.1, 0.4), (-0.02, 0.1, 0.0))
sel = scene.plugins.selection  # noqa: F821
cx, cy = 100, 75
box = [(cx - 30, cy - 25), (cx + 30, cy - 25), (cx + 30, cy + 25), (cx - 30, cy + 25)]

hit = view.pick(cx, cy)
r.record("pick.face", hit.face)
r.record("pick.vertex", hit.vertex)
r.record("pick.depth_to_point", np.linalg.norm(np.subtract(hit.point, (0.0, 0.1, 0.4))))

r.record("volume_lasso.vertices", len(scene.select(bunny, "volume_lasso", "vertex", view=view, polygon=box)))  # noqa: F821
r.record("volume_lasso.faces", len(scene.select(bunny, "volume_lasso", "face", view=view, polygon=box)))  # noqa: F821
sel.clear_selection(bunny, "vertex")
r.record("surface_lasso.vertices", len(scene.select(bunny, "surface_lasso", "vertex", view=view, polygon=box)))  # noqa: F821
sel.clear_selection(bunny, "vertex")
r.record("sphere.vertices", len(scene.select(bunny, "sphere", "vertex", view=view, point=(cx, cy), radius=0.02)))  # noqa: F821
sel.clear_selection(bunny, "face")
r.record("flood_fill.faces", len(scene.select(bunny, "flood_fill", "face", view=view, point=(cx, cy), max_angle=20)))  # noqa: F821
r.record("component.faces", len(scene.select(bunny, "component", "face", view=view, point=(cx, cy))))  # noqa: F821
sel.invert_face_selection(bunny)
r.record("invert.faces", bunny.selection.faces.sum())

holes = scene.load(str(DATA / "meshes" / "elephant-with-holes.off"))  # noqa: F821
bunny.visible = False
hview = scene.view(200, 150)  # noqa: F821
hview.view_all()
r.record("boundary.vertices", len(scene.select(holes, "boundary", "vertex", view=hview, point=(100, 75))))  # noqa: F821
sel.clear_selection(holes, "vertex")
toggled = scene.select(holes, "toggle", "face", view=hview, point=(100, 75))  # noqa: F821
r.record("toggle.faces", len(toggled))
sel.grow_face_selection(holes)
r.record("grow.faces", holes.selection.faces.sum())
sel.grow_face_selection(holes)
sel.shrink_face_selection(holes)
r.record("grow_shrink.faces", holes.selection.faces.sum())

# The log holds the explicit index lists: replaying it reproduces every mask.
again = of.Scene()  # noqa: F821
again.replay(scene.script_log())  # noqa: F821
for a, b in zip(scene.objects, again.objects):  # noqa: F821
    for kind in ("vertices", "edges", "faces"):
        r.record(f"replay.{a.name}.{kind}_equal", bool(np.array_equal(getattr(a.selection, kind), getattr(b.selection, kind))))

bunny.visible, holes.visible = True, False
scene.select(bunny, "volume_lasso", "face", view=view, polygon=box)  # noqa: F821
view.draw_mode = "smooth+selection"
r.snapshot("bunny_selection", view.snapshot())
r.save()
