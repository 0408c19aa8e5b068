#!/usr/bin/python3
"""The two LCO branches of the SS square panel above lambda ~ 950 (issue 18), followed by
continuation in lambda up and down: the modal von Karman model (modal_vk.lco_sweep with
[modal_vk_sweep] continuation) and the FE von Karman panel (piston_theory.lco_compare with
[piston_theory_lco_compare] lambdas). Not part of `dela validate` (the FE chains cost hours on
the finer meshes); the commands are in README.md.

Usage: branches.py PNG MODAL_OUT... [--fe FE_OUT...]
  MODAL_OUT: output folder of a modal continuation sweep with probe_x = 0.75
             (keep_runs: runs/<step>_modal_vk.lambda_<value>/summary.json), one line each
  FE_OUT:    output folder of an FE continuation (summary.json, keys _s<step>), one line each
Panels: w/h at 0.75a (half range) and the frequency against lambda; each sweep is drawn in its
step order, so a rising and a falling sweep show the two branches and the jumps between them.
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


def fe_steps(out):
    with open(os.path.join(out, "summary.json")) as f:
        fe = json.load(f)
    n = sum(1 for k in fe if k.startswith("lambda_s"))
    return [(s, fe[f"lambda_s{s}"], {
        "half_range_probe": fe.get(f"amplitude_point_von_karman_global_s{s}", math.nan),
        "frequency": fe.get(f"frequency_von_karman_global_s{s}", math.nan)}) for s in range(n)]


def main(png, modal_outs, fe_outs):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), dpi=110)
    panels = (("w/h at x = 0.75a (half range)", "half_range_probe"),
              ("LCO frequency ω (τ units)", "frequency"))
    def halves(steps):  # a sweep that turns (up, then down) drawn as two lines
        top = max(range(len(steps)), key=lambda i: steps[i][1])
        return [steps[: top + 1], steps[top:]] if 0 < top < len(steps) - 1 else [steps]
    series = [("modal", o, h) for o in modal_outs for h in halves(modal_steps(o))] + \
             [("FE", o, h) for o in fe_outs for h in halves(fe_steps(o))]
    for ax, (label, key) in zip(axes, panels):
        for k, (kind, out, steps) in enumerate(series):
            lam = [p[1] for p in steps]
            val = [p[2].get(key, math.nan) for p in steps]
            rising = len(lam) > 1 and lam[1] > lam[0]
            ax.plot(lam, val, ("-" if kind == "modal" else "--") + ("o" if rising else "s"),
                    ms=5 if rising else 7, mfc=None if rising else "none",
                    color=plt.cm.tab10(k),
                    label=f"{kind} {os.path.basename(os.path.normpath(out))}, "
                          f"λ {'rising' if rising else 'falling'}")
        finish(ax, "λ = 2qa³/(βD)  [-]", label)
    fig.suptitle("SS square panel, piston theory (μ/M = 0.005132, ν = 0.3): LCO branches "
                 "followed by continuation in λ (each point starts from the previous one)")
    fig.tight_layout()
    fig.savefig(png)


if __name__ == "__main__":
    args = sys.argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    fe = args.index("--fe") if "--fe" in args else len(args)
    main(args[0], args[1:fe], args[fe + 1:])
