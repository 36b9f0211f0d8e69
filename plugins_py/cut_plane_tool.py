"""The volume cut plane as an interactive handle, in the desktop app's Tools menu.

Implements "Toolbox" (app only): Tools > Cut plane of a volume mesh opens a
toolbox tab (axis, position, flip, drag in the viewports, remove) on the
target volume mesh; openflipper.app_cut_plane does the work.
"""
from __future__ import annotations

import openflipper as of


class CutPlaneTool(of.Plugin):
    name = "cut_plane_tool"
    description = "Tools > Cut plane: a volume mesh's cut plane moved by dragging in the viewports"
    interfaces = ("Toolbox",)

    def init_ui(self, window) -> None:
        window.add_action("Tools/Cut plane of a volume mesh", self.open)

    def open(self) -> None:
        from openflipper import app_cut_plane

        app_cut_plane.open_panel()
