"""HCM level of service of a signalised approach from its control delay (s/veh)."""

from __future__ import annotations

LOS_LIMITS = (("A", 10.0), ("B", 20.0), ("C", 35.0), ("D", 55.0), ("E", 80.0))


def level_of_service(delay_s: float) -> str:
    """A (<= 10 s) to F (> 80 s), the HCM bands for signalised intersections."""
    for los, limit in LOS_LIMITS:
        if delay_s <= limit:
            return los
    return "F"
