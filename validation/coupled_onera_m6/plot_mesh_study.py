#!/usr/bin/env python3
"""The fluid-mesh study of the fit point's growth rate (README.md, session 18): sigma of the tip
LE's dominant oscillating mode (after 0.03 s; ../coupled_panel/sweep.py modal_decay, as
convergence.sh prints it) of every run ssR_hH of convergence.sh in OUT (far field R c_r, fluid
size H, the 30k case's IMEX integrator, strong symmetry; and ss_30k, the 30k case, as H = 1.37
at R = 12.4), against the fluid mesh's node count
(from the run's log line "fluid mesh: N nodes"), with the runs whose H differs by 2 % (the same
size, remeshed) in one colour per group.

usage: plot_mesh_study.py OUT R OUTPUT.png
Writes OUTPUT.png and OUTPUT.csv beside it (run, h, nodes, sigma [1/s], omega [rad/s], t_reached
[s]: a run that stopped early, exit 2, is fitted from 0.03 s to where it stopped and ringed); prints
the table and, per group of sizes within 4.5 % of its largest, the mean and the spread.
"""
import csv
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "coupled_panel"))
from sweep import modal_decay  # noqa: E402

out, far, png = sys.argv[1], sys.argv[2], sys.argv[3]
rows = []
prefix = f"ss{far}_h"
for name in sorted(os.listdir(out)):
    hist = os.path.join(out, name, "history.csv")
    # ss_30k is the 30k case itself (input/coupled_m6_plate_wing.cfg: h = 1.37 at 12.4 c_r)
    h = name[len(prefix):] if name.startswith(prefix) else "1.37" if name == "ss_30k" and far == "12.4" else None
    if h is None or not os.path.isdir(os.path.join(out, name)) or not os.path.exists(hist):
        continue
    with open(os.path.join(out, name + ".log")) as f:
        nodes = int(re.search(r"fluid mesh: (\d+) nodes", f.read()).group(1))
    with open(os.path.join(out, name, "run_info.json")) as f:
        t_end = json.load(f)["t_reached"]
    d, w = modal_decay(hist, t0=0.03, order=8, oscillating=True)
    rows.append((name, float(h), nodes, -d, w, t_end))
rows.sort(key=lambda r: -r[1])
base = os.path.splitext(png)[0]
with open(base + ".csv", "w", newline="") as f:
    wr = csv.writer(f)
    wr.writerow(["run", "h", "nodes", "sigma [1/s]", "omega [rad/s]", "t_reached [s]"])
    for r in rows:
        wr.writerow([r[0], r[1], r[2], f"{r[3]:.4f}", f"{r[4]:.3f}", f"{r[5]:.4f}"])

groups = []  # sizes within 4.5 % of the group's first (a size and its +-2 % remeshings)
for r in rows:
    if groups and abs(r[1] / groups[-1][0][1] - 1) < 0.045:
        groups[-1].append(r)
    else:
        groups.append([r])
print("run,h,nodes,sigma [1/s],omega [rad/s],t_reached [s]")
for r in rows:
    print(f"{r[0]},{r[1]},{r[2]},{r[3]:.4f},{r[4]:.3f},{r[5]:.4f}")
print("group (h),meshes,mean sigma,min,max")
for g in groups:
    s = [r[3] for r in g]
    print(f"{g[0][1]:g}..{g[-1][1]:g},{len(g)},{sum(s) / len(s):.3f},{min(s):.3f},{max(s):.3f}")

fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
for k, g in enumerate(groups):
    c = f"C{k % 10}"
    label = f"h = {g[0][1]:g}" if len(g) == 1 else f"h = {g[-1][1]:g}..{g[0][1]:g}"
    ax[0].plot([r[2] for r in g], [r[3] for r in g], "o", color=c, label=label)
    ax[1].plot([r[2] for r in g], [r[4] for r in g], "o", color=c)
    short = [r for r in g if r[5] < 0.1999]  # stopped early (exit 2): sigma over 0.03 s .. t_reached
    ax[0].plot([r[2] for r in short], [r[3] for r in short], "o", ms=12, mfc="none", color="k")
for a in ax:
    a.set_xscale("log")
    a.set_xlabel("fluid mesh nodes")
    a.grid(True, which="both", alpha=0.3)
ax[0].set_ylabel("growth rate sigma [1/s]")
ax[1].set_ylabel("frequency omega [rad/s]")
ax[0].axhline(0.0, color="k", lw=0.8)
ax[0].plot([], [], "o", ms=12, mfc="none", color="k", label="stopped early (exit 2)")
ax[0].legend(fontsize=7, ncol=2)
fig.suptitle(f"M6 fit point (linear plate, h/c_r 0.025, rho 5.803): far field {far} c_r, strong symmetry, IMEX")
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"wrote {png} and {base}.csv")
