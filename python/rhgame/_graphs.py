"""Scenarios from a NetworkX graph or an adjacency matrix (the network G
and weights a_ij of the paper's Sec. 2), checked like scenario files."""

from __future__ import annotations

from typing import Any, Dict, Hashable, List, Mapping, Sequence, Union

import numpy as np

from ._rhgame import Scenario
from .errors import ScenarioError

__all__ = ["from_adjacency", "from_networkx"]

StatesLike = Union[Sequence[float], np.ndarray, Mapping[Hashable, float]]
NodeStates = Union[StatesLike, str]


def _sections(
    graph: Dict[str, Any],
    x0: Any,
    attacker: Mapping[str, Any],
    defender: Mapping[str, Any],
    game: Mapping[str, Any],
    extra: Mapping[str, Any],
) -> Dict[str, Any]:
    data: Dict[str, Any] = {"graph": graph, "initial": {"x": x0}}
    data["attacker"] = dict(attacker)
    data["defender"] = dict(defender)
    data["game"] = dict(game)
    for section, values in extra.items():
        data[section] = dict(values)
    return data


def from_networkx(
    G: Any,
    *,
    x0: NodeStates,
    attacker: Mapping[str, Any],
    defender: Mapping[str, Any],
    game: Mapping[str, Any],
    weight: Union[str, float, None] = None,
    name: str = "<networkx>",
    **sections: Mapping[str, Any],
) -> Scenario:
    """A scenario on the undirected NetworkX graph ``G``.

    Agent ``i`` (1-based, as in every result) is ``list(G.nodes)[i - 1]``,
    and edge ``e_i`` is ``list(G.edges)[i]``. The scenario keeps the nodes
    as its :attr:`Scenario.labels`, so that a run's clusters and edge table
    can name them (``Run.clusters.labelled``, ``Run.edge_steps``).

    Args:
        G: An undirected ``networkx.Graph`` (not directed, not a multigraph).
        x0: The initial states: a sequence in node order, a mapping from
            node to state, or the name of a node attribute holding them.
        attacker: The ``[attacker]`` section: ``kappa, rho, beta, beta_strong``.
        defender: The ``[defender]`` section: ``kappa, rho, beta``.
        game: The ``[game]`` section: ``a, b, horizon, steps`` and the
            optional keys of scenario files.
        weight: The edge attribute holding a_ij (every edge must have it),
            or a number: the same a_ij on every edge. By default the
            attribute ``"weight"``, unless a ``graph`` section below gives
            the weights itself (``weights_scheme``, ``weight`` or
            ``weights``).
        name: The scenario's name in messages and summaries.
        **sections: Further sections of scenario files, as dicts. A
            ``graph`` section is merged into the graph built from ``G``
            (``{"weights_scheme": "metropolis"}``, ``{"weight_scale":
            0.5}``, ...); its ``n`` and ``edges`` come from ``G`` and may
            not be given.

    Raises:
        ScenarioError: As for a scenario file (the graph must be connected,
            every agent's weights must sum below 1, ...), or when ``G`` is
            directed, a multigraph, or an edge lacks the weight attribute.
    """
    if G.is_directed():
        raise ScenarioError(
            name, "graph.edges", "the graph is directed; the game needs an undirected graph (use G.to_undirected())"
        )
    if G.is_multigraph():
        raise ScenarioError(
            name, "graph.edges", "the graph is a multigraph; the game needs a simple graph (use networkx.Graph(G))"
        )
    extra = dict(sections.pop("graph", {}))
    for key in ("n", "edges", "file"):
        if key in extra:
            raise ScenarioError(
                name, f"graph.{key}", f"`graph.{key}` comes from the NetworkX graph; remove it from graph="
            )
    own = [key for key in ("weights_scheme", "weight", "weights") if key in extra]
    if own and weight is not None:
        raise ScenarioError(
            name,
            f"graph.{own[0]}",
            f"graph= gives the weights (`graph.{own[0]}`) and so does weight={weight!r}; keep one of them",
        )
    if weight is None and not own:
        weight = "weight"
    nodes = list(G.nodes)
    index = {node: i + 1 for i, node in enumerate(nodes)}
    edges: List[List[int]] = []
    weights: List[Any] = []
    for u, v, attrs in G.edges(data=True):
        edges.append([index[u], index[v]])
        if isinstance(weight, str):
            if weight not in attrs:
                raise ScenarioError(
                    name,
                    "graph.weights",
                    f"edge {u!r}-{v!r} has no {weight!r} attribute; set it on every edge, or pass a number "
                    "as weight= for the same a_ij on every edge",
                )
            weights.append(attrs[weight])
    graph: Dict[str, Any] = {"n": len(nodes), "edges": edges}
    if isinstance(weight, str):
        graph["weights"] = weights
    elif weight is not None:
        graph["weight"] = weight
    graph.update(extra)
    if isinstance(x0, str):
        attribute = x0
        x0 = {node: data[attribute] for node, data in G.nodes(data=True) if attribute in data}
        where = f"attribute {attribute!r}"
    else:
        where = "x0"
    if isinstance(x0, Mapping):
        missing = [node for node in nodes if node not in x0]
        if missing:
            raise ScenarioError(
                name, "initial.x", f"{where} has no state for node {missing[0]!r}; give one initial state per node"
            )
        states: Any = [x0[node] for node in nodes]
    else:
        states = x0
    try:
        scenario = Scenario.from_dict(_sections(graph, states, attacker, defender, game, sections), name=name)
        return scenario._with_labels(nodes)
    except ScenarioError as err:
        if not (isinstance(weight, str) and err.key == "graph.weights" and "sum to" in err.message):
            raise
        hint = (
            f"; the weights are G's edge attribute {weight!r}: pass weight= with an attribute holding a_ij "
            "or a number, or graph={'weights_scheme': 'metropolis'}"
        )
        raise ScenarioError(err.file, err.key, err.message + hint) from None


def from_adjacency(
    A: Any,
    *,
    x0: StatesLike,
    attacker: Mapping[str, Any],
    defender: Mapping[str, Any],
    game: Mapping[str, Any],
    name: str = "<adjacency>",
    **sections: Mapping[str, Any],
) -> Scenario:
    """A scenario on the graph of the symmetric weight matrix ``A``.

    Every nonzero off-diagonal entry ``A[i, j]`` (0-based) is an edge between
    agents ``i + 1`` and ``j + 1`` with weight a_ij = ``A[i, j]``; the
    diagonal is ignored. Edges are numbered in row-major order of the upper
    triangle: (1, 2), (1, 3), ..., (2, 3), ...

    Args:
        A: A square, symmetric array-like (a NumPy array, nested lists, or a
            SciPy sparse matrix) of finite numbers.
        x0: The initial states, one per row of ``A``.
        attacker: The ``[attacker]`` section: ``kappa, rho, beta, beta_strong``.
        defender: The ``[defender]`` section: ``kappa, rho, beta``.
        game: The ``[game]`` section: ``a, b, horizon, steps``, ...
        name: The scenario's name in messages and summaries.
        **sections: Further sections of scenario files, as dicts.

    Raises:
        ScenarioError: ``A`` is not square, not symmetric or not finite, or
            the scenario is invalid as a file would be.
    """
    if hasattr(A, "toarray"):
        A = A.toarray()
    try:
        a = np.asarray(A, dtype=np.float64)
    except (TypeError, ValueError) as err:
        raise ScenarioError(name, "graph.weights", f"the adjacency matrix is not an array of numbers: {err}") from None
    if a.ndim != 2 or a.shape[0] != a.shape[1]:
        raise ScenarioError(name, "graph.weights", f"the adjacency matrix must be square, found shape {a.shape}")
    n = a.shape[0]
    off = ~np.eye(n, dtype=bool)
    bad = np.argwhere(~np.isfinite(a) & off)
    if len(bad):
        i, j = (int(v) for v in bad[0])
        raise ScenarioError(
            name, "graph.weights", f"A[{i}, {j}] = {a[i, j]}; the weights a_ij must be finite numbers"
        )
    asymmetric = np.argwhere((a != a.T) & off)
    if len(asymmetric):
        i, j = (int(v) for v in asymmetric[0])
        raise ScenarioError(
            name,
            "graph.weights",
            f"the adjacency matrix is not symmetric: A[{i}, {j}] = {a[i, j]} but A[{j}, {i}] = {a[j, i]}; "
            "the weights a_ij of the undirected graph must be symmetric",
        )
    rows, cols = np.nonzero(np.triu(a, k=1))
    edges = [[int(i) + 1, int(j) + 1] for i, j in zip(rows, cols)]
    weights = [float(a[i, j]) for i, j in zip(rows, cols)]
    if not edges:
        raise ScenarioError(name, "graph.edges", "the adjacency matrix has no nonzero off-diagonal entry; a game needs at least one edge")
    graph: Dict[str, Any] = {"n": n, "edges": edges, "weights": weights}
    return Scenario.from_dict(_sections(graph, x0, attacker, defender, game, sections), name=name)
