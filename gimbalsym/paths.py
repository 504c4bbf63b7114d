"""Where derivations and generated artefacts live (installed or source checkout).

In an installed package they are the sub-packages ``gimbalsym.derivations`` and
``gimbalsym.generated``; in a source checkout (``import gimbalsym`` from the
repository root, or an editable install) they are the top-level ``derivations/`` and
``generated/``.  Only a source tree is ever rewritten by ``gimbalsym regenerate``: a
non-editable install keeps copies in site-packages that the repository never sees.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
from pathlib import Path
from types import ModuleType

_REPO = Path(__file__).resolve().parent.parent
PACKAGE_DIR = Path(__file__).resolve().parent


def _package_dir(sub: str) -> Path:
    try:
        spec = importlib.util.find_spec(f"gimbalsym.{sub}")
    except ModuleNotFoundError:
        spec = None
    if spec is not None and spec.submodule_search_locations:
        return Path(next(iter(spec.submodule_search_locations)))
    return _REPO / sub


def derivations_dir() -> Path:
    """Directory of the derivation modules."""
    return _package_dir("derivations")


def generated_dir() -> Path:
    """Directory of the checked-in generated artefacts (``GIMBALSYM_GENERATED_DIR`` overrides)."""
    env = os.environ.get("GIMBALSYM_GENERATED_DIR")
    return Path(env) if env else _package_dir("generated")


def source_root() -> Path | None:
    """Repository root that this gimbalsym runs from, or ``None`` for a non-editable install.

    A source tree is a folder holding ``pyproject.toml`` next to the imported ``gimbalsym/``
    package, whose ``derivations/`` and ``generated/`` are the ones in use.
    """
    root = PACKAGE_DIR.parent
    if not (root / "pyproject.toml").is_file():
        return None
    for sub in ("derivations", "generated"):
        if _package_dir(sub).resolve() != (root / sub).resolve():
            return None
    return root


def regenerate_dir() -> Path:
    """Directory ``gimbalsym regenerate`` rewrites by default: the source tree's ``generated/``.

    ``GIMBALSYM_GENERATED_DIR`` overrides it, as for reading.

    Raises
    ------
    FileNotFoundError
        This gimbalsym is a non-editable install (no source tree to act on); the one-line
        message says how to get one.
    """
    env = os.environ.get("GIMBALSYM_GENERATED_DIR")
    if env:
        return Path(env)
    root = source_root()
    if root is None:
        raise FileNotFoundError(
            f"regenerate rewrites the repository's generated/, but this gimbalsym is a "
            f"non-editable install ({PACKAGE_DIR}) whose derivations and artefacts are copies: "
            f"run `pip install -e .` in the repository, or write elsewhere with --out DIR"
        )
    return root / "generated"


def import_derivation(name: str) -> ModuleType:
    """Import ``derivations/<name>.py`` (as ``gimbalsym.derivations.<name>``)."""
    try:
        return importlib.import_module(f"gimbalsym.derivations.{name}")
    except ModuleNotFoundError as exc:
        if exc.name not in ("gimbalsym.derivations", f"gimbalsym.derivations.{name}"):
            raise
    # Source checkout: register the top-level folder as the gimbalsym.derivations package.
    pkg = "gimbalsym.derivations"
    if pkg not in sys.modules:
        ddir = derivations_dir()
        spec = importlib.util.spec_from_file_location(
            pkg, ddir / "__init__.py", submodule_search_locations=[str(ddir)]
        )
        module = importlib.util.module_from_spec(spec)
        sys.modules[pkg] = module
        spec.loader.exec_module(module)
    return importlib.import_module(f"{pkg}.{name}")


CACHE_ENV_VAR = "GIMBALSYM_CACHE_DIR"
"""Environment variable overriding the cache root of every gimbalsym cache."""


def cache_dir() -> Path:
    """The one gimbalsym cache root; not created here (only when a file is written).

    Returns
    -------
    pathlib.Path
        ``$GIMBALSYM_CACHE_DIR`` if that environment variable is set, otherwise the user cache
        directory of the platform: ``$XDG_CACHE_HOME/gimbalsym`` (default
        ``~/.cache/gimbalsym``) on Linux and other POSIX systems,
        ``~/Library/Caches/gimbalsym`` on macOS, ``%LOCALAPPDATA%\\gimbalsym\\Cache`` on
        Windows.  Each cache uses a sub-directory (``compiled``, ``hydro``).
    """
    env = os.environ.get(CACHE_ENV_VAR)
    if env:
        return Path(env).expanduser()
    if sys.platform.startswith("win"):
        base = Path(os.environ.get("LOCALAPPDATA") or Path.home() / "AppData" / "Local")
        return base / "gimbalsym" / "Cache"
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Caches" / "gimbalsym"
    xdg = os.environ.get("XDG_CACHE_HOME")
    base = Path(xdg).expanduser() if xdg else Path.home() / ".cache"
    return base / "gimbalsym"
