"""The flows folder's module names leave the product's packages visible to a served flow run."""

from __future__ import annotations

import tomllib
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def test_no_flow_module_is_named_like_a_top_level_package():
    """A deployment loads its entrypoint by path (`flows/nightly.py:nightly`) and puts `flows/` on
    sys.path, so a `flows/approval.py` made `from approval import gate` import that file itself
    and every served nightly failed at its approval pause."""
    found = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]["find"]
    packages = {p.rstrip("*") for p in found["include"]}
    assert "approval" in packages and (REPO / "approval").is_dir()
    modules = {p.stem for p in (REPO / "flows").glob("*.py")} | {p.name for p in (REPO / "flows").iterdir()
                                                                 if p.is_dir()}
    assert not modules & packages, f"flows/ hides the packages {sorted(modules & packages)}"
