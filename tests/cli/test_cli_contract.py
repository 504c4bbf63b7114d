"""The CLI contract (docs/cli.md): option names, --json everywhere, exit codes, one-line errors."""

from __future__ import annotations

import json
import math

import pytest

from gimbalsym.cli import _COMMAND_MODULES, build_parser, main
from gimbalsym.cli._io import dumps, jsonable


def _strict(text: str):
    """json.loads that refuses NaN / Infinity (they are not JSON)."""
    def bad(token):
        raise ValueError(f"non-JSON constant {token}")

    return json.loads(text, parse_constant=bad)


def _run(argv, capsys):
    """(exit code, stdout, stderr) of an in-process ``gimbalsym`` call."""
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse usage errors and --version
        code = exc.code
    cap = capsys.readouterr()
    return code, cap.out, cap.err


# -- JSON --------------------------------------------------------------------------------
def test_jsonable_nan_to_null_and_numpy():
    np = pytest.importorskip("numpy")
    obj = {"a_w": float("nan"), "b": np.array([1.0, np.inf]), "c": np.float32(2.5),
           "d": (np.int64(3), np.bool_(True)), "e": {"f": -math.inf}}
    assert jsonable(obj) == {"a_w": None, "b": [1.0, None], "c": 2.5, "d": [3, True],
                             "e": {"f": None}}
    assert "NaN" not in dumps(obj) and _strict(dumps(obj))["b"] == [1.0, None]


SMALL_SWEEP = ["--duration-s", "30", "--freq-hz", "0.9", "--base-angle-deg", "0",
               "--no-progress"]


@pytest.mark.parametrize("argv", [
    ["models"],
    ["show", "driven_pendulum"],
    ["seastate", "--area", "99"],
    ["simulate", "--model", "driven_pendulum", "--freq-hz", "0.9", "--duration-s", "30"],
    ["sweep", "--case", "A1", "--model", "driven_pendulum", *SMALL_SWEEP],
    ["ship-power", "--n-omega", "100", "--heading-step", "45"],
    ["optimise-pto", "--model", "driven_pendulum", "--freq-hz", "0.8", "--no-verify",
     "--starts", "1"],
], ids=lambda a: a[0])
def test_every_command_emits_valid_json(argv, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, _ = _run([*argv, "--json"], capsys)
    assert code == 0
    _strict(out)
    assert list(tmp_path.iterdir()) == []  # nothing written without --out


def test_compare_and_regenerate_json(capsys, tmp_path):
    code, out, _ = _run(["compare", "--case", "B3", "--freq-hz", "0.9", "--base-angle-deg",
                         "0", "45", "--duration-s", "30", "--no-progress", "--json"], capsys)
    assert code == 0
    d = _strict(out)
    assert d["cases"][0]["case"] == "B3" and d["cases"][0]["runs"] == 2 and d["report"] is None
    code, out, _ = _run(["regenerate", "compound_pendulum", "--out", str(tmp_path),
                         "--json"], capsys)
    assert code == 0
    d = _strict(out)
    assert d["models"][0]["model"] == "compound_pendulum" and d["total_time_s"] > 0


def test_json_keys_carry_units(capsys):
    code, out, _ = _run(["simulate", "--model", "full_gimbal", "--freq-hz", "0.9",
                         "--base-angle-deg", "45", "--duration-s", "30", "--pto", "--json"],
                        capsys)
    assert code == 0
    d = _strict(out)
    assert d["freq_hz"] == 0.9 and d["base_angle_deg"] == 45.0 and d["amplitude_m"] == 0.01
    ss = d["steady_state"]
    assert ss["rms_theta_p_deg"] > 0.1 and ss["mean_P_elec_w"] > 0
    assert all(k.endswith(("_deg", "_rad_s", "_w")) for k in ss)
    assert d["energy_audit"]["base_work_j"] > 0 and d["trusted"] is True


def test_show_is_readable(capsys):
    code, out, _ = _run(["show", "full_gimbal", "--no-frequencies"], capsys)
    assert code == 0
    assert "0.9965900000000001" not in out and "| `m_outer` | 0.99659 |" in out
    assert "9.501e-07" in out
    assert "**Euler-Lagrange equation of theta_p" in out and "**kinetic energy T**" in out
    code, out, _ = _run(["show", "full_gimbal", "--json", "--no-frequencies"], capsys)
    labels = [e["label"] for e in _strict(out)["equations_latex"]]
    assert labels[:2] == ["Euler-Lagrange equation of theta_p (row 1 of M(q) q'' = f)",
                          "Euler-Lagrange equation of phi_p (row 2 of M(q) q'' = f)"]


# -- option names --------------------------------------------------------------------------
def _options(command: str) -> set[str]:
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return {o for a in sub.choices[command]._actions for o in a.option_strings
            if a.help != "==SUPPRESS=="}


def test_one_set_of_option_names():
    allowed_freq = {"--freq-hz"}
    for cmd in ("sweep", "simulate", "compare", "optimise-pto"):
        opts = _options(cmd)
        assert "--freq-hz" in opts and "--base-angle-deg" in opts and "--json" in opts
        assert "--set" in opts
        assert not {"--freq", "--freqs", "--heading", "--heading-deg", "--headings",
                    "--amplitude", "--duration", "--dt", "--jobs"} & opts
        assert {o for o in opts if o.startswith("--freq")} == allowed_freq
    assert "--wave-heading-deg" in _options("ship-power")
    for cmd in ("models", "show", "regenerate", "seastate", "compare", "ship-power"):
        assert "--json" in _options(cmd)
    # the ship and harvest commands: the ship's heading to the waves, never the base angle
    for cmd in ("ship-simulate", "ship-sweep", "power-matrix", "harvest"):
        opts = _options(cmd)
        assert {"--wave-heading-deg", "--json", "--set", "--out", "--model"} <= opts, cmd
        assert not {"--base-angle-deg", "--heading", "--heading-deg", "--freq"} & opts, cmd
    for cmd in ("ship-simulate", "ship-sweep"):
        assert {"--freq-hz", "--wave-amplitude-m", "--duration-s", "--dt-s"} <= _options(cmd)
    assert len(_COMMAND_MODULES) == 17


def test_version_and_deprecated_alias(capsys):
    from gimbalsym import __version__
    from gimbalsym.cli import _options

    _options._NOTED.clear()  # the note is once per process; earlier tests may have used it

    code, out, _ = _run(["--version"], capsys)
    assert code == 0 and out.strip() == f"gimbalsym {__version__}"
    code, out, err = _run(["simulate", "--model", "driven_pendulum", "--freq-hz", "0.9",
                           "--duration", "30", "--json"], capsys)
    assert code == 0 and _strict(out)["duration_s"] == 30.0
    assert "--duration is deprecated; use --duration-s" in err


def test_set_checks_relations_between_parameters(capsys):
    code, _, err = _run(["simulate", "--model", "driven_pendulum", "--freq-hz", "0.9",
                         "--set", "m_p=2.0", "--set", "l_p=0.3"], capsys)
    assert code == 2 and "parallel-axis theorem" in err


def test_set_overrides_parameters(capsys):
    base = ["simulate", "--model", "driven_pendulum", "--freq-hz", "0.9", "--duration-s", "30",
            "--json"]
    _, out, _ = _run(base, capsys)
    _, out2, _ = _run([*base, "--set", "m_p=1.3", "--set", "I_p=0.2"], capsys)
    a, b = _strict(out), _strict(out2)
    assert b["parameters_set"] == {"m_p": 1.3, "I_p": 0.2}
    assert b["steady_state"]["rms_theta_p_deg"] != a["steady_state"]["rms_theta_p_deg"]


# -- bad input: exit 2, one line, before any work ----------------------------------------------
SWEEP = ["sweep", "--case", "B3", "--model", "full_gimbal"]
SIM = ["simulate", "--model", "full_gimbal", "--freq-hz", "0.9"]
PTO = ["optimise-pto", "--model", "driven_pendulum"]


@pytest.mark.parametrize("argv, fragment", [
    ([*SWEEP, "--history", "5", "45"], "--history 5 45 is not a swept pair"),
    ([*SWEEP, "--freq-hz", "0.9", "0.9"], "--freq-hz lists 0.9 more than once"),
    ([*SWEEP, "--base-angle-deg", "720"], "--base-angle-deg = 720 deg is out of range"),
    ([*SWEEP, "--substeps", "0"], "--substeps = 0 is out of range"),
    ([*SWEEP, "--set", "m_pend=True"], "--set m_pend='True'"),
    ([*SWEEP, "--threads", "0"], "--threads = 0"),
    (["compare", "--freq-hz", "0.9", "--base-angle-deg", "45"],
     "--base-angle-deg must include 0 or 90"),
    (["compare", "--case", "B1"], "coupled cases"),
    ([*SIM, "--substeps", "0"], "--substeps = 0 is out of range"),
    ([*SIM, "--substeps", "1000000"], "--substeps = 1000000 is out of range"),
    ([*SIM, "--duration-s", "1e9"], "integration steps; the limit"),
    ([*SIM, "--plane", "phi_p"], "--plane applies to driven_pendulum only"),
    ([*SIM, "--save", "run.txt"], "the file type must be one of .nc, .csv"),
    ([*SIM, "--base-angle-deg", "720"], "--base-angle-deg = 720 deg"),
    ([*SIM, "--freq-hz", "nan"], "--freq-hz = nan Hz"),
    ([*SIM, "--set", "m_pend=-1"], "m_pend"),
    ([*SIM, "--set", "nope=1"], "has no parameter(s) ['nope']"),
    ([*SIM, "--set", "m_pend"], "must be NAME=VALUE"),
    ([*SIM, "--freq-hz", "abc"], "invalid float value: 'abc'"),
    ([*PTO, "--max-angle-deg", "-5"], "--max-angle-deg = -5 deg is out of range"),
    ([*PTO, "--max-angle-deg", "nan"], "--max-angle-deg = nan deg is out of range"),
    ([*PTO, "--friction-width", "0"], "--friction-width = 0 rad/s is out of range"),
    ([*PTO, "--freq-hz", "0.8", "0.9"], "takes one value for a single point"),
    (["ship-power", "--wave-heading-deg", "720"], "--wave-heading-deg = 720 deg"),
    (["seastate", "--area", "0"], "[1, 104]"),
], ids=lambda v: v if isinstance(v, str) else None)
def test_bad_input_exit_2_one_line(argv, fragment, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = _run(argv, capsys)
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], err
    assert "Traceback" not in err and out == ""
    assert list(tmp_path.iterdir()) == []  # refused before any work or file


# -- file-system errors: exit 3, one line --------------------------------------------------------
def _fs_cases(tmp_path):
    f = tmp_path / "a_file"
    f.write_text("x")
    d = tmp_path / "a_dir"
    d.mkdir()
    long = "n" * 300
    return [
        ([*SWEEP, "--out", str(f)], "is a file, not a directory"),
        ([*SWEEP, "--out", str(f / "x")], "is a file, not a directory"),
        ([*SWEEP, "--out", ""], "--out is empty"),
        ([*SWEEP, "--out", str(tmp_path / long)], "longer than 255"),
        ([*SIM, "--save", ""], "--save is empty"),
        ([*SIM, "--save", str(d)], "is a directory"),
        ([*SIM, "--save", str(f / "x.nc")], "is a file, not a directory"),
        ([*SIM, "--save", str(tmp_path / f"{long}.nc")], "longer than 255"),
        ([*SIM, "--out", str(f)], "is a file, not a directory"),
        (["compare", "--report", str(d)], "is a directory"),
        (["regenerate", "compound_pendulum", "--out", str(f)], "is a file, not a directory"),
        (["ship-power", "--out", str(f)], "is a file, not a directory"),
        ([*PTO, "--out", str(f)], "is a file, not a directory"),
        (["seastate", "--area", "99", "--out", str(f)], "is a file, not a directory"),
    ]


def test_file_system_errors_exit_3_one_line(tmp_path, capsys):
    for argv, fragment in _fs_cases(tmp_path):
        code, out, err = _run(argv, capsys)
        lines = err.strip().splitlines()
        assert code == 3, (argv, err)
        assert len(lines) == 1 and fragment in lines[0] and "Traceback" not in err, (argv, err)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_dir", "a_file"]
    assert list((tmp_path / "a_dir").iterdir()) == []


def test_unreadable_rao_file_is_exit_3(tmp_path, capsys):
    code, _, err = _run(["ship-power", "--rao-source", "file", str(tmp_path / "none.csv")],
                        capsys)
    assert code == 3 and "RAO file not found" in err


# -- results a user can read -------------------------------------------------------------------
def test_connected_b_case_says_why_there_is_no_resonance(capsys):
    code, out, _ = _run(["sweep", "--case", "B1", "--model", "driven_pendulum",
                         *SMALL_SWEEP], capsys)
    assert code == 0
    note = [line for line in out.splitlines() if "no resonance peak" in line]
    assert len(note) == 1 and "Fig. 5.29" in note[0]
    assert "gimbalsym sweep --case B1 --model driven_pendulum --pto-mode thesis" in note[0]
    assert "nothing written (no --out given)" in out
    code, out, _ = _run(["sweep", "--case", "B1", "--model", "driven_pendulum", *SMALL_SWEEP,
                         "--pto-mode", "thesis"], capsys)
    assert code == 0 and "no resonance peak" not in out


def test_figure_references_follow_the_thesis():
    from pathlib import Path

    from gimbalsym.simulation.plots import HISTORY_FIGURES, RMS_FIGURES

    text = Path("/work/shared/thesis/thesis.txt").read_text(encoding="utf-8")
    for case, fig in RMS_FIGURES.items():
        assert f"Figure {fig}: Case {case} - RMS of the last 30 seconds" in text
    for case, figs in HISTORY_FIGURES.items():
        first, last = figs.split("-")
        for fig in (first, last):
            line = next(ln for ln in text.splitlines() if ln.startswith(f"Figure {fig}:"))
            assert f"Case {case}" in line, line


# -- documentation ------------------------------------------------------------------------------
def _documented_commands() -> list[list[str]]:
    import re
    import shlex
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    cmds = []
    doc = (root / "docs" / "cli.md").read_text(encoding="utf-8")
    for block in re.findall(r"```bash\n(.*?)```", doc, flags=re.S):
        for line in block.replace("\\\n", " ").splitlines():
            if line.startswith("gimbalsym "):
                cmds.append(shlex.split(line.split("#")[0])[1:])
    readme = (root / "README.md").read_text(encoding="utf-8")
    table = readme.split("## What it does", 1)[1].split("## The pipeline", 1)[0]
    for cmd in re.findall(r"`gimbalsym ([a-z-]+ [^`]*)`", table):
        cmds.append(shlex.split(cmd))
    return cmds


def test_documented_commands_use_the_contract(capsys):
    cmds = _documented_commands()
    assert len(cmds) >= 12
    parser = build_parser()
    for argv in cmds:
        parser.parse_args(argv)  # SystemExit(2) on any unknown option
        assert "deprecated" not in capsys.readouterr().err, argv


def test_blow_up_is_exit_1_untrusted(capsys):
    code, out, err = _run(["simulate", "--model", "full_gimbal", "--freq-hz", "0.9",
                           "--amplitude-m", "1e6", "--duration-s", "40", "--pto", "--json",
                           "--no-progress"], capsys)
    assert code == 1
    assert _strict(out)["trusted"] is False
    lines = err.strip().splitlines()
    # the default step adapts first; the blown-up run passes neither audit nor estimate
    assert len(lines) == 1 and ("cannot be trusted: energy audit does not close" in lines[0]
                                or "cannot be trusted: estimated RK4 error" in lines[0])


def test_simulate_writes_only_where_asked(tmp_path, capsys):
    import xarray as xr

    out, csv = tmp_path / "runs", tmp_path / "run.csv"
    code, text, _ = _run(["simulate", "--model", "full_gimbal", "--freq-hz", "0.9",
                          "--lock", "phi_p", "--duration-s", "30", "--out", str(out),
                          "--save", str(csv), "--json"], capsys)
    assert code == 0
    files = _strict(text)["files"]
    nc = out / "full_gimbal_locked_phi_p_0.9Hz_0deg.nc"
    assert files == [str(csv), str(nc)] and csv.stat().st_size > 1000
    with xr.open_dataset(nc) as ds:
        assert ds["time"].size == 3001


def test_sweep_says_when_it_resumes(tmp_path, capsys):
    from gimbalsym.simulation import campaign as cp

    out = tmp_path / "r"
    s = cp.CampaignSettings(frequencies_hz=(0.9, 1.0), headings_deg=(0.0,), duration=30.0)

    def stop(f_hz):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        cp.run_campaign("A1", "driven_pendulum", settings=s, out_dir=out, progress=False,
                        on_block=stop)
    argv = ["sweep", "--case", "A1", "--model", "driven_pendulum", "--freq-hz", "0.9", "1.0",
            "--base-angle-deg", "0", "--no-plots", "--no-progress", "--out", str(out)]
    code, _, err = _run([*argv, "--duration-s", "31"], capsys)  # other settings: no resume
    assert code == 0 and "resuming" not in err
    (out / "A1_driven_pendulum.nc").unlink()
    with pytest.raises(KeyboardInterrupt):
        cp.run_campaign("A1", "driven_pendulum", settings=s, out_dir=out, progress=False,
                        on_block=stop)
    code, _, err = _run([*argv, "--duration-s", "30"], capsys)
    assert code == 0 and err.startswith("resuming the sweep: 1 finished frequencies found in")


def test_plots_cite_the_case_figures(tmp_path, monkeypatch):
    from pathlib import Path

    import matplotlib.pyplot as plt

    from gimbalsym.simulation import campaign as cp
    from gimbalsym.simulation import plots

    s = cp.CampaignSettings(frequencies_hz=(0.9,), headings_deg=(0.0,), duration=30.0)
    ds = cp.run_campaign("B1", "driven_pendulum", settings=s, progress=False)
    titles = {}

    def keep(fig, path):  # capture the figure's title instead of writing it
        sup = fig._suptitle.get_text() if fig._suptitle else ""
        titles[Path(path).name] = sup + " " + fig.axes[0].get_title()
        plt.close(fig)
        return Path(path)

    monkeypatch.setattr(plots, "_save", keep)
    plots.plot_rms(ds, tmp_path / "rms.png")
    plots.plot_history(ds, tmp_path / "h.png", frequency_hz=0.9, heading_deg=0.0)
    plots.plot_power(ds, tmp_path / "p.png")
    assert "cf. thesis Fig. 5.29" in titles["rms.png"]
    assert "cf. thesis Figs 5.30-5.32" in titles["h.png"]
    assert "5.43" not in titles["p.png"]  # Figs 5.43-5.45 are case B3's
