"""Sphinx extension: the plug-in reference, generated from the function registry at build time.

Every registered function (C++ and Python plug-ins alike) gets its signature, documentation and
parameter table from its specs, the same specs that drive ``scene.plugins.<plugin>.<function>``,
the CLI and the app's toolboxes, so the page cannot drift from the code.
"""
from __future__ import annotations

import re
from pathlib import Path


def _text(doc: str) -> str:
    """A registry doc string as reStructuredText: `x` stays code, markup characters are literal."""
    doc = re.sub(r"([*|\\])", r"\\\1", doc or "")
    return re.sub(r"(\w)_(\W|$)", r"\1\\_\2", doc)


def _default(p: dict) -> str:
    if p["required"]:
        return "required"
    return "``None``" if p["default"] is None else f"``{p['default']!r}``"


def plugin_pages() -> str:
    import openflipper as of
    from openflipper import _core

    of.plugins.ensure_loaded()
    infos = {p["name"]: p for p in of.plugins.list()}
    by_plugin: dict[str, list[dict]] = {}
    for f in _core.functions():
        by_plugin.setdefault(f["plugin"], []).append(f)
    out = ["Plug-in functions", "=================", "",
           "Generated from the function registry when these pages were built: every function is called as",
           "``scene.plugins.<plugin>.<function>(...)``; scene-changing ones are recorded in the script log.", ""]
    for plugin in sorted(by_plugin):
        info = infos.get(plugin, {})
        out += [plugin, "-" * len(plugin), "", _text(info.get("description", "")), "",
                f"Interfaces: {', '.join(info.get('interfaces', [])) or 'none'}; written in {info.get('language', '?')}.", ""]
        for f in sorted(by_plugin[plugin], key=lambda f: f["name"]):
            params = ", ".join(p["name"] if p["required"] else f"{p['name']}={p['default']!r}" for p in f["params"])
            out += [f".. py:function:: scene.plugins.{plugin}.{f['name']}({params})", ""]
            out += ["   " + _text(f["doc"]), ""]
            if not f["changes_scene"]:
                out += ["   A query: not recorded.", ""]
            if f["params"]:
                out += ["   .. list-table::", "      :header-rows: 1", "",
                        "      * - parameter", "        - type", "        - default", "        - meaning"]
                for p in f["params"]:
                    extra = []
                    if p["min"] is not None or p["max"] is not None:
                        extra.append(f"range [{p['min']}, {p['max']}]")
                    if p["choices"]:
                        extra.append("one of " + ", ".join(f"``{c}``" for c in p["choices"]))
                    meaning = _text(p["doc"]) + (f" ({'; '.join(extra)})" if extra else "")
                    out += [f"      * - ``{p['name']}``", f"        - {p['type']}", f"        - {_default(p)}",
                            f"        - {meaning or '-'}"]
                out.append("")
    return "\n".join(out) + "\n"


def _write(app) -> None:
    target = Path(app.srcdir) / "_generated" / "plugins.rst"
    target.parent.mkdir(exist_ok=True)
    text = plugin_pages()
    if not target.exists() or target.read_text() != text:   # unchanged pages stay unchanged (no rebuild)
        target.write_text(text)


def setup(app):
    app.connect("builder-inited", _write)
    return {"parallel_read_safe": True, "version": "1"}
