"""``--model`` of the CLI: a catalogue name, an entry-point name or ``file.py:FUNCTION``.

Resolved once, in the validation step before any work (:func:`._options.check_args`):
a user model's reference becomes its canonical form (the absolute ``file.py:FUNCTION``,
so that threads and Dask workers load the same file), and on first use - no artefact in
the ``generated/`` next to the file yet - it is derived and written there, with a status
line.  An artefact that is stale (the file changed since) is never rewritten behind the
user's back: loading it raises the one-line error naming ``gimbalsym regenerate``, as for
the catalogue.  Commands that run only the catalogue's own models refuse a file reference
in one line.
"""

from __future__ import annotations

import argparse

from ..errors import InputError

USER_MODEL_HELP = ("catalogue or entry-point model name (see `gimbalsym models`), or a user "
                   "model path/to/file.py:FUNCTION (FUNCTION() returns a ModelDefinition; "
                   "file.py alone = its define())")

USER_MODEL_COMMANDS = ("show", "regenerate", "simulate", "optimise-pto", "sweep",
                       "ship-simulate", "ship-sweep", "sea-simulate", "power-matrix",
                       "harvest", "identify")
"""Sub-commands that take user models."""



def prepare_model(text: str, *, command: str, quiet: bool = False,
                  unknown_ok: bool = False) -> str:
    """The reference commands pass on: ``text`` for a catalogue model, else the canonical
    reference of the user model, derived and written on first use.

    ``unknown_ok``: a name that is neither a catalogue model, a file nor an entry point is
    passed on as it is (the command's own check names its valid models).

    Raises
    ------
    gimbalsym.errors.ModelNotFoundError, gimbalsym.errors.InputError
        Unknown name, missing file, missing function, wrong return type, syntax error.
    gimbalsym.errors.ArtefactError
        The artefact is stale or corrupt (the message says how to regenerate it).
    """
    from ..numeric.loader import artefact_path, load_model
    from ..user_models import resolve_model
    from ._progress import Status

    if unknown_ok:
        from ..user_models import entry_points, is_file_reference

        if not is_file_reference(text) and text not in entry_points():
            return text
    user = resolve_model(text)
    if user is None:
        return text
    path = artefact_path(user.reference)
    if not path.is_file():
        from ..user_artefacts import regenerate_user

        status = Status(command, enabled=not quiet)
        status(f"first use of model {text}: deriving it from {user.origin} into {path}")
        files = regenerate_user(user)
        status.done(f"derived {files.name}")
    load_model(user.reference)  # stale or corrupt: the regenerate error, before any work
    return user.reference


def resolve_args(args: argparse.Namespace) -> None:
    """Resolve ``args.model`` of a command that takes user models (``args.user_models``:
    ``True``, or ``"lenient"`` for a command whose own check names an unknown model);
    refuse a file reference on one that does not."""
    from ..user_models import is_file_reference

    value = getattr(args, "model", None)
    mode = getattr(args, "user_models", False)
    kw = {"command": args.command, "quiet": bool(getattr(args, "no_progress", False)),
          "unknown_ok": mode == "lenient"}
    if mode and isinstance(value, str):
        args.model = prepare_model(value, **kw)
        return
    if mode and isinstance(value, list | tuple):
        args.model = [prepare_model(v, **kw) if isinstance(v, str) else v for v in value]
        return
    values = value if isinstance(value, list | tuple) else [value]
    for v in values:
        if isinstance(v, str) and is_file_reference(v):
            raise InputError(
                f"--model {v}: `gimbalsym {args.command}` runs the catalogue's own models "
                f"only; user models run on {', '.join(USER_MODEL_COMMANDS)}")
