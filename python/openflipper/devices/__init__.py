"""Input devices: trackers, 3D mice, joysticks and gamepads, mapped to mouse and
keys or straight to actions (camera, objects, head-tracked projection).

    import openflipper as of
    dev = of.devices.open("serial", "/dev/ttyUSB0", name="tracker")   # its own thread; reconnects
    dev.attach(scene)                                                 # events on the scene's bus
    m = of.devices.Mapping()
    m.bind(of.devices.HeadTracking(screen=of.devices.Screen.from_size(0.52, 0.32)), device="tracker", id=0)
    m.attach(view)
    while True:
        scene.process_events()                                        # the app's event loop does this
        view.snapshot()

Kinds: "serial" (pyserial, a line protocol with checksums), "spacenav"
(libspnav / spacenavd, a C++ plug-in: cpp_kinds.py), "evdev" (python-evdev: joysticks, gamepads, the
Wiimote; evemu recordings), "replay" (a recording), "virtual" (pushed from
Python). ``of.devices.listing()`` (``openflipper devices``) lists them with
the devices found on this machine.
"""
from __future__ import annotations

from .action import ACTIONS, Action, action_from_dict, register_action
from .camera_actions import CameraAction, ObjectAction
from .device import DeviceError, DeviceInfo, DeviceLost, DeviceUnavailable, InputDevice, VirtualDevice
from .events import EVENT_NAME, KINDS, DeviceEvent
from .evdev_device import EvdevDevice, read_evemu
from .filters import DeadZone, Gain, Smooth, filter_from_dict
from .head_tracking import HeadTracking, MarkerAttach, Screen, eye_positions
from .mapping import Binding, DeviceSpec, Mapping
from .pointer import KeyAction, MouseButton, MouseMove, WheelAction, view_pointer
from .recording import Recorder, ReplayDevice, read_recording, record, write_recording
from .registry import close_all, create, discover, kind, kinds, listing, open, open_devices, register_kind, unregister_kind
from .serial_tracker import SerialTracker, format_axis, format_button, format_pose, parse_line

register_kind(VirtualDevice)


def __getattr__(name: str):
    if name == "SpaceNavigator":  # a C++ kind: its class exists once plug-ins load
        return kind("spacenav")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def subscribe(scene, fn, device: str | None = None, kind: str | None = None) -> int:
    """Calls fn(DeviceEvent) for each device event on the scene's bus (optionally one
    device's, one kind's); returns the subscription id for ``scene.unsubscribe``."""

    def on_event(d: dict) -> None:
        e = d.get("payload")
        if isinstance(e, DeviceEvent) and (device is None or e.device == device) and (kind is None or e.kind == kind):
            fn(e)

    return scene.subscribe(EVENT_NAME, on_event)


__all__ = [
    "ACTIONS", "Action", "Binding", "CameraAction", "DeadZone", "DeviceError", "DeviceEvent", "DeviceInfo",
    "DeviceLost", "DeviceSpec", "DeviceUnavailable", "EVENT_NAME", "EvdevDevice", "Gain", "HeadTracking",
    "InputDevice", "KINDS", "KeyAction", "Mapping", "MarkerAttach", "MouseButton", "MouseMove", "ObjectAction",
    "Recorder", "ReplayDevice", "Screen", "SerialTracker", "Smooth", "VirtualDevice",
    "WheelAction", "action_from_dict", "close_all", "create", "discover", "eye_positions", "filter_from_dict",
    "format_axis", "format_button", "format_pose", "kind", "kinds", "listing", "open", "open_devices", "parse_line",
    "read_evemu", "read_recording", "record", "register_action", "register_kind", "subscribe",
    "unregister_kind", "view_pointer", "write_recording",
]
