"""The time domain of the ship under way (issue 19 §3).

* A regular wave of frequency omega met at speed U drives ``ship_3dof`` at the encounter
  frequency omega_e = |omega - k U cos mu| (FFT peak at omega_e to the FFT resolution,
  far from omega) at head, bow, beam, quartering and following headings, including a
  wave the ship overtakes; the steady response equals the frequency-domain RAO under way
  (1 % amplitude, 2 deg phase).
* Irregular seas under way: each wave component is met at its own encounter frequency
  (exact folding in following seas) with the excitation phase of the wave; the radiation
  memory refuses data under way.
* The energy audit of the moving ship closes with the work of the forward-speed terms
  and does not close without it.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import gimbalsym
from gimbalsym.constants import G
from gimbalsym.errors import InputError
from gimbalsym.excitation import excitation_from_record
from gimbalsym.excitation.irregular_waves import SeaComponents, irregular_wave_forces
from gimbalsym.excitation.waves import WAVE_FORCE_CHANNELS, RegularWaveForces
from gimbalsym.hydro.memory import radiation_memory
from gimbalsym.hydro.underway import UnderwayHydrodynamics
from gimbalsym.ship.catalogue import get_ship
from gimbalsym.ship.hydrodynamics import from_analytic
from gimbalsym.simulation.integrators import simulate, simulate_batch
from gimbalsym.simulation.ship_runs import harmonics
from gimbalsym.simulation.speed_audit import speed_audit
from gimbalsym.simulation.system import System

SHIP = get_ship("hms_queen_mary_model")
U = 0.2 * math.sqrt(G * 2.46)  # Fn 0.2 at L_WL = 2.46 m: 0.98 m/s
GRID = np.linspace(1.0, 16.0, 61)
HEADINGS = [0.0, 45.0, 90.0, 135.0, 180.0]
#: (wave frequency [rad/s], heading [deg]); the last one is overtaken (omega > g / U)
CASES = [(4.0, 180.0), (4.0, 135.0), (4.0, 90.0), (3.0, 45.0), (3.0, 0.0), (12.0, 0.0)]
ZETA = 0.01
DURATION, WINDOW = 120.0, 80.0


@pytest.fixture(scope="module")
def hydro():
    return from_analytic(SHIP.replace(speed=U), omega=GRID, heading_deg=HEADINGS)


@pytest.fixture(scope="module")
def runs(hydro):
    model = gimbalsym.load_model("ship_3dof")
    system = System(model, channels=WAVE_FORCE_CHANNELS, energy=False)
    exc = [RegularWaveForces(hydrodynamics=hydro, frequency_hz=w / (2 * math.pi),
                             heading_deg=h, wave_amplitude=ZETA) for w, h in CASES]
    P = np.array([system.parameter_vector(e.parameters) for e in exc])
    return exc, simulate_batch(system, exc, duration=DURATION, parameters=P, dt=0.01,
                               substeps=4)


def test_forces_oscillate_at_the_encounter_frequency(hydro):
    for w, h in CASES:
        e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=w / (2 * math.pi),
                              heading_deg=h, wave_amplitude=ZETA)
        signed = w - w * w / G * U * math.cos(math.radians(h))
        assert e.omega == pytest.approx(abs(signed), rel=1e-12)
        assert e.wave_omega == pytest.approx(w, rel=1e-15)
        assert e.speed == U
        # the forces are F(t) = zeta Re(F e^{i omega_e t}); conj(F) when overtaken
        p = hydro.at(w, h)
        t = np.linspace(0.0, 3.0, 31)
        want = ZETA * np.real(np.outer(np.exp(1j * abs(signed) * t), p.excitation))
        np.testing.assert_allclose(e.values(t), want, atol=1e-12 * np.max(np.abs(want)))
    at_rest = from_analytic(SHIP, omega=GRID, heading_deg=HEADINGS)
    e0 = RegularWaveForces(hydrodynamics=at_rest, frequency_hz=0.6, heading_deg=180.0,
                           wave_amplitude=ZETA)
    assert e0.omega == 2 * math.pi * 0.6 and e0.speed == 0.0  # at rest: bit for bit


def test_response_peaks_at_the_encounter_frequency(runs):
    exc, sims = runs
    for (w, h), e, sim in zip(CASES, exc, sims, strict=True):
        sel = sim.t >= DURATION - WINDOW - 1e-9
        z = sim.x[sel, 0] - np.mean(sim.x[sel, 0])
        theta = sim.x[sel, 2] - np.mean(sim.x[sel, 2])
        freq = 2 * math.pi * np.fft.rfftfreq(z.size, d=0.01)
        resolution = freq[1]
        for y in (z, theta):
            peak = freq[int(np.argmax(np.abs(np.fft.rfft(y * np.hanning(y.size)))))]
            assert abs(peak - e.omega) <= resolution, (w, h, peak, e.omega)
        if h != 90.0:  # beam seas: omega_e = omega; else the wave frequency is elsewhere
            assert abs(w - e.omega) > 5 * resolution


def test_time_domain_equals_the_rao_under_way(runs, hydro):
    exc, sims = runs
    worst_amp = worst_phase = 0.0
    for (w, h), e, sim in zip(CASES, exc, sims, strict=True):
        sel = sim.t >= DURATION - WINDOW - 1e-9
        got = harmonics(sim.t[sel], sim.x[sel][:, :3], e.omega)
        want = ZETA * hydro.rao(omega=[w], heading_deg=[h])[0, 0]
        for d in range(3):
            if abs(want[d]) < 1e-12:  # head and following seas: no roll
                assert abs(got[d]) < 1e-9
                continue
            worst_amp = max(worst_amp, abs(abs(got[d]) / abs(want[d]) - 1.0))
            worst_phase = max(worst_phase, abs(math.degrees(np.angle(got[d] / want[d]))))
    assert worst_amp < 0.01 and worst_phase < 2.0, (worst_amp, worst_phase)
    # the speed matters: the RAO at rest is measurably different
    at_rest = from_analytic(SHIP, omega=GRID, heading_deg=HEADINGS)
    w, h = CASES[0]
    assert abs(abs(at_rest.rao(omega=[w], heading_deg=[h])[0, 0, 2])
               / abs(hydro.rao(omega=[w], heading_deg=[h])[0, 0, 2]) - 1.0) > 0.05


def test_records_under_way_rebuild_the_same_forces(hydro):
    e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=12.0 / (2 * math.pi),
                          heading_deg=0.0, wave_amplitude=ZETA)
    back = excitation_from_record(json.loads(json.dumps(e.record())))
    assert back.omega == e.omega and back.speed == e.speed and back.parameters == e.parameters
    t = np.linspace(0.0, 2.0, 21)
    np.testing.assert_allclose(back.values(t), e.values(t), rtol=1e-12, atol=1e-15)
    at_rest = from_analytic(SHIP, omega=GRID, heading_deg=HEADINGS)
    rec = RegularWaveForces(hydrodynamics=at_rest, frequency_hz=0.6, heading_deg=180.0,
                            wave_amplitude=ZETA).record()
    assert "speed_m_s" not in rec and "omega_e_rad_s" not in rec  # files at rest unchanged


def test_several_speeds_and_bad_speeds(hydro):
    at_rest = from_analytic(SHIP, omega=GRID, heading_deg=HEADINGS)
    table = UnderwayHydrodynamics(tables=(at_rest, hydro))
    e = RegularWaveForces(hydrodynamics=table, frequency_hz=0.6, heading_deg=180.0,
                          wave_amplitude=ZETA, speed=U)
    ref = RegularWaveForces(hydrodynamics=hydro, frequency_hz=0.6, heading_deg=180.0,
                            wave_amplitude=ZETA)
    assert e.omega == ref.omega and e.parameters == ref.parameters
    with pytest.raises(InputError, match="speed is required"):
        RegularWaveForces(hydrodynamics=table, frequency_hz=0.6, heading_deg=180.0,
                          wave_amplitude=ZETA)
    with pytest.raises(InputError, match=r"speed = 2 m/s is out of range.*\[0, 0.98"):
        RegularWaveForces(hydrodynamics=table, frequency_hz=0.6, heading_deg=180.0,
                          wave_amplitude=ZETA, speed=2.0)
    with pytest.raises(InputError, match=r"speed = 0.5 m/s is out of range for these data"):
        RegularWaveForces(hydrodynamics=hydro, frequency_hz=0.6, heading_deg=180.0,
                          wave_amplitude=ZETA, speed=0.5)


def test_irregular_components_are_met_at_their_encounter_frequencies(hydro):
    rng = np.random.default_rng(7)
    for h, w in ((0.0, [2.0, 3.0, 5.0, 8.0, 12.0, 13.0]),  # the last two overtaken
                 (45.0, [2.0, 3.0, 5.0, 8.0, 12.0, 13.0]), (180.0, [2.0, 3.0, 5.0, 7.0])):
        w = np.array(w)
        sea = SeaComponents(w, np.full(w.size, 0.004), rng.uniform(0, 2 * np.pi, w.size),
                            np.zeros(w.size), None, "equal_energy", 7)
        forces = irregular_wave_forces(hydro, sea, heading_deg=h)
        assert forces.period_s is None
        t = np.linspace(0.0, 20.0, 401)
        want = np.zeros((t.size, 3))
        for k in range(w.size):  # the regular-wave forces of each component, phase p_k
            e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=w[k] / (2 * math.pi),
                                  heading_deg=h, wave_amplitude=0.004)
            signed = w[k] - w[k] ** 2 / G * U * math.cos(math.radians(h))
            want += e.values(t + math.copysign(1.0, signed) * sea.phase[k] / e.omega)
        np.testing.assert_allclose(forces.values(t), want, atol=1e-10 * np.max(np.abs(want)))
    # three wave frequencies, one encounter frequency (the following-sea folding)
    w1 = 2.0
    a = U / G
    we = w1 - a * w1 * w1
    roots = [(1 - math.sqrt(1 - 4 * a * we)) / (2 * a),
             (1 + math.sqrt(1 - 4 * a * we)) / (2 * a),
             (1 + math.sqrt(1 + 4 * a * we)) / (2 * a)]
    fold = SeaComponents(np.array(roots), np.full(3, 0.004), np.zeros(3), np.zeros(3), None,
                         "equal_energy", 7)
    got = irregular_wave_forces(hydro, fold, heading_deg=0.0).omega
    np.testing.assert_allclose(got, we, rtol=1e-9)


def test_radiation_memory_refuses_data_under_way(hydro):
    with pytest.raises(InputError, match=r"speed = 0.98.* m/s is out of range for the "
                                         r"radiation memory"):
        radiation_memory(hydro)


def test_energy_audit_closes_with_the_speed_terms_and_not_without(hydro):
    model = gimbalsym.load_model("ship_3dof")
    system = System(model, channels=WAVE_FORCE_CHANNELS)
    e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=4.0 / (2 * math.pi),
                          heading_deg=135.0, wave_amplitude=ZETA)
    # STF's antisymmetric added mass, as the equivalent antisymmetric restoring at omega_e
    assert e.point.parameters["a35"] != e.point.parameters["a53"]
    assert e.parameters["a35"] == e.parameters["a53"]
    assert e.parameters["c35"] != e.parameters["c53"]
    sim = simulate(system, e, duration=30.0, parameters=e.parameters, method="cvodes",
                   rtol=1e-11, atol=1e-13, dt=0.002)
    a = speed_audit(sim)
    assert a.closure < 2e-5, a
    assert abs(a.speed_work) > 0.02 * abs(a.wave_work), a  # the speed terms do work ...
    assert a.closure_without_speed > 0.02, a  # ... so the passive audit cannot close
    assert a.damping > 0.0
    # the model's own hull power is the damping plus the speed terms (same balance)
    w_hull = float(np.trapezoid(np.asarray(sim.signals()["P_hull"]).ravel(), sim.t))
    assert w_hull == pytest.approx(a.damping + a.speed_work, rel=1e-6)
    # at rest the speed work vanishes and both audits are the same
    at_rest = from_analytic(SHIP, omega=GRID, heading_deg=HEADINGS)
    e0 = RegularWaveForces(hydrodynamics=at_rest, frequency_hz=4.0 / (2 * math.pi),
                           heading_deg=135.0, wave_amplitude=ZETA)
    s0 = simulate(system, e0, duration=30.0, parameters=e0.parameters, method="cvodes",
                  rtol=1e-11, atol=1e-13, dt=0.002)
    a0 = speed_audit(s0)
    assert a0.speed_work == 0.0 and a0.closure < 2e-5


def test_speed_audit_bad_input(hydro):
    model = gimbalsym.load_model("ship_gimbal_2dof")
    system = System(model, locked=("theta_p", "phi_p"), channels=WAVE_FORCE_CHANNELS)
    e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=0.6, heading_deg=180.0,
                          wave_amplitude=ZETA)
    sim = simulate(system, e, duration=1.0, parameters=e.parameters, dt=0.01)
    with pytest.raises(InputError, match="not a one-Lagrangian ship model"):
        speed_audit(sim)


def _impedance(params, inertia, omega_e):
    idx = {"3": 0, "4": 1, "5": 2}
    A, B, C = (np.zeros((3, 3)) for _ in range(3))
    for kind, mat in (("a", A), ("b", B), ("c", C)):
        for ij in ("33", "35", "53", "44", "55"):
            mat[idx[ij[0]], idx[ij[1]]] = params[f"{kind}{ij}"]
    M = np.diag([inertia[k] for k in ("m_ship", "I44", "I55")])
    return -omega_e**2 * (M + A) + 1j * omega_e * B + C


def test_time_domain_form_has_the_same_impedance_and_is_stable(hydro):
    # with STF's antisymmetric added mass on the accelerations, the coefficients of a low
    # encounter frequency give ship_3dof a growing mode; as the equivalent restoring at
    # omega_e the impedance is the same and every mode decays
    model = gimbalsym.load_model("ship_3dof")
    x0, u0 = np.zeros(model.n_x), np.zeros(model.n_u)
    for w, h in CASES:
        e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=w / (2 * math.pi),
                              heading_deg=h, wave_amplitude=ZETA)
        data, used = e.point.parameters, e.parameters
        z_data = _impedance(data, e.point.inertia_parameters, e.omega)
        z_used = _impedance(used, e.point.inertia_parameters, e.omega)
        np.testing.assert_allclose(z_used, z_data, rtol=0, atol=1e-12 * np.max(np.abs(z_data)))

        def growth(params, inertia=e.point.inertia_parameters):
            p = model.parameter_vector({**params, **inertia})
            return float(np.max(np.linalg.eigvals(np.asarray(model.jac_x(x0, u0, p))).real))

        assert growth(used) < 0.0
        if e.omega < 2.5:  # omega_e = 2.36, 2.10, 2.42 rad/s here
            assert growth(data) > 0.5


def test_irregular_sea_under_way_is_the_superposition_of_encountered_components(hydro):
    # constant coefficients of the band's peak encounter frequency (the narrow-band
    # route): the steady response to the encountered components is the sum of each
    # component's response Z(omega_e,k)^-1 S_k of that model, with the phases of the
    # encounter mapping (overtaken components conjugated, phase reversed)
    from gimbalsym.hydro.constant_coefficients import encounter_parameters

    w = np.array([2.6, 3.0, 3.4, 11.0])  # following seas: 11 rad/s is overtaken
    rng = np.random.default_rng(3)
    sea = SeaComponents(w, np.full(w.size, 0.003), rng.uniform(0, 2 * np.pi, w.size),
                        np.zeros(w.size), None, "equal_energy", 3)
    forces = irregular_wave_forces(hydro, sea, heading_deg=0.0)
    params = encounter_parameters(hydro, omega=3.0, heading_deg=0.0)
    system = System(gimbalsym.load_model("ship_3dof"), channels=WAVE_FORCE_CHANNELS,
                    energy=False)
    sim = simulate_batch(system, [forces], duration=150.0, dt=0.01, substeps=4,
                         parameters=system.parameter_vector(params)[None])[0]
    sel = sim.t >= 90.0
    t = sim.t[sel]
    want = np.zeros((t.size, 3))
    for k in range(w.size):  # each component as the regular wave it is
        e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=w[k] / (2 * math.pi),
                              heading_deg=0.0, wave_amplitude=0.003)
        sign = math.copysign(1.0, w[k] - w[k] ** 2 / G * U)
        x = np.linalg.solve(_impedance(params, params, e.omega), e.phasor_vector())
        want += np.real(np.outer(np.exp(1j * (e.omega * t + sign * sea.phase[k])), x))
    got = sim.x[sel, :3]
    for d in (0, 2):  # heave, pitch (no roll in following seas)
        scale = np.max(np.abs(want[:, d]))
        assert np.max(np.abs(got[:, d] - want[:, d])) < 0.01 * scale, d


def test_one_way_ship_motion_under_way_is_the_sum_of_regular_motions(hydro):
    from gimbalsym.excitation.irregular_waves import irregular_ship_motion
    from gimbalsym.excitation.ship import ShipMotionExcitation

    w = np.array([2.5, 4.0, 11.0])  # quartering-following: 11 rad/s overtaken at 0 deg
    rng = np.random.default_rng(5)
    for h in (0.0, 45.0):
        sea = SeaComponents(w, np.full(w.size, 0.003), rng.uniform(0, 2 * np.pi, w.size),
                            np.zeros(w.size), None, "equal_energy", 5)
        motion = irregular_ship_motion(hydro, sea, heading_deg=h)
        t = np.linspace(0.0, 10.0, 201)
        want = 0.0
        for k in range(w.size):
            e = ShipMotionExcitation.from_hydrodynamics(
                hydro, frequency_hz=w[k] / (2 * math.pi), heading_deg=h, wave_amplitude=0.003)
            assert e.omega == pytest.approx(hydro.at(w[k], h).omega_e, rel=1e-12)
            sign = math.copysign(1.0, w[k] - w[k] ** 2 / G * U * math.cos(math.radians(h)))
            want = want + e.values(t + sign * sea.phase[k] / e.omega)
        np.testing.assert_allclose(motion.values(t), want,
                                   atol=1e-10 * np.max(np.abs(want)))


def test_ship_sweep_block_under_way_measures_at_the_encounter_frequency(hydro):
    # the Chapter 6 block (one batched RK4 call) on data under way: the bare hull's
    # first harmonic at omega_e is the RAO under way
    from gimbalsym.simulation.ship_configs import run_spec
    from gimbalsym.simulation.ship_runs import run_block
    from gimbalsym.simulation.ship_settings import ShipCampaignSettings

    s = ShipCampaignSettings(duration=80.0, window=40.0, hydro_source="analytic",
                             compiled=False, frequencies_hz=(0.5, 0.6),
                             headings_deg=(45.0, 180.0), wave_amplitude=ZETA)
    ds = run_block(run_spec("ship_full_gimbal", "bare"), hydro, s, s.frequencies_hz,
                   histories=False)
    for f in s.frequencies_hz:
        for h in s.headings_deg:
            rao = hydro.rao(omega=[2 * math.pi * f], heading_deg=[h])[0, 0]
            got = float(ds["tf_heave"].sel(frequency=f, heading=h))
            assert got == pytest.approx(abs(rao[0]), rel=0.01), (f, h)
            assert float(ds["energy_closure"].sel(frequency=f, heading=h)) < 1e-2
            # the hull's work splits into the symmetric damping and the speed terms
            parts = ds["hull_damping"] + ds["speed_work"]
            assert float(ds["hull_losses"].sel(frequency=f, heading=h)) == pytest.approx(
                float(parts.sel(frequency=f, heading=h)), rel=1e-6)
    assert ds["speed_work"].attrs["units"] == "J"
    # with the harvester (one Lagrangian, PTO connected) the block runs and reports it
    short = ShipCampaignSettings(duration=10.0, window=5.0, hydro_source="analytic",
                                 compiled=False, frequencies_hz=(0.6,), headings_deg=(45.0,),
                                 wave_amplitude=ZETA)
    pto = run_block(run_spec("ship_full_gimbal", "pto"), hydro, short, short.frequencies_hz,
                    histories=False)
    assert np.isfinite(float(pto["speed_work"].squeeze())) and float(pto["harvest"].squeeze()) > 0.0


def test_elevation_records_are_met_at_the_encounter_frequency(hydro):
    """A regular wave recorded at a fixed point (on an FFT bin of the record) is met under
    way as RegularWaveForces of that wave (issue 19 §3; more in
    tests/excitation/test_record_underway.py); on the ship in following seas it is refused."""
    from gimbalsym.excitation.elevation_record import ElevationRecord, elevation_record_forces

    t = np.arange(4000) * 0.05
    w = 2 * math.pi * 96 / 200.0
    rec = ElevationRecord(t, ZETA * np.cos(w * t))
    exc = elevation_record_forces(hydro, rec, heading_deg=180.0)
    ref = RegularWaveForces(hydrodynamics=hydro, frequency_hz=w / (2 * math.pi),
                            heading_deg=180.0, wave_amplitude=ZETA)
    s = np.linspace(0.0, 100.0, 1001)
    assert np.max(np.abs(exc.values(s) - ref.values(s))) <= 1e-9 * np.max(np.abs(ref.values(s)))
    with pytest.raises(InputError, match="following or quartering seas"):
        elevation_record_forces(hydro, ElevationRecord(t, ZETA * np.cos(w * t), frame="ship"),
                                heading_deg=0.0)


@pytest.mark.parametrize("bad", ["fast", float("nan"), -1.0, True])
def test_bad_speed_is_one_line(hydro, bad):
    with pytest.raises(InputError, match="speed"):
        RegularWaveForces(hydrodynamics=hydro, frequency_hz=0.6, heading_deg=180.0,
                          wave_amplitude=ZETA, speed=bad)
