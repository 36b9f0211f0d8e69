"""Skeletons drawn and selected through their type's hooks, against independent references.

The shapes are the documented ones (cpp/plugins/type_skeleton/skeleton_shape.h): joints are spheres
of radius 0.015 times the rest pose's box diagonal, octahedral bones have their square ring 0.2 of
the way along with corners 0.1 times the bone's length off the axis, lines join the joints. The
references are computed here: silhouettes from a numpy projection of those shapes with the view's
matrices, the colours the type names, and selections by brute force (nearest projection,
even-odd point in polygon, distances, descendants from the parents).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import openflipper as of
from test_python_type import in_polygon, project, segment_distance  # numpy projection, distances, even-odd rule

W = H = 400
BG = 255
BONE = np.array([0.80, 0.60, 0.20])
JOINT = np.array([0.20, 0.40, 0.80])
SELECTED = np.array([1.00, 0.10, 0.10])
ANIMATION = Path(__file__).resolve().parents[2] / "shared" / "data" / "animation"

NAMES = ["root", "spine", "left", "right", "leg", "foot"]
PARENTS = np.array([-1, 0, 1, 1, 0, 4])
OFFSETS = np.array([[0, 0, 0], [0, 0.6, 0], [0.5, 0.3, 0], [-0.45, 0.25, 0], [0.1, -0.5, 0], [0.3, -0.2, 0]], dtype=float)


def world_points(parents, offsets):
    """Rest positions: offsets summed along the parents (no rotation at rest)."""
    p = np.zeros_like(offsets)
    for j, parent in enumerate(parents):
        p[j] = offsets[j] + (p[parent] if parent >= 0 else 0)
    return p


JOINTS = world_points(PARENTS, OFFSETS)
BONES = np.array([(p, j) for j, p in enumerate(PARENTS) if p >= 0])
RADIUS = 0.015 * np.linalg.norm(JOINTS.max(axis=0) - JOINTS.min(axis=0))


@pytest.fixture
def setup(scene):
    skel = scene.add(of.Skeleton.from_joints(NAMES, PARENTS, OFFSETS))
    view = scene.view(W, H)
    view.camera.look_at((0, 0.1, 3), (0, 0.1, 0), (0, 1, 0))
    view.camera.orthographic()
    return scene, skel, view


def pixels_per_unit(view):
    return float(np.asarray(view.projection_matrix)[0, 0]) * view.width / 2


def lit_of(img):
    return np.any(img[..., :3] != BG, axis=-1)


def centers(mask):
    ys, xs = np.nonzero(mask)
    return np.stack([xs + 0.5, ys + 0.5], axis=1)


def grid():
    ys, xs = np.mgrid[0:H, 0:W]
    return np.stack([xs.ravel() + 0.5, ys.ravel() + 0.5], axis=1)


def signed_distance_convex(q, poly):
    """Signed distance of points q to a convex polygon (negative inside), by its edges' half-planes."""
    area = 0.5 * sum(poly[i - 1][0] * poly[i][1] - poly[i][0] * poly[i - 1][1] for i in range(len(poly)))
    best = np.full(len(q), -np.inf)
    for i in range(len(poly)):
        a, b = poly[i - 1], poly[i]
        e = b - a
        n = np.array([e[1], -e[0]]) * (1 if area > 0 else -1) / np.linalg.norm(e)  # outward
        best = np.maximum(best, (q - a) @ n)
    return best


def rhombus(a, b, width):
    """The outline of a bone seen side-on: apex a, tip b, ring 0.2 along with half-width `width` (pixels)."""
    d = b - a
    n = np.array([-d[1], d[0]]) / np.linalg.norm(d)
    c = a + 0.2 * d
    return np.array([a, c + width * n, b, c - width * n])


def dominant(rgb, color):
    """Whether shaded pixels keep the hue of `color`: their channels rank as its channels do."""
    order = np.argsort(color)
    px = rgb.astype(float)
    return np.all(px[:, order[2]] >= px[:, order[1]]) and np.all(px[:, order[1]] >= px[:, order[0]])


# -- the type ---------------------------------------------------------------------------------

def test_the_type_has_every_hook_and_its_own_draw_modes(setup):
    info = of._core._type_info("Skeleton")
    assert {"node", "gpu", "selector"} <= set(info["hooks"])
    assert info["draw_modes"] == ["bone_octahedra", "joint_spheres", "bone_lines"]
    assert {"bone_octahedra", "joint_spheres", "bone_lines"} <= set(of._core.draw_mode_names())
    metaphors = ["toggle", "volume_lasso", "sphere"]
    assert of.Scene.selectors()["Skeleton"] == {"joint": metaphors, "subtree": metaphors, "bone": metaphors}
    scene, skel, view = setup
    assert skel.n_bones == len(BONES) and skel.bones.tolist() == BONES.tolist()
    assert skel.selection.joints.shape == (6,) and skel.selection.bones.shape == (5,)


def test_every_type_listed_draw_mode_is_a_draw_mode_views_take(scene):
    """A type's own draw modes are registered by its listing them: views take every listed name."""
    of.plugins.ensure_loaded()
    view = scene.view(8, 8)
    listed = {m for t in of._core.type_names() for m in of._core._type_info(t)["draw_modes"]}
    assert {"bone_octahedra", "joint_spheres", "bone_lines"} <= listed
    for mode in sorted(listed):
        view.draw_mode = mode
        assert view.draw_mode == mode
    assert listed <= set(of._core.draw_mode_names())
    assert len(set(of._core.draw_mode_names())) == len(of._core.draw_mode_names())


# -- rendering --------------------------------------------------------------------------------

def shot(view, mode):
    """The view's image in a draw mode, its lit pixels and the joints' window coordinates."""
    view.draw_mode = mode
    img = view.snapshot()
    return img, lit_of(img), project(view, JOINTS)


def test_octahedral_bones_cover_their_silhouettes(setup):
    scene, skel, view = setup
    img, lit, win = shot(view, "bone_octahedra")
    q = grid()
    outer = np.full(len(q), np.inf)
    inner = np.full(len(q), np.inf)
    for a, b in BONES:
        width = 0.1 * np.linalg.norm(win[b] - win[a])  # the bones lie in the image plane
        # the ring's projection is between its inscribed square's (corner 45 degrees off) and its corners'
        outer = np.minimum(outer, signed_distance_convex(q, rhombus(win[a], win[b], width)))
        inner = np.minimum(inner, signed_distance_convex(q, rhombus(win[a], win[b], width / np.sqrt(2))))
    flat = lit.ravel()
    assert outer[flat].max() <= 1.0, "a lit pixel lies outside every bone's silhouette"
    assert flat[inner <= -1.0].all(), "a pixel well inside a bone is not drawn"
    assert flat.sum() >= (inner <= 0).sum() * 0.9
    assert dominant(img[lit][:, :3], BONE)  # lit in the bone color
    assert not lit[np.abs(q[:, 1] - 0.5 * H).reshape(H, W) > 0.45 * H].any()  # nothing far off


def test_joint_spheres_are_discs_of_the_documented_radius(scene):
    skel = scene.add(of.Skeleton.from_joints(NAMES, PARENTS, OFFSETS))
    view = scene.view(W, H)
    view.camera.look_at(JOINTS[1] + (0, 0, 0.25), JOINTS[1], (0, 1, 0))  # close to the spine joint
    view.camera.orthographic()
    view.draw_mode = "joint_spheres"
    img = view.snapshot()
    lit = lit_of(img)
    c = project(view, JOINTS[1:2])[0]
    r = RADIUS * pixels_per_unit(view)
    assert r > 30
    d = np.linalg.norm(grid() - c, axis=1).reshape(H, W)
    assert d[lit].max() <= r + 1.0
    # the tessellated silhouette (16 meridians) lies between cos(pi / 16) r and r
    assert lit[d <= np.cos(np.pi / 16) * r - 1.0].all()
    assert dominant(img[lit][:, :3], JOINT)
    # selected: red
    skel.selection.joints[1] = True
    skel.update(of.Update.SELECTION)
    img = view.snapshot()
    assert np.array_equal(lit_of(img), lit)
    assert dominant(img[lit][:, :3], SELECTED)


def test_bone_lines_follow_the_bones_in_their_colors(setup):
    scene, skel, view = setup
    img, lit, win = shot(view, "bone_lines")
    dist = np.min([segment_distance(centers(lit), win[a], win[b]) for a, b in BONES], axis=0)
    assert dist.max() <= 1.0
    for a, b in BONES:  # every bone has lit pixels along it
        for t in (0.25, 0.5, 0.75):
            x, y = np.floor(win[a] + t * (win[b] - win[a])).astype(int)
            assert lit[y - 1:y + 2, x - 1:x + 2].any()
    np.testing.assert_allclose(img[lit][:, :3], np.broadcast_to(np.round(BONE * 255), (lit.sum(), 3)), atol=1)
    # a selected bone turns red, the others keep their color
    skel.selection.bones = np.arange(len(BONES)) == 2
    img = view.snapshot()
    red = np.all(np.abs(img[..., :3].astype(int) - np.round(SELECTED * 255)) <= 1, axis=-1)
    a, b = BONES[2]
    assert red.sum() > 0.8 * np.abs(win[b] - win[a]).max()
    assert segment_distance(centers(red), win[a], win[b]).max() <= 1.0


def test_the_pose_shown_is_drawn_and_follows_set_frame(scene):
    skel = scene.load(str(ANIMATION / "01_01.bvh"))
    view = scene.view(W, H)
    view.camera.orthographic()
    view.draw_mode = "joint_spheres"
    for frame in (100, 900):
        scene.animation.set_frame(skel, frame)
        view.camera.look_at((0, 0, 1), (0, 0, 0), (0, 1, 0))
        view.camera.view_all()
        img = view.snapshot()
        lit = lit_of(img)
        joints = skel.pose(frame=frame)[:, :3, 3]
        win = project(view, joints)
        rest = np.r_[skel.rest_pose()[:, :3, 3], _end_sites(skel)]  # the radius comes from the rest box
        rp = 0.015 * np.linalg.norm(rest.max(axis=0) - rest.min(axis=0)) * pixels_per_unit(view)
        d = np.min(np.linalg.norm(centers(lit)[:, None] - win[None], axis=2), axis=1)
        assert d.max() <= rp + 1.0
        for x, y in win:
            assert lit[int(y), int(x)]


def _end_sites(skel):
    """End-site points in the rest pose: the joint's rest transform applied to its end-site offset."""
    T = skel.rest_pose()
    e = skel.end_sites
    has = ~np.isnan(e[:, 0])
    return np.einsum("jab,jb->ja", T[has], np.c_[e[has], np.ones(has.sum())])[:, :3]


def test_a_view_in_a_standard_mode_draws_the_octahedra(setup):
    scene, skel, view = setup
    view.draw_mode = "bone_octahedra"
    octahedra = view.snapshot()
    view.draw_mode = "smooth"
    np.testing.assert_array_equal(view.snapshot(), octahedra)
    with pytest.raises(ValueError, match="unknown draw mode 'bone_cubes'"):
        view.draw_mode = "bone_cubes"


# -- selection --------------------------------------------------------------------------------

def test_toggle_picks_the_joint_and_the_bone_under_the_click(setup):
    scene, skel, view = setup
    win = project(view, JOINTS)
    click = win[2] + (1.5, -1.0)  # on the left joint's sphere
    hit = view.pick(*click)
    assert hit is not None and hit.object is skel and hit.elements["joint"] == 2
    # the ray meets the sphere's front: its point is on the sphere under the click
    assert abs(np.linalg.norm(np.asarray(hit.point) - JOINTS[2]) - RADIUS) < 1e-9
    np.testing.assert_allclose(project(view, np.array([hit.point]))[0], click, atol=1e-6)
    scene.select(skel, "toggle", "joint", view=view, point=tuple(click), mode="toggle")
    assert np.flatnonzero(skel.selection.joints).tolist() == [2]
    assert "select" in scene.script_log()[-1] or "toggle_elements(" in scene.script_log()[-1]
    scene.select(skel, "toggle", "joint", view=view, point=tuple(click), mode="toggle")
    assert not skel.selection.joints.any()
    # 3 px off the middle of bone 4 (leg -> foot), perpendicular to it: that bone, brute force nearest
    a, b = win[BONES[4]]
    n = np.array([-(b - a)[1], (b - a)[0]]) / np.linalg.norm(b - a)
    m = 0.5 * (a + b) + 3 * n
    nearest = np.argmin([segment_distance(m[None], win[p], win[j])[0] for p, j in BONES])
    got = scene.select(skel, "toggle", "bone", view=view, point=tuple(m))
    assert got.tolist() == [nearest] == [4]
    assert np.flatnonzero(skel.selection.bones).tolist() == [4]
    assert view.pick(2.0, 2.0) is None
    assert scene.select(skel, "toggle", "joint", view=view, point=(2.0, 2.0)).tolist() == []


def descendants_closure(chosen):
    """The chosen joints and all their descendants, by brute force: grow by children until nothing changes."""
    want = set(chosen)
    while True:
        grown = want | {k for k, p in enumerate(PARENTS) if p in want}
        if grown == want:
            return sorted(want)
        want = grown


def test_subtree_toggle_selects_the_clicked_joint_and_its_descendants(setup):
    scene, skel, view = setup
    win = project(view, JOINTS)
    for j in range(len(NAMES)):
        skel.selection.joints = np.zeros(len(NAMES), dtype=bool)
        got = scene.select(skel, "toggle", "subtree", view=view, point=tuple(win[j]))
        assert got.tolist() == descendants_closure([j])
        assert np.flatnonzero(skel.selection.joints).tolist() == descendants_closure([j])
    # the mode applies to each joint: toggling the root's subtree flips every joint
    skel.selection.joints = np.array([True, False, True, False, False, True])
    scene.select(skel, "toggle", "subtree", view=view, point=tuple(win[0]), mode="toggle")
    assert skel.selection.joints.tolist() == [False, True, False, True, True, False]
    assert "select_elements(" not in scene.script_log()[-1] and "toggle_elements(" in scene.script_log()[-1]


def test_subtree_lasso_and_sphere_add_the_descendants_of_what_they_choose(setup):
    scene, skel, view = setup
    win = project(view, JOINTS)
    polygon = np.array([(180, 100), (220, 100), (220, 140), (180, 140)], dtype=float)  # around the spine joint only
    inside = np.flatnonzero(in_polygon(polygon, win)).tolist()
    assert inside == [1] and descendants_closure(inside) == [1, 2, 3]  # the lasso misses its descendants
    got = scene.select(skel, "volume_lasso", "subtree", view=view, polygon=polygon)
    assert got.tolist() == descendants_closure(inside)
    assert np.flatnonzero(skel.selection.joints).tolist() == descendants_closure(inside)
    scene.select(skel, "volume_lasso", "subtree", view=view, polygon=polygon, mode="deselect")
    assert not skel.selection.joints.any()
    hit = JOINTS[4] + (0, 0, RADIUS)  # the ray through the leg joint's center meets its sphere's front
    near = np.flatnonzero(np.linalg.norm(JOINTS - hit, axis=1) <= 0.3).tolist()
    assert near == [4]
    got = scene.select(skel, "sphere", "subtree", view=view, point=tuple(win[4]), radius=0.3)
    assert got.tolist() == descendants_closure(near) == [4, 5]


@pytest.mark.parametrize("primitive", ["joint", "bone"])
def test_lasso_selects_what_a_brute_force_point_in_polygon_finds(setup, primitive):
    scene, skel, view = setup
    polygon = np.array([(10, 10), (230, 30), (190, 390), (120, 150), (20, 380)], dtype=float)  # concave
    got = scene.select(skel, "volume_lasso", primitive, view=view, polygon=polygon)
    reps = JOINTS if primitive == "joint" else JOINTS[BONES].mean(axis=1)
    want = np.flatnonzero(in_polygon(polygon, project(view, reps)))
    assert 0 < len(want) < len(reps)
    assert got.tolist() == want.tolist()
    mask = skel.selection.joints if primitive == "joint" else skel.selection.bones
    assert np.flatnonzero(mask).tolist() == want.tolist()
    scene.select(skel, "volume_lasso", primitive, view=view, polygon=polygon, mode="deselect")
    assert not mask.any()


@pytest.mark.parametrize("primitive", ["joint", "bone"])
def test_sphere_selects_within_the_radius_of_the_picked_point(setup, primitive):
    scene, skel, view = setup
    win = project(view, JOINTS)
    got = scene.select(skel, "sphere", primitive, view=view, point=tuple(win[1]), radius=0.62)
    hit = JOINTS[1] + (0, 0, RADIUS)  # the ray through the joint's center meets its sphere's front
    reps = JOINTS if primitive == "joint" else JOINTS[BONES].mean(axis=1)
    want = np.flatnonzero(np.linalg.norm(reps - hit, axis=1) <= 0.62)
    assert 0 < len(want) < len(reps)
    assert got.tolist() == want.tolist()


def test_selections_are_encoded_and_replayed(setup):
    scene, skel, view = setup
    win = project(view, JOINTS)
    scene.select(skel, "toggle", "subtree", view=view, point=tuple(win[4]))
    scene.select(skel, "volume_lasso", "bone", view=view, polygon=[(0, 0), (200, 0), (200, 400), (0, 400)])
    skel.selection.joints[0] = True  # a write through the view, never announced: recorded as a write
    joints, bones = skel.selection.joints.copy(), skel.selection.bones.copy()
    assert joints.tolist() == [True, False, False, False, True, True] and bones.any()
    encoded = of._core._type_encode(skel)
    assert encoded["arrays"]["selection.joints"].tolist() == joints.tolist()
    json_lines = "\n".join(c.to_json_text() for c in scene.commands())
    for source in (scene.script_log(), json_lines):
        replayed = of.Scene()
        copy = replayed.object(replayed.replay(source)[skel.id])
        assert copy.selection.joints.tolist() == joints.tolist()
        assert copy.selection.bones.tolist() == bones.tolist()


def test_bad_selection_input_is_refused_and_changes_nothing(setup):
    scene, skel, view = setup
    with pytest.raises(ValueError, match="flood_fill"):
        scene.select(skel, "flood_fill", "subtree", view=view, point=(10, 10))
    with pytest.raises(ValueError, match="primitive"):
        scene.select(skel, "toggle", "face", view=view, point=(10, 10))
    with pytest.raises(IndexError):
        scene.plugins.selection.select_elements(skel, "bone", [5])
    with pytest.raises(ValueError, match=r"joints mask must have shape \(6,\)"):
        skel.selection.joints = np.ones(5, dtype=bool)
    assert not skel.selection.joints.any() and not skel.selection.bones.any()
