"""The model card (`model_card.json` in the model folder): what the model was trained from and on, how it
did on what it was not trained on, and whether it may drive a district.

Unless the run was forced, a model is written with `"usable": false` when its held-out fallback rate is
over MAX_FALLBACK_RATE, or when on the held-out rollout prompts its phases leave more queue than
max-pressure's would, by the stage-2 reward's score or in vehicle-seconds (answering in a legal form is
not controlling well). The policy registry refuses such a folder for planning (`check_usable`).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pipeline.errors import UserError

CARD = "model_card.json"
MAX_FALLBACK_RATE = 0.10


def usability(heldout: dict[str, Any], force: bool) -> tuple[bool, str]:
    """Whether the model may drive a district, and why (a missing fallback rate is not usable either)."""
    rate = heldout.get("fallback_rate")
    control = heldout.get("control") or {}
    score, mp = control.get("model_score"), control.get("max_pressure_score")
    if rate is None:
        why = "no held-out prompts were answered, so its fallback rate is unknown"
    elif rate > MAX_FALLBACK_RATE:
        why = f"held-out fallback rate {rate:.0%} is over {MAX_FALLBACK_RATE:.0%}"
    elif score is None or mp is None:
        why = "no held-out rollout prompt, so its control is not compared with max-pressure's"
    elif score < mp or control["model_regret_veh_s"] > control["max_pressure_regret_veh_s"]:
        why = (f"on {control['n']} held-out rollout prompts its phases leave more queue than max-pressure's "
               f"({_versus(control)})")
    else:
        return True, (f"held-out fallback rate {rate:.0%} is within {MAX_FALLBACK_RATE:.0%}; on {control['n']} "
                      f"rollout prompts its phases leave no more queue than max-pressure's ({_versus(control)})")
    if force:
        return True, f"{why}; written as usable with --force"
    return False, why


def _versus(control: dict[str, Any]) -> str:
    return (f"lookahead score {control['model_score']:.2f} against {control['max_pressure_score']:.2f}, "
            f"{control['model_regret_veh_s']:.1f} against {control['max_pressure_regret_veh_s']:.1f} veh-s "
            "of queue above the best phase's")


def write_card(model_dir: Path, card: dict[str, Any]) -> Path:
    """Write the card into the model folder (and return its path)."""
    path = Path(model_dir) / CARD
    path.write_text(json.dumps(card, indent=2, default=str) + "\n", encoding="utf-8")
    return path


def read_card(model: Path) -> dict[str, Any] | None:
    """The card of a model folder, or None when it has none (a model not trained here)."""
    path = Path(model) / CARD
    if not path.is_file():
        return None
    try:
        card = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise UserError(f"{path}: not readable JSON ({exc})") from None
    if not isinstance(card, dict):
        raise UserError(f"{path}: expected a JSON object")
    return card


def card_summary(card: dict[str, Any]) -> dict[str, Any]:
    """The card's figures a report shows beside the policy: what the model learned from, how long,
    how it did on what it did not learn from, and whether it was forced past its card."""
    held = card.get("heldout") or {}
    data = card.get("data") or {}
    return {"base_model": card.get("base_model"), "district": card.get("district"),
            "train_sizes": data.get("train_sizes") or {},
            "steps": {name: st.get("steps") for name, st in (card.get("stages") or {}).items()},
            "heldout": {k: held.get(k) for k in ("n", "fallback_rate", "teacher_agreement", "control")},
            "eaa": {name: {"eaa": e.get("eaa"), "rule_eaa": e.get("rule_eaa")}
                    for name, e in (card.get("eaa") or {}).items()},
            "usable": card.get("usable"), "usable_because": card.get("usable_because"),
            "forced": bool(card.get("forced")), "wall_seconds": card.get("wall_seconds")}


def check_usable(model: Path) -> None:
    """Refuse a model folder whose card marks it not usable, naming why and how to proceed."""
    card = read_card(model)
    if card is not None and card.get("usable") is False:
        raise UserError(f"{model}: its model card marks it not usable ({card.get('usable_because', 'no reason')}); "
                        "train longer, or rerun `signalplan train ... --force` to use it anyway")
