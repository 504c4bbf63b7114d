"""PTO control beyond constant damping (issue 21): closed forms, equivalences, bounds,
binding limits, the time-domain check and the energy audit with power flowing both ways."""

from __future__ import annotations

import math

import numpy as np
import pytest

import gimbalsym
from gimbalsym.errors import InputError
from gimbalsym.pto import NO_LIMITS, OneDOFPendulum, PTOProblem, Scenario
from gimbalsym.pto.analytic import linear_one_dof_model
from gimbalsym.pto.control import ControlLimits, Generator
from gimbalsym.pto.control_nlp import ControlProblem
from gimbalsym.pto.mpc import noncausal_optimum, receding_horizon_nlp
from gimbalsym.pto.mpc_qp import receding_horizon
from gimbalsym.pto.spectral import random_phase_realisation

CH5 = Scenario(frequency_hz=0.9, amplitude=0.01, heading_deg=45.0)  # thesis Chapter 5
PROTOTYPE = ControlLimits(max_torque=0.9, max_angle=math.radians(60.0),
                          max_speed=7160 * 2 * math.pi / 60 / 43.56)


@pytest.fixture(scope="module")
def pend():
    m = gimbalsym.load_model("driven_pendulum")
    return OneDOFPendulum.from_model(m, parameters={"c_visc_theta_p": 0.02})


def _confirmed(res):
    """Converged, and the closed-loop time domain reproduces the NLP power to 1 %."""
    assert res.success, res.status
    assert res.untrusted_reason is None, res.untrusted_reason
    assert res.verified_power == pytest.approx(res.net_power, rel=0.01)


@pytest.mark.parametrize("f", [0.7, 1.2])
def test_optimal_reactive_reaches_the_complex_conjugate_bound(pend, f):
    """Linear 1-DOF joint: the free torque reaches P = |F|^2 / (8 c_int), the damper
    the resistive optimum |Z| (passive-only spring-damper: the same)."""
    lm = linear_one_dof_model(pend)
    w, X = 2 * math.pi * f, 0.01
    sc = Scenario(frequency_hz=f, amplitude=X)
    cc = pend.complex_conjugate_bound(omega=w, acceleration_amplitude=X * w * w)
    ro = pend.resistive_optimum(omega=w, acceleration_amplitude=X * w * w)
    opt = ControlProblem(lm, controller="optimal").solve(sc)
    _confirmed(opt)
    assert opt.net_power == pytest.approx(cc.power, rel=1e-6)
    assert opt.power_back > 0.0  # reactive power flows back into the joint
    sd = ControlProblem(lm, controller="spring-damper").solve(sc)
    _confirmed(sd)  # the causal impedance I W^2 - k reaches the bound too
    assert sd.net_power == pytest.approx(cc.power, rel=1e-6)
    assert sd.parameters["k[theta_p]"] == pytest.approx(
        pend.inertia * w * w - pend.stiffness, rel=1e-5)
    passive = ControlProblem(lm, controller="spring-damper",
                             limits=ControlLimits(power_flow="passive")).solve(sc)
    _confirmed(passive)
    assert passive.parameters["k[theta_p]"] == 0.0
    assert passive.parameters["c[theta_p]"] == pytest.approx(ro.damping, rel=1e-5)
    assert passive.net_power == pytest.approx(ro.power, rel=1e-6)


def test_copper_loss_optimum_matches_its_closed_form(pend):
    """With copper loss R_c tau^2 the optimum of -Re(T V*)/2 - R_c |T|^2/2 subject to
    Z V = F + T is V = F (1/2 + R_c conj(Z)) / (c + R_c |Z|^2)."""
    lm = linear_one_dof_model(pend)
    f, X = 0.8, 0.01
    w = 2 * math.pi * f
    gen = Generator(torque_constant=0.0229, resistance=1.84, gear_ratio=43.56, efficiency=1.0)
    F = pend.torque_amplitude(acceleration_amplitude=X * w * w)
    Z = complex(pend.intrinsic_damping, pend.reactance(omega=w))
    rc = gen.joint_resistance

    def net(V):
        T = Z * V - F
        return -0.5 * (T * np.conj(V)).real - 0.5 * rc * abs(T) ** 2

    V = F * (0.5 + rc * np.conj(Z)) / (pend.intrinsic_damping + rc * abs(Z) ** 2)
    for dv in (1e-4, -1e-4, 1e-4j, -1e-4j):  # it is the maximum
        assert net(V) > net(V + dv * abs(V))
    res = ControlProblem(lm, controller="optimal", generator=gen).solve(
        Scenario(frequency_hz=f, amplitude=X))
    _confirmed(res)
    assert res.net_power == pytest.approx(net(V), rel=1e-6)
    assert res.copper_loss > 0.0


def test_small_amplitude_full_gimbal_one_axis_is_conjugate_matched():
    """The nonlinear full gimbal at 0.1 mm, one PTO axis: the linear model's own bound."""
    m = gimbalsym.load_model("full_gimbal")
    over = {"c_visc_theta_p": 0.05, "c_visc_phi_p": 0.05, "tau_c_theta_p": 0.0,
            "tau_c_phi_p": 0.0}
    f, X = 0.8, 1e-4
    w = 2 * math.pi * f
    one = OneDOFPendulum.from_model(m, coordinate="theta_p", parameters=over)
    cc = one.complex_conjugate_bound(omega=w, acceleration_amplitude=X * w * w)
    res = ControlProblem(m, controller="optimal", axes=("theta_p",), parameters=over).solve(
        Scenario(frequency_hz=f, amplitude=X), n_starts=1)
    _confirmed(res)
    assert res.net_power == pytest.approx(cc.power, rel=0.01)


def test_damper_is_todays_constant_damping_optimum():
    """The ``damping`` controller and the passive spring-damper (k = 0) reproduce the
    PTOProblem damping optimum on full_gimbal at the Chapter 5 point."""
    m = gimbalsym.load_model("full_gimbal")
    today = PTOProblem(m, limits=NO_LIMITS).solve(CH5, n_starts=2)
    damp = ControlProblem(m, controller="damping").solve(CH5)
    _confirmed(damp)
    assert damp.net_power == pytest.approx(today.power, rel=1e-6)
    sd = ControlProblem(m, controller="spring-damper",
                        limits=ControlLimits(power_flow="passive")).solve(CH5)
    _confirmed(sd)
    assert sd.net_power == pytest.approx(today.power, rel=1e-6)
    assert all(v == 0.0 for k, v in sd.parameters.items() if k.startswith("k["))


def test_free_optimum_is_never_below_a_causal_controller():
    """driven_pendulum at 0.8 Hz with the prototype's generator and limits: the free
    reactive optimum bounds every causal controller and the passive optimum."""
    m = gimbalsym.load_model("driven_pendulum")
    sc = Scenario(frequency_hz=0.8, amplitude=0.01)
    gen = Generator.from_datasheet()
    free = ControlProblem(m, controller="optimal", limits=PROTOTYPE, generator=gen).solve(sc)
    _confirmed(free)
    passive = ControlLimits(max_torque=0.9, max_angle=math.radians(60.0), power_flow="passive")
    powers = {}
    for kind, lim in (("damping", PROTOTYPE), ("spring-damper", PROTOTYPE),
                      ("saturated", PROTOTYPE), ("declutch", passive),
                      ("optimal", passive)):
        res = ControlProblem(m, controller=kind, limits=lim, generator=gen).solve(sc)
        _confirmed(res)
        powers[kind] = res.net_power
        assert res.net_power <= free.net_power * (1 + 1e-9)
    # reactive impedance and declutching both beat the damper off resonance
    assert powers["spring-damper"] > 1.2 * powers["damping"]
    assert powers["declutch"] > 1.1 * powers["damping"]
    assert powers["optimal"] >= powers["declutch"]


def test_latching_holds_the_joint_at_its_turning_points():
    """driven_pendulum at 0.8 Hz (below its 0.914 Hz resonance), prototype generator and
    limits: the latching brake holds the joint where it stops (|qd| small at the latch
    window's centre), the swing grows to the 60 deg limit and the net power to many
    times the damper's; the time domain confirms it on a stable orbit and the energy
    audit closes with the brake's loss in it."""
    m = gimbalsym.load_model("driven_pendulum")
    sc = Scenario(frequency_hz=0.8, amplitude=0.01)
    gen = Generator.from_datasheet()
    lim = ControlLimits(max_torque=0.9, max_angle=math.radians(60.0), power_flow="passive")
    damper = ControlProblem(m, controller="damping", limits=lim, generator=gen).solve(sc)
    latch = ControlProblem(m, controller="latch", limits=lim, generator=gen).solve(sc)
    _confirmed(latch)
    assert latch.stability == "stable"
    assert latch.net_power > 5 * damper.net_power
    assert "max_angle[theta_p]" in latch.binding
    a = latch.audit
    assert a["brake"] > 0 and abs(a["residual"]) < 1e-6 * a["base"]
    w, phi = 2 * math.pi * 0.8, latch.parameters["phase[theta_p]"]
    t_c = (phi / (2 * w)) % (sc.period / 2)  # the window's centre (each half period)
    qd = np.asarray(latch.x)[:, 1]
    for tc in (t_c, t_c + sc.period / 2):
        k = int(np.argmin(np.abs(np.asarray(latch.t) - tc)))
        assert abs(qd[k]) < 0.1 * np.abs(qd).max()


def test_binding_limits_are_met_and_relaxing_them_raises_the_optimum():
    """driven_pendulum at 0.8 Hz, prototype generator (copper loss bounds the free
    optimum): torque and swing limits below the free optimum's peaks bind, are met to
    1e-6, and the optimum rises as they are relaxed."""
    m = gimbalsym.load_model("driven_pendulum")
    sc = Scenario(frequency_hz=0.8, amplitude=0.01)
    gen = Generator.from_datasheet()
    free = ControlProblem(m, controller="optimal", generator=gen).solve(sc)
    _confirmed(free)
    assert free.binding == ()
    for key, name in (("torque", "max_torque"), ("angle", "max_angle")):
        peak = free.peaks["theta_p"][key]
        out = []
        for frac in (0.3, 0.6):
            lim = ControlLimits(**{name: frac * peak})
            res = ControlProblem(m, controller="optimal", limits=lim, generator=gen).solve(sc)
            _confirmed(res)
            assert res.peaks["theta_p"][key] <= frac * peak * (1 + 1e-6)
            assert f"{name}[theta_p]" in res.binding
            out.append(res.net_power)
        assert out[0] < out[1] < free.net_power


def test_energy_audit_closes_with_power_flowing_both_ways():
    """full_gimbal, Chapter 5 point, prototype generator: the base's power = friction +
    mechanical PTO power, which = net electrical + copper + gear, with power flowing back."""
    m = gimbalsym.load_model("full_gimbal")
    res = ControlProblem(m, controller="optimal", limits=PROTOTYPE,
                         generator=Generator.from_datasheet()).solve(CH5, n_starts=1)
    assert res.success and res.untrusted_reason is None
    a = res.audit
    assert a["back"] > 1e-3 * a["mechanical"]  # power flows both ways
    assert abs(a["residual"]) < 1e-6 * a["base"]
    assert a["mechanical"] == pytest.approx(a["net"] + a["copper"] + a["gear"], rel=1e-9)
    assert a["gear"] > 0 and a["copper"] > 0
    assert a["net"] == pytest.approx(res.net_power, rel=0.01)
    mech = sum(res.mechanical_power.values())
    assert mech == pytest.approx(res.net_power + res.copper_loss + res.gear_loss, rel=1e-6)


def test_bad_input_is_refused_in_one_line():
    m = gimbalsym.load_model("driven_pendulum")
    with pytest.raises(InputError, match="max_angle"):
        ControlLimits(max_angle=4.0)
    with pytest.raises(InputError, match="power_flow"):
        ControlLimits(power_flow="both")
    with pytest.raises(InputError, match="saturated"):
        ControlProblem(m, controller="saturated")
    with pytest.raises(InputError, match="max_current"):
        ControlProblem(m, controller="optimal", limits=ControlLimits(max_current=1.0))
    with pytest.raises(InputError, match="controller"):
        ControlProblem(m, controller="latching")
    with pytest.raises(InputError, match="PTO joints"):
        ControlProblem(m, axes=("phi_p",))
    with pytest.raises(InputError, match="efficiency"):
        Generator(torque_constant=0.02, resistance=1.0, gear_ratio=40.0, efficiency=1.2)
    with pytest.raises(InputError, match="amplitude"):
        ControlProblem(m).solve(Scenario(frequency_hz=0.9, amplitude=0.0))


def _sea(psd):
    """A seeded 8-component white base acceleration over 0.7-1.3 x the natural frequency
    of driven_pendulum (repeat period 14.6 s)."""
    wn = 2 * math.pi * 0.914
    return random_phase_realisation(lambda w: np.full_like(w, psd), omega_min=0.7 * wn,
                                    omega_max=1.3 * wn, n_components=8, seed=1).excitation()


def test_fast_mpc_approaches_the_noncausal_optimum():
    """Where its prediction model holds (viscous joint, no Coulomb, ideal generator,
    swings ~30 deg), the compiled QP MPC's steady (second-period) power rises with the
    horizon to within 3 % of the non-causal periodic optimum of the same realisation,
    and never above it; the run is deterministic."""
    m = gimbalsym.load_model("driven_pendulum")
    exc, par = _sea(0.005), {"tau_c_theta_p": 0.0, "c_visc_theta_p": 0.02}
    T = exc.period_s
    lim = ControlLimits(max_torque=0.9, max_angle=math.radians(60.0))
    nc = noncausal_optimum(m, exc, step_s=0.05, limits=lim, parameters=par)
    steady = {}
    for H in (0.2, 3.0):
        r = receding_horizon(m, exc, horizon_s=H, step_s=0.1, duration_s=2 * T,
                             limits=lim, parameters=par)
        steady[H] = r.mean_after(T)[0]
        assert np.degrees(np.abs(r.x[:, 0]).max()) <= 60.0 + 1.0  # the soft swing limit
    assert 0 < steady[0.2] < 0.9 * steady[3.0]
    assert 0.97 * nc.net_power < steady[3.0] <= nc.net_power
    again = receding_horizon(m, exc, horizon_s=3.0, step_s=0.1, duration_s=2 * T,
                             limits=lim, parameters=par)
    assert again.mean_after(T)[0] == steady[3.0]


def test_reference_nlp_mpc_approaches_the_noncausal_optimum():
    """The nonlinear (IPOPT) MPC in a sea whose swings reach the 60 deg limit, prototype
    generator and Coulomb friction: a 6 s horizon reaches 90 % of the non-causal optimum;
    the QP MPC's linear prediction stays below both (docs/control.md)."""
    m = gimbalsym.load_model("driven_pendulum")
    exc = _sea(0.05)
    T = exc.period_s
    gen = Generator.from_datasheet()
    lim = ControlLimits(max_torque=0.9, max_angle=math.radians(60.0))
    nc = noncausal_optimum(m, exc, step_s=0.15, limits=lim, generator=gen)
    r = receding_horizon_nlp(m, exc, horizon_s=6.0, step_s=T / 97, duration_s=2 * T,
                             limits=lim, generator=gen)
    assert 0.9 * nc.net_power < r.mean_after(T)[0] <= nc.net_power * 1.01
    q = receding_horizon(m, exc, horizon_s=6.0, step_s=0.1, duration_s=2 * T, limits=lim,
                         generator=gen)
    assert 0 < q.mean_after(T)[0] < r.mean_after(T)[0]


def test_mpc_bad_input_is_refused_in_one_line():
    m = gimbalsym.load_model("driven_pendulum")
    exc = _sea(0.005)
    T = exc.period_s
    for f in (receding_horizon, receding_horizon_nlp):
        with pytest.raises(InputError, match="horizon_s"):  # longer than the record
            f(m, exc, horizon_s=3 * T, step_s=0.15, duration_s=T)
    with pytest.raises(InputError, match="power_flow"):
        receding_horizon(m, exc, horizon_s=1.0, step_s=0.1, duration_s=T,
                         limits=ControlLimits(power_flow="passive"))
    with pytest.raises(InputError, match="IrregularExcitation"):
        receding_horizon(m, CH5, horizon_s=1.0, step_s=0.1, duration_s=T)


def test_declutching_optimum_does_not_depend_on_round_off():
    """The non-convex declutching problem (duty cycle and phase): a 1e-12 change of the
    excitation moves IPOPT's path (its iteration count) but not the answer of the fixed
    starts (the best of the two)."""
    m = gimbalsym.load_model("driven_pendulum")
    prob = ControlProblem(m, controller="declutch", generator=Generator.from_datasheet(),
                          limits=ControlLimits(max_torque=0.9, max_angle=math.radians(60.0)))
    out = [prob.solve(Scenario(frequency_hz=0.8, amplitude=0.01 * (1 + e)), verify=False)
           for e in (0.0, 1e-12, -1e-12)]
    for r in out[1:]:
        assert r.net_power == pytest.approx(out[0].net_power, rel=1e-9)
        for k, v in r.parameters.items():
            assert v == pytest.approx(out[0].parameters[k], rel=1e-6, abs=1e-9)
