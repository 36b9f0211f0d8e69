"""Smoke start: brings up batch mode with the configured plug-ins and reports.

Run as `openflipper run [--plugins ...] start.py OUT.json`; writes the plug-in
records and every log record at WARNING or above to OUT.json.
"""
import json
import logging

import openflipper as of

records = []


class Collect(logging.Handler):
    def emit(self, record: logging.LogRecord) -> None:
        records.append({"level": record.levelname, "logger": record.name, "message": record.getMessage()})


logging.getLogger().addHandler(Collect(level=logging.WARNING))
of.plugins.ensure_loaded()
scene.load(of.sample_path()) if "file_obj" in of.plugins else None  # noqa: F821 (`scene` is bound by `openflipper run`)
with open(argv[1], "w") as out:  # noqa: F821 (bound by `openflipper run`)
    json.dump({"plugins": of.plugins.list(), "log": records, "objects": len(scene.objects)}, out)  # noqa: F821
