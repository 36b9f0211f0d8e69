"""Integration suite: the scripts in tests_py/scripts/ run through `openflipper run` in batch mode.

Each script writes named numbers and snapshots to an output folder. Numbers
are compared with tests_py/scripts/expected/<script>.json: {"values": {...},
"tolerances": {"<fnmatch pattern>": absolute tolerance}} (exact when no
pattern matches); snapshots with the reference pool case
integration/<script>/<name> through openflipper.testing.
A missing expected file fails the test and writes the measured one to the
results folder for review (it is never accepted automatically).
"""
from __future__ import annotations

import fnmatch
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

import openflipper as of
from openflipper.testing import assert_image_matches, settings

SCRIPTS = Path(__file__).with_name("scripts")
CASES = sorted(p.stem for p in SCRIPTS.glob("*.py") if not p.name.startswith("_"))


def _tolerance(key: str, tolerances: dict[str, float]) -> float:
    matches = [tol for pattern, tol in tolerances.items() if fnmatch.fnmatchcase(key, pattern)]
    return min(matches) if matches else 0.0


def _mismatches(measured: dict, expected: dict) -> list[str]:
    values, tolerances = expected["values"], expected.get("tolerances", {})
    problems = [f"{k}: missing from the results (expected {values[k]})" for k in sorted(set(values) - set(measured))]
    problems += [f"{k}: not in the expected values (measured {measured[k]})" for k in sorted(set(measured) - set(values))]
    for key in sorted(set(values) & set(measured)):
        want, got, tol = values[key], measured[key], _tolerance(key, tolerances)
        if want is None or got is None:
            ok = want is got
        else:
            ok = math.isfinite(got) and abs(got - want) <= tol
        if not ok:
            problems.append(f"{key}: measured {got}, expected {want} ± {tol}")
    return problems


@pytest.mark.parametrize("case", CASES)
def test_script(case, tmp_path, data_dir):
    out = tmp_path / "out"
    env = dict(os.environ, OPENFLIPPER_DATA_DIR=str(data_dir))
    proc = subprocess.run([sys.executable, "-m", "openflipper", "run", str(SCRIPTS / f"{case}.py"), str(out)],
                          capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, f"{case}.py failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    measured = json.loads((out / "results.json").read_text())
    assert measured, f"{case}.py recorded no results"

    expected_path = SCRIPTS / "expected" / f"{case}.json"
    if not expected_path.is_file():
        proposal = settings.results_dir / "integration" / f"{case}.json"
        proposal.parent.mkdir(parents=True, exist_ok=True)
        proposal.write_text(json.dumps({"values": measured, "tolerances": {}}, indent=1, sort_keys=True))
        pytest.fail(f"no expected values {expected_path}; measured ones written to {proposal} for review")
    problems = _mismatches(measured, json.loads(expected_path.read_text()))
    assert not problems, f"{case}.py results differ from {expected_path.name}:\n  " + "\n  ".join(problems)

    snapshots = sorted(out.glob("*.png"))
    for png in snapshots:
        assert_image_matches(of.read_png(str(png)), f"integration/{case}/{png.stem}")


def test_mismatch_report_names_key_value_and_tolerance():
    expected = {"values": {"a.count": 10, "a.area": 1.0, "b.volume": None, "c": 1.0}, "tolerances": {"*.area": 0.01}}
    measured = {"a.count": 11, "a.area": 1.005, "b.volume": 2.0, "d": 3.0}
    assert _mismatches(measured, expected) == ["c: missing from the results (expected 1.0)",
                                               "d: not in the expected values (measured 3.0)",
                                               "a.count: measured 11, expected 10 ± 0.0",
                                               "b.volume: measured 2.0, expected None ± 0.0"]
    assert _mismatches({"x": float("nan")}, {"values": {"x": 1.0}, "tolerances": {"x": 1e9}}) == \
        ["x: measured nan, expected 1.0 ± 1000000000.0"]
