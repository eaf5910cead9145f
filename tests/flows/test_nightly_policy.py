"""The nightly's policy settings are checked before the run starts: one line naming the setting."""

from __future__ import annotations

import pytest

from flows.cli import main


def _configure(district, **settings) -> None:
    cfg = district / "district.toml"
    lines = "".join(f"{k} = {v!r}\n".replace("'", '"') for k, v in settings.items())
    cfg.write_text(cfg.read_text().replace('policy = "max-pressure"', "")
                   .replace("[planning]\n", "[planning]\n" + lines))


@pytest.mark.parametrize("settings, fragment", [
    ({"policy": "llm", "backend": "transformers", "model": "models/none"}, "models/none: model not found"),
    ({"policy": "llm"}, 'policy = "llm" needs backend, one of transformers, vllm, openai'),
    ({"policy": "llm", "backend": "vllm"}, "backend = 'vllm' needs model"),
    ({"policy": "genius"}, "policy = \"genius\": input should be 'max-pressure', 'fixed-time' or 'llm'"),
    ({"policy": "llm", "backend": "openai", "rollout_minutes": 0},
     "rollout_minutes = 0: input should be greater than or equal to 1"),
])
def test_bad_policy_settings_stop_the_nightly_in_one_line(capsys, district_copy, tmp_path, settings, fragment):
    _configure(district_copy, **settings)
    assert main(["nightly", "--district", str(district_copy), "--out", str(tmp_path / "runs")]) == 2
    err = capsys.readouterr().err
    assert fragment in err and "district.toml: [planning]" in err and len(err.strip().splitlines()) == 1, err
    assert not (tmp_path / "runs").exists()          # stopped before any run folder


def test_a_relative_model_path_is_read_from_the_district_folder(district_copy):
    from dataclasses import replace

    from flows.nightly import policy_model
    from pipeline.district import load_district
    (district_copy / "models" / "m").mkdir(parents=True)
    _configure(district_copy, policy="llm", backend="transformers", model="models/m")
    district = load_district(district_copy)
    assert policy_model(district) == str((district_copy / "models" / "m").resolve())
    served = replace(district, planning=replace(district.planning, backend="openai"))
    assert policy_model(served) == "models/m"            # for openai it is the served model's name
