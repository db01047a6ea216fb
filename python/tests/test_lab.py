"""``rhgame.reproduce`` and ``rhgame.bench`` run the code of ``rhgame
reproduce`` and ``rhgame bench``: the same files byte for byte (the run
times of the report aside), the same verdicts and the same messages."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Dict

import pytest

import rhgame

#: Lines of REPRODUCTION.md that hold run times: "This quick run took 0.8 s
#: on 2 threads." and the per-experiment rows "| gap | 28 | 0.8 |".
TIMES = re.compile(r"^This \w+ run took [0-9.]+ s on |^\| [a-z]+ \| [0-9]+ \| [0-9.]+ \|$")


def files(root: Path) -> Dict[str, bytes]:
    """Every file below ``root``: relative path -> bytes, the run times of
    REPRODUCTION.md left out."""
    out = {}
    for path in sorted(root.rglob("*")):
        if path.is_file():
            data = path.read_bytes()
            if path.name == "REPRODUCTION.md":
                lines = data.decode().splitlines(keepends=True)
                data = "".join(line for line in lines if not TIMES.search(line)).encode()
            out[path.relative_to(root).as_posix()] = data
    return out


def test_reproduce_writes_the_files_of_the_command_line(run_cli: Any, tmp_path: Path) -> None:
    cli, py = tmp_path / "cli", tmp_path / "py"
    done = run_cli("reproduce", "gap", "--quick", "--quiet", "--out", cli)
    assert done.returncode == 0, done.stderr

    result = rhgame.reproduce("gap", quick=True, out=py)

    theirs, ours = files(cli), files(py)
    assert sorted(ours) == sorted(theirs)
    assert "gap/table.csv" in ours and "gap/states-r1.4.png" in ours
    for name, data in theirs.items():
        assert ours[name] == data, name
    assert result.out == py
    assert result.report == py / "REPRODUCTION.md"
    assert list(result.verdicts) == ["gap"]
    word, text = result.verdicts["gap"]
    claims = result.claims["gap"]
    assert claims and all(c.statement and c.threshold and c.rhgame for c in claims)
    assert word == ("agrees" if all(c.holds for c in claims) else "partly agrees" if any(c.holds for c in claims) else "differs")
    report = (py / "REPRODUCTION.md").read_text()
    for c in claims:
        assert f"| {c.statement} | {c.threshold} |" in report, c
    printed = done.stdout.splitlines()
    assert printed[1] == f"  gap: {word}: {text}"
    assert result.lines[1:] == printed[1:]
    assert result.lines[0].startswith(f"wrote {py}/REPRODUCTION.md and 1 experiment directory in ")
    assert result.runs["gap"] == 4 * 7 + 896 * 6, "4 readings x 7 ratios, and the quick search: 896 readings x 6 ratios"


def test_reproduce_is_the_same_on_one_and_two_threads(tmp_path: Path) -> None:
    one = rhgame.reproduce(["gap"], quick=True, out=tmp_path / "one", threads=1)
    two = rhgame.reproduce(["gap"], quick=True, out=tmp_path / "two", threads=2)
    assert (one.threads, two.threads) == (1, 2)
    assert files(tmp_path / "one") == files(tmp_path / "two")
    assert one.verdicts == two.verdicts


def test_bad_arguments_raise_the_command_lines_message(run_cli: Any, tmp_path: Path) -> None:
    nope = tmp_path / "nope"
    for args, names, kwargs in [
        (["gap", "clustrs"], ["gap", "clustrs"], {}),
        (["gap", "--reading", "model.suply=before_step"], "gap", {"readings": "model.suply=before_step"}),
        (["gap", "--reading", "model.supply=later"], "gap", {"readings": ["model.supply=later"]}),
        (["weights", "--reading", "game.a=1"], "weights", {"readings": ["game.a=1"]}),
        (["gap", "--examples", nope], "gap", {"examples": nope}),
    ]:
        out = tmp_path / "out"
        done = run_cli("reproduce", *args, "--quick", "--out", out)
        assert done.returncode == 2, done.stderr
        with pytest.raises(rhgame.ScenarioError) as err:
            rhgame.reproduce(names, quick=True, out=out, **kwargs)
        assert done.stderr == f"rhgame: error: {err.value}\n"
        assert not out.exists(), "nothing is written"


def test_a_run_over_its_budget_raises_a_budget_error(run_cli: Any, tmp_path: Path) -> None:
    out = tmp_path / "out"
    done = run_cli("reproduce", "gap", "--quick", "--quiet", "--out", out, "--reading", "game.max_nodes=1")
    assert done.returncode == 2, done.stderr
    with pytest.raises(rhgame.BudgetError) as err:
        rhgame.reproduce("gap", quick=True, out=out, readings="game.max_nodes=1")
    assert done.stderr == f"rhgame: error: {err.value}\n"
    assert err.value.context.startswith("examples/paper/gap.sweep.toml (built in): case 0 (grid point 0: ")
    assert not out.exists()


def test_an_unknown_experiment_names_the_experiments(tmp_path: Path) -> None:
    with pytest.raises(rhgame.ScenarioError, match="unknown experiment `gaps`") as err:
        rhgame.reproduce("gaps", out=tmp_path)
    assert "gap, weights, initial, clusters, horizon, period, nonuniform, incomplete (or all)" in str(err.value)
    with pytest.raises(ValueError, match="threads must be between 1 and 65535"):
        rhgame.reproduce("gap", out=tmp_path, threads=0)


def test_bench_returns_the_report_and_writes_only_when_asked(tmp_path: Path) -> None:
    report = rhgame.bench(["k5"], reps=1)
    assert report.startswith("## Solver benchmarks\n"), report
    assert re.search(r"^\| k5 \| n=5 m=10 h=\d+ T=\d+ K=\d+ \|", report, re.M), report
    assert "### First game only" in report

    file = tmp_path / "B.md"
    file.write_text("# Benchmarks\n\n## Solver benchmarks\n\nold\n\n## Sweep throughput\n\nkept\n")
    written = rhgame.bench("k5", reps=1, brute_max_nodes=0, write=file, threads=1)
    text = file.read_text()
    assert text.startswith("# Benchmarks\n\n" + written)
    assert text.endswith("## Sweep throughput\n\nkept\n") and "old" not in text
    with pytest.raises(rhgame.ScenarioError, match="no-such.toml"):
        rhgame.bench([tmp_path / "no-such.toml"], reps=1)
