"""Build the bundled sample district: network, incumbent plan and count history.

    python tools/build_sample_district.py [--out districts/sample]

The outputs are committed; a nightly run never needs this script. The network is SUMO's own
netgenerate/netconvert output: two parallel east-west arterials of five signals each, blocks of
650-780 m, every approach with two through lanes and a dedicated left-turn lane.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.network import load_network
from pipeline.plan import IntersectionPlan, PeriodProgram, PhaseTiming, Plan
from pipeline.sumo.programs import plan_to_additional
from pipeline.synthetic.demand import SAMPLE_TIMEZONE, write_sample_history
from pipeline.synthetic.network import build_grid_network

COLUMN_GAPS_M = [650, 780, 700, 620]   # along the arterials
ROW_GAPS_M = [720]                     # between the two arterials
# The plan on the street today: one 130 s cycle all day, no coordination, arterial-heavy splits,
# and the exclusive pedestrian phase kept all day (walk 7 s + 16 m at 1.07 m/s).
INCUMBENT_GREENS = {"ETWT": 38, "ELWL": 12, "NTST": 26, "NLSL": 10}
INCUMBENT_PED_S = 22
SAMPLE_SEED = 20261019


def incumbent_plan(intersection_ids: list[str]) -> Plan:
    phases = tuple(PhaseTiming(name, g, 3, 2) for name, g in INCUMBENT_GREENS.items())
    phases += (PhaseTiming("PED", INCUMBENT_PED_S, 0, 2),)
    cycle = sum(p.duration_s for p in phases)
    period = PeriodProgram("00:00", "24:00", cycle, 0, phases)
    return Plan(district="sample", target_date="", name="incumbent", inputs={},
                policy={"policy": "fixed-time", "source": "engineer, all day"},
                intersections=tuple(IntersectionPlan(i, (period,)) for i in intersection_ids))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parents[1] / "districts" / "sample")
    ap.add_argument("--seed", type=int, default=SAMPLE_SEED)
    ap.add_argument("--network-only", action="store_true", help="rebuild network and incumbent only")
    args = ap.parse_args()
    net_file = build_grid_network(COLUMN_GAPS_M, ROW_GAPS_M, args.out / "network.net.xml")
    network = load_network(net_file)
    plan_to_additional(incumbent_plan(sorted(network.intersections)), network, args.out / "incumbent.add.xml",
                       timezone=SAMPLE_TIMEZONE)
    if args.network_only:
        return
    write_sample_history(network, args.out, seed=args.seed)


if __name__ == "__main__":
    main()
