"""`signalplan district init`: a district folder from a SUMO network and a counts export.

Writes the folder (`pipeline.scaffold`), then checks it and prints what a nightly still needs.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from flows.export_args import add_export_arguments, export_options_given, read_export
from pipeline.district import SignalSettings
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
    i.add_argument("--timings", metavar="DIR", help="the city's timing sheets (phases.csv, patterns.csv, "
                   "schedule.csv, optional actuation.csv; README, Timing sheets): the incumbent is built from "
                   "them, checked against the network and by the conflict monitor, not from the network's "
                   "own programs")
    i.set_defaults(func=_init)
    t = sub.add_parser("timings", help="the incumbent of a district from the city's timing sheets",
                       description="Build the district's incumbent programs (a program per pattern, a WAUT "
                                   "switching them by the schedule) from timing sheets, check them against the "
                                   "network and by the conflict monitor, and only then replace the incumbent, "
                                   "copy the sheets into the district and record them in district.toml.")
    t.add_argument("--district", required=True, metavar="DIR", help="the district folder")
    t.add_argument("--timings", required=True, metavar="DIR", help="the timing sheets' folder")
    t.set_defaults(func=_timings)
    p.set_defaults(func=lambda args: (p.print_help(), 0)[1])


SHEETS_DAY = "2001-01-01"   # the incumbent's schedule is wall-clock time on a 24-hour day (`on_day` moves it)


def incumbent_from_sheets(folder: Path, net_file: Path, signal: SignalSettings, district: str, out: Path) -> Path:
    """The incumbent's programs built from the timing sheets in `folder` (a tlLogic per pattern, a
    WAUT switching them at the schedule's wall-clock times), checked against the network (every
    signal, phase and movement the sheets name: `plan_from_sheets`) and then by the conflict monitor
    on the written file; written to `out`. Any fault is one UserError and `out` is not left."""
    from pipeline.network import load_network
    from pipeline.sumo.programs import plan_to_additional
    from pipeline.timing_sheets import FILES, plan_from_sheets
    from planner.judge.monitor import check_file
    folder = Path(folder)
    if not folder.is_dir():
        raise UserError(f"--timings {folder}: folder not found; expected the timing sheets' folder "
                        f"({', '.join(FILES)})")
    network = load_network(net_file)
    if network.skipped:
        tls, why = next(iter(sorted(network.skipped.items())))
        raise UserError(f"--timings {folder}: {len(network.skipped)} of {len(network.signals)} signals of "
                        f"{net_file.name} are not plain four-leg crosses ({tls}: {why}); the nightly plans such "
                        "a network against its own programs, so timing sheets are imported on networks of "
                        "plain crosses only")
    plan = plan_from_sheets(folder, network, signal, district=district, target_date=SHEETS_DAY, name="incumbent")
    try:
        plan_to_additional(plan, network, out, timezone="UTC")
        faults = check_file(out, net_file, signal, network=network)
    except BaseException:
        out.unlink(missing_ok=True)
        raise
    if faults:
        out.unlink(missing_ok=True)
        more = f" (and {len(faults) - 1} more)" if len(faults) > 1 else ""
        raise UserError(f"{folder}: the conflict monitor refuses the programs these sheets give: {faults[0]}{more}")
    return out


def _timings(args: argparse.Namespace) -> int:
    """Replace an existing district's incumbent with the one its timing sheets give, all checks first."""
    import os
    import shutil
    import tempfile

    from pipeline.district import load_district
    from pipeline.scaffold import INCUMBENT_SHEETS, copy_sheets, with_incumbent_source
    district = load_district(args.district)
    folder = Path(args.timings)
    work = Path(tempfile.mkdtemp(prefix=".timings-", dir=district.root))   # beside the files it replaces
    try:
        programs = incumbent_from_sheets(folder, district.network_file, district.signal, district.name,
                                         work / district.incumbent_file.name)
        sha = copy_sheets(folder, work / INCUMBENT_SHEETS)
        cfg = district.root / "district.toml"
        (work / "district.toml").write_text(with_incumbent_source(cfg.read_text(encoding="utf-8"), (folder, sha)),
                                            encoding="utf-8")
        sheets = district.root / INCUMBENT_SHEETS
        if sheets.exists():
            os.replace(sheets, work / "previous-sheets")
        os.replace(work / INCUMBENT_SHEETS, sheets)
        os.replace(programs, district.incumbent_file)
        os.replace(work / "district.toml", cfg)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    load_district(district.root)   # the recorded source reads back
    print(f"{district.incumbent_file}: the incumbent built from the timing sheets in {folder} (sha256 {sha}); "
          f"they are copied to {district.root / INCUMBENT_SHEETS}")
    return 0


def _init(args: argparse.Namespace) -> int:
    import shutil
    import tempfile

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
    incumbent = None
    if args.timings:   # every check of the sheets before anything is written
        if (Path(args.out) / "district.toml").exists():
            raise UserError(f"{args.out}: already holds a district.toml; expected a new or empty folder for --out "
                            "(`signalplan district timings` gives an existing district its sheets)")
        work = Path(tempfile.mkdtemp(prefix="signalplan-timings-"))
        try:
            programs = incumbent_from_sheets(Path(args.timings), Path(args.net), SignalSettings(),
                                             args.name or Path(args.out).name, work / "incumbent.add.xml")
        except BaseException:
            shutil.rmtree(work, ignore_errors=True)
            raise
        incumbent = (programs, Path(args.timings))
    try:
        notes += init_district(Path(args.net), Path(args.out), args.name, args.timezone, args.country, counts,
                               detectors, args.counts or "counts", turns, data, incumbent)
    finally:
        if incumbent is not None:
            shutil.rmtree(incumbent[0].parent, ignore_errors=True)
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
