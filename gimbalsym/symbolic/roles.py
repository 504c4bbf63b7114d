"""Roles of a model's parts derived from its equations and force elements.

:func:`roles_from_forces` reads what the force elements are - a
:class:`~.forces.LinearPTO` or :class:`~.forces.DCGenerator` is a PTO on its coordinate
with its damping / load-resistance parameter, :class:`~.forces.ViscousDamping` and
:class:`~.forces.CoulombFriction` are friction, :class:`~.forces.InputForce` is an input
force - and which inputs are prescribed motions (``w, w_dot, w_ddot`` from a function
of time ``w(t)``), into a :class:`~gimbalsym.roles.ModelRoles`.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from ..roles import (
    DERIVATIVES,
    BaseInput,
    FrictionElement,
    InputForceRole,
    ModelRoles,
    PTOJoint,
    SpringElement,
)
from .eom import EquationsOfMotion
from .forces import (
    PTO,
    CoulombFriction,
    DCGenerator,
    ForceElement,
    InputForce,
    LinearPTO,
    LinearSpring,
    ViscousDamping,
)

__all__ = ["roles_from_forces"]


def _parameter(expr: sp.Expr | None) -> str | None:
    """The parameter name when ``expr`` is one parameter symbol, else ``None``."""
    return expr.name if isinstance(expr, sp.Symbol) else None


def _names(expr: sp.Expr | None) -> tuple[str, ...]:
    """``(name,)`` when ``expr`` is one parameter (the element's own coefficient), else
    ``()`` (an expression of parameters that also mean other things, e.g. ``mu m g``)."""
    name = _parameter(expr)
    return () if name is None else (name,)


def base_chains(eom: EquationsOfMotion, exclude: Sequence[str] = ()) -> tuple[BaseInput, ...]:
    """Prescribed motions among the inputs: consecutive ``w, w_dot, w_ddot`` triples."""
    names = [u.name for u in eom.inputs]
    out = []
    i = 0
    while i + 2 < len(names):
        w = names[i]
        if w not in exclude and names[i:i + 3] == [w + s for s in DERIVATIVES]:
            out.append(BaseInput(w))
            i += 3
        else:
            i += 1
    return tuple(out)


def roles_from_forces(eom: EquationsOfMotion, forces: Sequence[ForceElement]) -> ModelRoles:
    """The roles of a model with equations ``eom`` built with force elements ``forces``.

    Raises
    ------
    ValueError
        An element acts on a coordinate the equations do not have, or an
        :class:`~.forces.InputForce` is not one of the equations' inputs.
    """
    coords = [q.name for q in eom.coordinates]
    inputs = {u.name for u in eom.inputs}
    pto: dict[str, dict[str, str | None]] = {}
    friction, input_forces, springs = [], [], []
    for f in forces:
        q = eom.plain(f.coordinate)
        name = getattr(q, "name", None)
        if name not in coords and q in dict(eom.plain_map).values():
            continue  # a locked joint's element: the joint is rigid, its element idle
        if name not in coords:
            raise ValueError(f"force element {type(f).__name__} acts on {q}, which is not a "
                             f"coordinate of the equations {tuple(coords)}")
        if isinstance(f, InputForce):
            u = _parameter(eom.plain(f.force))
            if u not in inputs:
                raise ValueError(f"InputForce on {name!r}: force {f.force} is not one input "
                                 f"symbol of the equations {tuple(sorted(inputs))}")
            input_forces.append(InputForceRole(u, name))
        elif f.category == PTO:
            d = pto.setdefault(name, {"damping": None, "load_resistance": None,
                                      "generators": None, "gear_ratio": None})
            if isinstance(f, LinearPTO):
                d["damping"] = _parameter(f.damping)
            elif isinstance(f, DCGenerator):
                d["load_resistance"] = _parameter(f.load_resistance)
                d["generators"] = _parameter(f.count)
                d["gear_ratio"] = _parameter(f.gear_ratio)
        elif isinstance(f, LinearSpring):
            springs.append(SpringElement(name, _names(f.stiffness)))
        elif isinstance(f, ViscousDamping):
            friction.append(FrictionElement(name, "viscous", _names(f.coefficient)))
        elif isinstance(f, CoulombFriction):
            friction.append(FrictionElement(name, "coulomb", _names(f.torque),
                                            _parameter(f.width)))
        else:
            friction.append(FrictionElement(name, type(f).__name__, ()))
    forced = {r.input for r in input_forces}
    return ModelRoles(
        pto=tuple(PTOJoint(q, **pto[q]) for q in coords if q in pto),
        base=base_chains(eom, exclude=tuple(forced)),
        input_forces=tuple(input_forces),
        friction=tuple(friction),
        springs=tuple(springs),
    )


def _function_of_time(eom: EquationsOfMotion, coordinate: str) -> sp.Expr:
    """The coordinate ``q(t)`` whose plain symbol is ``coordinate``."""
    for k, v in eom.plain_map:
        if v.name == coordinate and isinstance(k, sp.core.function.AppliedUndef):
            return k
    raise ValueError(f"coordinate {coordinate!r} is not a coordinate of the equations")


def elements_for_roles(eom: EquationsOfMotion, roles: ModelRoles,
                       forces: Sequence[ForceElement]) -> tuple[ForceElement, ...]:
    """Force elements standing for declared roles that no element in ``forces`` covers
    (a PTO damping or an input force written as a raw generalised force), so the model
    gets their power outputs; each is checked against the equations' generalised force.

    Raises
    ------
    ValueError
        A declared PTO damping ``b`` on ``q`` is not a term ``-b q_dot`` of ``Q_q``, or a
        declared input force ``u`` on ``q`` is not a term ``+u`` of ``Q_q`` (one line).
    """
    have = roles_from_forces(eom, forces)
    coords = [q.name for q in eom.coordinates]
    syms = {s.name: s for s in (*eom.parameters, *eom.inputs)}
    out: list[ForceElement] = []
    for j in roles.pto:
        if j.damping is None or have.parameter("damping", j.coordinate) is not None \
                or j.coordinate not in coords or j.damping not in syms:
            continue
        i = coords.index(j.coordinate)
        slope = sp.simplify(sp.diff(eom.generalised_forces[i], syms[j.damping])
                            + eom.speeds[i])
        if slope != 0:
            raise ValueError(f"roles: PTO damping {j.damping!r} on {j.coordinate!r} is not a "
                             f"linear damping -{j.damping}*{eom.speeds[i]} in the generalised "
                             f"force Q_{j.coordinate} = {eom.generalised_forces[i]}")
        out.append(LinearPTO(_function_of_time(eom, j.coordinate), syms[j.damping]))
    for f in roles.input_forces:
        if f in have.input_forces or f.coordinate not in coords or f.input not in syms:
            continue
        i = coords.index(f.coordinate)
        if sp.simplify(sp.diff(eom.generalised_forces[i], syms[f.input]) - 1) != 0:
            raise ValueError(f"roles: input force {f.input!r} on {f.coordinate!r} is not a "
                             f"term +{f.input} of the generalised force Q_{f.coordinate} = "
                             f"{eom.generalised_forces[i]}")
        out.append(InputForce(_function_of_time(eom, f.coordinate), syms[f.input]))
    return tuple(out)


def unassigned_forces(eom: EquationsOfMotion, forces: Sequence[ForceElement]
                      ) -> tuple[str, ...]:
    """Coordinates whose generalised force is not (all) from ``forces``: their power is
    in no output, so an energy audit cannot close."""
    coords = [q.name for q in eom.coordinates]
    covered = dict.fromkeys(coords, sp.S.Zero)
    for f in forces:
        q = eom.plain(f.coordinate)
        if getattr(q, "name", None) in covered:
            covered[q.name] += eom.plain(f.generalised_force(eom.time))
    return tuple(c for i, c in enumerate(coords)
                 if sp.simplify(eom.generalised_forces[i] - covered[c]) != 0)
