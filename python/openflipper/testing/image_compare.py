"""Image comparison criteria for regression tests of rendered snapshots.

Three independent criteria, each reporting its value and threshold:
per-pixel color difference (how many pixels differ by more than a
tolerance in some channel, and the largest channel difference anywhere),
mean brightness difference, and a histogram distance. A criterion set to
None is not checked.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

# Rec. 601 luma weights: brightness as people perceive it, not the plain channel mean.
_LUMA = np.array([0.299, 0.587, 0.114])


@dataclass(frozen=True)
class Criteria:
    """Thresholds of an image comparison (channel values are 0..255)."""

    pixel_tolerance: int = 16
    """A pixel differs when any of its channels differs by more than this."""
    max_differing_fraction: float | None = 0.002
    """Largest allowed fraction of differing pixels."""
    max_channel_difference: int | None = None
    """Largest allowed channel difference of any pixel (None: not checked)."""
    max_brightness_difference: float | None = 2.0
    """Largest allowed difference of the mean luma."""
    max_histogram_distance: float | None = 0.01
    """Largest allowed earth mover's distance between the channel histograms, as a fraction of the value range."""

    def with_overrides(self, **overrides) -> "Criteria":
        unknown = set(overrides) - set(self.__dataclass_fields__)
        if unknown:
            raise TypeError(f"unknown image criteria {sorted(unknown)}; valid: {sorted(self.__dataclass_fields__)}")
        return replace(self, **overrides)


@dataclass(frozen=True)
class Measurement:
    name: str
    value: float
    threshold: float
    passed: bool

    def __str__(self) -> str:
        verdict = "ok" if self.passed else "FAILED"
        return f"{self.name}: {self.value:.6g} (threshold {self.threshold:.6g}) {verdict}"


@dataclass
class Comparison:
    """The outcome of comparing one image against one reference."""

    measurements: list[Measurement] = field(default_factory=list)
    shape_error: str = ""
    differing: np.ndarray | None = None  # (H, W) bool: pixels beyond the tolerance

    @property
    def passed(self) -> bool:
        return not self.shape_error and all(m.passed for m in self.measurements)

    def badness(self) -> float:
        """How far past its thresholds the comparison is (0 when it passes); ranks references."""
        if self.shape_error:
            return float("inf")
        return sum(max(0.0, m.value / m.threshold - 1.0) if m.threshold > 0 else float(m.value > 0)
                   for m in self.measurements)

    def report(self) -> str:
        if self.shape_error:
            return self.shape_error
        return "\n".join(f"  {m}" for m in self.measurements)


def as_image(image, what: str = "image") -> np.ndarray:
    """An (H, W, C) uint8 array from an array or a PNG path."""
    if isinstance(image, (str, Path)):
        from openflipper import read_png

        path = Path(image)
        if not path.is_file():
            raise FileNotFoundError(f"{what}: no such PNG file: {path}")
        image = read_png(str(path))
    a = np.asarray(image)
    if a.dtype != np.uint8:
        raise TypeError(f"{what}: expected a uint8 image, got dtype {a.dtype}")
    if a.ndim == 2:
        a = a[:, :, None]
    if a.ndim != 3 or a.shape[2] not in (1, 3, 4) or a.shape[0] == 0 or a.shape[1] == 0:
        raise ValueError(f"{what}: expected shape (H, W), (H, W, 3) or (H, W, 4), got {a.shape}")
    return a


def _color(a: np.ndarray) -> np.ndarray:
    """The color channels (alpha dropped; gray kept as one channel)."""
    return a[:, :, :3] if a.shape[2] >= 3 else a


def brightness(a: np.ndarray) -> float:
    c = _color(a).astype(np.float64)
    return float((c @ _LUMA).mean()) if c.shape[2] == 3 else float(c.mean())


def histogram_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Largest per-channel earth mover's distance of the 256-bin histograms, in [0, 1].

    Unlike a bin-by-bin distance it grows with how far values moved, so noise
    of a level or two stays near 0 while a recolored region counts fully.
    """
    ca, cb = _color(a), _color(b)
    worst = 0.0
    for ch in range(ca.shape[2]):
        ha = np.bincount(ca[:, :, ch].ravel(), minlength=256) / ca[:, :, ch].size
        hb = np.bincount(cb[:, :, ch].ravel(), minlength=256) / cb[:, :, ch].size
        worst = max(worst, float(np.abs(np.cumsum(ha) - np.cumsum(hb)).sum() / 255.0))
    return worst


def compare_images(actual, expected, criteria: Criteria | None = None) -> Comparison:
    """Measures every criterion of ``criteria`` for ``actual`` against ``expected``."""
    c = criteria or Criteria()
    a, e = as_image(actual, "actual image"), as_image(expected, "expected image")
    if a.shape != e.shape:
        return Comparison(shape_error=f"  shape {a.shape} differs from the reference's {e.shape}")
    out = Comparison()
    channel_diff = np.abs(a.astype(np.int16) - e.astype(np.int16)).max(axis=2)
    out.differing = channel_diff > c.pixel_tolerance
    if c.max_differing_fraction is not None:
        frac = float(out.differing.mean())
        out.measurements.append(Measurement(f"pixels differing by more than {c.pixel_tolerance} (fraction)", frac,
                                            c.max_differing_fraction, frac <= c.max_differing_fraction))
    if c.max_channel_difference is not None:
        worst = int(channel_diff.max())
        out.measurements.append(Measurement("largest channel difference", worst, c.max_channel_difference,
                                            worst <= c.max_channel_difference))
    if c.max_brightness_difference is not None:
        d = abs(brightness(a) - brightness(e))
        out.measurements.append(Measurement("mean brightness difference", d, c.max_brightness_difference,
                                            d <= c.max_brightness_difference))
    if c.max_histogram_distance is not None:
        d = histogram_distance(a, e)
        out.measurements.append(Measurement("histogram distance (earth mover's)", d, c.max_histogram_distance,
                                            d <= c.max_histogram_distance))
    return out


def diff_image(actual, expected, differing: np.ndarray | None = None) -> np.ndarray:
    """A picture of the difference: the reference in faded gray, differing pixels in red (brighter = larger)."""
    a, e = as_image(actual), as_image(expected)
    if a.shape != e.shape:
        h, w = max(a.shape[0], e.shape[0]), max(a.shape[1], e.shape[1])
        out = np.zeros((h, w, 4), np.uint8)
        out[..., 3] = 255
        return out
    gray = brightness_map(e)
    out = np.empty(e.shape[:2] + (4,), np.uint8)
    out[..., 0] = out[..., 1] = out[..., 2] = (gray * 0.3 + 60).astype(np.uint8)
    out[..., 3] = 255
    mag = np.abs(a.astype(np.int16) - e.astype(np.int16)).max(axis=2)
    mask = differing if differing is not None else mag > 0
    out[mask, 0] = np.clip(128 + mag[mask], 0, 255).astype(np.uint8)
    out[mask, 1] = 0
    out[mask, 2] = 0
    return out


def brightness_map(a: np.ndarray) -> np.ndarray:
    c = _color(a).astype(np.float64)
    return c @ _LUMA if c.shape[2] == 3 else c[:, :, 0]
