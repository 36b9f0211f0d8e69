"""Display walls: a frame split into columns x rows screens, with bezel compensation.

    wall = of.DisplayWall(4, 2, bezel=(24, 30), directory="wall")   # or on_tile=fn(row, col, image)
    wall.output(view.snapshot(7680, 2160))       # any image: a tiled snapshot, say
    view.post_processors = [wall.register()]     # or: every render of the view's viewports is split

The frame spans the whole wall, bezels included, as a viewer sees it: the
bezel[0] columns between two neighbouring screens and the bezel[1] rows
between two screens above each other fall behind the bezels and are shown on
no screen, so lines run straight across them. Each screen gets
(width - (columns - 1) * bezel[0]) // columns by the like for rows pixels;
the few columns and rows that division leaves (fewer than columns / rows)
at the right and bottom are shown on none either. Tile (0, 0) is the top left.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np

from . import _core


@dataclass(frozen=True)
class WallTile:
    """One screen's part of a frame: pixels [x, x + width) x [y, y + height), top-left origin."""

    row: int
    col: int
    x: int
    y: int
    width: int
    height: int


class DisplayWall:
    """columns x rows screens; bezel: (columns, rows) of pixels hidden between neighbouring screens.
    on_tile(row, col, image) receives each screen's image ((h, w, 4) uint8, a copy); directory: each is
    written there as a PNG named by pattern (formatted with row and col). Either, both, or neither
    (then split() and tiles() are what it is for)."""

    def __init__(self, columns: int, rows: int, bezel: Sequence[int] = (0, 0), *,
                 on_tile: Callable[[int, int, np.ndarray], None] | None = None,
                 directory: str | os.PathLike | None = None, pattern: str = "tile_r{row}_c{col}.png"):
        for what, n in (("columns", columns), ("rows", rows)):
            if int(n) != n or n < 1:
                raise ValueError(f"DisplayWall: {what} must be a positive integer, got {n!r}")
        bezel = tuple(bezel)
        if len(bezel) != 2 or any(int(b) != b or b < 0 for b in bezel):
            raise ValueError(f"DisplayWall: bezel must be two integers >= 0 (columns, rows of pixels), got {bezel!r}")
        if on_tile is not None and not callable(on_tile):
            raise TypeError("DisplayWall: on_tile must be callable as on_tile(row, col, image)")
        self.columns, self.rows = int(columns), int(rows)
        self.bezel = (int(bezel[0]), int(bezel[1]))
        self.on_tile = on_tile
        self.directory = None if directory is None else os.fspath(directory)
        self.pattern = pattern
        self._registered: str | None = None

    def tiles(self, width: int, height: int) -> list[WallTile]:
        """The screens' rectangles in a width x height frame, row by row. ValueError when the bezels leave
        a screen no pixel."""
        sw = (int(width) - (self.columns - 1) * self.bezel[0]) // self.columns
        sh = (int(height) - (self.rows - 1) * self.bezel[1]) // self.rows
        if sw < 1 or sh < 1:
            raise ValueError(f"DisplayWall: a {width}x{height} frame leaves no pixels per screen for {self.columns}x{self.rows} "
                             f"screens with bezels of {self.bezel[0]}x{self.bezel[1]} pixels")
        return [WallTile(r, c, c * (sw + self.bezel[0]), r * (sh + self.bezel[1]), sw, sh)
                for r in range(self.rows) for c in range(self.columns)]

    def split(self, image: np.ndarray) -> dict[tuple[int, int], np.ndarray]:
        """{(row, col): that screen's part of image} (copies), for an (H, W, ...) image."""
        image = np.asarray(image)
        if image.ndim < 2:
            raise ValueError(f"DisplayWall.split: expected an (H, W[, C]) image, got shape {image.shape}")
        return {(t.row, t.col): image[t.y:t.y + t.height, t.x:t.x + t.width].copy() for t in self.tiles(image.shape[1], image.shape[0])}

    def output(self, image: np.ndarray) -> dict[tuple[int, int], np.ndarray]:
        """Splits image, hands each screen's part to on_tile and writes it to directory (where given); returns the parts."""
        parts = self.split(image)
        if self.directory is not None:
            os.makedirs(self.directory, exist_ok=True)
        for (row, col), part in parts.items():
            if self.directory is not None:
                _core.write_png(os.path.join(self.directory, self.pattern.format(row=row, col=col)), np.ascontiguousarray(part))
            if self.on_tile is not None:
                self.on_tile(row, col, part)
        return parts

    # -- as a post-processor -------------------------------------------------
    def register(self, name: str = "display_wall") -> str:
        """Registers the wall as the post-processor `name` (returned, for view.post_processors): each render
        of a viewport that lists it hands that viewport's image to output(). The image itself is left as it is."""
        _core.register_post_processor(name, self._process)
        self._registered = name
        return name

    def unregister(self) -> None:
        if self._registered is not None:
            _core.unregister_post_processor(self._registered)
            self._registered = None

    def _process(self, info: dict) -> None:
        from .gl_context import current_context

        ctx = current_context()
        x, y, w, h = info["gl_viewport"]
        fbo = ctx.detect_framebuffer(info["framebuffer"])
        data = fbo.read(viewport=(x, y, w, h), components=4, alignment=1)
        image = np.frombuffer(data, dtype=np.uint8).reshape(h, w, 4)[::-1]  # GL rows count from the bottom
        self.output(image)

    def __repr__(self) -> str:
        return f"<openflipper.DisplayWall {self.columns}x{self.rows} bezel={self.bezel}>"
