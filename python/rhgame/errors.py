"""The exceptions of rhgame.

Every message is the one the ``rhgame`` command line prints after
``rhgame: error:``: ``str(err)`` is ``"FILE: message"``, naming the file (or
``<input>``, ``<dict>``, ``<networkx>``, ... for scenarios built in Python),
the key at fault and the fix.
"""

from __future__ import annotations

from typing import Optional

__all__ = ["BudgetError", "ScenarioError", "ScenarioWarning", "SolverWarning"]


class ScenarioError(ValueError):
    """A scenario or sweep that cannot be used: bad TOML, an unknown or
    missing key, a value of the wrong type or out of range, a disconnected
    graph, weights summing to 1 or more, ...

    Attributes:
        file: The file as given, or the name of a scenario built in Python
            (``<input>``, ``<dict>``, ``<networkx>``, ``<adjacency>``).
        key: The dotted key at fault (``"attacker.kappa"``), or ``None``.
        message: What is wrong and how to fix it, without the file name.
    """

    file: str
    key: Optional[str]
    message: str

    def __init__(self, file: str, key: Optional[str], message: str) -> None:
        super().__init__(file, key, message)
        self.file = file
        self.key = key
        self.message = message

    def __str__(self) -> str:
        return f"{self.file}: {self.message}" if self.file else self.message


class BudgetError(RuntimeError):
    """A search that would visit more nodes than its budget allows
    (``game.max_nodes`` for a game, ``theta_budget`` for Theta).

    Attributes:
        context: The file, and for a sweep the case, that failed (empty
            when the message names neither, as for a benchmark's run).
        message: The solver's explanation, with the budget and what to change.
    """

    context: str
    message: str

    def __init__(self, context: str, message: str) -> None:
        super().__init__(context, message)
        self.context = context
        self.message = message

    def __str__(self) -> str:
        return f"{self.context}: {self.message}" if self.context else self.message


class ScenarioWarning(UserWarning):
    """A scenario whose parameters break one of the paper's assumptions
    (``beta_strong > beta``, ``kappa >= rho``): it runs, and
    :func:`rhgame.run` and :func:`rhgame.sweep` warn as the command line
    does (``"FILE: remark"``)."""


class SolverWarning(UserWarning):
    """A remark of the solver on a game about to be solved, raised by
    :func:`rhgame.run` as soon as it is made, before the search: an exact
    search that will be long ("the exact search needs about 2.9e7 nodes
    ...; consider solver = \"bounded\""), as the command line prints it on
    stderr and ``summary.json`` lists it (``"FILE: remark"``)."""
