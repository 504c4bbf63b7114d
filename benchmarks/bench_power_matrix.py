"""Power-transfer sweep: in-process vs a local Dask cluster of 1 and 2 workers.

Reports wall times and the scaling efficiency ``t_1 / (2 t_2)`` from 1 to 2 workers
(clusters started and warmed up before timing, so model loading is not counted), and
that the three results are bit-for-bit equal.  This machine has 2 cores shared with
others: read the ratios, not the absolute times.

    python benchmarks/bench_power_matrix.py [--n-omega 240] [--chunk 10]
"""

from __future__ import annotations

import argparse
import time

import numpy as np


def main() -> None:
    import distributed

    from gimbalsym.harvest import default_hydrodynamics, sweep_transfer
    from gimbalsym.simulation.executor import ExecutorSettings

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-omega", type=int, default=240)
    ap.add_argument("--chunk", type=int, default=10)
    ap.add_argument("--model", default="ship_full_gimbal")
    a = ap.parse_args()
    hydro = default_hydrodynamics(omega_min=1.0, omega_max=25.0, n_omega=a.n_omega)
    kw = {"heading_deg": (90.0, 135.0, 180.0), "chunk": a.chunk, "progress": False}
    sweep_transfer(a.model, hydro, omega=hydro.omega[:2], **kw)  # load/compile once
    t0 = time.perf_counter()
    ref, _ = sweep_transfer(a.model, hydro, **kw)
    t_here = time.perf_counter() - t0
    times = {}
    for n in (1, 2):
        with distributed.LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                      dashboard_address=None, silence_logs=40) as c:
            ex = ExecutorSettings(scheduler=c.scheduler_address)
            sweep_transfer(a.model, hydro, omega=hydro.omega[: 2 * n * a.chunk], executor=ex,
                           **kw)  # warm every worker
            t0 = time.perf_counter()
            pt, _ = sweep_transfer(a.model, hydro, executor=ex, **kw)
            times[n] = time.perf_counter() - t0
            assert np.array_equal(pt.power, ref.power), "results differ"
    print(f"{a.model}: {a.n_omega} frequencies x 3 headings, {-(-a.n_omega // a.chunk)} tasks")
    print(f"  in process      {t_here:7.2f} s")
    print(f"  dask, 1 worker  {times[1]:7.2f} s  (overhead vs in process "
          f"{times[1] / t_here:.2f}x)")
    print(f"  dask, 2 workers {times[2]:7.2f} s  (speed-up {times[1] / times[2]:.2f}x, "
          f"efficiency {times[1] / (2 * times[2]):.2f})")
    print("  results bit-for-bit equal: yes")


if __name__ == "__main__":
    main()
