#!/usr/bin/python3
"""Convergence study of the coupled Euler panel below flutter (issue 14, item 4), one command:

    nice -n 10 /usr/bin/python3 validation/coupled_panel/study.py [--quick] [--out DIR] [--reuse]

(--reuse: take the runs already in DIR/runs instead of running them again.)

The case is input/coupled_panel_euler.cfg (simply supported square panel in the floor of a
supersonic channel, M = 2, mu = 0.02) at lambda = 300 (a_inf = 25.49 m/s), below piston
theory's onset (lambda_cr = 512.6): the panel, started with a velocity in its first mode, decays.
The quantity is the decay rate sigma [1/s] of the centre deflection, the slope of ln|w| at
its successive extrema (parabolic interpolation of the history rows) after t0 = 0.2 s. It is
measured for
  - the fluid mesh (euler_mesh.h: 4, 6, 8, 10 cells per panel side) on the 4 x 4 plate,
  - the plate mesh (4 x 4, 8 x 8) on the 4- and 8-cell fluid meshes,
  - the time tolerance (rtol 1e-5, 1e-7) on the coarse meshes,
and against piston theory (plate_fe_piston, same plate, same lambda, mu, M) on 4 x 4 and 8 x 8.
Writes study.csv and study.png next to this script (or in --out).
"""
import csv
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
DELA = os.path.join(ROOT, "build", "bin", "dela")
T0 = 0.2


def run(name, case, overrides, out, reuse):
    d = os.path.join(out, name)
    if reuse and os.path.exists(os.path.join(d, "run_info.json")):
        with open(os.path.join(d, "run_info.json")) as f:
            wall = json.load(f).get("wall_s", float("nan"))
        return os.path.join(d, "history.csv"), wall
    cmd = [DELA, "run", os.path.join(ROOT, "input", case), "--output", d, "--no-plots"] + overrides
    t = time.time()
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{name}: exit {r.returncode}\n{r.stderr}")
    return os.path.join(d, "history.csv"), time.time() - t


def decay_rate(history):
    rows = []
    with open(history) as f:
        lines = [l for l in f if not l.startswith("#")]
    head = next(csv.reader([lines[0]]))
    it = head.index("t [s]")
    iw = [i for i, h in enumerate(head) if h.startswith("probe_uz")][0]
    for l in lines[1:]:
        v = next(csv.reader([l]))
        rows.append((float(v[it]), float(v[iw])))
    t = [r[0] for r in rows]
    w = [r[1] for r in rows]
    pts = []
    for i in range(1, len(w) - 1):
        a, b, c = abs(w[i - 1]), abs(w[i]), abs(w[i + 1])
        if b > a and b >= c and t[i] >= T0 and w[i - 1] * w[i] > 0 and w[i] * w[i + 1] > 0:
            den = a - 2 * b + c
            s = 0.5 * (a - c) / den if den != 0 else 0.0  # vertex of the parabola
            pts.append((t[i] + s * (t[i + 1] - t[i]), b - 0.25 * (a - c) * s))
    if len(pts) < 2:
        return float("nan"), len(pts)
    n = len(pts)
    mt = sum(p[0] for p in pts) / n
    ml = sum(math.log(p[1]) for p in pts) / n
    sxx = sum((p[0] - mt) ** 2 for p in pts)
    sxy = sum((p[0] - mt) * (math.log(p[1]) - ml) for p in pts)
    return -sxy / sxx, n  # decay rate: positive when decaying


def main():
    quick = "--quick" in sys.argv
    out = sys.argv[sys.argv.index("--out") + 1] if "--out" in sys.argv else HERE
    work = os.path.join(out, "runs")
    t_end = "1.2" if quick else "2.0"
    common = ["--coupled.a_inf=25.49", f"--run.t_end={t_end}", "--run.output_dt=0.005", "--euler.threads=1"]
    pt = ["--case.analysis=transient", "--piston_theory.lambda=300", f"--run.t_end={t_end}", "--run.output_dt=0.005"]
    runs = [
        ("piston 4x4", "plate_fe_piston_ss_square_lco.cfg", pt + ["--plate_fe.n_chord=4", "--plate_fe.n_span=4"],
         "piston", 4, 0, 1e-5),
        ("piston 8x8", "plate_fe_piston_ss_square_lco.cfg", pt, "piston", 8, 0, 1e-5),
        ("euler h=1/4 plate 4x4", "coupled_panel_euler.cfg", common + ["--euler_mesh.h=0.25"], "fluid", 4, 4, 1e-5),
        ("euler h=1/4 plate 4x4 rtol 1e-7", "coupled_panel_euler.cfg",
         common + ["--euler_mesh.h=0.25", "--integrator.rtol=1e-7", "--integrator.atol=1e-10"], "time", 4, 4, 1e-7),
        ("euler h=1/4 plate 8x8", "coupled_panel_euler.cfg",
         common + ["--euler_mesh.h=0.25", "--plate_fe.n_chord=8", "--plate_fe.n_span=8"], "plate", 8, 4, 1e-5),
        ("euler h=1/6 plate 4x4", "coupled_panel_euler.cfg", common + ["--euler_mesh.h=0.1666666667"], "fluid", 4, 6,
         1e-5),
    ]
    if not quick:
        runs.append(("euler h=1/8 plate 4x4", "coupled_panel_euler.cfg", common + ["--euler_mesh.h=0.125"], "fluid",
                     4, 8, 1e-5))
        runs.append(("euler h=1/8 plate 8x8", "coupled_panel_euler.cfg",
                     common + ["--euler_mesh.h=0.125", "--plate_fe.n_chord=8", "--plate_fe.n_span=8"], "plate", 8, 8,
                     1e-5))
        runs.append(("euler h=1/10 plate 4x4", "coupled_panel_euler.cfg", common + ["--euler_mesh.h=0.1"], "fluid",
                     4, 10, 1e-5))
    table = []
    for name, case, ov, kind, nplate, ncells, rtol in runs:
        hist, wall = run(name.replace(" ", "_").replace("/", "_").replace("=", ""), case, ov, work, "--reuse" in sys.argv)
        sigma, npk = decay_rate(hist)
        print(f"{name:36s} sigma = {sigma:.4f} 1/s from {npk} extrema ({wall:.0f} s)", flush=True)
        table.append((name, kind, nplate, ncells, rtol, sigma, npk, wall))
    with open(os.path.join(out, "study.csv"), "w") as f:
        f.write("# coupled Euler panel at lambda = 300, M = 2, mu = 0.02: decay rate of the centre deflection\n")
        f.write("run,kind,plate_n,fluid_cells_per_side,rtol,decay_rate [1/s],extrema,wall [s]\n")
        for r in table:
            f.write(f"{r[0]},{r[1]},{r[2]},{r[3]},{r[4]:g},{r[5]:.6f},{r[6]},{r[7]:.0f}\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    fl = [(r[3], r[5]) for r in table if r[1] == "fluid"]
    ax.plot([1.0 / c for c, _ in fl], [s for _, s in fl], "o-", label="coupled Euler, plate 4x4 (fluid mesh)")
    for r in table:
        if r[1] == "piston":
            ax.axhline(r[5], ls="--" if r[2] == 4 else ":", color="k", label=f"piston theory, plate {r[2]}x{r[2]}")
        if r[1] == "plate":
            ax.plot([1.0 / r[3]], [r[5]], "s", color="tab:green", label="coupled, plate 8x8" if r[3] == 4 else None)
        if r[1] == "time":
            ax.plot([1.0 / r[3]], [r[5]], "x", ms=10, label="coupled, rtol 1e-7")
    ax.set_xlabel("fluid cell size / panel side")
    ax.set_ylabel("decay rate sigma [1/s]")
    ax.set_xlim(left=0)
    ax.set_title("Euler panel below flutter (lambda = 300, M = 2): decay rate")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "study.png"))


if __name__ == "__main__":
    main()
