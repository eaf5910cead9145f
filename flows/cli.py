"""`signalplan`: the command line. Each subcommand lives in its own module under flows/commands/."""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

import flows.commands
from pipeline.errors import UserError


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="signalplan",
        description="Day-ahead traffic-signal timing plans from detector counts: forecast, plan, "
                    "validate in SUMO, report for engineer approval.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for mod in sorted(pkgutil.iter_modules(flows.commands.__path__), key=lambda m: m.name):
        importlib.import_module(f"flows.commands.{mod.name}").register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except UserError as exc:
        print(f"signalplan {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"signalplan {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
