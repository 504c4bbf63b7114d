"""Benchmark: a 3-hour irregular sea on the six-DOF ship with the full gimbal under way.

Run from the repository root::

    python benchmarks/bench_time_domain_6dof.py             # 3-hour runs
    python benchmarks/bench_time_domain_6dof.py --quick     # 10-minute runs
    python benchmarks/bench_time_domain_6dof.py --json out.json

The unit of work (issue 19, Speed): ``ship_full_gimbal_6dof`` + the Cummins memory under
way (:func:`gimbalsym.simulation.memory_underway.underway_memory`, analytic strips + STF in
all six DOFs, Fn 0.2), a model-scale Bretschneider sea (H_s 0.04 m, T_z 1.2 s) at 135 deg
synthesised in wave frequency (200 equal-energy components, 1-8 rad/s) and met at each
component's encounter frequency (no repeat period under way, so no FFT shortcut), held on
course by the springs and dampers of the tests (the free ship under way is directionally
unstable: docs/under_way.md), Table 5.1 Coulomb friction, the run path of
``benchmarks/bench_irregular.py`` (:func:`gimbalsym.simulation.sampled_rk4.simulate_tabulated`,
``rk4-coulomb`` at dt 0.05 s x 2, forces tabulated at the stage times, compiled C, warm).
Beside it, in the same process and on the same sea and settings, the baseline: the
three-DOF ``ship_full_gimbal`` on the three-DOF memory under way.  Reported: wall and CPU
time, the real-time factor, the ratio 6-DOF / 3-DOF, and the single-core operation-count
limit (``benchmarks/_flops.py``) with ``wall / limit``.  The forces' synthesis is timed
apart (``forces_s``) and is part of the end-to-end figure; their tabulation at the stage
times is inside ``wall_s``.  BLAS runs on one thread (set before numpy loads).
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import os
import sys
import time
import warnings
from pathlib import Path

# one core: OpenBLAS's threads on a loaded machine make the forces' small matrix products
# 40x slower (measured), before numpy loads it
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _flops  # noqa: E402
from bench_irregular import _rhs_of_run  # noqa: E402

#: course-keeping springs and dampers (tests/simulation/test_time_domain_6dof_under_way.py)
HOLD = {"k11_r": 200.0, "k22_r": 200.0, "k66_r": 300.0, "b11_r": 50.0, "b22_r": 100.0,
        "b66_r": 100.0}
PTO = {"c_pto_theta_p": 0.05, "c_pto_phi_p": 0.05}
DT, SUBSTEPS, SCHEME = 0.05, 2, "rk4-coulomb"
#: wave frequencies of the sea [rad/s]: met at 135 deg, Fn 0.2 up to omega_e = 12.5 rad/s,
#: the band dt = 0.05 s resolves (10 steps per period); 2.2 omega_p, ~1 % of the variance
#: above it
WAVE_BAND = (1.0, 8.0)


def _setup(dofs):
    from gimbalsym.ship.catalogue import get_ship
    from gimbalsym.ship.hydrodynamics import from_analytic
    from gimbalsym.simulation.memory_underway import underway_memory

    ship = get_ship("hms_queen_mary_model")
    u = 0.2 * math.sqrt(9.81 * ship.length_wl)
    hydro = from_analytic(ship.replace(speed=u), omega=np.linspace(1.0, 16.0, 61),
                          heading_deg=[135.0], dofs=dofs)
    r = hydro.dofs.index("roll")
    viscous = np.zeros(len(hydro.dofs))
    viscous[r] = float(hydro.damping[0, r, r])  # the strips' roll damping is all viscous
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return hydro, underway_memory(hydro, viscous_damping=viscous)


def run(name: str, dofs, duration: float, rate: dict) -> dict:
    import gimbalsym
    from gimbalsym.excitation.irregular_waves import discretise_sea, irregular_wave_forces
    from gimbalsym.simulation.coulomb_rk4 import step_operations
    from gimbalsym.simulation.cummins import cummins_model
    from gimbalsym.simulation.sampled_rk4 import simulate_tabulated
    from gimbalsym.simulation.system import System
    from gimbalsym.waves import Bretschneider

    hydro, memory = _setup(dofs)
    model = cummins_model(gimbalsym.load_model(name), memory)
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sea = discretise_sea(Bretschneider(hs=0.04, tz=1.2), seed=1, duration=duration,
                             spacing="equal_energy", n_components=200, omega_range=WAVE_BAND)
        exc = irregular_wave_forces(hydro, sea, heading_deg=135.0)
    t_exc = time.perf_counter() - t0
    system = System(model, channels=exc.channels, energy=True)
    p = system.parameter_vector(PTO | {k: v for k, v in HOLD.items() if k in model.parameters})
    simulate_tabulated(system, exc, duration=10.0, dt=DT, substeps=SUBSTEPS, parameters=p,
                       scheme=SCHEME)  # compile (cached) outside the timing
    t0, c0 = time.perf_counter(), time.process_time()
    sim = simulate_tabulated(system, exc, duration=duration, dt=DT, substeps=SUBSTEPS,
                             parameters=p, scheme=SCHEME)[0]
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    refined = float(sim.settings.get("refined_fraction", 0.0))
    rhs = _rhs_of_run(system, p, SCHEME, DT / SUBSTEPS)
    ops = step_operations(rhs, SUBSTEPS, system.n_z, refined) * int(round(duration / DT))
    lim = _flops.limit(ops, rate)
    k = int(round(30.0 / DT))
    return {"model": name, "states": model.n_x, "memory_states": memory.order,
            "components": exc.n_components, "duration_s": duration, "forces_s": t_exc,
            "wall_s": wall, "cpu_s": cpu, "real_time_factor": duration / wall,
            "real_time_factor_end_to_end": duration / (wall + t_exc),
            "real_time_factor_cpu": duration / cpu, "rhs_operations": int(rhs.n_instructions()),
            "single_core_limit_s": lim, "wall_over_limit": wall / lim,
            "cpu_over_limit": cpu / lim,
            "finite": bool(np.all(np.isfinite(sim.x))),
            "mean_pto_power_w": float((sim.work["W_pto"][-1] - sim.work["W_pto"][k])
                                      / (duration - 30.0))}


def main() -> None:
    from gimbalsym.hydro.coefficients import ALL_DOFS, DOFS

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="10-minute runs")
    ap.add_argument("--json", default=None, help="write the figures here")
    args = ap.parse_args()
    logging.disable(logging.WARNING)
    duration = 600.0 if args.quick else 10800.0
    rate = _flops.reference_rate()
    six = run("ship_full_gimbal_6dof", ALL_DOFS, duration, rate)
    three = run("ship_full_gimbal", DOFS, duration, rate)
    out = {"six_dof": six, "three_dof": three, "six_over_three_wall": six["wall_s"] /
           three["wall_s"], "reference_operations_per_s": rate["operations_per_s"]}
    print("| model | states | wall [s] | CPU [s] | real time x (wall) | real time x (CPU) | "
          "end to end x (wall) | wall / limit | CPU / limit |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in (six, three):
        print(f"| {r['model']} | {r['states']} | {r['wall_s']:.2f} | {r['cpu_s']:.2f} | "
              f"{r['real_time_factor']:.0f} | {r['real_time_factor_cpu']:.0f} | "
              f"{r['real_time_factor_end_to_end']:.0f} | {r['wall_over_limit']:.2f} | "
              f"{r['cpu_over_limit']:.2f} |")
    out["six_over_three_cpu"] = six["cpu_s"] / three["cpu_s"]
    print(f"\n6-DOF / 3-DOF: wall {out['six_over_three_wall']:.2f}, CPU "
          f"{out['six_over_three_cpu']:.2f} "
          f"({six['components']} components, {duration:g} s, forces "
          f"{six['forces_s']:.2f} s / {three['forces_s']:.2f} s)")
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
