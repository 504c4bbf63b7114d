"""Exceptions raised by gimbalsym (one place, so callers can catch them precisely)."""

from __future__ import annotations


class GimbalsymError(Exception):
    """Base class of all gimbalsym errors."""


class InputError(GimbalsymError, ValueError):
    """A user-supplied value is invalid; the message names it and its valid range."""


class ModelNotFoundError(GimbalsymError, KeyError):
    """An unknown model name was requested."""

    def __str__(self) -> str:  # KeyError would repr() the message
        return str(self.args[0]) if self.args else ""


class ArtefactError(GimbalsymError):
    """A generated artefact is missing, stale or corrupt."""


class StaleArtefactError(ArtefactError):
    """The generated artefact no longer matches what would produce it."""


class CorruptArtefactError(ArtefactError):
    """The generated artefact fails its integrity check."""


class MissingArtefactError(ArtefactError):
    """No generated artefact exists for the model."""


class ModelEvaluationError(GimbalsymError, ValueError):
    """A model was evaluated outside its domain of validity."""


class OutputError(GimbalsymError, OSError):
    """An output location cannot be written (not a directory, not writable, name too long)."""
