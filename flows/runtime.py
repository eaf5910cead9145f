"""Prefect settings for runs on an isolated machine: no telemetry, patient ephemeral start, quiet logs."""

from __future__ import annotations

import os


def quiet_prefect() -> None:
    """Set before Prefect is imported: offline hygiene and an ephemeral server that may start slowly."""
    os.environ.setdefault("PREFECT_SERVER_ANALYTICS_ENABLED", "false")
    os.environ.setdefault("DO_NOT_TRACK", "1")
    os.environ.setdefault("PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS", "120")
    os.environ.setdefault("PREFECT_LOGGING_LEVEL", "WARNING")
    os.environ.setdefault("PREFECT_LOGGING_TO_API_ENABLED", "false")
