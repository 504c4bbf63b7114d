"""The Chapter 6 experiment's models and configurations (thesis Section 6.2.4).

Models (``--model``)
    ``ship_gimbal_2dof``  the thesis's coupled model (two-way, Section 6.1);
    ``ship_full_gimbal``  ship + gimbal bodies in one Lagrangian (two-way);
    ``gimbal_2dof``, ``full_gimbal``  the pendulum alone, driven by the bare hull's RAO
    motion (:class:`~gimbalsym.excitation.ship.ShipMotionExcitation`, one-way coupling).

Configurations (``--config``)
    ``bare``        bare hull (``ship_3dof`` for the full model; the thesis model with the
                    pendulum locked and massless, i.e. eqs 6.1-6.3 without feedback);
    ``locked``      pendulum locked (a rigid mass on the ship);
    ``free``        pendulum free, without PTO units (Table 5.1 friction);
    ``pto``         with PTO units, the energy-consistent generator: one generator per axis
                    shorted through ``R_t`` (``n_gen = 1``, ``R_load = 0``), power
                    ``P_elec`` extracted from the motion;
    ``pto_thesis``  with PTO units as the thesis simulated them: with-PTO Coulomb torques
                    only (``n_gen = 0``), power read afterwards from the speed,
                    ``(k_e N qd)^2 / R_t`` (eqs 5.18-5.19), never extracted.

One-way coupling has no ``bare``/``locked`` runs: its ship motion *is* the bare hull's.

A user model (``--model path/to/file.py:FUNCTION`` or an entry point) that puts its own
harvesters on the catalogue's ship - ``compose(catalogue_ship("ship_3dof"), [Mount(...)])``,
docs/composition.md - runs two-way in :data:`USER_CONFIGURATIONS`: ``free`` (the model as
it is defined, its PTOs harvesting: power ``mean_P_pto``/``mean_P_elec`` of its own
outputs) and ``locked`` (every harvester coordinate locked).  Its ship is read by the
compose convention (:func:`user_spec`): the ship's coordinates :data:`SHIP`, its wave-force
inputs ``F3, F4, F5`` and the catalogue ship's parameters, not the catalogue model's name.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..dofs import HULL_COORDINATES, SHIP_COORDINATES
from ..errors import InputError
from ..excitation.waves import WAVE_FORCE_CHANNELS
from ..numeric.loader import load_model
from ..prototype import full_gimbal_parameters, gimbal_2dof_parameters
from ..roles import model_roles
from ..user_models import is_user_model, portable_reference

__all__ = ["CONFIGURATIONS", "MODELS", "PENDULUM", "SHIP", "SIX_DOF_MODELS",
           "USER_CONFIGURATIONS", "RunSpec",
           "check_combination", "run_spec", "ship_model_problem", "user_spec"]

MODELS: tuple[str, ...] = ("ship_gimbal_2dof", "ship_full_gimbal", "gimbal_2dof", "full_gimbal")
"""Two-way coupled models, then the one-way (pendulum-only) ones."""

ONE_WAY: tuple[str, ...] = ("gimbal_2dof", "full_gimbal")

CONFIGURATIONS: tuple[str, ...] = ("bare", "locked", "free", "pto", "pto_thesis")

SHIP: tuple[str, str, str] = SHIP_COORDINATES
PENDULUM: tuple[str, str] = ("theta_p", "phi_p")

USER_CONFIGURATIONS: tuple[str, ...] = ("free", "locked")
"""Configurations of a user's ship-coupled model (the others set the thesis prototype's
Table 5.1 values and generators, which a user model does not have)."""

SHIP_MODEL = "ship_3dof"
"""The catalogue ship whose coordinates, wave inputs and parameters a user's ship-coupled
model carries (``compose(catalogue_ship("ship_3dof"), ...)``)."""

#: Scale of the thesis model's "massless" pendulum (its reaction ~1e-9 of the real one).
MASSLESS = 1e-9
_MASS_LIKE = ("m_theta_p", "I_theta_p", "tau_c_theta_p", "m_phi_p", "I_phi_p", "tau_c_phi_p")


SIX_DOF_MODELS: tuple[str, ...] = ("ship_full_gimbal_6dof",)
"""Two-way models of the ship free in six DOFs (:mod:`.ship_dofs`: the DOFs outside the
settings' set are locked); ``bare`` runs ``ship_6dof``.  Not part of the Chapter 6 grid."""

_BARE = {"ship_full_gimbal": "ship_3dof", "ship_full_gimbal_6dof": "ship_6dof"}


def _is_user(model: str) -> bool:
    return is_user_model(model)


def check_combination(model: str, config: str) -> None:
    """``InputError`` naming the valid models/configurations (one line)."""
    if model not in MODELS and model not in SIX_DOF_MODELS and _is_user(model):
        user_spec(model, config)
        return
    if model not in MODELS and model not in SIX_DOF_MODELS:
        raise InputError(f"model = {model!r} is not a Chapter 6 model; valid models are "
                         f"{', '.join(MODELS)}, or a user model path/to/file.py:FUNCTION "
                         f"composed on the catalogue ship (docs/composition.md)")
    if config not in CONFIGURATIONS:
        raise InputError(f"config = {config!r} is not a Chapter 6 configuration; valid "
                         f"configurations are {', '.join(CONFIGURATIONS)}")
    if model in ONE_WAY and config in ("bare", "locked"):
        raise InputError(f"config = {config!r} needs a two-way model; one-way coupling "
                         f"({model}) runs the configurations free, pto, pto_thesis")


@dataclass(frozen=True)
class RunSpec:
    """What a (model, configuration) pair runs.

    Attributes
    ----------
    catalogue
        Catalogue model actually integrated.
    locked
        Locked coordinates.
    parameters
        Pendulum/PTO parameter overrides (hydrodynamics are set per frequency).
    one_way
        Driven by the bare hull's RAO motion instead of wave forces.
    pto_reading
        ``"connected"``, ``"thesis"``, ``"model"`` (a user model's own PTO outputs) or
        ``""`` (no PTO).
    """

    model: str
    config: str
    catalogue: str
    locked: tuple[str, ...]
    parameters: dict[str, float]
    one_way: bool
    pto_reading: str

    @property
    def description(self) -> str:
        how = "one-way (bare-hull RAO motion)" if self.one_way else "two-way"
        return f"{self.model} ({how}), configuration {self.config}"


def _pendulum_parameters(catalogue: str, *, pto: bool) -> dict[str, float]:
    if catalogue in ("ship_gimbal_2dof", "gimbal_2dof"):
        return dict(gimbal_2dof_parameters(pto=pto))

    names = load_model(catalogue).parameters
    # full_gimbal's bodies (CG offsets, products of inertia) carry over by name
    return {k: v for k, v in full_gimbal_parameters(pto=pto).items()
            if k in names or v != 0.0}


def ship_model_problem(model: Any) -> str | None:
    """What a numeric model lacks to run as a ship-coupled model (``None``: nothing).

    The compose convention of :data:`SHIP_MODEL`: the ship's coordinates :data:`SHIP`,
    its wave-force inputs (and no other inputs) and the catalogue ship's parameters
    (mass data, hydrostatics, added mass and damping the wave excitation sets per
    frequency).
    """
    missing = [q for q in SHIP if q not in model.coordinates]
    if missing:
        return (f"the ship coordinates {', '.join(missing)} (it has "
                f"{', '.join(model.coordinates)})")
    if tuple(model.inputs) != tuple(WAVE_FORCE_CHANNELS):
        return (f"the ship's wave-force inputs exactly ({', '.join(WAVE_FORCE_CHANNELS)}; "
                f"it has {', '.join(model.inputs) or 'none'})")
    need = [n for n in load_model(SHIP_MODEL).parameters if n not in model.parameters]
    if need:
        return f"the ship parameters {', '.join(need)}"
    return None


def user_spec(model: str, config: str) -> RunSpec:
    """The :class:`RunSpec` of user model ``model`` in ``config`` (:data:`USER_CONFIGURATIONS`).

    Raises
    ------
    InputError
        ``config`` is not one of them, or the model is not a ship-coupled model by the
        compose convention (:func:`ship_model_problem`): one line naming what is missing.
    """
    m = load_model(model)
    problem = ship_model_problem(m)
    if problem is not None:
        raise InputError(
            f"model {m.name!r} ({model}) is not a ship-coupled model: it lacks {problem}; "
            f"put your harvester on the catalogue ship with gimbalsym.symbolic.compose("
            f"catalogue_ship({SHIP_MODEL!r}), [Mount(...)]) (docs/composition.md), or run a "
            f"base-driven model with `gimbalsym simulate`/`sweep`")
    if config not in USER_CONFIGURATIONS:
        raise InputError(
            f"config = {config!r} sets the thesis prototype's Table 5.1 values and "
            f"generators; user model {m.name!r} runs the configurations "
            f"{', '.join(USER_CONFIGURATIONS)} (its own PTO harvests in free; --set changes "
            f"its parameters)")
    harvester = tuple(q for q in m.coordinates if q not in HULL_COORDINATES)
    locked = harvester if config == "locked" else ()
    reading = "model" if config == "free" and model_roles(m).pto else ""
    return RunSpec(m.name, config, portable_reference(model), locked, {}, False, reading)


def run_spec(model: str, config: str) -> RunSpec:
    """The :class:`RunSpec` of ``model`` in ``config`` (module docstring)."""
    if model not in MODELS and model not in SIX_DOF_MODELS and _is_user(model):
        return user_spec(model, config)
    check_combination(model, config)
    one_way = model in ONE_WAY
    if config == "bare":
        if model in _BARE:
            return RunSpec(model, config, _BARE[model], (), {}, False, "")
        params = {k: v * MASSLESS for k, v in
                  _pendulum_parameters(model, pto=False).items() if k in _MASS_LIKE}
        return RunSpec(model, config, model, PENDULUM, params, False, "")
    if config == "locked":
        return RunSpec(model, config, model, PENDULUM, {}, False, "")
    pto = config.startswith("pto")
    params = _pendulum_parameters(model, pto=pto)
    reading = ""
    if config == "pto":
        params |= {"n_gen_theta_p": 1.0, "n_gen_phi_p": 1.0, "R_load_theta_p": 0.0,
                   "R_load_phi_p": 0.0}
        reading = "connected"
    elif config == "pto_thesis":
        params |= {"n_gen_theta_p": 0.0, "n_gen_phi_p": 0.0}
        reading = "thesis"
    return RunSpec(model, config, model, (), params, one_way, reading)
