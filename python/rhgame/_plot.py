"""matplotlib charts of one run, as the paper's Sec. 8.1 figures: the agent
states (Figs. 1, 3) and the status of every edge over k (Figs. 2, 4). The
charts take the run's arrays and names (what ``Run.plot_states`` and
``Run.plot_edges`` hand them), not the run itself."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Optional, Sequence, Tuple

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

#: The four statuses of an edge at a step (codes of Run.edge_status()), as
#: the command line's edge chart draws them: each differs from the others in
#: colour and in shape, and every step is drawn on its own, so a status that
#: lasts one step shows (the paper's Figs. 2 and 4 use line styles alone).
INTACT, RECOVERED, NORMAL, STRONG = 0, 1, 2, 3
RECOVERED_COLOR = "#005ac8"
STRONG_COLOR = "#960096"
LABELS = (
    "not attacked (black line)",
    "normally attacked and recovered (blue double line)",
    "normally attacked, not recovered (red dashes)",
    "strongly attacked (cross, no line)",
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


def run_name(file: str) -> str:
    """The name a chart's title gives the run of scenario ``file``: its
    base name without ``.toml``."""
    base = file.replace("\\", "/").rsplit("/", 1)[-1]
    return base[:-5] if base.endswith(".toml") else base


def states(x: np.ndarray, name: str, ax: Optional["Axes"], title: Optional[str]) -> "Axes":
    """The agent states x_i[k] over k = 0..K (``x``, shape (K + 1, n)), one
    line per agent, of the run called ``name``."""
    ax, _ = _axes(ax, "Run.plot_states")
    k = np.arange(x.shape[0])
    for i in range(x.shape[1]):
        ax.plot(k, x[:, i], label=f"agent {i + 1}")
    ax.set_xlim(0, max(x.shape[0] - 1, 1))
    _integer_ticks(ax)
    ax.set_xlabel("k")
    ax.set_ylabel("$x_i[k]$")
    ax.set_title(title if title is not None else f"{name}: agent states")
    ax.legend(loc="best", fontsize="small")
    return ax


def edges(
    status: np.ndarray,
    edges: Sequence[Tuple[int, int]],
    name: str,
    ax: Optional["Axes"],
    title: Optional[str],
) -> "Axes":
    """Each edge's status over k (``status``, shape (m, K), the codes of
    ``Run.edge_status()``; ``edges`` the scenario's edges, 1-based) of the
    run called ``name``: one row per edge (first on top), step k drawn over
    [k, k+1]: a thick black line when not attacked, a blue double line when
    recovered, red dashes when normally attacked and not recovered, a purple
    cross (no line) when strongly attacked."""
    _matplotlib("Run.plot_edges")
    from matplotlib.lines import Line2D

    m, steps = status.shape
    ax, new = _axes(ax, "Run.plot_edges", (8, max(3.0, 1.2 + 0.4 * m)))
    labels = [f"{i}-{j}" for i, j in edges]
    for e in range(m):
        y = m - 1 - e
        if e % 2 == 0:
            ax.axhspan(y - 0.5, y + 0.5, color="0.93", zorder=0)
        start = 0
        while start < steps:
            code = status[e, start]
            end = start + 1
            if code in (INTACT, RECOVERED):
                # Solid lines of consecutive steps join into one.
                while end < steps and status[e, end] == code:
                    end += 1
            if code == INTACT:
                ax.plot([start, end], [y, y], color="black", linewidth=3)
            elif code == RECOVERED:
                for dy in (-0.05, 0.05):
                    ax.plot([start, end], [y + dy, y + dy], color=RECOVERED_COLOR, linewidth=1.5)
            elif code == NORMAL:
                # Dashes that start afresh in every step, with a gap at both ends.
                ax.plot([start + 0.1, end - 0.1], [y, y], color="red", linewidth=2.5, dashes=(3, 1.5))
            else:
                ax.plot([start + 0.5], [y], color=STRONG_COLOR, marker="x", markersize=7, markeredgewidth=2)
            start = end
    ax.set_yticks(range(m))
    ax.set_yticklabels(list(reversed(labels)))
    ax.set_ylim(-0.5, m - 0.5)
    ax.set_xlim(0, max(steps, 1))
    _integer_ticks(ax)
    ax.set_xlabel("k")
    ax.set_ylabel("edge")
    ax.set_title(title if title is not None else f"{name}: edges of $G^D_k$")
    handles = [
        Line2D([], [], color="black", linewidth=3, label=LABELS[INTACT]),
        Line2D([], [], color=RECOVERED_COLOR, linewidth=1.5, label=LABELS[RECOVERED]),
        Line2D([], [], color="red", linewidth=2.5, dashes=(3, 1.5), label=LABELS[NORMAL]),
        Line2D([], [], color=STRONG_COLOR, linestyle="none", marker="x", markeredgewidth=2, label=LABELS[STRONG]),
    ]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2, fontsize="small")
    if new is not None:
        new.tight_layout()  # room for the legend below
    return ax
