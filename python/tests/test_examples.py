"""The scripts of python/examples run, write their figures, and print and
save the library's numbers."""

from __future__ import annotations

import csv
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import rhgame

from conftest import ROOT

EXAMPLES = ROOT / "python" / "examples"

pytest.importorskip("matplotlib")
pytest.importorskip("pandas")


def run_example(name: str, out: Path) -> str:
    env = {**os.environ, "MPLBACKEND": "Agg"}
    done = subprocess.run(
        [sys.executable, str(EXAMPLES / name), str(out)], capture_output=True, text=True, env=env, cwd=out
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


def drawn_image(path: Path) -> np.ndarray:
    import matplotlib.image

    image = matplotlib.image.imread(path)
    assert image.ndim == 3 and image.shape[0] > 200 and image.shape[1] > 200
    # Not a blank canvas: many distinct colours.
    assert len(np.unique(image.reshape(-1, image.shape[2]), axis=0)) > 20
    return image


def test_every_example_is_tested() -> None:
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == ["networkx_graph.py", "run_and_plot.py", "sweep_heatmap.py"]


def test_run_and_plot(tmp_path: Path) -> None:
    printed = run_example("run_and_plot.py", tmp_path)
    result = rhgame.run(ROOT / "examples" / "path4.toml")
    assert f"total applied utility {result.summary['total_applied_utility']}" in printed
    assert f"clusters by links {result.clusters.by_links}" in printed
    drawn_image(tmp_path / "path4.png")


def test_networkx_graph(tmp_path: Path) -> None:
    pytest.importorskip("networkx")
    printed = run_example("networkx_graph.py", tmp_path)
    assert "lambda = 3 " in printed  # the Petersen graph is 3-edge-connected
    assert "clusters by links: [[" in printed
    drawn_image(tmp_path / "petersen.png")


def test_sweep_heatmap(tmp_path: Path) -> None:
    printed = run_example("sweep_heatmap.py", tmp_path)
    assert printed.startswith("1540 cases;")
    with open(tmp_path / "budgets-cases.csv", newline="") as f:
        header, *rows = list(csv.reader(f))
    cases = rhgame.sweep(ROOT / "examples" / "sweeps" / "path4-budgets.sweep.toml")
    assert header == list(cases.columns)
    # pandas writes the boolean column consensus as True/False.
    number = {"True": "1", "False": "0"}
    written = np.array([[number.get(v, v) for v in row] for row in rows], dtype=float)
    assert np.array_equal(written, cases.to_numpy(dtype=float))
    assert {row[header.index("consensus")] for row in rows} == {"True", "False"}
    drawn_image(tmp_path / "budgets-heatmap.png")
