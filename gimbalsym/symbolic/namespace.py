"""Name-spaces and frozen copies of symbolic parts (what composition does to a harvester).

Renaming appends a suffix to chosen coordinates (functions of time) and parameters
(symbols) wherever they occur - frames, bodies, force elements, expressions - keeping
their assumptions; freezing replaces coordinates by their rest values (and their rates by
zero), which turns a body into its copy locked at rest on the same base.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import fields, replace

import sympy as sp

from .bodies import Frame, RigidBody


def function_name(f: sp.Expr) -> str:
    """Name of an applied function of time (``theta_p`` of ``theta_p(t)``)."""
    return type(f).__name__


def renamer(coordinates: set[str], parameters: set[str], suffix: str):
    """``expr -> expr`` with the named coordinates and parameters suffixed (assumptions kept).

    Non-sympy values (``None`` widths, strings) pass through unchanged.
    """
    def rename(e):
        if not suffix or not isinstance(e, sp.Basic):
            return e
        rep = {}
        for a in e.atoms(sp.core.function.AppliedUndef):
            if function_name(a) in coordinates:
                rep[a] = sp.Function(function_name(a) + suffix, **type(a)._kwargs)(*a.args)
        for s in e.free_symbols:
            if isinstance(s, sp.Symbol) and s.name in parameters:
                rep[s] = sp.Symbol(s.name + suffix, **s.assumptions0)
        return e.xreplace(rep) if rep else e
    return rename


def map_frame(fr: Frame, fn) -> Frame:
    """The frame with ``fn`` applied to its rotation, origin and velocities."""
    return replace(fr, rotation=fn(fr.rotation), origin=fn(fr.origin), omega=fn(fr.omega),
                   velocity=fn(fr.velocity), speed2=fn(sp.sympify(fr.speed2)))


def map_body(b: RigidBody, fn, name: str, sign: int = 1) -> RigidBody:
    """The body with ``fn`` applied throughout; ``sign=-1`` negates mass and inertia."""
    return RigidBody(name, sign * fn(sp.sympify(b.mass)), map_frame(b.frame, fn), fn(b.cg),
                     sign * fn(b.inertia))


def map_fields(obj, fn):
    """A frozen dataclass (a force element) with ``fn`` applied to its sympy fields."""
    changes = {f.name: fn(getattr(obj, f.name)) for f in fields(obj)
               if isinstance(getattr(obj, f.name), sp.Basic)}
    return replace(obj, **changes)


def rest_map(coordinates, values: Mapping, t) -> dict:
    """``{q'': 0, q': 0, q: value}`` per coordinate (``value`` 0 unless given)."""
    rep = {}
    for q in coordinates:
        rep[q.diff(t, 2)] = 0
        rep[q.diff(t)] = 0
        rep[q] = sp.sympify(values.get(q, 0))
    return rep
