"""``power-matrix`` and ``harvest`` take user models (issue 20, "done when").

The roll-hinge bob composed on the catalogue ship (``ship`` of
:mod:`tests.cli.test_user_models_commands`) runs through the linear ship-pendulum
transfer as the catalogue's ship models do, with its own PTO damping (no thesis default
on a user's hardware); the base-driven double compound pendulum is refused in one line
naming why.  Checks are physics: the linear power transfer equals the mean PTO power of
small-wave ``ship-simulate`` runs (an independent, nonlinear time-domain path), the
matrix scales as ``H_s^2``, a sea area's harvest is the power matrix of its
Froude-scaled sea state, and the time-domain matrix meets its linear limit.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from gimbalsym.cli import main
from gimbalsym.waves.sea_areas import sea_area
from tests.cli.test_user_models_commands import MODELS

GRID = ["--hydro-source", "analytic", "--n-omega", "49", "--omega-min", "1", "--omega-max",
        "25", "--no-progress", "--json"]
"""Analytic hydrodynamics on 1-25 rad/s in 0.5 rad/s steps (6 rad/s is on the grid)."""


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("own_harvesters")
    out = {}
    for name in ("ship", "compound"):
        out[name] = folder / f"{name}.py"
        out[name].write_text(MODELS[name], encoding="utf-8")
    return out


def _json(argv: list[str], capsys, code: int = 0) -> dict:
    got = main(argv)
    out, err = capsys.readouterr()
    assert got == code, err
    return json.loads(out)


def test_power_matrix_of_a_composed_model_is_its_small_wave_simulated_power(
        files, tmp_path, capsys):
    doc = _json(["power-matrix", "--model", str(files["ship"]), "--wave-heading-deg", "165",
                 "--hs-m", "0.02", "0.04", "--tz-s", "1.0", "1.5", "--out", str(tmp_path),
                 *GRID], capsys)
    assert doc["model"] == "roll_bob_ship"
    assert doc["model_reference"] == f"{files['ship']}:define"
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "power_matrix_roll_bob_ship.nc", "power_matrix_roll_bob_ship.png"]
    p = np.array(doc["power_w"])
    assert np.all(p > 0.0)
    np.testing.assert_allclose(p[1] / p[0], 4.0, rtol=1e-12)  # linear: E[P] ~ H_s^2
    # P_1(omega) of the file = the PTO power of a regular wave of small amplitude zeta_a
    # over zeta_a^2, simulated in the time domain (the model's own c = 0.05 N m s/rad)
    ds = xr.open_dataset(tmp_path / "power_matrix_roll_bob_ship.nc")
    assert ds.attrs["model"] == "roll_bob_ship"  # filed and titled by its own name
    assert ds.attrs["model_reference"] == doc["model_reference"]
    omega, zeta = 6.0, 0.002
    p1 = float(ds["power_transfer"].sel(omega=omega, heading=165.0))
    sim = _json(["ship-simulate", "--model", str(files["ship"]), "--config", "free",
                 "--freq-hz", repr(omega / (2.0 * math.pi)), "--wave-heading-deg", "165",
                 "--wave-amplitude-m", repr(zeta), "--duration-s", "80", "--window-s", "40",
                 "--hydro-source", "analytic", "--vm", "--no-progress", "--json"], capsys)
    assert sim["trusted"] and sim["measures"]["energy_closure"] < 1e-6
    assert p1 > 0.0
    assert sim["measures"]["mean_P_pto_w"] / zeta**2 == pytest.approx(p1, rel=1e-2)


def test_harvest_of_a_composed_model_is_the_power_matrix_of_the_area_sea_state(
        files, tmp_path, capsys):
    ratio = 40.0
    doc = _json(["harvest", "--model", str(files["ship"]), "--sea-area", "16",
                 "--length-ratio", repr(ratio), "--wave-heading-deg", "165", "--out",
                 str(tmp_path), "--no-plots", *GRID], capsys)
    assert doc["model"] == "roll_bob_ship" and doc["sea_area"] == [16]
    assert [p.name for p in tmp_path.iterdir()] == ["harvest_roll_bob_ship.nc"]
    (power,) = doc["power_w"]
    assert power > 0.0 and doc["route_power_w"] == pytest.approx(power, rel=1e-12)
    area = sea_area(16)  # Froude scaling: H_s / r, T_z / sqrt(r)
    pm = _json(["power-matrix", "--model", str(files["ship"]), "--wave-heading-deg", "165",
                "--hs-m", repr(area.hs / ratio), "--tz-s", repr(area.tz / math.sqrt(ratio)),
                *GRID], capsys)
    assert pm["power_w"][0][0] == pytest.approx(power, rel=1e-9)


def test_time_domain_power_matrix_of_a_composed_model_meets_its_linear_limit(files, capsys):
    # analytic data: its radiation memory fits them only roughly, so the time-domain
    # result is flagged untrusted (exit 1) as for the catalogue's models on these data;
    # its small-sea power still equals the linear limit of the same realised model
    doc = _json(["power-matrix", "--model", str(files["ship"]), "--wave-heading-deg", "165",
                 "--time-domain", "--seeds", "2", "--duration-s", "40", "--transient-s",
                 "10", "--hs-m", "0.01", "--tz-s", "1", *GRID], capsys, code=1)
    assert doc["model"] == "roll_bob_ship" and not doc["trusted"]
    assert "radiation memory" in doc["trust_reason"]
    td, lin = doc["power_w"][0][0], doc["power_linear_realised_w"][0][0]
    assert td > 0.0 and td == pytest.approx(lin, rel=1e-2)


@pytest.mark.parametrize("argv", [
    ["power-matrix", "--hs-m", "0.02", "--tz-s", "1"],
    ["harvest", "--sea-area", "16"],
    ["harvest", "--sea-area", "16", "--time-domain"],
], ids=["power-matrix", "harvest", "harvest-time-domain"])
def test_a_base_driven_model_is_refused_in_one_line_naming_why(files, argv, capsys):
    code = main([*argv, "--model", str(files["compound"]), "--hydro-source", "analytic"])
    out, err = capsys.readouterr()
    assert code == 2 and out == "" and "Traceback" not in err
    (line,) = err.strip().splitlines()[-1:]
    assert "double_compound_pto" in line and "not a ship-coupled model" in line
    assert "driven through pivot inputs" in line and "z_s, phi_s, theta_s" in line
    assert "sea-simulate" in line
