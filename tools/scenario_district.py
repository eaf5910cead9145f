"""A detector district from a SUMO scenario: what a city with loops on every signalised lane would export.

The scenario's own routes are driven once in SUMO with a stop-line induction loop on every incoming
lane of every signal; each loop's vehicles over the scenario's span are its count at the peak hour.
The days of history spread that hour over a day by a two-peak profile whose morning peak is the
scenario's hour, weekends lower, with Poisson noise, and (optionally) one detector dead over the last
days. Then `signalplan district init --net --counts --detectors` builds the district, as a user would.

    python tools/scenario_district.py --config X.sumocfg --out DIR [--days 35] [--timezone Europe/Berlin]
"""

from __future__ import annotations

import argparse
import datetime as dt
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import sumolib

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from pipeline.sumo import run_binary  # noqa: E402  (the repository on the path first, for a plain script)
from pipeline.sumo.user_demand import read_sumocfg  # noqa: E402

FIRST_DAY = dt.date(2026, 3, 2)


@dataclass(frozen=True)
class Scenario:
    """A network, its routes and the span SUMO runs them over."""

    net: Path
    routes: tuple[Path, ...]
    begin_s: int
    end_s: int

    @classmethod
    def from_config(cls, config: Path) -> Scenario:
        cfg = read_sumocfg(config.resolve())
        begin = int(cfg.begin_s or 0)
        return cls(cfg.net, tuple(cfg.routes), begin, int(cfg.end_s or begin + 3600))


def signalised_lanes(net: Path) -> list[str]:
    """Every incoming lane of every signal (pedestrian lanes left out), in a stable order."""
    snet = sumolib.net.readNet(str(net), withPrograms=True)
    lanes = {c[0].getID() for tls in snet.getTrafficLights() for c in tls.getConnections()
             if c[0].allows("passenger")}
    return sorted(lanes)


def loop_counts(scenario: Scenario, lanes: list[str], work: Path) -> dict[str, int]:
    """Vehicles each lane's stop-line loop counts over the scenario's span, scaled to one hour."""
    work.mkdir(parents=True, exist_ok=True)
    snet = sumolib.net.readNet(str(scenario.net))
    root = ET.Element("additional")
    span = scenario.end_s - scenario.begin_s
    for n, lane in enumerate(lanes):
        ET.SubElement(root, "inductionLoop", id=f"L{n}", lane=lane, file="loops.xml", period=str(span),
                      pos=f"{max(0.1, snet.getLane(lane).getLength() - 3):.1f}")
    (work / "loops.add.xml").write_text(ET.tostring(root, encoding="unicode"))
    run_binary("sumo", ["-n", str(scenario.net.resolve()), "-r", ",".join(str(r.resolve()) for r in scenario.routes),
                        "-a", "loops.add.xml", "-b", str(scenario.begin_s), "-e", str(scenario.end_s),
                        "--no-step-log", "--no-warnings", "--ignore-route-errors"], cwd=work)
    intervals = ET.parse(work / "loops.xml").getroot().iter("interval")
    seen = {el.get("id"): int(el.get("nVehContrib", 0)) for el in intervals
            if float(el.get("begin", -1)) == scenario.begin_s}
    return {lane: round(seen.get(f"L{n}", 0) * 3600 / span) for n, lane in enumerate(lanes)}


def detector_export(hourly: dict[str, int], ids: dict[str, str], zone: str, days: int, peak_hour: float,
                    dead: str | None = None, seed: int = 7) -> pd.DataFrame:
    """15-minute counts per detector in local wall-clock time: the peak hour spread over each day by a
    two-peak profile (morning peak at `peak_hour`, evening peak 0.7 of it), weekends at 0.7, Poisson
    noise; `dead` reads zero over the last quarter of the days."""
    rng = np.random.default_rng(seed)
    ts = pd.date_range(pd.Timestamp(FIRST_DAY, tz=zone), pd.Timestamp(FIRST_DAY + dt.timedelta(days), tz=zone),
                       freq="15min", inclusive="left")
    h = np.asarray(ts.hour + ts.minute / 60)
    evening = min(peak_hour + 9.5, 21.0)

    def profile(hour: np.ndarray) -> np.ndarray:
        return 0.08 + np.exp(-0.5 * ((hour - peak_hour) / 1.5) ** 2) + 0.7 * np.exp(-0.5 * ((hour - evening) / 2) ** 2)

    weekend = np.where(ts.day_of_week >= 5, 0.7, 1.0)
    # a weekday's four quarters of the peak hour add up to the loop's hourly count
    scale = profile(h) * weekend / profile(peak_hour + np.arange(4) / 4).mean()
    rows = []
    for lane, n in hourly.items():
        veh = rng.poisson(n / 4 * scale)
        if ids[lane] == dead:
            veh[ts.date >= FIRST_DAY + dt.timedelta(days - max(2, days // 4))] = 0
        rows.append(pd.DataFrame({"det": ids[lane], "time": ts.strftime("%Y-%m-%d %H:%M"), "veh": veh}))
    return pd.concat(rows, ignore_index=True)


def build(scenario: Scenario, out: Path, work: Path, *, days: int = 35, zone: str = "UTC", country: str = "",
          peak_hour: float | None = None, dead_detector: bool = True) -> list[str]:
    """Write the export and detector map to `work` and the district to `out`; returns init's printed lines."""
    from flows.cli import main
    lanes = signalised_lanes(scenario.net)
    ids = {lane: f"D{n:03d}" for n, lane in enumerate(lanes)}
    hourly = loop_counts(scenario, lanes, work)
    peak = peak_hour if peak_hour is not None else (scenario.begin_s / 3600 if scenario.begin_s else 8.0)
    # busy enough that its zeros cannot be quiet hours, quiet enough to stay under the volume limit
    quiet = [la for la in lanes if 0 < hourly[la] < 0.1 * sum(hourly.values())]
    dead = ids[max(quiet, key=hourly.__getitem__)] if dead_detector and quiet else None
    pd.DataFrame({"detector_id": list(ids.values()), "lane": list(ids)}).to_csv(work / "detectors.csv", index=False)
    detector_export(hourly, ids, zone, days, peak, dead).to_csv(work / "counts.csv", index=False)
    args = ["district", "init", "--net", str(scenario.net), "--out", str(out), "--counts", str(work / "counts.csv"),
            "--key", "det", "--time", "time", "--value", "veh", "--detectors", str(work / "detectors.csv"),
            "--timezone", zone]
    if country:
        args += ["--country", country]
    if main(args) != 0:
        raise SystemExit(f"district init failed for {scenario.net}")
    return [f"{len(lanes)} detectors, {sum(hourly.values())} vehicles in the peak hour, dead detector: {dead}"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", type=Path, required=True, help="the scenario's .sumocfg")
    ap.add_argument("--out", type=Path, required=True, help="the district folder to write")
    ap.add_argument("--days", type=int, default=35)
    ap.add_argument("--timezone", default="UTC")
    ap.add_argument("--country", default="")
    ap.add_argument("--peak-hour", type=float, help="the scenario's hour of day (default: its begin, else 08:00)")
    ap.add_argument("--no-dead-detector", action="store_true")
    a = ap.parse_args()
    work = a.out.parent / f"{a.out.name}-export"
    for line in build(Scenario.from_config(a.config), a.out, work, days=a.days, zone=a.timezone, country=a.country,
                      peak_hour=a.peak_hour, dead_detector=not a.no_dead_detector):
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
