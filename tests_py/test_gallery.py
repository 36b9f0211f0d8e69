"""The gallery the tour renders (examples/gallery.py) matches its references.

References live in tests_py/references/gallery/<picture>/<n>.png (one per GL
driver that draws differently; llvmpipe's are 0.png). They are made by
rendering, not by hand: ``pytest tests_py/test_gallery.py --of-accept`` adds
a picture that matches none (a new driver), ``--of-replace-references`` makes
the current one the only reference (after an intended change of the gallery).
"""
from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

import openflipper as of
from openflipper.testing import assert_image_matches

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _gallery():
    spec = importlib.util.spec_from_file_location("gallery", EXAMPLES / "gallery.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


gallery = _gallery()


@pytest.fixture(scope="module")
def pictures():
    return gallery.pictures()


NAMES = ["shaded", "wireframe", "curvature_flat", "lasso_selection", "decimate_before", "decimate_after",
         "smooth_before", "smooth_after", "quad_split"]


def test_gallery_has_every_picture(pictures):
    assert list(pictures) == NAMES
    w, h = gallery.SIZE
    assert all(pictures[n].shape == (h, w, 4) for n in NAMES if n != "quad_split")
    assert pictures["quad_split"].shape == (2 * h, 2 * w, 4)


@pytest.mark.parametrize("name", NAMES)
def test_gallery_picture_matches_reference(pictures, name):
    assert_image_matches(pictures[name], f"gallery/{name}")


def test_gallery_pictures_show_what_they_say(pictures):
    def red(img):   # pixels that are clearly red: the selection and positive curvature
        r, g, b = (img[..., i].astype(int) for i in range(3))
        return (r > 180) & (g < 120) & (b < 120)

    assert red(pictures["lasso_selection"]).mean() > 0.05 and red(pictures["shaded"]).mean() == 0
    assert red(pictures["curvature_flat"]).mean() > 0.02
    # Before and after differ; the quad's four viewports all differ from each other.
    assert not np.array_equal(pictures["decimate_before"], pictures["decimate_after"])
    assert not np.array_equal(pictures["smooth_before"], pictures["smooth_after"])
    h, w = gallery.SIZE[1], gallery.SIZE[0]
    quad = pictures["quad_split"]
    parts = [quad[y:y + h, x:x + w] for y in (0, h) for x in (0, w)]
    assert len({p.tobytes() for p in parts}) == 4


def test_render_gallery_writes_pictures_and_contact_sheet(tmp_path, pictures):
    paths = gallery.render_gallery(tmp_path)
    assert set(paths) == set(NAMES) | {"contact_sheet"}
    for name in NAMES:
        assert np.array_equal(of.read_png(str(paths[name])), pictures[name])
    sheet = of.read_png(str(paths["contact_sheet"]))
    w, h = gallery.SIZE
    gap = 4
    assert np.array_equal(sheet[gap:gap + h, gap:gap + w], pictures["shaded"])          # first cell
    assert np.array_equal(sheet[2 * gap + h:2 * gap + 2 * h, gap:gap + w], pictures["decimate_before"])  # row 2
    qx = gap + 4 * (w + gap)
    assert np.array_equal(sheet[gap:gap + 2 * h, qx:qx + 2 * w], pictures["quad_split"])
