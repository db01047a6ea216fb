"""The first game of a rhgame scenario as an OpenSpiel game, solved by OpenSpiel's alpha-beta or sequence-form LP.

This is the peer of rhgame's exact solver in BENCHMARKS.md ("OpenSpiel"): the
first rolling-horizon game of docs/MODEL.md (Secs. 1-4 there; the paper's
Secs. 2-4), written the way a researcher would write it for a general game
library, a Python `pyspiel.Game` with its `pyspiel.State`, and solved by
`open_spiel.python.algorithms.minimax.alpha_beta_search`. OpenSpiel 2.0's
`pyspiel` has no binding of the C++ `AlphaBetaSearch`, so the Python
alpha-beta of `open_spiel.python.algorithms.minimax` is the one that can
solve a Python game; it calls the game through pyspiel's `State` API
(`clone`, `legal_actions`, `apply_action`, `player_return`) like any other.

The game (docs/MODEL.md, its default reading, sections 1-5, and the uniform
zero-sum game form; other readings and forms are refused): two players, zero-sum, perfect
information, sequential. At each of the h steps the attacker (player 0,
maximising) picks disjoint edge sets (S, N) with beta_strong |S| + beta |N|
<= e_A, then the defender (player 1) picks D, a subset of N, with
beta_D |D| <= e_D. The step removes S and N \\ D from G, moves the states by
the consensus step x_i += sum_j a_ij (x_j - x_i) over the edges left, and
pays the attacker r = a z - b c, where z = x^T L x after the step (L the
Laplacian of the complete graph, or of G with z_laplacian = "graph") and c
the agent-group index of the graph left. Energies are exact fractions of
the decimal text of the file: e <- e - cost + rho. The terminal returns are
U^A = r_0 + ... + r_{h-1} for the attacker and -U^A for the defender.

With private types (docs/MODEL.md, "Incomplete information") the game is
one of imperfect information: a chance node first draws the type profile
(attacker type i, defender type j, independently: probability p_i q_j),
then the h steps above, each type's moves those its own energy affords and
each type's energy following its own kappa, rho and costs. A player's
information state is its own type and the public history of moves (for
the defender, the attack it replies to included). This game is solved by
`open_spiel.python.algorithms.sequence_form_lp.solve_zero_sum_game`
(Koller, Megiddo and von Stengel's sequence-form LPs; OpenSpiel hands
them to cvxpy, by default with ECOS), whose first value is the attacker's.

Action ids: an attack is S | N << m (bit i = edge e_i, in the file's edge
order), a recovery is D; legal actions are listed in increasing id, as
OpenSpiel asks, so alpha-beta tries "no attack" first and, among attacks,
those with fewer normal jams first.

Commands (run through scripts/openspiel-peer, which installs OpenSpiel into
target/openspiel-venv):

  solve SCENARIO [--name NAME]    solve the first game, print one JSON line
                                  (instance, value, seconds, cpu_seconds,
                                  others_cores, nodes, moves, best_action,
                                  openspiel)
  first-game SCENARIO OUT         write a copy of SCENARIO whose run is the
                                  first game alone (game.steps = 1; rhgame's
                                  summary.json gives its value as
                                  games[0].value); print its shape (n, m, h)
  check-small --rhgame BIN        solve a few tiny scenarios both ways and
                                  compare the values (exit 1 on a mismatch)
  solve-types SCENARIO [--name NAME] [--lp-solver S]
                                  solve the first game with types by the
                                  sequence-form LP, print one JSON line
                                  (instance, shape, value, defender_value,
                                  seconds, cpu_seconds, others_cores,
                                  infosets, lp_solver, openspiel, cvxpy)
  random-types SEED OUT           write check-types' random instance of SEED
  check-types --rhgame BIN [--count N] [--seed S] [--lp-solver S]
                                  random tiny games with types (seeds S ..
                                  S+N-1) solved both ways; exit 1 when a
                                  value differs by more than 1e-6 relative
  types-bench --rhgame BIN --out FILE [--quick] [...]
                                  the benchmark of games with types; writes
                                  the "## Private types" section to FILE

Bad input: a message naming the file, the key and the problem, exit 2.
"""

import argparse
import decimal
import itertools
import json
import os
import random
import re
import subprocess
import sys
import tempfile
import time
import tomllib
from fractions import Fraction
from importlib import metadata
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# docs/MODEL.md, "Equal utilities".
TOLERANCE = 1e-9

# The largest number of edges whose attack ids (S | N << m < 4^m) fit
# OpenSpiel's int action count.
MAX_EDGES = 15


class InputError(Exception):
    """A scenario this script cannot read: the message names file and key."""


def agree(u, v):
    """docs/MODEL.md's equality of utilities: |u - v| <= 1e-9 max(1, |u|, |v|)."""
    return abs(u - v) <= TOLERANCE * max(1.0, abs(u), abs(v))


# ---------------------------------------------------------------------------
# Reading a scenario (the subset of rhgame's scenario files that this script
# supports; everything else is refused rather than read differently).

KEYS = {
    "graph": {
        "n",
        "edges",
        "kind",
        "file",
        "weight",
        "weights",
        "weights_scheme",
        "weight_scale",
        "m",
        "rows",
        "cols",
        "p",
        "seed",
    },
    "initial": {"x"},
    "attacker": {"kappa", "rho", "beta", "beta_strong", "horizon", "period", "a", "b", "cost_weight", "type", "types"},
    "defender": {"kappa", "rho", "beta", "horizon", "period", "a", "b", "cost_weight", "type", "types"},
    # period, steps and the rest do not change the first game.
    "game": {
        "a",
        "b",
        "horizon",
        "period",
        "steps",
        "z_laplacian",
        "solver",
        "cluster_window",
        "cluster_tol",
        "max_nodes",
        "max_memory",
        "seed",
    },
    "model": {"supply", "attacker_ties", "defender_ties", "z_state", "index", "last_game", "tie_tolerance"},
}

# The keys of other readings and game forms, with the value that keeps the
# default reading of the uniform zero-sum game ((section, key) of the
# default when it is another key's value).
DEFAULTS = {
    ("model", "supply"): "after_step",
    ("model", "attacker_ties"): "paper",
    ("model", "defender_ties"): "paper",
    ("model", "z_state"): "next",
    ("model", "index"): "groups_squared",
    ("model", "last_game"): "full",
    ("model", "tie_tolerance"): decimal.Decimal("1e-9"),
    ("graph", "weights_scheme"): "uniform",
    ("graph", "weight_scale"): 1,
    ("attacker", "horizon"): ("game", "horizon"),
    ("attacker", "period"): ("game", "period"),
    ("attacker", "a"): ("game", "a"),
    ("attacker", "b"): ("game", "b"),
    ("attacker", "cost_weight"): 0,
    ("defender", "horizon"): ("game", "horizon"),
    ("defender", "period"): ("game", "period"),
    ("defender", "a"): ("game", "a"),
    ("defender", "b"): ("game", "b"),
    ("defender", "cost_weight"): 0,
}


class Reader:
    """Typed access to the keys of one scenario file, with messages naming them."""

    def __init__(self, path):
        self.path = str(path)
        try:
            text = Path(path).read_text(encoding="utf-8")
        except OSError as e:
            raise InputError(f"{self.path}: cannot read the file: {e.strerror}") from None
        try:
            self.doc = tomllib.loads(text, parse_float=decimal.Decimal)
        except tomllib.TOMLDecodeError as e:
            raise InputError(f"{self.path}: TOML syntax: {e}") from None
        for section, value in self.doc.items():
            if section not in KEYS:
                raise InputError(f"{self.path}: unknown section [{section}]")
            if not isinstance(value, dict):
                raise InputError(f"{self.path}: {section} must be a table [{section}]")
            for key in value:
                if key not in KEYS[section]:
                    raise InputError(f"{self.path}: unknown key {section}.{key}")

    def defaults_only(self):
        """Refuses a key that selects another reading or game form."""
        for (section, key), default in DEFAULTS.items():
            if not self.has(section, key):
                continue
            if isinstance(default, tuple):
                default = self.raw(*default, 1 if default == ("game", "period") else None)
            value = self.raw(section, key)
            same = value == default if isinstance(default, str) else self.number(section, key) == default
            if not same:
                self.fail(
                    section,
                    key,
                    f"{shown(value)} selects another reading or game form than docs/MODEL.md's default "
                    f"(sections 1-5, the uniform zero-sum game), the only one this script implements; "
                    f"the default is {shown(default)}",
                )

    def fail(self, section, key, problem):
        raise InputError(f"{self.path}: {section}.{key}: {problem}")

    def has(self, section, key):
        return key in self.doc.get(section, {})

    def raw(self, section, key, default=None):
        table = self.doc.get(section, {})
        if key not in table:
            if default is None:
                self.fail(section, key, "missing (required)")
            return default
        return table[key]

    def number(self, section, key, value=None):
        """A finite number as written (int or Decimal)."""
        v = self.raw(section, key) if value is None else value
        if isinstance(v, bool) or not isinstance(v, (int, decimal.Decimal)) or not decimal.Decimal(v).is_finite():
            self.fail(section, key, f"expected a finite number, found {shown(v)}")
        return v

    def real(self, section, key, minimum=None, positive=False):
        """A number read as binary floating point (f64), as rhgame reads states and weights."""
        v = float(self.number(section, key))
        if positive and not v > 0:
            self.fail(section, key, f"must be > 0, found {v}")
        if minimum is not None and v < minimum:
            self.fail(section, key, f"must be >= {minimum}, found {v}")
        return v

    def exact(self, section, key, positive=False):
        """An energy: the exact decimal value of the text."""
        v = Fraction(self.number(section, key))
        if v < 0 or (positive and v == 0):
            self.fail(section, key, f"must be {'> 0' if positive else '>= 0'}, found {v}")
        return v

    def count(self, section, key, minimum):
        v = self.raw(section, key)
        if isinstance(v, bool) or not isinstance(v, int) or v < minimum:
            self.fail(section, key, f"expected an integer >= {minimum}, found {shown(v)}")
        return v


def shown(value):
    """A TOML value as the file wrote it, near enough for a message."""
    if isinstance(value, decimal.Decimal):
        return str(value).lower().replace("infinity", "inf")
    return json.dumps(value) if isinstance(value, (str, list, dict)) else repr(value)


def family(kind, n):
    """The edges (0-based) of a graph family, in rhgame's order."""
    path = [(i - 1, i) for i in range(1, n)]
    if kind == "path":
        return path
    if kind == "cycle":
        return path + ([(0, n - 1)] if n >= 3 else [])
    if kind == "complete":
        return [(i, j) for i in range(n) for j in range(i + 1, n)]
    if kind == "star":
        return [(0, j) for j in range(1, n)]
    return None


# docs/MODEL.md, "Incomplete information": a type's keys, how far one
# player's priors may sum from 1, and how many types a player may have.
TYPE_ENERGIES = {"attacker": ("kappa", "rho", "beta", "beta_strong"), "defender": ("kappa", "rho", "beta")}
PRIOR_TOLERANCE = 1e-9
MAX_TYPES = 16
TYPE_NAME = re.compile(r"^[A-Za-z0-9_-]+$")


class PlayerType:
    """One type of a player: its name, prior and energy parameters (exact)."""

    def __init__(self, name, prior, kappa, rho, beta, beta_strong=None):
        self.name, self.prior = name, prior
        self.kappa, self.rho, self.beta, self.beta_strong = kappa, rho, beta, beta_strong

    def __repr__(self):
        costs = f"beta={self.beta}" + ("" if self.beta_strong is None else f" beta_strong={self.beta_strong}")
        return f"{self.name} (prior {self.prior}: kappa={self.kappa} rho={self.rho} {costs})"


def player_types(r, section, spec):
    """The types of a player (`[[SECTION.types]]`), each with the player's
    own energy values where it gives none; one type, the player's own, when
    the scenario lists none."""
    own = {
        "kappa": spec.kappa_a if section == "attacker" else spec.kappa_d,
        "rho": spec.rho_a if section == "attacker" else spec.rho_d,
        "beta": spec.beta if section == "attacker" else spec.beta_d,
    }
    if section == "attacker":
        own["beta_strong"] = spec.beta_strong
    if not r.has(section, "types"):
        if r.has(section, "type"):
            r.fail(section, "type", f"names a type, but the scenario lists no [[{section}.types]]")
        return [PlayerType(section, 1.0, **own)]
    raw = r.raw(section, "types")
    if not isinstance(raw, list) or not raw or not all(isinstance(t, dict) for t in raw):
        r.fail(section, "types", f"expected one or more [[{section}.types]] tables")
    if len(raw) > MAX_TYPES:
        r.fail(section, "types", f"{len(raw)} types; at most {MAX_TYPES}")
    allowed = ("name", "prior") + TYPE_ENERGIES[section]
    types = []
    for k, table in enumerate(raw):
        where = f"types item {k + 1}"
        for key in table:
            if key not in allowed:
                r.fail(section, where, f"unknown key {key}; the keys of a type are {', '.join(allowed)}")
        name = table.get("name")
        if not isinstance(name, str) or not TYPE_NAME.match(name):
            r.fail(section, where, f"name must be letters, digits, _ or -, found {shown(name)}")
        if any(t.name == name for t in types):
            r.fail(section, where, f"the name {shown(name)} is used twice")
        if "prior" not in table:
            r.fail(section, where, "prior missing (required)")
        prior = float(r.number(section, "types", table["prior"]))
        if not prior > 0:
            r.fail(section, where, f"prior must be > 0, found {prior}")
        energies = dict(own)
        for key in TYPE_ENERGIES[section]:
            if key in table:
                v = Fraction(r.number(section, "types", table[key]))
                positive = key.startswith("beta")
                if v < 0 or (positive and v == 0):
                    r.fail(section, where, f"{key} must be {'> 0' if positive else '>= 0'}, found {v}")
                energies[key] = v
        types.append(PlayerType(name, prior, **energies))
    total = sum(t.prior for t in types)
    if abs(total - 1) > PRIOR_TOLERANCE:
        r.fail(section, "types", f"the priors sum to {total}, not 1 (within {PRIOR_TOLERANCE})")
    if r.has(section, "type"):
        drawn = r.raw(section, "type")
        if not any(t.name == drawn for t in types):
            r.fail(section, "type", f"{shown(drawn)} is not the name of a type in [[{section}.types]]")
    return types


class Spec:
    """The first game of a scenario: everything the states share and never change."""

    def __init__(self, path):
        r = Reader(path)
        r.defaults_only()
        self.path = r.path
        self.n = n = r.count("graph", "n", 2)
        sources = [k for k in ("edges", "kind", "file") if r.has("graph", k)]
        if len(sources) != 1:
            r.fail("graph", "edges", "give exactly one of graph.edges, graph.kind or graph.file")
        if sources[0] == "file":
            r.fail("graph", "file", "graph files are not read by this script; list the edges in graph.edges")
        if sources[0] == "kind":
            kind = r.raw("graph", "kind")
            edges = family(kind, n) if isinstance(kind, str) else None
            if edges is None:
                r.fail(
                    "graph",
                    "kind",
                    f"{shown(kind)} is not read by this script; use path, cycle, complete or star, or graph.edges",
                )
        else:
            raw = r.raw("graph", "edges")
            if not isinstance(raw, list):
                r.fail("graph", "edges", "expected a list of pairs such as [[1, 2], [2, 3]]")
            edges = []
            for pair in raw:
                ok = (
                    isinstance(pair, list)
                    and len(pair) == 2
                    and all(isinstance(a, int) and not isinstance(a, bool) for a in pair)
                )
                if not ok or not all(1 <= a <= n for a in pair) or pair[0] == pair[1]:
                    r.fail("graph", "edges", f"{shown(pair)} is not a pair of distinct agents 1..{n}")
                i, j = sorted(pair)
                if (i - 1, j - 1) in edges:
                    r.fail("graph", "edges", f"edge {i}-{j} is listed twice")
                edges.append((i - 1, j - 1))
        self.m = m = len(edges)
        if m > MAX_EDGES:
            r.fail(
                "graph",
                sources[0],
                f"{m} edges; this script encodes attacks as action ids below 4^m and takes at most {MAX_EDGES}",
            )
        if r.has("graph", "weight") == r.has("graph", "weights"):
            r.fail("graph", "weight", "give exactly one of graph.weight or graph.weights")
        if r.has("graph", "weight"):
            weights = [r.real("graph", "weight", positive=True)] * m
        else:
            raw = r.raw("graph", "weights")
            if not isinstance(raw, list) or len(raw) != m:
                r.fail("graph", "weights", f"expected a list of {m} weights, one per edge")
            weights = [float(r.number("graph", "weights", w)) for w in raw]
            if not all(w > 0 for w in weights):
                r.fail("graph", "weights", "every weight must be > 0")
        for extra in ("m", "rows", "cols", "p", "seed"):
            if r.has("graph", extra):
                r.fail("graph", extra, "only read with a graph kind this script does not support")
        degree = [0.0] * n
        for (i, j), w in zip(edges, weights, strict=True):
            degree[i] += w
            degree[j] += w
        for i, d in enumerate(degree):
            if not d < 1:
                r.fail("graph", "weight", f"the weights of agent {i + 1}'s edges sum to {d}, not below 1")
        if len(components(n, edges)) != 1:
            r.fail("graph", sources[0], "the graph is not connected")
        self.edges = [(i, j, w) for (i, j), w in zip(edges, weights, strict=True)]
        self.edge_names = [f"{i + 1}-{j + 1}" for i, j in edges]

        x = r.raw("initial", "x")
        if not isinstance(x, list) or len(x) != n:
            r.fail("initial", "x", f"expected a list of {n} numbers, one per agent")
        self.x0 = tuple(float(r.number("initial", "x", v)) for v in x)

        self.kappa_a = r.exact("attacker", "kappa")
        self.rho_a = r.exact("attacker", "rho")
        self.beta = r.exact("attacker", "beta", positive=True)
        self.beta_strong = r.exact("attacker", "beta_strong", positive=True)
        self.kappa_d = r.exact("defender", "kappa")
        self.rho_d = r.exact("defender", "rho")
        self.beta_d = r.exact("defender", "beta", positive=True)
        # Private types (docs/MODEL.md, "Incomplete information"): one
        # PlayerType per type; a player without `types` has one, its own.
        self.has_types = r.has("attacker", "types") or r.has("defender", "types")
        self.attacker_types = player_types(r, "attacker", self)
        self.defender_types = player_types(r, "defender", self)

        self.a = r.real("game", "a", minimum=0.0)
        self.b = r.real("game", "b", minimum=0.0)
        self.horizon = r.count("game", "horizon", 1)
        laplacian = r.raw("game", "z_laplacian", "complete")
        if laplacian not in ("complete", "graph"):
            r.fail("game", "z_laplacian", f'expected "complete" or "graph", found {shown(laplacian)}')
        if laplacian == "complete":
            self.z_pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
        else:
            self.z_pairs = [(i, j) for i, j, _ in self.edges]

        self.full = (1 << m) - 1
        self._attacks = {}
        self._replies = {}
        self._groups = {}
        # Counters of the search: steps (a pair of moves applied to a
        # state, rhgame's node) and single moves applied.
        self.steps_applied = 0
        self.moves_applied = 0

    def attacks(self, e_a, beta_strong=None, beta=None):
        """The attacker's affordable moves at energy e_a (with the given
        costs, by default the scenario's), as sorted action ids."""
        if beta_strong is None:
            beta_strong, beta = self.beta_strong, self.beta
        key = (e_a, beta_strong, beta)
        moves = self._attacks.get(key)
        if moves is None:
            bits = [1 << i for i in range(self.m)]
            moves = []
            for ns in range(self.m + 1):
                if ns * beta_strong > e_a:
                    break
                for strong in itertools.combinations(range(self.m), ns):
                    s = sum(bits[i] for i in strong)
                    rest = [i for i in range(self.m) if not s >> i & 1]
                    for nn in range(len(rest) + 1):
                        if ns * beta_strong + nn * beta > e_a:
                            break
                        for normal in itertools.combinations(rest, nn):
                            moves.append(s | sum(bits[i] for i in normal) << self.m)
            moves.sort()
            self._attacks[key] = moves
        return moves

    def replies(self, normal, e_d, beta_d=None):
        """The defender's affordable recoveries of the normally jammed edges
        (recovery cost beta_d, by default the scenario's)."""
        if beta_d is None:
            beta_d = self.beta_d
        key = (normal, e_d, beta_d)
        moves = self._replies.get(key)
        if moves is None:
            jammed = [1 << i for i in range(self.m) if normal >> i & 1]
            moves = []
            for nd in range(len(jammed) + 1):
                if nd * beta_d > e_d:
                    break
                moves.extend(sum(c) for c in itertools.combinations(jammed, nd))
            moves.sort()
            self._replies[key] = moves
        return moves

    def group_index(self, active):
        """c(G') of the graph of the active edges (docs/MODEL.md, eq. (5))."""
        c = self._groups.get(active)
        if c is None:
            kept = [(i, j) for b, (i, j, _) in enumerate(self.edges) if active >> b & 1]
            c = sum(len(g) ** 2 for g in components(self.n, kept)) - self.n**2
            self._groups[active] = c
        return c

    def cost_a(self, action, beta_strong=None, beta=None):
        if beta_strong is None:
            beta_strong, beta = self.beta_strong, self.beta
        s, nrm = action & self.full, action >> self.m
        return beta_strong * s.bit_count() + beta * nrm.bit_count()

    def describe(self, action, player):
        def names(mask):
            return "{" + " ".join(self.edge_names[i] for i in range(self.m) if mask >> i & 1) + "}"

        if player == 0:
            return f"S={names(action & self.full)} N={names(action >> self.m)}"
        return f"D={names(action)}"


def components(n, edges):
    """The components of the graph on n agents with these edges."""
    parent = list(range(n))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i, j in edges:
        parent[root(i)] = root(j)
    groups = {}
    for i in range(n):
        groups.setdefault(root(i), []).append(i)
    return list(groups.values())


# ---------------------------------------------------------------------------
# The OpenSpiel game.


def make_game(spec):
    """The first game of `spec` as a pyspiel.Game."""
    import pyspiel

    n, h = spec.n, spec.horizon
    # States stay within [min x0, max x0] (weights sum below one), which
    # bounds z; c lies in [n - n^2, 0].
    spread = max(spec.x0) - min(spec.x0)
    bound = h * (spec.a * len(spec.z_pairs) * spread**2 + spec.b * (n * n - n)) + 1.0
    game_type = pyspiel.GameType(
        short_name="python_rhgame_first_game",
        long_name="rhgame first rolling-horizon game",
        dynamics=pyspiel.GameType.Dynamics.SEQUENTIAL,
        chance_mode=pyspiel.GameType.ChanceMode.DETERMINISTIC,
        information=pyspiel.GameType.Information.PERFECT_INFORMATION,
        utility=pyspiel.GameType.Utility.ZERO_SUM,
        reward_model=pyspiel.GameType.RewardModel.TERMINAL,
        max_num_players=2,
        min_num_players=2,
        provides_information_state_string=False,
        provides_information_state_tensor=False,
        provides_observation_string=False,
        provides_observation_tensor=False,
        parameter_specification={},
    )
    game_info = pyspiel.GameInfo(
        num_distinct_actions=4**spec.m,
        max_chance_outcomes=0,
        num_players=2,
        min_utility=-bound,
        max_utility=bound,
        utility_sum=0.0,
        max_game_length=2 * h,
    )

    class FirstGameState(pyspiel.State):
        """(x, e_A, e_D, steps played), and the attack awaiting its reply."""

        def __init__(self, game):
            # pyspiel's clone deep-copies these attributes: a few numbers and
            # a tuple; what never changes stays in `spec`.
            super().__init__(game)
            self._played = 0
            self._x = spec.x0
            self._e_a = spec.kappa_a
            self._e_d = spec.kappa_d
            self._attack = -1
            self._utility = 0.0

        def current_player(self):
            if self._played == spec.horizon:
                return pyspiel.PlayerId.TERMINAL
            return 0 if self._attack < 0 else 1

        def _legal_actions(self, player):
            if player == 0:
                return spec.attacks(self._e_a)
            return spec.replies(self._attack >> spec.m, self._e_d)

        def _apply_action(self, action):
            spec.moves_applied += 1
            if self._attack < 0:
                self._attack = action
                self._e_a = self._e_a - spec.cost_a(action) + spec.rho_a
                return
            spec.steps_applied += 1
            attack, self._attack = self._attack, -1
            removed = (attack & spec.full) | (attack >> spec.m & ~action)
            active = spec.full & ~removed
            x = self._x
            moved = list(x)
            for bit, (i, j, w) in enumerate(spec.edges):
                if active >> bit & 1:
                    flow = w * (x[j] - x[i])
                    moved[i] += flow
                    moved[j] -= flow
            self._x = tuple(moved)
            z = sum((moved[i] - moved[j]) ** 2 for i, j in spec.z_pairs)
            self._utility += spec.a * z - spec.b * spec.group_index(active)
            self._e_d = self._e_d - spec.beta_d * action.bit_count() + spec.rho_d
            self._played += 1

        def _action_to_string(self, player, action):
            return spec.describe(action, player)

        def is_terminal(self):
            return self._played == spec.horizon

        def returns(self):
            if self._played < spec.horizon:
                return [0.0, 0.0]
            return [self._utility, -self._utility]

        def __str__(self):
            x = ", ".join(repr(v) for v in self._x)
            return f"step {self._played}: x = [{x}], e_A = {self._e_a}, e_D = {self._e_d}"

    class FirstGame(pyspiel.Game):
        """The first game of a rhgame scenario."""

        def __init__(self):
            super().__init__(game_type, game_info, {})

        def new_initial_state(self):
            return FirstGameState(self)

    return FirstGame()


def make_types_game(spec, public=False):
    """The first game of `spec` with private types (docs/MODEL.md,
    "Incomplete information") as a pyspiel.Game.

    A chance node first draws the type profile (attacker type i, defender
    type j) with probability p_i q_j (outcome id i * (number of defender
    types) + j); then the h steps of the complete game, each type's moves
    those its own energy affords, each type's energy following its own
    kappa, rho and costs. A player's information state is its own type and
    the public history of moves (the attack it is to reply to included):
    `information_state_string`, through the game's observer.

    With `public`, each player's information state also names the other's
    type: the game in which nature's draw is seen by both (its value is the
    prior's average of the complete games' values), the reference that
    shows whether keeping the types private changes the value."""
    import numpy as np
    import pyspiel

    n, h = spec.n, spec.horizon
    attackers, defenders = spec.attacker_types, spec.defender_types
    profiles = [(i, j, a.prior * d.prior) for i, a in enumerate(attackers) for j, d in enumerate(defenders)]
    spread = max(spec.x0) - min(spec.x0)
    bound = h * (spec.a * len(spec.z_pairs) * spread**2 + spec.b * (n * n - n)) + 1.0
    game_type = pyspiel.GameType(
        short_name="python_rhgame_first_game_types",
        long_name="rhgame first rolling-horizon game with private types",
        dynamics=pyspiel.GameType.Dynamics.SEQUENTIAL,
        chance_mode=pyspiel.GameType.ChanceMode.EXPLICIT_STOCHASTIC,
        information=pyspiel.GameType.Information.IMPERFECT_INFORMATION,
        utility=pyspiel.GameType.Utility.ZERO_SUM,
        reward_model=pyspiel.GameType.RewardModel.TERMINAL,
        max_num_players=2,
        min_num_players=2,
        provides_information_state_string=True,
        provides_information_state_tensor=False,
        provides_observation_string=True,
        provides_observation_tensor=False,
        parameter_specification={},
    )
    game_info = pyspiel.GameInfo(
        num_distinct_actions=4**spec.m,
        max_chance_outcomes=len(profiles),
        num_players=2,
        min_utility=-bound,
        max_utility=bound,
        utility_sum=0.0,
        max_game_length=2 * h,
    )
    chance_outcomes = [(k, p) for k, (_, _, p) in enumerate(profiles)]

    class TypesState(pyspiel.State):
        """The type profile, (x, each drawn type's energy, steps played), the
        public history of moves and the attack awaiting its reply."""

        def __init__(self, game):
            super().__init__(game)
            self._types = None
            self._history = ()
            self._played = 0
            self._x = spec.x0
            self._e_a = self._e_d = None
            self._attack = -1
            self._utility = 0.0

        def current_player(self):
            if self._types is None:
                return pyspiel.PlayerId.CHANCE
            if self._played == h:
                return pyspiel.PlayerId.TERMINAL
            return 0 if self._attack < 0 else 1

        def chance_outcomes(self):
            return list(chance_outcomes)

        def _legal_actions(self, player):
            if player == 0:
                a = self._types[0]
                return spec.attacks(self._e_a, a.beta_strong, a.beta)
            return spec.replies(self._attack >> spec.m, self._e_d, self._types[1].beta)

        def _apply_action(self, action):
            if self._types is None:
                i, j, _ = profiles[action]
                self._types = (attackers[i], defenders[j])
                self._e_a, self._e_d = attackers[i].kappa, defenders[j].kappa
                return
            spec.moves_applied += 1
            self._history += (action,)
            a, d = self._types
            if self._attack < 0:
                self._attack = action
                self._e_a = self._e_a - spec.cost_a(action, a.beta_strong, a.beta) + a.rho
                return
            spec.steps_applied += 1
            attack, self._attack = self._attack, -1
            removed = (attack & spec.full) | (attack >> spec.m & ~action)
            active = spec.full & ~removed
            x = self._x
            moved = list(x)
            for bit, (i, j, w) in enumerate(spec.edges):
                if active >> bit & 1:
                    flow = w * (x[j] - x[i])
                    moved[i] += flow
                    moved[j] -= flow
            self._x = tuple(moved)
            z = sum((moved[i] - moved[j]) ** 2 for i, j in spec.z_pairs)
            self._utility += spec.a * z - spec.b * spec.group_index(active)
            self._e_d = self._e_d - d.beta * action.bit_count() + d.rho
            self._played += 1

        def _action_to_string(self, player, action):
            if player == pyspiel.PlayerId.CHANCE:
                i, j, _ = profiles[action]
                return f"types {attackers[i].name}/{defenders[j].name}"
            return spec.describe(action, player)

        def is_terminal(self):
            return self._types is not None and self._played == h

        def returns(self):
            if not self.is_terminal():
                return [0.0, 0.0]
            return [self._utility, -self._utility]

        def info_state(self, player):
            """What `player` knows: its own type and the public moves."""
            if self._types is None:
                known = "-"
            elif public:
                known = "/".join(t.name for t in self._types)
            else:
                known = self._types[player].name
            return f"p{player} {known} | " + " ".join(map(str, self._history))

        def __str__(self):
            x = ", ".join(repr(v) for v in self._x)
            names = "-" if self._types is None else "/".join(t.name for t in self._types)
            return f"types {names}, step {self._played}: x = [{x}], e_A = {self._e_a}, e_D = {self._e_d}"

    class TypesObserver:
        """The information state (perfect recall) or the observation of a
        player: its own type and the public history; no tensor."""

        def __init__(self, iig_obs_type, params):
            if params:
                raise ValueError(f"observation parameters not supported; passed {params}")
            self.tensor = np.zeros(0, np.float32)
            self.dict = {}

        def set_from(self, state, player):
            pass

        def string_from(self, state, player):
            return state.info_state(player)

    class TypesGame(pyspiel.Game):
        """The first game of a rhgame scenario with private types."""

        def __init__(self):
            super().__init__(game_type, game_info, {})

        def new_initial_state(self):
            return TypesState(self)

        def make_py_observer(self, iig_obs_type=None, params=None):
            return TypesObserver(iig_obs_type, params)

    return TypesGame()


def machine_busy():
    """CPU seconds the whole machine has been busy (Linux /proc/stat), or None."""
    try:
        with open("/proc/stat", encoding="ascii") as f:
            fields = f.readline().split()
    except OSError:
        return None
    # user nice system idle iowait irq softirq steal
    ticks = sum(int(fields[i]) for i in (1, 2, 3, 6, 7, 8))
    return ticks / os.sysconf("SC_CLK_TCK")


class Timing:
    """Wall clock and CPU time of a search, and what the rest of the machine used meanwhile."""

    def __init__(self):
        self.wall, self.cpu, self.busy = time.perf_counter(), time.process_time(), machine_busy()

    def stop(self):
        self.wall = time.perf_counter() - self.wall
        self.cpu = time.process_time() - self.cpu
        busy = machine_busy()
        # Cores the other processes used, on average over the search.
        self.others = None if busy is None else max(0.0, (busy - self.busy - self.cpu) / max(self.wall, 1e-9))
        return self


def solve(spec):
    """Alpha-beta at the root: (value, best root action, Timing)."""
    from open_spiel.python.algorithms import minimax

    if spec.has_types:
        raise InputError(
            f"{spec.path}: attacker.types: the scenario has private types; alpha-beta solves the complete "
            "game only (solve-types solves the game with types)"
        )
    game = make_game(spec)
    spec.steps_applied = spec.moves_applied = 0
    timing = Timing()
    value, action = minimax.alpha_beta_search(game, maximum_depth=2 * spec.horizon, maximizing_player_id=0)
    return value, action, timing.stop()


def openspiel_version():
    try:
        return metadata.version("open-spiel")
    except metadata.PackageNotFoundError:
        return "unknown"


def cmd_solve(args):
    spec = Spec(args.scenario)
    value, action, timing = solve(spec)
    name = args.name or Path(args.scenario).stem
    print(
        json.dumps(
            {
                "instance": name,
                "value": value,
                "seconds": round(timing.wall, 6),
                "cpu_seconds": round(timing.cpu, 6),
                "others_cores": None if timing.others is None else round(timing.others, 2),
                "nodes": spec.steps_applied,
                "moves": spec.moves_applied,
                "best_action": spec.describe(action, 0),
                "openspiel": openspiel_version(),
            }
        ),
        flush=True,
    )
    return 0


# ---------------------------------------------------------------------------
# Scenario copies for rhgame.


def rewrite(text, changes):
    """`text` with `key = value` set in the given sections: changes maps
    (section, key) to the value's TOML text. Lines of the form `key = ...`
    are replaced; missing keys are added at the end of their section."""
    lines = text.splitlines()
    out = []
    section = None
    pending = dict(changes)

    def flush(section):
        for (s, key), value in list(pending.items()):
            if s == section:
                out.append(f"{key} = {value}")
                del pending[(s, key)]

    for line in lines:
        # [section] or [[section.types]] (an array of tables, whose keys
        # belong to no section that `changes` names).
        head = re.match(r"^\s*\[\[?([A-Za-z_.]+)\]\]?\s*(#.*)?$", line)
        if head:
            flush(section)
            section = head.group(1)
            out.append(line)
            continue
        entry = re.match(r"^\s*([A-Za-z_]+)\s*=", line)
        if entry and (section, entry.group(1)) in changes:
            key = entry.group(1)
            if (section, key) in pending:
                out.append(f"{key} = {pending.pop((section, key))}")
            continue
        out.append(line)
    flush(section)
    for (s, key), value in pending.items():
        out.extend(["", f"[{s}]", f"{key} = {value}"])
    return "\n".join(out) + "\n"


def first_game_copy(source, target, changes=None):
    """Writes a copy of `source` (after `changes`) whose run is its first
    game alone, one step of it played (the game is still solved over its
    whole horizon), and returns the game."""
    text = rewrite(Path(source).read_text(encoding="utf-8"), {**(changes or {}), ("game", "steps"): "1"})
    Path(target).write_text(text, encoding="utf-8")
    return Spec(target)


def cmd_first_game(args):
    spec = first_game_copy(args.scenario, args.out)
    print(f"n={spec.n} m={spec.m} h={spec.horizon}")
    return 0


# ---------------------------------------------------------------------------
# The small check against rhgame.

# (scenario, changes, what the case exercises)
SMALL = [
    ("examples/path4.toml", {("game", "horizon"): "1"}, "Sec. 8.1.1's path, h = 1"),
    ("examples/path4.toml", {}, "Sec. 8.1.1's path, h = 2"),
    ("examples/path4.toml", {("game", "horizon"): "3"}, "Sec. 8.1.1's path, h = 3"),
    ("examples/path4-a01.toml", {}, "the path with a = 0.1, b = 0.9 (the group index c dominates)"),
    ("examples/path4.toml", {("game", "z_laplacian"): '"graph"'}, 'z_laplacian = "graph"'),
    (
        "examples/path4.toml",
        {
            ("attacker", "kappa"): "0.3",
            ("attacker", "rho"): "0.3",
            ("attacker", "beta"): "0.1",
            ("attacker", "beta_strong"): "0.2",
            ("defender", "kappa"): "0.2",
            ("defender", "rho"): "0.1",
            ("defender", "beta"): "0.1",
            ("game", "horizon"): "3",
        },
        "exact energies: 3 x 0.1 and 0.2 + 0.1 fit 0.3 only in exact arithmetic",
    ),
    ("examples/gap.toml", {}, "a 4-agent graph with a cycle, cheap normal jams"),
    ("bench/k5.toml", {("game", "horizon"): "1"}, "the complete graph on 5 agents, h = 1"),
]


def rhgame_value(rhgame, scenario, work):
    """The value of the first game by rhgame (the scenario's run being that
    game alone): summary.json's games[0].value."""
    out = Path(work) / "out"
    done = subprocess.run(
        [rhgame, "run", str(scenario), "--out", str(out), "--json", "--quiet", "--threads", "1"],
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode != 0:
        raise RuntimeError(f"rhgame run {scenario} failed: {done.stderr.strip()}")
    summary = json.loads(done.stdout)
    return summary["games"][0]["value"]


def cmd_check_small(args):
    failures = 0
    with tempfile.TemporaryDirectory() as work:
        for k, (source, changes, what) in enumerate(SMALL):
            copy_path = Path(work) / f"case{k}.toml"
            spec = first_game_copy(REPO / source, copy_path, changes)
            expected = rhgame_value(args.rhgame, copy_path, work)
            value, _, timing = solve(spec)
            ok = agree(value, expected)
            failures += not ok
            print(
                f"{'ok  ' if ok else 'FAIL'} {source} h={spec.horizon} ({what}): OpenSpiel {value!r}, "
                f"rhgame {expected!r}, {spec.steps_applied} steps applied in {timing.wall:.3f} s"
            )
    print(f"check-small: {len(SMALL) - failures} passed, {failures} failed")
    return 1 if failures else 0


# ---------------------------------------------------------------------------
# The game with private types, solved by OpenSpiel's sequence-form LP.

# cvxpy's name of the LP solver that sequence_form_lp.solve_zero_sum_game
# hands the two programs to; OpenSpiel's default is ECOS (interior point).
DEFAULT_LP_SOLVER = "ECOS"


def solve_types(spec, lp_solver=None, public=False):
    """The first game with private types by
    open_spiel.python.algorithms.sequence_form_lp.solve_zero_sum_game:
    (the attacker's value, the defender's value, information sets, Timing).
    The time covers everything that call does: walking the game tree to
    build both programs, solving them, and turning the realization plans
    into behavioural policies. With `public`, the game in which both
    players see both types (make_types_game)."""
    from open_spiel.python.algorithms import sequence_form_lp

    game = make_types_game(spec, public)
    spec.steps_applied = spec.moves_applied = 0
    timing = Timing()
    v0, v1, policy0, _ = sequence_form_lp.solve_zero_sum_game(game, solver=lp_solver or DEFAULT_LP_SOLVER)
    timing.stop()
    return float(v0), float(v1), len(policy0.state_lookup), timing


def package_version(name):
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "unknown"


def types_shape(spec):
    """n, m, h and the type counts, as the tables print them."""
    return f"n={spec.n} m={spec.m} h={spec.horizon} types={len(spec.attacker_types)}x{len(spec.defender_types)}"


def cmd_solve_types(args):
    spec = Spec(args.scenario)
    try:
        value, value_d, infosets, timing = solve_types(spec, args.lp_solver)
    except TypeError:
        # lp_solver.solve returns None when cvxpy's solver fails.
        print(f"openspiel_peer: {args.scenario}: the LP solver {args.lp_solver} found no solution", file=sys.stderr)
        return 1
    print(
        json.dumps(
            {
                "instance": args.name or Path(args.scenario).stem,
                "shape": types_shape(spec),
                "value": value,
                "defender_value": value_d,
                "seconds": round(timing.wall, 6),
                "cpu_seconds": round(timing.cpu, 6),
                "others_cores": None if timing.others is None else round(timing.others, 2),
                "infosets": infosets,
                "lp_solver": args.lp_solver,
                "openspiel": openspiel_version(),
                "cvxpy": package_version("cvxpy"),
            }
        ),
        flush=True,
    )
    return 0


# ---------------------------------------------------------------------------
# Scenarios with types, written out for both solvers.


def tenths(k):
    """k/10 as TOML text with its exact decimal value."""
    return f"{k // 10}.{k % 10}" if k >= 0 else "-" + tenths(-k)


def hundredths(k):
    return f"{k // 100}.{k % 100:02d}"


def types_toml(title, n, edges, weights, x, a, b, h, attacker, defender, attacker_types, defender_types, game=()):
    """A scenario with types whose run is its first game alone (game.steps =
    1). Numbers are given as TOML text; `attacker` / `defender` map the
    energy keys to the player's own values, each type is (name, prior,
    {key: value}) with the keys it overrides; `game` are more lines of
    [game]."""
    lines = [f"# {title}", "[graph]", f"n = {n}"]
    lines.append("edges = [" + ", ".join(f"[{i + 1}, {j + 1}]" for i, j in edges) + "]")
    lines.append("weights = [" + ", ".join(weights) + "]")
    lines += ["", "[initial]", "x = [" + ", ".join(x) + "]", ""]
    for section, own, types in (("attacker", attacker, attacker_types), ("defender", defender, defender_types)):
        lines.append(f"[{section}]")
        lines += [f"{key} = {value}" for key, value in own.items()]
        lines.append("")
        for name, prior, overrides in types:
            lines += [f"[[{section}.types]]", f'name = "{name}"', f"prior = {prior}"]
            lines += [f"{key} = {value}" for key, value in overrides.items()]
            lines.append("")
    lines += ["[game]", f"a = {a}", f"b = {b}", f"horizon = {h}", "period = 1", "steps = 1", *game]
    return "\n".join(lines) + "\n"


def tree_leaves(spec):
    """Terminal histories of the game with types, summed over the type
    profiles (the size of OpenSpiel's game tree, without its chance node)."""
    total = 0
    for a in spec.attacker_types:
        for d in spec.defender_types:
            memo = {}

            def leaves(e_a, e_d, left, a=a, d=d, memo=memo):
                if left == 0:
                    return 1
                key = (e_a, e_d, left)
                if key not in memo:
                    count = 0
                    for attack in spec.attacks(e_a, a.beta_strong, a.beta):
                        e_a2 = e_a - spec.cost_a(attack, a.beta_strong, a.beta) + a.rho
                        for reply in spec.replies(attack >> spec.m, e_d, d.beta):
                            count += leaves(e_a2, e_d - d.beta * reply.bit_count() + d.rho, left - 1)
                    memo[key] = count
                return memo[key]

            total += leaves(a.kappa, d.kappa, spec.horizon)
    return total


# The random instances of check-types stay below this many terminal
# histories, so that each takes OpenSpiel well under a second or two.
CHECK_LEAVES = 20000


def random_types_instance(seed):
    """A tiny random scenario with types, the same for the same seed: a
    path or star of 3-4 agents, h = 1-2, 1-3 types per player with random
    priors (hundredths summing to 1) and random kappa, rho (and now and then
    beta, beta_strong) overrides; every number in tenths, so energies are
    exact and affordability is often decided by equality. Returns the TOML
    text and the Spec."""
    rng = random.Random(seed)
    while True:
        n = rng.choice((3, 4))
        kind = rng.choice(("path", "star"))
        edges = family(kind, n)
        rng.shuffle(edges)
        edges = [(j, i) if rng.random() < 0.5 else (i, j) for i, j in edges]
        weights = [tenths(rng.randint(1, 3)) for _ in edges]
        x = [tenths(rng.randint(-10, 10)) for _ in range(n)]
        a, b = tenths(rng.randint(1, 10)), tenths(rng.randint(0, 10))
        # h = 2 twice as often: with h = 1 the defender's private type
        # rarely changes the attacker's choice.
        h = rng.choice((1, 2, 2))
        beta = rng.randint(3, 10)
        beta_strong = beta + rng.randint(1, 8)
        beta_d = rng.randint(2, 10)
        attacker = {
            "kappa": tenths(rng.randint(0, 20)),
            "rho": tenths(rng.randint(0, 15)),
            "beta": tenths(beta),
            "beta_strong": tenths(beta_strong),
        }
        defender = {"kappa": tenths(rng.randint(0, 15)), "rho": tenths(rng.randint(0, 10)), "beta": tenths(beta_d)}

        def types(prefix, count, costs):
            cuts = sorted(rng.sample(range(1, 100), count - 1))
            priors = [hi - lo for lo, hi in zip([0] + cuts, cuts + [100], strict=True)]
            out = []
            for k, prior in enumerate(priors):
                overrides = {}
                if rng.random() < 0.9:
                    overrides["kappa"] = tenths(rng.randint(0, 25))
                if rng.random() < 0.6:
                    overrides["rho"] = tenths(rng.randint(0, 15))
                if rng.random() < 0.2:
                    overrides.update(costs())
                out.append((f"{prefix}{k + 1}", hundredths(prior), overrides))
            return out

        def attacker_costs():
            beta = rng.randint(3, 10)
            return {"beta": tenths(beta), "beta_strong": tenths(beta + rng.randint(1, 8))}

        # 1-3 types, two more often than one or three.
        attacker_types = types("a", rng.choice((1, 2, 2, 3)), attacker_costs)
        defender_types = types("d", rng.choice((1, 2, 2, 3)), lambda: {"beta": tenths(rng.randint(2, 10))})
        game = ['z_laplacian = "graph"'] if rng.random() < 0.25 else []
        text = types_toml(
            f"openspiel-peer check-types instance, seed {seed} ({kind} of {n} agents)",
            n,
            edges,
            weights,
            x,
            a,
            b,
            h,
            attacker,
            defender,
            attacker_types,
            defender_types,
            game,
        )
        with tempfile.TemporaryDirectory() as work:
            path = Path(work) / f"seed{seed}.toml"
            path.write_text(text, encoding="utf-8")
            spec = Spec(path)
        if tree_leaves(spec) <= CHECK_LEAVES:
            spec.kind = kind
            return text, spec


def rhgame_summary(rhgame, scenario, work):
    """rhgame's summary.json of `rhgame run SCENARIO --threads 1`."""
    out = Path(work) / "out"
    done = subprocess.run(
        [rhgame, "run", str(scenario), "--out", str(out), "--json", "--quiet", "--threads", "1"],
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode != 0:
        raise RuntimeError(f"rhgame run {scenario} failed: {done.stderr.strip()}")
    return json.loads(done.stdout)


def relative_difference(u, v):
    return abs(u - v) / max(1.0, abs(u), abs(v))


# check-types: |u - v| <= 1e-6 max(1, |u|, |v|) (ECOS, OpenSpiel's default
# LP solver, is an interior-point method with tolerances of 1e-7).
TYPES_TOLERANCE = 1e-6


def cmd_random_types(args):
    text, spec = random_types_instance(args.seed)
    Path(args.out).write_text(text, encoding="utf-8")
    print(f"seed={args.seed} {spec.kind} {types_shape(spec)}")
    return 0


def cmd_check_types(args):
    """Random tiny games with types, rhgame's value against OpenSpiel's.
    Each line also gives the value of the same game with both types public
    (OpenSpiel's LP again), to show on how many instances keeping the types
    private changes the value, i.e. how many test more than the complete
    games."""
    failures = informative = 0
    worst = 0.0
    with tempfile.TemporaryDirectory() as work:
        for seed in range(args.seed, args.seed + args.count):
            text, spec = random_types_instance(seed)
            path = Path(work) / f"seed{seed}.toml"
            path.write_text(text, encoding="utf-8")
            summary = rhgame_summary(args.rhgame, path, work)
            expected, rh_s = summary["games"][0]["value"], summary["solver"]["seconds"]
            try:
                value, _, _, timing = solve_types(spec, args.lp_solver)
                os_s = timing.wall
                public = solve_types(spec, args.lp_solver, public=True)[0]
            except TypeError:
                # lp_solver.solve returns None when cvxpy's solver fails.
                value = os_s = public = float("nan")
            diff = relative_difference(value, expected)
            ok = diff <= TYPES_TOLERANCE
            worst = max(worst, diff if diff == diff else float("inf"))
            failures += not ok
            matters = relative_difference(public, value) > TYPES_TOLERANCE
            informative += matters
            print(
                f"{'ok  ' if ok else 'FAIL'} seed={seed} {spec.kind}{spec.n} n={spec.n} m={spec.m} h={spec.horizon} "
                f"types={len(spec.attacker_types)}x{len(spec.defender_types)}: "
                f"rhgame {expected!r} ({rh_s:.4f} s), OpenSpiel {value!r} ({os_s:.3f} s), "
                f"relative difference {diff:.1e}; types public: {public:.6f}{' (differs)' if matters else ''}",
                flush=True,
            )
            if not ok:
                print(
                    f"     again: scripts/openspiel-peer --check-types --seed {seed} --count 1; the scenario: "
                    f"target/openspiel-venv/bin/python scripts/openspiel_peer.py random-types {seed} FILE",
                    flush=True,
                )
    print(
        f"check-types: largest relative difference {worst:.1e} (tolerance {TYPES_TOLERANCE:g}, LP solver "
        f"{args.lp_solver}); private types change the value on {informative} of {args.count} instances"
    )
    print(f"check-types: {args.count - failures} passed, {failures} failed")
    return 1 if failures else 0


# ---------------------------------------------------------------------------
# The benchmark of games with private types ("## Private types" of
# BENCHMARKS.md).

# The types of the benchmark instances, in the order they are added: the
# first is the paper's Sec. 8.1.1 player (examples/path4.toml), the others
# weaker or richer. (name, prior numerator, kappa, rho).
BENCH_ATTACKER_TYPES = [("strong", "2.6", "2.6"), ("weak", "1.0", "1.0"), ("medium", "2.0", "1.5"), ("rich", "3.0", "3.0")]
BENCH_DEFENDER_TYPES = [("slow", "0.8", "0.3"), ("fast", "2.0", "1.0"), ("medium", "1.2", "0.6"), ("rich", "3.0", "2.0")]
BENCH_PRIORS = {1: ["1"], 2: ["0.6", "0.4"], 3: ["0.5", "0.3", "0.2"], 4: ["0.4", "0.3", "0.2", "0.1"]}


def bench_types_instance(kind, n, h, na, nd):
    """A benchmark scenario with types: examples/path4.toml's parameters
    (a = 0.9, b = 0.1, beta = beta_D = 1, beta_strong = 2) on the graph
    `kind` of n agents, states spread evenly over [-1, 1] (path4's own on
    4 agents), horizon h, the first na attacker and nd defender types of
    BENCH_*_TYPES. Returns (name, TOML text)."""
    edges = family(kind, n)
    degree = max(sum(1 for e in edges if i in e) for i in range(n))
    weight = "0.2" if degree <= 3 else "0.15"
    if kind == "path" and n == 4:
        x = ["1.0", "0.75", "0.75", "-1.0"]
    else:
        x = [repr(round(1 - 2 * i / (n - 1), 6)) for i in range(n)]

    def types(table, count):
        if count == 1:
            return []
        return [
            (name, prior, {"kappa": kappa, "rho": rho})
            for (name, kappa, rho), prior in zip(table[:count], BENCH_PRIORS[count], strict=True)
        ]

    name = f"{kind}{n}-h{h}-{na}x{nd}"
    strong, defender = BENCH_ATTACKER_TYPES[0], BENCH_DEFENDER_TYPES[0]
    text = types_toml(
        f"openspiel-peer --types benchmark instance {name}",
        n,
        edges,
        [weight] * len(edges),
        x,
        "0.9",
        "0.1",
        h,
        {"kappa": strong[1], "rho": strong[2], "beta": "1.0", "beta_strong": "2.0"},
        {"kappa": defender[1], "rho": defender[2], "beta": "1.0"},
        types(BENCH_ATTACKER_TYPES, na),
        types(BENCH_DEFENDER_TYPES, nd),
        ["max_nodes = 1e12"],
    )
    return name, text


# The instances of the table, in growing size: rhgame's time against
# OpenSpiel's, until OpenSpiel runs out of time or memory. (kind, n, h,
# attacker types, defender types).
TYPES_TABLE = [
    ("path", 4, 2, 2, 2),
    ("star", 5, 2, 2, 2),
    ("star", 5, 2, 3, 3),
    ("path", 4, 3, 2, 1),
    ("cycle", 5, 2, 2, 2),
    ("cycle", 5, 2, 3, 3),
]
# The ladder for the largest game rhgame solves within the time limit,
# rhgame alone, in growing size (terminal histories of the game tree); its
# time is not monotone in that size (it grows with rhgame's public tree and
# the number of types), so the ladder goes on past a rung over the limit and
# stops after two in a row.
TYPES_LADDER = [
    ("cycle", 6, 2, 2, 2),
    ("star", 5, 2, 4, 4),
    ("path", 4, 3, 2, 2),
    ("cycle", 6, 2, 3, 3),
    ("cycle", 7, 2, 2, 2),
    ("path", 4, 3, 3, 3),
    ("cycle", 7, 2, 3, 3),
    ("cycle", 8, 2, 2, 2),
]


def wait_quiet(seconds):
    """Waits until the rest of the machine has used less than half a core
    for 2 s, or `seconds` have passed."""
    deadline = time.monotonic() + seconds
    while True:
        b0 = machine_busy()
        if b0 is None:
            return
        time.sleep(2)
        if (machine_busy() - b0) / 2 < 0.5 or time.monotonic() >= deadline:
            return


def load_average():
    try:
        with open("/proc/loadavg", encoding="ascii") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return "unknown"


def median(values):
    values = sorted(values)
    return values[(len(values) - 1) // 2]


def rhgame_timed(rhgame, path, work, reps, timeout=None):
    """(value, median solver.seconds over `reps` runs, public tree nodes), or
    None when a run took longer than `timeout` seconds."""
    times = []
    for _ in range(reps):
        try:
            done = subprocess.run(
                [rhgame, "run", str(path), "--out", str(Path(work) / "out"), "--json", "--quiet", "--threads", "1"],
                capture_output=True,
                text=True,
                check=False,
                timeout=timeout,
            )
        except subprocess.TimeoutExpired:
            return None
        if done.returncode != 0:
            raise RuntimeError(f"rhgame run {path} failed: {done.stderr.strip()}")
        summary = json.loads(done.stdout)
        times.append(summary["solver"]["seconds"])
    return summary["games"][0]["value"], median(times), summary["solver"]["nodes"]


def openspiel_timed(path, name, lp_solver, timeout, memory_gb):
    """OpenSpiel's run (solve-types) in a process of its own with a time and
    an address-space limit: its JSON, "timeout", or ("memory", seconds until
    it failed)."""
    import resource

    def limit():
        cap = int(memory_gb * 2**30)
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))

    command = [sys.executable, __file__, "solve-types", str(path), "--name", name, "--lp-solver", lp_solver]
    started = time.perf_counter()
    try:
        done = subprocess.run(
            command, capture_output=True, text=True, check=False, timeout=timeout, preexec_fn=limit
        )
    except subprocess.TimeoutExpired:
        return "timeout"
    if done.returncode != 0:
        if "MemoryError" in done.stderr or "Unable to allocate" in done.stderr or done.returncode < 0:
            return ("memory", time.perf_counter() - started)
        raise RuntimeError(f"OpenSpiel's run of {name} failed: {done.stderr.strip()[-2000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def cmd_types_bench(args):
    started = time.monotonic()
    load_before = load_average()
    rows, ladder = [], []
    disagree = False
    openspiel_stop = None
    info = {}
    table = TYPES_TABLE[:1] if args.quick else TYPES_TABLE
    with tempfile.TemporaryDirectory() as work:

        def write(instance):
            name, text = bench_types_instance(*instance)
            path = Path(work) / f"{name}.toml"
            path.write_text(text, encoding="utf-8")
            return name, path, Spec(path)

        for instance in table:
            name, path, spec = write(instance)
            leaves = tree_leaves(spec)
            rh_value, rh_s, rh_nodes = rhgame_timed(args.rhgame, path, work, args.reps)
            print(f"{name}: rhgame {rh_value!r} in {rh_s} s (median of {args.reps}), {rh_nodes} nodes", file=sys.stderr)
            row = {"name": name, "spec": spec, "leaves": leaves, "rh": (rh_value, rh_s, rh_nodes), "os": None}
            if openspiel_stop is None:
                wait_quiet(args.quiet_wait)
                print(f"{name}: OpenSpiel sequence-form LP (timeout {args.timeout} s) ...", file=sys.stderr)
                result = openspiel_timed(path, name, args.lp_solver, args.timeout, args.memory_gb)
                if not isinstance(result, dict):
                    openspiel_stop = (name, result)
                    print(f"{name}: OpenSpiel stopped ({result})", file=sys.stderr)
                else:
                    info = result
                    ok = relative_difference(result["value"], rh_value) <= TYPES_TOLERANCE
                    disagree |= not ok
                    result["agree"] = ok
                    print(
                        f"{name}: OpenSpiel {result['value']!r} in {result['seconds']} s "
                        f"({result['cpu_seconds']} s CPU, others {result['others_cores']} cores); agree: {ok}",
                        file=sys.stderr,
                    )
                row["os"] = result
            rows.append(row)
        if not args.quick:
            over = 0
            for instance in TYPES_LADDER:
                name, path, spec = write(instance)
                result = rhgame_timed(args.rhgame, path, work, 1, timeout=2 * args.limit)
                print(f"{name}: rhgame {result}", file=sys.stderr)
                ladder.append((name, spec, result))
                over = over + 1 if result is None or result[1] > args.limit else 0
                if over == 2:
                    break
    load_after = load_average()
    minutes = (time.monotonic() - started) / 60
    Path(args.out).write_text(
        types_section(args, rows, ladder, openspiel_stop, info, load_before, load_after, minutes), encoding="utf-8"
    )
    if disagree:
        print("openspiel_peer: OpenSpiel and rhgame disagree on a value (see the table)", file=sys.stderr)
        return 1
    return 0


def machine_line():
    """Date, commit, cores, CPU model and Python, as the sections of BENCHMARKS.md give them."""
    import platform

    def git(*command):
        done = subprocess.run(["git", *command], cwd=REPO, capture_output=True, text=True, check=False)
        return done.stdout.strip() if done.returncode == 0 else None

    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    if git("status", "--porcelain", "--untracked-files=no"):
        commit += " (with uncommitted changes)"
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    day = time.strftime("%Y-%m-%d", time.gmtime())
    return f"{day}, commit {commit}, {os.cpu_count()} cores ({model}), Python {platform.python_version()}"


def types_section(args, rows, ladder, openspiel_stop, info, load_before, load_after, minutes):
    """The "## Private types" section of BENCHMARKS.md."""
    limit = args.limit
    out = [
        "## Private types",
        "",
        "`scripts/openspiel-peer --types --write`: the first game of scenarios with private types",
        '(docs/MODEL.md, "Incomplete information": nature draws the type profile from the priors, each',
        "player knows its own type and sees every move) solved by rhgame's exact solver (sequence-form",
        "linear programs solved by microlp, a best-response certificate) and by OpenSpiel's",
        f"`open_spiel.python.algorithms.sequence_form_lp.solve_zero_sum_game` (OpenSpiel {info.get('openspiel', '?')} from",
        f"PyPI, its LP handed to cvxpy {info.get('cvxpy', '?')} with {args.lp_solver}, OpenSpiel's default solver) on the game",
        "written as a Python `pyspiel.Game` with a chance node for the type profile and information",
        "states (own type, public moves) in `scripts/openspiel_peer.py`, in the same invocation, instance",
        "after instance. Both read the same scenario file; the values are the attacker's U^A of the first",
        "game and agree when |u - v| <= 1e-6 max(1, |u|, |v|) (ECOS is an interior-point method with",
        "tolerances of 1e-7).",
        "",
        f"- {machine_line()}",
        f"- load average before / after: {load_before} / {load_after}. The machine is shared with other",
        "  developers and noisy: each OpenSpiel run waited for a quiet moment (other processes below half",
        f"  a core, at most {args.quiet_wait} s); its CPU s is the time it got, others the cores everything",
        "  else used meanwhile.",
        "- instances: examples/path4.toml's parameters (a = 0.9, b = 0.1, beta = beta_D = 1,",
        "  beta_strong = 2, weights 0.2, 0.15 where an agent has more than 3 neighbours) on the graph named,",
        "  horizon h, and the first A x D types of these (kappa, rho): attacker strong (2.6, 2.6, the",
        "  paper's), weak (1, 1), medium (2, 1.5), rich (3, 3); defender slow (0.8, 0.3, the paper's),",
        "  fast (2, 1), medium (1.2, 0.6), rich (3, 2); priors 0.6/0.4, 0.5/0.3/0.2 or 0.4/0.3/0.2/0.1.",
        "  `bench_types_instance` in scripts/openspiel_peer.py writes them. leaves: terminal histories of",
        "  OpenSpiel's tree (all type profiles); rhgame nodes: steps of rhgame's public tree.",
        "- rhgame s: `rhgame run --threads 1` on the scenario (game.steps = 1: its run solves the first game",
        f"  alone), `solver.seconds` of summary.json, median of {args.reps} runs; rhgame value: `games[0].value`.",
        "- OpenSpiel s: wall clock of `solve_zero_sum_game`, one run (the Python start and the import not",
        "  counted): walking the game tree to build both programs, cvxpy solving them, the behavioural",
        f"  policies; infosets: both players' information sets. Each run had {args.timeout} s and",
        f"  {args.memory_gb:g} GiB of address space (the LP's constraint matrices are dense numpy arrays).",
        "- ratio: OpenSpiel s / rhgame s.",
        "",
        "| instance | n | m | h | types | leaves | rhgame nodes | rhgame s | OpenSpiel s | OpenSpiel CPU s | others "
        "| OpenSpiel infosets | ratio | rhgame value | OpenSpiel value | agree |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        spec, (rh_value, rh_s, rh_nodes), result = row["spec"], row["rh"], row["os"]
        shape = (
            f"{spec.n} | {spec.m} | {spec.horizon} | {len(spec.attacker_types)}x{len(spec.defender_types)} "
            f"| {row['leaves']} | {rh_nodes} | {rh_s:.4f}"
        )
        if result is None:
            cells = "not run | - | - | - | - | " + f"{rh_value!r} | - | -"
        elif result == "timeout":
            cells = f"> {args.timeout} (timeout) | - | - | - | > {args.timeout / rh_s:.0f}x | {rh_value!r} | - | -"
        elif not isinstance(result, dict):
            cells = (
                f"out of memory ({args.memory_gb:g} GiB) after {result[1]:.1f} s | - | - | - | - "
                f"| {rh_value!r} | - | -"
            )
        else:
            others = "-" if result["others_cores"] is None else f"{result['others_cores']:.2f}"
            cells = (
                f"{result['seconds']:.3f} | {result['cpu_seconds']:.3f} | {others} | {result['infosets']} "
                f"| {result['seconds'] / rh_s:.1f}x | {rh_value!r} | {result['value']!r} "
                f"| {'yes' if result['agree'] else 'no'}"
            )
        out.append(f"| {row['name']} | {shape} | {cells} |")
    out.append("")
    if openspiel_stop:
        name, why = openspiel_stop
        what = f"ran out of its {args.timeout} s" if why == "timeout" else f"ran out of its {args.memory_gb:g} GiB"
        out += [f"OpenSpiel {what} on {name}; the instances after it were solved by rhgame alone.", ""]
    if ladder:
        out += [
            f"The largest game rhgame solves within {limit} s: rhgame alone on a ladder of instances of growing",
            f"size (leaves), one run each, a run cut at {2 * limit} s, the ladder stopped after two runs in a row",
            f"over {limit} s; the largest is the one with the most leaves solved within {limit} s.",
            "",
            "| instance | n | m | h | types | leaves | rhgame nodes | rhgame s |",
            "|---|---|---|---|---|---|---|---|",
        ]
        best = None
        for name, spec, result in ladder:
            types = f"{len(spec.attacker_types)}x{len(spec.defender_types)}"
            seconds = f"> {2 * limit} (cut)" if result is None else f"{result[1]:.2f}"
            nodes = "-" if result is None else str(result[2])
            out.append(
                f"| {name} | {spec.n} | {spec.m} | {spec.horizon} | {types} | {tree_leaves(spec)} | {nodes} | {seconds} |"
            )
            if result is not None and result[1] <= limit and (best is None or tree_leaves(spec) > best[3]):
                best = (name, spec, result, tree_leaves(spec))
        out.append("")
        if best:
            name, spec, result, leaves = best
            out.append(
                f"Largest within {limit} s: {name} ({spec.n} agents, {spec.m} edges, h = {spec.horizon}, "
                f"{len(spec.attacker_types)} x {len(spec.defender_types)} types; {leaves} leaves, {result[2]} nodes) "
                f"in {result[1]:.1f} s."
            )
        else:
            out.append(f"No rung of the ladder was solved within {limit} s.")
        out.append("")
    out += [
        f"This comparison took {minutes:.1f} min (waits included); `scripts/openspiel-peer --types` prints",
        "the section without writing it, `--types --quick` runs the first instance alone.",
        "`scripts/openspiel-peer --check-types` checks the Python game against rhgame on random tiny games",
        "with types (paths and stars of 3-4 agents, h = 1-2, 1-3 types per player), seed by seed.",
    ]
    return "\n".join(out) + "\n"


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("solve", help="solve the first game with OpenSpiel's alpha-beta; one JSON line")
    p.add_argument("scenario")
    p.add_argument("--name", help="the instance name printed (default: the file's stem)")
    p.set_defaults(run=cmd_solve)
    p = sub.add_parser("first-game", help="a copy of the scenario whose run is the first game alone")
    p.add_argument("scenario")
    p.add_argument("out")
    p.set_defaults(run=cmd_first_game)
    p = sub.add_parser("check-small", help="compare the values with rhgame's on tiny scenarios")
    p.add_argument("--rhgame", default=str(REPO / "target/release/rhgame"))
    p.set_defaults(run=cmd_check_small)
    p = sub.add_parser("solve-types", help="solve the first game with private types by OpenSpiel's sequence-form LP")
    p.add_argument("scenario")
    p.add_argument("--name", help="the instance name printed (default: the file's stem)")
    p.add_argument("--lp-solver", default=DEFAULT_LP_SOLVER, help="cvxpy's LP solver (default: OpenSpiel's, ECOS)")
    p.set_defaults(run=cmd_solve_types)
    p = sub.add_parser("random-types", help="write check-types' random instance of a seed")
    p.add_argument("seed", type=int)
    p.add_argument("out")
    p.set_defaults(run=cmd_random_types)
    p = sub.add_parser("check-types", help="random tiny games with types, rhgame against OpenSpiel's LP")
    p.add_argument("--rhgame", default=str(REPO / "target/release/rhgame"))
    p.add_argument("--count", type=int, default=20, help="how many instances (default 20)")
    p.add_argument("--seed", type=int, default=0, help="the first seed (default 0); seeds SEED..SEED+COUNT-1")
    p.add_argument("--lp-solver", default=DEFAULT_LP_SOLVER, help="cvxpy's LP solver (default: OpenSpiel's, ECOS)")
    p.set_defaults(run=cmd_check_types)
    p = sub.add_parser("types-bench", help="rhgame against OpenSpiel on games with types; writes a section")
    p.add_argument("--rhgame", default=str(REPO / "target/release/rhgame"))
    p.add_argument("--out", required=True, help="where the markdown section goes")
    p.add_argument("--reps", type=int, default=3, help="rhgame runs per instance, the median reported (default 3)")
    p.add_argument("--timeout", type=int, default=600, help="seconds for each OpenSpiel run (default 600)")
    p.add_argument("--memory-gb", type=float, default=12, help="address space of each OpenSpiel run (default 12)")
    p.add_argument("--limit", type=int, default=60, help="the ladder's time limit for rhgame (default 60 s)")
    p.add_argument("--quiet-wait", type=int, default=300, help="longest wait for a quiet machine (default 300 s)")
    p.add_argument("--quick", action="store_true", help="the first instance alone, no ladder")
    p.add_argument("--lp-solver", default=DEFAULT_LP_SOLVER, help="cvxpy's LP solver (default: OpenSpiel's, ECOS)")
    p.set_defaults(run=cmd_types_bench)
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except InputError as e:
        print(f"openspiel_peer: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
