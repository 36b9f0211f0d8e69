"""Writing a Python plug-in, using it like a built-in one, editing it and reloading it without restarting.

    python examples/python_plugin.py WORK_DIR
"""
from __future__ import annotations

import sys
import textwrap
from pathlib import Path

import numpy as np

import openflipper as of

# A plug-in file: a class deriving from of.Plugin, its functions typed and documented. The registry turns
# the annotations and of.Param into parameter specs: Python, the CLI, the app's toolboxes and replay use them.
PLUGIN = '''
import openflipper as of

class Flatten(of.Plugin):
    name = "flatten"
    interfaces = ("Algorithm",)

    @of.function
    def flatten(self, scene, obj: of.DataObject, amount: float = of.Param(0.5, min=0, max=1, doc="0 keeps, 1 flattens")):
        """Pulls every vertex towards the z = 0 plane by amount."""
        obj.points[:, 2] *= FACTOR(amount)
        obj.update(of.Update.GEOMETRY)
'''


def main(work: Path) -> None:
    work.mkdir(parents=True, exist_ok=True)
    source = work / "flatten_plugin.py"
    source.write_text(textwrap.dedent(PLUGIN).replace("FACTOR(amount)", "(1 - amount)"))
    of.plugins.load(source)                          # or put it in OPENFLIPPER_PLUGIN_PATH / plugins_py/

    scene = of.Scene()
    mesh = scene.load(of.sample_path())
    depth = np.ptp(mesh.points[:, 2])
    print("signature:", scene.plugins.flatten.flatten.__signature__)
    scene.plugins.flatten.flatten(mesh, amount=0.5)  # recorded, and undoable without a manual backup
    print(f"depth {depth:.3f} -> {np.ptp(mesh.points[:, 2]):.3f}")
    scene.undo(mesh)
    print(f"undone: depth {np.ptp(mesh.points[:, 2]):.3f}")

    # Edit the file (here: flatten twice as hard) and reload: the next call runs the new code.
    source.write_text(textwrap.dedent(PLUGIN).replace("FACTOR(amount)", "(1 - amount) ** 2"))
    of.plugins.reload("flatten")
    scene.plugins.flatten.flatten(mesh, amount=0.5)
    print(f"after reload: depth {depth:.3f} -> {np.ptp(mesh.points[:, 2]):.3f}")
    print("log:", scene.script_log()[-1])


if __name__ == "__main__":
    main(Path(sys.argv[1]))
