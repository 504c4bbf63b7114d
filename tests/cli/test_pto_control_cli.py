"""``gimbalsym optimise-pto --control ...`` (issue 21)."""

from __future__ import annotations

import json

from gimbalsym.cli import main

POINT = ["optimise-pto", "--model", "driven_pendulum", "--freq-hz", "0.8", "--amplitude-m",
         "0.01", "--starts", "1"]


def test_spring_damper_beats_the_damper_and_writes_its_files(tmp_path, capsys):
    rc = main([*POINT, "--control", "spring-damper", "--out", str(tmp_path), "--json"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["trusted"]
    ref = out["damping_reference"]
    assert out["net_power_w"] > 1.2 * ref["net_power_w"] > 0
    assert out["power_back_w"] > 0  # reactive: power flows back into the joint
    assert abs(out["verified_power_w"] - out["net_power_w"]) < 0.01 * out["net_power_w"]
    stem = "pto_control_driven_pendulum_spring-damper_0.8Hz_0deg"
    assert (tmp_path / f"{stem}.png").stat().st_size > 1000
    assert (tmp_path / f"{stem}.nc").is_file()


def test_text_report_names_power_back_and_binding_limits(capsys):
    rc = main([*POINT, "--control", "reactive", "--max-torque-nm", "0.03", "--no-progress"])
    text = capsys.readouterr().out
    assert rc == 0
    assert "mean net electrical power" in text and "vs constant damping" in text
    assert "power flowing back into the joints" in text
    assert "binding limits: max_torque[theta_p]" in text


def test_infeasible_limits_and_bad_combinations_exit_2(capsys):
    rc = main([*POINT, "--control", "optimal", "--max-angle-deg", "0.5", "--max-torque-nm",
               "0.001", "--no-progress"])
    assert rc == 2
    assert "the limits cannot be met" in capsys.readouterr().err
    for extra, msg in ((["--control", "reactive", "--power-flow", "passive"], "contradicts"),
                       (["--control", "saturated", "--no-generator-limits"], "saturates"),
                       (["--generator", "ideal"], "--control other than damping"),
                       (["--control", "optimal", "--map"], "--map"),
                       (["--control", "optimal", "--objective", "electrical"], "--objective")):
        assert main([*POINT, *extra]) == 2
        err = capsys.readouterr().err
        assert msg in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_latching_through_the_command_is_confirmed_in_the_time_domain(capsys):
    rc = main([*POINT, "--control", "latch", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert rc == 0 and out["trusted"] and out["control"] == "latch"
    assert out["net_power_w"] > 5 * out["damping_reference"]["net_power_w"]
    assert abs(out["verified_power_w"] - out["net_power_w"]) < 0.01 * out["net_power_w"]
    assert out["audit_w"]["brake"] > 0  # the brake's loss is in the energy audit
