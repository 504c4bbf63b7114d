"""The ``gimbalsym`` command line (the contract: docs/cli.md).

Each sub-command lives in its own module of this package and exposes
``add_parser(subparsers)``; the module's heavy imports happen inside its handler so
that ``gimbalsym --help`` starts fast.  Shared option definitions are in
:mod:`._options`, JSON and output checks in :mod:`._io`, Ctrl-C handling in
:mod:`._interrupt`.

Exit codes: 0 success; 1 ran, but the result cannot be trusted; 2 bad input or usage;
3 environment or file-system problem; 130 interrupted.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from .. import __version__
from ..errors import ArtefactError, GimbalsymError
from . import _interrupt
from ._collector import command_collector, freeze_imported
from ._io import route_library_logs
from ._options import check_args

EXIT_OK, EXIT_UNTRUSTED, EXIT_USAGE, EXIT_ENVIRONMENT, EXIT_INTERRUPTED = 0, 1, 2, 3, 130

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
    "optimise_pto", "control_simulate",
    "ship_simulate", "ship_sweep", "power_matrix", "harvest", "sea_simulate",
    "retrofit", "identify",
)


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line on stderr (exit 2), pointing at ``--help``."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _version() -> str:
    return f"gimbalsym {__version__}"


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="gimbalsym",
        description="Symbolic-to-numeric modelling of gimballed pendulum energy harvesters. "
                    "Options, units, JSON keys and exit codes: docs/cli.md.",
    )
    parser.add_argument("--version", action="version", version=_version())
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name in _COMMAND_MODULES:
        importlib.import_module(f"{__name__}.{name}").add_parser(sub)
    return parser


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return text or type(exc).__name__


def _os_message(exc: OSError) -> str:
    if exc.strerror and exc.filename:
        return f"{exc.strerror}: {exc.filename!s}"
    return _one_line(exc)


def main(argv: Sequence[str] | None = None) -> int:
    route_library_logs()  # before Capytaine's import could claim stdout for its logs

    prog = "gimbalsym"
    # From the first moment the CLI controls; as a process (argv None), a Ctrl-C after the
    # command has ended is ignored, so that it cannot turn its exit code into death by
    # SIGINT during the interpreter's shutdown.
    with _interrupt.handling(ignore_after=argv is None), command_collector():
        try:
            args = build_parser().parse_args(argv)
            prog = f"gimbalsym {args.command}"
            from ._notice import as_notes

            check_args(args)  # the one validation step: before any work, load or write
            freeze_imported()  # what checking imported lives as long as the process
            with as_notes(prog):
                code = int(args.handler(args) or 0)
            if not _interrupt.requested():
                return code
            # Ctrl-C landed inside a CasADi call that swallowed it and the command ran to
            # its end (its files are complete): still the interrupt the user asked for
            raise KeyboardInterrupt
        except BrokenPipeError:  # stdout closed early (e.g. `| head`): nothing left to say
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return EXIT_OK
        except KeyboardInterrupt:
            code, msg = EXIT_INTERRUPTED, "interrupted"
        except BaseException as exc:  # noqa: BLE001 - mapped to the exit-code table below
            if _interrupt.requested():
                # CasADi's SWIG layer turns an interrupt into unrelated exceptions
                code, msg = EXIT_INTERRUPTED, "interrupted"
            elif isinstance(exc, SystemExit):
                raise
            elif isinstance(exc, ArtefactError):
                code, msg = EXIT_ENVIRONMENT, _one_line(exc)
            elif isinstance(exc, OSError):
                code, msg = EXIT_ENVIRONMENT, _os_message(exc)
            elif isinstance(exc, ImportError):
                code, msg = EXIT_ENVIRONMENT, (f"missing optional dependency "
                                               f"{exc.name or ''}: {_one_line(exc)}").strip()
            elif isinstance(exc, GimbalsymError | ValueError):
                code, msg = EXIT_USAGE, _one_line(exc)
            else:
                raise
    print(f"{prog}: {'error: ' if code != EXIT_INTERRUPTED else ''}{msg}", file=sys.stderr)
    if code == EXIT_INTERRUPTED and argv is None:
        # A KeyboardInterrupt raised inside code run through PyRun_* (as CasADi's SWIG
        # layer does) sets CPython's "unhandled interrupt" flag even though it was handled
        # here, and the interpreter would then end by re-raising SIGINT (exit -2) instead
        # of 130.  Everything is written atomically and closed by now: leave directly.

        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    return code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
