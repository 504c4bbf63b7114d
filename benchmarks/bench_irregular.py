"""Benchmark: a 3-hour irregular-sea run of the ship + full gimbal with radiation memory.

Run from the repository root::

    python benchmarks/bench_irregular.py            # 3-hour coupled run + baseline ratio
    python benchmarks/bench_irregular.py --quick    # 10-minute run
    python benchmarks/bench_irregular.py --json bench.json

Measured, in one run (absolute times are pessimistic on a shared machine; the ratios
are measured side by side, and the process CPU time of the single-threaded runs is
reported beside the wall time - it is what a free core would take):

1. The unit of work: ``ship_full_gimbal`` + Cummins memory (Capytaine, coarse panels,
   cached), a model-scale Bretschneider sea (H_s 0.04 m, T_z 1.2 s) at 150 deg with
   equal spacing (repeat period twice the run), Table 5.1 Coulomb friction, fixed-step
   RK4 with the forces tabulated at the stage times
   (:func:`gimbalsym.simulation.sampled_rk4.simulate_tabulated`, compiled C chunks of
   500 steps, FFT inputs), scheme ``rk4-coulomb`` (``simulation/coulomb_rk4.py``: stick-
   stable stages, refined friction crossings) at ``dt = 0.05 s`` x ``--substeps``
   (default 2), and beside it classical RK4 at dt 0.05 s x 5 (the previous converged
   setting); wall time, real-time factor, and the single-core operation-count limit
   (``benchmarks/_flops.py``: CasADi instruction count of the step x steps / a measured
   single-core rate of compiled straight-line code) with the ratio ``wall / limit``.
2. Step-size study (600 s, substeps 1 ... 16 against classical RK4 at 64): the mean PTO
   power, the state and the energy-audit closure, with the Table 5.1 smoothed Coulomb
   friction (width 1e-3 rad/s) by classical RK4 and by ``rk4-coulomb`` and, as the
   diagnosis of classical RK4's order, without friction and with a 10x wider smoothing.
   Without friction RK4 converges at 4th order; the tanh transition (crossed in much
   less than a step at every velocity reversal) and the stiff stick band make classical
   RK4 with friction converge at about first order until the step resolves them (~3 ms).
3. Realisations batched: 4 seeds of the sea, one mapped call per chunk of the scalar
   compiled step (``batch=True, vectorised=False``, 1 and 2 threads) and the SIMD kernel
   (``batch=True``, default ``vectorised=True``: one group of 4 runs, libmvec
   transcendentals), against one run per call (``batch=False``); the real-time factor
   is run-seconds simulated per wall second.
4. Baseline in the same run, on the bare hull (ship_3dof's linear equations): scipy's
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
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _flops  # noqa: E402


def _setup(cache: str):
    from gimbalsym.hydro.memory import radiation_memory
    from gimbalsym.ship.catalogue import get_ship
    from gimbalsym.ship.hydrodynamics import from_capytaine

    logging.disable(logging.WARNING)
    hydro = from_capytaine(get_ship("hms_queen_mary_model"), omega=np.arange(0.5, 12.001, 0.5),
                           heading_deg=[150.0, 180.0], panel_size=0.12, cache_dir=cache)
    return hydro, radiation_memory(hydro, viscous_damping=[0.0, float(hydro.damping[0, 1, 1]),
                                                           0.0])


def _coupled(memory):
    import gimbalsym
    from gimbalsym.simulation.cummins import cummins_model
    from gimbalsym.simulation.system import System

    model = cummins_model(gimbalsym.load_model("ship_full_gimbal"), memory)
    return System(model, channels=("F3", "F4", "F5"), energy=True)


def _sea_forces(hydro, duration: float, seed: int = 1):
    from gimbalsym.excitation.irregular_waves import discretise_sea, irregular_wave_forces
    from gimbalsym.waves import Bretschneider

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return irregular_wave_forces(hydro, discretise_sea(Bretschneider(hs=0.04, tz=1.2),
                                                          seed=seed, duration=duration),
                                     heading_deg=150.0)


def _mean_power(sim, duration: float) -> float:
    k = int(round(30.0 / 0.05))
    return float((sim.work["W_pto"][-1] - sim.work["W_pto"][k]) / (duration - 30.0))


def _scheme_supported() -> bool:
    """Whether this tree has ``simulate_tabulated(scheme=...)`` (a baseline tree may not)."""
    import inspect

    from gimbalsym.simulation.sampled_rk4 import simulate_tabulated

    return "scheme" in inspect.signature(simulate_tabulated).parameters


def _rhs_of_run(system, p, scheme: str, h: float):
    """The right-hand side the run's compiled chunk evaluates (zero parameters folded
    where the tree folds them), for the operation count."""
    import inspect

    from gimbalsym.simulation import sampled_rk4
    from gimbalsym.simulation.rk4_step import folded_rhs

    zeros = tuple((int(i), 0.0) for i in np.flatnonzero(p == 0.0))
    if "zeros" not in inspect.signature(sampled_rk4._chunk_function).parameters:
        zeros = ()
    if scheme == "rk4-coulomb":
        from gimbalsym.simulation.coulomb_rk4 import coulomb_joints, stick_stable_rhs

        return stick_stable_rhs(system, coulomb_joints(system), h, zeros)
    return folded_rhs(system, zeros)


def coupled_run(hydro, memory, duration: float, substeps: int | None = None, rate=None,
                scheme: str | None = None) -> dict:
    """The unit of work; default: this tree's converged setting (``rk4-coulomb`` at
    dt 0.05 s x 2 where the tree has it, else classical RK4 x 5)."""
    from gimbalsym.simulation.rk4_step import step_operations
    from gimbalsym.simulation.sampled_rk4 import simulate_tabulated

    if scheme is None:
        scheme = "rk4-coulomb" if _scheme_supported() else "rk4"
    if substeps is None:
        substeps = 2 if scheme == "rk4-coulomb" else 5
    kw = {"scheme": scheme} if _scheme_supported() else {}
    system = _coupled(memory)
    p = system.parameter_vector({"c_pto_theta_p": 0.05, "c_pto_phi_p": 0.05})
    t0 = time.perf_counter()
    exc = _sea_forces(hydro, duration)
    t_exc = time.perf_counter() - t0
    simulate_tabulated(system, exc, duration=10.0, dt=0.05, substeps=substeps,
                       parameters=p, **kw)  # compile (cached) outside the timing
    t0, c0 = time.perf_counter(), time.process_time()
    sim = simulate_tabulated(system, exc, duration=duration, dt=0.05, substeps=substeps,
                             parameters=p, **kw)[0]
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    refined = float(sim.settings.get("refined_fraction", 0.0))
    rhs = _rhs_of_run(system, p, scheme, 0.05 / substeps)
    out = {"duration_s": duration, "components": exc.n_components, "substeps": substeps,
           "scheme": scheme, "refined_fraction": refined,
           "rhs_operations": int(rhs.n_instructions()),
           "forces_s": t_exc, "wall_s": wall, "real_time_factor": duration / wall,
           "cpu_s": cpu, "real_time_factor_cpu": duration / cpu,
           "mean_pto_power_w": _mean_power(sim, duration)}
    if rate is not None:
        n_steps = int(round(duration / 0.05))
        if scheme == "rk4-coulomb":
            from gimbalsym.simulation.coulomb_rk4 import step_operations as coulomb_ops

            ops = coulomb_ops(rhs, substeps, system.n_z, refined) * n_steps
        else:
            ops = step_operations(rhs, substeps, system.n_z) * n_steps
        lim = _flops.limit(ops, rate)
        out |= {"operations": float(ops), "single_core_limit_s": lim,
                "limit_real_time_factor": duration / lim, "wall_over_limit": wall / lim,
                "cpu_over_limit": cpu / lim}
    return out


def step_study(hydro, memory, duration: float = 600.0) -> dict:
    """Mean PTO power, state and energy-audit closure against classical RK4 at 64
    substeps (0.78 ms): classical RK4 with and without friction and with a 10x wider
    smoothing, and ``rk4-coulomb`` with the Table 5.1 friction."""
    from gimbalsym.errors import InputError, IntegrationError
    from gimbalsym.simulation.audit import audit
    from gimbalsym.simulation.sampled_rk4 import simulate_tabulated

    system = _coupled(memory)
    exc = _sea_forces(hydro, duration)
    friction = {}
    cases = {"friction_1e-3": ("rk4", friction),
             "rk4_coulomb_friction_1e-3": ("rk4-coulomb", friction),
             "no_friction": ("rk4", {"tau_c_theta_p": 0.0, "tau_c_phi_p": 0.0}),
             "friction_width_1e-2": ("rk4", {"friction_width": 1e-2})}
    refs: dict = {}
    out = {}
    for name, (scheme, extra) in cases.items():
        p = system.parameter_vector({"c_pto_theta_p": 0.05, "c_pto_phi_p": 0.05, **extra})
        key = tuple(p)
        if key not in refs:
            refs[key] = simulate_tabulated(system, exc, duration=duration, dt=0.05,
                                           substeps=64, parameters=p)[0]
        ref = refs[key]
        p_ref = _mean_power(ref, duration)
        rows = []
        for n in (1, 2, 4, 8, 16):
            try:
                sim = simulate_tabulated(system, exc, duration=duration, dt=0.05,
                                         substeps=n, parameters=p, scheme=scheme)[0]
            except (InputError, IntegrationError) as err:  # beyond RK4's stability limit
                rows.append({"substeps": n, "internal_step_s": 0.05 / n,
                             "refused": str(err)[:160]})
                continue
            rows.append({"substeps": n, "internal_step_s": 0.05 / n,
                         "power_rel_error": abs(_mean_power(sim, duration) - p_ref)
                         / abs(p_ref),
                         "state_rel_error": float(np.max(np.abs(sim.x - ref.x))
                                                  / np.max(np.abs(ref.x))),
                         "audit_closure": float(audit(sim).relative_closure),
                         "refined_fraction": float(sim.settings.get("refined_fraction",
                                                                    0.0))})
        errs = [r["power_rel_error"] for r in rows if "power_rel_error" in r]
        out[name] = {"scheme": scheme, "mean_pto_power_w": p_ref,
                     "reference_audit_closure": float(audit(ref).relative_closure),
                     "rows": rows,
                     "observed_order": [float(np.log2(a / b)) if b > 0 else None
                                        for a, b in zip(errs[:-1], errs[1:], strict=True)]}
    return out


def unit_accuracy(hydro, memory, duration: float) -> dict:
    """The unit of work's mean PTO power by ``rk4-coulomb`` x 2 and classical RK4 x 5
    against classical RK4 x 64 (0.78 ms) over the whole run."""
    from gimbalsym.simulation.audit import audit
    from gimbalsym.simulation.sampled_rk4 import simulate_tabulated

    system = _coupled(memory)
    p = system.parameter_vector({"c_pto_theta_p": 0.05, "c_pto_phi_p": 0.05})
    exc = _sea_forces(hydro, duration)
    out = {}
    for label, (scheme, n) in {"reference_rk4_x64": ("rk4", 64), "rk4_coulomb_x2":
                               ("rk4-coulomb", 2), "rk4_x5": ("rk4", 5)}.items():
        sim = simulate_tabulated(system, exc, duration=duration, dt=0.05, substeps=n,
                                 parameters=p, scheme=scheme)[0]
        out[label] = {"mean_pto_power_w": _mean_power(sim, duration),
                      "audit_closure": float(audit(sim).relative_closure)}
    ref = out["reference_rk4_x64"]["mean_pto_power_w"]
    for label in ("rk4_coulomb_x2", "rk4_x5"):
        out[label]["power_rel_error"] = abs(out[label]["mean_pto_power_w"] / ref - 1)
    return out


def batched_realisations(hydro, memory, duration: float = 600.0, n: int = 4) -> dict:
    from gimbalsym.simulation.sampled_rk4 import simulate_tabulated

    system = _coupled(memory)
    p = system.parameter_vector({"c_pto_theta_p": 0.05, "c_pto_phi_p": 0.05})
    excs = [_sea_forces(hydro, duration, seed=s) for s in range(1, n + 1)]
    for warm in (excs[:1], excs):  # builds (or loads) the scalar chunk and the SIMD kernel
        simulate_tabulated(system, warm, duration=10.0, dt=0.05, substeps=5, parameters=p)
    out, powers = {}, {}
    for label, kw in (("one_run_per_call", {"batch": False}),
                      ("batched_scalar_1_thread", {"batch": True, "n_threads": 1,
                                                   "vectorised": False}),
                      ("batched_scalar_2_threads", {"batch": True, "n_threads": 2,
                                                    "vectorised": False}),
                      ("batched_1_thread", {"batch": True, "n_threads": 1}),
                      ("batched_2_threads", {"batch": True, "n_threads": 2})):
        t0, c0 = time.perf_counter(), time.process_time()
        sims = simulate_tabulated(system, excs, duration=duration, dt=0.05, substeps=5,
                                  parameters=p, **kw)
        out[label + "_s"] = time.perf_counter() - t0
        out[label + "_cpu_s"] = time.process_time() - c0
        powers[label] = [_mean_power(s, duration) for s in sims]
    ref = np.array(powers["one_run_per_call"])
    out["identical_results_scalar"] = all(powers[k] == powers["one_run_per_call"]
                                          for k in powers if "scalar" in k)
    out["simd_max_relative_power_difference"] = max(
        float(np.max(np.abs(np.array(powers[k]) - ref) / np.abs(ref)))
        for k in ("batched_1_thread", "batched_2_threads"))
    for k in ("batched_scalar_1_thread", "batched_scalar_2_threads", "batched_1_thread",
              "batched_2_threads"):
        out[f"speedup_{k}"] = out["one_run_per_call_s"] / out[k + "_s"]
    out["simd_over_scalar_batch_2_threads"] = (out["batched_scalar_2_threads_s"]
                                              / out["batched_2_threads_s"])
    out["real_time_factor_simd_2_threads"] = n * duration / out["batched_2_threads_s"]
    out["realisations"] = n
    return out


def baseline_ratio(hydro, memory, duration: float) -> dict:
    from scipy.integrate import solve_ivp

    import gimbalsym
    from gimbalsym.excitation.irregular_waves import discretise_sea, irregular_wave_forces
    from gimbalsym.hydro.memory_fit import data_kernel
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
        K[:, p.pair[0], p.pair[1]] = data_kernel(
            hydro.omega, hydro.damping[:, p.pair[0], p.pair[1]] - memory.viscous_damping[p.pair],
            tk)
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
    ap.add_argument("--substeps", type=int, default=None,
                    help="default: 2 with rk4-coulomb, 5 with rk4")
    ap.add_argument("--scheme", choices=("rk4", "rk4-coulomb"), default=None,
                    help="default rk4-coulomb (the friction joints stepped accurately)")
    ap.add_argument("--baseline-s", type=float, default=60.0)
    ap.add_argument("--cache", default="/tmp/gimbalsym-bench-bem")
    ap.add_argument("--json", default=None)
    ap.add_argument("--batching-only", action="store_true",
                    help="only item 3 (realisations batched)")
    ap.add_argument("--accuracy-only", action="store_true",
                    help="only the unit of work's accuracy against classical RK4 x 64")
    a = ap.parse_args()
    hydro, memory = _setup(a.cache)
    if a.batching_only:
        out = {"batched_realisations": batched_realisations(hydro, memory)}
        print(json.dumps(out, indent=2))
        if a.json:
            with open(a.json, "w", encoding="utf-8") as fh:
                json.dump(out, fh, indent=2)
        return
    T = 600.0 if a.quick else 3 * 3600.0
    if a.accuracy_only:
        print(json.dumps({"unit_accuracy": unit_accuracy(hydro, memory, T)}, indent=2))
        return
    rate = _flops.reference_rate()
    out = {"memory_order": memory.order, "single_core_rate": rate,
           "coupled": coupled_run(hydro, memory, T, a.substeps, rate=rate, scheme=a.scheme),
           "coupled_classical_x5": coupled_run(hydro, memory, T, 5, rate=rate, scheme="rk4"),
           "unit_accuracy": unit_accuracy(hydro, memory, T),
           "step_study": step_study(hydro, memory),
           "batched_realisations": batched_realisations(hydro, memory),
           "baseline": baseline_ratio(hydro, memory, a.baseline_s)}
    print(json.dumps(out, indent=2))
    if a.json:
        with open(a.json, "w", encoding="utf-8") as fh:
            json.dump(out, fh, indent=2)


if __name__ == "__main__":
    main()
