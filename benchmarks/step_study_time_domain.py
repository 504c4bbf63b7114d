"""Step study of the time-domain harvest cells: RK4 0.02 s x 2 (the default) against finer steps.

One steep cell (the largest nonlinearity of the measured matrix: ``ship_gimbal_2dof``,
heading 135 deg, H_s = 5 cm, T_z = 0.8 s, analytic data 97 frequencies, 3 seeds, 60 s
window + 20 s transient, Coulomb dropped) at 0.02 s x 2, 0.02 s x 4 and 0.01 s x 4
substeps; prints each mean power, its relative change from the default and the
default's 95 % half-width (a step error far below the half-width does not matter), and
the wall time of each in the same run (shared machine: read the ratios).

    python benchmarks/step_study_time_domain.py
"""

from __future__ import annotations

import time
import warnings


def main() -> None:
    from gimbalsym.harvest import default_hydrodynamics
    from gimbalsym.harvest.nonlinear_matrix import time_domain_matrix
    from gimbalsym.harvest.timedomain import TimeDomainSettings, harvest_memory

    hydro = default_hydrodynamics(omega_min=1.0, omega_max=25.0, n_omega=97)
    memory = harvest_memory(hydro)
    rows = []
    for dt, sub in ((0.02, 2), (0.02, 4), (0.01, 4)):
        s = TimeDomainSettings(seeds=(0, 1, 2), duration_s=60.0, transient_s=20.0, dt_s=dt,
                               substeps=sub)
        kw = {"hs_m": [0.05], "period_s": [0.8], "heading_deg": 135.0, "settings": s,
              "memory": memory, "progress": False}
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            time_domain_matrix("ship_gimbal_2dof", hydro, **kw)  # compile once per step
            t0 = time.perf_counter()
            ds, _ = time_domain_matrix("ship_gimbal_2dof", hydro, **kw)
        rows.append((dt, sub, float(ds["power_time_domain"].values[0, 0]),
                     float(ds["power_ci_half_width"].values[0, 0]),
                     ds["power_per_seed"].values[0, 0], time.perf_counter() - t0))
    ref = rows[0]
    print("dt [s]  substeps  mean [W]      change vs 0.02x2   max per-seed change   wall [s]")
    for dt, sub, p, _, per, wall in rows:
        print(f"{dt:5.2f}  {sub:8d}  {p:.8g}  {p / ref[2] - 1:+.2e}           "
              f"{max(abs(per / ref[4] - 1)):.2e}            {wall:.2f} ({wall / ref[5]:.2f}x)")
    print(f"default's 95 % half-width: {ref[3]:.3g} W ({ref[3] / ref[2]:.2e} of the mean)")


if __name__ == "__main__":
    main()
