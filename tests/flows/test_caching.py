"""Stage cache keys: the same inputs and code hit the cache; new file content or new code miss it."""

from __future__ import annotations

from pathlib import Path

from flows import caching
from flows.caching import PACKAGES, FileContentInputs, source_version


def _key(**inputs) -> str:
    return FileContentInputs().compute_key(None, inputs, {})


def test_key_follows_file_content_not_its_path(tmp_path: Path):
    f = tmp_path / "routes.rou.xml"
    f.write_text("<routes/>")
    first = _key(routes=str(f), seed=1)
    assert _key(routes=str(f), seed=1) == first
    assert _key(routes=str(f), seed=2) != first
    f.write_text("<routes><route id='r' edges='a b'/></routes>")
    assert _key(routes=str(f), seed=1) != first


def test_key_changes_with_the_product_source(tmp_path: Path, monkeypatch):
    """An upgraded forecaster or planner never reuses the last version's stage outputs."""
    for pkg in PACKAGES:
        (tmp_path / pkg).mkdir()
        (tmp_path / pkg / "__init__.py").write_text("")
    (tmp_path / "forecasting" / "model.py").write_text("ROUNDS = 150\n")
    before = source_version(tmp_path)
    assert source_version(tmp_path) == before
    (tmp_path / "forecasting" / "model.py").write_text("ROUNDS = 120\n")
    after = source_version(tmp_path)
    assert after != before
    key = _key(seed=1)
    monkeypatch.setattr(caching, "CODE_VERSION", after)
    assert _key(seed=1) != key
