"""The radiation memory under way (Cummins with the STF speed terms).

* The realised impedance under way is the exact STF transform of the realised zero-speed
  coefficients (up to the dropped integrator ``H(0)/(i omega)``, ~1e-4 here).
* The Cummins model of ``ship_3dof`` under way is stable, and its steady response to a
  regular wave met at omega_e equals the realised frequency response (1 %, 2 deg; measured
  ~1e-5) at head, bow, quartering, following and overtaken-following seas.
* Data without the STF structure (hand-set couplings, Capytaine's forward speed) and data
  at rest are refused with one line.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import replace

import numpy as np
import pytest

import gimbalsym
from gimbalsym.constants import G
from gimbalsym.errors import InputError
from gimbalsym.excitation.waves import WAVE_FORCE_CHANNELS, RegularWaveForces
from gimbalsym.ship.catalogue import get_ship
from gimbalsym.ship.hydrodynamics import from_analytic
from gimbalsym.ship.stf import stf_coefficients
from gimbalsym.simulation.cummins import cummins_model
from gimbalsym.simulation.integrators import simulate_batch
from gimbalsym.simulation.memory_underway import underway_memory, zero_speed_data
from gimbalsym.simulation.ship_runs import harmonics
from gimbalsym.simulation.system import System

SHIP = get_ship("hms_queen_mary_model")
U = 0.2 * math.sqrt(G * 2.46)
GRID = np.linspace(1.0, 16.0, 61)
CASES = [(4.0, 180.0), (4.0, 135.0), (3.0, 45.0), (3.0, 0.0), (12.0, 0.0)]


@pytest.fixture(scope="module")
def hydro():
    return from_analytic(SHIP.replace(speed=U), omega=GRID,
                         heading_deg=[0.0, 45.0, 90.0, 135.0, 180.0])


@pytest.fixture(scope="module")
def memory(hydro):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the passivity-correction notice
        return underway_memory(hydro)


def test_zero_speed_data_are_the_data_at_rest(hydro):
    at_rest = from_analytic(SHIP, omega=GRID, heading_deg=[0.0, 45.0, 90.0, 135.0, 180.0])
    zero = zero_speed_data(hydro)
    assert zero.speed == 0.0
    np.testing.assert_allclose(zero.added_mass, at_rest.added_mass, rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(zero.damping, at_rest.damping, rtol=1e-10, atol=1e-9)


def test_realised_impedance_is_the_stf_transform_of_the_realised_zero_speed_memory(
        hydro, memory):
    w = np.linspace(1.5, 15.0, 12)
    mem = memory.memory
    A0, B0 = mem.coefficients(w)
    AU, BU = stf_coefficients(A0, B0, omega_e=w, speed=U)
    want = -(w * w)[:, None, None] * (hydro.inertia + AU) + 1j * w[:, None, None] * BU \
        + hydro.restoring
    got = memory.impedance(w)
    assert np.max(np.abs(got - want)) / np.max(np.abs(want)) < 1e-3
    assert memory.dropped_integrator < 0.02
    # the speed terms matter: the zero-speed realisation is far from it
    zero = -(w * w)[:, None, None] * (hydro.inertia + A0) + 1j * w[:, None, None] * B0 \
        + hydro.restoring
    for i, j in ((0, 2), (2, 0)):  # the couplings (zero at rest: fore-aft symmetric hull)
        assert np.max(np.abs(zero - want)[:, i, j]) > 0.9 * np.max(np.abs(want[:, i, j]))


def test_cummins_model_under_way_equals_its_frequency_response(hydro, memory):
    model = cummins_model(gimbalsym.load_model("ship_3dof"), memory)
    assert model.n_x == 6 + memory.order
    p = model.parameter_vector({})
    J = np.asarray(model.jac_x(np.zeros(model.n_x), np.zeros(model.n_u), p))
    assert float(np.max(np.linalg.eigvals(J).real)) < 0.0  # stable under way
    system = System(model, channels=WAVE_FORCE_CHANNELS, energy=False)
    exc = [RegularWaveForces(hydrodynamics=hydro, frequency_hz=w / (2 * math.pi),
                             heading_deg=h, wave_amplitude=0.01) for w, h in CASES]
    sims = simulate_batch(system, exc, duration=120.0, dt=0.01, substeps=4,
                          parameters=np.array([p] * len(exc)))
    worst_amp = worst_phase = 0.0
    for e, sim in zip(exc, sims, strict=True):
        sel = sim.t >= 40.0
        got = harmonics(sim.t[sel], sim.x[sel][:, :3], e.omega)
        want = np.linalg.solve(memory.impedance([e.omega])[0], e.phasor_vector())
        for d in (0, 2):
            worst_amp = max(worst_amp, abs(abs(got[d] / want[d]) - 1.0))
            worst_phase = max(worst_phase, abs(math.degrees(np.angle(got[d] / want[d]))))
    assert worst_amp < 0.01 and worst_phase < 2.0, (worst_amp, worst_phase)


def test_memory_under_way_refuses_data_it_cannot_represent(hydro):
    at_rest = from_analytic(SHIP, omega=GRID, heading_deg=[180.0])
    with pytest.raises(InputError, match="speed = 0 m/s is out of range for underway_memory"):
        underway_memory(at_rest)
    B = np.array(hydro.damping)
    B[:, 0, 2] *= 1.3  # not the STF structure (as Capytaine's forward-speed couplings)
    with pytest.raises(InputError, match="has no Salvesen-Tuck-Faltinsen speed structure"):
        underway_memory(replace(hydro, damping=B))


def test_irregular_sea_under_way_with_the_memory_is_the_superposition(hydro, memory):
    # broadband following sea (a component overtaken): each encountered component's
    # steady response is that of the realised impedance at its own omega_e
    from gimbalsym.excitation.irregular_waves import SeaComponents, irregular_wave_forces

    w = np.array([2.0, 3.0, 4.5, 6.0, 13.5])
    rng = np.random.default_rng(11)
    sea = SeaComponents(w, np.full(w.size, 0.003), rng.uniform(0, 2 * np.pi, w.size),
                        np.zeros(w.size), None, "equal_energy", 11)
    forces = irregular_wave_forces(hydro, sea, heading_deg=30.0)
    model = cummins_model(gimbalsym.load_model("ship_3dof"), memory)
    system = System(model, channels=WAVE_FORCE_CHANNELS, energy=False)
    sim = simulate_batch(system, [forces], duration=150.0, dt=0.01, substeps=4,
                         parameters=model.parameter_vector({})[None])[0]
    sel = sim.t >= 60.0
    t = sim.t[sel]
    want = np.zeros((t.size, 3))
    for k in range(w.size):  # the regular wave each component is
        e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=w[k] / (2 * math.pi),
                              heading_deg=30.0, wave_amplitude=0.003)
        sign = math.copysign(1.0, w[k] - w[k] ** 2 / G * U * math.cos(math.radians(30.0)))
        x = np.linalg.solve(memory.impedance([e.omega])[0], e.phasor_vector())
        want += np.real(np.outer(np.exp(1j * (e.omega * t + sign * sea.phase[k])), x))
    for d in range(3):
        scale = np.max(np.abs(want[:, d]))
        assert np.max(np.abs(sim.x[sel, d] - want[:, d])) < 0.01 * scale, d


def test_cummins_time_domain_under_way_equals_the_capytaine_stf_rao(tmp_path_factory):
    # Kramers-Kronig consistent BEM data (the analytic strips are not): the whole chain
    # (zero-speed fit + exact speed terms + time domain) against the data's RAO under way
    # (measured: <= 0.6 % amplitude, 0.25 deg at 0.2 m panels)
    pytest.importorskip("capytaine")
    from gimbalsym.ship.hydrodynamics import from_capytaine

    hydro = from_capytaine(SHIP.replace(speed=U), omega=np.linspace(1.0, 16.0, 31),
                           heading_deg=[0.0, 45.0, 180.0], panel_size=0.2,
                           cache_dir=tmp_path_factory.mktemp("bem_uw"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        memory = underway_memory(hydro)
    model = cummins_model(gimbalsym.load_model("ship_3dof"), memory)
    system = System(model, channels=WAVE_FORCE_CHANNELS, energy=False)
    cases = [(4.0, 180.0), (3.0, 45.0), (12.0, 0.0)]
    exc = [RegularWaveForces(hydrodynamics=hydro, frequency_hz=w / (2 * math.pi),
                             heading_deg=h, wave_amplitude=0.01) for w, h in cases]
    sims = simulate_batch(system, exc, duration=120.0, dt=0.01, substeps=4,
                          parameters=np.array([model.parameter_vector({})] * len(exc)))
    for (w, h), e, sim in zip(cases, exc, sims, strict=True):
        sel = sim.t >= 40.0
        got = harmonics(sim.t[sel], sim.x[sel][:, :3], e.omega)
        want = 0.01 * hydro.rao(omega=[w], heading_deg=[h])[0, 0]
        for d in (0, 2):
            assert abs(abs(got[d] / want[d]) - 1.0) < 0.01, (w, h, d)
            assert abs(math.degrees(np.angle(got[d] / want[d]))) < 2.0, (w, h, d)


def test_energy_of_the_cummins_model_under_way(hydro, memory):
    # the audit closes; the radiated work splits into the zero-speed memory's (passive:
    # > 0) and the speed terms' (here negative: the steady flow feeds the motion)
    from gimbalsym.simulation.audit import audit
    from gimbalsym.simulation.integrators import simulate

    model = cummins_model(gimbalsym.load_model("ship_3dof"), memory)
    system = System(model, channels=WAVE_FORCE_CHANNELS)
    e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=4.0 / (2 * math.pi),
                          heading_deg=135.0, wave_amplitude=0.01)
    sim = simulate(system, e, duration=40.0, parameters=model.parameter_vector({}),
                   method="cvodes", rtol=1e-10, atol=1e-12, dt=0.005)
    assert abs(audit(sim).relative_closure) < 5e-6  # measured 4.9e-7
    sig = sim.signals()
    w_rad = float(np.trapezoid(np.asarray(sig["P_radiated"]).ravel(), sim.t))
    w_speed = float(np.trapezoid(np.asarray(sig["P_speed"]).ravel(), sim.t))
    assert w_rad - w_speed > 0.0 and w_speed < -0.05 * (w_rad - w_speed), (w_rad, w_speed)
    at_rest = cummins_model(gimbalsym.load_model("ship_3dof"), memory.memory)
    assert "P_speed" not in at_rest.outputs
