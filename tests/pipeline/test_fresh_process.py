"""Every fixed-time simulation runs as the first libsumo simulation of its process: a process that
has simulated hands the next job to a child of a clean fork server, and the figures do not change."""

from __future__ import annotations

import operator
import os
from pathlib import Path

from pipeline.sumo import fresh, run_tool
from planner.search.selection import SimJob, simulate_job


def random_routes(out_dir: Path, end_s: int, period_s: float, seed: int) -> Path:
    """A small random demand over the bundled district (randomTrips.py with a fixed seed)."""
    from pipeline.district import SAMPLE_DISTRICT
    out = out_dir / "demand.rou.xml"
    run_tool("randomTrips.py", ["-n", str(SAMPLE_DISTRICT / "network.net.xml"), "-r", str(out),
                                "-o", str(out_dir / "trips.xml"), "-b", "0", "-e", str(end_s),
                                "-p", str(period_s), "--fringe-factor", "max", "--validate", "--seed", str(seed)])
    return out


def test_a_process_that_has_simulated_hands_the_next_run_to_a_fresh_child(monkeypatch):
    # os.getpid called in the process that runs it (builtins: the child needs no test module)
    monkeypatch.setattr(fresh, "_started", False)
    assert fresh.first_in_process(operator.call, os.getpid) == os.getpid()
    monkeypatch.setattr(fresh, "_started", True)
    child = fresh.first_in_process(operator.call, os.getpid)
    assert child != os.getpid()
    assert fresh.first_in_process(operator.call, os.getpid) not in (child, os.getpid())   # one task per child


def test_repeated_simulations_in_one_process_give_the_same_figures(sample_network, tmp_path):
    routes = random_routes(tmp_path, 300, 1.0, seed=4)
    job = SimJob(str(sample_network.path), str(routes), (), 0, 450, 1)
    first, *again = (simulate_job(job)[0] for _ in range(3))
    assert fresh.has_simulated()
    assert first["vehicles_loaded"] > 100
    assert all(r == first for r in again)


def test_a_rule_policy_rollout_runs_in_a_fresh_child_with_the_same_result(sample_network, tmp_path, monkeypatch):

    from planner.control.rollout import RolloutJob, rollout_job
    from planner.policies.max_pressure import MaxPressurePolicy
    routes = random_routes(tmp_path, 240, 1.0, seed=5)
    job = RolloutJob(str(sample_network.path), str(routes), 0, 300, MaxPressurePolicy(), 1, "test")
    monkeypatch.setattr(fresh, "_started", True)
    child = fresh.first_in_process(rollout_job, job)
    here = rollout_job(job)
    assert child.decisions and child.green_s == here.green_s and child.att_s == here.att_s


def test_forked_workers_of_a_process_that_has_simulated_start_their_own_fork_server(sample_network, tmp_path):
    from planner.search.selection import parallel_map
    routes = random_routes(tmp_path, 120, 1.0, seed=6)
    job = SimJob(str(sample_network.path), str(routes), (), 0, 180, 1)
    here = [simulate_job(job)[0] for _ in range(2)]   # the second one starts this process's fork server
    # fork-pool workers inherit the handle on that server, which they cannot wait on
    forked = [n for n, _ in parallel_map(simulate_job, [job, job])]
    assert here[0] == here[1] == forked[0] == forked[1]
