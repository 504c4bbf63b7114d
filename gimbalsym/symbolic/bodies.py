"""Frames, point masses and rigid bodies: kinetic and potential energy without hand work.

A :class:`Frame` carries its orientation ``R`` (world <- frame), its origin in world
coordinates, and - expressed in its own axes - its angular velocity and the
velocity of its origin.  Chaining elementary rotations keeps angular velocities
exact (``omega_child = R_rel^T omega_parent + axis * angle_dot``) and kinetic
energies are assembled in body axes, so no ``sin**2 + cos**2`` pairs are created
that would need heuristic simplification.

World axes: ``z`` up, gravity ``-g z`` by default; any gravity vector with ``gravity=``
(a y-up model as PyDy writes them: ``gravity=(0, -g, 0)``).  Inertia tensors are about the body's
centre of gravity, in the axes of the frame the body is attached to, entered as
tensor components (``ixy`` is the (x, y) entry, i.e. minus the product of inertia).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from ..errors import InputError

_AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}


def _vec(v: Sequence[sp.Expr] | sp.MatrixBase) -> sp.ImmutableMatrix:
    m = sp.ImmutableMatrix(v)
    if m.shape == (1, 3):
        m = m.T
    if m.shape != (3, 1):
        raise ValueError(f"expected a 3-vector, got shape {m.shape}")
    return m


def rotation_matrix(axis: str | Sequence[sp.Expr], angle: sp.Expr) -> sp.ImmutableMatrix:
    """Right-handed rotation by ``angle`` [rad] about a unit ``axis`` (Rodrigues)."""
    a = _vec(_AXES[axis] if isinstance(axis, str) else axis)
    c, s = sp.cos(angle), sp.sin(angle)
    K = sp.Matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    R = sp.eye(3) * c + (1 - c) * (a * a.T) + s * K
    return sp.ImmutableMatrix(R.applyfunc(sp.expand))


def inertia_tensor(ixx, iyy, izz, ixy=0, iyz=0, ixz=0) -> sp.ImmutableMatrix:
    """Symmetric 3x3 inertia tensor [kg*m^2] from its six components."""
    return sp.ImmutableMatrix([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def gravity_vector(g: sp.Expr | None = None, *,
                   gravity: Sequence[sp.Expr] | None = None) -> sp.ImmutableMatrix:
    """The gravitational acceleration [m/s^2] in world axes: ``(0, 0, -g)`` or ``gravity``.

    Exactly one of ``g`` (magnitude, along ``-z``) and ``gravity`` (any direction) is
    given.  A vector that is identically zero is refused: a weightless model leaves the
    potential out instead.
    """
    if (g is None) == (gravity is None):
        raise InputError("give either g (gravity along -z) or gravity=(g_x, g_y, g_z), "
                         "not both or neither")
    if gravity is None:
        return sp.ImmutableMatrix([0, 0, -sp.sympify(g)])
    try:
        v = _vec(gravity)
    except (TypeError, ValueError, sp.SympifyError):
        raise InputError(f"gravity = {gravity!r} must be a 3-vector (g_x, g_y, g_z) "
                         f"[m/s^2]") from None
    if all(sp.sympify(c).is_zero for c in v):
        raise InputError(f"gravity = {tuple(v)} m/s^2 has zero norm; give a non-zero "
                         f"vector, or leave the potential out for a weightless model")
    return v


def _cross(a: sp.MatrixBase, b: sp.MatrixBase) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix(a.cross(b))


@dataclass(frozen=True)
class Frame:
    """A reference frame moving with time.

    Attributes
    ----------
    name
        Label.
    time
        The time symbol of the functions the frame depends on.
    rotation
        ``R`` (3x3): world components = ``R`` @ frame components.
    origin
        World position of the origin [m].
    omega
        Angular velocity in frame axes [rad/s].
    velocity
        Velocity of the origin in frame axes [m/s].
    speed2
        ``|velocity|**2`` [m^2/s^2], kept in rotation-invariant form.
    """

    name: str
    time: sp.Symbol
    rotation: sp.ImmutableMatrix
    origin: sp.ImmutableMatrix
    omega: sp.ImmutableMatrix
    velocity: sp.ImmutableMatrix
    speed2: sp.Expr

    @classmethod
    def world(cls, time: sp.Symbol) -> Frame:
        """The inertial frame."""
        z = sp.ImmutableMatrix([0, 0, 0])
        return cls("world", time, sp.ImmutableMatrix(sp.eye(3)), z, z, z, sp.S.Zero)

    @classmethod
    def translating(cls, position: Sequence[sp.Expr], time: sp.Symbol, name: str = "base"):
        """A non-rotating frame whose origin is at ``position(t)`` [m] (world axes)."""
        r = _vec(position)
        v = r.diff(time)
        z = sp.ImmutableMatrix([0, 0, 0])
        return cls(name, time, sp.ImmutableMatrix(sp.eye(3)), r, z, v, (v.T * v)[0])

    def translated(self, offset: Sequence[sp.Expr], name: str | None = None) -> Frame:
        """A frame fixed (or sliding, if ``offset`` depends on time) at ``offset`` [m]."""
        c = _vec(offset)
        dv = _cross(self.omega, c) + c.diff(self.time)
        v = self.velocity + dv
        speed2 = self.speed2 + 2 * (self.velocity.T * dv)[0] + (dv.T * dv)[0]
        return Frame(
            name or f"{self.name}+offset",
            self.time,
            self.rotation,
            sp.ImmutableMatrix(self.origin + self.rotation * c),
            self.omega,
            sp.ImmutableMatrix(v),
            sp.expand(speed2),
        )

    def rotated(
        self, axis: str | Sequence[sp.Expr], angle: sp.Expr, name: str | None = None
    ) -> Frame:
        """A frame turned by ``angle(t)`` [rad] about ``axis`` (unit vector, this frame)."""
        a = _vec(_AXES[axis] if isinstance(axis, str) else axis)
        Rr = rotation_matrix(axis, angle)
        omega = Rr.T * self.omega + a * sp.diff(angle, self.time)
        return Frame(
            name or f"{self.name}*rot",
            self.time,
            sp.ImmutableMatrix((self.rotation * Rr).applyfunc(sp.expand)),
            self.origin,
            sp.ImmutableMatrix(omega.applyfunc(sp.expand)),
            sp.ImmutableMatrix((Rr.T * self.velocity).applyfunc(sp.expand)),
            self.speed2,
        )

    def oriented(self, rotation: sp.MatrixBase, name: str | None = None) -> Frame:
        """A frame with a general relative rotation matrix ``rotation(t)``.

        The angular velocity comes from ``R^T dR/dt`` and is trig-simplified; prefer
        chains of :meth:`rotated` where possible (exact and faster).
        """
        Rr = sp.ImmutableMatrix(rotation)
        W = (Rr.T * Rr.diff(self.time)).applyfunc(sp.trigsimp)
        w_rel = sp.ImmutableMatrix([W[2, 1], W[0, 2], W[1, 0]])
        omega = Rr.T * self.omega + w_rel
        return Frame(
            name or f"{self.name}*R",
            self.time,
            sp.ImmutableMatrix(self.rotation * Rr),
            self.origin,
            sp.ImmutableMatrix(omega.applyfunc(sp.trigsimp)),
            sp.ImmutableMatrix(Rr.T * self.velocity),
            self.speed2,
        )

    def point(self, position: Sequence[sp.Expr]) -> sp.ImmutableMatrix:
        """World position [m] of a point given in this frame's axes."""
        return sp.ImmutableMatrix(self.origin + self.rotation * _vec(position))


@dataclass(frozen=True)
class RigidBody:
    """A rigid body attached to a frame.

    Parameters
    ----------
    name
        Label.
    mass
        Mass [kg].
    frame
        The body frame.
    cg
        Centre of gravity in frame axes [m].
    inertia
        Inertia tensor about the CG in frame axes [kg*m^2] (zero for a point mass).
    """

    name: str
    mass: sp.Expr
    frame: Frame
    cg: sp.ImmutableMatrix
    inertia: sp.ImmutableMatrix

    def __post_init__(self) -> None:
        object.__setattr__(self, "cg", _vec(self.cg))
        I = sp.ImmutableMatrix(self.inertia)
        if I.shape != (3, 3) or I != I.T:
            raise ValueError(f"inertia of body {self.name!r} must be a symmetric 3x3 tensor")
        object.__setattr__(self, "inertia", I)

    def kinetic_energy(self) -> sp.Expr:
        """``1/2 m |v_cg|^2 + 1/2 omega^T I omega`` [J], assembled in body axes."""
        fr = self.frame
        # Relative velocity of the CG in body axes; cg may move in the frame (a slider or
        # a point given in spherical coordinates).
        wc = _cross(fr.omega, self.cg) + self.cg.diff(fr.time)
        v2 = fr.speed2 + 2 * (fr.velocity.T * wc)[0] + (wc.T * wc)[0]
        rot = (fr.omega.T * self.inertia * fr.omega)[0]
        return sp.expand(sp.Rational(1, 2) * self.mass * v2 + sp.Rational(1, 2) * rot)

    def cg_position(self) -> sp.ImmutableMatrix:
        """World position of the CG [m]."""
        return self.frame.point(self.cg)

    def potential_energy(self, g: sp.Expr | None = None, *,
                         gravity: Sequence[sp.Expr] | None = None) -> sp.Expr:
        """Gravitational potential [J]: ``m g z_cg`` (``g`` along ``-z``), or
        ``-m gravity . r_cg`` for a gravity vector [m/s^2] in world axes."""
        if gravity is None and g is not None:  # the z-up form, term for term as before
            return sp.expand(self.mass * g * self.cg_position()[2])
        a = gravity_vector(g, gravity=gravity)
        return sp.expand(-self.mass * (a.T * self.cg_position())[0])


def PointMass(name: str, mass: sp.Expr, frame: Frame, position: Sequence[sp.Expr]) -> RigidBody:
    """A point mass [kg] at ``position`` [m] (frame axes): a body with zero inertia."""
    return RigidBody(name, mass, frame, _vec(position), sp.ImmutableMatrix(sp.zeros(3, 3)))


def kinetic_energy(bodies: Sequence[RigidBody]) -> sp.Expr:
    """Total kinetic energy [J]."""
    return sp.Add(*(b.kinetic_energy() for b in bodies))


def gravity_potential(bodies: Sequence[RigidBody], g: sp.Expr | None = None, *,
                      gravity: Sequence[sp.Expr] | None = None) -> sp.Expr:
    """Total gravitational potential energy [J] (``g`` along ``-z``, or ``gravity``)."""
    if gravity is not None or g is None:
        gravity_vector(g, gravity=gravity)  # one message for a bad vector, even without bodies
    return sp.Add(*(b.potential_energy(g, gravity=gravity) for b in bodies))
