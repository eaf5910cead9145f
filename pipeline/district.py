"""A district: its SUMO network, its count history and the engineer's settings (`district.toml`)."""

from __future__ import annotations

import datetime as dt
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from pipeline.errors import UserError

REPO_ROOT = Path(__file__).resolve().parents[1]
SAMPLE_DISTRICT = REPO_ROOT / "districts" / "sample"


@dataclass(frozen=True)
class SignalSettings:
    """Safety and design limits every plan must respect."""

    min_cycle_s: int = 60
    max_cycle_s: int = 150
    min_green_s: int = 7
    yellow_s: int = 3
    all_red_s: int = 2
    saturation_flow_vphpl: int = 1800
    pedestrian_walk_s: int = 7
    pedestrian_speed_mps: float = 1.07
    pedestrian_phase_hours: tuple[str, ...] = ()   # "HH:MM-HH:MM" windows with a mandatory ped phase


@dataclass(frozen=True)
class PlanningSettings:
    """How the nightly run plans and validates."""

    policy: str = "max-pressure"
    backend: str | None = None
    model: str | None = None
    server: str | None = None             # OpenAI-compatible server of the openai backend (…/v1)
    max_new_tokens: int = 512             # the LLM's answer budget per decision
    rollout_minutes: int = 60             # minutes of each period's design hour the policy drives
    incident_confirm_within_min: int = 10  # an incident action not confirmed by then is stale, refused
    seeds: tuple[int, ...] = (1,)
    delay_margin: float = 0.05            # the plan must beat the incumbent's delay by this share
    period_boundaries: tuple[str, ...] = ()  # engineer-set "HH:MM" boundaries; empty: from forecast
    history_days: int = 30
    demand_levels: tuple[str, ...] = ("p50", "p90")   # forecast quantiles the plan is validated on
    validation_span: tuple[str, str] = ("00:00", "24:00")  # local hours simulated in validation
    refine_budget_runs: int = 40          # SUMO runs the plan refinement may spend (0: no refinement)


@dataclass(frozen=True)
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

    @property
    def incumbent_additional(self) -> Path | None:
        """The incumbent as a SUMO additional to load, or None where it is the network's own
        programs (a network planned without a district folder)."""
        f = self.incumbent_file
        return None if f.name.endswith(".net.xml") or f == self.network_file else f

    def local_midnight(self, day: dt.date) -> dt.datetime:
        from zoneinfo import ZoneInfo
        return dt.datetime.combine(day, dt.time(0), tzinfo=ZoneInfo(self.timezone))


def _section(raw: dict, name: str, cls, path: Path):
    data = dict(raw.get(name, {}))
    known = set(cls.__dataclass_fields__)
    unknown = set(data) - known
    if unknown:
        raise UserError(f"{path}: unknown setting(s) {sorted(unknown)} in [{name}]; "
                        f"expected some of {sorted(known)}")
    for k, v in data.items():
        if isinstance(v, list):
            data[k] = tuple(v)
    return cls(**data)


def load_district(root: Path | str | None = None) -> District:
    """Read `district.toml` from a district folder (the bundled sample when none is given)."""
    root = Path(root) if root else SAMPLE_DISTRICT
    cfg = root / "district.toml"
    if not cfg.is_file():
        raise UserError(f"{cfg}: district config not found; a district folder holds district.toml")
    try:
        raw = tomllib.loads(cfg.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise UserError(f"{cfg}: not valid TOML ({exc})") from exc
    d = raw.get("district", {})
    for key in ("name", "timezone", "network", "incumbent", "history"):
        if key not in d:
            raise UserError(f"{cfg}: [district] needs '{key}'")
    try:
        from zoneinfo import ZoneInfo
        ZoneInfo(d["timezone"])
    except Exception:
        raise UserError(f"{cfg}: timezone {d['timezone']!r} is not an IANA zone name (e.g. 'Asia/Shanghai')")
    return District(
        name=d["name"], root=root, timezone=d["timezone"], country=d.get("country", ""),
        network_file=root / d["network"], incumbent_file=root / d["incumbent"],
        history_dir=root / d["history"], actual_dir=(root / d["actual"]) if d.get("actual") else None,
        signal=_section(raw, "signal", SignalSettings, cfg),
        planning=_section(raw, "planning", PlanningSettings, cfg),
        schedule_cron=raw.get("schedule", {}).get("cron", "30 1 * * *"),
    )
