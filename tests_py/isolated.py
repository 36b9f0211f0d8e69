"""Runs a reproducer in its own Python process, so that a crash, an abort or a hang fails one test with what
the process printed, instead of taking the test session down.

``run_isolated(code)`` runs ``code`` (dedented) with a timeout and, where given, an address-space limit, and
returns the CompletedProcess after asserting that it ended by itself (no signal, no timeout) with status 0.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap


def _limit_memory(limit_bytes: int):
    def apply():
        import resource

        resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))
    return apply


def run_isolated(code: str, *, timeout: float = 120, memory_limit: int | None = None, env: dict | None = None,
                 expect_rc: int = 0, send_sigint_after: float | None = None) -> subprocess.CompletedProcess:
    """Runs code in a fresh interpreter; asserts it exits with expect_rc (a signal or a timeout fails)."""
    source = textwrap.dedent(code)
    full_env = {**os.environ, "OPENFLIPPER_PROGRESS": "0", **(env or {})}
    preexec = _limit_memory(memory_limit) if memory_limit else None
    p = subprocess.Popen([sys.executable, "-c", source], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=full_env, preexec_fn=preexec)
    try:
        if send_sigint_after is not None:
            try:
                p.wait(send_sigint_after)
            except subprocess.TimeoutExpired:
                p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
        raise AssertionError(f"hung: still running after {timeout} s\nstdout:\n{out}\nstderr:\n{err[-4000:]}")
    if p.returncode < 0:
        raise AssertionError(f"killed by signal {signal.Signals(-p.returncode).name}\nstdout:\n{out}\n"
                             f"stderr:\n{err[-4000:]}")
    assert p.returncode == expect_rc, f"exit status {p.returncode}\nstdout:\n{out}\nstderr:\n{err[-4000:]}"
    return subprocess.CompletedProcess(p.args, p.returncode, out, err)
