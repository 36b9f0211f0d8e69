"""Property test over every registered function (issue 18): each is called on small objects of every type it
may take (triangle and polygon meshes, point clouds, tetrahedral and hexahedral meshes, skeletons, B-spline curves
and surfaces, the primitive objects and the Python-defined Polyline) with random valid and invalid arguments; a second
object argument (meshcompare.*, skeleton.attach/detach/retarget) is drawn from the scene. A failed call leaves
every object and the log as they were; a successful call that added undo steps is undone bit for bit; the recorded
log replays to the live scene. Arguments come from each function's own spec (types, ranges, choices), so a new
function is covered when it is registered, and test_every_registered_function_is_covered fails, naming it, where
it is not."""
from __future__ import annotations

import math
import zlib

import numpy as np
import pytest

import openflipper as of
from integrity_meshes import arrays_of, assert_replay_matches, grid_mesh

ERRORS = (ValueError, TypeError, IndexError, KeyError, RuntimeError)  # of.* errors derive from these
# Taken before any test runs, so plug-ins that other tests register for a while are not part of it.
REGISTERED = sorted(of.plugins.functions(), key=lambda f: (f["plugin"], f["name"]))


def object_params(spec: dict) -> list[dict]:
    return [p for p in spec["params"] if p["type"] == "object"]


def object_functions() -> list[dict]:
    """Every function with an object parameter; the first is the subject, met with every type it may take."""
    return [f for f in REGISTERED if object_params(f)]


def valid_value(p: dict, mesh, rng: np.random.Generator):
    kind = p["type"]
    if kind == "object":
        return mesh
    if p["choices"]:
        return p["choices"][int(rng.integers(len(p["choices"])))]
    if not p["required"] and rng.random() < 0.5:
        return p["default"]
    if kind == "bool":
        return bool(rng.integers(2))
    if kind in ("int", "float"):
        lo = p["min"] if p["min"] is not None else 0
        hi = p["max"] if p["max"] is not None else lo + 10
        hi = min(hi, lo + 10)  # small meshes: small counts
        x = rng.uniform(lo, hi)
        return int(round(x)) if kind == "int" else float(x)
    if kind in ("list[int]", "array"):
        return sorted(set(rng.integers(0, 9, size=3).tolist()))
    if kind == "list[float]":
        return rng.random(3).tolist()
    if kind == "str":
        return p["default"] if p["default"] is not None else "x"
    return p["default"]


def invalid_value(p: dict, rng: np.random.Generator):
    kind = p["type"]
    candidates = ["not a value of this kind", 2**63, math.nan, object()]
    if kind in ("int", "float") and p["max"] is not None:
        candidates.append(p["max"] + 1e6)
    if kind in ("int", "float") and p["min"] is not None:
        candidates.append(p["min"] - 1e6)
    if kind in ("list[int]", "array"):
        candidates += [[10**9], np.ones(3, bool)]
    if p["choices"]:
        candidates.append("no such choice")
    return candidates[int(rng.integers(len(candidates)))]


def a_mesh(scene, rng):
    m = scene.add(grid_mesh(6, bump=0.2))
    scene.plugins.selection.select_vertices(m, sorted(set(rng.integers(0, 36, size=8).tolist())))
    scene.plugins.selection.select_faces(m, sorted(set(rng.integers(0, 50, size=6).tolist())))
    return m


def a_point_cloud(scene, rng):
    pc = scene.add(of.PointCloud.from_arrays(rng.random((36, 3)), normals=rng.random((36, 3)), colors=rng.random((36, 4))))
    scene.plugins.selection.select_vertices(pc, sorted(set(rng.integers(0, 36, size=8).tolist())))
    return pc


def a_tet_mesh(scene, rng):
    """The unit cube split into 5 tets, its corners jittered (each tet stays positive)."""
    cube = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], float) + 0.05 * rng.random((8, 3))
    tets = np.array([[0, 1, 2, 4], [1, 3, 2, 7], [1, 2, 4, 7], [1, 5, 4, 7], [2, 4, 7, 6]])
    p = cube[tets]
    flip = np.linalg.det(np.stack([p[:, 1] - p[:, 0], p[:, 2] - p[:, 0], p[:, 3] - p[:, 0]], axis=1)) < 0
    tets[flip] = tets[flip][:, [0, 1, 3, 2]]
    vm = scene.add(of.TetrahedralMesh.from_arrays(cube, tets))
    scene.plugins.selection.select_elements(vm, "cell", sorted(set(rng.integers(0, 5, size=2).tolist())))
    return vm


def a_hex_mesh(scene, rng):
    """Two hexes side by side."""
    g = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1, 2)], float) + 0.05 * rng.random((12, 3))
    cells = np.array([[0, 1, 4, 3, 6, 7, 10, 9], [1, 2, 5, 4, 7, 8, 11, 10]])
    vm = scene.add(of.HexahedralMesh.from_arrays(g, cells))
    scene.plugins.selection.select_vertices(vm, sorted(set(rng.integers(0, 12, size=3).tolist())))
    return vm


def a_skeleton(scene, rng):
    n = 4
    offsets = np.zeros((n, 3))
    offsets[1:] = rng.random((n - 1, 3)) + (0, 1, 0)
    ends = np.full((n, 3), np.nan)
    ends[-1] = (0, 1, 0)
    sk = scene.add(of.Skeleton.from_joints([f"j{i}" for i in range(n)], np.arange(n) - 1, offsets, end_sites=ends))
    scene.plugins.skeleton.add_animation(sk, "wave", rng.random((5, 3 + 3 * n)) * 10, frame_time=0.1)
    return sk


def a_curve(scene, rng):
    c = scene.add(of.BSplineCurve(degree=3, control_points=rng.random((6, 3)), weights=0.5 + rng.random(6)))
    scene.plugins.selection.select_elements(c, "control_point", [1, 4])
    return c


def a_surface(scene, rng):
    return scene.add(of.BSplineSurface(degree=(2, 3), control_points=rng.random((4, 5, 3))))


def a_polyline(scene, rng):
    """The Polyline type of plugins_py/polyline.py (registered in Python): an open chain of 7 points."""
    n = 7
    segments = np.stack([np.arange(n - 1), np.arange(1, n)], axis=1).astype(np.int32)
    line = scene.add(of.object_type("Polyline")(points=rng.random((n, 3)), segments=segments))
    scene.plugins.selection.select_vertices(line, sorted(set(rng.integers(0, n, size=2).tolist())))
    return line


def a_poly_mesh(scene, rng):
    """A 4 x 4 grid of quads, its points curved by a random bump."""
    x, y = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 1, 5))
    pts = np.c_[x.ravel(), y.ravel(), 0.2 * rng.random() * np.sin(3 * x.ravel())]
    i = np.arange(25).reshape(5, 5)
    quads = np.c_[i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, 1:].ravel(), i[1:, :-1].ravel()]
    pm = scene.add(of.PolyMesh.from_arrays(pts, quads))
    scene.plugins.selection.select_vertices(pm, sorted(set(rng.integers(0, 25, size=5).tolist())))
    return pm


MAKERS = {
    "TriangleMesh": a_mesh,
    "PolyMesh": a_poly_mesh,
    "PointCloud": a_point_cloud,
    "TetrahedralMesh": a_tet_mesh,
    "HexahedralMesh": a_hex_mesh,
    "Skeleton": a_skeleton,
    "BSplineCurve": a_curve,
    "BSplineSurface": a_surface,
    "Plane": lambda scene, rng: scene.add(of.Plane(point=tuple(rng.random(3)), normal=(0, 0, 1), width=2.0)),
    "Sphere": lambda scene, rng: scene.add(of.Sphere(center=tuple(rng.random(3)), radius=0.5)),
    "Light": lambda scene, rng: scene.add(of.Light(kind="spot", direction=(0, -1, -1))),
    "Camera": lambda scene, rng: scene.add(of.Camera(position=(0, 0, 5), fovy=50)),
    "Coordsys": lambda scene, rng: scene.add(of.Coordsys(size=0.5)),
    "Polyline": a_polyline,
}


def other_object(p: dict, scene: of.Scene, subject, rng: np.random.Generator):
    """A further object argument, drawn from the scene: for a typed parameter an object of that type (a new one
    half the time); for any type a new object of the subject's type, one of a random type, or any object there."""
    wanted = p["object_type"]
    if wanted:
        pool = [o for o in scene.objects if o.type_name == wanted and o is not subject]
        if not pool or rng.random() < 0.5:
            return MAKERS[wanted](scene, rng)
        return pool[int(rng.integers(len(pool)))]
    pick = int(rng.integers(3))
    if pick == 0:
        return MAKERS[subject.type_name](scene, rng)
    if pick == 1:
        return MAKERS[list(MAKERS)[int(rng.integers(len(MAKERS)))]](scene, rng)
    return scene.objects[int(rng.integers(len(scene.objects)))]


def wrong_object(p: dict, scene: of.Scene, rng: np.random.Generator):
    """An invalid object argument: for a typed parameter an object of another type, else a value that is no object."""
    others = [t for t in MAKERS if t != p["object_type"]]
    if p["object_type"] and rng.random() < 0.5:
        return MAKERS[others[int(rng.integers(len(others)))]](scene, rng)
    return invalid_value(p, rng)


def cases() -> list:
    """(function, type) pairs: a function for any type meets every type; one for a TriangleMesh also the point
    cloud (which it must refuse cleanly); one for another type that type."""
    out = []
    for f in object_functions():
        wanted = object_params(f)[0]["object_type"]
        if wanted and wanted not in MAKERS:
            continue  # no maker for its type: test_every_registered_function_is_covered names it
        types = list(MAKERS) if not wanted else ["TriangleMesh", "PointCloud"] if wanted == "TriangleMesh" else [wanted]
        out += [pytest.param(f, t, id=f"{f['plugin']}.{f['name']}-{t}") for t in types]
    return out


def shaped_arguments(spec: dict, scene: of.Scene, args: dict, rng: np.random.Generator) -> None:
    """Valid arguments the spec cannot describe (array shapes tied to the objects), and the state a function
    needs: skin weights for skeleton.attach; for skeleton.detach, a mesh bound to the skeleton first (recorded
    before the call, so it is part of the replayed log, not of the call's change)."""
    key = (spec["plugin"], spec["name"])
    mesh, skeleton = args.get("mesh"), args.get("skeleton")
    if key not in {("skeleton", "attach"), ("skeleton", "detach")} or not isinstance(skeleton, of.Skeleton) \
            or not isinstance(mesh, (of.TriangleMesh, of.PolyMesh)):
        return
    n, joints = len(mesh.points), skeleton.n_joints
    if key == ("skeleton", "detach"):
        if rng.random() < 0.75:
            scene.plugins.skeleton.attach(mesh, skeleton)
        return
    for name in ("weights", "joints"):
        args.pop(name, None)
    pick = int(rng.integers(3))  # computed by the plug-in, dense (n, joints), or k = 2 joints per vertex
    if pick == 1:
        w = rng.random((n, joints))
        args["weights"] = w / w.sum(axis=1, keepdims=True)
    elif pick == 2:
        w = rng.random((n, 2))
        args["weights"], args["joints"] = w / w.sum(axis=1, keepdims=True), rng.integers(0, joints, size=(n, 2))


def state_of(scene: of.Scene) -> dict:
    """Every object's arrays and undo count, by id."""
    return {o.id: (arrays_of(o), scene.undo_count(o)) for o in scene.objects}


@pytest.mark.parametrize("spec,type_name", cases())
def test_every_function_fails_cleanly_undoes_bit_for_bit_and_replays(spec, type_name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # whatever a function writes with a relative name lands here
    make = MAKERS[type_name]
    rng = np.random.default_rng(zlib.crc32(f"{spec['plugin']}.{spec['name']}".encode()))  # the same each run
    s = of.Scene()
    fn = s.plugins[spec["plugin"]][spec["name"]]
    subject, *others = object_params(spec)
    for trial in range(6):
        m = make(s, rng)
        args = {p["name"]: valid_value(p, m, rng) for p in spec["params"]}
        args.update({p["name"]: other_object(p, s, m, rng) for p in others})
        args = {k: v for k, v in args.items() if v is not None}
        shaped_arguments(spec, s, args, rng)
        if trial % 2:  # one argument other than the subject made invalid
            p = [p for p in spec["params"] if p is not subject]
            if p:
                victim = p[int(rng.integers(len(p)))]
                wrong = wrong_object(victim, s, rng) if victim["type"] == "object" else invalid_value(victim, rng)
                args[victim["name"]] = wrong
        before, log = state_of(s), [c.to_json_text() for c in s.commands()]
        try:
            fn(**args)
        except ERRORS:
            assert state_of(s) == before, ("a failed call changed an object or its undo steps", args)
            assert [c.to_json_text() for c in s.commands()] == log, ("a failed call was recorded", args)
            continue
        if not set(before) <= set(s.ids()) or any(s.object(i).deleted for i in before):
            continue
        after = state_of(s)
        stepped = [i for i in before if after[i][1] > before[i][1]]
        for i in stepped:  # undo each object's new steps: every object as before, then redo: as after
            for _ in range(after[i][1] - before[i][1]):
                s.undo(s.object(i))
        now = state_of(s)
        assert {i: now[i][0] for i in before} == {i: v[0] for i, v in before.items()}, ("undo did not restore the arrays", args)
        for i in reversed(stepped):
            for _ in range(after[i][1] - before[i][1]):
                s.redo(s.object(i))
        now = state_of(s)
        assert {i: now[i][0] for i in before} == {i: after[i][0] for i in before}, ("redo did not re-apply the change", args)
        # A change without an undo step: only where the function says so, and only of the selection.
        for i in set(before) - set(stepped):
            changed = {k for k, v in after[i][0].items() if before[i][0][k] != v}
            if "not an undo step" in spec["doc"].lower():
                assert all(k.startswith("selection.") for k in changed), (changed, args)
            else:
                assert not changed, ("changed an object without an undo step", i, changed, args)
    assert_replay_matches(s)


def creating_functions() -> list[dict]:
    """Functions without object parameters (they make objects: primitives, fitted curves, polylines)."""
    return [f for f in REGISTERED if not object_params(f) and f["changes_scene"]]


@pytest.mark.parametrize("spec", creating_functions(), ids=lambda f: f"{f['plugin']}.{f['name']}")
def test_every_creating_function_fails_cleanly_and_replays(spec, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rng = np.random.default_rng(zlib.crc32(f"{spec['plugin']}.{spec['name']}".encode()))
    s = of.Scene()
    fn = s.plugins[spec["plugin"]][spec["name"]]
    made = 0
    for trial in range(6):
        args = {p["name"]: valid_value(p, None, rng) for p in spec["params"]}
        if spec["name"] == "fit_curve":  # points the spec cannot describe: a random polyline of 12 points
            args["points"] = np.cumsum(rng.random((12, 3)), axis=0)
        args = {k: v for k, v in args.items() if v is not None}
        if trial % 2 and spec["params"]:
            victim = spec["params"][int(rng.integers(len(spec["params"])))]
            args[victim["name"]] = invalid_value(victim, rng)
        ids, log = s.ids(), [c.to_json_text() for c in s.commands()]
        try:
            fn(**args)
        except ERRORS:
            assert s.ids() == ids, ("a failed call left an object", args)
            assert [c.to_json_text() for c in s.commands()] == log, ("a failed call was recorded", args)
            continue
        made += len(s.ids()) > len(ids)
    assert made > 0  # at least the valid calls made something
    assert_replay_matches(s)


def test_every_registered_function_is_covered():
    """The cases above meet every registered function: one that none of them covers (a type without a maker, no
    object parameter and no change to the scene) fails here by name."""
    covered = {(f["plugin"], f["name"]) for f in creating_functions()}
    covered |= {(c.values[0]["plugin"], c.values[0]["name"]) for c in cases()}
    missing = sorted(f"{f['plugin']}.{f['name']}" for f in REGISTERED if (f["plugin"], f["name"]) not in covered)
    assert not missing, f"registered functions the property test does not cover: {missing}"
    assert len(covered) == len(REGISTERED)
