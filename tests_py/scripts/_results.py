"""What an integration script reports: named numbers (results.json) and snapshots (<name>.png).

Scripts run as `openflipper run SCRIPT OUT_DIR`; tests_py/test_integration.py
compares the numbers with expected/<script>.json and the snapshots with the
reference pool (tests_py/references/integration/<script>/<name>).
"""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

import openflipper as of

DATA = Path(os.environ.get("OPENFLIPPER_DATA_DIR", Path(__file__).resolve().parents[3] / "shared" / "data"))


class Results:
    def __init__(self, argv: list[str]):
        if len(argv) < 2:
            raise SystemExit(f"usage: openflipper run {argv[0] if argv else 'SCRIPT'} OUT_DIR")
        self.out = Path(argv[1])
        self.out.mkdir(parents=True, exist_ok=True)
        self.values: dict[str, float] = {}

    def record(self, key: str, value) -> None:
        """A number (or None where a measure does not apply, e.g. the volume of an open mesh)."""
        self.values[key] = None if value is None else float(value)

    def snapshot(self, name: str, image: np.ndarray) -> None:
        of.write_png(str(self.out / f"{name}.png"), image)

    def save(self) -> None:
        (self.out / "results.json").write_text(json.dumps(self.values, indent=1, sort_keys=True))
