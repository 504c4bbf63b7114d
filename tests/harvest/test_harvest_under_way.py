"""Harvest at service speed (issue 19 §4): power transfer under way, operational profile,
CLI speed options."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from gimbalsym.constants import KNOT
from gimbalsym.errors import InputError
from gimbalsym.harvest import HeadingDistribution, area_harvest, power_matrix, power_transfer
from gimbalsym.harvest.profile import (
    OperationalProfile,
    load_profile,
    profile_area_harvest,
    profile_harvest,
)
from gimbalsym.harvest.transfer import _underway_block, default_pto
from gimbalsym.ship.catalogue import get_ship
from gimbalsym.ship.hydrodynamics import from_analytic
from gimbalsym.waves.encounter import encounter_frequency, encounter_spectrum, wave_frequencies
from gimbalsym.waves.spectra import Bretschneider
from tests.conftest import cli_in_process as _cli

MODEL = "ship_gimbal_2dof"
SHIP = get_ship("hms_queen_mary_model")
GRID = np.linspace(1.0, 25.0, 49)


@pytest.fixture(scope="module")
def rest():
    return from_analytic(SHIP, omega=GRID, heading_deg=[90.0, 135.0, 180.0])


def test_zero_speed_bit_identical(rest):
    """U = 0 through every new route is today's power transfer and matrix, bit for bit."""
    w = np.linspace(3.0, 9.0, 7)
    pt0 = power_transfer(MODEL, rest, omega=w, heading_deg=[180.0, 135.0])
    at0 = from_analytic(SHIP.replace(speed=0.0), omega=GRID, heading_deg=[90.0, 135.0, 180.0])
    pt1 = power_transfer(MODEL, at0, omega=w, heading_deg=[180.0, 135.0])
    assert pt1.speed == 0.0 and np.array_equal(pt0.power, pt1.power)
    m0 = power_matrix(pt0, hs_m=[0.02], period_s=[1.0])
    m1 = power_matrix(pt1, hs_m=[0.02], period_s=[1.0])
    assert np.array_equal(m0["power"].values, m1["power"].values)
    # the profile at rest is the plain heading-weighted area harvest
    prof = OperationalProfile.product([0.0], [135.0, 180.0], heading_weights=[1, 3])
    a0 = area_harvest(pt0, [16], headings=HeadingDistribution((135.0, 180.0), (1, 3)),
                      length_ratio=40)
    a1 = profile_area_harvest({0.0: pt0}, [16], profile=prof, length_ratio=40)
    assert np.array_equal(a0["power"].values, a1["power"].values)
    # the per-wave (under-way) path at U = 0 agrees with the one-linearisation path
    pv = default_pto(__import__("gimbalsym.numeric.loader", fromlist=["x"]).load_model(MODEL))
    from gimbalsym.numeric.loader import load_model

    p2 = _underway_block(load_model(MODEL), rest, w, np.array([180.0, 135.0]), pv, "P_pto")
    np.testing.assert_allclose(p2, pt0.power, rtol=1e-9)


def test_head_seas_shift_is_the_encounter_mapping(rest):
    """With speed-independent coefficients and a flat excitation, the harvest of a wave
    of frequency omega at speed U is the at-rest harvest at omega_e(omega): the tuned
    pendulum's peak moves to the wave frequency that is met at the at-rest peak, and the
    spectral mean equals the at-rest transfer integrated over the encounter spectrum."""
    F = rest.excitation.copy()
    F[:] = F[20][None]  # flat in frequency, per heading
    flat = dataclasses.replace(rest, excitation=F)
    U = 0.3  # m/s, Fn 0.06
    moving = dataclasses.replace(flat, speed=U)
    w = np.linspace(6.0, 12.0, 61)  # the flat-forced peak is near 10 rad/s at rest
    we = encounter_frequency(w, speed=U, heading_deg=180.0)
    pt_u = power_transfer(MODEL, moving, omega=w, heading_deg=[180.0])
    pt_0 = power_transfer(MODEL, flat, omega=we, heading_deg=[180.0])
    np.testing.assert_allclose(pt_u.power, pt_0.power, rtol=1e-9)
    rest_pt = power_transfer(MODEL, flat, omega=w, heading_deg=[180.0])
    w_peak0 = w[np.argmax(rest_pt.power[:, 0])]
    w_peak_u = w[np.argmax(pt_u.power[:, 0])]
    predicted = float(wave_frequencies(np.array([w_peak0]), speed=U, heading_deg=180.0)[0][0])
    assert w_peak_u < w_peak0  # head seas: met faster, so a longer wave tunes it
    assert abs(w_peak_u - predicted) <= (w[1] - w[0]) * 1.01
    # spectral mean: wave-frequency integral == encounter-spectrum integral (eq. 3.54)
    spec = Bretschneider(hs=0.02, tz=0.7)
    e_wave = float(pt_u.expected_power(spec.density(w))[0])
    e_enc = float(np.trapezoid(2 * encounter_spectrum(spec, speed=U, heading_deg=180.0,
                                                      omega_e=we, method="point")
                               * pt_0.power[:, 0], we))
    assert e_wave == pytest.approx(e_enc, rel=2e-3)


def test_speed_changes_harvest_and_uncovered_waves_reported(rest):
    moving = from_analytic(SHIP.replace(speed=1.0), omega=GRID, heading_deg=[90.0, 180.0])
    w = np.linspace(2.0, 10.0, 17)
    pt = power_transfer(MODEL, moving, omega=w, heading_deg=[180.0, 90.0])
    assert pt.speed == 1.0
    # head seas at 1 m/s: omega_e > 25 rad/s above ~ 4.5 rad/s -> not covered (NaN)
    top = float(wave_frequencies(np.array([25.0]), speed=1.0, heading_deg=180.0)[0][0])
    np.testing.assert_array_equal(np.isnan(pt.power[:, 0]), w > top)
    assert not np.isnan(pt.power[:, 1]).any()  # beam seas: omega_e = omega
    with pytest.warns(Warning, match="not counted"):
        m = power_matrix(pt, hs_m=[0.02], period_s=[0.8])
    assert float(m["variance_outside"].values[0]) > 0.01
    with pytest.raises(InputError, match="no wave of"):
        power_transfer(MODEL, moving, omega=np.linspace(14.0, 16.0, 3), heading_deg=[180.0])


def test_profile_weights_and_weighted_sum(rest, tmp_path):
    prof = OperationalProfile.product([0.0, 0.5], [135.0, 180.0], speed_weights=[1, 3],
                                      heading_weights=[2, 2])
    assert sum(prof.weights) == pytest.approx(1.0, abs=1e-15)
    assert prof.cells(0.5) == ((135.0, 180.0), (0.375, 0.375))
    w = np.linspace(2.0, 6.0, 9)
    pts = {u: power_transfer(MODEL, from_analytic(SHIP.replace(speed=u), omega=GRID,
                                                  heading_deg=[90.0, 135.0, 180.0]),
                             omega=w, heading_deg=[135.0, 180.0]) for u in (0.0, 0.5)}
    got = profile_area_harvest(pts, [16, 9], profile=prof, length_ratio=40)
    want = sum(wt * area_harvest(pts[u], [16, 9], headings=HeadingDistribution.fixed(h),
                                 length_ratio=40)["power"].values
               for u, h, wt in zip(prof.speed_m_s, prof.heading_deg, prof.weights))
    np.testing.assert_allclose(got["power"].values, want, rtol=1e-12)
    assert profile_harvest(prof, lambda u, h, ws: 1.0) == pytest.approx(1.0)
    from gimbalsym.harvest.profile import profile_power_matrix

    pm = profile_power_matrix(pts, profile=prof, hs_m=[0.01, 0.03], period_s=[1.0, 1.2])
    want_m = sum(wt * power_matrix(pts[u], hs_m=[0.01, 0.03], period_s=[1.0, 1.2])["power"]
                 .sel(heading=h).values
                 for u, h, wt in zip(prof.speed_m_s, prof.heading_deg, prof.weights))
    np.testing.assert_allclose(pm["power"].values, want_m, rtol=1e-12)
    # files: TOML marginals and CSV joint cells give the same profile
    (tmp_path / "p.toml").write_text("[speed]\nknots = [0, 1]\nweights = [1, 3]\n"
                                     "[heading]\ndeg = [135, 180]\n")
    rows = "".join(f"{u / KNOT!r},{h},{wt!r}\n" for u, h, wt in
                   zip((0.0, 0.0, KNOT, KNOT), (135, 180, 135, 180), (1, 1, 3, 3)))
    (tmp_path / "p.csv").write_text("speed_kn,heading_deg,weight\n" + rows)
    a, b = load_profile(tmp_path / "p.toml"), load_profile(tmp_path / "p.csv")
    np.testing.assert_allclose(a.speed_m_s, b.speed_m_s, rtol=1e-15)
    assert a.heading_deg == b.heading_deg
    np.testing.assert_allclose(a.weights, b.weights, rtol=1e-15)
    # a course between ports: waves travelling to 90 deg, ship steering 270 -> head seas
    c = OperationalProfile.from_course([1.0], course_deg=270.0, wave_direction_deg=[90, 270])
    assert c.heading_deg == (0.0, 180.0) and c.weights == (0.5, 0.5)
    for bad in ("[speed]\nknots = [-1]\n[heading]\ndeg = [180]\n",
                "[speed]\nknots = [1]\nm_s = [1]\n[heading]\ndeg = [180]\n",
                "[speed]\nknots = [1]\n[heading]\ndeg = [400]\n"):
        (tmp_path / "bad.toml").write_text(bad)
        with pytest.raises(InputError):
            load_profile(tmp_path / "bad.toml")




@pytest.mark.parametrize("extra, match", [
    (["--speed-kn", "-1"], "--speed-kn = -1 knot is out of range; valid range"),
    (["--speed-m-s", "3"], "Froude number Fn = 0.6104"),
    (["--profile", "p.toml", "--time-domain"], "the time-domain harvest runs at one speed"),
    (["--speed-kn", "1", "--speed-m-s", "1"], "not allowed with"),
])
def test_cli_bad_speed(extra, match, capsys):
    r = _cli(capsys, "power-matrix", "--hydro-source", "analytic", "--hs-m", "0.02",
             "--tz-s", "1", *extra)
    assert r.returncode == 2, r.stderr
    assert match in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_cli_profile_bad_file(tmp_path, capsys):
    (tmp_path / "p.txt").write_text("x")
    r = _cli(capsys, "harvest", "--hydro-source", "analytic", "--sea-area", "16", "--profile",
             str(tmp_path / "p.txt"))
    assert r.returncode == 2 and "valid: .toml, .csv" in r.stderr
    r = _cli(capsys, "harvest", "--hydro-source", "analytic", "--sea-area", "16", "--profile",
             str(tmp_path / "missing.toml"))
    assert r.returncode == 2 and "cannot read" in r.stderr


def test_service_speed_table_like_for_like():
    """Chapter 7 at speed: at rest the table's harvest is the at-rest transfer; P_E is
    Holtrop's; the full-size harvest is Froude-scaled (R^3.5); beyond the trusted Froude
    number nothing is computed; 'encounter' keeps omega_e at the given frequency."""
    from gimbalsym.harvest.service_speed import service_speed_table, tuned_pendulum_length
    from gimbalsym.ship.design import pendulum_length
    from gimbalsym.ship.resistance import FRESH_WATER, holtrop_mennen, queen_mary_model_hull

    t = service_speed_table(speeds_kn=[0.0, 2.0, 5.0], frequency="wave", length_ratio=40)
    w0 = 2 * np.pi * 0.9
    rest = from_analytic(SHIP, omega=np.linspace(0.5, 40.0, 80), heading_deg=[180.0])
    p1 = power_transfer(MODEL, rest, omega=[w0, w0 + 1e-3])
    assert float(t["harvest"][0]) == pytest.approx(0.035 ** 2 * p1.power[0, 0], rel=1e-12)
    assert float(t["effective_power"][1]) == pytest.approx(
        holtrop_mennen(queen_mary_model_hull(), 2 * KNOT, water=FRESH_WATER).effective_power)
    np.testing.assert_allclose(t["harvest_full"][:2], t["harvest"][:2] * 40 ** 3.5, rtol=1e-12)
    assert list(t["trusted"].values) == [True, True, False] and np.isnan(t["harvest"][2])
    assert float(t["encounter_frequency"][1]) == pytest.approx(
        w0 + w0 ** 2 * 2 * KNOT / 9.81, rel=1e-9)  # head seas raise omega_e
    e = service_speed_table(speeds_kn=[1.0, 3.0], frequency="encounter")
    np.testing.assert_allclose(e["encounter_frequency"], w0, rtol=1e-9)
    assert np.all(e["wave_frequency"] < w0)
    # Fig 7.4 at omega_e: head seas shorten the tuned pendulum, following lengthen it
    at_rest = float(pendulum_length(0.9))
    assert tuned_pendulum_length(wave_frequency_hz=0.9, speed_m_s=0.0,
                                 heading_deg=180.0) == pytest.approx(at_rest, rel=1e-12)
    assert tuned_pendulum_length(wave_frequency_hz=0.9, speed_m_s=0.5, heading_deg=180) < at_rest
    assert tuned_pendulum_length(wave_frequency_hz=0.9, speed_m_s=0.5, heading_deg=0) > at_rest


def test_cli_uncovered_heading_and_profile_json(tmp_path, capsys):
    """No wave of the grid met inside the data: exit 2 naming the heading and the range;
    power-matrix --profile prints the profile-averaged matrix."""
    r = _cli(capsys, "power-matrix", "--hydro-source", "analytic", "--speed-kn", "3",
             "--omega-min", "20", "--omega-max", "25", "--n-omega", "3", "--hs-m", "0.02",
             "--tz-s", "1", "--no-progress")
    assert r.returncode == 2, r.stderr
    assert "heading 180 deg" in r.stderr and "valid range [20, 25] rad/s" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    (tmp_path / "p.csv").write_text("speed_m_s,heading_deg,weight\n0,180,1\n0.3,90,1\n")
    r = _cli(capsys, "power-matrix", "--hydro-source", "analytic", "--profile",
             str(tmp_path / "p.csv"), "--n-omega", "12", "--hs-m", "0.02", "--tz-s", "1",
             "--no-progress", "--json")
    assert r.returncode == 0, r.stderr
    import json

    out = json.loads(r.stdout)
    assert out["speed_m_s"] == [0.0, 0.3] and out["profile_weight"] == [0.5, 0.5]
    assert out["power_w"][0][0] > 0


def test_resume_key_has_the_speed(rest):
    """The transfer parts of two speeds never mix; at rest the key is unchanged."""
    from gimbalsym.harvest import hydro_checksum

    moving = dataclasses.replace(rest, speed=0.5)
    assert hydro_checksum(moving) != hydro_checksum(rest)
    assert hydro_checksum(dataclasses.replace(rest, speed=0.0)) == hydro_checksum(rest)


def test_cli_harvest_time_domain_refuses_a_profile_and_a_coarse_step_under_way(capsys):
    r = _cli(capsys, "harvest", "--hydro-source", "analytic", "--sea-area", "16", "--profile",
             "p.toml", "--time-domain")
    assert r.returncode == 2 and "runs at one speed" in r.stderr
    # head seas at 1 m/s meet the 25 rad/s components at ~89 rad/s: 0.05 s is too coarse
    r = _cli(capsys, "harvest", "--hydro-source", "analytic", "--sea-area", "16",
             "--speed-m-s",
             "1", "--time-domain", "--dt-s", "0.05")
    assert r.returncode == 2 and "--dt-s 0.05 s is too coarse under way" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_following_seas_fold_harvest_equals_encounter_spectrum_integral():
    """Following seas at 1 m/s (three waves met at one omega_e below g/(4U), overtaken
    waves above g/U): with speed-independent coefficients and a flat excitation P_1
    depends on |omega_e| only, so the wave-frequency harvest must equal the at-rest
    transfer integrated over the folded encounter spectrum (cell averages, eq. 3.54 summed
    over the branches)."""
    rest0 = from_analytic(SHIP, omega=np.linspace(0.2, 30.0, 150), heading_deg=[0.0, 180.0])
    F = rest0.excitation.copy()
    F[:] = F[20][None]
    flat = dataclasses.replace(rest0, excitation=F)
    U = 1.0
    spec = Bretschneider(hs=0.02, tz=1.2)
    W = np.linspace(0.3, 14.0, 161)  # |omega_e| <= 5.98 rad/s; omega_3(6 rad/s) = 14.0
    pt_u = power_transfer(MODEL, dataclasses.replace(flat, speed=U), omega=W,
                          heading_deg=[0.0])
    E = np.linspace(0.2, 6.0, 146)
    pt_0 = power_transfer(MODEL, flat, omega=E, heading_deg=[0.0])
    lhs = float(pt_u.expected_power(spec.density(W))[0])
    se = encounter_spectrum(spec, speed=U, heading_deg=0.0, omega_e=E, method="cell")
    edges = np.concatenate(([E[0] - (E[1] - E[0]) / 2], (E[1:] + E[:-1]) / 2,
                            [E[-1] + (E[-1] - E[-2]) / 2]))
    rhs = float(np.sum(2 * se * pt_0.power[:, 0] * np.diff(edges)))
    assert lhs == pytest.approx(rhs, rel=2e-3)
    # the waves met near omega_e = 0 (omega ~ g/U) lie outside the data: reported
    assert 0 < float(pt_u.uncovered_variance(spec.density(W))[0]) / spec.variance < 0.01
