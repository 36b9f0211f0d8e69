"""Group transforms are inherited by their children: rendering, bounding boxes, view_all, picking, selection.

Reference: the same mesh with its points moved in numpy by the composed
matrices (outer group @ inner group @ object), placed at the top level
with no transform. Both scenes must render, box, frame, pick and select
alike.
"""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of

W, H = 160, 120


def rotation(axis, degrees):
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    a = np.radians(degrees)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K
    return m


def translation(t):
    m = np.eye(4)
    m[:3, 3] = t
    return m


def scaling(s):
    return np.diag([s, s, s, 1.0])


def box_mesh():
    """A 2 x 1 x 0.5 box (12 triangles), off-center so every transform shows."""
    P = np.array([(x, y, z) for z in (0, 0.5) for y in (0, 1) for x in (0, 2)], dtype=float) + (0.3, -0.2, 0.1)
    F = np.array([(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4), (2, 6, 3), (3, 6, 7),
                  (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)], dtype=np.int64)
    return P, F


OUTER = translation((0.4, -0.3, 0.2)) @ rotation((0, 0, 1), 25) @ scaling(0.8)
INNER = rotation((1, 1, 0), 40) @ translation((-0.5, 0.1, 0))
OWN = translation((0, 0.2, -0.1)) @ rotation((0, 1, 0), -30)


def nested(scene, outer=OUTER, inner=INNER, own=OWN):
    P, F = box_mesh()
    g1 = scene.add_group("outer")
    g1.transform = outer
    g2 = scene.add_group("inner", parent=g1)
    g2.transform = inner
    mesh = scene.add(of.TriangleMesh.from_arrays(P, F), parent=g2)
    mesh.transform = own
    return g1, g2, mesh


def baked(scene, matrix):
    P, F = box_mesh()
    Q = (matrix @ np.c_[P, np.ones(len(P))].T).T[:, :3]
    return scene.add(of.TriangleMesh.from_arrays(Q, F))


def fixed_view(scene):
    v = scene.view(W, H)
    v.camera.look_at((1.5, 1.0, 4.0), (0.3, 0.2, 0.0), (0, 1, 0))
    v.camera.set_near_far(0.5, 10.0)
    return v


def test_world_transform_composes_the_groups(scene):
    _, g2, mesh = nested(scene)
    assert np.allclose(mesh.world_transform, OUTER @ INNER @ OWN)
    assert np.allclose(g2.world_transform, OUTER @ INNER)
    scene.set_parent(g2, None)  # out of the outer group: the outer transform no longer applies
    assert np.allclose(mesh.world_transform, INNER @ OWN)
    assert np.allclose(mesh.transform, OWN)  # its own transform is untouched


def test_render_equals_the_geometry_moved_in_numpy(scene):
    nested(scene)
    img, depth = fixed_view(scene).snapshot(depth=True)
    ref_scene = of.Scene()
    baked(ref_scene, OUTER @ INNER @ OWN)
    ref, ref_depth = fixed_view(ref_scene).snapshot(depth=True)
    covered = ref_depth < 1
    assert covered.sum() > 0.05 * W * H
    assert np.array_equal(depth < 1, covered)
    assert np.abs(depth - ref_depth).max() < 1e-4
    diff = np.abs(img.astype(int) - ref.astype(int))
    assert diff.max() <= 3, diff.max()
    # Without the groups' transforms the picture differs: the test can tell.
    alone = of.Scene()
    baked(alone, OWN)
    assert (fixed_view(alone).snapshot(depth=True)[1] < 1).sum() != covered.sum()


def test_bounding_box_and_view_all_use_the_world_transform(scene):
    nested(scene)
    M = OUTER @ INNER @ OWN
    P, _ = box_mesh()
    lo, hi = P.min(0), P.max(0)
    corners = np.array([(x, y, z, 1) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    world = (M @ corners.T).T[:, :3]
    box = scene.bounding_box()
    assert np.allclose(box[0], world.min(0)) and np.allclose(box[1], world.max(0))

    # Translations and scales keep boxes boxes: the framing equals the baked mesh's.
    s1, s2 = of.Scene(), of.Scene()
    t_outer, t_inner, t_own = translation((1, 2, 0)) @ scaling(2), translation((0, -1, 3)), scaling(0.5)
    nested(s1, t_outer, t_inner, t_own)
    baked(s2, t_outer @ t_inner @ t_own)
    cams = []
    for s in (s1, s2):
        v = s.view(W, H)
        v.view_all(tight=True)
        cams.append((np.array(v.camera.eye), np.array(v.camera.center)))
    assert np.allclose(cams[0][0], cams[1][0]) and np.allclose(cams[0][1], cams[1][1])


def test_picks_are_in_world_coordinates(scene):
    _, _, mesh = nested(scene)
    v = fixed_view(scene)
    ref_scene = of.Scene()
    baked(ref_scene, OUTER @ INNER @ OWN)
    rv = fixed_view(ref_scene)
    hits = 0
    for x in range(10, W, 14):
        for y in range(8, H, 12):
            a, b = v.pick(x + 0.5, y + 0.5), rv.pick(x + 0.5, y + 0.5)
            assert (a is None) == (b is None), (x, y)
            if a is None:
                continue
            hits += 1
            assert a.object.id == mesh.id and a.face == b.face and a.vertex == b.vertex
            assert np.allclose(a.point, b.point, atol=1e-9)
    assert hits >= 10
    # The GPU id buffers agree: the world point from the depth buffer, the face of the grouped mesh.
    gx, gy = W / 2 + 0.5, H / 2 + 0.5
    a, b = v.pick_gpu(gx, gy), rv.pick(gx, gy)
    assert a is not None and b is not None and a.object.id == mesh.id and a.face == b.face
    assert np.allclose(a.point, b.point, atol=2e-3)
    assert a.vertex == b.vertex and np.allclose(a.barycentric, b.barycentric, atol=2e-2)


def test_lasso_selection_follows_the_groups(scene):
    _, _, mesh = nested(scene)
    ref_scene = of.Scene()
    ref = baked(ref_scene, OUTER @ INNER @ OWN)
    polygon = [(0, 0), (W * 0.55, 0), (W * 0.55, H), (0, H)]
    a = scene.select(mesh, "volume_lasso", "vertex", view=fixed_view(scene), polygon=polygon)
    b = ref_scene.select(ref, "volume_lasso", "vertex", view=fixed_view(ref_scene), polygon=polygon)
    assert 0 < len(b) < 8
    assert np.array_equal(a, b)
    assert np.array_equal(np.asarray(mesh.selection.vertices), np.asarray(ref.selection.vertices))


def test_a_hidden_group_hides_its_subtree(scene):
    g1, _, mesh = nested(scene)
    v = fixed_view(scene)
    assert (v.snapshot(depth=True)[1] < 1).any() and v.pick(W / 2, H / 2) is not None
    g1.visible = False
    assert mesh.visible
    assert not (v.snapshot(depth=True)[1] < 1).any()
    assert scene.bounding_box() is None
    assert v.pick(W / 2, H / 2) is None


def test_group_transforms_replay(scene):
    _, _, mesh = nested(scene)
    copy = of.Scene()
    copy.replay(scene.script_log())
    twin = copy.find(mesh.name)
    assert np.allclose(twin.world_transform, OUTER @ INNER @ OWN)
    with pytest.raises(AttributeError):
        mesh.world_transform = np.eye(4)  # read-only: set the transforms of the object and its groups
