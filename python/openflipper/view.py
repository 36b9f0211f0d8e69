"""View: an image of a scene split into 1, 2 or 4 viewports, each with its
own camera, renderer, draw modes and post-processors.

    view = scene.view(width=800, height=600)
    view.camera.look_at((0, 0, 5), (0, 0, 0), (0, 1, 0))
    view.renderer = "shaded"; view.draw_mode = "smooth"
    img = view.snapshot()          # (H, W, 4) uint8, row 0 is the top
    depth = view.snapshot_depth()  # (H, W) float32 window depth, 1 = background
    left, right = scene.view(800, 400, layout="horizontal").viewports
    left.pick(200, 200); right.snapshot()   # each viewport: its own coordinates and image

One model for headless work and the desktop app: ``scene.view()`` is a View
rendered offscreen; inside the app ``of.app.view`` is the window's View
(its layout is the window's split, its viewports are the window's).

Matrices follow OpenGL conventions (column vectors, clip depth [-1, 1]);
pixel (0, 0) is the top-left corner, y points down, centers at +0.5.
The GL context is created on the first snapshot.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

import numpy as np

from . import _core
from .png import png_bytes as _png_bytes

if TYPE_CHECKING:
    from .viewer import Viewer
from .plugin_manager import plugins as _plugin_manager
from .view_selection import ViewportSelectionMixin, ViewSelectionMixin


class Camera:
    """A viewport's camera (perspective or orthographic), in world units and degrees.

    ``look_at(eye, center, up)`` places it; ``orbit``, ``pan`` and ``zoom`` move it as the
    mouse does (left drag, middle drag, wheel); every method returns the camera, so calls
    chain: ``view.camera.look_at((0, 0, 5), (0, 0, 0)).orbit(30).zoom(1.5)``. Matrices
    follow OpenGL conventions (the camera looks down its -z axis).
    """

    def __init__(self, view: "View", index: int):
        self._view, self._index = view, index

    @property
    def _cam(self):
        return self._view._v.camera(self._index)

    def look_at(self, eye: Sequence[float], center: Sequence[float], up: Sequence[float] = (0, 1, 0)) -> "Camera":
        """Puts the eye at ``eye`` looking at ``center`` (world points), ``up`` pointing up on screen."""
        self._view._v.refresh_bounds()
        self._cam.look_at(eye, center, up)
        return self

    def view_all(self, tight: bool = False) -> "Camera":
        """Frames the whole scene, keeping the view direction: the sphere around its bounding box fits the
        frame, or with tight=True the box itself (its projected corners just fit the frame on the tighter
        side, a 2% margin left)."""
        self._view._v.refresh_bounds()
        self._cam.view_all_tight() if tight else self._cam.view_all()
        return self

    def perspective(self, fovy_deg: float = 45.0) -> "Camera":
        """A perspective projection with a vertical field of view of fovy_deg degrees."""
        self._cam.perspective(fovy_deg)
        return self

    def orthographic(self) -> "Camera":
        """A parallel projection showing what the perspective one shows at the center's depth."""
        self._cam.orthographic()
        return self

    def orbit(self, yaw_deg: float, pitch_deg: float = 0.0) -> "Camera":
        """Rotates the eye about the center, in degrees: yaw about the up axis (> 0: the eye moves to its
        left, the scene turns right, as a drag to the right), then pitch about the camera's right axis
        (> 0: the eye rises and looks down on the scene). The center stays."""
        self._view._v.refresh_bounds()
        self._cam.orbit(yaw_deg, pitch_deg)
        return self

    def pan(self, dx_px: float, dy_px: float) -> "Camera":
        """Moves eye and center by a drag of (dx_px, dy_px) window pixels (y down): the scene follows the
        cursor, a pixel being a pixel at the center's depth (dx_px > 0: the scene moves right)."""
        self._view._v.refresh_bounds()
        self._cam.pan(dx_px, dy_px)
        return self

    def zoom(self, factor: float) -> "Camera":
        """Magnifies by factor (> 1: closer, the scene looks larger; < 1: farther): perspective divides the
        eye's distance to the center by it, orthographic the visible height. ValueError unless factor > 0."""
        self._view._v.refresh_bounds()
        self._cam.zoom(factor)
        return self

    def set_near_far(self, near: float, far: float) -> "Camera":
        """Fixes the clip planes (world distances from the eye, 0 < near < far); orbit, pan, zoom refit them."""
        self._cam.set_near_far(near, far)
        return self

    # -- head-tracked (off-axis) projection ------------------------------------
    def off_axis(self, lower_left: Sequence[float], lower_right: Sequence[float], upper_left: Sequence[float],
                 nominal_eye: Sequence[float]) -> "Camera":
        """Head-tracked projection through a physical screen (Kooima's generalized perspective):
        the corners and eyes are in room (tracker) coordinates, e.g. meters. The screen sits
        at the camera's center, facing it, scaled so nominal_eye's distance maps to the
        camera's; orbit, pan and zoom still move the camera. perspective() switches back."""
        self._view._v.refresh_bounds()
        self._cam.off_axis(lower_left, lower_right, upper_left, nominal_eye)
        return self

    def set_tracked_eye(self, eye: Sequence[float], eye_axis: Sequence[float] | None = None) -> "Camera":
        """The eye (room coordinates) the off-axis image is for; ValueError behind the screen.
        eye_axis: from the left to the right eye (the tracked head's x axis), which stereo
        places the eyes along; default the screen's right axis."""
        self._view._v.refresh_bounds()
        self._cam.set_tracked_eye(eye, eye_axis)
        return self

    def view_matrix_for_eye(self, eye: Sequence[float]) -> np.ndarray:
        """The view matrix for an eye in room coordinates (stereo: once per eye)."""
        return self._cam.view_matrix_for_eye(eye)

    def projection_matrix_for_eye(self, eye: Sequence[float]) -> np.ndarray:
        self._view._v.refresh_bounds()
        return self._cam.projection_matrix_for_eye(eye)

    is_off_axis = property(lambda self: self._cam.is_off_axis)
    tracked_eye = property(lambda self: self._cam.tracked_eye)
    tracked_eye_axis = property(lambda self: self._cam.tracked_eye_axis, doc="The stereo eyes' axis, room coordinates.")
    screen = property(lambda self: self._cam.screen, doc="(lower_left, lower_right, upper_left), room coordinates.")
    world_from_room = property(lambda self: self._cam.world_from_room, doc="4x4: room coordinates -> world.")

    # -- stereo ----------------------------------------------------------------
    eye_separation = property(lambda self: self._cam.eye_separation, lambda self, s: setattr(self._cam, "eye_separation", s),
                              doc="Distance between the eyes (world units; room units when head-tracked); default focal / 30.")
    focal_distance = property(lambda self: self._cam.focal_distance, lambda self, d: setattr(self._cam, "focal_distance", d),
                              doc="Distance of the zero-parallax plane; default (or 0): the distance to the center.")

    def stereo_view_matrix(self, eye: str) -> np.ndarray:
        """The view matrix of eye 'left', 'right' or 'center' (parallel axes, the eye moved along the camera's x)."""
        self._view._v.refresh_bounds()
        return self._cam.stereo_view_matrix(eye)

    def stereo_projection_matrix(self, eye: str) -> np.ndarray:
        """The asymmetric frustum of eye 'left', 'right' or 'center' (zero parallax at focal_distance)."""
        self._view._v.refresh_bounds()
        return self._cam.stereo_projection_matrix(eye)

    def project(self, point: Sequence[float]) -> tuple[float, float, float]:
        """World point -> (x_px, y_px, window depth), pixel (0, 0) top-left."""
        return self._cam.project(point)

    def unproject(self, x: float, y: float, depth: float) -> tuple[float, float, float]:
        """Window point (x_px, y_px, window depth in [0, 1]) -> world point; the inverse of project."""
        return self._cam.unproject(x, y, depth)

    view_matrix = property(lambda self: self._cam.view_matrix, doc="4x4 float64 (a copy).")
    projection_matrix = property(lambda self: self._cam.projection_matrix, doc="4x4 float64 (a copy).")
    eye = property(lambda self: self._cam.eye)
    center = property(lambda self: self._cam.center)
    up = property(lambda self: self._cam.up)
    fovy_deg = property(lambda self: self._cam.fovy_deg)
    near = property(lambda self: self._cam.near)
    far = property(lambda self: self._cam.far)
    is_orthographic = property(lambda self: self._cam.is_orthographic)
    ortho_half_height = property(lambda self: self._cam.ortho_half_height,
                                 doc="Half the visible height of an orthographic projection, world units (zoom divides it).")
    width = property(lambda self: self._cam.width, doc="Its viewport's width, pixels.")
    height = property(lambda self: self._cam.height, doc="Its viewport's height, pixels.")

    def __repr__(self) -> str:
        kind = "orthographic" if self.is_orthographic else f"perspective fovy={self.fovy_deg:g}°"
        eye, center = (", ".join(f"{c:.3g}" for c in p) for p in (self.eye, self.center))
        return f"<openflipper.Camera of viewport {self._index}: eye=({eye}) center=({center}) {kind}>"


class Viewport(ViewportSelectionMixin):
    """One viewport of a View: its camera, renderer, draw mode, post-processors.

    Window coordinates of a viewport start at its top-left corner; its
    ``width`` and ``height`` are its size in pixels (``rect`` places it in
    the view's image). ``pick``, ``select`` and ``snapshot`` work in them.
    """

    def __init__(self, view: "View", index: int):
        self._view, self._index = view, index
        self.camera = Camera(view, index)

    @property
    def view(self) -> "View":
        return self._view

    @property
    def scene(self):
        return self._view.scene

    @property
    def index(self) -> int:
        """Position in the view's layout (reading order)."""
        return self._index

    @property
    def rect(self) -> tuple[int, int, int, int]:
        """(x, y, width, height) in pixels of the view's image, top-left origin."""
        return tuple(self._view._v.rect(self._index))

    @property
    def width(self) -> int:
        return self.rect[2]

    @property
    def height(self) -> int:
        return self.rect[3]

    def view_all(self, tight: bool = False) -> "Viewport":
        """Frames the whole scene in this viewport (tight: see Camera.view_all)."""
        self.camera.view_all(tight)
        return self

    def snapshot(self, depth: bool = False):
        """Renders the view; returns this viewport's part: (h, w, 4) uint8, and (h, w) float32 depth when depth=True."""
        x, y, w, h = self.rect
        out = self._view.snapshot(depth=depth)
        return tuple(a[y:y + h, x:x + w] for a in out) if depth else out[y:y + h, x:x + w]

    @property
    def renderer(self) -> str:
        return self._view._v.renderer(self._index)

    @renderer.setter
    def renderer(self, name: str) -> None:
        _plugin_manager.ensure_loaded()
        self._view._v.set_renderer(self._index, name)

    @property
    def stereo(self) -> str:
        """Stereo output: "off", "anaglyph" (red: left eye, green and blue: right), "anaglyph_dubois" (Dubois'
        least-squares red/cyan matrices), "side_by_side" or "top_bottom" (each eye in its half). The eyes are the
        camera's (camera.eye_separation, camera.focal_distance)."""
        return self._view._v.stereo(self._index)

    @stereo.setter
    def stereo(self, mode: str) -> None:
        self._view._v.set_stereo(self._index, mode)

    @property
    def renderer_options(self) -> dict:
        """Options of this viewport's renderer, e.g. {"passes": 4} for "dual_depth_peeling"
        (ValueError naming the options the renderer takes). Another renderer starts without options."""
        return dict(self._view._v.renderer_options(self._index))

    @renderer_options.setter
    def renderer_options(self, options: dict) -> None:
        _plugin_manager.ensure_loaded()
        self._view._v.set_renderer_options(self._index, {str(k): float(v) for k, v in dict(options).items()})

    @property
    def draw_mode(self) -> str:
        return self._view._v.draw_mode(self._index)

    @draw_mode.setter
    def draw_mode(self, mode: str) -> None:
        self._view._v.set_draw_mode(self._index, mode)

    @property
    def post_processors(self) -> list[str]:
        return self._view._v.post_processors(self._index)

    @post_processors.setter
    def post_processors(self, names: Sequence[str]) -> None:
        _plugin_manager.ensure_loaded()
        self._view._v.set_post_processors(self._index, list(names))

    @property
    def background(self) -> tuple[float, float, float, float]:
        return self._view._v.background(self._index)

    @background.setter
    def background(self, rgba: Sequence[float]) -> None:
        c = [float(x) for x in rgba]
        if len(c) == 3:
            c.append(1.0)
        if len(c) != 4:
            raise ValueError("background must be (r, g, b) or (r, g, b, a) in [0, 1]")
        self._view._v.set_background(self._index, c)

    @property
    def view_matrix(self) -> np.ndarray:
        return self.camera.view_matrix

    @property
    def projection_matrix(self) -> np.ndarray:
        return self.camera.projection_matrix

    def __repr__(self) -> str:
        return (f"<openflipper.Viewport {self.index} of a {self.view.layout} view: {self.width}x{self.height} "
                f"renderer={self.renderer!r} draw_mode={self.draw_mode!r}>")


class View(ViewSelectionMixin):
    """A view of a scene split into viewports; properties without a viewport act on viewport 0.

    ``scene.view(...)`` makes a headless one; ``of.app.view`` is the app window's.
    """

    def __init__(self, scene, width: int = 800, height: int = 600, layout: str = "single", samples: int = 0):
        _check_size(width, height)
        _plugin_manager.ensure_loaded()
        self._attach_core(scene, _core._View(scene, int(width), int(height), layout))
        self._v.samples = samples

    @classmethod
    def attached(cls, scene, core) -> "View":
        """A View over a C++ view someone else owns (the app window's), with the same interface as _core._View."""
        view = cls.__new__(cls)
        view._attach_core(scene, core)
        return view

    def _attach_core(self, scene, core) -> None:
        self.scene = scene
        self._v = core
        self._viewport_cache: list[Viewport] = []

    # -- layout -------------------------------------------------------------
    @property
    def layout(self) -> str:
        """"single", "horizontal" (left | right), "vertical" (top / bottom) or "quad"."""
        return self._v.layout

    @layout.setter
    def layout(self, name: str) -> None:
        self._v.layout = name

    @property
    def viewports(self) -> list[Viewport]:
        """The viewports of the current layout, in reading order (the same objects while they exist)."""
        n = self._v.n_viewports()
        while len(self._viewport_cache) < n:
            self._viewport_cache.append(Viewport(self, len(self._viewport_cache)))
        del self._viewport_cache[n:]
        return list(self._viewport_cache)

    @property
    def samples(self) -> int:
        """MSAA samples (0: off, exact pixel coverage)."""
        return self._v.samples

    @samples.setter
    def samples(self, n: int) -> None:
        self._v.samples = n

    @property
    def width(self) -> int:
        return self._v.width

    @property
    def height(self) -> int:
        return self._v.height

    def resize(self, width: int, height: int) -> None:
        _check_size(width, height)
        self._v.resize(int(width), int(height))

    # -- viewport 0 shortcuts -----------------------------------------------
    @property
    def camera(self) -> Camera:
        """Viewport 0's Camera (look_at, orbit, pan, zoom; see openflipper.view.Camera)."""
        return self.viewports[0].camera

    view_matrix = property(lambda self: self.viewports[0].camera.view_matrix, doc="4x4 float64, OpenGL conventions.")
    projection_matrix = property(lambda self: self.viewports[0].camera.projection_matrix, doc="4x4 float64, OpenGL conventions.")

    def _all(self, attr: str, value) -> None:
        for vp in self.viewports:
            setattr(vp, attr, value)

    renderer = property(lambda self: self.viewports[0].renderer, lambda self, v: self._all("renderer", v),
                        doc="Renderer of every viewport (set one through view.viewports[i]).")
    stereo = property(lambda self: self.viewports[0].stereo, lambda self, v: self._all("stereo", v),
                      doc="Stereo mode of every viewport ('off', 'anaglyph', 'anaglyph_dubois', 'side_by_side', 'top_bottom').")
    renderer_options = property(lambda self: self.viewports[0].renderer_options, lambda self, v: self._all("renderer_options", v),
                                doc="Renderer options of every viewport (e.g. {'passes': 4}).")
    draw_mode = property(lambda self: self.viewports[0].draw_mode, lambda self, v: self._all("draw_mode", v),
                         doc="Draw mode(s), e.g. 'smooth' or 'flat+wireframe'.")
    post_processors = property(lambda self: self.viewports[0].post_processors, lambda self, v: self._all("post_processors", v))
    background = property(lambda self: self.viewports[0].background, lambda self, v: self._all("background", v))

    def view_all(self, tight: bool = False) -> "View":
        """Every viewport frames the whole scene (tight: its bounding box just fits; see Camera.view_all)."""
        self._v.refresh_bounds()
        self._v.view_all(True) if tight else self._v.view_all()  # the app window's view takes no argument
        return self

    # -- input --------------------------------------------------------------
    def send_input(self, event: "_core.InputEvent") -> bool | None:
        """Delivers mouse, wheel or key input (an ``of.input.InputEvent``, in its viewport's pixels)
        as the app's viewports do: the interceptors first, then the viewport's navigation (left
        drag orbits, middle pans, right or the wheel zooms, A views all, arrows orbit). Returns
        True when an interceptor consumed it. In the app the event becomes the Qt input a mouse
        would give (the selection tools see it too) and None is returned."""
        deliver = getattr(self._v, "send_input", None)
        if deliver is not None:  # the app window's view
            deliver(event)
            return None
        if _core.offer_input(event):
            return True
        viewports = self.viewports
        i = event.viewport
        if not 0 <= i < len(viewports):
            raise IndexError(f"input for viewport {i}; this view has {len(viewports)}")
        if event.type == "key_press" and event.key == 0x41 and not event.modifiers:
            viewports[i].camera.view_all()
            return False
        navigators = self.__dict__.setdefault("_navigators", {})
        self._v.refresh_bounds()
        navigators.setdefault(i, _core.Navigator()).handle(self._v.camera(i), event)
        return False

    # -- images -------------------------------------------------------------
    def render(self) -> None:
        self._v.refresh_bounds()
        self._v.render()

    def snapshot(self, width: int | None = None, height: int | None = None, *, depth: bool = False, eye: str | None = None,
                 tile_size: int | None = None):
        """Renders; returns (H, W, 4) uint8 (row 0 at the top), and depth too when depth=True.
        eye="left" / "right" / "center": every viewport in mono as that eye sees it, whatever its stereo mode.

        width, height: an image of that size instead of the view's (the same cameras and layout, each camera's
        field of view kept), of any size: beyond the GL context's largest viewport it is put together from
        tiles, each rendered through its sub-frustum of the camera (off-axis), the same image a direct render
        gives. tile_size: the largest tile side (default: the context's limit, view.max_image_size). Such a
        snapshot renders in mono (eye, default "center"), and post-processors see each tile alone."""
        if width is not None or height is not None or tile_size is not None:
            w = self.width if width is None else width
            h = self.height if height is None else height
            _check_size(w, h, tiled=True)
            if tile_size is not None and (int(tile_size) != tile_size or tile_size < 1):
                raise ValueError(f"tile_size must be a positive integer, got {tile_size!r}")
            self._v.refresh_bounds()
            img, d = self._v.render_tiled(int(w), int(h), int(tile_size or 0), eye or "center", bool(depth))
            return (img, d) if depth else img
        if eye is None:
            self.render()
        else:
            self._v.refresh_bounds()
            self._v.render_eye(eye)
        img = self._v.read_color()
        return (img, self._v.read_depth()) if depth else img

    @property
    def max_image_size(self) -> int:
        """The largest side in pixels the GL context renders in one piece (creates the context); larger
        snapshots are tiled."""
        return self._v.max_image_size()

    def snapshot_depth(self) -> np.ndarray:
        """Renders; returns (H, W) float32 window depth in [0, 1], 1 = background."""
        self.render()
        return self._v.read_depth()

    # -- the 3D pointer -------------------------------------------------------
    def pointer_at(self, x: float, y: float, size: float | None = None,
                   color: Sequence[float] = (1.0, 0.5, 0.0, 1.0)) -> tuple[np.ndarray, np.ndarray] | None:
        """Places the 3D pointer on the surface under pixel (x, y) of the view's image: at the depth the
        depth buffer holds there, as a ring oriented by the normal of the depth surface around it (from the
        neighbouring pixels' depths), drawn in every viewport (in stereo at its depth in each eye).
        size: the ring's radius in world units (default 2% of the scene's bounding-box diagonal).
        Returns (position, normal) in world coordinates, or None over the background (no pointer then)."""
        self._v.clear_pointer()
        self._v.refresh_bounds()
        self._v.render_eye("center")  # the mono view's depth, whatever the stereo mode
        depth = self._v.read_depth()
        px, py = int(x), int(y)
        vp = next((v for v in self.viewports if v.rect[0] <= px < v.rect[0] + v.rect[2] and v.rect[1] <= py < v.rect[1] + v.rect[3]), None)
        if vp is None or depth[py, px] >= 1.0:
            return None
        rx, ry, rw, rh = vp.rect
        cam = vp.camera

        def at(ix, iy):
            return np.array(cam.unproject(ix - rx + 0.5, iy - ry + 0.5, float(depth[iy, ix])))

        def neighbour(ix, iy, dx, dy):
            for s in (1, -1):  # the side that is on the surface
                jx, jy = ix + s * dx, iy + s * dy
                if rx <= jx < rx + rw and ry <= jy < ry + rh and depth[jy, jx] < 1.0:
                    return at(jx, jy), s
            return None, 0

        p = at(px, py)
        (a, sa), (b, sb) = neighbour(px, py, 1, 0), neighbour(px, py, 0, 1)
        if a is None or b is None:
            normal = np.array(cam.eye) - p
        else:
            normal = np.cross((a - p) * sa, (b - p) * sb)
            if np.dot(normal, np.array(cam.eye) - p) < 0:
                normal = -normal
        normal = normal / np.linalg.norm(normal)
        if size is None:
            box = self.scene.bounding_box()
            size = 0.02 * float(np.linalg.norm(np.subtract(box[1], box[0]))) if box else 0.01
        self._v.set_pointer(tuple(p), tuple(normal), float(size), [float(c) for c in color])
        return p, normal

    def clear_pointer(self) -> None:
        """Removes the 3D pointer."""
        self._v.clear_pointer()

    @property
    def has_pointer(self) -> bool:
        return self._v.has_pointer()

    @property
    def overlays(self) -> list[str]:
        """Names of the overlays drawn in every viewport (peers' views as frustums, openflipper.net)."""
        return self._v.overlay_names()

    def stats(self) -> dict:
        """Counters of the last render: objects, draw calls, program switches, collect/sort/submit ms."""
        return self._v.stats()

    def show(self, *, tool: str = "navigate", primitive: str = "face") -> "Viewer":
        """An interactive Viewer of this view (Jupyter: a canvas with controls; elsewhere its PNG); see openflipper.viewer."""
        from .viewer import Viewer

        return Viewer(self, tool=tool, primitive=primitive)

    def _repr_png_(self) -> bytes:
        return _png_bytes(self.snapshot())

    def __repr__(self) -> str:
        return f"<openflipper.View {self.width}x{self.height} {self.layout} renderer={self.renderer!r} draw_mode={self.draw_mode!r}>"



# The largest side a view takes: the texture size OpenGL drivers commonly allow (llvmpipe's, most GPUs');
# refused at the call rather than failing at the next snapshot.
MAX_VIEW_SIDE = 16384


def _check_size(width, height, tiled: bool = False) -> None:
    """A view's size; a tiled snapshot's may exceed MAX_VIEW_SIDE (its tiles do not)."""
    if int(width) != width or int(height) != height:
        raise ValueError(f"view size must be integers, got {width}x{height}")
    if width <= 0 or height <= 0:
        raise ValueError(f"view size must be positive, got {width}x{height}")
    if not tiled and (width > MAX_VIEW_SIDE or height > MAX_VIEW_SIDE):
        raise ValueError(f"view size {width}x{height} exceeds the largest side a view takes ({MAX_VIEW_SIDE} pixels)")
