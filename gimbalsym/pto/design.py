"""PTO design variables: what the NLP chooses, built once from the model's parameter specs.

A :class:`DesignVariable` carries a model parameter's name, the joint it acts on (if
any), its SI unit (from the model's :class:`~gimbalsym.specs.ParameterSpec`), its
search bounds and its initial value.  :func:`design_variables` builds them for a PTO
kind from the model's roles (:mod:`gimbalsym.roles`), so nothing parses parameter names:
a PTO damping called ``b_gen`` on a coordinate ``q1`` is found by what it is.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

from ..errors import InputError
from ..roles import model_roles
from ..validation import check_number
from .limits import Limits, damping_bounds

__all__ = ["OBJECTIVES", "PTO_KINDS", "DesignVariable", "default_axes", "design_variables",
           "pto_parameter"]

PTO_KINDS = ("linear", "generator", "reactive")
OBJECTIVES = ("mechanical", "electrical")

#: Design-variable role -> default initial value in SI units.
_INITIAL = {"damping": 0.1, "load_resistance": 5.0}


def pto_parameter(model: Any, role: str, axis: str) -> str:
    """Model parameter of PTO ``role`` (``"damping"``, ``"load_resistance"``) on joint
    ``axis``, read from the model's roles (:attr:`NumericModel.roles`).

    Raises
    ------
    InputError
        The joint has no PTO with that role (one line naming the joints that have one).
    """
    roles = model_roles(model)
    name = roles.parameter(role, axis)
    if name is None:
        what = {"damping": "linear PTO damping", "load_resistance": "generator load "
                "resistance"}[role]
        raise InputError(f"model {model.name!r} has no {what} parameter on joint {axis!r} "
                         f"(joints with one: {roles.axes_with(role)}); declare the PTO with "
                         f"a LinearPTO/DCGenerator element or roles=")
    return name


def default_axes(model: Any, role: str = "damping") -> tuple[str, ...]:
    """Every joint of ``model`` whose PTO has a ``role`` parameter (a linear damping by
    default), from its roles."""
    return model_roles(model).axes_with(role)


@dataclass(frozen=True, kw_only=True)
class DesignVariable:
    """One decision variable of the PTO NLP.

    Attributes
    ----------
    name
        Model parameter name (e.g. ``c_pto_theta_p``, or a user model's ``b_gen``).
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
            name = pto_parameter(model, role, a)
            out.append(DesignVariable(name=name, role=role, axis=a, unit=specs[name].unit,
                                      lower=0.0, upper=upper[a], initial=_INITIAL[role]))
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
