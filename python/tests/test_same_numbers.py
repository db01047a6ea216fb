"""Every shipped example scenario gives, through the Python API, the numbers
``rhgame run`` writes: every value of steps.csv and trajectory.csv, and the
whole summary.json except the solver's wall-clock seconds."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any, Dict, List

import numpy as np
import pytest

import rhgame

from conftest import ROOT, example_scenarios

EDGE_SETS = {"strong", "normal", "recovered"}
INTEGERS = {"k", "c", "groups"}


def read_csv(path: Path) -> List[Dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def without_seconds(summary: Dict[str, Any]) -> Dict[str, Any]:
    summary = json.loads(json.dumps(summary))
    del summary["solver"]["seconds"]
    return summary


def test_every_example_is_covered() -> None:
    examples = example_scenarios()
    assert "examples/path4.toml" in examples
    assert any(e.startswith("examples/paper/") for e in examples)
    assert not any(e.endswith(".sweep.toml") for e in examples)


@pytest.mark.parametrize("example", example_scenarios())
def test_example_matches_the_cli(example: str, run_cli: Any, tmp_path: Path, at_root: Path) -> None:
    out = tmp_path / "cli"
    done = run_cli("run", example, "--out", out, "--json")
    assert done.returncode == 0, done.stderr

    result = rhgame.run(rhgame.Scenario.from_toml(example))

    rows = read_csv(out / "steps.csv")
    steps = result.steps
    assert list(steps.columns) == list(rows[0].keys())
    assert len(steps) == len(rows)
    for column in steps.columns:
        ours = list(steps[column])
        theirs = [row[column] for row in rows]
        if column in EDGE_SETS:
            assert ours == theirs, column
        elif column in INTEGERS:
            assert ours == [int(v) for v in theirs], column
        else:
            # The CSV holds shortest round-trip decimals: equal as floats
            # means equal to the last bit.
            assert ours == [float(v) for v in theirs], column

    trajectory = read_csv(out / "trajectory.csv")
    expected = np.array([[float(row[f"x{i + 1}"]) for i in range(result.scenario.n)] for row in trajectory])
    assert result.trajectory.shape == (result.scenario.steps + 1, result.scenario.n)
    assert np.array_equal(result.trajectory, expected)

    summary = json.loads((out / "summary.json").read_text())
    assert json.loads(done.stdout) == summary
    assert without_seconds(result.summary) == without_seconds(summary)
    clusters = result.clusters
    assert (clusters.by_links, clusters.by_state, clusters.consensus) == (
        summary["clusters_by_links"],
        summary["clusters_by_state"],
        summary["consensus"],
    )


@pytest.mark.parametrize("example", ["examples/gap.toml", "examples/counterexamples/lem3.2-complete4.toml"])
def test_analysis_matches_the_cli(example: str, run_cli: Any, at_root: Path) -> None:
    for flags, check in (([], False), (["--check"], True)):
        done = run_cli("analyze", example, "--json", *flags)
        assert done.returncode == 0, done.stderr
        assert rhgame.analyze(example, check=check) == json.loads(done.stdout)


SWEEPS = ["examples/paper/gap.sweep.toml", "examples/paper/weights.sweep.toml"]

SMALL_SWEEP = """\
base = "{base}"
[axes]
"game.horizon" = [1, 2]
"attacker.rho" = {{ from = 2.0, to = 3.0, step = 0.5 }}
[derive]
"attacker.kappa" = "attacker.rho"
[initial_states]
count = 4
low = -1.0
high = 1.0
seed = 11
"""


def compare_cases(table: Any, cases_csv: Path) -> None:
    rows = read_csv(cases_csv)
    assert list(table.columns) == list(rows[0].keys())
    assert len(table) == len(rows)
    for column in table.columns:
        ours = list(table[column])
        theirs = [row[column] for row in rows]
        if isinstance(ours[0], str):
            assert ours == theirs, column
        else:
            assert ours == [float(v) for v in theirs], column


@pytest.mark.parametrize("sweep", SWEEPS)
def test_shipped_sweep_matches_the_cli(sweep: str, run_cli: Any, tmp_path: Path, at_root: Path) -> None:
    done = run_cli("sweep", sweep, "--out", tmp_path / "cli")
    assert done.returncode == 0, done.stderr
    compare_cases(rhgame.sweep(sweep), tmp_path / "cli" / "cases.csv")


def test_sweep_with_states_matches_the_cli_on_any_thread_count(run_cli: Any, tmp_path: Path) -> None:
    file = tmp_path / "small.sweep.toml"
    file.write_text(SMALL_SWEEP.format(base=(ROOT / "examples" / "path4.toml").as_posix()))
    done = run_cli("sweep", file, "--out", tmp_path / "cli", "--threads", "2")
    assert done.returncode == 0, done.stderr
    one = rhgame.sweep(file, threads=1)
    two = rhgame.sweep(file, threads=2)
    assert len(one) == 2 * 3 * 4
    assert one.equals(two)
    compare_cases(one, tmp_path / "cli" / "cases.csv")
