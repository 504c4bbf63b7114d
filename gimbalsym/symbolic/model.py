"""A model definition: equations of motion plus everything a user needs to run them.

:class:`ModelDefinition` bundles the :class:`~.eom.EquationsOfMotion` with
parameter specifications (units, defaults, valid ranges), input and output
signals, parameter relations that must hold and the expressions that must stay
away from zero (singularities of the coordinates).  :func:`build_model` assembles
one from a derivation, including the power outputs of its force elements.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import sympy as sp

from ..roles import ModelRoles
from ..specs import ParameterSpec, SignalSpec
from .checks import check_parameter_names
from .eom import EquationsOfMotion
from .forces import INPUT, PTO, SPRING, ForceElement
from .roles import elements_for_roles, roles_from_forces
from .simplify import simplify_expression


@dataclass(frozen=True)
class Output:
    """A named output expression (may contain accelerations) with unit."""

    spec: SignalSpec
    expression: sp.Expr


@dataclass(frozen=True)
class Constraint:
    """A parameter relation ``expression(p) >= 0`` with its explanation."""

    description: str
    expression: sp.Expr


@dataclass(frozen=True)
class Singularity:
    """An expression of ``q`` (and ``p``) whose zero makes the equations singular."""

    description: str
    expression: sp.Expr


@dataclass(frozen=True)
class ModelDefinition:
    """Everything needed to generate a numeric model (immutable).

    Attributes
    ----------
    name, description
        Identifier and one-line description.
    eom
        The equations of motion.
    parameters
        One :class:`~gimbalsym.specs.ParameterSpec` per ``eom.parameters``, same order.
    inputs
        One :class:`~gimbalsym.specs.SignalSpec` per ``eom.inputs``, same order.
    outputs, constraints, singularities
        See :class:`Output`, :class:`Constraint`, :class:`Singularity`.
    references
        Thesis equations reproduced (free text).
    roles
        What the coordinates, inputs and parameters are (PTO joints, base motions,
        input forces, friction): :class:`~gimbalsym.roles.ModelRoles`, read by every
        tool instead of the names.
    """

    name: str
    description: str
    eom: EquationsOfMotion
    parameters: tuple[ParameterSpec, ...]
    inputs: tuple[SignalSpec, ...]
    outputs: tuple[Output, ...] = ()
    constraints: tuple[Constraint, ...] = ()
    singularities: tuple[Singularity, ...] = ()
    references: str = ""
    notes: tuple[str, ...] = field(default_factory=tuple)
    roles: ModelRoles = field(default_factory=ModelRoles)

    def __post_init__(self) -> None:
        if not self.name.isidentifier():
            raise ValueError(f"model name {self.name!r} must be a Python identifier")
        got = [s.name for s in self.parameters]
        want = [p.name for p in self.eom.parameters]
        if got != want:
            raise ValueError(
                f"model {self.name!r}: parameter specs {got} do not match the equations' "
                f"parameters {want}"
            )
        got_u = [s.name for s in self.inputs]
        want_u = [u.name for u in self.eom.inputs]
        if got_u != want_u:
            raise ValueError(
                f"model {self.name!r}: input specs {got_u} do not match inputs {want_u}"
            )
        allowed = set(self.eom.state) | set(self.eom.accelerations) | set(self.eom.inputs)
        allowed |= set(self.eom.parameters)
        for o in self.outputs:
            extra = o.expression.free_symbols - allowed
            if extra:
                raise ValueError(f"output {o.spec.name!r} uses unknown symbols {extra}")
        self.roles.check(model=self.name, coordinates=[q.name for q in self.eom.coordinates],
                         inputs=got_u, parameters=got)


def _coordinate_name(eom: EquationsOfMotion, coordinate: sp.Expr) -> str:
    return eom.plain(coordinate).name


def force_outputs(eom: EquationsOfMotion, forces: Sequence[ForceElement]) -> list[Output]:
    """Per-axis and total power outputs of the force elements.

    ``tau_pto_<q>`` (PTO torque on the joint), ``P_pto_<q>`` (mechanical PTO
    power), ``P_elec_<q>``/``P_load_<q>`` (electrical, generators only),
    ``P_friction_<q>`` (friction dissipation), their totals, and ``P_base`` (power
    delivered by the prescribed base motion, the input forces'
    :class:`~.forces.InputForce` work ``u qd`` and any applied loads) when the model has
    any of them.
    """
    t = eom.time
    per: dict[str, dict[str, sp.Expr]] = {}
    input_work = sp.S.Zero
    for f in forces:
        if f.category == INPUT:
            input_work += -f.absorbed_power(t)
            continue
        if f.category == SPRING:  # conservative: its energy is part of V
            continue
        q = _coordinate_name(eom, f.coordinate)
        d = per.setdefault(q, {})
        kind = "pto" if f.category == PTO else "friction"
        d[f"P_{kind}"] = d.get(f"P_{kind}", 0) + f.absorbed_power(t)
        if kind == "pto":
            d["tau_pto"] = d.get("tau_pto", 0) + f.generalised_force(t)
        for k, v in f.electrical_outputs(t).items():
            d[k] = d.get(k, 0) + v
    meta = {
        "tau_pto": ("N*m", "PTO torque acting on the joint"),
        "P_pto": ("W", "mechanical power absorbed by the PTO"),
        "P_elec": ("W", "electrical power generated (copper loss + load)"),
        "P_load": ("W", "electrical power delivered to the load resistance"),
        "P_friction": ("W", "power dissipated by joint friction"),
    }
    outs: list[Output] = []
    totals: dict[str, sp.Expr] = {}
    for q in [c.name for c in eom.coordinates]:
        for key in meta:
            if key in per.get(q, {}):
                expr = simplify_expression(eom.plain(per[q][key]))
                unit, desc = meta[key]
                outs.append(Output(SignalSpec(f"{key}_{q}", unit, f"{desc} ({q})"), expr))
                if key != "tau_pto":
                    totals[key] = totals.get(key, 0) + expr
    for key, expr in totals.items():
        unit, desc = meta[key]
        outs.append(Output(SignalSpec(key, unit, f"{desc} (all joints)"), expr))
    # Applied loads (derive(loads=...)) are inputs of work too: the audit counts them here.
    loads = [o[3] for o in eom.extra_outputs if o[0] == "P_loads"]
    if eom.input_power != 0 or input_work != 0 or loads:
        what = ("the prescribed motion"
                + (" and the input forces" if input_work != 0 else "")
                + (" and the applied loads (P_loads)" if loads else ""))
        outs.append(
            Output(SignalSpec("P_base", "W", f"power delivered by {what}"),
                   eom.input_power + simplify_expression(eom.plain(input_work)) + sum(loads))
        )
    return outs


def build_model(
    *,
    name: str,
    description: str,
    eom: EquationsOfMotion,
    parameters: Mapping[str, ParameterSpec],
    inputs: Mapping[str, SignalSpec] | None = None,
    forces: Sequence[ForceElement] = (),
    outputs: Sequence[Output] = (),
    constraints: Sequence[Constraint] = (),
    singularities: Sequence[Singularity] = (),
    references: str = "",
    notes: Sequence[str] = (),
    keep_parameters: Sequence[str] = (),
    roles: ModelRoles | None = None,
) -> ModelDefinition:
    """Assemble a :class:`ModelDefinition`, ordering specs as the equations need them.

    ``forces`` are the force elements whose power outputs and roles the model gets
    (``tau_pto_<q>``, ``P_pto``, ``P_friction``, input-force work in ``P_base``; see
    :func:`force_outputs` and :func:`~.roles.roles_from_forces`); ``roles`` adds or
    overrides roles explicitly (e.g. a PTO whose damping is written as a raw force).

    ``parameters`` needs one spec per parameter of the equations, and a spec for a
    symbol the equations do not use (for instance a locked joint's damping) is an error
    unless named in ``keep_parameters`` (parameters that describe the model but do not
    enter its dynamics, e.g. an inertia component about an axis the body never turns
    about): the rule of :func:`~.checks.check_parameter_names`, shared with
    :func:`gimbalsym.generate`.
    """
    # Parameters that only appear in constraints/outputs (e.g. inertia components that do
    # not enter the dynamics) still belong to the model's parameter vector.
    extra = set()
    for e in [*(c.expression for c in constraints), *(o.expression for o in outputs),
              *(s.expression for s in singularities)]:
        extra |= {x for x in e.free_symbols if x.name in parameters}
    extra |= {sp.Symbol(n, real=True) for n in keep_parameters}
    extra -= set(eom.parameters)
    if extra:
        eom = replace(eom, parameters=tuple(sorted({*eom.parameters, *extra},
                                                   key=lambda x: x.name)))
    check_parameter_names(name, [p.name for p in eom.parameters], parameters)  # one rule
    inputs = dict(inputs or {})
    missing_u = [u.name for u in eom.inputs if u.name not in inputs]
    if missing_u:
        raise ValueError(f"model {name!r}: no input spec for {missing_u}")
    if roles is not None:  # declared roles of raw forces get their power outputs too
        forces = (*forces, *elements_for_roles(eom, roles, forces))
    derived = roles_from_forces(eom, forces)
    return ModelDefinition(
        name=name,
        description=description,
        eom=eom,
        parameters=tuple(parameters[p.name] for p in eom.parameters),
        inputs=tuple(inputs[u.name] for u in eom.inputs),
        outputs=tuple(force_outputs(eom, forces)) + tuple(outputs) + tuple(
            Output(SignalSpec(nm, unit, desc), e) for nm, unit, desc, e in eom.extra_outputs),
        constraints=tuple(constraints),
        singularities=tuple(singularities),
        references=references,
        notes=tuple(notes),
        roles=derived if roles is None else derived.merged(roles),
    )


def pivot_inputs(names: Sequence[str] = ("X_p", "Y_p", "Z_p")) -> dict[str, SignalSpec]:
    """Input specs for prescribed pivot translations with their derivatives."""
    out = {}
    for n in names:
        axis = n[0].lower()
        out[n] = SignalSpec(n, "m", f"pivot displacement along {axis}_p")
        out[n + "_dot"] = SignalSpec(n + "_dot", "m/s", f"pivot velocity along {axis}_p")
        out[n + "_ddot"] = SignalSpec(n + "_ddot", "m/s^2", f"pivot acceleration along {axis}_p")
    return out
