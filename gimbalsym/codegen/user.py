"""Derive and write the artefact of a user model (``gimbalsym regenerate file.py:FUNCTION``).

The same printer, header and atomic writer as the catalogue (:func:`.generate.write_artefact`);
only the place (``generated/`` next to the user's file, or ``--out``) and the stamp (the
hash of the user's file) differ.
"""

from __future__ import annotations

import time
from pathlib import Path

from ..provenance import user_source_hash
from ..user_models import UserModel, define_user_model
from .generate import GeneratedFiles, write_artefact


def regenerate_user(user: UserModel, directory: Path | None = None) -> GeneratedFiles:
    """Run the user's function and write ``<stem>.<function>.py`` and ``.md``.

    Parameters
    ----------
    user
        The resolved model (:func:`gimbalsym.user_models.resolve_model`).
    directory
        Output folder (default: ``generated/`` next to the user's file, where
        :func:`gimbalsym.load_model` reads it).

    Raises
    ------
    gimbalsym.errors.InputError
        The user's file or function is not usable (one line naming it).
    """
    t0 = time.perf_counter()
    # hashed before deriving: a file edited meanwhile leaves a stale artefact, not a wrong
    # current one
    source = user_source_hash(user.sources(), user.function)
    defn = define_user_model(user)
    files = write_artefact(defn, Path(directory) if directory is not None
                           else user.artefact_dir, source=source,
                           reference=user.reference, stem=user.key)
    return GeneratedFiles(defn.name, files.artefact, files.equations,
                          time.perf_counter() - t0)
