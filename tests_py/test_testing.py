"""openflipper.testing: each criterion fails when it should and passes when it should."""
from __future__ import annotations

import numpy as np
import pytest

import openflipper as of
from openflipper.testing import Criteria, ReferencePool, assert_image_matches, compare_images, settings

ONLY_PIXELS = dict(max_brightness_difference=None, max_histogram_distance=None)
ONLY_BRIGHTNESS = dict(max_differing_fraction=None, max_histogram_distance=None)
ONLY_HISTOGRAM = dict(max_differing_fraction=None, max_brightness_difference=None)


@pytest.fixture(scope="module")
def rendered() -> np.ndarray:
    """A real snapshot: the bundled sample, shaded, on the default background."""
    scene = of.Scene()
    scene.load(of.sample_path())
    return scene.snapshot(160, 120)


def _object_mask(img: np.ndarray) -> np.ndarray:
    background = img[0, 0]
    return np.any(img != background, axis=2)


def test_identical_and_rerendered_images_pass_every_criterion(rendered):
    result = assert_image_matches(rendered, rendered.copy(), max_channel_difference=0)
    assert [m.value for m in result.measurements] == [0, 0, 0, 0]
    again = of.Scene()
    again.load(of.sample_path())
    assert_image_matches(again.snapshot(160, 120), rendered, max_channel_difference=0)


def test_near_identical_image_passes(rendered):
    rng = np.random.default_rng(1)
    noisy = rendered.astype(np.int16)
    noisy[..., :3] += rng.integers(-2, 3, size=noisy[..., :3].shape)
    result = assert_image_matches(np.clip(noisy, 0, 255).astype(np.uint8), rendered)
    assert all(m.passed for m in result.measurements)


def test_shifted_image_fails_the_pixel_criterion_only(rendered):
    assert _object_mask(rendered).mean() > 0.05, "the sample must fill a good part of the image"
    shifted = np.roll(rendered, 3, axis=1)  # same pixels, so the same histogram and brightness
    result = compare_images(shifted, rendered)
    verdicts = {m.name.split(" ")[0]: m.passed for m in result.measurements}
    assert verdicts == {"pixels": False, "mean": True, "histogram": True}
    with pytest.raises(AssertionError, match=r"pixels differing by more than 16 \(fraction\): [0-9.]+ \(threshold 0.002\) FAILED"):
        assert_image_matches(shifted, rendered, **ONLY_PIXELS)


def test_darkened_image_fails_the_brightness_criterion(rendered):
    darker = rendered.copy()
    darker[..., :3] = (darker[..., :3] * 0.9).astype(np.uint8)
    with pytest.raises(AssertionError, match=r"mean brightness difference: [0-9.]+ \(threshold 2\) FAILED"):
        assert_image_matches(darker, rendered, **ONLY_BRIGHTNESS)
    # A tiny darkening is within the threshold.
    slightly = rendered.copy()
    slightly[..., :3] = np.maximum(slightly[..., :3].astype(np.int16) - 1, 0).astype(np.uint8)
    assert_image_matches(slightly, rendered, **ONLY_BRIGHTNESS)


def test_recolored_object_fails_the_histogram_criterion(rendered):
    mask = _object_mask(rendered)
    recolored = rendered.copy()
    recolored[mask, 1:3] = (rendered[mask, 1:3] * 0.4).astype(np.uint8)  # the gray-blue cow turns red
    with pytest.raises(AssertionError, match=r"histogram distance \(earth mover's\): [0-9.]+ \(threshold 0.01\) FAILED"):
        assert_image_matches(recolored, rendered, **ONLY_HISTOGRAM)


def test_contrast_change_at_equal_brightness_fails_only_the_histogram(rendered):
    gray = np.full((64, 64, 3), 128, np.uint8)
    contrast = gray.copy()
    contrast[::2] = 88
    contrast[1::2] = 168  # same mean, far wider spread
    result = compare_images(contrast, gray, Criteria(max_differing_fraction=None))
    assert [m.passed for m in result.measurements] == [True, False]


def test_one_far_off_pixel_fails_only_the_largest_difference_criterion(rendered):
    spot = rendered.copy()
    spot[10, 10, :3] = 255 - spot[10, 10, :3]
    assert_image_matches(spot, rendered)  # one pixel of 19200 is under the fraction threshold
    with pytest.raises(AssertionError, match="largest channel difference: .*FAILED"):
        assert_image_matches(spot, rendered, max_channel_difference=40)


def test_failure_writes_actual_expected_and_diff_and_names_them(rendered, tmp_path):
    shifted = np.roll(rendered, 5, axis=0)
    with pytest.raises(AssertionError) as info:
        assert_image_matches(shifted, rendered, results_dir=tmp_path, name="sample")
    message = str(info.value)
    for kind in ("actual", "expected", "diff"):
        path = next(tmp_path.rglob(f"sample/{kind}.png"))
        assert str(path) in message
    assert np.array_equal(of.read_png(str(next(tmp_path.rglob("sample/actual.png")))), shifted)
    diff = of.read_png(str(next(tmp_path.rglob("sample/diff.png"))))
    differing = np.abs(shifted.astype(int) - rendered.astype(int)).max(axis=2) > 16
    assert np.all(diff[differing, 0] >= 128) and np.all(diff[differing, 1] == 0)
    assert np.all(diff[~differing, 0] == diff[~differing, 1])  # unchanged pixels stay gray


def test_png_path_reference_and_shape_mismatch(rendered, tmp_path):
    png = tmp_path / "ref.png"
    of.write_png(str(png), rendered)
    assert_image_matches(rendered, png)
    assert_image_matches(rendered, str(png))
    with pytest.raises(AssertionError, match=r"shape \(60, 80, 4\) differs from the reference's \(120, 160, 4\)"):
        assert_image_matches(rendered[::2, ::2], png, results_dir=tmp_path / "r")


def test_bad_arguments_are_clear_errors(rendered, tmp_path):
    with pytest.raises(TypeError, match="uint8"):
        assert_image_matches(rendered.astype(np.float32), rendered)
    with pytest.raises(ValueError, match=r"shape \(H, W\), \(H, W, 3\) or \(H, W, 4\)"):
        assert_image_matches(np.zeros((4, 4, 2), np.uint8), rendered)
    with pytest.raises(FileNotFoundError, match="missing.png"):
        assert_image_matches(rendered, tmp_path / "missing.png")
    with pytest.raises(TypeError, match="unknown image criteria"):
        assert_image_matches(rendered, rendered, max_fraction=0.1)
    with pytest.raises(ValueError, match="reference case name"):
        assert_image_matches(rendered, "../escape", pool=tmp_path)


def test_pool_passes_against_any_reference_and_reports_the_closest(rendered, tmp_path):
    pool = ReferencePool(tmp_path / "pool")
    darker = rendered.copy()
    darker[..., :3] //= 2
    pool.accept("case", darker)
    with pytest.raises(AssertionError, match=r"matches none of the 1 reference\(s\)"):
        assert_image_matches(rendered, "case", pool=pool, results_dir=tmp_path / "results")
    pool.accept("case", rendered)
    assert [p.name for p in pool.references("case")] == ["0.png", "1.png"]
    assert_image_matches(rendered, "case", pool=pool)
    assert_image_matches(darker, "case", pool=pool)
    assert pool.replace("case", rendered).name == "0.png"
    assert [p.name for p in pool.references("case")] == ["0.png"]
    assert np.array_equal(of.read_png(str(pool.references("case")[0])), rendered)


def test_missing_reference_and_accept_modes(rendered, tmp_path, monkeypatch):
    pool = ReferencePool(tmp_path / "pool")
    with pytest.raises(AssertionError, match="(?s)no reference image for 'views/front'.*--of-accept"):
        assert_image_matches(rendered, "views/front", pool=pool, results_dir=tmp_path / "results")
    assert next((tmp_path / "results").rglob("views/front/actual.png"))
    monkeypatch.setattr(settings, "accept", "add")
    monkeypatch.setattr(settings, "accepted", [])
    assert_image_matches(rendered, "views/front", pool=pool)
    assert_image_matches(rendered, "views/front", pool=pool)  # matches now: nothing more is added
    assert settings.accepted == [pool.folder("views/front") / "0.png"]
    monkeypatch.setattr(settings, "accept", "")
    assert_image_matches(rendered, "views/front", pool=pool)
