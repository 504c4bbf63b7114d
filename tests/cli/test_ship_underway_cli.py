"""The ship commands under way: ``--speed-kn``/``--speed-m-s``, ``--dofs``, ``--restoring``
(``ship-simulate``, ``ship-sweep``, ``ship-power``, ``sea-simulate``; issue 19, docs/cli.md).

Bad input is one line, exit 2, nothing written; the output records speed, DOF set and
restoring; a resume with other values never reuses a result; one trusted run per command
at a nonzero speed on the three-DOF ship (its physics checked: the response at the
encounter frequency, the RAO under way), and the six-DOF ship at zero speed.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import xarray as xr

from gimbalsym.cli import _ship_underway as uw
from gimbalsym.cli import main
from gimbalsym.constants import KNOT, G
from gimbalsym.errors import InputError
from gimbalsym.hydro.dof_sets import ALL_DOFS, DOFS
from gimbalsym.runner.store import record_key
from gimbalsym.ship.catalogue import get_ship
from gimbalsym.ship.hydrodynamics import from_analytic
from gimbalsym.simulation import ship_configs, ship_dofs
from gimbalsym.simulation.ship_campaign import load_result
from gimbalsym.simulation.ship_settings import ShipCampaignSettings

SIX = ",".join(ALL_DOFS)
#: A short analytic run of the full model (the audit judges it; no BEM).
QUICK = ["--hydro-source", "analytic", "--duration-s", "40", "--window-s", "20", "--vm",
         "--no-progress"]
SIM = ["ship-simulate", "--model", "ship_full_gimbal", "--config", "pto", "--freq-hz", "0.7",
       *QUICK]


def test_names_agree():
    assert uw.RESTORINGS == ship_dofs.RESTORINGS
    assert uw.DOFS == DOFS and uw.ALL_DOFS == ALL_DOFS
    assert uw.SIX_DOF == dict(ship_dofs.SIX_DOF)
    assert set(uw.SIX_DOF.values()) <= set(ship_configs.SIX_DOF_MODELS)


BAD = [
    ([*SIM, "--speed-kn", "-1"], "--speed-kn = -1 knot is out of range; valid range [0, 200]"),
    ([*SIM, "--speed-m-s", "-0.5"], "--speed-m-s = -0.5 m/s is out of range"),
    ([*SIM, "--speed-kn", "1", "--speed-m-s", "1"], "not allowed with argument"),
    ([*SIM, "--speed-kn", "10"], "Froude number Fn = 1.047"),
    ([*SIM, "--dofs", "heave,roll"], "--dofs heave,roll: dofs = heave,roll is not a ship DOF "
                                     "set; valid sets contain heave, roll and pitch"),
    ([*SIM, "--dofs", "heave,roll,pitch,drift"], "--dofs 'heave,roll,pitch,drift' is not a "
                                                 "DOF set"),
    ([*SIM, "--restoring", "mooring"], "--restoring mooring: restoring = 'mooring' needs "
                                       "surge, sway or yaw"),
    ([*SIM, "--dofs", "surge,sway,heave,roll,pitch", "--restoring", "autopilot"],
     "--restoring autopilot: restoring = 'autopilot' keeps the course: it needs yaw"),
    (["ship-simulate", "--model", "ship_gimbal_2dof", "--config", "pto", "--freq-hz", "0.7",
      "--dofs", SIX, *QUICK], f"--dofs {SIX} is not a DOF set of ship_gimbal_2dof"),
    ([*SIM[:-len(QUICK)], "--hydro-source", "capytaine", "--freq-hz", "1.2",
      "--speed-m-s", "1.4"], "met at encounter frequency 15.65 rad/s (--speed-m-s 1.4), "
                             "outside the capytaine data; valid range (0, 12] rad/s"),
    ([*SIM, "--freq-hz", "1.04", "--speed-m-s", "1.5", "--wave-heading-deg", "0"],
     "less than one period in the 20 s steady-state window"),
    (["ship-sweep", "--dofs", SIX, *QUICK], f"--dofs {SIX} is not a DOF set of "
                                           "ship_gimbal_2dof"),
    (["ship-sweep", "--model", "ship_full_gimbal", "--speed-kn", "4.5", *QUICK],
     "Froude number"),
    (["ship-power", "--dofs", SIX], "heave,roll,pitch only"),
    (["ship-power", "--ship", "hms_queen_mary_model", "--speed-kn", "5"],
     "--speed-kn 5: Froude number Fn = 0.5234"),
    (["ship-power", "--restoring", "autopilot"], "needs surge, sway or yaw"),
    (["sea-simulate", "--hs-m", "0.02", "--tz-s", "1", "--dofs", SIX, "--hydro-source",
      "analytic"], "heave,roll,pitch only"),
    (["sea-simulate", "--hs-m", "0.02", "--tz-s", "1", "--record-frame", "ship",
      "--hydro-source", "analytic"], "--record-frame needs --elevation-record"),
    (["sea-simulate", "--hs-m", "0.02", "--tz-s", "1", "--speed-kn", "9",
      "--hydro-source", "analytic"], "Froude number"),
    # a sea area's speed is the full-size ship's: 20 kn at R = 40 is Fn 0.33 on the model,
    # whose head-sea encounter frequencies (up to 129 rad/s) the 0.02 s step cannot resolve
    (["sea-simulate", "--sea-area", "16", "--length-ratio", "40", "--speed-kn", "20",
      "--hydro-source", "analytic"], "--dt-s 0.02 s is too coarse under way: the sea's "
                                     "components up to 25 rad/s are met up to 128.6 rad/s"),
    (["sea-simulate", "--sea-area", "16", "--speed-kn", "20", "--hydro-source", "analytic"],
     "Froude number"),
]


@pytest.mark.parametrize("argv, expected", BAD)
def test_bad_input_is_one_line_exit_2(capsys, tmp_path, argv, expected):
    out = tmp_path / "out"
    try:
        code = main([*argv, "--out", str(out)])
    except SystemExit as exc:  # argparse's own usage errors
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "Traceback" not in err[0]
    assert expected in err[0]
    assert not out.exists()


def test_ship_frame_record_in_following_seas_is_refused(capsys, tmp_path):
    rec = _regular_record(tmp_path, 2.0 * math.pi * 80 / 200.0)
    argv = ["sea-simulate", "--elevation-record", str(rec), "--record-frame", "ship",
            "--speed-m-s", "0.5", "--wave-heading-deg", "30", "--hydro-source", "analytic",
            "--out", str(tmp_path / "out")]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "following or quartering seas" in err[0]
    assert not (tmp_path / "out").exists()


def test_six_dofs_under_way_passes_the_library_rule_through(capsys):
    """Six DOFs at U > 0: whatever the library's hydrodynamics say is what the CLI says
    (until the sway-yaw speed terms exist it refuses, in one line, exit 2)."""
    try:
        from_analytic(get_ship("hms_queen_mary_model").replace(speed=0.5), omega=[1.0],
                      heading_deg=[180.0], dofs=ALL_DOFS)
        refused = None
    except InputError as exc:
        refused = " ".join(str(exc).split())
    code = main([*SIM, "--dofs", SIX, "--speed-m-s", "0.5", "--duration-s", "1",
                 "--window-s", "1"])
    err = capsys.readouterr().err.strip().splitlines()
    if refused is not None:
        assert code == 2 and len(err) == 1 and refused in err[0]
    else:
        assert code != 2 or "dofs" not in err[-1]


def test_settings_record_speed_dofs_restoring():
    """The resume key of a run (its settings' record) changes with the speed, the DOF set
    and the restoring, and is the old one at rest on the tow post."""
    base = ShipCampaignSettings(frequencies_hz=(0.7,), headings_deg=(180.0,))
    rec = base.record()
    assert not {"speed", "dofs", "restoring"} & set(rec)  # at-rest keys unchanged
    keys = {record_key(rec)}
    for kw in ({"speed": 0.5}, {"speed": 0.6}, {"dofs": ALL_DOFS},
               {"dofs": ALL_DOFS, "restoring": "mooring"},
               {"dofs": ("sway", "heave", "roll", "pitch", "yaw")}):
        s = ShipCampaignSettings(frequencies_hz=(0.7,), headings_deg=(180.0,), **kw)
        keys.add(record_key(s.record()))
    assert len(keys) == 6


def _load(path):
    with xr.open_dataset(path) as ds:
        return ds.load()


def test_ship_sweep_resume_never_mixes_speeds(capsys, tmp_path):
    """A sweep at rest, then at 1 knot into the same --out: the result is recomputed, not
    reused, and records its speed; the same speed again is reused (no notice)."""
    argv = ["ship-sweep", "--model", "ship_full_gimbal", "--config", "pto", "--freq-hz",
            "0.7", "--wave-heading-deg", "180", "--no-plots", "--json", "--out",
            str(tmp_path), *QUICK]
    f = tmp_path / "ch6_ship_full_gimbal_pto.nc"
    assert main(argv) == 0
    capsys.readouterr()
    rest = load_result(f)
    assert float(rest.attrs["speed_m_s"]) == 0.0 and rest.attrs["dofs"] == ",".join(DOFS)
    assert main([*argv, "--speed-kn", "1"]) == 0
    cap = capsys.readouterr()
    assert "is not reused" in cap.err
    doc = json.loads(cap.out)
    assert doc["speed_m_s"] == pytest.approx(KNOT) and doc["dofs"] == ",".join(DOFS)
    moving = load_result(f)
    assert float(moving.attrs["speed_m_s"]) == pytest.approx(KNOT)
    assert json.loads(moving.attrs["settings"])["speed"] == pytest.approx(KNOT)
    assert moving.attrs["restoring"] == "tow-post"
    assert moving.attrs["gimbalsym_run_key"] != rest.attrs["gimbalsym_run_key"]
    # head seas at speed: the wave is met faster, the heave RAO and power change
    for k in ("tf_heave", "tf_pitch", "mean_P_elec"):
        assert abs(float(moving[k].squeeze()) / float(rest[k].squeeze()) - 1.0) > 0.05, k
    assert "speed_work" in moving and "speed_work" not in rest
    assert main([*argv, "--speed-kn", "1"]) == 0
    assert "is not reused" not in capsys.readouterr().err
    again = load_result(f)
    for k in ("tf_heave", "tf_pitch", "mean_P_elec", "energy_closure"):
        np.testing.assert_array_equal(again[k].values, moving[k].values)


def test_ship_simulate_bare_hull_under_way_is_its_rao(capsys, tmp_path):
    """The bare hull (ship_3dof) at 1 knot in head seas: the first harmonic at omega_e is
    the data's RAO under way (|Z|/zeta_a within 1 %, time domain against the frequency
    domain), trusted (exit 0), speed and omega_e in the JSON and the file."""
    argv = ["ship-simulate", "--model", "ship_full_gimbal", "--config", "bare", "--freq-hz",
            "0.7", "--speed-kn", "1", "--json", "--out", str(tmp_path), *QUICK]
    assert main(argv) == 0
    doc = json.loads(capsys.readouterr().out)
    w = 2 * math.pi * 0.7
    assert doc["speed_m_s"] == pytest.approx(KNOT)
    assert doc["omega_e_rad_s"] == pytest.approx(w + w * w * KNOT / G, rel=1e-12)
    assert doc["trusted"] is True
    s = ShipCampaignSettings(frequencies_hz=(0.7,), headings_deg=(180.0,),
                             hydro_source="analytic", speed=KNOT)
    from gimbalsym.simulation.ship_settings import hydrodynamics

    rao = hydrodynamics(s).rao(omega=[w], heading_deg=[180.0])[0, 0]
    assert doc["measures"]["tf_heave_m_per_m"] == pytest.approx(abs(rao[0]), rel=1e-2)
    assert doc["measures"]["tf_pitch"] == pytest.approx(abs(rao[2]) / (w * w / G), rel=1e-2)
    (path,) = doc["written"]
    assert "_0.514444m_s" in path
    attrs = _load(path).attrs
    assert float(attrs["speed_m_s"]) == pytest.approx(KNOT)
    assert attrs["dofs"] == ",".join(DOFS) and attrs["restoring"].startswith("tow-post")


def test_ship_power_under_way(capsys):
    """ship-power at 10 knots (the full-size reference ship): the Chapter 4 assessment of
    the moving ship (the library's, with the speed), speed in the JSON, exit 0."""
    from gimbalsym.ship.sweeps import assess_ship

    argv = ["ship-power", "--ship", "reference", "--wave-heading-deg", "180", "--n-omega",
            "100", "--no-progress", "--json"]
    assert main([*argv, "--speed-kn", "10"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["speed_m_s"] == pytest.approx(10 * KNOT)
    headings = np.unique(np.concatenate([np.arange(0.0, 360.0 + 1e-9, 5.0), [180.0]]))
    ref = assess_ship(get_ship("reference").replace(speed=10 * KNOT), "mean",
                      heading_deg=headings, rao_source="analytic", n_omega=100)
    assert doc["power_w"]["total_average_w"] == pytest.approx(
        ref.at_heading(180.0)["total_average_W"], rel=1e-12)
    assert main([*argv]) == 0
    rest = json.loads(capsys.readouterr().out)
    assert rest["speed_m_s"] == 0.0
    assert rest["power_w"]["total_average_w"] != doc["power_w"]["total_average_w"]


def _regular_record(tmp_path, omega, *, dt=0.05, n=4000, amplitude=0.01):
    t = np.arange(n) * dt
    path = tmp_path / "regular.csv"
    rows = "\n".join(f"{a:.4f},{amplitude * math.cos(omega * a):.10e}" for a in t)
    path.write_text("time [s],eta [m]\n" + rows + "\n")
    return path


def test_sea_simulate_fixed_point_record_under_way_responds_at_omega_e(capsys, tmp_path):
    """A regular wave recorded at a fixed point, run at 0.5 m/s in head seas (Capytaine +
    STF, the Cummins memory under way): the steady heave and pitch oscillate at
    omega_e = omega + k U (FFT peak within one bin), not at omega; trusted; the file
    records the speed, the DOF set, the restoring and the record's frame."""
    pytest.importorskip("capytaine")
    omega, U = 2.0 * math.pi * 80 / 200.0, 0.5  # 2.51 rad/s, on the record's FFT grid
    rec = _regular_record(tmp_path, omega)
    argv = ["sea-simulate", "--model", "ship_full_gimbal", "--elevation-record", str(rec),
            "--speed-m-s", str(U), "--wave-heading-deg", "180", "--transient-s", "40",
            "--hydro-source", "capytaine", "--omega-min", "1", "--omega-max", "12",
            "--n-omega", "23", "--no-progress", "--no-plots", "--json", "--out",
            str(tmp_path / "out")]
    assert main(argv) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["trusted"] is True and doc["record_frame"] == "fixed"
    assert doc["speed_m_s"] == U
    ds = _load(doc["files"][0])
    assert float(ds.attrs["speed_m_s"]) == U and ds.attrs["dofs"] == ",".join(DOFS)
    t = ds["time"].values
    keep = t >= 40.0
    we = omega + omega * omega * U / G
    for name in ("z_s", "theta_s", "eta"):
        x = ds[name].values[keep]
        spec = np.abs(np.fft.rfft(x - x.mean()))
        freq = 2 * np.pi * np.fft.rfftfreq(x.size, t[1] - t[0])
        peak = freq[int(np.argmax(spec))]
        assert abs(peak - we) <= freq[1], (name, peak, we)
        assert abs(peak - omega) > 5 * freq[1]


def test_six_dof_ship_at_rest_on_the_tow_post_and_moored(capsys):
    """ship_full_gimbal free in six DOFs at rest in a bow-quartering wave: on the thesis's
    stiff tow post (default) heave, pitch and the pendulum are those of the three-DOF run
    within 2 %; a soft mooring lets it sway more; trusted (the audit closes)."""
    base = ["ship-simulate", "--model", "ship_full_gimbal", "--config", "pto", "--freq-hz",
            "0.8", "--wave-heading-deg", "150", "--json", *QUICK]
    runs = {}
    for name, extra in (("three", []), ("post", ["--dofs", SIX]),
                        ("moored", ["--dofs", SIX, "--restoring", "mooring"])):
        assert main([*base, *extra]) == 0
        runs[name] = json.loads(capsys.readouterr().out)
        assert runs[name]["trusted"] is True
    post, three, moored = (runs[k]["measures"] for k in ("post", "three", "moored"))
    assert runs["post"]["dofs"] == SIX and runs["post"]["restoring"] == "tow-post"
    assert runs["moored"]["restoring"] == "mooring"
    assert runs["post"]["model"] == "ship_full_gimbal_6dof"
    for k in ("tf_heave_m_per_m", "tf_pitch", "rms_theta_p_rad"):
        assert post[k] == pytest.approx(three[k], rel=2e-2), k
    assert "rms_y_s_m" not in three
    assert moored["rms_y_s_m"] > 2 * post["rms_y_s_m"] > 0.0  # soft springs sway more


def test_six_dof_ship_on_the_autopilot(capsys):
    """--restoring autopilot runs the six-DOF ship composed with the rudder (bare hull at
    rest, bow-quartering 0.5 Hz wave): trusted (the audit closes), the rudder moves within
    its rate limit and the yaw RMS is below the unrestrained ship's (--set N_delta=0)."""
    base = ["ship-simulate", "--model", "ship_full_gimbal", "--config", "bare", "--freq-hz",
            "0.5", "--wave-heading-deg", "135", "--dofs", SIX, "--restoring", "autopilot",
            "--json", *QUICK[:2], "--duration-s", "20", "--window-s", "10", *QUICK[6:]]
    runs = {}
    for name, extra in (("pilot", []), ("free", ["--set", "N_delta=0"])):
        assert main([*base, *extra]) == 0
        runs[name] = json.loads(capsys.readouterr().out)
        assert runs[name]["trusted"] is True and runs[name]["restoring"] == "autopilot"
    pilot, free = runs["pilot"]["measures"], runs["free"]["measures"]
    assert 0.0 < pilot["rms_psi_s_rad"] < 0.9 * free["rms_psi_s_rad"]
    assert pilot["rms_delta_r_rad"] > 0.0
    assert pilot["rms_delta_r_dot_rad_s"] < 0.3  # the default rate limit r_max_delta
