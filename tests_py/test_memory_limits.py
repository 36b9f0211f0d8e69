"""Memory (issue 17): work whose result cannot fit is refused before it starts with a MemoryLimitError (a
MemoryError) naming the estimate and the limit; each reproducer runs in its own process, most under an
address-space limit (as `ulimit -v` or a batch scheduler sets one)."""
from __future__ import annotations

import pytest

import openflipper as of
from isolated import run_isolated

GiB = 1 << 30


def test_memory_limit_error_is_a_memory_error():
    assert issubclass(of.MemoryLimitError, MemoryError)


def test_subdividing_beyond_any_memory_is_refused_before_it_starts(scene, data_dir):
    m = scene.load(data_dir / "meshes" / "bunny.off")
    faces = m.n_faces
    job = scene.plugins.subdivider.subdivide(m, steps=10, background=True)
    with pytest.raises(of.MemoryLimitError, match=r"subdivider.subdivide\(algorithm='loop', steps=10\), making about "
                                                  r"7.3e\+09 faces, needs about .* GiB \(estimate\), more than the .* "
                                                  r"this process may still allocate"):
        job.result()
    assert job.state == "failed" and m.n_faces == faces and scene.undo_count(m) == 0


@pytest.mark.parametrize("call", [
    "s.plugins.subdivider.subdivide(m, steps=6)",
    "s.plugins.subdivider.subdivide(m, algorithm='sqrt3', steps=8)",
    "s.plugins.remesher.isotropic(m, edge_length=1e-4, iterations=1)",
    "m.texture = np.zeros((20000, 20000, 3), np.uint8)",
])
def test_under_an_address_space_limit_big_results_are_refused_with_the_estimate(data_dir, call):
    r = run_isolated(f"""
        import numpy as np, openflipper as of
        s = of.Scene()
        m = s.load({str(data_dir / 'meshes' / 'bunny.off')!r})
        faces = m.n_faces
        try:
            {call}
            print("accepted")
        except of.MemoryLimitError as e:
            print("refused", m.n_faces == faces, e)
    """, memory_limit=3 * GiB, timeout=120)
    assert r.stdout.startswith("refused True "), r.stdout
    assert "(estimate), more than the" in r.stdout and "may still allocate" in r.stdout


def test_what_fits_still_runs_under_the_limit(data_dir):
    r = run_isolated(f"""
        import openflipper as of
        s = of.Scene()
        m = s.load({str(data_dir / 'meshes' / 'bunny.off')!r})
        s.plugins.subdivider.subdivide(m, steps=2)
        print(m.n_faces)
    """, memory_limit=3 * GiB, timeout=120)
    assert r.stdout.split() == [str(6966 * 16)]


def test_an_allocation_failure_inside_a_job_fails_the_job_not_the_process(data_dir):
    """Under the limit, remeshing to 2e-4 (about 3.4M faces) is let through by the estimate but runs out of address
    space (thread arenas count too): the job fails with a MemoryError, the mesh stays as it was."""
    r = run_isolated(f"""
        import numpy as np, openflipper as of
        s = of.Scene()
        m = s.load({str(data_dir / 'meshes' / 'bunny.off')!r})
        points = np.array(m.points)
        job = s.plugins.remesher.isotropic(m, edge_length=2e-4, iterations=1, background=True)
        try:
            job.result()
            print("finished")
        except MemoryError as e:
            print(job.state, np.array_equal(m.points, points), s.undo_count(m))
        s.plugins.smoother.smooth(m, iterations=1)  # the process goes on
        print("alive")
    """, memory_limit=3 * GiB, timeout=300)
    assert r.stdout.split() in (["finished", "alive"], ["failed", "True", "0", "alive"])
