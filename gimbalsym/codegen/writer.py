"""Write a model definition as a readable, diffable CasADi artefact (Python source)."""

from __future__ import annotations

import pprint

import sympy as sp

from ..specs import ConstraintSpec
from ..symbolic.model import ModelDefinition
from .printer import check_names, print_block


def metadata_dict(defn: ModelDefinition) -> dict:
    eom = defn.eom
    return {
        "name": defn.name,
        "description": defn.description,
        "coordinates": [q.name for q in eom.coordinates],
        "inputs": [s.to_dict() for s in defn.inputs],
        "parameters": [s.to_dict() for s in defn.parameters],
        "outputs": [o.spec.to_dict() for o in defn.outputs],
        "constraints": [
            ConstraintSpec(c.description, tuple(sorted(s.name for s in c.expression.free_symbols))
                           ).to_dict()
            for c in defn.constraints
        ],
        "singularities": [s.description for s in defn.singularities],
        "single_lagrangian": eom.single_lagrangian,
        "references": defn.references,
        "notes": list(defn.notes),
        "roles": defn.roles.to_dict(),
    }


def _unpack(names, vector: str) -> list[str]:
    return [f"    {n} = {vector}[{i}]" for i, n in enumerate(names)]


def artefact_body(defn: ModelDefinition) -> str:
    """The artefact source (without the provenance header)."""
    eom = defn.eom
    n = eom.n
    groups = {
        "q": [s.name for s in eom.coordinates],
        "qd": [s.name for s in eom.speeds],
        "qdd": [s.name for s in eom.accelerations],
        "u": [s.name for s in eom.inputs],
        "p": [s.name for s in eom.parameters],
    }
    check_names([x for g in groups.values() for x in g])
    exprs: list[sp.Expr] = list(eom.mass_matrix) + list(eom.forcing)
    exprs += [eom.kinetic_energy, eom.potential_energy]
    exprs += [o.expression for o in defn.outputs]
    exprs += [c.expression for c in defn.constraints]
    exprs += [s.expression for s in defn.singularities]
    cse_lines, printed = print_block(exprs)
    k = 0

    def take(count: int) -> list[str]:
        nonlocal k
        out = printed[k : k + count]
        k += count
        return out

    M = take(n * n)
    f = take(n)
    T, V = take(2)
    outs = take(len(defn.outputs))
    cons = take(len(defn.constraints))
    sing = take(len(defn.singularities))

    def listing(items: list[str], names: list[str] | None = None) -> list[str]:
        if not items:
            return ["        [],"]
        lines = ["        ["]
        for i, it in enumerate(items):
            comment = f"  # {names[i]}" if names else ""
            lines.append(f"            {it},{comment}")
        lines.append("        ],")
        return lines

    meta = pprint.pformat(metadata_dict(defn), sort_dicts=False, width=96)
    src = [
        f'"""Generated CasADi artefact of model {defn.name!r}: {defn.description}.',
        "",
        f"Produced from derivations/{defn.name}.py by gimbalsym's code generator; the",
        f"equations in readable form are in {defn.name}.md next to this file.",
        '"""',
        "",
        "from gimbalsym.numeric.runtime import (  # noqa: F401",
        "    acos, asin, atan, atan2, cos, exp, log, pi, sign, sin, smooth_sign, sqrt, tan, tanh,",
        ")",
        "",
        f"METADATA = {meta}",
        "",
        "",
        "def build(q, qd, qdd, u, p):",
        '    """Expressions of the model in terms of the symbols q, qd, qdd, u, p."""',
        *_unpack(groups["q"], "q"),
        *_unpack(groups["qd"], "qd"),
        *_unpack(groups["qdd"], "qdd"),
        *_unpack(groups["u"], "u"),
        *_unpack(groups["p"], "p"),
        *cse_lines,
        "    return {",
        '        "mass_matrix": [',
        *[f"            [{', '.join(M[i * n:(i + 1) * n])}]," for i in range(n)],
        "        ],",
        '        "forcing":',
        *listing(f, groups["q"]),
        f'        "kinetic_energy": {T},',
        f'        "potential_energy": {V},',
        '        "outputs":',
        *listing(outs, [o.spec.name for o in defn.outputs]),
        '        "constraints":',
        *listing(cons),
        '        "singularities":',
        *listing(sing),
        "    }",
        "",
    ]
    return "\n".join(src)
