"""Property test over every registered function (issue 18): each is called on small objects of every type it
may take (meshes, point clouds, tetrahedral and hexahedral meshes, skeletons, B-spline curves and surfaces and the
primitive objects) with random valid and invalid arguments. A failed call leaves the object and the log as they
were; a successful call that added an undo step is undone bit for bit; the recorded log replays to the live scene.
Arguments come from each function's own spec (types, ranges, choices), so a new function is covered when it is
registered; a function for any type meets every type here and must work on it or refuse it cleanly."""
from __future__ import annotations

import math
import zlib

import numpy as np
import pytest

import openflipper as of
from integrity_meshes import arrays_of, assert_replay_matches, grid_mesh

# Covered: every function with one object parameter, of any type made below or of any type at all. Skipped:
# functions that leave the scene (files, windows) or need input the spec cannot describe.
SKIP_PARAMS = {"path", "filename", "directory", "folder", "file", "url", "address"}
ERRORS = (ValueError, TypeError, IndexError, KeyError, RuntimeError)  # of.* errors derive from these


def object_functions() -> list[dict]:
    out = []
    for f in of.plugins.functions():
        objects = [p for p in f["params"] if p["type"] == "object"]
        if len(objects) != 1 or objects[0]["object_type"] not in ("", *MAKERS) or not objects[0]["required"]:
            continue
        if any(p["name"] in SKIP_PARAMS for p in f["params"]) or f["plugin"].startswith(("integrity_", "test")):
            continue
        out.append(f)
    return sorted(out, key=lambda f: (f["plugin"], f["name"]))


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


MAKERS = {
    "TriangleMesh": a_mesh,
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
}


def cases() -> list:
    """(function, type) pairs: a function for any type meets every type; one for a TriangleMesh also the point
    cloud (which it must refuse cleanly); one for another type that type."""
    out = []
    for f in object_functions():
        wanted = next(p for p in f["params"] if p["type"] == "object")["object_type"]
        types = list(MAKERS) if not wanted else ["TriangleMesh", "PointCloud"] if wanted == "TriangleMesh" else [wanted]
        out += [pytest.param(f, t, id=f"{f['plugin']}.{f['name']}-{t}") for t in types]
    return out


@pytest.mark.parametrize("spec,type_name", cases())
def test_every_function_fails_cleanly_undoes_bit_for_bit_and_replays(spec, type_name):
    make = MAKERS[type_name]
    rng = np.random.default_rng(zlib.crc32(f"{spec['plugin']}.{spec['name']}".encode()))  # the same each run
    s = of.Scene()
    fn = s.plugins[spec["plugin"]][spec["name"]]
    for trial in range(6):
        m = make(s, rng)
        args = {p["name"]: valid_value(p, m, rng) for p in spec["params"]}
        args = {k: v for k, v in args.items() if v is not None}
        if trial % 2:  # one argument made invalid
            p = [p for p in spec["params"] if p["type"] != "object"]
            if p:
                victim = p[int(rng.integers(len(p)))]
                args[victim["name"]] = invalid_value(victim, rng)
        before, log, undo = arrays_of(m), [c.to_json_text() for c in s.commands()], s.undo_count(m)
        try:
            fn(**args)
        except ERRORS:
            assert arrays_of(m) == before, ("a failed call changed the object", args)
            assert [c.to_json_text() for c in s.commands()] == log, ("a failed call was recorded", args)
            assert s.undo_count(m) == undo
            continue
        if m.deleted:
            continue
        if s.undo_count(m) > undo:
            after = arrays_of(m)
            s.undo(m)
            assert arrays_of(m) == before, ("undo did not restore the arrays", args)
            s.redo(m)
            assert arrays_of(m) == after, ("redo did not re-apply the change", args)
        else:  # a change without an undo step: only where the function says so, and only of the selection
            changed = {k for k, v in arrays_of(m).items() if before[k] != v}
            if "not an undo step" in spec["doc"].lower():
                assert all(k.startswith("selection.") for k in changed), (changed, args)
            else:
                assert not changed, ("changed the object without an undo step", changed, args)
    assert_replay_matches(s)


def creating_functions() -> list[dict]:
    """Functions without object parameters (they make objects: primitives, fitted curves, polylines)."""
    out = [f for f in of.plugins.functions()
           if not any(p["type"] == "object" for p in f["params"]) and f["changes_scene"]
           and not any(p["name"] in SKIP_PARAMS for p in f["params"]) and not f["plugin"].startswith(("integrity_", "test"))]
    return sorted(out, key=lambda f: (f["plugin"], f["name"]))


@pytest.mark.parametrize("spec", creating_functions(), ids=lambda f: f"{f['plugin']}.{f['name']}")
def test_every_creating_function_fails_cleanly_and_replays(spec):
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
