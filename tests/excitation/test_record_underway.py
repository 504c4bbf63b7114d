"""Elevation records met under way (gimbalsym.excitation.record_underway, issue 19 §3).

A regular wave ``eta = a cos(omega t)`` recorded at a fixed point that the ship passes at
the record's start is, at the ship's moving origin, ``a cos(omega_e t)`` with
``omega_e = omega - k U cos mu``: its forces must be :class:`RegularWaveForces`' of that
wave at speed (thesis convention: phase relative to the elevation at the moving origin),
to round-off, in head, beam and following seas (an overtaken wave too).  The same wave
recorded on the moving ship is ``a cos(omega_e t)``: its forces must be the same.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from gimbalsym.constants import G
from gimbalsym.errors import InputError
from gimbalsym.excitation.elevation_record import ElevationRecord, elevation_record_forces
from gimbalsym.excitation.record_underway import (
    elevation_at_ship,
    record_components,
    record_forces_under_way,
)
from gimbalsym.excitation.waves import RegularWaveForces
from gimbalsym.ship.catalogue import get_ship
from gimbalsym.ship.hydrodynamics import from_analytic
from gimbalsym.waves.encounter import encounter_frequency, wave_frequencies

DT, N = 0.05, 4000  # a 200 s record; FFT bins 2 pi / 200 rad/s
T = DT * N
U = 0.5  # m/s, Fn 0.10 on the Queen Mary model
A = 0.01  # m


@pytest.fixture(scope="module")
def hydro():
    ship = get_ship("hms_queen_mary_model").replace(speed=U)
    return from_analytic(ship, omega=np.linspace(1.0, 16.0, 61),
                         heading_deg=[0.0, 90.0, 135.0, 180.0])


def _record(omega: float, frame: str) -> ElevationRecord:
    t = np.arange(N) * DT
    return ElevationRecord(t=t, elevation=A * np.cos(omega * t), source="regular",
                           frame=frame)


def _regular(hydro, omega: float, heading: float) -> RegularWaveForces:
    return RegularWaveForces(hydrodynamics=hydro, frequency_hz=omega / (2 * math.pi),
                             heading_deg=heading, wave_amplitude=A)


def _bin(m: int) -> float:
    return 2 * math.pi * m / T


@pytest.mark.parametrize("heading, m", [(180.0, 80), (135.0, 100), (90.0, 120), (0.0, 100),
                                        (0.0, 330)])
def test_fixed_point_record_is_the_regular_wave_met_at_omega_e(hydro, heading, m):
    """Fixed-point record of a wave on an FFT bin: the forces equal RegularWaveForces at
    speed (m = 330 in following seas: omega = 10.4 rad/s > g/U, a wave the ship
    overtakes, conjugated)."""
    omega = _bin(m)
    exc = elevation_record_forces(hydro, _record(omega, "fixed"), heading_deg=heading)
    ref = _regular(hydro, omega, heading)
    t = np.linspace(0.0, 150.0, 1501)
    got, want = exc.values(t), ref.values(t)
    assert np.max(np.abs(got - want)) <= 1e-9 * np.max(np.abs(want))
    we = float(encounter_frequency(omega, speed=U, heading_deg=heading))
    assert ref.omega == pytest.approx(we, rel=1e-12)
    assert exc.record_offset_s == 0.0 and exc.half_length_s == 0.0
    assert exc.duration_s == pytest.approx(T - DT)
    if heading == 180.0:  # head seas meet it faster: omega_e = omega + omega^2 U / g
        assert we == pytest.approx(omega + omega**2 * U / G, rel=1e-12)
    # the elevation the ship meets is a cos(omega_e t)
    eta = elevation_at_ship(record_components(_record(omega, "fixed")), t,
                            heading_deg=heading, speed=U)
    assert np.max(np.abs(eta - A * np.cos(we * t))) <= 1e-9 * A


@pytest.mark.parametrize("heading", [180.0, 135.0, 90.0])
def test_ship_frame_record_is_already_encountered(hydro, heading):
    """A record on the ship of the same wave, ``a cos(omega_e t)`` on an FFT bin, is driven
    by the wave frequency that meets the ship at omega_e: the same forces."""
    we = _bin(150)
    omega = float(wave_frequencies(we, speed=U, heading_deg=heading)[0])
    exc = elevation_record_forces(hydro, _record(we, "ship"), heading_deg=heading)
    ref = _regular(hydro, omega, heading)
    assert ref.omega == pytest.approx(we, rel=1e-12)
    t = np.linspace(0.0, 150.0, 1501)
    got, want = exc.values(t), ref.values(t)
    assert np.max(np.abs(got - want)) <= 1e-9 * np.max(np.abs(want))
    assert exc.period_s == pytest.approx(T)  # the record's FFT grid: it repeats


def test_frames_agree_at_rest():
    """At rest the ship does not move: both frames are the kernel route, the same forces."""
    hydro0 = from_analytic(get_ship("hms_queen_mary_model"), omega=np.linspace(1.0, 16.0, 61),
                           heading_deg=[180.0])
    t = np.arange(N) * DT
    rng = np.random.default_rng(5)
    eta = 0.005 * np.convolve(rng.standard_normal(N), np.ones(8) / 8, mode="same")
    fixed = elevation_record_forces(hydro0, ElevationRecord(t=t, elevation=eta),
                                    heading_deg=180.0)
    ship = elevation_record_forces(hydro0, ElevationRecord(t=t, elevation=eta, frame="ship"),
                                   heading_deg=180.0)
    s = np.linspace(0.0, fixed.duration_s, 500)
    assert np.array_equal(fixed.values(s), ship.values(s))
    assert fixed.half_length_s > 0.0  # the kernel route


def test_record_components_rebuild_the_record():
    rng = np.random.default_rng(3)
    eta = 0.01 * rng.standard_normal(N)
    eta -= eta.mean()
    rec = ElevationRecord(t=10.0 + np.arange(N) * DT, elevation=eta)
    sea = record_components(rec)
    nyq = np.fft.rfft(eta)[-1].real / N  # the dropped Nyquist term (N even)
    back = sea.elevation(rec.t - 10.0) + nyq * np.cos(math.pi * np.arange(N))
    assert np.max(np.abs(back - eta)) <= 1e-9 * np.max(np.abs(eta))  # sum of 2000 cosines
    assert sea.period_s == pytest.approx(T)


def test_refusals(hydro):
    rec = _record(_bin(150), "ship")
    with pytest.raises(InputError, match="following or quartering seas"):
        elevation_record_forces(hydro, rec, heading_deg=30.0)
    with pytest.raises(InputError, match="frame"):
        ElevationRecord(t=rec.t, elevation=rec.elevation, frame="boat")
    with pytest.raises(InputError, match="at rest"):
        record_forces_under_way(from_analytic(get_ship("hms_queen_mary_model"),
                                              omega=[2.0, 4.0], heading_deg=[180.0]),
                                rec, heading_deg=180.0)
