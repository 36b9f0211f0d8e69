"""Work distribution on loopback: scene.network.map runs a registered function on the
instances that accept work and here, the results come back as commands (recorded
here, bit for bit what a local run gives, and the log replays them); a worker
killed with kill -9 mid-work has its pending objects done locally; a worker that
does not accept work, or lacks the function, declines and the caller does the
object; what a worker is sent is checked like a command (no such function, code,
bad parameters are refused with a reason)."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import openflipper as of
from openflipper.net import MapResult
from openflipper.net import work
from openflipper.net.work import call_text, encode_object, from_raw
from test_net_instances import keys, nets, pump, start  # noqa: F401  (fixtures)
from test_recorder import grid_mesh

WORKER = textwrap.dedent("""
    import json, sys, time
    import openflipper as of
    keydir, server, seconds = sys.argv[1], sys.argv[2], float(sys.argv[3])
    net = of.Scene().network.start(role="both", connect=[server], keys=keydir, name="worker",
                                   heartbeat_s=0.1, timeout_s=0.6, accept_work=True)
    run = net.work._run

    def run_and_tell(*task):                # on the work thread: a line as each result goes out
        run(*task)
        time.sleep(0.3)                     # its result is on the wire before the test kills it
        print(json.dumps({"served": net.work.served}), flush=True)

    net.work._run = run_and_tell
    end = time.monotonic() + seconds
    try:
        while time.monotonic() < end:
            net.process_events(timeout=0.01)
    finally:
        net.stop()
""")


def reference(n: int, count: int, **params) -> list[np.ndarray]:
    s = of.Scene()
    out = []
    for _ in range(count):
        m = s.add(grid_mesh(n))
        s.plugins.smoother.smooth(m, **params)
        out.append(m.points.copy())
    return out


def worker_ready(caller, count=1):
    return lambda: sum("work" in p.accepts for p in caller.transport.peers()) >= count


def serve_in_thread(net, stop: threading.Event) -> threading.Thread:
    th = threading.Thread(target=lambda: [net.process_events(timeout=0.005) for _ in iter(stop.is_set, True)],
                          daemon=True)
    th.start()
    return th


def test_map_spreads_objects_over_the_workers_and_here_and_gives_what_a_local_run_gives(nets, keys):
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0")
    b = start(nets, keys["bob"], "bob", role="both", connect=[a.address], accept_work=True)
    pump([a, b], worker_ready(a))
    meshes = [a.scene.add(grid_mesh(10)) for _ in range(8)]
    pump([a, b], lambda: len(b.scene.objects) == 8)          # synchronized: bob has copies
    stop = threading.Event()
    th = serve_in_thread(b, stop)
    try:
        results = a.scene.network.map("smoother.smooth", meshes, iterations=4)
    finally:
        stop.set()
        th.join(10)
    assert all(isinstance(r, MapResult) and r.ok for r in results), [(r.instance, r.error) for r in results]
    assert [r.object for r in results] == meshes
    done_by = [r.instance for r in results]
    assert "bob" in done_by and "local" in done_by and set(done_by) == {"bob", "local"}
    assert b.work.served == done_by.count("bob")
    for m, ref in zip(meshes, reference(10, 8, iterations=4)):
        assert np.array_equal(m.points, ref)                 # bit for bit
    ops = [c.op for c in a.scene.commands()]
    assert ops.count("set_array") >= done_by.count("bob") and ops.count("call") == done_by.count("local")
    replay = of.Scene()
    replay.replay(a.scene.commands())                         # the caller's log replays the results
    for m, r in zip(meshes, replay.objects):
        assert np.array_equal(m.points, r.points)
    pump([a, b], lambda: all(np.array_equal(m.points, c.points) for m, c in zip(meshes, b.scene.objects)))
    assert not a.refused and not b.refused                    # the results reached bob's copies as commands


def test_map_without_peers_or_network_works_locally(nets, keys):
    s = of.Scene()
    meshes = [s.add(grid_mesh(6)) for _ in range(3)]
    results = s.network.map("smoother.smooth", meshes, local=False, iterations=2)   # no network started
    assert [r.instance for r in results] == ["local"] * 3 and all(r.ok for r in results)
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0")
    more = [a.scene.add(grid_mesh(6)) for _ in range(2)]
    results = a.scene.network.map("smoother.smooth", more, local=False, iterations=2)  # nobody accepts work
    assert [r.instance for r in results] == ["local"] * 2
    for m in meshes + more:
        assert np.array_equal(m.points, reference(6, 1, iterations=2)[0])


def test_a_worker_killed_mid_work_has_its_objects_done_locally(nets, keys, tmp_path):
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0")
    script = tmp_path / "worker.py"
    script.write_text(WORKER)
    proc = subprocess.Popen([sys.executable, str(script), str(keys["dir"] / "bob"), a.address, "30"],
                            stdout=subprocess.PIPE, text=True, env=dict(os.environ))
    killed = threading.Event()

    def kill_after_first_result():
        line = proc.stdout.readline()          # the worker has sent its first result
        if line and json.loads(line)["served"] >= 1:
            os.kill(proc.pid, signal.SIGKILL)
            killed.set()

    try:
        pump([a], worker_ready(a), timeout=20)
        meshes = [a.scene.add(grid_mesh(120)) for _ in range(5)]   # ~0.2 s of smoothing each
        killer = threading.Thread(target=kill_after_first_result, daemon=True)
        killer.start()
        t0 = time.monotonic()
        results = a.scene.network.map("smoother.smooth", meshes, local=False, iterations=800)
        elapsed = time.monotonic() - t0
        killer.join(5)
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.wait(10)
        proc.stdout.close()
    assert killed.is_set() and proc.returncode == -signal.SIGKILL
    assert all(r.ok for r in results), [(r.instance, r.error) for r in results]
    done_by = [r.instance for r in results]
    assert done_by.count("worker") <= 2 and done_by.count("local") >= 3 and len(done_by) == 5
    assert a.work.reassigned >= 1                      # an object pending on the dead worker came back here
    assert elapsed < 20
    for m, ref in zip(meshes, reference(120, 5, iterations=800)):
        assert np.array_equal(m.points, ref)
    assert a.peers == []                               # and the caller keeps working without it


def test_work_is_declined_by_an_instance_that_does_not_accept_it_and_done_here(nets, keys):
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0")
    b = start(nets, keys["bob"], "bob", role="both", connect=[a.address], accept_work=True)
    pump([a, b], worker_ready(a))
    b.accept_work = False                              # at run time; the next hello tells alice
    pump([a, b], lambda: not any("work" in p.accepts for p in a.transport.peers()))
    b.accept_work = True
    pump([a, b], worker_ready(a))
    b.filter("*", take="* -work")                      # ... but its filter does not take work
    meshes = [a.scene.add(grid_mesh(6)) for _ in range(3)]
    stop = threading.Event()
    th = serve_in_thread(b, stop)
    try:
        results = a.scene.network.map("smoother.smooth", meshes, local=False, iterations=2)
    finally:
        stop.set()
        th.join(10)
    assert [r.instance for r in results] == ["local"] * 3 and all(r.ok for r in results)
    assert a.work.reassigned >= 1 and b.work.served == 0


def received_results(a, job: str):
    got = []
    a.work._jobs[job] = {"results": got}
    return got


def test_what_a_worker_is_sent_is_checked_like_a_command(nets, keys):
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0")
    b = start(nets, keys["bob"], "bob", role="both", connect=[a.address], accept_work=True)
    pump([a, b], worker_ready(a))
    data = encode_object(a.scene.add(grid_mesh(5)))
    good, _ = call_text("smoother.smooth", {"iterations": 2})
    bad_param = json.loads(good)
    bad_param["args"]["iterations"] = "many"
    code = json.loads(good)
    code["args"]["iterations"] = {"__import__": "os"}
    other = dict(json.loads(good), op="set", params={"object": {"object": 1}, "property": "name", "value": "x"})
    job = "ab" * 16
    got = received_results(a, job)
    link = [p.link for p in a.transport.peers()]

    def send(task, function, call, blobs=None):
        a.transport.send(link, "work", {"job": job, "task": task, "function": function, "type": "TriangleMesh"},
                         blobs if blobs is not None else [call.encode(), *data])

    send(0, "nosuch.thing", good)                           # not registered there: declined
    send(1, "smoother.smooth", json.dumps(bad_param))       # a parameter of the wrong type
    send(2, "smoother.smooth", json.dumps(code))            # "code" is just a wrong value, never run
    send(3, "smoother.smooth", json.dumps(other))           # not a call of the function named
    send(4, "smoother.smooth", good, [good.encode()])       # no object
    send(5, "smoother.smooth", good, [good.encode(), data[0], *data[1:-1], data[-1][:-8]])   # an array cut short
    send(6, "smoother.smooth", good, [good.encode(), json.dumps({"arrays": [{"name": "points", "dtype": "object",
                                                                              "shape": [1]}], "attributes": {}}).encode(),
                                      b"x" * 8])                             # not a plain numeric array
    send(7, "smoother.smooth", good)                        # and a good one is still served
    pump([a, b], lambda: len(got) == 8)
    by_task = {m.body["task"]: m.body for _, m in got}
    assert by_task[0]["ok"] is False and by_task[0].get("local_retry") and "nosuch.thing" in by_task[0]["error"]
    for t in (1, 2, 3, 4, 5, 6):
        assert by_task[t]["ok"] is False and not by_task[t].get("local_retry"), by_task[t]
    assert "set" in by_task[3]["error"] and "2 data frames" in by_task[4]["error"]
    assert "bytes for shape" in by_task[5]["error"] and "dtype" in by_task[6]["error"]
    assert by_task[7]["ok"] is True and b.work.served == 1
    assert {a["name"] for a in by_task[7]["arrays"]} >= {"points"}          # the changed arrays came back
    assert len(b.scene.objects) == 1                        # the work ran in a scene of its own


def test_map_checks_the_function_and_parameters_before_sending(nets, keys):
    s = of.Scene()
    m = s.add(grid_mesh(4))
    with pytest.raises(ValueError, match="no registered function"):
        s.network.map("nosuch.thing", [m])
    with pytest.raises(ValueError, match="no parameter"):
        s.network.map("smoother.smooth", [m], bogus=1)
    with pytest.raises(ValueError, match="JSON"):
        s.network.map("smoother.smooth", [m], iterations=object())
    assert len(s.commands()) == 1                            # the add only: nothing ran


def test_a_worker_goes_on_processing_events_while_a_long_task_runs(nets, keys, monkeypatch):
    # bob works as the app does: its scene's event loop processes the network (pump; in the app the GUI
    # thread). His task is held on the work thread until a command alice sends after it was applied by
    # that event loop: a task run where the events are processed would block both (for 20 s, then fail).
    a = start(nets, keys["alice"], "alice", role="both", bind="127.0.0.1:0")
    b = start(nets, keys["bob"], "bob", role="both", connect=[a.address], accept_work=True)
    b.pump()
    mesh = a.scene.add(grid_mesh(12))

    def wait(condition, timeout=30.0):
        deadline = time.monotonic() + timeout
        while not condition():
            assert time.monotonic() < deadline, "condition not met in time"
            a.process_events(timeout=0.005)
            b.scene.process_events()                # what the app's event loop does

    wait(lambda: worker_ready(a)() and len(b.scene.objects) == 1)
    entered, release, running, threads = threading.Event(), threading.Event(), threading.Event(), []
    run_work = work.run_work

    def held(*args):
        threads.append(threading.current_thread())
        running.set()
        entered.set()
        try:
            release.wait(20)
            return run_work(*args)
        finally:
            running.clear()

    monkeypatch.setattr(work, "run_work", held)
    job = "cd" * 16
    got = received_results(a, job)
    call, _ = call_text("smoother.smooth", {"iterations": 30})
    a.transport.send([p.link for p in a.transport.peers()], "work",
                     {"job": job, "task": 0, "function": "smoother.smooth", "type": "TriangleMesh"},
                     [call.encode(), *encode_object(mesh)])
    wait(entered.is_set)
    mesh.name = "renamed while bob works"
    wait(lambda: b.scene.objects[0].name == "renamed while bob works")
    assert running.is_set() and not got                  # applied while the task was still running
    assert threads[0] is not threading.current_thread()  # the task runs on a thread of its own
    release.set()
    wait(lambda: len(got) == 1)
    body, blobs = got[0][1].body, got[0][1].blobs
    assert body["ok"] is True and b.work.served == 1
    assert np.array_equal(from_raw(body["arrays"], blobs)["points"], reference(12, 1, iterations=30)[0])
