"""The DOF set and horizontal restoring of a Chapter 6 run (gimbalsym.simulation.ship_dofs)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gimbalsym.constants import G
from gimbalsym.errors import InputError
from gimbalsym.hydro.dof_sets import ALL_DOFS, DOFS
from gimbalsym.numeric.loader import load_model
from gimbalsym.ship.resistance import FRESH_WATER, holtrop_mennen, queen_mary_model_hull
from gimbalsym.ship.restoring import Autopilot, Mooring, TowPost
from gimbalsym.simulation.ship_autopilot import ensure_autopilot_model
from gimbalsym.simulation.ship_campaign import run_ship_campaign
from gimbalsym.simulation.ship_configs import run_spec
from gimbalsym.simulation.ship_dofs import (
    autopilot_spec,
    base_catalogue,
    check_dof_set,
    locked_dofs,
    restoring_parameters,
)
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


def test_autopilot_runs_the_composed_six_dof_model():
    """``restoring = 'autopilot'`` swaps a six-DOF model for its composed form with the
    rudder (cached user model); other restorings and the three-DOF models keep theirs."""
    bare = run_spec("ship_full_gimbal_6dof", "bare")
    assert bare.catalogue == "ship_6dof"
    assert autopilot_spec(bare, "mooring") == bare
    three = run_spec("ship_full_gimbal", "pto")
    assert autopilot_spec(three, "autopilot") == three
    ref = ensure_autopilot_model("ship_6dof")
    spec = autopilot_spec(bare, "autopilot")
    assert spec.catalogue == ref and base_catalogue(ref) == "ship_6dof"
    model = load_model(ref)
    assert model.name == "ship_6dof_autopilot"
    assert model.coordinates[-1] == "delta_r" and "N_delta" in model.parameters
    p = restoring_parameters(model, dofs=ALL_DOFS, restoring="autopilot", speed=0.0,
                             ship="hms_queen_mary_model")
    assert all(v == 0.0 for v in p.values()) and "k66_r" in p  # no springs or dampers


def test_autopilot_keeps_the_heading_in_oblique_seas():
    """The bare six-DOF ship at rest in bow-quartering regular waves (135 deg; six DOFs
    under way wait for the sway-yaw speed terms): with the autopilot's rudder the yaw
    stays bounded and its RMS is below the unrestrained ship's (the same model with no
    rudder moment, N_delta = 0) where the wave is slow enough for the rate-limited rudder
    (0.5 Hz); at 0.8 Hz the rudder runs at its rate limit, which it never exceeds (the
    servo is a first-order lag of r_max tanh(...)); the energy audit closes."""
    ensure_autopilot_model("ship_6dof")
    s = ShipCampaignSettings(frequencies_hz=(0.5, 0.8), headings_deg=(135.0,), duration=20.0,
                             window=10.0, dofs=ALL_DOFS, restoring="autopilot",
                             hydro_source="analytic", compiled=False)
    pilot = run_ship_campaign("ship_full_gimbal_6dof", "bare", settings=s, progress=False)
    free = run_ship_campaign("ship_full_gimbal_6dof", "bare", settings=s, progress=False,
                             parameters={"N_delta": 0.0})
    model = load_model(ensure_autopilot_model("ship_6dof"))
    r_max = model.parameter_dict(model.parameter_vector({}))["r_max_delta"]
    assert r_max == Autopilot().rate_limit
    rms = {k: ds["rms_psi_s"].sel(heading=135.0).values for k, ds in
           (("pilot", pilot), ("free", free))}
    assert rms["pilot"][0] < 0.9 * rms["free"][0]
    psi = np.abs(pilot["psi_s"].values)
    assert np.isfinite(psi).all() and psi.max() < 0.1  # bounded: a few degrees
    rate = np.abs(pilot["delta_r_dot"].sel(heading=135.0).values)
    assert rate.max() <= r_max * (1 + 1e-9)
    assert rate[1].max() > 0.95 * r_max  # 0.8 Hz: at the limit (the check can fail)
    for ds in (pilot, free):
        assert np.all(ds["energy_closure"].values < 1e-6)
        assert not ds["diverged"].values.any()
