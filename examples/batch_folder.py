"""Batch mode over a folder: one script per file, each in a fresh scene, on a local process pool.

    python examples/batch_folder.py INPUT_DIR OUTPUT_DIR
    # the same from the shell: openflipper batch SCRIPT INPUT_DIR/*.off -o OUTPUT_DIR --workers 2
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

from openflipper.batch import run_batch

# What runs per file: `scene`, `of`, `input_path` and `output_dir` are bound. Files written to output_dir
# land in OUTPUT_DIR/<file name>/ once the script succeeds; a failing file does not stop the others.
SCRIPT = '''
mesh = scene.load(input_path)
scene.plugins.decimater.decimate(mesh, faces=max(mesh.n_faces // 4, 4))
scene.save(mesh, f"{output_dir}/decimated.ply")
json.dump({"faces": mesh.n_faces}, open(f"{output_dir}/stats.json", "w"))
'''


def main(inputs: Path, out: Path) -> None:
    script = out.parent / f"{out.name}_script.py"
    script.parent.mkdir(parents=True, exist_ok=True)
    script.write_text("import json\n" + SCRIPT)
    files = sorted(inputs.glob("*.off"))[:4]
    summary = run_batch(script, files, out, workers=2, progress=False)
    print(summary.table())
    for f in files:
        stats = out / f.name / "stats.json"
        if stats.exists():
            print(f"{f.name}: {json.loads(stats.read_text())['faces']} faces")
    # A rerun skips the files whose outputs are complete (resumable batches).
    again = run_batch(script, files, out, workers=2, progress=False)
    print(f"rerun: {again.to_dict()['counts']}")


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]))
