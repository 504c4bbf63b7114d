"""Equations of motion from Lagrangians: :func:`derive` and :class:`EquationsOfMotion`.

Coordinates and prescribed inputs are sympy functions of time (for instance
``sympy.physics.mechanics.dynamicsymbols``).  After differentiation every
time-dependent quantity is replaced by a plain symbol, so the result

.. math:: M(q, u, p)\\,\\ddot q = f(q, \\dot q, u, p)

is an ordinary algebraic object that code generation can print.  Naming: a
coordinate ``theta_p(t)`` becomes ``theta_p``, ``theta_p_dot`` and ``theta_p_ddot``;
a prescribed input ``X_p(t)`` becomes ``X_p``, ``X_p_dot``, ``X_p_ddot`` (its position,
velocity and acceleration are all inputs, so a moving base is fully described).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import sympy as sp

from .checks import check_mass_matrix, check_time
from .constraints import HolonomicConstraints, as_constraints, eliminate, reduce_constraints
from .eom_terms import GeneralisedForce, _name, _split_energy, _substituted  # noqa: F401
from .loads import load_forces
from .simplify import simplify_expression, simplify_matrix
from .tmt import RigidBodyLagrangian, body_terms

DOT = "_dot"
DDOT = "_ddot"


@dataclass(frozen=True)
class EquationsOfMotion:
    """Equations of motion ``M(q, u, p) qdd = f(q, qd, u, p)`` (immutable).

    Attributes
    ----------
    coordinates, speeds, accelerations
        Plain symbols ``q``, ``qd``, ``qdd`` (one per generalised coordinate).
    inputs
        Plain input symbols ``u`` (prescribed motions with their derivatives, and
        any other time-varying inputs such as external torques).
    parameters
        Parameter symbols ``p`` in a fixed order.
    mass_matrix, forcing
        ``M`` (n x n) and ``f`` (n x 1); ``f`` includes the generalised forces.
    generalised_forces
        The non-conservative generalised forces ``Q`` (n x 1) contained in ``f``
        (force elements and loads; with constraints, in the unreduced ``f``).
    kinetic_energy, potential_energy
        Energies [J] in terms of ``q``, ``qd``, ``u``, ``p``.
    input_power
        Power [W] delivered to the system by the prescribed motions (the work rate
        of the base), an expression that may contain ``qdd``.  ``d(T+V)/dt =
        input_power + Q . qd`` holds along solutions when the equations come from a
        single Lagrangian; with loads, ``input_power + P_loads + Q_e . qd`` (``Q_e``
        the force elements' share; a load pushing along a prescribed motion takes over
        that share of the base's force, so ``input_power`` excludes it).
    single_lagrangian
        ``False`` when each equation came from its own Lagrangian (the thesis's
        2-DOF gimbal); such a system has no energy theorem.
    time
        The time symbol.
    constraints
        Holonomic constraints ``g(q, p)`` (zero along solutions) the equations were
        reduced with (:mod:`.constraints`); ``M qdd = f`` is then the reduced system.
    extra_outputs
        Outputs that come with the derivation as ``(name, unit, description, expression)``:
        ``P_loads`` (power of the applied loads) and, with constraints, the residuals
        ``g_<k>``, their rates ``g_<k>_dot`` and the multipliers ``lambda_<k>``.
    force_elements
        The force elements (:mod:`.forces`) the equations were derived with, so
        :func:`gimbalsym.generate` gives their power outputs and roles by default
        (empty when raw generalised forces were given).
    """

    coordinates: tuple[sp.Symbol, ...]
    speeds: tuple[sp.Symbol, ...]
    accelerations: tuple[sp.Symbol, ...]
    inputs: tuple[sp.Symbol, ...]
    parameters: tuple[sp.Symbol, ...]
    mass_matrix: sp.ImmutableMatrix
    forcing: sp.ImmutableMatrix
    generalised_forces: sp.ImmutableMatrix
    kinetic_energy: sp.Expr
    potential_energy: sp.Expr
    input_power: sp.Expr
    single_lagrangian: bool
    time: sp.Symbol
    plain_map: tuple[tuple[sp.Expr, sp.Symbol], ...] = ()
    constraints: tuple[sp.Expr, ...] = ()
    extra_outputs: tuple[tuple[str, str, str, sp.Expr], ...] = ()
    force_elements: tuple[Any, ...] = ()

    def __post_init__(self) -> None:
        n = len(self.coordinates)
        if self.mass_matrix.shape != (n, n) or self.forcing.shape != (n, 1):
            raise ValueError("mass matrix / forcing shapes do not match the coordinates")

    @property
    def n(self) -> int:
        return len(self.coordinates)

    @property
    def state(self) -> tuple[sp.Symbol, ...]:
        """State vector ``x = [q, qd]``."""
        return self.coordinates + self.speeds

    def residual(self) -> sp.ImmutableMatrix:
        """``M qdd - f`` (zero along solutions)."""
        qdd = sp.Matrix(self.accelerations)
        return sp.ImmutableMatrix(self.mass_matrix * qdd - self.forcing)

    def plain(self, expr: sp.Expr) -> sp.Expr:
        """Replace time functions and their derivatives by this object's plain symbols."""
        return sp.sympify(expr).xreplace(dict(self.plain_map))

    def subs(self, mapping: Mapping[Any, Any]) -> EquationsOfMotion:
        """A new object with ``mapping`` substituted (e.g. parameter values)."""
        mapping = dict(mapping)

        def s(e):
            return e.subs(mapping)

        params = tuple(
            p for p in self.parameters if p not in mapping or isinstance(mapping[p], sp.Symbol)
        )
        params = tuple(mapping.get(p, p) for p in params)
        return EquationsOfMotion(
            coordinates=self.coordinates,
            speeds=self.speeds,
            accelerations=self.accelerations,
            inputs=self.inputs,
            parameters=params,
            mass_matrix=sp.ImmutableMatrix(s(self.mass_matrix)),
            forcing=sp.ImmutableMatrix(s(self.forcing)),
            generalised_forces=sp.ImmutableMatrix(s(self.generalised_forces)),
            kinetic_energy=s(self.kinetic_energy),
            potential_energy=s(self.potential_energy),
            input_power=s(self.input_power),
            single_lagrangian=self.single_lagrangian,
            time=self.time,
            plain_map=self.plain_map,
            constraints=tuple(s(g) for g in self.constraints),
            extra_outputs=tuple((*o[:3], s(o[3])) for o in self.extra_outputs),
            force_elements=tuple(_substituted(f, mapping) for f in self.force_elements),
        )

    def locked(self, coordinate: sp.Symbol | str, value: float | sp.Expr = 0) -> EquationsOfMotion:
        """Lock one coordinate at ``value`` (its joint becomes rigid).

        The remaining equations are the rows of the other coordinates with the
        locked coordinate, its speed and its acceleration set to ``value``, 0, 0.
        """
        names = [c.name for c in self.coordinates]
        key = coordinate if isinstance(coordinate, str) else coordinate.name
        if key not in names:
            raise ValueError(f"unknown coordinate {key!r}; coordinates are {names}")
        if self.constraints:
            raise ValueError("cannot lock a coordinate of constrained equations; add the "
                             "lock as a constraint (or lock it before deriving)")
        i = names.index(key)
        rep = {
            self.coordinates[i]: sp.sympify(value),
            self.speeds[i]: 0,
            self.accelerations[i]: 0,
        }
        keep = [k for k in range(self.n) if k != i]

        def s(e):
            return simplify_expression(sp.sympify(e).xreplace(rep))

        M = sp.ImmutableMatrix(len(keep), len(keep), [
            s(self.mass_matrix[a, b]) for a in keep for b in keep
        ])
        f = sp.ImmutableMatrix([s(self.forcing[a]) for a in keep])
        Q = sp.ImmutableMatrix([s(self.generalised_forces[a]) for a in keep])
        pick = lambda seq: tuple(seq[k] for k in keep)  # noqa: E731
        T, V, P = (s(e) for e in (self.kinetic_energy, self.potential_energy, self.input_power))
        used = set().union(*(sp.sympify(e).free_symbols for e in (M, f, Q, T, V, P)))
        return EquationsOfMotion(
            coordinates=pick(self.coordinates),
            speeds=pick(self.speeds),
            accelerations=pick(self.accelerations),
            inputs=self.inputs,
            parameters=tuple(p for p in self.parameters if p in used),
            mass_matrix=M,
            forcing=f,
            generalised_forces=Q,
            kinetic_energy=T,
            potential_energy=V,
            input_power=P,
            single_lagrangian=self.single_lagrangian,
            time=self.time,
            plain_map=self.plain_map,
            extra_outputs=tuple((*o[:3], s(o[3])) for o in self.extra_outputs),
            force_elements=tuple(f for f in self.force_elements
                                 if self.plain(f.coordinate) != self.coordinates[i]),
        )


def derive(
    lagrangian: sp.Expr | Mapping[sp.Expr, sp.Expr] | RigidBodyLagrangian,
    coordinates: Sequence[sp.Expr],
    *,
    forces: Sequence[GeneralisedForce] | Mapping[sp.Expr, sp.Expr] = (),
    loads: Sequence[Any] = (),
    constraints: HolonomicConstraints | Sequence[sp.Expr] | Mapping[sp.Expr, sp.Expr] = (),
    inputs: Sequence[sp.Expr] = (),
    parameters: Sequence[sp.Symbol] | None = None,
    kinetic_energy: sp.Expr | None = None,
    potential_energy: sp.Expr | None = None,
    time: sp.Symbol | None = None,
    simplify: bool = True,
) -> EquationsOfMotion:
    r"""Derive Euler-Lagrange equations of motion.

    .. math:: \frac{d}{dt}\frac{\partial L_i}{\partial \dot q_i}
              - \frac{\partial L_i}{\partial q_i} = Q_i

    Parameters
    ----------
    lagrangian
        One Lagrangian ``L(q, qd, t)`` [J], or a mapping ``{q_i: L_i}`` giving each
        coordinate's equation its own Lagrangian (the thesis's per-plane gimbal,
        eqs 5.13-5.14), or a :class:`~.tmt.RigidBodyLagrangian` ``sum_b T_b + rest``
        whose rigid bodies' share of the equations comes from their body-axes
        kinematics (the TMT identity; same equations, far cheaper for general bodies on
        a rotating base).
    coordinates
        Generalised coordinates as functions of time, e.g. ``dynamicsymbols('theta')``.
    forces
        Generalised-force elements (:mod:`gimbalsym.symbolic.forces`) or a mapping
        ``{q_i: Q_i}`` of raw generalised forces [N or N*m].
    loads
        Applied loads (:class:`~.loads.PointLoad`, :class:`~.loads.FrameTorque`): their
        generalised forces join ``Q``; their power is the ``P_loads`` extra output.
    constraints
        Holonomic constraints ``g(q, p) = 0`` (expressions or ``sympy.Eq``), or a
        :class:`~.constraints.HolonomicConstraints` with its Baumgarte gains; the
        equations are reduced by Lagrange multipliers (:mod:`.constraints`).  A mapping
        ``{q_dep: h(q_ind)}`` of solved constraints eliminates ``q_dep`` instead.
    inputs
        Prescribed functions of time (e.g. pivot displacements ``X_p(t)`` [m]) and
        plain input symbols (e.g. an external torque [N*m]).
    parameters
        Parameter symbols in the order wanted; by default every remaining free
        symbol, sorted by name.
    kinetic_energy, potential_energy
        Energies [J] to report; by default ``L`` (or the sum of the ``L_i``) is split
        into velocity-dependent terms (kinetic) and the rest (potential).
    time
        The time symbol; by default taken from the coordinates.
    simplify
        Apply the deterministic simplification of :mod:`.simplify`.

    Returns
    -------
    EquationsOfMotion
    """
    coordinates = tuple(coordinates)
    if not coordinates:
        raise ValueError("at least one generalised coordinate is required")
    for q in coordinates:
        if not isinstance(q, sp.core.function.AppliedUndef) or len(q.args) != 1:
            raise TypeError(f"coordinate {q!r} must be a function of time, e.g. theta(t)")
    if time is None:
        time = coordinates[0].args[0]
    t = time
    check_time(lagrangian, coordinates, t, forces=forces, inputs=inputs)
    if isinstance(constraints, Mapping):  # solved for dependent coordinates: substitute
        lagrangian, coordinates, loads = eliminate(constraints, lagrangian, coordinates,
                                                   tuple(loads), t)
        constraints = ()
    if len({_name(q) for q in coordinates}) != len(coordinates):
        raise ValueError("coordinate names must be unique")

    bodies: tuple = ()
    if isinstance(lagrangian, RigidBodyLagrangian):
        bodies, lagrangian = lagrangian.bodies, lagrangian.rest
    per_coordinate = isinstance(lagrangian, Mapping)
    if per_coordinate:
        missing = [q for q in coordinates if q not in lagrangian]
        extra = [q for q in lagrangian if q not in coordinates]
        if missing or extra:
            raise ValueError(
                f"per-coordinate Lagrangians must be given for exactly the coordinates; "
                f"missing {missing}, unexpected {extra}"
            )
        lagr = {q: sp.sympify(lagrangian[q]) for q in coordinates}
    else:
        L = sp.sympify(lagrangian)
        lagr = {q: L for q in coordinates}

    # Generalised forces (and any kinetic energy they carry, e.g. generator rotors).
    Q = {q: sp.S.Zero for q in coordinates}
    extra_T = {q: sp.S.Zero for q in coordinates}
    extra_V = {q: sp.S.Zero for q in coordinates}  # springs' potential energy
    if isinstance(forces, Mapping):
        for q, expr in forces.items():
            if q not in Q:
                raise ValueError(f"force given for unknown coordinate {q!r}")
            Q[q] += sp.sympify(expr)
    else:
        for force in forces:
            q = getattr(force, "coordinate", None)
            if q is None:
                raise TypeError(f"forces: a {type(force).__name__} acts on no single "
                                f"coordinate; pass point loads and frame torques as loads=")
            if q not in Q:
                raise ValueError(f"force {force!r} acts on unknown coordinate {q!r}")
            Q[q] += force.generalised_force(t)
            extra_T[q] += force.kinetic_energy(t)
            extra_V[q] += getattr(force, "potential_energy", lambda _t: 0)(t)
    if per_coordinate:
        lagr = {q: lagr[q] + extra_T[q] - extra_V[q] for q in coordinates}
    else:
        L = L + sum(extra_T.values()) - sum(extra_V.values())
        lagr = {q: L for q in coordinates}

    # Plain symbols for coordinates, inputs and their derivatives.
    plain: dict[sp.Expr, sp.Symbol] = {}
    qs, qds, qdds = [], [], []
    for q in coordinates:
        nm = _name(q)
        s0, s1, s2 = sp.Symbol(nm, real=True), sp.Symbol(nm + DOT, real=True), sp.Symbol(
            nm + DDOT, real=True
        )
        plain[q.diff(t, 2)], plain[q.diff(t)], plain[q] = s2, s1, s0
        qs.append(s0)
        qds.append(s1)
        qdds.append(s2)
    us: list[sp.Symbol] = []
    prescribed: list[sp.Expr] = []
    for w in inputs:
        if isinstance(w, sp.Symbol):
            us.append(w)
            continue
        nm = _name(w)
        s0, s1, s2 = (sp.Symbol(nm + suf, real=True) for suf in ("", DOT, DDOT))
        plain[w.diff(t, 2)], plain[w.diff(t)], plain[w] = s2, s1, s0
        us += [s0, s1, s2]
        prescribed.append(w)
    loads = tuple(loads)
    Q_in, P_loads = [], sp.S.Zero
    if loads:  # Q_i = F . dv/dqd_i (resp. T . dw/dqd_i), :mod:`.loads`
        Q_loads, Q_in, P_loads = load_forces(loads, coordinates, t, inputs=prescribed)
        for q, e in zip(coordinates, Q_loads):
            Q[q] += e
    constraints = as_constraints(constraints)
    if per_coordinate and constraints is not None:
        raise ValueError("constraints need one Lagrangian, not one per coordinate")

    def to_plain(e: sp.Expr) -> sp.Expr:
        out = sp.sympify(e).xreplace(plain)
        leftover = out.atoms(sp.Derivative) | {
            a for a in out.atoms(sp.core.function.AppliedUndef) if a.has(t)
        }
        if leftover:
            raise ValueError(
                f"time-dependent terms {sorted(map(str, leftover))} are neither coordinates "
                f"nor declared inputs (or an input is differentiated more than twice)"
            )
        return out

    # Euler-Lagrange residuals E_i = d/dt dL_i/dqd_i - dL_i/dq_i - Q_i.
    residuals = []
    for q in coordinates:
        Li = lagr[q]
        dL_dqd = sp.diff(Li, q.diff(t))
        E = sp.diff(dL_dqd, t) - sp.diff(Li, q) - Q[q]
        residuals.append(sp.expand(to_plain(E)))

    n = len(coordinates)
    M = sp.zeros(n, n)
    f = sp.zeros(n, 1)
    zero_acc = dict.fromkeys(qdds, 0)
    for i, E in enumerate(residuals):
        for j, a in enumerate(qdds):
            M[i, j] = sp.diff(E, a)
            if M[i, j].has(*qdds):
                raise ValueError("the equations are not linear in the accelerations")
        f[i] = -E.xreplace(zero_acc)
    Qm = sp.Matrix([to_plain(Q[q]) for q in coordinates])

    # Energies and the power of the prescribed motions.
    velocities = [q.diff(t) for q in coordinates] + [w.diff(t) for w in prescribed]
    if per_coordinate:
        L_total = sum(lagr.values())
    else:
        L_total = L
    if kinetic_energy is None or potential_energy is None:
        T_split, V_split = _split_energy(L_total, velocities)
    # Kinetic energy carried by force elements (generator rotors) belongs to T either way.
    T = T_split if kinetic_energy is None else sp.sympify(kinetic_energy) + sum(extra_T.values())
    V = V_split if potential_energy is None else sp.sympify(potential_energy) + sum(
        extra_V.values())
    # The force a prescribed motion w(t) must exert is its own Euler-Lagrange residual.
    P_in = sp.S.Zero
    for w in prescribed:
        lam = sp.diff(sp.diff(L_total, w.diff(t)), t) - sp.diff(L_total, w)
        P_in += lam * w.diff(t)
    # Loads pushing along a prescribed motion take over that share of the base's force.
    P_in -= sp.Add(*(Qw * w.diff(t) for Qw, w in zip(Q_in, prescribed)))
    T, V, P_in = to_plain(T), to_plain(V), to_plain(P_in)

    if simplify:
        M, f, Qm = simplify_matrix(M), simplify_matrix(f), simplify_matrix(Qm)
        T, V, P_in = (simplify_expression(e) for e in (T, V, P_in))
    if bodies:  # assembled unexpanded: expanding the sums is what made L expensive
        terms = body_terms(bodies, speeds=qds, accelerations=qdds,
                           input_speeds=[plain[w.diff(t)] for w in prescribed],
                           to_plain=to_plain, simplify=simplify)
        M, f = M + terms.mass_matrix, f + terms.forcing
        if kinetic_energy is None:
            T = terms.kinetic_energy + T
        P_in += sp.Add(*(lam * plain[w.diff(t)] for lam, w in zip(terms.reactions, prescribed)))

    extra: list[tuple[str, str, str, sp.Expr]] = []
    if loads:
        P_loads = to_plain(P_loads)
        extra.append(("P_loads", "W", "power delivered by the applied loads",
                      simplify_expression(P_loads) if simplify else P_loads))
    g_plain: tuple[sp.Expr, ...] = ()
    if constraints is not None:
        red = reduce_constraints(constraints, M, f, coordinates=qs, speeds=qds,
                                 accelerations=qdds, to_plain=to_plain,
                                 forbidden={*qds, *qdds, *us, t}, simplify=simplify)
        M, f, g_plain = red.mass_matrix, red.forcing, red.residuals
        for k, (g, gd, lam) in enumerate(zip(red.residuals, red.rates, red.multipliers), 1):
            extra += [(f"g_{k}", "", f"residual of constraint {k} (zero along solutions)", g),
                      (f"g_{k}_dot", "", f"rate of constraint residual {k} (per s)", gd),
                      (f"lambda_{k}", "", f"Lagrange multiplier of constraint {k}", lam)]
    check_mass_matrix(M, qs)
    known = set(qs) | set(qds) | set(qdds) | set(us) | {t}
    free = set().union(*(sp.sympify(e).free_symbols
                         for e in (M, f, T, V, P_in, *(o[3] for o in extra)))) - known
    if parameters is None:
        params = tuple(sorted(free, key=lambda s: s.name))
    else:
        params = tuple(parameters)
        unknown = free - set(params)
        if unknown:
            raise ValueError(
                f"symbols {sorted(s.name for s in unknown)} appear in the equations but are "
                f"neither parameters nor inputs"
            )
    names = [s.name for s in (*qs, *qds, *qdds, *us, *params)]
    dup = sorted({x for x in names if names.count(x) > 1})
    if dup:
        raise ValueError(f"symbol names must be unique across coordinates/inputs/parameters: {dup}")

    return EquationsOfMotion(
        coordinates=tuple(qs),
        speeds=tuple(qds),
        accelerations=tuple(qdds),
        inputs=tuple(us),
        parameters=params,
        mass_matrix=sp.ImmutableMatrix(M),
        forcing=sp.ImmutableMatrix(f),
        generalised_forces=sp.ImmutableMatrix(Qm),
        kinetic_energy=T,
        potential_energy=V,
        input_power=P_in,
        single_lagrangian=not per_coordinate,
        time=t,
        plain_map=tuple(plain.items()),
        constraints=g_plain,
        extra_outputs=tuple(extra),
        force_elements=() if isinstance(forces, Mapping) else tuple(forces),
    )
