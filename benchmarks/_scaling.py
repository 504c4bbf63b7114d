"""The one scaling report of the Dask benchmarks (bench_power_matrix, bench_ship_grid_dask).

Times a sweep in this process and on a ``LocalCluster`` of 1 and 2 worker processes in
the same run and prints the ratios: the overhead of one worker against this process, the
speed-up and the scaling efficiency ``t_1 / (2 t_2)`` from 1 to 2 workers, and the
machine load (``os.getloadavg``) before and after (the 2 cores are shared: read the
ratios, not the absolute times).  The clusters are the ones ``--workers N`` starts
(:func:`gimbalsym.runner.executor.local_cluster`); one worker with Dask's default
settings (its profiler on, ``MALLOC_TRIM_THRESHOLD_`` set) is timed too, as the baseline
of that configuration.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from typing import Any


def measure(run: Callable[[Any], Any], warm: Callable[[Any], Any],
            same: Callable[[Any, Any], bool]) -> tuple[float, dict[Any, float], tuple, tuple]:
    """``run(executor) -> result`` here and on 1 and 2 local workers (each warmed up with
    ``warm(executor)`` first, untimed); asserts ``same(result, in-process result)``.

    Returns the in-process time [s], cluster -> time [s] (``1``, ``2``: gimbalsym's local
    clusters; ``"1 dask default"``: one worker of a plain ``LocalCluster``), load before
    and after.
    """
    import distributed

    from gimbalsym.runner.executor import ExecutorSettings, local_cluster

    def plain(n: int) -> Any:
        return distributed.LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                        dashboard_address=None, silence_logs=40)

    load0 = os.getloadavg()
    warm(None)
    t0 = time.perf_counter()
    ref = run(None)
    t_here = time.perf_counter() - t0
    times = {}
    # Dask's nanny copies its pre-spawn environment into this process (MALLOC_TRIM_...),
    # which every later worker would inherit: the plain cluster comes last
    for label, make, n in ((1, local_cluster, 1), (2, local_cluster, 2),
                           ("1 dask default", plain, 1)):
        with make(n) as c:
            ex = ExecutorSettings(scheduler=c.scheduler_address)
            warm(ex)
            t0 = time.perf_counter()
            out = run(ex)
            times[label] = time.perf_counter() - t0
            assert same(out, ref), f"results on {label} worker(s) differ from in process"
    return t_here, times, load0, os.getloadavg()


def report(title: str, t_here: float, times: dict[Any, float], load0: tuple,
           load1: tuple) -> None:
    """Print the times, ratios and load of :func:`measure`."""
    print(title)
    print(f"  in process      {t_here:7.2f} s")
    t_plain = times["1 dask default"]
    print(f"  dask, 1 worker, Dask's defaults (profiler, malloc trim) {t_plain:7.2f} s  "
          f"(overhead vs in process {t_plain / t_here:.2f}x)")
    print(f"  dask, 1 worker  {times[1]:7.2f} s  (overhead vs in process "
          f"{times[1] / t_here:.2f}x)")
    print(f"  dask, 2 workers {times[2]:7.2f} s  (speed-up {times[1] / times[2]:.2f}x, "
          f"efficiency t1/(2 t2) = {times[1] / (2 * times[2]):.2f})")
    print("  results bit-for-bit equal: yes")
    print(f"  load average (1, 5, 15 min) before {load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}"
          f", after {load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f} on {os.cpu_count()} cores")
