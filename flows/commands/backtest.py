"""`signalplan backtest`: rolling-origin accuracy of the forecaster against its baselines.

Runs on a district's history (network and holidays included) or on any long count table
(`--counts`: key columns, a timestamp, a value, at one regular interval), where the model does
without the network's upstream features and reads the series' neighbours from `--adjacency`
where given. Prints a table, or one JSON object with `--json`.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from typing import TYPE_CHECKING

from flows.export_args import add_export_arguments, export_options_given, read_export
from pipeline.errors import UserError

if TYPE_CHECKING:
    from forecasting.cube import PlainLocale
    from pipeline.district import District


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("backtest", help="score the day-ahead forecast on the last days of a history",
                              description="Forecast each of the last N days from the days before it only, "
                                          "with the LightGBM model and the baselines (seasonal naive, "
                                          "same-weekday mean, yesterday); report WAPE, MAE, RMSE, peak-hour "
                                          "WAPE and P10-P90 coverage.")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--district", metavar="DIR", help="district folder (default: the bundled sample)")
    src.add_argument("--counts", metavar="FILE", help="a count table, CSV or parquet: long (a row per "
                     "series and interval), or wide with --wide (a row per detector and day)")
    p.add_argument("--key", metavar="COL", nargs="+", help="key columns of --counts (default: "
                   "intersection_id approach movement if present, else one series)")
    p.add_argument("--time", metavar="COL", help="timestamp column of --counts (default interval_start)")
    p.add_argument("--value", metavar="COL", help="count column of --counts (default count)")
    p.add_argument("--timezone", default="UTC", help="for --counts: the zone the counts were taken in; "
                   "naive timestamps are local wall-clock time there, aware ones are converted "
                   "(default UTC)")
    add_export_arguments(p)
    p.add_argument("--off-grid", choices=("refuse", "snap"), default=None,
                   help="a count off the interval grid: refuse it (default) or move it to the nearest "
                        "interval with a finding (a district's [data] off_grid)")
    p.add_argument("--max-unusable-share", type=float, default=None, metavar="SHARE",
                   help="stop when unusable series carry more than this share of the volume "
                        "(default: the district's [data] max_unusable_volume_share, else 0.2)")
    p.add_argument("--adjacency", metavar="FILE",
                   help="for --counts: which series connect (CSV or parquet, a row per pair, columns "
                        "from_detector and to_detector, or from and to, holding the key values): the model "
                        "then reads the neighbouring roads' recent days against their usual")
    p.add_argument("--country", default="", help="for --counts: public-holiday calendar, ISO code e.g. US")
    p.add_argument("--days", type=int, default=7, metavar="N", help="days to backtest (default 7)")
    p.add_argument("--history-days", type=int, default=None, metavar="N",
                   help="days of history behind each forecast (default: the district's, else 30)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from forecasting.backtest import backtest
    from forecasting.cube import PlainLocale, check_timezone
    district: PlainLocale | District
    if args.counts:
        check_timezone(args.timezone, "--timezone")
        counts = read_export(args, args.off_grid or "refuse")
        for note in counts.attrs.get("notes", []):
            print(note, file=sys.stderr)
        neighbours: tuple[tuple[str, str], ...] = ()
        if args.adjacency:
            from forecasting.tables import read_neighbours
            neighbours = read_neighbours(args.adjacency, set(counts["intersection_id"].astype(str)))
        district = PlainLocale(args.timezone, args.country, neighbours)
        network, history_days = None, args.history_days or 30
    else:
        if args.adjacency:
            raise UserError("--adjacency names which series of a --counts table connect; a district's "
                            "come from its network")
        given = export_options_given(args)
        if given:
            raise UserError(f"{', '.join(given)} describe a --counts table; a district's history has the "
                            "Counts columns")
        from pipeline.district import load_district
        from pipeline.history import read_counts
        from pipeline.network import load_network
        district = load_district(args.district)
        if args.off_grid:
            district = dataclasses.replace(district, data=dataclasses.replace(district.data, off_grid=args.off_grid))
        network = load_network(district.network_file)
        from pipeline.detectors import district_detectors
        counting = district_detectors(district, network)
        counts = read_counts(district.history_dir, network, off_grid=args.off_grid or district.data.off_grid,
                             detectors=set(counting[0].detectors) if counting is not None else None)
        history_days = args.history_days or district.planning.history_days
    result = backtest(counts, district, network, days=args.days, history_days=history_days,
                      max_unusable_share=args.max_unusable_share)
    if args.json:
        print(json.dumps(result, indent=None, allow_nan=True))
    else:
        print(format_table(result))
    return 0


def _share(x: float | None) -> str:
    return "unknown share" if x is None else f"{x:.1%}"


def format_table(result: dict) -> str:
    """Human-readable metrics per forecaster and the model's WAPE ratios to each baseline."""
    lines = [f"backtest over {len(result['days'])} day(s), first scored {result['first_day']}, last scored "
             f"{result['last_day']}, "
             f"{result['series']} series, {result['interval_s']} s intervals, "
             f"{result['history_days']} days of history each; {result['findings']} data finding(s)",
             f"{'forecaster':<16}{'WAPE':>8}{'MAE':>9}{'RMSE':>9}{'AM WAPE':>9}{'PM WAPE':>9}{'P10-P90':>9}"]
    for name, m in result["models"].items():
        lines.append(f"{name:<16}{m['wape']:>8.3f}{m['mae']:>9.2f}{m['rmse']:>9.2f}"
                     f"{m['wape_am_peak']:>9.3f}{m['wape_pm_peak']:>9.3f}{m['coverage_p10_p90']:>9.1%}")
    for name, r in result["ratios"].items():
        lines.append(f"{name} WAPE ratio: " + ", ".join(f"{k} {v:.3f}" for k, v in r.items()))
    if result.get("skipped_days"):
        lines.append(f"not scored, no counts: {', '.join(result['skipped_days'])}")
    faulty = result.get("unscored") or {}
    if faulty.get("rows"):
        lines.append(f"not scored, flagged faulty by the data checks: {faulty['rows']} interval(s) "
                     f"({', '.join(c.replace('_', ' ') for c in faulty['checks'])})")
    if result.get("excluded"):
        lines.append(f"metrics cover {result['metrics_cover']['series']} of {result['series']} series; "
                     f"excluded (too much bad data), served by a fallback:")
        for key, e in result["excluded"].items():
            lines.append(f"  {key}: {e['fallback'].replace('_', ' ')}, up to {e['bad_share_max']:.0%} bad, "
                         f"{_share(e['volume_share_max'])} of the volume, on {len(e['origins'])} of "
                         f"{len(result['days'])} day(s)")
        fb = result.get("fallback")
        if fb:
            lines.append(f"  the fallbacks' own WAPE on the days they served: {fb['wape']:.3f} ({fb['rows']} rows)")
    if result.get("train_s_max") is not None:
        lines.append(f"model training: at most {result['train_s_max']:.1f} s wall, "
                     f"{result['train_cpu_s_max']:.1f} s CPU per day")
    return "\n".join(lines)
