"""The six-DOF ship under way in the time domain (issue 19 §3): Cummins with the STF terms.

* The six-DOF memory under way is the exact STF transform (heave-pitch and sway-roll-yaw)
  of the realised zero-speed memory, up to the dropped integrator; its heave-roll-pitch
  block is the three-DOF memory's (the horizontal DOFs restrained).
* ``ship_6dof`` under way (analytic+STF, Fn 0.2) held by course-keeping springs and
  dampers: a regular bow-quartering wave (135 deg) gives a steady response at
  ``omega_e = omega - k U cos(mu)`` (FFT peak), equal to the frequency-domain response
  ``Z(omega_e)^-1 F`` (the realised impedance plus the restoring, solved in numpy,
  independent of the CasADi model) within 1 % / 2 deg in all six DOFs.
* An irregular sea at speed is the superposition of its encountered components.
* The constant-coefficient route (coefficients at omega_e): the time domain of
  ``ship_6dof`` at 135 deg is the data's own RAO under way within 1 % / 2 deg.
* ``ship_full_gimbal_6dof`` under way on the tow post (stiff surge, sway and yaw springs),
  head seas (nothing excites sway, roll or yaw of the symmetric hull): steady at omega_e,
  its heave, pitch and pendulum equal ``ship_full_gimbal``'s on the three-DOF memory
  under way (the pendulum swings in the x-z plane: free in surge it would move the hull).
* The energy audit of the moving six-DOF ship closes with the speed terms' work.
* Against the Capytaine + STF data's RAO (slow, BEM): heave and pitch within 1 %, all six
  within 2.5 % / 2 deg, and no worse under way than at rest (the lateral zero-speed fit
  is the limit).
* Free in yaw with only the soft default mooring the ship under way is directionally
  unstable (the Munk moment ``-U^2 A22inf`` exceeds the yaw spring): the model says so
  (a growing mode), as physics requires.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import gimbalsym
from gimbalsym.constants import G
from gimbalsym.excitation.irregular_waves import SeaComponents, irregular_wave_forces
from gimbalsym.excitation.waves import RegularWaveForces
from gimbalsym.hydro.coefficients import ALL_DOFS, DOFS
from gimbalsym.hydro.memory import radiation_memory
from gimbalsym.ship.catalogue import get_ship
from gimbalsym.ship.hydrodynamics import from_analytic, from_capytaine
from gimbalsym.ship.stf import stf_coefficients
from gimbalsym.simulation.audit import audit
from gimbalsym.simulation.cummins import cummins_model
from gimbalsym.simulation.integrators import simulate, simulate_batch
from gimbalsym.simulation.memory_underway import underway_memory
from gimbalsym.simulation.ship_runs import harmonics
from gimbalsym.simulation.system import System

SHIP = get_ship("hms_queen_mary_model")
U = 0.2 * math.sqrt(G * SHIP.length_wl)
GRID = np.linspace(1.0, 16.0, 61)
HEADINGS = [0.0, 45.0, 90.0, 135.0, 180.0]
#: course-keeping springs and dampers (an autopilot's and the propeller's stand-in): the
#: yaw spring above the Munk stiffness U^2 A22inf = 53 N*m/rad
HOLD = {"k11_r": 200.0, "k22_r": 200.0, "k66_r": 300.0, "b11_r": 50.0, "b22_r": 100.0,
        "b66_r": 100.0}
FIT = {"dt": math.pi / (4 * 16.0), "t_max": 20.0}  # one sampling for both DOF sets
HRP = [ALL_DOFS.index(d) for d in DOFS]
#: the thesis's tow post (``TowPost`` defaults) as springs: surge, sway and yaw held
POST = {"k11_r": 5e4, "k22_r": 5e4, "k66_r": 1e4}


def _quiet(fn, *args, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the passivity-correction notice
        return fn(*args, **kw)


@pytest.fixture(scope="module")
def hydro():
    return from_analytic(SHIP.replace(speed=U), omega=GRID, heading_deg=HEADINGS,
                         dofs=ALL_DOFS)


@pytest.fixture(scope="module")
def memory(hydro):
    return _quiet(underway_memory, hydro, **FIT)


def _hold_impedance(omega: float) -> np.ndarray:
    """The springs and dampers of :data:`HOLD` (at O, x_r = 0) in the six DOFs."""
    z = np.zeros((6, 6), dtype=complex)
    for i, n in ((0, "11"), (1, "22"), (5, "66")):
        z[i, i] = HOLD[f"k{n}_r"] + 1j * omega * HOLD[f"b{n}_r"]
    return z


def _response(memory, e) -> np.ndarray:
    return np.linalg.solve(memory.impedance([e.omega])[0] + _hold_impedance(e.omega),
                           e.phasor_vector())


def test_six_dof_memory_under_way_is_the_stf_transform_and_restrains_to_three_dof(
        hydro, memory):
    w = np.linspace(1.5, 15.0, 12)
    mem = memory.memory
    A0, B0 = mem.coefficients(w)
    AU, BU = stf_coefficients(A0, B0, omega_e=w, speed=U, dofs=ALL_DOFS)
    w2, iw = (w * w)[:, None, None], 1j * w[:, None, None]
    want = -w2 * (hydro.inertia + AU) + iw * BU + hydro.restoring
    got = memory.impedance(w)
    lateral = np.ix_(range(w.size), [1, 3, 5], [1, 3, 5])
    assert np.max(np.abs(got - want)) / np.max(np.abs(want)) < 1e-3
    assert np.max(np.abs(got - want)[lateral]) / np.max(np.abs(want[lateral])) < 1e-3
    assert memory.dropped_integrator < 0.05
    # the sway-yaw speed terms are there (zero at rest for these fore-aft symmetric strips)
    zero = -w2 * (hydro.inertia + A0) + iw * B0 + hydro.restoring
    for i, j in ((1, 5), (5, 1)):
        assert np.max(np.abs(zero - want)[:, i, j]) > 0.9 * np.max(np.abs(want[:, i, j]))
    three = _quiet(underway_memory, from_analytic(SHIP.replace(speed=U), omega=GRID,
                                                  heading_deg=HEADINGS), **FIT)
    z3 = three.impedance(w)
    np.testing.assert_allclose(got[:, HRP][:, :, HRP], z3, rtol=0,
                               atol=1e-12 * np.max(np.abs(z3)))


def test_free_yaw_on_the_soft_mooring_is_directionally_unstable_under_way(memory):
    model = cummins_model(gimbalsym.load_model("ship_6dof"), memory)
    munk = U * U * float(memory.added_mass_inf[1, 1])  # U^2 A22inf
    assert munk > model.parameter_vector({})[list(model.parameters).index("k66_r")]
    for hold, unstable in (({}, True), (HOLD, False)):
        p = model.parameter_vector(hold)
        J = np.asarray(model.jac_x(np.zeros(model.n_x), np.zeros(model.n_u), p))
        assert (float(np.max(np.linalg.eigvals(J).real)) > 0.0) is unstable


@pytest.fixture(scope="module")
def bow_run(hydro, memory):
    model = cummins_model(gimbalsym.load_model("ship_6dof"), memory)
    e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=4.0 / (2 * math.pi),
                          heading_deg=135.0, wave_amplitude=0.01)
    system = System(model, channels=e.channels, energy=False)
    sim = simulate_batch(system, [e], duration=120.0, dt=0.01, substeps=4,
                         parameters=model.parameter_vector(HOLD)[None])[0]
    return model, e, sim


def test_regular_wave_at_speed_is_steady_at_the_encounter_frequency(bow_run):
    model, e, sim = bow_run
    we = 4.0 - 16.0 / G * U * math.cos(math.radians(135.0))
    assert e.channels == ("F1", "F2", "F3", "F4", "F5", "F6")
    assert abs(e.omega - we) < 1e-12 and e.wave_omega == 4.0
    sel = sim.t >= 40.0
    t, x = sim.t[sel], sim.x[sel][:, :6]
    f = np.fft.rfftfreq(t.size, t[1] - t[0]) * 2 * math.pi
    resolution = f[1]
    for d in range(6):
        spec = np.abs(np.fft.rfft((x[:, d] - x[:, d].mean()) * np.hanning(t.size)))
        assert abs(f[int(np.argmax(spec))] - we) <= resolution, model.coordinates[d]


def test_regular_wave_at_speed_equals_the_frequency_domain_response(memory, bow_run):
    model, e, sim = bow_run
    sel = sim.t >= 50.0
    got = harmonics(sim.t[sel], sim.x[sel][:, :6], e.omega)
    want = _response(memory, e)
    for d in range(6):
        assert abs(abs(got[d] / want[d]) - 1.0) < 0.01, (model.coordinates[d], got, want)
        assert abs(math.degrees(np.angle(got[d] / want[d]))) < 2.0, model.coordinates[d]
    # the lateral motion is real: sway, roll and yaw comparable to heave and pitch
    assert abs(want[3]) > 0.1 * abs(want[4]) and abs(want[5]) > 0.01 * abs(want[4])


def test_irregular_sea_at_speed_is_the_superposition_of_encountered_components(
        hydro, memory):
    w = np.array([2.5, 3.5, 4.5, 6.0])
    rng = np.random.default_rng(7)
    sea = SeaComponents(w, np.full(w.size, 0.001), rng.uniform(0, 2 * np.pi, w.size),
                        np.zeros(w.size), None, "equal_energy", 7)
    forces = irregular_wave_forces(hydro, sea, heading_deg=135.0)
    assert forces.channels == ("F1", "F2", "F3", "F4", "F5", "F6")
    model = cummins_model(gimbalsym.load_model("ship_6dof"), memory)
    system = System(model, channels=forces.channels, energy=False)
    sim = simulate_batch(system, [forces], duration=150.0, dt=0.01, substeps=4,
                         parameters=model.parameter_vector(HOLD)[None])[0]
    sel = sim.t >= 80.0
    t = sim.t[sel]
    want = np.zeros((t.size, 6))
    for k in range(w.size):  # head-ish seas: every component met ahead (omega_e > omega)
        e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=w[k] / (2 * math.pi),
                              heading_deg=135.0, wave_amplitude=0.001)
        x = _response(memory, e)
        want += np.real(np.outer(np.exp(1j * (e.omega * t + sea.phase[k])), x))
    # the rest is the rigid body's quadratic coupling (measured: 2.1 % of the yaw at
    # 4 mm amplitudes, 1.05 % at 2 mm, 0.5 % at 1 mm)
    for d in range(6):
        scale = np.max(np.abs(want[:, d]))
        assert np.max(np.abs(sim.x[sel, d] - want[:, d])) < 0.01 * scale, d


def test_full_gimbal_six_dof_under_way_on_the_tow_post_is_the_three_dof_model(
        hydro, memory):
    three_hydro = from_analytic(SHIP.replace(speed=U), omega=GRID, heading_deg=HEADINGS)
    three = _quiet(underway_memory, three_hydro, **FIT)
    m6 = cummins_model(gimbalsym.load_model("ship_full_gimbal_6dof"), memory)
    m3 = cummins_model(gimbalsym.load_model("ship_full_gimbal"), three)
    sims = {}
    stiff = {k: 10 * v for k, v in POST.items()} | {"b11_r": 500.0}
    for model, h, rows in ((m6, hydro, (POST, stiff)), (m3, three_hydro, ({},))):
        e = RegularWaveForces(hydrodynamics=h, frequency_hz=4.0 / (2 * math.pi),
                              heading_deg=180.0, wave_amplitude=0.01)
        system = System(model, channels=e.channels, energy=False)
        p = np.array([model.parameter_vector(r) for r in rows])
        sims[model.name] = (e, simulate_batch(system, [e] * len(rows), duration=40.0,
                                              dt=0.01, substeps=4, parameters=p))
    (e6, (post, held)), (_, (s3,)) = sims[m6.name], sims[m3.name]
    for c in ("z_s", "theta_s", "theta_p"):
        ref = s3.x[:, m3.coordinates.index(c)]
        err = [np.max(np.abs(s.x[:, m6.coordinates.index(c)] - ref)) for s in (post, held)]
        # the restrained limit is approached as the post stiffens (error ~ 1/k; measured
        # heave 3.5 % -> 0.3 % of its peak, the pendulum near resonance 16 % -> 1.4 %)
        assert err[1] < 0.02 * np.max(np.abs(ref)) and err[1] < 0.2 * err[0], (c, err)
    for c in ("y_s", "phi_s", "psi_s", "phi_p"):  # not excited in head seas
        assert np.max(np.abs(held.x[:, m6.coordinates.index(c)])) < 1e-9, c
    sel = held.t >= 15.0
    t, th = held.t[sel], held.x[sel][:, m6.coordinates.index("theta_s")]
    f = np.fft.rfftfreq(t.size, t[1] - t[0]) * 2 * math.pi
    spec = np.abs(np.fft.rfft((th - th.mean()) * np.hanning(t.size)))
    assert abs(f[int(np.argmax(spec))] - e6.omega) <= f[1]


def test_energy_audit_of_the_six_dof_ship_under_way_closes_with_the_speed_work(
        hydro, memory):
    # wave work = energy + radiated (passive zero-speed memory + the non-passive speed
    # terms, P_speed) + hull, restoring (the course-keeping dampers); measured 2.9e-7
    model = cummins_model(gimbalsym.load_model("ship_6dof"), memory)
    e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=4.0 / (2 * math.pi),
                          heading_deg=135.0, wave_amplitude=0.01)
    sim = simulate(System(model, channels=e.channels), e, duration=30.0,
                   parameters=model.parameter_vector(HOLD), method="cvodes", rtol=1e-10,
                   atol=1e-12, dt=0.005)
    assert abs(audit(sim).relative_closure) < 5e-6
    sig = sim.signals()
    work = {k: float(np.trapezoid(np.asarray(sig[k]).ravel(), sim.t))
            for k in ("P_radiated", "P_speed", "P_restoring")}
    assert work["P_radiated"] - work["P_speed"] > 0.0  # the zero-speed memory is passive
    assert work["P_speed"] < 0.0 < work["P_restoring"], work  # the steady flow feeds it


def test_constant_coefficient_six_dof_run_under_way_is_the_data_rao(hydro):
    # the regular-wave route (coefficients at omega_e, RegularWaveForces.parameters):
    # the time domain of ship_6dof at 135 deg equals the data's own RAO under way
    # (-omega_e^2 (M + A) + i omega_e B + C + springs)^-1 F within 1 % / 2 deg
    model = gimbalsym.load_model("ship_6dof")
    e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=4.0 / (2 * math.pi),
                          heading_deg=135.0, wave_amplitude=0.01)
    p = model.parameter_vector({**{k: v for k, v in e.parameters.items()
                                   if k in model.parameters}, **HOLD})
    J = np.asarray(model.jac_x(np.zeros(model.n_x), np.zeros(model.n_u), p))
    assert float(np.max(np.linalg.eigvals(J).real)) < -0.1
    system = System(model, channels=e.channels, energy=False)
    sim = simulate_batch(system, [e], duration=80.0, dt=0.01, substeps=4,
                         parameters=p[None])[0]
    sel = sim.t >= 40.0
    got = harmonics(sim.t[sel], sim.x[sel][:, :6], e.omega)
    we = e.omega
    A = np.array([[np.interp(we, GRID, hydro.added_mass[:, i, j]) for j in range(6)]
                  for i in range(6)])
    B = np.array([[np.interp(we, GRID, hydro.damping[:, i, j]) for j in range(6)]
                  for i in range(6)])
    Z = -we**2 * (hydro.inertia + A) + 1j * we * B + hydro.restoring + _hold_impedance(we)
    want = np.linalg.solve(Z, 0.01 * e.point.excitation)
    assert abs(A[1, 5] + A[5, 1]) < 1e-12 * abs(A[1, 5])  # STF antisymmetric a26 = -a62
    for d in range(6):
        assert abs(abs(got[d] / want[d]) - 1.0) < 0.01, (model.coordinates[d], got, want)
        assert abs(math.degrees(np.angle(got[d] / want[d]))) < 2.0, model.coordinates[d]


def _data_response(hydro, e) -> np.ndarray:
    """The data's own RAO under way with the springs: ``Z_data(omega_e)^-1 F``."""
    we, w = e.omega, np.asarray(hydro.omega)
    A = np.array([[np.interp(we, w, hydro.added_mass[:, i, j]) for j in range(6)]
                  for i in range(6)])
    B = np.array([[np.interp(we, w, hydro.damping[:, i, j]) for j in range(6)]
                  for i in range(6)])
    Z = -we**2 * (hydro.inertia + A) + 1j * we * B + hydro.restoring + _hold_impedance(we)
    return np.linalg.solve(Z, 0.01 * e.point.excitation)


@pytest.mark.slow
def test_cummins_six_dof_under_way_against_the_capytaine_stf_rao(tmp_path_factory):
    # Kramers-Kronig consistent BEM data: the whole chain against the data's RAO at 135
    # deg, at rest and under way.  The speed memory is an exact transform, so under way
    # it is no worse than the zero-speed fit; the lateral (sway-roll-yaw, with Capytaine's
    # a24) fit limits both (measured: 2.1 % / 0.9 deg at rest, 1.4 % / 0.5 deg at Fn 0.2)
    pytest.importorskip("capytaine")
    kw = dict(omega=np.linspace(1.0, 16.0, 31), heading_deg=[135.0], panel_size=0.2,
              cache_dir=tmp_path_factory.mktemp("bem6"), dofs=ALL_DOFS)
    worst = {}
    for speed, build in ((0.0, radiation_memory), (U, underway_memory)):
        hydro = from_capytaine(SHIP.replace(speed=speed), **kw)
        model = cummins_model(gimbalsym.load_model("ship_6dof"), _quiet(build, hydro))
        e = RegularWaveForces(hydrodynamics=hydro, frequency_hz=4.0 / (2 * math.pi),
                              heading_deg=135.0, wave_amplitude=0.01)
        sim = simulate_batch(System(model, channels=e.channels, energy=False), [e],
                             duration=160.0, dt=0.01, substeps=4,
                             parameters=model.parameter_vector(HOLD)[None])[0]
        sel = sim.t >= 100.0
        ratio = harmonics(sim.t[sel], sim.x[sel][:, :6], e.omega) / _data_response(hydro, e)
        worst[speed] = (float(np.max(np.abs(np.abs(ratio) - 1.0))),
                        float(np.max(np.abs(np.degrees(np.angle(ratio))))))
        # heave and pitch as in three DOFs (1 %, 2 deg)
        assert np.all(np.abs(np.abs(ratio[[2, 4]]) - 1.0) < 0.01), (speed, ratio)
    assert worst[U][0] < 0.025 and worst[U][1] < 2.0, worst
    assert worst[U][0] <= worst[0.0][0] + 0.005, worst
