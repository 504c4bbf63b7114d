"""The ``gimbalsym`` command line.

Each sub-command lives in its own module of this package and exposes
``add_parser(subparsers)``; the module's heavy imports happen inside its handler so
that ``gimbalsym --help`` starts fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

# Sub-command modules, in the order they are listed by ``gimbalsym --help``.
_COMMAND_MODULES: tuple[str, ...] = (
    "models",
    "show",
    "regenerate",
    "seastate",
    "sweep",
    "simulate",
    "compare",
    "ship_power",
    "optimise_pto",
    "power_matrix", "harvest",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="gimbalsym",
        description="Symbolic-to-numeric modelling of gimballed pendulum energy harvesters.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in _COMMAND_MODULES:
        importlib.import_module(f"{__name__}.{name}").add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    from ..errors import GimbalsymError

    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.handler(args) or 0)
    except (GimbalsymError, ValueError) as exc:
        print(f"gimbalsym {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"gimbalsym {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
