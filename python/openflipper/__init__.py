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
    BSplineCurve,
    BSplineSurface,
    ArrayObject,
    Cancelled,
    Command,
    ConcurrentChangeError,
    Coordsys,
    DataObject,
    FileFormatError,
    Group,
    HexahedralMesh,
    Light,
    MemoryLimitError,
    ObjectDeletedError,
    Plane,
    PluginError,
    PointCloud,
    PolyMesh,
    TetrahedralMesh,
    Sphere,
    Skeleton,
    TriangleMesh,
    Update,
    VolumeMesh,
    estimate_point_radii,
    read_png,
    write_png,
)
from ._core import CameraObject as Camera
from .logging_bridge import install_log_bridge as _install_log_bridge
from .data_types import ObjectType, object_type, register_type
from .display_wall import DisplayWall
from .plugin import Param, Plugin, function
from .plugin_manager import plugins
from .scene import Scene, default_scene, load, reset_default_scene
from .script_log import ScriptLogError
from .serialize import array, decode_array, decode_object, encode_array
from .view import View
from .sample import sample_path

__all__ = [
    "BSplineCurve",
    "BSplineSurface",
    "Camera",
    "ArrayObject",
    "Cancelled",
    "Command",
    "ConcurrentChangeError",
    "Coordsys",
    "DataObject",
    "DisplayWall",
    "FileFormatError",
    "Group",
    "HexahedralMesh",
    "Light",
    "MemoryLimitError",
    "ObjectDeletedError",
    "ObjectType",
    "Param",
    "Plane",
    "Plugin",
    "PluginError",
    "PointCloud",
    "PolyMesh",
    "Scene",
    "ScriptLogError",
    "TetrahedralMesh",
    "Skeleton",
    "TriangleMesh",
    "Update",
    "array",
    "decode_array",
    "decode_object",
    "encode_array",
    "estimate_point_radii",
    "default_scene",
    "function",
    "load",
    "object_type",
    "plugins",
    "read_png",
    "register_type",
    "reset_default_scene",
    "sample_path",
    "Sphere",
    "View",
    "VolumeMesh",
    "write_png",
]

__version__ = "0.1.0"

_install_log_bridge()


def __getattr__(name: str):
    # of.devices, of.input and of.ui load on first use (pyserial, python-evdev, libspnav stay out of `import openflipper`).
    if name in ("devices", "input", "ui"):
        import importlib

        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'openflipper' has no attribute {name!r}")
