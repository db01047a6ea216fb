"""A parameter sweep into a pandas DataFrame, and a heatmap of it: the
fraction of initial states that reach consensus on the 4-agent path, for
the weight a of z (b = 1 - a) against the attacker's recharge rho_A.

    python python/examples/sweep_heatmap.py [OUT_DIR]     # default: out/python
"""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import rhgame

ROOT = Path(__file__).resolve().parents[2]
out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("out/python")
out.mkdir(parents=True, exist_ok=True)

# 77 grid points x 20 initial states; the same table as `rhgame sweep` writes
# to cases.csv, whatever the number of threads.
cases = rhgame.sweep(ROOT / "examples" / "sweeps" / "path4-budgets.sweep.toml")
print(len(cases), "cases;", list(cases.columns))
cases.to_csv(out / "budgets-cases.csv", index=False)

share = cases.pivot_table(index="attacker.rho", columns="game.a", values="consensus", aggfunc="mean")
print(share.round(2))

fig, ax = plt.subplots(figsize=(7, 4.5))
image = ax.imshow(share.to_numpy(), origin="lower", aspect="auto", vmin=0, vmax=1, cmap="viridis")
ax.set_xticks(range(len(share.columns)), [f"{a:g}" for a in share.columns])
ax.set_yticks(range(len(share.index)), [f"{r:g}" for r in share.index])
ax.set_xlabel("a (b = 1 - a)")
ax.set_ylabel(r"$\rho_A$ (= $\kappa_A$)")
ax.set_title("path4: share of initial states reaching consensus")
fig.colorbar(image, ax=ax, label="consensus")
fig.tight_layout()
fig.savefig(out / "budgets-heatmap.png", dpi=100)
print("wrote", out / "budgets-heatmap.png")
