"""Joysticks and gamepads through python-evdev: the kernel event conversion on
recorded event streams in evemu-record's format (played at their original
timing), and a live uinput gamepad where the machine has /dev/uinput."""
from __future__ import annotations

import time

import numpy as np
import pytest

import openflipper as of
from waiting import wait_for

evdev = pytest.importorskip("evdev", reason="python-evdev is a dependency (scripts/requirements-dev.txt)")
from evdev import ecodes  # noqa: E402

# An Xbox 360 pad as the kernel's xpad driver describes it: sticks -32768..32767 with
# a flat zone of 128, triggers 0..255, the hat -1..1.
AXES = {ecodes.ABS_X: (-32768, 32767, 128), ecodes.ABS_Y: (-32768, 32767, 128), ecodes.ABS_Z: (0, 255, 0),
        ecodes.ABS_RX: (-32768, 32767, 128), ecodes.ABS_HAT0X: (-1, 1, 0)}
SESSION = [  # (seconds, type, code, value): what evemu-record writes after "Waiting for events"
    (0.000, ecodes.EV_ABS, ecodes.ABS_X, 16384), (0.000, ecodes.EV_ABS, ecodes.ABS_Y, -32768),
    (0.000, ecodes.EV_SYN, ecodes.SYN_REPORT, 0),
    (0.016, ecodes.EV_ABS, ecodes.ABS_X, 60), (0.016, ecodes.EV_SYN, ecodes.SYN_REPORT, 0),   # inside the flat zone
    (0.032, ecodes.EV_MSC, ecodes.MSC_SCAN, 589825), (0.032, ecodes.EV_KEY, ecodes.BTN_SOUTH, 1),
    (0.032, ecodes.EV_SYN, ecodes.SYN_REPORT, 0),
    (0.300, ecodes.EV_KEY, ecodes.BTN_SOUTH, 2),                                           # autorepeat
    (0.350, ecodes.EV_KEY, ecodes.BTN_SOUTH, 0), (0.350, ecodes.EV_ABS, ecodes.ABS_Z, 255),
    (0.350, ecodes.EV_ABS, ecodes.ABS_HAT0X, -1), (0.350, ecodes.EV_SYN, ecodes.SYN_REPORT, 0),
]


def write_evemu(path, name="Microsoft X-Box 360 pad", t0=1700000000.25, axes=AXES, session=SESSION, ids="0003 045e 028e 0114"):
    lines = ["# EVEMU 1.3", "# Kernel: 6.1.0-13-amd64", f"# Input device name: \"{name}\"", f"N: {name}",
             f"I: {ids}", "P: 00 00 00 00 00 00 00 00"]
    lines += [f"A: {code:02x} {lo} {hi} 16 {flat} 0" for code, (lo, hi, flat) in axes.items()]
    lines += ["#" * 32, "#      Waiting for events      #", "#" * 32]
    for t, typ, code, value in session:
        sec, usec = divmod(round((t0 + t) * 1e6), 1_000_000)
        lines.append(f"E: {sec}.{usec:06d} {typ:04x} {code:04x} {value}\t# comment")
    path.write_text("\n".join(lines) + "\n")
    return path


def normalized(code, value, axes=AXES):
    lo, hi, flat = axes[code]
    if abs(value - (lo + hi) / 2) <= flat:
        return 0.0
    return 2 * (value - lo) / (hi - lo) - 1


def test_a_recorded_gamepad_session_plays_back_at_its_timing(tmp_path):
    rec = write_evemu(tmp_path / "pad.evemu")
    name, axes, events = of.devices.read_evemu(str(rec))
    assert name == "Microsoft X-Box 360 pad" and axes[ecodes.ABS_X].flat == 128 and len(events) == len(SESSION)
    start = time.monotonic()
    with of.devices.open("evdev", f"evemu:{rec}", name="pad", wait=5) as dev:
        got = []
        while len(got) < 7:
            e = dev.get(5)
            assert e is not None, got
            got.append(e)
        took = time.monotonic() - start
        assert dev.counters.get("other") == 1                  # the MSC_SCAN
    expected = [("axis", ecodes.ABS_X, normalized(ecodes.ABS_X, 16384)), ("axis", ecodes.ABS_Y, -1.0),
                ("axis", ecodes.ABS_X, 0.0), ("button", ecodes.BTN_SOUTH, 1.0), ("button", ecodes.BTN_SOUTH, 0.0),
                ("axis", ecodes.ABS_Z, 1.0), ("axis", ecodes.ABS_HAT0X, -1.0)]
    assert [(e.kind, e.id, pytest.approx(e.value)) for e in got] == [(k, i, pytest.approx(v)) for k, i, v in expected]
    times = [e.time - got[0].time for e in got]
    np.testing.assert_allclose(times, [0, 0, 0.016, 0.032, 0.35, 0.35, 0.35], atol=1e-6)   # the kernel's clock
    arrival = np.array([e.received for e in got]) - got[0].received
    assert arrival[-1] >= 0.3 and took >= 0.3                  # played at its timing, not at once
    assert all(e.device == "pad" for e in got)


# The Wiimote as the kernel's hid-wiimote driver presents it (drivers/hid/hid-wiimote-modules.c):
# one input device for the buttons, one for the accelerometer (-500..500, flat 4), each
# opened on its own; a Bluetooth HID device 057e:0306.
WIIMOTE = "Nintendo Wii Remote"
WIIMOTE_ACCEL = {ecodes.ABS_RX: (-500, 500, 4), ecodes.ABS_RY: (-500, 500, 4), ecodes.ABS_RZ: (-500, 500, 4)}


def test_a_recorded_wiimote_plays_through_the_evdev_kind(tmp_path):
    buttons = write_evemu(tmp_path / "wiimote.evemu", WIIMOTE, axes={}, ids="0005 057e 0306 8600", session=[
        (0.00, ecodes.EV_KEY, ecodes.BTN_A, 1), (0.00, ecodes.EV_SYN, ecodes.SYN_REPORT, 0),
        (0.05, ecodes.EV_KEY, ecodes.BTN_A, 0), (0.05, ecodes.EV_KEY, ecodes.KEY_NEXT, 1),   # A up, "+" down
        (0.05, ecodes.EV_SYN, ecodes.SYN_REPORT, 0)])
    tilt = [(0.0, 0, 0, 98), (0.01, 250, -3, 98), (0.02, 500, -120, 20)]
    accel = write_evemu(tmp_path / "accel.evemu", WIIMOTE + " Accelerometer", axes=WIIMOTE_ACCEL,
                        ids="0005 057e 0306 8600",
                        session=[e for t, x, y, z in tilt for e in ((t, ecodes.EV_ABS, ecodes.ABS_RX, x),
                                 (t, ecodes.EV_ABS, ecodes.ABS_RY, y), (t, ecodes.EV_ABS, ecodes.ABS_RZ, z),
                                 (t, ecodes.EV_SYN, ecodes.SYN_REPORT, 0))])
    with of.devices.open("evdev", f"evemu:{buttons}", name="wiimote", wait=5) as pad, \
            of.devices.open("evdev", f"evemu:{accel}", name="wiimote_accel", wait=5) as acc:
        presses = [pad.get(5) for _ in range(3)]
        motion = [acc.get(5) for _ in range(9)]
    assert [(e.kind, e.id, e.value) for e in presses] == [("button", ecodes.BTN_A, 1.0), ("button", ecodes.BTN_A, 0.0),
                                                          ("button", ecodes.KEY_NEXT, 1.0)]
    expected = [(code, normalized(code, v, WIIMOTE_ACCEL)) for _, x, y, z in tilt
                for code, v in ((ecodes.ABS_RX, x), (ecodes.ABS_RY, y), (ecodes.ABS_RZ, z))]
    assert [(e.kind, e.device) for e in motion] == [("axis", "wiimote_accel")] * 9
    assert [(e.id, e.value) for e in motion] == [(c, pytest.approx(v, abs=1e-12)) for c, v in expected]
    assert motion[4].value == 0.0 and motion[6].value == 1.0       # -3 is inside the flat zone; 500 the stop


def test_a_file_that_is_no_evemu_recording_is_refused(tmp_path):
    bad = tmp_path / "bad.evemu"
    bad.write_text("this is not\na recording\n")
    with pytest.raises(of.FileFormatError, match="not an evemu recording"):
        of.devices.read_evemu(str(bad))
    dev = of.devices.open("evdev", f"evemu:{bad}", retry_interval=0.02)
    try:
        assert wait_for(lambda: dev.counters.get("errors", 0) >= 1) and dev.running   # logged, retried, never fatal
    finally:
        dev.close()


def test_a_live_uinput_gamepad_is_found_by_name_and_reconnected():
    caps = {ecodes.EV_KEY: [ecodes.BTN_SOUTH, ecodes.BTN_EAST],
            ecodes.EV_ABS: [(ecodes.ABS_X, evdev.AbsInfo(0, -100, 100, 0, 10, 0))]}
    try:
        pad = evdev.UInput(caps, name="openflipper test pad")
    except (OSError, evdev.UInputError) as exc:
        pytest.skip(f"no uinput device can be made on this machine ({exc}); the recorded-stream tests cover the conversion")
    dev = of.devices.open("evdev", "name:openflipper test pad", retry_interval=0.05, wait=5)
    try:
        pad.write(ecodes.EV_ABS, ecodes.ABS_X, 50)
        pad.write(ecodes.EV_KEY, ecodes.BTN_SOUTH, 1)
        pad.syn()
        a, b = dev.get(5), dev.get(5)
        assert (a.kind, a.value) == ("axis", pytest.approx(0.5)) and (b.kind, b.id, b.value) == ("button", ecodes.BTN_SOUTH, 1.0)
        pad.close()                                            # unplugged
        assert wait_for(lambda: dev.counters.get("disconnects", 0) >= 1)
        pad = evdev.UInput(caps, name="openflipper test pad")   # plugged back, another event number
        assert dev.wait_state("open", 5)
        pad.write(ecodes.EV_KEY, ecodes.BTN_EAST, 1)
        pad.syn()
        c = dev.get(5)
        assert c is not None and c.id == ecodes.BTN_EAST
    finally:
        dev.close()
        pad.close()
