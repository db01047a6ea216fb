"""A scenario on a NetworkX graph: the Petersen graph with named agents,
its theory (edge connectivity, Theta, the paper's conditions), one run, and
the final clusters drawn on the graph, into a PNG.

    python python/examples/networkx_graph.py [OUT_DIR]    # default: out/python
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import networkx as nx

import rhgame

out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("out/python")
out.mkdir(parents=True, exist_ok=True)

# 10 agents named a..j, 15 edges, every agent of degree 3: a_ij = 0.3 keeps
# each agent's weights summing to 0.9 < 1. With rho_A / beta_strong = 3 the
# attacker can strongly jam 3 edges at every step: all of one agent's.
G = nx.relabel_nodes(nx.petersen_graph(), {i: "abcdefghij"[i] for i in range(10)})
x0 = {node: (i - 4.5) / 4.5 for i, node in enumerate(G.nodes)}

scenario = rhgame.from_networkx(
    G,
    weight=0.3,
    x0=x0,
    attacker={"kappa": 3.0, "rho": 3.0, "beta": 0.5, "beta_strong": 1.0},
    defender={"kappa": 1.0, "rho": 0.5, "beta": 1.0},
    game={"a": 1.0, "b": 0.5, "horizon": 1, "steps": 30},
    name="petersen",
)

theory = rhgame.analyze(scenario)
print("lambda =", theory["lambda"], " Theta =", theory["theta"])
verdict = {True: "holds", False: "fails", None: "does not apply"}
for condition in theory["conditions"][:3]:
    print(f"{condition['label']}: {condition['inequality']}: {verdict[condition['holds']]}")

result = rhgame.run(scenario)
# Agent i (1-based) is list(G.nodes)[i - 1].
nodes = list(G.nodes)
clusters = [[nodes[i - 1] for i in c] for c in result.clusters.by_links]
print("clusters by links:", clusters)

colour = {node: c for c, members in enumerate(clusters) for node in members}
fig, ax = plt.subplots(figsize=(5, 5))
nx.draw(
    G,
    pos=nx.shell_layout(G, [nodes[5:], nodes[:5]], rotate=0),
    ax=ax,
    with_labels=True,
    node_color=[colour[n] for n in nodes],
    cmap="tab10",
    vmin=0,
    vmax=9,
)
ax.set_title(f"petersen: {len(clusters)} link cluster(s) after K = {scenario.steps}")
fig.savefig(out / "petersen.png", dpi=100)
print("wrote", out / "petersen.png")
