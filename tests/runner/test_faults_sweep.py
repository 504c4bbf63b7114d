"""Fault injection into resumable sweeps: foreign, truncated and altered parts, stale
temporaries, concurrent writers, a full disk, and interrupts by SIGINT/SIGTERM/SIGKILL
compared bit for bit with an uninterrupted run."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import warnings

import numpy as np
import pytest

from gimbalsym.errors import InsufficientSpaceError, OutputLockedError, SweepPartWarning
from gimbalsym.provenance import content_hash, parse_header
from gimbalsym.runner import store
from gimbalsym.runner.netcdf import load_netcdf, save_netcdf
from gimbalsym.simulation import campaign as cp

FREQS = (0.9, 1.2, 1.3)
SMALL = {"frequencies_hz": FREQS, "headings_deg": (0.0, 45.0), "duration": 6.0,
         "window": 5.0}
CASE, MODEL = "B3", "full_gimbal"


class Stop(Exception):
    pass


def _stop_after(n):
    done = []

    def hook(f_hz):
        done.append(f_hz)
        if len(done) >= n:
            raise Stop

    return hook


def assert_bitwise_equal(a, b):
    """Same variables, coordinates, dtypes, attributes and bytes."""
    assert sorted(a.variables) == sorted(b.variables)
    for name in a.variables:
        va, vb = a[name].variable, b[name].variable
        assert va.dims == vb.dims and va.dtype == vb.dtype, name
        assert va.attrs == vb.attrs, name
        assert np.asarray(va.values).tobytes() == np.asarray(vb.values).tobytes(), name
    assert a.attrs == b.attrs


@pytest.fixture(scope="module")
def settings():
    return cp.CampaignSettings(**SMALL)


@pytest.fixture(scope="module")
def reference(settings, tmp_path_factory):
    """An uninterrupted sweep, as written to and read back from disk."""
    out = tmp_path_factory.mktemp("ref")
    cp.run_campaign(CASE, MODEL, settings=settings, out_dir=out, progress=False)
    return load_netcdf(cp.result_path(out, CASE, MODEL))


def _parts(out):
    return sorted(out.glob(f".{CASE}_{MODEL}.parts/*/f_*.nc"))


@pytest.fixture(scope="module")
def stopped(settings, tmp_path_factory):
    """``stopped(n)``: the folder of a sweep stopped after ``n`` parts, run once per ``n``
    for the module (the sweep is deterministic: each test works on a copy of it)."""
    runs = {}

    def run(n):
        if n not in runs:
            out = tmp_path_factory.mktemp(f"stopped-{n}")
            with pytest.raises(Stop):
                cp.run_campaign(CASE, MODEL, settings=settings, out_dir=out, progress=False,
                                on_block=_stop_after(n))
            runs[n] = out
        return runs[n]

    return run


@pytest.fixture
def interrupted(stopped):
    """``interrupted(out, n)``: ``out`` holds a sweep stopped after ``n`` parts (a copy of
    :func:`stopped`'s); its parts."""
    def copy(out, n=1):
        shutil.copytree(stopped(n), out, dirs_exist_ok=True)
        parts = _parts(out)
        assert len(parts) == n
        return parts

    return copy


def _resume(settings, out):
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        cp.run_campaign(CASE, MODEL, settings=settings, out_dir=out, progress=False)
    notes = [str(w.message) for w in rec if issubclass(w.category, SweepPartWarning)]
    return load_netcdf(cp.result_path(out, CASE, MODEL)), notes


def test_resume_is_bitwise_identical(settings, reference, tmp_path, interrupted):
    interrupted(tmp_path, 2)
    ds, notes = _resume(settings, tmp_path)
    assert notes == []
    assert_bitwise_equal(ds, reference)
    assert int(ds["trusted"].sum()) == 6 and ds.attrs["n_untrusted"] == 0
    assert ds.attrs["trust_summary"].startswith("all 6 runs trusted")
    assert 0 < float(ds["accuracy_estimate"].max()) < 1e-4
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"{CASE}_{MODEL}.nc"]


def test_part_of_another_model_artefact_is_recomputed(settings, reference, tmp_path,
                                                      monkeypatch, repo, interrupted):
    """Regenerating the model between interrupt and resume: no old part is merged."""
    interrupted(tmp_path, 2)
    gen = tmp_path / "generated"
    gen.mkdir()
    for f in (repo / "generated").glob("*.py"):
        text = f.read_text(encoding="utf-8")
        if f.stem == MODEL:  # a regenerated artefact: new body, valid stamps
            fields, body = parse_header(text)
            body += "\n# regenerated with another prototype constant\n"
            head = text.split("\n", 4)
            head[3] = f"# content-sha256: {content_hash(body)}"
            text = "\n".join(head[:4]) + "\n" + body
        (gen / f.name).write_text(text, encoding="utf-8")
    monkeypatch.setenv("GIMBALSYM_GENERATED_DIR", str(gen))
    ds, notes = _resume(settings, tmp_path)
    assert len(notes) == 1 and "2 finished part(s)" in notes[0]
    assert "changed: model_sha256" in notes[0] and "\n" not in notes[0]
    assert_bitwise_equal(ds, reference)  # (the edit changed no numbers, only the key)


@pytest.mark.parametrize("damage", ["truncate", "empty", "garbage", "alter", "restamp_other"])
def test_damaged_part_is_recomputed_with_a_notice(settings, reference, tmp_path, damage,
                                                  interrupted):
    (part,) = interrupted(tmp_path, 1)
    data = part.read_bytes()
    if damage == "truncate":
        part.write_bytes(data[: len(data) // 2])
    elif damage == "empty":
        part.write_bytes(b"")
    elif damage == "garbage":
        part.write_bytes(os.urandom(len(data)))
    else:
        ds = load_netcdf(part)
        if damage == "alter":  # a changed value, stamp kept: the checksum catches it
            # parts are stored stacked (store.stack_variables): alter rms_theta_p there
            (name,) = [v for v in ds.data_vars if "rms_theta_p" in
                       json.loads(ds[v].attrs.get("gimbalsym_names", "[]"))]
            k = json.loads(ds[name].attrs["gimbalsym_names"]).index("rms_theta_p")
            ds[name].values[k, 0, 1] *= 1.0001
        else:
            ds.attrs[store.KEY_ATTR] = "0" * 16
        part.unlink()
        save_netcdf(ds, part)
    ds, notes = _resume(settings, tmp_path)
    assert len(notes) == 1 and str(part) in notes[0] and "recomputing" in notes[0]
    assert "\n" not in notes[0]
    assert_bitwise_equal(ds, reference)


def test_stale_temporaries_are_removed(settings, reference, tmp_path, interrupted):
    interrupted(tmp_path, 1)
    key_dir = next(tmp_path.glob(f".{CASE}_{MODEL}.parts/*"))
    stale = [tmp_path / f".{CASE}_{MODEL}.nc.abc123.tmp",
             tmp_path / f".{CASE}_{MODEL}_rms.png.x1y2.tmp",
             key_dir / ".f_1.2.nc.q9w8.tmp"]
    other = tmp_path / f".{CASE}_{MODEL}_thesis.nc.zzz.tmp"  # another result's: kept
    for p in [*stale, other]:
        p.write_bytes(b"\0" * 1000)
    ds, _ = _resume(settings, tmp_path)
    assert not any(p.exists() for p in stale) and other.exists()
    assert_bitwise_equal(ds, reference)


def test_second_writer_gets_a_clear_error(settings, tmp_path):
    final = cp.result_path(tmp_path, CASE, MODEL)
    with store.output_lock(final):
        with pytest.raises(OutputLockedError, match="another sweep is writing here"):
            cp.run_campaign(CASE, MODEL, settings=settings, out_dir=tmp_path, progress=False)
    assert not list(tmp_path.glob(".*.parts"))
    assert not store.lock_path(final).exists()  # released and removed


def test_concurrent_sweeps_in_two_processes(settings, tmp_path, repo, reference):
    code = ("import sys; from gimbalsym.simulation import campaign as cp\n"
            f"s = cp.CampaignSettings(frequencies_hz={FREQS!r}, headings_deg=(0.0, 45.0), "
            "duration=6.0, window=5.0)\n"
            "from gimbalsym.errors import OutputLockedError\n"
            "try:\n"
            f"    cp.run_campaign({CASE!r}, {MODEL!r}, settings=s, out_dir=sys.argv[1], "
            "progress=False)\n"
            "except OutputLockedError as e:\n"
            "    print('LOCKED', e); sys.exit(3)\n")
    procs = [subprocess.Popen([sys.executable, "-c", code, str(tmp_path)], cwd=repo,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    results = [(p.wait(timeout=300), p.stdout.read(), p.stderr.read()) for p in procs]
    rcs = sorted(r[0] for r in results)
    assert rcs in ([0, 0], [0, 3]), results  # both finished in turn, or one was refused
    for rc, out, err in results:
        assert "Traceback" not in err
        if rc == 3:
            assert "another sweep is writing here" in out
    assert_bitwise_equal(load_netcdf(cp.result_path(tmp_path, CASE, MODEL)), reference)


def test_full_disk_fails_clearly_and_loses_nothing(settings, reference, tmp_path,
                                                  monkeypatch):
    import shutil as _sh

    real = _sh.disk_usage
    calls = []

    def usage(path):
        calls.append(path)
        u = real(path)
        # room for two parts, not for the third one (nor the final file)
        free = 0 if len(calls) > 2 else u.free
        return type(u)(u.total, u.total - free, free)

    monkeypatch.setattr(store.shutil, "disk_usage", usage)
    with pytest.raises(InsufficientSpaceError, match="not enough free disk space"):
        cp.run_campaign(CASE, MODEL, settings=settings, out_dir=tmp_path, progress=False)
    parts = sorted(tmp_path.glob(f".{CASE}_{MODEL}.parts/*/f_*.nc"))
    assert [p.name for p in parts] == ["f_0.9.nc", "f_1.2.nc"]
    assert not list(tmp_path.rglob("*.tmp"))
    monkeypatch.setattr(store.shutil, "disk_usage", real)
    ds, notes = _resume(settings, tmp_path)
    assert notes == []
    assert_bitwise_equal(ds, reference)


def test_near_frequencies_never_share_a_part(tmp_path):
    s1 = cp.CampaignSettings(frequencies_hz=(0.9, 0.9000001), headings_deg=(30.0,),
                             duration=6.0, window=5.0)
    ds = cp.run_campaign("A1", "driven_pendulum", settings=s1, out_dir=tmp_path,
                         progress=False)
    assert ds.sizes["frequency"] == 2
    assert ds["rms_theta_p"].values[0, 0] != ds["rms_theta_p"].values[1, 0]


_SIGNAL_CHILD = """
import os, signal, sys
# a shell's background job starts with SIGINT ignored; the child must see it as a user would
signal.signal(signal.SIGINT, signal.default_int_handler)
from gimbalsym.simulation import campaign as cp
sig, after = int(sys.argv[2]), int(sys.argv[3])
s = cp.CampaignSettings(frequencies_hz={freqs!r}, headings_deg=(0.0, 45.0), duration=6.0,
                       window=5.0)
n = []
def hook(f_hz):
    n.append(f_hz)
    if len(n) == after:
        os.kill(os.getpid(), sig)
if after == 0:  # killed while a part is being written
    import gimbalsym.runner.store as st
    real = st.PartStore.save
    def save(self, name, ds):
        import gimbalsym.runner.netcdf as r
        real_w = r.atomic_write
        def w(path, writer):
            def half(p):
                writer(p)
                os.kill(os.getpid(), sig)
            return real_w(path, half)
        r.atomic_write = w
        try:
            real(self, name, ds)
        finally:
            r.atomic_write = real_w
    st.PartStore.save = save
try:
    cp.run_campaign({case!r}, {model!r}, settings=s, out_dir=sys.argv[1], progress=False,
                    on_block=hook)
except KeyboardInterrupt:
    sys.exit(130)
"""


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGKILL],
                         ids=["SIGINT", "SIGTERM", "SIGKILL"])
@pytest.mark.parametrize("after", [0, 1, 2], ids=["mid-write", "after-1", "after-2"])
def test_interrupted_sweeps_resume_bit_for_bit(settings, reference, tmp_path, repo, sig,
                                               after):
    code = _SIGNAL_CHILD.format(freqs=FREQS, case=CASE, model=MODEL)
    r = subprocess.run([sys.executable, "-c", code, str(tmp_path), str(int(sig)), str(after)],
                       cwd=repo, capture_output=True, text=True, timeout=300)
    assert r.returncode != 0, "the child was not interrupted"
    final = cp.result_path(tmp_path, CASE, MODEL)
    assert not final.exists()
    parts = sorted(tmp_path.glob(f".{CASE}_{MODEL}.parts/*/f_*.nc"))
    assert len(parts) == after
    killed_mid_write = after == 0 and sig != signal.SIGINT
    ds, notes = _resume(settings, tmp_path)
    # the only notice: the half-written part's temporary, removed (its writer is dead)
    assert notes == ([f"removed 1 stale temporary file(s) an interrupted run left in "
                      f"{notes[0].split(' left in ')[1]}"] if killed_mid_write and notes else [])
    assert len(notes) == int(killed_mid_write)
    assert_bitwise_equal(ds, reference)
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == [final.name], left  # no temporaries, lock or parts left behind
