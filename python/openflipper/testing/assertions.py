"""``assert_image_matches``: a snapshot against a reference image or pool."""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .image_compare import Comparison, Criteria, as_image, compare_images, diff_image
from .reference_pool import ReferencePool, check_case_name, write_png_atomic


@dataclass
class Settings:
    """Where references and results live, and whether new images are accepted.

    The pytest plug-in fills these from its options; outside pytest they come
    from the environment (OPENFLIPPER_REFERENCE_DIR, OPENFLIPPER_RESULTS_DIR).
    """

    reference_dir: Path = field(default_factory=lambda: Path(os.environ.get("OPENFLIPPER_REFERENCE_DIR", "references")))
    results_dir: Path = field(default_factory=lambda: Path(os.environ.get("OPENFLIPPER_RESULTS_DIR", "test-results")))
    accept: str = ""  # "" | "add" (join the pool when no reference matches) | "replace" (become the only reference)
    current_test: str = ""
    accepted: list[Path] = field(default_factory=list)


settings = Settings()


def assert_image_matches(image, reference, *, criteria: Criteria | None = None, name: str | None = None,
                         pool: ReferencePool | str | os.PathLike | None = None,
                         results_dir: str | os.PathLike | None = None, **thresholds) -> Comparison:
    """Asserts that ``image`` matches ``reference`` under ``criteria``.

    ``reference`` is an image array, a PNG path, or the name of a case in the
    reference pool (``pool``, default: the configured reference folder); a
    match against any reference of the pool passes. Keyword thresholds
    override single fields of ``criteria`` (see ``Criteria``). On a mismatch
    the actual, expected and diff images are written to the results folder and
    named in the AssertionError, which lists every criterion's value and
    threshold. Returns the passing comparison.
    """
    crit = (criteria or Criteria()).with_overrides(**thresholds)
    actual = as_image(image, "actual image")
    results = Path(results_dir) if results_dir is not None else settings.results_dir
    if _is_pool_name(reference):
        pool = pool if isinstance(pool, ReferencePool) else ReferencePool(pool or settings.reference_dir)
        return _match_pool(actual, check_case_name(reference), pool, crit, results)
    label = name or (Path(reference).stem if isinstance(reference, (str, Path)) else "image")
    expected = as_image(reference, f"reference {reference}" if isinstance(reference, (str, Path)) else "reference")
    result = compare_images(actual, expected, crit)
    if not result.passed:
        files = _write_results(results / _case_folder(label), actual, expected, result)
        raise AssertionError(f"image does not match the reference{_described(reference)}:\n{result.report()}\n{files}")
    return result


def _match_pool(actual: np.ndarray, name: str, pool: ReferencePool, crit: Criteria, results: Path) -> Comparison:
    if settings.accept == "replace":
        settings.accepted.append(pool.replace(name, actual))
        return Comparison()
    refs = pool.references(name)
    tried = [(compare_images(actual, as_image(p, f"reference {p}"), crit), p) for p in refs]
    for result, _ in tried:
        if result.passed:
            return result
    if settings.accept == "add":
        settings.accepted.append(pool.accept(name, actual))
        return Comparison()
    if not tried:
        files = _write_results(results / _case_folder(name), actual, None, None)
        raise AssertionError(f"no reference image for '{name}' in the pool {pool.folder(name)}\n{files}\n"
                             f"  run pytest with --of-accept to accept it")
    best, best_path = min(tried, key=lambda t: t[0].badness())
    files = _write_results(results / _case_folder(name), actual, as_image(best_path), best)
    raise AssertionError(f"image '{name}' matches none of the {len(refs)} reference(s) in {pool.folder(name)}; "
                         f"closest: {best_path.name}\n{best.report()}\n{files}\n"
                         f"  if the new image is right: pytest --of-accept (adds it) or --of-replace-references")


def _is_pool_name(reference) -> bool:
    return isinstance(reference, str) and not reference.lower().endswith(".png") and not Path(reference).is_file()


def _case_folder(label: str) -> str:
    test = re.sub(r"[^A-Za-z0-9_.\-]+", "_", settings.current_test).strip("_")
    return f"{test}/{label}" if test else label


def _described(reference) -> str:
    return f" {reference}" if isinstance(reference, (str, Path)) else ""


def _write_results(folder: Path, actual: np.ndarray, expected: np.ndarray | None, result: Comparison | None) -> str:
    written = {"actual": write_png_atomic(folder / "actual.png", actual)}
    if expected is not None:
        written["expected"] = write_png_atomic(folder / "expected.png", expected)
        written["diff"] = write_png_atomic(folder / "diff.png",
                                           diff_image(actual, expected, result.differing if result else None))
    return "\n".join(f"  {k}: {v}" for k, v in written.items())
