"""Generalised-force elements: friction, PTO damping and a DC-generator PTO.

Each element is a small immutable value object acting on one coordinate (a
function of time).  It supplies its generalised force ``Q`` [N*m for a rotation],
any kinetic energy it adds (a generator rotor seen through its gearhead) and the
power flows it stands for, so a model can report mechanical PTO power, electrical
power and friction losses consistently with the equations of motion.

Sign convention: ``Q`` is the torque the element exerts on the system, so the
power it absorbs is ``-Q * qd`` (>= 0 for every dissipative element here).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .functions import SmoothSign

FRICTION = "friction"
PTO = "pto"
INPUT = "input"
SPRING = "spring"


def _speed(coordinate: sp.Expr, time: sp.Symbol) -> sp.Expr:
    return coordinate.diff(time)


@dataclass(frozen=True)
class ForceElement:
    """Base class: a generalised force on one coordinate."""

    coordinate: sp.Expr

    category = FRICTION

    def generalised_force(self, time: sp.Symbol) -> sp.Expr:
        raise NotImplementedError

    def kinetic_energy(self, time: sp.Symbol) -> sp.Expr:
        return sp.S.Zero

    def potential_energy(self, time: sp.Symbol) -> sp.Expr:
        """Potential energy [J] the element stores (springs; it enters the Lagrangian)."""
        return sp.S.Zero

    def absorbed_power(self, time: sp.Symbol) -> sp.Expr:
        """Mechanical power [W] taken out of the system by this element."""
        return -self.generalised_force(time) * _speed(self.coordinate, time)

    def electrical_outputs(self, time: sp.Symbol) -> dict[str, sp.Expr]:
        """Electrical power flows [W] by name (only generators have any)."""
        return {}


@dataclass(frozen=True)
class ViscousDamping(ForceElement):
    """Viscous joint damping ``Q = -c qd`` (thesis eq 5.20/5.24).

    ``coefficient`` is ``c`` [N*m*s/rad]; eq 5.24's ``2 xi omega_n`` per unit
    inertia corresponds to ``c = 2 xi omega_n I``.
    """

    coefficient: sp.Expr = sp.S.Zero

    def generalised_force(self, time):
        return -self.coefficient * _speed(self.coordinate, time)


@dataclass(frozen=True)
class CoulombFriction(ForceElement):
    r"""Coulomb (dry) joint friction ``Q = -tau sgn(qd)`` (thesis eqs 5.21, 5.26).

    ``torque`` is :math:`\tau_{coulomb}` [N*m].  With ``width=None`` the exact
    sign function is used; with a width ``w`` [rad/s] the smooth
    :class:`~gimbalsym.symbolic.functions.SmoothSign` ``tanh(qd / w)`` is used,
    which equals ``sign`` when ``w = 0`` at run time.  (Eq 5.27 prints the signum
    with reversed signs; see docs/ERRATA.md.)
    """

    torque: sp.Expr = sp.S.Zero
    width: sp.Expr | None = None

    def generalised_force(self, time):
        v = _speed(self.coordinate, time)
        s = sp.sign(v) if self.width is None else SmoothSign(v, self.width)
        return -self.torque * s


@dataclass(frozen=True)
class LinearPTO(ForceElement):
    """Linear power take-off damping ``Q = -c qd`` with ``c`` [N*m*s/rad]."""

    damping: sp.Expr = sp.S.Zero
    category = PTO

    def generalised_force(self, time):
        return -self.damping * _speed(self.coordinate, time)


@dataclass(frozen=True)
class InputForce(ForceElement):
    """An input that is a generalised force on one coordinate, ``Q = u`` [N or N*m].

    ``force`` is the input symbol (give it to :func:`~gimbalsym.symbolic.derive` in
    ``inputs`` too).  Its work ``u qd`` is power delivered to the system: it is part of
    the model's ``P_base`` output, so the energy audit of a force-driven run closes.
    """

    force: sp.Expr = sp.S.Zero
    category = INPUT

    def generalised_force(self, time):
        return self.force


@dataclass(frozen=True)
class LinearSpring(ForceElement):
    """A joint spring ``V = k (q - q0)^2 / 2`` (``k`` [N*m/rad], rest angle ``q0``).

    Conservative: it enters the Lagrangian as potential energy (so ``V`` and the energy
    audit include it) and exerts no separate generalised force.
    """

    stiffness: sp.Expr = sp.S.Zero
    rest: sp.Expr = sp.S.Zero
    category = SPRING

    def generalised_force(self, time):
        return sp.S.Zero

    def potential_energy(self, time):
        return sp.Rational(1, 2) * self.stiffness * (self.coordinate - self.rest) ** 2


RPM_PER_RAD_S = sp.Integer(30) / sp.pi  # 60 / (2 pi): rpm per rad/s, kept exact


@dataclass(frozen=True)
class DCGenerator(ForceElement):
    r"""Permanent-magnet DC generator behind a gearhead, driven by the joint.

    With gear reduction :math:`N`, speed constant :math:`k_n` [rpm/V], terminal
    resistance :math:`R_t` [ohm], load resistance :math:`R_L` [ohm] and gearhead
    efficiency :math:`\eta_g`, a joint speed :math:`\dot q` [rad/s] turns the rotor
    at :math:`n = N \dot q \cdot 60/(2\pi)` rpm and induces (thesis eq 5.19)

    .. math:: V = n / k_n = k_e N \dot q, \qquad k_e = \frac{60}{2\pi k_n}\ \mathrm{V\,s/rad}.

    The current is :math:`I = V/(R_t+R_L)` (the winding inductance, time constant
    :math:`L_a/R_t \approx 0.1` ms, is neglected at pendulum frequencies).  The
    rotor torque that produces the electrical power :math:`V I` is :math:`k_e I`, so
    the joint feels

    .. math:: Q = -\frac{n_g N^2 k_e^2}{\eta_g (R_t + R_L)} \dot q

    (``n_g`` identical generators on the joint).  Energy is consistent by
    construction: mechanical power :math:`-Q\dot q` = electrical power
    :math:`V I` (copper loss :math:`I^2R_t` + load :math:`I^2R_L`) + gearhead loss.
    Thesis eq 5.18, :math:`P = V^2/R`, is the electrical power with :math:`R_L=0`.
    The rotor and gearhead inertia :math:`J` [kg*m^2] add :math:`\tfrac12 n_g N^2 J
    \dot q^2` of kinetic energy.
    """

    speed_constant: sp.Expr = sp.S.Zero  # k_n [rpm/V]
    terminal_resistance: sp.Expr = sp.S.Zero  # R_t [ohm]
    load_resistance: sp.Expr = sp.S.Zero  # R_L [ohm]
    gear_ratio: sp.Expr = sp.S.One  # N [-]
    gear_efficiency: sp.Expr = sp.S.One  # eta_g [-]
    rotor_inertia: sp.Expr = sp.S.Zero  # J [kg*m^2], rotor side
    count: sp.Expr = sp.S.One  # number of generators on the joint
    category = PTO

    @property
    def back_emf_constant(self) -> sp.Expr:
        """``k_e`` [V*s/rad] from the speed constant."""
        return RPM_PER_RAD_S / self.speed_constant

    def voltage(self, time) -> sp.Expr:
        return self.back_emf_constant * self.gear_ratio * _speed(self.coordinate, time)

    def current(self, time) -> sp.Expr:
        return self.voltage(time) / (self.terminal_resistance + self.load_resistance)

    def generalised_force(self, time):
        ke, N = self.back_emf_constant, self.gear_ratio
        return -self.count * N * ke * self.current(time) / self.gear_efficiency

    def kinetic_energy(self, time):
        v = _speed(self.coordinate, time)
        return sp.Rational(1, 2) * self.count * self.gear_ratio**2 * self.rotor_inertia * v**2

    def electrical_outputs(self, time):
        V, I = self.voltage(time), self.current(time)
        return {
            "P_elec": self.count * V * I,
            "P_load": self.count * I**2 * self.load_resistance,
        }
