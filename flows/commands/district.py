"""`signalplan district init`: a district folder from a SUMO network and a counts export.

Writes the folder (`pipeline.scaffold`), then checks it and prints what a nightly still needs.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from flows.export_args import add_export_arguments, export_options_given, read_export
from pipeline.errors import UserError


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("district", help="set up a district folder",
                              description="Set up a district folder for the nightly run.")
    sub = p.add_subparsers(dest="district_command", metavar="SUBCOMMAND")
    i = sub.add_parser("init", help="a district folder from a SUMO network and a counts export",
                       description="Write DIR/district.toml (every setting, commented), the network, the "
                                   "incumbent programs exported from the network's own tlLogic, the counts "
                                   "as the Counts parquet dataset and a detectors.csv template; then check "
                                   "the folder and print what a nightly still needs.")
    i.add_argument("--net", required=True, metavar="NET.net.xml", help="the SUMO network, with its programs")
    i.add_argument("--out", required=True, metavar="DIR", help="the new district folder")
    i.add_argument("--name", help="district name (default: the folder's name)")
    i.add_argument("--counts", metavar="FILE", help="a count table, CSV or parquet: per movement "
                   "(intersection_id approach movement) or per detector (with --detectors); long (a row "
                   "per series and interval), or wide with --wide (a row per detector and day)")
    i.add_argument("--key", metavar="COL", nargs="+", help="key columns of --counts (a detector id, or "
                   "intersection_id approach movement)")
    i.add_argument("--time", metavar="COL", help="timestamp column of --counts (default interval_start)")
    i.add_argument("--value", metavar="COL", help="count column of --counts (default count)")
    add_export_arguments(i)
    i.add_argument("--detectors", metavar="FILE", help="detectors.csv: detector_id, lane or edge, optional "
                   "movement (the turns a turn-lane detector counts); the template init writes lists the lanes")
    i.add_argument("--turns", metavar="FILE", help="turns.csv with --detectors: a survey's turning ratios, "
                   "intersection_id, approach, movement, ratio (else each lane's count is split over its turns)")
    i.add_argument("--timezone", default="UTC", help="IANA zone the counts were taken in (default UTC)")
    i.add_argument("--country", default="", help="public-holiday calendar, ISO code e.g. AU")
    i.add_argument("--off-grid", choices=("refuse", "snap"), default="refuse",
                   help="a count off the interval grid: refuse (default) or snap to the nearest interval")
    i.set_defaults(func=_init)
    p.set_defaults(func=lambda args: (p.print_help(), 0)[1])


def _init(args: argparse.Namespace) -> int:
    from forecasting.cube import check_timezone
    from pipeline.scaffold import check_district, init_district
    check_timezone(args.timezone, "--timezone")
    counts = None
    if args.counts:
        counts = read_export(args, args.off_grid)
        if int(counts["interval_s"].iloc[0]) != 900:
            raise UserError(f"{args.counts}: counts every {int(counts['interval_s'].iloc[0]) // 60} min; the "
                            "Counts dataset holds 15-minute counts (aggregate the export first)")
    elif export_options_given(args):
        raise UserError(f"{', '.join(export_options_given(args))} describe a --counts table; give "
                        "--counts FILE")
    detectors = Path(args.detectors) if args.detectors else None
    turns = Path(args.turns) if args.turns else None
    for f in (detectors, turns):
        if f is not None and not f.is_file():
            raise UserError(f"{f}: file not found")
    notes = [*(counts.attrs.get("notes", []) if counts is not None else [])]
    # the district records how its history's clock-change rows were read
    data = {"nonexistent_times": args.nonexistent_times} if args.nonexistent_times else None
    notes += init_district(Path(args.net), Path(args.out), args.name, args.timezone, args.country, counts,
                           detectors, args.counts or "counts", turns, data)
    for n in notes:
        print(f"note: {n}", file=sys.stderr)
    missing = check_district(Path(args.out))
    print(f"wrote district {args.out}")
    if missing:
        print("before a nightly can run:")
        for m in missing:
            print(f"  - {m}")
    else:
        print(f"ready: signalplan nightly --district {args.out}")
    return 0
