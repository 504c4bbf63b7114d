"""``gimbalsym ship-power``: available mechanical power of ship motions (thesis Chapter 4).

Examples::

    gimbalsym ship-power --ship reference --sea mean --wave-heading-deg 90
    gimbalsym ship-power --ship narrow --sea area:99 --json
    gimbalsym ship-power --ship reference --sweep scales --out figs/   # netCDF + maps
    gimbalsym ship-power --ship reference --rao-source file raos.csv

The default RAO source is ``analytic`` (no BEM): Froude-Krylov box strips for heave and pitch
and the hydrostatic roll model of Appendix B.2; ``--rao-source bem`` uses Capytaine and
``--rao-source file PATH`` a user RAO table (CSV or netCDF, see ``gimbalsym.ship.rao_io``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from ..errors import InputError
from ..validation import check_integer
from . import _options as opt
from . import _ship_underway as uw
from ._io import check_out_dir, make_dir, print_json

_SWEEPS = ("headings", "scales", "seastates")


def add_parser(sub: Any) -> None:
    """Register the ``ship-power`` sub-command on an argparse sub-parsers object."""
    p = sub.add_parser(
        "ship-power",
        help="available mechanical power of ship motions in a sea state (Chapter 4)",
        description=(
            "Heave, pitch and roll mechanical power (Eqs. 4.1-4.11) of a catalogue ship in a "
            "global sea state; prints peak and average power and, with --out, writes Figs. "
            "4.11-4.14 and the data of a --sweep (netCDF)."
        ),
    )
    p.add_argument(
        "--ship",
        default="reference",
        help="catalogue ship: reference, long, wide, narrow, short, "
        "hms_queen_mary_model (default: reference)",
    )
    p.add_argument(
        "--sea",
        default="mean",
        help="sea state: mean, min, max, area:N (1-104) or hs=H,tz=T (default mean)",
    )
    opt.add_wave_heading(p, default=90.0)
    p.add_argument(
        "--scale",
        type=float,
        default=None,
        metavar="R",
        help="Froude-scale the ship by the dimension ratio R (Eq. 4.12)",
    )
    p.add_argument(
        "--fraction",
        type=float,
        default=None,
        help="scale the ship so that the reference L_WL is FRACTION x lambda of "
        "the min/mean/max sea state (Tables 4.2-4.3)",
    )
    uw.add_underway(p, six_dof=False)
    opt._alias(p, "--speed", "--speed-m-s", dest="speed_m_s", type=float)
    p.add_argument(
        "--rao-source",
        nargs="+",
        default=["analytic"],
        metavar="SOURCE",
        help="analytic (default) | bem | file PATH",
    )
    p.add_argument(
        "--n-omega",
        type=int,
        default=600,
        help="number of wave frequencies, 0.2-10 x the spectral peak (default 600)",
    )
    p.add_argument(
        "--heading-step",
        type=float,
        default=5.0,
        help="heading step in deg of the power-vs-heading curve (default 5)",
    )
    p.add_argument(
        "--sweep",
        choices=_SWEEPS,
        default=None,
        help="also produce maps: headings (Fig. 4.14), scales (Figs. 4.22-4.25) or "
        "seastates (Figs. 4.27-4.30)",
    )
    opt.add_out(p, what="directory of the figures and the --sweep netCDF")
    p.add_argument("--no-plots", action="store_true", help="with --out: do not write figures")
    opt.add_progress(p)
    opt.add_json(p)
    p.add_argument("--cache-dir", type=Path, default=None, help="BEM cache directory")
    p.set_defaults(handler=run, check=check)  # fmt: skip


def check(args: argparse.Namespace) -> None:
    """The ship under way (:func:`._ship_underway.check_underway`): the Chapter 4 RAOs are
    heave-roll-pitch (no horizontal restoring to choose) and strip theory's speed range,
    Froude number <= 0.4 on the (scaled) ship's L_WL."""
    from ..ship.stf import STF_FROUDE_MAX, check_froude

    speed, _, _ = uw.check_underway(args, models=["ship-power"], six_dof=False, froude=False)
    if speed:
        length = _ship(args).length_wl
        try:
            check_froude(speed=speed, length=length, limit=STF_FROUDE_MAX,
                         source="Chapter 4 strip-theory RAO")
        except InputError as exc:
            raise InputError(f"{uw.speed_option(args)}: {exc}") from None


def _rao_source(values: list[str]) -> tuple[str, str | None]:
    source = values[0].lower()
    if source == "file":
        if len(values) != 2:
            raise ValueError("--rao-source file needs exactly one PATH")
        return "file", values[1]
    if source in ("analytic", "bem") and len(values) == 1:
        return source, None
    raise ValueError(f"--rao-source must be 'analytic', 'bem' or 'file PATH', got {values}")


def _ship(args: argparse.Namespace) -> Any:
    from ..ship.catalogue import get_ship, thesis_dimension_ratio

    ship = get_ship(args.ship)
    if args.scale is not None and args.fraction is not None:
        raise ValueError("give --scale or --fraction, not both")
    if args.fraction is not None:
        sea = args.sea.strip().lower()
        if sea not in ("min", "mean", "max"):
            raise ValueError("--fraction needs --sea min, mean or max (Table 4.3)")
        ship = ship.scaled(thesis_dimension_ratio(sea_state=sea, fraction=args.fraction))
    elif args.scale is not None:
        ship = ship.scaled(args.scale)
    speed = uw.speed_from_args(args)
    if speed:
        ship = ship.replace(speed=speed)
    return ship


class BemProgress:
    """A ``progress(done, total)`` callback of the BEM solve as a tqdm bar on stderr.

    The bar opens on the first call (a cached solve makes none) and closes when
    ``done == total``; a later solve (sweeps run several) opens a new one.
    """

    def __init__(self) -> None:
        self.bar: Any = None

    def __call__(self, done: int, total: int) -> None:
        if self.bar is None:
            from tqdm.auto import tqdm

            self.bar = tqdm(total=total, desc="BEM problems", unit="problem", file=sys.stderr)
        self.bar.update(done - self.bar.n)
        if done >= total:
            self.close()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def run(args: argparse.Namespace) -> int:
    """Run the assessment, print the powers (table or JSON) and write the figures."""
    import numpy as np

    from ..ship import plots
    from ..ship.sweeps import assess_ship, heading_sweep, scale_sweep, sea_state_sweep
    from ._progress import Status

    under = uw.check_underway(args, models=["ship-power"], six_dof=False, froude=False)
    source, path = _rao_source(args.rao_source)
    if args.heading_step <= 0 or args.heading_step > 90:
        raise ValueError(f"--heading-step must be in (0, 90] deg, got {args.heading_step}")
    heading = opt.check_angle("--wave-heading-deg", args.wave_heading_deg)
    check_integer("--n-omega", args.n_omega, lower=10, upper=100_000)
    if path is not None and not Path(path).is_file():
        raise FileNotFoundError(2, "RAO file not found", path)
    ship = _ship(args)
    headings = np.unique(np.concatenate([np.arange(0.0, 360.0 + 1e-9, args.heading_step),
                                         [heading]]))  # fmt: skip
    out = check_out_dir(args.out)
    status = Status("ship-power", enabled=not args.no_progress)
    kwargs: dict[str, Any] = {}
    if source == "bem" and args.cache_dir is not None:
        kwargs["cache_dir"] = check_out_dir(args.cache_dir, "--cache-dir")
    if source == "bem" and not args.no_progress:
        print("solving the ship's radiation/diffraction problem with Capytaine (cached after "
              "the first run; the first solve takes a minute or more) ...", file=sys.stderr)
        kwargs["progress"] = BemProgress()
    status(f"assessing {ship.name} in the {args.sea} sea ({source} RAOs, {len(headings)} "
           f"headings x {args.n_omega} frequencies)")
    result = assess_ship(
        ship, args.sea, heading_deg=headings, rao_source=source, rao_path=path,
        n_omega=args.n_omega, **kwargs,
    )  # fmt: skip
    summary = result.at_heading(heading)
    files: list[str] = []
    sweep_ds = None
    if args.sweep is not None:
        status(f"computing the {args.sweep} sweep")
    if args.sweep == "headings":
        sweep_ds = heading_sweep(
            sea=args.sea, ratio=_ratio(args), heading_deg=headings,
            rao_source=source, n_omega=args.n_omega, **kwargs,
        )  # fmt: skip
    elif args.sweep == "scales":
        sweep_ds = scale_sweep(sea_state=_global(args.sea), rao_source=source, **kwargs)
    elif args.sweep == "seastates":
        sweep_ds = sea_state_sweep(args.ship, rao_source=source, **kwargs)
    if out is not None:
        make_dir(out)
        stem = f"ship_power_{ship.name}".replace(" ", "_").replace("(", "").replace(")", "")
        stem = stem.replace("=", "").replace("@", "_")
        if sweep_ds is not None:
            from ..runner.netcdf import save_netcdf

            target = out / f"ship_power_sweep_{args.sweep}.nc"
            sweep_ds.attrs.update(uw.underway_attrs(*under))
            save_netcdf(sweep_ds, target)
            files.append(str(target))
    if out is not None and not args.no_plots:
        status(f"writing the figures into {out}")
        for suffix, fn in (
            ("transfer_functions", plots.plot_transfer_functions),  # Fig. 4.11
            ("efficiency", plots.plot_efficiency),  # Fig. 4.12
            ("power_spectra", plots.plot_power_spectra),  # Fig. 4.13
            ("heading", plots.plot_power_vs_heading),  # Fig. 4.14
        ):
            target = out / f"{stem}_{suffix}.png"
            fn(result, path=target, selected=heading)  # the figures show this heading
            files.append(str(target))
        if args.sweep == "headings":
            target = out / "ship_power_sweep_headings.png"
            plots.plot_heading_sweep(sweep_ds, path=target)
            files.append(str(target))
        elif sweep_ds is not None:
            for dof in ("Heave", "Pitch", "Roll", "total"):
                for quantity in ("peak_power", "power_per_volume"):
                    target = out / f"ship_power_sweep_{args.sweep}_{dof.lower()}_{quantity}.png"
                    plots.plot_sweep(sweep_ds, dof=dof, quantity=quantity, path=target)
                    files.append(str(target))
    status.done()
    if args.json:
        payload = {
            "ship": ship.name,
            "sea_state": result.sea_state,
            "wave_heading_deg": heading,
            "rao_source": source,
            **uw.underway_attrs(*under),
            "power_w": _si_keys(summary),
            "power_vs_heading": _si_keys(result.to_dict()),
            "files": files,
        }
        if sweep_ds is not None:
            payload["sweep"] = {
                "kind": args.sweep,
                "dims": list(sweep_ds["peak_power"].dims),
                "coords": {k: np.asarray(sweep_ds[k].values).tolist()
                           for k in sweep_ds["peak_power"].dims},
                "peak_power_w": sweep_ds["peak_power"].values,
            }  # fmt: skip
        print_json(payload)
        return 0
    print(
        f"ship       : {ship.name}  (L_WL={ship.length_wl:.3f} m, B_WL={ship.beam:.3f} m, "
        f"displacement={ship.displacement:.6g} kg)"
    )
    print(f"sea state  : {result.sea_state}")
    print(f"heading    : {heading:g} deg to the waves (0 following, 90 beam, 180 head)")
    print(f"RAO source : {source}{'' if path is None else ' ' + path}")
    print(f"speed      : {under[0]:g} m/s ({','.join(under[1])}, {under[2]})")
    print(f"{'DOF':<8}{'peak [W]':>16}{'average [W]':>16}")
    for dof in result.dofs:
        print(
            f"{dof:<8}{summary[f'{dof.lower()}_peak_W']:>16.6g}"
            f"{summary[f'{dof.lower()}_average_W']:>16.6g}"
        )
    print(f"{'total':<8}{summary['total_peak_W']:>16.6g}{summary['total_average_W']:>16.6g}")
    for f in files:
        print(f"wrote {f}")  # fmt: skip
    return 0


def _si_keys(d: Any) -> Any:
    """Lower-case unit suffixes (``_W`` -> ``_w``, ``_W_m`` -> ``_w_m``), recursively."""
    if isinstance(d, dict):
        out = {}
        for k, v in d.items():
            for big, small in (("_W_m", "_w_m"), ("_W", "_w")):
                if k.endswith(big):
                    k = k[: -len(big)] + small
                    break
            out[k] = _si_keys(v)
        return out
    return d


def _ratio(args: argparse.Namespace) -> float:
    """Dimension ratio R implied by --scale / --fraction (1 if neither)."""
    from ..ship.catalogue import thesis_dimension_ratio

    if args.fraction is not None:
        return thesis_dimension_ratio(sea_state=_global(args.sea), fraction=args.fraction)
    return 1.0 if args.scale is None else float(args.scale)


def _global(sea: str) -> str:
    text = sea.strip().lower()
    if text not in ("min", "mean", "max"):
        raise ValueError("--sweep scales needs --sea min, mean or max (Tables 4.2-4.3)")
    return text
