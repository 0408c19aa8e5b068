#!/usr/bin/env python3
"""The paper's figures of the ONERA M6 plate wing (Seber & Bendiksen 2008, seed 000, Figs. 14-15,
21-22): for each structure (linear, corotational, von-karman-global) side by side, the tip
deflection at the leading edge (probe_uz, plate_fe.probe = tip_leading) and trailing edge
(point_uz, coupled.point = tip_trailing), E_tot, W_e and E_tot - W_e against
tau = omega t / 2 pi, one PNG per figure.

usage: plot_figures.py RUNS_DIR FIGURE OMEGA [TITLE [OUTPUT.png]]
  RUNS_DIR/<structure>/history.csv are the runs of run_figures.sh; OMEGA [rad/s] is the frequency
  that makes tau (the paper's omega_1T; README.md says which mode it is). Writes OUTPUT.png
  (default RUNS_DIR/FIGURE.png) and, beside it, OUTPUT_histories.csv: the drawn columns of every
  run (every sample to t = 0.1 s, every 4th after). Fig. 14 and Fig. 15 of the paper show linear and corotational;
  Figs. 21-22 add von Karman: all three are drawn in every figure. A run that stopped early (an
  inverted cell after explosive flutter) ends where its history ends; the legend says so.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

STRUCTURES = ["linear", "corotational", "von-karman-global"]
PANELS = [("probe_uz", "tip LE deflection [m]"), ("point_uz", "tip TE deflection [m]"),
          ("E_tot", "E_tot [J]"), ("W_e", "W_e [J]"), ("E_tot - W_e", "E_tot - W_e [J]")]


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    head, data = rows[0], rows[1:]
    cols = {}
    for j, name in enumerate(head):
        key = name.split(" [")[0]
        cols[key] = [float(r[j]) for r in data]
    return cols


def failed(run):
    """True if the run's run_info.json records a solver failure (exit 2)."""
    info = os.path.join(run, "run_info.json")
    return os.path.exists(info) and '"status": "failed"' in open(info).read()


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    runs, figure, omega = sys.argv[1], sys.argv[2], float(sys.argv[3])
    title = sys.argv[4] if len(sys.argv) > 4 else figure
    fig, axes = plt.subplots(len(PANELS), 1, figsize=(8, 12), sharex=True)
    out = sys.argv[5] if len(sys.argv) > 5 else os.path.join(runs, figure + ".png")
    extract = [["structure", "t [s]", "tip LE uz [m]", "tip TE uz [m]", "E_tot [J]", "W_e [J]", "E_tot - W_e [J]"]]
    for s in STRUCTURES:
        path = os.path.join(runs, s, "history.csv")
        if not os.path.exists(path):
            continue
        h = read(path)
        tau = [omega * t / (2 * math.pi) for t in h["t"]]
        label = s
        if not os.path.exists(os.path.join(runs, s, "summary.json")) or failed(os.path.join(runs, s)):
            label += " (stopped at t = %.4g s)" % h["t"][-1]
        for ax, (key, ylabel) in zip(axes, PANELS):
            ax.plot(tau, h[key], label=label)
            ax.set_ylabel(ylabel)
        for i, t in enumerate(h["t"]):
            if t <= 0.1 + 1e-12 or i % 4 == 0:
                extract.append([s] + ["%.6g" % h[k][i] for k in ["t"] + [key for key, _ in PANELS]])
    axes[0].legend()
    axes[0].set_title(title)
    axes[-1].set_xlabel("tau = omega t / 2 pi")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    with open(os.path.splitext(out)[0] + "_histories.csv", "w", newline="") as f:
        f.write("# %s (validation/coupled_onera_m6/run_figures.sh); every sample to t = 0.1 s, "
                "every 4th after\n" % title)
        csv.writer(f, lineterminator="\n").writerows(extract)


if __name__ == "__main__":
    main()
