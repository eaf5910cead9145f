"""Every fixed-time simulation as the first libsumo simulation of its process, so the same inputs give
the same figures whichever worker runs them.

libsumo keeps state from one simulation to the next in a process. Measured with SUMO 1.28 on the
public cologne1 scenario: one Webster program, one seed, run eight times in one process, gave two
different tripinfo outputs (runs 2 and 7 differed from the rest: 80.65 s against 80.60 s mean time
loss, 1,617 trips changed), and `Simulation.load` instead of close and start did no better; the
`sumo` binary, and the first simulation of every new process, gave the same output every time. A
worker that runs many plans would otherwise score a plan by the jobs it happened to run before.

A process that has run a simulation hands the next one to a child forked from a clean fork server
(`multiprocessing`'s forkserver, with the simulation modules preloaded, one task per child).
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import forkserver
from typing import TypeVar

LOG = logging.getLogger(__name__)
# the main module too: a child then finds it loaded instead of running it again (it must keep its
# `if __name__ == "__main__"` guard, as multiprocessing requires)
PRELOAD = ["__main__", "pipeline.sumo.simulation", "pipeline.network", "planner.search.selection",
           "planner.control.rollout"]

_started = False
_warned = False
T = TypeVar("T")
R = TypeVar("R")


def _forget_the_parents_fork_server() -> None:
    """A forked child inherits its parent's handle on the fork server, a process it cannot wait on:
    Python 3.11's `ensure_running` then fails with ChildProcessError. The child starts its own server
    when it needs one (the inherited descriptor only keeps the parent's server alive a little longer)."""
    server = forkserver._forkserver
    for handle in ("_forkserver_pid", "_forkserver_address", "_forkserver_alive_fd"):
        setattr(server, handle, None)


os.register_at_fork(after_in_child=_forget_the_parents_fork_server)


def mark_started() -> None:
    """Called as a simulation starts: later ones in this process go to a fresh child."""
    global _started
    _started = True


def has_simulated() -> bool:
    return _started


def first_in_process(fn: Callable[[T], R], arg: T) -> R:
    """`fn(arg)` here if this process has not simulated yet, else in a child that has not."""
    global _warned
    if not _started:
        return fn(arg)
    if mp.current_process().daemon:   # a daemonic worker (Dask's default) may not have children
        if not _warned:
            _warned = True
            LOG.warning("this worker is a daemonic process and may not start children, so it runs every "
                        "simulation itself; those after its first may differ slightly from a fresh process's "
                        "(start Dask workers with distributed.worker.daemon = false)")
        return fn(arg)
    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload(PRELOAD)
    with ProcessPoolExecutor(max_workers=1, mp_context=ctx, max_tasks_per_child=1) as child:
        return child.submit(fn, arg).result()
