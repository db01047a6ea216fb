"""Run a shipped scenario and plot it: the agent states and the status of
every edge over k (the paper's Sec. 8.1.1, Figs. 3 and 4), into one PNG.

    python python/examples/run_and_plot.py [OUT_DIR]      # default: out/python
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # write files; no window
import matplotlib.pyplot as plt

import rhgame

ROOT = Path(__file__).resolve().parents[2]
out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("out/python")
out.mkdir(parents=True, exist_ok=True)

scenario = rhgame.Scenario.from_toml(ROOT / "examples" / "path4.toml")
result = rhgame.run(scenario)

print(f"{scenario.n} agents, {scenario.m} edges, h = {scenario.horizon}, K = {scenario.steps}")
print("total applied utility", result.summary["total_applied_utility"])
print("clusters by links", result.clusters.by_links, "consensus", result.clusters.consensus)
print(result.steps[["k", "strong", "normal", "recovered", "z", "applied_utility"]].head())

fig, (states, edges) = plt.subplots(2, 1, figsize=(8, 9))
result.plot_states(ax=states)
result.plot_edges(ax=edges)
fig.tight_layout()
fig.savefig(out / "path4.png", dpi=100)
print("wrote", out / "path4.png")
