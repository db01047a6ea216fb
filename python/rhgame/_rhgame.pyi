"""Type stubs of the native module ``rhgame._rhgame`` (Rust, PyO3)."""

import os
from typing import Any, Callable, Dict, List, Mapping, Optional, Tuple, Union

__version__: str

class Scenario:
    """A rolling-horizon game scenario, checked: a connected graph with
    weights summing below one per agent, 1 <= T <= h, exact energies.

    Immutable; :meth:`replace` returns a new scenario.
    """

    @staticmethod
    def from_toml(
        source: Union[str, "os.PathLike[str]"],
        *,
        name: Optional[str] = None,
        dir: Union[str, "os.PathLike[str]", None] = None,
    ) -> "Scenario":
        """Reads a scenario file (a path: any ``os.PathLike``, or a str
        without a newline or ``=``) or TOML text (a str with either).

        ``name`` names the scenario in messages and summaries (default: the
        path as given, or ``<input>`` for text). Relative paths in the
        scenario (``graph.file``) resolve against the file's directory, or
        for text against ``dir`` (default: the current directory).

        Raises:
            ScenarioError: With the message ``rhgame run`` prints.
        """
    @staticmethod
    def from_dict(
        data: Mapping[str, Any],
        *,
        name: Optional[str] = None,
        dir: Union[str, "os.PathLike[str]", None] = None,
    ) -> "Scenario":
        """Builds a scenario from a dict of sections with the schema of
        scenario files (``{"graph": {...}, "initial": {...}, ...}``). Values
        may be Python or NumPy numbers, strings, booleans, lists and arrays;
        floats mean their shortest decimal (0.1 is exactly 1/10). A list of
        dicts is an array of tables: a player's private types are
        ``{"defender": {..., "types": [{"name": "weak", "prior": 0.9},
        {"name": "strong", "prior": 0.1, "kappa": 3.8}]}}``, the
        ``[[defender.types]]`` of a file. Relative paths (``graph.file``)
        resolve against ``dir`` (default: the current directory).

        Raises:
            ScenarioError: With the messages of a scenario file (without
                line numbers); ``file`` is ``name`` (default ``<dict>``). A
                value inside a type names the key of the types
                (``defender.types``) and, in the message, the type
                (``prior`` of ``defender.types`` item 2 ("strong")).
        """
    def to_toml(self) -> str:
        """The scenario as TOML text (``Scenario.from_toml`` reads it back)."""
    def to_dict(self) -> Dict[str, Any]:
        """The scenario as a dict of sections (``Scenario.from_dict`` reads it back)."""
    def replace(self, **values: Any) -> "Scenario":
        """A new scenario with dotted keys set, such as
        ``replace(**{"game.horizon": 3, "attacker.rho": 1.5})``; ``None``
        removes a key. A key of one private type is
        ``PLAYER.types.NAME.KEY`` (the sweeps' keys): ``replace(**{
        "defender.types.weak.prior": 0.3, "defender.types.strong.prior":
        0.7})`` sets both priors together (they must sum to 1), and
        ``"game.seed"``, ``"defender.type"`` and ``"defender.types"`` (a
        list of dicts) are keys too. The result is checked like a file.

        Raises:
            ScenarioError: An unknown key, a type the scenario does not
                list, or a value the file would refuse.
        """
    @property
    def file(self) -> str:
        """The file as given, or the scenario's name (``<input>``, ``<dict>``, ...)."""
    @property
    def n(self) -> int:
        """Number of agents n."""
    @property
    def m(self) -> int:
        """Number of edges m."""
    @property
    def edges(self) -> List[Tuple[int, int]]:
        """The edges e_0..e_{m-1}, 1-based pairs (i, j) with i < j."""
    @property
    def weights(self) -> List[float]:
        """The weights a_ij, in edge order."""
    @property
    def positions(self) -> List[Tuple[float, float]]:
        """Where each agent is drawn (``Run.plot_network``, the HTML report,
        ``network.svg``): a point (x, y) per agent in the unit square, y
        upwards; the graph's coordinates when it has them, else a
        deterministic force-directed layout (:attr:`layout` says which)."""
    @property
    def labels(self) -> Optional[List[Any]]:
        """The name of each agent in the graph the scenario was built from
        (the NetworkX nodes of ``from_networkx``; agent i is
        ``labels[i - 1]``), or ``None``."""
    def _with_labels(self, labels: List[Any]) -> "Scenario":
        """The scenario with ``labels`` naming its agents."""
    @property
    def layout(self) -> str:
        """How :attr:`positions` were decided, in words."""
    @property
    def x0(self) -> List[float]:
        """The initial states x[0]."""
    @property
    def horizon(self) -> int:
        """The horizon h."""
    @property
    def period(self) -> int:
        """The game period T."""
    @property
    def steps(self) -> int:
        """The number of simulated steps K."""
    @property
    def a(self) -> float:
        """The weight a of the state difference z."""
    @property
    def b(self) -> float:
        """The weight b of the agent-group index c."""
    @property
    def solver(self) -> str:
        """``"exact"``, ``"brute"`` or ``"bounded"``."""
    @property
    def attacker(self) -> Dict[str, float]:
        """``kappa, rho, beta, beta_strong`` (exact decimals, read as floats):
        those of the ``[attacker]`` section, which private types override."""
    @property
    def defender(self) -> Dict[str, float]:
        """``kappa, rho, beta`` (exact decimals, read as floats): those of
        the ``[defender]`` section, which private types override."""
    @property
    def types(self) -> Dict[str, Dict[str, Any]]:
        """The private types of each player that lists them (``{}`` without
        types), in the shape of ``summary.json``'s ``types``: ``{"defender":
        {"true": "weak", "types": [{"name": "weak", "prior": 0.9, "true":
        True, "kappa": 0.2, "rho": 0.1, "beta": 0.9}, {"name": "strong",
        ...}]}}``. ``"true"`` names the type nature drew; each type has
        every energy it plays with (its own, else the player's), the
        attacker's with ``beta_strong``."""
    @property
    def seed(self) -> int:
        """``game.seed``: the random stream the true types draw their moves
        from (default 0)."""
    @property
    def cluster_window(self) -> int:
        """W: link clusters are taken over the last W steps."""
    @property
    def cluster_tol(self) -> float:
        """State clusters: final states within this times the initial spread."""
    @property
    def max_nodes(self) -> int:
        """The search budget per game, in nodes."""
    @property
    def max_memory(self) -> int:
        """The solvers' memory budget per run, in bytes."""
    @property
    def warnings(self) -> List[str]:
        """Remarks on the paper's assumptions that the parameters break."""

class RunData:
    """The native results of one run; see :class:`rhgame.Run`."""

    def steps_columns(self) -> Dict[str, Tuple[str, list]]:
        """The columns of ``steps.csv``: name -> (type, values)."""
    def trajectory(self) -> List[List[float]]:
        """x[k] for k = 0..K."""
    def summary_json(self) -> str:
        """``summary.json``."""
    def edge_status(self) -> bytes:
        """Each edge's status at each step, edge after edge (0-3)."""
    def games_columns(self) -> Dict[str, Tuple[str, list]]:
        """``game, start, value, lower, upper, gap, stopped_by, nodes, seconds`` and the starting beliefs,
        one value per game: name -> (type, values)."""
    def beliefs_columns(self) -> Dict[str, Tuple[str, list]]:
        """``k`` and the belief columns, one value per k = 0..K (none
        without types): name -> (type, values)."""
    def report_html(self) -> str:
        """The run's HTML report, ``rhgame run --report``'s ``report.html``."""
    def caption(self) -> str:
        """The run's size and clock, as in its charts' titles."""
    def figure(
        self,
        kind: str,
        format: str,
        size: Optional[Tuple[int, int]] = None,
        dpi: float = 96.0,
        caption: Optional[str] = None,
        steps: Optional[List[int]] = None,
        attacked_only: Optional[bool] = None,
    ) -> bytes:
        """One chart of the run, as ``rhgame run`` draws it; see :meth:`rhgame.Run.figure`."""

def run(
    scenario: Scenario,
    solver: Optional[str] = None,
    threads: Optional[int] = None,
    progress: Optional[Callable[[Dict[str, Any]], None]] = None,
) -> RunData:
    """Runs the rolling-horizon game; see :func:`rhgame.run`."""

def analyze(
    scenario: Scenario,
    check: bool = False,
    theta_budget: int = 50_000_000,
    solver: Optional[str] = None,
    threads: Optional[int] = None,
) -> str:
    """``rhgame analyze --json``; see :func:`rhgame.analyze`."""

def sweep(
    source: Union[str, "os.PathLike[str]", Mapping[str, Any]],
    threads: Optional[int] = None,
    *,
    name: Optional[str] = None,
) -> Tuple[Dict[str, Tuple[str, list]], List[str]]:
    """The columns of ``cases.csv`` (name -> (type, values)) and the sweep's
    warnings; see :func:`rhgame.sweep`."""

def reproduce(
    names: List[str],
    out: str,
    quick: bool = False,
    threads: Optional[int] = None,
    readings: List[str] = ...,
    examples: Optional[str] = None,
    docs: Optional[str] = None,
) -> Tuple[
    str, str, int, float, List[Tuple[str, str, str, str, List[Tuple[str, str, str, bool]], int, float]], List[str]
]:
    """(out, mode, threads, seconds, per experiment (name, paper, word,
    text, claims (statement, threshold, rhgame, holds), runs, seconds), the
    lines ``rhgame reproduce`` prints); see :func:`rhgame.reproduce`."""

def bench(
    instances: List[str] = ...,
    reps: int = 3,
    brute_max_nodes: Optional[float] = None,
    write: Optional[str] = None,
    threads: Optional[int] = None,
) -> str:
    """The Markdown report of ``rhgame bench``; see :func:`rhgame.bench`."""
