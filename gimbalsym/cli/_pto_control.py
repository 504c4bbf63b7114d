"""``gimbalsym optimise-pto --control ...``: a PTO controller beyond constant damping.

The controller is optimised on the point's periodic steady state
(:class:`gimbalsym.pto.control_nlp.ControlProblem`), beside the constant damper under
the same generator and limits (the reference), and checked in the time domain.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from ..errors import InputError
from ..validation import check_number
from ._io import make_dir, print_json

__all__ = ["CONTROL_CHOICES", "add_control_options", "check_control_options", "run_control"]

CONTROL_CHOICES = ("damping", "spring-damper", "saturated", "declutch", "latch", "reactive",
                   "optimal")
"""``damping``: today's constant-damping optimisation; ``reactive``: the free periodic
torque with reactive power flow; ``optimal``: the free torque with passive flow."""

_FREE = {"reactive": "reactive", "optimal": "passive"}  # free torque -> its power flow


def add_control_options(parser: argparse.ArgumentParser) -> None:
    """``--control``, ``--power-flow``, ``--generator``, ``--max-torque-nm``,
    ``--max-current-a``."""
    parser.add_argument(
        "--control", choices=CONTROL_CHOICES, default="damping",
        help="PTO control: damping (default: one constant damping per axis, as ever), "
             "spring-damper (tau = -c qd - k q), saturated (velocity feedback saturating "
             "at the torque limit), declutch (a damper engaged for a duty cycle), "
             "latch (a brake holds the joint for a duty cycle at its turning points), "
             "reactive (free periodic torque, power may flow back) or optimal (free "
             "periodic torque, passive power flow); all but damping maximise the net "
             "electrical power and are compared with the damper")
    parser.add_argument("--power-flow", choices=("passive", "reactive"), default=None,
                        help="causal controllers: passive (P_pto >= 0 at every instant) or "
                             "reactive (default); fixed by --control reactive/optimal")
    parser.add_argument("--generator", choices=("prototype", "ideal"), default=None,
                        help="--control other than damping: the losses of the net electrical "
                             "power - prototype (Maxon DCX22L + 44:1: copper R i^2, gear "
                             "eta 0.81 each way; default for a catalogue model) or ideal "
                             "(lossless; default for your own model)")
    parser.add_argument("--max-torque-nm", type=float, default=None, metavar="NM",
                        help="--control other than damping: PTO torque limit [N m] (> 0; "
                             "default: the gearhead's 0.9 N m peak with the generator "
                             "limits, none without)")
    parser.add_argument("--max-current-a", type=float, default=None, metavar="A",
                        help="--control other than damping: generator current limit [A] "
                             "(> 0; needs --generator prototype)")


def check_control_options(args: argparse.Namespace) -> None:
    """The ``--control`` options against the others (one line, exit 2), before any work."""
    kind, flow = args.control, args.power_flow
    if kind == "damping":
        given = [o for o, v in (("--power-flow", flow), ("--generator", args.generator),
                                ("--max-torque-nm", args.max_torque_nm),
                                ("--max-current-a", args.max_current_a)) if v is not None]
        if given:
            raise InputError(f"{given[0]} is for --control other than damping (the "
                             "constant-damping optimisation keeps its options)")
        return
    if kind in _FREE and flow is not None and flow != _FREE[kind]:
        raise InputError(f"--power-flow {flow} contradicts --control {kind} (the free "
                         f"torque with {_FREE[kind]} power flow); use --control "
                         f"{'optimal' if kind == 'reactive' else 'reactive'}")
    if args.map:
        raise InputError(f"--control {kind} solves one point; --map takes --control "
                         "damping")
    if args.pto is not None or args.objective != "mechanical":
        raise InputError(f"--pto/--objective choose the damper's design; --control {kind} "
                         "always maximises the net electrical power (choose the losses "
                         "with --generator)")
    for name, value in (("--max-torque-nm", args.max_torque_nm),
                        ("--max-current-a", args.max_current_a)):
        if value is not None:
            check_number(name, value, "N m" if "torque" in name else "A", lower=0.0,
                         lower_inclusive=False)
    if args.max_current_a is not None and args.generator == "ideal":
        raise InputError("--max-current-a needs --generator prototype (the ideal generator "
                         "has no torque constant)")


def _control_setup(args: argparse.Namespace, model: Any, limits: Any
                   ) -> tuple[Any, Any, Any]:
    """``(kind, ControlLimits, Generator)`` of the options (checked by
    :func:`check_control_options`)."""
    from ..catalogue import MODELS
    from ..pto.control import IDEAL_GENERATOR, ControlLimits, Generator
    from ..pto.limits import resolve_limits

    kind = args.control
    flow = args.power_flow
    if kind in _FREE:
        flow, kind = _FREE[kind], "optimal"
    flow = flow or "reactive"
    gen_name = args.generator or ("prototype" if args.model in MODELS else "ideal")
    gen = Generator.from_datasheet() if gen_name == "prototype" else IDEAL_GENERATOR
    from ..prototype import MAXON_DCX22L

    lim = resolve_limits(model, limits)[0]
    rad_s = None
    if lim.max_motor_speed_rpm is not None:  # motor rpm -> joint rad/s (the prototype's
        # gearhead when the generator is ideal)
        ratio = MAXON_DCX22L.gear_ratio if gen.ideal else gen.gear_ratio
        rad_s = lim.max_motor_speed_rpm * 2 * math.pi / 60 / ratio
    climits = ControlLimits(
        max_torque=lim.max_peak_torque if args.max_torque_nm is None else args.max_torque_nm,
        max_angle=None if lim.max_angle_deg is None else math.radians(lim.max_angle_deg),
        max_speed=rad_s, max_current=args.max_current_a, power_flow=flow)
    return kind, climits, gen


def _save(res: Any, ref: Any, path: Path) -> None:
    """The optimised periodic orbit and torque (and the damper's) as netCDF."""
    import numpy as np

    from ..runner.netcdf import save_netcdf_arrays

    data: dict[str, Any] = {}
    for tag, r in (("control", res), ("damping", ref)):
        data[f"{tag}_time"] = ((f"{tag}_col",), np.asarray(r.t_control), {"units": "s"})
        for a_i, axis in enumerate(r.mechanical_power):
            data[f"{tag}_torque_{axis}"] = ((f"{tag}_col",), np.asarray(r.torque[a_i]),
                                            {"units": "N m"})
        data[f"{tag}_state_time"] = ((f"{tag}_pt",), np.asarray(r.t), {"units": "s"})
        data[f"{tag}_states"] = ((f"{tag}_pt", "state"), np.asarray(r.x), {})
    attrs = {"model": res.model_name, "controller": res.controller,
             "power_flow": res.power_flow, "generator": res.generator, "limits": res.limits,
             "net_power_w": res.net_power, "damping_net_power_w": ref.net_power,
             "power_back_w": res.power_back, "binding_limits": ", ".join(res.binding),
             "verified_power_w": float("nan") if res.verified_power is None
             else res.verified_power, "trusted": int(res.trusted),
             "source": "gimbalsym optimise-pto --control"}
    for k, v in res.parameters.items():
        attrs[f"parameter_{k}"] = v
    save_netcdf_arrays(data, attrs, path)


def _plot(res: Any, ref: Any, path: Path) -> None:
    """Torque and mechanical PTO power over one period, controller against damper."""
    import matplotlib.pyplot as plt

    from ..files import atomic_savefig

    axes = list(res.mechanical_power)
    fig, ax = plt.subplots(2, len(axes), figsize=(5.5 * len(axes), 6), squeeze=False,
                           sharex=True)
    T = res.scenario.period
    for a_i, axis in enumerate(axes):
        for r, style, lab in ((ref, "--", "constant damping"), (res, "-", res.controller)):
            ax[0, a_i].plot(r.t_control / T, r.torque[a_i], style, label=lab)
            ax[1, a_i].plot(r.t_control / T, r.pto_power[a_i], style, label=lab)
        ax[0, a_i].set_title(f"{axis}")
        ax[0, a_i].set_ylabel("PTO torque [N m]")
        ax[1, a_i].set_ylabel("mechanical PTO power [W]")
        ax[1, a_i].set_xlabel("time / period [-]")
        ax[1, a_i].axhline(0.0, color="0.6", lw=0.8)
        ax[0, a_i].legend(fontsize=8)
    fig.suptitle(f"{res.model_name}, {res.scenario.describe()}:\n{res.controller} "
                 f"({res.power_flow}) {res.net_power:.4g} W net vs damper "
                 f"{ref.net_power:.4g} W", fontsize=10)
    fig.tight_layout()
    atomic_savefig(fig, path, format="png", dpi=110)
    plt.close(fig)


def run_control(args: argparse.Namespace, model: Any, point: Any, limits: Any,
                out: Path | None, say: Any) -> int:
    """Optimise ``--control`` at ``point`` beside the damper; report, files, exit code."""
    from ..pto.control_nlp import ControlProblem
    kind, climits, gen = _control_setup(args, model, limits)
    common = {"limits": climits, "generator": gen, "n_intervals": args.intervals,
              "friction_width": args.friction_width,
              "parameters": getattr(args, "_overrides", None) or None}
    prob = ControlProblem(model, controller=kind, **common)
    if say:
        say(f"optimising the {args.control} PTO control of {model.name} at "
            f"{point.describe()} ({climits.describe()}) ...")
    res = prob.solve(point, n_starts=args.starts, verify=not args.no_verify)
    if say and res.success:
        say("the constant damper under the same generator and limits (the reference) ...")
    ref = (None if not res.success else res if kind == "damping" else
           ControlProblem(model, controller="damping", **common).solve(
               point, n_starts=args.starts, verify=not args.no_verify))
    infeasible = not res.success and res.status in ("Infeasible_Problem_Detected",
                                                   "Restoration_Failed")
    files = []
    if res.success and out is not None:
        make_dir(out)
        mu = point.heading_deg
        stem = (f"pto_control_{model.name}_{args.control}_{point.frequency_hz:g}Hz_"
                f"{mu:g}deg")
        nc, png = out / f"{stem}.nc", out / f"{stem}.png"
        _save(res, ref, nc)
        _plot(res, ref, png)
        files = [str(nc), str(png)]
    if args.json:
        d = res.to_dict() | {"control": args.control, "files": files,
                             "damping_reference": None if ref is None else ref.to_dict()}
        print_json(d)
    else:
        print(res.report(reference=ref))
        for f in files:
            print(f"  wrote {f}")
    if infeasible:
        raise InputError(f"the limits cannot be met by --control {args.control} "
                         f"({climits.describe()}; IPOPT: {res.status}): relax them")
    if not res.success:
        print(f"gimbalsym optimise-pto: NLP failed ({res.status})", file=sys.stderr)
        return 1
    if res.untrusted_reason is not None:
        print(f"gimbalsym optimise-pto: result cannot be trusted: {res.untrusted_reason}",
              file=sys.stderr)
        return 1
    return 0
