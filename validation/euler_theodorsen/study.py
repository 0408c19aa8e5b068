#!/usr/bin/env python3
"""Mesh, time-step, far-field and Mach study of the Theodorsen cases (README.md).

  python3 study.py collect RUNS_DIR > results_annulus.csv    one row per run and harmonic, from each run's
                                                     summary.json and case_used.cfg
  python3 study.py table results_annulus.csv         Markdown tables: the mesh sequence against
                                                     Theodorsen x 1/beta, observed order,
                                                     Richardson limit, and the other studies
  python3 study.py reference results_annulus.csv > reference.csv    the rows for `dela validate` (the
                                                     h = 2 mesh of the case files) with the
                                                     tolerance budget of each (budget() below)
  python3 study.py check results_annulus.csv reference.csv   the rows against the h = 2 runs (Markdown)
  /usr/bin/python3 study.py plot results_annulus.csv theodorsen_k.png     |CL|/A and phase against k

Run names (collect) are free; the columns come from the configuration: motion, h, cfl, the far
field (x_down of the rectangle, r_far of the annulus, 0 without one), the section thickness tc,
the fit window's start, M and the harmonic n (k = n omega b / U with b = 1/2).

Two families of runs: `results.csv` (sessions 7-10: the rectangle far field of diamond.geo, the
fit a quarter period after the start) and `results_annulus.csv` (session 11 on, the rows' case:
diamond_annulus.geo with r_far = 120, the fit one base period after the start). Give
`--family rect` to the table, reference and plot commands for the first; the default is the
annulus family, whose budget takes its far-field item from r_far = 240, its thickness item from
the 0.5 % diamond and its start-transient item from start_transient.csv.
"""
import csv
import functools
import json
import math
import os
import sys

import theodorsen

COLS = ["run", "motion", "h", "cfl", "x_down", "r_far", "tc", "fit_start", "mach", "harmonics", "n", "k", "gain",
        "phase_deg"]

# The rows' family: what base() selects unless told otherwise (main() sets it from --family).
FAMILIES = {"rect": dict(x_down=15.0, r_far=0.0, tc=0.02, fit_start=52.36),
            "annulus": dict(x_down=15.0, r_far=120.0, tc=0.02, fit_start=261.8)}
FAMILY = dict(FAMILIES["annulus"], name="annulus")
# The larger far field each family compares with (the far-field item), and its caption.
FAR = {"rect": ({"x_down": 30.0}, "x_down = 15 (a) against 30 (b), x_up and y_side doubled"),
       "annulus": ({"r_far": 240.0}, "annulus r_far = 120 (a) against 240 (b)")}


def family_caption():
    far = (f"far field x_down = {FAMILY['x_down']:g}" if FAMILY["name"] == "rect"
           else f"annulus far field r_far = {FAMILY['r_far']:g}")
    return f"{far}, fit after t = {FAMILY['fit_start']:.1f}"


def read_cfg(path):
    sec, out = "", {}
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if line.startswith("[") and line.endswith("]"):
            sec = line[1:-1]
        elif "=" in line:
            key, val = line.split("=", 1)
            out[f"{sec}.{key.strip()}"] = val.strip()
    return out


def collect(root):
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow(COLS)
    for name in sorted(os.listdir(root)):
        d = os.path.join(root, name)
        if not os.path.exists(os.path.join(d, "summary.json")):
            continue
        s, c = json.load(open(os.path.join(d, "summary.json"))), read_cfg(os.path.join(d, "case_used.cfg"))
        mach, omega = float(c["euler.mach"]), float(c["euler.motion_omega"])
        numbers = dict(kv.strip().split("=") for kv in c["euler_mesh.numbers"].strip("\"").split(","))
        harm = [float(v) for v in c.get("euler.motion_harmonics", "1").split(",")]
        for n in harm:
            key = f"CL_h{n:g}_"
            if key + "gain" not in s:
                continue
            k = n * omega * 0.5 / mach
            w.writerow([name, c["euler.motion"], c["euler_mesh.h"], c.get("integrator.cfl", "1"), numbers["x_down"],
                        numbers.get("r_far", "0"), numbers.get("tc", "0.02"), c["euler_transient.fit_start"],
                        mach, len(harm), f"{n:g}", f"{k:.6g}", f"{s[key + 'gain']:.6f}", f"{s[key + 'phase_deg']:.4f}"])


def load(path):
    rows = list(csv.DictReader(open(path)))
    for r in rows:
        for k, default in (("r_far", "0"), ("tc", "0.02"), ("fit_start", "52.36")):  # files before session 11
            r.setdefault(k, default)
        for k in ("h", "cfl", "x_down", "r_far", "tc", "fit_start", "mach", "k", "gain", "phase_deg"):
            r[k] = float(r[k])
        r["fit_start"] = round(r["fit_start"], 2)
        r["harmonics"] = int(r["harmonics"])
    return rows


def theory(motion, k, mach):
    L = theodorsen.lift(k, mach) if motion == "pitch" else theodorsen.plunge_lift(k, mach) / 0.5
    return abs(L), math.degrees(math.atan2(L.imag, L.real))


POSSIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "possio_m03.csv")


@functools.lru_cache(maxsize=None)
def read_table(path):
    """Rows of a CSV table ('#' lines skipped), read once per process."""
    with open(path) as f:
        return tuple(csv.DictReader(line for line in f if not line.startswith("#")))


def possio(motion, k):
    """The compressible (Possio) lift at M 0.3 in dela's units, from possio_m03.csv
    (`/usr/bin/python3 possio.py --table 0.3 0.05,0.1,0.2,0.3,0.5 > possio_m03.csv`)."""
    for r in read_table(POSSIO):
        if r["motion"] == motion and abs(float(r["k"]) - k) < 1e-9:
            return float(r["gain"]), float(r["phase_deg"])
    raise KeyError(f"{POSSIO}: no row for {motion} k = {k}")


def base(rows, motion, **kw):
    """Rows of the multi-harmonic M 0.3 runs at CFL 1 of the rows' family (FAMILY), unless kw says."""
    want = dict(cfl=1.0, mach=0.3, harmonics=5, **{a: v for a, v in FAMILY.items() if a != "name"})
    want.update(kw)
    return [r for r in rows if r["motion"] == motion and all(r[a] == v for a, v in want.items())]


def richardson(f, r):
    """f coarse -> fine on meshes refined by r: (observed order or None, limit, error of the finest).
    Monotone pairs give p = ln(d1/d2)/ln r; outside 0.5 <= p <= 4 (or non-monotone) the order is
    not trusted and the error of the finest is bounded at first order by |f3 - f2| / (r - 1)."""
    d1, d2 = f[1] - f[0], f[2] - f[1]
    p = None
    if d1 * d2 > 0:
        p = math.log(d1 / d2) / math.log(r)
        if not 0.5 <= p <= 4.0:
            p = None
    q = p if p is not None else 1.0
    lim = f[2] + d2 / (r ** q - 1.0)
    return p, lim, abs(f[2] - lim)


def mesh_table(rows, motion):
    data = base(rows, motion)
    hs = sorted({r["h"] for r in data}, reverse=True)
    ks = sorted({r["k"] for r in data})
    get = lambda h, k, q: next(r[q] for r in data if r["h"] == h and abs(r["k"] - k) < 1e-9)  # noqa: E731
    unit = "per rad" if motion == "pitch" else "per unit h0, c = 1"
    print(f"\n**{motion}** (|CL|/A {unit}; phase: lead of CL over the motion, deg; M 0.3, CFL 1, {family_caption()})\n")
    head = "| k | Theodorsen/β |" + "".join(f" h = {h:.3g} |" for h in hs) + " order | Richardson | err. of finest |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    out = {}
    for k in ks:
        A, ph = theory(motion, k, 0.3)
        for q, ref, fmt in (("gain", A, "{:.4f}"), ("phase_deg", ph, "{:.2f}")):
            f = [get(h, k, q) for h in hs]
            cells = []
            for v in f:
                e = (v / ref - 1) * 100 if q == "gain" else v - ref
                cells.append(fmt.format(v) + (f" ({e:+.1f} %)" if q == "gain" else f" ({e:+.2f}°)"))
            p, lim, err = richardson(f[-3:], hs[-2] / hs[-1]) if len(f) >= 3 else (None, float("nan"), float("nan"))
            le = (lim / ref - 1) * 100 if q == "gain" else lim - ref
            errs = f"{err / abs(f[-1]) * 100:.2f} %" if q == "gain" else f"{err:.2f}°"
            print(f"| {k:g} {'amp' if q == 'gain' else 'phase'} | {fmt.format(ref)} | " + " | ".join(cells) +
                  f" | {'-' if p is None else f'{p:.2f}'} | {fmt.format(lim)} ({le:+.2f}{' %' if q == 'gain' else '°'}) | {errs} |")
            out[(k, q)] = (f[-1], ref, err)
    return out


def pair_table(rows, motion, title, a, b):
    """Differences between two sets of runs (dicts of base() overrides), per k."""
    A, B = base(rows, motion, **a), base(rows, motion, **b)
    if not A or not B:
        return
    print(f"\n{title} ({motion}):\n")
    print("| h | k | amp a | amp b | diff | phase a | phase b | diff |")
    print("|---|---|---|---|---|---|---|---|")
    for ra in A:
        rb = next((r for r in B if r["h"] == ra["h"] and abs(r["k"] - ra["k"]) < 1e-9), None)
        if rb is None:
            continue
        print(f"| {ra['h']:.3g} | {ra['k']:g} | {ra['gain']:.4f} | {rb['gain']:.4f} | {(rb['gain'] / ra['gain'] - 1) * 100:+.3f} % | "
              f"{ra['phase_deg']:.3f} | {rb['phase_deg']:.3f} | {rb['phase_deg'] - ra['phase_deg']:+.3f}° |")


def mach_table(rows, motion):
    single = [r for r in rows if r["motion"] == motion and r["harmonics"] == 1 and r["cfl"] == 1.0]
    if not single:
        return
    print(f"\nMach dependence at k = 0.5, one harmonic ({motion}): β |CL| is Mach-independent if Prandtl-Glauert holds\n")
    print("| M | h | amp | Theodorsen/β | β amp | phase | Theodorsen phase |")
    print("|---|---|---|---|---|---|---|")
    for r in sorted(single, key=lambda r: (r["h"], r["mach"])):
        A, ph = theory(motion, r["k"], r["mach"])
        beta = math.sqrt(1 - r["mach"] ** 2)
        print(f"| {r['mach']:g} | {r['h']:g} | {r['gain']:.4f} ({(r['gain'] / A - 1) * 100:+.2f} %) | {A:.4f} | {beta * r['gain']:.4f} | "
              f"{r['phase_deg']:.2f} | {ph:.2f} |")


def table(path):
    rows = load(path)
    for motion in ("pitch", "plunge"):
        if base(rows, motion):
            mesh_table(rows, motion)
        pair_table(rows, motion, "Time step, CFL 1 (a) against CFL 2 (b)", {}, {"cfl": 2.0})
        pair_table(rows, motion, "Far field, " + FAR[FAMILY["name"]][1], {}, FAR[FAMILY["name"]][0])
        if FAMILY["name"] == "annulus":
            pair_table(rows, motion, "Thickness, 2 % (a) against 0.5 % diamond (b)", {}, {"tc": 0.005})
        single = {"harmonics": 1}
        pair_table(rows, motion, "Five harmonics at once (a) against the single harmonic k = 0.5 (b)", {}, single)
        mach_table(rows, motion)


def pick(rows, motion, h, k, q, **kw):
    sel = [r for r in base(rows, motion, **kw) if abs(r["h"] - h) < 1e-3 and abs(r["k"] - k) < 1e-9]
    return sel[0][q] if sel else None


def budget(rows, motion, k, q, h_row=2.0, compressible=True):
    """Tolerance of the row (motion, k, q) at mesh h_row, as a list of (item, value): relative for
    the amplitude, degrees for the phase. Items, each measured (README.md):
      mesh       |f(h_row) - f_inf|, f_inf the Richardson limit of the three finest meshes
                 (refined by sqrt 2) with their observed order if monotone with 0.5 <= p <= 4,
                 else at first order from the finest pair (richardson());
      far field  the change to the larger far field (FAR: rectangle x_down 15 -> 30, annulus r_far
                 120 -> 240) on the row's mesh (the same motion, else pitch), else at h = 2.83;
      time step  |f(CFL 2) - f(CFL 1)| at h = 4 (a bound of the CFL 1 error for any order >= 1);
      PG         (only against Theodorsen x 1/beta, compressible=False; the rows use the Possio
                 reference, which carries the Mach dependence itself) the Prandtl-Glauert error at M 0.3: the change of beta f between M 0.15 and 0.3
                 at k = 0.5 (h = 2.83, one harmonic) divided by 1 - (0.15/0.3)^2 (error ~ M^2),
                 scaled by k / 0.5 (it grows with k M^2);
      harmonics  |one harmonic - five harmonics| at k = 0.5, h = 2.83 (cross terms, start transient);
      thickness  the 2 % section against the flat plate of the reference. Rectangle family: 1.5 % on the
                 amplitude (0.77 t/c), 0 on the phase. Annulus family: measured, the 2 % and 0.5 %
                 diamonds on the row's mesh extrapolated linearly in t/c to the plate,
                 |f(0.005) - f(0.02)| 0.02 / 0.015 (a new section is a new mesh, so this holds
                 the mesh scatter too);
      start      the start transient left in the window (start_transient.csv, linear theory: the
                 Wagner tail), annulus family."""
    rel = q == "gain"
    d = lambda a, b: abs(a / b - 1) if rel else abs(a - b)  # noqa: E731
    items = []
    hs = sorted({r["h"] for r in base(rows, motion)}, reverse=True)
    f = [pick(rows, motion, h, k, q) for h in hs]
    i = next(j for j, h in enumerate(hs) if abs(h - h_row) < 1e-3)
    p, lim, _ = richardson(f[-3:], hs[-2] / hs[-1])
    items.append((f"mesh ({'order %.2f' % p if p is not None else 'first order'} from h = "
                  + ", ".join(f"{h:.3g}" for h in hs[-3:]) + ")", d(f[i], lim)))
    far = [(m, h, pick(rows, m, h, k, q, **FAR[FAMILY["name"]][0]), pick(rows, m, h, k, q))
           for m, h in ((motion, h_row), ("pitch", h_row), (motion, 2.828427))]
    far = [x for x in far if x[2] is not None and x[3] is not None]
    if far:
        items.append((f"far field ({far[0][0]}, h = {far[0][1]:.3g})", d(far[0][2], far[0][3])))
    dt = [(m, pick(rows, m, 4.0, k, q, cfl=2.0), pick(rows, m, 4.0, k, q)) for m in (motion, "pitch")]
    dt = [x for x in dt if x[1] is not None and x[2] is not None]
    if dt:
        items.append(("time step" + ("" if dt[0][0] == motion else " (pitch)"), d(dt[0][1], dt[0][2])))
    hf = 2.828427  # the Mach and single-harmonic runs
    one = lambda M: pick(rows, motion, hf, 0.5, q, mach=M, harmonics=1)  # noqa: E731
    if one(0.15) is not None and one(0.3) is not None and not compressible:
        if rel:
            e = abs(math.sqrt(1 - 0.09) * one(0.3) / (math.sqrt(1 - 0.0225) * one(0.15)) - 1)
        else:
            e = abs(one(0.3) - one(0.15))
        items.append(("Prandtl-Glauert", e / 0.75 * k / 0.5))
    multi = pick(rows, motion, hf, 0.5, q)
    if one(0.3) is not None and multi is not None:
        items.append(("harmonics", d(one(0.3), multi)))
    if FAMILY["name"] == "rect":
        items.append(("thickness", 0.015 if rel else 0.0))
        return items
    thin, thick = pick(rows, motion, h_row, k, q, tc=0.005), pick(rows, motion, h_row, k, q)
    items.append(("thickness (2 % and 0.5 % to the plate)", d(thin, thick) * 0.02 / 0.015))
    items.append(("start transient (Wagner tail, start_transient.py)", start_transient(motion, k, q, FAMILY["fit_start"])))
    return items


START = os.path.join(os.path.dirname(os.path.abspath(__file__)), "start_transient.csv")


def start_transient(motion, k, q, fit_start):
    """|bias| the start leaves in the fit (linear theory), from start_transient.csv
    (`/usr/bin/python3 start_transient.py > start_transient.csv`)."""
    for r in read_table(START):
        if r["motion"] == motion and abs(float(r["k"]) - k) < 1e-9 and abs(float(r["fit_start"]) - fit_start) < 0.01:
            return abs(float(r["gain_bias_rel" if q == "gain" else "phase_bias_deg"]))
    raise KeyError(f"{START}: no row for {motion} k = {k} fit_start = {fit_start}")


# Rows marked known_discrepancy when the h = 2 result misses its tolerance (and only then, since a
# marked row that passes fails the validation). Empty since session 11: the low-k phase lag of
# sessions 7-10 was the start transient and the outer boundary (README.md, "Session 11").
KNOWN = set()


def reference(path):
    rows = load(path)
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow(["quantity", "case", "overrides", "published", "units", "tolerance", "tolerance_type",
                "source", "citation", "reason", "status"])
    cite = ("Possio C., L'azione aerodinamica sul profilo oscillante in un fluido compressibile a velocita "
            "iposonora, L'Aerotecnica 18 (1938): the linearized compressible flat-plate lift at M 0.3, solved by "
            "possio.py (doublet lattice, N = 64 -> 128 extrapolated; checked at M = 0 against Theodorsen, NACA Report "
            "496 (1935), and at M 0.3 against an independent solution with the Fromme-Golberg kernel, AIAA J. 18 "
            "(1980), README.md)")
    for motion, cfg in (("pitch", "pitch_m03.cfg"), ("plunge", "plunge_m03.cfg")):
        for n, k in ((1, 0.05), (2, 0.1), (4, 0.2), (6, 0.3), (10, 0.5)):
            A, ph = possio(motion, k)
            for q, pub, units, ttype in (("gain", A, "1/rad" if motion == "pitch" else "1/chord", "rel"),
                                         ("phase_deg", ph, "deg", "abs")):
                items = budget(rows, motion, k, q)
                tol = sum(v for _, v in items)
                tol = float(f"{tol * (100 if ttype == 'rel' else 1):.2g}") / (100 if ttype == "rel" else 1)
                fmt = (lambda v: f"{v * 100:.2f} %") if ttype == "rel" else (lambda v: f"{v:.2f} deg")  # noqa: E731
                what = ("|CL| per radian of pitch about mid-chord" if motion == "pitch" else "|CL| per unit plunge (chord 1)") \
                    if q == "gain" else ("phase of CL ahead of alpha" if motion == "pitch" else "phase of CL ahead of h (h down)")
                src = (f"2 % diamond, M 0.3, mesh h = 2, {motion} with harmonics k = 0.05 0.1 0.2 0.3 0.5 at once "
                       f"(motion_harmonics n = 1 2 4 6 10, omega = 0.03): {what} at k = {k:g} (n = {n}), first harmonic of "
                       f"CL over one period 2 pi / omega after t = {FAMILY['fit_start']:g}"
                       + (", annulus far field r_far = 120 chords" if FAMILY["name"] == "annulus" else ""))
                reason = "budget: " + "; ".join(f"{name} {fmt(v)}" for name, v in items) + \
                    f"; sum {fmt(sum(v for _, v in items))} (README.md: the mesh, time-step, far-field, thickness and start studies)"
                got = pick(rows, motion, 2.0, k, q)
                err = abs(got / pub - 1) if ttype == "rel" else abs(got - pub)
                status = "known_discrepancy" if (q, k) in KNOWN and err > tol else ""
                if status:
                    reason += "; KNOWN: misses its budget (README.md)"
                w.writerow([f"CL_h{n}_{q}", cfg, "", f"{pub:.5f}" if q == "gain" else f"{pub:.3f}", units,
                            f"{tol:.4g}", ttype, src, cite, reason, status])


def check(path, ref):
    """The rows of reference.csv against the h = 2 runs of results.csv (what dela validate computes
    from the same two runs), as a Markdown table."""
    rows = load(path)
    print("| quantity | case | Possio | h = 2 | error | tolerance | |")
    print("|---|---|---|---|---|---|---|")
    for r in csv.DictReader(open(ref)):
        motion = "pitch" if r["case"].startswith("pitch") else "plunge"
        n = float(r["quantity"].split("_")[1][1:])
        q = "gain" if r["quantity"].endswith("gain") else "phase_deg"
        got = next(x[q] for x in base(rows, motion) if x["h"] == 2.0 and float(x["n"]) == n)
        pub, tol = float(r["published"]), float(r["tolerance"])
        err = abs(got / pub - 1) if r["tolerance_type"] == "rel" else abs(got - pub)
        show = (lambda v: f"{v * 100:.2f} %") if r["tolerance_type"] == "rel" else (lambda v: f"{v:.2f}°")  # noqa: E731
        print(f"| {r['quantity']} | {r['case']} | {pub:g} | {got:.5g} | {show(err)} | {show(tol)} | {('pass' if err <= tol else 'FAIL') if not r.get('status') else ('KNOWN (fails)' if err > tol else 'UNEXPECTED PASS')} |")


def plot(path, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = load(path)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), dpi=110, sharex=True)
    kk = [0.03 + 0.005 * i for i in range(100)]
    for j, motion in enumerate(("pitch", "plunge")):
        data = base(rows, motion)
        th = [theory(motion, k, 0.3) for k in kk]
        axes[0][j].plot(kk, [t[0] for t in th], "k-", label="Theodorsen × 1/β (M 0.3)")
        axes[1][j].plot(kk, [t[1] for t in th], "k-", label="Theodorsen")
        ks = (0.05, 0.1, 0.2, 0.3, 0.5)
        po = [possio(motion, k) for k in ks]
        axes[0][j].plot(ks, [p[0] for p in po], "k*", ms=11, label="Possio (M 0.3), the rows' reference")
        axes[1][j].plot(ks, [p[1] for p in po], "k*", ms=11, label="Possio (M 0.3), the rows' reference")
        for h, st in zip(sorted({r["h"] for r in data}, reverse=True), ("v:", "s--", "o-", "d-")):
            sel = sorted((r for r in data if r["h"] == h), key=lambda r: r["k"])
            n = next(r["run"] for r in sel)
            axes[0][j].plot([r["k"] for r in sel], [r["gain"] for r in sel], st, ms=5, label=f"Euler h = {h:.3g}")
            axes[1][j].plot([r["k"] for r in sel], [r["phase_deg"] for r in sel], st, ms=5, label=f"Euler h = {h:.3g}")
            del n
        big = FAR[FAMILY["name"]][0]
        for h, st in zip(sorted({r["h"] for r in base(rows, motion, **big)}, reverse=True), ("x", "+")):
            far = sorted((r for r in base(rows, motion, **big) if r["h"] == h), key=lambda r: r["k"])
            axes[0][j].plot([r["k"] for r in far], [r["gain"] for r in far], st, ms=9, label=f"{'far field ×2' if FAMILY['name'] == 'rect' else 'r_far = 240'}, h = {h:.3g}")
            axes[1][j].plot([r["k"] for r in far], [r["phase_deg"] for r in far], st, ms=9, label=f"{'far field ×2' if FAMILY['name'] == 'rect' else 'r_far = 240'}, h = {h:.3g}")
        unit = "|CL| / α₀  [1/rad]" if motion == "pitch" else "|CL| / h₀  [1/chord]"
        axes[0][j].set_ylabel(unit)
        axes[1][j].set_ylabel("phase of CL ahead of the motion  [deg]")
        axes[1][j].set_xlabel("reduced frequency k = ω b / U")
        axes[0][j].set_title(f"{motion}, 2 % diamond, M 0.3" + (" (about mid-chord)" if motion == "pitch" else " (h down)")
                            + ("" if FAMILY["name"] == "rect" else ", annulus r_far = 120"), fontsize=10)
        for a in (axes[0][j], axes[1][j]):
            a.grid(True, alpha=0.3)
            a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png)


if __name__ == "__main__":
    if "--family" in sys.argv:
        i = sys.argv.index("--family")
        name = sys.argv[i + 1]
        FAMILY.clear()
        FAMILY.update(FAMILIES[name], name=name)
        del sys.argv[i:i + 2]
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "collect":
        collect(sys.argv[2])
    elif cmd == "table":
        table(sys.argv[2])
    elif cmd == "check":
        check(sys.argv[2], sys.argv[3])
    elif cmd == "reference":
        reference(sys.argv[2])
    elif cmd == "plot":
        plot(sys.argv[2], sys.argv[3])
    else:
        print(__doc__)
        sys.exit(1)
