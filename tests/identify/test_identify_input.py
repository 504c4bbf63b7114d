"""Records in and out of ``gimbalsym identify``: resampling on request, every bad record a
one-line exit 2 naming the value, the residual figure written with the results."""

from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import gimbalsym
from gimbalsym.cli import main
from gimbalsym.errors import InputError
from gimbalsym.identify import MeasuredRecord, read_record, resample, write_csv
from gimbalsym.identify.data import MAX_GAP


@pytest.fixture(scope="module")
def pendulum():
    return gimbalsym.load_model("simple_pendulum")


def _decay(model, t, x0=(0.4, 0.0)):
    p = model.parameter_vector({"c_visc_theta_p": 0.02, "tau_c_theta_p": 0.0})
    sol = solve_ivp(lambda _, x: np.asarray(model.ode(x, [], p)).ravel(), (0.0, t[-1]),
                    list(x0), t_eval=t, rtol=1e-11, atol=1e-12, method="DOP853")
    return sol.y[0]


def test_resampling_is_linear_interpolation_onto_the_median_step():
    rng = np.random.default_rng(1)
    t = np.cumsum(rng.uniform(0.008, 0.012, 400))
    y = 3.0 * t - 1.0  # linear interpolation is exact on a straight line
    rec = resample(t, {"theta_p": y}, {"theta_p": "rad"})
    assert rec.dt == pytest.approx(np.median(np.diff(t)), rel=1e-12)
    assert rec.time[0] == t[0] and rec.time[-1] <= t[-1] < rec.time[-1] + rec.dt
    assert np.allclose(rec.channels["theta_p"], 3.0 * rec.time - 1.0, rtol=0, atol=1e-12)
    coarse = resample(t, {"theta_p": y}, {"theta_p": "rad"}, dt=0.02)
    assert coarse.dt == pytest.approx(0.02, rel=1e-12)
    with pytest.raises(InputError, match="gap of"):
        tg = np.concatenate([t[:100], t[100:] + 1.0])
        resample(tg, {"theta_p": y}, {"theta_p": "rad"})
    with pytest.raises(InputError, match="NaN"):
        resample(t, {"theta_p": np.where(t > 2.0, np.nan, y)}, {"theta_p": "rad"})
    assert MAX_GAP == 2.0


def test_jittered_record_refused_then_fitted_when_resampled(tmp_path, pendulum, capsys):
    """Timestamps with +-0.5 ms jitter around 100 Hz: refused as non-uniform (exit 2, one
    line), fitted with --resample; the damping comes back within its interval."""
    rng = np.random.default_rng(7)
    t = np.arange(0.0, 6.0, 0.01) + rng.uniform(-0.0005, 0.0005, 600)
    t[0] = 0.0
    y = _decay(pendulum, np.sort(t)) + rng.normal(0.0, 0.002, t.size)
    path = tmp_path / "jitter.csv"
    path.write_text("time [s],theta_p [rad]\n" + "".join(
        f"{float(a)!r},{float(b)!r}\n" for a, b in zip(np.sort(t), y)))
    args = ["identify", "--model", "simple_pendulum", "--data", str(path), "--fit",
            "c_visc_theta_p", "--set", "tau_c_theta_p=0"]
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not uniformly sampled" in err[0] and "--resample" in err[0]
    out = tmp_path / "res"
    code = main([*args, "--resample", "median", "--out", str(out), "--json"])
    doc = json.loads(capsys.readouterr().out)
    lo, hi = doc["parameters"]["c_visc_theta_p"]["ci95"]
    assert code == 0 and lo < 0.02 < hi, doc["reasons"]
    png = (out / "residuals.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000


def _csv(path, header, rows):
    path.write_text(header + "\n" + "".join(",".join(repr(float(v)) for v in r) + "\n"
                                             for r in rows))
    return path


@pytest.mark.parametrize("case, match", [
    ("nan", "NaN"),
    ("gap", "not uniformly sampled"),
    ("non_monotonic", "not increasing"),
    ("too_short", "shorter than the slowest mode"),
    ("unknown_channel", "has no channel 'phi_p'"),
    ("missing_unit", "has no unit"),
    ("wrong_unit", "needs rad"),
    ("missing_time_unit", "time column"),
])
def test_bad_records_exit_2_in_one_line(tmp_path, capsys, case, match):
    t = np.round(np.arange(0.0, 3.0, 0.01), 10)
    y = 0.3 * np.cos(6.0 * t)
    header = "time [s],theta_p [rad]"
    rows = list(zip(t, y))
    if case == "nan":
        rows[40] = (t[40], float("nan"))
    elif case == "gap":
        rows = rows[:100] + rows[110:]
    elif case == "non_monotonic":
        rows[50], rows[51] = rows[51], rows[50]
    elif case == "too_short":
        rows = rows[:50]  # 0.49 s: less than the pendulum's 1.06 s period
    elif case == "unknown_channel":
        header = "time [s],phi_p [rad]"
    elif case == "missing_unit":
        header = "time [s],theta_p"
    elif case == "wrong_unit":
        header = "time [s],theta_p [m/s]"
    elif case == "missing_time_unit":
        header = "time,theta_p [rad]"
    path = _csv(tmp_path / f"{case}.csv", header, rows)
    code = main(["identify", "--model", "simple_pendulum", "--data", str(path), "--fit",
                 "l_p"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1, err
    assert match in err[0] and "Traceback" not in err[0]


def test_bad_options_exit_2(tmp_path, pendulum, capsys):
    t = np.arange(0.0, 3.0, 0.01)
    path = write_csv(MeasuredRecord.from_arrays(t, {"theta_p": (_decay(pendulum, t), "rad")}),
                     tmp_path / "ok.csv")
    for extra, match in ((["--resample", "-0.01"], "--resample = -0.01 is out of range"),
                         (["--fit", "L_p"], "no parameter")):
        args = ["identify", "--model", "simple_pendulum", "--data", str(path), "--fit", "l_p"]
        code = main(args[:-2] + extra if extra[0] == "--fit" else args + extra)
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(err) == 1 and match in err[0], err
    with pytest.raises(InputError, match="resample dt"):
        read_record(path, resample=-1.0)


def test_residual_spectrum_is_welchs_and_white_noise_sits_on_its_level():
    from scipy.signal import welch

    from gimbalsym.identify.plots import _welch

    e = np.random.default_rng(5).normal(0.0, 0.003, 20_000)
    f, psd = _welch(e, 0.01)
    f_ref, psd_ref = welch(e, fs=100.0, nperseg=256)
    assert np.allclose(f, f_ref) and np.allclose(psd[1:-1], psd_ref[1:-1], rtol=1e-12)
    # white noise of variance sigma^2: one-sided density 2 sigma^2 dt (Parseval)
    assert np.mean(psd[1:-1]) == pytest.approx(2 * 0.003**2 * 0.01, rel=0.03)
