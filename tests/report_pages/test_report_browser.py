"""The report in real headless Chromium: charts draw, nothing leaves the file, injected text stays text.

Playwright drives the system Chromium (`apt-get install chromium`); it never downloads a browser.
"""

from __future__ import annotations

import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest

from approval import gate
from reports.render import render_report

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"]
INJECTION = '<script>alert("x")</script><img src=x onerror=alert(1)>'

pytestmark = pytest.mark.slow
playwright = pytest.importorskip("playwright.sync_api")


class Page:
    """A page opened on a file, with everything it logged, requested and popped up."""

    def __init__(self, page) -> None:
        self.page = page
        self.console: list[str] = []
        self.errors: list[str] = []
        self.requests: list[str] = []
        self.dialogs: list[str] = []
        page.on("console", lambda m: self.console.append(f"{m.type}: {m.text}"))
        page.on("pageerror", lambda e: self.errors.append(str(e)))
        page.on("request", lambda r: self.requests.append(r.url))
        page.on("dialog", lambda d: (self.dialogs.append(d.message), d.dismiss()))

    def open(self, path: Path) -> None:
        self.page.goto(path.resolve().as_uri(), wait_until="load")


@pytest.fixture(scope="module")
def browser(tmp_path_factory: pytest.TempPathFactory) -> Iterator:
    if not Path(CHROMIUM).exists():
        pytest.skip("Chromium is not installed (apt-get install chromium)")
    with playwright.sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            str(tmp_path_factory.mktemp("chromium-profile")), executable_path=CHROMIUM, headless=True,
            args=FLAGS, viewport={"width": 1366, "height": 900}, offline=True)
        yield context
        context.close()


def _open(browser, path: Path) -> Page:
    page = Page(browser.new_page())
    page.open(path)
    return page


def test_report_draws_offline_and_first_screen_is_saved(browser, run_folder: Path) -> None:
    report = render_report(run_folder)
    page = _open(browser, report)
    page.page.wait_for_selector(".plotly-graph-div .main-svg", timeout=30_000)
    graphs = page.page.locator(".plotly-graph-div").count()
    assert graphs == 21            # a timeline per intersection, the district and each intersection's forecast
    assert page.page.locator(".plotly-graph-div .main-svg").count() >= graphs
    assert page.page.locator(".plotly-graph-div .barlayer .point").count() > 0   # timeline bars drawn
    assert page.page.locator(".plotly-graph-div .scatterlayer .trace").count() > 0  # forecast lines drawn
    assert page.console == [] and page.errors == []
    assert page.requests == [report.resolve().as_uri()], "the report must load nothing but itself"
    assert page.page.locator(".verdict .title").inner_text() == "Recommended"
    ARTIFACTS.mkdir(exist_ok=True)
    page.page.screenshot(path=str(ARTIFACTS / "report-first-screen.png"))
    assert (ARTIFACTS / "report-first-screen.png").stat().st_size > 10_000
    page.page.close()


def test_injected_reasoning_and_note_stay_text(browser, tmp_path: Path) -> None:
    from report_pages.report_runs import build_run

    run = build_run(tmp_path, reasoning=INJECTION, plan_note=INJECTION)
    render_report(run)
    gate.reject(run, "A. Reviewer", INJECTION)   # the recorded note shows in the re-rendered report
    report = render_report(run)
    page = _open(browser, report)
    page.page.wait_for_selector(".plotly-graph-div .main-svg", timeout=30_000)
    page.page.wait_for_timeout(300)     # let any (wrongly) injected handler fire
    assert page.dialogs == [] and page.console == [] and page.errors == []
    assert page.requests == [report.resolve().as_uri()], "an injected <img src=x> would request x"
    assert page.page.locator(".reasoning", has_text=INJECTION).count() >= 1
    assert page.page.locator(".note", has_text="Plan note: " + INJECTION).count() == 1
    assert page.page.locator(".verdict .status", has_text=INJECTION).count() == 1
    assert page.page.locator("img").count() == 0
    # the only scripts are plotly's own: its config and library once, then one per chart
    assert page.page.evaluate("document.scripts.length") == 2 + page.page.locator(".plotly-graph-div").count()
    page.page.close()


def test_the_printable_timing_sheet_matches_the_csv(browser, run_folder: Path) -> None:
    """Each signal's sheet in the report shows its CSV rows cell for cell; changed values are marked
    with the incumbent's; printed, each sheet starts a page."""
    import csv

    from pipeline import runfolder as rf
    from pipeline import timing_sheets as ts
    report = render_report(run_folder)
    page = _open(browser, report)
    folder = run_folder / rf.TIMING_SHEETS

    def rows(name: str) -> list[dict[str, str]]:
        with open(folder / name, newline="") as f:
            return list(csv.DictReader(f))

    sheets = page.page.locator("#timing-sheets .sheet")
    assert sheets.count() == 10
    sheet = page.page.locator('#timing-sheets .sheet[data-signal="C1"]')
    assert sheet.locator("h3").inner_text() == "Timing sheet: signal C1"
    phase_cells = sheet.locator("table.sheet-phases tbody tr").evaluate_all(
        "trs => trs.map(tr => [...tr.cells].map(td => td.innerText))")
    fields = [f for f in ts.PHASE_FIELDS if f != "signal"]
    assert phase_cells == [[r[f] for f in fields] for r in rows(ts.PHASES_CSV) if r["signal"] == "C1"]
    head = sheet.locator("table.sheet-patterns thead th").all_inner_texts()
    pattern_cells = sheet.locator("table.sheet-patterns tbody tr").evaluate_all(
        "trs => trs.map(tr => [...tr.cells].map(td => td.innerText))")
    mine = [r for r in rows(ts.PATTERNS_CSV) if r["signal"] == "C1"]
    assert "split_9" in head and "cycle_s" in head and "offset_reference" in head
    assert pattern_cells == [[r[f] for f in head] for r in mine]
    # every change against the incumbent is marked on its cell, with the incumbent's value
    marked = sheet.locator("table.sheet-patterns td.changed").evaluate_all(
        "tds => tds.map(td => [td.closest('tr').rowIndex - 1, td.cellIndex, td.dataset.was])")
    expected = [[k, head.index(m.split(" ")[0]), m.split(" ")[1]] for k, r in enumerate(mine)
                for m in r["changed_from_incumbent"].split("; ") if m and m.split(" ")[0] in head]
    assert sorted(marked) == sorted(expected) and expected
    after = sheet.locator("table.sheet-patterns td.changed").first.evaluate(
        "td => getComputedStyle(td, '::after').content")
    assert after.startswith('" (was ')
    schedule = sheet.locator("table.sheet-schedule tbody tr").evaluate_all(
        "trs => trs.map(tr => [...tr.cells].map(td => td.innerText))")
    assert schedule == [[r["day_type"], r["start"], r["pattern"]] for r in rows(ts.SCHEDULE_CSV) if r["signal"] == "C1"]
    page.page.emulate_media(media="print")
    assert sheet.evaluate("el => getComputedStyle(el).breakBefore") == "page"
    sheet.scroll_into_view_if_needed()
    ARTIFACTS.mkdir(exist_ok=True)
    sheet.screenshot(path=str(ARTIFACTS / "report-timing-sheet.png"))
    assert page.console == [] and page.errors == []
    page.page.close()
