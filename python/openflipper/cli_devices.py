"""``openflipper devices``: the device kinds, the devices found on this machine
and the ones open; ``monitor`` prints a device's events, ``record`` saves them
for replay (kind "replay").

    openflipper devices [--json]
    openflipper devices monitor serial /dev/ttyUSB0 --seconds 10
    openflipper devices record spacenav "" -o session.jsonl --seconds 30
"""
from __future__ import annotations

import argparse
import json
import sys
import time


def add_parser(sub) -> None:
    p = sub.add_parser("devices", help="list input devices; monitor or record one")
    p.add_argument("action", nargs="?", default="list", choices=["list", "monitor", "record"])
    p.add_argument("kind", nargs="?", help="device kind (monitor, record): serial, spacenav, evdev, replay ...")
    p.add_argument("address", nargs="?", default="", help="its address (port, socket, event device, file)")
    p.add_argument("--json", action="store_true", help="list: one JSON document")
    p.add_argument("--seconds", type=float, default=10.0, help="monitor / record for this long (default 10)")
    p.add_argument("-o", "--output", help="record: the recording to write")
    p.set_defaults(func=_cmd_devices)


def _cmd_devices(args: argparse.Namespace) -> int:
    from . import devices

    if args.action == "list":
        listing = devices.listing()
        if args.json:
            print(json.dumps(listing, indent=2))
            return 0
        print("kinds:")
        for k in listing["kinds"]:
            state = "available" if k["available"] else f"unavailable: {k['reason']}"
            print(f"  {k['kind']:10s} {k['description']} ({state})")
        print("found on this machine:" if listing["discovered"] else "found on this machine: none")
        for d in listing["discovered"]:
            print(f"  {d['kind']:10s} {d['address']}  {d['name']}{'  (' + d['detail'] + ')' if d['detail'] else ''}")
        for d in listing["open"]:
            print(f"  open: {d['name']} {d['state']} {d['counters']}")
        return 0
    if not args.kind:
        print(f"openflipper devices {args.action}: give a device kind and address", file=sys.stderr)
        return 2
    if args.action == "record" and not args.output:
        print("openflipper devices record: give the recording's file with -o", file=sys.stderr)
        return 2
    try:
        dev = devices.create(args.kind, args.address)
        recorder = dev.record(args.output) if args.action == "record" else None  # before the first event
        dev.open()
    except (devices.DeviceError, ValueError, OSError) as exc:
        print(f"openflipper: error: {exc}", file=sys.stderr)
        return 1
    end = time.monotonic() + args.seconds
    try:
        while time.monotonic() < end:
            e = dev.get(min(0.2, max(0.0, end - time.monotonic())))
            if e is not None and recorder is None:
                print(json.dumps(e.to_dict()), flush=True)
    except KeyboardInterrupt:
        pass
    finally:
        if recorder is not None:
            path = recorder.stop()
            print(f"wrote {recorder.count} events to {path}")
        dev.close()
        if dev.counters:
            print(f"{dev.name}: {dev.state}, {dev.counters}" + (f", last error: {dev.last_error}" if dev.last_error else ""),
                  file=sys.stderr)
    return 0
