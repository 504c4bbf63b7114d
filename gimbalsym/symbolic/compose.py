"""Harvesters on a ship in ONE Lagrangian: any pendulum at any pivot, several per ship.

A **harvester** describes itself by a function that builds its bodies on a given pivot
frame (:class:`Harvester`): the frame carries the pivot's exact motion - the ship's
heave, roll and pitch seen at a point fixed in the ship - so the harvester's joint axes
turn with the ship and its angles are relative to it.  A **ship** is a rigid body with
its added mass, hydrostatics and hydrodynamic forces (:class:`ShipParts`;
:func:`gimbalsym.composition.catalogue_ship` gives ``ship_3dof``'s).  :func:`compose`
puts harvesters on the ship at pivots ``(x, y, z)`` [m] (ship axes, from the ship's
reference point O) and derives one Lagrangian ``L = sum_b T_b + T_add - V``: the pivot
forces and moments on the ship come out of it exactly (no feedback-moment approximation).

Every weight once (the convention of ``ship_full_gimbal``): the ship's mass, inertia and
hydrostatics are those of the *complete* ship with every harvester locked at rest, so
the hull is that ship minus the harvester bodies frozen at rest::

    T_hull = T(complete ship) - sum_b T(b frozen on the ship)
    V_hull = V(complete ship) - sum_b V(b frozen on the ship)

and the real bodies are added with their exact kinematics and gravity.  With every
harvester locked at rest the frozen and the real bodies cancel and the model is the
bare ship.

Several harvesters on one ship are name-spaced by their mount's ``label``: the
coordinates and parameters of a harvester mounted as ``label="fore"`` get the suffix
``_fore`` (``theta_p_fore``, ``m_p_fore``, pivot ``x_pp_fore`` ...); shared parameters
(gravity ``g`` by default) are not renamed.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace

import sympy as sp

from ..errors import InputError
from ..specs import ParameterSpec, SignalSpec
from ..validation import check_number
from .bodies import Frame, RigidBody
from .eom import derive
from .forces import ForceElement
from .model import (
    Constraint,
    ModelDefinition,
    Output,
    Singularity,
    build_model,
    pivot_inputs,
)
from .namespace import function_name, map_body, map_fields, renamer, rest_map
from .tmt import RigidBodyLagrangian

_AXES = "xyz"
_LABEL = re.compile(r"^[A-Za-z0-9_]*$")


@dataclass(frozen=True)
class HarvesterParts:
    """A harvester built on one pivot frame (what :attr:`Harvester.build` returns).

    Attributes
    ----------
    coordinates
        The harvester's generalised coordinates, functions of the pivot frame's time.
    bodies
        Its rigid bodies (:class:`~.bodies.RigidBody`, point masses included), attached to
        frames built from the pivot frame.  Their gravity is added by :func:`compose`.
    parameters
        Parameter name -> :class:`~gimbalsym.specs.ParameterSpec` of every symbol the
        harvester uses (specs of symbols that do not enter are ignored).
    forces
        Force elements on its coordinates (joint friction, PTOs, generators ...).
    kinetic_energy, potential_energy
        Further energies [J] beyond the bodies' (a spring's potential ...).
    constraints, outputs, singularities
        Parameter relations, output expressions (in time functions or plain symbols) and
        expressions of the coordinates whose zero makes the equations singular.
    rest
        Coordinate -> value [rad or m] of the configuration at rest (the one in which the
        complete ship's mass data include it); coordinates not given rest at 0.
    shared
        Parameter names that stay un-name-spaced on a ship with several harvesters.
    keep_parameters
        Parameters that describe the harvester but may not enter the dynamics.
    """

    coordinates: tuple[sp.Expr, ...]
    bodies: tuple[RigidBody, ...]
    parameters: Mapping[str, ParameterSpec]
    forces: tuple[ForceElement, ...] = ()
    kinetic_energy: sp.Expr = sp.S.Zero
    potential_energy: sp.Expr = sp.S.Zero
    constraints: tuple[Constraint, ...] = ()
    outputs: tuple[Output, ...] = ()
    singularities: tuple[Singularity, ...] = ()
    rest: Mapping[sp.Expr, float] = field(default_factory=dict)
    shared: tuple[str, ...] = ("g",)
    keep_parameters: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        for name in ("coordinates", "bodies", "forces", "constraints", "outputs",
                     "singularities", "shared", "keep_parameters"):
            object.__setattr__(self, name, tuple(getattr(self, name)))


@dataclass(frozen=True)
class Harvester:
    """A pendulum harvester that can be put on any base.

    Attributes
    ----------
    name
        Label used in messages.
    build
        ``build(pivot) -> HarvesterParts``: the harvester's bodies on the pivot frame
        ``pivot`` (:class:`~.bodies.Frame`, its joint axes the frame's axes).  Build the
        joint frames from it (``pivot.rotated("x", phi)`` ...) and use ``pivot.time`` for
        the coordinates.
    """

    name: str
    build: Callable[[Frame], HarvesterParts]


@dataclass(frozen=True)
class Mount:
    """A harvester at a pivot of the ship.

    Attributes
    ----------
    harvester
        The :class:`Harvester`.
    pivot
        ``(x, y, z)`` [m]: the pivot from the ship's reference point, ship axes; the
        defaults of the pivot parameters ``x_pp``, ``y_pp``, ``z_pp`` (+ suffix).
    label
        Name-space of this mount: ``""`` keeps the harvester's names, ``"fore"`` appends
        ``_fore`` to its coordinates and parameters.
    """

    harvester: Harvester
    pivot: tuple[float, float, float]
    label: str = ""

    @property
    def suffix(self) -> str:
        return f"_{self.label}" if self.label else ""


@dataclass(frozen=True)
class ShipParts:
    """A ship that harvesters can be put on.

    Attributes
    ----------
    name
        Label used in messages and model descriptions.
    coordinates
        The ship's generalised coordinates (functions of time).
    frame
        Ship axes at the reference point O, moving with the coordinates; pivots are given
        from O in these axes.
    bodies
        The complete rigid ship with every harvester locked at rest (mass, CG, inertia).
    parameters, inputs, input_specs
        Parameter specs, input symbols (wave forces ...) and their signal specs.
    forces
        Hydrodynamic and other generalised forces on the ship coordinates.
    kinetic_energy, potential_energy
        Added-mass energy and hydrostatic (buoyancy) potential [J].
    outputs, constraints
        Power outputs (expressions in time functions or plain symbols) and relations.
    extent
        ``((x_lo, x_hi), (y_lo, y_hi), (z_lo, z_hi))`` [m] from O, ship axes: where a
        pivot may be.
    gravity
        The gravitational acceleration symbol [m/s^2] (world ``-z``).
    """

    name: str
    coordinates: tuple[sp.Expr, ...]
    frame: Frame
    bodies: tuple[RigidBody, ...]
    parameters: Mapping[str, ParameterSpec]
    inputs: tuple[sp.Expr, ...]
    input_specs: Mapping[str, SignalSpec]
    forces: tuple[ForceElement, ...] = ()
    kinetic_energy: sp.Expr = sp.S.Zero
    potential_energy: sp.Expr = sp.S.Zero
    outputs: tuple[Output, ...] = ()
    constraints: tuple[Constraint, ...] = ()
    extent: tuple[tuple[float, float], ...] = ((-math.inf, math.inf),) * 3
    gravity: sp.Symbol = sp.Symbol("g", real=True)


# -- one mount ---------------------------------------------------------------------------
@dataclass(frozen=True)
class _Placed:
    """A harvester built and name-spaced on its pivot."""

    label: str
    coordinates: tuple[sp.Expr, ...]
    bodies: tuple[RigidBody, ...]
    frozen: tuple[RigidBody, ...]
    forces: tuple[ForceElement, ...]
    kinetic_energy: sp.Expr
    potential_energy: sp.Expr
    parameters: dict[str, ParameterSpec]
    constraints: tuple[Constraint, ...]
    outputs: tuple[Output, ...]
    singularities: tuple[Singularity, ...]
    rest: dict
    keep: tuple[str, ...]
    own: frozenset[str]


def _where(mount: Mount, k: int) -> str:
    lab = f" (label {mount.label!r})" if mount.label else ""
    return f"harvester {mount.harvester.name!r} of mount {k}{lab}"


def _pivot(ship: ShipParts, mount: Mount, k: int) -> tuple[float, ...]:
    p = tuple(mount.pivot) if isinstance(mount.pivot, (tuple, list)) else ()
    if len(p) != 3:
        raise InputError(f"pivot of {_where(mount, k)} must be (x, y, z) in m, got "
                         f"{mount.pivot!r}")
    # an open side of the ship's box is None: a pivot at infinity is never valid
    return tuple(check_number(f"pivot {a} of {_where(mount, k)} (ship {ship.name!r} axes)", v,
                              "m", lower=lo if math.isfinite(lo) else None,
                              upper=hi if math.isfinite(hi) else None)
                 for a, v, (lo, hi) in zip(_AXES, p, ship.extent))


def _place(ship: ShipParts, mount: Mount, k: int) -> _Placed:
    if not isinstance(mount.label, str) or not _LABEL.match(mount.label):
        raise InputError(f"label of mount {k} must be letters, digits or '_', got "
                         f"{mount.label!r}")
    where = _where(mount, k)
    sfx = mount.suffix
    pivot = _pivot(ship, mount, k)
    names = [f"{a}_pp{sfx}" for a in _AXES]
    syms = [sp.Symbol(n, real=True) for n in names]
    pivot_specs = {n: ParameterSpec(n, "m", f"pivot {a}-position of {mount.harvester.name} "
                                    f"from the ship's reference point (ship axes)", v)
                   for n, a, v in zip(names, _AXES, pivot)}
    frame = ship.frame.translated(syms, f"pivot{sfx}")
    parts = mount.harvester.build(frame)
    if not isinstance(parts, HarvesterParts):
        raise InputError(f"{where}: build(pivot) must return HarvesterParts, got "
                         f"{type(parts).__name__}")
    t = frame.time
    for q in parts.coordinates:
        if (not isinstance(q, sp.core.function.AppliedUndef) or q.args != (t,)):
            raise InputError(f"{where}: coordinate {q!r} must be a function of the pivot "
                             f"frame's time {t!r} (same symbol and assumptions)")
    coords = {function_name(q) for q in parts.coordinates}
    own = set(parts.parameters) - set(parts.shared)
    rn = renamer(coords, own, sfx)
    rest = rest_map([rn(q) for q in parts.coordinates],
                     {rn(q): v for q, v in parts.rest.items()}, t)
    bodies = tuple(map_body(b, rn, b.name + sfx) for b in parts.bodies)
    frozen = tuple(map_body(b, lambda e: e.xreplace(rest) if isinstance(e, sp.Basic) else e,
                             b.name + "_frozen", -1) for b in bodies)
    params = {(n + sfx if n in own else n): (replace(s, name=n + sfx) if n in own else s)
              for n, s in parts.parameters.items()}
    clash = set(params) & set(pivot_specs)
    if clash:
        raise InputError(f"{where}: parameters {sorted(clash)} are the pivot's own names")
    outputs = tuple(Output(replace(o.spec, name=o.spec.name + sfx), rn(o.expression))
                    for o in parts.outputs)
    return _Placed(
        label=mount.label, coordinates=tuple(rn(q) for q in parts.coordinates), bodies=bodies,
        frozen=frozen, forces=tuple(map_fields(f, rn) for f in parts.forces),
        kinetic_energy=rn(sp.sympify(parts.kinetic_energy)),
        potential_energy=rn(sp.sympify(parts.potential_energy)),
        parameters=params | pivot_specs,
        constraints=tuple(Constraint(c.description + (f" ({mount.label})" if sfx else ""),
                                     rn(c.expression)) for c in parts.constraints),
        outputs=outputs, rest=rest,
        singularities=tuple(Singularity(c.description + (f" ({mount.label})" if sfx else ""),
                                        rn(c.expression)) for c in parts.singularities),
        keep=tuple(n + sfx if n in own else n for n in parts.keep_parameters) + tuple(names),
        own=frozenset({n + sfx for n in own} | set(names)))


def _check_unique(ship: ShipParts, placed: Sequence[_Placed], mounts: Sequence[Mount]) -> None:
    """Coordinates and own parameters (all but the shared ones) declared once."""
    owner = {function_name(q): f"ship {ship.name!r}" for q in ship.coordinates}
    owner |= {n: f"ship {ship.name!r}" for n in ship.parameters}
    for k, (p, m) in enumerate(zip(placed, mounts), 1):
        mine = [(function_name(q), "coordinate") for q in p.coordinates]
        mine += [(n, "parameter") for n in sorted(p.own)]
        for n, kind in mine:
            if n in owner:
                raise InputError(f"{kind} {n!r} of {_where(m, k)} is already a name of "
                                 f"{owner[n]}; give each mount its own label")
            owner[n] = _where(m, k)
    coords = {function_name(q) for q in ship.coordinates} | {function_name(q) for p in placed
                                                       for q in p.coordinates}
    for k, (p, m) in enumerate(zip(placed, mounts), 1):
        for n in sorted(set(p.parameters) - p.own):
            if n in coords:
                raise InputError(f"shared parameter {n!r} of {_where(m, k)} is also a "
                                 f"coordinate name")


# -- the rigid-body bookkeeping of the hull ----------------------------------------------
def _inertia_about_origin(bodies, frame: Frame, at_rest: dict):
    """Mass, first and second moments (ship axes, about O) of bodies at rest."""
    R0 = frame.rotation.xreplace(at_rest)
    o0 = frame.origin.xreplace(at_rest)
    m_sum, first, J = sp.S.Zero, sp.zeros(3, 1), sp.zeros(3, 3)
    for b in bodies:
        Rb = (R0.T * b.frame.rotation.xreplace(at_rest)).applyfunc(sp.expand)
        r = (R0.T * (b.cg_position().xreplace(at_rest) - o0)).applyfunc(sp.expand)
        m = b.mass
        m_sum += m
        first += m * r
        J += Rb * b.inertia * Rb.T + m * ((r.T * r)[0] * sp.eye(3) - r * r.T)
    return m_sum, first, J.applyfunc(sp.expand)


def _hull_constraints(ship: ShipParts, placed: Sequence[_Placed], at_rest: dict):
    """The hull (complete ship minus the harvesters at rest) must be a physical body."""
    m_h, first, J = _inertia_about_origin(
        list(ship.bodies) + [b for p in placed for b in p.frozen], ship.frame, at_rest)
    S = (J.trace() / 2) * sp.eye(3) - J
    out = [Constraint("hull mass > 0: the complete ship's mass includes every harvester",
                      sp.expand(m_h))]
    for i, a in enumerate(_AXES):
        out.append(Constraint(f"hull second moment along {a} about its CG >= 0 (the complete "
                              f"ship's inertia must exceed the harvesters' share)",
                              sp.expand(m_h * S[i, i] - first[i] ** 2)))
    return out


def compose(ship: ShipParts, mounts: Sequence[Mount], *, name: str,
            description: str = "", references: str = "") -> ModelDefinition:
    """Harvesters on a ship in one Lagrangian: a :class:`ModelDefinition`.

    Parameters
    ----------
    ship
        The ship (:class:`ShipParts`, e.g.
        :func:`gimbalsym.composition.catalogue_ship`).
    mounts
        One :class:`Mount` per harvester (distinct labels when there are several).
    name, description, references
        Of the model.

    Returns
    -------
    ModelDefinition
        Coordinates: the ship's, then each harvester's (suffixed); inputs: the ship's.
        Goes through :func:`gimbalsym.generate` and the simulators like any model.

    Raises
    ------
    InputError
        A pivot outside ``ship.extent`` or not finite, a bad label, a coordinate or
        parameter name used twice, a harvester on another time symbol.
    """
    mounts = tuple(mounts)
    if not mounts:
        raise InputError("compose needs at least one Mount (a harvester at a pivot)")
    for k, m in enumerate(mounts, 1):
        if not isinstance(m, Mount):
            raise InputError(f"mount {k} must be a Mount(harvester, pivot, label), got "
                             f"{type(m).__name__}")
    placed = [_place(ship, m, k) for k, m in enumerate(mounts, 1)]
    _check_unique(ship, placed, mounts)
    t, g = ship.frame.time, ship.gravity
    coords = [*ship.coordinates, *(q for p in placed for q in p.coordinates)]
    rest = rest_map(ship.coordinates, {}, t)
    for p in placed:
        rest |= p.rest
    bodies = [*ship.bodies, *(b for p in placed for b in p.frozen),
              *(b for p in placed for b in p.bodies)]
    V = (sp.Add(*(b.potential_energy(g) for b in bodies)) + ship.potential_energy
         + sp.Add(*(p.potential_energy for p in placed)))
    V = sp.expand(V - V.xreplace(rest))  # measured from the rest configuration
    T_extra = ship.kinetic_energy + sp.Add(*(p.kinetic_energy for p in placed))
    h_forces = [f for p in placed for f in p.forces]
    eom = derive(RigidBodyLagrangian(tuple(bodies), T_extra - V), coords,
                 forces=[*ship.forces, *h_forces], inputs=list(ship.inputs))
    specs = dict(ship.parameters)
    for p in placed:
        for n, s in p.parameters.items():
            specs.setdefault(n, s)
    outputs = [Output(o.spec, sp.expand(eom.plain(o.expression)))
               for o in (*ship.outputs, *(o for p in placed for o in p.outputs))]
    model = build_model(
        name=name,
        description=description or (f"ship {ship.name} with "
                                    + ", ".join(m.harvester.name + m.suffix for m in mounts)
                                    + " in one Lagrangian"),
        eom=eom, parameters=specs, inputs=dict(ship.input_specs), forces=h_forces,
        outputs=outputs,
        constraints=[*ship.constraints, *_hull_constraints(ship, placed, rest),
                     *(c for p in placed for c in p.constraints)],
        singularities=[c for p in placed for c in p.singularities],
        references=references or "composed (gimbalsym.symbolic.compose): one Lagrangian",
        keep_parameters=[n for p in placed for n in p.keep],
        notes=(f"The mass data and hydrostatics of ship {ship.name!r} are those of the "
               "complete ship with every harvester locked at rest; the hull is that ship "
               "minus the frozen harvester bodies.",
               "Harvester joint angles are relative to the ship (joint axes fixed in it)."),
    )
    names = [o.spec.name for o in model.outputs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"output names {dup} are declared twice; give each mount its own "
                         f"label")
    return model


def on_pivot(harvester: Harvester, *, name: str, inputs: Sequence[str | None] = (
        "X_p", "Y_p", "Z_p"), description: str = "", time: sp.Symbol | None = None
        ) -> ModelDefinition:
    """The harvester alone, on a pivot translating by prescribed inputs (world axes).

    The same description a ship composition uses, as a base-driven model: the pivot frame
    is ``Frame.translating((X_p, Y_p, Z_p), t)``; an input name ``None`` fixes that axis
    (``("X_p", None, "Z_p")`` for a plane pendulum).

    Parameters
    ----------
    harvester
        The :class:`Harvester`.
    name, description
        Of the model.
    inputs
        Names of the pivot displacements [m] along world x, y, z (or ``None``).
    time
        The time symbol of the harvester's coordinates (default ``Symbol("t", real=True)``,
        the catalogue's).

    Returns
    -------
    ModelDefinition
        Inputs ``X_p, X_p_dot, X_p_ddot, ...``; power outputs of the force elements and
        ``P_base`` (the work rate of the prescribed motion).
    """
    if len(inputs) != 3:
        raise InputError(f"inputs must name the pivot displacement along x, y, z (or None), "
                         f"got {tuple(inputs)!r}")
    t = time if time is not None else sp.Symbol("t", real=True)
    fns = [sp.Function(n, real=True)(t) if n else sp.S.Zero for n in inputs]
    frame = Frame.translating(fns, t, "pivot")
    parts = harvester.build(frame)
    if not isinstance(parts, HarvesterParts):
        raise InputError(f"harvester {harvester.name!r}: build(pivot) must return "
                         f"HarvesterParts, got {type(parts).__name__}")
    driven = [f for f in fns if f != 0]
    rest = rest_map(parts.coordinates, parts.rest, t) | {f: 0 for f in driven}
    V = sp.Add(*(b.potential_energy(sp.Symbol("g", real=True)) for b in parts.bodies))
    V += parts.potential_energy
    V = sp.expand(V - V.xreplace(rest))
    eom = derive(RigidBodyLagrangian(parts.bodies, parts.kinetic_energy - V),
                 list(parts.coordinates), forces=list(parts.forces), inputs=driven)
    outputs = [Output(o.spec, sp.expand(eom.plain(o.expression))) for o in parts.outputs]
    return build_model(
        name=name, description=description or f"{harvester.name} on a moving pivot",
        eom=eom, parameters=dict(parts.parameters),
        inputs=pivot_inputs([n for n in inputs if n]), forces=parts.forces, outputs=outputs,
        constraints=parts.constraints, singularities=parts.singularities,
        references="harvester on a translating pivot (gimbalsym.symbolic.compose.on_pivot)",
        keep_parameters=parts.keep_parameters)
