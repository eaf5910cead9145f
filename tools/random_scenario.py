"""Write a SUMO scenario nobody designed: a random road network with guessed signals and random trips.

    python tools/random_scenario.py OUT [--seed 7] [--trips-seed SEED] [--iterations 30] [--period 2.5]
                                        [--grid N]

SUMO's own `netgenerate --rand` lays the roads (two lanes, 50 km/h) and guesses which junctions are
signalised, with netconvert's default programs as the incumbent; `randomTrips.py` draws one hour of
trips between the fringe edges, routed by SUMO at run time. The folder holds the net, the trips
and a `.sumocfg`, the layout `benchmarks/plan_quality_networks.py` reads: point it at the parent
folder to try the planner on geometry and demand no one here chose. `--grid N` lays an N x N grid
of four-leg crosses instead (200 m blocks, a left-turn lane at every approach, netconvert's
protected-left programs), the shape of the city grids SUMO's benchmarks use.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from pipeline.sumo import run_binary, run_tool  # noqa: E402

HOUR_S = 3600


def _layout(seed: int, iterations: int, grid: int | None) -> list[str]:
    """netgenerate's arguments for the road layout: random roads, or an N x N grid of crosses."""
    if grid:
        return ["--grid", "--grid.number", str(grid), "--grid.length", "200", "--grid.attach-length", "200",
                "-L", "2", "--turn-lanes", "1", "--turn-lanes.length", "60", "--tls.guess", "true",
                "--tls.left-green.time", "8"]
    return ["--rand", "--rand.iterations", str(iterations), "--seed", str(seed), "--rand.min-distance", "120",
            "--rand.max-distance", "250", "-L", "2", "--tls.guess", "true"]


def write_scenario(out: Path, *, seed: int = 7, trips_seed: int | None = None, iterations: int = 30,
                   period_s: float = 2.5, grid: int | None = None) -> Path:
    """The scenario folder `out/random-<seed>[-<trips_seed>]` (`out/grid<N>-<seed>...` for a grid),
    with its `.sumocfg`."""
    trips_seed = seed if trips_seed is None else trips_seed
    name = (f"grid{grid}-{seed}" if grid else f"random-{seed}") + (f"-{trips_seed}" if trips_seed != seed else "")
    folder = (out / name).resolve()   # the tools run inside it, so that what they leave behind stays there
    folder.mkdir(parents=True, exist_ok=True)
    net, trips = folder / f"{name}.net.xml", folder / f"{name}.trips.xml"
    run_binary("netgenerate", [*_layout(seed, iterations, grid), "--default.speed", "13.9",
                               "--no-warnings", "true", "-o", str(net)])
    run_tool("randomTrips.py", ["-n", str(net), "-o", str(trips), "-e", str(HOUR_S), "-p", str(period_s),
                                "--fringe-factor", "5", "--min-distance", "400", "--seed", str(trips_seed),
                                "--validate"], cwd=folder)
    for leftover in folder.glob("*.rou.xml"):   # randomTrips' --validate leaves its duarouter output behind
        leftover.unlink()
    cfg = folder / f"{name}.sumocfg"
    cfg.write_text(f"""<configuration>
    <input>
        <net-file value="{net.name}"/>
        <route-files value="{trips.name}"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{HOUR_S}"/>
    </time>
</configuration>
""")
    return cfg


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path, help="parent folder; the scenario goes in OUT/random-SEED[-TRIPS_SEED]")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--trips-seed", type=int, help="randomTrips' seed (default: --seed)")
    ap.add_argument("--iterations", type=int, default=30, help="netgenerate's --rand.iterations (network size)")
    ap.add_argument("--period", type=float, default=2.5, help="seconds between trips (randomTrips' -p)")
    ap.add_argument("--grid", type=int, help="an N x N grid of four-leg crosses instead of random roads")
    args = ap.parse_args(argv)
    print(write_scenario(args.out, seed=args.seed, trips_seed=args.trips_seed, iterations=args.iterations,
                         period_s=args.period, grid=args.grid))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
