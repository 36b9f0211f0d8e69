"""Waiting on another thread's state in tests: poll a condition up to a generous deadline
(never a fixed sleep, which a loaded machine outlasts)."""
from __future__ import annotations

import time


def wait_for(predicate, timeout: float = 10.0) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.005)
    return bool(predicate())
