"""Applied loads as (point, force) and (frame, torque): :class:`PointLoad`, :class:`FrameTorque`.

A load is a small immutable value object, as in ``sympy.physics.mechanics``'s ``Force`` and
``Torque``.  :func:`~gimbalsym.symbolic.eom.derive` turns it into generalised forces by
the principle of virtual power,

.. math:: Q_i = F \\cdot \\frac{\\partial v_P}{\\partial \\dot q_i} \\quad\\text{(point load)},
   \\qquad Q_i = T \\cdot \\frac{\\partial \\omega}{\\partial \\dot q_i} \\quad\\text{(torque)},

with ``v_P`` the world velocity of the point and ``omega`` the world angular velocity of
the frame the torque acts on.  The power a load delivers, ``F . v_P`` (``T . omega``)
[W], is reported by :meth:`power` (and :meth:`absorbed_power` ``= -power``, the sign
convention of :class:`~.forces.ForceElement`); ``derive`` collects the total as the
``P_loads`` output, so that along solutions
``d(T + V)/dt = P_base + P_loads + Q_elements . qd``.

Points and frames may be gimbalsym's own (a :class:`~.bodies.Frame` - its origin and
angular velocity -, a :class:`~.bodies.RigidBody` or point mass - its CG and its frame -,
or a world position / angular velocity 3-vector) or ``sympy.physics.vector``'s
(``Point``, ``ReferenceFrame``, ``Vector``; then ``frame=`` names the inertial
``ReferenceFrame`` in which velocities are taken and components read).  Force and torque
vectors are world components [N, N*m] or a sympy ``Vector``.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from dataclasses import KW_ONLY, dataclass, field
from typing import Any

import sympy as sp
from sympy.physics import vector as spv

from ..errors import InputError
from .bodies import Frame, RigidBody

__all__ = ["FrameTorque", "PointLoad", "load_forces"]


def _matrix(value: Any, what: str, frame: spv.ReferenceFrame | None) -> sp.ImmutableMatrix:
    """World components of a 3-vector given as a sequence, a Matrix or a sympy Vector."""
    if isinstance(value, spv.Vector):
        if frame is None:
            raise InputError(f"{what} is a sympy Vector: give frame=<the inertial "
                             f"ReferenceFrame> to read its components in")
        return sp.ImmutableMatrix(value.to_matrix(frame))
    try:
        m = sp.ImmutableMatrix(value)
    except (TypeError, ValueError, sp.SympifyError):
        raise InputError(f"{what} = {value!r} is not a 3-vector; give (x, y, z) world "
                         f"components or a sympy Vector") from None
    if m.shape == (1, 3):
        m = m.T
    if m.shape != (3, 1):
        raise InputError(f"{what} has shape {m.shape}; a 3-vector (x, y, z) is required")
    return m


def _frame_check(frame: Any) -> spv.ReferenceFrame | None:
    if frame is not None and not isinstance(frame, spv.ReferenceFrame):
        raise InputError(f"frame = {frame!r} must be the inertial sympy ReferenceFrame "
                         f"(or None for world components)")
    return frame


@dataclass(frozen=True)
class _Load:
    """Common part: a world vector acting through a world (angular) velocity."""

    velocity: sp.ImmutableMatrix = field(init=False, repr=False, compare=False)
    vector: sp.ImmutableMatrix = field(init=False, repr=False, compare=False)

    def _set(self, velocity: sp.ImmutableMatrix, vector: sp.ImmutableMatrix) -> None:
        object.__setattr__(self, "velocity", sp.ImmutableMatrix(velocity))
        object.__setattr__(self, "vector", sp.ImmutableMatrix(vector))

    def generalised_force(self, time: sp.Symbol, coordinate: sp.Expr) -> sp.Expr:
        """``vector . d velocity / d qd`` for one coordinate (a function of ``time``)."""
        qd = sp.diff(coordinate, time)
        return sp.expand(sum((a * sp.diff(v, qd) for a, v in zip(self.vector, self.velocity)),
                             sp.S.Zero))

    def generalised_forces(self, time: sp.Symbol, coordinates: Sequence[sp.Expr]
                           ) -> tuple[sp.Expr, ...]:
        """:meth:`generalised_force` for each coordinate."""
        return tuple(self.generalised_force(time, q) for q in coordinates)

    def power(self, time: sp.Symbol) -> sp.Expr:
        """Power [W] the load delivers to the system: ``vector . velocity``."""
        return sp.expand(sum((a * v for a, v in zip(self.vector, self.velocity)), sp.S.Zero))

    def absorbed_power(self, time: sp.Symbol) -> sp.Expr:
        """Power [W] the load takes out of the system (``-power``, as for force elements)."""
        return -self.power(time)

    def kinetic_energy(self, time: sp.Symbol) -> sp.Expr:
        """A load carries no kinetic energy (the :class:`~.eom_terms.GeneralisedForce` protocol)."""
        return sp.S.Zero

    def substituted(self, replacements: dict) -> _Load:
        """A copy with ``replacements`` (``xreplace``) applied to its velocity and vector."""
        out = copy.copy(self)
        out._set(self.velocity.xreplace(replacements), self.vector.xreplace(replacements))
        return out


def _time_of(obj: Any, time: sp.Symbol | None) -> sp.Symbol:
    if time is not None:
        return time
    if isinstance(obj, Frame):
        return obj.time
    if isinstance(obj, RigidBody):
        return obj.frame.time
    raise InputError("a load on a bare position/velocity vector needs time=<the time symbol>")


@dataclass(frozen=True)
class PointLoad(_Load):
    """A force ``force`` [N] applied at a point.

    Parameters
    ----------
    point
        Where the force acts: a world position 3-vector [m] (functions of time), a
        :class:`~.bodies.Frame` (its origin), a :class:`~.bodies.RigidBody` or point
        mass (its CG), or a sympy ``Point`` (with ``frame=``).
    force
        The force [N]: world components, or a sympy ``Vector`` (with ``frame=``).
    frame
        The inertial sympy ``ReferenceFrame`` when sympy objects are given, else ``None``.
    time
        The time symbol; taken from a gimbalsym frame or body, required for a bare
        position vector.
    name
        Label for messages.
    """

    point: Any
    force: Any
    _: KW_ONLY
    frame: Any = None
    time: sp.Symbol | None = None
    name: str = "point load"

    def __post_init__(self) -> None:
        frame = _frame_check(self.frame)
        p = self.point
        if isinstance(p, spv.Point):
            if frame is None:
                raise InputError(f"{self.name}: a sympy Point needs frame=<the inertial "
                                 f"ReferenceFrame> to take its velocity in")
            try:
                v = p.vel(frame)
            except ValueError as err:
                raise InputError(f"{self.name}: velocity of point {p} in {frame} is "
                                 f"unknown ({err})") from None
            vel = _matrix(v, f"{self.name} velocity", frame)
        else:
            t = _time_of(p, self.time)
            if isinstance(p, RigidBody):
                r = p.cg_position()
            elif isinstance(p, Frame):
                r = p.origin
            else:
                r = _matrix(p, f"{self.name} point", frame)
            vel = r.diff(t)
        self._set(vel, _matrix(self.force, f"{self.name} force", frame))


@dataclass(frozen=True)
class FrameTorque(_Load):
    """A torque ``torque`` [N*m] applied to a rigid frame.

    Parameters
    ----------
    body
        What the torque turns: a :class:`~.bodies.Frame` or :class:`~.bodies.RigidBody`
        (its angular velocity, rotated to world axes), a world angular-velocity 3-vector
        [rad/s], or a sympy ``ReferenceFrame`` (with ``frame=``).
    torque
        The torque [N*m]: world components, or a sympy ``Vector`` (with ``frame=``).
    frame
        The inertial sympy ``ReferenceFrame`` when sympy objects are given, else ``None``.
    time
        Unused (kept for symmetry with :class:`PointLoad`): angular velocities are given.
    name
        Label for messages.
    """

    body: Any
    torque: Any
    _: KW_ONLY
    frame: Any = None
    time: sp.Symbol | None = None
    name: str = "frame torque"

    def __post_init__(self) -> None:
        frame = _frame_check(self.frame)
        b = self.body
        if isinstance(b, spv.ReferenceFrame):
            if frame is None:
                raise InputError(f"{self.name}: a sympy ReferenceFrame needs frame=<the "
                                 f"inertial ReferenceFrame> to take its angular velocity in")
            w = _matrix(b.ang_vel_in(frame), f"{self.name} angular velocity", frame)
        else:
            fr = b.frame if isinstance(b, RigidBody) else b
            if isinstance(fr, Frame):
                w = fr.rotation * fr.omega
            else:
                w = _matrix(b, f"{self.name} angular velocity", frame)
        self._set(w, _matrix(self.torque, f"{self.name} torque", frame))


def load_forces(loads: Sequence[_Load], coordinates: Sequence[sp.Expr], time: sp.Symbol,
                *, inputs: Sequence[sp.Expr] = ()
                ) -> tuple[list[sp.Expr], list[sp.Expr], sp.Expr]:
    """Summed generalised forces of ``loads`` on ``coordinates`` and on the prescribed
    ``inputs`` (the share of a moving base's force the loads take over), and their power.

    Raises :class:`~gimbalsym.errors.InputError` for an object that is not a load and for
    a load whose point (frame) does not move with the coordinates: such a load does no
    virtual work, almost always a sign of a fixed point or a mismatched time symbol.
    """
    Q = [sp.S.Zero] * len(coordinates)
    Q_in = [sp.S.Zero] * len(inputs)
    power = sp.S.Zero
    names = [str(q) for q in coordinates]
    for load in loads:
        if not isinstance(load, _Load):
            raise InputError(f"loads: a {type(load).__name__} is not a PointLoad or "
                             f"FrameTorque")
        qd = [sp.diff(q, time) for q in coordinates]
        if all(sp.diff(v, s) == 0 for v in load.velocity for s in qd):
            what = "point" if isinstance(load, PointLoad) else "frame"
            raise InputError(f"{load.name}: its {what} is not a function of the coordinates "
                             f"{names} (velocity "
                             f"{list(load.velocity)}); check the time symbol")
        for i, q in enumerate(coordinates):
            Q[i] += load.generalised_force(time, q)
        for i, w in enumerate(inputs):
            Q_in[i] += load.generalised_force(time, w)
        power += load.power(time)
    return Q, Q_in, power
