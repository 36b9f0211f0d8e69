"""Order-independent transparency: per-object opacity, dual depth peeling
against exact compositing computed in numpy, order independence, weighted
blended OIT within its documented bound.

The reference: every quad is rendered alone and opaque (its lit color and
window depth per pixel), the opaque objects together; per pixel the
translucent fragments in front of the opaque depth are sorted by depth and
composited front to back over the opaque color in float64.
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

W, H = 160, 120


def quad(center, size, yaw_deg=0.0):
    """A square of side `size` facing +z, turned by yaw about y, at center."""
    c, s = np.cos(np.radians(yaw_deg)), np.sin(np.radians(yaw_deg))
    h = size / 2
    local = np.array([(-h, -h, 0), (h, -h, 0), (h, h, 0), (-h, h, 0)], dtype=np.float64)
    R = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    V = local @ R.T + np.asarray(center, dtype=np.float64)
    return of.TriangleMesh.from_arrays(V, np.array([(0, 1, 2), (0, 2, 3)], dtype=np.int64))


# (center, size, yaw, rgb, opacity): two quads that cross (their order flips across the image), two
# parallel ones, one opaque quad and one translucent quad behind it (hidden where the opaque one covers).
QUADS = [
    ((0, 0, 0), 1.6, 30, (0.9, 0.1, 0.1), 0.5),
    ((0, 0.1, 0), 1.5, -30, (0.1, 0.8, 0.1), 0.6),
    ((0.2, -0.1, -0.5), 2.0, 0, (0.1, 0.2, 0.9), 0.4),
    ((-0.1, 0.2, 0.7), 0.8, 10, (0.9, 0.8, 0.1), 0.35),
    ((0.5, 0.3, -1.2), 1.4, 0, (0.6, 0.6, 0.6), 1.0),
    ((0.6, 0.2, -1.6), 1.8, 0, (0.8, 0.2, 0.8), 0.5),
]


def build(scene, order):
    objs = {}
    for i in order:
        center, size, yaw, rgb, opacity = QUADS[i]
        o = scene.add(quad(center, size, yaw))
        o.base_color = rgb
        o.opacity = opacity
        objs[i] = o
    return [objs[i] for i in range(len(QUADS))]


def make_view(scene, renderer):
    v = scene.view(W, H)
    v.camera.look_at((0.3, 0.2, 4.0), (0, 0, -0.3), (0, 1, 0))
    v.camera.set_near_far(1.0, 8.0)
    v.renderer = renderer
    v.draw_mode = "smooth"
    return v


@pytest.fixture(scope="module")
def reference():
    """Per quad: lit color (H, W, 3) in 0..1 and depth (H, W) (1 where it does not cover); the opaque image."""
    scene = of.Scene()
    objs = build(scene, range(len(QUADS)))
    v = make_view(scene, "shaded")
    colors, depths = [], []
    for i, o in enumerate(objs):
        for j, other in enumerate(objs):
            other.visible = i == j
        keep = o.opacity
        o.opacity = 1.0
        img, depth = v.snapshot(depth=True)
        o.opacity = keep
        colors.append(img[..., :3].astype(np.float64) / 255)
        depths.append(depth.astype(np.float64))
    for o, q in zip(objs, QUADS):
        o.visible = q[4] == 1.0
    opaque_img, opaque_depth = v.snapshot(depth=True)
    return {"colors": np.array(colors), "depths": np.array(depths), "opaque": opaque_img[..., :3].astype(np.float64) / 255,
            "opaque_depth": opaque_depth.astype(np.float64)}


def exact_composite(ref):
    """Front-to-back compositing of the sorted translucent fragments over the opaque image; also the
    layer count, the coverage 1 - prod(1 - a), the color spread of the layers and pixels with depth ties."""
    alphas = np.array([q[4] for q in QUADS])
    translucent = alphas < 1
    d = np.where(ref["depths"] < ref["opaque_depth"][None], ref["depths"], 2.0)[translucent]  # 2: no fragment
    c, a = ref["colors"][translucent], alphas[translucent]
    order = np.argsort(d, axis=0)
    d_sorted = np.take_along_axis(d, order, axis=0)
    color = np.zeros((H, W, 3))
    transmit = np.ones((H, W))
    lo, hi = np.full((H, W, 3), np.inf), np.full((H, W, 3), -np.inf)
    for k in range(len(a)):
        idx = order[k]
        present = d_sorted[k] < 2
        ck = np.take_along_axis(c, idx[None, ..., None].repeat(3, -1), axis=0)[0]
        ak = np.where(present, a[idx], 0.0)
        color += (transmit * ak)[..., None] * ck
        transmit *= 1 - ak
        lo = np.where(present[..., None], np.minimum(lo, ck), lo)
        hi = np.where(present[..., None], np.maximum(hi, ck), hi)
    color += transmit[..., None] * ref["opaque"]
    layers = (d_sorted < 2).sum(axis=0)
    gaps = np.diff(d_sorted, axis=0)
    ties = np.any((d_sorted[1:] < 2) & (gaps < 1e-4), axis=0)
    spread = np.where(np.isfinite(hi), hi - lo, 0.0)
    return color * 255, layers, (1 - transmit), spread * 255, ties


def test_opacity_is_a_recorded_property(scene):
    o = scene.add(quad((0, 0, 0), 1.0))
    assert o.opacity == 1.0
    o.opacity = 0.25
    assert o.opacity == 0.25
    with pytest.raises(ValueError, match="opacity must lie in 0..1"):
        o.opacity = 1.5
    assert o.opacity == 0.25
    assert "opacity" in of._core.object_property_names()
    copy = of.Scene()
    copy.replay(scene.script_log())
    assert copy.object(copy.ids()[0]).opacity == 0.25


def test_dual_depth_peeling_equals_exact_compositing(reference):
    scene = of.Scene()
    build(scene, range(len(QUADS)))
    v = make_view(scene, "dual_depth_peeling")
    img = v.snapshot()[..., :3].astype(np.float64)
    exact, layers, _, _, ties = exact_composite(reference)
    assert layers.max() >= 4, "the scene must need more than one peel pass"
    err = np.abs(img - exact).max(axis=-1)
    assert (~ties).sum() > 0.9 * W * H
    assert err[~ties].max() <= 2, f"{(err[~ties] > 2).sum()} pixels differ by more than 2 levels (max {err[~ties].max():.1f})"
    # Each peel pass takes two layers; the occlusion query stops after the first pass without a back layer.
    assert v.stats()["passes"] == layers.max() // 2 + 1


def test_dual_depth_peeling_does_not_depend_on_submission_order(reference):
    images = []
    for order in ([0, 1, 2, 3, 4, 5], [5, 3, 0, 4, 2, 1], [2, 5, 1, 3, 0, 4]):
        scene = of.Scene()
        build(scene, order)
        images.append(make_view(scene, "dual_depth_peeling").snapshot())
    np.testing.assert_array_equal(images[0], images[1])
    np.testing.assert_array_equal(images[0], images[2])


def test_peel_pass_limit_keeps_the_first_and_last_layers(reference):
    scene = of.Scene()
    build(scene, range(len(QUADS)))
    v = make_view(scene, "dual_depth_peeling")
    v.renderer_options = {"passes": 1}
    img = v.snapshot()[..., :3].astype(np.float64)
    assert v.stats()["passes"] == 1
    exact, layers, _, _, ties = exact_composite(reference)
    err = np.abs(img - exact).max(axis=-1)
    assert err[(layers <= 2) & ~ties].max() <= 2      # one pass peels two layers: exact there
    assert np.median(err[(layers >= 3) & ~ties]) > 5  # the middle layers are missing


def test_renderer_options_are_checked(scene):
    v = make_view(scene, "dual_depth_peeling")
    with pytest.raises(ValueError, match="passes"):
        v.renderer_options = {"bogus": 1}
    v.renderer_options = {"passes": 2, "occlusion_query": 0}
    assert v.renderer_options == {"passes": 2.0, "occlusion_query": 0.0}


def test_translucent_objects_leave_the_opaque_depth(reference):
    scene = of.Scene()
    build(scene, range(len(QUADS)))
    for renderer in ("dual_depth_peeling", "weighted_oit"):
        _, depth = make_view(scene, renderer).snapshot(depth=True)
        np.testing.assert_allclose(depth, reference["opaque_depth"], atol=1e-6)


def test_weighted_oit_within_its_bound(reference):
    scene = of.Scene()
    build(scene, range(len(QUADS)))
    v = make_view(scene, "weighted_oit")
    img = v.snapshot()[..., :3].astype(np.float64)
    exact, layers, coverage, spread, ties = exact_composite(reference)
    bound = coverage[..., None] * spread + 2
    excess = np.abs(img - exact) - bound
    assert excess[~ties].max() <= 0, f"{(excess[~ties] > 0).sum()} channel values outside the bound"
    err = np.abs(img - exact).max(axis=-1)
    assert err[(layers == 1) & ~ties].max() <= 2  # one layer: exact
    assert v.stats()["passes"] == 1
    # the sums do not depend on the order either (up to float rounding)
    scene2 = of.Scene()
    build(scene2, [5, 3, 0, 4, 2, 1])
    img2 = make_view(scene2, "weighted_oit").snapshot()[..., :3].astype(np.float64)
    assert np.abs(img2 - img).max() <= 1


def test_opaque_scene_draws_as_shaded(scene):
    scene.add(quad((0, 0, 0), 1.5, 20)).base_color = (0.2, 0.5, 0.9)
    images = [make_view(scene, r).snapshot() for r in ("shaded", "dual_depth_peeling", "weighted_oit")]
    np.testing.assert_array_equal(images[0], images[1])
    np.testing.assert_array_equal(images[0], images[2])
