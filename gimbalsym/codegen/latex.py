"""Human-readable equations file (Markdown + LaTeX) of a model definition."""

from __future__ import annotations

import sympy as sp

from ..symbolic.model import ModelDefinition

_GREEK = {
    "alpha", "beta", "gamma", "delta", "epsilon", "eta", "theta", "kappa", "lambda", "mu",
    "nu", "xi", "pi", "rho", "sigma", "tau", "phi", "chi", "psi", "omega",
}


def tex_name(name: str) -> str:
    """LaTeX for a gimbalsym symbol name: ``theta_p_dot`` -> ``\\dot{\\theta_{p}}``."""
    for suffix, accent in (("_ddot", r"\ddot"), ("_dot", r"\dot")):
        if name.endswith(suffix) and len(name) > len(suffix):
            return f"{accent}{{{tex_name(name[: -len(suffix)])}}}"
    head, _, tail = name.partition("_")
    if head in _GREEK or head.capitalize() in {"Phi", "Psi", "Theta", "Omega", "Delta"}:
        head = "\\" + head
    elif len(head) > 1 and head not in {"Ixx", "Iyy", "Izz", "Ixy", "Iyz", "Ixz"}:
        head = rf"\mathrm{{{head}}}"
    return f"{head}_{{{tex_name(tail)}}}" if tail else head


def _tex(e) -> str:
    e = sp.sympify(e)
    names = {s: tex_name(s.name) for s in e.free_symbols}
    return sp.latex(e, symbol_names=names)


def equations_latex(defn: ModelDefinition) -> list[str]:
    """One LaTeX equation per coordinate: ``sum_j M_ij qdd_j = f_i``."""
    eom = defn.eom
    lines = []
    for i in range(eom.n):
        lhs = sp.Add(*(eom.mass_matrix[i, j] * eom.accelerations[j] for j in range(eom.n)))
        lines.append(f"{_tex(lhs)} = {_tex(eom.forcing[i])}")
    return lines


def _roles_markdown(defn: ModelDefinition) -> list[str]:
    """The model's roles (what the tools read instead of names), one line each."""
    r = defn.roles
    rows = [f"| PTO | `{j.coordinate}` | " + ", ".join(
        f"{k} `{v}`" for k, v in (("damping", j.damping), ("load resistance",
                                                          j.load_resistance),
                                  ("generators", j.generators)) if v) + " |" for j in r.pto]
    rows += [f"| base motion | - | `{', '.join(b.chain)}`"
             + (f" (channel `{b.channel}`)" if b.channel else "") + " |" for b in r.base]
    rows += [f"| input force | `{f.coordinate}` | `{f.input}` |" for f in r.input_forces]
    rows += [f"| {f.kind} friction | `{f.coordinate}` | "
             + ", ".join(f"`{n}`" for n in f.parameters) + " |" for f in r.friction]
    rows += [f"| spring | `{s.coordinate}` | " + ", ".join(f"`{n}`" for n in s.parameters)
             + " |" for s in r.springs]
    if not rows:
        return []
    return ["## Roles", "", "| role | coordinate | parameters / inputs |", "|---|---|---|",
            *rows, ""]


def equations_markdown(defn: ModelDefinition, stamp: str) -> str:
    eom = defn.eom
    out = [
        f"# `{defn.name}` — {defn.description}",
        "",
        stamp,
        "",
        f"Thesis reference: {defn.references or '-'}.  "
        f"Single Lagrangian: {'yes' if eom.single_lagrangian else 'no (one per coordinate)'}.",
        "",
        "## Coordinates and inputs",
        "",
        "State `x = [" + ", ".join(s.name for s in eom.state) + "]`.",
        "",
        "| input | unit | description |",
        "|---|---|---|",
        *[f"| `{s.name}` | {s.unit} | {s.description} |" for s in defn.inputs],
        "",
        "## Parameters",
        "",
        "| name | default | unit | valid range | description |",
        "|---|---|---|---|---|",
        *[
            f"| `{s.name}` | {s.default!r} | {s.unit} | {s.valid_range()} | {s.description} |"
            for s in defn.parameters
        ],
        "",
        *_roles_markdown(defn),
        "## Equations of motion  $M(q)\\,\\ddot q = f(q, \\dot q, u, p)$",
        "",
    ]
    for line in equations_latex(defn):
        out += ["$$", line, "$$", ""]
    out += [
        "## Energies",
        "",
        "$$", f"T = {_tex(eom.kinetic_energy)}", "$$", "",
        "$$", f"V = {_tex(eom.potential_energy)}", "$$", "",
        "## Outputs",
        "",
        "| output | unit | expression |",
        "|---|---|---|",
        *[f"| `{o.spec.name}` | {o.spec.unit} | ${_tex(o.expression)}$ |" for o in defn.outputs],
        "",
    ]
    if defn.constraints or defn.singularities or defn.notes:
        out += ["## Validity", ""]
        out += [f"- {c.description}" for c in defn.constraints]
        out += [f"- singular where {s.description}" for s in defn.singularities]
        out += [f"- {n}" for n in defn.notes]
        out.append("")
    return "\n".join(out)
