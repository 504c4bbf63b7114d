"""``gimbalsym sea-simulate --model file.py:FUNCTION``: a user model in an irregular sea.

Two kinds of model run, by their roles: a pendulum on a cart driven through a pivot input
(carried one-way by the bare hull's motion at the Table 6.1 pivot; analytic
hydrodynamics) and a bob on a pitch hinge composed on the catalogue ship (two-way, the
Cummins radiation memory of Capytaine data on the harvest's BEM set, from the hydro
cache).  Checks are physics: the runs are trusted and their energy audits close, the
harvested power is the PTO's ``c <qdot^2>``, a small sea's power scales with ``Hs^2``,
no PTO damping harvests nothing; a model the sea cannot drive and a record for a
base-driven model are refused in one line (exit 2).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import xarray as xr

from gimbalsym.cli import main
from tests.conftest import CART_1LINK_SOURCE, bob_ship_source

pytest.importorskip("capytaine")

CART = CART_1LINK_SOURCE + '''\


def free():
    q = sp.Function("q0", real=True)(t)
    m, l, g, b = sp.symbols("m0 l0 g b_gen", real=True)
    arm = Frame.translating((0, 0, 0), t).rotated("y", -q, "link0")
    bob = PointMass("bob0", m, arm, (0, 0, -l))
    forces = [LinearPTO(q, b)]
    eom = gimbalsym.derive(bob.kinetic_energy() - bob.potential_energy(g), [q],
                           forces=forces)
    specs = {"g": positive("g", "m/s^2", "gravity", 9.81),
             "b_gen": nonnegative("b_gen", "N*m*s/rad", "PTO damping", 0.05),
             "m0": positive("m0", "kg", "bob", 0.4), "l0": positive("l0", "m", "link", 0.25)}
    return build_model(name="fixed_pendulum", description="a pendulum on a fixed pivot",
                       eom=eom, parameters=specs, forces=forces)
'''

SHIP = bob_ship_source("y", "pitch")

ANALYTIC = ["--hydro-source", "analytic", "--omega-min", "1", "--omega-max", "12",
            "--n-omega", "23"]
CAPYTAINE = ["--hydro-source", "capytaine", "--omega-min", "1", "--omega-max", "12",
             "--n-omega", "23"]
QUICK = ["--duration-s", "30", "--transient-s", "10", "--no-progress"]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sea_models")
    out = {}
    for name, text in (("cart", CART), ("ship", SHIP)):
        out[name] = folder / f"{name}.py"
        out[name].write_text(text, encoding="utf-8")
    return out


def _run(capsys, argv):
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def _json(capsys, argv):
    code, out, err = _run(capsys, [*argv, "--json"])
    assert code == 0, err
    return json.loads(out)


def _mean_pto(ds, coordinate: str, damping: float) -> float:
    """``c <qdot^2>`` over the averaging window, ``qdot`` by central differences [W]."""
    t = ds["time"].values
    q = ds[coordinate].values
    qd = np.gradient(q, t)
    keep = t >= float(ds.attrs["transient_s"])
    return damping * float(np.mean(qd[keep] ** 2))


# -- a base-driven model: the hull's motion at its pivot -----------------------------------
def test_a_cart_on_the_bare_hull_is_trusted_and_harvests_c_qdot2(files, tmp_path, capsys):
    doc = _json(capsys, ["sea-simulate", "--model", str(files["cart"]), "--hs-m", "0.03",
                         "--tz-s", "1", "--wave-heading-deg", "150", *QUICK, *ANALYTIC,
                         "--out", str(tmp_path)])
    assert doc["model"] == "cart_1link" and doc["coupling"] == "one-way"
    assert doc["model_reference"].endswith("cart.py:define")
    assert doc["trusted"] is True and doc["audit_closure"] < 1e-5
    assert doc["mean_p_elec_w"] is None  # no generator: no electrical power
    assert doc["rms_q0_deg"] > 0.1 and doc["rms_theta_s_deg"] > 0.0
    assert doc["mean_p_pto_w"] > 0.0
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "sea_simulate_cart_1link.nc", "sea_simulate_cart_1link.png"]
    ds = xr.open_dataset(tmp_path / "sea_simulate_cart_1link.nc")
    assert ds["q0"].attrs["units"] == "rad" and ds["z_s"].attrs["units"] == "m"
    assert float(ds["mean_P_pto"]) == pytest.approx(_mean_pto(ds, "q0", 0.05), rel=2e-2)


def test_a_small_sea_harvests_as_hs_squared(files, capsys):
    """The pivot's motion is linear in the sea: at 5 and 10 mm the pendulum's swing is
    small and the power scales as Hs^2 (to its ~1e-4 nonlinearity)."""
    p = [_json(capsys, ["sea-simulate", "--model", str(files["cart"]), "--hs-m", hs,
                        "--tz-s", "1", "--wave-heading-deg", "180", *QUICK, *ANALYTIC]
               )["mean_p_pto_w"] for hs in ("0.005", "0.01")]
    assert p[0] > 0.0
    assert p[1] / p[0] == pytest.approx(4.0, rel=1e-3)


def test_no_pto_damping_harvests_nothing(files, capsys):
    doc = _json(capsys, ["sea-simulate", "--model", str(files["cart"]), "--hs-m", "0.03",
                         "--tz-s", "1", "--set", "b_gen=0", *QUICK, *ANALYTIC])
    assert doc["trusted"] is True and doc["mean_p_pto_w"] == 0.0 and doc["rms_q0_deg"] > 0.1


def test_a_record_for_a_base_driven_model_is_refused(files, tmp_path, capsys):
    rec = tmp_path / "tank.csv"
    assert main(["sea-simulate", "--write-example-record", str(rec)]) == 0
    capsys.readouterr()
    code, _, err = _run(capsys, ["sea-simulate", "--model", str(files["cart"]),
                                 "--elevation-record", str(rec), *QUICK, *ANALYTIC])
    lines = err.strip().splitlines()
    assert code == 2 and "pivot inputs" in lines[-1] and "--hs-m" in lines[-1]


@pytest.mark.parametrize(("argv", "words"), [
    (["--set", "nope=1"], "nope"),
    (["--model-function", "free"], "neither composed on the catalogue ship"),
])
def test_bad_user_model_input_is_one_line(files, capsys, argv, words):
    model = str(files["cart"])
    if argv[0] == "--model-function":
        model, argv = f"{model}:{argv[1]}", []
    code, out, err = _run(capsys, ["sea-simulate", "--model", model, "--hs-m", "0.03",
                                   "--tz-s", "1", *argv, *QUICK, *ANALYTIC])
    lines = err.strip().splitlines()
    assert code == 2 and words in lines[-1] and "Traceback" not in err and not out


# -- a model composed on the catalogue ship: two-way, Cummins ---------------------------------
def test_a_composed_model_runs_two_way_and_closes_its_audit(files, tmp_path, capsys):
    doc = _json(capsys, ["sea-simulate", "--model", str(files["ship"]), "--hs-m", "0.03",
                         "--tz-s", "1", *QUICK, *CAPYTAINE, "--out", str(tmp_path)])
    assert doc["model"] == "pitch_bob_ship" and doc["coupling"] == "two-way"
    assert doc["trusted"] is True and doc["audit_closure"] < 1e-5
    assert doc["memory_max_fit_error"] < 0.05
    assert doc["mean_p_elec_w"] is None and doc["mean_p_pto_w"] > 0.0
    assert doc["rms_a_deg"] > 0.05  # head seas pitch the ship, the hinge swings
    assert abs(doc["rms_phi_s_rad"]) < 1e-12  # and do not roll it
    ds = xr.open_dataset(tmp_path / "sea_simulate_pitch_bob_ship.nc")
    assert (tmp_path / "sea_simulate_pitch_bob_ship.png").is_file()
    assert float(ds["mean_P_pto"]) == pytest.approx(_mean_pto(ds, "a", 0.05), rel=2e-2)


def test_an_unknown_model_name_lists_the_catalogue_and_the_user_form(capsys):
    code, out, err = _run(capsys, ["sea-simulate", "--model", "gimbal_2dof", "--hs-m",
                                   "0.03", "--tz-s", "1", *QUICK, *ANALYTIC])
    (line,) = err.strip().splitlines()
    assert code == 2 and not out
    assert "ship_gimbal_2dof" in line and "path/to/file.py:FUNCTION" in line
