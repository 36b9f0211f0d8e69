"""Tiled snapshots and the display wall.

References: a tiled snapshot against the direct render of the same view
where both fit (a small tile size forced, so many tiles meet inside the
object); an image wider than the context's limit against the same image
put together from other tiles; the wall's screens against numpy slices of
the frame at the bezel-compensated offsets.
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

W, H = 150, 110


def differing(a: np.ndarray, b: np.ndarray, levels: int = 2) -> int:
    return int((np.abs(a.astype(int) - b.astype(int)).max(axis=-1) > levels).sum())


@pytest.fixture
def bunny_scene(scene, data_dir):
    scene.load(data_dir / "meshes" / "bunny.off")
    return scene


@pytest.mark.parametrize("layout, draw_mode", [("single", "smooth"), ("horizontal", "flat+wireframe")])
def test_tiled_snapshot_equals_the_direct_render(bunny_scene, layout, draw_mode):
    v = bunny_scene.view(W, H, layout=layout)
    v.draw_mode = draw_mode
    v.view_all()
    v.viewports[-1].camera.orbit(40, 20)
    direct, direct_depth = v.snapshot(depth=True)
    tiled, tiled_depth = v.snapshot(W, H, tile_size=37, depth=True)
    assert tiled.shape == direct.shape and tiled_depth.shape == direct_depth.shape
    covered = direct_depth < 1
    assert covered.sum() > 0.1 * W * H
    # Rasterization through the sub-frusta may move an edge's coverage by a rounding step: a few pixels at most.
    assert differing(tiled, direct) <= 0.002 * W * H, f"{differing(tiled, direct)} pixels differ"
    same = (tiled_depth < 1) == covered
    assert (~same).sum() <= 0.002 * W * H
    both = covered & (tiled_depth < 1)
    assert np.abs(tiled_depth[both] - direct_depth[both]).max() < 3e-5  # the cut projection rounds differently
    assert (v.width, v.height) == (W, H)
    np.testing.assert_array_equal(v.snapshot(), direct)  # the view renders at its own size again


def test_a_snapshot_larger_than_the_context_limit_is_tiled(bunny_scene):
    v = bunny_scene.view(64, 16)
    v.view_all()
    limit = v.max_image_size
    width, height = limit + 5, 6  # wider than any one render, cheap: six rows
    with pytest.raises(ValueError, match="exceeds (the context's limit|the largest side a view takes)"):
        v.resize(width, height)
        v.snapshot()
    v.resize(64, 16)
    img = v.snapshot(width, height)
    assert img.shape == (height, width, 4)
    again = v.snapshot(width, height, tile_size=4096)  # other seams
    assert differing(img, again) <= 0.002 * width * height
    assert (np.abs(img[..., :3].astype(int) - 255).max(axis=-1) > 0).sum() > 0, "the bunny shows"


def test_tiled_snapshot_refuses_bad_sizes(bunny_scene):
    v = bunny_scene.view(40, 30)
    with pytest.raises(ValueError, match="positive"):
        v.snapshot(0, 10)
    with pytest.raises(ValueError, match="tile_size"):
        v.snapshot(40, 30, tile_size=0)


def expected_tiles(width, height, columns, rows, bezel):
    sw = (width - (columns - 1) * bezel[0]) // columns
    sh = (height - (rows - 1) * bezel[1]) // rows
    return {(r, c): (c * (sw + bezel[0]), r * (sh + bezel[1]), sw, sh) for r in range(rows) for c in range(columns)}


def test_display_wall_splits_with_bezel_compensation():
    img = np.random.default_rng(1).integers(0, 256, size=(101, 203, 4), dtype=np.uint8)
    wall = of.DisplayWall(3, 2, bezel=(7, 5))
    parts = wall.split(img)
    ref = expected_tiles(203, 101, 3, 2, (7, 5))
    assert set(parts) == set(ref)
    for key, (x, y, w, h) in ref.items():
        np.testing.assert_array_equal(parts[key], img[y:y + h, x:x + w])
    # The bezels' pixels are on no screen: each screen's left edge is 7 columns after its left neighbour's right edge.
    assert ref[(0, 1)][0] - (ref[(0, 0)][0] + ref[(0, 0)][2]) == 7 and ref[(1, 0)][1] - ref[(0, 0)][3] == 5
    with pytest.raises(ValueError, match="no pixels per screen"):
        of.DisplayWall(4, 1, bezel=(70, 0)).split(img)
    with pytest.raises(ValueError, match="columns must be a positive integer"):
        of.DisplayWall(0, 2)


def test_display_wall_as_a_post_processor_hands_over_and_writes_tiles(bunny_scene, tmp_path):
    received = {}
    wall = of.DisplayWall(2, 2, bezel=(6, 4), on_tile=lambda r, c, image: received.__setitem__((r, c), image),
                          directory=tmp_path / "wall")
    name = wall.register("test_wall")
    try:
        v = bunny_scene.view(W, H)
        v.view_all()
        plain = v.snapshot()
        v.post_processors = [name]
        img = v.snapshot()
    finally:
        wall.unregister()
    np.testing.assert_array_equal(img, plain)  # an output device: the frame stays as it was
    ref = expected_tiles(W, H, 2, 2, (6, 4))
    assert set(received) == set(ref)
    for key, (x, y, w, h) in ref.items():
        np.testing.assert_array_equal(received[key], img[y:y + h, x:x + w])
        np.testing.assert_array_equal(of.read_png(str(tmp_path / "wall" / f"tile_r{key[0]}_c{key[1]}.png")), img[y:y + h, x:x + w])
    assert name not in of._core.post_processor_names()


@pytest.mark.parametrize("size", [(160, 120), (90, 160)], ids=["landscape", "portrait"])
@pytest.mark.parametrize("orthographic", [False, True], ids=["perspective", "orthographic"])
def test_tight_view_all_fits_the_projected_bounding_box_to_the_frame(bunny_scene, size, orthographic):
    w, h = size
    v = bunny_scene.view(w, h)
    if orthographic:
        v.camera.orthographic()
    v.camera.orbit(30, 25)
    (lo, hi) = bunny_scene.bounding_box()
    corners = np.array([[(hi if k & b else lo)[i] for i, b in enumerate((1, 2, 4))] for k in range(8)])

    def extent():
        px = np.array([v.camera.project(c)[:2] for c in corners])
        return px.min(axis=0), px.max(axis=0)

    v.view_all()
    loose_lo, loose_hi = extent()
    v.view_all(tight=True)
    box_lo, box_hi = extent()
    assert np.all(box_lo >= -0.5) and np.all(box_hi <= np.array([w, h]) + 0.5), "the box stays inside the frame"
    fill = ((box_hi - box_lo) / np.array([w, h])).max()  # the tighter side
    assert fill > 0.95, f"the projected box fills {fill:.1%} of the frame"
    assert fill > ((loose_hi - loose_lo) / np.array([w, h])).max() + 0.1  # tighter than the bounding sphere's framing
    assert (v.snapshot_depth() < 1).any()
