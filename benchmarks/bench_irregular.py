"""Benchmark: a 3-hour irregular-sea run of the ship + full gimbal with radiation memory.

Run from the repository root::

    python benchmarks/bench_irregular.py            # 3-hour coupled run + baseline ratio
    python benchmarks/bench_irregular.py --quick    # 10-minute run
    python benchmarks/bench_irregular.py --json bench.json

Measured, in one run:

1. The unit of work: ``ship_full_gimbal`` + Cummins memory (Capytaine, coarse panels,
   cached), a model-scale Bretschneider sea (H_s 0.04 m, T_z 1.2 s) at 150 deg with
   equal spacing (repeat period twice the run), fixed-step RK4 with the forces tabulated
   at the stage times (:func:`gimbalsym.simulation.sampled_rk4.simulate_tabulated`,
   compiled C, FFT inputs), at ``dt = 0.05 s`` x 5 sub-steps; wall time, real-time factor.
   Step-size study: the mean PTO power at 0.05 s x {2, 5, 10} sub-steps (a shorter run).
2. Baseline in the same run, on the bare hull (ship_3dof's linear equations): scipy's
   ``solve_ivp`` (RK45, rtol 1e-6) with the radiation convolution ``∫ K(t-τ) q̇(τ) dτ``
   evaluated directly over the stored velocity history at every right-hand-side call,
   against the state-space memory (``simulate_tabulated``) over the same sea and duration
   (``--baseline-s``, 200-component equal-energy sea so that the baseline's force sum is
   cheap); the ratio of wall times.
"""

from __future__ import annotations

import argparse
import json
import logging
import time
import warnings

import numpy as np


def _setup(cache: str):
    from gimbalsym.hydro.coefficients import from_capytaine
    from gimbalsym.hydro.memory import radiation_memory
    from gimbalsym.ship.catalogue import get_ship

    logging.disable(logging.WARNING)
    hydro = from_capytaine(get_ship("hms_queen_mary_model"), omega=np.arange(0.5, 12.001, 0.5),
                           heading_deg=[150.0, 180.0], panel_size=0.12, cache_dir=cache)
    return hydro, radiation_memory(hydro, viscous_damping=[0.0, float(hydro.damping[0, 1, 1]),
                                                           0.0])


def coupled_run(hydro, memory, duration: float, substeps: int = 5) -> dict:
    import gimbalsym
    from gimbalsym.excitation.irregular_waves import discretise_sea, irregular_wave_forces
    from gimbalsym.simulation.cummins import cummins_model
    from gimbalsym.simulation.sampled_rk4 import simulate_tabulated
    from gimbalsym.simulation.system import System
    from gimbalsym.waves import Bretschneider

    model = cummins_model(gimbalsym.load_model("ship_full_gimbal"), memory)
    system = System(model, channels=("F3", "F4", "F5"), energy=True)
    p = system.parameter_vector({"c_pto_theta_p": 0.05, "c_pto_phi_p": 0.05})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        t0 = time.perf_counter()
        exc = irregular_wave_forces(hydro, discretise_sea(Bretschneider(hs=0.04, tz=1.2),
                                                          seed=1, duration=duration),
                                    heading_deg=150.0)
        t_exc = time.perf_counter() - t0
    simulate_tabulated(system, exc, duration=10.0, dt=0.05, substeps=substeps,
                       parameters=p)  # compile (cached) outside the timing
    t0 = time.perf_counter()
    sim = simulate_tabulated(system, exc, duration=duration, dt=0.05, substeps=substeps,
                             parameters=p)[0]
    wall = time.perf_counter() - t0
    k = int(round(30.0 / 0.05))
    power = (sim.work["W_pto"][-1] - sim.work["W_pto"][k]) / (duration - 30.0)
    return {"duration_s": duration, "components": exc.n_components, "substeps": substeps,
            "forces_s": t_exc, "wall_s": wall, "real_time_factor": duration / wall,
            "mean_pto_power_w": float(power)}


def baseline_ratio(hydro, memory, duration: float) -> dict:
    from scipy.integrate import solve_ivp

    import gimbalsym
    from gimbalsym.excitation.irregular_waves import discretise_sea, irregular_wave_forces
    from gimbalsym.hydro.memory import _kernel_grid
    from gimbalsym.hydro.radiation import impulse_response
    from gimbalsym.simulation.cummins import cummins_model
    from gimbalsym.simulation.sampled_rk4 import simulate_tabulated
    from gimbalsym.simulation.system import System
    from gimbalsym.waves import Bretschneider

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sea = discretise_sea(Bretschneider(hs=0.04, tz=1.2), seed=2, duration=duration,
                             spacing="equal_energy", omega_range=(0.5, 12.0), n_components=200)
        exc = irregular_wave_forces(hydro, sea, heading_deg=150.0)
    # state-space memory
    system = System(cummins_model(gimbalsym.load_model("ship_3dof"), memory),
                    channels=exc.channels, energy=False)
    simulate_tabulated(system, exc, duration=10.0, dt=0.05, substeps=5)
    t0 = time.perf_counter()
    fast = simulate_tabulated(system, exc, duration=duration, dt=0.05, substeps=5)[0]
    t_fast = time.perf_counter() - t0
    # direct convolution: K sampled at dk, history of (t, qd) on a dk grid
    dk, t_k = 0.01, 8.0
    tk = np.arange(0.0, t_k, dk)
    K = np.zeros((tk.size, 3, 3))
    for p in memory.pairs:
        w, b = _kernel_grid(hydro.omega, hydro.damping[:, p.pair[0], p.pair[1]]
                            - memory.viscous_damping[p.pair])
        K[:, p.pair[0], p.pair[1]] = impulse_response(w, b, tk)
    M = hydro.inertia + memory.added_mass_inf
    Minv, C, Bv = np.linalg.inv(M), hydro.restoring, memory.viscous_damping
    hist_t, hist_v = [0.0], [np.zeros(3)]

    def rhs(t, y):
        q, v = y[:3], y[3:]
        if t >= hist_t[-1] + dk:
            hist_t.append(t)
            hist_v.append(v.copy())
        ht = np.asarray(hist_t[-tk.size:])
        hv = np.asarray(hist_v[-tk.size:])
        lag = t - ht
        idx = np.clip(np.rint(lag / dk).astype(int), 0, tk.size - 1)
        mu = np.einsum("nij,nj->i", K[idx], hv) * dk
        f = exc.values(t)[0]
        return np.concatenate([v, Minv @ (f - mu - Bv @ v - C @ q)])

    t0 = time.perf_counter()
    slow = solve_ivp(rhs, (0.0, duration), np.zeros(6), rtol=1e-6, atol=1e-9, max_step=0.05,
                     t_eval=fast.t)
    t_slow = time.perf_counter() - t0
    rms_fast = np.std(fast.x[:, 0])
    rms_slow = np.std(slow.y[0])
    return {"duration_s": duration, "memory_wall_s": t_fast, "convolution_wall_s": t_slow,
            "speedup": t_slow / t_fast, "heave_rms_ratio": float(rms_slow / rms_fast)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--baseline-s", type=float, default=60.0)
    ap.add_argument("--cache", default="/tmp/gimbalsym-bench-bem")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    hydro, memory = _setup(a.cache)
    T = 600.0 if a.quick else 3 * 3600.0
    out = {"memory_order": memory.order, "coupled": coupled_run(hydro, memory, T),
           "step_study": [coupled_run(hydro, memory, 600.0, substeps=s) for s in (2, 5, 10)],
           "baseline": baseline_ratio(hydro, memory, a.baseline_s)}
    print(json.dumps(out, indent=2))
    if a.json:
        with open(a.json, "w", encoding="utf-8") as fh:
            json.dump(out, fh, indent=2)


if __name__ == "__main__":
    main()
