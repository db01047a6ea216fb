"""``Run.figure``: the charts of ``rhgame run`` from Python, byte for byte
the command line's files (SVG typeset, PNG at a resolution, PDF), and clear
refusals of bad arguments."""

from __future__ import annotations

import struct
import subprocess
from pathlib import Path

import pytest

import rhgame

from conftest import ROOT


@pytest.fixture(scope="module")
def path4() -> rhgame.Run:
    return rhgame.run(str(ROOT / "examples" / "path4.toml"))


def _png_size_and_density(png: bytes):
    """(width, height, pixels per metre of the pHYs chunk)."""
    width, height = struct.unpack(">II", png[16:24])
    at, density = 8, None
    while at + 8 <= len(png):
        (length,) = struct.unpack(">I", png[at : at + 4])
        if png[at + 4 : at + 8] == b"pHYs":
            (density,) = struct.unpack(">I", png[at + 8 : at + 12])
        at += 12 + length
    return width, height, density


def test_figures_are_the_command_lines_files(cli: Path, tmp_path: Path, path4: rhgame.Run) -> None:
    out = tmp_path / "run"
    subprocess.run(
        [str(cli), "run", "examples/path4.toml", "--out", str(out), "--png", "--dpi", "200", "--pdf"]
        + ["--size", "1100x650", "--title", "a path of four"],
        cwd=ROOT,
        check=True,
        capture_output=True,
    )
    for kind in ("states", "edges", "network"):
        for ext in ("svg", "png", "pdf"):
            target = tmp_path / f"{kind}.{ext}"
            assert path4.figure(kind, target, size=(1100, 650), dpi=200, title="a path of four") is None
            assert target.read_bytes() == (out / f"{kind}.{ext}").read_bytes(), f"{kind}.{ext}"
    png = (tmp_path / "states.png").read_bytes()
    assert _png_size_and_density(png) == (2292, 1354, 7874)


def test_figures_are_typeset_and_returned_as_bytes(path4: rhgame.Run) -> None:
    svg = path4.figure("states").decode()
    assert "agent state x<tspan" in svg
    assert "(4 agents, 3 edges, h = 2, T = 1, K = 20)" in svg
    pdf = path4.figure("network", format="pdf", steps=[0, 19])
    assert pdf.startswith(b"%PDF-") and pdf.rstrip().endswith(b"%%EOF")
    assert pdf == path4.figure("network", format="pdf", steps=[0, 19])
    assert path4.figure("edges", format="png")[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_figure_arguments_are_refused(path4: rhgame.Run, tmp_path: Path) -> None:
    cases = [
        (dict(kind="graph"), r"kind: `graph` is not one of states, edges, network, beliefs"),
        (dict(kind="beliefs"), r"kind: `beliefs` needs a scenario with private types"),
        (dict(kind="states", format="jpg"), r"format: `jpg` is not one of svg, png, pdf"),
        (dict(kind="states", size=(100, 600)), r"size: a chart of 100x600 pixels cannot be drawn"),
        (dict(kind="states", format="png", dpi=5), r"dpi: .* at 5 dpi cannot be drawn; use 10 to 1200 dpi"),
        (dict(kind="network", steps=[0, 20]), r"steps: step 20 is not in the run, whose steps are 0 to 19"),
    ]
    for kwargs, message in cases:
        with pytest.raises(ValueError, match=message):
            path4.figure(**kwargs)
    target = tmp_path / "states.jpg"
    with pytest.raises(ValueError, match=r"must end in .svg, .png or .pdf"):
        path4.figure("states", target)
    assert not target.exists()


def test_a_long_exact_search_is_announced_before_it_runs() -> None:
    """k5 over 6 steps: the preflight estimates some 4e7 nodes, and
    ``rhgame.run`` raises a ``SolverWarning`` naming the bounded solver
    while the first game is still being searched (the progress callback
    then stops the run)."""
    import warnings

    k5 = rhgame.Scenario.from_toml(str(ROOT / "bench" / "k5.toml")).replace(**{"game.horizon": 6})

    class Seen(Exception):
        pass

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")

        def stop_once_warned(p: dict) -> None:
            if any(issubclass(w.category, rhgame.SolverWarning) for w in caught):
                raise Seen
            assert p["seconds"] < 60, "no warning within a minute"

        with pytest.raises(Seen):
            rhgame.run(k5, progress=stop_once_warned)
    remarks = [str(w.message) for w in caught if issubclass(w.category, rhgame.SolverWarning)]
    assert len(remarks) == 1, remarks
    assert "the exact search needs about" in remarks[0] and 'consider solver = "bounded"' in remarks[0], remarks[0]
    assert remarks[0].startswith(str(ROOT / "bench" / "k5.toml")), remarks[0]
