"""A district: its SUMO network, its count history and the engineer's settings (`district.toml`)."""

from __future__ import annotations

import dataclasses
import datetime as dt
import difflib
import tomllib
from dataclasses import field
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Literal

from pydantic import ConfigDict, Field, ValidationError
from pydantic.dataclasses import dataclass

from pipeline.errors import UserError
from pipeline.plan import minutes

if TYPE_CHECKING:
    from pipeline.daytime import LocalDay

REPO_ROOT = Path(__file__).resolve().parents[1]
SAMPLE_DISTRICT = REPO_ROOT / "districts" / "sample"
# Strict: "7" is not 7 and true is not 1; a key the model does not name is refused.
_STRICT = ConfigDict(strict=True, extra="forbid")
Seconds = Annotated[int, Field(ge=0, le=3600)]
HHMM = Annotated[str, Field(pattern=r"^([01]\d|2[0-3]):[0-5]\d$|^24:00$")]
Window = Annotated[str, Field(pattern=r"^([01]\d|2[0-3]):[0-5]\d-(([01]\d|2[0-3]):[0-5]\d|24:00)$")]


@dataclass(frozen=True, config=_STRICT)
class SignalSettings:
    """Safety and design limits every plan must respect."""

    min_cycle_s: Annotated[int, Field(ge=10, le=600)] = 60
    max_cycle_s: Annotated[int, Field(ge=10, le=600)] = 150
    min_green_s: Annotated[int, Field(ge=1, le=120)] = 7
    yellow_s: Annotated[int, Field(ge=2, le=10)] = 3
    all_red_s: Seconds = 2
    saturation_flow_vphpl: Annotated[int, Field(ge=100, le=3000)] = 1800
    pedestrian_walk_s: Seconds = 7
    pedestrian_speed_mps: Annotated[float, Field(gt=0.3, le=3.0)] = 1.07
    pedestrian_phase_hours: tuple[Window, ...] = ()   # "HH:MM-HH:MM" windows with a mandatory ped phase
    # the point of the reference phase a timing sheet's offset refers to: its green's start or its yellow's
    offset_reference: Literal["green_start", "yellow_start"] = "green_start"


@dataclass(frozen=True, config=_STRICT)
class PlanningSettings:
    """How the nightly run plans and validates."""

    policy: Literal["max-pressure", "fixed-time", "llm"] = "max-pressure"
    backend: Literal["transformers", "vllm", "openai"] | None = None
    model: str | None = None
    server: str | None = None               # OpenAI-compatible base URL for backend "openai"
    max_new_tokens: Annotated[int, Field(ge=16, le=4096)] = 512  # the LLM's answer budget per decision
    rollout_minutes: Annotated[int, Field(ge=1, le=60)] = 60  # minutes of each period's design hour the policy drives
    # an unconfirmed incident action then is stale
    incident_confirm_within_min: Annotated[int, Field(ge=1, le=240)] = 10
    # SUMO seeds, paired: the plan and the incumbent run on each with the same routes
    seeds: Annotated[tuple[Annotated[int, Field(ge=0, le=2**31 - 1)], ...], Field(min_length=1)] = (1, 2, 3)
    single_seed: bool = False   # allow a verdict on one seed (one random draw; the report says so)
    # the plan must beat the incumbent's delay by this share
    delay_margin: Annotated[float, Field(ge=0.0, lt=1.0)] = 0.05
    period_boundaries: tuple[HHMM, ...] = ()  # engineer-set "HH:MM" boundaries; empty: from forecast
    history_days: Annotated[int, Field(ge=7, le=400)] = 30
    demand_levels: Annotated[tuple[Literal["p10", "p50", "p90"], ...], Field(min_length=1)] = ("p50", "p90")
    validation_span: tuple[HHMM, HHMM] = ("00:00", "24:00")  # local hours simulated in validation
    refine_budget_runs: Annotated[int, Field(ge=0, le=10_000)] = 40  # SUMO runs the refinement may spend
    # a larger district's demand is sampled region by region, its trips joined across the boundaries
    demand_region_signals: Annotated[int, Field(ge=1, le=10_000)] = 25


@dataclass(frozen=True, config=_STRICT)
class DataSettings:
    """How the count history is accepted."""

    max_unusable_volume_share: Annotated[float, Field(ge=0.0, le=1.0)] = 0.2  # stop above this share
    off_grid: Literal["refuse", "snap"] = "refuse"   # counts off the 15-minute grid
    # counts a naive export puts at local times the spring-forward skips (zeros are always dropped)
    nonexistent_times: Literal["drop", "shift", "refuse"] = "drop"


@dataclass(frozen=True, config=_STRICT)
class DistrictSection:
    """The `[district]` table: what the district is and where its files are (relative to its folder)."""

    name: Annotated[str, Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")]
    timezone: str
    network: str
    incumbent: str
    history: str
    country: str = ""
    actual: str | None = None
    detectors: str | None = None   # detectors.csv: the history is counted per detector, not per movement
    turns: str | None = None       # turns.csv: a survey's turning ratios for a detector district
    # where the incumbent's programs came from: "network" (the network's own tlLogic, exported by
    # `district init`) or "timing-sheets" (built from the city's timing sheets, copied to incumbent_sheets)
    incumbent_source: Literal["network", "timing-sheets"] | None = None
    incumbent_sheets: str | None = None
    incumbent_sheets_sha256: Annotated[str, Field(pattern=r"^[0-9a-f]{64}$")] | None = None


@dataclass(frozen=True, config=_STRICT)
class ScheduleSettings:
    cron: str = "30 1 * * *"


@dataclasses.dataclass(frozen=True)
class District:
    """Everything the nightly flow needs to know about one district."""

    name: str
    root: Path
    timezone: str
    country: str
    network_file: Path
    incumbent_file: Path
    history_dir: Path
    actual_dir: Path | None
    signal: SignalSettings = field(default_factory=SignalSettings)
    planning: PlanningSettings = field(default_factory=PlanningSettings)
    schedule_cron: str = "30 1 * * *"
    data: DataSettings = field(default_factory=DataSettings)
    detectors_file: Path | None = None
    turns_file: Path | None = None
    incumbent_source: str | None = None          # "network", "timing-sheets", or None: not recorded
    incumbent_sheets_dir: Path | None = None
    incumbent_sheets_sha256: str | None = None

    @property
    def incumbent_provenance(self) -> dict[str, str | None]:
        """Where the incumbent's programs came from, as a run records it (`inputs.json`)."""
        return {"source": self.incumbent_source or "not recorded", "file": self.incumbent_file.name,
                "sheets": str(self.incumbent_sheets_dir.resolve()) if self.incumbent_sheets_dir else None,
                "sheets_sha256": self.incumbent_sheets_sha256}

    @property
    def counts_kind(self) -> str:
        """What the history counts: "detector" with a detector map, else "movement"."""
        return "detector" if self.detectors_file is not None else "movement"

    @property
    def incumbent_additional(self) -> Path | None:
        """The incumbent as a SUMO additional to load, or None where it is the network's own
        programs (a network planned without a district folder)."""
        f = self.incumbent_file
        return None if f.name.endswith(".net.xml") or f == self.network_file else f

    def local_day(self, day: dt.date) -> LocalDay:
        """`day` in the district's zone: its local clock times as simulation seconds."""
        from pipeline.daytime import LocalDay
        return LocalDay(day, self.timezone)

    def local_midnight(self, day: dt.date) -> dt.datetime:
        from zoneinfo import ZoneInfo
        return dt.datetime.combine(day, dt.time(0), tzinfo=ZoneInfo(self.timezone))


SECTIONS = {"district": DistrictSection, "signal": SignalSettings, "planning": PlanningSettings,
            "data": DataSettings, "schedule": ScheduleSettings}
NO_SEEDS = ("expected at least one SUMO seed; the plan and the incumbent are compared seed by seed, "
            "e.g. seeds = [1, 2, 3]")
_EXPECTED = {"int_type": "expected a whole number", "float_type": "expected a number",
             "string_type": "expected a quoted string", "tuple_type": "expected a list",
             "bool_type": "expected true or false", "missing": "is required"}


def _section(raw: dict, name: str, cls, path: Path):
    """One table of the config as its typed settings, or a UserError naming the file and key."""
    data = raw.get(name, {})
    if not isinstance(data, dict):
        raise UserError(f"{path}: {name} must be a table [{name}], not a value")
    known = [f.name for f in dataclasses.fields(cls)]
    for key in data:
        if key not in known:
            near = difflib.get_close_matches(key, known, n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            raise UserError(f"{path}: unknown key {key!r} in [{name}]{hint}; expected some of {', '.join(known)}")
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in data.items()}
    try:
        return cls(**values)
    except ValidationError as exc:
        err = exc.errors()[0]
        key = ".".join(str(p) for p in err["loc"]) or "?"
        field_name = str(err["loc"][0]) if err["loc"] else key
        got = data.get(field_name)
        expected = _EXPECTED.get(err["type"], err["msg"][0].lower() + err["msg"][1:])
        if err["type"] == "tuple_type" or (field_name == "seeds" and not isinstance(got, list)):
            expected = "expected a list, e.g. seeds = [1, 2]" if field_name == "seeds" else "expected a list [...]"
        if field_name == "seeds" and err["type"] == "too_short":
            expected = NO_SEEDS
        shown = "" if err["type"] == "missing" else f" = {_toml(got)}"
        raise UserError(f"{path}: [{name}] {key}{shown}: {expected}") from None


def _toml(value: Any) -> str:
    if isinstance(value, str):
        return repr(value).replace("'", '"')
    if isinstance(value, bool):
        return str(value).lower()
    return repr(list(value)) if isinstance(value, tuple) else repr(value)


def check_signal_settings(signal: SignalSettings) -> None:
    """Refuse [signal] settings no plan can satisfy on a four-phase cross, naming the setting."""
    lost = 4 * (signal.yellow_s + signal.all_red_s)
    if signal.min_cycle_s > signal.max_cycle_s:
        raise UserError(f"[signal] min_cycle_s={signal.min_cycle_s} is above max_cycle_s={signal.max_cycle_s}")
    if 4 * signal.min_green_s + lost > signal.max_cycle_s:
        raise UserError(f"[signal] min_green_s={signal.min_green_s}: four phases at that green plus "
                        f"{lost} s of yellow and all-red exceed max_cycle_s={signal.max_cycle_s}")
    for window in signal.pedestrian_phase_hours:
        try:
            ws, we = (minutes(t) for t in window.split("-"))
        except ValueError:
            raise UserError(f"[signal] pedestrian_phase_hours entry {window!r}: expected 'HH:MM-HH:MM'") from None
        if not 0 <= ws < we <= 24 * 60:
            raise UserError(f"[signal] pedestrian_phase_hours entry {window!r}: start must be before end")


def _check_cross_fields(cfg: Path, d: DistrictSection, sig: SignalSettings, plan: PlanningSettings,
                        cron: str) -> None:
    """Rules that span keys: the constraints module's limits, the zone, the cron, the policy."""
    from zoneinfo import ZoneInfo, ZoneInfoNotFoundError

    try:
        ZoneInfo(d.timezone)
    except (ZoneInfoNotFoundError, ValueError):
        raise UserError(f"{cfg}: [district] timezone {d.timezone!r} is not an IANA zone name "
                        "(e.g. 'Asia/Shanghai')") from None
    try:
        check_signal_settings(sig)
    except UserError as exc:
        raise UserError(f"{cfg}: {exc}") from None
    from cronsim import CronSim, CronSimError
    try:
        CronSim(cron, dt.datetime(2026, 1, 1))
    except CronSimError as exc:
        raise UserError(f"{cfg}: [schedule] cron {cron!r}: not a cron expression ({exc}); expected five "
                        "fields, e.g. \"30 1 * * *\"") from None
    if plan.validation_span[0] >= plan.validation_span[1]:
        raise UserError(f"{cfg}: [planning] validation_span {list(plan.validation_span)}: the start must come "
                        "before the end")
    _check_seeds(cfg, plan)
    if "p50" not in plan.demand_levels:
        raise UserError(f"{cfg}: [planning] demand_levels {list(plan.demand_levels)}: p50 is required (the plan "
                        "is made and judged on it)")
    if list(plan.period_boundaries) != sorted(set(plan.period_boundaries)):
        raise UserError(f"{cfg}: [planning] period_boundaries must be distinct times in order")
    if plan.policy == "llm":
        if plan.backend is None:
            raise UserError(f"{cfg}: [planning] policy = \"llm\" needs backend, one of transformers, vllm, openai")
        if plan.backend != "openai" and not plan.model:
            raise UserError(f"{cfg}: [planning] backend = {plan.backend!r} needs model (a local model folder or file)")
    elif plan.backend or plan.model:
        raise UserError(f"{cfg}: [planning] backend and model apply to policy = \"llm\"; policy is {plan.policy!r}")
    if d.turns and not d.detectors:
        raise UserError(f"{cfg}: [district] turns = {_toml(d.turns)}: turning ratios divide detector counts; "
                        "expected detectors = \"detectors.csv\" beside it")
    if (d.incumbent_source == "timing-sheets") != bool(d.incumbent_sheets and d.incumbent_sheets_sha256):
        raise UserError(f"{cfg}: [district] incumbent_source = {_toml(d.incumbent_source or '')}: an incumbent "
                        "built from timing sheets names them, expected incumbent_source = \"timing-sheets\" with "
                        "incumbent_sheets (the folder) and incumbent_sheets_sha256 (`signalplan district timings`)")
    for key, name in (("detectors", d.detectors), ("turns", d.turns)):
        if name and not (cfg.parent / name).is_file():
            raise UserError(f"{cfg}: [district] {key} = {_toml(name)}: file not found in {cfg.parent}")
    if d.incumbent_sheets and not (cfg.parent / d.incumbent_sheets).is_dir():
        raise UserError(f"{cfg}: [district] incumbent_sheets = {_toml(d.incumbent_sheets)}: folder not found in "
                        f"{cfg.parent}")
    if plan.server is not None and not plan.server.startswith(("http://", "https://")):
        raise UserError(f"{cfg}: [planning] server {plan.server!r}: expected an http(s):// base URL, e.g. "
                        "http://127.0.0.1:8000/v1")


def _check_seeds(cfg: Path, plan: PlanningSettings) -> None:
    """Paired seeds: at least one, each once, and one only where the district allows a one-seed verdict."""
    seeds = list(plan.seeds)
    if not seeds:
        raise UserError(f"{cfg}: [planning] seeds = []: {NO_SEEDS}")
    if len(set(seeds)) != len(seeds):
        raise UserError(f"{cfg}: [planning] seeds = {seeds}: each seed once (a repeated seed repeats the same run)")
    if len(seeds) == 1 and not plan.single_seed:
        raise UserError(f"{cfg}: [planning] seeds = {seeds}: one seed is one random draw of SUMO's drivers and "
                        "departures, and the verdict needs the plan to hold on every seed of several; expected "
                        "at least two (the default is seeds = [1, 2, 3]), or single_seed = true to judge on one "
                        "(the report then says so)")


def load_district(root: Path | str | None = None) -> District:
    """Read and check `district.toml` from a district folder (the bundled sample when none is given):
    every key typed and in range, every cross-key rule, before any work starts."""
    root = Path(root) if root else SAMPLE_DISTRICT
    cfg = root / "district.toml"
    if not cfg.is_file():
        raise UserError(f"{cfg}: district config not found; a district folder holds district.toml")
    try:
        raw = tomllib.loads(cfg.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise UserError(f"{cfg}: not valid TOML ({exc})") from None
    for name in raw:
        if name not in SECTIONS:
            near = difflib.get_close_matches(name, SECTIONS, n=1)
            hint = f" (did you mean [{near[0]}]?)" if near else ""
            raise UserError(f"{cfg}: unknown section [{name}]{hint}; expected some of "
                            + ", ".join(f"[{s}]" for s in SECTIONS))
    if "district" not in raw:
        raise UserError(f"{cfg}: no [district] section")
    d = _section(raw, "district", DistrictSection, cfg)
    signal = _section(raw, "signal", SignalSettings, cfg)
    planning = _section(raw, "planning", PlanningSettings, cfg)
    schedule = _section(raw, "schedule", ScheduleSettings, cfg)
    data = _section(raw, "data", DataSettings, cfg)
    _check_cross_fields(cfg, d, signal, planning, schedule.cron)
    return District(
        name=d.name, root=root, timezone=d.timezone, country=d.country,
        network_file=root / d.network, incumbent_file=root / d.incumbent,
        history_dir=root / d.history, actual_dir=(root / d.actual) if d.actual else None,
        signal=signal, planning=planning, schedule_cron=schedule.cron, data=data,
        detectors_file=(root / d.detectors) if d.detectors else None, turns_file=(root / d.turns) if d.turns else None,
        incumbent_source=d.incumbent_source,
        incumbent_sheets_dir=(root / d.incumbent_sheets) if d.incumbent_sheets else None,
        incumbent_sheets_sha256=d.incumbent_sheets_sha256)
