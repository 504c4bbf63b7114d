"""Benchmark: a 60 s, five-parameter fit of ``full_gimbal`` (issue 22's speed target).

Run from the repository root::

    python benchmarks/bench_identify.py [--duration 60] [--json bench.json] [--no-cli]

The record: ``full_gimbal`` under harmonic pivot motion (0.02 m, 0.9 Hz, heading 30 deg,
the nine pivot channels given as measured inputs), simulated by CVODES (rtol 1e-10) with
viscous damping added to both joints, Table 5.1's Coulomb friction and a smooth-sign
width of 0.05 rad/s (the fit's RK4 step of 5 ms must resolve the sign: at the catalogue's
0.001 rad/s the objective is kinked at every velocity reversal and IPOPT cycles; see
docs/identification.md), sampled at 100 Hz; ``theta_p`` and ``phi_p`` with seeded
Gaussian noise 0.002 rad.  Fitted: the viscous and Coulomb coefficients of both joints
and the pendulum's CG offset ``z_pend``, started 20 % (``z_pend`` 10 %) off; the initial
state is estimated.

Measured in one run, one process, wall clock, warm imports and model load:

1. ``gimbalsym.identify.fit`` (multiple shooting, forward sensitivities, IPOPT with the
   Gauss-Newton Hessian) end to end, noise levels given;
2. the command a user types, ``python -m gimbalsym identify --model full_gimbal --data
   bench.csv --inputs ... --fit ... --set ... --out DIR --json`` in a fresh process (CSV
   read, noise estimated: two solves, files and plots written), one warm-up run first;
3. baseline: ``scipy.optimize.least_squares`` (trust-region reflective, 2-point finite
   differences, ``x_scale="jac"``) on the single-shooting residual of the same RK4 (the
   same CasADi step as ``mapaccum``, evaluated numerically), the same start and bounds.

Reported: the wall and CPU times (this process's), the ratios baseline / fit, iterations
and function evaluations, the estimates against the truth (in the fit's standard
errors).  On a shared machine quote the ratios; absolute times are pessimistic.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import gimbalsym  # noqa: E402
from gimbalsym.identify import MeasuredRecord, fit, write_csv  # noqa: E402
from gimbalsym.identify.shooting import build_steps, input_stencil  # noqa: E402
from gimbalsym.simulation import HarmonicExcitation, simulate  # noqa: E402

TRUTH = {"c_visc_theta_p": 0.01, "c_visc_phi_p": 0.015, "tau_c_theta_p": 0.01743,
         "tau_c_phi_p": 0.02561, "z_pend": -0.27801}
FIXED = {"friction_width": 0.05}
NOISE = 0.002


def record(model, duration: float) -> MeasuredRecord:
    exc = HarmonicExcitation(amplitude=0.02, frequency_hz=0.9, heading_deg=30.0)
    sim = simulate(model, exc, duration=duration, parameters={**TRUTH, **FIXED},
                   method="cvodes", dt=0.01, rtol=1e-10, atol=1e-12)
    rng = np.random.default_rng(2026)
    u = exc.values(sim.t)
    chans = {s.name: (u[:, k], s.unit) for k, s in enumerate(model.metadata.inputs)}
    for k, name in enumerate(model.coordinates):
        chans[name] = (sim.x[:, k] + rng.normal(0.0, NOISE, sim.t.size), "rad")
    return MeasuredRecord.from_arrays(sim.t, chans, inputs=model.inputs, source="bench")


def scipy_baseline(model, rec: MeasuredRecord, guess: dict) -> dict:
    """least_squares with finite differences on the single-shooting RK4 residual."""
    names = list(TRUTH)
    idx = [list(model.parameters).index(n) for n in names]
    p0 = model.parameter_vector(guess)
    scale = np.abs(p0[idx])
    steps = build_steps(model, dt=rec.dt, substeps=2, measured=model.coordinates, p0=p0,
                        idx=idx, scale=scale)
    N = rec.time.size
    acc = steps.step.mapaccum("ss", N - 1)
    UU = input_stencil(np.vstack([rec.channels[n] for n in model.inputs]))
    Y = np.vstack([rec.channels[c] for c in model.coordinates])
    k = len(idx)

    def residual(z):
        X = np.asarray(acc(z[k:], np.repeat(z[:k, None], N - 1, axis=1), UU))
        X = np.hstack([z[k:, None], X])
        return ((X[:model.n_q] - Y) / NOISE).ravel()

    x0 = np.concatenate([Y[:, 0], np.gradient(Y, rec.dt, axis=1)[:, 0]])
    z0 = np.concatenate([p0[idx] / scale, x0])
    lo = np.concatenate([[0.0, 0.0, 0.0, 0.0, -np.inf], np.full(model.n_x, -np.inf)])
    t0, c0 = time.perf_counter(), time.process_time()
    sol = least_squares(residual, z0, jac="2-point", bounds=(lo, np.inf), method="trf",
                        x_scale="jac")
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return {"wall_s": wall, "cpu_s": cpu, "nfev": int(sol.nfev), "status": int(sol.status),
            "cost": float(sol.cost),
            "estimates": dict(zip(names, map(float, sol.x[:k] * scale)))}


def cli_run(csv: Path, out: Path, model) -> tuple[float, dict]:
    cmd = [sys.executable, "-m", "gimbalsym", "identify", "--model", "full_gimbal",
           "--data", str(csv), "--inputs", *model.inputs, "--fit", *TRUTH,
           "--set", *[f"{k}={v}" for k, v in FIXED.items()], "--out", str(out), "--json"]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
    wall = time.perf_counter() - t0
    if proc.returncode not in (0, 1):
        raise SystemExit(f"identify exited {proc.returncode}: {proc.stderr.strip()}")
    return wall, json.loads(proc.stdout)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=60.0, help="record length [s]")
    ap.add_argument("--json", type=Path)
    ap.add_argument("--no-cli", dest="cli", action="store_false",
                    help="skip the command-line run")
    args = ap.parse_args(argv)
    model = gimbalsym.load_model("full_gimbal")
    rec = record(model, args.duration)
    guess = {**FIXED, **{n: (v * 1.2 if n != "z_pend" else v * 0.9)
                         for n, v in TRUTH.items()}}
    t0, c0 = time.perf_counter(), time.process_time()
    r = fit(model, rec, list(TRUTH), guess=guess, noise={"theta_p": NOISE, "phi_p": NOISE})
    t_fit, c_fit = time.perf_counter() - t0, time.process_time() - c0
    print(f"fit: {t_fit:.2f} s, {r.iterations} iterations, {r.status}", file=sys.stderr,
          flush=True)
    out = {"duration_s": args.duration, "samples": int(rec.time.size),
           "load_average_1min": os.getloadavg()[0], "cpu_count": os.cpu_count(),
           "fit_wall_s": t_fit, "fit_cpu_s": c_fit, "fit_iterations": r.iterations,
           "fit_status": r.status,
           "fit_trusted": r.trusted, "fit_reasons": list(r.reasons), "truth": TRUTH,
           "fit": dict(r.estimates), "fit_std": dict(r.standard_errors),
           "fit_error_in_std": {n: (r.estimates[n] - v) / r.standard_errors[n]
                                for n, v in TRUTH.items()}}
    if args.cli:
        with tempfile.TemporaryDirectory() as tmp:
            csv = write_csv(rec, Path(tmp) / "bench.csv")
            cli_run(csv, Path(tmp) / "warm", model)  # warm-up: imports, model load
            t_cli, doc = cli_run(csv, Path(tmp) / "out", model)
        print(f"cli: {t_cli:.2f} s", file=sys.stderr, flush=True)
        out.update(cli_wall_s=t_cli, cli_trusted=doc["trusted"],
                   cli_fit={n: v["estimate"] for n, v in doc["parameters"].items()})
    base = scipy_baseline(model, rec, guess)
    print(f"scipy: {base['wall_s']:.2f} s, {base['nfev']} evaluations", file=sys.stderr,
          flush=True)
    out.update(scipy=base, ratio_scipy_over_fit=base["wall_s"] / t_fit,
               ratio_cpu_scipy_over_fit=base["cpu_s"] / c_fit,
               scipy_error_in_fit_std={n: (base["estimates"][n] - v) / r.standard_errors[n]
                                       for n, v in TRUTH.items()})
    text = json.dumps(out, indent=2)
    print(text)
    if args.json:
        args.json.write_text(text + "\n")


if __name__ == "__main__":
    main()
