"""One period's trials run in SUMO on its design hour, each program run once per seed.

The probe is the search's one evaluator: every trial it runs is logged (what the run folder's
`candidates/screening.json` shows), and a program it has run on a seed is not run again.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

from pipeline.network import Network
from pipeline.plan import PeriodProgram, PhaseTiming
from pipeline.sumo.programs import plan_to_additional
from planner.design.retiming import coordinator_offsets, plan_of
from planner.search.rules import Score
from planner.search.selection import MapFn, SimJob, loads, parallel_map, simulate_job

Programs = dict[str, PeriodProgram]   # signal -> its program in one period


class Probe:
    """Runs one period's trial programs on its design hour: (mean delay, max queue) per trial."""

    def __init__(self, network: Network, routes: Path, window: tuple[int, int], seed: int, work: Path,
                 map_fn: MapFn | None, log: list[dict], label: str, timezone: str):
        self.network, self.routes, self.window, self.seed = network, routes, window, seed
        self.timezone = timezone
        self.work, self.map_fn, self.log, self.label = work, map_fn, log, label
        self.runs = 0
        self.rows: dict[tuple, tuple[dict, list[dict]]] = {}   # (programs' key, seed) -> that run's rows

    def __call__(self, trials: Sequence[tuple[str, Programs | None]], seed: int | None = None
                 ) -> list[Score]:
        return [Score(r["mean_delay_s"], r["queue_max_veh"]) for r, _ in self.run(trials, seed)]

    def run(self, trials: Sequence[tuple[str, Programs | None]], seed: int | None = None
            ) -> list[tuple[dict, list[dict]]]:
        """Each trial's network row and approach rows, on the probe's seed unless `seed` is given.
        SUMO runs a program on a seed the same way every time, so a trial already run is not run
        again (nor counted, nor logged twice)."""
        seed = self.seed if seed is None else seed
        keys = [(("incumbent",) if progs is None else program_key(progs), seed) for _, progs in trials]
        todo = [k for k, key in enumerate(keys) if key not in self.rows and key not in keys[:k]]
        jobs = []
        for n, k in enumerate(todo):
            progs = trials[k][1]
            adds: tuple[str, ...] = ()
            if progs is not None:
                plan = plan_of({s: [p] for s, p in progs.items()}, district="probe", target_date="", name="probe")
                add_file = self.work / f"{self.label}-{self.runs + n}.add.xml"
                adds = (str(plan_to_additional(plan, self.network, add_file, timezone=self.timezone)),)
            jobs.append(SimJob(str(self.network.path), str(self.routes), loads(self.network, adds),
                               *self.window, seed, {}))
        self.runs += len(jobs)
        for k, row in zip(todo, parallel_map(simulate_job, jobs, self.map_fn)):
            self.rows[keys[k]] = row
            r = row[0]
            self.log.append({"period": self.label, "trial": trials[k][0], "mean_delay_s": r["mean_delay_s"],
                             "queue_max_veh": r["queue_max_veh"], "teleports": r["teleports"], "seed": seed})
        return [self.rows[key] for key in keys]

    def approaches(self, progs: Programs) -> list[dict]:
        """The approach rows of a program already run on the probe's seed (none when it was not)."""
        row = self.rows.get((program_key(progs), self.seed))
        return row[1] if row else []


def design_hour_runs(log: Sequence[dict]) -> int:
    """The runs a probe's log holds: a start the screen left out (`not_run`, with why) is logged too."""
    return sum("not_run" not in t for t in log)


def whole_day(prog: PeriodProgram) -> PeriodProgram:
    return replace(prog, start="00:00", end="24:00")


def coordinated(network: Network, progs: Programs, vehicles: Path, stem: Path, timezone: str) -> Programs:
    """The programs with tlsCoordinator.py offsets (unchanged on a network of one signal)."""
    if len(progs) < 2:
        return dict(progs)
    plan = plan_of({s: [p] for s, p in progs.items()}, district="probe", target_date="", name="probe")
    add = plan_to_additional(plan, network, stem.with_suffix(".programs.add.xml"), timezone=timezone)
    offsets = coordinator_offsets(network.path, add, vehicles, stem.with_suffix(".offsets.add.xml"))
    return {s: replace(p, offset_s=offsets.get(s, p.offset_s) % p.cycle_s) for s, p in progs.items()}


def program_key(progs: Programs) -> tuple:
    """What SUMO runs of each program. An actuated green's nominal length, and so its period's cycle,
    is left out: SUMO's controller runs it from its minimum and maximum alone (on a random 18-signal
    netgenerate network, the plan's programs with every nominal green moved within its range measured
    101.41 and 94.15 s on two seeds, exactly as unmoved), so a move that only shifts it is no move.
    There 28 of the walk's 31 runs had gone on per-signal cycle moves, 24 of them measuring exactly what
    the unmoved programs did."""
    return tuple(sorted((s, p.offset_s, p.detector_gap_s or 0.0, p.max_gap_s or 0.0, p.rests,
                         tuple(_phase_key(ph) for ph in p.phases)) for s, p in progs.items()))


def _phase_key(ph: PhaseTiming) -> tuple:
    timing = (ph.min_green_s, ph.max_green_s, ph.skippable) if ph.actuated else (ph.green_s,)
    return (ph.name, *timing, ph.yellow_s, ph.all_red_s)
