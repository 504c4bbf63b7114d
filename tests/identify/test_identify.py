"""Identification from measured motion (issue 22): recovery, coverage, decay equivalence,
identifiability, trust and bad input.

Synthetic records are made by scipy's DOP853 at tight tolerances on the model's ``ode``
(an integrator independent of the fit's RK4 shooting), with seeded Gaussian noise.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import gimbalsym
from gimbalsym.errors import InputError
from gimbalsym.identify import MeasuredRecord, fit, read_record, write_csv


@pytest.fixture(scope="module")
def pendulum():
    return gimbalsym.load_model("simple_pendulum")


def _decay(model, params, x0, t):
    p = model.parameter_vector(params)
    u = np.zeros(model.n_u)
    sol = solve_ivp(lambda _, x: np.asarray(model.ode(x, u, p)).ravel(), (0.0, t[-1]), x0,
                    t_eval=t, rtol=1e-11, atol=1e-12, method="DOP853")
    return sol.y


def _record(model, params, x0, t, noise, seed, channels=("theta_p",)):
    y = _decay(model, params, x0, t)
    rng = np.random.default_rng(seed)
    data = {}
    for c in channels:
        k = model.states.index(c)
        unit = "rad" if k < model.n_q else "rad/s"
        data[c] = (y[k] + rng.normal(0.0, noise, t.size), unit)
    return MeasuredRecord.from_arrays(t, data)


VISCOUS = {"c_visc_theta_p": 0.02, "tau_c_theta_p": 0.0}


def test_recovers_damping_length_and_initial_state(pendulum):
    t = np.arange(0.0, 10.0, 0.01)
    rec = _record(pendulum, VISCOUS, [0.4, 0.0], t, noise=0.002, seed=11)
    r = fit(pendulum, rec, ["c_visc_theta_p", "l_p"],
            guess={"tau_c_theta_p": 0.0, "c_visc_theta_p": 0.01, "l_p": 0.25})
    assert r.converged and r.trusted, r.reasons
    for name, true in (("c_visc_theta_p", 0.02), ("l_p", 0.27801)):
        assert abs(r.estimates[name] - true) < 4 * r.standard_errors[name]
        assert abs(r.estimates[name] / true - 1) < 0.01
    assert np.allclose(r.initial_states[0], [0.4, 0.0], atol=5e-3)
    # the noise level is estimated from the residuals: s^2 ~ 1, sigma ~ 0.002 rad
    assert r.noise[0]["theta_p"] == pytest.approx(0.002, rel=0.1)
    assert r.identifiability.rank == r.identifiability.size == 4


def test_two_channels_and_several_records(pendulum):
    t = np.arange(0.0, 6.0, 0.02)
    recs = [_record(pendulum, VISCOUS, x0, t, noise=0.003, seed=s,
                    channels=("theta_p", "theta_p_dot"))
            for s, x0 in ((1, [0.3, 0.0]), (2, [-0.2, 0.5]))]
    recs = [MeasuredRecord(time=r.time, channels=r.channels, units=r.units, source=f"r{k}")
            for k, r in enumerate(recs)]
    r = fit(pendulum, recs, ["c_visc_theta_p"], guess={"tau_c_theta_p": 0.0})
    assert r.trusted, r.reasons
    assert abs(r.estimates["c_visc_theta_p"] - 0.02) < 4 * r.standard_errors["c_visc_theta_p"]
    assert np.allclose(r.initial_states[1], [-0.2, 0.5], atol=1e-2)


@pytest.mark.slow
def test_95_percent_intervals_cover_the_truth(pendulum):
    """50 seeded records of a viscously damped pendulum: each parameter's 95 % interval
    holds the truth in 90-99 % of them (45..49 of 50)."""
    t = np.arange(0.0, 6.0, 0.05)
    clean = _decay(pendulum, VISCOUS, [0.4, 0.0], t)[0]
    truth = {"c_visc_theta_p": 0.02, "l_p": 0.27801}
    hits = dict.fromkeys(truth, 0)
    for seed in range(50):
        y = clean + np.random.default_rng(seed).normal(0.0, 0.002, t.size)
        rec = MeasuredRecord.from_arrays(t, {"theta_p": (y, "rad")})
        r = fit(pendulum, rec, list(truth), interval=10,
                guess={"tau_c_theta_p": 0.0, "c_visc_theta_p": 0.01})
        assert r.converged
        for name, v in truth.items():
            lo, hi = r.intervals[name]
            hits[name] += lo <= v <= hi
    for name, h in hits.items():
        assert 45 <= h <= 49, (name, h)


def test_fitted_damping_equals_the_decay_slope_method(pendulum):
    """On one small-amplitude decay record the fitted viscous coefficient gives the damping
    ratio that eq. 5.23 (exact log-decrement form) reads from the record's peaks."""
    from gimbalsym.ship.model_tests import damping_ratio_from_decay, decay_slope
    from gimbalsym.simulation.decay import extrema

    t = np.arange(0.0, 12.0, 0.01)
    rec = _record(pendulum, {"c_visc_theta_p": 0.01, "tau_c_theta_p": 0.0}, [0.05, 0.0], t,
                  noise=2e-5, seed=5)
    r = fit(pendulum, rec, ["c_visc_theta_p"], guess={"tau_c_theta_p": 0.0})
    assert r.trusted, r.reasons
    m, l_, g = 1.23934, 0.27801, 9.81
    inertia, omega_n = m * l_**2, math.sqrt(g / l_)
    zeta_fit = r.estimates["c_visc_theta_p"] / (2 * omega_n * inertia)
    _, peaks = extrema(rec.time, rec.channels["theta_p"])
    zeta_decay = damping_ratio_from_decay(decay_slope(peaks), exact=True)
    # the peak method's accuracy on this record: peaks (parabolic refinement at 100 Hz,
    # noise 2e-5 rad on 0.05 rad) read to a few 1e-4 of their size; measured 0.17 %
    assert zeta_fit == pytest.approx(zeta_decay, rel=5e-3)


def test_table_5_1_coulomb_friction_is_recovered_from_a_decay(pendulum):
    """A synthetic decay with Table 5.1's theta_p friction (0.01743 N*m) gives it back."""
    t = np.arange(0.0, 6.0, 0.005)
    rec = _record(pendulum, {}, [0.5, 0.0], t, noise=0.001, seed=3)
    r = fit(pendulum, rec, ["tau_c_theta_p"], guess={"tau_c_theta_p": 0.01}, interval=20)
    assert r.converged, r.reasons
    est, se = r.estimates["tau_c_theta_p"], r.standard_errors["tau_c_theta_p"]
    assert abs(est - 0.01743) < 4 * se and abs(est / 0.01743 - 1) < 0.02


def test_table_5_1_friction_of_both_planes_from_a_gimbal_decay():
    """A free decay of ``full_gimbal`` (CVODES, both planes displaced, the catalogue's
    smooth sign 0.001 rad/s) with Table 5.1's torques, 0.01743 N*m (theta_p) and 0.02561
    N*m (phi_p), gives both back from a start at 0.01 N*m."""
    from gimbalsym.simulation import ZeroExcitation, simulate

    model = gimbalsym.load_model("full_gimbal")
    table = {"tau_c_theta_p": 0.01743, "tau_c_phi_p": 0.02561}
    sim = simulate(model, ZeroExcitation(), duration=6.0, parameters=table,
                   x0=[0.3, -0.25, 0.0, 0.0], method="cvodes", dt=0.01, rtol=1e-10,
                   atol=1e-12)
    rng = np.random.default_rng(51)
    rec = MeasuredRecord.from_arrays(sim.t, {
        c: (sim.x[:, k] + rng.normal(0.0, 0.001, sim.t.size), "rad")
        for k, c in enumerate(model.coordinates)}, source="gimbal decay")
    r = fit(model, rec, list(table), guess=dict.fromkeys(table, 0.01), absent_inputs="zero")
    assert r.trusted, r.reasons
    for name, value in table.items():
        assert abs(r.estimates[name] - value) < 4 * r.standard_errors[name], name
        assert r.estimates[name] == pytest.approx(value, rel=0.01)


def test_wrong_friction_model_is_untrusted(pendulum):
    """Fitting viscous damping to a Coulomb decay leaves coloured residuals: untrusted."""
    t = np.arange(0.0, 6.0, 0.01)
    rec = _record(pendulum, {}, [0.5, 0.0], t, noise=0.001, seed=4)
    r = fit(pendulum, rec, ["c_visc_theta_p"], guess={"tau_c_theta_p": 0.0})
    assert not r.trusted
    assert any("not white" in s for s in r.reasons)


@pytest.fixture(scope="module")
def product_model():
    """``J thdd = -a b sin th - c thd``: ``a`` and ``b`` enter only as their product."""
    import sympy as sp

    from gimbalsym.symbolic.forces import ViscousDamping

    t = sp.Symbol("t")
    th = sp.Function("th")(t)
    J, a, b, c = sp.symbols("J a b c", positive=True)
    lag = J * th.diff(t) ** 2 / 2 - a * b * (1 - sp.cos(th))
    eom = gimbalsym.derive(lag, [th], forces=[ViscousDamping(th, c)])
    return gimbalsym.generate(eom, name="product_pendulum",
                              parameters={"J": 0.1, "a": 2.0, "b": 1.5, "c": 0.02})


def test_a_product_pair_is_reported_unidentifiable(product_model):
    t = np.arange(0.0, 8.0, 0.02)
    y = _decay(product_model, {}, [0.3, 0.0], t)[0]
    y = y + np.random.default_rng(9).normal(0.0, 0.002, t.size)
    rec = MeasuredRecord.from_arrays(t, {"th": (y, "rad")})
    r = fit(product_model, rec, ["a", "b", "c"], guess={"a": 1.0, "b": 1.0})
    ident = r.identifiability
    assert ident.rank == ident.size - 1 and not r.trusted
    assert ident.unidentifiable == ("a", "b")
    (combo,) = ident.combinations
    w = dict(combo.weights)  # relative units: d ln a - d ln b (the product is fixed)
    assert w["a"] == pytest.approx(-w["b"], rel=1e-3) and abs(w["a"]) > 0.7
    assert r.intervals["a"] == (-math.inf, math.inf) == r.intervals["b"]
    # the product itself and the separate damping are determined
    assert r.estimates["a"] * r.estimates["b"] == pytest.approx(3.0, rel=0.01)
    assert abs(r.estimates["c"] - 0.02) < 4 * r.standard_errors["c"]


def test_csv_and_netcdf_round_trip(tmp_path, pendulum):
    t = np.arange(0.0, 2.0, 0.01)
    rec = MeasuredRecord.from_arrays(t, {"theta_p": (np.sin(t), "deg"),
                                         "theta_p_dot": (np.cos(t), "deg/s")})
    assert rec.units["theta_p"] == "rad" and rec.channels["theta_p"][50] == pytest.approx(
        math.radians(math.sin(0.5)))
    back = read_record(write_csv(rec, tmp_path / "r.csv"))
    assert back.units == rec.units
    assert np.allclose(back.channels["theta_p"], rec.channels["theta_p"], rtol=0, atol=1e-15)
    import xarray as xr

    ds = xr.Dataset({"theta_p": ("time", np.degrees(rec.channels["theta_p"]), {"units": "deg"})},
                    coords={"time": ("time", t * 1e3, {"units": "ms"})})
    ds.to_netcdf(tmp_path / "r.nc")
    nc = read_record(tmp_path / "r.nc")
    assert np.allclose(nc.time, t) and np.allclose(nc.channels["theta_p"],
                                                   rec.channels["theta_p"])
    with pytest.raises(ValueError):
        rec.channels["theta_p"][0] = 1.0  # immutable


@pytest.mark.parametrize("mutate, match", [
    (lambda t, y: (t, np.where(np.arange(t.size) == 7, np.nan, y)), "NaN"),
    (lambda t, y: (np.concatenate([t[:50], t[51:]]), np.concatenate([y[:50], y[51:]])),
     "not uniformly sampled"),
    (lambda t, y: (t[::-1], y), "not increasing"),
])
def test_bad_records_are_refused(mutate, match):
    t0 = np.arange(0.0, 5.0, 0.01)
    t, y = mutate(t0, np.sin(t0))
    with pytest.raises(InputError, match=match):
        MeasuredRecord.from_arrays(t, {"theta_p": (y, "rad")})


def test_bad_channels_and_lengths_are_refused(tmp_path, pendulum):
    t = np.arange(0.0, 5.0, 0.01)
    with pytest.raises(InputError, match="no channel 'phi_p'"):
        fit(pendulum, MeasuredRecord.from_arrays(t, {"phi_p": (np.sin(t), "rad")}), ["l_p"])
    with pytest.raises(InputError, match="unit 'm/s'"):
        fit(pendulum, MeasuredRecord.from_arrays(t, {"theta_p": (np.sin(t), "m/s")}),
            ["l_p"])
    short = np.arange(0.0, 0.5, 0.01)
    with pytest.raises(InputError, match="shorter than the slowest mode"):
        fit(pendulum, MeasuredRecord.from_arrays(short, {"theta_p": (short, "rad")}),
            ["l_p"])
    with pytest.raises(InputError, match="no parameter"):
        fit(pendulum, MeasuredRecord.from_arrays(t, {"theta_p": (t, "rad")}), ["L_p"])
    (tmp_path / "nounit.csv").write_text("time [s],theta_p\n" + "".join(
        f"{k * 0.01},0.1\n" for k in range(20)))
    with pytest.raises(InputError, match="has no unit"):
        read_record(tmp_path / "nounit.csv")
    full = gimbalsym.load_model("full_gimbal")
    with pytest.raises(InputError, match="are not measured"):
        fit(full, MeasuredRecord.from_arrays(t, {"theta_p": (np.sin(t), "rad")}),
            ["tau_c_theta_p"])


def test_cli_identify_contract(tmp_path, pendulum, capsys):
    """``gimbalsym identify``: results files and --json (exit 0), a wrong friction model
    (exit 1, untrusted), a bad record (exit 2, one line)."""
    import json

    from gimbalsym.cli import main

    t = np.arange(0.0, 6.0, 0.01)
    good = _record(pendulum, VISCOUS, [0.4, 0.0], t, noise=0.002, seed=21)
    write_csv(good, tmp_path / "good.csv")
    out = tmp_path / "res"
    code = main(["identify", "--model", "simple_pendulum", "--data", str(tmp_path / "good.csv"),
                 "--fit", "c_visc_theta_p", "--set", "tau_c_theta_p=0", "--out", str(out),
                 "--json"])
    doc = json.loads(capsys.readouterr().out)
    assert code == 0 and doc["trusted"], doc["reasons"]
    entry = doc["parameters"]["c_visc_theta_p"]
    assert entry["unit"] == "N*m*s/rad" and entry["ci95"][0] < 0.02 < entry["ci95"][1]
    assert json.loads((out / "identify.json").read_text())["fisher_rank"] == 3
    res = read_record(out / "residuals_0.csv")
    assert np.std(res.channels["theta_p"]) == pytest.approx(0.002, rel=0.15)
    coulomb = _record(pendulum, {}, [0.5, 0.0], t, noise=0.001, seed=4)
    write_csv(coulomb, tmp_path / "coulomb.csv")
    code = main(["identify", "--model", "simple_pendulum", "--data",
                 str(tmp_path / "coulomb.csv"), "--fit", "c_visc_theta_p", "--set",
                 "tau_c_theta_p=0"])
    assert code == 1 and "NOT TRUSTED" in capsys.readouterr().out
    (tmp_path / "bad.csv").write_text("time [s],theta_p [rad]\n" + "".join(
        f"{k * 0.01},{'nan' if k == 3 else 0.1}\n" for k in range(700)))
    code = main(["identify", "--model", "simple_pendulum", "--data", str(tmp_path / "bad.csv"),
                 "--fit", "l_p"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "NaN" in err[0]


def test_gauss_newton_and_exact_hessian_reach_one_optimum(pendulum):
    """The Hessian choice changes IPOPT's path, not the least-squares optimum."""
    t = np.arange(0.0, 6.0, 0.02)
    rec = _record(pendulum, VISCOUS, [0.3, 0.0], t, noise=0.002, seed=8)
    kw = {"guess": {"tau_c_theta_p": 0.0, "c_visc_theta_p": 0.01}}
    gn = fit(pendulum, rec, ["c_visc_theta_p", "l_p"], **kw)
    ex = fit(pendulum, rec, ["c_visc_theta_p", "l_p"], hessian="exact", **kw)
    assert gn.converged and ex.converged
    for n in gn.fitted:
        assert gn.estimates[n] == pytest.approx(ex.estimates[n], rel=1e-6)
        assert gn.standard_errors[n] == pytest.approx(ex.standard_errors[n], rel=1e-4)


def test_measured_pivot_motion_drives_the_fit():
    """A base-excited pendulum (CVODES, exact harmonic pivot motion) fitted with the
    sampled pivot channels as measured inputs (linear between samples)."""
    from gimbalsym.excitation import PIVOT_CHANNELS
    from gimbalsym.simulation import HarmonicExcitation, simulate

    model = gimbalsym.load_model("driven_pendulum")
    truth = {"c_visc_theta_p": 0.02, "tau_c_theta_p": 0.0}
    exc = HarmonicExcitation(amplitude=0.02, frequency_hz=0.9)
    sim = simulate(model, exc, duration=8.0, parameters=truth, method="cvodes", dt=0.01,
                   rtol=1e-10, atol=1e-12)
    u = exc.values(sim.t)
    chans = {s.name: (u[:, PIVOT_CHANNELS.index(s.name)], s.unit)
             for s in model.metadata.inputs}
    rng = np.random.default_rng(17)
    chans["theta_p"] = (sim.x[:, 0] + rng.normal(0.0, 0.002, sim.t.size), "rad")
    rec = MeasuredRecord.from_arrays(sim.t, chans, inputs=model.inputs)
    r = fit(model, rec, ["c_visc_theta_p", "l_p"],
            guess={"tau_c_theta_p": 0.0, "c_visc_theta_p": 0.01, "l_p": 0.25})
    assert r.trusted, r.reasons
    for name, true in (("c_visc_theta_p", 0.02), ("l_p", 0.27801)):
        assert abs(r.estimates[name] - true) < 4 * r.standard_errors[name], name
    # without the pivot motion the same record is refused, not fitted as a free decay
    free = MeasuredRecord.from_arrays(sim.t, {"theta_p": chans["theta_p"]})
    with pytest.raises(InputError, match="not measured"):
        fit(model, free, ["l_p"])
