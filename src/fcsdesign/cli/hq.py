"""``fcsdesign hq FILE [--condition] [--class] [--category] [--json]``: MIL-F-8785C Levels of
a condition, open loop (docs/hq-json.md)."""

from __future__ import annotations

import argparse
import json

from fcsdesign.requirements import evaluate_condition


def run(args: argparse.Namespace) -> int:
    ev = evaluate_condition(args.file, args.condition, mil_class=args.mil_class,
                            category=args.category)
    if args.json:
        print(json.dumps(ev.to_dict(), indent=2, allow_nan=False))
    else:
        print(ev)
    return 0
