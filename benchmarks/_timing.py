"""The one best-of-N wall timer of the in-process benchmarks."""

from __future__ import annotations

import math
import time
from collections.abc import Callable


def best_time(fn: Callable[[], object], repeats: int, *, warm: bool = False) -> float:
    """Shortest wall time [s] of ``repeats`` calls of ``fn`` (after one untimed call when
    ``warm``: compiled kernels and caches built)."""
    if warm:
        fn()
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best
