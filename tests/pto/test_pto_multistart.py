"""The PTO multi-start rule: the best *stable* optimum, whatever round-off does to a run."""

from __future__ import annotations

from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import replace

import numpy as np
import pytest

import gimbalsym
from gimbalsym.pto import PTOProblem, Scenario
from gimbalsym.pto.multistart import (
    KICK_SIZE,
    START_FACTORS,
    best_power,
    best_stable,
    kick_periods,
    same_optimum,
)
from gimbalsym.pto.shooting import prepare_orbits, verify_orbits

README_POINT = Scenario(frequency_hz=0.9, amplitude=0.01, heading_deg=45.0)


@pytest.fixture(scope="module")
def gimbal():
    return PTOProblem(gimbalsym.load_model("full_gimbal"))


@pytest.fixture(scope="module")
def readme_results(gimbal):
    """The README point from the default start scaled by 1, 1 + 1e-12 and 1 - 1e-12."""
    d0 = dict(zip(gimbal.design_names, gimbal.initial_design()))
    return [gimbal.solve(README_POINT, initial={k: v * (1 + e) for k, v in d0.items()},
                         verify=True, n_starts=2) for e in (0.0, 1e-12, -1e-12)]


@pytest.mark.slow
def test_readme_point_is_the_stable_optimum_under_perturbed_starts(readme_results):
    """A 1e-12 change of the start used to move a single IPOPT run between three local
    optima (25-115 iterations); the rule's answer is the stable one every time."""
    first = readme_results[0]
    for r in readme_results:
        assert r.success and r.stability == "stable" and r.spectral_radius < 1 - 1e-3
        assert r.untrusted_reason is None
        # the verified orbit is the NLP's (independent discretisation)
        assert r.verified_power == pytest.approx(r.power, rel=1e-3)
        assert r.damping["theta_p"] == 0.0  # the stable optimum damps phi_p only
        assert r.power == pytest.approx(first.power, rel=1e-9)
        for k, v in first.design.items():
            assert r.design[k] == pytest.approx(v, rel=1e-6, abs=1e-9)
        assert r.iterations == first.iterations  # the same solves, the same paths


@pytest.mark.slow
def test_readme_optimum_beats_its_unstable_neighbours(gimbal, readme_results):
    """Every other local optimum the documented starts reach is less powerful or
    unstable: the answer is the best stable one (the rule's claim, checked directly)."""
    best = readme_results[0]
    for fac in START_FACTORS[:3]:
        r = gimbal.solve(README_POINT, initial=gimbal._scaled(None, fac / 2), verify=False)
        if same_optimum(r, best) or not r.success:
            continue
        v = gimbal.verify(r)
        assert v.power < best.power * (1 + 1e-9) or v.stability != "stable", (fac, v.power)


def test_same_optimum_and_ties(gimbal):
    """Same design and power are one optimum; the earlier of two equal powers wins."""
    r = gimbal.solve(README_POINT, verify=False, n_starts=1)
    twin = replace(r, power=r.power * (1 + 1e-10))
    other = replace(r, design={**r.design, "c_pto_phi_p": r.design["c_pto_phi_p"] + 0.01})
    assert same_optimum(r, twin) and not same_optimum(r, other)
    assert not same_optimum(r, replace(r, power=r.power * 1.01))
    assert best_power([twin, r]) is twin  # within TIE_RTOL: the first
    assert best_power([replace(r, power=r.power * 0.9), r]) is r


def test_kick_periods_grow_with_a_weaker_instability():
    """Long enough for the kick to grow by 1 / KICK_SIZE, bounded."""
    assert kick_periods(1.5) == 10 + int(np.ceil(np.log(1 / KICK_SIZE) / np.log(1.5)))
    assert kick_periods(1.05) > kick_periods(1.2) > kick_periods(2.0) >= 11
    assert kick_periods(1.0 + 1e-9) == 60


def test_a_check_on_another_thread_is_the_check_here(gimbal):
    """The first optimum's CVODES check runs on a worker thread while the next start's
    IPOPT solve runs here (``solve(verify=True)``): the same orbit, bit for bit, as the
    check made alone."""
    r = gimbal.solve(README_POINT, verify=False, n_starts=1)
    prepare_orbits(gimbal, r)
    with ThreadPoolExecutor(1) as ex:
        future = ex.submit(verify_orbits, gimbal, r)
        gimbal.solve(README_POINT, initial=gimbal._scaled(None, START_FACTORS[1]),
                     verify=False, n_starts=1)  # what the main thread does meanwhile
        early, early_orbits = future.result()
    alone, orbits = verify_orbits(gimbal, r)
    assert early.stability == alone.stability == "stable"
    assert early.verified_power == alone.verified_power  # bit for bit
    np.testing.assert_array_equal(early.multipliers, alone.multipliers)
    np.testing.assert_array_equal(early_orbits[0].x0, orbits[0].x0)


def test_the_rule_reads_an_early_check_only_for_its_own_optimum(gimbal):
    """``best_stable`` takes an early check when it checks that very optimum, and never
    reads one of another (a future that is never read cannot change the answer)."""
    r = gimbal.solve(README_POINT, verify=False, n_starts=1)
    marked = replace(verify_orbits(gimbal, r)[0], verified_power=-1.0)  # recognisable
    ours, other = Future(), Future()
    ours.set_result((marked, ()))
    other.set_exception(AssertionError("an early check of another optimum was read"))
    twin = replace(r)  # equal values, another object: its check is not r's
    out = best_stable(gimbal, (README_POINT,), [r], t0=0.0,
                      checked_early=[(twin, other), (r, ours)])
    assert out.stability == "stable" and out.verified_power == -1.0
    out = best_stable(gimbal, (README_POINT,), [r], t0=0.0, checked_early=[(twin, other)])
    assert out.verified_power == pytest.approx(r.power, rel=1e-3)  # checked here
