"""Runs, analyses and sweeps: the library's results as NumPy arrays, pandas
tables and plain dicts, with the values of the command line's files."""

from __future__ import annotations

import json
import operator
import os
import sys
import warnings
from functools import cached_property
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Mapping, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _plot
from ._rhgame import Scenario
from ._rhgame import analyze as _analyze
from ._rhgame import run as _run
from ._rhgame import sweep as _sweep
from .errors import ScenarioWarning

if TYPE_CHECKING:
    import pandas
    from matplotlib.axes import Axes

__all__ = ["Clusters", "Run", "analyze", "run", "sweep"]

ScenarioLike = Union[Scenario, str, "os.PathLike[str]"]
"""A :class:`Scenario`, or what :meth:`Scenario.from_toml` reads: a path or TOML text."""

#: The dtype of a column of each type of the file formats (``rhgame::format``):
#: integers, floats and exact decimals (energies) as numbers, booleans as
#: booleans, text and edge sets ("1-2 3-4") as strings.
DTYPES: Dict[str, Any] = {
    "integer": np.int64,
    "float": np.float64,
    "decimal": np.float64,
    "bool": np.bool_,
    "text": object,
    "edge_set": object,
}


def _scenario(scenario: ScenarioLike) -> Scenario:
    return scenario if isinstance(scenario, Scenario) else Scenario.from_toml(scenario)


def _columns(raw: Mapping[str, Any]) -> Dict[str, np.ndarray]:
    """The native module's columns (name -> (type, values)) as arrays, each
    of the dtype of its type."""
    return {name: np.array(values, dtype=DTYPES[kind]) for name, (kind, values) in raw.items()}


def _table(columns: Dict[str, np.ndarray]) -> Union["pandas.DataFrame", Dict[str, np.ndarray]]:
    """A DataFrame of the columns when pandas is installed, else the dict."""
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


class Clusters(NamedTuple):
    """The clusters a run ends with (paper Sec. 3), 1-based agents as in
    ``summary.json``: agent ``i`` is the ``i``-th agent of the scenario (for
    :func:`rhgame.from_networkx`, ``list(G.nodes)[i - 1]``)."""

    by_links: List[List[int]]
    """Components of the union of G^D_k over the last ``cluster_window`` steps."""
    by_state: List[List[int]]
    """Agents whose final states agree within ``cluster_tol`` times the initial spread."""
    consensus: bool
    """True iff the link clusters number one."""


class Run:
    """One rolling-horizon run of a scenario (paper Secs. 2.1 and 4), as
    returned by :func:`run`.

    Its values are those of the files ``rhgame run`` writes: :attr:`steps`
    holds ``steps.csv``, :attr:`trajectory` ``trajectory.csv`` and
    :attr:`summary` ``summary.json``; :attr:`games` has a row per game and
    :attr:`beliefs` the public belief about the players' private types.
    """

    def __init__(self, data: Any, scenario: Scenario) -> None:
        self._data = data
        self.scenario: Scenario = scenario
        """The scenario that was run."""

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"<rhgame.Run {s['scenario']}: K={s['steps']}, total applied utility "
            f"{s['total_applied_utility']}, {len(s['clusters_by_links'])} link cluster(s)>"
        )

    @cached_property
    def trajectory(self) -> np.ndarray:
        """The states x[k], shape (K+1, n): row k is x[k] for k = 0..K."""
        x = np.array(self._data.trajectory(), dtype=np.float64).reshape(-1, self.scenario.n)
        x.setflags(write=False)
        return x

    @cached_property
    def steps(self) -> Union["pandas.DataFrame", Dict[str, np.ndarray]]:
        """One row per step k, with exactly the columns and values of
        ``steps.csv``: ``k, strong, normal, recovered, attacker_cost,
        defender_cost, attacker_energy, defender_energy, z, c, groups,
        applied_utility``, ``defender_utility`` (r^D_k) in a general-sum
        game, and with private types ``belief_attacker_NAME`` /
        ``belief_defender_NAME`` (for each type of a player that lists
        types, the public belief mu_k that the player is of that type,
        before acting at k).

        Edge sets are strings of space-separated 1-based ``i-j`` pairs (empty
        when none); energies and costs are the exact decimals read as floats;
        ``z`` is z_k, ``c`` is c(G^D_k), ``groups`` its number of components.
        Each column has the dtype of its type in the file format
        (:data:`DTYPES`): ``k``, ``c`` and ``groups`` int64, edge sets
        object, the others float64. A pandas DataFrame when pandas is
        installed, else a dict of NumPy arrays by column.
        """
        return _table(_columns(self._data.steps_columns()))

    @cached_property
    def summary(self) -> Dict[str, Any]:
        """The content of ``summary.json``: ``scenario, n, m, horizon, period,
        steps, total_applied_utility, final_z, final_groups,
        clusters_by_links, clusters_by_state, consensus, actions,
        final_attacker_energy, final_defender_energy, solver, warnings``,
        ``model``, ``timing`` and ``games``; with private types also ``seed``,
        ``types`` (each type's prior, final posterior and whether it is the
        true one) and each game's starting ``belief``."""
        summary: Dict[str, Any] = json.loads(self._data.summary_json())
        return summary

    @property
    def clusters(self) -> Clusters:
        """The final clusters, by links and by state (1-based agents)."""
        s = self.summary
        return Clusters(s["clusters_by_links"], s["clusters_by_state"], s["consensus"])

    @property
    def labelled_clusters(self) -> Clusters:
        """:attr:`clusters` with each agent given by its label in the graph
        the scenario was built from (:attr:`Scenario.labels`: the NetworkX
        nodes of :func:`rhgame.from_networkx`); by its 1-based number when
        the scenario has no labels."""
        c = self.clusters
        labels = self.scenario.labels
        if labels is None:
            return c

        def named(groups: List[List[int]]) -> List[List[Any]]:
            return [[labels[i - 1] for i in group] for group in groups]

        return Clusters(named(c.by_links), named(c.by_state), c.consensus)

    @cached_property
    def edge_steps(self) -> Union["pandas.DataFrame", Dict[str, np.ndarray]]:
        """The status of every edge at every step in long ("tidy") form: one
        row per (k, edge), k = 0..K-1 and the edges in edge order within
        each k. Columns ``k`` (int64), ``edge`` (``"i-j"`` as in
        ``steps.csv``), ``i`` and ``j`` (1-based agents, int64),
        ``status`` (``up``, ``recovered``, ``normal`` or ``strong``, the
        words of the HTML report's ``data-status``; ``normal`` is normally
        attacked and not recovered); and, when the scenario has
        :attr:`Scenario.labels`, ``u`` and ``v``, the labels of i and j.
        A pandas DataFrame when pandas is installed, else a dict of NumPy
        arrays by column."""
        status = self.edge_status()  # (m, K)
        m, steps = status.shape
        edges = self.scenario.edges
        words = np.array(["up", "recovered", "normal", "strong"], dtype=object)
        columns: Dict[str, np.ndarray] = {
            "k": np.repeat(np.arange(steps, dtype=np.int64), m),
            "edge": np.array([f"{i}-{j}" for i, j in edges] * steps, dtype=object),
            "i": np.tile(np.array([i for i, _ in edges], dtype=np.int64), steps),
            "j": np.tile(np.array([j for _, j in edges], dtype=np.int64), steps),
            "status": words[status.T.reshape(-1)],
        }
        labels = self.scenario.labels
        if labels is not None:
            u = np.empty(m, dtype=object)
            v = np.empty(m, dtype=object)
            for e, (i, j) in enumerate(edges):
                u[e], v[e] = labels[i - 1], labels[j - 1]
            columns["u"], columns["v"] = np.tile(u, steps), np.tile(v, steps)
        return _table(columns)

    @cached_property
    def games(self) -> Union["pandas.DataFrame", Dict[str, np.ndarray]]:
        """One row per game solved: ``game`` (l, from 1, int64), ``start``
        (t0, int64), ``value`` (the attacker's equilibrium utility U^A_l,
        with private types the value V_l of the game with the chance move;
        with the bounded solver its lower bound L, the value of the actions
        played), the bracket ``lower``, ``upper`` and ``gap`` (summary.json's
        ``lower``, ``upper`` and ``gap``: (U - L) / max(1, |U|); for the
        exact solvers the value twice and 0), ``stopped_by`` (what ended the
        bounded solver's anytime search: ``gap``, ``time``, ``nodes`` or
        ``exact``; empty without one), ``nodes`` (int64) and ``seconds``
        (the solver's); with private types
        also the public belief mu_{t0} the game started from, in the belief
        columns of :attr:`steps` (``belief_defender_weak``, ...; float64).
        A pandas DataFrame when pandas is installed, else a dict of NumPy
        arrays by column."""
        return _table(_columns(self._data.games_columns()))

    @cached_property
    def beliefs(self) -> Union["pandas.DataFrame", Dict[str, np.ndarray]]:
        """The public belief mu_k (docs/MODEL.md, "Incomplete
        information"), one row per k = 0..K: ``k`` (int64), then for each
        type of a player that lists types the probability that the player
        is of that type before acting at k, named as in :attr:`steps`
        (``belief_attacker_NAME``, then ``belief_defender_NAME``, in the
        order the types are listed; float64). Row 0 holds the priors, rows
        0..K-1 the belief columns of :attr:`steps`, and row K the final
        posterior, after the last step (``summary["types"]``' posteriors).
        Each player's probabilities sum to 1 in every row.

        Without private types there is no belief: the table has the column
        ``k`` only, and no rows. A pandas DataFrame when pandas is
        installed, else a dict of NumPy arrays by column.
        """
        return _table(_columns(self._data.beliefs_columns()))

    def edge_status(self) -> np.ndarray:
        """Each edge's status at each step, shape (m, K): 0 not attacked,
        1 recovered, 2 normally attacked and not recovered, 3 strongly
        attacked (the four lines of the paper's Figs. 2 and 4)."""
        status = np.frombuffer(self._data.edge_status(), dtype=np.uint8).astype(np.int8)
        return status.reshape(self.scenario.m, -1)

    def report_html(self) -> str:
        """The run's interactive HTML report, a self-contained page: the
        ``report.html`` that ``rhgame run --report`` writes for the same
        scenario (README, "The HTML report"). Each edge of the network is
        an element with ``data-edge="i-j"`` and ``data-status`` (``up``,
        ``recovered``, ``normal`` or ``strong``) for the step shown."""
        html: str = self._data.report_html()
        return html

    def report(self, path: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the run's interactive HTML report (:meth:`report_html`)
        into the file ``path``."""
        with open(path, "w", encoding="utf-8", newline="") as f:
            f.write(self.report_html())

    def figure(
        self,
        kind: str,
        path: Union[str, "os.PathLike[str]", None] = None,
        *,
        format: Optional[str] = None,
        size: Optional[Tuple[int, int]] = None,
        dpi: float = 96.0,
        title: Optional[str] = None,
        steps: Optional[Sequence[int]] = None,
        attacked_only: Optional[bool] = None,
    ) -> Optional[bytes]:
        """One chart of the run as ``rhgame run`` draws it (README,
        "Figures"): ``kind`` is ``"states"``, ``"edges"``, ``"network"`` or
        ``"beliefs"`` (private types only). Written to ``path`` in the
        format its extension names (``.svg``, ``.png``, ``.pdf``), or
        returned as bytes when ``path`` is ``None`` (``format`` then names
        it, default ``"svg"``). ``size`` is (width, height) in SVG units
        (1/96 inch, 300 to 8192 a side; default: the chart's own), ``dpi``
        the PNG's resolution (10 to 1200), ``title`` the part of the title
        in brackets (default: the run's size and clock), ``steps`` the
        steps of the network chart (default: first, middle, last),
        ``attacked_only`` the edge chart's rows (``None``: only the edges
        ever attacked above 40 edges). The notation (``x_i[k]``,
        ``G^D_k``, ``rho_A``) is typeset in all three formats."""
        if format is None:
            if path is None:
                format = "svg"
            else:
                ext = os.path.splitext(os.fspath(path))[1].lower().lstrip(".")
                if ext not in ("svg", "png", "pdf"):
                    raise ValueError(
                        f"path {os.fspath(path)!r}: the file name must end in .svg, .png or .pdf, "
                        "which decides the format"
                    )
                format = ext
        data: bytes = bytes(
            self._data.figure(
                kind,
                format,
                None if size is None else (int(size[0]), int(size[1])),
                float(dpi),
                title,
                None if steps is None else [int(k) for k in steps],
                attacked_only,
            )
        )
        if path is None:
            return data
        with open(path, "wb") as f:
            f.write(data)
        return None

    def _repr_html_(self) -> str:
        """The report for Jupyter: the page in an ``<iframe srcdoc>``, so
        that its script and style stay apart from the notebook's (the
        attribute in single quotes, the page's own markup left as is)."""
        page = self.report_html().replace("&", "&amp;").replace("'", "&#39;")
        return (
            "<iframe srcdoc='" + page + "' style=\"width: 100%; height: 900px; border: 0\""
            " sandbox=\"allow-scripts\" title=\"rhgame report\"></iframe>"
        )

    def plot_states(self, ax: Optional["Axes"] = None, *, title: Optional[str] = None) -> "Axes":
        """Plots the agent states x_i[k] over k, one line per agent (the
        paper's Figs. 1 and 3) on ``ax`` (a new figure when ``None``) and
        returns the axes: a legend inside the axes up to 10 agents, beside
        them (colours and dashes that do not repeat) up to 30, and a colour
        bar by agent number beyond. Needs matplotlib."""
        return _plot.states(self.trajectory, _plot.math_caption(self._data.caption()), ax, title)

    def plot_edges(
        self, ax: Optional["Axes"] = None, *, title: Optional[str] = None, attacked_only: Optional[bool] = None
    ) -> "Axes":
        """Plots each edge's status over k (the paper's Figs. 2 and 4) as the
        command line's edge chart draws it: a thick black line when not
        attacked, a blue double line when recovered, red dashes when
        normally attacked and not recovered, a purple cross (no line) when
        strongly attacked; every step drawn on its own. One row per edge,
        the first on top; with ``attacked_only`` only the edges attacked at
        some step (``None``: so above 40 edges, as ``edges.svg``); returns
        the axes. Needs matplotlib."""
        status, edges = self.edge_status(), self.scenario.edges
        if attacked_only is None:
            attacked_only = len(edges) > _plot.ATTACKED_ONLY_ABOVE
        name = _plot.math_caption(self._data.caption())
        rows = [e for e in range(len(edges)) if (status[e] != _plot.INTACT).any()]
        if attacked_only and 0 < len(rows) < len(edges):
            if title is None:
                title = f"Edges of $G^D_k$ by status (the {len(rows)} of {len(edges)} edges ever attacked; {name})"
            status, edges = status[rows], [edges[e] for e in rows]
        return _plot.edges(status, edges, name, ax, title)

    def plot_network(self, k: int, ax: Optional["Axes"] = None, *, title: Optional[str] = None) -> "Axes":
        """Draws the network at step ``k`` (0 <= k < K) with matplotlib, as
        ``network.svg`` and the HTML report draw it: the agents where
        :attr:`Scenario.positions` puts them, filled by x_i[k] on viridis
        over the run's whole state range (with a colour bar); each edge in
        the style of its status at k (as :meth:`plot_edges`); each link
        cluster of G^D_k under a light halo. On ``ax`` (a new figure when
        ``None``); returns the axes. Each edge's artist has the ``gid``
        ``"edge i-j STATUS"`` (the report's ``data-status`` words). Needs
        matplotlib."""
        status = self.edge_status()
        steps = status.shape[1]
        try:
            k = operator.index(k)
        except TypeError:
            raise TypeError(f"plot_network: k must be an integer step, not {type(k).__name__}") from None
        if not 0 <= k < steps:
            raise ValueError(f"plot_network: k = {k} is not a step of the run (0 <= k < K = {steps})")
        name = _plot.math_caption(self._data.caption())
        codes = [int(c) for c in status[:, k]]
        return _plot.network(
            self.scenario.positions, self.scenario.edges, codes, self.trajectory, k, name, ax, title
        )


#: What ``run(..., progress=)`` hands its function, about every quarter second.
Progress = Dict[str, Any]


def _progress_function(progress: Any) -> Tuple[Optional[Callable[[Progress], None]], Callable[[], None]]:
    """The function to report progress to for ``progress=`` (``None``,
    ``False``, ``True`` or a callable), and what to call at the end."""
    if progress is None or progress is False:
        return None, lambda: None
    if callable(progress):
        return progress, lambda: None
    if progress is not True:
        raise TypeError(f"progress must be True, False, None or a function of one dict, not {type(progress).__name__}")
    try:
        from tqdm.auto import tqdm
    except ImportError:
        shown = {"line": ""}

        def to_stderr(p: Progress) -> None:
            line = f"rhgame: {p['games_done']}/{p['games']} games, {p['nodes']:,} nodes, {p['seconds']:.0f} s"
            if p["lower"] is not None:
                line += f", game's bracket [{p['lower']:.6g}, {p['upper']:.6g}]"
            sys.stderr.write("\r" + line.ljust(len(shown["line"])))
            sys.stderr.flush()
            shown["line"] = line

        def end_line() -> None:
            if shown["line"]:
                sys.stderr.write("\n")
                sys.stderr.flush()

        return to_stderr, end_line
    bar = None

    def to_bar(p: Progress) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=p["games"], unit="game", desc="rhgame")
        bar.n = p["games_done"]
        bar.set_postfix(nodes=f"{p['nodes']:.3g}", refresh=False)
        bar.refresh()

    def close_bar() -> None:
        if bar is not None:
            bar.close()

    return to_bar, close_bar


def run(
    scenario: ScenarioLike,
    solver: Optional[str] = None,
    threads: Optional[int] = None,
    *,
    progress: Union[bool, None, Callable[[Progress], None]] = None,
) -> Run:
    """Runs the rolling-horizon game of ``scenario`` (paper Secs. 2.1 and 4).

    Args:
        scenario: A :class:`Scenario`, or a scenario file's path or TOML text.
        solver: ``"exact"``, ``"brute"`` or ``"bounded"``; ``None`` uses
            the scenario's ``game.solver`` (default ``"exact"``). The exact
            and brute-force solvers give the same equilibrium; the bounded
            one, for networks too large for them, a bracket [L, U] on each
            game's value (``Run.games``), tightened within ``game.gap``,
            ``game.time_limit`` and ``game.node_limit``.
        threads: Threads for the search; ``None`` uses every core. The
            results do not depend on it.
        progress: ``True`` shows the progress of a long solve (a ``tqdm``
            bar when tqdm is installed, else a line on stderr); a function
            is called about every quarter second with a dict:
            ``games_done``, ``games``, ``nodes`` (visited so far, as the
            command line's bar counts them), ``seconds``, and ``lower`` and
            ``upper`` (the bounded solver's bracket on the game being
            solved, else ``None``); an exception it raises stops the run.
            The results do not depend on it.

    Warns:
        ScenarioWarning: For each of the paper's assumptions the scenario breaks.
        SolverWarning: When the solver remarks on a game before searching it
            (an exact search estimated at 2e7 nodes or more, naming
            ``solver = "bounded"``), as soon as it does.

    Raises:
        ScenarioError: ``scenario`` is a path or text that is not a valid
            scenario.
        BudgetError: A game needs more than ``game.max_nodes`` search nodes.
        KeyboardInterrupt: Ctrl-C during the solve.
    """
    s = _scenario(scenario)
    for remark in s.warnings:
        warnings.warn(f"{s.file}: {remark}", ScenarioWarning, stacklevel=2)
    report, finish = _progress_function(progress)
    try:
        return Run(_run(s, solver, threads, report), s)
    finally:
        finish()


def analyze(
    scenario: ScenarioLike,
    check: bool = False,
    *,
    theta_budget: int = 50_000_000,
    solver: Optional[str] = None,
    threads: Optional[int] = None,
) -> Dict[str, Any]:
    """The paper's theory for ``scenario`` (Secs. 5-7): the content of
    ``rhgame analyze --json``: ``n, m, lambda, theta, group_index,
    conditions, cluster_bound, recovery_interval``, ...

    Args:
        scenario: A :class:`Scenario`, or a scenario file's path or TOML text.
        check: Also run the scenario and put each prediction beside what
            happened (``rhgame analyze --check``).
        theta_budget: Search budget for Theta, in nodes.
        solver: The solver for ``check`` (``None``: the scenario's).
        threads: Threads for ``check``'s run (``None``: every core).

    Raises:
        ScenarioError: Invalid scenario, or numbers too large to compute exactly.
        BudgetError: Theta, or a game of ``check``'s run, over its budget.
    """
    s = _scenario(scenario)
    result: Dict[str, Any] = json.loads(_analyze(s, check, theta_budget, solver, threads))
    return result


def sweep(
    sweep: Union[str, "os.PathLike[str]", Mapping[str, Any]],
    threads: Optional[int] = None,
    *,
    name: Optional[str] = None,
) -> Union["pandas.DataFrame", Dict[str, np.ndarray]]:
    """Runs every case of a parameter sweep and returns its ``cases.csv``
    table: one row per case, columns ``case, point, state``, the axis and
    derived keys (``game.a``, ...), then ``total_applied_utility, final_z,
    clusters_by_links, clusters_by_state, consensus, normal_attacks,
    strong_attacks, recoveries, nodes``, and the columns a general-sum
    point (``total_defender_utility``) or ``report_steps`` (``strong_to_9``,
    ...) add.

    The table is the same, value for value, as the one ``rhgame sweep``
    writes, whatever the number of threads. Nothing is written to disk.
    Each column has the dtype of its type in the file format
    (:data:`DTYPES`): counts and indices int64, utilities and ``final_z``
    float64, ``consensus`` bool (1 or 0 in the file); an axis or derived
    key has the type of the scenario key (``game.horizon`` int64,
    ``game.a`` float64, named options such as ``model.attacker_ties``
    strings).

    Args:
        sweep: A sweep file's path, its TOML text, or a dict of the same
            schema (``{"base": "path4.toml", "axes": {...}, ...}``). The
            ``base`` of text or a dict is relative to the current directory.
        threads: Worker threads; ``None`` uses every core.
        name: The name of text or a dict in messages (default ``<input>``,
            ``<dict>``).

    Warns:
        ScenarioWarning: For each distinct remark on the grid points' scenarios.

    Raises:
        ScenarioError: An invalid sweep file, base scenario or grid point.
        BudgetError: A case needs more than ``game.max_nodes`` nodes.
        KeyboardInterrupt: Ctrl-C.
    """
    raw, remarks = _sweep(sweep, threads, name=name)
    for remark in remarks:
        warnings.warn(remark, ScenarioWarning, stacklevel=2)
    return _table(_columns(raw))
