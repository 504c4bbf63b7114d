"""Benchmark: the commands users type, end to end, beside the kernel they wrap (issue 17.3).

Run from the repository root::

    python benchmarks/bench_commands.py                  # every command, 3 runs each
    python benchmarks/bench_commands.py --runs 5 --only sweep-B3
    python benchmarks/bench_commands.py --quick          # sea-simulate of 300 s, not 3 h
    python benchmarks/bench_commands.py --json bench.json
    python benchmarks/bench_commands.py --tree /path/to/baseline --no-kernel   # before
    python benchmarks/bench_commands.py --only ship-sweep-ship_full_gimbal \
        ship-sweep-ship_gimbal_2dof --baseline /path/to/main   # paired: this / main
    python benchmarks/bench_commands.py --only --elevation-s 1200   # the synthesis only

Each command is started as a user types it (``python -m gimbalsym ...`` in a fresh
process, a new ``--out`` directory per run so that nothing is resumed, warm caches: one
warm-up run not counted builds or loads the hydrodynamics and the compiled C), and
timed from outside: wall clock (monotonic, start to reap) and the process's CPU time
(user + system of it and its children, the kernel's own accounting), min / median / max
over ``--runs`` runs.  Beside it, in the same run and the same process layout, the
kernel the command wraps (in-process, second pass, no files):

* ``sea-simulate-3h``: ``gimbalsym sea-simulate --hs-m 0.03 --tz-s 1 --duration-s 10800
  --out DIR`` against its ``simulate_tabulated`` call (the unit of work of
  ``bench_irregular.py``; timed inside ``sea_run`` on the same sea); the command's
  real-time factor is simulated seconds / wall seconds;
* ``ship-sweep-<model>``: ``gimbalsym ship-sweep --model M --out DIR`` (the whole Chapter 6
  grid of the model, every configuration, plots) against ``run_block`` of every
  configuration over all 24 (frequency, heading) runs without histories (the unit of
  ``bench_ship_campaign.py``);
* ``sweep-B3``: the README's ``gimbalsym sweep --case B3 --model full_gimbal --out DIR``
  against ``run_campaign`` of the case in memory (no files, no plots);
* ``optimise-pto``: the single point ``gimbalsym optimise-pto --model full_gimbal --freq-hz
  0.9 --base-angle-deg 45 --amplitude-m 0.01 --out DIR`` (default starts, the Floquet
  check, check curves, netCDF and plot) against its IPOPT solve in process
  (``PTOProblem.solve(verify=True, n_starts=2)``, the solver loaded, second pass).

Warm means what a user's install has after one run: the compiled C and the BEM in the
cache, and Python's bytecode of both trees (written to a ``PYTHONPYCACHEPREFIX`` inside
the run's temporary directory, not into the trees; ``PYTHONDONTWRITEBYTECODE`` is
dropped for the commands: a pip-installed package carries its bytecode, and compiling
~400 modules from source was ~0.3 s of every command here).

Printed: per command its wall and CPU figures, the kernel's, and the ratios command /
kernel (how much of the command is not the kernel).  With ``--baseline TREE`` every timed
run of the command is paired with one of the same command in ``TREE`` (alternating, so
both see the same load) and the ratios this / baseline of the medians are printed too.
On a shared machine quote the medians and the ratios; absolute times are pessimistic.
Not a timed test.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SEA_ARGS = ["--hs-m", "0.03", "--tz-s", "1"]
PTO_ARGS = ["--model", "full_gimbal", "--freq-hz", "0.9", "--base-angle-deg", "45",
            "--amplitude-m", "0.01"]


def commands(quick: bool) -> dict[str, tuple[list[str], Callable[[], float], float | None]]:
    """Name -> (argv after ``gimbalsym``, kernel timer, simulated seconds or None)."""
    duration = 300.0 if quick else 10800.0
    name = "sea-simulate-300s" if quick else "sea-simulate-3h"
    return {
        name: (["sea-simulate", *SEA_ARGS, "--duration-s", f"{duration:g}"],
               lambda: _sea_kernel(duration), duration + 20.0),
        "ship-sweep-ship_gimbal_2dof": (["ship-sweep", "--model", "ship_gimbal_2dof"],
                                        lambda: _ship_kernel("ship_gimbal_2dof"), None),
        "ship-sweep-ship_full_gimbal": (["ship-sweep", "--model", "ship_full_gimbal"],
                                        lambda: _ship_kernel("ship_full_gimbal"), None),
        "sweep-B3": (["sweep", "--case", "B3", "--model", "full_gimbal"], _sweep_kernel,
                     None),
        "optimise-pto": (["optimise-pto", *PTO_ARGS], _pto_kernel, None),
    }


def _sea_kernel(duration: float) -> tuple[float, float]:
    """(wall, CPU) seconds of the ``simulate_tabulated`` call inside the command's own run (the
    command's handler in this process, no files)."""
    import contextlib
    import io

    from gimbalsym.cli import main as cli
    from gimbalsym.simulation import sampled_rk4

    real = sampled_rk4.simulate_tabulated
    spent: list[tuple[float, float]] = []

    def timed(*a, **k):
        t0, c0 = time.perf_counter(), time.process_time()
        out = real(*a, **k)
        spent.append((time.perf_counter() - t0, time.process_time() - c0))
        return out

    sampled_rk4.simulate_tabulated = timed
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            cli(["sea-simulate", *SEA_ARGS, "--duration-s", f"{duration:g}", "--no-progress"])
    finally:
        sampled_rk4.simulate_tabulated = real
    return spent[-1]


def _ship_kernel(model: str) -> tuple[float, float]:
    from gimbalsym.simulation.ship_configs import CONFIGURATIONS, ONE_WAY, run_spec
    from gimbalsym.simulation.ship_runs import run_block
    from gimbalsym.simulation.ship_settings import ShipCampaignSettings, hydrodynamics

    s = ShipCampaignSettings()
    hydro = hydrodynamics(s)
    configs = [c for c in CONFIGURATIONS if not (model in ONE_WAY and c in ("bare", "locked"))]

    def grid() -> None:
        for c in configs:
            run_block(run_spec(model, c), hydro, s, s.frequencies_hz, histories=False)

    grid()  # builds or loads the C
    return _timed(grid)


def _timed(fn: Callable[[], None]) -> tuple[float, float]:
    """(wall, process CPU) seconds of ``fn()``."""
    t0, c0 = time.perf_counter(), time.process_time()
    fn()
    return time.perf_counter() - t0, time.process_time() - c0


def _sweep_kernel() -> tuple[float, float]:
    from gimbalsym.simulation import campaign as cp

    def once() -> None:
        cp.run_campaign("B3", "full_gimbal", progress=False)

    once()
    return _timed(once)


def _pto_kernel() -> tuple[float, float]:
    """The single point's NLP in process: the README optimum (two base starts, the
    Floquet check), the problem built and the solver loaded by a first pass."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")  # as the command sets it
    import gimbalsym
    from gimbalsym.pto import PTOProblem, Scenario

    prob = PTOProblem(gimbalsym.load_model("full_gimbal"))
    sc = Scenario(frequency_hz=0.9, amplitude=0.01, heading_deg=45.0)

    def once() -> None:
        prob.solve(sc, verify=True, n_starts=2)

    once()
    return _timed(once)


def elevation_synthesis(duration: float) -> dict[str, float]:
    """CPU seconds of the output elevation of a ``sea-simulate`` run of ``duration`` [s]
    (``--hs-m 0.03 --tz-s 1``, 20 s transient, 0.02 s output step): the direct sum the
    command used before against the inverse FFT it uses now, and their largest
    difference relative to the largest elevation."""
    import numpy as np

    from gimbalsym.harvest.matrix import sea_state_density
    from gimbalsym.harvest.timedomain import sea_of_cell

    _, spec = sea_state_density(np.ones(1), 0.03, 1.0, period_kind="tz",
                                spectrum="bretschneider")
    sea = sea_of_cell(spec, duration, seed=0)
    n = int(round((duration + 20.0) / 0.02)) + 1
    c0 = time.process_time()
    fft = sea.elevation_on_grid(0.0, 0.02, n)
    c1 = time.process_time()
    direct = sea.elevation(0.02 * np.arange(n))
    c2 = time.process_time()
    return {"components": int(sea.omega.size), "samples": n, "fft_cpu_s": c1 - c0,
            "direct_cpu_s": c2 - c1, "ratio": (c2 - c1) / max(c1 - c0, 1e-9),
            "max_rel_difference": float(np.max(np.abs(fft - direct)) / np.max(np.abs(direct)))}


def _run(argv: list[str], out: str, tree: Path, pycache: Path | None
         ) -> tuple[float, float, int]:
    """(wall s, CPU s, exit code) of one ``python -m gimbalsym`` process of ``tree``, its
    bytecode cached under ``pycache`` (module docstring: warm; ``None``: the caller's
    environment as it is)."""
    cmd = [sys.executable, "-m", "gimbalsym", *argv, "--out", out, "--no-progress"]
    env = {k: v for k, v in os.environ.items()
           if pycache is None or k != "PYTHONDONTWRITEBYTECODE"}
    env |= {"PYTHONPATH": str(tree), "GIMBALSYM_GENERATED_DIR": str(tree / "generated")}
    if pycache is not None:
        env["PYTHONPYCACHEPREFIX"] = str(pycache)
    t0 = time.perf_counter()
    # cwd: ``-m`` puts the working directory first on sys.path, before PYTHONPATH, so
    # from anywhere else the tree's own package would not be the one imported
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env=env, cwd=tree)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    return wall, usage.ru_utime + usage.ru_stime, proc.returncode


def _stats(values: list[float]) -> dict[str, float]:
    return {"min": min(values), "median": statistics.median(values), "max": max(values)}


def _kernel_in_child(name: str, quick: bool) -> tuple[float, float]:
    """The kernel in a fresh process (the same import and cache state as the command)."""
    code = (f"import sys; sys.path.insert(0, {str(ROOT / 'benchmarks')!r}); "
            f"import bench_commands as b; print(b.commands({quick!r})[{name!r}][1]())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    wall, cpu = out.stdout.strip().splitlines()[-1].strip("()").split(",")
    return float(wall), float(cpu)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--warmup", type=int, default=1)
    ap.add_argument("--only", nargs="*", default=None, metavar="NAME",
                    help="commands to time (none: only --elevation-s)")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--json", default=None)
    ap.add_argument("--tree", type=Path, default=ROOT,
                    help="source tree the commands run (a baseline checkout; default this "
                         "one); the kernels always run this tree")
    ap.add_argument("--baseline", type=Path, default=None, metavar="TREE",
                    help="also time each command in TREE, paired run by run, and print "
                         "this / baseline")
    ap.add_argument("--no-kernel", action="store_true", help="time the commands only")
    ap.add_argument("--no-bytecode-cache", action="store_true",
                    help="run the commands in the caller's environment as it is (with "
                         "PYTHONDONTWRITEBYTECODE=1: every module compiled each run)")
    ap.add_argument("--elevation-s", type=float, default=None, metavar="T",
                    help="also time the output elevation of a T-second run: direct sum "
                         "(before) against the inverse FFT (now)")
    a = ap.parse_args()
    if a.elevation_s is not None:
        e = elevation_synthesis(a.elevation_s)
        print(f"elevation of a {a.elevation_s:g} s run ({e['components']} components x "
              f"{e['samples']} samples): direct sum {e['direct_cpu_s']:.2f} s CPU, inverse "
              f"FFT {e['fft_cpu_s']:.3f} s ({e['ratio']:.0f}x), max difference "
              f"{e['max_rel_difference']:.1e} of the largest elevation")
    table = commands(a.quick)
    names = list(table) if a.only is None else a.only
    unknown = [n for n in names if n not in table]
    if unknown:
        raise SystemExit(f"bench_commands: unknown command {unknown}; valid: {list(table)}")
    load_start = os.getloadavg()[0]
    report: dict[str, dict] = {}
    for name in names:
        argv, _, simulated = table[name]
        walls, cpus, codes = [], [], []
        base_walls, base_cpus = [], []
        with tempfile.TemporaryDirectory() as tmp:
            # the full source path below it: the trees apart
            pycache = None if a.no_bytecode_cache else Path(tmp) / "pycache"
            for i in range(a.warmup + a.runs):
                wall, cpu, code = _run(argv, str(Path(tmp) / f"run{i}"), a.tree.resolve(),
                                       pycache)
                if a.baseline is not None:
                    bw, bc, _ = _run(argv, str(Path(tmp) / f"base{i}"),
                                     a.baseline.resolve(), pycache)
                if i >= a.warmup:
                    walls.append(wall)
                    cpus.append(cpu)
                    codes.append(code)
                    if a.baseline is not None:
                        base_walls.append(bw)
                        base_cpus.append(bc)
        row = {"command": "gimbalsym " + " ".join(argv) + " --out DIR --no-progress",
               "tree": str(a.tree), "wall_s": _stats(walls), "cpu_s": _stats(cpus),
               "exit_codes": codes}
        if a.baseline is not None:
            row |= {"baseline": str(a.baseline), "baseline_wall_s": _stats(base_walls),
                    "baseline_cpu_s": _stats(base_cpus),
                    "over_baseline_wall": statistics.median(walls) / statistics.median(base_walls),
                    "over_baseline_cpu": statistics.median(cpus) / statistics.median(base_cpus)}
        if simulated is not None:
            row["real_time_factor"] = simulated / statistics.median(walls)
            row["real_time_factor_cpu"] = simulated / statistics.median(cpus)
        w, c = row["wall_s"], row["cpu_s"]
        print(f"{name}: {row['command']}  [{a.tree}]")
        print(f"  wall {w['median']:.2f} s (min {w['min']:.2f}, max {w['max']:.2f}), "
              f"CPU {c['median']:.2f} s (min {c['min']:.2f}, max {c['max']:.2f}), "
              f"exit {codes}" + (f"; real time x{row['real_time_factor']:.0f}"
                                 if simulated else ""))
        if a.baseline is not None:
            bw, bc = row["baseline_wall_s"], row["baseline_cpu_s"]
            print(f"  baseline [{a.baseline}]: wall {bw['median']:.2f} s, CPU "
                  f"{bc['median']:.2f} s; this / baseline {row['over_baseline_wall']:.2f} "
                  f"wall, {row['over_baseline_cpu']:.2f} CPU")
        if not a.no_kernel:
            kernel, kcpu = _kernel_in_child(name, a.quick)
            row |= {"kernel_wall_s": kernel, "kernel_cpu_s": kcpu,
                    "command_over_kernel_wall": statistics.median(walls) / kernel,
                    "command_over_kernel_cpu": statistics.median(cpus) / kcpu}
            if simulated is not None:
                row["kernel_real_time_factor"] = simulated / kernel
            print(f"  kernel {kernel:.2f} s wall, {kcpu:.2f} s CPU; command / kernel "
                  f"{row['command_over_kernel_wall']:.2f} wall, "
                  f"{row['command_over_kernel_cpu']:.2f} CPU"
                  + (f" (kernel real time x{row['kernel_real_time_factor']:.0f})"
                     if simulated else ""))
        report[name] = row
    load = os.getloadavg()[0]
    print(f"load average {load_start:.1f} at the start, {load:.1f} at the end on "
          f"{os.cpu_count()} cores (a loaded machine inflates wall times; quote the ratios)")
    if a.json:
        Path(a.json).write_text(json.dumps(report | {"load_average": load,
                                                     "load_average_start": load_start},
                                           indent=1))


if __name__ == "__main__":
    main()
