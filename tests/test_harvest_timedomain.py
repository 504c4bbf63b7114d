"""Nonlinear time-domain harvest in an irregular sea beside the linear estimate.

With the ship's coefficients frozen at the spectral peak in both, and the Coulomb
friction dropped in both, the nonlinear time mean over one repeat period must tend to the
linear discrete spectral sum as H_s -> 0, with a difference growing like H_s^2 (the
first nonlinear correction of the mean power is quartic in the amplitude).
"""

from __future__ import annotations

import pytest

from gimbalsym.errors import InputError
from gimbalsym.harvest import default_hydrodynamics
from gimbalsym.harvest.timedomain import compare_irregular

KW = {"tz": 1.0, "heading_deg": 135.0, "seed": 1, "n_components": 40,
      "omega_band": (2.0, 18.0)}


@pytest.fixture(scope="module")
def hydro():
    return default_hydrodynamics(omega_min=1.0, omega_max=25.0, n_omega=60)


def test_small_seas_equal_the_linear_estimate_and_the_difference_grows_like_hs2(hydro):
    small = compare_irregular("ship_gimbal_2dof", hydro, hs=0.002, **KW)
    assert abs(small.nonlinear_difference) < 5e-4
    assert small.linear_spectral == pytest.approx(small.linear_sum, rel=1e-2)
    a = compare_irregular("ship_gimbal_2dof", hydro, hs=0.01, **KW)
    b = compare_irregular("ship_gimbal_2dof", hydro, hs=0.03, **KW)
    assert b.nonlinear_difference < a.nonlinear_difference < 0  # saturation lowers the power
    assert b.nonlinear_difference / a.nonlinear_difference == pytest.approx(9.0, rel=0.15)


def test_coulomb_friction_takes_most_at_small_amplitude(hydro):
    c = compare_irregular("ship_gimbal_2dof", hydro, hs=0.002, coulomb=True, **KW)
    assert c.nonlinear_difference < -0.2


def test_a_seed_must_be_an_integer(hydro):
    with pytest.raises(InputError, match="seed"):
        compare_irregular("ship_gimbal_2dof", hydro, hs=0.01, **(KW | {"seed": 1.5}))
