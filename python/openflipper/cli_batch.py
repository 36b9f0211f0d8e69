"""``openflipper batch SCRIPT FILES... -o OUTDIR``: a script per file, in parallel, resumable."""
from __future__ import annotations

import argparse
import json
import sys

EXIT_OK, EXIT_ERROR = 0, 1


def _cmd_batch(args: argparse.Namespace) -> int:
    from .batch import run_batch

    plugins = None if args.plugins is None else {n.strip() for n in args.plugins.split(",") if n.strip()}
    try:
        summary = run_batch(args.script, args.files, args.output, workers=args.workers, scheduler=args.scheduler,
                            args=args.args or (), threads=args.threads, plugins=plugins,
                            progress=False if args.quiet else None, force=args.force)
    except (FileNotFoundError, IsADirectoryError) as exc:
        print(f"openflipper: error: {exc}", file=sys.stderr)
        return EXIT_ERROR
    if args.json:
        print(json.dumps(summary.to_dict(), indent=1))
    else:
        print(summary.table())
    return EXIT_ERROR if summary.failed else EXIT_OK


def add_parser(sub) -> None:
    p = sub.add_parser("batch", help="run a script on each of many files (local processes or a Dask cluster)",
                       description="Runs SCRIPT once per file in a fresh scene, with `scene`, `of`, `argv`, "
                                   "`input_path` and `output_dir` bound; files the script writes into "
                                   "`output_dir` land in OUTDIR/<file name>/ once it succeeds. A failing file "
                                   "does not stop the others; a rerun skips files whose outputs are complete.")
    p.add_argument("script")
    p.add_argument("files", nargs="+")
    p.add_argument("-o", "--output", required=True, metavar="OUTDIR")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N", help="local worker processes (default: the CPU count)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="a Dask distributed scheduler, e.g. tcp://host:8786")
    p.add_argument("--threads", type=int, metavar="N", help="kernel threads per worker (default: CPUs / workers)")
    p.add_argument("--plugins", metavar="NAMES", help="load only these plug-ins in the workers (comma-separated)")
    p.add_argument("--arg", dest="args", action="append", metavar="ARG", help="an extra argv entry for the script")
    p.add_argument("--force", action="store_true", help="rerun files whose outputs are complete")
    p.add_argument("--json", action="store_true", help="print the summary as JSON instead of a table")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_batch)
