"""The model card (`model_card.json` in the model folder): what the model was trained from and on, how it
did on what it was not trained on, and whether it may drive a district.

A model whose held-out fallback rate is over MAX_FALLBACK_RATE is written with `"usable": false` unless
the run was forced; the policy registry refuses such a folder (`check_usable`).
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
    if rate is None:
        why = "no held-out prompts were answered, so its fallback rate is unknown"
    elif rate > MAX_FALLBACK_RATE:
        why = f"held-out fallback rate {rate:.0%} is over {MAX_FALLBACK_RATE:.0%}"
    else:
        return True, f"held-out fallback rate {rate:.0%} is within {MAX_FALLBACK_RATE:.0%}"
    if force:
        return True, f"{why}; written as usable with --force"
    return False, why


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


def check_usable(model: Path) -> None:
    """Refuse a model folder whose card marks it not usable, naming why and how to proceed."""
    card = read_card(model)
    if card is not None and card.get("usable") is False:
        raise UserError(f"{model}: its model card marks it not usable ({card.get('usable_because', 'no reason')}); "
                        "train longer, or rerun `signalplan train ... --force` to use it anyway")
