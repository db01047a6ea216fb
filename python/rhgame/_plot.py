"""matplotlib charts of one run, as the paper's Sec. 8.1 figures: the agent
states (Figs. 1, 3) and the status of every edge over k (Figs. 2, 4); and
the network G^D_k itself at one step k, as ``network.svg`` and the HTML
report draw it. The charts take the run's arrays and names (what
``Run.plot_states``, ``Run.plot_edges`` and ``Run.plot_network`` hand
them), not the run itself."""

from __future__ import annotations

import re

from typing import TYPE_CHECKING, Any, List, Optional, Sequence, Tuple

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


def math_caption(text: str) -> str:
    """The run's size and clock (``Run`` native ``caption``), the bracketed
    part of a chart's default title, with its symbols (``h_A``) in
    matplotlib's mathtext."""
    return re.sub(r"\b([A-Za-z])_([A-Za-z])\b", r"$\1_\2$", text)


#: Up to this many agents, ``Run.plot_states`` names each line in a legend
#: (beside the axes above 10 agents, the lines then told apart by colour
#: and dash); beyond it a colour bar by agent number replaces the legend.
MAX_LEGEND_AGENTS = 30

#: The dash patterns that, with the ten colours of matplotlib's cycle, keep
#: the lines of up to 40 agents distinct.
DASHES = ("-", "--", "-.", ":")


def states(x: np.ndarray, caption: str, ax: Optional["Axes"], title: Optional[str]) -> "Axes":
    """The agent states x_i[k] over k = 0..K (``x``, shape (K + 1, n)), one
    line per agent, of a run (``caption``, its size and clock, in the default title): in the ten colours of
    matplotlib's cycle with a legend inside the axes up to 10 agents; each
    of the next tens of agents in a dash of its own with the legend beside
    the axes, up to :data:`MAX_LEGEND_AGENTS`; beyond that coloured along
    viridis by agent number, with a colour bar instead of a legend."""
    mpl = _matplotlib("Run.plot_states")
    ax, new = _axes(ax, "Run.plot_states")
    k = np.arange(x.shape[0])
    n = x.shape[1]
    many = n > MAX_LEGEND_AGENTS
    cmap = mpl.colormaps["viridis"]
    for i in range(n):
        if many:
            ax.plot(k, x[:, i], color=cmap(i / max(n - 1, 1)), linewidth=1, label=f"agent {i + 1}")
        else:
            ax.plot(k, x[:, i], color=f"C{i % 10}", linestyle=DASHES[(i // 10) % len(DASHES)], label=f"agent {i + 1}")
    ax.set_xlim(0, max(x.shape[0] - 1, 1))
    _integer_ticks(ax)
    ax.set_xlabel("k")
    ax.set_ylabel("$x_i[k]$")
    ax.set_title(title if title is not None else f"Agent states $x_i[k]$ ({caption})")
    if many:
        from matplotlib.colors import Normalize

        mappable = mpl.cm.ScalarMappable(norm=Normalize(vmin=1, vmax=n), cmap=cmap)
        ax.figure.colorbar(mappable, ax=ax, label="agent i")
    elif n > 10:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="x-small", ncol=1 + n // 16)
        if new is not None:
            new.tight_layout()
    else:
        ax.legend(loc="best", fontsize="small")
    return ax


def edges(
    status: np.ndarray,
    edges: Sequence[Tuple[int, int]],
    caption: str,
    ax: Optional["Axes"],
    title: Optional[str],
) -> "Axes":
    """Each edge's status over k (``status``, shape (m, K), the codes of
    ``Run.edge_status()``; ``edges`` the scenario's edges, 1-based) of the
    run (``caption``, its size and clock, in the default title): one row per edge (first on top), step k drawn over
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
    ax.set_title(title if title is not None else f"Edges of $G^D_k$ by status ({caption})")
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


#: Graphs with more edges than this draw only the edges ever attacked in
#: ``Run.plot_edges`` by default (as ``edges.svg``).
ATTACKED_ONLY_ABOVE = 40

#: Agents are labelled with their number when there are at most this many
#: (as in ``network.svg``).
MAX_LABELLED = 40
#: Edges beyond which lines are drawn thinner, so that a dense network stays
#: legible (as in ``network.svg``).
DENSE_EDGES = 100


def link_clusters(n: int, edges: Sequence[Tuple[int, int]], codes: Sequence[int]) -> List[List[int]]:
    """The components of G^D_k: the graph of the edges (1-based pairs) whose
    status code is not attacked or recovered. 1-based agents, each
    component in increasing order, components by their smallest agent."""
    parent = list(range(n))

    def root(v: int) -> int:
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for (i, j), code in zip(edges, codes):
        if code in (INTACT, RECOVERED):
            a, b = root(i - 1), root(j - 1)
            parent[max(a, b)] = min(a, b)
    groups: dict = {}
    for v in range(n):
        groups.setdefault(root(v), []).append(v + 1)
    return [groups[r] for r in sorted(groups)]


def network(
    positions: Sequence[Tuple[float, float]],
    edges: Sequence[Tuple[int, int]],
    codes: Sequence[int],
    x: np.ndarray,
    k: int,
    caption: str,
    ax: Optional["Axes"],
    title: Optional[str],
) -> "Axes":
    """The network at step ``k`` of a run (``caption``, its size and clock, in the default title): agent i at
    ``positions[i]`` (unit square, y upwards) filled by its state x_i[k] on
    viridis over the run's whole state range (``x``, shape (K + 1, n), so
    that the pictures of two steps compare), with a colour bar; each edge
    (1-based ``edges``) in the style of its status code ``codes[e]`` at k,
    as :func:`edges` draws it (black line, blue double line, red dashes,
    purple cross with no line); each link cluster of two or more agents
    under a light halo of its own colour.

    Each artist carries a ``gid``: ``"edge i-j STATUS"`` for an edge
    (STATUS one of ``up``, ``recovered``, ``normal``, ``strong``, as the
    report's ``data-status``), ``"agents"`` for the agents (their face
    colours in agent order) and ``"cluster a b c"`` for a cluster's halo."""
    mpl = _matplotlib("Run.plot_network")
    from matplotlib.colors import Normalize
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    ax, new = _axes(ax, "Run.plot_network", (6.5, 6.2))
    n = len(positions)
    xy = np.array(positions, dtype=np.float64).reshape(n, 2)
    finite = x[np.isfinite(x)]
    lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    norm = Normalize(vmin=lo, vmax=hi if hi > lo else lo + 1.0)
    cmap = mpl.colormaps["viridis"]
    thin = len(edges) > DENSE_EDGES
    width = 0.5 if thin else 1.0
    words = ("up", "recovered", "normal", "strong")
    for (i, j), code in zip(edges, codes):
        (xa, ya), (xb, yb) = xy[i - 1], xy[j - 1]
        gid = f"edge {i}-{j} {words[code]}"
        if code == INTACT:
            ax.plot([xa, xb], [ya, yb], color="black", linewidth=2.5 * width, zorder=1, gid=gid)
        elif code == RECOVERED:
            # A double line: the blue line with a white core.
            ax.plot([xa, xb], [ya, yb], color=RECOVERED_COLOR, linewidth=4 * width, zorder=1, gid=gid)
            ax.plot([xa, xb], [ya, yb], color="white", linewidth=1.6 * width, zorder=1.1)
        elif code == NORMAL:
            ax.plot([xa, xb], [ya, yb], color="red", linewidth=2 * width, dashes=(3, 1.5), zorder=1, gid=gid)
        else:
            ax.plot(
                [(xa + xb) / 2], [(ya + yb) / 2], color=STRONG_COLOR, marker="x",
                markersize=8 * width, markeredgewidth=2 * width, linestyle="none", zorder=1.2, gid=gid,
            )
    size = 260.0 if n <= MAX_LABELLED else max(18.0, 6000.0 / n)
    components = link_clusters(n, edges, codes)
    clusters = [c for c in components if len(c) >= 2]
    halo = mpl.colormaps["tab10"]
    for index, cluster in enumerate(clusters):
        members = np.array(cluster) - 1
        ax.scatter(
            xy[members, 0], xy[members, 1], s=size * 3.2, color=halo(index % 10), alpha=0.25,
            linewidths=0, zorder=0, gid="cluster " + " ".join(map(str, cluster)),
        )
    states = np.asarray(x[k], dtype=np.float64)
    colors = [cmap(norm(v)) if np.isfinite(v) else (0.5, 0.5, 0.5, 1.0) for v in states]
    ax.scatter(xy[:, 0], xy[:, 1], s=size, c=colors, edgecolors="black", linewidths=0.8, zorder=2, gid="agents")
    if n <= MAX_LABELLED:
        for i, ((px, py), c) in enumerate(zip(xy, colors)):
            luminance = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]
            ink = "black" if luminance > 140 / 255 else "white"
            ax.text(px, py, str(i + 1), ha="center", va="center", fontsize=8, color=ink, zorder=3)
    mappable = mpl.cm.ScalarMappable(norm=norm, cmap=cmap)
    ax.figure.colorbar(mappable, ax=ax, label="$x_i[k]$", shrink=0.8)
    ax.set_xlim(-0.03, 1.03)
    ax.set_ylim(-0.03, 1.03)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    groups = len(components)
    default = f"The network $G^D_{{{k}}}$ at k = {k}, {groups} link cluster{'s' if groups != 1 else ''} ({caption})"
    ax.set_title(title if title is not None else default)
    handles = [
        Line2D([], [], color="black", linewidth=2.5, label=LABELS[INTACT]),
        Line2D([], [], color=RECOVERED_COLOR, linewidth=1.5, label=LABELS[RECOVERED]),
        Line2D([], [], color="red", linewidth=2, dashes=(3, 1.5), label=LABELS[NORMAL]),
        Line2D([], [], color=STRONG_COLOR, linestyle="none", marker="x", markeredgewidth=2, label=LABELS[STRONG]),
        Patch(color=halo(0), alpha=0.25, label="link cluster of $G^D_k$ (halo)"),
    ]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.02), ncol=2, fontsize="x-small")
    if new is not None:
        new.tight_layout()
    return ax
