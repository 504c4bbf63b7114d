"""``gimbalsym models``: list the catalogue."""

from __future__ import annotations

from . import _options as opt


def add_parser(sub) -> None:
    p = sub.add_parser("models", help="list the model catalogue")
    opt.add_json(p)
    p.set_defaults(handler=run)


def run(args) -> int:
    from ..catalogue import MODELS
    from ._io import print_json

    if args.json:
        print_json({"models": [{"name": n, "description": d} for n, d in MODELS.items()]})
        return 0
    width = max(map(len, MODELS))
    for name, desc in MODELS.items():
        print(f"{name:<{width}}  {desc}")
    return 0
