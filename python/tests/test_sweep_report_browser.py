"""The HTML report of a sweep (``rhgame report SWEEP_DIR``) in a real
browser, as test_report_browser.py opens the report of a run (the same
Chromium, the same skip rules): a two-axis sweep with the case reports of
its first cases. The page logs no console error; its heatmap has a cell per
grid point whose data-value is aggregate.csv's mean, and hovering a cell
shows that mean; with no second axis it draws points with the means of the
grid points at the fixed value of the other axis; and a case report is
linked and opens."""

from __future__ import annotations

import csv
import subprocess
from pathlib import Path
from typing import Any, Dict, List

import pytest

from test_report_browser import _png_distinct_rows, browser  # noqa: F401 (a fixture)

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory: pytest.TempPathFactory, cli: Path) -> Path:
    """A 3 x 2 sweep of path4 (game.a against attacker.rho, game.b derived),
    3 initial states per point, with the reports of each point's first case."""
    work = tmp_path_factory.mktemp("sweep")
    sweep = work / "two.sweep.toml"
    sweep.write_text(
        f'base = "{(ROOT / "examples" / "path4.toml").as_posix()}"\n'
        "[axes]\n"
        '"game.a" = [0.0, 0.5, 1.0]\n'
        '"attacker.rho" = [1.0, 2.5]\n'
        "[derive]\n"
        '"game.b" = "1 - game.a"\n'
        "[initial_states]\ncount = 3\nlow = -1.0\nhigh = 1.0\nseed = 11\n"
    )
    out = work / "out"
    for args in (
        ["sweep", str(sweep), "--out", str(out), "--quiet", "--case-reports", "first"],
        ["report", str(out)],
    ):
        done = subprocess.run([str(cli), *args], cwd=work, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
    return out


def _aggregate(dir: Path) -> List[Dict[str, str]]:
    with open(dir / "aggregate.csv", newline="") as f:
        return list(csv.DictReader(f))


def _open(browser: Any, path: Path) -> Any:
    page = browser.new_page()
    errors: List[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(path.as_uri())
    return page, errors


def _values(page: Any, selector: str) -> Dict[str, float]:
    pairs = page.eval_on_selector_all(
        selector, "els => els.map(e => [e.getAttribute('data-point'), e.getAttribute('data-value')])"
    )
    assert len(pairs) == len({p for p, _ in pairs}), pairs
    return {p: float(v) for p, v in pairs}


def test_the_sweep_page_shows_the_aggregate_and_links_the_cases(browser: Any, sweep_dir: Path) -> None:
    rows = _aggregate(sweep_dir)
    mean = {r["point"]: float(r["total_applied_utility_mean"]) for r in rows}
    page, errors = _open(browser, sweep_dir / "report.html")
    assert page.eval_on_selector("#column", "s => s.value") == "total_applied_utility"
    assert page.eval_on_selector("#x", "s => s.value") == "game.a"
    assert page.eval_on_selector("#x2", "s => s.value") == "attacker.rho"
    # The heatmap: one cell per grid point, each with its mean.
    assert _values(page, "rect.cell") == mean
    assert _png_distinct_rows(page.screenshot()) > 10, "the screenshot is blank"

    # Hovering a cell shows its mean (and the rest of its row).
    row = rows[-1]
    page.hover(f'rect.cell[data-point="{row["point"]}"]')
    assert page.is_visible("#tooltip")
    text = page.inner_text("#tooltip")
    lines = text.splitlines()
    shown = [line.split(" ", 1)[1] for line in lines if line.startswith("mean ")]
    assert [float(v) for v in shown] == [mean[row["point"]]], text
    assert f"cases {row['cases']}" in lines, text
    assert f"game.a = {row['game.a']}" in text and f"attacker.rho = {row['attacker.rho']}" in text, text

    # Another result column: the cells follow.
    page.select_option("#column", "final_z")
    assert _values(page, "rect.cell") == {r["point"]: float(r["final_z_mean"]) for r in rows}
    page.select_option("#column", "total_applied_utility")

    # No second axis: points along game.a, attacker.rho fixed at its first value.
    page.select_option("#x2", "")
    assert page.locator("rect.cell").count() == 0
    first_rho = rows[0]["attacker.rho"]
    assert page.eval_on_selector('[data-axis="attacker.rho"]', "s => s.value") == first_rho
    expected = {r["point"]: mean[r["point"]] for r in rows if r["attacker.rho"] == first_rho}
    assert _values(page, "circle.point") == expected
    other = rows[-1]["attacker.rho"]
    page.select_option('[data-axis="attacker.rho"]', other)
    assert _values(page, "circle.point") == {r["point"]: mean[r["point"]] for r in rows if r["attacker.rho"] == other}

    # The case reports: linked below the plot and from the points, and they open.
    hrefs = page.eval_on_selector_all("#case-links a", "els => els.map(a => a.getAttribute('href'))")
    assert hrefs, "no case report linked"
    assert all((sweep_dir / h).is_file() for h in hrefs), hrefs
    linked = page.eval_on_selector_all(
        "a.case-link circle.point", "els => els.map(e => e.getAttribute('data-point'))"
    )
    assert linked and set(linked) <= set(expected) | {r["point"] for r in rows}, linked
    with page.expect_navigation():
        page.click("#case-links a")
    assert page.url.endswith(hrefs[0]), page.url
    assert page.locator("#step").count() == 1, "the case's run report has its step control"
    assert page.locator("[data-edge]").count() > 0
    assert errors == [], errors
    page.close()
