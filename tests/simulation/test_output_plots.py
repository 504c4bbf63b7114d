"""What the figures show (issue 17 item 5): their content, not their pixels.

Each test builds the figure from small data and inspects its artists: titles, labels, the
rows of a grid, the data of the selected heading, the colour-bar formatter, legend sizes.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")  # the tests' backend; the library never chooses one

import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402


# --------------------------------------------------------------------- ship-power (Ch. 4)
@pytest.fixture(scope="module")
def ship_result():
    from gimbalsym.ship.catalogue import get_ship
    from gimbalsym.ship.sweeps import assess_ship

    return assess_ship(get_ship("reference"), "mean", heading_deg=np.arange(0.0, 361.0, 15.0),
                       n_omega=60)


def _selected(fig):
    return [line for ax in fig.axes for line in ax.get_lines() if line.get_gid() == "selected"]


@pytest.mark.parametrize("name", ["plot_transfer_functions", "plot_efficiency",
                                  "plot_power_spectra", "plot_power_vs_heading"])
def test_ship_power_figures_depend_on_the_heading(ship_result, name):
    from gimbalsym.ship import plots

    fn = getattr(plots, name)
    beam, head = fn(ship_result, selected=90.0), fn(ship_result, selected=180.0)
    assert "wave heading 90 deg" in beam._suptitle.get_text()
    assert "wave heading 180 deg" in head._suptitle.get_text()
    a, b = _selected(beam), _selected(head)
    assert a and len(a) == len(b)
    # beam seas roll, head seas do not: the selected curves carry different data
    assert any(not np.allclose(np.asarray(x.get_ydata(), float),
                               np.asarray(y.get_ydata(), float), equal_nan=True)
               for x, y in zip(a, b, strict=True))


def test_ship_power_selected_heading_outside_the_main_five_is_drawn(ship_result):
    from gimbalsym.ship import plots

    fig = plots.plot_transfer_functions(ship_result, selected=150.0)
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any("150" in t and "selected" in t for t in labels)
    assert min(t.get_fontsize() for t in fig.axes[0].get_legend().get_texts()) >= 8


# ------------------------------------------------------------------- Chapter 6 grid plots
def _ch6(config: str, noise: float) -> xr.Dataset:
    f = np.array([0.6, 0.9, 1.2])
    h = np.array([180.0, 150.0])
    rng = np.random.default_rng(3)
    roll = np.stack([noise * rng.standard_normal(f.size), [0.05, 0.08, 0.01]], axis=1)
    def grid(v):
        return (("frequency", "heading"), np.asarray(v, float))
    return xr.Dataset({"tf_heave": grid(np.ones((3, 2))), "tf_pitch": grid(0.5 * np.ones((3, 2))),
                       "tf_roll": grid(roll),
                       "rms_theta_p": grid(np.full((3, 2), 0.02)),
                       "rms_phi_p": grid(np.stack([noise * np.ones(3), [1e-4, 2e-4, 5e-5]], 1)),
                       "mean_P_elec": grid(np.full((3, 2), 1e-3))},
                      coords={"frequency": f, "heading": h},
                      attrs={"model": "ship_full_gimbal", "config": config,
                             "coupling": "two-way"})


def test_ch6_roll_in_head_seas_is_drawn_on_a_physical_floor():
    import matplotlib.pyplot as plt

    from gimbalsym.simulation import ship_plots as sp

    results = {("ship_full_gimbal", "bare"): _ch6("bare", 1e-9),
               ("ship_full_gimbal", "pto"): _ch6("pto", 1e-9)}
    fig = sp.plot_transfer(results)
    head_roll, oblique_roll = fig.axes[2 * 2], fig.axes[2 * 2 + 1]  # row 3 (roll)
    assert head_roll.get_ylim()[1] == pytest.approx(sp.SYMMETRY_FLOOR["tf_roll"])
    assert any("zero by symmetry" in t.get_text() for t in head_roll.texts)
    assert oblique_roll.get_ylim()[1] < 0.1 and not oblique_roll.texts  # a real response
    (legend,) = fig.legends
    assert min(t.get_fontsize() for t in legend.get_texts()) >= 8
    assert sorted(t.get_text() for t in legend.get_texts()) == [
        "ship_full_gimbal bare", "ship_full_gimbal pto"]
    plt.close(fig)


def test_ch6_a_real_head_seas_roll_keeps_its_scale():
    import matplotlib.pyplot as plt

    from gimbalsym.simulation import ship_plots as sp

    fig = sp.plot_transfer({("ship_full_gimbal", "bare"): _ch6("bare", 0.02)})
    assert not fig.axes[4].texts  # 0.02 is not round-off: no "zero by symmetry"
    plt.close(fig)


def test_zero_by_symmetry_headings():
    from gimbalsym.simulation.ship_plots import zero_by_symmetry

    assert zero_by_symmetry(180.0) and zero_by_symmetry(0.0) and zero_by_symmetry(360.0)
    assert not zero_by_symmetry(165.0) and not zero_by_symmetry(90.0)


# ------------------------------------------------------------------ harvest colour bars
def test_area_harvest_colour_bar_has_no_offset():
    from gimbalsym.harvest.plots import plot_area_harvest

    ratio = 0.99855 + 1e-7 * np.array([0.0, 1.0, -0.5])
    ds = xr.Dataset(
        {"ratio": ("area", ratio, {"long_name": "time domain / linear harvest", "units": "-"}),
         "lat_corner": (("area", "corner"), [[10, 20], [20, 30], [-10, 0]]),
         "lon_corner": (("area", "corner"), [[0, 10], [10, 20], [170, -170]])},
        coords={"area": [1, 2, 3]}, attrs={"model": "full_gimbal"})
    fig = plot_area_harvest(ds, variable="ratio")
    fig.canvas.draw()
    (bar_ax,) = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
    fmt = bar_ax.yaxis.get_major_formatter()
    assert fmt.get_offset() == ""
    ticks = [t.get_text() for t in bar_ax.get_yticklabels() if t.get_text()]
    assert ticks and all("e" not in t.lower() for t in ticks)
    lo, hi = bar_ax.get_ylim()
    assert lo < 0.99855 < hi and hi - lo >= 0.99 * 1e-3 * 0.99855  # a readable span
    import matplotlib.pyplot as plt

    plt.close(fig)


# --------------------------------------------------------------- the Chapter 5 sweep plots
def _campaign(pto_mode: str = "connected") -> xr.Dataset:
    f = np.array([0.8, 0.9, 1.0])
    mu = np.array([0.0, 30.0, 45.0, 60.0, 90.0])
    t = np.linspace(0.0, 10.0, 101)
    shape = (f.size, mu.size)
    c, s = np.cos(np.radians(mu)), np.sin(np.radians(mu))
    p_t = 1e-3 * np.outer(f, c ** 2)
    p_p = 1e-3 * np.outer(f, s ** 2)
    hist = np.sin(2 * np.pi * t)[None, None, :] * np.ones(shape)[..., None]
    data = {"rms_theta_p": (("frequency", "heading"), 0.01 * np.outer(f, c)),
            "rms_phi_p": (("frequency", "heading"), 0.01 * np.outer(f, s)),
            "theta_p": (("frequency", "heading", "time"), 0.1 * c[None, :, None] * hist),
            "phi_p": (("frequency", "heading", "time"), 0.1 * s[None, :, None] * hist),
            "mean_P_base": (("frequency", "heading"), np.full(shape, 2e-4))}
    kind = "thesis" if pto_mode == "thesis" else "elec"
    data |= {f"mean_P_{kind}_theta_p": (("frequency", "heading"), p_t),
             f"mean_P_{kind}_phi_p": (("frequency", "heading"), p_p),
             f"mean_P_{kind}": (("frequency", "heading"), p_t + p_p)}
    return xr.Dataset(data, coords={"frequency": f, "heading": mu, "time": t},
                      attrs={"case": "B3", "case_description": "case B3: coupled 2-DOF, with "
                             "PTO units", "model": "full_gimbal", "locked": "",
                             "free": "theta_p,phi_p", "pto_mode": pto_mode})


@pytest.fixture
def figures(monkeypatch):
    """The sweep plots' figures (their writer replaced by one that keeps them)."""
    from gimbalsym.simulation import plots

    kept = []
    monkeypatch.setattr(plots, "_save", lambda fig, path: kept.append(fig) or fig)
    return kept


def test_sweep_history_has_one_row_per_thesis_angle(figures):
    from gimbalsym.simulation import plots

    fig = plots.plot_history(_campaign(), "x.png", frequency_hz=0.9, heading_deg=45.0)
    grid = fig.axes[0].get_subplotspec().get_gridspec()
    assert (grid.nrows, grid.ncols) == (3, 2)
    titles = [ax.get_title() for ax in fig.axes]
    for mu in (30, 45, 60):
        assert sum(f"= {mu}$" in t for t in titles) == 2  # theta_p and phi_p of that row
    assert "0.9 Hz" in fig._suptitle.get_text()


def test_sweep_rms_and_power_show_the_one_dof_runs(figures):
    from gimbalsym.simulation import plots

    ds = _campaign()
    rms = plots.plot_rms(ds, "x.png")
    labels = [t.get_text() for ax in rms.axes for t in ax.get_legend().get_texts()]
    assert any("= 0$" in t and "1-DOF" in t for t in labels)   # theta_p panel
    assert any("= 90$" in t and "1-DOF" in t for t in labels)  # phi_p panel
    power = plots.plot_power(ds, "x.png")
    assert [ax.get_title() for ax in power.axes] == [
        r"$\mu$ = 30$^\circ$", r"$\mu$ = 45$^\circ$", r"$\mu$ = 60$^\circ$"]
    one = [ln for ln in power.axes[0].get_lines() if "1-DOF" in str(ln.get_label())]
    assert len(one) == 2
    theta_1dof = [ln for ln in one if "theta" in ln.get_label()][0]
    np.testing.assert_allclose(theta_1dof.get_ydata(),
                               1e3 * ds["mean_P_elec_theta_p"].sel(heading=0.0).values)
    assert "THESIS" not in power._suptitle.get_text()


def test_thesis_mode_figures_say_what_their_power_is(figures):
    from gimbalsym.simulation import plots

    ds = _campaign("thesis")
    ratio = plots.thesis_mode_ratio(ds)
    expected = float((ds["mean_P_thesis"] / ds["mean_P_base"]).max())
    assert ratio == pytest.approx(expected)
    for fig in (plots.plot_rms(ds, "x.png"), plots.plot_power(ds, "x.png", kind="thesis"),
                plots.plot_history(ds, "x.png", frequency_hz=0.9, heading_deg=45.0)):
        title = fig._suptitle.get_text()
        assert "THESIS PTO MODE" in title and f"{expected:.0f}x the mean power" in title
    assert plots.thesis_mode_ratio(_campaign()) is None


def test_power_matrix_colour_bars_use_a_unit_with_plain_numbers():
    import matplotlib.pyplot as plt

    from gimbalsym.harvest.plots import plot_time_domain_matrix, power_unit

    assert power_unit([3.2e-5]) == (1e-6, "\u00b5W")
    assert power_unit([-4e-12, 1e-12]) == (1e-12, "pW")
    assert power_unit([12.0]) == (1.0, "W") and power_unit([0.0]) == (1.0, "W")
    hs, tz = np.array([0.02, 0.03]), np.array([0.8, 1.0, 1.2])
    v = 1e-3 * np.outer(hs, tz)
    ds = xr.Dataset({"power_time_domain": (("hs", "period"), v),
                     "power_linear": (("hs", "period"), v * (1 + 1e-7)),
                     "difference": (("hs", "period"), -1e-7 * v)},
                    coords={"hs": hs, "period": tz, "seed": [0, 1]},
                    attrs={"model": "m", "heading_deg": 135.0})
    fig = plot_time_domain_matrix(ds)
    fig.canvas.draw()
    bars = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
    assert [b.get_ylabel() for b in bars] == ["[\u00b5W]", "[\u00b5W]", "[pW]"]
    for b in bars:
        ticks = [float(t.get_text().replace("\u2212", "-")) for t in b.get_yticklabels()
                 if t.get_text()]
        assert b.yaxis.get_major_formatter().get_offset() == ""
        assert len(set(ticks)) == len(ticks) > 2  # distinct, readable numbers
    plt.close(fig)


def test_sweep_power_uses_same_mu_one_dof_campaigns(figures):
    import json

    from gimbalsym.simulation import plots

    ds = _campaign()
    settings = {"frequencies_hz": [0.8, 0.9, 1.0], "amplitude": 0.01, "duration": 60.0,
                "dt": 0.01, "substeps": 10, "window": 30.0, "pto_mode": "connected"}
    ds.attrs["settings"] = json.dumps(settings | {"headings_deg": [0, 30, 45, 60, 90]})
    ref = ds[["mean_P_elec_theta_p", "rms_theta_p"]].sel(heading=[30.0, 45.0]) * 0.5
    ref.attrs = {"case": "B1", "settings": json.dumps(settings | {"headings_deg": [30, 45]})}
    assert plots.matching_reference(ds, ref)
    other = ref.copy()
    other.attrs = {"case": "B1", "settings": json.dumps(settings | {"amplitude": 0.02})}
    assert not plots.matching_reference(ds, other)
    fig = plots.plot_power(ds, "x.png", one_dof={"theta_p": ref})
    by_mu = {}
    for ax in fig.axes:
        by_mu[ax.get_title()] = {ln.get_label(): ln for ln in ax.get_lines()}
    same = by_mu[r"$\mu$ = 30$^\circ$"][r"1-DOF $\theta_p$ (case B1, same $\mu$)"]
    np.testing.assert_allclose(same.get_ydata(),
                               1e3 * ref["mean_P_elec_theta_p"].sel(heading=30.0).values)
    # mu = 60 deg is not in the reference: the mu = 0 run stands in, and says so
    assert r"1-DOF $\theta_p$ ($\mu$ = 0$^\circ$)" in by_mu[r"$\mu$ = 60$^\circ$"]


def test_sweep_finds_the_one_dof_campaigns_in_its_out_dir(tmp_path):
    import json

    from gimbalsym.cli.sweep import one_dof_references
    from gimbalsym.runner.netcdf import save_netcdf
    from gimbalsym.simulation.campaign import get_case, result_path

    ds = _campaign()
    settings = {"frequencies_hz": [0.8, 0.9, 1.0], "amplitude": 0.01, "duration": 60.0,
                "dt": 0.01, "substeps": 10, "window": 30.0, "pto_mode": "connected"}
    ds.attrs["settings"] = json.dumps(settings)
    ref = ds[["mean_P_elec_theta_p", "rms_theta_p"]]
    ref.attrs = {"case": "B1", "settings": json.dumps(settings)}
    save_netcdf(ref, result_path(tmp_path, "B1", "driven_pendulum"))
    found = one_dof_references(tmp_path, get_case("B3"), ds, "connected", {})
    assert list(found) == ["theta_p"] and found["theta_p"].attrs["case"] == "B1"
    assert one_dof_references(tmp_path, get_case("B3"), ds, "thesis", {}) == {}
    assert one_dof_references(tmp_path, get_case("B3"), ds, "connected", {"m_p": 1.0}) == {}
    assert one_dof_references(tmp_path, get_case("B1"), ds, "connected", {}) == {}


def test_ch6_power_says_the_thesis_reading_is_post_hoc():
    import matplotlib.pyplot as plt

    from gimbalsym.simulation import ship_plots as sp

    ds = _ch6("pto_thesis", 0.0).rename({"mean_P_elec": "mean_P_thesis"})
    fig = sp.plot_power({("ship_full_gimbal", "pto_thesis"): ds})
    assert "not energy-consistent" in fig._suptitle.get_text()
    plt.close(fig)


def test_ship_simulate_text_names_the_wave_heading(capsys):
    from gimbalsym.cli.ship_simulate import _print_text

    doc = {"model": "ship_full_gimbal", "config": "pto", "coupling": "two-way",
           "hydro_source": "capytaine", "freq_hz": 0.9, "wave_heading_deg": 165.0,
           "pto_reading": "elec", "measures": {}, "speed_m_s": 0.0,  # as summary() gives
           "dofs": "heave,roll,pitch", "restoring": "tow-post"}
    _print_text(doc, 0.035)
    first = capsys.readouterr().out.splitlines()[0]
    assert "wave heading 165 deg" in first and "mu" not in first


def test_ship_power_cli_passes_its_heading_to_every_figure(tmp_path, monkeypatch, capsys):
    from gimbalsym.cli import main
    from gimbalsym.ship import plots

    seen = []
    for name in ("plot_transfer_functions", "plot_efficiency", "plot_power_spectra",
                 "plot_power_vs_heading"):
        monkeypatch.setattr(plots, name,
                            lambda result, *, path, selected, _n=name: seen.append(
                                (_n, selected)))
    for h in (90, 180):
        assert main(["ship-power", "--wave-heading-deg", str(h), "--n-omega", "40",
                     "--heading-step", "45", "--out", str(tmp_path / str(h)),
                     "--no-progress"]) == 0
    assert [s for _, s in seen] == [90.0] * 4 + [180.0] * 4
    out, err = capsys.readouterr()
    assert err == "" and "heading    : 180 deg" in out


def test_ch6_history_of_another_model_shows_a_moving_pendulum(monkeypatch, tmp_path):
    # without ship_full_gimbal the history figure is the same configuration of another
    # model (pto_thesis), never the locked run (a flat zero)
    from gimbalsym.simulation import ship_plots as sp

    def ds(config):
        return xr.Dataset({"theta_p": (("time",), np.zeros(3))},
                          coords={"time": np.arange(3.0)}, attrs={"config": config})

    drawn = []
    for name in ("plot_transfer", "plot_pendulum_rms", "plot_power"):
        monkeypatch.setattr(sp, name, lambda results, path: path)
    monkeypatch.setattr(sp, "plot_history", lambda d, path, **kw: drawn.append(d) or path)
    for configs, expected in ((("bare", "locked", "free", "pto", "pto_thesis"), "pto_thesis"),
                              (("bare", "locked", "free"), "free")):
        drawn.clear()
        results = {("ship_gimbal_2dof", c): ds(c) for c in configs}
        sp.write_plots(results, tmp_path)
        assert [d.attrs["config"] for d in drawn] == [expected]


def test_ch6_figures_under_way_name_the_speed_and_the_encounter_frequency():
    """Under way the wave-frequency ticks carry their encounter frequencies
    |omega - omega^2 U cos(mu) / g| (deep water, eq. 3.27) on a top axis, and the titles
    give the speed in kn and m/s and the Froude number U / sqrt(g L_wl); in following seas
    the mapping folds (not monotonic) and the labels still follow it tick by tick."""
    import json
    import math

    import matplotlib.pyplot as plt

    from gimbalsym.ship.catalogue import get_ship
    from gimbalsym.simulation import ship_plots as sp

    U, g = 2.0, 9.80665
    ds = _ch6("pto", 0.02).assign_coords(heading=[0.0, 150.0])
    ds.attrs |= {"speed_m_s": U, "settings": json.dumps({"ship": "hms_queen_mary_model"})}
    fn = U / math.sqrt(g * get_ship("hms_queen_mary_model").length_wl)
    for draw, panels in ((sp.plot_transfer, 6), (sp.plot_pendulum_rms, 4),
                         (sp.plot_power, 2)):
        fig = draw({("ship_full_gimbal", "pto"): ds})
        title = fig._suptitle.get_text()
        assert f"{U / 0.514444:.3g} kn ({U:.3g} m/s), Fn = {fn:.3f}" in title
        tops = fig.axes[panels:]
        assert len(tops) == 2  # one encounter axis per heading column
        labels = {}
        for top, mu in zip(tops, (0.0, 150.0), strict=True):
            assert top.get_xlabel() == "encounter frequency [Hz]"
            w = 2 * np.pi * top.get_xticks()
            want = np.abs(w - w**2 * U * math.cos(math.radians(mu)) / g) / (2 * np.pi)
            labels[mu] = [float(t.get_text()) for t in top.get_xticklabels()]
            assert labels[mu] == pytest.approx(want, abs=0.006)
        # following seas at 2 m/s: the ship overtakes the waves above 0.39 Hz, omega_e
        # passes zero inside the band and the labels fold; oblique head seas: increasing
        assert np.any(np.diff(labels[0.0]) > 0) and np.any(np.diff(labels[0.0]) < 0)
        assert np.all(np.diff(labels[150.0]) > 0)
        plt.close(fig)
    fig = sp.plot_history(ds.assign_coords(time=[0.0, 1.0]).assign(
        theta_p=(("frequency", "heading", "time"), np.zeros((3, 2, 2))),
        theta_p_dot=(("frequency", "heading", "time"), np.ones((3, 2, 2)))),
        frequency_hz=0.9, heading_deg=150.0)
    w = 2 * np.pi * 0.9
    fe = abs(w - w**2 * U * math.cos(math.radians(150.0)) / g) / (2 * np.pi)
    assert f"encounter frequency {fe:.3g} Hz" in fig._suptitle.get_text()
    plt.close(fig)


def test_ch6_figures_at_rest_have_no_encounter_axis():
    import matplotlib.pyplot as plt

    from gimbalsym.simulation import ship_plots as sp

    ds = _ch6("pto", 0.02)
    ds.attrs["speed_m_s"] = 0.0
    fig = sp.plot_transfer({("ship_full_gimbal", "pto"): ds})
    assert len(fig.axes) == 6
    assert fig._suptitle.get_text() == "Ship motion transfer functions (cf. thesis Figs 6.8-6.16)"
    plt.close(fig)
