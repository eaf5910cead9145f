"""Turning ratios from a survey (`turns.csv`, optional beside `detectors.csv`).

Columns: `intersection_id`, `approach`, `movement`, `ratio`: the share of an approach's vehicles
that make the movement, for the whole day. An approach a survey covers must have its ratios sum
to 1 (within RATIO_TOLERANCE; they are then scaled to exactly 1), because the detectors count the
approach's total and the ratios divide it; an approach it does not cover is split by its lanes.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from pipeline.errors import UserError
from pipeline.network import Network

COLUMNS = ["intersection_id", "approach", "movement", "ratio"]
RATIO_TOLERANCE = 0.05

TurnRatios = dict[tuple[str, str], dict[str, float]]   # (intersection, approach) -> movement -> ratio


def read_text_table(path: Path) -> pd.DataFrame:
    """A small CSV of the district (detector map, turning survey) as text cells with trimmed headers."""
    try:
        table = pd.read_csv(path, dtype=str, keep_default_na=False, encoding="utf-8-sig")
    except (OSError, ValueError, UnicodeDecodeError) as exc:
        raise UserError(f"{path}: not a readable CSV file ({exc})") from None
    table.columns = [str(c).strip() for c in table.columns]
    return table


def read_turns(path: Path | str, network: Network) -> TurnRatios:
    """Read and check `turns.csv` against the network's movements; a bad row is one UserError line."""
    path = Path(path)
    table = read_text_table(path)
    for c in COLUMNS:
        if c not in table.columns:
            raise UserError(f"{path}: field {c!r} is missing; expected columns {', '.join(COLUMNS)}")
    movements = {(r["intersection_id"], r["approach"], r["movement"]) for r in network.movement_table}
    ratios: TurnRatios = {}
    rows: dict[tuple[str, str, str], int] = {}
    for row, r in enumerate(table.to_dict("records")):
        key = (str(r["intersection_id"]).strip(), str(r["approach"]).strip(), str(r["movement"]).strip())
        if key not in movements:
            raise UserError(f"{path}: row {row}: intersection {key[0]} has no movement {key[2]} on approach "
                            f"{key[1]} in the network; expected one of its movements")
        if key in rows:
            raise UserError(f"{path}: row {row}: {' '.join(key)} is listed twice (also row {rows[key]}); "
                            "expected each movement once")
        try:
            value = float(r["ratio"])
        except ValueError:
            value = -1.0
        if not 0.0 <= value <= 1.0:
            raise UserError(f"{path}: row {row}: field 'ratio' is {r['ratio']!r}; expected a share from 0 to 1")
        rows[key] = row
        ratios.setdefault(key[:2], {})[key[2]] = value
    for (iid, app), per in ratios.items():
        total = sum(per.values())
        if abs(total - 1.0) > RATIO_TOLERANCE:
            raise UserError(f"{path}: intersection {iid} approach {app}: field 'ratio' sums to {total:.3f}; "
                            "expected the shares of one approach to sum to 1")
        ratios[(iid, app)] = {m: v / total for m, v in per.items()}
    return ratios
