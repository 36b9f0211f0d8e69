"""``openflipper app [FILE...] [--script S.py] [--serve [ADDRESS]] [--connect ADDRESS] [-- ARGS]``:
the desktop app in this process, with openflipper-app's options (``openflipper app --help``)
and the network's (``--serve``, ``--connect``, ``--role``, ``--keys``, ...; see cli_net.py):
the app's scene is on the network from the start, its events processed by the app's event loop."""
from __future__ import annotations

import argparse
import sys


def add_parser(subparsers) -> argparse.ArgumentParser:
    # Every token goes to the app's own parser: a prefix character no argument
    # can start with (NUL) keeps this subparser from taking options itself.
    p = subparsers.add_parser("app", help="start the desktop app (Qt 6); see openflipper app --help",
                              add_help=False, prefix_chars="\0")
    p.add_argument("app_args", nargs=argparse.REMAINDER)
    p.set_defaults(func=run)
    return p


def app_network(app_args: list[str]) -> tuple[dict | None, list[str]]:
    """(scene.network.start's keyword arguments or None, the app's own arguments) of `openflipper app`'s arguments."""
    from .cli_net import network_kwargs, parse_network_arguments

    net_args, rest = parse_network_arguments(app_args)
    return network_kwargs(net_args), rest


def run(args: argparse.Namespace) -> int:
    from .app import main

    own = args.app_args[:args.app_args.index("--")] if "--" in args.app_args else args.app_args
    if "-h" in own or "--help" in own:
        from .cli_net import add_network_arguments

        p = argparse.ArgumentParser(prog="openflipper app", add_help=False, usage=argparse.SUPPRESS)
        add_network_arguments(p)
        print(p.format_help().strip() + "\n")
    try:
        kw, rest = app_network(args.app_args)
    except SystemExit as exc:   # a malformed network option: argparse said why
        return int(exc.code or 0)
    net = None
    if kw is not None:
        import openflipper as of

        from .cli_net import start_network

        try:
            net = start_network(of.default_scene(), kw, pump=True)
        except (OSError, ValueError, RuntimeError) as exc:
            print(f"openflipper: error: network: {exc}", file=sys.stderr)
            return 1
    try:
        return main(rest)
    finally:
        if net is not None:
            net.stop()
