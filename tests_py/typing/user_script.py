"""A user's script, checked by mypy --strict against openflipper's stubs (tests_py/test_typing.py)."""
from __future__ import annotations

import numpy as np
import numpy.typing as npt

import openflipper as of
from openflipper.testing import assert_image_matches


def lowest_vertex(mesh: of.TriangleMesh) -> int:
    points: npt.NDArray[np.float64] = mesh.points
    return int(np.argmin(points[:, 1]))


def main() -> None:
    scene = of.Scene()
    obj = scene.load(of.sample_path())
    assert isinstance(obj, of.TriangleMesh)
    print(obj.n_vertices, obj.n_faces, obj.info()["genus"], lowest_vertex(obj))
    obj.points[:, 2] += 0.1
    obj.update(of.Update.GEOMETRY)
    view = scene.view(160, 120)
    view.renderer = "shaded"
    view.draw_mode = "flat+wireframe"
    view.camera.look_at((0.0, 0.0, 4.0), (0.0, 0.0, 0.0)).orbit(30.0).zoom(1.2)
    image = view.snapshot()
    of.write_png("typed.png", image)   # in the working directory
    hit = view.pick(80.0, 60.0)
    if hit is not None:
        print(hit.face, hit.point)
    chosen = scene.select(obj, "surface_lasso", "face", view=view, polygon=[(10, 10), (150, 10), (80, 110)])
    print(len(chosen), int(obj.selection.faces.sum()))
    scene.plugins.decimater.decimate(obj, faces=1000)
    scene.undo(obj)
    log: list[str] = scene.script_log()
    again = of.Scene()
    mapping: dict[int, int] = again.replay(log)
    print(mapping)
    viewer = scene.show(64, 48)
    viewer.tool = "lasso"
    assert_image_matches(viewer.frame(), viewer.frame())


if __name__ == "__main__":
    main()
