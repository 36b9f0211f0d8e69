"""Tables of named classes (device kinds, actions, filters): registering one, and
building one from its dict form ({key: name, **parameters})."""
from __future__ import annotations


def register(table: dict, name: str, cls: type, what: str) -> type:
    """Adds cls under name; a name is taken once (re-registering the same class is fine)."""
    other = table.get(name)
    if other is not None and other is not cls:
        raise ValueError(f"{what} {name!r} is already registered by {other.__module__}.{other.__name__}")
    table[name] = cls
    return cls


def build(table: dict, d: dict, key: str, what: str):
    """table[d[key]](**rest of d); ValueError naming the valid names or the bad parameter."""
    d = dict(d)
    name = d.pop(key, None)
    if name not in table:
        raise ValueError(f"{what} {name!r} is not one of {', '.join(sorted(table))}")
    try:
        return table[name](**d)
    except TypeError as exc:
        raise ValueError(f"{what} {name!r}: {exc}") from None
