"""No orphans: when the nightly's main process dies, its workers and Prefect servers die with it.

The command makes its process the leader of a process group (its pool workers, SUMO tools and
the ephemeral Prefect servers they start inherit it) and starts this small watchdog in a
session of its own, holding the read end of a pipe. The main process writes `done` to the pipe
when it finishes normally; if the pipe closes without it (SIGKILL, a crash, an unhandled
signal), the watchdog sends the group SIGTERM, then SIGKILL to whatever is left. SIGTERM and
SIGHUP to the main process stop its pool workers and become a normal Python exit, so the flow
marks the run interrupted within seconds rather than after the running tasks finish.

Inside the flow (`stop_on_signal`) the main process does not wait for Prefect's engine: the same
signal sent to the group has reached the ephemeral Prefect server too, and the engine would spend
half a minute retrying to report the crash to it. The run is marked interrupted, the workers are
stopped and the process ends at once; the watchdog then reaps the rest of the group.
"""

from __future__ import annotations

import logging
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager

GRACE_S = 3.0
DONE = b"done\n"
STOP_SIGNALS = (signal.SIGTERM, signal.SIGHUP)
_guarded = False   # this process leads its group and a watchdog reaps the group when it ends


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def reap(pgid: int, grace_s: float = GRACE_S) -> None:
    """SIGTERM to the group, then SIGKILL after the grace period to anything still there."""
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(pgid, sig)
        except ProcessLookupError:
            return
        deadline = time.monotonic() + grace_s
        while time.monotonic() < deadline and _group_alive(pgid):
            time.sleep(0.1)


def _watch(pgid: int) -> None:
    """Block on the pipe from the main process; reap its group unless it said it was done."""
    received = b""
    while chunk := os.read(0, 64):
        received += chunk
    if DONE not in received:
        reap(pgid)


class Guard:
    """The main process's side: a process group of its own and the watchdog that outlives it."""

    def __init__(self) -> None:
        if os.getpgrp() != os.getpid() and not sys.stdin.isatty():
            os.setpgid(0, 0)     # a group of our own (a terminal's job is one already)
        self.pgid = os.getpgrp()
        self._proc = subprocess.Popen([sys.executable, "-m", "flows.reaper", str(self.pgid)],
                                      stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL, start_new_session=True,
                                      env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)})
        for sig in STOP_SIGNALS:
            signal.signal(sig, _exit_on_signal)
        global _guarded
        _guarded = True

    def done(self) -> None:
        """The run ended on its own: nothing to reap."""
        try:
            assert self._proc.stdin is not None   # opened with stdin=PIPE
            self._proc.stdin.write(DONE)
            self._proc.stdin.close()
        except (BrokenPipeError, ValueError):
            pass
        self._proc.wait(timeout=10)


def stop_workers() -> None:
    """Terminate this process's pool workers now: on the way out after a signal, the task runner's
    shutdown would otherwise wait for their running tasks (a rollout can take minutes)."""
    import multiprocessing
    for child in multiprocessing.active_children():
        child.terminate()


@contextmanager
def stop_on_signal(on_stop: Callable[[int], None]) -> Iterator[None]:
    """In a guarded command's flow, SIGTERM or SIGHUP calls `on_stop(signum)` (it records the run
    interrupted), stops the pool workers and ends the process now, leaving the group to the watchdog.
    Elsewhere (a served run, whose runner cancels through Prefect) Prefect's own handling stays."""
    if not _guarded or threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum: int, frame) -> None:
        # No exception: raised here it can surface inside a serializer as another error, and the way
        # out through the engine would wait on a Prefect server the same signal has stopped.
        for sig in STOP_SIGNALS:
            signal.signal(sig, signal.SIG_IGN)   # a second signal of the group's does not cut this short
        try:
            on_stop(signum)
        finally:
            stop_workers()
            logging.shutdown()
            os._exit(128 + signum)

    previous = {sig: signal.signal(sig, stop) for sig in STOP_SIGNALS}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _exit_on_signal(signum: int, frame) -> None:
    # Outside the flow (inside it, Prefect's own handler raises TerminationSignal instead).
    stop_workers()
    raise SystemExit(128 + signum)


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, signal.SIG_IGN)   # the group's SIGTERM is not for the watchdog
    signal.signal(signal.SIGHUP, signal.SIG_IGN)
    _watch(int(sys.argv[1]))
