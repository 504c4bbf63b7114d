"""Faults for every command that writes results, by construction.

:data:`WRITERS` holds one small run of every sub-command that has ``--out``; a new
writing command fails :func:`test_every_writing_command_is_covered` until it is added.
For each: a SIGINT at a file boundary and a SIGKILL in the middle of writing a delivered
file (real signals, in subprocesses: ``tests/cli/_fault_runner.py``), with resumable
commands also killed in the middle of a part; then a rerun, which must remove what the
killed run left, finish, and deliver byte-for-byte the files of an undisturbed run.
The resumable commands' parts are then damaged (truncated, a bit flipped, one part
copied under another part's name) and each damage must be noticed in one ``note:``
line and recomputed, never merged; the caches likewise.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from gimbalsym.cli import build_parser, main
from gimbalsym.runner.netcdf import load_netcdf
from tests.conftest import seed_compiled_objects

HERE = Path(__file__).parent
ANALYTIC = ["--hydro-source", "analytic"]
GRID = [*ANALYTIC, "--n-omega", "25", "--omega-min", "1", "--omega-max", "25", "--chunk", "5"]

#: command -> the smallest run of it (``--out DIR`` is appended)
WRITERS: dict[str, list[str]] = {
    "regenerate": ["regenerate", "compound_pendulum"],
    "seastate": ["seastate", "--area", "99"],
    "sweep": ["sweep", "--case", "A1", "--model", "driven_pendulum", "--freq-hz", "0.8",
              "0.9", "--base-angle-deg", "0", "--duration-s", "30", "--no-progress"],
    "simulate": ["simulate", "--model", "driven_pendulum", "--freq-hz", "0.9",
                 "--duration-s", "30"],
    "compare": ["compare", "--case", "B3", "--freq-hz", "0.9", "--base-angle-deg", "0", "45",
                "--duration-s", "30", "--no-progress"],
    "ship-power": ["ship-power", "--n-omega", "40", "--heading-step", "90", "--sweep",
                   "headings", "--no-plots"],  # its plots: test_faults_results
    "optimise-pto": ["optimise-pto", "--model", "driven_pendulum", "--map", "--freq-hz",
                     "0.8", "1.0", "--base-angle-deg", "0", "45", "--no-progress"],
    "ship-simulate": ["ship-simulate", "--model", "ship_gimbal_2dof", "--config", "pto",
                      "--freq-hz", "0.9", "--wave-heading-deg", "165", "--duration-s", "6",
                      "--window-s", "3", *ANALYTIC, "--vm"],
    "ship-sweep": ["ship-sweep", "--model", "ship_gimbal_2dof", "--config", "pto",
                   "--freq-hz", "0.8", "0.9", "--wave-heading-deg", "165", "--duration-s",
                   "6", "--window-s", "3", *ANALYTIC, "--vm", "--no-progress"],
    "power-matrix": ["power-matrix", *GRID, "--hs-m", "0.02", "--tz-s", "1",
                     "--no-progress"],
    "harvest": ["harvest", *GRID, "--sea-area", "9", "--no-progress"],
    "sea-simulate": ["sea-simulate", "--hs-m", "0.02", "--tz-s", "1", "--duration-s", "30",
                     "--transient-s", "10", "--no-progress", *ANALYTIC, "--n-omega", "23",
                     "--omega-min", "1", "--omega-max", "12"],
    "control-simulate": ["control-simulate", "--horizon-s", "1", "--duration-s", "8",
                         "--transient-s", "2"],
    # a seeded synthetic decay of simple_pendulum (tests/identify's record, noise 2 mrad)
    "identify": ["identify", "--model", "simple_pendulum", "--data",
                 str(HERE / "data" / "pendulum_decay.csv"), "--fit", "c_visc_theta_p",
                 "--set", "tau_c_theta_p=0"],
}

#: commands that keep finished parts (``.<stem>.parts/``) and resume from them
RESUMABLE = ("sweep", "compare", "optimise-pto", "ship-sweep", "power-matrix", "harvest")

#: variables that are wall-clock measurements, not results
VOLATILE = {"solve_time"}


def _faults() -> list[tuple[str, str, str]]:
    """(command, mode, at): a SIGINT after its first file and a SIGKILL while writing a
    delivered file, for every command; a SIGKILL inside a part for the resumable ones
    (their 1st write is the run record ``key.json``, the 2nd the first part)."""
    out = []
    for cmd in WRITERS:
        out.append((cmd, "sigint-after", "2" if cmd in RESUMABLE else "1"))
        out.append((cmd, "sigkill-mid", "final"))
        if cmd in RESUMABLE:
            out.append((cmd, "sigkill-mid", "3"))
    return out


FAULTS = _faults()

#: every test here shares the module fixtures (about 12 + 30 runs of the commands)
pytestmark = pytest.mark.slow


def test_every_writing_command_is_covered():
    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    writing = {name for name, p in sub.choices.items()
               if any("--out" in a.option_strings for a in p._actions)}
    assert writing == set(WRITERS), (f"add a small run of {sorted(writing - set(WRITERS))} "
                                     f"to WRITERS (or remove {sorted(set(WRITERS) - writing)})")


def _variable(v) -> tuple:
    values = np.asarray(v.values)
    data = (values.tobytes() if values.dtype.kind in "biufcM"
            else repr([str(x) for x in values.ravel()]))
    return v.dims, values.dtype.kind, data, json.dumps(v.attrs, sort_keys=True, default=str)


def snapshot(d: Path) -> dict[str, object]:
    """Every file below ``d`` (hidden ones too: nothing may be left behind): a netCDF as
    its variables' bytes and attributes, any other file as its bytes."""
    out: dict[str, object] = {}
    for p in sorted(d.rglob("*")):
        if p.is_dir():
            continue
        rel = str(p.relative_to(d))
        if p.suffix == ".nc":
            ds = load_netcdf(p)
            out[rel] = ({k: _variable(v) for k, v in ds.variables.items() if k not in VOLATILE},
                        json.dumps(ds.attrs, sort_keys=True, default=str))
        else:
            out[rel] = p.read_bytes()
    return out


def _run(capsys, cmd: str, out: Path) -> tuple[int, str]:
    code = main([*WRITERS[cmd], "--out", str(out)])
    return code, capsys.readouterr().err


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    """One compiled-code and solver cache for the module (and its subprocesses)."""
    d = tmp_path_factory.mktemp("cache")
    # Seeded with a copy of the run's compiled code (the faults here are in the commands and
    # in this private copy, not in a cold compile: test_faults_compile and test_install
    # start cold), so the module does not spend a minute of gcc on code the run has built.
    seed_compiled_objects(d, index=True)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("GIMBALSYM_CACHE_DIR", str(d))
        yield d


@pytest.fixture(scope="module")
def references(cache, tmp_path_factory):
    """Every command undisturbed: its exit code and its files."""
    refs = {}
    for cmd in WRITERS:
        out = tmp_path_factory.mktemp(f"ref-{cmd}")
        code = main([*WRITERS[cmd], "--out", str(out)])
        refs[cmd] = (code, snapshot(out))
    return refs


@pytest.fixture(scope="module")
def faulted(references, tmp_path_factory):
    """Every fault of :data:`FAULTS`, run in subprocesses (three at a time)."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(HERE.parents[1]), os.environ.get("PYTHONPATH", "")])}

    def one(fault):
        cmd, mode, at = fault
        out = tmp_path_factory.mktemp(f"{cmd}-{mode}-{at}")
        proc = subprocess.run([sys.executable, str(HERE / "_fault_runner.py"), mode, at,
                               "--", *WRITERS[cmd], "--out", str(out)],
                              capture_output=True, text=True, env=env, timeout=600)
        return fault, (out, proc.returncode, proc.stderr)

    with ThreadPoolExecutor(3) as pool:
        return dict(pool.map(one, FAULTS))


def _lines(err: str) -> list[str]:
    return [ln for ln in err.replace("\r", "\n").splitlines() if ln.strip()]


@pytest.mark.parametrize("fault", FAULTS, ids=["-".join(f) for f in FAULTS])
def test_interrupted_run_leaves_no_partial_file_and_rerun_is_bit_exact(
        fault, faulted, references, capsys):
    cmd, mode, _ = fault
    out, code, err = faulted[fault]
    ref_code, ref_files = references[cmd]
    assert "Traceback" not in err and "Exception ignored" not in err, err
    if mode == "sigint-after":
        assert code == 130, err
        assert _lines(err)[-1] == f"gimbalsym {cmd}: interrupted", err
        assert not list(out.rglob("*.tmp")), "partial files left behind"
    else:
        assert code == -9, err
    # whatever the interrupted run delivered is complete and exactly the reference's
    for p in out.iterdir():
        if not p.name.startswith("."):
            assert snapshot(out).get(p.name) == ref_files[p.name], p.name
    left = list(out.rglob("*.tmp"))
    rerun, err = _run(capsys, cmd, out)
    assert rerun == ref_code, err
    assert "Traceback" not in err and "Warning:" not in err, err
    if left:  # a killed writer's temporaries: removed, and said so in one line
        assert "stale temporary file(s)" in err, err
    assert snapshot(out) == ref_files


def _parts(out: Path) -> list[Path]:
    return sorted(p for p in out.glob(".*.parts/*/*.nc"))


def _keep_parts(monkeypatch):
    from gimbalsym.runner.store import PartStore

    monkeypatch.setattr(PartStore, "discard", lambda self: None)
    monkeypatch.setattr(shutil, "rmtree", lambda *a, **k: None)


def _flip(path: Path, seed: int) -> None:
    data = bytearray(path.read_bytes())
    rng = np.random.default_rng(seed)
    i = int(rng.integers(len(data)))
    data[i] ^= 1 << int(rng.integers(8))
    path.write_bytes(bytes(data))


DAMAGES = ("truncate", "bit-flip", "wrong-name")


def _decoded(path: Path) -> object:
    """``path``'s content as :func:`snapshot` sees it (``None``: unreadable)."""
    try:
        return snapshot(path.parent)[path.name]
    except Exception:  # noqa: BLE001 - any reader error: unreadable
        return None


@pytest.mark.parametrize("cmd", RESUMABLE)
def test_damaged_parts_are_noticed_and_recomputed(cmd, references, tmp_path, monkeypatch,
                                                  capsys):
    ref_code, ref_files = references[cmd]
    if cmd == "ship-sweep":  # one frequency per part: the two frequencies give two parts
        from gimbalsym.simulation import ship_campaign

        monkeypatch.setattr(ship_campaign, "PART_FREQUENCIES", 1)
    # One run keeps its parts; each damage starts from a copy of them at the run's own path
    # (the command is deterministic: the copy is what a fresh run would leave).
    out, pristine = tmp_path / "run", tmp_path / "pristine"
    with monkeypatch.context() as mp:
        _keep_parts(mp)
        assert _run(capsys, cmd, out)[0] == ref_code
    shutil.copytree(out, pristine)
    for damage in DAMAGES:
        if out.exists():
            shutil.rmtree(out)
        shutil.copytree(pristine, out)
        parts = _parts(out)
        assert len(parts) >= 2, parts
        for p in out.iterdir():  # the delivered files go: the parts alone are resumed
            if not p.name.startswith("."):
                p.unlink()
        victim = parts[-1]
        before = snapshot(victim.parent)[victim.name]
        if damage == "truncate":
            victim.write_bytes(victim.read_bytes()[: victim.stat().st_size // 2])
        elif damage == "bit-flip":
            _flip(victim, seed=len(cmd))
        else:  # another part's file (its own key inside) under this part's name
            shutil.copyfile(parts[0], victim)
        damaged = _decoded(victim)
        code, err = _run(capsys, cmd, out)
        assert code == ref_code, err
        notes = [ln for ln in _lines(err) if "finished part" in ln]
        if damage == "bit-flip" and not notes:
            # a flip the reader never sees (padding): what was served is what was computed
            assert damaged == before
        else:
            assert len(notes) == 1 and notes[0].startswith(f"gimbalsym {cmd}: note: "), err
            assert victim.name in notes[0] and "recomputing it" in notes[0], err
        assert "Warning" not in err, err
        assert snapshot(out) == ref_files, damage


CACHE_FAULTS = [("simulate", "truncate"), ("simulate", "bit-flip"),
                ("optimise-pto", "truncate"), ("sea-simulate", "bit-flip")]


@pytest.mark.parametrize("cmd, damage", CACHE_FAULTS, ids=["-".join(f) for f in CACHE_FAULTS])
def test_damaged_caches_are_rebuilt_with_a_note(cmd, damage, cache, references, tmp_path):
    """Every entry of a copy of the warm cache (compiled objects, NLP solvers) damaged;
    a fresh process (no entry held in memory) rebuilds what it uses, says so in one line
    each, and delivers the reference's files."""
    ref_code, ref_files = references[cmd]
    copy = tmp_path / "cache"
    shutil.copytree(cache, copy)
    entries = [p for p in copy.rglob("*") if p.is_file() and p.suffix != ".sha256"]
    assert entries
    for i, p in enumerate(entries):
        if damage == "truncate":
            p.write_bytes(p.read_bytes()[: p.stat().st_size // 3])
        else:
            _flip(p, seed=i)
    out = tmp_path / "out"
    env = {**os.environ, "GIMBALSYM_CACHE_DIR": str(copy), "PYTHONPATH": os.pathsep.join(
        [str(HERE.parents[1]), os.environ.get("PYTHONPATH", "")])}
    res = subprocess.run([sys.executable, "-m", "gimbalsym", *WRITERS[cmd], "--out", str(out)],
                         capture_output=True, text=True, env=env, timeout=600)
    assert res.returncode == ref_code, res.stderr
    notes = [ln for ln in _lines(res.stderr) if "rebuilding it" in ln]
    assert notes and all(ln.startswith(f"gimbalsym {cmd}: note: ") for ln in notes), res.stderr
    assert "Traceback" not in res.stderr and "Warning" not in res.stderr, res.stderr
    assert snapshot(out) == ref_files
