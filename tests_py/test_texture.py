"""Textured draw mode, texture node and per-object appearance (base color), checked on pixels."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

RED, GREEN, BLUE, WHITE = (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)


def _plane(scene):
    """A unit square in the z = 0 plane facing +z, uv = (x, y) + 0.5."""
    V = np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]], float)
    m = scene.add(of.TriangleMesh.from_arrays(V, np.array([[0, 1, 2], [0, 2, 3]])))
    m.set_texcoords(V[:, :2] + 0.5)
    return m


def _front_view(scene, size=64):
    view = scene.view(size, size)
    view.camera.look_at((0, 0, 2), (0, 0, 0), (0, 1, 0))
    view.camera.orthographic()
    view.camera.set_near_far(0.1, 10)
    return view


def _checker():
    """2x2 texels, row 0 at the top: red | green over blue | white."""
    return np.array([[RED, GREEN], [BLUE, WHITE]], np.uint8)


def _quadrant_colors(img, view):
    """Mean color of the centre of each quadrant of the plane's footprint, keyed by position."""
    def at(x, y):
        px, py, _ = view.camera.project((x, y, 0))
        return img[int(py), int(px), :3].astype(float)
    return {"top_left": at(-0.25, 0.25), "top_right": at(0.25, 0.25), "bottom_left": at(-0.25, -0.25),
            "bottom_right": at(0.25, -0.25)}


def _dominant(c) -> str:
    if min(c) > 0.6 * max(c):
        return "white"
    return ["red", "green", "blue"][int(np.argmax(c))]


def test_textured_mode_maps_uv_to_texels():
    scene = of.Scene()
    plane = _plane(scene)
    plane.set_texture(_checker())
    view = _front_view(scene)
    view.draw_mode = "textured"
    q = _quadrant_colors(view.snapshot(), view)
    # uv (0, 0) is the image's bottom-left texel: the image appears upright on the plane.
    assert {k: _dominant(v) for k, v in q.items()} == {"top_left": "red", "top_right": "green", "bottom_left": "blue",
                                                        "bottom_right": "white"}
    # Lit by the head light: the white texel comes out brighter than the gray base material would.
    view.draw_mode = "smooth"
    untextured = _quadrant_colors(view.snapshot(), view)
    assert all(_dominant(c) == "white" for c in untextured.values())
    assert q["bottom_right"].mean() > untextured["bottom_right"].mean()


def test_textured_mode_needs_texcoords_and_texture():
    scene = of.Scene()
    plane = _plane(scene)
    view = _front_view(scene)
    view.draw_mode = "textured"
    plain = view.snapshot()
    view.draw_mode = "smooth"
    assert np.array_equal(plain, view.snapshot()), "without a texture, textured draws the plain surface"
    plane.set_texture(_checker())
    view.draw_mode = "textured"
    assert not np.array_equal(plain, view.snapshot())
    plane.clear_texture()
    assert plane.texture is None
    assert np.array_equal(plain, view.snapshot())


def test_texture_round_trip_and_bad_images():
    scene = of.Scene()
    plane = _plane(scene)
    rgb = _checker()
    plane.set_texture(rgb)
    tex = plane.texture
    assert tex.shape == (2, 2, 4) and np.array_equal(tex[..., :3], rgb) and np.all(tex[..., 3] == 255)
    with pytest.raises(ValueError, match=r"\(H, W, 3\) or \(H, W, 4\) uint8"):
        plane.set_texture(np.zeros((4, 4), np.uint8))
    with pytest.raises(ValueError, match="texcoords must have shape"):
        plane.set_texcoords(np.zeros((3, 2)))
    assert np.shares_memory(plane.texcoords, plane.texcoords) and plane.texcoords.shape == (4, 2)


def test_base_color_tints_the_object_and_is_logged():
    scene = of.Scene()
    plane = _plane(scene)
    view = _front_view(scene)
    before = _quadrant_colors(view.snapshot(), view)["top_left"]
    plane.base_color = (1.0, 0.2, 0.2)
    assert plane.base_color == pytest.approx((1.0, 0.2, 0.2, 1.0))
    after = _quadrant_colors(view.snapshot(), view)["top_left"]
    assert after[0] > before[0] and after[1] < before[1] and after[2] < before[2]
    assert any(".base_color = (1.0, 0.2" in line for line in scene.script_log())
    with pytest.raises(ValueError, match="0..1"):
        plane.base_color = (2.0, 0.0, 0.0)
    plane.base_color = None
    assert plane.base_color is None
    assert np.allclose(_quadrant_colors(view.snapshot(), view)["top_left"], before)


def test_obj_texture_coordinates_load_and_render(tmp_path):
    obj = tmp_path / "quad.obj"
    obj.write_text("v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\n"
                   "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n")
    scene = of.Scene()
    plane = scene.load(str(obj))
    assert np.allclose(plane.texcoords, [[0, 0], [1, 0], [1, 1], [0, 1]])
    plane.set_texture(_checker())
    view = _front_view(scene)
    view.draw_mode = "textured"
    assert _dominant(_quadrant_colors(view.snapshot(), view)["top_left"]) == "red"


def test_texture_seam_gives_each_face_its_own_texels():
    """Two triangles share an edge but map to different texels (a seam: per-corner texcoords). Each must show its
    own texel; one texcoord per shared vertex would blend the two across the second triangle."""
    scene = of.Scene()
    V = np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]], float)
    plane = scene.add(of.TriangleMesh.from_arrays(V, np.array([[0, 1, 2], [0, 2, 3]])))
    red, blue = (0.25, 0.75), (0.25, 0.25)  # texel centres of _checker()
    plane.set_corner_texcoords(np.array([red] * 3 + [blue] * 3, np.float32))
    plane.set_texture(_checker())
    view = _front_view(scene)
    view.draw_mode = "textured"
    img = view.snapshot()

    def at(x, y):
        px, py, _ = view.camera.project((x, y, 0))
        return _dominant(img[int(py), int(px), :3].astype(float))
    # centroids of the two triangles, and points near the shared diagonal on either side
    assert at(1 / 6, -1 / 6) == "red" and at(0.1, 0.0) == "red"
    assert at(-1 / 6, 1 / 6) == "blue" and at(-0.1, 0.0) == "blue"
    # A geometry update keeps the seam (the per-corner texcoords are re-read with the positions).
    plane.points[:, 0] *= 0.9
    plane.update(of.Update.GEOMETRY)
    img = view.snapshot()
    assert at(1 / 6 * 0.9, -1 / 6) == "red" and at(-1 / 6 * 0.9, 1 / 6) == "blue"
