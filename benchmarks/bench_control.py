"""PTO control (issue 21): one periodic optimal-control solve against today's damper solve.

Run: ``python benchmarks/bench_control.py [--repeats 3] [--skip-cli] [--mpc-only]``.

Reports, on ``full_gimbal`` at the thesis's Chapter 5 point (0.9 Hz, 45 deg, 10 mm), in
one process and interleaved (warm solver caches):

* the kernel: one IPOPT solve of the free periodic torque (``ControlProblem(controller=
  "optimal")``, reactive flow, prototype generator and limits, ``n_starts=1``, no
  time-domain check) against the baseline, one solve of today's constant damping
  (``PTOProblem(pto="linear")``, the prototype's limits, ``n_starts=1``,
  ``verify=False``): median wall and CPU time and their ratio, with the NLP build
  (symbolic transcription + solver set-up or cache load) separately;
* the command a user types, each run a fresh process: ``gimbalsym optimise-pto ...
  --control reactive`` (the controller, the damper reference and both time-domain
  checks) against ``gimbalsym optimise-pto ...`` (today's default: 2 starts and the
  Floquet check).

* the MPC (``--mpc-only`` for this part alone): the compiled QP MPC
  (:func:`gimbalsym.pto.mpc_qp.receding_horizon`) against the baseline, the IPOPT MPC
  (:func:`gimbalsym.pto.mpc.receding_horizon_nlp`), on the same realisation
  (driven_pendulum, white base acceleration 0.05 (m/s^2)^2 s/rad over 0.7-1.3 x the
  natural frequency, 8 components; prototype generator, 0.9 N m, 60 deg; horizon 3 s;
  one repeat period, end to end with the set-up), then the QP MPC on a 3-hour sea of the
  same spectrum (1000 components) - the real-time factor the issue asks >= 100 of.

Timings depend on machine load: compare the ratio of interleaved medians, not seconds.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

_POINT = ["optimise-pto", "--model", "full_gimbal", "--freq-hz", "0.9", "--base-angle-deg",
          "45", "--amplitude-m", "0.01", "--no-progress"]


def _timed(fn):
    w0, c0 = time.perf_counter(), time.process_time()
    out = fn()
    return time.perf_counter() - w0, time.process_time() - c0, out


def kernel(repeats: int) -> None:
    import gimbalsym
    from gimbalsym.pto import PTOProblem, Scenario
    from gimbalsym.pto.control import ControlLimits, Generator
    from gimbalsym.pto.control_nlp import ControlProblem

    m = gimbalsym.load_model("full_gimbal")
    sc = Scenario(frequency_hz=0.9, amplitude=0.01, heading_deg=45.0)
    lim = ControlLimits(max_torque=0.9, max_angle=math.radians(60.0),
                        max_speed=7160 * 2 * math.pi / 60 / 43.56)
    bw, _, base = _timed(lambda: PTOProblem(m))
    cw, _, ctrl = _timed(lambda: ControlProblem(m, controller="optimal", limits=lim,
                                                generator=Generator.from_datasheet()))
    base.solve(sc, n_starts=1)  # warm-up: solver built or loaded from the cache
    ctrl.solve(sc, n_starts=1, verify=False)
    print(f"NLP build (transcription): damping {bw:.2f} s, optimal control {cw:.2f} s")
    rows = {"damping": [], "optimal": []}
    for _ in range(repeats):
        for name, fn in (("damping", lambda: base.solve(sc, n_starts=1)),
                         ("optimal", lambda: ctrl.solve(sc, n_starts=1, verify=False))):
            w, c, r = _timed(fn)
            power = r.power if name == "damping" else r.net_power
            rows[name].append((w, c, r.iterations, power))
    for name, rs in rows.items():
        print(f"{name:8s} solve: median wall {statistics.median(x[0] for x in rs):.3f} s, "
              f"CPU {statistics.median(x[1] for x in rs):.3f} s, {rs[0][2]} iterations, "
              f"{rs[0][3]:.6g} W")
    ratio = (statistics.median(x[0] for x in rows["optimal"])
             / statistics.median(x[0] for x in rows["damping"]))
    cpu = (statistics.median(x[1] for x in rows["optimal"])
           / statistics.median(x[1] for x in rows["damping"]))
    print(f"optimal control / damping: wall x {ratio:.2f}, CPU x {cpu:.2f}")


def command(repeats: int) -> None:
    runs = {"damping": _POINT, "reactive": [*_POINT, "--control", "reactive"]}
    res = {k: [] for k in runs}
    for args in runs.values():  # warm-up (solver caches)
        subprocess.run([sys.executable, "-m", "gimbalsym", *args], capture_output=True)
    for _ in range(repeats):
        for name, args in runs.items():
            t0 = time.perf_counter()
            r0 = os.times()
            p = subprocess.run([sys.executable, "-m", "gimbalsym", *args], capture_output=True)
            r1 = os.times()
            res[name].append((time.perf_counter() - t0, (r1.children_user - r0.children_user)
                              + (r1.children_system - r0.children_system), p.returncode))
    for name, rs in res.items():
        print(f"gimbalsym optimise-pto ({name}): median wall "
              f"{statistics.median(x[0] for x in rs):.2f} s, CPU "
              f"{statistics.median(x[1] for x in rs):.2f} s, exit codes {[x[2] for x in rs]}")
    med = {k: [statistics.median(x[i] for x in rs) for i in (0, 1)] for k, rs in res.items()}
    print(f"command ratio (reactive / damping): wall x "
          f"{med['reactive'][0] / med['damping'][0]:.2f}, CPU x "
          f"{med['reactive'][1] / med['damping'][1]:.2f}")


def mpc() -> None:
    import numpy as np

    import gimbalsym
    from gimbalsym.pto.control import ControlLimits, Generator
    from gimbalsym.pto.mpc import receding_horizon_nlp
    from gimbalsym.pto.mpc_qp import receding_horizon
    from gimbalsym.pto.spectral import random_phase_realisation

    m = gimbalsym.load_model("driven_pendulum")
    wn = 2 * math.pi * 0.914
    gen = Generator.from_datasheet()
    lim = ControlLimits(max_torque=0.9, max_angle=math.radians(60.0))

    def sea(n):
        return random_phase_realisation(lambda w: np.full_like(w, 0.05), omega_min=0.7 * wn,
                                        omega_max=1.3 * wn, n_components=n,
                                        seed=1).excitation()
    exc = sea(8)
    T = exc.period_s
    runs = {"IPOPT MPC (baseline)": lambda: receding_horizon_nlp(
                m, exc, horizon_s=3.0, step_s=T / 97, duration_s=T, limits=lim, generator=gen),
            "QP MPC": lambda: receding_horizon(m, exc, horizon_s=3.0, step_s=0.1,
                                               duration_s=T, limits=lim, generator=gen)}
    walls = {}
    for name, fn in runs.items():
        w, c, r = _timed(fn)
        walls[name] = w
        print(f"{name:22s}: {T:.1f} s simulated in {w:.2f} s wall ({c:.2f} s CPU): "
              f"{T / w:.1f} x real time; net {r.net_power:.4g} W, "
              f"{r.solves} solves, step {r.step_s:.3f} s")
    print(f"QP MPC / IPOPT MPC speed-up (wall, same sea and horizon): x "
          f"{walls['IPOPT MPC (baseline)'] / walls['QP MPC']:.0f}")
    long = sea(1000)
    w, c, r = _timed(lambda: receding_horizon(m, long, horizon_s=3.0, step_s=0.1,
                                              duration_s=3 * 3600.0, limits=lim,
                                              generator=gen))
    print(f"QP MPC, 3-hour sea (1000 components, repeat {long.period_s:.0f} s): {w:.1f} s "
          f"wall, {c:.1f} s CPU: {3 * 3600 / w:.0f} x real time (wall), "
          f"{3 * 3600 / c:.0f} x (CPU); QP solved at {r.solves} of {len(r.t)} steps; "
          f"net {r.net_power:.4g} W, back {r.power_back:.4g} W")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--skip-cli", action="store_true")
    ap.add_argument("--mpc-only", action="store_true")
    a = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    mpc()
    if a.mpc_only:
        return
    kernel(a.repeats)
    if not a.skip_cli:
        command(a.repeats)


if __name__ == "__main__":
    main()
