"""``gimbalsym regenerate [MODEL ...]``: derive and rewrite generated artefacts."""

from __future__ import annotations

from . import _options as opt


def add_parser(sub) -> None:
    p = sub.add_parser("regenerate", help="re-derive models and rewrite generated/")
    p.add_argument("models", nargs="*", help="catalogue models (default: all)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="output directory (default: generated/ of the source tree; a "
                        "non-editable install refuses, see `pip install -e .`)")
    opt.add_json(p)
    p.set_defaults(handler=run)


def run(args) -> int:
    import time

    from ..catalogue import check_name
    from ..codegen.generate import regenerate
    from ..errors import StorageError
    from ..paths import regenerate_dir
    from ._io import check_out_dir, print_json

    for name in args.models:
        check_name(name)
    if args.out is not None:
        out = check_out_dir(args.out)
    else:
        try:
            # Never rewrite the copies inside a non-editable install: the repository would
            # not see it.
            out = regenerate_dir()
        except FileNotFoundError as exc:
            raise StorageError(str(exc)) from None
    t0 = time.perf_counter()
    rows = []
    for files in regenerate(args.models or None, out):
        rows.append({"model": files.name, "time_s": files.seconds,
                     "artefact": str(files.artefact)})
        if not args.json:
            print(f"{files.name:<28} {files.seconds:6.2f} s  -> {files.artefact}")
    total = time.perf_counter() - t0
    if args.json:
        print_json({"models": rows, "total_time_s": total})
    else:
        print(f"total {total:.2f} s")
    return 0
