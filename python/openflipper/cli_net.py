"""``openflipper keys`` (key pairs, trust file) and ``openflipper discover`` (who announces itself)."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

EXIT_OK, EXIT_ERROR = 0, 1


def _cmd_keys(args: argparse.Namespace) -> int:
    from .net import KeyFileError, Keys

    folder = Path(args.folder).expanduser()
    try:
        if args.trust or args.show:
            keys = Keys.load(folder)
        else:
            keys = Keys.create(folder, args.name)
            print(f"wrote {folder / (keys.name + '.key')} (public) and {folder / (keys.name + '.key_secret')} (secret)")
        for path in args.trust or ():
            keys.trust(path)
            print(f"trusting {Path(path).stem} from {path}")
    except (KeyFileError, OSError, ValueError) as exc:
        print(f"openflipper: error: {exc}", file=sys.stderr)
        return EXIT_ERROR
    print(f"key {keys.name}: fingerprint {keys.fingerprint}")
    print(f"trust file {folder / 'trusted.txt'}: " + ", ".join(sorted(keys.trusted.values())))
    return EXIT_OK


def _cmd_discover(args: argparse.Namespace) -> int:
    from .net import discover

    heard = discover(args.seconds, port=args.port, address=args.address)
    if args.json:
        print(json.dumps([{"name": h.name, "instance": h.instance, "endpoint": h.endpoint,
                           "fingerprint": h.fingerprint} for h in heard], indent=1))
    else:
        for h in heard:
            print(f"{h.name:24s} {h.endpoint:28s} key {h.fingerprint}  instance {h.instance[:8]}")
        print(f"{len(heard)} instance(s) heard in {args.seconds:g} s on {args.address}:{args.port}")
    return EXIT_OK


def add_parser(sub) -> None:
    from .net.discovery import BEACON_ADDRESS, BEACON_PORT

    p = sub.add_parser("keys", help="make a CURVE key pair and trust file for the network, or trust another key",
                       description="Without options: writes FOLDER/NAME.key, FOLDER/NAME.key_secret and "
                                   "FOLDER/trusted.txt (which trusts the new key). --trust adds other "
                                   "instances' public .key files to the trust file.")
    p.add_argument("folder", nargs="?", default=str(Path.home() / ".openflipper" / "keys"))
    p.add_argument("--name", default="openflipper", help="the key pair's name (default: openflipper)")
    p.add_argument("--trust", action="append", metavar="KEYFILE", help="a public .key file to trust")
    p.add_argument("--show", action="store_true", help="print the folder's key and trusted names")
    p.set_defaults(func=_cmd_keys)

    p = sub.add_parser("discover", help="list instances announcing themselves by UDP beacons")
    p.add_argument("--seconds", type=float, default=3.0)
    p.add_argument("--port", type=int, default=BEACON_PORT)
    p.add_argument("--address", default=BEACON_ADDRESS, help="broadcast address to listen on (default: loopback)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_cmd_discover)
