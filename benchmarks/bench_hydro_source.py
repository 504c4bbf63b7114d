"""Benchmark: the cost of ``power-matrix --hydro-source`` (the default ``auto`` = Capytaine).

Run from the repository root::

    python benchmarks/bench_hydro_source.py            # 3 repeats of each
    python benchmarks/bench_hydro_source.py --repeats 1

Measured in one run, each the whole default command ``gimbalsym power-matrix
--no-progress`` (5 x 8 sea states, 97 transfer-function frequencies) in a fresh process:

1. baseline: ``--hydro-source analytic`` (strip theory, 1-25 rad/s);
2. ``--hydro-source capytaine`` with a cold hydro cache (a new ``GIMBALSYM_CACHE_DIR``:
   the BEM of 23 frequencies 1-12 rad/s and A_inf are solved);
3. the same with the warm cache (what every later run costs).

Reported: the median wall time of each and the ratios to the baseline.  Wall times on a
shared machine are pessimistic; the ratios are what to compare.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
COMMAND = [sys.executable, "-m", "gimbalsym", "power-matrix", "--no-progress"]


def _wall(extra: list[str], cache: Path) -> float:
    env = dict(os.environ, GIMBALSYM_CACHE_DIR=str(cache))
    t0 = time.perf_counter()
    subprocess.run([*COMMAND, *extra], cwd=REPO, env=env, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    times: dict[str, list[float]] = {"analytic": [], "capytaine cold": [],
                                     "capytaine warm": []}
    for _ in range(args.repeats):
        with tempfile.TemporaryDirectory() as tmp:
            cache = Path(tmp)
            times["analytic"].append(_wall(["--hydro-source", "analytic"], cache))
            times["capytaine cold"].append(_wall(["--hydro-source", "capytaine"], cache))
            times["capytaine warm"].append(_wall(["--hydro-source", "capytaine"], cache))
    base = statistics.median(times["analytic"])
    print(f"load average {os.getloadavg()[0]:.1f} (wall times pessimistic under load)")
    for name, ts in times.items():
        m = statistics.median(ts)
        print(f"  {name:15s} {m:6.2f} s (median of {len(ts)})  {m / base:5.2f}x analytic")


if __name__ == "__main__":
    main()
