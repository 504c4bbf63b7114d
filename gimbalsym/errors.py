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


class IntegrationError(GimbalsymError, RuntimeError):
    """A time integration failed (non-finite state or solver failure)."""


class PeriodicOrbitError(GimbalsymError, RuntimeError):
    """Newton's method for a periodic orbit failed."""


class ConvergenceError(GimbalsymError, RuntimeError):
    """An iteration (e.g. a mode's added-mass fixed point) did not converge."""


class StorageError(GimbalsymError, OSError):
    """A file-system problem the user must fix (CLI exit code 3)."""


class OutputLockedError(StorageError):
    """Another process is writing to the same output (a sweep holds its lock)."""


class InsufficientSpaceError(StorageError):
    """Not enough free disk space for a result that is about to be written."""


class GimbalsymWarning(UserWarning):
    """Base class of gimbalsym's one-line notices."""


class CompileCacheWarning(GimbalsymWarning, RuntimeWarning):
    """A compiled-cache entry was damaged (rebuilt) or the cache was unusable (VM used)."""


class HydroCacheWarning(GimbalsymWarning, RuntimeWarning):
    """A hydro cache file was unreadable, stale or corrupt and has been recomputed."""


class PassivityCorrectionWarning(GimbalsymWarning):
    """A radiation-memory realisation was corrected to be passive (B(omega) >= 0)."""


class SweepPartWarning(GimbalsymWarning):
    """A finished sweep part was damaged or belongs to another run; it is recomputed."""


class OutputError(StorageError):
    """An output location cannot be written (not a directory, not writable, name too long)."""


class SchedulerError(GimbalsymError, OSError):
    """The Dask scheduler cannot be reached, or Dask is not installed (exit code 3)."""


class SpectrumRangeWarning(GimbalsymWarning):
    """Part of a sea state's variance lies outside the hydrodynamic data range."""


class UnassignedForceWarning(GimbalsymWarning):
    """A user model has generalised forces whose power no output reports."""
