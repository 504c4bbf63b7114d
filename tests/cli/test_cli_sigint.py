"""Ctrl-C at any moment: one line, exit 130, no traceback, no partial files, clean resume."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

SWEEP = ["sweep", "--case", "B3", "--model", "full_gimbal", "--freq-hz", "0.8", "0.9", "1.0",
         "--base-angle-deg", "0", "45", "--duration-s", "30", "--no-plots"]


def _start(argv: list[str], err: Path) -> subprocess.Popen:
    """The CLI in a subprocess, stderr into ``err`` (so the test can see it has started)."""
    with err.open("w") as fh:
        return subprocess.Popen([sys.executable, "-m", "gimbalsym", *argv],
                                stdout=subprocess.DEVNULL, stderr=fh, text=True)


def _started(err: Path, proc: subprocess.Popen) -> bool:
    """The sweep's progress bar is up (the process is inside the command, not booting)."""
    return "B3 full_gimbal" in err.read_text() or proc.poll() is not None


def _parts(out: Path) -> list[Path]:
    return sorted(out.glob(".*.parts/*/f_*.nc"))


def _wait_for(cond, timeout: float = 120.0) -> bool:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if cond():
            return True
        time.sleep(0.02)
    return False


def _interrupt(proc: subprocess.Popen, err: Path) -> tuple[int, str]:
    proc.send_signal(signal.SIGINT)
    proc.wait(timeout=120)
    return proc.returncode, err.read_text()


def _assert_clean(code: int, err: str, out: Path) -> None:
    lines = [ln for ln in err.replace("\r", "\n").splitlines() if ln.strip()]
    assert "Traceback" not in err and "Exception ignored" not in err, err
    if code == 0:  # the run finished before the signal arrived
        return
    assert code == 130, err
    assert lines[-1] == "gimbalsym sweep: interrupted", err
    # before it: the resume line and the progress bar (tqdm, carriage returns)
    assert all(ln.startswith("resuming the sweep") or "B3 full_gimbal" in ln
               for ln in lines[:-1]), err
    assert not list(out.rglob("*.tmp")), "partial files left behind"
    final = out / "B3_full_gimbal.nc"
    if final.exists():
        # interrupted after the atomic rename of the result, while its parts were being
        # removed: the result is complete (it loads) and the leftover parts are the same
        # run's, which the next run clears
        import xarray as xr

        xr.load_dataset(final)


@pytest.mark.slow
def test_sigint_at_several_points_then_resume(tmp_path):
    out = tmp_path / "r"
    err = tmp_path / "stderr.txt"
    argv = [*SWEEP, "--out", str(out)]
    # inside the command: as the sweep loop starts, inside CasADi calls at several
    # times, and right after a part was written
    for delay in (0.0, 0.5, 1.2, 2.0, None):
        proc = _start(argv, err)
        assert _wait_for(lambda proc=proc: _started(err, proc))
        if delay is None:
            n = len(_parts(out))
            assert _wait_for(lambda n=n, proc=proc: len(_parts(out)) > n
                             or proc.poll() is not None)
        else:
            time.sleep(delay)
        code, text = _interrupt(proc, err)
        _assert_clean(code, text, out)
    # the interrupted sweep resumes and finishes; the result equals an uninterrupted run
    done = subprocess.run([sys.executable, "-m", "gimbalsym", *argv, "--no-progress"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    fresh = tmp_path / "fresh"
    ref = subprocess.run([sys.executable, "-m", "gimbalsym", *SWEEP, "--out", str(fresh),
                          "--no-progress"],
                         capture_output=True, text=True, timeout=300)
    assert ref.returncode == 0, ref.stderr
    import xarray as xr

    with xr.open_dataset(out / "B3_full_gimbal.nc") as a, \
            xr.open_dataset(fresh / "B3_full_gimbal.nc") as b:
        for name in ("rms_theta_p", "rms_phi_p", "mean_P_elec", "theta_p"):
            assert (a[name].values == b[name].values).all()
    assert not list(out.rglob("*.tmp")) and not list(out.glob(".*.parts"))


@pytest.mark.slow
def test_sigint_during_simulate(tmp_path):
    out, log = tmp_path / "out", tmp_path / "stderr.txt"
    proc = _start(["simulate", "--model", "full_gimbal", "--freq-hz", "0.9",
                   "--duration-s", "400", "--save", str(out / "run.nc")], log)
    assert _wait_for(lambda: "simulating 400 s" in log.read_text() or proc.poll() is not None)
    time.sleep(0.5)
    code, err = _interrupt(proc, log)
    assert "Traceback" not in err, err
    if code != 0:
        lines = err.strip().splitlines()
        assert code == 130 and lines[-1] == "gimbalsym simulate: interrupted", err
        assert all(ln.startswith("gimbalsym simulate: simulat") for ln in lines[:-1]), err  # status
        assert not out.exists() or list(out.iterdir()) == []


def test_interrupt_swallowed_inside_a_call_still_ends_as_interrupted(monkeypatch, capsys):
    """A Ctrl-C that a CasADi call swallowed, the command running to its end: exit 130."""
    import argparse

    import gimbalsym.cli as cli
    from gimbalsym.cli import _interrupt

    def handler(args):
        _interrupt._requested = True  # as SIGINT recorded, its exception swallowed
        return 0

    def parser():
        p = argparse.ArgumentParser(prog="gimbalsym")
        sub = p.add_subparsers(dest="command")
        sub.add_parser("models").set_defaults(handler=handler)
        return p

    monkeypatch.setattr(cli, "build_parser", parser)
    assert cli.main(["models"]) == 130
    assert capsys.readouterr().err.strip() == "gimbalsym models: interrupted"


def test_a_late_ctrl_c_is_ignored_once_the_process_command_ended():
    from gimbalsym.cli import _interrupt

    before = signal.getsignal(signal.SIGINT)
    try:
        with _interrupt.handling(ignore_after=True):
            assert signal.getsignal(signal.SIGINT) is _interrupt._handler
        assert signal.getsignal(signal.SIGINT) == signal.SIG_IGN
        with _interrupt.handling():  # in process (tests, notebooks): restored
            pass
        assert signal.getsignal(signal.SIGINT) == signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, before)
    with _interrupt.handling():
        pass
    assert signal.getsignal(signal.SIGINT) is before
