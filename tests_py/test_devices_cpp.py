"""Device kinds from C++ plug-ins (cpp/core/input_device.h): listed with the Python
kinds, run by the same device thread, and their events on the bus as of::DeviceEvent."""
from __future__ import annotations

import subprocess
import sys

import pytest

import openflipper as of
from openflipper.devices.cpp_kinds import CppInputDevice


def test_a_cpp_kind_is_listed_with_the_python_kinds():
    listed = {k["kind"]: k for k in of.devices.kinds()}
    assert {"spacenav", "serial", "evdev", "replay", "virtual"} <= set(listed)
    cls = of.devices.kind("spacenav")
    assert issubclass(cls, CppInputDevice) and cls.plugin == "device_spacenav"
    assert listed["spacenav"]["available"] and listed["spacenav"]["description"] == cls.description
    plugin = next(p for p in of.plugins.list() if p["name"] == "device_spacenav")
    assert "InputDevice" in plugin["interfaces"] and not plugin.get("problems")


def test_a_cpp_kinds_options_are_checked_by_its_driver():
    with pytest.raises(ValueError, match="unknown option 'bogus'"):
        of.devices.create("spacenav", "", bogus=1)
    with pytest.raises(ValueError, match="full_scale must be > 0"):
        of.devices.create("spacenav", "", full_scale=-1.0)
    dev = of.devices.create("spacenav", "/nonexistent.sock", name="sn", full_scale=200, retry_interval=0.01)
    assert dev.name == "sn" and dev.retry_interval == 0.01 and dev.properties["full_scale"] == 200.0
    assert dev.full_scale == 200.0 and dev.state == "closed"
    with pytest.raises(AttributeError):
        dev.no_such_property  # noqa: B018


@pytest.mark.parametrize("event", [
    of.devices.DeviceEvent("pose", 12.5, "tracker", 2, position=(0.1, 0.2, 0.3), orientation=(1.0, 0.0, 0.0, 0.0)),
    of.devices.DeviceEvent("motion", 1.0, "mouse", 0, position=(0.5, -1.0, 0.0), orientation=(0.0, 0.25, -0.5)),
    of.devices.DeviceEvent("button", 3.0, "pad", 7, value=1.0),
])
def test_events_cross_the_bus_as_the_cpp_struct_unchanged(event):
    scene = of.Scene()
    got = []
    of.devices.subscribe(scene, got.append)
    dev = of.devices.VirtualDevice(name=event.device).attach(scene)
    dev.emit(event.with_(received=42.0))
    assert got == [] and scene.process_events() == 1
    assert got == [event] and got[0].received == 42.0 and type(got[0]) is of.devices.DeviceEvent


def test_openflipper_devices_lists_the_cpp_kind():
    out = subprocess.run([sys.executable, "-m", "openflipper", "devices"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0 and "spacenav" in out.stdout, out.stderr
