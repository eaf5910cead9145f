"""The report's first screen says where the incumbent came from: the city's timing sheets (named
with their sha256), or the network's own program, which is not a timing the city gave."""

from __future__ import annotations

import html
import re
from pathlib import Path

import pytest

from pipeline import runfolder as rf
from reports.render import render_report

SHA = "5d1e" * 16


def _first_screen(run: Path, source: dict | None) -> str:
    """The text between the verdict and the first section: what an engineer sees on opening it."""
    inputs = rf.read_json(run / rf.INPUTS)
    if source is None:
        inputs.pop("incumbent_source", None)
    else:
        inputs["incumbent_source"] = source
    rf.write_json(run / rf.INPUTS, inputs)
    page = render_report(run).read_text()
    top = page[page.index('role="status"'):page.index('<section id="summary"')]
    return html.unescape(re.sub(r"<[^>]+>", " ", top))


def test_sheets_are_named_with_their_hash(run_folder: Path) -> None:
    text = _first_screen(run_folder, {"source": "timing-sheets", "file": "incumbent.add.xml",
                                      "sheets": "/districts/city/incumbent-sheets", "sheets_sha256": SHA})
    assert "built from the city's timing sheets in /districts/city/incumbent-sheets" in text
    assert f"sha256 {SHA}" in text and "not a timing the city gave" not in text


@pytest.mark.parametrize("source", [
    {"source": "network", "file": "incumbent.add.xml", "sheets": None, "sheets_sha256": None},
    {"source": "not recorded", "file": "incumbent.add.xml", "sheets": None, "sheets_sha256": None},
    None,
], ids=["network", "not-recorded", "old-run"])
def test_without_sheets_the_incumbent_is_not_the_citys(run_folder: Path, source: dict | None) -> None:
    text = _first_screen(run_folder, source)
    assert "Incumbent:" in text and "timing sheets in" not in text
    if source and source["source"] == "network":
        assert "is the network's own signal program, not a timing the city gave" in text
    else:
        assert "not known to be a timing the city gave" in text
