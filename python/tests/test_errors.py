"""Mistakes raise the documented exceptions with the command line's exact
messages: ``str(err)`` is what ``rhgame`` prints after ``rhgame: error: ``
(exit status 2), and ``.file`` and ``.key`` name the file and the key."""

from __future__ import annotations

import re
import signal
import sys
import threading
import time
from pathlib import Path
from typing import Any, Dict, Optional

import numpy as np
import pytest

import rhgame

from conftest import ROOT

VALID = """\
[graph]
n = 4
edges = [[1, 2], [2, 3], [3, 4]]
weight = 0.2
[initial]
x = [1.0, 0.75, 0.75, -1.0]
[attacker]
kappa = 2.6
rho = 2.6
beta = 1.0
beta_strong = 2.0
[defender]
kappa = 0.8
rho = 0.3
beta = 1.0
[game]
a = 0.9
b = 0.1
horizon = 2
steps = 5
"""

#: The private types of a defender (docs/MODEL.md, "Incomplete information"),
#: to append to VALID.
TYPES = """\
[[defender.types]]
name = "weak"
prior = 0.9
[[defender.types]]
name = "strong"
prior = 0.1
kappa = 3.8
"""


def edited(old: str, new: str) -> str:
    assert old in VALID, old
    return VALID.replace(old, new)


# (kind, scenario text, key the error names)
MISTAKES = [
    ("toml syntax", edited("horizon = 2", "horizon = = 2"), None),
    ("unknown section", VALID + "[gmae]\nsteps = 3\n", "gmae"),
    ("unknown key", edited("horizon = 2", "horizn = 2"), "game.horizn"),
    ("missing key", edited("rho = 0.3\n", ""), "defender.rho"),
    ("wrong type", edited("a = 0.9", 'a = "high"'), "game.a"),
    ("out of range", edited("horizon = 2", "horizon = 0"), "game.horizon"),
    ("negative energy", edited("kappa = 0.8", "kappa = -1"), "defender.kappa"),
    ("disconnected graph", edited("[[1, 2], [2, 3], [3, 4]]", "[[1, 2], [3, 4]]"), "graph.edges"),
    ("self loop", edited("[[1, 2], [2, 3], [3, 4]]", "[[1, 2], [2, 2], [3, 4]]"), "graph.edges"),
    ("weights summing to 1", edited("weight = 0.2", "weight = 0.5"), "graph.weight"),
    ("period above horizon", edited("horizon = 2", "horizon = 2\nperiod = 3"), "game.period"),
    ("states of the wrong length", edited("x = [1.0, 0.75, 0.75, -1.0]", "x = [1.0, 0.75]"), "initial.x"),
    ("unknown solver", edited("steps = 5", 'steps = 5\nsolver = "fast"'), "game.solver"),
    ("priors not summing to 1", VALID + TYPES.replace("prior = 0.1", "prior = 0.2"), "defender.types"),
    ("unknown key of a type", VALID + TYPES.replace("kappa = 3.8", "kapa = 3.8"), "defender.types"),
    ("unknown true type", edited("beta = 1.0\n[game]", 'beta = 1.0\ntype = "medium"\n[game]') + TYPES, "defender.type"),
    ("types with another solver", edited("steps = 5", 'steps = 5\nsolver = "brute"') + TYPES, "game.solver"),
]


def cli_message(run_cli: Any, *args: object) -> str:
    done = run_cli(*args)
    assert done.returncode == 2, (done.returncode, done.stderr)
    assert done.stdout == ""
    assert done.stderr.startswith("rhgame: error: "), done.stderr
    return done.stderr[len("rhgame: error: ") :].rstrip("\n")


@pytest.mark.parametrize("kind,text,key", MISTAKES, ids=[m[0] for m in MISTAKES])
def test_scenario_mistakes_match_the_cli(kind: str, text: str, key: Optional[str], tmp_path: Path, run_cli: Any) -> None:
    file = tmp_path / "bad.toml"
    file.write_text(text)
    expected = cli_message(run_cli, "run", file, "--out", tmp_path / "out")
    assert not (tmp_path / "out").exists()

    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_toml(str(file))
    err = caught.value
    assert isinstance(err, ValueError)
    assert str(err) == expected
    assert (err.file, err.key) == (str(file), key)
    assert str(err) == f"{err.file}: {err.message}"

    # The same text, named, gives the same message; so does a Path.
    with pytest.raises(rhgame.ScenarioError) as again:
        rhgame.Scenario.from_toml(text, name=str(file))
    assert str(again.value) == expected
    with pytest.raises(rhgame.ScenarioError) as as_path:
        rhgame.Scenario.from_toml(file)
    assert str(as_path.value) == expected


@pytest.mark.parametrize("kind,text,key", [m for m in MISTAKES if m[0] != "toml syntax"], ids=[m[0] for m in MISTAKES[1:]])
def test_dict_mistakes_get_the_file_messages_without_lines(kind: str, text: str, key: Optional[str]) -> None:
    tomllib = pytest.importorskip("tomllib")
    with pytest.raises(rhgame.ScenarioError) as from_text:
        rhgame.Scenario.from_toml(text, name="s.toml")
    with pytest.raises(rhgame.ScenarioError) as from_dict:
        rhgame.Scenario.from_dict(tomllib.loads(text), name="s.toml")
    assert from_dict.value.key == from_text.value.key == key
    assert from_dict.value.message == re.sub(r" \(line \d+\)$", "", from_text.value.message)


def test_missing_file_matches_the_cli(tmp_path: Path, run_cli: Any) -> None:
    file = tmp_path / "nowhere.toml"
    expected = cli_message(run_cli, "run", file, "--out", tmp_path / "out")
    with pytest.raises(rhgame.ScenarioError, match="cannot read scenario file") as caught:
        rhgame.run(str(file))
    assert str(caught.value) == expected
    assert caught.value.file == str(file)


def test_search_over_its_budget_matches_the_cli(tmp_path: Path, run_cli: Any) -> None:
    file = tmp_path / "tight.toml"
    file.write_text(edited("steps = 5", "steps = 5\nmax_nodes = 10"))
    expected = cli_message(run_cli, "run", file, "--out", tmp_path / "out")
    scenario = rhgame.Scenario.from_toml(str(file))
    with pytest.raises(rhgame.BudgetError) as caught:
        rhgame.run(scenario)
    assert isinstance(caught.value, RuntimeError)
    assert str(caught.value) == expected
    assert caught.value.message.startswith("game 1, solved at step k = 0: the exact search visited game.max_nodes")
    # The advice names the scenario key, which Python sets too, not a flag.
    assert "raise game.max_nodes" in caught.value.message and "--" not in caught.value.message
    # Brute force counts the tree before it starts, and says so.
    with pytest.raises(rhgame.BudgetError, match="the brute search would visit about") as caught:
        rhgame.run(scenario, solver="brute")
    assert "raise game.max_nodes" in caught.value.message and "--" not in caught.value.message


def test_theta_over_its_budget_names_the_argument_that_raises_it(tmp_path: Path, run_cli: Any) -> None:
    file = tmp_path / "k10.toml"
    x = ", ".join(str(i) for i in range(10))
    file.write_text(
        edited("n = 4\nedges = [[1, 2], [2, 3], [3, 4]]\nweight = 0.2", 'n = 10\nkind = "complete"\nweight = 0.05')
        .replace("x = [1.0, 0.75, 0.75, -1.0]", f"x = [{x}]")
    )
    cli = cli_message(run_cli, "analyze", file, "--theta-budget", "1000")
    assert "or raise the budget (--theta-budget) if you can wait" in cli
    with pytest.raises(rhgame.BudgetError) as caught:
        rhgame.analyze(str(file), theta_budget=1000)
    assert caught.value.message.endswith("or raise the budget (the theta_budget argument of rhgame.analyze) if you can wait")
    assert "--" not in caught.value.message
    # Otherwise the command line's words.
    assert str(caught.value) == cli.replace("(--theta-budget)", "(the theta_budget argument of rhgame.analyze)")


def test_sweep_mistakes_match_the_cli(tmp_path: Path, run_cli: Any) -> None:
    base = (ROOT / "examples" / "path4.toml").as_posix()
    bad_key = tmp_path / "key.sweep.toml"
    bad_key.write_text(f'base = "{base}"\n[axes]\n"game.horizn" = [1, 2]\n')
    bad_point = tmp_path / "point.sweep.toml"
    bad_point.write_text(f'base = "{base}"\n[axes]\n"game.period" = [1, 3]\n')
    budget = tmp_path / "budget.sweep.toml"
    budget.write_text(f'base = "{base}"\n[axes]\n"game.max_nodes" = [1000000000, 10]\n')
    for file, error in ((bad_key, rhgame.ScenarioError), (bad_point, rhgame.ScenarioError), (budget, rhgame.BudgetError)):
        expected = cli_message(run_cli, "sweep", file, "--out", tmp_path / "out", "--threads", "1")
        with pytest.raises(error) as caught:
            rhgame.sweep(str(file), threads=2)
        assert str(caught.value) == expected, file.name
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.sweep({"base": base, "axes": {"game.horizn": [1, 2]}})
    assert caught.value.key is not None and "horizn" in caught.value.key
    assert "did you mean" in caught.value.message


def test_python_values_a_scenario_cannot_hold() -> None:
    scenario = rhgame.Scenario.from_toml(VALID)
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_dict({**scenario.to_dict(), "game": {**scenario.to_dict()["game"], "a": None}})
    assert (caught.value.file, caught.value.key) == ("<dict>", "game.a")
    assert caught.value.message == "`game.a` is None; give a value, or leave the key out"
    with pytest.raises(rhgame.ScenarioError, match="keys must be strings") as caught:
        rhgame.Scenario.from_dict({"graph": {1: 2}})
    assert caught.value.key == "graph"
    with pytest.raises(rhgame.ScenarioError, match=r"`game.steps` = 100000000000000000000 is too large"):
        scenario.replace(**{"game.steps": 10**20})
    with pytest.raises(rhgame.ScenarioError, match="which a scenario cannot hold"):
        scenario.replace(**{"game.a": object()})
    loop: Dict[str, Any] = {}
    loop["graph"] = loop
    with pytest.raises(rhgame.ScenarioError, match="nested more than 16 levels deep"):
        rhgame.Scenario.from_dict(loop)


def test_replace_checks_keys_and_values() -> None:
    scenario = rhgame.Scenario.from_toml(VALID, name="base.toml")
    with pytest.raises(rhgame.ScenarioError) as caught:
        scenario.replace(**{"game.horizn": 3})
    assert str(caught.value) == "base.toml: unknown key `game.horizn`; did you mean `game.horizon`?"
    assert caught.value.key == "game.horizn"
    with pytest.raises(rhgame.ScenarioError) as caught:
        scenario.replace(**{"game.period": 3})
    assert caught.value.message == (
        "`game.period` T must satisfy 1 <= T <= h (here T = 3, h = 2); lower `game.period` or raise `game.horizon`"
    )
    # Removing a required key is refused like a file without it.
    with pytest.raises(rhgame.ScenarioError, match=r"missing key `game.steps`"):
        scenario.replace(**{"game.steps": None})


def test_graph_inputs_are_checked() -> None:
    nx = pytest.importorskip("networkx")
    params: Dict[str, Any] = dict(
        attacker={"kappa": 1.0, "rho": 1.0, "beta": 0.5, "beta_strong": 1.0},
        defender={"kappa": 1.0, "rho": 0.5, "beta": 1.0},
        game={"a": 1.0, "b": 0.0, "horizon": 1, "steps": 3},
    )
    with pytest.raises(rhgame.ScenarioError, match="directed") as caught:
        rhgame.from_networkx(nx.DiGraph([(0, 1)]), x0=[0, 1], weight=0.2, **params)
    assert caught.value.file == "<networkx>"
    g = nx.path_graph(3)
    g.edges[0, 1]["weight"] = 0.2
    with pytest.raises(rhgame.ScenarioError, match=r"edge 1-2 has no 'weight' attribute") as caught:
        rhgame.from_networkx(g, x0=[0, 1, 2], **params)
    assert caught.value.key == "graph.weights"
    # The library's own checks, as for a file: a graph in two pieces.
    two = nx.Graph([(0, 1), (2, 3)])
    with pytest.raises(rhgame.ScenarioError, match="not connected") as caught:
        rhgame.from_networkx(two, x0=[0, 1, 2, 3], weight=0.2, **params)
    assert caught.value.key == "graph.edges"
    with pytest.raises(rhgame.ScenarioError, match="no state for node 2"):
        rhgame.from_networkx(g, x0={0: 1.0, 1: 0.0}, weight=0.2, **params)

    a = np.array([[0, 0.2, 0], [0.2, 0, 0.3], [0, 0.1, 0]])
    with pytest.raises(rhgame.ScenarioError, match=r"not symmetric: A\[1, 2\] = 0.3 but A\[2, 1\] = 0.1") as caught:
        rhgame.from_adjacency(a, x0=[0, 1, 2], **params)
    assert (caught.value.file, caught.value.key) == ("<adjacency>", "graph.weights")
    with pytest.raises(rhgame.ScenarioError, match="must be square"):
        rhgame.from_adjacency(np.zeros((2, 3)), x0=[0, 1], **params)
    with pytest.raises(rhgame.ScenarioError, match=r"sum to 1.1; each agent's weights must sum to less than 1"):
        rhgame.from_adjacency(np.array([[0, 0.6, 0.5], [0.6, 0, 0], [0.5, 0, 0]]), x0=[0, 1, 2], **params)


def test_bad_arguments() -> None:
    scenario = rhgame.Scenario.from_toml(VALID)
    with pytest.raises(ValueError, match='unknown solver "fast"'):
        rhgame.run(scenario, solver="fast")
    for threads in (0, -1, 70000):
        with pytest.raises(ValueError, match=f"threads must be between 1 and 65535.*found {threads}"):
            rhgame.run(scenario, threads=threads)
    with pytest.raises(TypeError, match="expected a file path"):
        rhgame.Scenario.from_toml(42)  # type: ignore[arg-type]


# A game whose search runs into its budget of 2.5e6 nodes (about 2 s):
# the complete graph on 8 agents, h = 2.
SLOW = """\
[graph]
n = 8
kind = "complete"
weight = 0.1
[initial]
x = [1.0, -1.0, 0.5, -0.5, 0.25, -0.25, 0.75, -0.75]
[attacker]
kappa = 6.0
rho = 3.0
beta = 1.0
beta_strong = 1.5
[defender]
kappa = 4.0
rho = 2.0
beta = 1.0
[game]
a = 1.0
b = 0.5
horizon = 2
steps = 50
max_nodes = 2.5e6
"""


def ctrl_c_after(seconds: float) -> threading.Timer:
    """Sends SIGINT to this process's main thread, as Ctrl-C does, after
    `seconds`, with Python's own handler (KeyboardInterrupt) in place."""
    signal.signal(signal.SIGINT, signal.default_int_handler)
    main = threading.main_thread().ident
    assert main is not None
    timer = threading.Timer(seconds, signal.pthread_kill, (main, signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.skipif(sys.platform == "win32", reason="needs pthread_kill")
def test_ctrl_c_interrupts_a_solve() -> None:
    scenario = rhgame.Scenario.from_toml(SLOW)
    start = time.monotonic()
    timer = ctrl_c_after(0.3)
    try:
        with pytest.raises(KeyboardInterrupt):
            rhgame.run(scenario, threads=1)
        assert time.monotonic() - start < 5
    finally:
        timer.cancel()


@pytest.mark.skipif(sys.platform == "win32", reason="needs pthread_kill")
def test_ctrl_c_interrupts_a_sweep() -> None:
    """A sweep of 200,000 cases (minutes of work) stops at once."""
    sweep = {
        "base": (ROOT / "examples" / "path4.toml").as_posix(),
        "axes": {"game.horizon": [1, 2]},
        "initial_states": {"count": 100_000, "low": -1.0, "high": 1.0, "seed": 1},
    }
    start = time.monotonic()
    timer = ctrl_c_after(0.3)
    try:
        with pytest.raises(KeyboardInterrupt):
            rhgame.sweep(sweep)
        assert time.monotonic() - start < 5
    finally:
        timer.cancel()


def test_solves_release_the_gil() -> None:
    """Another Python thread runs while a solve is under way."""
    scenario = rhgame.Scenario.from_toml(SLOW)
    done = threading.Event()
    stamps = []

    def count() -> None:
        while not done.is_set():
            stamps.append(time.monotonic())
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        start = time.monotonic()
        with pytest.raises(rhgame.BudgetError):
            rhgame.run(scenario, threads=1)
        end = time.monotonic()
    finally:
        done.set()
        counter.join()
    # The counter ran in the middle of the solve, not only around it.
    middle = [t for t in stamps if start + 0.25 * (end - start) < t < end - 0.25 * (end - start)]
    assert end - start > 0.1
    assert len(middle) > 10

