"""Load catalogue models from their checked-in generated artefacts (no sympy)."""

from __future__ import annotations

import functools
import os
from pathlib import Path
from typing import Any

from ..catalogue import check_name
from ..errors import CorruptArtefactError, MissingArtefactError, StaleArtefactError
from ..paths import generated_dir
from ..provenance import content_hash, parse_header, source_hash
from .model import ModelMetadata, NumericModel


def exec_artefact_body(body: str, origin: str) -> tuple[dict[str, Any], Any]:
    """Execute an artefact body; return its ``METADATA`` and ``build``."""
    namespace: dict[str, Any] = {"__name__": f"gimbalsym._artefact.{origin}"}
    exec(compile(body, origin, "exec"), namespace)  # noqa: S102 - our own generated code
    return namespace["METADATA"], namespace["build"]


def _fix(name: str) -> str:
    return f"run `gimbalsym regenerate {name}` to rebuild it"


def read_artefact(name: str, directory: Path | None = None) -> tuple[dict[str, Any], Any]:
    """Verify and execute ``generated/<name>.py``; return its ``METADATA`` and ``build``.

    Raises
    ------
    MissingArtefactError, CorruptArtefactError, StaleArtefactError
        Each message names the model and the command that fixes it.
    """
    meta, build, _ = read_artefact_stamped(name, directory)
    return meta, build


def read_artefact_stamped(name: str, directory: Path | None = None
                          ) -> tuple[dict[str, Any], Any, str]:
    """:func:`read_artefact` plus the artefact's verified content SHA-256.

    Raises
    ------
    MissingArtefactError, CorruptArtefactError, StaleArtefactError
        Each message names the model and the command that fixes it.
    """
    path = Path(directory or generated_dir()) / f"{name}.py"
    if not path.is_file():
        raise MissingArtefactError(f"no generated artefact for model {name!r} at {path}; "
                                   f"{_fix(name)}")
    try:
        text = path.read_text(encoding="utf-8")
        fields, body = parse_header(text)
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise CorruptArtefactError(f"artefact {path} of model {name!r} is unreadable ({exc}); "
                                   f"{_fix(name)}") from None
    if fields.get("model") != name or fields.get("content-sha256") != content_hash(body):
        raise CorruptArtefactError(
            f"artefact {path} of model {name!r} fails its integrity check (edited by hand or "
            f"corrupted); {_fix(name)}"
        )
    if fields.get("source-sha256") != source_hash(name):
        raise StaleArtefactError(
            f"artefact of model {name!r} is stale: its derivation, the engine or the "
            f"gimbalsym/CasADi version changed since it was generated "
            f"(made with gimbalsym {fields.get('gimbalsym')}, casadi {fields.get('casadi')}); "
            f"{_fix(name)}"
        )
    try:
        return (*exec_artefact_body(body, str(path)), fields["content-sha256"])
    except Exception as exc:  # a verified body should always run
        raise CorruptArtefactError(f"artefact {path} of model {name!r} failed to load: {exc}; "
                                   f"{_fix(name)}") from exc


@functools.lru_cache(maxsize=64)
def _load_cached(name: str, directory: str, stamp: tuple[int, int], compiled: bool
                 ) -> NumericModel:
    meta, build, digest = read_artefact_stamped(name, Path(directory))
    model = NumericModel(ModelMetadata.from_dict(meta), build, artefact_hash=digest)
    return model.compiled() if compiled else model


def load_model(name: str, *, compiled: bool | None = None, directory: Path | None = None
               ) -> NumericModel:
    """Load catalogue model ``name`` as a :class:`NumericModel`.

    Parameters
    ----------
    name
        Catalogue name (``gimbalsym models`` lists them).
    compiled
        ``True``: compile to C (cached; falls back to the CasADi VM with a notice when
        no C compiler is available).  ``None`` (default): the ``GIMBALSYM_COMPILE``
        environment variable decides (``1`` = compile), else the VM.
    directory
        Artefact directory (default: the package's ``generated/``).
    """
    check_name(name)
    if compiled is None:
        compiled = os.environ.get("GIMBALSYM_COMPILE", "0") == "1"
    d = Path(directory or generated_dir()).resolve()
    path = d / f"{name}.py"
    try:
        st = path.stat()
        stamp = (st.st_mtime_ns, st.st_size)
    except OSError:
        stamp = (0, 0)
    return _load_cached(name, str(d), stamp, bool(compiled))
