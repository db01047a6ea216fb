"""The HTML report of a run from Python: ``Run._repr_html_()`` for Jupyter
and ``Run.report(path)``, the page ``rhgame run --report`` writes."""

from __future__ import annotations

import html
import re
from pathlib import Path
from typing import Any

import pytest

import rhgame

from conftest import ROOT


@pytest.mark.parametrize("example", ["examples/path4.toml", "examples/private-types.toml"])
def test_report_is_the_page_of_rhgame_run_report(example: str, run_cli: Any, tmp_path: Path, at_root: Path) -> None:
    done = run_cli("run", example, "--out", tmp_path / "cli", "--report", "--quiet")
    assert done.returncode == 0, done.stderr
    run = rhgame.run(example)
    run.report(tmp_path / "py.html")
    assert (tmp_path / "py.html").read_bytes() == (tmp_path / "cli" / "report.html").read_bytes()


def test_repr_html_holds_the_page_with_one_element_per_edge(at_root: Path) -> None:
    run = rhgame.run("examples/path4.toml")
    shown = run._repr_html_()
    assert shown.startswith("<iframe srcdoc='")
    assert 'id="step"' in shown
    edges = re.findall(r'<g class="edge" data-edge="(\d+)-(\d+)" data-status="(\w+)"', shown)
    assert [(int(i), int(j)) for i, j, _ in edges] == [tuple(e) for e in run.scenario.edges]
    assert {s for _, _, s in edges} <= {"up", "recovered", "normal", "strong"}
    # The attribute holds the page exactly: unescaped, it is report_html().
    srcdoc = shown[len("<iframe srcdoc='") : shown.index("' style=")]
    assert "'" not in srcdoc
    assert html.unescape(srcdoc) == run.report_html()


def test_report_of_a_scenario_from_text_shows_its_toml() -> None:
    text = (ROOT / "examples" / "path4.toml").read_text()
    run = rhgame.run(rhgame.Scenario.from_toml(text))
    page = run.report_html()
    assert page.count("data-edge=") == run.scenario.m
    shown = html.unescape(page.split('<pre id="scenario">')[1].split("</pre>")[0])
    assert rhgame.Scenario.from_toml(shown).to_dict() == run.scenario.to_dict()
