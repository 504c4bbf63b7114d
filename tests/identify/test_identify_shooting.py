"""The multiple-shooting graphs: forward sensitivities equal CasADi's algorithmic
differentiation of the plain integration; the fit's own convergence verdict."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

import gimbalsym
from gimbalsym.identify import MeasuredRecord, fit
from gimbalsym.identify.shooting import (
    build_steps,
    input_stencil,
    record_graphs,
    single_shooting,
)


@pytest.mark.parametrize("n_samples, interval", [(47, 10), (41, 10), (9, 20)])
def test_sensitivities_equal_algorithmic_differentiation(n_samples, interval):
    """``full_gimbal`` with random inputs and data, a tail interval or none, or a single
    short interval: residuals, gaps and their Jacobians in (theta, nodes) agree with
    ``ca.jacobian`` of the plain graphs to round-off."""
    model = gimbalsym.load_model("full_gimbal")
    names = ["c_visc_theta_p", "tau_c_phi_p", "z_pend"]
    idx = [list(model.parameters).index(n) for n in names]
    p0 = model.parameter_vector({"friction_width": 0.05})
    steps = build_steps(model, dt=0.01, substeps=2, measured=("theta_p", "phi_p"), p0=p0,
                        idx=idx, scale=np.array([0.01, 0.02, 0.28]))
    rng = np.random.default_rng(3)
    U = rng.normal(size=(model.n_u, n_samples)) * 0.1
    data = rng.normal(size=(2, n_samples)) * 0.1
    n_nodes = (n_samples - 1) // interval + 1
    X, th, w = ca.MX.sym("X", 4, n_nodes), ca.MX.sym("th", 3), ca.MX.sym("w", 2)
    g = record_graphs(steps, X, th, U, data, w, interval)
    W = ca.vertcat(th, ca.vec(X))
    f = ca.Function("f", [W, w], [
        g.e_plain, g.e, ca.jacobian(g.e_plain, W), ca.horzcat(g.J_theta, g.J_nodes),
        g.gaps_plain, g.gaps, ca.jacobian(g.gaps_plain, W), ca.horzcat(g.G_theta, g.G_nodes)])
    w0 = np.concatenate([[1.0, -0.5, -1.0], rng.normal(size=4 * n_nodes) * 0.3])
    out = [np.asarray(ca.densify(o)) for o in f(w0, [1.0, 2.0])]
    assert out[0].shape[0] == 2 * n_samples
    for a, b in ((0, 1), (2, 3), (4, 5), (6, 7)):
        assert out[a].shape == out[b].shape
        size = max(1.0, np.abs(out[a]).max(initial=0.0))
        assert np.allclose(out[a], out[b], rtol=0, atol=1e-12 * size)
    # the single-shooting Jacobian of the whole record, in (x0, theta), likewise
    x0, theta = ca.MX.sym("x0", 4), ca.MX.sym("theta", 3)
    acc = steps.step.mapaccum("acc", n_samples - 1)
    Xs = ca.horzcat(x0, acc(x0, ca.repmat(theta, 1, n_samples - 1), input_stencil(U)))
    E = ca.vec((Xs[:2, :] - data) * ca.repmat(ca.DM([1.0, 2.0]), 1, n_samples))
    ref = ca.Function("ref", [x0, theta], [E, ca.jacobian(E, ca.vertcat(x0, theta))])
    e_ref, J_ref = ref(w0[3:7], w0[:3])
    e, J = single_shooting(steps, w0[3:7], w0[:3], U, data, np.array([1.0, 2.0]))
    assert np.allclose(e, np.asarray(e_ref).ravel(), rtol=0, atol=1e-12)
    assert np.allclose(J, np.asarray(J_ref), rtol=0, atol=1e-10 * np.abs(J).max())


def test_an_optimiser_stopped_early_is_not_converged():
    model = gimbalsym.load_model("simple_pendulum")
    t = np.arange(0.0, 4.0, 0.01)
    y = 0.3 * np.cos(5.94 * t) * np.exp(-0.1 * t)
    rec = MeasuredRecord.from_arrays(t, {"theta_p": (y, "rad")})
    r = fit(model, rec, ["c_visc_theta_p", "l_p"], guess={"tau_c_theta_p": 0.0, "l_p": 0.2},
            max_iter=1)
    assert not r.converged and not r.trusted
    assert any("did not converge (Maximum_Iterations_Exceeded" in s for s in r.reasons)


def test_inputs_between_samples_follow_the_cubic_through_four_samples():
    """The stencil's cubic reproduces a cubic polynomial exactly (Catmull-Rom is exact to
    second order and its tangents are central differences: a quadratic is exact) and a
    0.9 Hz sine at 100 Hz to ~1e-5 of its amplitude, where the chord errs by 4e-4."""
    from gimbalsym.identify.shooting import _catmull_rom

    t = np.arange(0.0, 0.2, 0.01)
    for f, tol in ((lambda s: 2.0 - 3.0 * s + 40.0 * s**2, 1e-12),
                   (lambda s: np.sin(2 * np.pi * 0.9 * s), 2e-5)):
        UU = input_stencil(f(t)[None, :])
        uu = ca.SX.sym("uu", 4)
        g = ca.Function("g", [uu], [_catmull_rom(uu, 1, 0.5)])
        mid = np.asarray(g.map(UU.shape[1])(UU)).ravel()
        exact = f(t[:-1] + 0.005)
        assert np.abs(mid[1:-1] - exact[1:-1]).max() < tol
