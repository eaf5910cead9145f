"""Build a synthetic large district: a signalised grid with unequal blocks, its incumbent and history.

    python tools/build_large_district.py --signals 200 --out DIR [--days 35] [--seed 7]

Rows are east-west arterials, columns cross streets, blocks drawn between 550 and 800 m (seeded),
every signal with the sample's approach layout and all-day incumbent program. The count history
comes from the same demand model as the sample district (pipeline.synthetic.demand), its entries
scaled so that the peak load per signal is the sample district's: on a larger grid a trip crosses
more signals, and at the sample's entry volumes a 5x5 grid's junctions carry 1.3 times the sample's.
"""

from __future__ import annotations

import argparse
import datetime as dt
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from build_sample_district import SAMPLE_SEED, incumbent_plan  # noqa: E402  (the sample's program, all day)

from pipeline.network import load_network  # noqa: E402
from pipeline.sumo.programs import plan_to_additional  # noqa: E402
from pipeline.synthetic.demand import (  # noqa: E402
    SAMPLE_COUNTRY,
    SAMPLE_DAYS,
    SAMPLE_START,
    SAMPLE_TIMEZONE,
    peak_load_per_signal,
    write_history,
)
from pipeline.synthetic.network import build_grid_network  # noqa: E402

BLOCK_M = (550.0, 800.0)
START = dt.date(2026, 9, 7)
SAMPLE_NETWORK = Path(__file__).resolve().parents[1] / "districts" / "sample" / "network.net.xml"

DISTRICT_TOML = """# Synthetic grid district: {cols} x {rows} signals ({n}), built by tools/build_large_district.py.

[district]
name = "{name}"
timezone = "{tz}"
country = "{country}"
network = "network.net.xml"
incumbent = "incumbent.add.xml"
history = "history"
actual = "actual"

[signal]
min_cycle_s = 60
max_cycle_s = 150
min_green_s = 7
yellow_s = 3
all_red_s = 2
saturation_flow_vphpl = 1800
pedestrian_walk_s = 7
pedestrian_speed_mps = 1.07
pedestrian_phase_hours = ["07:00-09:00", "17:00-19:00"]

[planning]
policy = "max-pressure"
seeds = [1]
single_seed = true
delay_margin = 0.05
history_days = 30

[schedule]
cron = "30 1 * * *"
"""


def grid_shape(signals: int) -> tuple[int, int]:
    """Columns and rows of a grid of at least `signals` signals, about twice as wide as tall."""
    if signals < 2:
        raise ValueError("a grid district needs at least 2 signals")
    rows = max(1, round(math.sqrt(signals / 2)))
    cols = max(2, math.ceil(signals / rows))
    return cols, rows


def build_large_district(signals: int, out: Path, seed: int = 7, days: int = 35,
                         history: bool = True, shape: tuple[int, int] | None = None) -> Path:
    """Write district.toml, network, incumbent and (optionally) `days` days of history to `out`;
    `shape` (columns, rows) overrides the grid drawn from `signals`."""
    cols, rows = shape or grid_shape(signals)
    rng = np.random.default_rng(seed)
    col_gaps = [round(float(g)) for g in rng.uniform(*BLOCK_M, size=cols - 1)]
    row_gaps = [round(float(g)) for g in rng.uniform(*BLOCK_M, size=rows - 1)]
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    net_file = build_grid_network(col_gaps, row_gaps, out / "network.net.xml")
    network = load_network(net_file)
    name = f"grid{len(network.intersections)}"
    plan = incumbent_plan(sorted(network.intersections))
    plan_to_additional(plan, network, out / "incumbent.add.xml", timezone=SAMPLE_TIMEZONE)
    (out / "district.toml").write_text(DISTRICT_TOML.format(
        cols=cols, rows=rows, n=len(network.intersections), name=name, tz=SAMPLE_TIMEZONE,
        country=SAMPLE_COUNTRY))
    if history:
        write_history(network, out, START, days, seed, SAMPLE_TIMEZONE, SAMPLE_COUNTRY, actual_days=1,
                      load_per_signal_vph=sample_load_per_signal())
    return out


def sample_load_per_signal() -> float:
    """The bundled sample district's peak load per signal (vph), its history and actual day."""
    return peak_load_per_signal(load_network(SAMPLE_NETWORK), SAMPLE_START, SAMPLE_DAYS + 1, SAMPLE_SEED,
                                SAMPLE_TIMEZONE, SAMPLE_COUNTRY)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--signals", type=int, default=200, help="signals wanted (rounded up to a full grid)")
    ap.add_argument("--out", type=Path, required=True, help="district folder to write")
    ap.add_argument("--days", type=int, default=35, help="days of count history (default 35)")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--shape", metavar="COLSxROWS", help="grid shape instead of one drawn from --signals, e.g. 14x14")
    args = ap.parse_args()
    shape = tuple(int(v) for v in args.shape.lower().split("x")) if args.shape else None
    if shape is not None and (len(shape) != 2 or min(shape) < 1):
        ap.error(f"--shape {args.shape}: expected COLSxROWS, e.g. 14x14")
    out = build_large_district(args.signals, args.out, args.seed, args.days, shape=shape)  # type: ignore[arg-type]
    n = len(load_network(out / "network.net.xml").intersections)
    print(f"{out}: {n} signals, {args.days} days of history from {START}")


if __name__ == "__main__":
    main()
