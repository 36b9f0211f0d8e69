"""The InputDevice interface: events, preprocessing filters, the device thread
(forwarding to listeners, the scene's event bus and the queue; reconnecting
after an unplug), the registry and `openflipper devices`, recording and
replay at the original timing, and mapping files."""
from __future__ import annotations

import json
import math
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import openflipper as of
from openflipper import devices as dv


def ev(kind="axis", t=0.0, **kw):
    return dv.DeviceEvent(kind, t, **kw)


def test_events_check_their_fields():
    e = ev("pose", 1.0, position=(1, 2, 3), orientation=(1, 0, 0, 0))
    assert dv.DeviceEvent.from_dict(e.to_dict()) == e
    with pytest.raises(ValueError, match="not one of"):
        ev("wiggle")
    with pytest.raises(ValueError, match="position"):
        ev("pose", orientation=(1, 0, 0, 0))
    with pytest.raises(ValueError, match="3 orientation values"):
        ev("motion", position=(0, 0, 0), orientation=(1, 0, 0, 0))
    with pytest.raises(ValueError, match="not finite"):
        ev("axis", value=math.nan)
    with pytest.raises(ValueError, match="needs 'kind'"):
        dv.DeviceEvent.from_dict({"time": 1})


def test_dead_zone_gain_and_smoothing_against_their_formulas():
    dz = dv.DeadZone(0.2)
    assert dz(ev(value=0.1)).value == 0.0
    assert dz(ev(value=0.15)) is None                        # still at rest: no stream of zeros
    assert dz(ev(value=0.6)).value == pytest.approx((0.6 - 0.2) / 0.8)
    assert dz(ev(value=-1.0)).value == pytest.approx(-1.0)
    m = dz(ev("motion", position=(0.1, 0.5, -0.3), orientation=(0, -0.9, 0.2)))
    assert m.position == pytest.approx((0, 0.375, -0.125)) and m.orientation == pytest.approx((0, -0.875, 0))
    assert dv.Gain(-2.0, axes=[1])(ev(id=1, value=0.25)).value == -0.5
    assert dv.Gain(-2.0, axes=[1])(ev(id=0, value=0.25)).value == 0.25
    sm, tau = dv.Smooth(0.1), 0.1
    out, ref = [], 0.0
    times = np.cumsum(np.random.default_rng(0).uniform(0.005, 0.05, 50))
    for i, t in enumerate(times):
        x = 1.0 if i >= 10 else 0.0
        out.append(sm(ev(t=t, value=x)).value)
        ref = x if i == 0 else ref + (1 - math.exp(-(t - times[i - 1]) / tau)) * (x - ref)
        assert out[-1] == pytest.approx(ref, abs=1e-12)
    q = [sm(ev("pose", t=t, id=2, position=(0, 0, 0), orientation=(np.cos(a), 0, np.sin(a), 0))).orientation
         for t, a in zip((0, 0.1, 0.2), (0.0, 0.5, 1.0))]
    assert all(np.linalg.norm(v) == pytest.approx(1) for v in q)
    with pytest.raises(ValueError, match="one of dead_zone, gain, smooth"):
        dv.filter_from_dict({"filter": "kalman"})
    assert dv.filter_from_dict(dv.Smooth(0.2).to_dict()).tau == 0.2


def test_a_device_forwards_to_listeners_the_bus_and_its_queue():
    scene = of.Scene()
    dev = dv.VirtualDevice(name="vd", filters=[dv.Gain(2.0)])
    dev.attach(scene)
    heard, bus = [], []
    dev.add_listener(lambda e: heard.append((e, threading.current_thread().name)))
    dev.add_listener(lambda e: 1 / 0)                           # a broken listener does not stop the stream
    dv.subscribe(scene, bus.append, device="vd")
    with dev.open(wait=5):
        for i in range(20):
            dev.push(ev(t=i * 0.01, id=i % 3, value=0.25))
        got = [dev.get(5) for _ in range(20)]
    assert [e.value for e in got] == [0.5] * 20 and all(e.device == "vd" and e.received > 0 for e in got)
    assert len(heard) == 20 and heard[0][1].startswith("openflipper device")
    assert bus == []                                            # posted, not delivered yet
    assert scene.process_events() == 20 and bus == got
    assert dev.counters == {"connects": 1, "events": 20, "listener_errors": 20}
    assert dev.state == "closed" and not dev.running


class Flaky(dv.InputDevice):
    """Connects only every other try, then 'unplugs' after a few events."""

    kind = "flaky-test"

    def __init__(self, address="", **kw):
        super().__init__(address, **kw)
        self.tries, self.n = 0, 0

    def connect(self):
        self.tries += 1
        if self.tries % 2:
            raise dv.DeviceUnavailable("not plugged in")
        self.n = 0

    def read(self, timeout):
        self.n += 1
        if self.n > 3:
            raise dv.DeviceLost("unplugged")
        if self.tries > 6 and self.n == 2:
            raise RuntimeError("a bug in the driver")
        time.sleep(0.001)
        return [ev(t=self.n, id=self.tries, value=0.1)]


def test_the_thread_reconnects_after_unplugs_and_survives_driver_bugs():
    dev = Flaky(retry_interval=0.01)
    with dev.open():
        deadline = time.monotonic() + 10
        while (dev.counters.get("connects", 0) < 5 or not dev.counters.get("errors")) and time.monotonic() < deadline:
            time.sleep(0.01)
    c = dev.counters
    assert c["connects"] >= 5 and c["disconnects"] >= 3 and c["errors"] >= 1   # connected again after the bug
    assert {e.id for e in dev.drain()} >= {2, 4, 6}


def test_the_registry_lists_kinds_and_open_devices():
    names = {k["kind"]: k for k in dv.kinds()}
    assert {"serial", "spacenav", "evdev", "replay", "virtual"} <= set(names)
    assert names["serial"]["available"] and names["evdev"]["available"], names
    with pytest.raises(dv.DeviceError, match="no device kind 'nope'"):
        dv.open("nope")
    dv.register_kind(Flaky)
    try:
        with pytest.raises(ValueError, match="already registered"):
            dv.register_kind(type("Other", (dv.InputDevice,), {"kind": "flaky-test"}))
        with dv.open("virtual", name="listed") as d:
            listing = dv.listing()
            assert [o["name"] for o in listing["open"]] == ["listed"] and d in dv.open_devices()
        assert d not in dv.open_devices()
    finally:
        dv.unregister_kind("flaky-test")


def test_openflipper_devices_lists_and_records(tmp_path):
    out = subprocess.run([sys.executable, "-m", "openflipper", "devices", "--json"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    kinds = {k["kind"] for k in json.loads(out.stdout)["kinds"]}
    assert {"serial", "spacenav", "evdev", "replay"} <= kinds
    out = subprocess.run([sys.executable, "-m", "openflipper", "devices"], capture_output=True, text=True, timeout=60)
    assert "serial" in out.stdout and "found on this machine" in out.stdout
    src = dv.write_recording(tmp_path / "in.jsonl", [(0.05 * i, ev(t=i, value=0.1 * i)) for i in range(5)], device="knob")
    rec = tmp_path / "out.jsonl"
    out = subprocess.run([sys.executable, "-m", "openflipper", "devices", "record", "replay", str(src), "-o", str(rec),
                          "--seconds", "1.0"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and "wrote 5 events" in out.stdout, out.stderr
    header, events = dv.read_recording(rec)
    assert header["device"] == "knob" and [e.value for _, e in events] == pytest.approx([0.1 * i for i in range(5)])
    out = subprocess.run([sys.executable, "-m", "openflipper", "devices", "monitor"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and "give a device kind" in out.stderr


def test_record_and_replay_keep_the_original_timing(tmp_path):
    dev = dv.VirtualDevice(name="knob")
    with dev.open(wait=5):
        rec = dev.record(tmp_path / "knob.jsonl")
        for i, gap in enumerate([0.0, 0.05, 0.12, 0.03, 0.2]):
            time.sleep(gap)
            dev.push(ev(t=100 + i, id=1, value=i / 10))
        while dev.counters.get("events", 0) < 5:
            time.sleep(0.005)
        assert not (tmp_path / "knob.jsonl").exists()          # written whole, on stop
        rec.stop()
    header, recorded = dv.read_recording(tmp_path / "knob.jsonl")
    ats = np.array([at for at, _ in recorded])
    assert header["device"] == "knob" and len(recorded) == 5
    assert np.all(np.diff(ats) >= np.array([0.05, 0.12, 0.03, 0.2]) - 0.002)
    with dv.ReplayDevice(str(tmp_path / "knob.jsonl")) as replay:
        assert replay.name == "knob"
        got = [replay.get(5) for _ in range(5)]
    arrivals = np.array([e.received for e in got]) - got[0].received
    assert [e.time for e in got] == [100, 101, 102, 103, 104]
    assert np.all(arrivals >= ats - 0.002)                      # never early ...
    assert arrivals[-1] < ats[-1] + 1.0                          # ... nor far behind (a loaded machine may lag)
    with dv.ReplayDevice(str(tmp_path / "knob.jsonl"), speed=0) as fast:
        assert fast.wait_finished(5) and len(fast.drain()) == 5


def test_bad_recordings_keep_what_can_be_read(tmp_path, caplog):
    path = tmp_path / "r.jsonl"
    path.write_text('{"format": "openflipper-device-recording", "version": 1}\n'
                    '{"at": 0, "kind": "axis", "time": 1, "value": 0.5}\n'
                    'not json\n{"at": 0.1, "kind": "pose", "time": 2}\n{"at": -1, "kind": "axis", "time": 3}\n'
                    '{"at": 0.2, "kind": "button", "time": 4, "value": 1}\n')
    header, events = dv.read_recording(path)
    assert [e.time for _, e in events] == [1, 4] and "r.jsonl:3" in caplog.text
    path.write_text("hello\n")
    with pytest.raises(of.FileFormatError, match="not a device recording"):
        dv.read_recording(path)
    path.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(of.FileFormatError, match="not a device recording"):
        dv.read_recording(path)


def test_a_mapping_round_trips_through_its_file(tmp_path):
    m = dv.Mapping()
    m.add_device("serial", "loop://", name="tracker", filters=[dv.Smooth(0.03)], baudrate=9600)
    m.bind(dv.HeadTracking(screen=dv.Screen.from_size(0.6, 0.34), eye="left"), device="tracker", id=0)
    m.bind(dv.CameraAction(rotate_speed=45, axes={0: "yaw", 1: "-pitch"}), device="pad*")
    m.bind(dv.MouseButton("right", modifiers="shift"), device="pad", kind="button", id=305)
    m.bind(dv.KeyAction("F5"), device="pad", id=306)
    path = m.save(tmp_path / "devices.json")
    again = dv.Mapping.load(path)
    assert again.to_dict() == m.to_dict()
    assert json.loads(path.read_text())["bindings"][1]["axes"] == {"0": "yaw", "1": "-pitch"}
    assert again.bindings[1].action.axes == {0: "yaw", 1: "-pitch"}
    assert again.bindings[1].matches(ev(device="pad2", id=0)) and not again.bindings[1].matches(ev(device="wand"))
    assert not again.bindings[2].matches(ev("button", device="pad", id=304))
    devs = again.open_devices(of.Scene())
    try:
        assert devs[0].wait_state("open", 5) and devs[0].baudrate == 9600 and devs[0].filters[0].tau == 0.03
    finally:
        again.close_devices()


def test_bad_mapping_files_are_refused_with_the_reason(tmp_path):
    path = tmp_path / "m.json"
    for text, message in [("{", "not JSON"), ('{"format": "x"}', "not a device mapping"),
                          ('{"format": "openflipper-device-mapping", "version": 9}', "version 9"),
                          ('{"format": "openflipper-device-mapping", "version": 1, "bindings": [{"action": "fly"}]}',
                           r"bindings\[0\]: action 'fly' is not one of"),
                          ('{"format": "openflipper-device-mapping", "version": 1, "bindings": '
                           '[{"action": "camera", "kind": "pose"}]}', "takes motion, axis events"),
                          ('{"format": "openflipper-device-mapping", "version": 1, "bindings": '
                           '[{"action": "camera", "warp": 9}]}', "unexpected keyword")]:
        path.write_text(text)
        with pytest.raises(of.FileFormatError, match=message):
            dv.Mapping.load(path)
        assert str(path) in str(pytest.raises(of.FileFormatError, dv.Mapping.load, path).value)


def test_a_plugin_adds_a_device_kind_and_an_action(tmp_path):
    src = tmp_path / "knob_plugin.py"
    src.write_text('''
import openflipper as of
from openflipper import devices as dv


class Knob(dv.InputDevice):
    kind = "knob-test"
    description = "a test knob"

    def read(self, timeout):
        import time
        time.sleep(min(timeout, 0.01))
        return [dv.DeviceEvent("axis", time.monotonic(), value=0.5)]


class Count(dv.Action):
    name = "count-test"
    kinds = ("axis",)

    def __init__(self, scale: float = 1.0):
        self.scale, self.total = scale, 0.0

    def handle(self, event):
        self.total += self.scale * event.value


class KnobPlugin(of.Plugin):
    name = "knob_test"
    interfaces = ("InputDevice",)

    def init(self):
        dv.register_kind(Knob)
        dv.register_action(Count)

    def shutdown(self):
        dv.unregister_kind("knob-test")
''')
    of.plugins.load(src)
    try:
        assert "knob_test" in of.plugins and "knob-test" in {k["kind"] for k in dv.kinds()}
        rec = [r for r in of.plugins.list() if r["name"] == "knob_test"][0]
        assert rec["interfaces"] == ["InputDevice"]
        action = dv.action_from_dict({"action": "count-test", "scale": 2.0})
        scene = of.Scene()
        m = dv.Mapping()
        m.bind(action, device="knob")
        m.attach(scene.view(32, 32))
        with dv.open("knob-test", name="knob", wait=5).attach(scene) as dev:
            while dev.counters.get("events", 0) < 3:
                time.sleep(0.01)
        scene.process_events()
        assert action.total >= 3.0 and action.total == 2.0 * 0.5 * dev.counters["events"]
    finally:
        dv.ACTIONS.pop("count-test", None)
        dv.unregister_kind("knob-test")
