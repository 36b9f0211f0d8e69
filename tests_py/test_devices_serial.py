"""The serial tracker: its line protocol through pyserial's loop:// port and
a pseudo-terminal pair, checksums, garbage and partial lines, fuzzing (random
lines never stop the device thread), and a port that vanishes and comes back."""
from __future__ import annotations

import os
import random

import numpy as np
import pytest

import openflipper as of
from waiting import wait_for

serial = pytest.importorskip("serial", reason="pyserial is a dependency (scripts/requirements-dev.txt)")


def xor_checksum(body: str) -> str:
    c = 0
    for ch in body.encode():
        c ^= ch
    return f"{c:02X}"


def line(body: str) -> bytes:
    return f"{body}*{xor_checksum(body)}\n".encode()


def test_parse_line_reads_the_documented_records():
    e = of.devices.parse_line(line("P 1.5 2 0.1 0.2 0.3 2 0 0 0")[:-1], "t")
    assert (e.kind, e.time, e.id, e.position, e.orientation) == ("pose", 1.5, 2, (0.1, 0.2, 0.3), (1.0, 0.0, 0.0, 0.0))
    b = of.devices.parse_line(line("B 2 7 1")[:-1])
    assert (b.kind, b.id, b.pressed) == ("button", 7, True)
    a = of.devices.parse_line(line("A 3 1 -0.25")[:-1])
    assert (a.kind, a.id, a.value) == ("axis", 1, -0.25)
    assert of.devices.format_button(12.5, 0, True) == line("B 12.500000 0 1").decode()
    for bad, counter in [(b"P 1 2 3*00", "checksum"), (b"B 1 2 1", "checksum"), (line("Q 1 2")[:-1], "garbage"),
                         (line("B 1 2")[:-1], "garbage"), (line("P 1 0 0 0 0 0 0 0 0")[:-1], "garbage"),
                         (line("A x 1 0.5")[:-1], "garbage"), (b"\xff\xfe*00", "garbage"), (line("A 1 1 nan")[:-1], "garbage")]:
        with pytest.raises(ValueError) as info:
            of.devices.parse_line(bad)
        assert info.value.counter == counter, bad


def test_poses_and_buttons_through_loop_url():
    with of.devices.open("serial", "loop://", name="tracker", wait=5) as dev:
        poses = [(0.01 * i, (0.1 * i, 1.2, -0.4), (np.cos(0.05 * i), 0, np.sin(0.05 * i), 0)) for i in range(50)]
        for t, p, q in poses:
            dev.port.write(of.devices.format_pose(t, 3, p, q).encode())
        dev.port.write(of.devices.format_button(0.6, 1, True).encode() + of.devices.format_axis(0.61, 2, 0.5).encode())
        got = [dev.get(5) for _ in range(52)]
    assert all(e is not None for e in got)
    for e, (t, p, q) in zip(got[:50], poses):
        assert e.kind == "pose" and e.device == "tracker" and e.id == 3 and e.time == pytest.approx(t)
        np.testing.assert_allclose(e.position, p, atol=1e-6)
        np.testing.assert_allclose(e.orientation, q, atol=1e-6)
        assert e.received > 0
    assert got[50].pressed and got[51].value == pytest.approx(0.5)
    assert dev.counters.get("events") == 52 and not dev.counters.get("garbage")


def test_garbage_partial_lines_and_bad_checksums_are_counted_and_skipped():
    with of.devices.open("serial", "loop://", wait=5, max_line=120) as dev:
        good = line("B 1 1 1")
        dev.port.write(b"0.3 0.4*7F\n")                          # the tail of a line sent before we connected
        dev.port.write(good)
        dev.port.write(b"hello world\n" + line("X 1 2 3") + b"P 1 2*00\n" + good)
        dev.port.write(b"B 1 1 1*" + b"9" * 300 + b"\n" + good)   # far too long
        dev.port.write(b"A 1 1 0.5")                               # no end yet ...
        assert wait_for(lambda: dev.counters.get("events", 0) == 3)
        dev.port.write(b"*" + xor_checksum("A 1 1 0.5").encode() + b"\n")   # ... here it is
        assert wait_for(lambda: dev.counters.get("events", 0) == 4)
        c = dev.counters
    assert c["partial"] == 2 and c["garbage"] == 1 and c["checksum"] == 2, c   # "hello world" has no checksum
    assert dev.state == "closed"


def test_random_lines_never_stop_the_device_thread():
    rng = random.Random(1234)
    alphabet = b"PBA*0123456789abcdefABCDEF .-+e\r\t\x00\xff"
    with of.devices.open("serial", "loop://", wait=5) as dev:
        valid = 0
        for i in range(400):
            junk = bytes(rng.choice(alphabet) for _ in range(rng.randrange(0, 90)))
            if rng.random() < 0.3:
                junk = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 60)))
            dev.port.write(junk + b"\n")
            if i % 4 == 0:
                dev.port.write(of.devices.format_pose(i, 0, (i, 0, 0), (1, 0, 0, 0)).encode())
                valid += 1
        dev.port.write(of.devices.format_button(999, 9, True).encode())
        assert wait_for(lambda: dev.counters.get("events", 0) >= valid + 1, 20)
        assert dev.running and dev.state == "open"
        events = dev.drain()
        c = dev.counters
    poses = [e for e in events if e.kind == "pose"]
    assert len(poses) == valid and [e.position[0] for e in poses] == [float(i) for i in range(0, 400, 4)]
    assert events[-1].kind == "button" and events[-1].id == 9
    assert c.get("garbage", 0) + c.get("checksum", 0) + c.get("partial", 0) >= 350
    assert not c.get("errors")


def pty_pair():
    master, slave = os.openpty()
    return master, slave, os.ttyname(slave)


def test_a_pseudo_terminal_that_vanishes_is_reconnected(tmp_path):
    link = tmp_path / "ttyTRACKER"                       # as udev's /dev/serial/by-id links
    master, slave, name = pty_pair()
    link.symlink_to(name)
    dev = of.devices.open("serial", str(link), name="tracker", retry_interval=0.05, wait=5)
    try:
        os.close(slave)
        os.write(master, of.devices.format_button(1.0, 4, True).encode())
        first = dev.get(5)
        assert first is not None and first.id == 4
        os.close(master)                                  # unplugged
        assert wait_for(lambda: dev.counters.get("disconnects", 0) == 1)
        master, slave, name = pty_pair()                  # plugged back (another pts number)
        link.unlink()
        link.symlink_to(name)
        assert dev.wait_state("open", 10)
        os.close(slave)
        os.write(master, of.devices.format_button(2.0, 5, False).encode())
        again = dev.get(5)
        assert again is not None and again.id == 5 and not again.pressed
        assert dev.counters["connects"] == 2
    finally:
        dev.close()
        os.close(master)


def test_a_port_that_is_not_there_is_retried_not_fatal(tmp_path):
    dev = of.devices.open("serial", str(tmp_path / "nothing"), retry_interval=0.02)
    try:
        with pytest.raises(of.devices.DeviceUnavailable, match="not connected"):
            dev.open(wait=0.2)
        assert dev.running and dev.state == "connecting" and "nothing" in dev.last_error
    finally:
        dev.close()
    assert not dev.running
