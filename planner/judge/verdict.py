"""The verdict on a candidate plan: recommended only when it is safe and measurably better on every seed.

The plan and the incumbent run on the same seeds and routes (`pipeline.paired`). The delay gain
at P50 must hold on each seed, or the paired difference's 95 % interval must lie below zero by
the margin; no seed may gridlock under the plan where the incumbent's run of it does not; and at
P90 the plan must not lose on the mean of its seeds. A seed on which the plan fails is named in
the reasons, which the report shows first. One seed is refused unless the district allows it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pipeline.district import District
from pipeline.network import Network
from pipeline.paired import Paired, paired
from pipeline.plan import Plan
from planner.judge.constraints import plan_violations
from planner.judge.monitor import check_file
from planner.search.selection import stranded

# Unfinished vehicles at the span's end are normal under either plan (they are still on their way);
# a jam holds back many more, so a seed gridlocks when this share of its loaded vehicles is unfinished
# beyond the incumbent's, or when this many vehicles more are teleported (each stood 300 s) while the
# plan strands more in all. The jam one seed hid in a 21-signal network teleported 15; the one-seed
# teleports of hangzhou kn-hz's and cologne1's nightly plans and sb-sx's came with 50-85 % less
# delay on every seed. Fewer are named in the notes, not refused.
GRIDLOCK_UNFINISHED_SHARE = 0.01
GRIDLOCK_TELEPORTS = 5


def judge(plan: Plan, network: Network, district: District, network_rows: list[dict],
          approach_rows: list[dict], candidate: str = "candidate", baseline: str = "incumbent",
          programs: Path | None = None) -> dict:
    """Recommended when the plan beats the incumbent's P50 delay by the margin on every seed (or the
    paired difference's 95 % interval lies below zero by the margin), gridlocks on no seed, does not
    lose at P90, adds no approach at LOS F, breaks no constraint and its SUMO programs (`programs`)
    pass the conflict monitor; otherwise the reasons why not, each failing seed named."""
    reasons: list[str] = []
    notes: list[str] = []
    faults = check_file(programs, network.path, district.signal) if programs is not None else []
    reasons += [f"conflict monitor: {f}" for f in faults]
    margin = district.planning.delay_margin
    reasons += plan_violations(plan, network, district.signal)
    p50 = paired(network_rows, "mean_delay_s", "p50", candidate, baseline)
    seeds = [pr.seed for pr in p50.pairs]
    failed: list[dict[str, Any]] = []
    if len(seeds) == 1 and not district.planning.single_seed:
        reasons.append(f"validated on one seed ({seeds[0]}): one random draw of SUMO's drivers and departures can "
                       "hide a jam or invent a gain; the verdict needs every seed of several to hold (seeds = "
                       "[1, 2, 3] in district.toml [planning]), or single_seed = true there to judge on one")
    elif len(seeds) == 1:
        notes.append(f"validated on one seed ({seeds[0]}), as [planning] single_seed = true allows: the verdict "
                     "rests on one random draw of SUMO's drivers and departures")
    if not p50.pairs:
        reasons.append("no P50 validation of both the plan and the incumbent")
    else:
        reasons += _delay_gain(p50, margin, notes, failed)
    p90 = paired(network_rows, "mean_delay_s", "p90", candidate, baseline)
    if p90.pairs:
        reasons += _p90_holds(p90, notes, failed)
    reasons += _gridlocks(network_rows, candidate, baseline, failed, notes)
    for demand in sorted({r["demand"] for r in approach_rows}):
        base_f = {(r["intersection_id"], r["approach"]) for r in approach_rows
                  if r["variant"] == baseline and r["demand"] == demand and r["los"] == "F"}
        new_f = sorted({(r["intersection_id"], r["approach"]) for r in approach_rows
                        if r["variant"] == candidate and r["demand"] == demand and r["los"] == "F"} - base_f)
        if new_f:
            reasons.append(f"{demand.upper()}: level of service F at " +
                           ", ".join(f"{i} {a}" for i, a in new_f) + " (not F under the incumbent)")
    notes += stranded(network_rows, (candidate, baseline))
    return {"plan_id": plan.plan_id, "verdict": "not recommended" if reasons else "recommended",
            "reasons": reasons, "notes": notes, "monitor": faults if programs is not None else None,
            "seeds": seeds, "single_seed": len(seeds) == 1, "failed_seeds": failed,
            "paired": [p.to_dict() for p in (p50, p90) if p.pairs]}


def _interval(p: Paired) -> str:
    """The paired difference and its interval, as the notes say it."""
    ci = p.ci95
    mean = p.mean_diff or 0.0
    return f"paired difference {mean:+.1f} s" + (f", 95 % interval [{ci[0]:+.1f}, {ci[1]:+.1f}] s" if ci else "")


def _delay_gain(p50: Paired, margin: float, notes: list[str], failed: list[dict[str, Any]]) -> list[str]:
    """The P50 delay gain: on every seed, or by the paired interval at the margin; failing seeds named."""
    cand, base = p50.mean_candidate or 0.0, p50.mean_incumbent or 0.0
    change = (cand - base) / base if base else 0.0
    notes.append(f"P50 mean delay {cand:.1f} s vs incumbent {base:.1f} s ({change:+.1%}) over "
                 f"{p50.n} seed(s); {_interval(p50)}")
    short = [pr for pr in p50.pairs if pr.candidate > pr.incumbent * (1 - margin)]
    ci = p50.ci95
    by_interval = ci is not None and ci[1] < -margin * base
    out = []
    for pr in short:
        text = (f"seed {pr.seed}: P50 mean delay {pr.candidate:.1f} s does not beat the incumbent's "
                f"{pr.incumbent:.1f} s by the required {margin:.0%}")
        failed.append({"seed": pr.seed, "demand": "p50", "why": text.split(": ", 1)[1]})
        if by_interval:
            notes.append(f"{text} (the paired interval still lies below zero by the margin)")
        else:
            out.append(text)
    if short and ci is not None and not by_interval:
        out.append(f"P50 {_interval(p50)}: its upper end is not below -{margin:.0%} of the incumbent's "
                   f"delay ({-margin * base:.1f} s)")
    return out


def _p90_holds(p90: Paired, notes: list[str], failed: list[dict[str, Any]]) -> list[str]:
    """At high demand the plan may not lose on the mean of its seeds; the seeds where it lost are named."""
    cand, base = p90.mean_candidate or 0.0, p90.mean_incumbent or 0.0
    notes.append(f"P90 mean delay {cand:.1f} s vs incumbent {base:.1f} s "
                 f"({(cand - base) / base if base else 0.0:+.1%}); {_interval(p90)}")
    if cand <= base:
        return []
    worse = [pr for pr in p90.pairs if pr.diff > 0]
    for pr in worse:
        failed.append({"seed": pr.seed, "demand": "p90",
                       "why": f"P90 mean delay {pr.candidate:.1f} s, the incumbent's {pr.incumbent:.1f} s"})
    return [f"P90 mean delay {cand:.1f} s is worse than the incumbent's {base:.1f} s (worse on seed(s) " +
            ", ".join(str(pr.seed) for pr in worse) + ")"]


def _gridlocks(rows: list[dict], candidate: str, baseline: str, failed: list[dict[str, Any]],
               notes: list[str]) -> list[str]:
    """Each seed and demand on which the plan strands vehicles the incumbent's run of it does not: it
    teleports `GRIDLOCK_TELEPORTS` more while stranding more in all (a teleport where the street leaves
    40 vehicles unfinished is the street's jam eased, not the plan's), or leaves unfinished more than
    the share. A teleport beyond the incumbent's short of that is named in `notes`."""
    runs = {(r["variant"], r["demand"], r.get("seed")): r for r in rows}
    out = []
    for (variant, demand, seed), c in sorted(runs.items(), key=lambda kv: str(kv[0])):
        b = runs.get((baseline, demand, seed))
        if variant != candidate or b is None:
            continue
        teleports = int(c.get("teleports", 0)) - int(b.get("teleports", 0))
        unfinished = int(c.get("unfinished", 0)) - int(b.get("unfinished", 0))
        why = (f"{c.get('teleports', 0)} teleported and {c.get('unfinished', 0)} unfinished vehicles "
               f"(incumbent {b.get('teleports', 0)} and {b.get('unfinished', 0)})")
        strands_more = teleports > 0 and teleports + unfinished > 0
        if not ((strands_more and teleports >= GRIDLOCK_TELEPORTS) or
                unfinished > GRIDLOCK_UNFINISHED_SHARE * max(int(c.get("vehicles_loaded", 0)), 1)):
            if strands_more:
                notes.append(f"seed {seed}, {demand.upper()}: the plan teleported {teleports} more vehicle(s) "
                             f"than the incumbent, each after standing 300 s ({why}); fewer than the "
                             f"{GRIDLOCK_TELEPORTS} that mark a gridlock")
            continue
        failed.append({"seed": seed, "demand": demand, "why": f"gridlock: {why}"})
        out.append(f"seed {seed}, {demand.upper()}: the plan gridlocks: {why}")
    return out
