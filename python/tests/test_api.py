"""The Python API: scenarios and their properties, dicts and TOML in and
out, NetworkX graphs and adjacency matrices, runs, tables without pandas."""

from __future__ import annotations

import pickle
import sys
from pathlib import Path
from typing import Any, Dict, List

import numpy as np
import pytest

import rhgame

from conftest import ROOT

PATH4 = ROOT / "examples" / "path4.toml"
PARAMS: Dict[str, Any] = dict(
    attacker={"kappa": 2.6, "rho": 2.6, "beta": 1.0, "beta_strong": 2.0},
    defender={"kappa": 0.8, "rho": 0.3, "beta": 1.0},
    game={"a": 0.9, "b": 0.1, "horizon": 2, "period": 1, "steps": 20},
)
X0 = [1.0, 0.75, 0.75, -1.0]


def same_run(a: rhgame.Run, b: rhgame.Run) -> None:
    assert a.steps.equals(b.steps)
    assert np.array_equal(a.trajectory, b.trajectory)
    sa, sb = dict(a.summary), dict(b.summary)
    for s in (sa, sb):
        s.pop("scenario")
        s["solver"] = {k: v for k, v in s["solver"].items() if k != "seconds"}
    assert sa == sb


@pytest.fixture(scope="module")
def path4() -> rhgame.Scenario:
    return rhgame.Scenario.from_toml(PATH4)


@pytest.fixture(scope="module")
def path4_run(path4: rhgame.Scenario) -> rhgame.Run:
    return rhgame.run(path4)


def test_properties_are_the_files_values(path4: rhgame.Scenario) -> None:
    assert path4.file == str(PATH4)
    assert (path4.n, path4.m, path4.horizon, path4.period, path4.steps) == (4, 3, 2, 1, 20)
    assert path4.edges == [(1, 2), (2, 3), (3, 4)]
    assert path4.weights == [0.2, 0.2, 0.2]
    assert path4.x0 == X0
    assert (path4.a, path4.b, path4.solver) == (0.9, 0.1, "exact")
    assert path4.attacker == {"kappa": 2.6, "rho": 2.6, "beta": 1.0, "beta_strong": 2.0}
    assert path4.defender == {"kappa": 0.8, "rho": 0.3, "beta": 1.0}
    assert (path4.cluster_window, path4.cluster_tol, path4.max_nodes) == (10, 1e-3, 1_000_000_000)
    assert path4.warnings == []
    with pytest.raises(AttributeError):
        path4.n = 5  # type: ignore[misc]
    assert "examples/path4.toml" in repr(path4)


def test_toml_and_dict_round_trips(path4: rhgame.Scenario, path4_run: rhgame.Run) -> None:
    text = path4.to_toml()
    again = rhgame.Scenario.from_toml(text)
    assert again.file == "<input>"
    assert again.to_toml() == text
    data = path4.to_dict()
    assert data["graph"] == {"n": 4, "kind": "path", "weight": 0.2}
    from_dict = rhgame.Scenario.from_dict(data)
    assert from_dict.file == "<dict>"
    assert from_dict.to_dict() == data
    same_run(rhgame.run(from_dict), path4_run)
    # A path given as str or Path, and text, all read the same scenario.
    same_run(rhgame.run(str(PATH4)), path4_run)
    same_run(rhgame.run(PATH4.read_text()), path4_run)


def test_dicts_take_numpy_values(path4: rhgame.Scenario) -> None:
    data = path4.to_dict()
    data["initial"]["x"] = np.array(X0)
    data["game"]["horizon"] = np.int64(2)
    data["game"]["a"] = np.float32(0.5)
    s = rhgame.Scenario.from_dict(data)
    assert s.x0 == X0
    assert s.horizon == 2
    assert s.a == 0.5


def test_replace_returns_a_new_checked_scenario(path4: rhgame.Scenario) -> None:
    longer = path4.replace(**{"game.horizon": 3, "game.steps": 4})
    assert (longer.horizon, longer.steps) == (3, 4)
    assert (path4.horizon, path4.steps) == (2, 20)
    assert longer.file == path4.file
    # Replacing a generated graph by an edge list: remove one key, set the other.
    listed = path4.replace(**{"graph.kind": None, "graph.edges": [[1, 2], [2, 3], [3, 4], [1, 4]]})
    assert listed.m == 4
    # Energies given as floats are their shortest decimals: 0.1 is 1/10, not
    # the binary double 0.1000000000000000055..., so the energies stay short.
    tenths = path4.replace(
        **{"attacker.kappa": 0.3, "attacker.rho": 0.3, "attacker.beta": 0.1, "attacker.beta_strong": 0.3}
    )
    summary = rhgame.run(tenths).summary
    assert len(summary["final_attacker_energy"].partition(".")[2]) <= 1, summary["final_attacker_energy"]
    assert summary["actions"]["strong"] + summary["actions"]["normal"] > 0


def test_networkx_graphs(path4_run: rhgame.Run) -> None:
    nx = pytest.importorskip("networkx")
    # The path of examples/path4.toml, with named agents.
    G = nx.relabel_nodes(nx.path_graph(4), dict(enumerate("wxyz")))
    scenario = rhgame.from_networkx(G, weight=0.2, x0=dict(zip("wxyz", X0)), **PARAMS)
    assert scenario.file == "<networkx>"
    assert scenario.edges == [(1, 2), (2, 3), (3, 4)]
    same_run(rhgame.run(scenario), path4_run)
    # Weights from an edge attribute; node order is list(G.nodes).
    H = nx.Graph()
    H.add_nodes_from(["c", "a", "b"])
    H.add_edge("a", "b", w=0.1)
    H.add_edge("c", "a", w=0.3)
    s = rhgame.from_networkx(H, weight="w", x0=[1.0, 0.0, -1.0], **PARAMS, name="h")
    assert s.edges == [(1, 2), (2, 3)]  # c-a, a-b: agents c = 1, a = 2, b = 3
    assert s.weights == [0.3, 0.1]
    assert s.n == 3 and s.file == "h"
    # Further sections pass through, checked like a file's.
    variant = rhgame.from_networkx(G, weight=0.2, x0=dict(zip("wxyz", X0)), model={"supply": "before_step"}, **PARAMS)
    same_run(rhgame.run(variant), rhgame.run(rhgame.Scenario.from_toml(PATH4).replace(**{"model.supply": "before_step"})))
    with pytest.raises(rhgame.ScenarioError, match="model.suply"):
        rhgame.from_networkx(G, weight=0.2, x0=X0, model={"suply": "before_step"}, **PARAMS)
    # States from a node attribute.
    nx.set_node_attributes(H, {"a": 0.5, "b": -0.5, "c": 2.0}, "x")
    assert rhgame.from_networkx(H, weight="w", x0="x", **PARAMS).x0 == [2.0, 0.5, -0.5]
    del H.nodes["b"]["x"]
    with pytest.raises(rhgame.ScenarioError, match="attribute 'x' has no state for node 'b'"):
        rhgame.from_networkx(H, weight="w", x0="x", **PARAMS)


def test_bounded_games_keep_the_bracket_of_summary_json() -> None:
    scenario = rhgame.Scenario.from_toml(str(ROOT / "examples" / "sensor-50.toml")).replace(
        **{"game.steps": 4, "game.gap": 0.0, "game.node_limit": 3000}
    )
    run = rhgame.run(scenario, solver="bounded")
    games, summary = run.games, run.summary["games"]
    assert len(games["game"]) == len(summary) == 4
    for column in ("lower", "upper", "gap", "stopped_by"):
        assert games[column].tolist() == [g[column] for g in summary], column
    assert games["value"].tolist() == games["lower"].tolist()
    assert all(lo <= hi for lo, hi in zip(games["lower"], games["upper"]))
    assert any(gap > 0 for gap in games["gap"]), "the node limit leaves a gap to check"


def test_networkx_graph_section_is_merged_into_the_graph_of_g() -> None:
    nx = pytest.importorskip("networkx")
    G = nx.karate_club_graph()  # integer "weight" attributes: interaction counts 1-7
    x0 = [0.0] * G.number_of_nodes()
    metropolis = rhgame.from_networkx(G, x0=x0, graph={"weights_scheme": "metropolis"}, **PARAMS)
    assert metropolis.n == 34 and metropolis.m == 78
    degree = dict(G.degree)
    nodes = list(G.nodes)
    want = [1 / (1 + max(degree[nodes[i - 1]], degree[nodes[j - 1]])) for i, j in metropolis.edges]
    assert metropolis.weights == pytest.approx(want)
    scaled = rhgame.from_networkx(G, x0=x0, graph={"weights_scheme": "metropolis", "weight_scale": 0.5}, **PARAMS)
    assert scaled.weights == pytest.approx([w / 2 for w in want])
    # Without a scheme the default attribute gives the weights, and the
    # message of weights that sum too high says where they came from.
    with pytest.raises(rhgame.ScenarioError, match=r"sum to 42.*attribute 'weight'.*weights_scheme") as caught:
        rhgame.from_networkx(G, x0=x0, **PARAMS)
    assert caught.value.key == "graph.weights"
    with pytest.raises(rhgame.ScenarioError, match=r"and so does weight='weight'; keep one") as caught:
        rhgame.from_networkx(G, x0=x0, weight="weight", graph={"weights_scheme": "metropolis"}, **PARAMS)
    assert caught.value.key == "graph.weights_scheme"
    with pytest.raises(rhgame.ScenarioError, match=r"`graph.n` comes from the NetworkX graph") as caught:
        rhgame.from_networkx(G, x0=x0, graph={"n": 3, "weights_scheme": "metropolis"}, **PARAMS)
    assert caught.value.key == "graph.n"
    with pytest.raises(rhgame.ScenarioError, match=r"graph.weights_shceme"):
        rhgame.from_networkx(G, x0=x0, graph={"weights_shceme": "metropolis"}, weight=0.01, **PARAMS)


def test_progress_reports_reach_the_function_and_its_exception_stops_the_run() -> None:
    nx = pytest.importorskip("networkx")
    # The exact solver on the karate club takes minutes: only the reports end it.
    G = nx.karate_club_graph()
    scenario = rhgame.from_networkx(
        G, x0=[(-1.0) ** i * i / 34 for i in range(34)], graph={"weights_scheme": "metropolis"},
        attacker={"kappa": 4, "rho": 4, "beta": 1, "beta_strong": 2},
        defender={"kappa": 2, "rho": 2, "beta": 1}, game={"a": 0.9, "b": 0.1, "horizon": 2, "steps": 3},
    )
    seen: List[Dict[str, Any]] = []

    class Enough(Exception):
        pass

    def report(p: Dict[str, Any]) -> None:
        seen.append(dict(p))
        if len(seen) == 2:
            raise Enough

    with pytest.raises(Enough):
        rhgame.run(scenario, progress=report)
    assert set(seen[0]) == {"games_done", "games", "nodes", "seconds", "lower", "upper"}
    assert [p["games"] for p in seen] == [3, 3] and all(p["games_done"] == 0 for p in seen)
    assert seen[0]["seconds"] < seen[1]["seconds"] and seen[0]["nodes"] <= seen[1]["nodes"]
    assert seen[1]["lower"] is None, "the exact solver has no bracket"
    with pytest.raises(TypeError, match="progress must be True, False, None or a function"):
        rhgame.run(scenario, progress="yes")  # type: ignore[arg-type]


def test_progress_true_without_tqdm_writes_one_line_to_stderr(
    path4_run: rhgame.Run, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setitem(sys.modules, "tqdm", None)
    monkeypatch.setitem(sys.modules, "tqdm.auto", None)
    from rhgame import _api

    report, finish = _api._progress_function(True)
    assert report is not None
    report({"games_done": 2, "games": 10, "nodes": 12345, "seconds": 3.2, "lower": None, "upper": None})
    report({"games_done": 3, "games": 10, "nodes": 23456, "seconds": 4.0, "lower": 1.5, "upper": 2.0})
    finish()
    err = capsys.readouterr().err
    assert err.endswith("\n") and err.count("\n") == 1
    last = err.rsplit("\r", 1)[-1]
    assert last.startswith("rhgame: 3/10 games, 23,456 nodes, 4 s, game's bracket [1.5, 2]"), err
    # A quick run with progress gives the run without it.
    assert rhgame.run(path4_run.scenario, progress=True).summary["total_applied_utility"] == (
        path4_run.summary["total_applied_utility"]
    )


def test_edge_steps_are_steps_csv_in_long_form(path4_run: rhgame.Run) -> None:
    long = path4_run.edge_steps
    steps = path4_run.steps
    m, K = path4_run.scenario.m, path4_run.scenario.steps
    assert len(long["k"]) == m * K
    assert list(long.columns) == ["k", "edge", "i", "j", "status"]
    for row in long.itertuples():
        strong, normal, recovered = (set(str(steps[c][row.k]).split()) for c in ("strong", "normal", "recovered"))
        assert row.edge == f"{row.i}-{row.j}"
        want = (
            "strong" if row.edge in strong
            else "recovered" if row.edge in recovered
            else "normal" if row.edge in normal
            else "up"
        )
        assert row.status == want, (row.k, row.edge)
    assert set(long["status"]) == {"up", "recovered", "normal", "strong"}
    assert path4_run.scenario.labels is None and "u" not in long.columns
    assert path4_run.labelled_clusters == path4_run.clusters


def test_networkx_labels_name_the_agents_of_results() -> None:
    nx = pytest.importorskip("networkx")
    G = nx.relabel_nodes(nx.path_graph(4), dict(enumerate(["w", "x", "y", "z"])))
    scenario = rhgame.from_networkx(G, weight=0.2, x0=dict(zip("wxyz", X0)), **PARAMS)
    assert scenario.labels == ["w", "x", "y", "z"]
    assert pickle.loads(pickle.dumps(scenario)).labels == ["w", "x", "y", "z"]
    assert scenario.replace(**{"game.steps": 5}).labels == ["w", "x", "y", "z"]
    assert scenario.replace(**{"graph.n": 5, "graph.edges": [[1, 2], [2, 3], [3, 4], [4, 5]],
                               "initial.x": [0, 0, 0, 0, 1]}).labels is None
    run = rhgame.run(scenario)
    long = run.edge_steps
    assert [(u, v) for u, v in zip(long["u"][:3], long["v"][:3])] == [("w", "x"), ("x", "y"), ("y", "z")]
    named = run.labelled_clusters
    plain = run.clusters
    assert named.by_links == [["wxyz"[i - 1] for i in group] for group in plain.by_links]
    assert named.by_state == [["wxyz"[i - 1] for i in group] for group in plain.by_state]
    with pytest.raises(ValueError, match="3 labels for 4 agents"):
        scenario._with_labels(["a", "b", "c"])


def test_adjacency_matrices(path4_run: rhgame.Run) -> None:
    A = np.zeros((4, 4))
    for i in range(3):
        A[i, i + 1] = A[i + 1, i] = 0.2
    A[2, 2] = 7.0  # the diagonal is ignored
    scenario = rhgame.from_adjacency(A, x0=X0, **PARAMS)
    assert scenario.edges == [(1, 2), (2, 3), (3, 4)]
    assert scenario.file == "<adjacency>"
    same_run(rhgame.run(scenario), path4_run)
    ring = rhgame.from_adjacency(
        [[0, 0.1, 0, 0.2], [0.1, 0, 0.3, 0], [0, 0.3, 0, 0.4], [0.2, 0, 0.4, 0]], x0=X0, **PARAMS
    )
    assert ring.edges == [(1, 2), (1, 4), (2, 3), (3, 4)]
    assert ring.weights == [0.1, 0.2, 0.3, 0.4]


def test_runs_do_not_depend_on_threads_or_solver(path4: rhgame.Scenario, path4_run: rhgame.Run) -> None:
    short = path4.replace(**{"game.steps": 6})
    one = rhgame.run(short, threads=1)
    two = rhgame.run(short, threads=2)
    same_run(one, two)
    brute = rhgame.run(short, solver="brute")
    assert brute.summary["solver"]["name"] == "brute"
    assert brute.steps.equals(one.steps)
    assert path4_run.summary["solver"]["name"] == "exact"


def test_run_tables(path4_run: rhgame.Run) -> None:
    steps = path4_run.steps
    assert steps["k"].tolist() == list(range(20))
    assert steps["k"].dtype == np.int64 and steps["z"].dtype == np.float64
    # Energies: e[k+1] = e[k] - cost + rho, exactly for the decimal values.
    e = steps["attacker_energy"].to_numpy()
    cost = steps["attacker_cost"].to_numpy()
    assert np.allclose(e[1:], e[:-1] - cost[:-1] + 2.6)
    games = path4_run.games
    assert games["game"].tolist() == list(range(1, 21)) and games["start"].tolist() == list(range(20))
    assert games["nodes"].sum() == path4_run.summary["solver"]["nodes"]
    # The exact solver's bracket is the value itself.
    assert games["lower"].tolist() == games["value"].tolist() == games["upper"].tolist()
    assert set(games["gap"].tolist()) == {0.0} and set(games["stopped_by"].tolist()) == {""}
    status = path4_run.edge_status()
    assert status.shape == (3, 20)
    # Status 3 (strong) exactly where the edge is in the strong set, and so on.
    for k, (strong, normal, recovered) in enumerate(zip(steps["strong"], steps["normal"], steps["recovered"])):
        for e, label in enumerate(["1-2", "2-3", "3-4"]):
            expected = 3 if label in strong.split() else (1 if label in recovered.split() else (2 if label in normal.split() else 0))
            assert status[e, k] == expected, (k, label)
    assert not path4_run.trajectory.flags.writeable


def test_tables_without_pandas(path4: rhgame.Scenario, path4_run: rhgame.Run, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "pandas", None)
    plain = rhgame.run(path4)
    steps = plain.steps
    assert isinstance(steps, dict)
    assert list(steps) == list(path4_run.steps.columns)
    for column, values in steps.items():
        assert isinstance(values, np.ndarray)
        assert values.tolist() == path4_run.steps[column].tolist(), column
    cases = rhgame.sweep({"base": str(PATH4), "axes": {"game.horizon": [1, 2]}})
    assert isinstance(cases, dict) and cases["game.horizon"].tolist() == [1, 2]


def test_plots_need_matplotlib(path4_run: rhgame.Run, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    with pytest.raises(ImportError, match=r"Run.plot_states needs matplotlib.*pip install matplotlib"):
        path4_run.plot_states()
    with pytest.raises(ImportError, match=r"Run.plot_edges needs matplotlib"):
        path4_run.plot_edges()


def test_plots_draw_the_runs_data(path4_run: rhgame.Run) -> None:
    pytest.importorskip("matplotlib")
    import matplotlib.pyplot as plt

    ax = path4_run.plot_states()
    lines = ax.get_lines()
    assert [line.get_label() for line in lines] == [f"agent {i}" for i in range(1, 5)]
    assert np.array_equal(lines[3].get_ydata(), path4_run.trajectory[:, 3])
    plt.close(ax.figure)

    ax = path4_run.plot_edges()
    status = path4_run.edge_status()
    codes = {"black": 0, "#005ac8": 1, "red": 2, "#960096": 3}
    covered = np.full(status.shape, -1)
    rows = np.zeros(status.shape, dtype=int)  # lines per cell: the double line draws two
    for line in ax.get_lines():
        x, y = line.get_xdata(), line.get_ydata()
        code = codes[line.get_color()]
        e = 3 - 1 - int(round(y[0]))
        if code == 3:
            assert line.get_marker() == "x" and len(x) == 1
            k = int(x[0])
            covered[e, k] = 3
            rows[e, k] += 1
        else:
            ks = slice(int(np.floor(x[0])), int(np.ceil(x[1])))
            covered[e, ks] = code
            rows[e, ks] += 1
    assert np.array_equal(covered, status)
    assert np.array_equal(rows, np.where(status == 1, 2, 1))
    assert [t.get_text() for t in ax.get_yticklabels()] == ["3-4", "2-3", "1-2"]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == list(rhgame._plot.LABELS)
    plt.close(ax.figure)


def test_sweep_sources_agree(tmp_path: Path) -> None:
    text = f'base = "{PATH4.as_posix()}"\n[axes]\n"game.a" = {{ from = 0.1, to = 0.3, step = 0.1 }}\n[derive]\n"game.b" = "1 - game.a"\n'
    file = tmp_path / "s.sweep.toml"
    file.write_text(text)
    from_file = rhgame.sweep(file)
    from_text = rhgame.sweep(text)
    from_dict = rhgame.sweep(
        {"base": str(PATH4), "axes": {"game.a": {"from": 0.1, "to": 0.3, "step": 0.1}}, "derive": {"game.b": "1 - game.a"}}
    )
    assert from_file.equals(from_text) and from_file.equals(from_dict)
    assert from_file["game.a"].tolist() == [0.1, 0.2, 0.3]
    assert from_file["game.b"].tolist() == [0.9, 0.8, 0.7]
    # Each case is the run of its grid point's scenario.
    for row in from_file.itertuples():
        alone = rhgame.run(rhgame.Scenario.from_toml(PATH4).replace(**{"game.a": row[4], "game.b": row[5]}))
        assert alone.summary["total_applied_utility"] == row.total_applied_utility
        assert alone.summary["solver"]["nodes"] == row.nodes


def test_scenarios_pickle(path4: rhgame.Scenario, path4_run: rhgame.Run) -> None:
    import copy
    import pickle

    again = pickle.loads(pickle.dumps(path4))
    assert isinstance(again, rhgame.Scenario)
    assert again.file == path4.file and again.to_toml() == path4.to_toml()
    same_run(rhgame.run(again), path4_run)
    assert copy.deepcopy(path4).to_dict() == path4.to_dict()


def test_broken_assumptions_warn_as_the_cli_does(path4: rhgame.Scenario, run_cli: Any, tmp_path: Path) -> None:
    cheap = path4.replace(**{"attacker.beta_strong": 1.0, "game.steps": 2})
    file = tmp_path / "cheap.toml"
    file.write_text(cheap.to_toml())
    done = run_cli("run", file, "--out", tmp_path / "out")
    assert done.returncode == 0
    expected = [line[len("rhgame: warning: ") :] for line in done.stderr.splitlines()]
    assert len(expected) == 1 and "beta_strong" in expected[0]
    with pytest.warns(rhgame.ScenarioWarning) as caught:
        rhgame.run(str(file))
    assert [str(w.message) for w in caught] == expected
    sweep = f'base = "{file.as_posix()}"\n[axes]\n"game.a" = [0.5, 0.6]\n'
    with pytest.warns(rhgame.ScenarioWarning, match=r"cheap.toml: attacker.beta_strong = 1 is not greater"):
        rhgame.sweep(sweep)


def test_graph_files_resolve_against_the_scenarios_directory(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    example = ROOT / "examples" / "ten-graphml.toml"
    from_file = rhgame.Scenario.from_toml(example)
    assert from_file.to_dict()["graph"]["file"] == "graphs/ten.graphml"
    # The same text elsewhere: relative to dir, or to the current directory.
    monkeypatch.chdir(tmp_path)
    text = example.read_text()
    with pytest.raises(rhgame.ScenarioError) as caught:
        rhgame.Scenario.from_toml(text)
    assert caught.value.key == "graph.file"
    for again in (
        rhgame.Scenario.from_toml(text, dir=example.parent),
        rhgame.Scenario.from_dict(from_file.to_dict(), dir=str(example.parent)),
        pickle_round_trip(from_file),
    ):
        assert (again.n, again.edges, again.weights) == (from_file.n, from_file.edges, from_file.weights)


def pickle_round_trip(scenario: rhgame.Scenario) -> rhgame.Scenario:
    import pickle

    again = pickle.loads(pickle.dumps(scenario))
    assert isinstance(again, rhgame.Scenario)
    return again
