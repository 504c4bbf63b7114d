"""The 3-hour coupled irregular-sea run of ``bench_irregular.py`` from two source trees.

The unit of work of ``benchmarks/bench_irregular.py`` (``ship_full_gimbal`` + Cummins
memory, Capytaine coarse panels, H_s 0.04 m, T_z 1.2 s, 150 deg, Table 5.1 Coulomb
friction, ``coupled_run`` at each tree's converged setting: ``rk4-coulomb`` at 0.05 s x 2
where the tree has it, else classical RK4 at 0.05 s x 5) run in a subprocess per tree,
alternating ``--repeats`` times: operations per right-hand side (CasADi instruction
count, load independent), wall and process CPU time, real-time factor,
the single-core operation limit (``_flops.py``) and the mean PTO power, with the ratios
this tree / baseline.  The baseline is another source tree (``git archive`` of the
previous commit) with its own ``--baseline-cache``.  The machine is shared: the CPU
time is what a free core would take; read the ratios.

    python benchmarks/bench_irregular_trees.py --baseline-src /tmp/base [--duration-s 10800]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _one(duration: float, out: str) -> None:
    """Run ``coupled_run`` in this process (the tree on ``PYTHONPATH``)."""
    sys.path.insert(0, str(HERE))
    import _flops
    import bench_irregular as bi

    from gimbalsym.paths import cache_dir

    hydro, memory = bi._setup(str(cache_dir() / "hydro"))
    rate = _flops.reference_rate()
    res = bi.coupled_run(hydro, memory, duration, rate=rate)  # the tree's own setting
    Path(out).write_text(json.dumps(res), encoding="utf-8")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline-src", required=False, metavar="DIR")
    ap.add_argument("--baseline-cache", default=None, metavar="DIR")
    ap.add_argument("--duration-s", type=float, default=10800.0)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--one", default=None, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.one:
        _one(a.duration_s, a.one)
        return
    trees = {"baseline": (a.baseline_src, a.baseline_cache), "this tree": (str(HERE.parent),
                                                                         None)}
    best: dict[str, dict] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.repeats):
            for label, (src, cache) in trees.items():
                out = os.path.join(tmp, f"{r}{label[0]}.json")
                env = os.environ | {"PYTHONPATH": src}
                if cache:
                    env["GIMBALSYM_CACHE_DIR"] = cache
                subprocess.run([sys.executable, __file__, "--duration-s", str(a.duration_s),
                                "--one", out], check=True, env=env)
                res = json.loads(Path(out).read_text(encoding="utf-8"))
                print(f"{label:9s} run {r}: {res.get('scheme', 'rk4')} x {res['substeps']}"
                      f" (refined {res.get('refined_fraction', 0.0):.3f}), "
                      f"{res['rhs_operations']} ops/RHS, wall "
                      f"{res['wall_s']:.2f} s, cpu {res['cpu_s']:.2f} s, "
                      f"{res['real_time_factor_cpu']:.0f}x real time (cpu), limit "
                      f"{res['single_core_limit_s']:.2f} s, cpu/limit "
                      f"{res['cpu_over_limit']:.2f}, P_pto {res['mean_pto_power_w']:.10g} W",
                      flush=True)
                if label not in best or res["cpu_s"] < best[label]["cpu_s"]:
                    best[label] = res
    b, t = best["baseline"], best["this tree"]
    print(f"ops per RHS {b['rhs_operations']} -> {t['rhs_operations']} "
          f"({b['rhs_operations'] / t['rhs_operations']:.2f}x fewer); best cpu "
          f"{b['cpu_s']:.2f} -> {t['cpu_s']:.2f} s ({b['cpu_s'] / t['cpu_s']:.2f}x); "
          f"real-time factor (cpu) {b['real_time_factor_cpu']:.0f}x -> "
          f"{t['real_time_factor_cpu']:.0f}x; mean PTO power relative difference "
          f"{abs(t['mean_pto_power_w'] / b['mean_pto_power_w'] - 1):.2e}")


if __name__ == "__main__":
    main()
