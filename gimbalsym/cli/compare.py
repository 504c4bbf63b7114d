"""``gimbalsym compare``: gimbal_2dof vs full_gimbal over a coupled Table 5.2 case.

Examples::

    gimbalsym compare --case B3 --out results --report docs/comparison.md
    gimbalsym compare --case A3 --duration 40 --freq 0.8 0.9 1.2
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register the ``compare`` sub-command on an argparse sub-parsers object."""
    parser = subparsers.add_parser(
        "compare",
        help="compare gimbal_2dof with full_gimbal over the B3/A3 matrix (markdown report)",
        description=(
            "Run (or reuse from --out) a coupled Table 5.2 case on gimbal_2dof and "
            "full_gimbal, and the 1-DOF cases on driven_pendulum, and write a markdown "
            "report: where the models agree within 5 %, where they differ and by how much, "
            "and the coupled-vs-1-DOF ratios of the thesis's Sections 5.5.1-5.5.2."
        ),
    )
    parser.add_argument("--case", nargs="+", default=["B3", "A3"], metavar="CASE",
                        help="coupled cases (default: B3 A3)")
    parser.add_argument("--out", type=Path, default=Path("results"), metavar="DIR",
                        help="directory of the campaign results (reused when present)")
    parser.add_argument("--report", type=Path, default=None, metavar="FILE",
                        help="markdown report (default: <out>/comparison.md)")
    parser.add_argument("--duration", type=float, default=60.0, metavar="S")
    parser.add_argument("--substeps", type=int, default=None, metavar="N")
    parser.add_argument("--freq", type=float, nargs="+", default=None, metavar="HZ")
    parser.add_argument("--heading", type=float, nargs="+", default=None, metavar="DEG")
    parser.add_argument("--tolerance", type=float, default=0.05,
                        help="relative difference counted as agreement (default 0.05)")
    parser.add_argument("--no-progress", action="store_true")
    parser.set_defaults(handler=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..files import atomic_write_text
    from ..simulation.campaign import CampaignSettings
    from ..simulation.compare import compare_models, report_markdown

    if not 0 < args.tolerance < 1:
        raise ValueError(f"tolerance = {args.tolerance!r} is out of range; valid range (0, 1)")
    kw: dict[str, Any] = {"duration": args.duration}
    if args.substeps is not None:
        kw["substeps"] = args.substeps
    if args.freq:
        kw["frequencies_hz"] = tuple(args.freq)
    if args.heading:
        kw["headings_deg"] = tuple(args.heading)
    settings = CampaignSettings(**kw)
    parts = []
    for case in args.case:
        cmp = compare_models(case, settings=settings, out_dir=args.out,
                             progress=not args.no_progress)
        parts.append(report_markdown(cmp, tolerance=args.tolerance))
    text = "\n".join(parts)
    path = args.report or (args.out / "comparison.md")
    atomic_write_text(path, text)
    print(text)
    print(f"wrote {path}")
    return 0
