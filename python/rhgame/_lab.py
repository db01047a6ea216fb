"""The paper's experiments and the solver benchmarks, as ``rhgame reproduce``
and ``rhgame bench`` run them: the same code, the same files."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Dict, Iterable, List, NamedTuple, Optional, Sequence, Union

from ._rhgame import bench as _bench
from ._rhgame import reproduce as _reproduce

__all__ = ["Claim", "Reproduction", "Verdict", "bench", "reproduce"]

PathLike = Union[str, "os.PathLike[str]"]


class Verdict(NamedTuple):
    """An experiment's conclusion against the paper, computed from its data."""

    word: str
    """``"agrees"``, ``"partly agrees"``, ``"differs"`` or ``"not in the paper"``."""
    text: str
    """Why, with the numbers."""


class Claim(NamedTuple):
    """One statement of the paper checked against an experiment's data."""

    statement: str
    """What the paper states (or, outside the paper, what the experiment expects)."""
    threshold: str
    """The test applied to the data, such as ``"each within 0.05 of the paper's"``."""
    rhgame: str
    """What rhgame computed, with the numbers."""
    holds: bool
    """Whether the data pass the test."""


class Reproduction(NamedTuple):
    """What :func:`reproduce` ran and wrote."""

    out: Path
    """The output directory: ``out/REPRODUCTION.md`` and ``out/NAME/`` per experiment."""
    verdicts: Dict[str, Verdict]
    """Each experiment run, by name in the paper's order: its verdict."""
    claims: Dict[str, List[Claim]]
    """Each experiment run: the claims its verdict rests on, in the report's order."""
    runs: Dict[str, int]
    """Each experiment run: the rolling-horizon runs it made."""
    seconds: float
    """Wall-clock seconds of the experiments."""
    threads: int
    """Worker threads used."""
    lines: List[str]
    """What ``rhgame reproduce`` prints: the files written and each verdict."""

    @property
    def report(self) -> Path:
        """``out/REPRODUCTION.md``, the report."""
        return self.out / "REPRODUCTION.md"


def reproduce(
    names: Union[str, Sequence[str]] = "all",
    *,
    out: PathLike,
    quick: bool = False,
    threads: Optional[int] = None,
    readings: Union[str, Sequence[str], None] = None,
    examples: Optional[PathLike] = None,
    docs: Optional[PathLike] = None,
) -> Reproduction:
    """Reproduces the paper's experiments: runs them and writes the files
    ``rhgame reproduce NAMES --out OUT`` writes, byte for byte: each
    experiment's data (CSV) and figures (SVG, PNG) in ``out/NAME/`` and the
    report comparing them with the paper, ``out/REPRODUCTION.md``.

    Args:
        names: ``"all"``, or an experiment (``"gap"``, ``"weights"``,
            ``"initial"``, ``"clusters"``, ``"horizon"``, ``"period"``,
            ``"nonuniform"``, ``"incomplete"``) or a list of them; run in
            the paper's order.
        out: The output directory.
        quick: ``--quick``: 50 random initial states instead of 1000, a
            coarser clusters grid, one initial state for ``nonuniform`` on
            the 10-agent graph, 5 game seeds and no search for the case in
            ``incomplete``, and an eighth of ``gap``'s search for a reading
            of Table exnew.
        threads: Worker threads; ``None`` uses every core. The files do not
            depend on it.
        readings: ``--reading``: ``"KEY=VALUE"`` pairs (one, or a list) that
            together make one more reading of the model that gap, horizon
            and period are run under, such as ``"model.supply=before_step"``.
        examples: ``--examples``: the directory of the experiments' scenario
            and sweep files (``None``: the copies built in, those of the
            repository's ``examples/paper/``).
        docs: ``--docs``: also write ``docs/REPRODUCTION.md`` and
            ``docs/figures/`` (needs every experiment in full; with
            ``quick``, only records the run time).

    Returns:
        The verdicts, runs and time of each experiment and the output
        directory.

    Raises:
        ScenarioError: An unknown experiment, a bad reading, an examples
            directory that is not one, an invalid experiment file, with the
            message the command line prints.
        BudgetError: A run over its search budget.
        OSError: A file that cannot be written.
        KeyboardInterrupt: Ctrl-C (the files are not written).
    """
    name_list = [names] if isinstance(names, str) else list(names)
    reading_list = [] if readings is None else [readings] if isinstance(readings, str) else list(readings)
    out_dir, _mode, used, seconds, experiments, lines = _reproduce(
        name_list,
        os.fspath(out),
        quick,
        threads,
        reading_list,
        None if examples is None else os.fspath(examples),
        None if docs is None else os.fspath(docs),
    )
    return Reproduction(
        out=Path(out_dir),
        verdicts={name: Verdict(word, text) for name, _paper, word, text, _claims, _runs, _s in experiments},
        claims={name: [Claim(*c) for c in claims] for name, _paper, _word, _text, claims, _runs, _s in experiments},
        runs={name: runs for name, _paper, _word, _text, _claims, runs, _s in experiments},
        seconds=seconds,
        threads=used,
        lines=lines,
    )


def bench(
    instances: Union[PathLike, Iterable[PathLike], None] = None,
    *,
    reps: int = 3,
    brute_max_nodes: Optional[float] = None,
    write: Optional[PathLike] = None,
    threads: Optional[int] = None,
) -> str:
    """Benchmarks the exact solver against brute force, as ``rhgame bench``
    does, and returns its report: the "Solver benchmarks" section of
    ``BENCHMARKS.md``, in Markdown.

    Args:
        instances: Scenario files, or names of the built-in instances of the
            repository's ``bench/`` (``"k5"``, ``"scale-m12"``, ...); one or a
            list. ``None`` runs every built-in instance.
        reps: Timed runs per configuration; the median is reported.
        brute_max_nodes: Run brute force only where its whole run needs at
            most this many nodes (``None``: 3e8, the command line's default).
        write: Also write the report into this file: its "Solver
            benchmarks" section, other sections kept.
        threads: Threads of the "all threads" columns; ``None`` uses every
            core.

    Raises:
        ScenarioError: An instance that is not a valid scenario.
        BudgetError: A run over its search budget.
        OSError: ``write`` cannot be read or written.
        KeyboardInterrupt: Ctrl-C.
    """
    if instances is None:
        paths: List[str] = []
    elif isinstance(instances, (str, os.PathLike)):
        paths = [os.fspath(instances)]
    else:
        paths = [os.fspath(p) for p in instances]
    report: str = _bench(paths, reps, brute_max_nodes, None if write is None else os.fspath(write), threads)
    return report
