#!/usr/bin/python3
"""Mach sweep of the coupled Euler panel's decay rate below flutter (issue 14), one command:

    nice -n 10 /usr/bin/python3 validation/coupled_panel/sweep.py [--jobs N] [--table] [--out DIR]
                                                                  [--mach 3,5] [--cells 6,8]

The case is input/coupled_panel_euler.cfg at fixed lambda = 2 q a^3/(beta D) = 300 and mass ratio
mu = rho_inf a/(rho h) = 0.02 (rho_inf = 0.2 kg/m^3), 4 x 4 plate, at Mach numbers M: then
q = lambda D beta/(2 a^3), U = sqrt(2 q/rho_inf), a_inf = U/M. The fluid domain is the short, low
channel x in [-0.5, 1.25], z in [0, H] (H = max(0.5, 0.6/beta)): exact for M > 1 since no wave
reflected by the top reaches the panel when 2 H beta > a (README). The quantity is the decay rate
sigma [1/s] of the dominant mode of the centre deflection (modal_decay), against piston theory (plate_fe_piston,
same plate, lambda, mu, M; the quasi-steady form of models/piston_theory with the damping factor
(M^2 - 2)/(M^2 - 1)) at the same M.

Each Euler run writes a checkpoint every 0.1 s of flow time in DIR/runs/sweep_M<M>_n<n>/; running
the command again reads back finished runs and restarts interrupted ones from their checkpoint.
--table only tabulates the finished runs (no new run). --jobs: runs at a time (default 2).
Writes sweep.csv and sweep.png next to this script (or in --out).
"""
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from study import DELA, ROOT, decay_rate  # noqa: E402

LAMBDA, RHO_INF, D, A = 300.0, 0.2, 1.0, 1.0
MACHS = [5.0, 3.0, 2.0, 1.5]
CELLS = [8, 6, 10, 12]
T_END = "1.0"  # flow time [s] of every run (study.py: 2.0; 1.0 to fit the runs into a loaded session)
# Piston theory costs seconds: its rate is taken over [0.2, 2] s, where the pencil's rate moves by
# < 1 % between orders 8, 12, 16 (over [0.2, 1] s by -5 % to +10 %: its second mode, at 15 rad/s, is
# nearly undamped and one period of the first does not separate them).
PT_T_END = "2.0"
P_M2 = 3.3  # observed order of the decay rate in the fluid mesh at M = 2 (study.py, 6/8/10 cells)


def a_inf(mach, lam=LAMBDA):
    beta = math.sqrt(mach * mach - 1.0)
    q = lam * D * beta / (2.0 * A ** 3)
    return math.sqrt(2.0 * q / RHO_INF) / mach


def channel_height(mach):
    return max(0.5, 0.6 / math.sqrt(mach * mach - 1.0))


def euler_cmd(mach, cells, d, t_end=T_END, lam=LAMBDA):
    numbers = f"--euler_mesh.numbers=Lu=0.5, Ld=0.25, H={channel_height(mach):g}"
    return [DELA, "run", os.path.join(ROOT, "input", "coupled_panel_euler.cfg"), "--output", d, "--no-plots",
            f"--coupled.a_inf={a_inf(mach, lam):.4f}", f"--euler.mach={mach:g}", f"--euler_mesh.h={1.0 / cells:.10g}",
            f"--run.t_end={t_end}", "--run.output_dt=0.005", "--euler.threads=1", "--run.checkpoint_dt=0.1", numbers]


def piston_cmd(mach, d, t_end=PT_T_END, lam=LAMBDA):
    return [DELA, "run", os.path.join(ROOT, "input", "plate_fe_piston_ss_square_lco.cfg"), "--output", d,
            "--no-plots", "--case.analysis=transient", f"--piston_theory.lambda={lam:g}",
            f"--piston_theory.mach={mach:g}", f"--run.t_end={t_end}", "--run.output_dt=0.005",
            "--plate_fe.n_chord=4", "--plate_fe.n_span=4"]


def modal_decay(history, t0=0.2, order=12, oscillating=False):
    """Decay rate [1/s] and angular frequency [rad/s] of the dominant mode of the centre deflection
    after t0: matrix pencil (Hua & Sarkar 1990) of the given order on the uniformly sampled
    history, the pole of largest amplitude. Unlike the extrema fit (study.decay_rate) it does not
    mix the two coupled modes: on piston theory it gives the same rate over [0.2, 1], [0.2, 1.5]
    and [0.2, 2] s within 2 % (the extrema fit: 0.17 to 0.21 at M = 2). oscillating: only poles
    with Im s > 0 compete, as in dela neutral-point --fit pencil (a static offset, a real pole, is
    not a flutter mode: on the M6 wing's fluid h = 2.5 it carries the most amplitude)."""
    import numpy as np
    with open(history) as f:
        lines = [l for l in f if not l.startswith("#")]
    head = lines[0].strip().split(",")
    it, iw = head.index("t [s]"), [i for i, h in enumerate(head) if h.startswith("probe_uz")][0]
    d = np.array([[float(x) for x in l.split(",")] for l in lines[1:]])
    t, y = d[d[:, it] >= t0 - 1e-12, it], d[d[:, it] >= t0 - 1e-12, iw]
    n, m = len(y), len(y) // 2
    hankel = np.array([y[i:i + m + 1] for i in range(n - m)])
    v = np.linalg.svd(hankel, full_matrices=False)[2][:order].conj().T
    z = np.linalg.eigvals(np.linalg.pinv(v[:-1]) @ v[1:])
    amp = np.linalg.lstsq(np.vander(z, n, increasing=True).T, y.astype(complex), rcond=None)[0]
    s_all = np.log(z) / (t[1] - t[0])
    weight = np.where(s_all.imag > 0, np.abs(amp), -1.0) if oscillating else np.abs(amp)
    s = s_all[int(np.argmax(weight))]
    return -s.real, abs(s.imag)


def finished(d):
    """A run that reached its end (an interrupted one also writes run_info.json, with its status)."""
    f = os.path.join(d, "run_info.json")
    if not os.path.exists(f):
        return False
    with open(f) as h:
        return json.load(h).get("status") == "ok"


def start(cmd, d, log):
    if os.path.exists(os.path.join(d, "checkpoint.bin")):
        cmd = cmd + ["--restart", os.path.join(d, "checkpoint.bin")]
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    return subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=open(log, "w"))


def run_all(jobs, work):
    """Runs every unfinished point, `jobs` at a time (cheapest first)."""
    todo = [(m, n) for n in CELLS for m in MACHS if not finished(os.path.join(work, name(m, n)))]
    todo.sort(key=lambda p: p[1] ** 4 * (1 + 1 / p[0]))
    running = []
    while todo or running:
        while todo and len(running) < jobs:
            m, n = todo.pop(0)
            d = os.path.join(work, name(m, n))
            running.append((m, n, start(euler_cmd(m, n, d), d, d + ".log"), time.time()))
        time.sleep(5)
        for r in list(running):
            if r[2].poll() is not None:
                running.remove(r)
                print(f"M = {r[0]:g}, {r[1]} cells: exit {r[2].returncode} after {time.time() - r[3]:.0f} s",
                      flush=True)


def name(mach, cells):
    return f"sweep_M{mach:g}_n{cells}"


def extrapolate(pts):
    """sigma_inf, its uncertainty and the order from (cells, sigma) pairs, sigma(h) = sigma_inf + C h^p
    with h = 1/cells: through the three finest meshes with the observed order p; none if they are not
    monotone or p is outside [1, 6]; with two meshes only, order P_M2. The
    uncertainty is the larger of |sigma_inf - sigma_finest| and its change when p is replaced by 2."""
    pts = sorted(pts)
    if len(pts) < 2:
        return float("nan"), float("nan"), float("nan")
    p = P_M2
    if len(pts) >= 3:
        (n0, s0), (n1, s1), (n2, s2) = pts[-3:]
        d1, d2 = s1 - s0, s2 - s1
        if not d1 * d2 > 0:  # not monotone: no value
            return float("nan"), float("nan"), float("nan")
        h0, h1, h2 = 1.0 / n0, 1.0 / n1, 1.0 / n2
        lo, hi = 0.1, 12.0  # (h0^p - h1^p)/(h1^p - h2^p) grows with p: bisect for d1/d2
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if (h0 ** mid - h1 ** mid) / (h1 ** mid - h2 ** mid) < d1 / d2 else (lo, mid)
        p = 0.5 * (lo + hi)
        if not 1.0 <= p <= 6.0:  # outside the asymptotic range: no extrapolated value
            return float("nan"), float("nan"), p
    (n1, s1), (n2, s2) = pts[-2:]

    def rich(order):
        h1, h2 = 1.0 / n1, 1.0 / n2
        return s2 - (s1 - s2) / (h1 ** order - h2 ** order) * h2 ** order

    s_inf = rich(p)
    return s_inf, max(abs(s_inf - s2), abs(rich(2.0) - s_inf)), p


def main():
    out = sys.argv[sys.argv.index("--out") + 1] if "--out" in sys.argv else HERE
    global MACHS, CELLS
    if "--mach" in sys.argv:
        MACHS = [float(v) for v in sys.argv[sys.argv.index("--mach") + 1].split(",")]
    if "--cells" in sys.argv:
        CELLS = [int(v) for v in sys.argv[sys.argv.index("--cells") + 1].split(",")]
    work = os.path.join(out, "runs")
    os.makedirs(work, exist_ok=True)
    for m in MACHS:  # piston theory: seconds each
        d = os.path.join(work, f"sweep_piston_M{m:g}")
        if not finished(d):
            subprocess.run(piston_cmd(m, d), cwd=ROOT, check=True, capture_output=True)
    if "--table" not in sys.argv:
        jobs = int(sys.argv[sys.argv.index("--jobs") + 1]) if "--jobs" in sys.argv else 2
        run_all(jobs, work)
    rows, summary = [], []
    for m in MACHS:
        s_pt, w_pt = modal_decay(os.path.join(work, f"sweep_piston_M{m:g}", "history.csv"))
        pts = []
        for n in sorted(CELLS):
            d = os.path.join(work, name(m, n))
            if finished(d):
                s, omega = modal_decay(os.path.join(d, "history.csv"))
                pts.append((n, s))
                rows.append((m, n, s, omega, decay_rate(os.path.join(d, "history.csv"))[0]))
        s_inf, u, p = extrapolate(pts)
        summary.append((m, s_pt, s_inf, u, p, pts, w_pt))
    write(out, rows, summary)


def write(out, rows, summary):
    with open(os.path.join(out, "sweep.csv"), "w") as f:
        f.write(f"# coupled Euler panel, lambda = {LAMBDA:g}, mu = 0.02, plate 4x4: decay rate of the centre "
                "deflection against piston theory (sweep.py)\n")
        f.write("mach,fluid_cells_per_side,decay_rate [1/s],omega [rad/s],decay_rate_extrema [1/s],"
                "piston_theory [1/s],piston_theory_omega [rad/s]\n")
        pt = {s[0]: s for s in summary}
        for m, n, s, om, se in rows:
            f.write(f"{m:g},{n},{s:.6f},{om:.4f},{se:.6f},{pt[m][1]:.6f},{pt[m][6]:.4f}\n")
        for m, s_pt, s_inf, u, p, _, w_pt in summary:
            f.write(f"{m:g},extrapolated p={p:.2f},{s_inf:.6f},,,{s_pt:.6f},{w_pt:.4f}\n")
            f.write(f"{m:g},uncertainty,{u:.6f},,,,\n")
    for m, s_pt, s_inf, u, p, pts, _ in summary:
        rel = (s_inf - s_pt) / s_pt
        print(f"M = {m:g}: meshes {pts}; sigma_inf = {s_inf:.4f} +- {u:.4f} (p = {p:.2f}); piston theory "
              f"{s_pt:.4f}; difference {100 * rel:+.1f} % +- {100 * u / s_pt:.1f} %", flush=True)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=110)
    ms = sorted(s[0] for s in summary)
    ax.plot(ms, [next(s[1] for s in summary if s[0] == m) for m in ms], "k--o", label="piston theory (4x4 plate)")
    for n in sorted({r[1] for r in rows}):
        pr = sorted((r[0], r[2]) for r in rows if r[1] == n)
        ax.plot([p[0] for p in pr], [p[1] for p in pr], "s:", ms=4, label=f"coupled Euler, {n} cells per side")
    ex = [s for s in summary if not math.isnan(s[2])]
    ax.errorbar([s[0] for s in ex], [s[2] for s in ex], yerr=[s[3] for s in ex], fmt="o", color="tab:red",
                capsize=4, label="coupled Euler, extrapolated")
    ax.set_xlabel("Mach number M")
    ax.set_ylabel("decay rate sigma [1/s]")
    ax.set_title(f"lambda = {LAMBDA:g}, mu = 0.02: decay rate")
    ax.legend(fontsize=8)
    pts = {s[0]: s[1] for s in summary}
    for n in sorted({r[1] for r in rows}):
        pr = sorted((r[0], r[2]) for r in rows if r[1] == n)
        bx.plot([1.0 / (m * m - 1.0) for m, _ in pr], [100 * (v - pts[m]) / pts[m] for m, v in pr], "s:", ms=4,
                label=f"{n} cells per side")
    x = [1.0 / (s[0] ** 2 - 1.0) for s in ex]
    bx.errorbar(x, [100 * (s[2] - s[1]) / s[1] for s in ex], yerr=[100 * s[3] / s[1] for s in ex], fmt="o",
                color="tab:red", capsize=4, label="extrapolated")
    bx.axhline(0.0, color="k", lw=0.8)
    bx.set_xlim(left=0)
    bx.set_xlabel("1/(M^2 - 1)")
    bx.set_ylabel("difference [%]")
    bx.set_title("(Euler - piston theory)/piston theory")
    bx.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sweep.png"))


if __name__ == "__main__":
    main()
