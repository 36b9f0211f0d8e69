"""Exact, text-safe forms of arrays and objects, as the recorder writes them.

An array is ``{"dtype", "shape", "encoding", "data"}`` (see
``cpp/core/array_codec.h``: plain lists for small arrays, zlib-compressed
bytes in base64, deltas for sorted index lists, packed bits or index ranges
for masks); in the script log it is written ``of.array(dtype, shape,
encoding, data)``. Decoding checks sizes and values and raises ValueError
naming what is wrong.
"""
from __future__ import annotations

import numpy as np

from . import _core


def array(dtype: str, shape: tuple, encoding: str, data=None) -> np.ndarray:
    """The array a script-log literal ``of.array('float64', (n, 3), 'zlib+base64', '...')`` stands for.

    ``of.array(dtype, shape, payload)`` (three arguments) reads a payload of raw
    little-endian bytes in C order, base64-encoded."""
    if data is None:
        encoding, data = "base64", encoding
    return _core.decode_array_json({"dtype": dtype, "shape": list(shape), "encoding": encoding, "data": data})


def encode_array(a) -> dict:
    """``a`` as JSON-safe ``{"dtype", "shape", "encoding", "data"}`` (exact)."""
    return _core.encode_array_json(np.asarray(a))


def decode_array(encoded: dict | str) -> np.ndarray:
    """Inverse of :func:`encode_array` (the dict or its JSON text); a new, writable array."""
    return _core.decode_array_json(encoded)


def decode_object(type_name: str, arrays: dict, attributes: dict | None = None, **properties) -> _core.DataObject:
    """An object (not yet in a scene) rebuilt from its encoded arrays by its type's decode hook,
    with the given properties (name, visible, base_color, transform, ...)."""
    import openflipper

    openflipper.plugins.ensure_loaded()  # the types come with plug-ins
    obj = _core.decode_object(type_name, {k: np.asarray(v) for k, v in arrays.items()}, dict(attributes or {}))
    for name, value in properties.items():
        if name not in _core.object_property_names():
            raise TypeError(f"objects have no property {name!r} (properties: {', '.join(_core.object_property_names())})")
        setattr(obj, name, value)
    return obj
