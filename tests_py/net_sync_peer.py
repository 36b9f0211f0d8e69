"""A peer for the network sync tests, run as a subprocess (loopback only, ends by itself).

    python net_sync_peer.py '{"keys": DIR, "name": N, "bind": "127.0.0.1:P", "connect": [...], "peers": 2,
                              "objects": 3, "commands": 300, "done": 3, "seed": 1, "seconds": 60}'

Binds, dials `connect`, waits for `peers` peers, adds its own mesh (unless "add" is
false: then it makes none, edits nothing and names nothing), waits until
the scene holds `objects` meshes, then makes `commands` mixed edits of its own
mesh (names, transforms, point writes, smoothing, selection writes, colors,
updates) and names it "done-<name>". When `done` meshes are named so (every
sender has finished: each link keeps its order), it prints the digest of every
object's arrays by stable id and exits. Prints one JSON line per stage; exits
after `seconds` at the latest.
"""
from __future__ import annotations

import hashlib
import json
import sys
import time

import numpy as np

import openflipper as of
from test_recorder import grid_mesh, state


def digest(scene) -> dict:
    """sha256 of every value of every object (arrays as bytes), by stable id."""
    return {scene.network.ids.of_id(oid): {k: hashlib.sha256(v if isinstance(v, bytes) else repr(v).encode()).hexdigest()
                                           for k, v in d.items()}
            for oid, d in state(scene).items()}


def say(**fields) -> None:
    print(json.dumps(fields), flush=True)


def mixed_edit(scene, mesh, rng, k: int) -> None:
    kind = k % 7
    if kind == 0:
        mesh.name = f"edit {k}"
    elif kind == 1:
        mesh.transform = np.diag([*(1.0 + rng.random(3)), 1.0])
    elif kind == 2:
        mesh.points[rng.integers(mesh.n_vertices)] += rng.normal(scale=1e-2, size=3)
        scene._flush_writes()
    elif kind == 3:
        scene.plugins.smoother.smooth(mesh, iterations=1)
    elif kind == 4:
        v = rng.integers(mesh.n_vertices)
        mesh.selection.vertices[v] = not mesh.selection.vertices[v]   # a change every time: one write each
        scene._flush_writes()
    elif kind == 5:
        mesh.set_vertex_colors(rng.random((mesh.n_vertices, 3)))
    else:
        mesh.update(of.Update.GEOMETRY)


def main() -> int:
    cfg = json.loads(sys.argv[1])
    end = time.monotonic() + cfg["seconds"]
    scene = of.Scene()
    net = scene.network.start(role="both", bind=cfg["bind"], connect=cfg["connect"], keys=cfg["keys"],
                              name=cfg["name"], heartbeat_s=0.2, timeout_s=1.5, content=cfg["content"])

    def until(condition, stage: str) -> None:
        while not condition():
            if time.monotonic() > end:
                say(stage=stage, timed_out=True, peers=[p.name for p in net.peers], objects=len(scene.objects))
                raise SystemExit(3)
            net.process_events(timeout=0.01)

    try:
        until(lambda: len(net.peers) >= cfg["peers"], "peers")
        say(stage="connected")
        mine = scene.add(grid_mesh(6 + cfg["seed"] % 4)) if cfg.get("add", True) else None
        until(lambda: len(scene.objects) >= cfg["objects"] and not net.catch_up.active, "objects")
        rng = np.random.default_rng(cfg["seed"])
        for k in range(cfg["commands"]):
            mixed_edit(scene, mine, rng, k)
            net.process_events(timeout=0.001)
            if k % 20 == 0:
                say(stage="editing", sent=k)
        if mine is not None:
            mine.name = f"done-{cfg['name']}"
        until(lambda: sum(o.name.startswith("done-") for o in scene.objects) >= cfg["done"], "done")
        net.run(0.3)  # a last round: nothing more should change
        say(stage="state", state=digest(scene), refused=net.refused, duplicates=net.commands.duplicates, waited=net.commands.waited,
            commands=len(scene.commands()), mine=mine and scene.network.ids.of(mine), history=net.catch_up.history)
    finally:
        net.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
