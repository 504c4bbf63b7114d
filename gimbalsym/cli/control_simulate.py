"""``gimbalsym control-simulate``: a time-domain run of a PTO controller in an irregular sea.

Examples::

    gimbalsym control-simulate --model driven_pendulum --horizon-s 3
    gimbalsym control-simulate --model full_gimbal --base-angle-deg 45 --horizon-s 3 --json
    gimbalsym control-simulate --controller mpc-nlp --horizon-s 6 --out results

A seeded random-phase base-acceleration sea (white spectrum ``--accel-psd`` over
``--omega-min`` ... ``--omega-max``, ``--n-omega`` components, so it repeats every
``2 pi n / (omega_max - omega_min)``) drives a pivot-driven model under a receding-
horizon controller (MPC) with the prediction horizon ``--horizon-s``: ``mpc`` the
compiled QP MPC (:func:`gimbalsym.pto.mpc_qp.receding_horizon`), ``mpc-nlp`` the IPOPT
MPC on the nonlinear model (:func:`gimbalsym.pto.mpc.receding_horizon_nlp`, slow).  The
mean net electrical power after ``--transient-s`` is compared with the non-causal
optimum of the same realisation (the periodic free-torque optimum over its repeat
period: the bound of every controller).  Exit 1 when the run diverges or beats the
bound by more than 1 % (then its accounting is wrong); exit 2 for bad input, e.g. a
horizon longer than the record.  docs/control.md.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

import gimbalsym

from ..errors import InputError
from ..validation import check_number, collect
from . import _options as opt
from ._io import check_out_dir, make_dir, print_json

__all__ = ["add_parser"]

NONCAUSAL_MAX_INTERVALS = 2000
"""Longest non-causal optimum computed (repeat period / step) [-]."""


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``control-simulate``."""
    parser = subparsers.add_parser(
        "control-simulate",
        help="a time-domain run of a PTO controller (MPC) in an irregular base-motion sea, "
             "against the non-causal optimum",
        description="Run a receding-horizon PTO controller (MPC) with a wave-prediction "
                    "horizon on a pivot-driven model in a seeded irregular base-motion sea "
                    "and compare its mean net electrical power with the non-causal optimum "
                    "of the same realisation. Exit 1 when the run diverges or beats the "
                    "bound; exit 2 for bad input (a horizon longer than the record, ...).")
    opt.add_model(parser, default="driven_pendulum",
                  help="pivot-driven catalogue model with PTO joints")
    parser.add_argument("--controller", choices=("mpc", "mpc-nlp"), default="mpc",
                        help="mpc: the compiled QP MPC (linear prediction, fast; default); "
                             "mpc-nlp: IPOPT on the nonlinear model at every step (slow)")
    parser.add_argument("--horizon-s", dest="horizon_s", type=float, required=True,
                        metavar="H", help="prediction horizon [s] (--step-s ... the run)")
    parser.add_argument("--step-s", dest="step_s", type=float, default=0.1, metavar="DT",
                        help="control step [s] (0, 1] (default 0.1)")
    sea = parser.add_argument_group("sea (a white base-acceleration spectrum)")
    sea.add_argument("--accel-psd", dest="accel_psd", type=float, default=0.05,
                     metavar="S", help="base-acceleration spectral density "
                     "[(m/s^2)^2 s/rad] (> 0; default 0.05)")
    sea.add_argument("--omega-min", type=float, default=None, metavar="W",
                     help="band [rad/s] (default 0.7 x the model's natural frequency)")
    sea.add_argument("--omega-max", type=float, default=None, metavar="W",
                     help="band [rad/s] (default 1.3 x the natural frequency)")
    sea.add_argument("--n-omega", type=int, default=8, metavar="N",
                     help="components (default 8)")
    sea.add_argument("--seed", type=int, default=1, metavar="N",
                     help="seed (>= 0) of the random phases (default 1)")
    opt.add_base_angle(parser, many=False, default=0.0)
    parser.add_argument("--duration-s", dest="duration_s", type=float, default=None,
                        metavar="T", help="run length [s] (default two repeat periods)")
    parser.add_argument("--transient-s", dest="transient_s", type=float, default=None,
                        metavar="T", help="discarded start [s] (default one repeat period)")
    parser.add_argument("--generator", choices=("prototype", "ideal"), default="prototype",
                        help="losses of the net electrical power (default prototype: "
                             "Maxon DCX22L + 44:1)")
    parser.add_argument("--max-torque-nm", type=float, default=0.9, metavar="NM",
                        help="PTO torque limit [N m] (> 0; default the gearhead's 0.9)")
    parser.add_argument("--max-angle-deg", type=float, default=60.0, metavar="DEG",
                        help="swing limit [deg] (0, 180) (default 60)")
    opt.add_set(parser)
    opt.add_out(parser, what="directory of the run's netCDF and PNG")
    opt.add_progress(parser)
    opt.add_json(parser)
    parser.set_defaults(handler=run, check=_check)
    return parser


def _check(args: argparse.Namespace) -> tuple[Any, Any, dict[str, float], Path | None]:
    """Every input check before any work: ``(model, realisation, overrides, out)``."""
    import numpy as np

    from ..pto.mpc_qp import linear_prediction
    from ..pto.spectral import random_phase_realisation
    from ..roles import model_roles

    with collect() as v:
        v.number("--horizon-s", args.horizon_s, "s", lower=0.0, lower_inclusive=False)
        v.number("--step-s", args.step_s, "s", lower=0.0, upper=1.0, lower_inclusive=False)
        v.number("--accel-psd", args.accel_psd, "(m/s^2)^2 s/rad", lower=0.0,
                 lower_inclusive=False, upper=1e6)
        v.number("--max-torque-nm", args.max_torque_nm, "N m", lower=0.0,
                 lower_inclusive=False, upper=1e6)
        v.number("--max-angle-deg", args.max_angle_deg, "deg", lower=0.0, upper=180.0,
                 lower_inclusive=False, upper_inclusive=False)
        v.integer("--n-omega", args.n_omega, lower=1, upper=100000)
        v.integer("--seed", args.seed, lower=0)
    args.base_angle_deg = opt.check_angles("--base-angle-deg", [args.base_angle_deg])[0]
    model = gimbalsym.load_model(args.model)
    roles = model_roles(model)
    if not roles.pto_axes or roles.base == () or not model.inputs:
        raise InputError(f"model {args.model!r} cannot take the MPC: it needs PTO joints "
                         "driven at the pivot (driven_pendulum, gimbal_2dof, full_gimbal)")
    overrides = opt.check_set(model, opt.parse_set(args.set))
    lo, hi = args.omega_min, args.omega_max
    if lo is None or hi is None:
        p = model.parameter_vector(overrides)
        A = linear_prediction(model, p, roles.pto_axes,
                              coulomb=[n for fe in roles.friction if fe.kind == "coulomb"
                                       for n in fe.parameters])[0]
        wn = float(np.min(np.abs(np.linalg.eigvals(A).imag)[np.abs(
            np.linalg.eigvals(A).imag) > 0], initial=np.inf))
        if not math.isfinite(wn):
            raise InputError(f"model {args.model!r} has no oscillating mode at rest: give "
                             "--omega-min and --omega-max")
        lo = 0.7 * wn if lo is None else lo
        hi = 1.3 * wn if hi is None else hi
    real = random_phase_realisation(lambda w: np.full_like(w, args.accel_psd),
                                    omega_min=lo, omega_max=hi, n_components=args.n_omega,
                                    seed=args.seed)
    args.omega_min, args.omega_max = lo, hi
    T = real.repeat_period
    args.duration_s = check_number("--duration-s", 2 * T if args.duration_s is None
                                   else args.duration_s, "s", lower=args.step_s, upper=1e7)
    args.transient_s = check_number("--transient-s", min(T, args.duration_s / 2)
                                    if args.transient_s is None else args.transient_s, "s",
                                    lower=0.0, upper=args.duration_s - args.step_s)
    check_number("--horizon-s", args.horizon_s, "s", lower=args.step_s,
                 upper=args.duration_s)  # a horizon longer than the record: exit 2
    args._checked = (model, real, overrides, check_out_dir(args.out))
    return args._checked


def _save(r: Any, summary: dict[str, Any], path: Path) -> None:
    """The run's steps (torques, energies) and states, the summary as attributes."""
    from ..runner.netcdf import save_netcdf_arrays

    data = {"time": (("step",), r.t, {"units": "s"}),
            "torque": (("step", "axis"), r.torque[:, :, 0], {"units": "N m"}),
            "states": (("point", "state"), r.x, {}),
            "net_energy": (("step",), r.step_energy[:, 0], {"units": "J"}),
            "mechanical_energy": (("step",), r.step_energy[:, 1], {"units": "J"}),
            "returned_energy": (("step",), r.step_energy[:, 2], {"units": "J"})}
    attrs = {k: (float("nan") if v is None else int(v) if isinstance(v, bool) else v)
             for k, v in summary.items() if not isinstance(v, list)}
    attrs["source"] = "gimbalsym control-simulate"
    save_netcdf_arrays(data, attrs | {"axes": ", ".join(summary["axes"])}, path)


def _plot(r: Any, model: Any, summary: dict[str, Any], path: Path) -> None:
    """Joint angles, PTO torques and the cumulative net and returned energy."""
    import matplotlib.pyplot as plt
    import numpy as np

    from ..files import atomic_savefig

    fig, ax = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    tx = np.arange(r.x.shape[0]) * r.step_s
    for i, q in enumerate(model.coordinates):
        ax[0].plot(tx, np.degrees(r.x[:, i]), lw=0.8, label=q)
    ax[0].set_ylabel("joint angle [deg]")
    ax[0].legend(fontsize=8, loc="upper right")
    for a_i, a in enumerate(summary["axes"]):
        ax[1].step(r.t, r.torque[:, a_i, 0], where="post", lw=0.8, label=a)
    ax[1].set_ylabel("PTO torque [N m]")
    ax[1].legend(fontsize=8, loc="upper right")
    ax[2].plot(r.t + r.step_s, np.cumsum(r.step_energy[:, 0]), label="net electrical")
    ax[2].plot(r.t + r.step_s, np.cumsum(r.step_energy[:, 2]), label="returned to the joint")
    ax[2].axvline(summary["transient_s"], color="0.6", ls=":", lw=0.8)
    ax[2].set_ylabel("cumulative energy [J]")
    ax[2].set_xlabel("time [s]")
    ax[2].legend(fontsize=8, loc="upper left")
    nc = summary["noncausal_net_power_w"]
    fig.suptitle(f"{model.name}: {summary['controller']}, horizon {summary['horizon_s']:g} s;"
                 f" {1e3 * summary['net_power_w']:.3g} mW net after the transient"
                 + ("" if nc is None else f" (non-causal optimum {1e3 * nc:.3g} mW)"),
                 fontsize=10)
    fig.tight_layout()
    atomic_savefig(fig, path, format="png", dpi=110)
    plt.close(fig)


def run(args: argparse.Namespace) -> int:
    """Handler of ``gimbalsym control-simulate``."""
    from ..pto.control import IDEAL_GENERATOR, ControlLimits, Generator
    from ..pto.mpc import noncausal_optimum, receding_horizon_nlp
    from ..pto.mpc_qp import receding_horizon

    model, real, overrides, out = getattr(args, "_checked", None) or _check(args)
    exc = real.excitation(heading_deg=args.base_angle_deg)
    gen = Generator.from_datasheet() if args.generator == "prototype" else IDEAL_GENERATOR
    lim = ControlLimits(max_torque=args.max_torque_nm,
                        max_angle=math.radians(args.max_angle_deg))
    show = not (args.json or args.no_progress)
    say = (lambda msg: print(msg, file=sys.stderr, flush=True)) if show else None
    common = {"limits": lim, "generator": gen, "parameters": overrides or None}
    if say:
        say(f"{args.controller} on {model.name}, horizon {args.horizon_s:g} s, "
            f"{args.duration_s:g} s of a {args.n_omega}-component sea ...")
    kw = {"horizon_s": args.horizon_s, "duration_s": args.duration_s, **common}
    why = None
    try:
        if args.controller == "mpc":
            r = receding_horizon(model, exc, step_s=args.step_s, **kw)
        else:
            r = receding_horizon_nlp(model, exc, step_s=args.step_s, **kw)
    except RuntimeError as e:  # a diverged run: ran, but no result to trust
        print(f"gimbalsym control-simulate: result cannot be trusted: {e}", file=sys.stderr)
        return 1
    net, mech, back = r.mean_after(args.transient_s)
    T = real.repeat_period
    nc = None
    if T / min(args.step_s, 0.15) <= NONCAUSAL_MAX_INTERVALS:
        if say:
            say("the non-causal optimum of the same realisation ...")
        nc = noncausal_optimum(model, exc, step_s=min(args.step_s, 0.15), **common).net_power
        if net > nc * 1.01:
            why = (f"the controller's {net:.6g} W beats the non-causal bound {nc:.6g} W by "
                   "more than 1 %")
    summary = {"model": model.name, "controller": args.controller,
               "axes": list(model.roles.pto_axes), "horizon_s": args.horizon_s,
               "step_s": r.step_s, "duration_s": r.duration_s,
               "transient_s": args.transient_s, "accel_psd": args.accel_psd,
               "omega_min": args.omega_min, "omega_max": args.omega_max,
               "n_omega": args.n_omega, "seed": args.seed,
               "base_angle_deg": args.base_angle_deg, "repeat_period_s": T,
               "generator": gen.describe(), "limits": lim.describe(),
               "net_power_w": net, "mechanical_power_w": mech, "power_back_w": back,
               "noncausal_net_power_w": nc,
               "fraction_of_noncausal": None if nc is None else net / nc,
               "qp_steps": r.solves if args.controller == "mpc" else None,
               "wall_s": r.wall_s, "real_time_factor": r.real_time_factor,
               "trusted": why is None, "trust_reason": why}
    files = []
    if out is not None:
        make_dir(out)
        stem = f"control_simulate_{model.name}_{args.controller}"
        nc_path, png = out / f"{stem}.nc", out / f"{stem}.png"
        # the files hold results only: wall time differs run to run (stdout/JSON give it)
        results = {k: v for k, v in summary.items() if k not in ("wall_s", "real_time_factor")}
        _save(r, results, nc_path)
        _plot(r, model, results, png)
        files = [str(nc_path), str(png)]
    if args.json:
        print_json(summary | {"files": files})
    else:
        print(f"{args.controller} on {model.name}, horizon {args.horizon_s:g} s, step "
              f"{r.step_s:g} s, {r.duration_s:g} s ({gen.describe()}; {lim.describe()})")
        print(f"  mean net electrical power after {args.transient_s:g} s: {net:.6g} W "
              f"(mechanical {mech:.6g} W, power flowing back {back:.6g} W)")
        if nc is not None:
            print(f"  non-causal optimum of the same realisation: {nc:.6g} W "
                  f"({net / nc:.1%} reached)")
        print(f"  {r.real_time_factor:.0f} x real time ({r.wall_s:.2f} s wall)")
        for f in files:
            print(f"  wrote {f}")
    if why is not None:
        print(f"gimbalsym control-simulate: result cannot be trusted: {why}", file=sys.stderr)
        return 1
    return 0
