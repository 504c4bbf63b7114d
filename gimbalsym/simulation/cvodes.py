"""Adaptive integration with CVODES, output on a fixed grid.

Two linear multistep families (:data:`MULTISTEP`): ``"bdf"`` (backward differentiation,
orders 1-5, stiff: the default, for the Coulomb friction's steep ``tanh``) and
``"adams"`` (Adams-Moulton, orders 1-12, non-stiff: fewer right-hand sides on a smooth
model).  Both use Newton iteration on the dense Jacobian.
"""

from __future__ import annotations

import re

import casadi as ca
import numpy as np

from ..errors import IntegrationError
from ..excitation import Excitation
from .steps import _diagnosis, _n_steps, _raise_if_nonfinite, _state_text
from .system import System
from .trajectory import Simulation

MULTISTEP = ("bdf", "adams")
"""CVODES's linear multistep methods (``linear_multistep_method``)."""


def _cvodes(system: System, excitation: Excitation, *, duration: float, p: np.ndarray,
            x0, dt: float, rtol: float, atol: float, max_steps: int, chunk: float,
            multistep: str = "bdf") -> Simulation:
    rhs_t = system.rhs_of_time(excitation)
    z = ca.SX.sym("z", system.n_z)
    tau = ca.SX.sym("t")
    th = ca.SX.sym("theta", excitation.theta.size)
    pp = ca.SX.sym("p", system.model.n_p)
    t_off = ca.SX.sym("t_off")
    ode = rhs_t(z, tau + t_off, th, pp)
    n_steps = _n_steps(duration, dt)
    per_chunk = max(1, min(n_steps, round(chunk / dt)))
    grid = np.arange(1, per_chunk + 1) * dt
    opts = {"reltol": rtol, "abstol": atol, "max_num_steps": int(max_steps),
            "linear_multistep_method": multistep, "nonlinear_solver_iteration": "newton"}
    dae = {"x": z, "t": tau, "p": ca.vertcat(th, pp, t_off), "ode": ode}
    F = ca.integrator("F", "cvodes", dae, 0.0, grid, opts)
    zk = system.initial_state(x0)
    zs = [zk[None, :]]
    done = 0
    theta = excitation.theta
    while done < n_steps:
        k = min(per_chunk, n_steps - done)
        t0 = done * dt
        try:
            res = F(x0=zk, p=np.concatenate([theta, p, [t0]]))
        except RuntimeError as exc:
            msg = " ".join(str(exc).split())
            code = re.search(r'CVode returned "([^"]+)"', msg)
            at = f"CVode returned {code.group(1)}" if code else msg[-300:]
            # locate the failing output step: re-integrate the chunk one step at a time
            F1 = ca.integrator("F1", "cvodes", dae, 0.0, [dt], opts)
            t_ok, z_ok = t0, zk
            for j in range(k):
                try:
                    z_next = np.asarray(F1(x0=z_ok, p=np.concatenate(
                        [theta, p, [t0 + j * dt]]))["xf"]).ravel()
                except RuntimeError:
                    break
                t_ok, z_ok = t0 + (j + 1) * dt, z_next
            x_k = z_ok[: system.n_x]
            raise IntegrationError(
                f"CVODES failed for {system.name} between t = {t_ok:.6g} s and "
                f"t = {t_ok + dt:.6g} s, from state {_state_text(system, x_k)}: {at.strip()}"
                f"{_diagnosis(system, excitation, t_ok, x_k, p)}") from None
        block = np.asarray(res["xf"]).T[:k]
        zs.append(block)
        zk = block[-1]
        done += k
    t = np.arange(n_steps + 1) * dt
    zz = np.concatenate(zs, axis=0)
    _raise_if_nonfinite(system, excitation, t, zz, p, "CVODES")
    return Simulation(system, excitation, t, zz, p, "cvodes",
                      {"dt": dt, "rtol": rtol, "atol": atol, "max_steps": max_steps,
                       "multistep": multistep})


