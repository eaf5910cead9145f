"""The command-line options that describe a counts export, and reading it, for every command
that takes one (`backtest --counts`, `district init --counts`): long or wide, and its clock."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

from pipeline.errors import UserError

if TYPE_CHECKING:
    import pandas as pd

NONEXISTENT = ("drop", "shift", "refuse")


def add_export_arguments(p: argparse.ArgumentParser) -> None:
    """--wide, --date, --intervals and --nonexistent-times (the long table's --key, --time and
    --value stay with each command, whose help says what its keys are)."""
    p.add_argument("--wide", action="store_true",
                   help="--counts is a wide table: one row per detector and day, one column per interval "
                        "of the day (its date column and interval columns detected, or named with --date "
                        "and --intervals)")
    p.add_argument("--date", metavar="COL", help="with --wide: the date column (default: a column named "
                   "date or day)")
    p.add_argument("--intervals", metavar="COL", nargs="+",
                   help="with --wide: the interval columns in order, or FIRST..LAST (default: columns "
                        "named by clock time, 00:00 00:15 ..., or numbered, V00..V95)")
    p.add_argument("--nonexistent-times", choices=NONEXISTENT, default=None,
                   help="counts at local times the spring-forward skips (an export that writes every "
                        "interval of every day): drop them (default), shift them (read at the UTC offset "
                        "before the change), or refuse the table; zeros there are always dropped "
                        "(a district's [data] nonexistent_times)")


def export_options_given(args: argparse.Namespace) -> list[str]:
    """The options of a --counts export that were given, to refuse them without one."""
    flags = {"key": "--key", "time": "--time", "value": "--value", "wide": "--wide", "date": "--date",
             "intervals": "--intervals", "nonexistent_times": "--nonexistent-times"}
    return [f for a, f in flags.items() if getattr(args, a, None)]


def read_export(args: argparse.Namespace, off_grid: str) -> pd.DataFrame:
    """The --counts file as a Counts frame, read long or (--wide) wide; notes in attrs."""
    nonexistent = args.nonexistent_times or "drop"
    if args.wide:
        if args.time or args.value:
            raise UserError("--time and --value name a long table's columns; a wide table (--wide) has a "
                            "date column (--date) and interval columns (--intervals)")
        from forecasting.wide import read_wide
        return read_wide(Path(args.counts), args.key, args.date, args.intervals, args.timezone, off_grid,
                         nonexistent)
    if args.date or args.intervals:
        raise UserError("--date and --intervals name a wide table's columns; add --wide, or name a long "
                        "table's columns with --time and --value")
    from forecasting.tables import read_table
    return read_table(Path(args.counts), args.key, args.time, args.value, timezone=args.timezone,
                      off_grid=off_grid, nonexistent=nonexistent)
