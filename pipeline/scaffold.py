"""A new district folder from a SUMO network and a counts export, and what it still lacks.

`init_district` writes `district.toml` (every setting, commented), the network, the incumbent
programs exported from the network's own tlLogic, the counts as the Counts parquet dataset (per
movement, or per detector with a detector map and optional turning survey beside it) and, when
no detector map is given, a `detectors.csv` template with every lane of every signalised
approach. `check_district` lists what a nightly run still needs.
"""

from __future__ import annotations

import dataclasses
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import cast

import pandas as pd

from pipeline.detectors import DetectorMap, district_detectors, read_detectors
from pipeline.district import DataSettings, PlanningSettings, SignalSettings, load_district
from pipeline.errors import UserError
from pipeline.network import PHASES, Network, load_network
from pipeline.schema import KEYS, NO_KEY
from pipeline.turns import read_turns

NETWORK = "network.net.xml"
INCUMBENT = "incumbent.add.xml"
INCUMBENT_SHEETS = "incumbent-sheets"
HISTORY = "history"
DETECTORS = "detectors.csv"
TURNS = "turns.csv"
DETECTOR_COLUMNS = ["detector_id", "lane", "intersection_id", "approach", "movement"]

COMMENTS = {   # one line per setting: what it means to the engineer
    "min_cycle_s": "shortest cycle a plan may use, s", "max_cycle_s": "longest cycle a plan may use, s",
    "min_green_s": "shortest green of any phase, s", "yellow_s": "amber after each green, s",
    "all_red_s": "all-red clearance after each amber, s",
    "saturation_flow_vphpl": "vehicles per hour of green per lane at saturation",
    "pedestrian_walk_s": "walk interval of a pedestrian phase, s",
    "pedestrian_speed_mps": "design walking speed for the clearance, m/s",
    "pedestrian_phase_hours": "\"HH:MM-HH:MM\" windows with a mandatory pedestrian phase",
    "offset_reference": "a timing sheet's offset refers to the start of its reference phase's green "
                        "(\"green_start\") or yellow (\"yellow_start\")",
    "policy": "\"max-pressure\", or \"llm\" with backend and model",
    "backend": "for policy = \"llm\": \"transformers\", \"vllm\" or \"openai\"",
    "model": "for policy = \"llm\": a local folder, GGUF file or served model name",
    "seeds": "SUMO seeds, paired: the plan and the incumbent run on each; the plan must hold on every one",
    "single_seed": "allow a verdict on one seed (one random draw of SUMO's drivers; the report says so)",
    "delay_margin":
    "the plan must beat the incumbent's delay by this share",
    "period_boundaries": "engineer-set \"HH:MM\" period boundaries; empty: from the forecast",
    "history_days": "days of counts behind each forecast",
    "demand_levels": "forecast quantiles the plan is validated on",
    "validation_span": "local hours simulated in validation",
    "refine_budget_runs": "SUMO runs the plan refinement may spend (0: none)",
    "max_unusable_volume_share": "stop when series too broken to use carry more than this share of the volume",
    "off_grid": "a count off the 15-minute grid: \"refuse\" or \"snap\" (to the nearest interval)",
    "nonexistent_times": "counts at local times the spring-forward skips: \"drop\", \"shift\" (read at "
                         "the offset before the change) or \"refuse\"; zeros there are always dropped",
}


def _toml_value(v) -> str:
    if v is None:
        return '""'
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, (tuple, list)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return '"' + str(v).replace("\\", "\\\\").replace('"', '\\"') + '"'


def settings_defaults(cls) -> dict[str, object]:
    """Each setting of a config section and its default (a dataclass or a pydantic model)."""
    if hasattr(cls, "model_fields"):
        return {n: f.get_default(call_default_factory=True) for n, f in cls.model_fields.items()}
    # every settings field has a default or a default factory
    return {f.name: f.default if f.default is not dataclasses.MISSING
            else f.default_factory()  # type: ignore[misc,operator]  # mypy cannot narrow the factory
            for f in dataclasses.fields(cls)}


def incumbent_source_lines(sheets: tuple[Path, str] | None) -> list[str]:
    """The [district] keys that say where the incumbent came from: the network's own programs, or
    the timing sheets (`sheets`: the folder they were read from and their sha256, copied to
    `INCUMBENT_SHEETS`)."""
    if sheets is None:
        return ['incumbent_source = "network"   # the network\'s own programs, not a timing the city gave; '
                'import the city\'s with `signalplan district timings`']
    folder, sha = sheets
    return ['incumbent_source = "timing-sheets"   # built from the city\'s timing sheets',
            f'incumbent_sheets = "{INCUMBENT_SHEETS}"   # copied from {folder.resolve()}',
            f'incumbent_sheets_sha256 = "{sha}"']


INCUMBENT_KEYS = ("incumbent_source", "incumbent_sheets", "incumbent_sheets_sha256")


def with_incumbent_source(text: str, sheets: tuple[Path, str] | None) -> str:
    """A district.toml's text with its incumbent-source keys set (`incumbent_source_lines`), placed
    after its `incumbent` key; every other line kept as it is."""
    lines = text.splitlines()
    out: list[str] = []
    section, placed = "", False
    for line in lines:
        bare = line.strip()
        if bare.startswith("[") and bare.endswith("]"):
            if section == "district" and not placed:
                while out and not out[-1].strip():
                    out.pop()
                out += [*incumbent_source_lines(sheets), ""]
                placed = True
            section = bare.strip("[]").strip()
        key = bare.split("=", 1)[0].strip() if "=" in bare and not bare.startswith("#") else ""
        if section == "district" and key in INCUMBENT_KEYS:
            continue
        out.append(line)
        if section == "district" and key == "incumbent" and not placed:
            out += incumbent_source_lines(sheets)
            placed = True
    if not placed:
        out += incumbent_source_lines(sheets)
    return "\n".join(out) + "\n"


def copy_sheets(folder: Path, dest: Path) -> str:
    """The timing-sheet files of `folder` copied into `dest` (a new folder); their sha256."""
    from pipeline.runfolder import sha256_tree
    from pipeline.timing_sheets import FILES
    dest.mkdir(parents=True, exist_ok=True)
    for name in FILES:
        if (Path(folder) / name).is_file():
            shutil.copyfile(Path(folder) / name, dest / name)
    return sha256_tree(dest)


def district_toml(name: str, timezone: str, country: str, detectors: bool = False, turns: bool = False,
                  data: dict[str, object] | None = None, sheets: tuple[Path, str] | None = None) -> str:
    """The config text: the [district] keys, then every setting at its default, commented; `data`
    holds the [data] settings the counts were read with, written instead of their defaults; `sheets`
    (the folder and sha256 of the timing sheets the incumbent was built from) says where the
    incumbent came from."""
    lines = [f"# District {name}, written by `signalplan district init`. Paths are relative to this folder.",
             "", "[district]", f"name = {_toml_value(name)}",
             f"timezone = {_toml_value(timezone)}          # IANA zone: naive count times are local time here",
             f"country = {_toml_value(country)}                    # public-holiday calendar (ISO code)",
             f'network = "{NETWORK}"', f'incumbent = "{INCUMBENT}"   # the programs on the street today',
             *incumbent_source_lines(sheets),
             f'history = "{HISTORY}"                   # Counts parquet dataset, one partition per local date']
    if detectors:
        lines.append(f'detectors = "{DETECTORS}"         # the history counts these detectors, not movements')
    if turns:
        lines.append(f'turns = "{TURNS}"                 # a survey\'s turning ratios per approach')
    lines.append("")
    for section, cls in (("signal", SignalSettings), ("planning", PlanningSettings), ("data", DataSettings)):
        lines.append(f"[{section}]")
        chosen = (data or {}) if section == "data" else {}
        for name, default in {**settings_defaults(cls), **chosen}.items():
            if default is None:
                lines.append(f"# {name} = \"\"   # {COMMENTS.get(name, '')}")
                continue
            lines.append(f"{name} = {_toml_value(default)}   # {COMMENTS.get(name, '')}")
        lines.append("")
    lines += ["[schedule]", 'cron = "30 1 * * *"   # nightly, in the district\'s timezone', ""]
    return "\n".join(lines)


def _green_set(state: str, inter) -> set[tuple[str, str]]:
    return {(lk.approach, lk.movement) for lk in inter.links if lk.index < len(state) and state[lk.index] == "G"}


def export_incumbent(network: Network, out: Path) -> tuple[Path, list[str]]:
    """The network's own programs as an additional file whose phases carry the planner's names
    (each green phase the nearest of NTST/NLSL/ETWT/ELWL by the movements it serves; amber ':y',
    clearance ':r'); the states are kept as they are, so SUMO runs the street's programs."""
    by_tls = {i.tls_id: i for i in network.intersections.values()}
    root = ET.Element("additional")
    notes = []
    for _, tl in ET.iterparse(network.path):
        if tl.tag != "tlLogic" or tl.get("id") not in by_tls:
            continue
        inter = by_tls[cast(str, tl.get("id"))]
        phases = [(cast(str, p.get("duration")), cast(str, p.get("state"))) for p in tl.findall("phase")]
        greens = [n for n, (_, st) in enumerate(phases) if "G" in st and "y" not in st]
        if not greens:
            notes.append(f"{inter.id}: its program has no green phase; kept out of the incumbent")
            continue
        phases = phases[greens[0]:] + phases[:greens[0]]       # a program starts with a green
        target = {p: _green_set(inter.green_state(p), inter) for p in PHASES}
        new = ET.SubElement(root, "tlLogic", id=cast(str, tl.get("id")), type="static", programID="incumbent@00:00",
                            offset=tl.get("offset", "0"))
        current, used = None, []
        for dur, st in phases:
            if "G" in st and "y" not in st:
                got = _green_set(st, inter)
                current = max(PHASES, key=lambda p: len(got & target[p]) / max(1, len(got | target[p])))
                used.append(current)
                name = current
            else:
                name = f"{current}:{'y' if 'y' in st else 'r'}"
            ET.SubElement(new, "phase", duration=dur, state=st, name=name)
        ET.SubElement(new, "param", key="period", value="00:00-24:00")
        if len(used) != len(set(used)) or len(used) > len(PHASES):
            notes.append(f"{inter.id}: {len(used)} green phases, named by their nearest planner phase "
                         f"({', '.join(used)}); SUMO runs them as they are")
    ET.indent(root)
    out.write_text(ET.tostring(root, encoding="unicode") + "\n")
    return out, notes


def detector_template(network: Network, out: Path) -> Path:
    """Every incoming lane of every signalised approach, with the movements it serves; the
    detector id is left for the engineer (blank: the lane has no detector)."""
    rows = []
    for inter in sorted(network.intersections.values(), key=lambda i: i.id):
        lanes: dict[str, dict] = {}
        for lk in inter.links:
            r = lanes.setdefault(lk.from_lane, {"detector_id": "", "lane": lk.from_lane,
                                                "intersection_id": inter.id, "approach": lk.approach,
                                                "movement": set()})
            r["movement"].add(lk.movement)
        for r in lanes.values():
            rows.append({**r, "movement": " ".join(m for m in "LTR" if m in r["movement"])})
    pd.DataFrame(rows, columns=DETECTOR_COLUMNS).to_csv(out, index=False)
    return out


def detector_series(counts: pd.DataFrame, dmap: DetectorMap, where: str, notes: list[str]) -> pd.DataFrame:
    """Counts per detector as the history keeps them: only the detectors of the map, one series each."""
    known = counts["intersection_id"].isin(list(dmap.detectors))
    unmapped = sorted(set(counts.loc[~known, "intersection_id"]))
    if unmapped:
        notes.append(f"{where}: {len(unmapped)} detector(s) of the counts are not in {dmap.path.name} and were "
                     f"left out: {', '.join(unmapped[:5])}{' ...' if len(unmapped) > 5 else ''}")
    if not known.any():
        raise UserError(f"{where}: none of its detectors is in {dmap.path}; expected their ids in detector_id")
    silent = sorted(set(dmap.detectors) - set(counts["intersection_id"]))
    if silent:
        notes.append(f"{dmap.path}: {len(silent)} detector(s) have no counts: {', '.join(silent[:5])}"
                     f"{' ...' if len(silent) > 5 else ''}")
    return counts[known].reset_index(drop=True)


def init_district(net: Path, out: Path, name: str | None = None, timezone: str = "UTC", country: str = "",
                  counts: pd.DataFrame | None = None, detectors: Path | None = None,
                  counts_name: str = "counts", turns: Path | None = None,
                  data: dict[str, object] | None = None,
                  incumbent: tuple[Path, Path] | None = None) -> list[str]:
    """Write a district folder; returns notes on what was assumed or converted. With `detectors`
    the district is counted per detector: the map (and a survey's `turns`) are checked against the
    network and copied, and the history keeps one series per detector. `incumbent` is (the
    programs file built from timing sheets and checked, the sheets' folder): the file is moved
    in as the incumbent and the sheets copied beside it, in place of the network's own programs."""
    from pipeline.history import write_counts
    net, out = Path(net), Path(out)
    if (out / "district.toml").exists():
        raise UserError(f"{out}: already holds a district.toml; expected a new or empty folder for --out")
    if turns is not None and detectors is None:
        raise UserError(f"--turns {turns}: turning ratios divide detector counts; give --detectors too")
    network = load_network(net)
    dmap = read_detectors(detectors, network) if detectors is not None else None
    if turns is not None:
        read_turns(turns, network)
    movement_keyed = counts is None or set(counts["approach"]) != {NO_KEY}
    if counts is not None and movement_keyed and dmap is not None:
        raise UserError(f"{counts_name}: counts per movement, but --detectors names a detector map; "
                        "expected --key DETECTOR_COLUMN for counts per detector")
    out.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(net, out / NETWORK)
    network = load_network(out / NETWORK)
    sheets = None
    if incumbent is None:
        _, notes = export_incumbent(network, out / INCUMBENT)
    else:
        programs, folder = incumbent
        sheets = (folder, copy_sheets(folder, out / INCUMBENT_SHEETS))
        shutil.move(programs, out / INCUMBENT)
        notes = [f"{out / INCUMBENT}: the incumbent built from the timing sheets in {folder}"]
    (out / "district.toml").write_text(district_toml(name or out.name, timezone, country,
                                                     detectors is not None, turns is not None, data, sheets))
    if network.skipped:
        tls, why = next(iter(sorted(network.skipped.items())))
        notes.append(f"{len(network.skipped)} of {len(network.signals)} signals are not plain four-leg crosses "
                     f"({tls}: {why}): the nightly plans every signal on its own phases")
    if dmap is None:
        detector_template(network, out / DETECTORS)
        notes.append(f"{out / DETECTORS}: a template of every signalised lane; put each detector's id "
                     "beside its lane for detector-level counts")
    else:
        shutil.copyfile(dmap.path, out / DETECTORS)
        notes += dmap.notes
    if turns is not None:
        shutil.copyfile(turns, out / TURNS)
    if counts is not None:
        if not movement_keyed:
            if dmap is None:
                notes.append(f"{counts_name}: counts per detector, and no --detectors map: the history was "
                             f"not written; fill in {out / DETECTORS} and run init again with --detectors")
                return notes
            counts = detector_series(counts, dmap, counts_name, notes)
        write_counts(counts, out / HISTORY, timezone)
    return notes


def check_district(root: Path) -> list[str]:
    """What a nightly run on this folder still lacks (empty: ready)."""
    from pipeline.history import partition_dates, read_counts
    missing = []
    district = load_district(root)
    network = load_network(district.network_file)
    if not district.incumbent_file.is_file():
        missing.append(f"{district.incumbent_file}: no incumbent programs")
    if not district.history_dir.is_dir():
        missing.append(f"{district.history_dir}: no counts yet; write the Counts dataset (init --counts)")
        return missing
    days = partition_dates(district.history_dir)
    counting = district_detectors(district, network)
    counts = read_counts(district.history_dir, network, off_grid="snap",
                         detectors=set(counting[0].detectors) if counting is not None else None)
    need = district.planning.history_days
    if len(days) < need:
        missing.append(f"{district.history_dir}: {len(days)} day(s) of counts ({days[0]} .. {days[-1]}); "
                       f"a nightly needs {need} ([planning] history_days)")
    if counting is not None:   # a movement is counted when a counted detector feeds it
        fed = counting[1][counting[1]["detector_id"].isin(set(counts["intersection_id"]))]
        have = set(map(tuple, fed[KEYS].drop_duplicates().to_numpy()))
    else:
        have = set(map(tuple, counts[KEYS].drop_duplicates().to_numpy()))
    uncounted = [r for r in network.movement_table if (r["intersection_id"], r["approach"], r["movement"]) not in have]
    if uncounted:
        sample = ", ".join(f"{r['intersection_id']} {r['approach']} {r['movement']}" for r in uncounted[:5])
        missing.append(f"{len(uncounted)} of {len(network.movement_table)} movements have no counts "
                       f"({sample}{' ...' if len(uncounted) > 5 else ''}); they get no demand")
    return missing
