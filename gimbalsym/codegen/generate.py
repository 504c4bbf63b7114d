"""Generate artefacts for catalogue models, and numeric models for user definitions.

Separate steps, as in pydy's codegen: *print* (:mod:`.writer`, :mod:`.latex`),
*write* (:func:`write_artefact`, atomic), *load/compile* (:mod:`gimbalsym.numeric`).
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import sympy as sp

from ..catalogue import MODELS, check_name
from ..errors import InputError, UnassignedForceWarning
from ..files import atomic_write_text
from ..numeric.loader import exec_artefact_body
from ..numeric.model import ModelMetadata, NumericModel
from ..paths import generated_dir, import_derivation
from ..provenance import make_header, source_hash
from ..roles import ModelRoles
from ..specs import ParameterSpec, SignalSpec
from ..symbolic.checks import check_parameter_names
from ..symbolic.eom import EquationsOfMotion
from ..symbolic.forces import ForceElement
from ..symbolic.model import ModelDefinition, build_model
from ..symbolic.roles import elements_for_roles, unassigned_forces
from .latex import equations_markdown
from .writer import artefact_body, metadata_dict


@dataclass(frozen=True)
class GeneratedFiles:
    """Paths written for one model and the seconds it took (derive + print)."""

    name: str
    artefact: Path
    equations: Path
    seconds: float


def define_catalogue_model(name: str) -> ModelDefinition:
    """Run the derivation of catalogue model ``name`` (imports sympy)."""
    check_name(name)
    defn = import_derivation(name).define()
    if defn.name != name:
        raise ValueError(f"derivations/{name}.py defines model {defn.name!r}")
    return defn


def write_artefact(defn: ModelDefinition, directory: Path, *, source: str) -> GeneratedFiles:
    """Write ``<name>.py`` (CasADi artefact) and ``<name>.md`` (equations) atomically."""
    t0 = time.perf_counter()
    body = artefact_body(defn)
    header = make_header(defn.name, body, source)
    md = equations_markdown(defn, "<!-- " + header.splitlines()[2].lstrip("# ") + " -->")
    seconds = time.perf_counter() - t0
    directory = Path(directory)
    atomic_write_text(directory / f"{defn.name}.py", header + body)
    atomic_write_text(directory / f"{defn.name}.md", md)
    return GeneratedFiles(defn.name, directory / f"{defn.name}.py",
                          directory / f"{defn.name}.md", seconds)


def regenerate(names: Iterable[str] | None = None, directory: Path | None = None
               ) -> list[GeneratedFiles]:
    """Derive and write the artefacts of catalogue models (all by default)."""
    names = list(names) if names else list(MODELS)
    directory = Path(directory) if directory is not None else generated_dir()
    out = []
    for name in names:
        t0 = time.perf_counter()
        defn = define_catalogue_model(name)
        files = write_artefact(defn, directory, source=source_hash(name))
        out.append(GeneratedFiles(name, files.artefact, files.equations,
                                  time.perf_counter() - t0))
    init = directory / "__init__.py"
    if not init.exists():
        atomic_write_text(init, '"""Checked-in generated artefacts (do not edit by hand)."""\n')
    return out


def _as_definition(
    model: ModelDefinition | EquationsOfMotion,
    name: str,
    description: str,
    parameters: Mapping[str, float | ParameterSpec | None] | None,
    inputs: Mapping[str, SignalSpec | str] | None,
    keep: tuple[str, ...] = (),
    forces: Sequence[ForceElement] | None = None,
    roles: ModelRoles | None = None,
) -> ModelDefinition:
    if isinstance(model, ModelDefinition):
        if forces is not None or parameters is not None or inputs is not None:
            raise InputError("generate(definition): forces, parameters and inputs belong to "
                             "build_model(); give them there (or pass EquationsOfMotion)")
        if roles is not None:
            return replace(model, roles=model.roles.merged(roles))
        return model
    if not isinstance(model, EquationsOfMotion):
        raise TypeError("generate() takes a ModelDefinition or an EquationsOfMotion")
    given = dict.fromkeys((s.name for s in model.parameters), None) if parameters is None \
        else dict(parameters)  # None: every parameter without a default
    check_parameter_names(name, [s.name for s in model.parameters], given, keep=keep,
                          what="parameter values", fix="give each a value (None: no "
                          "default, to be passed at every evaluation)")
    specs = {n: v if isinstance(v, ParameterSpec) else ParameterSpec(
        n, "", "user parameter", None if v is None else float(v)) for n, v in given.items()}
    ins = {}
    for sym in model.inputs:
        v = (inputs or {}).get(sym.name)
        ins[sym.name] = v if isinstance(v, SignalSpec) else SignalSpec(sym.name, v or "", "input")
    elements = model.force_elements if forces is None else tuple(forces)
    defn = build_model(name=name, description=description, eom=model, parameters=specs,
                       inputs=ins, forces=elements, roles=roles,
                       keep_parameters=keep)
    covered = (*elements, *(elements_for_roles(model, roles, elements) if roles else ()))
    loose = unassigned_forces(model, covered)
    if loose:
        warnings.warn(f"model {name!r}: the generalised forces on {', '.join(loose)} are not "
                      f"force elements, so their power is in no output and an energy audit "
                      f"will not close; derive with force elements (LinearPTO, "
                      f"ViscousDamping, InputForce, ...) or declare their roles=",
                      UnassignedForceWarning, stacklevel=3)
    return defn


def generate(
    model: ModelDefinition | EquationsOfMotion,
    *,
    name: str = "user_model",
    description: str = "user-defined model",
    parameters: Mapping[str, float | ParameterSpec | None] | None = None,
    inputs: Mapping[str, SignalSpec | str] | None = None,
    forces: Sequence[ForceElement] | None = None,
    roles: ModelRoles | None = None,
    compiled: bool = False,
    keep_parameters: Iterable[str] = (),
) -> NumericModel:
    """CasADi functions for a user model, through the same printer as the catalogue.

    Parameters
    ----------
    model
        A :class:`~gimbalsym.symbolic.ModelDefinition`, or bare
        :class:`~gimbalsym.symbolic.EquationsOfMotion` (then give ``parameters``).
    parameters
        Parameter name -> default value [SI] or :class:`~gimbalsym.specs.ParameterSpec`.
        Every parameter of the equations is named (``None``: no default, to be passed
        whenever the model is evaluated; there are no silent defaults), and a name the
        equations do not use is an error unless in ``keep_parameters`` - the rule
        :func:`~gimbalsym.symbolic.checks.check_parameter_names` shared with
        ``build_model``.  ``parameters=None``: every parameter without a default.
    keep_parameters
        Parameters kept in the parameter vector although the equations do not use them.
    inputs
        Input name -> unit string or :class:`~gimbalsym.specs.SignalSpec`.
    forces
        Force elements whose power outputs (``tau_pto_<q>``, ``P_pto``, ``P_friction``,
        input-force work in ``P_base``) and roles the model gets; default: the elements
        the equations were derived with (``eom.force_elements``).
    roles
        Roles declared on top of the derived ones (:class:`~gimbalsym.roles.ModelRoles`),
        e.g. ``ModelRoles(pto=(PTOJoint("q1", damping="b_gen"),))``.
    compiled
        Compile the functions to C (falls back to the CasADi VM without a compiler).
    """
    defn = _as_definition(model, name, description, parameters, inputs,
                          tuple(keep_parameters), forces, roles)
    body = artefact_body(defn)
    meta, build = exec_artefact_body(body, f"<generated {defn.name}>")
    m = NumericModel(ModelMetadata.from_dict(meta), build)
    return m.compiled() if compiled else m


__all__ = ["UnassignedForceWarning", "generate", "metadata_dict", "regenerate", "sp",
           "write_artefact"]
