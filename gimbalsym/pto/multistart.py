"""The PTO NLP's multi-start rule: a fixed set of starts, the best *stable* optimum.

Near resonance the nonlinear harvester has coexisting periodic orbits and the PTO NLP
has several local optima, some on unstable orbits (not steady states a device can run
in).  Which one a single IPOPT run reaches can hinge on round-off: measured on
``full_gimbal`` at 0.9 Hz, 45 deg, 10 mm, scaling the default start by ``1 + 1e-12``
moves one run from an interior optimum (0.10257 W, unstable) to ``c_theta = 0``
(0.10453 W, stable).  The answer therefore never rests on one run:

1. **Base starts** - the initial design scaled by the first ``n_starts`` factors of
   :data:`START_FACTORS`, each from its linear-response orbit.  Their successful
   optima form the pool; an optimum equal to one already in it (same design and power,
   :func:`same_optimum`) is dropped.
2. **Stability, best first** - the pool's most powerful unverified optimum is
   re-simulated by CVODES shooting (:func:`gimbalsym.pto.shooting.verify_orbits`) and
   classified by its Floquet multipliers (all ``|mu| < 1 - 1e-6``: stable).
3. **Symmetry-breaking restarts** - an unstable optimum gives two more starts: its
   orbit kicked along the unstable Floquet direction (the monodromy eigenvector of the
   largest multiplier, scaled to :data:`KICK_SIZE` of the largest swing, both signs)
   and left to evolve as the device would (:func:`kick_periods` periods of CVODES),
   then the NLP from that motion at the same design.  Restarts of restarts go
   :data:`MAX_KICK_DEPTH` deep.
4. Steps 2-3 repeat until no unverified optimum beats the best stable one, which is
   returned; powers within :data:`TIE_RTOL` count as equal and the earlier start wins.
5. While no optimum in the pool is stable, the next base start of
   :data:`START_FACTORS` is added (a stable optimum can be a lower local maximum that
   IPOPT never reaches from an unstable one: kicked, it climbs back).  If none is
   stable after the whole list, the most powerful optimum is returned, untrusted,
   saying so.

Every step is a deterministic function of the pool, so the answer is the best stable
optimum among the local optima the documented starts reach, not the one a run's
round-off happens to favour.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future
from dataclasses import replace
from typing import Any

import numpy as np

from ..linear.floquet import settled_trajectory
from .result import PTOOptimum
from .shooting import verify_orbits

__all__ = ["KICK_SIZE", "MAX_KICK_DEPTH", "START_FACTORS", "TIE_RTOL", "best_stable",
           "best_power", "kick_periods", "kick_starts", "same_optimum"]

START_FACTORS = (2.0, 10.0, 0.5, 1.0, 0.1, 3.0)
"""Base starts: the initial design's PTO variables scaled by these factors, in this
order (``n_starts`` takes the first ones).  The first two are heavily damped: there the
periodic orbit is unique (no coexisting branches) and the linear response a good
guess.  Measured on ``full_gimbal`` at 0.9 Hz, 45 deg, 10 mm with the start scaled by
``1 +- 1e-12``: x 2 and x 10 reach the same optimum in the same 16 and 28 iterations,
while x 1, x 3 and x 4 reach one of three optima in 25-115 iterations."""

KICK_SIZE = 0.1
"""Kick along the unstable Floquet direction, relative to the largest swing [-]."""

MAX_KICK_DEPTH = 2
"""Generations of symmetry-breaking restarts (a restart's unstable optimum kicks once
more, no further)."""

TIE_RTOL = 1e-9
"""Powers within this relative difference are equal (the earlier start wins)."""

_SAME_POWER_RTOL = 1e-7
_SAME_DESIGN_RTOL = 1e-5
_SETTLE_PERIODS = 10
_MAX_KICK_PERIODS = 60


def same_optimum(a: PTOOptimum, b: PTOOptimum) -> bool:
    """Whether two optima are one (design within 1e-5 relative of the bound range and
    power within 1e-7 relative): mirror-image orbits of a symmetric problem count as
    one."""
    if abs(a.power - b.power) > _SAME_POWER_RTOL * max(abs(a.power), abs(b.power), 1e-300):
        return False
    for name, (lo, hi) in a.design_bounds.items():
        span = hi - lo if math.isfinite(hi - lo) else max(abs(a.design[name]), 1.0)
        if abs(a.design[name] - b.design[name]) > _SAME_DESIGN_RTOL * span:
            return False
    return True


def _first_best(results: list[PTOOptimum]) -> int:
    """Index of the most powerful result; within :data:`TIE_RTOL` the earliest."""
    top = max(r.power for r in results)
    return min(i for i, r in enumerate(results) if r.power >= top - TIE_RTOL * abs(top))


def best_power(results: list[PTOOptimum]) -> PTOOptimum:
    """The most powerful successful result (else the first), earliest on a tie."""
    ok = [r for r in results if r.success]
    return ok[_first_best(ok)] if ok else results[0]


def kick_periods(radius: float) -> int:
    """CVODES periods after a kick: long enough for a growth ``1 / KICK_SIZE`` at the
    spectral radius ``radius`` plus 10 to settle, at most 60."""
    grow = math.log(1.0 / KICK_SIZE) / math.log(max(radius, 1.0 + 1e-3))
    return int(min(_MAX_KICK_PERIODS, _SETTLE_PERIODS + math.ceil(grow)))


def kick_starts(problem: Any, result: PTOOptimum, orbits: tuple[Any, ...]) -> list[np.ndarray]:
    """NLP starts from an unstable optimum: each scenario's orbit kicked along ``+-`` its
    unstable Floquet direction, evolved by CVODES, sampled at the collocation points;
    the design is the optimum's."""
    from scipy.interpolate import CubicSpline

    tr, m = problem.transcription, problem.model
    p = np.array(result.parameters)
    design = np.array([result.design[n] for n in problem.design_names])
    starts = []
    for sign in (1.0, -1.0):
        xs = []
        for sc, orb, x_col in zip(result.scenarios, orbits, result.x):
            mu, vecs = np.linalg.eig(orb.monodromy)
            v = vecs[:, int(np.argmax(np.abs(mu)))]
            v = v.real if np.abs(v.real).max() >= np.abs(v.imag).max() else v.imag
            # a fixed sign convention (eigenvectors come with an arbitrary one)
            v = v * np.sign(v[int(np.argmax(np.abs(v)))])
            amp = max(float(np.abs(np.asarray(x_col)[:, :m.n_q]).max()), 1e-3)
            kick = sign * KICK_SIZE * amp * v / max(float(np.abs(v[:m.n_q]).max()), 1e-300)
            periods = kick_periods(orb.spectral_radius) if orb.spectral_radius > 1 else 0
            t, x = settled_trajectory(m, p, excitation=sc.excitation, periods=periods,
                                      x_start=orb.x0 + kick, n_grid=8 * tr.n_intervals)
            xs.append(CubicSpline(t, x, axis=0)(tr.times(sc)).T.ravel(order="F"))
        starts.append(np.concatenate([design, np.zeros(tr.n_slack), *xs]))
    return starts


def best_stable(problem: Any, scenarios: tuple[Any, ...], base: list[PTOOptimum], *,
                t0: float, progress: Callable[[str], None] | None = None,
                reserve: Iterator[Callable[[], PTOOptimum]] | None = None,
                checked_early: Sequence[tuple[PTOOptimum, Future]] = ()) -> PTOOptimum:
    """Steps 2-5 of the rule over the base starts' optima ``base`` (see the module);
    ``reserve`` yields the solves of the remaining base starts, in order.

    ``checked_early``: optima of ``base`` whose :func:`verify_orbits` was started ahead
    (on another thread) with its future; the rule reads the future when it comes to
    check that very optimum, so the checks, their order and the answer are those
    without it (a check the rule never reaches is left unread)."""

    say = progress or (lambda _msg: None)
    iters = sum(r.iterations for r in base)
    pool: list[PTOOptimum] = []
    depth: list[int] = []

    def add(r: PTOOptimum, level: int) -> None:
        if r.success and r.feasible and not any(same_optimum(r, q) for q in pool):
            pool.append(r)
            depth.append(level)

    for r in base:
        add(r, 0)
    n_base = len(base)
    checked: dict[int, PTOOptimum] = {}
    best: PTOOptimum | None = None
    while True:
        open_ = [i for i in range(len(pool)) if i not in checked
                 and (best is None or pool[i].power > best.power * (1 + TIE_RTOL))]
        if not open_ and best is None:  # step 5: the next base start, if any
            solve = next(reserve, None) if reserve is not None else None
            if solve is not None:
                r = solve()
                n_base += 1
                iters += r.iterations
                say(f"no stable optimum yet: base start {n_base}: {r.power:.6g} W, "
                    f"{r.iterations} iterations" + ("" if r.success else f" ({r.status})"))
                add(r, 0)
                continue
        if not open_:
            break
        i = open_[_first_best([pool[k] for k in open_])]
        say(f"checking the optimum {pool[i].power:.6g} W by CVODES shooting (Floquet "
            "stability) ...")
        ahead = next((f for r, f in checked_early if r is pool[i]), None)
        v, orbits = ahead.result() if ahead is not None else verify_orbits(problem, pool[i])
        checked[i] = v
        if v.stability == "stable":
            best = v
            continue
        if v.stability != "unstable" or depth[i] >= MAX_KICK_DEPTH:
            continue
        say(f"  unstable (|mu| = {v.spectral_radius:.4g}): two restarts kicked along the "
            "unstable Floquet direction ...")
        for w0 in kick_starts(problem, pool[i], orbits):
            r = problem._solve_once(scenarios, None, None, start=w0)
            iters += r.iterations
            say(f"  restart: {r.power:.6g} W, {r.iterations} iterations"
                + ("" if r.success else f" ({r.status})"))
            add(r, depth[i] + 1)
    elapsed = time.perf_counter() - t0
    if best is not None:
        return replace(best, iterations=iters, solve_time=elapsed)
    if not checked:
        return replace(best_power(base), iterations=iters, solve_time=elapsed)
    top = checked[min(checked, key=lambda k: (-pool[k].power, k))]
    why = "; ".join([*([top.untrusted_reason] if top.untrusted_reason else [
        f"the optimal periodic orbit is {str(top.stability).upper()}"]),
        f"none of the {len(pool)} local optima found from the {n_base} base start(s) and "
        "their Floquet restarts is on a stable orbit"])
    return replace(top, iterations=iters, solve_time=elapsed, untrusted_reason=why)
