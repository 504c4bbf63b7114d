"""A reusable PTO-design NLP: problem set-up, IPOPT solvers and the solve strategy.

Strategy of :meth:`PTOProblem.solve`: an exact-penalty solve (constraint slacks in the
objective) from the linear-response guess (or a neighbour's optimum); if it leaves a
violation or fails, a feasibility phase minimises the violations from several starts,
and from a feasible point the power is optimised with hard constraints.  The
multi-start rule over the local optima of the non-convex NLP near resonance (a fixed
set of starts, the best *stable* optimum) is :mod:`gimbalsym.pto.multistart`.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import replace
from types import MappingProxyType
from typing import Any

import numpy as np

from ..dofs import HULL_COORDINATES
from ..errors import InputError
from ..excitation import HarmonicExcitation
from ..excitation.waves import RegularWaveForces
from ..numeric.model import NumericModel
from ..numeric.solver_cache import cached_nlpsol
from ..roles import model_roles
from ..validation import check_integer, collect
from .design import OBJECTIVES, PTO_KINDS, DesignVariable, default_axes, design_variables
from .guess import initial_point
from .limits import ANGLE_DOMAIN_DEG, Limits, constraint_groups, resolve_limits, search_domain
from .multistart import START_FACTORS, best_power, best_stable
from .postprocess import assemble_result
from .result import FEAS_TOL, PTOOptimum
from .scenario import Scenario, as_scenario, excitation_family
from .shooting import prepare_orbits, verify_orbits
from .shooting import verify as _verify
from .transcription import Transcription

__all__ = ["FRICTION_WIDTH_RANGE", "PTOProblem", "friction_width_range"]

def friction_width_range(n_intervals: int) -> tuple[float, float]:
    """Smooth Coulomb sign widths ``w`` [rad/s] the collocation NLP resolves.

    Below ``0.4 / n_intervals`` (0.01 rad/s on the default 40-interval mesh) the
    ``tanh(qd / w)`` switch is sharper than the mesh: measured on ``full_gimbal`` at
    0.9 Hz, 45 deg, 10 mm, ``w = 0.002`` leaves 1.4 % between the NLP and the shooting
    check and ``w = 0.005`` lands on a poor local optimum, while ``w = 0.01`` agrees to
    3e-5; ``w = 0`` (the exact sign) ran for minutes into CV_TOO_MUCH_WORK.  Above
    1 rad/s the "friction" is a viscous damper in disguise (``driven_pendulum``: the
    optimum power moves by 1 % at ``w = 1`` and by 9 % at ``w = 3``).
    """
    return 0.4 / n_intervals, 1.0


FRICTION_WIDTH_RANGE = friction_width_range(40)
"""Valid ``friction_width`` [rad/s] on the default mesh (40 intervals)."""

#: An operating point: a scenario or an excitation (weight 1).
Point = Scenario | HarmonicExcitation | RegularWaveForces

class PTOProblem:
    """A reusable PTO-design NLP (build once, solve for many operating points).

    Parameters
    ----------
    model
        A model with pivot inputs (catalogue ``driven_pendulum``, ``full_gimbal``, ... or
        a user's, e.g. from :func:`gimbalsym.generate`): its roles
        (:attr:`~gimbalsym.numeric.model.NumericModel.roles`) say which parameter is
        the PTO damping / load resistance of which joint, whatever their names.
    parameters
        Fixed parameter overrides (e.g. viscous damping, Coulomb torques).
    pto
        ``"linear"`` (the PTO damping of each axis, ``c_pto_<q>`` in the catalogue),
        ``"generator"`` (the load resistance of the axis's generator, ``R_load_<q>``) or
        ``"reactive"`` (free torque history: the complex-conjugate bound).
    objective
        ``"mechanical"`` (mean ``P_pto``) or ``"electrical"`` (mean ``P_load``,
        generator only).
    axes
        PTO joints (default: every joint whose PTO role has the parameter ``pto`` designs).
    n_gen
        Generators per PTO joint (generator mode) [-].
    limits
        :class:`~gimbalsym.pto.limits.Limits`; ``None``: the thesis prototype's for a
        catalogue model, none for any other (:func:`~gimbalsym.pto.limits.resolve_limits`;
        the result's ``limits_note`` says which).
    n_intervals, degree
        Collocation intervals per period (>= 4) and Legendre degree (1-9).
    friction_width
        Smooth-sign width of the Coulomb friction [rad/s], in
        :func:`friction_width_range` (``[0.01, 1]`` on the default mesh; ``None``: keep
        the model's, which must be in it too).
    n_scenarios
        Operating points solved simultaneously (sharing the design).
    extra_design
        Additional model parameters as decision variables: name -> (lower, upper)
        bounds (co-design).
    derived
        Callable mapping the symbolic parameter dictionary to overrides of dependent
        parameters (e.g. ``{"I_p": m_p * l_p**2 + I_hub}``).
    ipopt_options
        Extra IPOPT options.
    channel_map
        Model input -> excitation channel for inputs not named as a pivot channel (e.g.
        ``follow("x_cart", "X_p")``), on top of the channels the model's roles declare.
    """

    def __init__(
        self,
        model: NumericModel,
        *,
        parameters: Mapping[str, float] | None = None,
        pto: str = "linear",
        objective: str = "mechanical",
        axes: Sequence[str] | None = None,
        n_gen: float = 1.0,
        limits: Limits | None = None,
        n_intervals: int = 40,
        degree: int = 3,
        friction_width: float | None = 0.05,
        n_scenarios: int = 1,
        extra_design: Mapping[str, tuple[float, float]] | None = None,
        derived: Callable[[Mapping[str, Any]], Mapping[str, Any]] | None = None,
        ipopt_options: Mapping[str, Any] | None = None,
        channel_map: Mapping[str, str] | None = None,
    ) -> None:
        roles = model_roles(model)
        widths = roles.friction_widths  # the smooth Coulomb sign widths (catalogue: one)
        has_width = bool(widths)
        given = dict(parameters or {})
        width_of = {n: (friction_width if friction_width is not None
                        else given.get(n, model.parameters[n])) for n in widths}
        with collect() as v:
            v.choice("pto", pto, PTO_KINDS)
            v.choice("objective", objective, OBJECTIVES)
            v.integer("n_intervals", n_intervals, lower=4)
            v.integer("degree", degree, lower=1, upper=9)
            v.integer("n_scenarios", n_scenarios, lower=1)
            v.number("n_gen", n_gen, "-", lower=0.0, lower_inclusive=False)
            if has_width and isinstance(n_intervals, int) and n_intervals >= 4:
                lo_w, hi_w = friction_width_range(n_intervals)
                for n, width in width_of.items():
                    if width is None:
                        continue
                    label = ("friction_width" if friction_width is not None else
                             f"{n} (the model's)")
                    v.number(label, width, "rad/s", lower=lo_w, upper=hi_w)
                    if friction_width is not None:
                        break  # one value for every width
            if objective == "electrical" and pto != "generator":
                v.fail("objective='electrical' needs pto='generator' (the load power of the "
                       "datasheet generator); a linear damper has no electrical side")
        self.model = model
        limits, self.limits_note = resolve_limits(model, limits)  # the one rule
        self.pto, self.objective, self.limits = pto, objective, limits
        self.n_intervals, self.degree, self.n_scenarios = n_intervals, degree, n_scenarios
        role = "load_resistance" if pto == "generator" else "damping"
        self.axes = (default_axes(model, role) or (roles.pto_axes if pto == "reactive"
                                                   else ())) if axes is None else tuple(axes)
        if not self.axes or any(a not in model.coordinates for a in self.axes):
            raise InputError(f"axes = {self.axes} is not valid; choose a non-empty subset of "
                             f"{model.coordinates} with a PTO (PTO joints: {roles.pto_axes})")
        # (an axis without a PTO role is refused by design_variables, naming the role)
        need = [f"tau_pto_{a}" for a in self.axes if roles.pto_joint(a) is not None]
        need += ["P_load" if objective == "electrical" else "P_pto"]
        lacking = [o for o in need if o not in model.outputs]
        if lacking:
            raise InputError(f"model {model.name!r} has no output {', '.join(lacking)}: build "
                             f"it with its PTO force elements (LinearPTO/DCGenerator) or "
                             f"declare them with roles= so their torque and power are outputs")
        fixed = dict(parameters or {})
        if friction_width is not None:
            fixed |= dict.fromkeys(widths, friction_width)
        for a in self.axes:
            joint = roles.pto_joint(a)
            damping = None if joint is None else joint.damping
            if pto == "generator":
                if joint is not None and joint.generators is not None:
                    fixed[joint.generators] = n_gen
                if damping is not None:
                    fixed.setdefault(damping, 0.0)
            elif pto == "reactive" and damping is not None:
                fixed[damping] = 0.0
        self._fixed = MappingProxyType(fixed)
        #: Fixed parameter vector; a wave scenario's coefficients at its frequency
        #: replace the model's defaults in :meth:`fixed_for` (overrides win).
        self.fixed_parameters = model.parameter_vector(fixed)
        #: Excitation family of the model's inputs (``"harmonic"`` or ``"waves"``).
        self.family = excitation_family(model)
        defaults = model.parameter_dict(self.fixed_parameters)
        #: The decision variables (name, axis, unit, bounds, initial value).
        self.variables: tuple[DesignVariable, ...] = design_variables(
            model, pto=pto, axes=self.axes, limits=limits, extra=extra_design,
            defaults=defaults)
        self.design_names = tuple(v.name for v in self.variables)
        #: Harvester joints (the swing-angle limit and the reported amplitudes): every
        #: coordinate but a ship-coupled model's hull motions (heave [m], roll, pitch).
        self.joints = tuple(c for c in model.coordinates if c not in HULL_COORDINATES)
        gears = [j.gear_ratio for a in self.axes if (j := roles.pto_joint(a)) is not None
                 and j.gear_ratio is not None]
        gear = float(defaults[gears[0]]) if gears else None
        groups = constraint_groups(limits, self.joints, self.axes, gear_ratio=gear)
        self.transcription = Transcription(
            model, variables=self.variables, axes=self.axes, groups=groups,
            reactive=pto == "reactive", objective=objective, n_intervals=n_intervals,
            degree=degree, n_scenarios=n_scenarios, derived=derived, family=self.family,
            channel_map=channel_map)
        self.transcription.bound_states(search_domain(model, self.joints, defaults,
                                                      groups=groups))
        self._ipopt = dict(ipopt_options or {})
        self._solvers: dict[bool, Any] = {}
        #: ``"primal"``: warm starts reuse the neighbour's states and design only (cold
        #: IPOPT barrier); ``"primal-dual"``: also its multipliers with
        #: ``warm_start_init_point`` and a small initial barrier parameter.
        self.warm_start_mode = "primal"

    # -- set-up ---------------------------------------------------------------------------
    def _solver(self, warm: bool) -> Any:
        if warm not in self._solvers:
            opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                    "ipopt.tol": 1e-10, "ipopt.acceptable_tol": 1e-7,
                    "ipopt.max_iter": 500, "ipopt.mu_strategy": "adaptive"}
            if warm:
                opts |= {"ipopt.warm_start_init_point": "yes",
                         "ipopt.warm_start_bound_push": 1e-9,
                         "ipopt.warm_start_mult_bound_push": 1e-9,
                         "ipopt.mu_init": 1e-5}
            opts |= {k if k.startswith("ipopt.") else f"ipopt.{k}": v
                     for k, v in self._ipopt.items()}
            self._solvers[warm] = cached_nlpsol("pto", "ipopt", self.transcription.nlp, opts)
        return self._solvers[warm]

    def design_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper search bounds of the design, in :attr:`design_names` order."""
        return (np.array([v.lower for v in self.variables], dtype=float),
                np.array([v.upper for v in self.variables], dtype=float))

    def initial_design(self, initial: Mapping[str, float] | None = None) -> np.ndarray:
        """The initial design: each variable's default, overridden by ``initial``."""
        init = dict(initial or {})
        unknown = sorted(set(init) - set(self.design_names))
        if unknown:
            raise InputError(f"initial: {unknown} are not design variables; choose from "
                             f"{self.design_names}")
        return np.array([v.with_initial(init[v.name]).initial if v.name in init
                         else v.initial for v in self.variables], dtype=float)

    def _scenarios(self, scenarios: Point | Sequence[Point]) -> tuple[Scenario, ...]:
        one = isinstance(scenarios, Scenario | HarmonicExcitation | RegularWaveForces)
        scs = tuple(as_scenario(s) for s in ((scenarios,) if one else scenarios))
        if len(scs) != self.n_scenarios:
            raise InputError(f"this problem was built for {self.n_scenarios} scenario(s), "
                             f"got {len(scs)}")
        need = {"harmonic": "pivot base motions (Scenario(frequency_hz=..., amplitude=...) "
                            "or HarmonicExcitation)",
                "waves": "regular-wave forces (RegularWaveForces or Scenario.of(...))"}
        bad = [s.family for s in scs if s.family != self.family]
        if bad:
            raise InputError(f"model {self.model.name!r} is driven by "
                             f"{need[self.family]}, got a {bad[0]} scenario")
        if all(s.amplitude == 0 and s.vertical_amplitude == 0 for s in scs):
            raise InputError("the excitation amplitude is 0 m at every operating point: "
                             "nothing moves the harvester and every design harvests 0 W "
                             "(no optimum); give an amplitude > 0 m")
        self.fixed_for(scs)  # one set of wave-frequency coefficients (checked here)
        return scs

    def fixed_for(self, scenarios: Sequence[Scenario]) -> np.ndarray:
        """Fixed parameter vector for these operating points: a wave scenario's added
        mass, radiation damping and hydrostatics at its frequency replace the model's
        defaults (the problem's ``parameters`` overrides still win)."""
        over = [s.model_parameters for s in scenarios]
        if not any(over):
            return self.fixed_parameters
        if any(o != over[0] for o in over[1:]):
            raise InputError("wave scenarios of one NLP share the design and the model "
                             "parameters: give them one wave frequency (one set of "
                             "hydrodynamic coefficients), or solve them one at a time")
        return self.model.parameter_vector({**over[0], **self._fixed})

    def _start(self, scs: tuple[Scenario, ...], design: np.ndarray) -> np.ndarray:
        return initial_point(self.transcription, scs, design, self.fixed_for(scs),
                             max_angle_deg=self.limits.max_angle_deg or ANGLE_DOMAIN_DEG)

    # -- solve ----------------------------------------------------------------------------
    def solve(
        self,
        scenarios: Point | Sequence[Point],
        *,
        initial: Mapping[str, float] | None = None,
        warm_start: PTOOptimum | None = None,
        verify: bool = False,
        n_starts: int = 1,
        progress: Callable[[str], None] | None = None,
    ) -> PTOOptimum:
        """Optimise the design for the given operating point(s).

        Parameters
        ----------
        scenarios
            One operating point or ``n_scenarios`` of them: :class:`Scenario` objects
            (excitation and weight), :class:`~gimbalsym.excitation.HarmonicExcitation`
            objects (pivot-driven models) or
            :class:`~gimbalsym.excitation.waves.RegularWaveForces` objects (ship-coupled
            models; their hydrodynamic coefficients set the model's).
        initial
            Initial design values (name -> value); default 0.1 N m s/rad / 5 ohm.
        warm_start
            A previous result of this problem (e.g. a neighbouring operating point):
            its primal(-dual) solution starts IPOPT (the first start only).
        verify
            Recompute the objective by CVODES shooting and classify the periodic
            orbit's Floquet stability, and return the best *stable* optimum by the
            multi-start rule of :mod:`gimbalsym.pto.multistart` (unstable optima are
            kicked along their unstable Floquet direction and re-solved; while none is
            stable, the further base starts are tried in order); if none is stable,
            the best is returned with ``untrusted_reason`` saying so.
        n_starts
            Base starts: the initial design's PTO variables scaled by the first
            ``n_starts`` factors of :data:`~gimbalsym.pto.multistart.START_FACTORS`
            (2, 10, 0.5, 1, 0.1, 3).  Without ``verify`` the most powerful successful
            optimum is returned (the earlier start on a tie).
        progress
            Called with a one-line status message after each start and check.
        """
        check_integer("n_starts", n_starts, lower=1, upper=len(START_FACTORS))
        scs = self._scenarios(scenarios)
        say = progress or (lambda _msg: None)
        t0 = time.perf_counter()
        cands = []
        # reactive control: no model parameter to re-simulate (verify is a no-op)
        checking = verify and self.pto != "reactive"
        with ThreadPoolExecutor(1, thread_name_prefix="gimbalsym-shooting") as shooter:
            early: list[tuple[PTOOptimum, Future]] = []
            for k, fac in enumerate(START_FACTORS[:n_starts]):
                r = self._solve_once(scs, self._scaled(initial, fac),
                                     warm_start if k == 0 else None)
                cands.append(r)
                say(f"start {k + 1}/{n_starts} (initial design x {fac:g}): {r.power:.6g} W, "
                    f"{r.iterations} IPOPT iterations"
                    + ("" if r.success else f" ({r.status})"))
                if checking and k == 0 < n_starts - 1 and r.success and r.feasible:
                    # the first optimum's CVODES check, worked out while the next start
                    # solves (CasADi's calls release the GIL): the rule below reads it
                    # if and when it checks that optimum, so the answer is the same
                    prepare_orbits(self, r)  # its CasADi functions built on this thread
                    early.append((r, shooter.submit(verify_orbits, self, r)))
            if checking and any(r.feasible for r in cands):
                reserve = ((lambda f=f: self._solve_once(scs, self._scaled(initial, f), None))
                           for f in START_FACTORS[n_starts:])
                return best_stable(self, scs, cands, t0=t0, progress=progress,
                                   reserve=reserve, checked_early=early)
        res = best_power(cands)
        return replace(res, iterations=sum(r.iterations for r in cands),
                       solve_time=time.perf_counter() - t0)

    def _scaled(self, initial: Mapping[str, float] | None, fac: float) -> dict[str, float]:
        """The initial design with its PTO variables scaled by ``fac`` (extras kept)."""
        d0 = dict(zip(self.design_names, self.initial_design(initial)))
        return {v.name: d0[v.name] * (fac if v.role != "extra" else 1.0)
                for v in self.variables}

    def verify(self, result: PTOOptimum) -> PTOOptimum:
        """Re-simulate ``result`` by CVODES shooting (see :func:`gimbalsym.pto.shooting.verify`)."""

        return _verify(self, result)

    def _solve_once(self, scs: tuple[Scenario, ...], initial: Mapping[str, float] | None,
                    warm_start: PTOOptimum | None, *, start: np.ndarray | None = None
                    ) -> PTOOptimum:
        """One IPOPT solve from the linear response of ``initial``, from ``warm_start``
        or from the decision vector ``start`` (whose design then is the initial one)."""
        tr = self.transcription
        t0 = time.perf_counter()
        nd, ns = tr.n_design, tr.n_slack
        lo, hi = self.design_bounds()
        lbx, ubx = tr.lbw.copy(), tr.ubw.copy()  # the states' search bounds
        lbx[:nd], ubx[:nd] = lo, hi
        lbx[nd:nd + ns] = 0.0
        warm = (warm_start is not None and warm_start._warm is not None
                and warm_start._warm[0].shape == lbx.shape)
        lam_x0 = lam_g0 = jscale = None
        if warm:
            w0, lam_x0, lam_g0, jscale = warm_start._warm
            primal_dual = self.warm_start_mode != "primal"
            solver = self._solver(primal_dual)
            if not primal_dual:
                lam_x0 = lam_g0 = None
        else:
            w0 = self._start(scs, self.initial_design(initial)) if start is None else start
            if start is not None:
                initial = dict(zip(self.design_names, start[:nd]))
            solver = self._solver(False)
        if jscale is None:  # objective scale: the start's guess power; without limits the
            # default design's, one scale for every start (docs/pto_design.md)
            p0 = tr.nlp_parameters(scs, self.fixed_for(scs), alpha=0.0, jscale=1.0)
            w_ref = w0 if tr.n_slack else self._start(scs, self.initial_design())
            jscale = max(abs(float(tr.post(w_ref, p0)[0])), 1e-6)
        pnlp = tr.nlp_parameters(scs, self.fixed_for(scs), alpha=0.0, jscale=jscale)
        args = {"x0": w0, "p": pnlp, "lbx": lbx, "ubx": ubx, "lbg": tr.lbg, "ubg": tr.ubg}
        if lam_x0 is not None:
            args |= {"lam_x0": lam_x0, "lam_g0": lam_g0}
        sol = solver(**args)
        st = solver.stats()
        status, iters, success = st["return_status"], int(st["iter_count"]), bool(st["success"])
        wopt = np.asarray(sol["x"]).ravel()
        if not success and warm:  # retry cold
            res = self._solve_once(scs, initial, None)
            return replace(res, iterations=res.iterations + iters,
                           solve_time=time.perf_counter() - t0)
        tol_s = FEAS_TOL * np.maximum(tr.internal_limits, 1e-12)

        def done(w, status, success, sol, feasible=True):
            warm_data = None
            if sol is not None:
                warm_data = (w, np.asarray(sol["lam_x"]).ravel(),
                             np.asarray(sol["lam_g"]).ravel(), jscale)
            return assemble_result(self, w, pnlp, scs, status=status, success=success,
                                   iterations=iters, elapsed=time.perf_counter() - t0,
                                   warm_data=warm_data, feasible=feasible)

        if success and not np.any(wopt[nd:nd + ns] > tol_s):
            wopt[nd:nd + ns] = 0.0
            return done(wopt, status, True, sol)
        # The penalised solve left a violation (or failed): decide feasibility by
        # minimising the violations alone.  Several starts: coexisting periodic orbits
        # (nonlinear resonance) can trap the violation minimisation at a fold of one branch.
        pf = pnlp.copy()
        pf[0] = 1.0
        fsol = self._solver(False)
        best = None
        for x_start in self._feasibility_starts(scs, initial, wopt if warm else w0):
            solf = fsol(x0=x_start, p=pf, lbx=lbx, ubx=ubx, lbg=tr.lbg, ubg=tr.ubg)
            fst = fsol.stats()
            iters += int(fst["iter_count"])
            wf = np.asarray(solf["x"]).ravel()
            # Only a converged violation minimisation proves (local) infeasibility.
            score = float(np.sum(wf[nd:nd + ns] / np.maximum(tr.internal_limits, 1e-12)))
            if not fst["success"]:
                score += 1e300 if np.isfinite(score) else np.inf
            if best is None or score < best[0]:
                best = (score, wf, bool(fst["success"]), fst["return_status"])
            if fst["success"] and not np.any(wf[nd:nd + ns] > tol_s):
                break
        _, wf, fconv, fstatus = best
        if not fconv:
            return done(wf, f"{status} (no feasible point found; feasibility phase: "
                        f"{fstatus})", False, None, feasible=False)
        if np.any(wf[nd:nd + ns] > tol_s):
            return done(wf, "Infeasible_Constraints", False, None, feasible=False)
        # Feasible: optimise with hard constraints (slacks fixed at 0) from there.
        wf[nd:nd + ns] = 0.0
        ubx_h = ubx.copy()
        ubx_h[nd:nd + ns] = 0.0
        hsol = self._solver(False)
        sol2 = hsol(x0=wf, p=pnlp, lbx=lbx, ubx=ubx_h, lbg=tr.lbg, ubg=tr.ubg)
        st2 = hsol.stats()
        iters += int(st2["iter_count"])
        w2 = np.asarray(sol2["x"]).ravel()
        if st2["success"] and tr.violation(w2, pnlp, lbx, ubx_h) <= 1e-6:
            w2[nd:nd + ns] = 0.0
            return done(w2, st2["return_status"], True, sol2)
        return done(wf, st2["return_status"], False, None)  # best feasible point found

    def _feasibility_starts(self, scs, initial, first):
        """Initial points for the violation minimisation: ``first``, then the initial
        design scaled by 0.1, 0.01 and 10 with their linear-response guesses."""
        yield first
        d0 = self.initial_design(initial)
        lo, hi = self.design_bounds()
        for fac in (0.1, 0.01, 10.0):
            yield self._start(scs, np.clip(d0 * fac, lo, hi))
