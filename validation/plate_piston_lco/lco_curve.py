#!/usr/bin/python3
"""lco_curve.png (issue 18, item 2): the LCO curve of the SS square panel over lambda = 600 ... 1200,
modal von Karman model and FE von-karman-global mesh sequence, from COMPLETE runs only.

Usage: lco_curve.py PNG [LOGS]     (LOGS: the run folders' parent, default /work/logs)

Read from the runs' own summary.json (piston_theory.lco_compare; lambda from case_used.cfg):
  FE   LOGS/lco_600/out, lco_700/out (8/12/16, t = 35 / 30 s), lco_900/out (8/12/16, t = 30 s),
       lco_900_20/out (12/16/20), lco_900_24/out (16/20/24), lco_1000/out (12/16/20, branch B
       from the settled 900 cycles, SDIRK 4e-3, t = 25 s), lco_1000_24/out (16/20/24); every
       mesh value and each sequence's Richardson limit (observed order) is drawn.
       LOGS/lco_branch/fe8: the FE 8x8 continuation chain 900 -> 1200 -> 900 (lambda steps of
       100, t = 12 s per step; the only FE runs above 1000).
  modal LOGS/lco_branch/modal12x5_fine_up and _fine_down: 12x5 modes, continuation in steps of
       25, rising (branch B) and falling from 1200 (branch A and the upper family), probe 0.75a
       (0.75a amplitude and frequency only); LOGS/lco_modal1000/p0.75, p0.5: 16x5, 900 -> 1000.
       LOGS/s10/h18 (session 10, all from rest, SDIRK 4e-3 + KLU, t = 30 s): rest_1100/out and
       rest_1200/out (16/20/24) with rest28_1100/out, rest28_1200/out (28); lambda = 1000 from rest_1000 (16, 20), lco_1000_24 (24, from
       the settled 900 cycle: the same cycle as from rest, README) and rest28_1000 (28),
       measured from the histories by history_limits.py; modal_<lambda>_0.75 / _0.5: modal 16x5
       from the case's 0.1 h start at 1100, 1200.
       LOGS/s11/h18 (session 11, same settings): rest32_1000/out, rest32_1200/out (32) and
       rest36_1200/out (36); curve_800/out (lco_curve.cfg at 800, 8/12/16, t = 30 s, ERK) and
       modal_800_16_0.75 / _0.5 (modal 16x5 at 800); modes/l1200_x20_ys4_0.75 / _0.5 (modal 20x7, spanwise
       modes 1, 3, 5, 7, at 1200: the reference of the 1200 rows).
The modal 16x5 values at 600, 700, 900 are the reference.csv rows.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, ".."))
sys.path.insert(0, here)
from figure_style import finish  # noqa: E402
from branches import fe_steps, modal_steps  # noqa: E402
import history_limits  # noqa: E402

KEYS = ("amplitude_point_von_karman_global", "amplitude_von_karman_global",
        "frequency_von_karman_global")
LABELS = ("w/h at x = 0.75a (half range)", "centre half range w/h", "LCO frequency ω (τ units)")


def lam_of(out):
    for line in open(os.path.join(out, "case_used.cfg")):
        if line.startswith("lambda ="):
            return float(line.split("=")[1].split("#")[0])
    raise SystemExit(f"{out}: no lambda in case_used.cfg")


def fe_run(out):
    """(lambda, {mesh: (0.75a, centre, omega)}, limit or None, sequence label)."""
    s = json.load(open(os.path.join(out, "summary.json")))
    meshes = sorted({int(k.rsplit("_", 1)[1]) for k in s
                     if k.startswith(KEYS[1] + "_") and k.rsplit("_", 1)[1].isdigit()})
    vals = {n: tuple(s[f"{k}_{n}"] for k in KEYS) for n in meshes}
    lim = tuple(s.get(f"{k}_extrapolated", math.nan) for k in KEYS) if len(meshes) >= 3 else None
    return lam_of(out), vals, lim, "/".join(str(n) for n in meshes[-3:])


def fe_histories(lam, runs):
    """(lambda, {mesh: values}, limit, label) from (run folder, n) pairs (history_limits.py)."""
    vals = {n: history_limits.lco(d, n) for d, n in runs}
    ns = [n for _, n in runs]
    q = ("0.75a", "centre", "omega")
    lim = tuple(history_limits.richardson(ns[-3:], [vals[n][k][0] for n in ns[-3:]])[0] for k in q)
    return lam, {n: tuple(vals[n][k][0] for k in q) for n in ns}, lim, "/".join(map(str, ns[-3:]))


def main(png, logs):
    fe = [fe_run(os.path.join(logs, d, "out")) for d in
          ("lco_600", "lco_700", "lco_900", "lco_900_20", "lco_900_24", "lco_1000", "lco_1000_24")]
    s10 = os.path.join(logs, "s10", "h18")
    s11 = os.path.join(logs, "s11", "h18")
    r1000 = [(os.path.join(s10, "rest_1000", "out", "runs"), 16),
             (os.path.join(s10, "rest_1000", "out", "runs"), 20),
             (os.path.join(logs, "lco_1000_24", "out", "runs"), 24),
             (os.path.join(s10, "rest28_1000", "out", "runs"), 28),
             (os.path.join(s11, "rest32_1000", "out", "runs"), 32)]
    fe.append(fe_histories(1000.0, r1000[:4]))
    fe.append(fe_histories(1000.0, r1000[1:]))
    for lam in (1100, 1200):
        runs = [(os.path.join(s10, f"rest_{lam}", "out", "runs"), n) for n in (16, 20, 24)]
        runs.append((os.path.join(s10, f"rest28_{lam}", "out", "runs"), 28))
        if lam == 1200:
            runs += [(os.path.join(s11, f"rest{n}_{lam}", "out", "runs"), n) for n in (32, 36)]
        for i in range(len(runs) - 2):
            fe.append(fe_histories(float(lam), runs[i:i + 3]))
    fe.append(fe_run(os.path.join(s11, "curve_800", "out")))
    modal16 = {600: (0.581977, 0.217913, 47.0484), 700: (0.846074, 0.321672, 51.4356),
               900: (1.190425, 0.474387, 59.0775)}
    a = json.load(open(os.path.join(s11, "modal_800_16_0.75", "summary.json")))
    c = json.load(open(os.path.join(s11, "modal_800_16_0.5", "summary.json")))
    modal16[800] = (a["half_range_probe"], c["half_range_probe"], a["frequency"])
    m75 = modal_steps(os.path.join(logs, "lco_modal1000", "p0.75"))
    m50 = modal_steps(os.path.join(logs, "lco_modal1000", "p0.5"))
    for (_, lam, a), (_, _, c) in zip(m75, m50):
        modal16[int(lam)] = (a["half_range_probe"], c["half_range_probe"], a["frequency"])
    for lam in (1100, 1200):
        a = json.load(open(os.path.join(s10, f"modal_{lam}_0.75", "summary.json")))
        c = json.load(open(os.path.join(s10, f"modal_{lam}_0.5", "summary.json")))
        modal16[lam] = (a["half_range_probe"], c["half_range_probe"], a["frequency"])
    a = json.load(open(os.path.join(s11, "modes", "l1200_x20_ys4_0.75", "summary.json")))
    c = json.load(open(os.path.join(s11, "modes", "l1200_x20_ys4_0.5", "summary.json")))
    modal16[1200] = (a["half_range_probe"], c["half_range_probe"], a["frequency"])  # the 1200 rows' 20x7
    up = modal_steps(os.path.join(logs, "lco_branch", "modal12x5_fine_up"))
    down = modal_steps(os.path.join(logs, "lco_branch", "modal12x5_fine_down"))
    fe8 = fe_steps(os.path.join(logs, "lco_branch", "fe8"))

    fig, axes = plt.subplots(1, 3, figsize=(16, 5.2), dpi=110)
    for q, ax in enumerate(axes):
        lam = sorted(modal16)
        ax.plot(lam, [modal16[l][q] for l in lam], "k-o", ms=5,
                label="modal 16x5 (reference rows; 1000: branch B, 1100: A, 1200: 20x7 from 0.1 h)")
        if q != 1:  # the 12x5 chains record the 0.75a probe only
            key = ("half_range_probe", None, "frequency")[q]
            ax.plot([p[1] for p in up], [p[2][key] for p in up], "-", color="0.35", lw=1,
                    label="modal 12x5, λ rising in steps of 25 (branch B)")
            ax.plot([p[1] for p in down], [p[2][key] for p in down], ":", color="0.35", lw=1.5,
                    label="modal 12x5, falling from 1200 (branch A, upper family)")
            ax.plot([p[1] for p in fe8], [p[2][key] for p in fe8], "x:", color="tab:orange",
                    label="FE 8x8 chain 900 → 1200 → 900 (steps of 100)")
        for n, col in zip((8, 12, 16, 20, 24, 28, 32, 36), (0.25, 0.35, 0.45, 0.55, 0.65, 0.75, 0.87, 1.0)):
            pts = sorted({(l, v[n][q]) for l, v, _, _ in fe if n in v})
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o--", ms=4,
                        color=plt.cm.Blues(col), label=f"FE {n}x{n}x2")
        for seq, mk in (("8/12/16", "rx"), ("12/16/20", "m+"), ("16/20/24", "g*"),
                        ("20/24/28", "c^"), ("24/28/32", "yv"), ("28/32/36", "kP")):
            pts = sorted((l, lim[q]) for l, _, lim, s in fe if lim and s == seq)
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], mk, ms=9, mew=2,
                        label=f"FE {seq} limit (observed order)")
        ax.set_xlim(580, 1220)
        finish(ax, "λ = 2qa³/(βD)  [-]", LABELS[q])
    axes[0].legend(fontsize=6.5, loc="upper left")
    for ax in axes[1:]:
        ax.legend().remove() if ax.get_legend() else None
    fig.suptitle("SS square panel LCO, modal von Kármán against the FE mesh sequence (complete runs)")
    fig.tight_layout()
    fig.savefig(png)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "/work/logs")
