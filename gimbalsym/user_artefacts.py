"""Derive and write the artefact of a user model (``gimbalsym regenerate file.py:FUNCTION``).

Kept apart from :mod:`gimbalsym.user_models` (which the loader uses to find artefacts
without sympy) and outside ``codegen/`` (whose sources stamp every catalogue artefact).
"""

from __future__ import annotations

import time
from pathlib import Path

from .codegen.generate import GeneratedFiles
from .codegen.latex import equations_markdown
from .codegen.writer import artefact_body
from .files import atomic_write_text
from .provenance import make_header, user_source_hash
from .user_models import UserModel, define_user_model


def regenerate_user(user: UserModel, directory: Path | None = None) -> GeneratedFiles:
    """Run the user's function and write ``<stem>.<function>.py`` and ``.md``.

    The catalogue's printer, header and atomic writer, in the steps of
    :func:`gimbalsym.codegen.generate.write_artefact`; only the place, the file stem and
    the stamp differ.

    Parameters
    ----------
    user
        The resolved model (:func:`~gimbalsym.user_models.resolve_model`).
    directory
        Output folder (default: ``generated/`` next to the user's file,
        :attr:`~gimbalsym.user_models.UserModel.artefact_dir`, where
        :func:`gimbalsym.load_model` reads it).

    Returns
    -------
    gimbalsym.codegen.generate.GeneratedFiles
        The files written and the seconds it took (import, derive, print).

    Raises
    ------
    InputError
        The user's file or function is not usable (one line naming it).
    """
    t0 = time.perf_counter()
    # hashed before deriving: a file edited meanwhile leaves a stale artefact, not a wrong
    # current one
    source = user_source_hash(user.sources(), user.function)
    defn = define_user_model(user)
    body = artefact_body(defn)
    header = make_header(defn.name, body, source, reference=user.reference)
    md = equations_markdown(defn, "<!-- " + header.splitlines()[2].lstrip("# ") + " -->")
    folder = Path(directory) if directory is not None else user.artefact_dir
    artefact, equations = folder / f"{user.key}.py", folder / f"{user.key}.md"
    atomic_write_text(artefact, header + body)
    atomic_write_text(equations, md)
    return GeneratedFiles(defn.name, artefact, equations, time.perf_counter() - t0)
