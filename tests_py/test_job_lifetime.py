"""Jobs and the process's lifetime (issue 17): a script that exits with background jobs running, and plug-ins
reloaded while their functions run, end cleanly (they used to end in SIGSEGV or SIGBUS). Each in its own process."""
from __future__ import annotations

import textwrap

from isolated import run_isolated

LONG_PYTHON_PLUGIN = """\
import time, numpy as np, openflipper as of

class Slow(of.Plugin):
    name = "slow"
    interfaces = ("Algorithm",)

    @of.function
    def spin(self, scene, obj: of.DataObject, seconds: float = 60.0):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            np.asarray(obj.points).sum()
        return 1
"""


def with_plugin(code: str) -> str:
    return LONG_PYTHON_PLUGIN + textwrap.dedent(code)


def test_exiting_with_background_jobs_running_cancels_and_joins_them(data_dir):
    r = run_isolated(with_plugin(f"""
        s = of.Scene()
        m = s.load({str(data_dir / 'meshes' / 'bunny.off')!r})
        jobs = [s.plugins.smoother.smooth(m, iterations=100000, background=True),
                s.plugins.slow.spin(m, background=True),
                s.plugins.subdivider.subdivide(s.load({str(data_dir / 'meshes' / 'bunny.off')!r}), steps=4,
                                               background=True)]
        print("leaving with", [j.state for j in jobs])
    """), timeout=120)
    assert r.stdout.strip() == "leaving with ['running', 'running', 'running']"


def test_a_python_functions_job_can_be_cancelled(data_dir):
    r = run_isolated(with_plugin(f"""
        s = of.Scene()
        m = s.load({str(data_dir / 'meshes' / 'bunny.off')!r})
        j = s.plugins.slow.spin(m, background=True)
        time.sleep(0.3)
        j.cancel()
        print(j.wait(30), j.state)
    """), timeout=120)
    assert r.stdout.split() == ["True", "cancelled"]


def test_reloading_a_plugin_while_its_function_runs(data_dir, tmp_path):
    """Three threads call a Python plug-in's function while the main thread reloads it (an editor saving the file):
    each call returns, or raises a clear error while the plug-in is between its old and new definition."""
    (tmp_path / "slowplug.py").write_text(LONG_PYTHON_PLUGIN.replace('name = "slow"', 'name = "slowplug"'))
    r = run_isolated(f"""
        import threading, openflipper as of
        s = of.Scene()
        m = s.load({str(data_dir / 'meshes' / 'bunny.off')!r})
        outcomes = []
        def call():
            for _ in range(4):
                try:
                    outcomes.append(s.plugins.slowplug.spin(m, seconds=0.1))
                except (ValueError, AttributeError, of.PluginError) as e:
                    outcomes.append(type(e).__name__)
        threads = [threading.Thread(target=call) for _ in range(3)]
        for t in threads:
            t.start()
        for _ in range(10):
            of.plugins.reload("slowplug")
        for t in threads:
            t.join()
        print(len(outcomes), 1 in outcomes)
    """, timeout=120, env={"OPENFLIPPER_PLUGIN_PATH": str(tmp_path)})
    assert r.stdout.split() == ["12", "True"]
