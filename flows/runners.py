"""Where a flow's tasks run, chosen per run: threads or processes on this machine, or a Dask cluster.

Every choice is one of Prefect's own task runners, applied with `flow.with_options(...)`; the
same call fixes the result storage under the runs root, so task caches survive a killed run and
are shared by every process (a pool worker, a Dask worker) that writes to that root.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Literal

RunnerKind = Literal["threads", "processes", "dask"]
RUNNER_KINDS: tuple[str, ...] = ("threads", "processes", "dask")
RESULTS_DIR = ".prefect-results"
DASK_SCHEMES = ("tcp", "tls", "ws", "wss", "ucx", "inproc")
_LIBSUMO = threading.Lock()


def simulation_slot() -> threading.Lock:
    """libsumo holds one simulation per process: under a thread pool, simulation tasks take turns."""
    return _LIBSUMO


def default_workers() -> int:
    """One worker per core, at most 8: one libsumo simulation per worker process."""
    return max(1, min(os.cpu_count() or 1, 8))


def results_dir(out: str | Path) -> Path:
    """Local result storage of the task caches, beside the run folders it describes."""
    return Path(out).resolve() / RESULTS_DIR


def make_task_runner(kind: RunnerKind = "processes", workers: int | None = None,
                     dask_address: str | None = None) -> Any:
    """A Prefect task runner: thread pool, process pool, or Dask (a LocalCluster, or ADDR's cluster).

    A local Dask cluster gets one thread per worker process, so each worker runs one libsumo
    simulation at a time; a remote cluster's workers should be started with `--nthreads 1`.
    """
    n = workers or default_workers()
    if kind == "threads":
        from prefect.task_runners import ThreadPoolTaskRunner
        return ThreadPoolTaskRunner(max_workers=n)
    if kind == "processes":
        from prefect.task_runners import ProcessPoolTaskRunner
        return ProcessPoolTaskRunner(max_workers=n)
    if kind == "dask":
        os.environ.setdefault("DASK_LOGGING__DISTRIBUTED", "warning")
        # non-daemonic workers may start the child each simulation after their first runs in (pipeline.sumo.fresh)
        os.environ.setdefault("DASK_DISTRIBUTED__WORKER__DAEMON", "False")
        from prefect_dask import DaskTaskRunner
        if dask_address:
            return DaskTaskRunner(address=dask_address)
        return DaskTaskRunner(cluster_class="distributed.LocalCluster",
                              cluster_kwargs={"n_workers": n, "threads_per_worker": 1, "processes": True,
                                              "host": "127.0.0.1", "dashboard_address": None})
    raise ValueError(f"unknown task runner {kind!r}; expected one of {', '.join(RUNNER_KINDS)}")


def check_dask_address(address: str, timeout_s: float = 10.0) -> None:
    """A Dask scheduler answers at `address`, checked before any stage runs: the flow would otherwise
    work through its first stages in this process and fail at its first simulation."""
    from distributed import Client

    from pipeline.errors import UserError
    scheme = address.split("://", 1)[0] if "://" in address else "tcp"
    if scheme not in DASK_SCHEMES:   # refused here: a client made for it leaves a traceback at exit
        raise UserError(f"--dask-address {address}: unknown scheme {scheme!r}; expected a scheduler address "
                        "such as tcp://127.0.0.1:8786")
    try:
        client = Client(address, timeout=timeout_s, set_as_default=False)
    except (OSError, TimeoutError, ValueError, TypeError) as exc:
        why = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise UserError(f"--dask-address {address}: no Dask scheduler answered within {timeout_s:.0f} s ({why}); "
                        "start one (`dask scheduler`, and workers with `--nthreads 1`), or leave --dask-address "
                        "out for a local cluster") from None
    client.close()


def configured(flow: Any, out: str | Path, kind: RunnerKind = "processes", workers: int | None = None,
               dask_address: str | None = None) -> Any:
    """The flow with this run's task runner and its task results stored under the runs root."""
    store = results_dir(out)
    store.mkdir(parents=True, exist_ok=True)
    return flow.with_options(task_runner=make_task_runner(kind, workers, dask_address), result_storage=store)


@contextmanager
def one_api_server() -> Iterator[None]:
    """Tasks in worker processes report to this process's ephemeral Prefect server.

    Without a configured API, each pool or Dask worker would start an ephemeral server of its own
    on its first task (seconds each, and a server process per worker for the rest of the run).
    """
    from prefect.settings import PREFECT_API_URL, get_current_settings, temporary_settings
    if get_current_settings().api.url:   # a configured server: the workers already use it
        yield
        return
    from prefect.server.api.server import SubprocessASGIServer
    server = SubprocessASGIServer()
    if not server.running:   # not in a flow run on an ephemeral server: nothing to share
        yield
        return
    with temporary_settings({PREFECT_API_URL: server.api_url}):
        yield
