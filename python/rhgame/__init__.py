"""rhgame: the rolling-horizon attack/recovery game on consensus networks.

The exact equilibrium solver and simulation of the ``rhgame`` Rust library,
for the game of Nugraha, Cetinkaya, Hayakawa, Ishii and Zhu, *A Rolling
Horizon Game Considering Network Effect in Cluster Forming for Dynamic
Resilient Multiagent Systems*: n agents run consensus over a graph, an
attacker jams edges under an energy budget, a defender recovers them, and
every T steps both play the subgame-perfect equilibrium of the game over the
next h steps.

>>> import rhgame
>>> scenario = rhgame.Scenario.from_toml("examples/path4.toml")  # doctest: +SKIP
>>> result = rhgame.run(scenario)                                # doctest: +SKIP
>>> result.trajectory.shape                                      # doctest: +SKIP
(21, 4)

Scenarios: :class:`Scenario` (``from_toml``, ``from_dict``, ``to_toml``,
``replace``), :func:`from_networkx`, :func:`from_adjacency`. Results:
:func:`run` (a :class:`Run`), :func:`analyze`, :func:`sweep`. The paper's
experiments and the benchmarks: :func:`reproduce` (a
:class:`Reproduction`), :func:`bench`. Errors:
:class:`ScenarioError`, :class:`BudgetError`; warnings:
:class:`ScenarioWarning`.
"""

from typing import Optional

from ._api import Clusters, Run, analyze, run, sweep
from ._graphs import from_adjacency, from_networkx
from ._lab import Claim, Reproduction, Verdict, bench, reproduce
from ._rhgame import Scenario, __version__
from .errors import BudgetError, ScenarioError, ScenarioWarning, SolverWarning


def _restore_scenario(text: str, name: str, dir: Optional[str], labels: Optional[list] = None) -> Scenario:
    """Unpickles a :class:`Scenario` (its TOML text, name, directory and
    agent labels)."""
    scenario = Scenario.from_toml(text, name=name, dir=dir)
    return scenario if labels is None else scenario._with_labels(labels)


__all__ = [
    "BudgetError",
    "Claim",
    "Clusters",
    "Reproduction",
    "Run",
    "Scenario",
    "ScenarioError",
    "ScenarioWarning",
    "SolverWarning",
    "Verdict",
    "__version__",
    "analyze",
    "bench",
    "from_adjacency",
    "from_networkx",
    "reproduce",
    "run",
    "sweep",
]
