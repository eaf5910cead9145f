"""Shared test setup: Prefect state in a temporary home, offline, before Prefect is imported."""

from __future__ import annotations

import os
import shutil
import sys
import tempfile
from pathlib import Path

import pytest

_PREFECT_HOME = tempfile.mkdtemp(prefix="signalplan-prefect-")
os.environ["PREFECT_HOME"] = _PREFECT_HOME
os.environ.pop("PREFECT_API_URL", None)
os.environ.setdefault("PREFECT_SERVER_ANALYTICS_ENABLED", "false")
os.environ.setdefault("DO_NOT_TRACK", "1")
# a nightly started by a test starts its own ephemeral server; on 2 busy cores that can pass 2 min
os.environ.setdefault("PREFECT_SERVER_EPHEMERAL_STARTUP_TIMEOUT_SECONDS", "300")

REPO = Path(__file__).resolve().parents[1]
SAMPLE = REPO / "districts" / "sample"
ARTIFACTS = REPO / "tests" / "artifacts"

# The report pages' run-folder fixtures, as a plugin: a second conftest.py would be a second module named
# `conftest`, and the tests' `from conftest import ...` would read whichever pytest loaded last.
pytest_plugins = ("report_pages.report_runs",)


@pytest.fixture(scope="session")
def prefect_harness():
    """One Prefect test server for the whole session (it costs ~15 s to start)."""
    from prefect.testing.utilities import prefect_test_harness
    with prefect_test_harness(server_startup_timeout=120):
        yield


# What each cheap setting saves, in CPU seconds of one nightly on these 2 cores: a week of history
# instead of 30 days (forecast 40 -> 20, load 5 -> 1.5), ten minutes of each period's design hour
# driven by the policy instead of sixty (rollouts ~200 -> ~35 for three periods), no refinement,
# half an hour validated at P50 only. Every stage still runs its production code.
QUICK_PLANNING = ('[planning]\nvalidation_span = ["07:00", "07:30"]\ndemand_levels = ["p50"]\n'
                  'rollout_minutes = 10\n')


def quick_district(dst: Path, ignore: tuple[str, ...] = (), boundaries: tuple[str, ...] = ("12:00",)) -> Path:
    """A copy of the sample district for tests of kills, resumes and serving, where the plan's
    quality is not what they check (the approval tests check plans on a fixed run folder);
    `boundaries` are the engineer's period boundaries (("00:00",): the day is one period)."""
    shutil.copytree(SAMPLE, dst, ignore=shutil.ignore_patterns(*ignore))
    cfg = dst / "district.toml"
    periods = ", ".join(f'"{b}"' for b in boundaries)
    text = cfg.read_text().replace("[planning]\n", f"{QUICK_PLANNING}period_boundaries = [{periods}]\n")
    text = text.replace("refine_budget_runs = 18", "refine_budget_runs = 0")
    cfg.write_text(text.replace("history_days = 30", "history_days = 7"))
    assert "refine_budget_runs = 0" in cfg.read_text() and "history_days = 7" in cfg.read_text()
    return dst


@pytest.fixture
def district_copy(tmp_path) -> Path:
    """A writable copy of the bundled sample district."""
    dst = tmp_path / "district"
    shutil.copytree(SAMPLE, dst)
    return dst


# The files that run whole nightlies, SUMO days or a model, slowest first: with
# `--no-loadscope-reorder` (the Makefile's) xdist hands out files in collection order, so these
# start at once and the two workers finish together instead of one running the last nightly alone.
# The files that load torch into their worker go last: a forecast trained in a process that holds
# torch's OpenMP runtime took over 20 min instead of ~1 (see flows/nightly.py).
FIRST = ("flows/test_nightly_any_signal.py", "flows/test_resume.py", "flows/test_serve.py", "flows/test_kill.py",
         "planner/test_plan_cli.py",
         "flows/test_one_server.py", "pipeline/test_simulation.py", "planner/test_plan_candidates.py",
         "flows/test_user_errors_in_flow.py", "flows/test_nightly_detectors.py", "flows/test_dask_runner.py",
         "flows/test_dask_worker_dies.py",
         "flows/test_incident_flow.py", "report_pages/test_report_browser.py", "planner/test_incident_scenario.py")
# A worker takes its next file while its current one still runs, so the LLM nightly's worker also
# gets the file after it: the short SmolLM2 rollout, not the vLLM tests.
LAST = ("flows/test_nightly_llm.py", "planner/test_rollout_llm.py", "planner/test_policy_llm.py",
        "flows/test_incident.py")


def _schedule_rank(item: pytest.Item) -> tuple[int, int]:
    rel = item.path.relative_to(REPO / "tests").as_posix()
    if rel in FIRST:
        return 0, FIRST.index(rel)
    if rel in LAST:
        return 2, LAST.index(rel)
    return 1, 0


def pytest_collection_modifyitems(session, config, items):
    """The slow files first, torch's last; a stable sort keeps each file's tests in their order."""
    items.sort(key=_schedule_rank)


def pytest_sessionfinish(session, exitstatus):
    shutil.rmtree(_PREFECT_HOME, ignore_errors=True)


@pytest.fixture(scope="session")
def sample_network():
    """The bundled district's network model, read once."""
    from pipeline.network import load_network
    return load_network(SAMPLE / "network.net.xml")


def random_routes(out_dir: Path, end_s: int, period_s: float, seed: int) -> Path:
    """A small random demand over the sample district (randomTrips.py with a fixed seed)."""
    from pipeline.sumo import run_tool
    out = out_dir / "demand.rou.xml"
    run_tool("randomTrips.py", ["-n", str(SAMPLE / "network.net.xml"), "-r", str(out),
                                "-o", str(out_dir / "trips.xml"), "-b", "0", "-e", str(end_s),
                                "-p", str(period_s), "--fringe-factor", "max", "--validate",
                                "--seed", str(seed)])
    return out


def t_junction(d: Path) -> Path:
    """A signalised T-junction "C" (legs west, east and south, two lanes each way) whose program gives each
    incoming road a phase of its own (netconvert's `incoming` layout): three phases, no four-leg cross."""
    from pipeline.sumo import run_binary
    (d / "t.nod.xml").write_text(
        '<nodes><node id="C" x="0" y="0" type="traffic_light"/><node id="W" x="-250" y="0"/>'
        '<node id="E" x="250" y="0"/><node id="S" x="0" y="-250"/></nodes>')
    edges = "".join(f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="2" speed="13.9"/>'
                    for a, b in (("W", "C"), ("C", "W"), ("E", "C"), ("C", "E"), ("S", "C"), ("C", "S")))
    (d / "t.edg.xml").write_text(f"<edges>{edges}</edges>")
    net = d / "t.net.xml"
    run_binary("netconvert", ["-n", str(d / "t.nod.xml"), "-e", str(d / "t.edg.xml"), "--tls.layout", "incoming",
                              "--no-turnarounds", "true", "-o", str(net)])
    return net


def _tool(name: str):
    """A script of `tools/`, loaded as a module: the tools are run by path, not installed."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(name, Path(__file__).resolve().parents[1] / "tools" / f"{name}.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module   # a dataclass of the tool looks its module up while it is made
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def random_scenario():
    return _tool("random_scenario")


@pytest.fixture(scope="module")
def resco_scenarios():
    return _tool("resco_scenarios")


@pytest.fixture(scope="module")
def scenario_district():
    return _tool("scenario_district")
