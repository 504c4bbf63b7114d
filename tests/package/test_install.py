"""Installation: the README's first command works on a fresh machine; regenerate finds the source.

The slow test builds an empty virtual environment (no system site packages) in a temporary
directory, copies the repository's tracked files into it, and runs the README's set-up command
exactly as README.md spells it.  It uses pip's ordinary cache, so a warm machine installs from
wheels already downloaded.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
import venv
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]


def readme_setup_commands() -> list[str]:
    """The ```bash blocks of the README's "Set-up" section, in order."""
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    match = re.search(r"^## Set-up.*?(?=^## )", readme, flags=re.S | re.M)
    assert match, "README.md has no '## Set-up' section"
    return [b.strip() for b in re.findall(r"```bash\n(.*?)\n```", match.group(0), flags=re.S)]


def copy_tracked_files(dest: Path) -> None:
    """Copy the files git tracks (their working-tree versions), as a fresh clone would have."""
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True,
                            check=True).stdout.decode()
    files = [f for f in listed.split("\0") if f]
    assert "pyproject.toml" in files and "README.md" in files
    for rel in files:
        src = REPO / rel
        if src.is_file():  # a tracked file deleted in the working tree is not copied
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)


def venv_env(venv_dir: Path, cache: Path) -> dict[str, str]:
    """Environment of a user who activated ``venv_dir`` (nothing leaks from this test run)."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "GIMBALSYM_GENERATED_DIR",
                        "MPLBACKEND", "PYTHONNOUSERSITE")}
    env["VIRTUAL_ENV"] = str(venv_dir)
    env["PATH"] = str(venv_dir / "bin") + os.pathsep + env.get("PATH", "")
    env["GIMBALSYM_CACHE_DIR"] = str(cache)
    env["PYTHONNOUSERSITE"] = "1"
    return env


def _installed_layout(tmp_path: Path) -> Path:
    """A site-packages-like folder: gimbalsym/ with derivations/ and generated/ inside it."""
    site = tmp_path / "site"
    skip = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copytree(REPO / "gimbalsym", site / "gimbalsym", ignore=skip)
    shutil.copytree(REPO / "derivations", site / "gimbalsym" / "derivations", ignore=skip)
    shutil.copytree(REPO / "generated", site / "gimbalsym" / "generated", ignore=skip)
    return site


def _run_cli(args: list[str], *, cwd: Path, env: dict[str, str],
             python: str = sys.executable) -> subprocess.CompletedProcess:
    code = "import sys; from gimbalsym.cli import main; sys.exit(main(sys.argv[1:]))"
    return subprocess.run([python, "-c", code, *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=600)


def _snapshot(directory: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(directory.glob("*")) if p.is_file()}


def test_readme_setup_section_has_the_main_job_and_the_test_command():
    commands = readme_setup_commands()
    assert len(commands) >= 2
    assert commands[0].startswith("pip install .") and "gimbalsym sweep" in commands[0]
    assert "--out results" in commands[0]
    assert commands[1] == 'pip install ".[test]" && python -m pytest'


def test_the_suite_runs_on_every_core_and_prints_its_slowest_tests():
    """Issue 17: the README's ``python -m pytest`` runs the whole suite on every core and
    ends with its slowest durations (pyproject.toml's addopts)."""
    config = (REPO / "pyproject.toml").read_text(encoding="utf-8")  # (no tomllib on 3.10)
    section = config[config.index("[tool.pytest.ini_options]"):]
    addopts = re.search(r'^addopts = "(.*)"$', section, flags=re.M).group(1).split()
    durations = [int(a.split("=")[1]) for a in addopts if a.startswith("--durations=")]
    assert len(durations) == 1 and durations[0] >= 10, addopts
    assert addopts[addopts.index("-n") + 1] == "auto" and "--dist" in addopts
    assert not [a for a in addopts if a in ("-m", "-k", "--deselect", "--ignore")]


def test_regenerate_acts_on_the_source_tree(monkeypatch):
    from gimbalsym import paths

    monkeypatch.delenv("GIMBALSYM_GENERATED_DIR", raising=False)
    assert paths.source_root() == REPO
    assert paths.regenerate_dir() == REPO / "generated"
    assert paths.derivations_dir().resolve() == (REPO / "derivations").resolve()


def test_regenerate_refuses_on_a_non_editable_install(tmp_path):
    site = _installed_layout(tmp_path)
    generated = site / "gimbalsym" / "generated"
    before = _snapshot(generated)
    env = {k: v for k, v in os.environ.items() if k != "GIMBALSYM_GENERATED_DIR"}
    env["PYTHONPATH"] = str(site)
    env["GIMBALSYM_CACHE_DIR"] = str(tmp_path / "cache")
    probe = subprocess.run(
        [sys.executable, "-c",
         "from gimbalsym import paths; print(paths.PACKAGE_DIR); print(paths.source_root())"],
        cwd=tmp_path, env=env, capture_output=True, text=True, check=True)
    assert probe.stdout.split() == [str(site / "gimbalsym"), "None"]

    r = _run_cli(["regenerate", "simple_pendulum"], cwd=tmp_path, env=env)
    assert r.returncode == 3, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
    assert "pip install -e ." in r.stderr and "--out DIR" in r.stderr
    assert r.stdout == ""
    assert _snapshot(generated) == before

    # An explicit --out still works there (it writes only where it is told to).
    out = tmp_path / "regen"
    r = _run_cli(["regenerate", "simple_pendulum", "--out", str(out)], cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stderr
    assert _snapshot(out)["simple_pendulum.py"] == before["simple_pendulum.py"]
    assert _snapshot(generated) == before


def _check_sweep_outputs(results: Path, stdout: str) -> None:
    import xarray as xr

    ncs = sorted(results.glob("*.nc"))
    assert len(ncs) == 1, sorted(p.name for p in results.iterdir())
    with xr.open_dataset(ncs[0], engine="h5netcdf") as ds:
        grid = {d: n for d, n in ds.sizes.items() if d != "time"}
        assert sorted(grid.values()) == [7, 8], ds.sizes  # Table 5.2: 8 frequencies x 7 angles
        coords = {d: np.asarray(ds[d].values, float) for d in grid}
        freq = next(v for v in coords.values() if v.size == 8)
        angle = next(v for v in coords.values() if v.size == 7)
        np.testing.assert_allclose(freq, [0.7, 0.8, 0.9, 0.95, 1.0, 1.1, 1.2, 1.3])
        np.testing.assert_allclose(angle, np.arange(0.0, 91.0, 15.0))
        assert ds.sizes["time"] > 1000
        for q in ("theta_p", "phi_p"):
            rms = np.asarray(ds[f"rms_{q}"].values)
            assert rms.shape in ((8, 7), (7, 8)) and np.isfinite(rms).all() and rms.max() > 0
    pngs = sorted(results.glob("*.png"))
    assert len(pngs) >= 3, [p.name for p in pngs]
    for png in pngs:
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert "theta_p" in stdout and "phi_p" in stdout and ncs[0].name in stdout


@pytest.mark.slow
def test_readme_first_command_on_a_fresh_venv(tmp_path):
    command = readme_setup_commands()[0]
    src = tmp_path / "gimbalsym-clone"
    copy_tracked_files(src)
    venv_dir = tmp_path / "venv"
    t0 = time.perf_counter()
    venv.EnvBuilder(with_pip=True, system_site_packages=False, clear=True).create(venv_dir)
    t_venv = time.perf_counter() - t0
    env = venv_env(venv_dir, tmp_path / "cache")

    # The README's test command: its install half resolves in the same fresh venv.  A dry run
    # (resolution only) -- installing the whole test stack would double this test, and
    # running the suite from inside the suite would recurse.  It mostly waits on the package
    # index, so it runs beside the first command: from its own copy of the sources (two builds
    # in one tree would share its egg-info), and from nothing (--ignore-installed: it must
    # not read the site-packages the first command is installing into), as on a fresh venv.
    test_install = readme_setup_commands()[1].split("&&")[0].strip()
    assert test_install == 'pip install ".[test]"'
    src_test = tmp_path / "gimbalsym-clone-test-extra"
    copy_tracked_files(src_test)
    dry_run = test_install.replace("pip install", "pip install --dry-run --ignore-installed")
    t_dry = time.perf_counter()
    dry_out, dry_err = tmp_path / "dry-run.out", tmp_path / "dry-run.err"
    with open(dry_out, "w") as out, open(dry_err, "w") as err:  # no pipe to fill meanwhile
        dry = subprocess.Popen(["bash", "-c", dry_run], cwd=src_test, env=env, stdout=out,
                               stderr=err, stdin=subprocess.DEVNULL)
    try:
        t0 = time.perf_counter()
        r = subprocess.run(["bash", "-c", command], cwd=src, env=env, capture_output=True,
                           text=True, timeout=1500)
        t_cmd = time.perf_counter() - t0
        dry.wait(timeout=900)
    finally:
        if dry.poll() is None:
            dry.kill()
            dry.wait()
    t_dry = time.perf_counter() - t_dry
    print(f"fresh venv {t_venv:.1f} s; README command {t_cmd:.1f} s: {command}")
    assert r.returncode == 0, (r.stdout[-3000:], r.stderr[-3000:])
    assert "Traceback" not in r.stderr
    _check_sweep_outputs(src / "results", r.stdout)
    print(f"dry run of `{test_install}` (beside it): {t_dry:.1f} s")
    assert dry.returncode == 0, dry_err.read_text()[-3000:]
    dry_out = dry_out.read_text()
    assert "Would install" in dry_out and "pytest" in dry_out and "mkdocs" in dry_out

    # The install is the real thing: gimbalsym comes from the venv's site-packages, with no
    # system site packages behind it, and regenerate refuses to touch those copies.
    python = str(venv_dir / "bin" / "python")
    probe = subprocess.run(
        [python, "-c", "import gimbalsym.paths as p; print(p.PACKAGE_DIR); "
                       "print(p.source_root())"],
        cwd=tmp_path, env=env, capture_output=True, text=True, check=True)
    package_dir, root = probe.stdout.split()
    assert Path(package_dir).is_relative_to(venv_dir) and root == "None"
    generated = Path(package_dir) / "generated"
    before = _snapshot(generated)
    r = subprocess.run(["gimbalsym", "regenerate", "full_gimbal"], cwd=src, env=env,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 3 and "pip install -e ." in r.stderr, (r.stdout, r.stderr)
    assert _snapshot(generated) == before
    assert _snapshot(src / "generated") == _snapshot(REPO / "generated")


@pytest.mark.parametrize("pytest_exit", [0, 1, 5])
def test_ci_script_fails_unless_pytest_passes(tmp_path, pytest_exit):
    # .ci/run with stand-ins for pip and python: pytest's exit code, including 5 ("no tests
    # collected"), decides; ruff runs only after a passing suite, and its findings fail CI.
    (tmp_path / ".ci").mkdir()
    shutil.copy2(REPO / ".ci" / "run", tmp_path / ".ci" / "run")
    stubs = tmp_path / "stubs"
    stubs.mkdir()
    log = tmp_path / "calls.log"
    (stubs / "pip").write_text(f'#!/bin/sh\necho "pip $*" >> {log}\n')
    (stubs / "python").write_text(
        f'#!/bin/sh\necho "python $*" >> {log}\n'
        f'case "$2" in pytest) exit {pytest_exit};; ruff) exit 1;; esac\n')
    for stub in stubs.iterdir():
        stub.chmod(0o755)
    env = dict(os.environ, PATH=str(stubs) + os.pathsep + os.environ["PATH"])
    r = subprocess.run(["bash", str(tmp_path / ".ci" / "run")], env=env, capture_output=True,
                       text=True, timeout=60, stdin=subprocess.DEVNULL)
    calls = log.read_text().splitlines()
    assert calls[0] == 'pip install .[test]' and calls[1] == "python -m pytest"
    if pytest_exit:
        assert r.returncode == pytest_exit and len(calls) == 2
    else:  # the suite passed, then ruff ran (over the whole code base) and its finding failed
        assert r.returncode == 1
        assert calls[2] == "python -m ruff check gimbalsym tests derivations benchmarks " \
                           "setup.py docs/hooks"
