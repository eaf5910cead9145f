"""Stage-1 training data: the paper's prompts with the answers to learn, from three sources.

- *rollout*: the district's own design hours driven in SUMO, each labelled decision the lookahead
  teacher's phase (`teacher.py`), with the queue each phase would leave kept for the stage-2 reward;
- *expert*: the engineers' corrections in `expert_samples.jsonl` (a rejection with `--action`);
- *incident*: templated incidents by category on rollout states, labelled by the incident rules.

Each answer is a short `<think>` that states the reason with the observation's numbers, then
`\\boxed{PHASE}`. A share of the rollout and incident prompts is held out (by prompt hash) for the
model card's fallback rate and teacher agreement.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, cast

from pipeline.errors import UserError
from pipeline.network import PHASES, Network
from planner.control.observation import PROMPT_PHASES, DirectionCounts, Observation, PhaseObservation
from planner.control.prompt import Prompt, build_prompt
from planner.control.rollout import run_rollout
from planner.policies.max_pressure import max_pressure_phase
from planner.training.design_hours import DesignHour
from planner.training.incident_prompts import evaluation_overlap, incident_prompts
from planner.training.teacher import Label, LookaheadTeacher

SOURCES = ("rollout", "expert", "incident")


@dataclass(frozen=True)
class DatasetSize:
    """How much data stage 1 collects; small by default so a district trains in minutes on a CPU."""

    rollout_s: int = 900              # simulated seconds of each design hour driven by the teacher
    warmup_s: int = 300               # simulated seconds before it, the network filling up (no labels)
    label_every_s: float = 120.0      # simulated seconds between labelled decision times
    explore: float = 0.0              # share of the unlabelled decisions in between given a random phase
    max_periods: int = 0              # design hours used, the busiest periods' (0: every period of the day)
    incidents: int = 60               # templated incident prompts
    heldout_percent: int = 10         # of rollout and incident prompts, kept out of training
    seed: int = 1


@dataclass
class Sample:
    """One prompt and the answer to learn, with what stage 2 rewards it by."""

    source: str
    prompt: Prompt
    phase: str
    think: str
    outcomes: dict[str, float] | None = None     # rollout: phase -> veh-s of queue over the next step
    accepted: tuple[str, ...] = ()               # expert and incident: the accepted actions
    meta: dict[str, Any] = field(default_factory=dict)

    @property
    def completion(self) -> str:
        return f"<think>{self.think}</think>\n\\boxed{{{self.phase}}}"

    @property
    def heldout_rank(self) -> int:
        """0-99 from the prompt hash: a sample is held out when its rank is below the held-out percent."""
        return int(self.prompt.sha256[:8], 16) % 100

    def row(self) -> dict[str, Any]:
        """The JSON line written to dataset.jsonl (conversational prompt/completion, as TRL reads it)."""
        return {"source": self.source, "prompt": self.prompt.chat(),
                "completion": [{"role": "assistant", "content": self.completion}], "phase": self.phase,
                "outcomes": json.dumps(self.outcomes) if self.outcomes else "", "accepted": list(self.accepted),
                "prompt_sha256": self.prompt.sha256, **self.meta}


def queue_summary(obs: Observation) -> str:
    """"Queued: ETWT 7, ELWL 0, NTST 2, NLSL 1; in segment 1: ...": every phase's numbers from the prompt.

    The answer lists them before it names a phase, so the phase is chosen after the numbers are read
    (a think that opens with the chosen phase makes the first token the whole decision), and cites only
    what the prompt shows (pressure is not in it).
    """
    def row(what: str) -> str:
        return ", ".join(f"{p} {obs.phases[p].total(what)}" for p in PROMPT_PHASES)
    return f"Queued: {row('early_queued')}; in segment 1: {row('segment_1')}"


def teacher_think(label: Label) -> str:
    """The observation's numbers, then the teacher's phase and why."""
    return f"{queue_summary(label.observation)}. Serving {label.phase} next leaves the least queue."


def rollout_samples(network: Network, hours: Sequence[DesignHour], size: DatasetSize,
                    progress: Callable[[str], None] = print) -> tuple[list[Sample], list[Observation]]:
    """Teacher-labelled samples from each design hour, and every labelled state (for incident prompts)."""
    samples, states = [], []
    use = list(hours)
    for k, hour in enumerate(use, 1):
        start = hour.begin_s + size.warmup_s
        teacher = LookaheadTeacher(network, label_every_s=size.label_every_s, label_from_s=start,
                                   period=hour.period, explore=size.explore, seed=size.seed + k)
        end = min(hour.end_s, start + size.rollout_s)
        result = run_rollout(network, hour.routes, hour.begin_s, end, teacher, size.seed, hour.period)
        for label in teacher.labels:
            states.append(label.observation)
            samples.append(Sample("rollout", build_prompt(label.observation), label.phase, teacher_think(label),
                                  outcomes=dict(label.queue_veh_s),
                                  meta={"period": hour.period, "intersection_id": label.observation.intersection_id,
                                        "time_s": label.observation.time_s,
                                        "max_pressure": max_pressure_phase(label.observation)}))
        progress(f"rollouts: design hour {k}/{len(use)} ({hour.period}): {len(teacher.labels)} labelled "
                 f"decisions ({teacher.ties} with every phase alike left out), mean queue "
                 f"{result.metrics.network.queue_mean_veh:.1f} veh")
    return samples, states


def observation_from_dict(raw: Any, where: str) -> Observation:
    """An Observation from its decision-log form (`Observation.to_dict`), or a UserError naming the field."""
    try:
        phases = {}
        for p in PROMPT_PHASES:
            cell = raw["phases"][p]
            counts = tuple(DirectionCounts(**{k: int(v) for k, v in c.items()}) for c in cell["counts"])
            if len(counts) != 2:
                raise ValueError(f"phases.{p}.counts: two directions expected")
            phases[p] = PhaseObservation(p, cast("tuple[str, str]", tuple(cell["directions"])),
                                         cast("tuple[DirectionCounts, DirectionCounts]", counts), int(cell["pressure"]))
        current = raw.get("current_phase")
        return Observation(str(raw["intersection_id"]), float(raw.get("time_s") or 0.0), phases,
                           current if current in PHASES else None, str(raw.get("incident") or ""))
    except (KeyError, TypeError, ValueError) as exc:
        raise UserError(f"{where}: observation is not a decision-log observation (intersection_id, phases "
                        f"ETWT/ELWL/NTST/NLSL with directions, counts, pressure): {exc}") from None


def expert_samples(path: Path) -> tuple[list[Sample], int]:
    """Samples from an expert_samples.jsonl, and how many corrections gave splits only (no phase to learn)."""
    path = Path(path)
    lines = [(n, line) for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1) if line.strip()]
    if not lines:
        raise UserError(f"{path}: the expert sample file is empty; remove it, or record a sample with "
                        "`signalplan reject RUN ... --action PHASE`")
    out, splits_only = [], 0
    for n, line in lines:
        try:
            raw = json.loads(line)
        except json.JSONDecodeError as exc:
            raise UserError(f"{path}:{n}: not valid JSON ({exc})") from None
        action = (raw.get("expert") or {}).get("action") if isinstance(raw, dict) else None
        if action is None and isinstance(raw, dict) and (raw.get("expert") or {}).get("splits"):
            splits_only += 1
            continue
        if action not in PHASES:
            raise UserError(f"{path}:{n}: expert.action {action!r}; expected one of {', '.join(PHASES)}")
        obs = observation_from_dict(raw.get("observation"), f"{path}:{n}")
        think = f"{queue_summary(obs)}. A traffic engineer chose {action} in this state."
        out.append(Sample("expert", build_prompt(obs), action, think, accepted=(action,),
                          meta={"period": raw.get("period", ""), "intersection_id": obs.intersection_id,
                                "time_s": obs.time_s}))
    return out, splits_only


def incident_samples(n: int, seed: int, pool: Sequence[Observation]) -> list[Sample]:
    """Templated incident prompts on rollout states, the rule's phase as the answer."""
    out = []
    for ip in incident_prompts(n, seed, pool):
        out.append(Sample("incident", build_prompt(ip.observation), ip.phase, ip.reasoning + ".",
                          accepted=(ip.phase,), meta={"category": ip.category,
                                                      "intersection_id": ip.observation.intersection_id}))
    return out


def check_no_evaluation_text(samples: Iterable[Sample]) -> None:
    """Stop when any training prompt's incident text is, or nearly is, an evaluation set's text."""
    texts = [s.prompt.user.split("Incident Information: ", 1)[1].split("\n\n", 1)[0]
             for s in samples if "Incident Information: " in s.prompt.user]
    hits = evaluation_overlap(texts)
    if hits:
        text, ev, ratio = hits[0]
        raise UserError(f"training incident text {text!r} is an evaluation text ({ev!r}, similarity {ratio}); "
                        "evaluation sets are never trained on")


def split(samples: Sequence[Sample], heldout_percent: int) -> tuple[list[Sample], list[Sample]]:
    """(train, held out): duplicates of a prompt dropped, rollout and incident samples held out by hash."""
    seen, train, held = set(), [], []
    for s in samples:
        if s.prompt.sha256 in seen:
            continue
        seen.add(s.prompt.sha256)
        if s.source != "expert" and s.heldout_rank < heldout_percent:
            held.append(s)
        else:
            train.append(s)
    return train, held


def sizes(samples: Iterable[Sample]) -> dict[str, int]:
    """Samples per source."""
    out = dict.fromkeys(SOURCES, 0)
    for s in samples:
        out[s.source] += 1
    return out


def write_rows(samples: Iterable[Sample], path: Path) -> int:
    """Write samples as JSON lines; returns how many."""
    path.parent.mkdir(parents=True, exist_ok=True)
    n = 0
    with open(path, "w", encoding="utf-8") as fh:
        for s in samples:
            fh.write(json.dumps(s.row(), ensure_ascii=False) + "\n")
            n += 1
    return n


def read_rows(path: Path) -> list[dict[str, Any]]:
    """The JSON lines written by `write_rows`."""
    return [json.loads(line) for line in Path(path).read_text(encoding="utf-8").splitlines() if line.strip()]


def size_dict(size: DatasetSize) -> dict[str, Any]:
    return asdict(size)
