"""PTO-design timings: the single-point ``optimise-pto`` call, one NLP, the Table 5.2 map.

Run: ``python benchmarks/bench_pto.py [--model full_gimbal] [--repeats 5] [--jobs 2]
[--skip-map] [--skip-nlp] [--markdown]``.

Reports

* the single-point ``gimbalsym optimise-pto --model full_gimbal --freq-hz 0.9
  --heading-deg 45 --amplitude 0.01 --starts 1 --no-verify`` call (NLP + check plot,
  each run a fresh process, after one warm-up run each) against the named baseline
  ``BASELINE`` - the implementation before the pto split (``optimise.py`` and
  ``maps.power_curves`` at that commit, loaded from git) - in the same run: median wall
  and CPU time and their ratio (goal: <= 3 s wall when warm),
* the NLP build time (symbolic collocation problem + IPOPT set-up, once per problem),
* one nonlinear NLP per operating point (full_gimbal, 0.9 Hz, 45 deg, X_o = 10 mm and
  0.8 Hz, 30 deg): median solve time and IPOPT iterations, cold and warm-started from
  a neighbouring point (goal <= 1 s per point),
* the 8 x 7 Table 5.2 map (goal <= 60 s on 2 cores), with and without warm starts
  across neighbouring frequencies, serial and with ``--jobs`` worker processes.

Timings depend on machine load (CPU time much less than wall time); IPOPT/MUMPS are
single-threaded here (set ``OMP_NUM_THREADS=1`` when other jobs share the cores).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")


#: Commit whose ``gimbalsym/pto/optimise.py`` (the 1,106-line module, with the excitation
#: call sites of the ``excite`` branch) and ``maps.power_curves`` are the baseline.
BASELINE = "edda25b"

_SINGLE_ARGS = ["--model", "full_gimbal", "--freq-hz", "0.9", "--heading-deg", "45",
                "--amplitude", "0.01", "--starts", "1", "--no-verify"]

_CURRENT = """
import sys
from gimbalsym.cli import main
sys.exit(main(["optimise-pto", *{args!r}, "--out", {out!r}]))
"""

# The baseline's CLI path (cli/optimise_pto.py run() before the split), on the old modules.
_BASELINE = """
import importlib.util, subprocess, sys, pathlib
import gimbalsym.pto
root, out = {root!r}, pathlib.Path({out!r})
def load(name, path, text):
    p = out / (name + ".py"); p.write_text(text)
    spec = importlib.util.spec_from_file_location("gimbalsym.pto." + name, p)
    mod = importlib.util.module_from_spec(spec); sys.modules[spec.name] = mod
    spec.loader.exec_module(mod); return mod
show = lambda f: subprocess.run(["git", "-C", root, "show", "{rev}:" + f], check=True,
                                capture_output=True, text=True).stdout
opt = load("_baseline_optimise", "optimise", show("gimbalsym/pto/optimise.py"))
maps = load("_baseline_maps", "maps", show("gimbalsym/pto/maps.py").replace(
    "from .optimise import", "from ._baseline_optimise import"))
import gimbalsym
model = gimbalsym.load_model("full_gimbal")
prob = opt.PTOProblem(model, pto="linear", objective="mechanical", limits=opt.Limits(),
                      friction_width=0.05, n_intervals=40)
res = prob.solve(opt.Scenario(frequency_hz=0.9, amplitude=0.01, heading_deg=45.0),
                 verify=False, n_starts=1)
maps.plot_power_curves(maps.power_curves(model, res), res, path=str(out / "base.png"))
print(res.report())
"""


def _single_point_bench(repeats: int) -> list[tuple[str, float, float]]:
    """Median wall and CPU time [s] of the single-point call, baseline and current."""
    import resource
    import subprocess
    import sys
    import tempfile
    from pathlib import Path

    root = str(Path(__file__).resolve().parents[1])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        code = {"baseline " + BASELINE: _BASELINE.format(root=root, out=tmp, rev=BASELINE),
                "current": _CURRENT.format(args=_SINGLE_ARGS, out=tmp)}
        for name, src in code.items():
            walls, cpus = [], []
            for k in range(repeats + 1):  # the first run warms the caches
                r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                t0 = time.perf_counter()
                subprocess.run([sys.executable, "-c", src], check=True, capture_output=True)
                wall = time.perf_counter() - t0
                r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
                if k:
                    walls.append(wall)
                    cpus.append(r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime)
            rows.append((name, statistics.median(walls), statistics.median(cpus)))
    return rows


def _point_bench(model_name: str, repeats: int) -> list[tuple[str, float, float, int]]:
    import gimbalsym
    from gimbalsym.pto import PTOProblem, Scenario

    m = gimbalsym.load_model(model_name)
    t0 = time.perf_counter()
    prob = PTOProblem(m)
    build = time.perf_counter() - t0
    rows = [("build (symbolic NLP)", build, build, 0)]
    t0 = time.perf_counter()
    prob._solver(False)
    prob._solver(True)
    rows.append(("IPOPT set-up (cold + warm solvers)", time.perf_counter() - t0, 0.0, 0))
    heading = 45.0 if m.n_q > 1 else 0.0
    for f in (0.9, 0.8):
        sc = Scenario(frequency_hz=f, amplitude=0.01, heading_deg=heading)
        cold_t, cold_it = [], []
        for _ in range(repeats):
            r = prob.solve(sc)
            cold_t.append(r.solve_time)
            cold_it.append(r.iterations)
        rows.append((f"cold  f={f} Hz mu={heading:g}", statistics.median(cold_t),
                     max(cold_t), int(statistics.median(cold_it))))
        nb = prob.solve(Scenario(frequency_hz=f + 0.05, amplitude=0.01, heading_deg=heading))
        warm_t, warm_it = [], []
        for _ in range(repeats):
            r = prob.solve(sc, warm_start=nb)
            warm_t.append(r.solve_time)
            warm_it.append(r.iterations)
        rows.append((f"warm  f={f} Hz (from {f + 0.05:g} Hz)", statistics.median(warm_t),
                     max(warm_t), int(statistics.median(warm_it))))
    return rows


def _map_bench(model_name: str, jobs: int) -> list[tuple[str, float, int, int, int]]:
    import numpy as np

    from gimbalsym.pto.maps import optimise_map

    rows = []
    for n_jobs in sorted({1, jobs}):
        for warm in (False, True):
            pm = optimise_map(model_name, amplitude=0.01, warm_start=warm, n_jobs=n_jobs,
                              progress=False)
            rows.append((f"map 8x7 jobs={n_jobs} warm={warm}", pm.total_time,
                         int(np.median(pm.iterations)), int(pm.iterations.sum()),
                         int(pm.success.sum())))
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="full_gimbal")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--skip-map", action="store_true")
    ap.add_argument("--skip-nlp", action="store_true")
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    single = _single_point_bench(max(1, min(args.repeats, 3)))
    base, cur = single[0], single[-1]
    if args.markdown:
        print("| single-point optimise-pto | wall [s] | CPU [s] |\n|---|---|---|")
        for name, wall, cpu in single:
            print(f"| {name} | {wall:.2f} | {cpu:.2f} |")
        print(f"| ratio baseline / current | {base[1] / cur[1]:.2f} | {base[2] / cur[2]:.2f} |")
    else:
        print(f"{'single-point optimise-pto':35s} {'wall s':>8s} {'CPU s':>8s}")
        for name, wall, cpu in single:
            print(f"{name:35s} {wall:8.2f} {cpu:8.2f}")
        print(f"{'ratio baseline / current':35s} {base[1] / cur[1]:8.2f} {base[2] / cur[2]:8.2f}")
    if args.skip_nlp:
        return
    pts = _point_bench(args.model, args.repeats)
    if args.markdown:
        print("\n| case | median [s] | max [s] | IPOPT iterations (median) |\n|---|---|---|---|")
        for name, med, mx, it in pts:
            print(f"| {name} | {med:.3f} | {mx:.3f} | {it} |")
    else:
        print(f"\n{'case':45s} {'median s':>9s} {'max s':>8s} {'iters':>6s}")
        for name, med, mx, it in pts:
            print(f"{name:45s} {med:9.3f} {mx:8.3f} {it:6d}")
    if args.skip_map:
        return
    rows = _map_bench(args.model, args.jobs)
    if args.markdown:
        print("\n| map | wall [s] | median iterations | total iterations | solved |\n"
              "|---|---|---|---|---|")
        for name, t, med, tot, ok in rows:
            print(f"| {name} | {t:.1f} | {med} | {tot} | {ok}/56 |")
    else:
        print(f"\n{'map':35s} {'wall s':>8s} {'med it':>7s} {'tot it':>7s} {'solved':>7s}")
        for name, t, med, tot, ok in rows:
            print(f"{name:35s} {t:8.1f} {med:7d} {tot:7d} {ok:5d}/56")


if __name__ == "__main__":
    main()
