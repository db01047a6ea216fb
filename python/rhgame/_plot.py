"""matplotlib charts of one run, as the paper's Sec. 8.1 figures: the agent
states (Figs. 1, 3) and the status of every edge over k (Figs. 2, 4)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional, Tuple, cast

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ._api import Run

#: Line style per edge status (0 not attacked, 1 recovered, 2 normally
#: attacked and not recovered, 3 strongly attacked: no line), and its label.
EDGE_STYLES = (
    ("black", "solid", "not attacked"),
    ("black", "dashed", "recovered"),
    ("red", "dashed", "normally attacked, not recovered"),
    (None, None, "strongly attacked (no line)"),
)


def _matplotlib(what: str) -> Any:
    try:
        import matplotlib
    except ImportError as err:
        raise ImportError(
            f"{what} needs matplotlib, which is not installed; install it with "
            "`pip install matplotlib` (or `pip install 'rhgame[plot]'`)"
        ) from err
    return matplotlib


def _axes(ax: Optional["Axes"], what: str, size: Tuple[float, float] = (8, 4.5)) -> Tuple["Axes", Optional["Figure"]]:
    """The axes to draw on, and the figure when it is a new one of ours."""
    _matplotlib(what)
    if ax is not None:
        return ax, None
    import matplotlib.pyplot as plt

    figure, new = plt.subplots(figsize=size)
    return new, figure


def _integer_ticks(ax: "Axes") -> None:
    from matplotlib.ticker import MaxNLocator

    ax.xaxis.set_major_locator(MaxNLocator(integer=True))


def _name(run: "Run") -> str:
    file = run.scenario.file
    base = file.replace("\\", "/").rsplit("/", 1)[-1]
    return base[:-5] if base.endswith(".toml") else base


def states(run: "Run", ax: Optional["Axes"], title: Optional[str]) -> "Axes":
    """The agent states x_i[k] over k = 0..K, one line per agent."""
    ax, _ = _axes(ax, "Run.plot_states")
    x = run.trajectory
    k = np.arange(x.shape[0])
    for i in range(x.shape[1]):
        ax.plot(k, x[:, i], label=f"agent {i + 1}")
    _integer_ticks(ax)
    ax.set_xlabel("k")
    ax.set_ylabel("$x_i[k]$")
    ax.set_title(title if title is not None else f"{_name(run)}: agent states")
    ax.legend(loc="best", fontsize="small")
    return ax


def edges(run: "Run", ax: Optional["Axes"], title: Optional[str]) -> "Axes":
    """Each edge's status over k: one row per edge (first on top), step k
    drawn over [k, k+1], consecutive steps of one status as one line."""
    _matplotlib("Run.plot_edges")
    from matplotlib.lines import Line2D

    status = run.edge_status()
    m, steps = status.shape
    ax, new = _axes(ax, "Run.plot_edges", (8, max(3.0, 1.2 + 0.35 * m)))
    labels = [f"{i}-{j}" for i, j in run.scenario.edges]
    for e in range(m):
        y = m - 1 - e
        if e % 2 == 0:
            ax.axhspan(y - 0.5, y + 0.5, color="0.93", zorder=0)
        start = 0
        while start < steps:
            end = start
            while end < steps and status[e, end] == status[e, start]:
                end += 1
            color, style, _ = EDGE_STYLES[status[e, start]]
            if color is not None:
                ax.plot([start, end], [y, y], color=color, linestyle=style, linewidth=2.5)
            start = end
    ax.set_yticks(range(m))
    ax.set_yticklabels(list(reversed(labels)))
    ax.set_ylim(-0.5, m - 0.5)
    ax.set_xlim(0, max(steps, 1))
    _integer_ticks(ax)
    ax.set_xlabel("k")
    ax.set_ylabel("edge")
    ax.set_title(title if title is not None else f"{_name(run)}: edges of $G^D_k$")
    handles = [
        Line2D([], [], color=c or "none", linestyle=cast(Any, s or "solid"), linewidth=2.5, label=label)
        for c, s, label in EDGE_STYLES
    ]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2, fontsize="small")
    if new is not None:
        new.tight_layout()  # room for the legend below
    return ax
