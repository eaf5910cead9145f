"""Prefect settings for runs on an isolated machine: no telemetry, patient ephemeral start, quiet logs."""

from __future__ import annotations

import logging
import os
from typing import Any

from pipeline.errors import UserError


def quiet_prefect() -> None:
    """Set before Prefect is imported: offline hygiene and an ephemeral server that may start slowly."""
    os.environ.setdefault("PREFECT_SERVER_ANALYTICS_ENABLED", "false")
    os.environ.setdefault("DO_NOT_TRACK", "1")
    os.environ.setdefault("PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS", "120")
    os.environ.setdefault("PREFECT_LOGGING_LEVEL", "WARNING")
    os.environ.setdefault("PREFECT_LOGGING_TO_API_ENABLED", "false")


class _UserErrorOneLine(logging.Filter):
    """A user's mistake logged by Prefect's engine becomes its one line: no traceback in the
    terminal or in the run's log on the server."""

    def filter(self, record: logging.LogRecord) -> bool:
        exc = record.exc_info[1] if record.exc_info else None
        if isinstance(exc, UserError):
            record.msg, record.args = record.getMessage().splitlines()[0], ()
            record.exc_info, record.exc_text = None, None
            record.user_error = True
        elif record.levelno >= logging.ERROR and "exception UserError:" in record.getMessage():
            record.user_error = True   # a run's final state, which quotes the exception without it
        return True


class _NotInTerminal(logging.Filter):
    """The command line prints a user's mistake itself, once; the terminal needn't show it twice."""

    def filter(self, record: logging.LogRecord) -> bool:
        return not getattr(record, "user_error", False)


def one_line_user_errors(terminal: bool = True) -> None:
    """Install the filter on the loggers Prefect's flow and task engines write to (once); with
    `terminal=False` the terminal's handlers leave those lines to the command's own message."""
    for name in ("prefect.flow_runs", "prefect.task_runs", "prefect.engine", "prefect"):
        logger = logging.getLogger(name)
        if not any(isinstance(f, _UserErrorOneLine) for f in logger.filters):
            logger.addFilter(_UserErrorOneLine())
    if not terminal:
        for handler in logging.getLogger().handlers:
            if not any(isinstance(f, _NotInTerminal) for f in handler.filters):
                handler.addFilter(_NotInTerminal())


def retry_unless_user_error(task: Any, task_run: Any, state: Any) -> bool:
    """Prefect retry condition: a crash or a timeout is worth another try, a user's mistake is not."""
    try:
        state.result()
    except UserError:
        return False
    except BaseException:  # noqa: BLE001 - any other failure is what retries are for
        return True
    return True
