"""Periodic optimal control of the PTO in a regular wave: the collocation NLP and its solve.

The periodic steady state over one excitation period is discretised as in
:mod:`gimbalsym.pto.transcription` (Legendre collocation, ``degree`` points in each of
``n_intervals`` intervals, ``x(T) = x(0)``), with the PTO torque of each axis added to
the model's generalised forces (``qdd += M^-1 tau``; the model's own PTO damping and
resistive generators set to 0).  The torque is either free at every collocation point
(``optimal``) or the law of a causal controller (:mod:`gimbalsym.pto.control`) whose
parameters are the decision variables.

Decision vector ``w = [controller parameters, vec(X), vec(U), vec(P+), vec(P-)]``:
``U`` the free torques (``optimal`` only), ``P+``/``P-`` >= 0 the mechanical power
flowing into / out of the PTO at each collocation point, ``P+ - P- = -tau qd``
(non-ideal generator only).  Maximising ``eta P+ - P-/eta`` drives ``min(P+, P-)`` to
0 whenever ``eta < 1``, so the split is exact; ``passive`` power flow fixes ``P- = 0``
(with an ideal generator: ``-tau qd >= 0``) for the free torque - the causal
controllers are passive by construction with ``c >= 0`` (the spring-damper's ``k = 0``
then), and the redundant constraint, degenerate where ``qd = 0``, would only slow
IPOPT (measured: 200 s instead of 5 s on full_gimbal).  NLP parameter ``[jscale, theta, W,
p_fixed]``.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

import casadi as ca
import numpy as np

from ..errors import InputError
from ..excitation import InputMap
from ..linear.frequency_response import harmonic_input_phasor
from ..linear.linearise import linearise
from ..linear.ship_modes import SHIP_COORDINATES
from ..numeric.model import NumericModel
from ..numeric.solver_cache import cached_nlpsol
from ..roles import model_roles
from ..validation import check_integer, check_number
from .control import (
    IDEAL_GENERATOR,
    LATCH_BRAKE,
    ControlLimits,
    Generator,
    brake_torque,
    check_controller,
    controlled_point,
    controller_parameter_names,
    controller_torque,
)
from .control_result import ControlResult, assemble
from .control_sim import shooting_function, verify_control
from .limits import NO_LIMITS, _stiffness_inertia, damping_bounds, search_domain
from .multistart import START_FACTORS
from .problem import friction_width_range
from .scenario import FAMILIES, Scenario, as_scenario, excitation_family
from .transcription import collocation_coefficients, periodic_collocation_matrices

__all__ = ["INITIAL_DAMPING", "ControlProblem", "controlled_point"]

INITIAL_DAMPING = 0.1
"""Damping [N m s/rad] of the start's linear response (scaled by the start factors)."""


def _same(a: tuple, b: tuple) -> bool:
    """Two candidates are one optimum: powers within 1e-7 relative."""
    return abs(a[1] - b[1]) <= 1e-7 * max(abs(a[1]), abs(b[1]), 1e-300)


class ControlProblem:
    """The periodic PTO control NLP of one model, controller and set of limits.

    Parameters
    ----------
    model
        A model with PTO joints (pivot-driven or ship-coupled): its roles say which.
    controller
        A kind of :data:`~gimbalsym.pto.control.CONTROLLERS`.
    limits
        :class:`~gimbalsym.pto.control.ControlLimits` (default: none, reactive flow).
    generator
        :class:`~gimbalsym.pto.control.Generator` of every PTO axis (default ideal:
        the objective is the mechanical PTO power).
    axes
        PTO joints (default every PTO joint of the model).
    parameters
        Fixed parameter overrides (name -> SI).
    n_intervals, degree
        Collocation mesh (>= 4 intervals, degree 1-9).
    friction_width
        Smooth Coulomb sign width [rad/s] (as :class:`~gimbalsym.pto.PTOProblem`).
    """

    def __init__(self, model: NumericModel, *, controller: str = "optimal",
                 limits: ControlLimits | None = None, generator: Generator = IDEAL_GENERATOR,
                 axes: Sequence[str] | None = None, parameters: Mapping[str, float] | None = None,
                 n_intervals: int = 40, degree: int = 3,
                 friction_width: float = 0.05) -> None:
        limits = ControlLimits() if limits is None else limits
        if not isinstance(limits, ControlLimits) or not isinstance(generator, Generator):
            raise InputError("limits must be a gimbalsym.pto.control.ControlLimits and "
                             "generator a gimbalsym.pto.control.Generator")
        check_controller(controller, limits, generator)
        check_integer("n_intervals", n_intervals, lower=4)
        check_integer("degree", degree, lower=1, upper=9)
        roles = model_roles(model)
        self.axes = tuple(roles.pto_axes if axes is None else axes)
        if not self.axes or any(roles.pto_joint(a) is None for a in self.axes):
            raise InputError(f"model {model.name!r} cannot take a PTO controller on axes "
                             f"{self.axes}: its PTO joints are {roles.pto_axes} (none: "
                             "declare a LinearPTO/DCGenerator element or roles=)")
        lo_w, hi_w = friction_width_range(n_intervals)
        check_number("friction_width", friction_width, "rad/s", lower=lo_w, upper=hi_w)
        self.model, self.controller, self.limits, self.generator = (model, controller,
                                                                     limits, generator)
        self.n_intervals, self.degree = n_intervals, degree
        fixed = dict(parameters or {}) | dict.fromkeys(roles.friction_widths, friction_width)
        for a in self.axes:  # the controller is the PTO: the model's own PTO elements
            # (damper, resistive generators) are off
            joint = roles.pto_joint(a)
            for name in (joint.damping, joint.generators):
                if name is not None:
                    fixed[name] = 0.0
        self._fixed = fixed
        self.family = excitation_family(model)
        self.joints = tuple(c for c in model.coordinates if c not in SHIP_COORDINATES)
        defaults = model.parameter_dict(model.parameter_vector(fixed))
        self._defaults = defaults
        self.torque_bound = limits.torque_bound(generator)
        self.brake = np.zeros(len(self.axes))  # the latching brake [N m s/rad] per axis
        if controller == "latch":
            stiff = _stiffness_inertia(model, defaults)
            for a_i, a in enumerate(self.axes):
                K, M = stiff[a]
                if K <= 0:
                    raise InputError(f"controller 'latch' cannot take axis {a!r} of model "
                                     f"{model.name!r}: it has no restoring stiffness at rest "
                                     f"(K = {K:.3g} N m/rad) for the brake to hold against")
                self.brake[a_i] = LATCH_BRAKE * 2 * math.sqrt(K * M)
        self._build()
        self._bounds(defaults)
        self._solver: Any = None
        self._shooting: Any = None

    # -- the NLP --------------------------------------------------------------------------
    def _build(self) -> None:
        m, axes, kind, gen = self.model, self.axes, self.controller, self.generator
        N, d, na, nq = self.n_intervals, self.degree, len(self.axes), m.n_q
        self.tau, Cm, Dm, Bm = collocation_coefficients(d)
        n_pts, n_col = N * (d + 1), N * d
        self.n_pts, self.n_col = n_pts, n_col
        Cbig, Ebig, col = periodic_collocation_matrices(Cm, Dm, N, d)
        self._s_col = np.array([(k + self.tau[j]) / N for k in range(N)
                                for j in range(1, d + 1)])
        self.wq = np.tile(Bm[1:], N) / N  # quadrature weights over the period [-]
        channels, n_theta, expression = FAMILIES[self.family]
        imap = InputMap.for_model(m, channels, {})
        imap.require_driven(f"model {m.name!r}")
        self._select, self._expression, self.n_theta = (ca.DM(imap.selection()), expression,
                                                        n_theta)
        names = controller_parameter_names(kind)
        self.parameter_names = tuple(f"{n}[{a}]" for a in axes for n, _ in names)
        self.parameter_units = tuple(u for _ in axes for _, u in names)
        npa = len(names)
        self.n_c = npa * na
        self.ideal = gen.ideal
        nu = n_col * na if kind == "optimal" else 0
        nsplit = 0 if self.ideal else 2 * n_col * na
        self.n_u, self.n_split = nu, nsplit
        theta_c = ca.SX.sym("c", self.n_c)
        X = ca.SX.sym("X", m.n_x, n_pts)
        U = ca.SX.sym("U", na, n_col) if nu else None
        jscale, theta = ca.SX.sym("jscale"), ca.SX.sym("theta", n_theta)
        omega, pfix = ca.SX.sym("omega"), ca.SX.sym("pfix", m.n_p)
        T = 2 * ca.pi / omega
        t = ca.DM(self._s_col).T * T
        Xc = X[:, col]
        rows = [m.coordinates.index(a) for a in axes]
        if U is not None:
            TQ = U
        else:
            TQ = ca.vertcat(*[controller_torque(
                kind, theta_c[a_i * npa:(a_i + 1) * npa], Xc[qi, :], Xc[nq + qi, :], t, omega,
                torque_bound=self.torque_bound) for a_i, qi in enumerate(rows)])
        QD = ca.vertcat(*[Xc[nq + qi, :] for qi in rows])
        PM = -TQ * QD  # mechanical power into the PTO [W], (na, n_col)
        BR = ca.vertcat(*[brake_torque(kind, theta_c[a_i * npa:(a_i + 1) * npa], QD[a_i, :],
                                       t, omega, brake=float(self.brake[a_i]))
                          for a_i in range(na)]) if U is None else 0 * TQ
        u = ca.mtimes(self._select, expression(t, theta))
        point = self.point_function().map(n_col)
        XD, OUT = point(Xc, u, pfix, TQ + BR)  # the latching brake acts, is not harvested
        g = [ca.vec(ca.mtimes(X, ca.DM(Cbig)) - (T / N) * XD), ca.vec(ca.mtimes(X, ca.DM(Ebig)))]
        lbg = [np.zeros(g[0].shape[0] + g[1].shape[0])]
        ubg = [lbg[0].copy()]
        wq = ca.DM(self.wq)
        pm_mean = ca.mtimes(PM, wq)
        copper = gen.joint_resistance * ca.mtimes(TQ**2, wq)
        parts = [theta_c, ca.vec(X)] + ([ca.vec(U)] if U is not None else [])
        if self.ideal:
            J = ca.sum1(pm_mean)
            if self.limits.power_flow == "passive" and kind == "optimal":
                g.append(ca.vec(PM))
                lbg.append(np.zeros(na * n_col))
                ubg.append(np.full(na * n_col, np.inf))
            PP, PN = ca.fmax(PM, 0), ca.fmax(-PM, 0)  # reporting only
        else:
            PP, PN = ca.SX.sym("Pp", na, n_col), ca.SX.sym("Pn", na, n_col)
            parts += [ca.vec(PP), ca.vec(PN)]
            g.append(ca.vec(PP - PN - PM))
            lbg.append(np.zeros(na * n_col))
            ubg.append(np.zeros(na * n_col))
            eta = gen.efficiency
            J = ca.sum1(eta * ca.mtimes(PP, wq) - ca.mtimes(PN, wq) / eta - copper)
        if U is None and kind != "saturated" and self.torque_bound is not None:
            g.append(ca.vec(TQ))
            lbg.append(np.full(na * n_col, -self.torque_bound))
            ubg.append(np.full(na * n_col, self.torque_bound))
        w = ca.vertcat(*parts)
        p = ca.vertcat(jscale, theta, omega, pfix)
        f = -J / jscale + 1e-9 * ca.sumsqr(theta_c)
        self.nlp = {"x": w, "p": p, "f": f, "g": ca.vertcat(*g)}
        self.lbg, self.ubg = np.concatenate(lbg), np.concatenate(ubg)
        back = ca.sum1(ca.mtimes(PN, wq))
        gear = ca.sum1((1 - gen.efficiency) * ca.mtimes(PP, wq)
                       + (1 / gen.efficiency - 1) * ca.mtimes(PN, wq))
        #: ``(w, p) -> (net, mechanical per axis, back, copper, gear, TQ, OUT)``.
        self.post = ca.Function("control_post", [w, p], [
            J, pm_mean, back, ca.sum1(copper), gear, TQ, OUT])
        self._rows = rows
        self._g = ca.Function("control_g", [w, p], [self.nlp["g"]])

    def point_function(self) -> ca.Function:
        """``(x, u, p, tau) -> (xdot, [P_base, P_friction, P_pto])`` at one point
        (:func:`controlled_point`)."""
        return controlled_point(self.model, self.axes)

    def _bounds(self, defaults: Mapping[str, float]) -> None:
        """Search bounds of ``w``: controller parameters, states (the search domain and
        the angle/speed limits), free torques (the torque limit), the power split."""
        m, lim, axes = self.model, self.limits, self.axes
        n = self.nlp["x"].shape[0]
        lb, ub = np.full(n, -np.inf), np.full(n, np.inf)
        cmax = damping_bounds(NO_LIMITS, m, axes, defaults)
        stiff = _stiffness_inertia(m, defaults)
        lo_c, hi_c, init = [], [], []
        for a in axes:
            k_a = max(stiff[a][0], 0.0)
            for name, _ in controller_parameter_names(self.controller):
                lo, hi, x0 = {"c": (0.0, cmax[a], INITIAL_DAMPING),
                              "k": ((-0.95 * k_a, 10 * k_a, 0.0) if k_a > 0
                                    else (0.0, 100.0, 0.0)),
                              "duty": ((0.02, 0.8, 0.3) if self.controller == "latch"
                                       else (0.05, 1.0, 0.5)),
                              "phase": (-1.5 * math.pi, 1.5 * math.pi, 0.0)}[name]
                if name == "k" and lim.power_flow == "passive":
                    # q qd changes sign at every turning point, where c qd = 0: a PTO spring
                    # k != 0 returns power there, so a passive spring-damper is a damper
                    # (collocation points alone would let a small k slip between them)
                    lo = hi = x0 = 0.0
                lo_c.append(lo), hi_c.append(hi), init.append(x0)
        lb[:self.n_c], ub[:self.n_c] = lo_c, hi_c
        self.initial_parameters = np.array(init)
        dom = search_domain(m, self.joints, defaults)
        if lim.max_angle is not None:
            dom |= dict.fromkeys(self.joints, lim.max_angle)
        if lim.max_speed is not None:
            dom |= {f"{a}_dot": min(dom.get(f"{a}_dot", np.inf), lim.max_speed) for a in axes}
        off = self.n_c
        for name, b in dom.items():
            idx = off + m.states.index(name) + m.n_x * np.arange(self.n_pts)
            lb[idx], ub[idx] = -b, b
        off += m.n_x * self.n_pts
        if self.n_u and self.torque_bound is not None:
            lb[off:off + self.n_u], ub[off:off + self.n_u] = -self.torque_bound, self.torque_bound
        off += self.n_u
        if self.n_split:
            half = self.n_split // 2
            lb[off:off + self.n_split] = 0.0
            if lim.power_flow == "passive" and self.controller == "optimal":
                ub[off + half:off + self.n_split] = 0.0
        self.lbw, self.ubw = lb, ub
        self._state_domain = dom

    # -- solve ----------------------------------------------------------------------------
    def fixed_for(self, scenario: Scenario) -> np.ndarray:
        """Fixed parameters at this point (a wave scenario's coefficients, overrides win)."""
        return self.model.parameter_vector({**scenario.model_parameters, **self._fixed})

    def _guess(self, sc: Scenario, pfix: np.ndarray, c0: np.ndarray, params: np.ndarray
               ) -> np.ndarray:
        """The linear response of the dampers ``c0`` (per axis), as a decision vector."""
        m = self.model
        pvd = m.parameter_dict(pfix)
        roles = model_roles(m)
        for a, c in zip(self.axes, c0):
            pvd[roles.pto_joint(a).damping] = c
        lin = linearise(m, parameters=pvd, outputs=())
        Xp = np.linalg.solve(1j * sc.omega * np.eye(m.n_x) - lin.A,
                             lin.B @ harmonic_input_phasor(lin, sc.excitation))
        N, d = self.n_intervals, self.degree
        tk = np.array([(k + self.tau[j]) * sc.period / N for k in range(N)
                       for j in range(d + 1)])
        X = (Xp[:, None] * np.exp(1j * sc.omega * tk)[None, :]).real
        for name, b in self._state_domain.items():  # inside the search domain (80 %)
            i = m.states.index(name)
            peak = np.abs(X[i]).max()
            if peak > 0.8 * b:
                X *= 0.8 * b / peak
        Xc = X[:, [k * (d + 1) + j for k in range(N) for j in range(1, d + 1)]]
        QD = np.array([Xc[m.n_q + m.coordinates.index(a)] for a in self.axes])
        TQ = -np.asarray(c0)[:, None] * QD
        if self.torque_bound is not None:
            TQ = np.clip(TQ, -0.8 * self.torque_bound, 0.8 * self.torque_bound)
        PM = -TQ * QD
        parts = [params, X.ravel(order="F")]
        if self.n_u:
            parts.append(TQ.ravel(order="F"))
        if self.n_split:
            pn = (np.zeros_like(PM) if self.limits.power_flow == "passive"
                  and self.controller == "optimal" else np.maximum(-PM, 0))
            parts += [np.maximum(PM, 0).ravel(order="F"), pn.ravel(order="F")]
        return np.concatenate(parts)

    def nlp_parameters(self, sc: Scenario, jscale: float = 1.0) -> np.ndarray:
        """``[jscale, theta, W, p_fixed]`` for this operating point."""
        return np.concatenate([[jscale], sc.theta, [sc.omega], self.fixed_for(sc)])

    def solver(self) -> Any:
        """The IPOPT solver (built once; cached across processes)."""
        if self._solver is None:
            opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                    "ipopt.tol": 1e-10, "ipopt.acceptable_tol": 1e-7,
                    "ipopt.max_iter": 1000, "ipopt.mu_strategy": "adaptive"}
            self._solver = cached_nlpsol("control", "ipopt", self.nlp, opts)
        return self._solver

    def shooting(self) -> Any:
        """The closed-loop one-period map, its quadratures and Jacobian (built once;
        :func:`~.control_sim.shooting_function`)."""
        if self._shooting is None:
            self._shooting = shooting_function(self)
        return self._shooting

    def solve(self, scenario: Any, *, n_starts: int = 2, verify: bool = True,
              initial: Mapping[str, float] | None = None) -> ControlResult:
        """Optimise the controller for one regular-wave (or base-motion) operating point.

        Parameters
        ----------
        scenario
            A :class:`~gimbalsym.pto.Scenario`, ``HarmonicExcitation`` or
            ``RegularWaveForces``.
        n_starts
            Starts: the linear response of the damper ``INITIAL_DAMPING`` x the first
            ``n_starts`` of :data:`~gimbalsym.pto.multistart.START_FACTORS` (the
            controller's damping starts there too; other parameters at their documented
            initial values).  The most powerful converged optimum wins (the earlier
            start on a tie within 1e-9).
        verify
            Re-simulate the optimum in the time domain (:mod:`.control_sim`): CVODES
            Newton shooting of the closed loop (free torque: its collocation polynomial
            as a feed-forward), Floquet stability and the energy audit.
        initial
            Initial controller parameters by name (``"c[theta_p]"``, ...).
        """
        check_integer("n_starts", n_starts, lower=1, upper=len(START_FACTORS))
        sc = as_scenario(scenario)
        if sc.family != self.family:
            raise InputError(f"model {self.model.name!r} is driven by {self.family} "
                             f"excitation, got a {sc.family} scenario")
        if sc.amplitude == 0 and sc.vertical_amplitude == 0:
            raise InputError("the excitation amplitude is 0 m: nothing moves the harvester "
                             "and every controller harvests 0 W; give an amplitude > 0 m")
        unknown = sorted(set(initial or {}) - set(self.parameter_names))
        if unknown:
            raise InputError(f"initial: {unknown} are not controller parameters; choose "
                             f"from {self.parameter_names}")
        t0 = time.perf_counter()
        pfix = self.fixed_for(sc)
        solver = self.solver()
        na = len(self.axes)
        starts = [np.full(na, INITIAL_DAMPING * f) for f in START_FACTORS[:n_starts]]
        # reserve starts, while every optimum found is unstable: the controller optimised
        # on one axis alone (the others' parameters 0) from the damper x 10 on that axis,
        # then on all - the way onto another branch of coexisting orbits
        reserve = list(range(na)) if na > 1 else []
        cands: list = []
        iters = 0

        def run(c0, *, alone=None):
            nonlocal iters
            params = self.initial_parameters.copy()
            k = 0
            for i, name in enumerate(self.parameter_names):
                if name.startswith("c["):
                    params[i] = min(c0[k], self.ubw[i])
                    k += 1
                if initial and name in initial:
                    params[i] = float(initial[name])
            w0 = np.clip(self._guess(sc, pfix, c0, params), self.lbw, self.ubw)
            if self.controller == "latch":
                self._latch_at_turning_points(w0, sc, initial)
            p1 = self.nlp_parameters(sc)
            jscale = max(abs(float(self.post(w0, p1)[0])), 1e-6)
            pn = self.nlp_parameters(sc, jscale)
            lbx, ubx = self.lbw, self.ubw
            if alone is not None:  # first the controller on axis `alone` only, then all
                npa = self.n_c // na
                lbx, ubx = lbx.copy(), ubx.copy()
                off = [i for i in range(self.n_c) if i // npa != alone]
                lbx[off] = ubx[off] = np.clip(0.0, self.lbw[off], self.ubw[off])
                w0[off] = lbx[off]
                first = solve_from(w0, lbx, ubx, pn, p1)
                # the one-axis optimum is a controller too (it can sit at a fold of
                # the orbit branch, where releasing the other axes jumps branches)
                return [first, solve_from(np.clip(first[2], self.lbw, self.ubw),
                                          self.lbw, self.ubw, pn, p1)]
            return solve_from(w0, lbx, ubx, pn, p1)

        def solve_from(w0, lbx, ubx, pn, p1):
            nonlocal iters
            sol = solver(x0=w0, p=pn, lbx=lbx, ubx=ubx, lbg=self.lbg, ubg=self.ubg)
            st = solver.stats()
            iters += int(st["iter_count"])
            w = np.asarray(sol["x"]).ravel()
            ok = bool(st["success"]) and self.violation(w, pn) < 1e-6
            return (ok, float(self.post(w, p1)[0]), w, str(st["return_status"]))

        cands = [run(c0) for c0 in starts]

        def pick(pool):  # most powerful converged first; the earlier start on a tie
            best = pool[0]
            for c in pool[1:]:
                if (c[0] and not best[0]) or (c[0] == best[0]
                                              and c[1] > best[1] + 1e-9 * abs(best[1])):
                    best = c
            return best

        def result(c):
            return assemble(self, sc, c[2], success=c[0], status=c[3], iterations=iters,
                            elapsed=time.perf_counter() - t0)

        pool = [c for c in cands if c[0]]
        if not pool or not verify:
            return result(pick(pool or cands))
        first, checked = None, []
        while pool or (reserve and self.controller != "optimal"):
            if not pool:  # every optimum so far unstable: the next reserve start
                i = reserve.pop(0)
                pool = [c for c in run(10 * INITIAL_DAMPING * np.eye(na)[i], alone=i)
                        if c[0]]
                if not pool:
                    continue
            c = pick(pool)
            pool = [x for x in pool if x is not c]
            if any(_same(c, x) for x in checked):
                continue
            res = verify_control(self, result(c))
            checked.append(c)
            first = res if first is None or res.net_power > first.net_power else first
            if res.untrusted_reason is None or self.controller == "optimal":
                return replace(res, iterations=iters, solve_time=time.perf_counter() - t0)
        return replace(first, iterations=iters, solve_time=time.perf_counter() - t0)

    def _latch_at_turning_points(self, w0: np.ndarray, sc: Scenario,
                                 initial: Mapping[str, float] | None) -> None:
        """The start's latch phase at the turning points of its linear response: ``q ~
        cos(W t + psi)`` stops where ``2 W t = -2 psi`` (in place, unless ``initial``)."""
        m, N, d = self.model, self.n_intervals, self.degree
        X = w0[self.n_c:self.n_c + m.n_x * self.n_pts].reshape((m.n_x, -1), order="F")
        tk = np.array([(k + self.tau[j]) * sc.period / N for k in range(N)
                       for j in range(d + 1)])
        for a in self.axes:
            name = f"phase[{a}]"
            if initial and name in initial:
                continue
            q = X[m.coordinates.index(a)]
            psi = float(np.angle(np.sum(q * np.exp(-1j * sc.omega * tk))))
            w0[self.parameter_names.index(name)] = math.remainder(-2 * psi, 2 * math.pi)

    def violation(self, w: np.ndarray, pnlp: np.ndarray) -> float:
        """Largest violation of the constraints and bounds at ``w``."""
        if not np.all(np.isfinite(w)):
            return math.inf
        gv = np.asarray(self._g(w, pnlp)).ravel()
        return float(max(np.max(self.lbg - gv, initial=0.0), np.max(gv - self.ubg, initial=0.0),
                         np.max(self.lbw - w, initial=0.0), np.max(w - self.ubw, initial=0.0)))
