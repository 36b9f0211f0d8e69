"""A peer instance for the network tests, run as a subprocess (loopback only, ends by itself).

    python net_peer.py KEYDIR NAME SERVER_ADDRESS SECONDS

Connects to SERVER_ADDRESS, shares a view whose camera orbits a little
every 20 ms, and prints one JSON line every 0.2 s: its peers and how many
views it sent and received. Exits after SECONDS at the latest.
"""
from __future__ import annotations

import json
import sys
import time

import openflipper as of


def main() -> int:
    keydir, name, server, seconds = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    scene = of.Scene()
    net = scene.network.start(role="both", connect=[server], keys=keydir, name=name, heartbeat_s=0.2, timeout_s=1.0)
    view = scene.view(64, 48)
    shared = net.share_view(view, follow=False, max_rate=100)
    end = time.monotonic() + seconds
    next_report = 0.0
    try:
        while time.monotonic() < end:
            view.camera.orbit(1.0, 0.0)
            net.process_events(timeout=0.02)
            if time.monotonic() >= next_report:
                print(json.dumps({"peers": [p.name for p in net.peers], "sent": shared.sent,
                                  "received": shared.received}), flush=True)
                next_report = time.monotonic() + 0.2
    finally:
        net.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
