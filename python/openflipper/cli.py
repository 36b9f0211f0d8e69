"""The ``openflipper`` command line (also ``python -m openflipper``).

    openflipper info FILE...          counts and topology of each file
    openflipper convert IN OUT        load IN, save OUT (format from the extension)
    openflipper run SCRIPT [ARGS...]  batch mode: run a script on the default scene
                                      (--serve [ADDRESS], --connect ADDRESS: on the network)
    openflipper plugins               every plug-in, its interfaces and load status
    openflipper devices               input device kinds, devices found, monitor / record one
    openflipper batch SCRIPT FILES... -o OUTDIR   a script per file (process pool or Dask)
    openflipper keys DIR              a CURVE key pair and trust file for the network
    openflipper discover              instances announcing themselves by UDP beacons
"""
from __future__ import annotations

import argparse
import importlib
import importlib.util
import json
import sys
from typing import Sequence

EXIT_OK, EXIT_ERROR = 0, 1


def _fail(message: str) -> int:
    print(f"openflipper: error: {message}", file=sys.stderr)
    return EXIT_ERROR


def _cmd_info(args: argparse.Namespace) -> int:
    import openflipper as of

    status = EXIT_OK
    for path in args.files:
        scene = of.Scene()
        try:
            obj = scene.load(path, force_triangles=args.triangles)
        except (ValueError, OSError) as exc:
            status = _fail(str(exc))
            continue
        info = {"file": path, "type": obj.type_name, **obj.info()}
        if args.json:
            print(json.dumps(info))
        else:
            print(f"{path}: {obj.type_name}")
            for key, value in info.items():
                if key not in ("file", "type"):
                    print(f"  {key:22s} {value}")
    return status


def _cmd_convert(args: argparse.Namespace) -> int:
    import openflipper as of

    scene = of.Scene()
    try:
        obj = scene.load(args.input, force_triangles=args.triangles)
        scene.save(obj, args.output, binary=not args.ascii)
    except (ValueError, OSError) as exc:
        return _fail(str(exc))
    print(f"wrote {args.output} ({obj.type_name})")
    return EXIT_OK


def _cmd_run(args: argparse.Namespace) -> int:
    import openflipper as of

    from .cli_net import network_kwargs, parse_network_arguments

    # Network options after SCRIPT (up to a "--") are openflipper's too: `run S.py --connect tcp://...`.
    late, script_args = parse_network_arguments(args.args)
    defaults = vars(parse_network_arguments([])[0])
    for name, value in vars(late).items():
        if value != defaults[name]:
            setattr(args, name, [*(args.connect or ()), *value] if name == "connect" else value)
    of.plugins.configure(only=_names(args.plugins), disabled=_names(args.disable) or set(), batch_mode=True)
    scene = of.default_scene()
    net = None
    kw = network_kwargs(args)
    if kw is not None:
        from .cli_net import start_network

        try:
            net = start_network(scene, kw)
            if kw["connect"]:
                net.wait_for_peers(len(kw["connect"]), timeout=args.wait_peers)
        except (OSError, ValueError, TimeoutError, RuntimeError) as exc:
            if net is not None:
                net.stop()
            return _fail(f"network: {exc}")
    sys.argv = [args.script, *script_args]  # as `python SCRIPT ARGS` would set it
    try:
        scene.run_script(args.script, sys.argv)
    except FileNotFoundError as exc:
        return _fail(f"cannot open script: {exc.filename}")
    except SystemExit as exc:
        return int(exc.code or 0) if not isinstance(exc.code, str) else _fail(exc.code)
    except Exception:
        import traceback

        traceback.print_exc()
        return EXIT_ERROR
    finally:
        if net is not None and net.running:
            net.run(max(0.0, args.linger))   # what the script recorded leaves, late answers are applied
            net.stop()
    return EXIT_OK


def _names(text: str | None) -> set[str] | None:
    """A comma-separated plug-in list; "none" is the empty set, None (option absent) means all."""
    if text is None:
        return None
    return set() if text.strip() == "none" else {n.strip() for n in text.split(",") if n.strip()}


def _cmd_plugins(args: argparse.Namespace) -> int:
    import openflipper as of

    records = of.plugins.list()
    if args.json:
        print(json.dumps(records, indent=2))
        return EXIT_OK
    for r in sorted(records, key=lambda r: r["name"]):
        interfaces = ",".join(r["interfaces"]) or "-"
        batch = "batch" if r["batch_ok"] else "gui"
        line = f"{r['name']:22s} {r['language']:6s} {r['status']:8s} {batch:5s} {interfaces}"
        if r["reason"]:
            line += f"  ({r['reason']})"
        print(line)
        for problem in r.get("problems", []):
            print(f"{'':22s} warning: {problem}")
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="openflipper", description="Process and visualize geometric models.")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("info", help="print counts and topology of mesh / point-cloud files")
    p.add_argument("files", nargs="+")
    p.add_argument("--json", action="store_true", help="one JSON object per file")
    p.add_argument("--triangles", action="store_true", help="load polygon files as triangle meshes")
    p.set_defaults(func=_cmd_info)

    p = sub.add_parser("convert", help="convert between file formats")
    p.add_argument("input")
    p.add_argument("output")
    p.add_argument("--ascii", action="store_true", help="write ASCII where the format has both")
    p.add_argument("--triangles", action="store_true", help="triangulate polygon meshes")
    p.set_defaults(func=_cmd_convert)

    p = sub.add_parser("run", help="run a Python script in batch mode (no GUI)")
    p.add_argument("--plugins", metavar="NAMES",
                   help="load only these plug-ins (comma-separated; 'none' for none; the data types always load)")
    p.add_argument("--disable", metavar="NAMES", help="do not load these plug-ins (comma-separated)")
    from .cli_net import add_network_arguments

    add_network_arguments(p)
    p.add_argument("script")
    p.add_argument("args", nargs=argparse.REMAINDER)
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("plugins", help="list plug-ins with their interfaces and load status")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=_cmd_plugins)

    # Commands contributed by other modules, present once those modules exist.
    for module in ("cli_render", "cli_app", "cli_devices", "cli_batch", "cli_net"):
        if importlib.util.find_spec(f"openflipper.{module}") is not None:
            importlib.import_module(f"openflipper.{module}").add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["run"]:
        # The network options (cli_net.py) go before SCRIPT, wherever they were given (up to a "--"),
        # written --opt=value: `run --serve S.py` serves on the default address and runs S.py.
        from .cli_net import split_network_arguments

        net, rest = split_network_arguments(argv[1:])
        argv = ["run", *net, *rest]
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
