"""Reading the script log back: its lines, parsed (never run) into commands.

``scene.script_log()`` renders each recorded command as one Python line
(``cpp/core/command_script.h`` lists the forms). ``scene.replay`` reads
such lines with Python's ``ast`` against that fixed grammar, whose only
values are literals: numbers, strings, True/False/None, lists, tuples,
dicts, ``float('nan')``, ``scene.object(N)``, ``of.array(...)`` and
``of.Update.X``. Anything else (an import, a call of something that is not
a registered plug-in function, an attribute the recorder does not write)
is refused with :class:`ScriptLogError`, naming the line and the reason,
before any line runs. The commands are then interpreted by the C++
replayer; ``openflipper run`` is the way to run a Python script.

A line's trailing ``# creates scene.object(N)`` names the objects it
added (the replay maps them to the ones it creates). In a line written by
hand without it, a load or an add creates the next id.
"""
from __future__ import annotations

import ast
import base64
import io
import json
import math
import re
import tokenize
from typing import Any, Iterable

from . import _core

_SCENE_CALLS = {"load", "add", "remove", "clear", "set_parent", "undo", "redo", "backup"}
_CREATES = re.compile(r"#\s*creates\s+(scene\.object\(\d+\)(\s*,\s*scene\.object\(\d+\))*)\s*$")


class ScriptLogError(ValueError):
    """A script-log line that is not one of the recorder's forms (nothing was run)."""

    def __init__(self, number: int, line: str, reason: str):
        shown = line if len(line) <= 120 else line[:117] + "..."
        super().__init__(f"script line {number}: {reason}: {shown}")
        self.number, self.line, self.reason = number, line, reason


class _Refused(Exception):
    pass


class _Object:
    def __init__(self, id: int):
        self.id = id


class _Array:
    def __init__(self, encoded: dict):
        self.encoded = encoded


def _text(node: ast.AST) -> str:
    try:
        return ast.unparse(node)[:80]
    except Exception:  # a node unparse cannot print: say what kind it is
        return type(node).__name__


def _is_name(node: ast.AST, name: str) -> bool:
    return isinstance(node, ast.Name) and node.id == name


def _is_attr(node: ast.AST, base: str, attr: str | None = None) -> bool:
    return isinstance(node, ast.Attribute) and _is_name(node.value, base) and (attr is None or node.attr == attr)


def _object_ref(node: ast.AST) -> int | None:
    """N for ``scene.object(N)``, else None."""
    if (isinstance(node, ast.Call) and _is_attr(node.func, "scene", "object") and len(node.args) == 1 and not node.keywords
            and isinstance(node.args[0], ast.Constant) and type(node.args[0].value) is int):
        return node.args[0].value
    return None


def _literal(node: ast.AST) -> Any:
    """The value of a literal of the grammar; _Refused for anything else."""
    if isinstance(node, ast.Constant):
        if node.value is None or type(node.value) in (bool, int, float, str):
            return node.value
        raise _Refused(f"{type(node.value).__name__} literals are not recorded values")
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        v = _literal(node.operand)
        if type(v) in (int, float):
            return -v if isinstance(node.op, ast.USub) else v
    if isinstance(node, (ast.List, ast.Tuple)):
        return [_literal(e) for e in node.elts]
    if isinstance(node, ast.Dict):
        if any(k is None for k in node.keys):
            raise _Refused("** in a dict is not a recorded value")
        out = {}
        for k, v in zip(node.keys, node.values):
            key = _literal(k)
            if type(key) is not str:
                raise _Refused(f"dict keys are str, got {_text(k)}")
            out[key] = _literal(v)
        return out
    if isinstance(node, ast.Call) and _is_name(node.func, "float") and len(node.args) == 1 and not node.keywords:
        arg = node.args[0]
        if isinstance(arg, ast.Constant) and arg.value in ("nan", "inf", "-inf"):
            return float(arg.value)
    ref = _object_ref(node)
    if ref is not None:
        return _Object(ref)
    if isinstance(node, ast.Call) and _is_attr(node.func, "of", "array") and not node.keywords and len(node.args) in (3, 4):
        args = [_literal(a) for a in node.args]
        if len(args) == 3:
            args.insert(2, "base64")
        dtype, shape, encoding, data = args
        if type(dtype) is not str or type(encoding) is not str or not isinstance(shape, list) or not all(type(d) is int for d in shape):
            raise _Refused(f"of.array takes (dtype, shape, encoding, data), got {_text(node)}")
        return _Array({"dtype": dtype, "shape": shape, "encoding": encoding, "data": data})
    raise _Refused(f"not a literal: {_text(node)}")


def _json_str(s: str) -> Any:
    try:
        s.encode("utf-8")
        return s
    except UnicodeEncodeError:  # surrogate escapes: bytes of a path that is not UTF-8
        return {"bytes": base64.b64encode(s.encode("utf-8", "surrogateescape")).decode("ascii")}


def _json_float(x: float) -> Any:
    if math.isnan(x):
        return {"float": "nan"}
    if math.isinf(x):
        return {"float": "inf" if x > 0 else "-inf"}
    return x


def _is_number(v: Any) -> bool:
    return type(v) in (int, float)


def _to_json(v: Any) -> Any:
    """A literal as the recorder's JSON-safe value."""
    if v is None or type(v) in (bool,):
        return v
    if type(v) is int:
        if not -2**63 <= v < 2**63:
            raise _Refused(f"the integer {v} does not fit 64 bits")
        return v
    if type(v) is float:
        return _json_float(v)
    if type(v) is str:
        return _json_str(v)
    if isinstance(v, _Object):
        return {"object": v.id}
    if isinstance(v, _Array):
        return {"array": v.encoded}
    if isinstance(v, dict):
        out = {}
        for k, x in v.items():
            if not (x is None or type(x) in (bool, int, float, str)):
                raise _Refused(f"dict values are None, bool, int, float or str, got {type(x).__name__} for {k!r}")
            out[k] = _to_json(x)
        return {"dict": out}
    if isinstance(v, list):
        if all(isinstance(row, list) for row in v) and v:  # rows: a 2-D float array (a transform)
            width = len(v[0])
            if not all(len(row) == width and all(_is_number(x) for x in row) for row in v):
                raise _Refused("nested lists must be rows of numbers of one length")
            flat = [_json_float(float(x)) for row in v for x in row]
            return {"array": {"dtype": "float64", "shape": [len(v), width], "encoding": "list", "data": flat}}
        if all(type(x) is int for x in v):
            return {"list[int]": [_to_json(x) for x in v]}
        if all(_is_number(x) for x in v):
            return {"list[float]": [_json_float(float(x)) for x in v]}
        raise _Refused("lists hold numbers (ints or floats)")
    raise _Refused(f"not a recorded value: {v!r}"[:80])


def _object_arg(node: ast.AST, what: str) -> Any:
    ref = _object_ref(node)
    if ref is not None:
        return {"object": ref}
    if isinstance(node, ast.Constant) and node.value is None:
        return None
    raise _Refused(f"{what} must be scene.object(N) or None, got {_text(node)}")


def _keywords(call: ast.Call, allowed: set[str] | None) -> dict:
    out: dict = {}
    for kw in call.keywords:
        if kw.arg is None:  # **{'name that is not an identifier': value}
            extra = _literal(kw.value)
            if not isinstance(extra, dict):
                raise _Refused("** takes a dict literal")
            items = extra.items()
        else:
            items = [(kw.arg, None)]
        for name, value in items:
            if allowed is not None and name not in allowed:
                raise _Refused(f"unexpected keyword argument {name!r}")
            if name in out:
                raise _Refused(f"keyword argument {name!r} given twice")
            out[name] = value if kw.arg is None else _literal(kw.value)
    return out


def _update_bits(node: ast.AST) -> int:
    if isinstance(node, ast.Constant) and type(node.value) is int:
        return node.value
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.BitOr):
        return _update_bits(node.left) | _update_bits(node.right)
    if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Attribute) and _is_attr(node.value, "of", "Update")
            and node.attr in _core.Update.__members__):
        return int(_core.Update.__members__[node.attr])
    raise _Refused(f"update takes of.Update flags joined by |, got {_text(node)}")


def _scene_call(call: ast.Call, name: str) -> dict:
    args = call.args
    if name == "clear":
        if args or call.keywords:
            raise _Refused("scene.clear() takes no arguments")
        return {"op": "clear", "params": {}}
    if name in ("remove", "undo", "redo"):
        if len(args) != 1 or call.keywords:
            raise _Refused(f"scene.{name} takes one object")
        return {"op": name, "params": {"object": _object_arg(args[0], "the object")}}
    if name == "backup":
        if len(args) != 2 or call.keywords or type(_literal(args[1])) is not str:
            raise _Refused("scene.backup takes an object and a description")
        return {"op": "backup", "params": {"object": _object_arg(args[0], "the object"), "description": _json_str(_literal(args[1]))}}
    if name == "set_parent":
        if len(args) != 2 or call.keywords:
            raise _Refused("scene.set_parent takes an object and a group (or None)")
        return {"op": "set_parent", "params": {"object": _object_arg(args[0], "the object"), "group": _object_arg(args[1], "the group")}}
    if name == "load":
        kw = _keywords(call, {"force_triangles", "as_type"})
        if len(args) != 1 or type(_literal(args[0])) is not str:
            raise _Refused("scene.load takes a path")
        if type(kw.get("force_triangles", False)) is not bool or type(kw.get("as_type", "")) is not str:
            raise _Refused("force_triangles is True or False, as_type a str")
        return {"op": "load", "params": {"path": _json_str(_literal(args[0])), "force_triangles": kw.get("force_triangles", False),
                                         "as_type": kw.get("as_type", "")}}
    # add: scene.add(of.decode_object(type, arrays, attributes, **properties), parent=...)
    kw = _keywords(call, {"parent"})
    if len(args) != 1:
        raise _Refused("scene.add takes one of.decode_object(...)")
    obj = args[0]
    if not (isinstance(obj, ast.Call) and _is_attr(obj.func, "of", "decode_object") and len(obj.args) == 3):
        raise _Refused(f"scene.add takes of.decode_object(type, arrays, attributes, ...), got {_text(obj)}")
    type_name, arrays, attributes = (_literal(a) for a in obj.args)
    if type(type_name) is not str or not isinstance(arrays, dict) or not isinstance(attributes, dict):
        raise _Refused("of.decode_object takes a type name, a dict of arrays and a dict of attributes")
    if not all(isinstance(a, _Array) for a in arrays.values()):
        raise _Refused("of.decode_object's arrays are of.array(...) literals")
    properties = _keywords(obj, set(_core.object_property_names()))
    params = {k: _to_json(v) for k, v in properties.items()}
    parent = kw.get("parent")
    if parent is not None and not isinstance(parent, _Object):
        raise _Refused("parent must be scene.object(N) or None")
    params["parent"] = None if parent is None else {"object": parent.id}
    return {"op": "add", "params": params,
            "object": {"type": type_name, "arrays": {k: a.encoded for k, a in arrays.items()},
                       "attributes": _to_json(attributes)["dict"]}}


def _plugin_path(node: ast.AST) -> tuple[str, str] | None:
    """(plugin, function) of ``scene.plugins.p.f``, ``scene.plugins['p'].f``, ``scene.plugins['p']['f']``."""
    def part(n: ast.AST) -> tuple[ast.AST, str] | None:
        if isinstance(n, ast.Attribute):
            return n.value, n.attr
        if isinstance(n, ast.Subscript) and isinstance(n.slice, ast.Constant) and type(n.slice.value) is str:
            return n.value, n.slice.value
        return None
    outer = part(node)
    if outer is None:
        return None
    inner = part(outer[0])
    if inner is None or not _is_attr(inner[0], "scene", "plugins"):
        return None
    return inner[1], outer[1]


def _statement(stmt: ast.stmt) -> dict:
    if isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Call):
        call = stmt.value
        func = call.func
        if _is_attr(func, "scene") and func.attr in _SCENE_CALLS:
            return _scene_call(call, func.attr)
        if isinstance(func, ast.Attribute) and _object_ref(func.value) is not None:
            obj = {"object": _object_ref(func.value)}
            if func.attr == "set_array" and len(call.args) == 2 and not call.keywords:
                name, value = _literal(call.args[0]), _literal(call.args[1])
                if type(name) is not str or not isinstance(value, _Array):
                    raise _Refused("set_array takes an array name and an of.array(...)")
                return {"op": "set_array", "params": {"object": obj, "name": name, "value": {"array": value.encoded}}}
            if func.attr == "update" and len(call.args) == 1 and not call.keywords:
                return {"op": "update", "params": {"object": obj, "what": _update_bits(call.args[0])}}
            raise _Refused(f"objects are changed by set_array(...) and update(...) in a log, not {func.attr}(...)")
        path = _plugin_path(func)
        if path is not None:
            if call.args:
                raise _Refused("plug-in functions are recorded with keyword arguments only")
            args = {k: _to_json(v) for k, v in _keywords(call, None).items()}
            return {"op": "call", "params": {"plugin": path[0], "function": path[1]}, "args": args}
        raise _Refused(f"{_text(func)}(...) is not a recorded call")
    if isinstance(stmt, ast.Assign) and len(stmt.targets) == 1:
        target = stmt.targets[0]
        if isinstance(target, ast.Attribute) and _object_ref(target.value) is not None:
            if target.attr not in _core.object_property_names():
                raise _Refused(f"'{target.attr}' is not an object property the recorder sets "
                               f"({', '.join(_core.object_property_names())})")
            return {"op": "set", "params": {"object": {"object": _object_ref(target.value)}, "property": target.attr,
                                            "value": _to_json(_literal(stmt.value))}}
        if (isinstance(target, ast.Subscript) and isinstance(target.slice, ast.Slice)
                and target.slice.lower is None and target.slice.upper is None and target.slice.step is None):
            names, base = [], target.value
            while isinstance(base, ast.Attribute):
                names.append(base.attr)
                base = base.value
            value = _literal(stmt.value)
            if _object_ref(base) is None or not names or not isinstance(value, _Array):
                raise _Refused("a write is scene.object(N).<array>[:] = of.array(...)")
            return {"op": "write", "params": {"object": {"object": _object_ref(base)}, "name": ".".join(reversed(names)),
                                              "value": {"array": value.encoded}}}
    raise _Refused(f"a {type(stmt).__name__} statement is not a recorded command")


def _split_comment(line: str) -> tuple[str, list[int] | None]:
    """The code of a line and the ids its '# creates scene.object(N), ...' names (None without one)."""
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(line).readline))
    except (tokenize.TokenError, SyntaxError, IndentationError):
        return line, None
    for tok in tokens:
        if tok.type == tokenize.COMMENT:
            code = line[:tok.start[1]]
            m = _CREATES.match(tok.string)
            return code, [int(x) for x in re.findall(r"\d+", m.group(1))] if m else None
    return line, None


def parse_line(line: str, number: int = 1) -> dict | None:
    """The command (JSON-safe dict) a script-log line stands for; None for blank and comment lines.
    Raises ScriptLogError naming the line and why it is refused."""
    if not line.strip() or line.lstrip().startswith("#"):
        return None
    code, created = _split_comment(line)
    try:
        tree = ast.parse(code.strip(), mode="exec")
    except SyntaxError as exc:
        raise ScriptLogError(number, line, f"not Python ({exc.msg})") from None
    if len(tree.body) != 1:
        raise ScriptLogError(number, line, "a line holds one command (this one has several statements)")
    try:
        command = _statement(tree.body[0])
    except _Refused as exc:
        raise ScriptLogError(number, line, str(exc)) from None
    if created is not None:
        command["created"] = created
    command["seq"] = number
    return command


def check_calls(commands: Iterable[tuple[str, dict]]) -> None:
    """Refuses calls of functions this process has not registered (before anything runs)."""
    from .plugin_manager import plugins as _plugin_manager

    _plugin_manager.ensure_loaded()
    known = {(f["plugin"], f["name"]): f for f in _core.functions("")}
    for where, c in commands:
        if c.get("op") != "call":
            continue
        key = (c["params"].get("plugin"), c["params"].get("function"))
        spec = known.get(key)
        if spec is None:
            raise ValueError(f"{where}: {key[0]}.{key[1]} is not a registered plug-in function")
        if not spec["changes_scene"]:
            raise ValueError(f"{where}: {key[0]}.{key[1]} does not change the scene; it is never recorded")


def commands_from(source: Any) -> list[tuple[str, Any]]:
    """(where, command) pairs from Command objects, their JSON (dicts, a JSON list or JSON lines),
    or script-log lines (a list of str, or one text); all parsed and checked before any runs."""
    if isinstance(source, (str, bytes)):
        text = source.decode("utf-8") if isinstance(source, bytes) else source
        stripped = text.lstrip()
        if stripped.startswith("["):
            items = json.loads(text)
        elif stripped.startswith("{"):
            items = [json.loads(line) for line in text.splitlines() if line.strip()]
        else:
            items = text.splitlines()
    else:
        items = list(source)
    out: list[tuple[str, Any]] = []
    next_id = 1  # lines written by hand, without "# creates": a load or add creates the next id
    for number, item in enumerate(items, 1):
        if isinstance(item, _core.Command):
            out.append((f"command {number} (seq {item.seq}, {item.label})", item))
        elif isinstance(item, dict):
            out.append((f"command {number} (seq {item.get('seq')}, {item.get('op')})", _core.Command.from_json(item)))
        elif isinstance(item, str):
            command = parse_line(item, number)
            if command is not None and "created" not in command:
                command["created"] = [next_id] if command["op"] in ("load", "add") else []
            if command is not None:
                next_id = max([next_id - 1, *command["created"]]) + 1
                try:
                    parsed = _core.Command.from_json(command)
                except ValueError as exc:
                    raise ScriptLogError(number, item, str(exc)) from None
                shown = item if len(item) <= 80 else item[:77] + "..."
                out.append((f"line {number} ({shown})", parsed))
        else:
            raise TypeError(f"replay takes Commands, their JSON dicts or script-log lines; item {number} is a {type(item).__name__}")
    check_calls([(where, {"op": c.op, "params": c.params}) for where, c in out if c.op == "call"])
    return out
