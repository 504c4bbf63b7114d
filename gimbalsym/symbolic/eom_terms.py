"""Small pieces of :func:`~.eom.derive`: the force-element protocol, coordinate names,
substitution into force elements and the split of a Lagrangian into energies."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import replace
from typing import Any, Protocol

import sympy as sp


class GeneralisedForce(Protocol):
    """What :func:`derive` needs from a force element (see :mod:`.forces`); an element
    may also store potential energy (``potential_energy(time)``, a spring)."""

    coordinate: sp.Expr

    def generalised_force(self, time: sp.Symbol) -> sp.Expr: ...

    def kinetic_energy(self, time: sp.Symbol) -> sp.Expr: ...


def _name(f: sp.Expr) -> str:
    if isinstance(f, sp.Symbol):
        return f.name
    if isinstance(f, sp.core.function.AppliedUndef):
        return type(f).__name__
    raise TypeError(f"expected a function of time such as theta(t), got {f!r}")


def _substituted(element: Any, mapping: Mapping[Any, Any]) -> Any:
    """A force element with ``mapping`` substituted in its expressions (not its coordinate)."""
    changes = {k: sp.sympify(v).subs(mapping) for k, v in vars(element).items()
               if k != "coordinate" and isinstance(v, sp.Basic)}
    return replace(element, **changes)


def _split_energy(lagrangian: sp.Expr, velocities: Iterable[sp.Expr]) -> tuple[sp.Expr, sp.Expr]:
    """Split ``L = T - V``: terms with a velocity are kinetic, the rest is ``-V``."""
    vel = set(velocities)
    T, V = sp.S.Zero, sp.S.Zero
    for term in sp.Add.make_args(sp.expand(lagrangian)):
        if term.atoms(sp.Derivative) & vel:
            T += term
        else:
            V -= term
    return T, V
