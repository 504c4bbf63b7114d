"""``gimbalsym control-simulate`` (issue 21): a time-domain run of the MPC in an irregular
sea, against the non-causal optimum of the same realisation."""

from __future__ import annotations

import json

from gimbalsym.cli import main


def test_mpc_run_is_below_the_noncausal_bound_and_writes_its_files(tmp_path, capsys):
    rc = main(["control-simulate", "--horizon-s", "3", "--out", str(tmp_path), "--json"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["trusted"]
    assert 0 < out["net_power_w"] < out["noncausal_net_power_w"]
    assert out["fraction_of_noncausal"] == out["net_power_w"] / out["noncausal_net_power_w"]
    assert out["transient_s"] == out["repeat_period_s"]  # whole steps of the two periods:
    assert abs(out["duration_s"] - 2 * out["repeat_period_s"]) <= out["step_s"] / 2
    stem = tmp_path / "control_simulate_driven_pendulum_mpc"
    assert stem.with_suffix(".png").stat().st_size > 1000
    assert stem.with_suffix(".nc").is_file()


def test_bad_input_exits_2_in_one_line_before_any_work(tmp_path, capsys):
    for argv, msg in ((["--horizon-s", "40"], "--horizon-s"),  # longer than the 29 s record
                      (["--horizon-s", "1", "--model", "simple_pendulum"], "cannot take"),
                      (["--horizon-s", "1", "--step-s", "0"], "--step-s"),
                      (["--horizon-s", "1", "--accel-psd", "nan"], "--accel-psd")):
        assert main(["control-simulate", *argv, "--out", str(tmp_path / "R")]) == 2
        err = capsys.readouterr().err
        assert msg in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
        assert not (tmp_path / "R").exists()
