"""Private types (docs/MODEL.md, "Incomplete information"): scenarios with
``[[attacker.types]]`` / ``[[defender.types]]`` from TOML, dicts and
``replace``, ``Scenario.types``, the public beliefs of a run
(``Run.beliefs``), the beliefs the games started from (``Run.games``) and
sweeps over a type's keys and the game seeds."""

from __future__ import annotations

import json
import sys
import warnings
from pathlib import Path
from typing import Any, Dict, List

import numpy as np
import pytest

import rhgame

from conftest import ROOT
from test_same_numbers import compare_cases

TYPES = ROOT / "examples" / "private-types.toml"
PATH4 = ROOT / "examples" / "path4.toml"
BELIEFS = ["belief_defender_weak", "belief_defender_strong"]

#: examples/private-types.toml as a dict: its types a list of dicts.
DICT: Dict[str, Any] = {
    "graph": {"n": 3, "kind": "cycle", "weight": 0.2},
    "initial": {"x": [0.93, 0.21, 0.95]},
    "attacker": {"kappa": 1.1, "rho": 2.3, "beta": 1.3, "beta_strong": 1.8},
    "defender": {
        "kappa": 0.2,
        "rho": 0.1,
        "beta": 0.9,
        "type": "weak",
        "types": [{"name": "weak", "prior": 0.9}, {"name": "strong", "prior": 0.1, "kappa": 3.8, "rho": 1.8}],
    },
    "game": {"a": 0.6, "b": 0.4, "horizon": 2, "steps": 12, "cluster_window": 4, "seed": 0},
}


def quiet_run(scenario: Any, **kwargs: Any) -> rhgame.Run:
    """A run, without the warning of the example's attacker (kappa < rho)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rhgame.ScenarioWarning)
        return rhgame.run(scenario, **kwargs)


def without_seconds(run: rhgame.Run) -> Dict[str, Any]:
    summary = json.loads(json.dumps(run.summary))
    summary.pop("scenario")
    del summary["solver"]["seconds"]
    for game in summary["games"]:
        game.pop("seconds", None)
    return summary


def same_run(a: rhgame.Run, b: rhgame.Run) -> bool:
    return (
        a.steps.equals(b.steps)
        and np.array_equal(a.trajectory, b.trajectory)
        and a.beliefs.equals(b.beliefs)
        and without_seconds(a) == without_seconds(b)
    )


@pytest.fixture(scope="module")
def types() -> rhgame.Scenario:
    return rhgame.Scenario.from_toml(TYPES)


@pytest.fixture(scope="module")
def types_run(types: rhgame.Scenario) -> rhgame.Run:
    return quiet_run(types)


def test_scenario_types(types: rhgame.Scenario) -> None:
    assert types.types == {
        "defender": {
            "true": "weak",
            "types": [
                {"name": "weak", "prior": 0.9, "true": True, "kappa": 0.2, "rho": 0.1, "beta": 0.9},
                {"name": "strong", "prior": 0.1, "true": False, "kappa": 3.8, "rho": 1.8, "beta": 0.9},
            ],
        }
    }
    assert types.seed == 0
    # The player's own values: those of every type that does not override them.
    assert types.defender == {"kappa": 0.2, "rho": 0.1, "beta": 0.9}
    path4 = rhgame.Scenario.from_toml(PATH4)
    assert path4.types == {} and path4.seed == 0
    # The attacker's types have beta_strong too; the true type is the first by default.
    both = types.replace(
        **{"attacker.types": [{"name": "calm", "prior": 0.4}, {"name": "wild", "prior": 0.6, "kappa": 2.5}]}
    )
    assert both.types["attacker"] == {
        "true": "calm",
        "types": [
            {"name": "calm", "prior": 0.4, "true": True, "kappa": 1.1, "rho": 2.3, "beta": 1.3, "beta_strong": 1.8},
            {"name": "wild", "prior": 0.6, "true": False, "kappa": 2.5, "rho": 2.3, "beta": 1.3, "beta_strong": 1.8},
        ],
    }
    assert both.types["defender"] == types.types["defender"]


def test_beliefs_of_a_run(types: rhgame.Scenario, types_run: rhgame.Run) -> None:
    beliefs, steps, K = types_run.beliefs, types_run.steps, types.steps
    assert list(beliefs.columns) == ["k", *BELIEFS]
    assert beliefs["k"].tolist() == list(range(K + 1))
    assert beliefs["k"].dtype == np.int64
    for column in BELIEFS:
        assert beliefs[column].dtype == np.float64
    # A distribution in every row, the true type never ruled out.
    assert np.allclose(beliefs[BELIEFS].sum(axis=1), 1.0, rtol=0, atol=1e-9)
    assert (beliefs["belief_defender_weak"] > 0).all()
    # Row 0 the priors, rows 0..K-1 the columns of steps.csv, row K the final posterior.
    assert beliefs[BELIEFS].iloc[0].tolist() == [0.9, 0.1]
    assert list(steps.columns[-2:]) == BELIEFS
    assert beliefs[BELIEFS].iloc[:K].reset_index(drop=True).equals(steps[BELIEFS])
    final = {t["name"]: t["posterior"] for t in types_run.summary["types"]["defender"]["types"]}
    assert beliefs[BELIEFS].iloc[K].tolist() == [final["weak"], final["strong"]]
    # The attacker learns the defender's type from its replies.
    assert beliefs["belief_defender_weak"].iloc[K] == 1.0


def test_games_carry_their_value_and_starting_belief(types_run: rhgame.Run) -> None:
    games = types_run.games
    assert list(games.columns) == ["game", "start", "value", "lower", "upper", "gap", "stopped_by", "nodes", "seconds", *BELIEFS]
    summary = types_run.summary["games"]
    assert games["value"].tolist() == [g["value"] for g in summary]
    assert games["start"].tolist() == [g["k"] for g in summary]
    assert games["nodes"].sum() == types_run.summary["solver"]["nodes"]
    assert games["belief_defender_weak"].tolist() == [g["belief"]["defender"]["weak"] for g in summary]
    assert games["belief_defender_strong"].tolist() == [g["belief"]["defender"]["strong"] for g in summary]
    # Each game starts from the belief before acting at its first step.
    beliefs = types_run.beliefs.set_index("k")
    for row in games.itertuples():
        assert [row.belief_defender_weak, row.belief_defender_strong] == beliefs.loc[row.start, BELIEFS].tolist()


def test_the_seed_is_the_run(types: rhgame.Scenario, types_run: rhgame.Run) -> None:
    assert same_run(quiet_run(types), types_run)
    assert types_run.summary["seed"] == 0
    other = types.replace(**{"game.seed": 7})
    assert other.seed == 7 and other.to_dict()["game"]["seed"] == 7
    seven = quiet_run(other)
    assert seven.summary["seed"] == 7
    assert same_run(quiet_run(other), seven)
    # Another seed draws the true type's moves from another random stream:
    # a run where it mixes may differ. Here its equilibrium moves are pure,
    # so every seed plays the same moves, with beliefs as valid.
    assert dict(without_seconds(seven), seed=0) == without_seconds(types_run)
    for seed in (1, 2):
        run = quiet_run(types.replace(**{"game.seed": seed}))
        assert run.summary["seed"] == seed
        assert np.allclose(run.beliefs[BELIEFS].sum(axis=1), 1.0, rtol=0, atol=1e-9)
        assert (run.beliefs["belief_defender_weak"] > 0).all()


def test_types_from_a_dict(types: rhgame.Scenario, types_run: rhgame.Run) -> None:
    scenario = rhgame.Scenario.from_dict(DICT)
    assert scenario.types == types.types
    assert same_run(quiet_run(scenario), types_run)
    # to_dict gives the types back as a list of dicts, and from_dict reads them.
    data = types.to_dict()
    assert data["defender"]["types"] == DICT["defender"]["types"]
    again = rhgame.Scenario.from_dict(data)
    assert again.to_toml() == types.to_toml()
    # NumPy values inside a type.
    numpy_types = json.loads(json.dumps(DICT))
    numpy_types["defender"]["types"][1]["kappa"] = np.float64(3.8)
    numpy_types["defender"]["types"][0]["prior"] = np.float32(0.5)
    numpy_types["defender"]["types"][1]["prior"] = 0.5
    assert rhgame.Scenario.from_dict(numpy_types).types["defender"]["types"][0]["prior"] == 0.5


def edited(path: List[Any], value: Any) -> Dict[str, Any]:
    """DICT with the value at ``path`` (keys and list indices) replaced."""
    data = json.loads(json.dumps(DICT))
    inner = data
    for part in path[:-1]:
        inner = inner[part]
    inner[path[-1]] = value
    return data


def test_dict_mistakes_in_types_name_the_key() -> None:
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_dict(edited(["defender", "types", 1, "prior"], 0.2))
    assert (caught.value.file, caught.value.key) == ("<dict>", "defender.types")
    assert caught.value.message.startswith("the priors of `defender.types` (0.9, 0.2) sum to 1.1")
    # Values Python cannot write in a scenario name the type as the file's checks do.
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_dict(edited(["defender", "types", 1, "prior"], None))
    assert caught.value.key == "defender.types"
    assert caught.value.message == '`prior` of `defender.types` item 2 ("strong") is None; give a value, or leave the key out'
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_dict(edited(["defender", "types", 0, "kappa"], object()))
    assert caught.value.key == "defender.types"
    assert caught.value.message.startswith('`kappa` of `defender.types` item 1 ("weak") is a object')
    # The library's checks of a type, with the same words as for a file.
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_dict(edited(["defender", "types", 1, "kapa"], 3.8))
    assert caught.value.key == "defender.types"
    assert "kapa" in caught.value.message and 'item 2 ("strong")' in caught.value.message
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_dict(edited(["defender", "type"], "medium"))
    assert caught.value.key == "defender.type"
    # Elsewhere in a list the index names the value, as before.
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_dict(edited(["initial", "x", 1], None))
    assert caught.value.key == "initial.x[1]"


def test_replace_sets_the_keys_of_a_type(types: rhgame.Scenario) -> None:
    even = types.replace(**{"defender.types.weak.prior": 0.3, "defender.types.strong.prior": 0.7})
    assert [t["prior"] for t in even.types["defender"]["types"]] == [0.3, 0.7]
    run = quiet_run(even)
    assert run.beliefs[BELIEFS].iloc[0].tolist() == [0.3, 0.7]
    assert np.allclose(run.beliefs[BELIEFS].sum(axis=1), 1.0, rtol=0, atol=1e-9)
    assert types.types["defender"]["types"][0]["prior"] == 0.9  # unchanged
    # The true type, and a type's energies.
    strong = types.replace(**{"defender.type": "strong", "defender.types.strong.kappa": 4})
    assert strong.types["defender"]["true"] == "strong"
    assert strong.types["defender"]["types"][1]["kappa"] == 4.0
    assert (quiet_run(strong).beliefs["belief_defender_strong"] > 0).all()
    # None removes a type's key: it plays with the player's own value.
    own = types.replace(**{"defender.types.strong.rho": None})
    assert own.types["defender"]["types"][1]["rho"] == 0.1
    assert "rho" not in own.to_dict()["defender"]["types"][1]
    # Removing the types leaves the complete game.
    complete = types.replace(**{"defender.types": None, "defender.type": None})
    assert complete.types == {}
    assert list(quiet_run(complete).beliefs.columns) == ["k"]


def test_replace_refuses_bad_type_keys(types: rhgame.Scenario) -> None:
    with pytest.raises(rhgame.ScenarioError) as caught:
        types.replace(**{"defender.types.weak.prior": 0.3})
    assert (caught.value.file, caught.value.key) == (str(TYPES), "defender.types")
    assert "sum to" in caught.value.message and "not 1" in caught.value.message
    for remove in (False, True):
        extra = {"defender.types.strong.rho": None} if remove else {}
        with pytest.raises(rhgame.ScenarioError) as caught:
            types.replace(**{"defender.types.medium.prior": 0.3, **extra})
        assert caught.value.key == "defender.types.medium.prior"
        assert caught.value.message == (
            '`defender.types.medium.prior` names the type "medium", but `defender.types` has no type of that '
            'name; its types are "weak", "strong"'
        ), remove
    with pytest.raises(rhgame.ScenarioError) as caught:
        types.replace(**{"attacker.types.weak.prior": 0.3})
    assert caught.value.message.endswith("but the scenario has no `attacker.types`")
    with pytest.raises(rhgame.ScenarioError) as caught:
        types.replace(**{"defender.types.weak.kapa": 0.3})
    assert caught.value.key == "defender.types.weak.kapa"
    with pytest.raises(rhgame.ScenarioError) as caught:
        types.replace(**{"game.seed": -1})
    assert caught.value.key == "game.seed"


def test_priors_not_summing_to_one_match_the_cli(tmp_path: Path, run_cli: Any) -> None:
    file = tmp_path / "priors.toml"
    file.write_text(TYPES.read_text().replace("prior = 0.1", "prior = 0.2"))
    done = run_cli("run", file, "--out", tmp_path / "out")
    assert done.returncode == 2
    expected = done.stderr.splitlines()[-1][len("rhgame: error: ") :]
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_toml(file)
    assert str(caught.value) == expected
    assert caught.value.key == "defender.types"
    assert isinstance(caught.value, ValueError)


def test_only_the_exact_solver_takes_types(types: rhgame.Scenario, tmp_path: Path, run_cli: Any) -> None:
    done = run_cli("run", TYPES, "--solver", "brute", "--out", tmp_path / "out")
    assert done.returncode == 2
    expected = done.stderr.splitlines()[-1][len("rhgame: error: ") :]
    with pytest.raises(rhgame.ScenarioError) as caught:
        quiet_run(types, solver="brute")
    assert caught.value.key == "game.solver"
    assert str(caught.value) == expected
    assert quiet_run(types, solver="exact").steps.equals(quiet_run(types).steps)


def test_a_scenario_without_types_has_no_beliefs() -> None:
    path4 = rhgame.Scenario.from_toml(PATH4).replace(**{"game.steps": 4})
    run = rhgame.run(path4)
    assert not any(c.startswith("belief_") for c in run.steps.columns)
    assert list(run.games.columns) == ["game", "start", "value", "lower", "upper", "gap", "stopped_by", "nodes", "seconds"]
    assert list(run.beliefs.columns) == ["k"]
    assert len(run.beliefs) == 0 and run.beliefs["k"].dtype == np.int64
    assert "types" not in run.summary and "seed" not in run.summary
    assert all("belief" not in g for g in run.summary["games"])


def test_beliefs_without_pandas(types_run: rhgame.Run, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "pandas", None)
    plain = quiet_run(rhgame.Scenario.from_toml(TYPES))
    for name in ("beliefs", "games"):
        table = getattr(plain, name)
        assert isinstance(table, dict)
        expected = getattr(types_run, name)
        assert list(table) == list(expected.columns)
        for column, values in table.items():
            assert isinstance(values, np.ndarray)
            if column != "seconds":
                assert values.tolist() == expected[column].tolist(), (name, column)
    empty = rhgame.run(rhgame.Scenario.from_toml(PATH4).replace(**{"game.steps": 2})).beliefs
    assert list(empty) == ["k"] and empty["k"].shape == (0,)


def test_types_scenarios_pickle(types: rhgame.Scenario, types_run: rhgame.Run) -> None:
    import pickle

    again = pickle.loads(pickle.dumps(types))
    assert again.types == types.types and again.seed == types.seed
    assert same_run(quiet_run(again), types_run)


SWEEP = """\
base = "{base}"
[axes]
"defender.types.weak.prior" = [0.3, 0.9]
[derive]
"defender.types.strong.prior" = "1 - defender.types.weak.prior"
[initial_states]
seeds = 2
"""


def test_sweeps_over_a_types_keys_and_the_seeds(types: rhgame.Scenario, tmp_path: Path, run_cli: Any) -> None:
    file = tmp_path / "priors.sweep.toml"
    file.write_text(SWEEP.format(base=TYPES.as_posix()))
    done = run_cli("sweep", file, "--out", tmp_path / "cli", "--threads", "1")
    assert done.returncode == 0, done.stderr
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rhgame.ScenarioWarning)
        cases = rhgame.sweep(file, threads=1)
        from_dict = rhgame.sweep(
            {
                "base": TYPES.as_posix(),
                "axes": {"defender.types.weak.prior": [0.3, 0.9]},
                "derive": {"defender.types.strong.prior": "1 - defender.types.weak.prior"},
                "initial_states": {"seeds": 2},
            },
            threads=2,
        )
    compare_cases(cases, tmp_path / "cli" / "cases.csv")
    assert cases.equals(from_dict)
    assert len(cases) == 4
    assert cases["defender.types.weak.prior"].tolist() == [0.3, 0.3, 0.9, 0.9]
    assert cases["defender.types.strong.prior"].tolist() == [0.7, 0.7, 0.1, 0.1]
    assert cases["state"].tolist() == [0, 1, 0, 1]
    # Case j of a point is the point's scenario with game.seed = j.
    for row in cases.itertuples(index=False):
        weak, strong = row[3], row[4]
        alone = quiet_run(
            types.replace(
                **{"defender.types.weak.prior": weak, "defender.types.strong.prior": strong, "game.seed": row.state}
            )
        )
        assert alone.summary["total_applied_utility"] == row.total_applied_utility
        assert alone.summary["solver"]["nodes"] == row.nodes
        assert alone.summary["consensus"] == row.consensus
