"""The thesis prototype: Table 5.1 pendulum data and Appendix F generator datasheet.

Plain numbers (no sympy, no casadi) so that both the derivations (defaults) and the
numeric side (the with/without-PTO cases of Table 5.2) use one source.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType

from .constants import G

__all__ = ["G", "MAXON_DCX22L", "PlaneData", "full_gimbal_parameters", "gimbal_2dof_parameters",
           "plane"]


@dataclass(frozen=True)
class PlaneData:
    """Table 5.1 data of one pendulum reference plane.

    Attributes
    ----------
    mass
        Pendulum mass ``m`` [kg] swinging in the plane.
    length
        Pivot-to-CG length ``l`` [m].
    inertia
        Mass moment of inertia about the pivot ``I`` [kg*m^2].
    natural_frequency_hz
        Uncoupled natural frequency printed in Table 5.1 [Hz].
    coulomb_torque
        Coulomb friction torque [N*m].
    """

    mass: float
    length: float
    inertia: float
    natural_frequency_hz: float
    coulomb_torque: float


TABLE_5_1 = MappingProxyType(
    {
        # (plane, with_pto)
        ("theta_p", False): PlaneData(1.23934, 0.27801, 0.10245, 0.91416, 0.01743),
        ("theta_p", True): PlaneData(1.23934, 0.27801, 0.10249, 0.91399, 0.02779),
        ("phi_p", False): PlaneData(2.23593, 0.15347, 0.10248, 0.91217, 0.02561),
        ("phi_p", True): PlaneData(2.24356, 0.15278, 0.10254, 0.91140, 0.05623),
    }
)


def plane(name: str, *, pto: bool) -> PlaneData:
    """Table 5.1 data for plane ``"theta_p"`` or ``"phi_p"``, without or with PTO."""
    try:
        return TABLE_5_1[(name, bool(pto))]
    except KeyError:
        raise ValueError(f"plane must be 'theta_p' or 'phi_p', got {name!r}") from None


@dataclass(frozen=True)
class GeneratorDatasheet:
    """Maxon DCX22L EB KL 12V with GPX22 A 44:1 gearhead (thesis Appendix F).

    Attributes
    ----------
    speed_constant
        ``k_n`` [rpm/V].
    torque_constant
        ``k_t`` [N*m/A].
    terminal_resistance
        ``R_t`` [ohm].
    terminal_inductance
        ``L_a`` [H].
    gear_ratio
        Absolute reduction ``N`` [-] (4356/100).
    gear_efficiency
        Maximum gearhead efficiency [-].
    motor_efficiency
        Maximum motor efficiency [-] (reported; the model's copper loss is explicit).
    rotor_inertia
        Rotor inertia [kg*m^2] (9 g*cm^2).
    gear_inertia
        Gearhead mass inertia at its input [kg*m^2] (0.501 g*cm^2).
    max_speed_rpm
        Maximum permissible motor speed [rpm].
    max_continuous_input_speed_rpm
        Gearhead maximum continuous input speed [rpm].
    max_continuous_torque, max_intermittent_torque
        Gearhead output torque limits [N*m].
    """

    speed_constant: float = 416.0
    torque_constant: float = 22.9e-3
    terminal_resistance: float = 1.84
    terminal_inductance: float = 0.192e-3
    gear_ratio: float = 4356.0 / 100.0
    gear_efficiency: float = 0.81
    motor_efficiency: float = 0.894
    rotor_inertia: float = 9.0e-7
    gear_inertia: float = 0.501e-7
    max_speed_rpm: float = 7160.0
    max_continuous_input_speed_rpm: float = 10000.0
    max_continuous_torque: float = 0.7
    max_intermittent_torque: float = 0.9

    @property
    def back_emf_constant(self) -> float:
        """``k_e = 60 / (2 pi k_n)`` [V*s/rad]."""
        return 60.0 / (2.0 * math.pi * self.speed_constant)

    @property
    def constant_mismatch(self) -> float:
        """Relative difference between ``k_t`` and ``k_e`` (datasheet rounding)."""
        return abs(self.torque_constant - self.back_emf_constant) / self.back_emf_constant

    @property
    def total_inertia(self) -> float:
        """Rotor plus gearhead inertia at the motor shaft [kg*m^2]."""
        return self.rotor_inertia + self.gear_inertia


MAXON_DCX22L = GeneratorDatasheet()


def full_gimbal_parameters(*, pto: bool = False) -> dict[str, float]:
    """Map the Table 5.1 plane measurements onto the two bodies of ``full_gimbal``.

    The phi_p axis is the outer one: turning about it moves the outer gimbal body
    *and* the pendulum (Table 5.1's phi_p-plane mass 2.236 kg), while the inner
    theta_p axis moves the pendulum alone (1.239 kg).  Hence

    - pendulum: ``m = m_theta``, CG ``(0, 0, -l_theta)``, ``I_yy,cg = I_theta -
      m_theta l_theta^2``; ``I_xx,cg = I_yy,cg`` (not measured - a symmetric bob is
      assumed), ``I_zz,cg = 0`` (not measured; slender about the arm axis);
    - outer body: ``m = m_phi - m_theta``, first moment ``m z = -(m_phi l_phi -
      m_theta l_theta)``, ``I_xx,pivot = I_phi - I_theta``; its ``I_yy``/``I_zz`` do not
      enter the dynamics (it only turns about x) and are set equal to ``I_xx,cg``.

    By construction the small-angle natural frequencies equal Table 5.1's.

    Returns
    -------
    dict
        Parameter name -> value in SI units (body parameters only).
    """
    t, f = plane("theta_p", pto=pto), plane("phi_p", pto=pto)
    i_pend = t.inertia - t.mass * t.length**2
    m_out = f.mass - t.mass
    first_moment = f.mass * f.length - t.mass * t.length  # kg*m, CG below the axis if > 0
    z_out = -first_moment / m_out
    i_out_pivot = f.inertia - t.inertia
    i_out = i_out_pivot - m_out * z_out**2
    if m_out <= 0 or i_pend <= 0 or i_out <= 0:
        raise ValueError("Table 5.1 data do not map onto physical gimbal bodies")
    return {
        "m_pend": t.mass, "x_pend": 0.0, "y_pend": 0.0, "z_pend": -t.length,
        "Ixx_pend": i_pend, "Iyy_pend": i_pend, "Izz_pend": 0.0,
        "Ixy_pend": 0.0, "Iyz_pend": 0.0, "Ixz_pend": 0.0,
        "m_outer": m_out, "x_outer": 0.0, "y_outer": 0.0, "z_outer": z_out,
        "Ixx_outer": i_out, "Iyy_outer": i_out, "Izz_outer": i_out,
        "Ixy_outer": 0.0, "Iyz_outer": 0.0, "Ixz_outer": 0.0,
        "tau_c_theta_p": t.coulomb_torque, "tau_c_phi_p": f.coulomb_torque,
    }


def gimbal_2dof_parameters(*, pto: bool = False) -> dict[str, float]:
    """Table 5.1 values for ``gimbal_2dof`` (without or with the PTO units attached)."""
    out = {}
    for lab in ("theta_p", "phi_p"):
        d = plane(lab, pto=pto)
        out |= {f"m_{lab}": d.mass, f"l_{lab}": d.length, f"I_{lab}": d.inertia,
                f"tau_c_{lab}": d.coulomb_torque}
    return out
