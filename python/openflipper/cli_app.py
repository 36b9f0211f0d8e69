"""``openflipper app [FILE...] [--script S.py] [-- ARGS]``: the desktop app in this
process, with openflipper-app's options (``openflipper app --help``)."""
from __future__ import annotations

import argparse


def add_parser(subparsers) -> argparse.ArgumentParser:
    # Every token goes to the app's own parser: a prefix character no argument
    # can start with (NUL) keeps this subparser from taking options itself.
    p = subparsers.add_parser("app", help="start the desktop app (Qt 6); see openflipper app --help",
                              add_help=False, prefix_chars="\0")
    p.add_argument("app_args", nargs=argparse.REMAINDER)
    p.set_defaults(func=run)
    return p


def run(args: argparse.Namespace) -> int:
    from .app import main

    return main(args.app_args)
