"""Options shared by ``ship-simulate`` and ``ship-sweep`` (the CLI contract, docs/cli.md).

Names follow the contract: ``--model``, ``--freq-hz``, ``--wave-heading-deg``,
``--wave-amplitude-m``, ``--duration-s``, ``--dt-s``, ``--threads``, ``--out``,
``--json``, ``--set NAME=VALUE``, ``--no-progress``.  Values are checked by
:class:`~gimbalsym.simulation.ship_settings.ShipCampaignSettings` before any work (one
line, exit 2).
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from ..errors import InputError
from ..validation import collect
from . import _options as shared
from ._io import dumps  # noqa: F401 - the one strict-JSON writer, used by the ship commands
from ._options import parse_set  # noqa: F401 - the one --set parser

EXIT_UNTRUSTED, EXIT_ENVIRONMENT = 1, 3

# The library's names and defaults, spelled here so that ``gimbalsym --help`` does not
# import gimbalsym.simulation (CasADi); tests/cli/test_ship_cli_ch6.py checks they agree.
# A user model composed on the catalogue ship runs too (ship_configs.user_spec).
MODELS = ("ship_gimbal_2dof", "ship_full_gimbal", "gimbal_2dof", "full_gimbal")
CONFIGURATIONS = ("bare", "locked", "free", "pto", "pto_thesis")
FREQUENCIES_HZ = (0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2)
HEADINGS_DEG = (180.0, 165.0, 150.0)
WAVE_AMPLITUDE = 0.035
HYDRO_SOURCES = shared.HYDRO_SOURCES

#: Relative energy residual above which an energy-consistent run is not trusted (the
#: converged RK4 of the grid closes to ~1e-7; CVODES at tight tolerance to < 1e-6).
TRUST_CLOSURE = 1e-5


def add_common(parser: argparse.ArgumentParser, *, default_duration: float = 60.0) -> None:
    parser.add_argument("--wave-amplitude-m", dest="wave_amplitude_m", type=float,
                        default=WAVE_AMPLITUDE, metavar="A",
                        help=f"wave amplitude zeta_a [m] (>= 0; default {WAVE_AMPLITUDE:g})")
    parser.add_argument("--duration-s", dest="duration_s", type=float,
                        default=default_duration, metavar="T",
                        help=f"simulated time per run [s] (default {default_duration:g}; "
                             ">= the averaging window)")
    parser.add_argument("--window-s", dest="window_s", type=float, default=30.0, metavar="W",
                        help="steady-state window, the last W seconds (default 30)")
    parser.add_argument("--dt-s", dest="dt_s", type=float, default=0.01, metavar="DT",
                        help="output step [s] (default 0.01)")
    parser.add_argument("--substeps", type=int, default=4, metavar="N",
                        help="RK4 steps per output step (default 4, converged)")
    shared.add_ship(parser)
    parser.add_argument("--pivot-m", dest="pivot_m", type=float, nargs=3, default=None,
                        metavar=("X", "Y", "Z"),
                        help="pivot (x_pp, y_pp, z_pp) from the ship's CG [m] (default "
                             "Table 6.1: -0.141 0 0.414; inside the hull's bounding box)")
    shared.add_hydro_source(parser)
    shared.add_set(parser)
    shared.add_threads(parser, default=2)
    parser.add_argument("--vm", action="store_true",
                        help="evaluate on the CasADi virtual machine instead of compiled C "
                             "(no C compiler needed, no build time; slower steps)")
    shared.add_json(parser)
    shared.add_progress(parser)


def settings_from(args: argparse.Namespace, *, frequencies: Any, headings: Any,
                  underway: tuple[float, tuple[str, ...], str] | None = None) -> Any:
    """The :class:`~gimbalsym.simulation.ship_settings.ShipCampaignSettings` of the options;
    ``underway``: ``(speed [m/s], DOF set, restoring)`` of
    :func:`._ship_underway.check_underway` (default at rest on the tow post)."""
    from ..excitation.ship import THESIS_PIVOT
    from ..simulation.integrators import DEFAULT_REFINE
    from ..simulation.ship_settings import SHIP_SUBSTEPS, ShipCampaignSettings

    for name in ("threads", "substeps"):
        v = getattr(args, name)
        if v < 1:
            raise InputError(f"--{name} = {v} is out of range; valid range [1, inf)")
    return ShipCampaignSettings(
        frequencies_hz=tuple(frequencies), headings_deg=tuple(headings),
        wave_amplitude=args.wave_amplitude_m, duration=args.duration_s, window=args.window_s,
        dt=args.dt_s, substeps=args.substeps, ship=args.ship,
        pivot=tuple(args.pivot_m) if args.pivot_m else THESIS_PIVOT,
        hydro_source=args.hydro_source, n_threads=args.threads, compiled=not args.vm,
        # the default step adapts where its estimate fails; a chosen step is kept
        refine=DEFAULT_REFINE if (args.dt_s, args.substeps) == (0.01, SHIP_SUBSTEPS) else 0,
        **({} if underway is None else dict(zip(("speed", "dofs", "restoring"), underway,
                                                strict=True))))


def check_runs(args: argparse.Namespace, *, pairs: Any, frequencies: Any,
               headings: Any, underway: tuple[float, tuple[str, ...], str] | None = None
               ) -> Any:
    """The ship commands' cross-option rules, before any work (:func:`._options.check_args`
    has checked every option's range); returns the settings.

    The frequencies inside the hydrodynamic data (the Section 6.2.4 grid, 0.5-1.2 Hz,
    whatever the source; any heading 0-360 deg, solved for), each wave within the breaking limit
    (:func:`gimbalsym.waves.steepness.check_regular_wave`), ``--set`` against every
    (model, configuration)'s parameter specs, and the integrators' work and memory
    estimate of the runs.
    """
    from dataclasses import replace

    from ..numeric.loader import load_model
    from ..simulation.ship_campaign import spec_system
    from ..simulation.ship_configs import run_spec
    from ..simulation.ship_dofs import autopilot_spec, base_catalogue, restoring_parameters
    from ..waves.steepness import check_regular_wave

    s = settings_from(args, frequencies=frequencies, headings=headings, underway=underway)
    with collect() as v:
        for f in s.frequencies_hz:
            if not FREQUENCIES_HZ[0] - 1e-9 <= f <= FREQUENCIES_HZ[-1] + 1e-9:
                v.fail(f"--freq-hz = {f:g} Hz is outside the hydrodynamic data; valid range "
                       f"[{FREQUENCIES_HZ[0]:g}, {FREQUENCIES_HZ[-1]:g}] Hz")
    for f in s.frequencies_hz:
        check_regular_wave(amplitude_m=s.wave_amplitude, frequency_hz=f)
    n = s.duration / s.dt
    for model, config in pairs:
        plain = run_spec(model, config)
        spec = autopilot_spec(plain, s.restoring)
        if spec.catalogue != plain.catalogue:  # the autopilot's composed model: built once
            from ..simulation.ship_autopilot import ensure_autopilot_model

            ensure_autopilot_model(base_catalogue(spec.catalogue))
        try:  # the horizontal restoring the model can carry
            restoring_parameters(load_model(spec.catalogue), dofs=s.dofs,
                                 restoring=s.restoring, speed=s.speed, ship=s.ship)
        except InputError as exc:
            raise InputError(f"--restoring {s.restoring}: {exc}") from None
        overrides = overrides_for(args, model)
        if overrides:
            spec = replace(spec, parameters={**spec.parameters, **overrides})
            try:
                spec_system(spec, energy=False).parameter_vector(spec.parameters)
            except ValueError as exc:
                raise InputError(f"--set: {' '.join(str(exc).split())}") from None
        try:
            shared.work_limits(False).check(
                n_steps=n, n_z=load_model(spec.catalogue).n_x, substeps=s.substeps,
                n_runs=len(s.frequencies_hz) * len(s.headings_deg))
        except InputError as exc:
            raise InputError(f"--duration-s {s.duration:g} s at --dt-s {s.dt:g} s: "
                             f"{exc}") from None
    return s


def overrides_for(args: argparse.Namespace, model: str) -> dict[str, float]:
    """``--set`` of ``model``, and for a user model its pivot from ``--pivot-m``.

    The catalogue's harvesters sit at the settings' pivot (``x_pp, y_pp, z_pp``); a user
    model's mounts are at the pivots it was composed with (its parameters), which
    ``--pivot-m`` moves only for one unlabelled mount (``x_pp, y_pp, z_pp``).
    """
    from ..simulation.ship_configs import MODELS as SHIP_MODELS

    overrides = parse_set(args.set)
    if args.pivot_m is None or model in SHIP_MODELS:
        return overrides
    from ..numeric.loader import load_model

    m = load_model(model)
    names = ("x_pp", "y_pp", "z_pp")
    if not all(n in m.parameters for n in names):
        pivots = sorted(n for n in m.parameters if n.startswith(("x_pp", "y_pp", "z_pp")))
        raise InputError(f"--pivot-m: model {m.name!r} has no pivot x_pp, y_pp, z_pp (its "
                         f"mounts' pivots are {', '.join(pivots) or 'not parameters'}; "
                         f"move them with --set)")
    return dict(zip(names, (float(v) for v in args.pivot_m), strict=True)) | overrides


def environment_error(command: str, exc: OSError) -> int:
    text = f"{exc.strerror}: {exc.filename}" if exc.strerror and exc.filename else \
        " ".join(str(exc).split()) or type(exc).__name__
    print(f"gimbalsym {command}: error: {text}", file=sys.stderr)
    return EXIT_ENVIRONMENT


#: JSON key (unit-suffixed) of each dataset measure.
def json_key(name: str, unit: str) -> str:
    suffix = {"m": "_m", "rad": "_rad", "deg": "_deg", "W": "_w", "J": "_j", "m/m": "_m_per_m",
              "rad/s": "_rad_s", "m/s": "_m_s", "-": ""}.get(unit, "")
    return name + suffix


# -- the ship under way (issue 19 §4) ---------------------------------------------------
def add_speed(parser: argparse.ArgumentParser, *, profile: bool = True) -> None:
    """``--speed-kn`` | ``--speed-m-s`` (mutually exclusive, default 0: at rest) and, with
    ``profile``, ``--profile FILE`` (an operational profile, exclusive with both)."""
    g = parser.add_mutually_exclusive_group()
    g.add_argument("--speed-kn", dest="speed_kn", type=float, default=None, metavar="V",
                   help="ship speed [knot] (>= 0; default 0: at rest); with --length-ratio "
                        "the full-scale ship's (the model runs at V/sqrt(R))")
    g.add_argument("--speed-m-s", dest="speed_m_s", type=float, default=None, metavar="U",
                   help="ship speed [m/s] instead of --speed-kn")
    if profile:
        g.add_argument("--profile", default=None, metavar="FILE",
                       help="operational profile (.toml or .csv: speeds x relative headings "
                            "with time weights, docs/harvest.md); replaces the speed and "
                            "--wave-heading-deg")


def speed_from_args(args: argparse.Namespace) -> float:
    """The ship speed [m/s] of ``--speed-kn``/``--speed-m-s`` (0 without either)."""
    from ..constants import KNOT

    if getattr(args, "speed_kn", None) is not None:
        return float(args.speed_kn) * KNOT
    if getattr(args, "speed_m_s", None) is not None:
        return float(args.speed_m_s)
    return 0.0


def speed_option(args: argparse.Namespace) -> str:
    """The speed option as typed (for messages), e.g. ``--speed-kn 3``."""
    if getattr(args, "speed_kn", None) is not None:
        return f"--speed-kn {args.speed_kn:g}"
    if getattr(args, "speed_m_s", None) is not None:
        return f"--speed-m-s {args.speed_m_s:g}"
    return f"--profile {args.profile}" if getattr(args, "profile", None) else ""


def refuse_time_domain_profile(args: argparse.Namespace) -> None:
    """The time-domain harvest runs at one speed: ``--profile`` is refused (exit 2)."""
    if getattr(args, "time_domain", False) and getattr(args, "profile", None):
        raise InputError(f"{speed_option(args)} with --time-domain: the time-domain harvest "
                         "runs at one speed; valid: --speed-kn V or --speed-m-s U, or drop "
                         "--time-domain for the linear harvest over a profile")


def profile_from_args(args: argparse.Namespace, headings: Any) -> Any:
    """The :class:`~gimbalsym.harvest.profile.OperationalProfile` of the options: the
    ``--profile`` file, else the one speed with the ``headings`` [deg] (and
    ``--heading-weight`` when given)."""
    from ..harvest.profile import OperationalProfile, load_profile

    if getattr(args, "profile", None):
        try:
            return load_profile(args.profile)
        except OSError as exc:
            raise InputError(f"--profile {args.profile}: cannot read it "
                             f"({exc.strerror or exc})") from None
    return OperationalProfile.product([speed_from_args(args)], list(headings),
                                      heading_weights=getattr(args, "heading_weight", None))
