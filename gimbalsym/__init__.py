"""gimbalsym: symbolic-to-numeric multibody modelling of gimballed pendulum harvesters.

The pipeline is visible in the package layout::

    derivations/ (model definitions, sympy)
        -> gimbalsym.symbolic (derive equations of motion)
        -> gimbalsym.codegen  (write generated/ artefacts)
        -> gimbalsym.numeric  (load CasADi functions; no sympy at run time)

Importing this package is cheap: the public functions below are the real ones, imported
on first access (module ``__getattr__``), so sympy is only imported when a model is derived
or regenerated, and CasADi when a model is loaded.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from ._version import __version__

__all__ = ["__version__", "derive", "equilibrium", "generate", "list_models", "load_model"]

# Public name -> module defining it (imported lazily; the attribute *is* that function, so
# help() and inspect.signature() show its real signature and docstring).
_LAZY = {
    "derive": "gimbalsym.symbolic.eom",
    "equilibrium": "gimbalsym.numeric.equilibrium",
    "generate": "gimbalsym.codegen.generate",
    "list_models": "gimbalsym.catalogue",
    "load_model": "gimbalsym.numeric.loader",
}

if TYPE_CHECKING:  # pragma: no cover
    from .catalogue import list_models
    from .codegen.generate import generate
    from .numeric.equilibrium import equilibrium
    from .numeric.loader import load_model
    from .symbolic.eom import derive


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'gimbalsym' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # later lookups bypass __getattr__
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
