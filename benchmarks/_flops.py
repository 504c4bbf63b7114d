"""Single-core operation-count limit of a compiled run (shared by the benchmarks).

``limit_seconds = operations / rate``: ``operations`` is CasADi's instruction count of
the compiled step (:func:`gimbalsym.simulation.rk4_step.step_operations`) times the
number of steps; ``rate`` [operations/s] is measured here, in the same run, on a
reference of the same kind of code: a seeded random straight-line SX graph (``+ - *``
on operands from a sliding window, one ``sin``/``tanh`` per 25 operations, as in the
models' right-hand sides) compiled with the library's compiler flags and evaluated on
one core.  The ratio ``wall / limit`` says how far a run is from what one core does
with that many scalar operations (memory traffic, call overhead, threads under load).
"""

from __future__ import annotations

import time

import casadi as ca
import numpy as np


def reference_rate(n_ops: int = 20000, repeats: int = 200, seed: int = 0) -> dict:
    """Measured single-core rate [operations/s] of compiled straight-line scalar code."""
    from gimbalsym.numeric.compile import compile_functions

    rng = np.random.default_rng(seed)
    x = ca.SX.sym("x", 16)
    nodes = [x[i] for i in range(16)]
    for k in range(n_ops):
        a, b = (nodes[-1 - int(rng.integers(0, min(64, len(nodes))))] for _ in range(2))
        if k % 25 == 24:
            nodes.append(ca.sin(a) if k % 50 == 24 else ca.tanh(a))
        else:
            op = int(rng.integers(0, 3))
            nodes.append(a + b if op == 0 else a - b if op == 1 else 0.999 * a * b)
    f = ca.Function("ref", [x], [ca.vertcat(*nodes[-16:])])
    fc = compile_functions({"ref": f}, "flop_reference")[0]["ref"]
    count = int(f.n_instructions())
    rep = fc.map(repeats, "serial")
    arg = np.tile(np.linspace(0.1, 0.9, 16)[:, None], (1, repeats))
    best = np.inf
    for _ in range(7):
        t0 = time.perf_counter()
        rep(arg)
        best = min(best, time.perf_counter() - t0)
    return {"operations_per_s": count * repeats / best, "reference_operations": count}


def limit(operations: float, rate: dict) -> float:
    """Seconds one core needs for ``operations`` at the reference rate."""
    return float(operations) / rate["operations_per_s"]
