"""A bounded stress run (issue 17): random sequences of loads, edits, background jobs with random cancels, undo and
redo, renders, picks, selections and numpy reads, from several threads at once, each sequence in its own process
(tests_py/isolated.py). It fails on a signal, a hang, an unexpected exception type or an inconsistent mesh (face
indices out of range, non-finite points) once the threads are joined. A fixed seed always runs; a few random seeds
are printed, so a failure can be rerun with `OF_STRESS_SEEDS=<seed> pytest tests_py/test_stress.py`."""
from __future__ import annotations

import os
import random

import pytest

from isolated import run_isolated

SECONDS = 4.0  # per sequence, all threads together

PROGRAM = r"""
import random, sys, threading, time
import numpy as np
import openflipper as of

seed, seconds, bunny, cow = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4]
scene = of.Scene()
meshes = [scene.load(bunny), scene.load(cow)]
view = of.View(scene, 48, 48)
expected = (ValueError, IndexError, of.Cancelled, of.ObjectDeletedError, of.MemoryLimitError, TimeoutError,
            of.ConcurrentChangeError)  # a job refuses to commit over edits another thread made meanwhile
stop = time.monotonic() + seconds
lock = threading.Lock()
counts = {}
jobs = []

def act(rng, main_thread):
    m = rng.choice(meshes)
    what = rng.choice(["smooth", "subdivide", "decimate", "undo", "redo", "render", "pick", "select", "read",
                       "cancel", "points"])
    if what == "render" and not main_thread:  # the view's GL context belongs to the thread that made it
        what = "pick"
    if what == "smooth":
        jobs.append(scene.plugins.smoother.smooth(m, iterations=rng.randint(1, 20), background=True))
    elif what == "subdivide" and m.n_faces < 60000:
        jobs.append(scene.plugins.subdivider.subdivide(m, steps=1, background=True))
    elif what == "decimate" and m.n_vertices > 500:
        jobs.append(scene.plugins.decimater.decimate(m, vertices=m.n_vertices // 2, background=True))
    elif what == "undo":
        scene.undo(m)
    elif what == "redo":
        scene.redo(m)
    elif what == "render":
        view.snapshot()
    elif what == "pick":
        view.pick(rng.uniform(-10, 58), rng.uniform(-10, 58))
    elif what == "select":
        scene.select(m, "toggle", "face", view=view, point=(rng.uniform(0, 48), rng.uniform(0, 48)))
    elif what == "read":
        p, f = np.asarray(m.points), np.asarray(m.faces)
        float(p.sum()), int(f.sum())
    elif what == "cancel" and jobs:
        rng.choice(jobs).cancel()
    elif what == "points":
        p = np.array(m.points)
        m.set_points(p + rng.uniform(-1e-4, 1e-4))
    return what

def worker(k):
    rng = random.Random(seed * 100 + k)
    while time.monotonic() < stop:
        try:
            what = act(rng, k == 0)
        except expected as e:
            what = type(e).__name__
        with lock:
            counts[what] = counts.get(what, 0) + 1

view.snapshot()  # the GL context is made here, on the main thread, which renders from then on
threads = [threading.Thread(target=worker, args=(k,)) for k in (1, 2)]
for t in threads:
    t.start()
worker(0)
for t in threads:
    t.join()
for j in jobs:
    j.wait(60)
    assert j.done(), f"job {j} still running"
    assert j.state in ("finished", "cancelled", "failed"), j.state
    if j.state == "failed":
        try:
            j.result()
        except expected:
            pass
for m in meshes:
    p, f = np.asarray(m.points), np.asarray(m.faces)
    assert np.isfinite(p).all(), "non-finite points"
    assert f.size == 0 or (f.min() >= 0 and f.max() < len(p)), "face indices out of range"
print(sorted(counts.items()))
"""


def seed_for(run: str) -> int:
    """The fixed seed, a seed given in OF_STRESS_SEEDS, or a fresh random one (printed with the test's output)."""
    given = [int(x) for x in os.environ.get("OF_STRESS_SEEDS", "").split(",") if x]
    if run == "fixed":
        return given[0] if given else 1
    return given[int(run[-1]) % len(given)] if given else random.SystemRandom().randrange(2, 10**6)


@pytest.mark.parametrize("run", ["fixed", "random1", "random2"])  # stable ids: xdist workers collect alike
def test_random_concurrent_sequences_never_crash_hang_or_corrupt(data_dir, run):
    seed = seed_for(run)
    print(f"stress seed {seed} (rerun: OF_STRESS_SEEDS={seed})")
    code = f"import sys; sys.argv = ['stress', '{seed}', '{SECONDS}', {str(data_dir / 'meshes' / 'bunny.off')!r}, " \
           f"{str(data_dir / 'meshes' / 'cow.ply')!r}]\n" + PROGRAM
    r = run_isolated(code, timeout=180)
    assert r.stdout.startswith("[("), f"seed {seed}: {r.stdout}"
