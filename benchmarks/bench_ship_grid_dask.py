"""Chapter 6 grid: in-process vs a local Dask cluster of 1 and 2 workers (same run).

The (model, configuration) pairs of ``--pairs`` over the Section 6.2.4 frequencies and
headings (each frequency one part of ``executor.run_parts``), timed in this process and
on a ``LocalCluster`` of 1 and 2 worker processes (each warmed up before timing: the
compiled model is built once into the shared cache and loaded by every worker, so neither
the build nor the worker start is counted).  Reports the wall times, the scaling
efficiency ``t_1 / (2 t_2)`` from 1 to 2 workers and the machine load (:mod:`_scaling`),
and checks the three results are bit-for-bit equal.  This machine has 2 cores shared
with others: read the ratios, not the absolute times.

    python benchmarks/bench_ship_grid_dask.py [--duration-s 60] [--hydro-source analytic]
"""

from __future__ import annotations

import argparse
from dataclasses import replace

import numpy as np
from _scaling import measure, report

MEASURES = ("mean_P_elec", "rms_theta_p", "rms_phi_p", "tf_heave", "tf_pitch",
            "energy_closure")


def _equal(a, b) -> bool:
    return all(np.array_equal(a[k][v].values, b[k][v].values) for k in a for v in MEASURES
               if v in a[k])


def main() -> None:
    from gimbalsym.simulation.ship_campaign import run_ship_grid
    from gimbalsym.simulation.ship_settings import ShipCampaignSettings, hydrodynamics

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration-s", type=float, default=60.0)
    ap.add_argument("--hydro-source", default="analytic",
                    choices=("analytic", "capytaine", "auto"))
    ap.add_argument("--pairs", nargs="+", default=["ship_full_gimbal:pto",
                                                   "ship_gimbal_2dof:pto"],
                    metavar="MODEL:CONFIG")
    a = ap.parse_args()
    pairs = [tuple(p.split(":")) for p in a.pairs]
    s = ShipCampaignSettings(duration=a.duration_s, hydro_source=a.hydro_source)
    hydro = hydrodynamics(s)
    # the same runs (a compiled integrator is specific to the step count), one frequency
    short = replace(s, frequencies_hz=s.frequencies_hz[:1])

    def grid(settings, ex):
        return run_ship_grid(pairs, settings=settings, hydro=hydro, progress=False,
                             histories=False, executor=ex)

    res = measure(lambda ex: grid(s, ex), lambda ex: grid(short, ex), _equal)
    report(f"Chapter 6 grid: {len(pairs)} pair(s) x {len(s.frequencies_hz)} frequencies x "
           f"{len(s.headings_deg)} headings, {a.duration_s:g} s runs, "
           f"{len(pairs) * len(s.frequencies_hz)} parts", *res)


if __name__ == "__main__":
    main()
