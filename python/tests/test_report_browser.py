"""The HTML report (``rhgame run --report``) in a real browser: Debian's
Chromium, driven headless by Playwright, never a browser Playwright
downloads. For each step k, after the step control moves, every drawn
edge has the status of steps.csv row k, every agent the colour of x_i[k]
on the viridis scale over the run's range of states, and the link
clusters drawn are the components of G^D_k; the page logs no console
error and its screenshot is not blank.

The tests need ``playwright`` (PyPI) and a Chromium at ``$RHGAME_CHROMIUM``
(default ``/usr/bin/chromium``); without them they are skipped, unless
``RHGAME_BROWSER_TESTS=1`` (as in ``.ci/run``), which makes a missing
browser a failure."""

from __future__ import annotations

import csv
import json
import math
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


# matplotlib's viridis at t = 0, 1/8, ..., 1, rounded to whole channels:
# the anchors rhgame's colour scale interpolates (VIRIDIS in
# crates/rhgame-plot/src/color.rs), written out once here so that the
# test does not take them from the page it checks.
VIRIDIS = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
]


def _agent_colour(x: float, lo: float, hi: float) -> Tuple[int, int, int]:
    """The colour of state x on the scale from lo to hi: viridis at
    t = (x - lo) / (hi - lo) clamped (1/2 when lo = hi), linear between
    the two anchors around t, channels rounded half up."""
    t = min(1.0, max(0.0, (x - lo) / (hi - lo))) if hi > lo else 0.5
    segments = len(VIRIDIS) - 1
    pos = t * segments
    base = min(math.floor(pos), segments - 1)
    frac = pos - base
    a, b = VIRIDIS[base], VIRIDIS[base + 1]
    return tuple(math.floor(p + (q - p) * frac + 0.5) for p, q in zip(a, b))  # type: ignore[return-value]


def _components(agents: int, edges: List[str]) -> Set[frozenset]:
    """The components of two or more agents of the graph on 1..agents
    with the edges `i-j`."""
    parent = list(range(agents + 1))

    def root(v: int) -> int:
        while parent[v] != v:
            v = parent[v]
        return v

    for edge in edges:
        i, j = (int(v) for v in edge.split("-"))
        parent[root(i)] = root(j)
    groups: Dict[int, Set[int]] = {}
    for v in range(1, agents + 1):
        groups.setdefault(root(v), set()).add(v)
    return {frozenset(g) for g in groups.values() if len(g) >= 2}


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
    drawn = page.eval_on_selector_all("#network [data-edge]", "els => els.map(e => e.getAttribute('data-edge'))")
    assert len(drawn) == len(set(drawn)) == summary["m"], drawn
    # The scale spans the run's states; the page's anchors are viridis'.
    states = [float(v) for row in trajectory for key, v in row.items() if key != "k"]
    finite = [v for v in states if math.isfinite(v)]
    lo, hi = min(finite), max(finite)
    data = json.loads(page.text_content("#report-data") or "{}")
    assert [tuple(a) for a in data["scale"]["anchors"]] == VIRIDIS
    assert (data["scale"]["min"], data["scale"]["max"]) == (lo, hi)
    seen: Set[str] = set()
    split = False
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
        for agent, fill, shown in agents:
            assert abs(float(shown) - x[agent]) <= 1e-9 * max(1.0, abs(x[agent])), (k, agent, shown, x[agent])
            assert _rgb(fill) == _agent_colour(x[agent], lo, hi), (k, agent, fill, x[agent], lo, hi)
        # The clusters drawn: the components of the graph of the edges of
        # row k that are neither normally (and not recovered) nor strongly
        # attacked.
        linked = [e for e in drawn if _expected(steps[k], e) in ("up", "recovered")]
        clusters = page.eval_on_selector_all(
            "#network .cluster", "els => els.map(e => e.getAttribute('data-agents'))"
        )
        shown_sets = [frozenset(int(a) for a in c.split()) for c in clusters]
        assert len(shown_sets) == len(set(shown_sets)), (k, clusters)
        assert set(shown_sets) == _components(summary["n"], linked), (k, clusters)
        split = split or len(shown_sets) > 1 or any(len(c) < summary["n"] for c in shown_sets)
    assert "up" in seen and "strong" in seen, seen
    assert split, "no step splits the network: the clusters were not put to the test"
    if summary["actions"]["recovered"] and summary["actions"]["normal"] > summary["actions"]["recovered"]:
        assert {"normal", "recovered"} <= seen, seen
    assert _png_distinct_rows(page.screenshot()) > 10, "the screenshot is blank"
    assert errors == [], errors
    page.close()
