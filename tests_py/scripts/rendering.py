"""Rendering: every renderer, the draw modes, both post-processors, split layouts and depth."""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from _results import DATA, Results  # noqa: E402

r = Results(argv)  # noqa: F821 (`argv`, `scene` and `of` are bound by `openflipper run`)
spot = scene.load(of.sample_path())  # noqa: F821
view = scene.view(160, 120)  # noqa: F821
view.camera.look_at((2.2, 1.0, 2.6), (0.0, 0.1, 0.0))
view.camera.perspective(40)


def shot(name, renderer="shaded", draw_mode="smooth", post=()):
    view.renderer, view.draw_mode, view.post_processors = renderer, draw_mode, list(post)
    img = view.snapshot()
    covered = np.any(img[..., :3] != img[0, 0, :3], axis=2)
    r.record(f"{name}.covered_fraction", covered.mean())
    r.snapshot(name, img)
    return img


for mode in ("smooth", "flat", "wireframe", "hidden_line", "points", "smooth+wireframe"):
    shot(f"shaded_{mode.replace('+', '_')}", draw_mode=mode)
for renderer in ("classic", "normals", "depth"):
    shot(renderer, renderer=renderer)
shot("sobel", post=["sobel"])
gray = shot("grayscale", post=["grayscale"])
r.record("grayscale.max_channel_spread", np.ptp(gray[..., :3].astype(int), axis=2).max())

depth = view.snapshot_depth()
hit = depth < 1.0
r.record("depth.covered_fraction", hit.mean())
r.record("depth.min", depth[hit].min())

colored = scene.load(str(DATA / "meshes" / "bunny.off"))  # noqa: F821
spot.visible = False
colors = np.zeros((len(colored.points), 4))
colors[:, 0] = (colored.points[:, 1] - colored.points[:, 1].min()) / np.ptp(colored.points[:, 1])
colors[:, 2], colors[:, 3] = 1 - colors[:, 0], 1
colored.set_vertex_colors(colors)
colored.update(of.Update.COLOR)  # noqa: F821
view.view_all()
shot("vertex_colors", draw_mode="vertex_colors")

# Per-object color and a textured quad (uv = position, a 4x4 checker texture).
colored.visible = False
quad_mesh = scene.add(of.TriangleMesh.from_arrays(  # noqa: F821
    np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float), np.array([[0, 1, 2], [0, 2, 3]])))
quad_mesh.set_texcoords(np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float))
checker = (np.indices((4, 4)).sum(0) % 2).astype(np.uint8)
quad_mesh.set_texture(np.stack([checker * 255, 64 + checker * 128, 255 - checker * 255], -1).astype(np.uint8))
view.view_all()
shot("textured", draw_mode="textured")
quad_mesh.visible = False
spot.visible = True
spot.base_color = (0.9, 0.5, 0.1)
view.camera.look_at((2.2, 1.0, 2.6), (0.0, 0.1, 0.0))
shot("base_color")
spot.base_color = None

spot.visible = True
colored.visible = False
quad = scene.view(200, 150, layout="quad")  # noqa: F821
for vp, (renderer, mode) in zip(quad.viewports, [("shaded", "smooth"), ("shaded", "wireframe"),
                                                 ("normals", "smooth"), ("classic", "flat")]):
    vp.renderer, vp.draw_mode = renderer, mode
quad.view_all()
r.snapshot("quad_layout", quad.snapshot())
r.save()
