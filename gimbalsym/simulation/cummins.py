"""Cummins' equation as a model: a ship-coupled model plus its radiation-memory states.

:func:`cummins_model` composes a ship-coupled catalogue model (``ship_3dof``,
``ship_gimbal_2dof``, ``ship_full_gimbal``: inputs ``F3, F4, F5`` acting on ``z_s, phi_s,
theta_s``; ``ship_6dof``, ``ship_full_gimbal_6dof`` and composed six-DOF ships: ``F1 ...
F6`` on ``x_s ... psi_s``, the DOFs of the memory's data) with a
:class:`~gimbalsym.hydro.memory.RadiationMemory` into one
:class:`CumminsModel`, a :class:`~gimbalsym.numeric.model.NumericModel` whose state is
``x = [q, qd, z]``::

    base model with a_ij = A∞_ij, b_ij = B_v,ij (viscous roll damping only),
    its inputs F_in = F_wave - C_r z,       ż = A_r z + B_r q̇_ship,

built as one CasADi graph, so :class:`~gimbalsym.simulation.system.System`, fixed-step RK4
and CVODES, ``jac_x`` / linearisation and compiled C serve unchanged.  The added-mass,
radiation-damping parameters of the base model are fixed by the memory and are not
parameters of the composed model (a regular-wave ``a33(ω)`` cannot be set by mistake);
``b44`` remains, meaning the viscous roll damping only.

Under way pass an :class:`~.memory_underway.UnderwayMemory` (STF data): the zero-speed
memory plus the exact speed terms of :mod:`.memory_underway` (their states driven by the
ship's displacements as well as its velocities).

Energy audit: ``P_wave`` is redefined as the true wave work rate ``F_wave · q̇_ship``;
``P_radiated = μ · q̇_ship`` is the power that goes into the memory force (the radiated
energy is its integral, which includes the small bounded energy held in the memory
states); the base model's ``P_base = P_wave - P_radiated - P_hull`` is still the net
power from the water, so the audit ``W_base = ΔT + ΔV + losses + harvest`` closes exactly.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import casadi as ca
import numpy as np

from ..dofs import HULL_COORDINATES, SHIP_COORDINATES
from ..errors import InputError
from ..hydro.dof_sets import ALL_DOFS, _c_pairs, _entry, _inertia_names, _numbers, _pairs
from ..hydro.memory import RadiationMemory
from ..hydro.modal_form import modal_matrices
from ..numeric.compile import compile_functions
from ..numeric.model import ModelMetadata, NumericModel
from ..specs import SignalSpec
from .memory_underway import UnderwayMemory

__all__ = ["CumminsModel", "cummins_model", "SHIP_COORDINATES", "WAVE_INPUTS"]

WAVE_INPUTS: tuple[str, str, str] = ("F3", "F4", "F5")


def _layout(dofs: tuple[str, ...]) -> tuple[list[str], list[str], tuple[str, ...]]:
    """Coordinates, wave inputs and the fixed added-mass/damping names of ``dofs``."""
    coords = [HULL_COORDINATES[ALL_DOFS.index(d)] for d in dofs]
    inputs = [f"F{n}" for n in _numbers(dofs)]
    return coords, inputs, tuple(f"{k}{ij}" for k in "ab" for ij in _pairs(dofs))


class CumminsModel(NumericModel):
    """A ship-coupled model with radiation-memory states (module docstring).

    Build it with :func:`cummins_model`.  ``memory`` is the realisation;
    :attr:`memory_states` names the extra states (after ``[q, qd]``).
    """

    def __init__(self, metadata: ModelMetadata, functions: dict[str, ca.Function], *,
                 memory: RadiationMemory, memory_states: tuple[str, ...],
                 backend: str = "casadi-vm", vm: CumminsModel | None = None) -> None:
        super().__init__(metadata, self._no_build, functions=functions, backend=backend)
        self.memory = memory
        self.memory_states = memory_states
        self._vm = vm

    @staticmethod
    def _no_build(*args: Any) -> dict[str, Any]:
        raise InputError("a Cummins model cannot lock coordinates (its memory states follow "
                         "the ship's velocities); set the harvester's parameters instead")

    @property
    def n_x(self) -> int:
        return 2 * self.n_q + len(self.memory_states)

    @property
    def states(self) -> tuple[str, ...]:
        return self.coordinates + self.velocities + self.memory_states

    def traceable(self) -> CumminsModel:
        return self if self._vm is None else self._vm

    def compiled(self, *, cache_dir=None, compiler: str | None = None) -> CumminsModel:
        """A copy whose functions run as compiled C (falls back to the VM with a notice)."""

        vm = self.traceable()
        fns, backend = compile_functions(vm._fns, self.name, cache_dir=cache_dir,
                                         compiler=compiler)
        return CumminsModel(self.metadata, fns, memory=self.memory,
                            memory_states=self.memory_states, backend=backend, vm=vm)


def _fixed_values(memory: RadiationMemory | UnderwayMemory, fixed: tuple[str, ...],
                  dofs: tuple[str, ...]) -> dict[str, float]:
    out = {}
    damping = (memory.instantaneous_damping if isinstance(memory, UnderwayMemory)
               else memory.viscous_damping)
    for name in fixed:
        i, j = _entry(name[1:], dofs)
        mat = memory.added_mass_inf if name[0] == "a" else damping
        out[name] = float(mat[i, j])
    return out


def _viscous(memory: RadiationMemory | UnderwayMemory) -> np.ndarray:
    return (memory.memory if isinstance(memory, UnderwayMemory) else memory).viscous_damping


def cummins_model(base: NumericModel, memory: RadiationMemory | UnderwayMemory
                  ) -> CumminsModel:
    """Compose ``base`` (a ship-coupled model) with ``memory`` (module docstring).

    The defaults of ``m_ship``, ``I44``, ``I55``, ``c_ij`` and ``b44`` (viscous) come from
    the memory's hydrodynamic data, so the composed model is that data's ship.
    """
    if not isinstance(memory, (RadiationMemory, UnderwayMemory)):
        raise InputError(f"memory must be a RadiationMemory or UnderwayMemory, got "
                         f"{type(memory).__name__}")
    under_way = isinstance(memory, UnderwayMemory)
    m = base.traceable()
    hydro = memory.hydrodynamics
    dofs = tuple(hydro.dofs)
    coords, wave_inputs, fixed_names = _layout(dofs)
    missing = [c for c in coords if c not in m.coordinates] + \
        [u for u in wave_inputs if u not in m.inputs] + \
        [p for p in (*fixed_names, "b44") if p not in m.parameters]
    if "roll" not in dofs:
        missing.append("roll in the memory's DOFs")
    if missing:
        raise InputError(f"model {m.name!r} is not a ship-coupled model of the memory's DOFs "
                         f"{dofs!r}: it lacks {missing}")
    fixed = _fixed_values(memory, fixed_names, dofs)
    r = dofs.index("roll")
    defaults = {n: float(hydro.inertia[k, k]) for n, k in _inertia_names(dofs)}
    defaults["b44"] = float(_viscous(memory)[r, r])
    for n in _c_pairs(dofs):
        defaults[f"c{n}"] = float(hydro.restoring[_entry(n, dofs)])
    specs = [replace(s, default=defaults[s.name]) if s.name in defaults else s
             for s in m.metadata.parameters if s.name not in fixed_names]
    specs = [replace(s, description="viscous roll damping only (radiation is in the memory)")
             if s.name == "b44" else s for s in specs]
    names = [s.name for s in specs]
    outputs = tuple(m.metadata.outputs) + (SignalSpec(
        "P_radiated", "W", "power into the radiation memory force mu . q_ship_dot"),)
    if under_way:
        outputs += (SignalSpec("P_speed", "W", "part of P_radiated from the forward-speed "
                               "memory terms and restoring (not passive)"),)
    meta = replace(m.metadata, name=f"{m.name}_cummins",
                   description=f"{m.metadata.description}; Cummins radiation memory "
                               f"({memory.order} states)",
                   parameters=tuple(specs), outputs=outputs,
                   notes=tuple(m.metadata.notes) + (
                       "Cummins form: a_ij = A-infinity, b_ij = viscous only; radiation "
                       "memory states in the state vector.",) + ((
                       f"Under way at U = {memory.speed:g} m/s: b35 = -b53 = U A33-infinity, "
                       "the STF speed memory (heave kernel driven by pitch and heave "
                       "displacement) and C55 - U^2 A33-infinity with the memory forces"
                       + ("; sway-yaw likewise (b26 = -b62 = -U A22-infinity, sway and "
                          "sway-roll kernels driven by yaw, sway and roll displacement, C66 "
                          "- U^2 A22-infinity)." if "yaw" in dofs and "sway" in dofs
                          else "."),)
                       if under_way else ()))
    # same transfer function, fewer operations; under way the inputs are [qd; q] (ship)
    ar, br, cr = memory.matrices() if under_way else modal_matrices(memory)
    n, nr, nd = m.n_q, memory.order, len(dofs)
    x = ca.SX.sym("x", 2 * n + nr)
    u = ca.SX.sym("u", m.n_u)
    p = ca.SX.sym("p", len(specs))
    # the base model's parameter vector: ours in order, the fixed ones as constants
    given = {nm: p[k] for k, nm in enumerate(names)}
    pb = ca.vertcat(*[given[s] if s in given else fixed[s] for s in m.parameters])
    iq = [m.coordinates.index(c) for c in coords]
    iu = [m.inputs.index(c) for c in wave_inputs]
    xm, zr = x[:2 * n], x[2 * n:]
    qd_ship = ca.vertcat(*[x[n + i] for i in iq])
    mu = ca.mtimes(ca.DM(cr), zr) if nr else ca.SX.zeros(nd, 1)
    if under_way:  # the speed-dependent restoring -U^2 A33inf in pitch, with the memory
        mu = mu + ca.mtimes(ca.DM(memory.restoring_increment),
                            ca.vertcat(*[x[i] for i in iq]))
    ub = ca.vertcat(*[u[k] - mu[iu.index(k)] if k in iu else u[k] for k in range(m.n_u)])
    f_wave = ca.vertcat(*[u[k] for k in iu])
    drive = ca.vertcat(qd_ship, *[x[i] for i in iq]) if under_way else qd_ship
    zdot = ca.mtimes(ca.DM(ar), zr) + ca.mtimes(ca.DM(br), drive) if nr else ca.SX(0, 1)
    xdot = ca.vertcat(m.ode(xm, ub, pb), zdot)
    y = m.output(xm, ub, pb)
    ylist = [y[k] for k in range(y.size1())]
    p_rad = ca.dot(mu, qd_ship)
    if "P_wave" in m.outputs:
        ylist[m.outputs.index("P_wave")] = ca.dot(f_wave, qd_ship)
    extra = []
    if under_way:  # the speed part: memory forces of the speed states + the restoring
        n0 = memory.memory.order
        mu_speed = ca.mtimes(ca.DM(cr[:, n0:]), zr[n0:]) + ca.mtimes(
            ca.DM(memory.restoring_increment), ca.vertcat(*[x[i] for i in iq]))
        extra = [ca.dot(mu_speed, qd_ship)]
    yv = ca.vertcat(*ylist, p_rad, *extra)
    T, V = m.energy(xm, ub, pb)
    xup, io = [x, u, p], ["x", "u", "p"]
    fns = {
        "ode": ca.Function("ode", xup, [xdot], io, ["xdot"]),
        "mass_matrix": ca.Function("mass_matrix", xup, [m.mass_matrix(xm, ub, pb)], io, ["M"]),
        "forcing": ca.Function("forcing", xup, [m.forcing(xm, ub, pb)], io, ["f"]),
        "energy": ca.Function("energy", xup, [T, V], io, ["kinetic", "potential"]),
        "output": ca.Function("output", xup, [yv], io, ["y"]),
        "jac_x": ca.Function("jac_x", xup, [ca.jacobian(xdot, x)], io, ["A"]),
        "jac_u": ca.Function("jac_u", xup, [ca.jacobian(xdot, u)], io, ["B"]),
        "singularity": ca.Function("singularity", xup, [m.singularity(xm, ub, pb)], io,
                                   ["margin"]),
        "constraint": ca.Function("constraint", [p], [m.constraint(pb)], ["p"], ["g"]),
    }
    return CumminsModel(meta, fns, memory=memory, memory_states=memory.state_names)


def memory_impedance(memory: RadiationMemory, omega: float) -> np.ndarray:
    """``-ω² (M + A∞) + iω (B_v + K̂(ω)) + C`` of the realised model at ``omega`` [rad/s]."""
    h = memory.hydrodynamics
    K = memory.frequency_response([omega])[0]
    return (-(omega**2) * (h.inertia + memory.added_mass_inf)
            + 1j * omega * (memory.viscous_damping + K) + h.restoring)
