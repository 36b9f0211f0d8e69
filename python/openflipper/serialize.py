"""Exact, text-safe encodings of arrays and objects for the script log.

Script-log lines must reproduce a change bit for bit, so data that was made
in Python (an object built from arrays, positions written through a numpy
view) is embedded as compressed .npy bytes in base64.
"""
from __future__ import annotations

import base64
import io
import zlib

import numpy as np

from . import _core

# zlib level 1: on a 1M-triangle mesh's arrays 5x faster than level 6 (0.35 s vs 1.8 s per
# scene.add) at the same size: float64 positions barely compress at any level.
_LEVEL = 1


def encode_array(a: np.ndarray) -> str:
    """A Python expression that rebuilds ``a`` exactly: ``of.decode_array('...')``."""
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(a), allow_pickle=False)
    text = base64.b64encode(zlib.compress(buf.getvalue(), _LEVEL)).decode("ascii")
    return f"of.decode_array('{text}')"


def decode_array(text: str) -> np.ndarray:
    """Inverse of :func:`encode_array` (takes the quoted payload)."""
    raw = zlib.decompress(base64.b64decode(text))
    return np.load(io.BytesIO(raw), allow_pickle=False)


def array(dtype: str, shape: tuple, payload: str) -> np.ndarray:
    """The array a script-log literal ``of.array('float64', (n, 3), '<base64>')`` stands for.

    The payload is the array's raw little-endian bytes in C order, base64-encoded."""
    raw = base64.b64decode(payload, validate=True)
    expected = int(np.prod(shape, dtype=np.int64)) * np.dtype(dtype).itemsize
    if len(raw) != expected:
        raise ValueError(f"of.array: {dtype} {tuple(shape)} needs {expected} bytes, the payload has {len(raw)}")
    return np.frombuffer(raw, dtype=np.dtype(dtype).newbyteorder("<")).reshape(shape).astype(dtype).copy()


def _arrays_of(obj: _core.DataObject) -> dict[str, np.ndarray]:
    if isinstance(obj, _core.PointCloud):
        out = {"points": obj.points}
        for name in ("normals", "colors", "radii"):
            value = getattr(obj, name)
            if value is not None:
                out[name] = value
        return out
    out = {"points": obj.points, "face_offsets": obj.face_offsets, "face_indices": obj.face_indices}
    if obj.vertex_colors is not None:
        out["vertex_colors"] = obj.vertex_colors
    if obj.face_colors is not None:
        out["face_colors"] = obj.face_colors
    for name in ("texcoords", "corner_texcoords"):
        value = getattr(obj, name)
        if value is not None:
            out[name] = value
    return out


def encode_object(obj: _core.DataObject) -> str:
    """A Python expression that rebuilds ``obj``'s data exactly."""
    buf = io.BytesIO()
    if isinstance(obj, _core.ArrayObject):  # any type made of arrays: its own encode hook
        encoded = _core._type_encode(obj)
        if encoded["attributes"]:
            raise ValueError(f"{obj.type_name} attributes are not logged yet: {sorted(encoded['attributes'])}")
        arrays = {f"array:{k}": v for k, v in encoded["arrays"].items()}
        np.savez(buf, type=np.array(obj.type_name), name=np.array(obj.name), **arrays)
    else:
        np.savez(buf, type=np.array(obj.type_name), name=np.array(obj.name), **_arrays_of(obj))
    text = base64.b64encode(zlib.compress(buf.getvalue(), _LEVEL)).decode("ascii")
    return f"of.decode_object('{text}')"


def decode_object(text: str) -> _core.DataObject:
    """Inverse of :func:`encode_object`."""
    raw = zlib.decompress(base64.b64decode(text))
    data = np.load(io.BytesIO(raw), allow_pickle=False)
    type_name = str(data["type"])
    array_keys = [k for k in data.files if k.startswith("array:")]
    if array_keys:  # an ArrayObject type: its decode hook (a Python-defined type's plug-in loads first)
        from .plugin_manager import plugins as _plugin_manager

        _plugin_manager.ensure_loaded()
        obj = _core._type_decode({"type": type_name, "arrays": {k[len("array:"):]: data[k] for k in array_keys}})
    elif type_name == "PointCloud":
        obj = _core.PointCloud.from_arrays(
            data["points"],
            normals=data["normals"] if "normals" in data else None,
            colors=data["colors"] if "colors" in data else None,
            radii=data["radii"] if "radii" in data else None,
        )
    else:
        offsets, indices = data["face_offsets"], data["face_indices"]
        cls = _core.TriangleMesh if type_name == "TriangleMesh" else _core.PolyMesh
        obj = cls.from_csr(data["points"], indices, offsets)
        if "vertex_colors" in data:
            obj.set_vertex_colors(data["vertex_colors"])
        if "face_colors" in data:
            obj.set_face_colors(data["face_colors"])
        if "texcoords" in data:
            obj.set_texcoords(data["texcoords"])
        if "corner_texcoords" in data:
            obj.set_corner_texcoords(data["corner_texcoords"])
    obj.name = str(data["name"])
    return obj

