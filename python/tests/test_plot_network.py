"""``Run.plot_network(k)``: the network at step k drawn with matplotlib, as
``network.svg`` and the HTML report draw it. Every edge's artist has the
status of steps.csv row k, the agents the viridis colour of x_i[k] over the
run's state range, the halos the components of G^D_k (computed here with
NetworkX from steps.csv's edge sets)."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Dict, List, Set

import numpy as np
import pytest

import rhgame

pytest.importorskip("matplotlib")
import matplotlib  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

from conftest import ROOT  # noqa: E402

EXAMPLES = ["examples/path4.toml", "examples/ten-graphml.toml"]


_RUNS: Dict[str, rhgame.Run] = {}


def _run(example: str) -> rhgame.Run:
    """The run of a shipped example, once per session."""
    if example not in _RUNS:
        _RUNS[example] = rhgame.run(str(ROOT / example))
    return _RUNS[example]


@pytest.fixture(scope="module")
def path4_run() -> rhgame.Run:
    return _run("examples/path4.toml")


def _pairs(cell: object) -> Set[str]:
    return set(str(cell).split()) if isinstance(cell, str) else set()


def _expected_status(run: rhgame.Run, k: int) -> Dict[str, str]:
    """Each edge's status word at k, from steps.csv's columns alone."""
    row = {c: run.steps[c][k] for c in ("strong", "normal", "recovered")}
    strong, normal, recovered = (_pairs(row[c]) for c in ("strong", "normal", "recovered"))
    out = {}
    for i, j in run.scenario.edges:
        e = f"{i}-{j}"
        # steps.csv's `normal` lists every normally attacked edge, the recovered ones too.
        out[e] = "strong" if e in strong else "recovered" if e in recovered else "normal" if e in normal else "up"
    return out


def _drawn(ax: "matplotlib.axes.Axes") -> Dict[str, List[str]]:
    """The artists by the first word of their gid."""
    found: Dict[str, List[str]] = {}
    for artist in ax.get_children():
        gid = artist.get_gid()
        if gid:
            kind, _, rest = gid.partition(" ")
            found.setdefault(kind, []).append(rest)
    return found


@pytest.mark.parametrize("example", EXAMPLES)
def test_each_step_draws_the_status_of_steps_csv(example: str, at_root: Path) -> None:
    run = _run(example)
    steps = run.scenario.steps
    seen = set()
    for k in sorted({0, 1, steps // 2, steps - 1}):
        ax = run.plot_network(k)
        edges = dict(rest.split(" ") for rest in _drawn(ax)["edge"])
        expected = _expected_status(run, k)
        assert edges == expected, f"k = {k}"
        seen |= set(expected.values())
        plt.close(ax.figure)
    # The runs chosen show more than one status, so the check means something.
    assert len(seen) >= 3, seen


@pytest.mark.parametrize("example", EXAMPLES)
def test_agents_follow_x_k_on_viridis_at_their_positions(example: str, at_root: Path) -> None:
    run = _run(example)
    x = run.trajectory
    lo, hi = float(x.min()), float(x.max())
    for k in (0, run.scenario.steps - 1):
        ax = run.plot_network(k)
        (agents,) = [a for a in ax.collections if a.get_gid() == "agents"]
        assert np.allclose(agents.get_offsets(), np.array(run.scenario.positions))
        want = matplotlib.colormaps["viridis"]((x[k] - lo) / (hi - lo))
        assert np.allclose(agents.get_facecolors(), want), f"k = {k}"
        plt.close(ax.figure)


def test_halos_are_the_link_clusters_of_the_step(at_root: Path) -> None:
    nx = pytest.importorskip("networkx")
    run = _run("examples/ten-graphml.toml")
    checked = 0
    for k in range(run.scenario.steps):
        row = {c: run.steps[c][k] for c in ("strong", "normal", "recovered")}
        cut = _pairs(row["strong"]) | (_pairs(row["normal"]) - _pairs(row["recovered"]))
        g = nx.Graph()
        g.add_nodes_from(range(1, run.scenario.n + 1))
        g.add_edges_from((i, j) for i, j in run.scenario.edges if f"{i}-{j}" not in cut)
        want = sorted(sorted(c) for c in nx.connected_components(g) if len(c) >= 2)
        if checked >= 6 or (k % 7 and len(want) < 2):
            continue  # a few steps, those with several clusters among them
        ax = run.plot_network(k)
        halos = sorted(sorted(int(a) for a in rest.split()) for rest in _drawn(ax).get("cluster", []))
        assert halos == want, f"k = {k}"
        checked += 1
        plt.close(ax.figure)
    assert checked >= 3


def test_positions_are_the_layout_of_the_scenario(at_root: Path) -> None:
    a = rhgame.Scenario.from_toml("examples/ten-graphml.toml")
    b = rhgame.Scenario.from_toml("examples/ten-graphml.toml")
    assert a.positions == b.positions
    assert len(a.positions) == a.n
    assert all(0 <= px <= 1 and 0 <= py <= 1 for px, py in a.positions)
    assert "Fruchterman-Reingold" in a.layout
    # A geometric graph is drawn where its agents were placed.
    sensors = rhgame.Scenario.from_toml("examples/sensor-50.toml")
    assert "coordinates" in sensors.layout
    assert len(set(sensors.positions)) == sensors.n


def test_draws_on_given_axes(path4_run: rhgame.Run) -> None:
    figure, ax = plt.subplots()
    assert path4_run.plot_network(3, ax, title="step three") is ax
    assert ax.get_title() == "step three"
    plt.close(figure)


def test_bad_steps_are_refused(path4_run: rhgame.Run) -> None:
    with pytest.raises(ValueError, match=r"k = 20 is not a step of the run \(0 <= k < K = 20\)"):
        path4_run.plot_network(20)
    with pytest.raises(ValueError, match=r"k = -1"):
        path4_run.plot_network(-1)
    with pytest.raises(TypeError, match=r"k must be an integer step, not float"):
        path4_run.plot_network(1.5)  # type: ignore[arg-type]
    assert path4_run.plot_network(np.int64(2)) is not None


def test_needs_matplotlib(path4_run: rhgame.Run, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    with pytest.raises(ImportError, match=r"Run.plot_network needs matplotlib"):
        path4_run.plot_network(0)


def test_plot_edges_can_keep_only_the_edges_ever_attacked(at_root: Path) -> None:
    run = _run("examples/ten-graphml.toml")
    status = run.edge_status()
    attacked = [f"{i}-{j}" for e, (i, j) in enumerate(run.scenario.edges) if (status[e] != 0).any()]
    assert 0 < len(attacked) < run.scenario.m
    ax = run.plot_edges(attacked_only=True)
    assert [t.get_text() for t in ax.get_yticklabels()] == list(reversed(attacked))
    assert f"the {len(attacked)} of {run.scenario.m} edges ever attacked" in ax.get_title()
    plt.close(ax.figure)
    # Up to 40 edges, every edge by default.
    ax = run.plot_edges()
    assert len(ax.get_yticklabels()) == run.scenario.m
    plt.close(ax.figure)


def test_plot_states_tells_many_agents_apart(at_root: Path) -> None:
    # 10 agents: a legend inside the axes, one colour each.
    run = _run("examples/ten-graphml.toml")
    ax = run.plot_states()
    lines = ax.get_lines()
    assert len(lines) == 10 and len({line.get_color() for line in lines}) == 10
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [f"agent {i}" for i in range(1, 11)]
    plt.close(ax.figure)
    # 50 agents: no legend, a colour bar by agent, no two lines alike.
    sensors = _run("examples/sensor-50.toml")
    ax = sensors.plot_states()
    lines = ax.get_lines()
    assert len(lines) == 50 and ax.get_legend() is None
    styles = {(tuple(matplotlib.colors.to_rgba(line.get_color())), line.get_linestyle()) for line in lines}
    assert len(styles) == 50
    assert [c.get_ylabel() for c in ax.figure.axes if c is not ax] == ["agent i"]
    plt.close(ax.figure)
    # 25 agents (sensor-50's first 25 states): the legend beside the axes, no style repeated.
    from rhgame import _plot

    ax = _plot.states(sensors.trajectory[:, :25], "part", None, None)
    lines = ax.get_lines()
    assert len({(line.get_color(), line.get_linestyle()) for line in lines}) == 25
    legend = ax.get_legend()
    assert legend is not None and legend.get_bbox_to_anchor().x0 > ax.get_window_extent().x1 - 1
    plt.close(ax.figure)
