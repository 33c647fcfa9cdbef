#!/usr/bin/python3
"""Work against precision of the capsule validation: error of D against wall
time, from doc/data/capsule_work_precision.csv (benchmarks/
capsule_work_precision.sh). Writes doc/figures/capsule_work_precision.png.
Needs Debian's python3-matplotlib (run with /usr/bin/python3)."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "..", "doc", "data", "capsule_work_precision.csv")
out = os.path.join(here, "..", "doc", "figures", "capsule_work_precision.png")
if len(sys.argv) > 1:
    out = sys.argv[1]

rows = [r for r in csv.DictReader(line for line in open(data) if not line.startswith("#"))]
fig, axes = plt.subplots(1, 2, figsize=(10, 4))
series = {
    "a": [("regularized delta", "band", "o-"), ("point evaluation", "band", "s-")],
    "b": [("regularized delta", "band", "o-"), ("regularized delta", "uniform", "^--")],
}
titles = {
    "a": "coupling: D(kt = 3) against boundary integrals\n(Hookean, G = 0.4, 40R box)",
    "b": "mesh: D(kt = 2) against the finest band run\n(Hookean, G = 0.4, 10R box)",
}
for ax, study in zip(axes, "ab"):
    for method, mesh, style in series[study]:
        pts = [r for r in rows if r["study"] == study and r["method"] == method and r["mesh"] == mesh]
        pts.sort(key=lambda r: float(r["wall_s"]))
        if not pts:
            continue
        ax.loglog([float(r["wall_s"]) for r in pts], [float(r["error"]) for r in pts], style,
                  label=f"{method}, {mesh}")
        for r in pts:
            ax.annotate(f"L{r['level']}", (float(r["wall_s"]), float(r["error"])),
                        textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.set_xlabel("wall time, one core [s]")
    ax.set_ylabel("abs error of D")
    ax.set_title(titles[study], fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
