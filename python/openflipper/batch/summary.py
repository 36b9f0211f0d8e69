"""The summary of a batch: one record per file, as JSON (OUTDIR/summary.json) and as a table."""
from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass, field

STATUSES = ("ok", "skipped", "error")


@dataclass
class Summary:
    script: str
    outdir: str
    executor: str                      # "local:N" or the Dask scheduler's address
    records: list[dict] = field(default_factory=list)
    wall_seconds: float = 0.0

    def add(self, record: dict) -> None:
        self.records.append(record)

    def counts(self) -> dict[str, int]:
        return {s: sum(r["status"] == s for r in self.records) for s in STATUSES}

    @property
    def failed(self) -> list[dict]:
        return [r for r in self.records if r["status"] == "error"]

    def record(self, path: str) -> dict:
        """The record of one input file (by its path)."""
        path = os.path.abspath(path)
        for r in self.records:
            if r["file"] == path:
                return r
        raise KeyError(f"{path} is not an input of this batch")

    def to_dict(self) -> dict:
        ordered = sorted(self.records, key=lambda r: r["file"])
        return {"script": self.script, "outdir": self.outdir, "executor": self.executor,
                "counts": self.counts(), "wall_seconds": round(self.wall_seconds, 3), "files": ordered}

    def write(self, path: str | None = None) -> str:
        """Writes the JSON summary atomically (temporary file + rename); returns its path."""
        path = path or os.path.join(self.outdir, "summary.json")
        fd, tmp = tempfile.mkstemp(prefix=".summary.", suffix=".json", dir=os.path.dirname(path))
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                json.dump(self.to_dict(), f, indent=1)
            os.replace(tmp, path)
        except BaseException:
            os.unlink(tmp)
            raise
        return path

    def table(self) -> str:
        """One line per file: name, status, seconds, then its outputs or its error."""
        rows = [("file", "status", "seconds", "outputs / error")]
        for r in sorted(self.records, key=lambda r: r["file"]):
            detail = r["error"] if r["status"] == "error" else ", ".join(r["outputs"]) or "-"
            rows.append((os.path.basename(r["file"]), r["status"], f"{r['seconds']:.2f}", detail))
        widths = [max(len(row[i]) for row in rows) for i in range(3)]
        lines = [f"{a:<{widths[0]}}  {b:<{widths[1]}}  {c:>{widths[2]}}  {d}" for a, b, c, d in rows]
        c = self.counts()
        lines.append(f"{len(self.records)} files: {c['ok']} ok, {c['skipped']} skipped (complete), "
                     f"{c['error']} failed; {self.wall_seconds:.2f} s on {self.executor}")
        return "\n".join(lines)
