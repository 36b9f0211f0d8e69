"""The renderer's current OpenGL context as a moderngl Context, for Python post-processors.

moderngl attaches to a context it did not create only once per process (a second
``create_context()`` finds none), so every post-processor shares this one."""
from __future__ import annotations

import threading

_lock = threading.Lock()
_ctx = None


def current_context():
    """moderngl's view of the context the renderer made current (EGL headless, the app's GLX)."""
    global _ctx
    with _lock:
        if _ctx is None:
            import moderngl

            _ctx = moderngl.create_context()
        return _ctx
