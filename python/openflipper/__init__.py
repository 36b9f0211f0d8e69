"""openflipper: a modular framework for processing and visualizing geometric models.

    import openflipper as of
    scene = of.Scene()
    mesh = scene.load("bunny.off")
    mesh.points            # (n, 3) float64 view of the mesh's own storage
    mesh.info()            # counts, area, volume, genus, ...

Importing the package loads neither OpenGL nor Qt; plug-ins load on first use.
"""
from __future__ import annotations

from . import _core
from ._core import (
    Cancelled,
    Command,
    DataObject,
    FileFormatError,
    Group,
    ObjectDeletedError,
    PluginError,
    PointCloud,
    PolyMesh,
    TriangleMesh,
    Update,
    read_png,
    write_png,
)
from .logging_bridge import install_log_bridge as _install_log_bridge
from .plugin import Param, Plugin, function
from .plugin_manager import plugins
from .scene import Scene, default_scene, load, reset_default_scene
from .script_log import ScriptLogError
from .serialize import array, decode_array, decode_object, encode_array
from .view import View
from .sample import sample_path

__all__ = [
    "Cancelled",
    "Command",
    "DataObject",
    "FileFormatError",
    "Group",
    "ObjectDeletedError",
    "Param",
    "Plugin",
    "PluginError",
    "PointCloud",
    "PolyMesh",
    "Scene",
    "ScriptLogError",
    "TriangleMesh",
    "Update",
    "array",
    "decode_array",
    "decode_object",
    "encode_array",
    "default_scene",
    "function",
    "load",
    "plugins",
    "read_png",
    "reset_default_scene",
    "sample_path",
    "View",
    "write_png",
]

__version__ = "0.1.0"

_install_log_bridge()
