#!/usr/bin/python3
"""The two LCO branches of the SS square panel above lambda ~ 950 (issue 18), followed by
continuation in lambda up and down: the modal von Karman model (modal_vk.lco_sweep with
[modal_vk_sweep] continuation) and the FE von Karman panel (piston_theory.lco_compare with
[piston_theory_lco_compare] lambdas). Not part of `dela validate` (the FE chains cost hours on
the finer meshes); the commands are in README.md.

Usage: branches.py MODAL_075 MODAL_050 FE_OUT PNG
  MODAL_075, MODAL_050: output folders of the modal sweep with probe_x = 0.75 and 0.5
                        (keep_runs: runs/<step>_modal_vk.lambda_<value>/summary.json)
  FE_OUT:               output folder of the FE continuation (summary.json, keys _s<step>)
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from figure_style import finish  # noqa: E402


def modal_steps(out):
    """[(step, lambda, summary)] of a continuation sweep, in step order."""
    steps = []
    for name in os.listdir(os.path.join(out, "runs")):
        step, _, rest = name.partition("_")
        with open(os.path.join(out, "runs", name, "summary.json")) as f:
            s = json.load(f)
        steps.append((int(step), float(rest.rsplit("_", 1)[-1]), s))
    return sorted(steps, key=lambda p: p[0])


def split(steps):
    """The rising and the falling part of a lambda sequence (the turn point in both)."""
    top = max(range(len(steps)), key=lambda i: steps[i][1])
    return steps[: top + 1], steps[top:]


def main(m075, m050, fe_out, png):
    a075, a050 = modal_steps(m075), modal_steps(m050)
    with open(os.path.join(fe_out, "summary.json")) as f:
        fe = json.load(f)
    n = sum(1 for k in fe if k.startswith("lambda_s"))
    fe_steps = [(s, fe[f"lambda_s{s}"], {
        "point": fe.get(f"amplitude_point_von_karman_global_s{s}", math.nan),
        "centre": fe.get(f"amplitude_von_karman_global_s{s}", math.nan),
        "omega": fe.get(f"frequency_von_karman_global_s{s}", math.nan)}) for s in range(n)]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8), dpi=110)
    panels = (("w/h at x = 0.75a (half range)", a075, "half_range_probe", "point"),
              ("w/h at the centre (half range)", a050, "half_range_probe", "centre"),
              ("LCO frequency ω (τ units)", a075, "frequency", "omega"))
    for ax, (label, modal, key, fkey) in zip(axes, panels):
        up, down = split(modal)
        ax.plot([p[1] for p in up], [p[2].get(key, math.nan) for p in up], "k-o", ms=5,
                label="modal 12x5, λ rising")
        ax.plot([p[1] for p in down], [p[2].get(key, math.nan) for p in down], "k--s", ms=7,
                mfc="none", label="modal 12x5, λ falling")
        fup, fdown = split(fe_steps)
        ax.plot([p[1] for p in fup], [p[2][fkey] for p in fup], "-o", color="tab:blue", ms=5,
                label="FE 8x8x2, λ rising")
        ax.plot([p[1] for p in fdown], [p[2][fkey] for p in fdown], "--s", color="tab:blue",
                ms=7, mfc="none", label="FE 8x8x2, λ falling")
        finish(ax, "λ = 2qa³/(βD)  [-]", label)
    fig.suptitle("SS square panel, piston theory (μ/M = 0.005132, ν = 0.3): LCO branches "
                 "followed by continuation in λ (each point starts from the previous one)")
    fig.tight_layout()
    fig.savefig(png)


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
