"""Plain-data descriptions of a model's parameters, inputs and outputs.

These value objects are shared by the symbolic side (which writes them into the
generated artefact) and the numeric side (which validates user values against
them); they import neither sympy nor casadi.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .validation import check_number, format_range


@dataclass(frozen=True)
class ParameterSpec:
    """A physical parameter with SI unit, description, default and valid range.

    Parameters
    ----------
    name
        Identifier used in parameter vectors and keyword overrides.
    unit
        SI unit, e.g. ``"kg"``, ``"m"``, ``"kg*m^2"``, ``"N*m*s/rad"``.
    description
        One line on what the parameter is.
    default
        Default value in SI units (the thesis prototype), or ``None`` if the user
        must always supply it.
    lower, upper
        Bounds of the valid range; ``None`` means unbounded on that side.
    lower_inclusive, upper_inclusive
        Whether the bound itself is allowed.
    """

    name: str
    unit: str
    description: str
    default: float | None = None
    lower: float | None = None
    upper: float | None = None
    lower_inclusive: bool = False
    upper_inclusive: bool = True

    def __post_init__(self) -> None:
        if not self.name.isidentifier():
            raise ValueError(f"parameter name {self.name!r} is not a valid identifier")
        if self.default is not None:
            self.check(self.default)

    def valid_range(self) -> str:
        """Human-readable valid range, e.g. ``(0, inf)`` or ``[0, 1]``."""
        return format_range(self.lower, self.upper, lower_inclusive=self.lower_inclusive,
                            upper_inclusive=self.upper_inclusive)

    def check(self, value: Any) -> float:
        """Return ``value`` as float, or raise :class:`~gimbalsym.errors.InputError`.

        The message has the one format of :mod:`gimbalsym.validation` (name, value,
        unit, valid range); ``bool``, strings, ``None`` and non-finite values are refused.
        """
        return check_number(self.name, value, self.unit, lower=self.lower, upper=self.upper,
                            lower_inclusive=self.lower_inclusive,
                            upper_inclusive=self.upper_inclusive)

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "unit": self.unit,
            "description": self.description,
            "default": self.default,
            "lower": self.lower,
            "upper": self.upper,
            "lower_inclusive": self.lower_inclusive,
            "upper_inclusive": self.upper_inclusive,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> ParameterSpec:
        return cls(**d)


def positive(name: str, unit: str, description: str, default: float | None) -> ParameterSpec:
    """A parameter that must be > 0 (mass, length, inertia ...)."""
    return ParameterSpec(name, unit, description, default, lower=0.0)


def nonnegative(name: str, unit: str, description: str, default: float | None) -> ParameterSpec:
    """A parameter that must be >= 0 (damping, friction torque ...)."""
    return ParameterSpec(name, unit, description, default, lower=0.0, lower_inclusive=True)


@dataclass(frozen=True)
class SignalSpec:
    """A named input or output signal with SI unit and description."""

    name: str
    unit: str
    description: str

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "unit": self.unit, "description": self.description}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> SignalSpec:
        return cls(**d)


@dataclass(frozen=True)
class ConstraintSpec:
    """A relation between parameters that must hold: ``expression(p) >= 0``.

    Only the description travels to the numeric side; the expression is generated
    as a CasADi function.
    """

    description: str
    parameters: tuple[str, ...] = field(default_factory=tuple)

    def to_dict(self) -> dict[str, Any]:
        return {"description": self.description, "parameters": list(self.parameters)}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> ConstraintSpec:
        return cls(d["description"], tuple(d["parameters"]))
