"""Benchmark: the Chapter 6 grid (8 frequencies x 3 headings x 4 configurations x 2 coupled
models = 192 runs of 60 s, converged RK4: 0.01 s output, 4 substeps) after the
hydrodynamics are cached, against scipy ``solve_ivp`` on a lambdify'd right-hand side.

(a) gimbalsym: one batched RK4 call per (model, configuration) over all 24 (frequency,
    heading) runs (``ship_runs.run_block``; the configuration's parameters folded, the
    frequency's hydrodynamic coefficients inputs), measures, energy audit and trust
    checks included: the SIMD kernel (default, :mod:`gimbalsym.numeric.simd`, 6 groups
    of 4 runs on ``--threads`` threads) and, in the same run, the scalar compiled
    ``Function.map`` path (``vectorised=False``).  A first pass over the whole grid
    builds (or loads from the disk cache) the C and is reported separately as the
    warm-up; the second pass is timed.
(b) baseline: ``sympy.lambdify`` of the same generated mass matrix and forcing (built on
    sympy symbols, ``cse=True``), ``M^-1 f`` by ``numpy.linalg.solve`` in the right-hand
    side, ``scipy.integrate.solve_ivp`` (RK45, rtol 1e-6, atol 1e-9), on a representative
    subset (``--baseline-runs`` runs of each coupled model, pendulum free with PTO - the
    locked/bare runs are cheaper) scaled linearly to the 192 runs.
(c) the single-core operation-count limit of (a)'s integration (``benchmarks/_flops.py``:
    CasADi instruction count of every block's RK4 step x steps x runs / a single-core
    rate of compiled straight-line code measured in the same run) and ``wall / limit``.

Absolute times are pessimistic on a shared machine (the ratios are measured side by side).
Run: ``python benchmarks/bench_ship_campaign.py [--baseline-runs 2] [--json out.json]``.
Not a timed test.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
import types
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))
os.environ.setdefault("GIMBALSYM_CACHE_DIR", str(Path.home() / ".cache" / "gimbalsym"))

import _flops  # noqa: E402

from gimbalsym.simulation.ship_configs import run_spec  # noqa: E402
from gimbalsym.simulation.ship_runs import run_block, spec_system  # noqa: E402
from gimbalsym.simulation.ship_settings import (  # noqa: E402
    ShipCampaignSettings,
    hydrodynamics,
)

MODELS = ("ship_gimbal_2dof", "ship_full_gimbal")
CONFIGS = ("bare", "locked", "free", "pto")
N_RUNS = 8 * 3 * len(CONFIGS) * len(MODELS)


def _grid(s: ShipCampaignSettings, hydro) -> dict:
    return {(m, c): run_block(run_spec(m, c), hydro, s, s.frequencies_hz, histories=False)
            for m in MODELS for c in CONFIGS}


def grid_operations(s: ShipCampaignSettings, hydro) -> float:
    """RK4 operations of the grid: every block's step (its folded right-hand side) x
    output steps x runs."""
    from gimbalsym.simulation.rk4_step import folded_rhs, shared_entries, step_operations
    from gimbalsym.simulation.ship_runs import _excitations

    pairs = [(f, h) for f in s.frequencies_hz for h in s.headings_deg]
    n_steps = int(round(s.duration / s.dt))
    total = 0.0
    for m in MODELS:
        for c in CONFIGS:
            spec = run_spec(m, c)
            system = spec_system(spec)
            excs, params = _excitations(spec, hydro, s, pairs)
            P = np.array([system.parameter_vector(p) for p in params]).T
            ops = step_operations(folded_rhs(system, shared_entries(P)), s.substeps,
                                  system.n_z)
            total += float(ops) * n_steps * len(pairs)
    return total


def bench_gimbalsym(s: ShipCampaignSettings, hydro) -> dict:
    """Warm-up pass over the whole grid (C builds, cached on disk), then the grid timed."""
    t0 = time.perf_counter()
    _grid(s, hydro)
    warm = time.perf_counter() - t0
    t0, c0 = time.perf_counter(), time.process_time()
    out = _grid(s, hydro)
    elapsed, cpu = time.perf_counter() - t0, time.process_time() - c0
    closure = max(float(out[("ship_full_gimbal", c)]["energy_closure"].max()) for c in CONFIGS)
    return {"seconds": elapsed, "cpu_seconds": cpu, "warmup_seconds": warm, "runs": N_RUNS,
            "full_model_max_energy_closure": closure, "results": out}


def _sym_build(model_name: str):
    import sympy as sp

    from gimbalsym.numeric.loader import load_model

    m = load_model(model_name)
    build = m._build
    g = dict(build.__globals__)
    g.update({"sin": sp.sin, "cos": sp.cos, "tanh": sp.tanh, "sqrt": sp.sqrt,
              "smooth_sign": lambda v, w: sp.tanh(v / w)})
    fn = types.FunctionType(build.__code__, g, build.__name__)
    n = m.n_q
    q, qd = sp.symbols(f"q0:{n}"), sp.symbols(f"qd0:{n}")
    u, p = sp.symbols(f"u0:{m.n_u}"), sp.symbols(f"p0:{m.n_p}")
    parts = fn(list(q), list(qd), [0] * n, list(u), list(p))
    M = sp.Matrix(parts["mass_matrix"])
    f = sp.Matrix(parts["forcing"])
    return m, sp.lambdify([q, qd, u, p], [M, f], modules="numpy", cse=True)


def bench_scipy(s: ShipCampaignSettings, hydro, n_runs: int) -> dict:
    from scipy.integrate import solve_ivp

    from gimbalsym.excitation.waves import RegularWaveForces

    per_model = {}
    t_eval = np.arange(int(round(s.duration / s.dt)) + 1) * s.dt
    for name in MODELS:
        t0 = time.perf_counter()
        m, fn = _sym_build(name)
        t_build = time.perf_counter() - t0
        spec = run_spec(name, "pto")
        system = spec_system(spec, energy=False)
        pairs = [(f, h) for f in s.frequencies_hz for h in s.headings_deg][::7][:n_runs]
        t0 = time.perf_counter()
        for f_hz, h in pairs:
            e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=f_hz, heading_deg=h,
                                  wave_amplitude=s.wave_amplitude)
            p = system.parameter_vector({**e.parameters, **spec.parameters})
            n = m.n_q

            def rhs(t, x, e=e, p=p, n=n, fn=fn):
                M, f = fn(x[:n], x[n:], e.values(t)[0], p)
                return np.concatenate([x[n:], np.linalg.solve(np.asarray(M, float),
                                                              np.asarray(f, float).ravel())])

            sol = solve_ivp(rhs, (0.0, s.duration), np.zeros(2 * n), method="RK45",
                            rtol=1e-6, atol=1e-9, t_eval=t_eval)
            if not sol.success:
                raise RuntimeError(sol.message)
        per_model[name] = {"seconds_per_run": (time.perf_counter() - t0) / len(pairs),
                           "runs_measured": len(pairs), "lambdify_seconds": t_build}
    per_run = np.mean([v["seconds_per_run"] for v in per_model.values()])
    return {"seconds": float(per_run * N_RUNS), "per_model": per_model}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline-runs", type=int, default=2)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    s = ShipCampaignSettings(n_threads=args.threads)
    t0 = time.perf_counter()
    hydro = hydrodynamics(s)
    t_hydro = time.perf_counter() - t0
    a = bench_gimbalsym(s, hydro)
    a_scalar = bench_gimbalsym(replace(s, vectorised=False), hydro)
    same = max(float(np.nanmax(np.abs(a["results"][k][v] - a_scalar["results"][k][v])))
               for k in a["results"] for v in a["results"][k].data_vars)
    b = bench_scipy(s, hydro, args.baseline_runs)
    rate = _flops.reference_rate()
    ops = grid_operations(s, hydro)
    limit = _flops.limit(ops, rate)
    report = {"grid_runs": N_RUNS, "hydro_source": hydro.source, "hydro_seconds": t_hydro,
              "gimbalsym_seconds": a["seconds"], "gimbalsym_cpu_seconds": a["cpu_seconds"],
              "gimbalsym_warmup_seconds": a["warmup_seconds"],
              "scalar_path_seconds": a_scalar["seconds"],
              "scalar_path_cpu_seconds": a_scalar["cpu_seconds"],
              "simd_speedup_over_scalar_path": a_scalar["seconds"] / a["seconds"],
              "max_abs_measure_difference_simd_vs_scalar": same,
              "full_model_max_energy_closure": a["full_model_max_energy_closure"],
              "scipy_seconds_scaled": b["seconds"], "scipy": b["per_model"],
              "speedup": b["seconds"] / a["seconds"], "goal_seconds": 2.0,
              "rk4_operations": ops, "single_core_rate": rate,
              "single_core_limit_seconds": limit,
              "wall_over_single_core_limit": a["seconds"] / limit,
              "cpu_over_single_core_limit": a["cpu_seconds"] / limit,
              "threads": args.threads,
              "cpu_count": os.cpu_count()}
    print(json.dumps(report, indent=2))
    if args.json:
        args.json.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
