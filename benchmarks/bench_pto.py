"""PTO-design timings: the single-point ``optimise-pto`` call, one NLP, the Table 5.2 map.

Run: ``python benchmarks/bench_pto.py [--model full_gimbal] [--repeats 5] [--jobs 2]
[--skip-map] [--skip-nlp] [--markdown]``.

Reports

* the README's command ``gimbalsym optimise-pto --model full_gimbal --freq-hz 0.9
  --base-angle-deg 45 --amplitude-m 0.01`` as a user types it (default starts and the
  Floquet check; goal of issues 17/18: <= 3 s wall when warm) against the named baseline
  ``BASELINE_README`` in the same run, interleaved, beside its kernel (one process:
  ``PTOProblem.solve(verify=True, n_starts=2)``), which is also run from the start
  scaled by ``1 +- 1e-12`` with its power and IPOPT iteration count printed (they must
  not change: ``--readme-only`` runs just these),
* the single-point ``gimbalsym optimise-pto --model full_gimbal --freq-hz 0.9
  --base-angle-deg 45 --amplitude-m 0.01 --starts 1 --no-verify --out DIR`` call (NLP,
  check curves, netCDF and check plot; each run a fresh process) against the named
  baseline ``BASELINE_CLI`` - the same command on the package as it was at that commit
  (extracted with ``git archive``) - in the same run, the two interleaved, after one
  warm-up run each: median wall and CPU time over ``--repeats`` (>= 5) runs and their
  ratio (goal of issue 8: <= 3 s wall when warm),
* the NLP build time (symbolic collocation problem + IPOPT set-up, once per problem),
* one nonlinear NLP per operating point (full_gimbal, 0.9 Hz, 45 deg, X_o = 10 mm and
  0.8 Hz, 30 deg): median solve time and IPOPT iterations, cold and warm-started from
  a neighbouring point (goal <= 1 s per point),
* the 8 x 7 Table 5.2 map (goal <= 60 s on 2 cores), with and without warm starts
  across neighbouring frequencies, serial and with ``--jobs`` worker processes.

Timings depend on machine load: on shared cores the wall time is pessimistic and the
CPU time (user + system of the child process) the steadier figure; the ratio of two
interleaved medians is what to compare.  IPOPT/MUMPS are single-threaded here (set
``OMP_NUM_THREADS=1`` when other jobs share the cores).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")


#: The package before the single-point speed-up of issue 8 (check curves by CasADi
#: Newton with a tangent predictor on fewer points, no xarray/dask for the small netCDF,
#: no pyplot): the baseline of the single-point call.
BASELINE_CLI = "fadcabd"

_SINGLE_ARGS = ["optimise-pto", "--model", "full_gimbal", "--freq-hz", "0.9",
                "--base-angle-deg", "45", "--amplitude-m", "0.01", "--starts", "1",
                "--no-verify"]

#: The package before the deterministic multi-start of issues 17/18 (default 3 starts
#: x 1, 0.1, 3 whose optimum depended on round-off, restarts x 0.5, x 2 after an
#: unstable answer): the baseline of the README command.
BASELINE_README = "45eb07a"

#: The README's command as a user types it (default starts, Floquet check, no files).
_README_ARGS = ["optimise-pto", "--model", "full_gimbal", "--freq-hz", "0.9",
                "--base-angle-deg", "45", "--amplitude-m", "0.01"]


#: Runs the CLI from the source tree in argv[1] (empty: the installed/editable current
#: one), with any editable-install finder removed first for a baseline tree.
_RUNNER = (
    "import sys\n"
    "tree = sys.argv.pop(1)\n"
    "if tree:\n"
    "    sys.meta_path[:] = [f for f in sys.meta_path if '__editable__' not in repr(f)]\n"
    "    sys.path.insert(0, tree)\n"
    "from gimbalsym.cli import main\n"
    "sys.exit(main(sys.argv[1:]))\n"
)


def _single_point_bench(repeats: int, argv: list[str] | None = None,
                        baseline: str = BASELINE_CLI, out: bool = True
                        ) -> list[tuple[str, float, float, float, float]]:
    """Median wall and CPU time [s] of a single-point call (default the ``--out`` one),
    and the fastest and slowest wall time [s]: ``baseline`` and current, interleaved,
    each in a fresh process, after one warm-up run each."""
    argv = _SINGLE_ARGS if argv is None else argv
    import resource
    import subprocess
    import sys
    import tempfile
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp) / "baseline"
        base.mkdir()
        archive = subprocess.run(["git", "-C", str(root), "archive", baseline,
                                  "gimbalsym", "generated", "derivations"], check=True,
                                 capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", str(base)], input=archive, check=True)
        # The baseline is a plain source tree: its artefacts inside the package, as an
        # install lays them out, so that an editable install of the current tree (whose
        # finder maps gimbalsym.generated to the current, differently stamped artefacts)
        # cannot hand the old engine the new artefacts.
        for sub in ("generated", "derivations"):
            (base / sub).rename(base / "gimbalsym" / sub)
        runs = {f"baseline {baseline}": str(base), "current": ""}
        times: dict[str, tuple[list[float], list[float]]] = {k: ([], []) for k in runs}
        for k in range(repeats + 1):  # the first round warms the caches
            for name, path in runs.items():
                args = [*argv, *(["--out", str(Path(tmp) / name.split()[0])] if out else [])]
                r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                t0 = time.perf_counter()
                subprocess.run([sys.executable, "-c", _RUNNER, path, *args], check=True,
                               capture_output=True, cwd=tmp)
                wall = time.perf_counter() - t0
                r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
                if k:
                    times[name][0].append(wall)
                    times[name][1].append(r1.ru_utime - r0.ru_utime + r1.ru_stime
                                          - r0.ru_stime)
    return [(name, statistics.median(w), statistics.median(c), min(w), max(w))
            for name, (w, c) in times.items()]


def _kernel_bench(repeats: int) -> list[tuple[str, float, float, int, float]]:
    """The README command's NLP kernel in one process (problem built, solver loaded):
    ``solve(verify=True, n_starts=2)``, also from the initial design scaled by
    ``1 +- 1e-12`` - the answer and the iteration count must not change."""
    import gimbalsym
    from gimbalsym.pto import PTOProblem, Scenario

    prob = PTOProblem(gimbalsym.load_model("full_gimbal"))
    sc = Scenario(frequency_hz=0.9, amplitude=0.01, heading_deg=45.0)
    d0 = dict(zip(prob.design_names, prob.initial_design()))
    rows = []
    for pert in (0.0, 1e-12, -1e-12):
        init = {k: v * (1 + pert) for k, v in d0.items()}
        ts, r = [], None
        for _ in range(repeats):
            t0 = time.perf_counter()
            r = prob.solve(sc, initial=init, verify=True, n_starts=2)
            ts.append(time.perf_counter() - t0)
        rows.append((f"solve+verify start x (1{pert:+g})", statistics.median(ts), max(ts),
                     r.iterations, r.power))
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
    ap.add_argument("--readme-only", action="store_true",
                    help="only the README command, its kernel and its baseline")
    args = ap.parse_args()
    readme = _single_point_bench(max(5, args.repeats), _README_ARGS, BASELINE_README,
                                 out=False)
    print(f"{'README optimise-pto (end to end)':35s} {'wall s':>8s} {'CPU s':>8s} "
          f"{'wall min':>9s} {'wall max':>9s}")
    for name, wall, cpu, lo, hi in readme:
        print(f"{name:35s} {wall:8.2f} {cpu:8.2f} {lo:9.2f} {hi:9.2f}")
    print(f"{'ratio baseline / current':35s} {readme[0][1] / readme[-1][1]:8.2f} "
          f"{readme[0][2] / readme[-1][2]:8.2f}")
    print(f"\n{'README kernel (in process)':35s} {'median s':>9s} {'max s':>8s} "
          f"{'iters':>6s} {'power W':>12s}")
    for name, med, mx, it, pw in _kernel_bench(max(1, args.repeats // 2)):
        print(f"{name:35s} {med:9.3f} {mx:8.3f} {it:6d} {pw:12.9f}")
    if args.readme_only:
        return
    single = _single_point_bench(max(5, args.repeats))
    base, cur = single[0], single[-1]
    if args.markdown:
        print("| single-point optimise-pto | wall [s] (median) | CPU [s] | wall min-max [s] |\n"
              "|---|---|---|---|")
        for name, wall, cpu, lo, hi in single:
            print(f"| {name} | {wall:.2f} | {cpu:.2f} | {lo:.2f}-{hi:.2f} |")
        print(f"| ratio baseline / current | {base[1] / cur[1]:.2f} | {base[2] / cur[2]:.2f} | |")
    else:
        print(f"{'single-point optimise-pto':35s} {'wall s':>8s} {'CPU s':>8s} "
              f"{'wall min':>9s} {'wall max':>9s}")
        for name, wall, cpu, lo, hi in single:
            print(f"{name:35s} {wall:8.2f} {cpu:8.2f} {lo:9.2f} {hi:9.2f}")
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
