"""The delivered radiation memory is physical and bit-reproducible (issue 17 item 2, 18 item 5).

Reference: the kernel of the documented extension of the data - ``B(0) = 0``, linear between
the data, ``B_N (ω_N/ω)^4`` above the last frequency - integrated here independently of the
library (a trapezoid on a 0.005 rad/s grid to 20 ω_N), on a 10 ms grid over 0-20 s.
Data: the coarse Capytaine QM data of tests/conftest.py (A∞ solved) and the analytic strip
data (A∞ fitted), both through the harvest's ``harvest_memory`` (roll's lowest-frequency
damping viscous).
"""

from __future__ import annotations

import json
import os
import pickle
import subprocess
import sys
import textwrap
import warnings
from dataclasses import replace

import numpy as np
import pytest

from gimbalsym.harvest.timedomain import harvest_memory
from gimbalsym.hydro.passivity import check_grid

T = np.arange(0.0, 20.0 + 1e-9, 0.01)


def reference_kernel(omega, b, t):
    w = np.concatenate([[0.0], omega]) if omega[0] > 0 else np.asarray(omega)
    bb = np.concatenate([[0.0], b]) if omega[0] > 0 else np.asarray(b)
    dense = np.arange(0.0, 20.0 * w[-1], 0.005)
    bd = np.where(dense <= w[-1], np.interp(dense, w, bb),
                  bb[-1] * (w[-1] / np.maximum(dense, w[-1])) ** 4)
    out = np.empty(t.size)
    weights = np.gradient(dense) * bd  # trapezoid weights (uniform grid)
    weights[[0, -1]] *= 0.5
    for k in range(0, t.size, 100):  # chunks of (100 x 0.1 M)
        out[k:k + 100] = np.cos(np.outer(t[k:k + 100], dense)) @ weights
    return (2.0 / np.pi) * out


def _quiet(hydro):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return harvest_memory(hydro)


@pytest.fixture(scope="module", params=["capytaine", "analytic"])
def case(request, coarse_hydro):
    if request.param == "capytaine":
        hydro = coarse_hydro
    else:
        from gimbalsym.harvest.hydro_source import harvest_hydrodynamics, harvest_omega

        w = harvest_omega("analytic", omega_min=1.0, omega_max=None, n_omega=97)
        hydro = harvest_hydrodynamics("analytic", ship="hms_queen_mary_model", omega=w,
                                      heading_deg=[180.0])
    return hydro, _quiet(hydro)


def test_kernel_follows_the_data_consistent_kernel(case):
    hydro, memory = case
    early = T <= 0.25
    for p in memory.pairs:
        i, j = p.pair
        b = hydro.damping[:, i, j] - memory.viscous_damping[i, j]
        ref = reference_kernel(hydro.omega, b, T)
        got = p.realisation.kernel(T)
        err = np.linalg.norm(got - ref) / np.linalg.norm(ref)
        err_early = np.linalg.norm(got[early] - ref[early]) / np.linalg.norm(ref[early])
        # measured 0.15-0.21 % (was 120-211 % with the tail poles, K(0) 6-11x)
        assert err < 0.03 and err_early < 0.03, (p.name, err, err_early)
        assert abs(got[0] / ref[0] - 1.0) < 0.03, (p.name, got[0] / ref[0])
        # the reported kernel error is that of the delivered memory, on a fine grid
        assert abs(p.realisation.fit_error - err) < 0.01, (p.name, p.realisation.fit_error)
        # no invented damping above the data: at 50 rad/s about the tail's (measured
        # heave 0.66 kg/s against 0.60; was 114 kg/s)
        # Kramers-Kronig: the realised ω(A - A∞) = Im K̂ is the causal completion of the
        # data-consistent damping, -∫ K_data(t) sin ωt dt (measured <= 0.5 % of max |K̂|)
        w = hydro.omega
        kk = -np.trapezoid(ref[None, :] * np.sin(np.outer(w, T)), T, axis=1)
        k_hat = p.realisation.frequency_response(w)
        kk_err = np.max(np.abs(k_hat.imag - kk)) / np.max(np.abs(k_hat))
        assert kk_err < 0.02, (p.name, kk_err)
        tail = b[-1] * (hydro.omega[-1] / 50.0) ** 4
        b50 = float(p.realisation.damping([50.0])[0])
        assert b50 <= 1.5 * tail + 2e-3 * np.max(np.abs(b)), (p.name, b50, tail)


def test_damping_matrix_is_positive_semidefinite_from_zero_to_infinity(case):
    hydro, memory = case
    wn = float(hydro.omega[-1])
    grid = np.unique(np.concatenate(
        [np.geomspace(1e-3 * wn, 1e3 * wn, 40001), np.linspace(0.0, 3.0 * wn, 30001)]
        + [check_grid(wn, p.realisation, points=16000) for p in memory.pairs]))
    re = memory.frequency_response(grid).real
    sym = 0.5 * (re + np.swapaxes(re, 1, 2))
    assert float(np.min(np.linalg.eigvalsh(sym))) >= 0.0
    # the reported margin is of the same delivered memory (was -1.43 % beside +1e-6 per pair)
    assert memory.passivity_margin() >= 0.0
    for p in memory.pairs:
        if p.pair[0] == p.pair[1]:
            assert p.passivity is None or p.passivity.margin_after >= 0.0
    # omega -> infinity: B ~ -c a b / omega^2 + c a^3 b / omega^4, never negative
    for p in memory.pairs:
        r = p.realisation
        if p.pair[0] == p.pair[1]:
            lead = -r.c @ r.a @ r.b
            scale = np.abs(r.c) @ np.abs(r.a @ r.b)
            assert lead >= -1e-8 * scale or r.c @ r.a @ r.a @ r.a @ r.b > 0.0, p.name


def test_order_and_fastest_pole_keep_the_time_domain_step(case):
    _, memory = case
    lam = np.concatenate([np.linalg.eigvals(p.realisation.a) for p in memory.pairs])
    # RK4 is stable for |h lambda| < 2.78 on the real axis (2.83 on the imaginary one): the
    # CLI's 0.02 s x 2 substeps (h = 0.01 s) needs |lambda| < 278 /s; measured 18 /s
    assert float(np.max(np.abs(lam))) * 0.01 < 2.0
    assert memory.order <= 36  # measured 32 (Capytaine, was 42), 14 (analytic, was 18)
    assert memory.stable


def _bytes(memory) -> str:
    return "".join(np.ascontiguousarray(m, dtype=float).tobytes().hex()
                   for m in (*memory.matrices(), memory.added_mass_inf))


def test_fit_is_bit_reproducible_in_process_and_across_processes(case, tmp_path):
    hydro, fitted = case
    here = {_bytes(fitted)} | {_bytes(_quiet(hydro)) for _ in range(4)}  # 5 fits here
    assert len(here) == 1
    data = tmp_path / "hydro.pkl"
    data.write_bytes(pickle.dumps(hydro))
    script = textwrap.dedent(f"""
        import pickle, warnings, numpy as np
        from gimbalsym.harvest.timedomain import harvest_memory
        warnings.simplefilter("ignore")
        m = harvest_memory(pickle.load(open({str(data)!r}, "rb")))
        print("".join(np.ascontiguousarray(x, dtype=float).tobytes().hex()
                      for x in (*m.matrices(), m.added_mass_inf)))
    """)
    # one process with multi-threaded BLAS, one single-threaded (as a Dask worker's nanny
    # sets it, and tests/conftest.py for the suite): a BLAS product's bits depended on its
    # thread count for the analytic data
    blas = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
    multi = {k: str(max(2, os.cpu_count() or 1)) for k in blas}
    single = {k: "1" for k in blas}
    outs = {subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                           check=True, env=os.environ | extra).stdout.strip()
            for extra in (multi, single)}
    assert outs == here


def test_part_key_depends_on_the_inputs_not_on_the_fitted_floats(coarse_hydro):
    from gimbalsym.harvest.nonlinear_matrix import _record
    from gimbalsym.harvest.timedomain import TimeDomainSettings
    from gimbalsym.harvest.transfer import DEFAULT_PTO

    memory = _quiet(coarse_hydro)
    # the same inputs, the last bit of one residue different (as between two processes
    # before the fit was deterministic)
    p = memory.pairs[0]
    c = p.realisation.c.copy()
    c[0] = np.nextafter(c[0], np.inf)
    other = replace(memory, pairs=(replace(p, realisation=replace(p.realisation, c=c)),
                                   *memory.pairs[1:]))
    assert _bytes(other) != _bytes(memory)
    settings = TimeDomainSettings(seeds=(0, 1), duration_s=60.0, transient_s=20.0)
    args = ([(0.01, 1.0, 180.0)], settings, dict(DEFAULT_PTO), "tz", "bretschneider")
    one = json.dumps(_record("ship_gimbal_2dof", memory, *args), sort_keys=True)
    two = json.dumps(_record("ship_gimbal_2dof", other, *args), sort_keys=True)
    assert one == two
    # ... but a different input changes it
    looser = replace(memory, inputs=dict(memory.inputs) | {"tolerance": repr(1e-2)})
    assert json.dumps(_record("ship_gimbal_2dof", looser, *args), sort_keys=True) != one
