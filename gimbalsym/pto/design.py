"""PTO design variables: what the NLP chooses, built once from the model's parameter specs.

A :class:`DesignVariable` carries a model parameter's name, the joint it acts on (if
any), its SI unit (from the model's :class:`~gimbalsym.specs.ParameterSpec`), its
search bounds and its initial value.  :func:`design_variables` builds them for a PTO
kind, so nothing downstream parses parameter names.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

from ..errors import InputError
from ..validation import check_number
from .limits import Limits, damping_bounds

__all__ = ["OBJECTIVES", "PTO_KINDS", "DesignVariable", "default_axes", "design_variables",
           "pto_parameter"]

PTO_KINDS = ("linear", "generator", "reactive")
OBJECTIVES = ("mechanical", "electrical")

#: Design-variable role -> (parameter prefix, default initial value in SI units).
_ROLES = {"damping": ("c_pto_", 0.1), "load_resistance": ("R_load_", 5.0)}


def pto_parameter(role: str, axis: str) -> str:
    """Model parameter of a PTO role on a joint (``"damping"``, ``"theta_p"`` ->
    ``"c_pto_theta_p"``); the one place the catalogue's naming is spelt out."""
    return _ROLES[role][0] + axis


def default_axes(model: Any) -> tuple[str, ...]:
    """Every joint of ``model`` with a linear PTO damping parameter."""
    return tuple(c for c in model.coordinates if pto_parameter("damping", c) in model.parameters)


@dataclass(frozen=True, kw_only=True)
class DesignVariable:
    """One decision variable of the PTO NLP.

    Attributes
    ----------
    name
        Model parameter name (e.g. ``c_pto_theta_p``).
    role
        ``"damping"``, ``"load_resistance"`` or ``"extra"`` (co-design parameter).
    axis
        Joint the variable acts on, ``None`` for an extra parameter.
    unit
        SI unit of the parameter (from its spec, e.g. ``N*m*s/rad``, ``ohm``).
    lower, upper
        Search bounds in ``unit``.
    initial
        Initial value in ``unit`` (clipped into the bounds).
    """

    name: str
    role: str
    axis: str | None
    unit: str
    lower: float
    upper: float
    initial: float

    def __post_init__(self) -> None:
        lo = check_number(f"{self.name} lower bound", self.lower, self.unit)
        hi = check_number(f"{self.name} upper bound", self.upper, self.unit, lower=lo)
        init = check_number(f"{self.name} initial value", self.initial, self.unit)
        object.__setattr__(self, "lower", lo)
        object.__setattr__(self, "upper", hi)
        object.__setattr__(self, "initial", min(max(init, lo), hi))

    def with_initial(self, value: float) -> DesignVariable:
        """A copy starting from ``value`` (clipped into the bounds)."""
        return replace(self, initial=value)

    def at_bound(self, value: float) -> str | None:
        """``"lower"``/``"upper"`` if ``value`` sits on that bound (1e-7 relative), else None."""
        if value <= self.lower + 1e-7 * max(1.0, abs(self.lower)):
            return "lower"
        if value >= self.upper - 1e-7 * max(1.0, abs(self.upper)):
            return "upper"
        return None

    @property
    def label(self) -> str:
        """Axis label ``name [unit]``."""
        return f"{self.name} [{self.unit.replace('*', ' ')}]"


def design_variables(model: Any, *, pto: str, axes: tuple[str, ...], limits: Limits,
                     extra: Mapping[str, tuple[float, float]] | None,
                     defaults: Mapping[str, float]) -> tuple[DesignVariable, ...]:
    """The decision variables of a PTO problem.

    Parameters
    ----------
    model
        The numeric model (its parameter specs give the units).
    pto
        ``"linear"`` (one damping per axis), ``"generator"`` (one load resistance per
        axis) or ``"reactive"`` (no parameter: the torque history is free).
    axes
        PTO joints.
    limits
        Gives the damping (:func:`~.limits.damping_bounds`) / load-resistance search
        bounds.
    extra
        Co-design parameters: name -> (lower, upper) bounds.
    defaults
        Parameter values (name -> SI) giving the initial value of extra parameters.
    """
    specs = model.parameter_specs
    out: list[DesignVariable] = []
    role = {"linear": "damping", "generator": "load_resistance"}.get(pto)
    if role is not None:
        upper = (damping_bounds(limits, model, axes, defaults) if role == "damping"
                 else dict.fromkeys(axes, limits.max_load_resistance))
        for a in axes:
            name = pto_parameter(role, a)
            if name not in specs:
                raise InputError(f"model {model.name!r} has no PTO parameter {name!r} "
                                 f"(axes with one: {default_axes(model)})")
            out.append(DesignVariable(name=name, role=role, axis=a, unit=specs[name].unit,
                                      lower=0.0, upper=upper[a], initial=_ROLES[role][1]))
    taken = {v.name for v in out}
    for name, bounds in (extra or {}).items():
        if name not in specs:
            raise InputError(f"extra_design: model {model.name!r} has no parameter {name!r}")
        lo, hi = (float(b) for b in bounds)
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise InputError(f"extra_design[{name!r}] = ({lo:g}, {hi:g}) {specs[name].unit}: "
                             "need finite lower <= upper")
        if name in taken:  # new bounds for a PTO variable
            out = [replace(v, lower=lo, upper=hi) if v.name == name else v for v in out]
            continue
        out.append(DesignVariable(name=name, role="extra", axis=None, unit=specs[name].unit,
                                  lower=lo, upper=hi, initial=float(defaults[name])))
    return tuple(out)
