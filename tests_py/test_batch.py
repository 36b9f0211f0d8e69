"""openflipper batch: a script per file on a process pool and on Dask, resumable, atomic."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from openflipper.batch import MANIFEST, output_names, run_batch

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"
SMALL_MESHES = ["torus_quad.off", "multibody.stl", "soup.stl", "spot_control_mesh.obj", "mesh_with_border.off",
                "decimated-knight.off", "suzanne.obj", "two_spheres.obj", "cow.ply", "blobby_3cc.off",
                "horse_quad.obj", "beetle.obj", "bones.off"]
BROKEN = DATA / "malformed" / "assimp_invalid.off"

SCRIPT = '''
import os
mesh = scene.load(input_path)
scene.save(mesh, os.path.join(output_dir, "mesh.ply"))
with open(os.path.join(output_dir, "counts.txt"), "w") as f:
    f.write(f"{mesh.n_vertices} {mesh.n_faces}\\n")
result = {"vertices": mesh.n_vertices, "faces": mesh.n_faces, "argv": argv[1:]}
'''


def _inputs(folder: Path, count: int = 39) -> list[str]:
    """count links to real meshes under distinct names, plus one broken file: 40 inputs."""
    folder.mkdir()
    files = []
    for i in range(count):
        source = DATA / "meshes" / SMALL_MESHES[i % len(SMALL_MESHES)]
        link = folder / f"{i:02d}_{source.name}"
        link.symlink_to(source)
        files.append(str(link))
    broken = folder / f"zz_{BROKEN.name}"
    broken.symlink_to(BROKEN)
    return files + [str(broken)]


def _outputs(outdir: Path) -> dict[str, bytes]:
    found = {}
    for path in sorted(outdir.rglob("*")):
        if path.is_file() and path.name not in (MANIFEST, "summary.json"):
            found[str(path.relative_to(outdir))] = path.read_bytes()
    return found


@pytest.fixture
def script(tmp_path) -> str:
    path = tmp_path / "convert.py"
    path.write_text(SCRIPT)
    return str(path)


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        yield c


def test_forty_files_on_a_local_cluster_match_the_process_pool(tmp_path, script, cluster):
    files = _inputs(tmp_path / "in")
    local = run_batch(script, files, str(tmp_path / "local"), workers=2, progress=False, args=["x"])
    dask = run_batch(script, files, str(tmp_path / "dask"), scheduler=cluster.scheduler_address, progress=False,
                     args=["x"])
    for summary in (local, dask):
        assert summary.counts() == {"ok": 39, "skipped": 0, "error": 1}
        (bad,) = summary.failed
        assert bad["file"] == files[-1]
        assert "FileFormatError" in bad["error"] and BROKEN.name in bad["error"]
    assert dask.executor == cluster.scheduler_address and local.executor == "local:2"
    assert _outputs(tmp_path / "local") == _outputs(tmp_path / "dask")
    assert len(_outputs(tmp_path / "local")) == 2 * 39
    # Results against the file itself, read independently (trimesh).
    trimesh = pytest.importorskip("trimesh")
    for path in files[:-1]:
        rec = dask.record(path)
        assert rec["result"]["argv"] == ["x"] and rec["status"] == "ok"
        assert local.record(path)["result"] == rec["result"]
        if path.endswith(".off") and "torus" in path:
            ref = trimesh.load(path, process=False, force="mesh")
            assert rec["result"]["vertices"] == len(ref.vertices)
    # The summary on disk is the same summary.
    on_disk = json.loads((tmp_path / "dask" / "summary.json").read_text())
    assert on_disk["counts"] == {"ok": 39, "skipped": 0, "error": 1}
    assert {r["file"] for r in on_disk["files"]} == set(files)


def test_rerun_skips_complete_outputs_and_redoes_the_rest(tmp_path, script):
    files = _inputs(tmp_path / "in", count=6)
    out = tmp_path / "out"
    first = run_batch(script, files, str(out), workers=2, progress=False)
    assert first.counts() == {"ok": 6, "skipped": 0, "error": 1}
    first_outputs = _outputs(out)
    names = output_names(files)
    # Damage three outputs: a missing folder, a truncated file, a manifest of another script.
    import shutil

    shutil.rmtree(out / names[0])
    (out / names[1] / "mesh.ply").write_bytes(b"ply\n")
    manifest = json.loads((out / names[2] / MANIFEST).read_text())
    manifest["script_sha256"] = "0" * 64
    (out / names[2] / MANIFEST).write_text(json.dumps(manifest))
    second = run_batch(script, files, str(out), workers=2, progress=False)
    assert second.counts() == {"ok": 3, "skipped": 3, "error": 1}
    assert {r["file"] for r in second.records if r["status"] == "ok"} == set(files[:3])
    assert second.record(files[3])["result"] == first.record(files[3])["result"]
    assert _outputs(out) == first_outputs  # the damaged ones rebuilt, the others untouched
    forced = run_batch(script, files, str(out), workers=1, progress=False, force=True)
    assert forced.counts() == {"ok": 6, "skipped": 0, "error": 1}


def test_a_failing_script_leaves_no_partial_outputs(tmp_path):
    script = tmp_path / "half.py"
    script.write_text('open(output_dir + "/first.txt", "w").write("x")\n'
                      'if "bunny" in input_path:\n    raise RuntimeError("stopped halfway")\n'
                      'result = 7\n')
    files = [str(DATA / "meshes" / "bunny.off"), str(DATA / "meshes" / "torus_quad.off")]
    summary = run_batch(str(script), files, str(tmp_path / "out"), workers=2, progress=False)
    bad = summary.record(files[0])
    assert bad["status"] == "error" and bad["error"] == "RuntimeError: stopped halfway"
    assert "half.py" in bad["traceback"]
    assert summary.record(files[1])["result"] == 7
    assert sorted(os.listdir(tmp_path / "out")) == ["summary.json", "torus_quad.off"]


def test_a_worker_that_dies_is_reported_and_the_others_finish(tmp_path):
    script = tmp_path / "crash.py"
    script.write_text('import os, signal\nif "cow" in input_path:\n    os.kill(os.getpid(), signal.SIGKILL)\n'
                      'result = len(input_path)\n')
    files = [str(DATA / "meshes" / n) for n in ("bunny.off", "cow.ply", "torus_quad.off", "soup.stl", "suzanne.obj")]
    summary = run_batch(str(script), files, str(tmp_path / "out"), workers=2, progress=False)
    assert summary.counts() == {"ok": 4, "skipped": 0, "error": 1}
    (dead,) = summary.failed
    assert dead["file"] == files[1] and "worker process died" in dead["error"]
    assert all(summary.record(f)["result"] == len(f) for f in files if f != files[1])


def test_files_start_largest_first(tmp_path):
    # One worker runs the files in the order they are handed out: by size, largest first, so the last to
    # start are the quick ones and no worker of a pool waits long at the end for another's big file.
    script = tmp_path / "when.py"
    script.write_text("import time\nresult = time.monotonic_ns()\n")
    files = [str(DATA / "meshes" / n) for n in SMALL_MESHES[:8]]
    assert len({os.path.getsize(f) for f in files}) == len(files)  # distinct sizes: one right order
    summary = run_batch(str(script), files, str(tmp_path / "out"), workers=1, progress=False)
    started = [r["file"] for r in sorted(summary.records, key=lambda r: r["result"])]
    assert started == sorted(files, key=os.path.getsize, reverse=True)


def test_result_must_be_json(tmp_path):
    script = tmp_path / "bad_result.py"
    script.write_text("result = object()\n")
    summary = run_batch(str(script), [str(DATA / "meshes" / "torus_quad.off")], str(tmp_path / "out"), workers=1,
                        progress=False)
    assert "not JSON-serializable" in summary.failed[0]["error"]


def test_output_names_are_unique_and_order_free(tmp_path):
    a, b = tmp_path / "a" / "m.off", tmp_path / "b" / "m.off"
    names = output_names([str(a), str(b), str(tmp_path / "c.off")])
    assert len(set(names)) == 3 and names[2] == "c.off" and all(n.startswith("m.off-") for n in names[:2])
    assert output_names([str(b), str(a)]) == names[1::-1]


def test_cli_batch_prints_a_table_and_fails_for_a_failed_file(tmp_path, script):
    files = [str(DATA / "meshes" / "torus_quad.off"), str(BROKEN)]
    env = dict(os.environ)
    run = subprocess.run([sys.executable, "-m", "openflipper", "batch", script, *files, "-o", str(tmp_path / "o"),
                          "--workers", "1", "-q"], capture_output=True, text=True, env=env, timeout=300)
    assert run.returncode == 1, run.stderr
    import re

    assert re.search(r"^torus_quad\.off +ok +[0-9.]+ +counts\.txt, mesh\.ply$", run.stdout, re.M), run.stdout
    assert re.search(r"^assimp_invalid\.off +error +[0-9.]+ +FileFormatError: .*assimp_invalid\.off", run.stdout, re.M)
    assert "2 files: 1 ok, 0 skipped (complete), 1 failed" in run.stdout
    again = subprocess.run([sys.executable, "-m", "openflipper", "batch", script, files[0], "-o", str(tmp_path / "o"),
                            "--json", "-q"], capture_output=True, text=True, env=env, timeout=300)
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout)["counts"] == {"ok": 0, "skipped": 1, "error": 0}
    missing = subprocess.run([sys.executable, "-m", "openflipper", "batch", script, str(tmp_path / "nope.off"),
                              "-o", str(tmp_path / "o")], capture_output=True, text=True, env=env, timeout=300)
    assert missing.returncode == 1 and "batch input not found" in missing.stderr
