"""The network from the command line, on loopback: `openflipper run --connect` (before or
after SCRIPT) runs the script on a scene that is on the network, so what it records
reaches the instance it dialed; `run --accept-work` serves that instance's map work;
`openflipper app --serve/--connect` builds the start arguments and starts the network
with its events processed by the scene's event loop (the app's GUI thread drains posted
events; here scene.process_events() stands in for it); bad network options fail cleanly."""
from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import openflipper as of
from openflipper.cli_app import app_network
from openflipper.cli_net import DEFAULT_SERVE, start_network
from test_net_instances import keys, nets, pump, start  # noqa: F401  (fixtures)
from test_recorder import grid_mesh

GRID = textwrap.dedent("""
    import sys
    import numpy as np
    import openflipper as of

    def grid(n):
        x, y = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
        pts = np.c_[x.ravel(), y.ravel(), 0.1 * np.sin(3 * x.ravel()) * np.cos(2 * y.ravel())]
        i = np.arange(n * n).reshape(n, n)
        a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, :-1].ravel(), i[1:, 1:].ravel()
        return of.TriangleMesh.from_arrays(pts, np.r_[np.c_[a, b, d], np.c_[a, d, c]])

    scene = of.default_scene()
    net = scene.network.active
""")

EDIT = GRID + textwrap.dedent("""
    assert net is not None and len(net.peers) == 1, net        # connected before the script runs
    mesh = scene.add(grid(6))
    mesh.name = sys.argv[1]
    scene.plugins.smoother.smooth(mesh, iterations=3)
    print("peers", [p.name for p in net.peers], flush=True)
""")

WORK = GRID + textwrap.dedent("""
    assert net is not None and net.accept_work
    end = __import__("time").monotonic() + float(sys.argv[1])
    while __import__("time").monotonic() < end and (net.peers or __import__("time").monotonic() < end - 25):
        net.process_events(timeout=0.01)
""")


def cli(*args, **kw) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "openflipper", *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=dict(os.environ), **kw)


def finish(proc, timeout=30) -> tuple[int, str, str]:
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate(timeout=10)
    return proc.returncode, out, err


@pytest.mark.parametrize("where", ["before", "after"])
def test_run_connect_puts_the_script_on_the_network(nets, keys, tmp_path, where):
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0")
    script = tmp_path / "edit.py"
    script.write_text(EDIT)
    net_opts = ["--connect", a.address, "--keys", keys["dir"] / "bob", "--net-name", "cli-bob"]
    args = ["run", *net_opts, script, "from the cli"] if where == "before" else ["run", script, *net_opts, "from the cli"]
    proc = cli(*args)
    try:
        pump([a], lambda: a.scene.objects and a.scene.objects[0].name == "from the cli"
             and any(c.op == "call" for c in a.scene.commands()), timeout=30)
    finally:
        rc, out, err = finish(proc)
    assert rc == 0, err
    assert "peers ['alice']" in out and "network cli-bob (both)" in err
    ref = of.Scene()
    m = ref.add(grid_mesh(6))
    ref.plugins.smoother.smooth(m, iterations=3)
    assert np.array_equal(a.scene.objects[0].points, m.points)   # the script's smoothing, replayed here
    pump([a], lambda: a.peers == [])                             # the run said bye when it ended
    assert not a.refused


def test_run_accept_work_serves_map_work(nets, keys, tmp_path):
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0")
    script = tmp_path / "work.py"
    script.write_text(WORK)
    proc = cli("run", "--connect", a.address, "--keys", keys["dir"] / "bob", "--net-name", "cli-worker",
               "--accept-work", script, "30")
    try:
        pump([a], lambda: any("work" in p.accepts for p in a.transport.peers()), timeout=30)
        meshes = [a.scene.add(grid_mesh(8)) for _ in range(4)]
        results = a.scene.network.map("smoother.smooth", meshes, local=False, iterations=5)
        a.stop()                                                  # the worker's script ends when its peer goes
    finally:
        rc, out, err = finish(proc)
    assert [r.instance for r in results] == ["cli-worker"] * 4 and all(r.ok for r in results)
    ref = of.Scene()
    for m in meshes:
        r = ref.add(grid_mesh(8))
        ref.plugins.smoother.smooth(r, iterations=5)
        assert np.array_equal(m.points, r.points)
    assert rc == 0, err


def test_run_reports_a_network_it_cannot_start(keys, tmp_path):
    script = tmp_path / "s.py"
    script.write_text("raise SystemExit('the script must not run')\n")
    rc, _, err = finish(cli("run", "--connect", "tcp://127.0.0.1:9", "--keys", tmp_path / "none", script))
    assert rc == 1 and "network:" in err and "key folder" in err
    rc, _, err = finish(cli("run", "--connect", "tcp://127.0.0.1:9", "--keys", keys["dir"] / "bob",
                            "--wait-peers", "0.5", script))
    assert rc == 1 and "network:" in err and "peers after" in err        # nobody answered: not run


def test_run_takes_the_network_options_wherever_they_are_given():
    from openflipper.cli import build_parser
    from openflipper.cli_net import network_kwargs, split_network_arguments

    def parsed(*argv):
        net, rest = split_network_arguments(list(argv))
        return build_parser().parse_args(["run", *net, *rest])

    a = parsed("--serve", "s.py", "x")                    # --serve without an address does not take S.py
    assert (a.serve, a.script, a.args) == (DEFAULT_SERVE, "s.py", ["x"])
    a = parsed("s.py", "--connect", "tcp://127.0.0.1:7", "x", "--serve", "6000", "--", "--connect", "y")
    assert (a.script, a.args, a.connect) == ("s.py", ["x", "--", "--connect", "y"], ["tcp://127.0.0.1:7"])
    assert network_kwargs(a)["bind"] == 6000               # a bare port, on 127.0.0.1
    assert network_kwargs(parsed("s.py", "--plugins", "none")) is None


def test_app_network_arguments_become_the_start_arguments():
    kw, rest = app_network(["bunny.off", "--serve", "--keys", "/k", "--script", "s.py", "--", "--connect", "x"])
    assert kw == {"role": "both", "keys": "/k", "bind": DEFAULT_SERVE, "connect": [], "accept_work": False}
    assert rest == ["bunny.off", "--script", "s.py", "--", "--connect", "x"]   # after "--": the script's
    kw, rest = app_network(["--serve", "127.0.0.1:6000", "a.off", "--connect", "tcp://127.0.0.1:7000",
                            "--role", "client", "--accept-work", "--net-name", "lab"])
    assert kw == {"role": "client", "keys": kw["keys"], "bind": "127.0.0.1:6000", "connect": ["tcp://127.0.0.1:7000"],
                  "accept_work": True, "name": "lab"} and rest == ["a.off"]
    assert kw["keys"].endswith(os.path.join(".openflipper", "keys"))
    kw, rest = app_network(["--serve", "b.off"])                  # a file after --serve is not its address
    assert kw["bind"] == DEFAULT_SERVE and rest == ["b.off"]
    assert app_network(["b.off", "--size", "800x600"]) == (None, ["b.off", "--size", "800x600"])
    with pytest.raises(SystemExit):
        app_network(["--serve", "--role", "boss"])


def test_app_serve_starts_the_network_before_the_app_and_stops_it_after(keys, tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    proc = subprocess.Popen([sys.executable, "-m", "openflipper", "app", "--serve", "127.0.0.1:0", "--keys",
                             str(keys["dir"] / "alice"), "--net-name", "the-app", "no-such.off"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    rc, _, err = finish(proc)
    # No display here: the app says so and ends (exit 2), after the network had started on loopback.
    assert rc == 2 and "no display" in err
    assert "network the-app (both) listening on tcp://127.0.0.1:" in err
    rc, _, err = finish(subprocess.Popen([sys.executable, "-m", "openflipper", "app", "--serve", "--keys",
                                          str(tmp_path / "none")], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                         text=True, env=env))
    assert rc == 1 and "network:" in err and "key folder" in err


def test_the_app_network_is_processed_by_the_scene_event_loop(nets, keys):
    kw, _ = app_network(["--serve", "127.0.0.1:0", "--keys", str(keys["dir"] / "alice"), "--net-name", "app"])
    scene = of.Scene()
    a = start_network(scene, kw, pump=True)
    nets.append(a)
    b = start(nets, keys["bob"], "bob", role="both", connect=[a.address])
    deadline = time.monotonic() + 10
    while not (a.peers and b.peers):
        assert time.monotonic() < deadline, "no connection"
        scene.process_events()
        b.process_events(timeout=0.01)
    mesh = b.scene.add(grid_mesh(5))
    mesh.name = "to the app"
    while not (scene.objects and scene.objects[0].name == "to the app"):
        assert time.monotonic() < deadline, "the pump did not bring the peer's commands"
        scene.process_events()                                    # what the app's event pump does
        b.process_events(timeout=0.01)
    assert [p.name for p in a.peers] == ["bob"] and a.role == "both"
    a.stop()                                                      # stops the pump too
    assert a._pump is None
