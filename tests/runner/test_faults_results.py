"""Issue 18 items 4, 6 and 12: results, parts, plots, workers and caches under faults.

4. A result or part is reused only if its content checksum holds and it carries the
   key of its inputs: a doubled value, a flipped bit or a part under another part's
   name is recomputed with one ``note:`` line, never served.
6. Ctrl-C with ``--workers 2`` is one ``interrupted`` line (exit 130, workers silent);
   plots are written atomically; a killed writer's temporaries are removed by the next
   run (only those whose process is gone).
12. A compiled-code cache whose objects cannot be loaded (a ``noexec`` mount) falls back
   to the CasADi VM with one ``note:`` line, on every compiled path.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from gimbalsym.cli import main
from gimbalsym.runner.netcdf import load_netcdf, save_netcdf
from gimbalsym.runner.store import PartStore, load_result, seal
from gimbalsym.simulation.ship_campaign import load_result as load_ch6

HERE = Path(__file__).parent
SHIP_SWEEP = ["ship-sweep", "--model", "ship_gimbal_2dof", "--config", "pto", "--freq-hz",
              "0.9", "--wave-heading-deg", "165", "--duration-s", "6", "--window-s", "3",
              "--hydro-source", "analytic", "--vm", "--no-progress", "--no-plots", "--json"]
RESULT = "ch6_ship_gimbal_2dof_pto.nc"
GRID = ["--hydro-source", "analytic", "--n-omega", "25", "--omega-min", "1", "--omega-max",
        "25", "--chunk", "5", "--no-progress"]


def _env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(HERE.parents[1]), os.environ.get("PYTHONPATH", "")])}


def _notes(err: str, prog: str) -> list[str]:
    return [ln for ln in err.splitlines() if ln.startswith(f"gimbalsym {prog}: note: ")]


# --------------------------------------------------------------------------- item 4
@pytest.fixture(scope="module")
def ship_sweep(tmp_path_factory):
    """A finished ship-sweep: its directory, JSON document and result dataset."""
    out = tmp_path_factory.mktemp("ship-sweep")
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(io.StringIO()):
        assert main([*SHIP_SWEEP, "--out", str(out)]) == 0
    return out, json.loads(buf.getvalue()), load_netcdf(out / RESULT)


def test_a_doubled_value_in_a_result_is_recomputed_not_served(ship_sweep, tmp_path, capsys):
    """Was: the rerun reported the doubled mean_P_elec with exit 0."""
    src, doc, ds = ship_sweep
    shutil.copy(src / RESULT, tmp_path / RESULT)
    edited = load_netcdf(tmp_path / RESULT)  # stacked: measures on (f, heading, measure)
    edited["measures"].loc[{"measure": "mean_P_elec"}] *= 2
    save_netcdf(edited, tmp_path / RESULT)  # run key and (now wrong) checksum kept
    assert main([*SHIP_SWEEP, "--out", str(tmp_path)]) == 0
    out, err = capsys.readouterr()
    notes = _notes(err, "ship-sweep")
    assert len(notes) == 1 and "its content does not match its checksum" in notes[0], err
    assert "recomputing it" in notes[0] and err.count("\n") == 1, err
    got = json.loads(out)
    assert got["runs"] == doc["runs"]  # the computed numbers, not the doubled ones
    fresh = load_ch6(tmp_path / RESULT)
    assert np.array_equal(fresh["mean_P_elec"].values, load_ch6(src / RESULT)["mean_P_elec"].values)


def test_an_intact_result_is_reused_silently(ship_sweep, tmp_path, capsys, monkeypatch):
    src, doc, _ = ship_sweep
    shutil.copy(src / RESULT, tmp_path / RESULT)
    from gimbalsym.simulation import ship_campaign

    monkeypatch.setattr(ship_campaign, "_ship_part", lambda *a, **k: pytest.fail("recomputed"))
    assert main([*SHIP_SWEEP, "--out", str(tmp_path)]) == 0
    out, err = capsys.readouterr()
    assert err == "" and json.loads(out)["runs"] == doc["runs"]


def _time_bytes(path: Path) -> tuple[int, int]:
    """File offset and size [bytes] of the (uncompressed, contiguous) ``time`` data."""
    import h5py

    with h5py.File(path, "r") as f:
        d = f["time"]
        return int(d.id.get_offset()), int(d.id.get_storage_size())


def test_single_bit_flips_in_a_result_are_never_served(ship_sweep, tmp_path):
    """Was: 3 of 120 single-bit flips in ``time`` were served as computed.

    120 seeded flips, as the user's: 100 in the ``time`` data (each changes a value the
    reader sees: all must be caught) and 20 anywhere in the file (caught, or invisible to
    the reader: then what would be served is exactly what was computed)."""
    src, _, ds = ship_sweep
    pristine = (src / RESULT).read_bytes()
    offset, size = _time_bytes(src / RESULT)
    rng = np.random.default_rng(18)
    where = [offset + int(i) for i in rng.integers(size, size=100)]
    where += [int(i) for i in rng.integers(len(pristine), size=20)]
    key = ds.attrs["gimbalsym_run_key"]
    caught = invisible = 0
    for i in where:
        data = bytearray(pristine)
        data[i] ^= 1 << int(rng.integers(8))
        (tmp_path / RESULT).write_bytes(bytes(data))
        with warnings.catch_warnings(record=True) as rec:
            warnings.simplefilter("always")
            got = load_result(tmp_path / RESULT, lambda d: None if d.attrs.get(
                "gimbalsym_run_key") == key else "another run")
        noted = [w for w in rec if "is not reused" in str(w.message)]
        if got is None:
            assert len(noted) == 1
            caught += 1
        else:
            assert not noted
            assert got.identical(_unsealed(ds)), i
            invisible += 1
    assert caught >= 100 and caught + invisible == 120
    print(f"bit flips: {caught} caught, {invisible} invisible to the reader (served "
          f"identical), 0 served altered")


def _unsealed(ds):
    out = ds.copy()
    out.attrs.pop("gimbalsym_checksum", None)
    return out


def test_a_part_copied_under_another_parts_name_is_not_merged(tmp_path):
    import xarray as xr

    store = PartStore(tmp_path / "r.nc", {"kind": "test", "n": 1})
    store.prepare()
    for name, v in (("a", 1.0), ("b", 2.0)):
        store.save(name, xr.Dataset({"x": ("i", np.array([v]))}))
    assert float(store.load("b")["x"][0]) == 2.0
    shutil.copyfile(store.path("a"), store.path("b"))  # content and checksum intact
    with pytest.warns(UserWarning, match=r"finished part .*b\.nc is not used: it belongs to "
                      r"other inputs \(another run or another part"):
        assert store.load("b") is None
    assert not store.path("b").exists() and store.load("a") is not None


def test_a_sealed_result_detects_edited_attributes(tmp_path):
    import xarray as xr

    ds = seal(xr.Dataset({"x": ("i", np.arange(3.0))}, attrs={"model": "m"}))
    ds.attrs["model"] = "other"
    save_netcdf(ds, tmp_path / "r.nc")
    with pytest.warns(UserWarning, match="does not match its checksum"):
        assert load_result(tmp_path / "r.nc", lambda d: None) is None


# --------------------------------------------------------------------------- item 6
def test_ctrl_c_with_two_workers_is_one_line(tmp_path):
    """Was: two 40-line KeyboardInterrupt tracebacks from the workers before exit 130."""
    pytest.importorskip("distributed")
    argv = [sys.executable, "-m", "gimbalsym", "ship-sweep", "--model", "ship_gimbal_2dof",
            "--config", "pto", "--freq-hz", "0.8", "0.85", "0.9", "0.95", "--wave-heading-deg",
            "165", "--duration-s", "30", "--window-s", "3", "--hydro-source", "analytic",
            "--vm", "--workers", "2", "--out", str(tmp_path / "r"), "--no-plots"]
    err = tmp_path / "err.txt"
    with err.open("w") as fh:
        # its own process group, signalled as a whole: a terminal's Ctrl-C
        proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=fh, env=_env(),
                                start_new_session=True)
    t0 = time.monotonic()
    while "ship_gimbal_2dof pto" not in err.read_text() and proc.poll() is None:
        assert time.monotonic() - t0 < 300
        time.sleep(0.05)
    time.sleep(1.0)  # the workers are running parts
    os.killpg(proc.pid, signal.SIGINT)
    assert proc.wait(timeout=120) == 130
    text = err.read_text()
    lines = [ln for ln in text.replace("\r", "\n").splitlines() if ln.strip()]
    assert lines[-1] == "gimbalsym ship-sweep: interrupted", text
    assert "Traceback" not in text and "KeyboardInterrupt" not in text, text
    # before it only the progress bar (and, on a loaded machine, Dask's note that its
    # event loop was slow, which is about the load, not the interrupt)
    assert all("ship_gimbal_2dof pto" in ln or "unresponsive" in ln
               for ln in lines[:-1]), text
    t0 = time.monotonic()
    while True:  # and no worker outlives the command
        try:
            os.killpg(proc.pid, 0)
        except ProcessLookupError:
            break
        assert time.monotonic() - t0 < 30, "worker processes left running"
        time.sleep(0.2)


def test_every_savefig_goes_through_the_atomic_writer():
    root = HERE.parents[1] / "gimbalsym"
    offenders = [str(p.relative_to(root)) for p in root.rglob("*.py")
                 if p.name != "files.py" and re.search(r"\.savefig\(", p.read_text())]
    assert offenders == []


@pytest.mark.parametrize("argv, png", [
    (["power-matrix", *GRID, "--hs-m", "0.02", "--tz-s", "1"], "power_matrix_ship_gimbal_2dof.png"),
    (["harvest", *GRID, "--sea-area", "9"], "harvest_ship_gimbal_2dof.png"),
], ids=["power-matrix", "harvest"])
def test_an_interrupted_plot_leaves_no_partial_png(argv, png, tmp_path, monkeypatch, capsys):
    """Was: SIGINT left a 124-byte PNG, SIGKILL a 0-byte one."""
    from matplotlib.figure import Figure

    def interrupted(self, fname, **kw):
        Path(fname).write_bytes(b"\x89PNG" + bytes(120))  # 124 bytes, then Ctrl-C
        raise KeyboardInterrupt

    monkeypatch.setattr(Figure, "savefig", interrupted)
    assert main([*argv, "--out", str(tmp_path)]) == 130
    assert capsys.readouterr().err.strip().endswith("interrupted")
    assert not (tmp_path / png).exists() and not list(tmp_path.glob("*.tmp"))
    assert not list(tmp_path.glob(".*.tmp"))


def _dead_pid() -> int:
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    return proc.pid


def test_a_killed_writers_temporaries_are_removed_and_a_live_ones_kept(tmp_path, capsys):
    """Was: a SIGKILL during the final write left ``.power_matrix_*.nc.<random>.tmp`` that
    no later run removed."""
    name = "power_matrix_ship_gimbal_2dof.nc"
    dead = tmp_path / f".{name}.{_dead_pid()}.k1ll3d_x.tmp"
    live = tmp_path / f".{name}.{os.getppid()}.l1ve_abc.tmp"  # a running process's
    other = tmp_path / ".notes.txt.tmp"  # not of our naming pattern
    for p in (dead, live, other):
        p.write_bytes(b"partial")
    assert main(["power-matrix", *GRID, "--hs-m", "0.02", "--tz-s", "1", "--no-plots",
                 "--out", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    notes = _notes(err, "power-matrix")
    assert len(notes) == 1 and "removed 1 stale temporary file(s)" in notes[0], err
    assert dead.name in notes[0]
    assert not dead.exists() and live.exists() and other.exists()


# --------------------------------------------------------------------------- item 12
UNLOADABLE = """
import sys
import gimbalsym.numeric.compile as c

def load_object(so):
    raise OSError(f"{so}: failed to map segment from shared object")

c.load_object = load_object
from gimbalsym.cli import main
sys.exit(main(sys.argv[1:]))
"""

SEA = ["sea-simulate", "--hs-m", "0.02", "--tz-s", "1", "--duration-s", "30", "--transient-s",
       "10", "--no-progress", "--hydro-source", "analytic", "--n-omega", "23", "--omega-min",
       "1", "--omega-max", "12", "--json"]
SHIP = ["ship-simulate", "--model", "ship_gimbal_2dof", "--config", "pto", "--freq-hz", "0.9",
        "--wave-heading-deg", "165", "--duration-s", "6", "--window-s", "3",
        "--hydro-source", "analytic", "--json"]


def _run_with_cache(argv: list[str], cache: Path, *, unloadable: bool):
    env = {**_env(), "GIMBALSYM_CACHE_DIR": str(cache)}
    cmd = ([sys.executable, "-c", UNLOADABLE] if unloadable
           else [sys.executable, "-m", "gimbalsym"])
    return subprocess.run([*cmd, *argv], capture_output=True, text=True, env=env,
                          timeout=600)


def _same_numbers(a: dict, b: dict) -> None:
    """The VM and the compiled code: the same operations, equal to round-off."""
    for k, v in a.items():
        if isinstance(v, float):
            assert v == pytest.approx(b[k], rel=1e-9, abs=1e-12), k


@pytest.mark.slow
@pytest.mark.parametrize("argv", [SEA, SHIP], ids=["sea-simulate", "ship-simulate"])
def test_an_unloadable_cache_falls_back_to_the_vm_with_one_note(argv, tmp_path):
    """Was: exit 3 "failed to map segment" (a noexec cache): the loader raises as there."""
    normal = _run_with_cache(argv, tmp_path / "ok", unloadable=False)
    assert normal.returncode in (0, 1), normal.stderr
    res = _run_with_cache(argv, tmp_path / "noexec", unloadable=True)
    assert res.returncode == normal.returncode, res.stderr
    prog = argv[0]
    notes = _notes(res.stderr, prog)
    vm = [n for n in notes if "cannot be loaded" in n]
    assert len(vm) == 1, res.stderr
    assert "failed to map segment from shared object" in vm[0] and "CasADi VM" in vm[0]
    assert "Traceback" not in res.stderr and "Warning" not in res.stderr, res.stderr
    _same_numbers(json.loads(res.stdout), json.loads(normal.stdout))


def _noexec_mount(path: Path) -> bool:
    path.mkdir()
    try:
        r = subprocess.run(["mount", "-t", "tmpfs", "-o", "noexec,size=64m", "tmpfs",
                            str(path)], capture_output=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return False
    return r.returncode == 0


def test_a_real_noexec_cache_falls_back_to_the_vm(tmp_path):
    mnt = tmp_path / "noexec"
    if not _noexec_mount(mnt):
        pytest.skip("cannot mount a tmpfs here (needs CAP_SYS_ADMIN); the monkeypatched "
                    "loader test covers the same path")
    try:
        res = _run_with_cache(SHIP, mnt, unloadable=False)
    finally:
        subprocess.run(["umount", str(mnt)], capture_output=True, timeout=60)
    assert res.returncode in (0, 1), res.stderr
    vm = [n for n in _notes(res.stderr, "ship-simulate") if "cannot be loaded" in n]
    assert len(vm) == 1 and "CasADi VM" in vm[0], res.stderr
    assert "Traceback" not in res.stderr


def test_power_matrix_time_domain_prints_the_part_notices(tmp_path, monkeypatch, capsys):
    """Was: ``power-matrix --time-domain`` dropped the "recomputing" notices."""
    argv = ["power-matrix", "--hydro-source", "analytic", "--n-omega", "49", "--omega-min",
            "1", "--omega-max", "25", "--no-progress", "--time-domain", "--seeds", "2",
            "--duration-s", "40", "--transient-s", "10", "--hs-m", "0.03", "--tz-s", "1",
            "--no-plots", "--out", str(tmp_path)]
    with monkeypatch.context() as mp:
        mp.setattr(PartStore, "discard", lambda self: None)
        mp.setattr(shutil, "rmtree", lambda *a, **k: None)
        first = main(argv)
    capsys.readouterr()
    parts = sorted(tmp_path.glob(".*.parts/*/*.nc"))
    assert parts
    (tmp_path / "power_matrix_time_domain_ship_gimbal_2dof.nc").unlink()
    parts[0].write_bytes(parts[0].read_bytes()[:100])
    assert main(argv) == first
    notes = _notes(capsys.readouterr().err, "power-matrix")
    assert any(parts[0].name in n and "recomputing it" in n for n in notes), notes
