"""Benchmark: RK4 output steps of ``ship_full_gimbal`` (energy system, the Chapter 6 ``pto``
block as the grid runs it: configuration parameters folded, 24 (frequency, heading) runs)
- CasADi's compiled ``Function.map`` of the scalar chunk (today's scalar path) against
the SIMD batch kernel (:mod:`gimbalsym.numeric.simd`) with scalar libm sin/cos/tanh per
lane and with libmvec's AVX2 variants (``vector_math``, the default of
``simulate_batch``), same inputs, one thread each.

Reports the time per run-step of each (best of ``--repeats``, measured in the same run,
alternating), the ratios to the scalar map, and the max relative difference of the
states over the 500 steps and over a 60 s run (6000 steps; per run, relative to the
run's largest state): the libm kernel does the same IEEE operations in the same order
(expected 0), the libmvec one differs by its 4-ulp transcendentals.
Absolute times are pessimistic on a shared machine; the ratio is the result.
Run: ``python benchmarks/bench_simd.py [--repeats 7] [--json out.json]``.
Not a timed test.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))
os.environ.setdefault("GIMBALSYM_CACHE_DIR", str(Path.home() / ".cache" / "gimbalsym"))

from _timing import best_time  # noqa: E402

from gimbalsym.numeric.simd import LANES, build_kernel  # noqa: E402
from gimbalsym.simulation.integrators import (  # noqa: E402
    _mapped,
    _rk4_run_function,
    _thetas,
    excitation_grid,
)
from gimbalsym.simulation.rk4_step import CHUNK_STEPS, folded_rhs, shared_entries  # noqa: E402
from gimbalsym.simulation.ship_configs import run_spec  # noqa: E402
from gimbalsym.simulation.ship_runs import _excitations, spec_system  # noqa: E402
from gimbalsym.simulation.ship_settings import ShipCampaignSettings, hydrodynamics  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    s = ShipCampaignSettings()
    hydro = hydrodynamics(s)
    spec = run_spec("ship_full_gimbal", "pto")
    system = spec_system(spec)
    pairs = [(f, h) for f in s.frequencies_hz for h in s.headings_deg]
    excs, params = _excitations(spec, hydro, s, pairs)
    P = np.array([system.parameter_vector(p) for p in params]).T
    folded = shared_entries(P)
    h = s.dt / s.substeps
    rhs = folded_rhs(system, folded)
    kernel = build_kernel(rhs, excitation_grid(excs[0], h, s.substeps), h, s.substeps,
                          "bench_full_gimbal")
    fast = build_kernel(rhs, excitation_grid(excs[0], h, s.substeps), h, s.substeps,
                        "bench_full_gimbal", vector_math=True)
    if kernel is None or fast is None:
        raise SystemExit("no SIMD kernel (no compiler, AVX2 or libmvec?)")
    n = len(pairs)
    thetas = _thetas(excs)
    z0 = np.tile(system.initial_state(None)[:, None], (1, n))
    tg = np.arange(CHUNK_STEPS) * s.dt
    scalar = _mapped(_rk4_run_function(system, excs[0], s.dt, s.substeps, True, folded), n, 1)

    def run_scalar() -> np.ndarray:
        flat = np.asarray(scalar(z0, np.tile(tg, n), thetas, P)).ravel(order="F")
        return flat.reshape(n, CHUNK_STEPS, system.n_z)

    def run_simd() -> np.ndarray:
        return kernel.run(z0, tg, thetas, P, n_threads=1)

    def run_fast() -> np.ndarray:
        return fast.run(z0, tg, thetas, P, n_threads=1)

    a, b, c = run_scalar(), run_simd(), run_fast()
    rel = float(np.max(np.abs(a - b)) / np.max(np.abs(a)))
    rel_fast = float(np.max(np.abs(a - c)) / np.max(np.abs(a)))
    t60 = np.arange(int(round(s.duration / s.dt))) * s.dt
    b60, c60 = kernel.run(z0, t60, thetas, P, 2), fast.run(z0, t60, thetas, P, 2)
    rel60 = max(float(np.max(np.abs(b60[r] - c60[r])) / np.max(np.abs(b60[r])))
                for r in range(n))
    t_scalar, t_simd, t_fast = np.inf, np.inf, np.inf
    for _ in range(args.repeats):  # alternate, so load changes hit all
        t_scalar = min(t_scalar, best_time(run_scalar, 1))
        t_simd = min(t_simd, best_time(run_simd, 1))
        t_fast = min(t_fast, best_time(run_fast, 1))
    per = n * CHUNK_STEPS
    report = {"model": "ship_full_gimbal (energy, pto block, folded)", "runs": n,
              "steps": CHUNK_STEPS, "lanes": LANES, "substeps": s.substeps,
              "rhs_instructions": int(rhs.n_instructions()),
              "scalar_map_us_per_run_step": t_scalar / per * 1e6,
              "simd_us_per_run_step": t_simd / per * 1e6,
              "simd_libmvec_us_per_run_step": t_fast / per * 1e6,
              "ratio": t_scalar / t_simd, "ratio_libmvec": t_scalar / t_fast,
              "max_relative_difference": rel, "bit_identical": bool(np.array_equal(a, b)),
              "libmvec_max_relative_difference_500_steps": rel_fast,
              "libmvec_max_relative_difference_60_s_vs_libm_kernel": rel60, "threads": 1,
              "cpu_count": os.cpu_count()}
    print(json.dumps(report, indent=2))
    if args.json:
        args.json.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
