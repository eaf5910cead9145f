"""One checked district config: each mistake is one line naming the file and key, exit 2, in the
first seconds of `signalplan nightly`, before Prefect or any data is touched."""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path

import pydantic
import pytest

from flows.cli import main
from pipeline.district import PlanningSettings, load_district


def _edit(district: Path, old: str, new: str) -> Path:
    cfg = district / "district.toml"
    text = cfg.read_text()
    assert old in text
    cfg.write_text(text.replace(old, new, 1))
    return cfg


MISTAKES = [
    ("min_green_s = 7", 'min_green_s = "7"', '[signal] min_green_s = "7": expected a whole number'),
    ("min_cycle_s = 60", "min_cycle_s = 160", "min_cycle_s=160 is above max_cycle_s=150"),
    ("[planning]", "[planing]", "unknown section [planing] (did you mean [planning]?)"),
    ("delay_margin = 0.05", "delay_margin = 0.05\ndelay_marign = 0.1",
     "unknown key 'delay_marign' in [planning] (did you mean 'delay_margin'?)"),
    ('cron = "30 1 * * *"', 'cron = "30 25 * * *"', '[schedule] cron \'30 25 * * *\': not a cron expression'),
    ('policy = "max-pressure"', 'policy = "max-presure"', '[planning] policy = "max-presure": input should be'),
    ("seeds = [1, 2, 3]", "seeds = 1", "[planning] seeds = 1: expected a list, e.g. seeds = [1, 2]"),
    ("seeds = [1, 2, 3]", 'seeds = ["1"]', "[planning] seeds.0"),
    ("seeds = [1, 2, 3]", "seeds = []", "[planning] seeds = []: expected at least one SUMO seed"),
    ("seeds = [1, 2, 3]", "seeds = [1, 1]", "[planning] seeds = [1, 1]: each seed once"),
    ("seeds = [1, 2, 3]", "seeds = [1]", "[planning] seeds = [1]: one seed is one random draw"),
    ('timezone = "Asia/Shanghai"', 'timezone = "Asia/Shangai"', "timezone 'Asia/Shangai' is not an IANA zone"),
    ('policy = "max-pressure"', 'policy = "llm"', 'policy = "llm" needs backend'),
    ("[planning]", '[planning]\nserver = "localhost:8000"', "server 'localhost:8000': expected an http(s)://"),
    ("[schedule]", '[data]\noff_grid = "merge"\n\n[schedule]', "[data] off_grid = \"merge\": input should be"),
    ("[schedule]", "[data]\nmax_unusable_volume_share = 1.5\n\n[schedule]",
     "[data] max_unusable_volume_share = 1.5: input should be less than or equal to 1"),
]


@pytest.mark.parametrize("old, new, message", MISTAKES, ids=[m[2][:40] for m in MISTAKES])
def test_config_mistake_is_one_line_in_the_first_seconds(district_copy: Path, capsys, old: str, new: str,
                                                        message: str) -> None:
    cfg = _edit(district_copy, old, new)
    t0 = time.perf_counter()
    code = main(["nightly", "--district", str(district_copy), "--out", str(district_copy / "runs")])
    elapsed = time.perf_counter() - t0
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err, err
    assert str(cfg) in err and message in err, err
    assert elapsed < 10, f"{elapsed:.1f} s before the config was refused"
    assert not (district_copy / "runs").exists()


def test_the_sample_config_and_the_new_keys(district_copy: Path) -> None:
    d = load_district(district_copy)
    assert d.data.max_unusable_volume_share == 0.2 and d.data.off_grid == "refuse" and d.planning.server is None
    _edit(district_copy, "[schedule]", '[data]\noff_grid = "snap"\nmax_unusable_volume_share = 0\n\n[schedule]')
    _edit(district_copy, 'policy = "max-pressure"',
          'policy = "llm"\nbackend = "openai"\nmodel = "Traffic-R1"\nserver = "http://127.0.0.1:8000/v1"')
    d = load_district(district_copy)
    assert (d.data.off_grid, d.data.max_unusable_volume_share) == ("snap", 0.0)
    assert (d.planning.backend, d.planning.server) == ("openai", "http://127.0.0.1:8000/v1")


def test_settings_stay_typed_when_replaced() -> None:
    p = dataclasses.replace(PlanningSettings(), refine_budget_runs=0)
    assert p.refine_budget_runs == 0
    with pytest.raises(pydantic.ValidationError):
        dataclasses.replace(PlanningSettings(), seeds=1)


def test_seeds_default_to_three_and_one_needs_single_seed(district_copy: Path) -> None:
    """Paired seeds by default, the sample's three too; one only where single_seed = true allows it."""
    assert PlanningSettings().seeds == (1, 2, 3) and not PlanningSettings().single_seed
    d = load_district(district_copy)
    assert d.planning.seeds == (1, 2, 3) and not d.planning.single_seed
    _edit(district_copy, "seeds = [1, 2, 3]", "seeds = [4, 5]")
    assert load_district(district_copy).planning.seeds == (4, 5)
    _edit(district_copy, "seeds = [4, 5]", "seeds = [4]\nsingle_seed = true")
    assert load_district(district_copy).planning.single_seed
