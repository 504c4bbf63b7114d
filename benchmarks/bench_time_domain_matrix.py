"""Nonlinear (Cummins, time-domain) power matrix beside the linear spectral matrix.

A small matrix (default 3 H_s x 3 T_z x 3 seeds, 60 s averaging window + 20 s transient,
RK4 0.02 s x 2) of ``ship_gimbal_2dof`` at heading 135 deg on the analytic hydrodynamics:
the wall time of the time-domain cells (memory realisation and compilation counted
separately) against the linear matrix (the baseline: transfer function + spectral
integral) in the same run, and the nonlinear / linear ratios per cell with the 95 %
confidence interval.  The machine is shared: read ratios, not absolute times.

    python benchmarks/bench_time_domain_matrix.py [--seeds 3] [--duration-s 60]
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np


def main() -> None:
    from gimbalsym.harvest import default_hydrodynamics, power_matrix, power_transfer
    from gimbalsym.harvest.nonlinear_matrix import time_domain_matrix
    from gimbalsym.harvest.timedomain import TimeDomainSettings, harvest_memory

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--duration-s", type=float, default=60.0)
    ap.add_argument("--transient-s", type=float, default=20.0)
    ap.add_argument("--hs-m", type=float, nargs="+", default=[0.01, 0.03, 0.05])
    ap.add_argument("--tz-s", type=float, nargs="+", default=[0.8, 1.0, 1.2])
    ap.add_argument("--coulomb", action="store_true")
    a = ap.parse_args()
    model, heading = "ship_gimbal_2dof", 135.0
    hydro = default_hydrodynamics(omega_min=1.0, omega_max=25.0, n_omega=97)
    t0 = time.perf_counter()
    memory = harvest_memory(hydro)
    t_memory = time.perf_counter() - t0
    s = TimeDomainSettings(seeds=tuple(range(a.seeds)), duration_s=a.duration_s,
                           transient_s=a.transient_s, coulomb=a.coulomb)
    kw = {"period_s": a.tz_s, "heading_deg": heading, "settings": s, "memory": memory,
          "progress": False}
    t0 = time.perf_counter()
    time_domain_matrix(model, hydro, hs_m=[a.hs_m[0]], **(kw | {"period_s": [a.tz_s[0]]}))
    t_warm = time.perf_counter() - t0  # compile (or load) the RK4 step once
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ds, _ = time_domain_matrix(model, hydro, hs_m=a.hs_m, **kw)
    t_td = time.perf_counter() - t0
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        power_matrix(power_transfer(model, hydro, heading_deg=[heading]), hs_m=a.hs_m,
                     period_s=a.tz_s)
    t_lin = time.perf_counter() - t0
    n = len(a.hs_m) * len(a.tz_s)
    print(f"memory realisation {t_memory:.2f} s (order {memory.order}); one warm-up cell "
          f"{t_warm:.2f} s")
    print(f"time-domain matrix {n} cells x {a.seeds} seeds x "
          f"{a.transient_s + a.duration_s:g} s simulated: {t_td:.2f} s wall "
          f"({t_td / (n * a.seeds):.3f} s per run, "
          f"{n * a.seeds * (a.transient_s + a.duration_s) / t_td:.0f}x real time); "
          f"linear matrix (baseline, same run): {t_lin:.2f} s; ratio {t_td / t_lin:.1f}")
    td, ci = ds["power_time_domain"].values, ds["power_ci_half_width"].values
    lin, real = ds["power_linear"].values, ds["power_linear_realised"].values
    print("Hs [m]  Tz [s]   time domain [W] (95 % CI)    linear [W]  realised-linear [W]  "
          "TD/linear  TD/realised")
    for i, hs in enumerate(ds["hs"].values):
        for j, tz in enumerate(ds["period"].values):
            print(f"{hs:6.3f}  {tz:5.2f}   {td[i, j]:.5g} ± {ci[i, j]:.2g}"
                  f"{'':8s}{lin[i, j]:.5g}   {real[i, j]:.5g}          "
                  f"{td[i, j] / lin[i, j]:.4f}     {td[i, j] / real[i, j]:.4f}")
    print("max relative CI half-width", float(np.max(ci / td)))


if __name__ == "__main__":
    main()
