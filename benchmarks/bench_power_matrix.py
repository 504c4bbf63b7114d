"""Power-transfer sweep: in-process vs a local Dask cluster of 1 and 2 workers.

Reports wall times and the scaling efficiency ``t_1 / (2 t_2)`` from 1 to 2 workers
(clusters started and warmed up before timing, so model loading is not counted), and
that the three results are bit-for-bit equal, with the machine load before and after
(:mod:`_scaling`).  This machine has 2 cores shared with others: read the ratios, not the
absolute times.

    python benchmarks/bench_power_matrix.py [--n-omega 240] [--chunk 10]
"""

from __future__ import annotations

import argparse

import numpy as np
from _scaling import measure, report


def main() -> None:
    from gimbalsym.harvest import default_hydrodynamics, sweep_transfer

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-omega", type=int, default=240)
    ap.add_argument("--chunk", type=int, default=10)
    ap.add_argument("--model", default="ship_full_gimbal")
    a = ap.parse_args()
    hydro = default_hydrodynamics(omega_min=1.0, omega_max=25.0, n_omega=a.n_omega)
    kw = {"heading_deg": (90.0, 135.0, 180.0), "chunk": a.chunk, "progress": False}

    def run(ex):
        return sweep_transfer(a.model, hydro, executor=ex, **kw)[0]

    def warm(ex):  # load the model once here, and on every worker
        sweep_transfer(a.model, hydro, omega=hydro.omega[: 4 * a.chunk], executor=ex, **kw)

    res = measure(run, warm, lambda x, y: np.array_equal(x.power, y.power))
    report(f"{a.model}: {a.n_omega} frequencies x 3 headings, {-(-a.n_omega // a.chunk)} "
           "tasks", *res)


if __name__ == "__main__":
    main()
