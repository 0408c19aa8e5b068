#!/usr/bin/python3
"""LCO measures and mesh limits from kept FE sub-run histories (issue 18, session 10).

A transcription of models/piston_theory/lco_measure.cpp (last window of 4 maxima, extremes
refined by parabolas, settle error from the last three windows; it reproduces the C++ summary to
7 digits) and of core/richardson.hpp (observed order from the last three meshes, cell size 1/n,
and the order-2 limit of the last two). It serves runs whose meshes come from different
invocations, e.g. lambda = 1000: 16x16 and 20x20 from rest_1000, 28x28 from rest28_1000.

Usage: history_limits.py RUN_DIR:N [RUN_DIR:N ...]
  RUN_DIR holds von-karman-global_NxN/history.csv (an lco_compare output's runs/ folder).
Prints, for w/h at 0.75a, the centre half range and omega (tau units): every mesh value, its
settle error, and with three or more meshes the limit (observed order) and the order-2 limit.
"""
import csv
import math
import sys

H = 0.005          # plate thickness of lco_curve.cfg [m]
T_S = 3.16227766   # (rho h a^4 / D)^(1/2) [s]: omega in tau units = omega_s * T_S


def vertex(t, w, i):
    t0, t1, t2 = t[i - 1], t[i], t[i + 1]
    d0 = (w[i] - w[i - 1]) / (t1 - t0)
    d1 = (w[i + 1] - w[i]) / (t2 - t1)
    a = (d1 - d0) / (t2 - t0)
    if a == 0:
        return t1, w[i]
    b = d0 + a * (t1 - t0)
    dt = -b / (2 * a)
    if t1 + dt < t0 or t1 + dt > t2:
        return t1, w[i]
    return t1 + dt, w[i] + b * dt + a * dt * dt


def measure(t, w, n=4):
    """(half range, omega [1/s], settle error) of the last window of n maxima."""
    mx = [vertex(t, w, i) for i in range(1, len(w) - 1) if w[i] > w[i - 1] and w[i] >= w[i + 1]]
    mn = [vertex(t, w, i) for i in range(1, len(w) - 1) if w[i] < w[i - 1] and w[i] <= w[i + 1]]
    if len(mx) < 2 * n:
        raise SystemExit("fewer than two windows of maxima")

    def win(last):
        first = last + 1 - n
        hi = max(m[1] for m in mx[first:last + 1])
        los = [e[1] for e in mn if mx[first][0] < e[0] < mx[last][0]]
        return 0.5 * (hi - (min(los) if los else hi))

    last = len(mx) - 1
    a, p = win(last), win(last - n)
    se = math.inf
    if len(mx) >= 3 * n:
        d2, d1 = a - p, p - win(last - 2 * n)
        rho = d2 / d1 if d1 != 0 else (0 if d2 == 0 else 2)
        se = abs(d2) / a if rho <= 0 else (abs(d2) * rho / (1 - rho) / a if rho < 1 else 10 * abs(d2) / a)
    span = mx[last][0] - mx[last + 1 - n][0]
    return a, 2 * math.pi * (n - 1) / span, se


def lco(run_dir, n):
    path = f"{run_dir}/von-karman-global_{n}x{n}/history.csv"
    rows = list(csv.reader(line for line in open(path) if not line.startswith("#")))
    head, data = rows[0], [[float(x) for x in r] for r in rows[1:] if r]
    col = lambda prefix: [k for k, c in enumerate(head) if c.startswith(prefix)][0]  # noqa: E731
    t = [r[0] for r in data]
    pt = measure(t, [r[col("point_uz")] / H for r in data])
    ce = measure(t, [r[col("probe_uz")] / H for r in data])
    return {"0.75a": (pt[0], pt[2]), "centre": (ce[0], ce[2]), "omega": (pt[1] * T_S, pt[2])}


def richardson(ns, f):
    """Limit at the observed order, the order, and the order-2 limit of the last two meshes."""
    (h1, h2, h3), (f1, f2, f3) = [1.0 / n for n in ns], f
    g = lambda p: (h1 ** p - h2 ** p) / (h2 ** p - h3 ** p)  # noqa: E731
    q = (f1 - f2) / (f2 - f3) if f2 != f3 else math.inf
    p = math.nan
    lo, hi = 0.05, 12.0
    if q > 0 and (g(lo) - q) * (g(hi) - q) < 0:
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if (g(lo) - q) * (g(mid) - q) <= 0 else (mid, hi)
        p = 0.5 * (lo + hi)
    lim = f3 - (f2 - f3) * h3 ** p / (h2 ** p - h3 ** p) if p == p else math.nan
    return lim, p, f3 - (f2 - f3) * h3 ** 2 / (h2 ** 2 - h3 ** 2)


def main(args):
    runs = [(a.rsplit(":", 1)[0], int(a.rsplit(":", 1)[1])) for a in args]
    vals = [lco(d, n) for d, n in runs]
    ns = [n for _, n in runs]
    for q in ("0.75a", "centre", "omega"):
        f = [v[q][0] for v in vals]
        line = f"{q:7s} " + " / ".join(f"{x:.6f}" for x in f)
        line += "   settle " + " ".join(f"{v[q][1]:.1e}" for v in vals)
        if len(ns) >= 3:
            lim, p, lim2 = richardson(ns[-3:], f[-3:])
            line += f"   limit {lim:.6f} (order {p:.2f}), order-2 limit {lim2:.6f}"
        print(line)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
