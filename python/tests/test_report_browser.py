"""The HTML report (``rhgame run --report``) in a real browser: Debian's
Chromium, driven headless by Playwright, never a browser Playwright
downloads. For several steps k, after the step control moves, every drawn
edge has the status of steps.csv row k and every agent the colour of
x_i[k]; the page logs no console error and its screenshot is not blank.

The tests need ``playwright`` (PyPI) and a Chromium at ``$RHGAME_CHROMIUM``
(default ``/usr/bin/chromium``); without them they are skipped, unless
``RHGAME_BROWSER_TESTS=1`` (as in ``.ci/run``), which makes a missing
browser a failure."""

from __future__ import annotations

import csv
import json
import os
import struct
import zlib
from pathlib import Path
from typing import Any, Dict, Iterator, List, Set, Tuple

import pytest

CHROMIUM = Path(os.environ.get("RHGAME_CHROMIUM", "/usr/bin/chromium"))
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


def _browser_or_skip() -> Any:
    required = os.environ.get("RHGAME_BROWSER_TESTS") == "1"
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        if required:
            raise
        pytest.skip("playwright is not installed")
    if not CHROMIUM.exists():
        if required:
            pytest.fail(f"no Chromium at {CHROMIUM}")
        pytest.skip(f"no Chromium at {CHROMIUM}")
    return sync_playwright


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    sync_playwright = _browser_or_skip()
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=str(CHROMIUM), args=FLAGS)
        yield b
        b.close()


def _edges(cell: str) -> Set[str]:
    return set(cell.split())


def _steps(path: Path) -> List[Dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _expected(row: Dict[str, str], edge: str) -> str:
    if edge in _edges(row["strong"]):
        return "strong"
    if edge in _edges(row["recovered"]):
        return "recovered"
    if edge in _edges(row["normal"]):
        return "normal"
    return "up"


def _rgb(colour: str) -> Tuple[float, float, float]:
    """`rgb(r, g, b)` or `#rrggbb` as three numbers."""
    colour = colour.strip()
    if colour.startswith("#") and len(colour) == 7:
        return tuple(int(colour[i : i + 2], 16) for i in (1, 3, 5))  # type: ignore[return-value]
    inner = colour[colour.index("(") + 1 : colour.index(")")]
    r, g, b = (float(v) for v in inner.split(",")[:3])
    return (r, g, b)


def _png_distinct_rows(png: bytes) -> int:
    """How many distinct pixel rows a PNG screenshot has (1: blank)."""
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width, bpp = 8, b"", 0, 4
    while pos < len(png):
        (length,) = struct.unpack(">I", png[pos : pos + 4])
        kind = png[pos + 4 : pos + 8]
        data = png[pos + 8 : pos + 8 + length]
        if kind == b"IHDR":
            width = struct.unpack(">I", data[:4])[0]
            bpp = {2: 3, 6: 4}[data[9]]
        elif kind == b"IDAT":
            idat += data
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = 1 + width * bpp
    # Filter bytes differ between equal rows; undo only the trivial case by
    # comparing the rows' filtered bytes together with their filter type.
    return len({raw[i : i + stride] for i in range(0, len(raw), stride)})


@pytest.fixture(scope="module", params=["examples/path4.toml", "examples/gap.toml"])
def report(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory, cli: Path) -> Path:
    """A run with every edge status (path4: strong, normal, recovered) and
    one with strong attacks only (gap), each with --report."""
    import subprocess

    out = tmp_path_factory.mktemp("report")
    root = Path(__file__).resolve().parents[2]
    done = subprocess.run(
        [str(cli), "run", request.param, "--out", str(out), "--report", "--quiet"],
        cwd=root,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr
    return out


def test_the_step_control_shows_each_steps_edges_and_states(browser: Any, report: Path) -> None:
    steps = _steps(report / "steps.csv")
    with open(report / "trajectory.csv", newline="") as f:
        trajectory = list(csv.DictReader(f))
    summary = json.loads((report / "summary.json").read_text())
    page = browser.new_page()
    errors: List[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto((report / "report.html").as_uri())
    drawn = page.eval_on_selector_all("[data-edge]", "els => els.map(e => e.getAttribute('data-edge'))")
    assert len(drawn) == len(set(drawn)) == summary["m"], drawn
    seen: Set[str] = set()
    for k in range(len(steps)):
        page.fill("#step", str(k))
        statuses = page.eval_on_selector_all(
            "[data-edge]", "els => els.map(e => [e.getAttribute('data-edge'), e.getAttribute('data-status')])"
        )
        for edge, status in statuses:
            assert status == _expected(steps[k], edge), (k, edge, status, steps[k])
            seen.add(status)
        agents = page.eval_on_selector_all(
            "[data-agent]",
            "els => els.map(e => [e.getAttribute('data-agent'), getComputedStyle(e).fill, e.getAttribute('data-x')])",
        )
        assert len(agents) == summary["n"]
        x = {str(i): float(v) for i, v in enumerate(list(trajectory[k].values())[1:], start=1)}
        for agent, _fill, shown in agents:
            assert abs(float(shown) - x[agent]) <= 1e-9 * max(1.0, abs(x[agent])), (k, agent, shown, x[agent])
        # The colours follow x[k]: along the scale from the lowest agent's
        # colour to the highest's, the agents sorted by state never go back.
        ordered = sorted(agents, key=lambda a: x[a[0]])
        low, high = _rgb(ordered[0][1]), _rgb(ordered[-1][1])
        direction = [h - l for h, l in zip(high, low)]
        along = [sum(d * (c - l) for d, c, l in zip(direction, _rgb(a[1]), low)) for a in ordered]
        assert all(b >= a - 1e-6 for a, b in zip(along, along[1:])), (k, ordered)
        if x[ordered[-1][0]] - x[ordered[0][0]] > 1e-6:
            assert direction != [0.0, 0.0, 0.0], "agents far apart in state share a colour"
    assert "up" in seen and "strong" in seen, seen
    if summary["actions"]["recovered"] and summary["actions"]["normal"] > summary["actions"]["recovered"]:
        assert {"normal", "recovered"} <= seen, seen
    assert _png_distinct_rows(page.screenshot()) > 10, "the screenshot is blank"
    assert errors == [], errors
    page.close()
