"""No orphans: when the nightly's main process dies, its workers and Prefect servers die with it.

The command makes its process the leader of a process group (its pool workers, SUMO tools and
the ephemeral Prefect servers they start inherit it) and starts this small watchdog in a
session of its own, holding the read end of a pipe. The main process writes `done` to the pipe
when it finishes normally; if the pipe closes without it (SIGKILL, a crash, an unhandled
signal), the watchdog sends the group SIGTERM, then SIGKILL to whatever is left. SIGTERM and
SIGHUP to the main process stop its pool workers and become a normal Python exit, so the flow
marks the run interrupted within seconds rather than after the running tasks finish.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

GRACE_S = 3.0
DONE = b"done\n"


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
        for sig in (signal.SIGTERM, signal.SIGHUP):
            signal.signal(sig, _exit_on_signal)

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


def _exit_on_signal(signum: int, frame) -> None:
    # Outside the flow (inside it, Prefect's own handler raises TerminationSignal instead).
    stop_workers()
    raise SystemExit(128 + signum)


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, signal.SIG_IGN)   # the group's SIGTERM is not for the watchdog
    signal.signal(signal.SIGHUP, signal.SIG_IGN)
    _watch(int(sys.argv[1]))
