"""Headless first: `import openflipper` (and whatever works without a window) maps no GL or Qt
library and imports no GL or Qt Python module. Tests look in a fresh interpreter (python -c),
which does not have tests_py on its path: they put DEFINE_GL_OR_QT_LOADED in front of their code
and call gl_or_qt_loaded() where the check belongs."""
from __future__ import annotations

import inspect
import sys

GL_QT_LIBRARIES = ("libGL", "libEGL", "libepoxy", "libOpenGL", "libQt")  # libGL also names libGLX, libGLdispatch
GL_QT_MODULES = ("PyQt", "PySide", "moderngl")


def gl_or_qt_loaded(libraries: bool = True) -> list:
    """The GL / Qt shared libraries mapped into this process (unless libraries=False) and the GL / Qt
    Python modules imported; empty when there are none."""
    found = []
    if libraries:
        with open("/proc/self/maps") as f:
            maps = f.read()
        found += [name for name in GL_QT_LIBRARIES if name in maps]
    return found + sorted(m for m in sys.modules if m.startswith(GL_QT_MODULES))


DEFINE_GL_OR_QT_LOADED = (f"import sys\nGL_QT_LIBRARIES = {GL_QT_LIBRARIES!r}\nGL_QT_MODULES = {GL_QT_MODULES!r}\n\n\n"
                          + inspect.getsource(gl_or_qt_loaded))
