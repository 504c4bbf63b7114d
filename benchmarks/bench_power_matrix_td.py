"""Benchmark: the issue's time-domain power matrix (100 sea states x 5 seeds x 3 h).

What ``gimbalsym power-matrix --time-domain`` runs, with the command's defaults for
everything the issue does not fix: ``ship_gimbal_2dof`` on the command's default
hydrodynamics (``--hydro-source capytaine``: the Queen Mary model's cached BEM, 1-12 rad/s,
97-point transfer grid, 0.5 rad/s BEM set, :mod:`gimbalsym.harvest.hydro_source`; or
``analytic``: 1-25 rad/s, 97 frequencies, whose memory fit is untrusted), heading
180 deg, Bretschneider seas, RK4 0.02 s x 2, no Coulomb friction, 20 s transient; the
issue's grid: 10 H_s (0.01 ... 0.05 m) x 10 T_z (0.6 ... 2.0 s) model-scale cells, 5
seeds, 3-hour averaging windows (10800 s), through the public
:func:`gimbalsym.harvest.nonlinear_matrix.time_domain_matrix` on a local Dask cluster
(:func:`gimbalsym.runner.executor.local_cluster`) of ``--workers`` processes
(0 = this process, no Dask).  Reported per worker count, in one run: wall time of the
matrix (cluster start-up, memory realisation and the compile/load warm-up reported
separately), cells/s, and the 1 -> 2 worker efficiency ``t1 / (2 t2)``; the results of
all worker counts are checked to be identical bit for bit.

A quick subset (``--cells N``: N cells spread over the grid, ``--duration-s``) gives
an estimate of the full matrix, scaled by cells and simulated time (printed; at least 32
cells so that 5 seeds are grouped 4 cells per part as in the full matrix).
``--baseline-src DIR`` runs the same job first from another source tree (e.g. ``git
archive`` of the previous commit, with its own ``GIMBALSYM_CACHE_DIR``) in a
subprocess, worker count by worker count, and prints the ratios.  The machine is
shared: absolute times are pessimistic; read the ratios.

``--speed-kn V`` (issue 19 §4) times the same reduced job at rest and at the model speed
V [knot] in this process, one after the other in the same run, each at two windows
(``--duration-s`` D and D/4): under way the encountered components are no longer on one
frequency grid, so the forces are a direct sum (``O(samples x components)``, both
``~D``: quadratic in D) instead of one inverse FFT; the CPU time per cell is fitted as
``b D + c D^2`` from the two windows (at rest ``b D`` from the longer) and extrapolated
to the issue's 100 x 5 x 3 h on 2 cores (printed as an extrapolation).  Under way the
step is ``--dt-s-under-way`` (``power-matrix`` refuses a step that does not resolve the
highest encounter frequency of the data's components with 10 steps per period).

    python benchmarks/bench_power_matrix_td.py --cells 32 --duration-s 300  # estimate
    python benchmarks/bench_power_matrix_td.py                              # the full job
    python benchmarks/bench_power_matrix_td.py --hydro-source analytic --cells 4 \
        --seeds 2 --duration-s 240 --speed-kn 0.5                        # under way
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
import warnings

import numpy as np

HS_M = tuple(float(x) for x in np.round(np.linspace(0.01, 0.05, 10), 6))
TZ_S = tuple(float(x) for x in np.round(np.linspace(0.6, 2.0, 10), 6))
FULL_DURATION_S = 10800.0


def _subset(n: int) -> list[tuple[float, float]]:
    """``n`` cells spread evenly over the 10 x 10 grid (all of them for n >= 100)."""
    cells = [(a, b) for a in HS_M for b in TZ_S]
    if n >= len(cells):
        return cells
    idx = np.unique(np.round(np.linspace(0, len(cells) - 1, n)).astype(int))
    return [cells[i] for i in idx]


def _matrix(cells, hydro, memory, settings, executor):
    """Per-seed powers [W] of ``cells`` (one heading) through ``time_domain_matrix``.

    ``time_domain_matrix`` takes a rectangular H_s x T_z grid; a subset that is not
    rectangular runs as the rectangle of its H_s and T_z values restricted by
    :func:`time_domain_cells` (the matrix's own part path)."""
    from gimbalsym.harvest.nonlinear_matrix import time_domain_cells, time_domain_matrix

    hs = sorted({c[0] for c in cells})
    tz = sorted({c[1] for c in cells})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if len(hs) * len(tz) == len(cells):
            ds, _ = time_domain_matrix("ship_gimbal_2dof", hydro, hs_m=hs, period_s=tz,
                                       heading_deg=180.0, settings=settings, memory=memory,
                                       executor=executor, progress=False)
            return ds["power_per_seed"].values.reshape(len(cells), -1)
        per, *_ = time_domain_cells("ship_gimbal_2dof", hydro,
                                    cells=[(a, b, 180.0) for a, b in cells],
                                    settings=settings, memory=memory, executor=executor,
                                    progress=False)
        return per


def main() -> None:
    from gimbalsym.harvest.hydro_source import harvest_hydrodynamics, harvest_omega
    from gimbalsym.harvest.nonlinear_matrix import memory_fit_error
    from gimbalsym.harvest.timedomain import TimeDomainSettings, harvest_memory
    from gimbalsym.runner.executor import ExecutorSettings, session

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cells", type=int, default=100, help="cells of the 10 x 10 grid "
                    "(spread over it; default 100 = the full matrix)")
    ap.add_argument("--duration-s", type=float, default=FULL_DURATION_S,
                    help="averaging window per seed [s] (default 10800 = 3 h)")
    ap.add_argument("--transient-s", type=float, default=20.0)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2],
                    help="worker counts of the local Dask cluster (0: this process)")
    ap.add_argument("--json", default=None, metavar="FILE")
    ap.add_argument("--baseline-src", default=None, metavar="DIR",
                    help="also run the job from this source tree (subprocess), side by side")
    ap.add_argument("--hydro-source", choices=("capytaine", "analytic"), default="capytaine",
                    help="hydrodynamic data (default capytaine, the CLI's default)")
    ap.add_argument("--baseline-cache", default=None, metavar="DIR",
                    help="GIMBALSYM_CACHE_DIR of the baseline (default: a temporary one)")
    ap.add_argument("--speed-kn", type=float, default=None, metavar="V",
                    help="also time the job at this model speed [knot] against at rest "
                         "(this process; extrapolated to the full matrix on 2 cores)")
    ap.add_argument("--dt-s-under-way", type=float, default=0.01, metavar="DT",
                    help="RK4 output step under way [s] (default 0.01)")
    a = ap.parse_args()
    if a.speed_kn is not None:
        _under_way(a)
        return
    if a.baseline_src:
        _side_by_side(a)
        return
    cells = _subset(a.cells)
    omega = harvest_omega(a.hydro_source, omega_min=1.0, omega_max=None, n_omega=97)
    hydro = harvest_hydrodynamics(a.hydro_source, ship="hms_queen_mary_model", omega=omega,
                                  heading_deg=[180.0])
    t0 = time.perf_counter()
    memory = harvest_memory(hydro)
    t_memory = time.perf_counter() - t0
    settings = TimeDomainSettings(seeds=tuple(range(a.seeds)), duration_s=a.duration_s,
                                  transient_s=a.transient_s)
    t0 = time.perf_counter()  # compile (or load) the kernels once, on a short run
    _matrix(cells[:1], hydro, memory, TimeDomainSettings(
        seeds=settings.seeds, duration_s=20.0, transient_s=0.0), None)
    t_warm = time.perf_counter() - t0
    sim_s = len(cells) * a.seeds * (a.duration_s + a.transient_s)
    full_s = 100 * 5 * (FULL_DURATION_S + a.transient_s)
    print(f"ship_gimbal_2dof, {a.hydro_source} hydrodynamics ({hydro.omega.size} "
          f"frequencies, memory fit error {memory_fit_error(memory):.1%}), heading 180 deg, "
          f"RK4 {settings.dt_s:g} s x {settings.substeps}; {len(cells)} cells x {a.seeds} "
          f"seeds x ({a.duration_s:g} + {a.transient_s:g}) s; memory order {memory.order} "
          f"({t_memory:.2f} s), warm-up {t_warm:.2f} s")
    rows, ref = [], None
    for w in a.workers:
        t0 = time.perf_counter()
        with session(ExecutorSettings(workers=w) if w > 0 else None) as ex:
            t_start = time.perf_counter() - t0
            t1 = time.perf_counter()
            per = _matrix(cells, hydro, memory, settings, ex)
            t_run = time.perf_counter() - t1
        same = ref is None or bool(np.array_equal(per, ref))
        ref = per if ref is None else ref
        est = t_run * full_s / sim_s
        rows.append({"workers": w, "wall_s": t_run, "cluster_start_s": t_start,
                     "cells_per_s": len(cells) / t_run, "real_time_factor": sim_s / t_run,
                     "full_matrix_estimate_s": est, "identical": same})
        print(f"workers {w} ({'this process' if w == 0 else 'local Dask cluster'}): "
              f"{t_run:.2f} s wall (cluster start {t_start:.1f} s), "
              f"{len(cells) / t_run:.3f} cells/s, {sim_s / t_run:.0f}x real time; full "
              f"matrix estimate {est / 60:.1f} min (goal <= 10 min); identical to the "
              f"first: {same}")
    by = {r["workers"]: r["wall_s"] for r in rows}
    eff = by[1] / (2 * by[2]) if 1 in by and 2 in by else None
    if eff is not None:
        print(f"1 -> 2 worker efficiency t1 / (2 t2) = {eff:.3f}")
    if a.json:
        with open(a.json, "w", encoding="utf-8") as fh:
            json.dump({"cells": len(cells), "seeds": a.seeds, "duration_s": a.duration_s,
                       "transient_s": a.transient_s, "runs": rows,
                       "efficiency_1_to_2": eff}, fh, indent=2)


def _cpu_per_cell(cells, hydro, memory, settings) -> float:
    """Process CPU time [s] per cell of ``cells`` in this process (no Dask)."""
    t0 = time.process_time()
    _matrix(cells, hydro, memory, settings, None)
    return (time.process_time() - t0) / len(cells)


def _under_way(a: argparse.Namespace) -> None:
    """At rest and at ``--speed-kn``, same cells, same run: CPU per cell at D and D/4,
    fitted ``b D + c D^2`` and extrapolated to 100 cells x 5 seeds x 3 h on 2 cores."""
    from gimbalsym.constants import KNOT
    from gimbalsym.harvest.hydro_source import harvest_hydrodynamics, harvest_omega
    from gimbalsym.harvest.timedomain import TimeDomainSettings, harvest_memory

    cells = _subset(a.cells)
    omega = harvest_omega(a.hydro_source, omega_min=1.0, omega_max=None, n_omega=97)
    windows = (a.duration_s / 4.0, a.duration_s)
    fits = {}
    for label, speed, dt in (("at rest", 0.0, 0.02),
                             (f"{a.speed_kn:g} kn", a.speed_kn * KNOT, a.dt_s_under_way)):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            hydro = harvest_hydrodynamics(a.hydro_source, ship="hms_queen_mary_model",
                                          omega=omega, heading_deg=[180.0], speed=speed)
            memory = harvest_memory(hydro)
        _matrix(cells[:1], hydro, memory, TimeDomainSettings(  # compile/load warm-up
            seeds=(0, 1), duration_s=20.0, transient_s=0.0, dt_s=dt), None)
        cpu = []
        for d in windows:
            st = TimeDomainSettings(seeds=tuple(range(a.seeds)), duration_s=d,
                                    transient_s=a.transient_s, dt_s=dt)
            cpu.append(_cpu_per_cell(cells, hydro, memory, st) / a.seeds)  # per seed
        full = FULL_DURATION_S + a.transient_s
        if speed == 0.0:  # one inverse FFT per channel: linear in D (the longer window)
            b, c = cpu[1] / (windows[1] + a.transient_s), 0.0
        else:  # per-seed CPU = b D + c D^2 through the two windows (D with the transient)
            x = np.array([[w + a.transient_s, (w + a.transient_s) ** 2] for w in windows])
            b, c = np.linalg.solve(x, np.array(cpu))
        per_seed = b * full + c * full**2
        fits[label] = per_seed
        print(f"{label}: dt {dt:g} s, memory order {memory.order}; CPU per seed-run "
              f"{cpu[0]:.2f} s (D = {windows[0]:g} s), {cpu[1]:.2f} s (D = {windows[1]:g} "
              f"s); fit {b:.3g} D + {c:.3g} D^2 s -> 3 h run {per_seed:.0f} s; "
              f"EXTRAPOLATED 100 cells x 5 seeds x 3 h on 2 cores: "
              f"{100 * 5 * per_seed / 2 / 60:.1f} min (goal <= 15 min)", flush=True)
    rest, moving = fits.values()
    print(f"under way / at rest, per 3 h run (extrapolated): {moving / rest:.1f}x")


def _side_by_side(a: argparse.Namespace) -> None:
    """The job from ``--baseline-src`` and from this tree, alternating per worker count."""
    common = ["--cells", str(a.cells), "--duration-s", str(a.duration_s), "--transient-s",
              str(a.transient_s), "--seeds", str(a.seeds)]
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    with tempfile.TemporaryDirectory() as tmp:
        cache = a.baseline_cache or os.path.join(tmp, "cache")
        wall = {}
        for w in a.workers:
            for label, src, env in (("baseline", a.baseline_src, {"GIMBALSYM_CACHE_DIR": cache}),
                                    ("this tree", here, {})):
                out = os.path.join(tmp, f"{label[0]}{w}.json")
                subprocess.run([sys.executable, os.path.abspath(__file__), *common,
                                "--workers", str(w), "--json", out], check=True,
                               env=os.environ | env | {"PYTHONPATH": src})
                with open(out, encoding="utf-8") as fh:
                    wall[label, w] = json.load(fh)["runs"][0]["wall_s"]
            print(f"== workers {w}: baseline {wall['baseline', w]:.2f} s, this tree "
                  f"{wall['this tree', w]:.2f} s, speed-up "
                  f"{wall['baseline', w] / wall['this tree', w]:.2f}x", flush=True)


if __name__ == "__main__":
    main()
