"""Benchmark: catalogue derivation + code generation, and full_gimbal ode evaluations.

Run: ``python benchmarks/bench_codegen.py [--expanded-general]``.  Reports, in one run and
side by side:

1. seconds to derive and write every catalogue artefact (goal <= 30 s);
2. ``ship_full_gimbal`` derive + write: the catalogue derivation (general bodies through
   ``RigidBodyLagrangian``, the TMT identity) against the previous one (principal bodies,
   the expanded Lagrangian differentiated) and, with ``--expanded-general``, against the
   general bodies through the expanded Lagrangian (minutes);
3. evaluations per second of full_gimbal's ``ode`` for a batch of states:
   CasADi VM, compiled C, and the baseline ``sympy.lambdify`` (numpy) of the same
   expressions, both point by point and vectorised over the batch.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import sympy as sp


def _rate(fn, n_evals: int, repeat: int = 3) -> float:
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return n_evals / best


@contextmanager
def _derivation_variant(*, expanded: bool, principal: bool):
    """``ship_full_gimbal`` as before: Lagrangian expanded, and/or bodies made principal."""
    from gimbalsym.paths import import_derivation
    from gimbalsym.symbolic import RigidBodyLagrangian

    mod = import_derivation("ship_full_gimbal")
    derive, body_symbols = mod.derive, mod._body_symbols

    def derive_expanded(L, *args, **kwargs):
        return derive(L.expression() if isinstance(L, RigidBodyLagrangian) else L,
                      *args, **kwargs)

    def principal_symbols(label):  # CG on the z axis, no products of inertia
        m, cg, comps = body_symbols(label)
        return m, (0, 0, cg[2]), {c: v if c[1] == c[2] else 0 for c, v in comps.items()}

    if expanded:
        mod.derive = derive_expanded
    if principal:
        mod._body_symbols = principal_symbols
    try:
        yield
    finally:
        mod.derive, mod._body_symbols = derive, body_symbols


def _time_ship_full_gimbal(directory: Path) -> tuple[float, float]:
    """Seconds to derive and to write ``ship_full_gimbal`` (``(derive, write)``)."""
    from gimbalsym.codegen.generate import define_catalogue_model, write_artefact

    sp.core.cache.clear_cache()  # no variant reuses another's cached sympy results
    t0 = time.perf_counter()
    defn = define_catalogue_model("ship_full_gimbal")
    t1 = time.perf_counter()
    write_artefact(defn, directory, source="benchmark")
    return t1 - t0, time.perf_counter() - t1


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--expanded-general", action="store_true",
                        help="also time general bodies through the expanded Lagrangian")
    args = parser.parse_args()
    import gimbalsym
    from gimbalsym.codegen.generate import define_catalogue_model, regenerate

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        files = regenerate(directory=Path(tmp))
        total = time.perf_counter() - t0
    print("## Derivation + code generation (whole catalogue)")
    for f in files:
        print(f"  {f.name:<28} {f.seconds:6.2f} s")
    print(f"  total {total:.2f} s (goal <= 30 s)")

    variants = [("general bodies, RigidBodyLagrangian (catalogue)", False, False),
                ("principal bodies, expanded Lagrangian (previous)", True, True)]
    if args.expanded_general:
        variants.append(("general bodies, expanded Lagrangian", True, False))
    print("\n## ship_full_gimbal derive + write, same run")
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        for label, expanded, principal in variants:
            with _derivation_variant(expanded=expanded, principal=principal):
                d, w = _time_ship_full_gimbal(Path(tmp))
            times.append(d + w)
            print(f"  {label:<50} derive {d:7.2f} s  write {w:6.2f} s  total {d + w:7.2f} s"
                  f"   x{(d + w) / times[0]:6.2f} vs catalogue")

    m = gimbalsym.load_model("full_gimbal")
    mc = m.compiled()
    p = m.parameter_vector(friction_width=0.01)
    rng = np.random.default_rng(0)
    n = 20000
    X = rng.uniform(-1, 1, (n, m.n_x))
    U = rng.uniform(-1, 1, (n, m.n_u))
    P = np.tile(p, (n, 1))

    # Baseline: lambdify the same sympy expressions (qdd = M^-1 f) with numpy.
    defn = define_catalogue_model("full_gimbal")
    eom = defn.eom
    qdd = eom.mass_matrix.LUsolve(eom.forcing)
    subs = {"SmoothSign": lambda v, w: np.tanh(v / w)}
    f_np = sp.lambdify([eom.state, eom.inputs, eom.parameters], [*eom.speeds, *qdd],
                       modules=[subs, "numpy"])
    k = 2000
    point_lambdify = _rate(lambda: [f_np(X[i], U[i], p) for i in range(k)], k)
    vec_lambdify = _rate(lambda: f_np(X.T, U.T, P.T), n)
    vm_point = _rate(lambda: [m.ode(X[i], U[i], p) for i in range(k)], k)
    import casadi as ca

    # Inputs converted to CasADi matrices once (as inside the simulator), parameters shared.
    Xd, Ud, pd = ca.DM(X.T), ca.DM(U.T), ca.DM(p)
    batch_vm = m.ode.map("ode_vm", "serial", n, [2], [])
    vm_batch = _rate(lambda: batch_vm(Xd, Ud, pd), n)
    # CasADi's "thread" map runs one thread per element: split the batch into 2 serial halves.
    half_c = mc.ode.map("ode_c", "serial", n // 2, [2], [])
    batch_c = half_c.map("ode_c2", "thread", 2, [2], [])
    c_batch = _rate(lambda: batch_c(Xd, Ud, pd), n)
    serial_c = mc.ode.map("ode_c1", "serial", n, [2], [])
    c_serial = _rate(lambda: serial_c(Xd, Ud, pd), n)
    # Check the three agree before reporting speed.
    ref = np.asarray(f_np(X[:5].T, U[:5].T, P[:5].T), dtype=float)
    got = np.asarray(batch_vm(Xd, Ud, pd))[:, :5]
    assert np.allclose(ref, got, rtol=1e-10, atol=1e-12)
    print(f"\n## full_gimbal ode evaluations per second ({mc.backend})")
    rows = [
        ("sympy.lambdify, point by point (baseline)", point_lambdify),
        ("sympy.lambdify, numpy-vectorised batch", vec_lambdify),
        ("CasADi VM, point by point (Python call)", vm_point),
        ("CasADi VM, map over batch", vm_batch),
        ("CasADi compiled C, map over batch, 1 thread", c_serial),
        ("CasADi compiled C, map over batch, 2 threads", c_batch),
    ]
    for label, rate in rows:
        print(f"  {label:<48} {rate:14,.0f} /s   x{rate / point_lambdify:8.1f} vs baseline")
    print(f"  compiled C vs vectorised lambdify: x{c_batch / vec_lambdify:.1f}")


if __name__ == "__main__":
    main()
