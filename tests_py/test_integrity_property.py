"""Property test over every registered function (issue 18): each is called on small meshes (and point clouds)
with random valid and invalid arguments. A failed call leaves the object and the log as they were; a successful call that added
an undo step is undone bit for bit; the recorded log replays to the live scene. Arguments come from each
function's own spec (types, ranges, choices), so a new function is covered when it is registered."""
from __future__ import annotations

import math
import zlib

import numpy as np
import pytest

import openflipper as of
from integrity_meshes import arrays_of, assert_replay_matches, grid_mesh

# Covered: every function whose one object parameter takes a TriangleMesh (or any type). Skipped: functions
# that leave the scene (files, windows) or need input the spec cannot describe.
SKIP_PARAMS = {"path", "filename", "directory", "folder", "file", "url", "address"}
ERRORS = (ValueError, TypeError, IndexError, KeyError, RuntimeError)  # of.* errors derive from these


def mesh_functions() -> list[dict]:
    out = []
    for f in of.plugins.functions():
        objects = [p for p in f["params"] if p["type"] == "object"]
        if len(objects) != 1 or objects[0]["object_type"] not in ("", "TriangleMesh") or not objects[0]["required"]:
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


@pytest.mark.parametrize("make", [a_mesh, a_point_cloud], ids=["mesh", "point_cloud"])
@pytest.mark.parametrize("spec", mesh_functions(), ids=lambda f: f"{f['plugin']}.{f['name']}")
def test_every_function_fails_cleanly_undoes_bit_for_bit_and_replays(spec, make):
    """Functions for meshes only get the point cloud too: they must refuse it cleanly."""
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
