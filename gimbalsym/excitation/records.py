"""JSON-able records of excitations (stored in result files) and their reconstruction.

A family is rebuildable when its class sets ``record_kind`` and implements
``from_record``; :func:`excitation_from_record` finds the class among the subclasses of
:class:`~.base.Excitation`, importing this package's family modules when needed.
"""

from __future__ import annotations

import importlib
import importlib.util
from collections.abc import Mapping
from typing import Any

from ..errors import InputError
from .base import Excitation

__all__ = ["excitation_from_record", "excitation_record"]

# family modules of this package that may define further record kinds
_FAMILY_MODULES = ("harmonic", "input_force", "irregular", "sampled", "waves", "ship")


def excitation_record(excitation: Excitation) -> dict[str, Any]:
    """JSON-able description of ``excitation`` (``{"kind": ..., parameters...}``)."""
    return excitation.record()


def _subclasses(cls: type) -> list[type]:
    out = []
    for sub in cls.__subclasses__():
        out += [sub, *_subclasses(sub)]
    return out


def _kinds() -> dict[str, type]:
    return {k: c for c in _subclasses(Excitation)
            if isinstance(k := getattr(c, "record_kind", None), str)
            and hasattr(c, "from_record")}


def excitation_from_record(record: Mapping[str, Any]) -> Excitation:
    """Rebuild an excitation from its :func:`excitation_record`.

    A record without ``kind`` is a harmonic one (older result files).

    Raises
    ------
    InputError
        Unknown kind, or a record whose values fail the family's validation.
    """
    if not isinstance(record, Mapping):
        raise InputError(f"an excitation record must be a mapping, got {type(record).__name__}")
    kind = record.get("kind", "harmonic")
    kinds = _kinds()
    if kind not in kinds:
        for mod in _FAMILY_MODULES:
            name = f"{__package__}.{mod}"
            if importlib.util.find_spec(name) is not None:
                importlib.import_module(name)
        kinds = _kinds()
    if kind not in kinds:
        raise InputError(f"excitation record kind {kind!r} cannot be rebuilt; valid kinds "
                         f"{sorted(kinds)}")
    return kinds[kind].from_record({k: v for k, v in record.items() if k != "kind"})
