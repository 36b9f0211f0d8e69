"""``openflipper keys`` (key pairs, trust file), ``openflipper discover`` (who announces itself),
and the network options of ``openflipper run`` and ``openflipper app``::

    openflipper app --serve [ADDRESS] [--keys DIR] [--role both] bunny.off
    openflipper run --connect tcp://127.0.0.1:5899 script.py       (or: run script.py --connect ...)

``--serve`` listens (127.0.0.1:5899 unless an address is given), ``--connect``
dials (repeatable); ``--keys`` is the key folder (default ~/.openflipper/keys),
``--role`` server / client / both, ``--accept-work`` serves peers'
``scene.network.map`` work, ``--discovery`` announces the instance by UDP
beacons. The script reaches the network as ``scene.network.active``.
"""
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


DEFAULT_SERVE = "127.0.0.1:5899"
DEFAULT_KEYS = str(Path.home() / ".openflipper" / "keys")
# Options taken out of `run SCRIPT ...` / `app ...` argument lists (up to a "--"): name -> takes a value
NET_OPTIONS = {"--serve": "optional", "--connect": "required", "--role": "required", "--keys": "required",
               "--net-name": "required", "--accept-work": None, "--discovery": None, "--wait-peers": "required",
               "--linger": "required"}


def add_network_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("network (synchronized instances; see README, Network)")
    g.add_argument("--serve", nargs="?", const=DEFAULT_SERVE, metavar="ADDRESS",
                   help=f"listen for peers (default {DEFAULT_SERVE}; loopback unless an address is given)")
    g.add_argument("--connect", action="append", metavar="ADDRESS", help="dial a peer (tcp://host:port; repeatable)")
    g.add_argument("--role", choices=["server", "client", "both"], default="both",
                   help="which way scene messages go (default both)")
    g.add_argument("--keys", metavar="DIR", help=f"CURVE key folder (default {DEFAULT_KEYS}; `openflipper keys`)")
    g.add_argument("--net-name", metavar="NAME", help="this instance's name for its peers (default host-pid)")
    g.add_argument("--accept-work", action="store_true", help="run peers' scene.network.map work")
    g.add_argument("--discovery", action="store_true", help="announce this instance by UDP beacons (loopback)")
    g.add_argument("--wait-peers", type=float, default=10.0, metavar="SECONDS",
                   help="run: wait this long for every --connect peer before the script (default 10)")
    g.add_argument("--linger", type=float, default=0.5, metavar="SECONDS",
                   help="run: keep processing network events this long after the script (default 0.5)")


def split_network_arguments(argv: list[str]) -> tuple[list[str], list[str]]:
    """(network options, the rest) of an argument list; a "--" ends the options taken out."""
    net, rest, i = [], [], 0
    while i < len(argv):
        a = argv[i]
        if a == "--":
            rest.extend(argv[i:])
            break
        name = a.split("=", 1)[0]
        if name in NET_OPTIONS:
            takes = NET_OPTIONS[name]
            if "=" not in a and takes is not None and i + 1 < len(argv) and (
                    takes == "required" or _looks_like_address(argv[i + 1])):
                a = f"{a}={argv[i + 1]}"
                i += 1
            elif "=" not in a and takes == "optional":
                a = f"{a}={DEFAULT_SERVE}"      # explicit: a parser must not take the next word as the address
            net.append(a)
        else:
            rest.append(a)
        i += 1
    return net, rest


def _looks_like_address(text: str) -> bool:
    """An --serve value: tcp://h:p, h:p or a port (not a file or script name)."""
    return "://" in text or text.isdigit() or (":" in text and text.rsplit(":", 1)[1].isdigit())


def network_kwargs(args: argparse.Namespace) -> dict | None:
    """scene.network.start's keyword arguments for the parsed network options; None without --serve / --connect."""
    if not args.serve and not args.connect:
        return None
    serve = int(args.serve) if isinstance(args.serve, str) and args.serve.isdigit() else args.serve  # a port
    kw = {"role": args.role, "keys": str(Path(args.keys or DEFAULT_KEYS).expanduser()),
          "bind": serve, "connect": list(args.connect or ()), "accept_work": args.accept_work}
    if args.net_name:
        kw["name"] = args.net_name
    if args.discovery:
        kw["discovery"] = True
    return kw


def parse_network_arguments(argv: list[str]) -> tuple[argparse.Namespace, list[str]]:
    """The network options in argv (parsed) and the other arguments."""
    net, rest = split_network_arguments(list(argv))
    p = argparse.ArgumentParser(prog="openflipper", add_help=False)
    add_network_arguments(p)
    return p.parse_args(net), rest


def start_network(scene, kw: dict, *, pump: bool = False):
    """Starts scene's network with kw (network_kwargs); with pump, the scene's event loop processes it."""
    net = scene.network.start(**kw)
    where = ", ".join(net.addresses) or "no address"
    print(f"openflipper: network {net.name} ({net.role}) listening on {where}"
          + (f", connecting to {', '.join(kw['connect'])}" if kw["connect"] else ""), file=sys.stderr, flush=True)
    if pump:
        net.pump()
    return net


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
