"""MkDocs hook: API reference pages and executed notebooks, generated at build time.

- One API page per package under ``gimbalsym/`` (found on disk, so a new sub-package appears
  without editing anything), rendered by mkdocstrings from the numpy-style docstrings.
- The notebooks in ``notebooks/`` are executed top to bottom, one kernel per core at a time
  (``GIMBALSYM_DOCS_JOBS`` kernels if set), each in a temporary working directory with the
  repository on ``PYTHONPATH`` and the inline matplotlib backend, so their figures are
  embedded, and handed to mkdocs-jupyter, which renders them with their outputs.  A failing
  cell fails the build.  The notebooks run their full settings (the published site);
  ``GIMBALSYM_NOTEBOOK_QUICK=1`` in the environment selects their short ones, as the test
  suite does.  ``GIMBALSYM_DOCS_EXECUTED=DIR`` hands over notebooks :func:`execute_all`
  already executed into ``DIR`` instead (the test suite executes them once for its notebook
  tests and this build).

docs/hooks/maths.py renders the maths to MathML and docs/hooks/sphinx_roles.py (a griffe
extension, mkdocs.yml) turns the docstrings' Sphinx roles into cross-references.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from mkdocs.plugins import event_priority
from mkdocs.structure.files import File, Files

REPO = Path(__file__).resolve().parents[2]
NOTEBOOK_TIMEOUT_S = 600

_tmp: list[Path] = []


def api_packages() -> list[str]:
    """``gimbalsym`` and its direct sub-packages (each page also renders everything below it)."""
    root = REPO / "gimbalsym"
    subs = sorted(p.parent.name for p in root.glob("*/__init__.py"))
    return ["gimbalsym", *(f"gimbalsym.{s}" for s in subs)]


def _api_page(package: str) -> str:
    if package == "gimbalsym":  # the face only: its sub-packages have their own pages
        # The face's functions are lazy attributes (no import cost), which a static reader
        # cannot follow: document each at the module that defines it.
        import ast

        tree = ast.parse((REPO / "gimbalsym" / "__init__.py").read_text(encoding="utf-8"))
        lazy = next(ast.literal_eval(n.value) for n in tree.body if isinstance(n, ast.Assign)
                    and any(getattr(t, "id", "") == "_LAZY" for t in n.targets))
        entries = "".join(f"\n::: {module}.{name}\n" for name, module in lazy.items())
        return "# The package face (`import gimbalsym`)\n\n::: gimbalsym\n" + entries
    return f"# `{package}`\n\n::: {package}\n    options:\n      show_submodules: true\n"


def _execute(path: Path, out_dir: Path) -> Path:
    import nbclient
    import nbformat

    workdir = out_dir / f"run-{path.stem}"
    workdir.mkdir()
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")]))
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=NOTEBOOK_TIMEOUT_S, kernel_name="python3",
                                     resources={"metadata": {"path": str(workdir)}})
    client.execute(env=env)
    target = out_dir / "notebooks" / path.name
    target.parent.mkdir(exist_ok=True)
    nbformat.write(nb, target)
    return target


def execute_all(paths: list[Path], out_dir: Path) -> list[Path]:
    """Execute ``paths`` into ``out_dir/notebooks/`` (working directories ``out_dir/run-*``),
    one kernel per core at a time; a failing cell raises."""
    # One kernel per core at a time: the build mostly waits on the notebooks' computations.
    jobs = int(os.environ.get("GIMBALSYM_DOCS_JOBS") or os.cpu_count() or 1)
    with ThreadPoolExecutor(max_workers=max(1, min(len(paths), jobs))) as pool:
        return list(pool.map(lambda path: _execute(path, out_dir), paths))  # re-raises


def on_config(config):
    nav = config.get("nav")
    if nav is not None:  # the API section is appended here, so it lists every package
        nav.append({"API reference": [f"api/{p}.md" for p in api_packages()]})
    return config


@event_priority(100)  # before mkdocs-jupyter's on_files, which picks up the .ipynb files
def on_files(files: Files, config) -> Files:
    for package in api_packages():
        files.append(File.generated(config, f"api/{package}.md", content=_api_page(package)))
    paths = sorted((REPO / "notebooks").glob("*.ipynb"))
    given = os.environ.get("GIMBALSYM_DOCS_EXECUTED")
    if given:
        out_dir = Path(given)
        missing = [p.name for p in paths if not (out_dir / "notebooks" / p.name).is_file()]
        if missing:
            raise FileNotFoundError(f"GIMBALSYM_DOCS_EXECUTED={given}: no executed "
                                    f"{', '.join(missing)} in its notebooks/ folder")
    else:
        out_dir = Path(tempfile.mkdtemp(prefix="gimbalsym-docs-"))
        _tmp.append(out_dir)
        execute_all(paths, out_dir)
    for path in paths:
        # A real file under a temporary src_dir (mkdocs-jupyter wraps it and reads its path).
        files.append(File(f"notebooks/{path.name}", src_dir=str(out_dir),
                          dest_dir=config["site_dir"],
                          use_directory_urls=config["use_directory_urls"]))
    return files


def on_post_build(config) -> None:
    while _tmp:
        shutil.rmtree(_tmp.pop(), ignore_errors=True)
