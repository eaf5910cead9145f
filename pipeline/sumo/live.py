"""The running simulation's API, libsumo, for the modules that read and drive one: loaded here, after
`pipeline.sumo` has pointed SUMO_HOME at the wheel, so no caller has to order its imports for it.
A simulation is started only by `pipeline.sumo.simulation.Simulation`."""

from __future__ import annotations

import pipeline.sumo  # noqa: F401  (sets SUMO_HOME before libsumo loads)

# isort: split
import libsumo

__all__ = ["libsumo"]
