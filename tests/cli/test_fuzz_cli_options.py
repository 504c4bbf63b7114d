"""Every numeric option of every sub-command, by construction, gets bad values.

The sub-commands and their options are enumerated from ``build_parser()`` (a command
added later is covered without editing this file, once it has a valid base argument
list in :data:`BASE`).  Each numeric option gets NaN, +-inf, a negative number, zero, a
huge number, an empty string and a value of the wrong type, and each list option a
repeated value; every such call must end

* with exit code 2,
* with exactly one line on stderr, naming the option (``--freq-hz``, ``freq-hz`` or
  ``freq_hz``), and no traceback,
* with nothing created under ``--out`` (nor in the working directory),
* within :data:`BUDGET_S` (the validation runs before any work: no hydrodynamics load, no
  BEM solve, no integration).

A value that is valid for one option (zero amplitude, a negative pivot coordinate, an
infinite depth) is listed in :data:`VALID` with its reason; everything else is expected
to be refused.  The counts tried and held per category are printed (``pytest -s``).
"""

from __future__ import annotations

import argparse
import signal
import time
from collections import Counter
from pathlib import Path

import pytest

from gimbalsym.cli import build_parser, main

BUDGET_S = 4.0
"""Longest a refused call may take [s] (the first call also imports CasADi)."""

#: A small valid argument list per command: option -> values (``None``: a flag).
BASE: dict[str, dict[str, list[str]]] = {
    "models": {}, "show": {"": ["full_gimbal"]}, "regenerate": {"": ["simple_pendulum"]},
    "seastate": {"--hs": ["1"], "--tz": ["5"]},
    "sweep": {"--case": ["A1"], "--model": ["driven_pendulum"], "--no-progress": [],
              "--no-plots": []},
    "simulate": {"--model": ["full_gimbal"], "--freq-hz": ["0.9"]},
    "compare": {"--case": ["B3"], "--no-progress": []},
    "ship-power": {},
    "optimise-pto": {"--model": ["driven_pendulum"], "--freq-hz": ["0.8"], "--no-verify": []},
    "control-simulate": {"--horizon-s": ["1"], "--no-progress": []},
    "ship-simulate": {"--model": ["ship_gimbal_2dof"], "--config": ["free"],
                      "--freq-hz": ["0.9"], "--no-progress": []},
    "ship-sweep": {"--model": ["ship_gimbal_2dof"], "--config": ["free"],
                   "--freq-hz": ["0.9"], "--wave-heading-deg": ["180"], "--no-progress": []},
    "power-matrix": {"--no-progress": []},
    "harvest": {"--sea-area": ["16"], "--no-progress": []},
    "sea-simulate": {"--hs-m": ["0.03"], "--tz-s": ["1"], "--no-progress": []},
    "retrofit": {},
    "identify": {"--model": ["simple_pendulum"], "--data": ["record.csv"], "--fit": ["l_p"]},
}

#: Base lists for options that belong to another kind of input than the command's base.
ALT_BASE: dict[tuple[str, str], dict[str, list[str]]] = {
    ("seastate", "--area"): {},
    ("sea-simulate", "--sea-area"): {"--sea-area": ["16"], "--no-progress": []},
    ("sea-simulate", "--length-ratio"): {"--sea-area": ["16"], "--no-progress": []},
    ("sea-simulate", "--seed"): {"--hs-m": ["0.03"], "--tz-s": ["1"], "--no-progress": []},
    ("optimise-pto", "--wave-heading-deg"): {"--model": ["ship_gimbal_2dof"],
                                             "--freq-hz": ["0.8"], "--no-verify": []},
    ("optimise-pto", "--wave-amplitude-m"): {"--model": ["ship_gimbal_2dof"],
                                             "--freq-hz": ["0.8"], "--no-verify": []},
}

#: A valid value of options without a usable default (for lists and nargs=N).
GOOD: dict[str, str] = {"--freq-hz": "0.9", "--base-angle-deg": "0", "--hs-m": "0.03",
                        "--tz-s": "1", "--te-s": "1", "--sea-area": "16", "--pivot-m": "0",
                        "--history": "40", "--x0": "0", "--area-weight": "1",
                        "--heading-weight": "1", "--wave-heading-deg": "180"}

#: (option, category) pairs whose value is valid, with the reason.
VALID: dict[tuple[str, str], str] = {
    ("--pivot-m", "negative"): "a coordinate from the ship's CG",
    ("--pivot-m", "zero"): "a coordinate from the ship's CG",
    ("--x0", "negative"): "an initial state", ("--x0", "zero"): "an initial state (rest)",
    ("--x0", "duplicate"): "an initial state may repeat a value",
    ("--wave-amplitude-m", "zero"): "calm water (>= 0)",
    ("--amplitude-m", "zero"): "no base motion (>= 0)",
    ("--wave-heading-deg", "zero"): "following seas", ("--base-angle-deg", "zero"): "along x_p",
    ("--seed", "zero"): "seed 0", ("--seed", "huge"): "any non-negative integer seeds",
    ("--transient-s", "zero"): "no discarded start (>= 0)",
    ("--speed", "zero"): "a ship at rest",
    ("--speed-kn", "zero"): "a ship at rest", ("--speed-m-s", "zero"): "a ship at rest",
    ("--depth", "inf"): "deep water",
    ("--history", "zero"): "a time window from t = 0",
    ("--area-weight", "duplicate"): "equal weights", ("--heading-weight", "duplicate"):
        "equal weights",
}

_FLOAT = {"nan": "nan", "inf": "inf", "-inf": "-inf", "negative": "-1", "zero": "0",
          "huge": "1e308", "empty": "", "wrong type": "abc"}
_INT = {"negative": "-1", "zero": "0", "huge": "1" + "0" * 30, "empty": "",
        "wrong type": "2.5", "nan": "nan"}


def _commands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


def _numeric(parser: argparse.ArgumentParser) -> list[argparse.Action]:
    return [a for a in parser._actions if a.option_strings and a.help != argparse.SUPPRESS
            and a.type in (int, float)]


def _argv(command: str, base: dict[str, list[str]], option: str, values: list[str],
          out: Path | None, exclusive: set[str]) -> list[str]:
    argv = [command]
    for name, vals in base.items():
        if name == option or name in exclusive:
            continue
        argv += vals if name == "" else [name, *vals]
    argv += [option, *values]
    if out is not None:
        argv += ["--out", str(out)]
    return argv


def _values(action: argparse.Action, category: str, bad: str) -> list[str]:
    good = GOOD.get(action.option_strings[0])
    if good is None and action.default not in (None, argparse.SUPPRESS):
        good = str(action.default[0] if isinstance(action.default, list) else action.default)
    if category == "duplicate":
        return [good, good]  # type: ignore[list-item]
    if isinstance(action.nargs, int) and action.nargs > 1:
        return [bad] + [good] * (action.nargs - 1)  # type: ignore[list-item]
    return [bad]


class _TooSlow(Exception):
    pass


def _alarm(signum, frame):  # noqa: ARG001
    raise _TooSlow


def _call(argv: list[str]):
    """Exit code of ``main(argv)`` in-process, ``"slow"`` past :data:`BUDGET_S`."""
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, BUDGET_S)
    try:
        return main(argv)
    except SystemExit as exc:
        return exc.code
    except _TooSlow:
        return "slow"
    except Exception as exc:  # noqa: BLE001 - reported by the caller
        return f"raised {type(exc).__name__}: {exc}"
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _cases():
    for command, parser in _commands().items():
        for action in _numeric(parser):
            option = action.option_strings[0]
            table = _INT if action.type is int else _FLOAT
            cats = dict(table)
            if action.nargs in ("+", "*"):
                cats["duplicate"] = ""
            for category, bad in cats.items():
                if (option, category) not in VALID:
                    yield command, parser, action, category, bad


def test_every_command_has_a_base_argument_list():
    assert set(_commands()) <= set(BASE), (
        f"add a valid base argument list to BASE for {sorted(set(_commands()) - set(BASE))}")


def _warm_imports() -> None:
    """Import what the validation steps import, before the time budget applies (an
    alarm inside an import would leave a half-imported module behind)."""
    import importlib

    for name in ("casadi", "xarray", "scipy.signal", "gimbalsym.harvest",
                 "gimbalsym.harvest.timedomain", "gimbalsym.simulation.ship_campaign",
                 "gimbalsym.simulation.campaign", "gimbalsym.runner.executor"):
        importlib.import_module(name)
    from gimbalsym.numeric.loader import load_model

    for model in ("ship_gimbal_2dof", "ship_full_gimbal", "full_gimbal", "gimbal_2dof",
                  "driven_pendulum"):
        load_model(model)


def test_bad_numeric_values_of_every_option_are_refused_before_work(capsys, tmp_path,
                                                                    monkeypatch):
    import gimbalsym.cli as cli

    _warm_imports()
    top = build_parser()  # one parser for every call: its construction is 50-100 ms
    monkeypatch.setattr(cli, "build_parser", lambda: top)
    monkeypatch.chdir(tmp_path)
    work = tmp_path / "cwd"
    work.mkdir()
    monkeypatch.chdir(work)
    tried: Counter = Counter()
    held: Counter = Counter()
    failures: list[str] = []
    seconds: Counter = Counter()
    for k, (command, parser, action, category, bad) in enumerate(_cases()):
        option = action.option_strings[0]
        has_out = any("--out" in a.option_strings for a in parser._actions)
        out = tmp_path / f"out{k}" if has_out else None
        exclusive = {o for g in parser._mutually_exclusive_groups
                     if action in g._group_actions for a in g._group_actions
                     for o in a.option_strings}
        base = ALT_BASE.get((command, option), BASE[command])
        argv = _argv(command, base, option, _values(action, category, bad), out,
                     exclusive)
        tried[category] += 1
        t0 = time.perf_counter()
        rc = _call(argv)
        seconds[command] += time.perf_counter() - t0
        err = capsys.readouterr().err
        lines = [ln for ln in err.strip().splitlines() if ": note: " not in ln]
        names = {option, option.lstrip("-"), option.lstrip("-").replace("-", "_")}
        problems = []
        if rc != 2:
            problems.append(f"exit {rc}")
        if len(lines) != 1 or "Traceback" in err:
            problems.append(f"{len(lines)} stderr lines")
        elif not any(n in lines[0] for n in names):
            problems.append(f"message does not name {option}: {lines[0][:160]!r}")
        if out is not None and out.exists():
            problems.append("created --out")
        if any(work.iterdir()):
            problems.append(f"wrote {sorted(p.name for p in work.iterdir())}")
            for p in work.iterdir():
                p.unlink() if p.is_file() else None
        if problems:
            failures.append(f"{' '.join(argv[:1] + argv[-4:])} [{category}]: "
                            f"{'; '.join(problems)}")
        else:
            held[category] += 1
    print("\ncategory        tried  held")
    for c in tried:
        print(f"{c:<14} {tried[c]:>6} {held[c]:>5}")
    print("seconds per command: " + ", ".join(f"{c} {t:.1f}" for c, t in seconds.items()))
    print("\n".join(failures))
    assert not failures, f"{len(failures)} of {sum(tried.values())} not refused as the " \
                         "contract says:\n" + "\n".join(failures)


@pytest.mark.parametrize("command", [c for c, p in _commands().items()
                                     if any("--out" in a.option_strings for a in p._actions)])
def test_empty_out_writes_nothing(command, capsys, tmp_path, monkeypatch):
    """``--out ''`` is refused in one line with exit 3 (docs/cli.md: "--out ... empty"),
    never taken as the working directory."""
    monkeypatch.chdir(tmp_path)
    argv = _argv(command, BASE[command], "--out", [""], None, set())
    rc = _call(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 3 and len(err) == 1 and "--out" in err[0], (rc, err)
    assert list(tmp_path.iterdir()) == []
