"""Irregular seas (issue 10 section 2): elevation, BEM wave forces, ship motion, statistics.

Model-scale sea states for the HMS Queen Mary model (Bretschneider H_s = 0.04 m,
T_z = 1.2 s: peak 3.7 rad/s, inside the coarse Capytaine data 0.5-12 rad/s).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from scipy import signal, stats

import gimbalsym
from gimbalsym.errors import InputError
from gimbalsym.excitation.irregular_waves import (
    SeaComponents,
    discretise_sea,
    irregular_ship_motion,
    irregular_wave_forces,
)
from gimbalsym.excitation.ship import ShipMotionExcitation
from gimbalsym.hydro.memory import radiation_memory
from gimbalsym.simulation.cummins import cummins_model
from gimbalsym.simulation.irregular_power import confidence_interval, mean_harvested_power
from gimbalsym.simulation.sampled_rk4 import simulate_tabulated
from gimbalsym.simulation.system import System
from gimbalsym.waves import Bretschneider, Jonswap, TabulatedSpectrum, global_sea_states
from gimbalsym.waves.timeseries import realisation

pytest.importorskip("capytaine")

SEA = Bretschneider(hs=0.04, tz=1.2)
OMEGA = np.arange(0.5, 12.001, 0.5)


@pytest.fixture(scope="module")
def hydro(coarse_hydro):
    """The coarse-panel data of tests/conftest.py (shared with tests/simulation/test_cummins.py)."""
    return coarse_hydro


@pytest.fixture(scope="module")
def memory(hydro):
    return radiation_memory(hydro, viscous_damping=[0.0, float(hydro.damping[0, 1, 1]), 0.0])


def welch_band(x, fs, nperseg):
    """Welch PSD in rad/s units (S(omega) = S_f / 2 pi) and its 95 % chi^2 factors."""
    f, p = signal.welch(x, fs=fs, nperseg=nperseg)
    nu = 2 * (x.size // nperseg)  # non-overlapping segments: a conservative dof count
    lo, hi = nu / stats.chi2.ppf(0.975, nu), nu / stats.chi2.ppf(0.025, nu)
    return 2 * math.pi * f, p / (2 * math.pi), lo, hi


# ----------------------------------------------------------------- the sea itself
def test_elevation_is_the_timeseries_realisation():
    sea = discretise_sea(SEA, seed=7, duration=600.0)
    assert sea.period_s == pytest.approx(1200.0)
    t = np.sort(np.random.default_rng(0).uniform(0.0, 600.0, 500))  # non-uniform: no FFT
    want = realisation(SEA, t, seed=7, domega=math.pi / 600.0, omega_max=sea.omega[-1])
    np.testing.assert_allclose(sea.elevation(t), want, rtol=0, atol=1e-12)
    assert sea.variance == pytest.approx(SEA.variance, rel=1e-3)


@pytest.mark.slow
@pytest.mark.parametrize("spectrum", [SEA, Jonswap.from_zero_crossing_period(0.04, 1.2)],
                         ids=["bretschneider", "jonswap"])
def test_welch_spectrum_of_the_elevation_recovers_the_input(spectrum):
    T, dt = 1200.0, 0.2
    sea = discretise_sea(spectrum, seed=3, duration=T)
    n = int(round(T / dt))
    # the record's FFT synthesis (equal to the direct sum to 1e-13: tests/cli/test_command_paths.py)
    w, S, lo, hi = welch_band(sea.elevation_on_grid(0.0, dt, n), 1 / dt, 512)
    want = spectrum.density(w)
    band = want > 0.05 * want.max()
    inside = (S[band] >= lo * want[band]) & (S[band] <= hi * want[band])
    assert inside.mean() >= 0.9, inside.mean()
    assert np.trapezoid(S, w) == pytest.approx(spectrum.variance, rel=0.03)


def test_equal_energy_components_share_the_variance():
    sea = discretise_sea(SEA, seed=1, duration=3 * 3600.0, spacing="equal_energy",
                         omega_range=(0.5, 12.0), n_components=150)
    assert sea.period_s is None and sea.omega.size == 150
    np.testing.assert_allclose(sea.amplitude, sea.amplitude[0], rtol=1e-3)
    inside = float(SEA.cumulative(12.0) - SEA.cumulative(0.5))
    assert sea.variance == pytest.approx(inside, rel=1e-3)
    assert np.all(np.diff(sea.omega) > 0) and 0.5 < sea.omega[0] and sea.omega[-1] < 12.0


def test_directional_spreading_keeps_the_variance_and_makes_head_seas_roll():
    from gimbalsym.ship.catalogue import get_ship
    from gimbalsym.ship.hydrodynamics import from_analytic

    # spreading needs every heading (0-180 deg and mirror images): the analytic source
    hydro = from_analytic(get_ship("hms_queen_mary_model"), omega=OMEGA,
                          heading_deg=np.arange(0.0, 180.1, 15.0))
    long = discretise_sea(SEA, seed=2, duration=300.0)
    short = discretise_sea(SEA, seed=2, duration=300.0, spreading_s=4.0, n_directions=7)
    assert short.omega.size == 7 * long.omega.size
    assert short.variance == pytest.approx(long.variance, rel=1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        f_long = irregular_wave_forces(hydro, long, heading_deg=180.0)
        f_short = irregular_wave_forces(hydro, short, heading_deg=180.0)
    t = np.arange(0.0, 300.0, 0.05)
    roll_long = np.std(f_long.values(t)[:, 1])
    roll_short = np.std(f_short.values(t)[:, 1])
    assert roll_long < 1e-9 * np.std(f_long.values(t)[:, 0])  # long-crested head seas
    assert roll_short > 1e-3 * np.std(f_short.values(t)[:, 0])


def test_forces_are_the_per_frequency_sum_of_the_bem_excitation(hydro):
    sea = SeaComponents(np.array([3.0, 6.0]), np.array([0.01, 0.02]), np.array([0.3, 1.1]),
                        np.zeros(2), None, "equal_energy", 0)
    exc = irregular_wave_forces(hydro, sea, heading_deg=150.0)
    t = np.linspace(0.0, 10.0, 101)
    want = sum(a * np.real(hydro.at(w, 150.0).excitation[None, :]
                           * np.exp(1j * (w * t + p))[:, None])
               for w, a, p in zip(sea.omega, sea.amplitude, sea.phase, strict=True))
    np.testing.assert_allclose(exc.values(t), want, rtol=1e-12, atol=1e-12)
    # the CasADi expression is the same sum
    import casadi as ca
    f = exc.function()
    np.testing.assert_allclose(np.asarray(f(2.5, exc.theta)).ravel(), exc.values(2.5)[0],
                               rtol=1e-12)
    # one-way pivot excitation: per component, the regular ShipMotionExcitation
    piv = irregular_ship_motion(hydro, sea, heading_deg=150.0)
    for k, (w, a) in enumerate(zip(sea.omega, sea.amplitude, strict=True)):
        one = ShipMotionExcitation.from_hydrodynamics(hydro, frequency_hz=w / (2 * math.pi),
                                                      heading_deg=150.0, wave_amplitude=a)
        np.testing.assert_allclose(piv.phasors[:, k], one.phasor_vector(), rtol=1e-10)
    assert isinstance(ca.DM(exc.theta), ca.DM)


# ------------------------------------------------------------ ship in irregular seas
def test_bare_hull_motion_spectra_equal_rao_squared_times_spectrum(hydro, memory):
    model = cummins_model(gimbalsym.load_model("ship_3dof"), memory)
    T, dt, skip = 2400.0, 0.05, 200.0
    sea = discretise_sea(SEA, seed=11, duration=T)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # ~1 % of the variance is below 0.5 rad/s
        exc = irregular_wave_forces(hydro, sea, heading_deg=150.0)
    system = System(model, channels=exc.channels, energy=False)
    sim = simulate_tabulated(system, exc, duration=T, dt=dt, substeps=5)[0]
    x = sim.x[sim.t >= skip][:, :3]
    for d in range(3):
        w, S, lo, hi = welch_band(x[:, d] - x[:, d].mean(), 1 / dt, 2048)
        sel = (w >= 1.0) & (w <= 11.5)
        rao = hydro.rao(omega=w[sel], heading_deg=[150.0])[:, 0, d]
        want = np.abs(rao) ** 2 * SEA.density(w[sel])
        band = want > 0.05 * want.max()
        ratio = S[sel][band] / want[band]
        inside = (ratio >= lo) & (ratio <= hi)
        assert inside.mean() >= 0.85, (d, inside.mean())
        # variances: the band-integrated spectra agree to a few per cent
        got = np.trapezoid(S[sel], w[sel])
        exp = np.trapezoid(want, w[sel])
        assert got == pytest.approx(exp, rel=0.06), (d, got, exp)


def test_variance_of_mean_harvested_power_shrinks_like_one_over_run_length(hydro, memory):
    model = cummins_model(gimbalsym.load_model("ship_full_gimbal"), memory)
    pto = {"c_pto_theta_p": 0.05, "c_pto_phi_p": 0.05}
    system = System(model, channels=("F3", "F4", "F5"), energy=True)
    p = system.parameter_vector(pto)
    runs = {T: mean_harvested_power(system, hydro, SEA, heading_deg=150.0, seeds=range(24),
                                    duration=T, parameters=p) for T in (150.0, 600.0)}
    short, long = runs[150.0], runs[600.0]
    assert np.all(long.per_seed > 0)
    ratio = np.var(long.per_seed, ddof=1) / np.var(short.per_seed, ddof=1)
    assert 0.08 < ratio < 0.75, ratio  # expected 1/4; 24 seeds: 95 % band ~[0.11, 0.57]
    # the confidence interval: Student t over seeds, ~halved by 4x the run length,
    # and the short runs' interval holds the long runs' mean
    n = len(short.seeds)
    want = stats.t.ppf(0.975, n - 1) * np.std(short.per_seed, ddof=1) / math.sqrt(n)
    assert short.half_width == pytest.approx(want, rel=1e-12)
    assert 0.3 < long.half_width / short.half_width < 0.85
    lo, hi = short.interval
    assert lo < long.mean < hi


def test_confidence_interval_bad_input(hydro, memory):
    with pytest.raises(InputError, match="at least 2 finite values"):
        confidence_interval([1.0])
    with pytest.raises(InputError, match="level"):
        confidence_interval([1.0, 2.0], level=1.5)
    model = cummins_model(gimbalsym.load_model("ship_3dof"), memory)
    with pytest.raises(InputError, match="energy=True"):
        mean_harvested_power(System(model, channels=("F3", "F4", "F5"), energy=False), hydro,
                             SEA, heading_deg=150.0, seeds=[0, 1], duration=10.0)
    with pytest.raises(InputError, match="seed must be an integer"):
        mean_harvested_power(System(model, channels=("F3", "F4", "F5")), hydro, SEA,
                             heading_deg=150.0, seeds=[0, 1.5], duration=10.0)


# ----------------------------------------------------------------------- bad input
@pytest.mark.parametrize("seed", [1.5, "3", True, None, -1])
def test_seed_must_be_an_integer(seed):
    with pytest.raises(InputError, match="seed") as err:
        discretise_sea(SEA, seed=seed, duration=100.0)
    assert "\n" not in str(err.value)


def test_run_longer_than_the_repeat_period_is_refused():
    with pytest.raises(InputError, match=r"duration_s = 700 s is longer than the repeat "
                                         r"period .* 628\.3"):
        discretise_sea(SEA, seed=0, duration=700.0, domega=0.01)


def test_run_too_short_for_the_spectrum_is_refused():
    with pytest.raises(InputError, match=r"duration_s = 5 s is too short"):
        discretise_sea(SEA, seed=0, duration=5.0)


def test_spectrum_outside_the_data_range_warns_with_the_fraction(hydro):
    mean = global_sea_states()["mean"].spectrum()  # full-scale sea on a model-scale ship
    sea = discretise_sea(mean, seed=0, duration=3600.0, spacing="equal_energy",
                         n_components=200)
    with pytest.warns(UserWarning, match=r"\d+\.\d% of the variance .* outside the "
                                         r"hydrodynamic data range \[0.5, 12\] rad/s"):
        irregular_wave_forces(hydro, sea, heading_deg=180.0)
    swell = TabulatedSpectrum([0.05, 0.2, 0.3, 0.4], [0.0, 1.0, 1.0, 0.0])
    sea = discretise_sea(swell, seed=0, duration=3600.0, spacing="equal_energy",
                         omega_range=(0.05, 0.4), n_components=50)
    with pytest.raises(InputError, match="no energy inside the hydrodynamic data range"):
        irregular_wave_forces(hydro, sea, heading_deg=180.0)


def test_heading_outside_the_data_is_refused(hydro):
    sea = discretise_sea(SEA, seed=0, duration=300.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(InputError, match=r"wave_heading_deg = 90 deg is out of range"):
            irregular_wave_forces(hydro, sea, heading_deg=90.0)
        # the mirror image of 150 deg is data
        irregular_wave_forces(hydro, sea, heading_deg=210.0)
