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
)
from .eom import EquationsOfMotion
from .forces import (
    PTO,
    CoulombFriction,
    DCGenerator,
    ForceElement,
    InputForce,
    LinearPTO,
    ViscousDamping,
)

__all__ = ["roles_from_forces"]


def _parameter(expr: sp.Expr | None) -> str | None:
    """The parameter name when ``expr`` is one parameter symbol, else ``None``."""
    return expr.name if isinstance(expr, sp.Symbol) else None


def _names(expr: sp.Expr | None) -> tuple[str, ...]:
    if expr is None:
        return ()
    return tuple(sorted(s.name for s in sp.sympify(expr).free_symbols))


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
    friction, input_forces = [], []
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
                                      "generators": None})
            if isinstance(f, LinearPTO):
                d["damping"] = _parameter(f.damping)
            elif isinstance(f, DCGenerator):
                d["load_resistance"] = _parameter(f.load_resistance)
                d["generators"] = _parameter(f.count)
        elif isinstance(f, ViscousDamping):
            friction.append(FrictionElement(name, "viscous", _names(f.coefficient)))
        elif isinstance(f, CoulombFriction):
            friction.append(FrictionElement(name, "coulomb", _names(f.torque)))
        else:
            friction.append(FrictionElement(name, type(f).__name__, ()))
    forced = {r.input for r in input_forces}
    return ModelRoles(
        pto=tuple(PTOJoint(q, **pto[q]) for q in coords if q in pto),
        base=base_chains(eom, exclude=tuple(forced)),
        input_forces=tuple(input_forces),
        friction=tuple(friction),
    )
