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


#: The dtype of each column of ``examples/sweeps/path4-forms.sweep.toml``'s
#: table: every kind of column a sweep has (a named option, an integer and a
#: float axis, float totals, counts, a boolean, a general-sum point's
#: defender totals, report steps).
FORMS_DTYPES = {
    "case": np.int64,
    "point": np.int64,
    "state": np.int64,
    "model.attacker_ties": object,
    "attacker.horizon": np.int64,
    "defender.cost_weight": np.float64,
    "total_applied_utility": np.float64,
    "final_z": np.float64,
    "clusters_by_links": np.int64,
    "clusters_by_state": np.int64,
    "consensus": np.bool_,
    "normal_attacks": np.int64,
    "strong_attacks": np.int64,
    "recoveries": np.int64,
    "nodes": np.int64,
    "total_defender_utility": np.float64,
    **{
        f"{what}_to_{k}": dtype
        for k in (9, 19)
        for what, dtype in (
            ("strong", np.int64),
            ("normal", np.int64),
            ("recovered", np.int64),
            ("utility", np.float64),
            ("defender_utility", np.float64),
        )
    },
}


def cell(dtype: Any, text: str) -> Any:
    """The value of a cases.csv cell as a column of ``dtype`` holds it."""
    if dtype is np.int64:
        return int(text)
    if dtype is np.float64:
        return float(text)
    if dtype is np.bool_:
        assert text in ("0", "1"), text
        return text == "1"
    return text


def test_every_column_kind_of_a_sweep_is_the_clis_value_for_value(run_cli: Any, tmp_path: Path, at_root: Path) -> None:
    sweep = "examples/sweeps/path4-forms.sweep.toml"
    done = run_cli("sweep", sweep, "--out", tmp_path / "cli")
    assert done.returncode == 0, done.stderr
    rows = read_csv(tmp_path / "cli" / "cases.csv")
    for table in (rhgame.sweep(sweep), _without_pandas(lambda: rhgame.sweep(sweep))):
        assert list(table) == list(rows[0].keys()) == list(FORMS_DTYPES)
        for column, dtype in FORMS_DTYPES.items():
            values = np.asarray(table[column])
            if dtype is object:
                assert values.dtype.kind in "OU" or str(values.dtype) == "str", (column, values.dtype)
            else:
                assert values.dtype == dtype, (column, values.dtype)
            # Floats compare exactly: the CSV holds shortest round-trip decimals.
            assert values.tolist() == [cell(dtype, row[column]) for row in rows], column
    # Utilities are reals, not truncated to whole numbers.
    defender = np.asarray(rhgame.sweep(sweep)["total_defender_utility"])
    assert np.any(defender != np.round(defender))


def _without_pandas(call: Any) -> Any:
    import sys

    saved = sys.modules.get("pandas")
    sys.modules["pandas"] = None  # type: ignore[assignment]
    try:
        return call()
    finally:
        if saved is None:
            del sys.modules["pandas"]
        else:
            sys.modules["pandas"] = saved


def test_the_steps_table_has_the_header_of_steps_csv(run_cli: Any, tmp_path: Path) -> None:
    path4 = rhgame.Scenario.from_toml(ROOT / "examples" / "path4.toml")
    general = path4.replace(**{"defender.cost_weight": 0.5})
    for name, scenario in (("zero-sum", path4), ("general-sum", general)):
        file = tmp_path / f"{name}.toml"
        file.write_text(scenario.to_toml())
        done = run_cli("run", file, "--out", tmp_path / name)
        assert done.returncode == 0, done.stderr
        header = (tmp_path / name / "steps.csv").read_text().splitlines()[0].split(",")
        steps = rhgame.run(file).steps
        assert list(steps.columns) == header, name
        assert ("defender_utility" in header) == (name == "general-sum")
        for column in header:
            kind = steps[column].dtype
            if column in EDGE_SETS:
                assert kind == object or str(kind) == "str", (column, kind)
            elif column in INTEGERS:
                assert kind == np.int64, (column, kind)
            else:
                assert kind == np.float64, (column, kind)
