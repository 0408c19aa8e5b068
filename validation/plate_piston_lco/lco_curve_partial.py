#!/usr/bin/python3
"""Usage: lco_curve_partial.py PNG. Interim lco_curve figure: modal reference (reference.csv rows, lambda = 800 row values) with
tolerance bands, and the FE meshes that have finished (session 5 lambda = 800 runs from the
README tables; lambda = 900 at t = 30 s, 8x8/12x12/16x16 and the 8/12/16 limits, from the run's
summary.json; session 7: lambda = 600 and 700, 8x8 and 12x12 at t = 20 s, read back through
lco_compare from the kept runs, README "Session 7")."""
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from figure_style import finish
# Measured (README: lambda = 800 convergence table of session 5; lambda = 900 table of session 6):
# w/h at 0.75a, centre half range, omega per mesh.
fe = {"600": {"8": [0.632369, 0.258613, 45.6686], "12": [0.608971, 0.237914, 46.4509]},
      "700": {"8": [0.908386, 0.389315, 49.8570], "12": [0.879134, 0.352646, 50.7503]},
      "800": {"8": [1.1183, 0.4862, 53.81], "12": [1.0785, 0.4380, 54.80], "16": [1.0615, 0.4206, 55.14]},
      "900": {"8": [1.27387, 0.57860, 57.4401], "12": [1.23296, 0.51767, 58.4482],
              "16": [1.21603, 0.49879, 58.7433]}}
# The 8/12/16 Richardson limits (observed order) of the lambda = 900 run at t = 30 s (validation rows):
limit = {900: (1.18550, 0.479108, 59.0247)}
modal = {600: (0.581977, 0.217913, 47.0484), 700: (0.846074, 0.321672, 51.4356),
         800: (1.0358, 0.39676, 55.568), 900: (1.190425, 0.474387, 59.0775)}
tol = (0.013, 0.005, 0.0008)
labels = ("w/h at x = 0.75a (half range)", "centre half range w/h", "LCO frequency ω (τ units)")
fig, axes = plt.subplots(1, 3, figsize=(15, 4.8), dpi=110)
lam = sorted(modal)
for q, ax in enumerate(axes):
    ref = [modal[l][q] for l in lam]
    ax.fill_between(lam, [r * (1 - tol[q]) for r in ref], [r * (1 + tol[q]) for r in ref],
                    color="0.8", label="± row tolerance")
    ax.plot(lam, ref, "k-o", ms=4, label="modal von Kármán 16x5 (reference)")
    for k, n in enumerate(("8", "12", "16")):
        pts = [(float(l), v[n][q]) for l, v in fe.items() if n in v]
        pts.sort()
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o--", ms=5,
                    color=plt.cm.Blues(0.45 + 0.25 * k), label=f"FE {n}x{n}x2 (finished runs)")
    for l, v in limit.items():
        ax.plot([l], [v[q]], "rx", ms=9, mew=2, label="FE 8/12/16 Richardson limit")
    finish(ax, "λ = 2qa³/(βD)  [-]", labels[q])
fig.suptitle("LCO of the SS square panel: the FE meshes that finished (λ = 800: session 5; "
             "900: session 6, t = 30 s; 600, 700: 8x8 and 12x12, session 7) against the modal reference")
fig.tight_layout()
fig.savefig(sys.argv[1])
