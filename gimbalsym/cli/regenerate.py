"""``gimbalsym regenerate [MODEL ...]``: derive and rewrite generated artefacts."""

from __future__ import annotations

import sys
from pathlib import Path


def add_parser(sub) -> None:
    p = sub.add_parser("regenerate", help="re-derive models and rewrite generated/")
    p.add_argument("models", nargs="*", help="catalogue models (default: all)")
    p.add_argument("--out", type=Path, default=None,
                   help="output directory (default: generated/ of the source tree; a "
                        "non-editable install refuses, see `pip install -e .`)")
    p.set_defaults(handler=run)


def run(args) -> int:
    import time

    from ..catalogue import check_name
    from ..codegen.generate import regenerate
    from ..paths import regenerate_dir

    for name in args.models:
        check_name(name)
    try:
        # Never rewrite the copies inside a non-editable install: the repository would not see it.
        directory = args.out if args.out is not None else regenerate_dir()
    except FileNotFoundError as exc:
        print(f"gimbalsym regenerate: error: {exc}", file=sys.stderr)
        return 3
    t0 = time.perf_counter()
    for files in regenerate(args.models or None, directory):
        print(f"{files.name:<28} {files.seconds:6.2f} s  -> {files.artefact}")
    print(f"total {time.perf_counter() - t0:.2f} s")
    return 0
