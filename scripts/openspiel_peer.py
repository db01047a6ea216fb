"""The first game of a rhgame scenario as an OpenSpiel game, solved by OpenSpiel's alpha-beta.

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

Bad input: a message naming the file, the key and the problem, exit 2.
"""

import argparse
import decimal
import itertools
import json
import os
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
    "attacker": {"kappa", "rho", "beta", "beta_strong", "horizon", "period", "a", "b", "cost_weight"},
    "defender": {"kappa", "rho", "beta", "horizon", "period", "a", "b", "cost_weight"},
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

    def attacks(self, e_a):
        """The attacker's affordable moves at energy e_a, as sorted action ids."""
        moves = self._attacks.get(e_a)
        if moves is None:
            bits = [1 << i for i in range(self.m)]
            moves = []
            for ns in range(self.m + 1):
                if ns * self.beta_strong > e_a:
                    break
                for strong in itertools.combinations(range(self.m), ns):
                    s = sum(bits[i] for i in strong)
                    rest = [i for i in range(self.m) if not s >> i & 1]
                    for nn in range(len(rest) + 1):
                        if ns * self.beta_strong + nn * self.beta > e_a:
                            break
                        for normal in itertools.combinations(rest, nn):
                            moves.append(s | sum(bits[i] for i in normal) << self.m)
            moves.sort()
            self._attacks[e_a] = moves
        return moves

    def replies(self, normal, e_d):
        """The defender's affordable recoveries of the normally jammed edges."""
        key = (normal, e_d)
        moves = self._replies.get(key)
        if moves is None:
            jammed = [1 << i for i in range(self.m) if normal >> i & 1]
            moves = []
            for nd in range(len(jammed) + 1):
                if nd * self.beta_d > e_d:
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

    def cost_a(self, action):
        s, nrm = action & self.full, action >> self.m
        return self.beta_strong * s.bit_count() + self.beta * nrm.bit_count()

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
        head = re.match(r"^\s*\[([A-Za-z_]+)\]\s*(#.*)?$", line)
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
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except InputError as e:
        print(f"openspiel_peer: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
