"""PNG bytes of an image array (IPython's _repr_png_, notebook outputs), through the core's libpng writer."""
from __future__ import annotations

import numpy as np

from . import _core


def png_bytes(img: np.ndarray) -> bytes:
    import os
    import tempfile

    fd, path = tempfile.mkstemp(suffix=".png")
    os.close(fd)
    try:
        _core.write_png(path, np.ascontiguousarray(img))
        with open(path, "rb") as f:
            return f.read()
    finally:
        os.unlink(path)
