"""``openflipper render FILE... -o out.png --size WxH --renderer R --draw-mode M --view V``."""
from __future__ import annotations

import argparse
import sys


class _HelpWithChoices(argparse.HelpFormatter):
    """The help ends with the renderers, draw modes and post-processors the loaded plug-ins offer
    (listed only when help is shown: loading the plug-ins costs time every other command saves)."""

    def format_help(self) -> str:
        import textwrap

        from openflipper import _core
        from openflipper.plugin_manager import plugins

        plugins.ensure_loaded()
        lists = [("renderers", _core.renderer_names()), ("draw modes (combine with '+')", _core.draw_mode_names()),
                 ("post-processors (--post, in order)", _core.post_processor_names())]
        text = "".join(f"\n{title}:\n" + textwrap.fill(", ".join(names), 78, initial_indent="  ", subsequent_indent="  ") + "\n"
                       for title, names in lists)
        return super().format_help() + text


def add_parser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser("render", help="render files to a PNG (headless)", formatter_class=_HelpWithChoices)
    p.add_argument("files", nargs="+", help="mesh or point-cloud files")
    p.add_argument("-o", "--output", required=True, help="PNG file to write")
    p.add_argument("--size", default="800x600", help="WxH in pixels (default 800x600)")
    p.add_argument("--renderer", default="shaded", help="renderer plug-in (default shaded)")
    p.add_argument("--draw-mode", default="smooth", help="draw mode(s), e.g. smooth or flat+wireframe")
    p.add_argument("--view", default="front", choices=["front", "back", "left", "right", "top", "bottom", "iso"],
                   help="view direction before view-all (default front)")
    p.add_argument("--post", default="", help="comma-separated post-processors, e.g. sobel")
    p.add_argument("--samples", type=int, default=0, help="MSAA samples (default 0)")
    p.add_argument("--orthographic", action="store_true", help="orthographic projection")
    p.set_defaults(func=run)
    return p


_DIRECTIONS = {"front": ((0, 0, 1), (0, 1, 0)), "back": ((0, 0, -1), (0, 1, 0)), "left": ((-1, 0, 0), (0, 1, 0)),
               "right": ((1, 0, 0), (0, 1, 0)), "top": ((0, 1, 0), (0, 0, -1)), "bottom": ((0, -1, 0), (0, 0, 1)),
               "iso": ((1, 1, 1), (0, 1, 0))}


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise ValueError(f"--size must be WxH (e.g. 800x600), got {text!r}") from None
    return w, h


def run(args) -> int:
    import openflipper as of
    from openflipper import _core

    try:
        w, h = _size(args.size)
        scene = of.Scene()
        for f in args.files:
            scene.load(f)
        view = scene.view(w, h, samples=args.samples)
        view.renderer = args.renderer
        view.draw_mode = args.draw_mode
        if args.post:
            view.post_processors = [p for p in args.post.split(",") if p]
        d, up = _DIRECTIONS[args.view]
        view.camera.look_at(d, (0, 0, 0), up)
        if args.orthographic:
            view.camera.orthographic()
        view.camera.view_all()
        _core.write_png(args.output, view.snapshot())
    except (ValueError, OSError, RuntimeError) as exc:
        print(f"openflipper render: {exc}", file=sys.stderr)
        return 2
    return 0
