"""What a model's parts are: PTO joints, base motions, input forces, friction, springs.

A :class:`ModelRoles` is carried by every model definition and written into its
generated artefact, so the tools (PTO design, linear responses, energy audit, maps)
read *what* a parameter or input is instead of parsing its name: a PTO damping called
``b_gen`` on a coordinate ``q1`` is as good as the catalogue's ``c_pto_theta_p``.

The roles are derived from the force elements a model is built with
(:func:`gimbalsym.symbolic.roles.roles_from_forces`) or declared explicitly.  An
artefact written before roles existed gets them from the catalogue's naming,
:func:`catalogue_roles` - the one place that naming is spelt out.

Plain data (no sympy, no casadi): shared by the symbolic and the numeric side.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from .errors import InputError

__all__ = ["BaseInput", "FrictionElement", "InputForceRole", "ModelRoles", "PTOJoint",
           "SpringElement", "catalogue_roles", "model_roles"]

DERIVATIVES = ("", "_dot", "_ddot")
"""Suffixes :func:`gimbalsym.derive` gives a prescribed motion's position, velocity and
acceleration inputs."""


@dataclass(frozen=True)
class PTOJoint:
    """A power take-off on one coordinate.

    Attributes
    ----------
    coordinate
        The joint's coordinate name.
    damping
        Parameter that is the linear PTO damping [N m s/rad] (``None``: no linear PTO,
        or its damping is an expression, not one parameter).
    load_resistance
        Parameter that is the generator's load resistance [ohm] (``None``: no generator).
    generators
        Parameter counting the generators on the joint [-] (``None``: not a parameter).
    gear_ratio
        Parameter that is the generator's gear reduction [-] (motor turns per joint turn;
        the motor-speed limit reads it).
    """

    coordinate: str
    damping: str | None = None
    load_resistance: str | None = None
    generators: str | None = None
    gear_ratio: str | None = None

    def parameter(self, role: str) -> str | None:
        """The parameter of design role ``"damping"`` or ``"load_resistance"``."""
        return {"damping": self.damping, "load_resistance": self.load_resistance}[role]


@dataclass(frozen=True)
class BaseInput:
    """A prescribed base (pivot) motion: its position, velocity and acceleration inputs.

    Attributes
    ----------
    name
        The motion's name (its position input), e.g. ``X_p`` or ``x_cart`` [m or rad].
    chain
        Input names of position, velocity and acceleration (``name``, ``name_dot``,
        ``name_ddot`` as :func:`gimbalsym.derive` names them).
    channel
        Excitation channel (with its ``_dot``, ``_ddot``) that drives this motion by
        default, e.g. ``"X_p"`` for a cart moving along the pivot's x axis (``None``: the
        channel of the input's own name, or an explicit ``channel_map``).
    """

    name: str
    chain: tuple[str, str, str] = ()  # type: ignore[assignment]
    channel: str | None = None

    def __post_init__(self) -> None:
        chain = tuple(self.chain) or tuple(self.name + s for s in DERIVATIVES)
        if len(chain) != 3:
            raise InputError(f"base input {self.name!r}: chain {chain} must name position, "
                             "velocity and acceleration inputs")
        object.__setattr__(self, "chain", chain)


@dataclass(frozen=True)
class InputForceRole:
    """An input that is a generalised force on one coordinate (``Q_q += u``).

    Attributes
    ----------
    input
        Input name [N or N m].
    coordinate
        Coordinate it acts on; its work ``u qd`` is part of ``P_base``.
    """

    input: str
    coordinate: str


@dataclass(frozen=True)
class FrictionElement:
    """A dissipative joint element (viscous or Coulomb friction) that is not the PTO.

    ``parameters`` is its coefficient (viscous damping [N m s/rad], Coulomb torque
    [N m]) when that is one parameter, else empty; ``width`` the parameter that is a
    smooth Coulomb sign's width [rad/s] (``None``: exact sign or not a parameter).
    """

    coordinate: str
    kind: str
    parameters: tuple[str, ...] = ()
    width: str | None = None


@dataclass(frozen=True)
class SpringElement:
    """A conservative joint spring (its energy is part of ``V``)."""

    coordinate: str
    parameters: tuple[str, ...] = ()


def _tuple(items: Iterable[Any], cls: type) -> tuple:
    out = []
    for x in items:
        out.append(x if isinstance(x, cls) else cls(**x))
    return tuple(out)


@dataclass(frozen=True)
class ModelRoles:
    """The roles of a model's coordinates, inputs and parameters (immutable).

    Attributes
    ----------
    pto
        :class:`PTOJoint` per PTO coordinate, in coordinate order.
    base
        :class:`BaseInput` per prescribed base motion.
    input_forces
        :class:`InputForceRole` per input force.
    friction, springs
        Joint friction and spring elements.
    """

    pto: tuple[PTOJoint, ...] = ()
    base: tuple[BaseInput, ...] = ()
    input_forces: tuple[InputForceRole, ...] = ()
    friction: tuple[FrictionElement, ...] = ()
    springs: tuple[SpringElement, ...] = field(default=())

    def __post_init__(self) -> None:
        object.__setattr__(self, "pto", _tuple(self.pto, PTOJoint))
        object.__setattr__(self, "base", _tuple(self.base, BaseInput))
        object.__setattr__(self, "input_forces", _tuple(self.input_forces, InputForceRole))
        object.__setattr__(self, "friction", _tuple(self.friction, FrictionElement))
        object.__setattr__(self, "springs", _tuple(self.springs, SpringElement))
        joints = [j.coordinate for j in self.pto]
        if len(set(joints)) != len(joints):
            raise InputError(f"roles: more than one PTO entry on a coordinate {joints}")

    # -- queries -------------------------------------------------------------------------
    @property
    def pto_axes(self) -> tuple[str, ...]:
        """Coordinates with a PTO."""
        return tuple(j.coordinate for j in self.pto)

    def pto_joint(self, coordinate: str) -> PTOJoint | None:
        """The PTO on ``coordinate`` (``None`` if it has none)."""
        return next((j for j in self.pto if j.coordinate == coordinate), None)

    def axes_with(self, role: str) -> tuple[str, ...]:
        """PTO coordinates whose ``role`` (``"damping"``, ``"load_resistance"``) is a
        parameter."""
        return tuple(j.coordinate for j in self.pto if j.parameter(role) is not None)

    def parameter(self, role: str, coordinate: str) -> str | None:
        """Parameter of PTO ``role`` on ``coordinate`` (``None`` if there is none)."""
        j = self.pto_joint(coordinate)
        return None if j is None else j.parameter(role)

    @property
    def pto_parameters(self) -> tuple[str, ...]:
        """Every PTO damping and load-resistance parameter."""
        return tuple(p for j in self.pto for p in (j.damping, j.load_resistance)
                     if p is not None)

    def channel_map(self) -> dict[str, str]:
        """Input -> excitation channel for the base motions that declare a channel."""
        return {u: b.channel + s for b in self.base if b.channel is not None
                for u, s in zip(b.chain, DERIVATIVES)}

    @property
    def friction_widths(self) -> tuple[str, ...]:
        """The smooth Coulomb sign-width parameters (distinct, in order)."""
        return tuple(dict.fromkeys(f.width for f in self.friction if f.width is not None))

    @property
    def base_inputs(self) -> tuple[str, ...]:
        """Every input of a base motion (positions, velocities, accelerations)."""
        return tuple(n for b in self.base for n in b.chain)

    # -- checks and records --------------------------------------------------------------
    def check(self, *, model: str, coordinates: Sequence[str], inputs: Sequence[str],
              parameters: Sequence[str]) -> ModelRoles:
        """Raise a one-line :class:`InputError` if a role names a coordinate, input or
        parameter the model lacks; return ``self``."""
        coords, ins, pars = set(coordinates), set(inputs), set(parameters)
        bad: list[str] = []
        for kind, items in (("PTO", self.pto), ("friction", self.friction),
                            ("spring", self.springs), ("input force", self.input_forces)):
            bad += [f"{kind} on coordinate {x.coordinate!r}" for x in items
                    if x.coordinate not in coords]
        for j in self.pto:
            bad += [f"PTO parameter {p!r}" for p in (j.damping, j.load_resistance,
                                                     j.generators, j.gear_ratio)
                    if p is not None and p not in pars]
        bad += [f"friction width {w!r}" for w in self.friction_widths if w not in pars]
        bad += [f"input force {f.input!r}" for f in self.input_forces if f.input not in ins]
        bad += [f"base input {n!r}" for n in self.base_inputs if n not in ins]
        if bad:
            raise InputError(f"model {model!r}: roles name {', '.join(bad)}, which the model "
                             f"does not have (coordinates {tuple(coordinates)}, inputs "
                             f"{tuple(inputs)})")
        return self

    def to_dict(self) -> dict[str, Any]:
        """JSON-able record (the artefact's ``METADATA["roles"]``)."""
        def rec(x: Any) -> dict[str, Any]:
            d = {k: getattr(x, k) for k in x.__dataclass_fields__}
            return {k: (list(v) if isinstance(v, tuple) else v) for k, v in d.items()}

        return {"pto": [rec(j) for j in self.pto], "base": [rec(b) for b in self.base],
                "input_forces": [rec(f) for f in self.input_forces],
                "friction": [rec(f) for f in self.friction],
                "springs": [rec(s) for s in self.springs]}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> ModelRoles:
        def tup(x: Mapping[str, Any]) -> dict[str, Any]:
            return {k: (tuple(v) if isinstance(v, list) else v) for k, v in x.items()}

        return cls(**{k: tuple(tup(x) for x in d.get(k, ())) for k in
                      ("pto", "base", "input_forces", "friction", "springs")})

    def merged(self, other: ModelRoles) -> ModelRoles:
        """These roles with ``other``'s added (``other`` wins on a PTO coordinate)."""
        mine = {j.coordinate: j for j in self.pto}
        mine.update({j.coordinate: j for j in other.pto})
        base = {b.name: b for b in self.base}
        base.update({b.name: b for b in other.base})
        return replace(
            self, pto=tuple(mine.values()), base=tuple(base.values()),
            input_forces=self.input_forces + tuple(f for f in other.input_forces
                                                   if f not in self.input_forces),
            friction=self.friction + other.friction, springs=self.springs + other.springs)


def catalogue_roles(coordinates: Sequence[str], inputs: Sequence[str],
                    parameters: Iterable[str]) -> ModelRoles:
    """Roles of an artefact written before roles existed, from the catalogue's naming.

    ``c_pto_<q>`` is the linear PTO damping of ``q``, ``R_load_<q>``/``n_gen_<q>``/
    ``N_gear`` its generator's load resistance, count and gear ratio,
    ``c_visc_<q>``/``tau_c_<q>`` its friction (``friction_width`` the sign width),
    and ``X_p, Y_p, Z_p`` (with ``_dot``, ``_ddot``) are pivot motions.  The one place
    this naming is read.
    """
    pars = set(parameters)
    ins = set(inputs)
    pto = []
    for q in coordinates:
        names = {k: f"{prefix}{q}" for k, prefix in
                 (("damping", "c_pto_"), ("load_resistance", "R_load_"),
                  ("generators", "n_gen_"))}
        present = {k: (v if v in pars else None) for k, v in names.items()}
        if present["damping"] or present["load_resistance"]:
            gear = "N_gear" if present["load_resistance"] and "N_gear" in pars else None
            pto.append(PTOJoint(q, **present, gear_ratio=gear))
    width = "friction_width" if "friction_width" in pars else None
    friction = tuple(
        FrictionElement(q, kind, (f"{prefix}{q}",), width if kind == "coulomb" else None)
        for q in coordinates
        for kind, prefix in (("viscous", "c_visc_"), ("coulomb", "tau_c_"))
        if f"{prefix}{q}" in pars)
    base = tuple(BaseInput(n) for n in ("X_p", "Y_p", "Z_p")
                 if all(n + s in ins for s in DERIVATIVES))
    return ModelRoles(pto=tuple(pto), base=base, friction=friction)


def model_roles(model: Any) -> ModelRoles:
    """The roles of a numeric model (or any object with ``metadata``/``coordinates``):
    its declared ones, else :func:`catalogue_roles` of its names."""
    meta = getattr(model, "metadata", None)
    roles = getattr(meta, "roles", None)
    if isinstance(roles, ModelRoles):
        return roles
    return catalogue_roles(tuple(model.coordinates), tuple(model.inputs),
                           tuple(model.parameters))
