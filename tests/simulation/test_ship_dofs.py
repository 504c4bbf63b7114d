"""The DOF set and horizontal restoring of a Chapter 6 run (gimbalsym.simulation.ship_dofs)."""

from __future__ import annotations

import math

import pytest

from gimbalsym.constants import G
from gimbalsym.errors import InputError
from gimbalsym.hydro.dof_sets import ALL_DOFS, DOFS
from gimbalsym.numeric.loader import load_model
from gimbalsym.ship.resistance import FRESH_WATER, holtrop_mennen, queen_mary_model_hull
from gimbalsym.ship.restoring import Mooring, TowPost
from gimbalsym.simulation.ship_dofs import check_dof_set, locked_dofs, restoring_parameters
from gimbalsym.simulation.ship_settings import ShipCampaignSettings, encounter_omegas


@pytest.fixture(scope="module")
def six():
    return load_model("ship_full_gimbal_6dof")


def test_dof_sets_and_restoring_rules():
    assert check_dof_set(("pitch", "heave", "roll"), "tow-post") == DOFS
    assert check_dof_set(ALL_DOFS, "mooring") == ALL_DOFS
    with pytest.raises(InputError, match="contain heave, roll and pitch"):
        check_dof_set(("surge", "heave", "pitch"), "tow-post")
    with pytest.raises(InputError, match="needs surge, sway or yaw"):
        check_dof_set(DOFS, "mooring")
    with pytest.raises(InputError, match="needs yaw"):
        check_dof_set(("surge", "heave", "roll", "pitch"), "autopilot")
    with pytest.raises(InputError, match="needs surge, sway or yaw"):
        ShipCampaignSettings(restoring="mooring")


def test_locks_and_restoring_parameters(six):
    assert locked_dofs(six, ("sway", "heave", "roll", "pitch", "yaw")) == ("x_s",)
    assert locked_dofs(six, ALL_DOFS) == ()
    assert locked_dofs(load_model("ship_full_gimbal"), DOFS) == ()
    with pytest.raises(InputError, match="run 'ship_full_gimbal'"):
        locked_dofs(six, DOFS)
    post = restoring_parameters(six, dofs=ALL_DOFS, restoring="tow-post", speed=0.0,
                                ship="hms_queen_mary_model")
    assert post == TowPost().springs() and post["x_r"] == 0.25
    moor = restoring_parameters(six, dofs=ALL_DOFS, restoring="mooring", speed=0.0,
                                ship="hms_queen_mary_model")
    assert moor == Mooring().springs()
    assert restoring_parameters(load_model("ship_full_gimbal"), dofs=DOFS,
                                restoring="tow-post", speed=0.5,
                                ship="hms_queen_mary_model") == {}
    with pytest.raises(InputError, match="rudder coordinate"):
        restoring_parameters(six, dofs=ALL_DOFS, restoring="autopilot", speed=0.0,
                             ship="hms_queen_mary_model")


def test_thrust_balances_the_resistance_under_way(six):
    """Surge free at 0.5 m/s: the thrust is the Holtrop resistance of the hull in the tank's
    fresh water, and its slope the surge damping (zero mean surge force)."""
    p = restoring_parameters(six, dofs=ALL_DOFS, restoring="tow-post", speed=0.5,
                             ship="hms_queen_mary_model")
    r = holtrop_mennen(queen_mary_model_hull(), 0.5, water=FRESH_WATER).total
    assert p["T_thrust"] == p["R_T"] == pytest.approx(r, rel=1e-12) and r > 0.0
    hi = holtrop_mennen(queen_mary_model_hull(), 0.505, water=FRESH_WATER).total
    lo = holtrop_mennen(queen_mary_model_hull(), 0.495, water=FRESH_WATER).total
    assert p["dR_dU"] == pytest.approx((hi - lo) / 0.01, rel=1e-9) and p["dR_dU"] > 0.0
    with pytest.raises(InputError, match="no hull form"):
        restoring_parameters(six, dofs=ALL_DOFS, restoring="tow-post", speed=0.5,
                             ship="reference")


def test_encounter_grid_and_step():
    """Under way the data's grid holds the encounter frequencies (head seas: omega +
    omega^2 U / g) and the step is checked on them."""
    s = ShipCampaignSettings(frequencies_hz=(0.7,), headings_deg=(180.0, 90.0), speed=0.5)
    w = 2 * math.pi * 0.7
    assert list(encounter_omegas(s)) == pytest.approx([w, w + w * w * 0.5 / G])
    with pytest.raises(InputError, match="too coarse"):
        ShipCampaignSettings(frequencies_hz=(1.2,), headings_deg=(180.0,), speed=1.5,
                             dt=0.05)  # omega_e = 16.2 rad/s: 7.8 steps per period
    ShipCampaignSettings(frequencies_hz=(1.2,), headings_deg=(180.0,), dt=0.05)  # at rest
