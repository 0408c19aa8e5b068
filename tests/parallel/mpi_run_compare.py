#!/usr/bin/env python3
"""`mpirun -np N dela run` against the serial `dela run` of the same Euler or coupled case (label mpi).

usage: mpi_run_compare.py DELA MPIEXEC NP CASE WORKDIR [--override ...]

Checks: the same exit code (0, or 2 for a steady run stopped at max_iterations) and files;
history.csv, convergence.csv (but its wall-clock column), wall_cp.csv, flow.vtu (and a coupled
case's plate.vtu, fields/ frames and .pvd collections) agree number by number to 1e-11 relative (the files print 12 significant digits, so two runs whose sums differ
only in order can differ in the last printed digit), summary.json (17 digits) to 1e-12, so a
steady run stops at the same iteration; with --euler.vtu=pieces, flow.pvtu's pieces hold every
cell of the serial flow.vtu once, with its values (mpi_pvtu.py); then bad input (more ranks
than mesh nodes) exits 1 with one error line and writes nothing; for a coupled case, the
options not distributed (dirk with a direct solver, imex with difference-quotient Jacobians) exit 1 on
every rank with one line, nothing written.
"""
import json, os, re, shutil, subprocess, sys

dela, mpiexec, nranks, case, work = sys.argv[1:6]
overrides = sys.argv[6:]
env = dict(os.environ, OMP_WAIT_POLICY="passive", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
mpi = [mpiexec, "-n", nranks, "--oversubscribe"]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
ser, par = os.path.join(work, "serial"), os.path.join(work, "mpi")
args = ["run", case, "--no-plots", "--quiet", "--euler.threads=1"] + overrides
rc_ser = subprocess.run([dela] + args + ["--output", ser], env=env).returncode
rc_par = subprocess.run(mpi + [dela] + args + ["--output", par], env=env).returncode
failures = []
if rc_ser not in (0, 2) or rc_par != rc_ser:
    failures.append(f"exit {rc_ser} serial, {rc_par} with {nranks} ranks")
NUM = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def compare_numbers(name, a, b):
    na, nb = NUM.findall(a), NUM.findall(b)
    if len(na) != len(nb):
        failures.append(f"{name}: {len(na)} numbers serial, {len(nb)} with {nranks} ranks")
        return
    worst = 0.0
    for x, y in zip(na, nb):
        x, y = float(x), float(y)
        worst = max(worst, abs(x - y) / max(abs(x), 1.0))
    print(f"{name}: {len(na)} numbers, worst relative difference {worst:.3g}")
    if worst > 1e-11:
        failures.append(f"{name}: worst relative difference {worst:.3g} > 1e-11")


def without_wall_clock(text):
    """convergence.csv without its last column (seconds since the first iteration)."""
    return "\n".join(l if l.startswith("#") else l.rsplit(",", 1)[0] for l in text.splitlines())


pieces = "--euler.vtu=pieces" in overrides
files = sorted(f for f in os.listdir(ser) if f != "run_info.json")
expected = files
if pieces:
    expected = sorted([f for f in files if f != "flow.vtu"] + ["flow.pvtu"] + [f"flow_{r}.vtu" for r in range(int(nranks))])
if sorted(f for f in os.listdir(par) if f != "run_info.json") != expected:
    failures.append(f"files differ: {expected} vs {sorted(os.listdir(par))}")
# the coupled model's field files (plate.vtu, run.fields_dt's frames and .pvd collections):
# rank 0 writes the serial model's files of the gathered state
frames = sorted(os.listdir(os.path.join(ser, "fields"))) if os.path.isdir(os.path.join(ser, "fields")) else []
if frames and sorted(os.listdir(os.path.join(par, "fields"))) != frames:
    failures.append(f"fields/ differs: {frames} vs {sorted(os.listdir(os.path.join(par, 'fields')))}")
field_files = [f for f in files if f.endswith(".pvd") or f == "plate.vtu"] + [os.path.join("fields", f) for f in frames]
coupled = os.path.basename(case).startswith("coupled")
# A coupled case's fluid files: the state arrays (rho, velocity, p, mesh_velocity, the points)
# relative to each array's largest |value|, as the coupled history's columns below (its
# velocities and pressures are of order 1e2, its small components carry the absolute round-off
# of those); Mach, Cp and entropy are functions of them (entropy a difference of two O(1)
# numbers: its round-off is absolute). After a steady start (coupled.start = steady, 1400
# pseudo-steps relaxed to a few %) the fluid state carries the relaxation's round-off, as its
# residuals do (below): measured 1.1-1.3e-9 (relax) and 0.5-1.1e-10 (static) of the velocity's
# scale on 2 and 3 ranks; the other coupled runs at most 5e-12 (dirk with gmres).
STATE_ARRAYS = ("rho", "velocity", "p", "mesh_velocity", "Points")
vtu_tol = 1e-8 if "--coupled.start=steady" in overrides else 1e-11
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpi_pvtu  # noqa: E402  (its VTU reader)


def compare_flow_arrays(name):
    worst, where = 0.0, ""
    (sp, _, sf), (pp, _, pf) = (mpi_pvtu.read_vtu(os.path.join(d, name)) for d in (ser, par))
    sf["Points"] = [[float(v) for v in x.split()] for x in sp]
    pf["Points"] = [[float(v) for v in x.split()] for x in pp]
    for k in STATE_ARRAYS:
        x, y = sf.get(k), pf.get(k)
        if x is None or y is None or len(x) != len(y):
            failures.append(f"{name}: array {k} missing or of another length with {nranks} ranks")
            continue
        scale = max(abs(v) for r in x for v in r) or 1.0
        d = max(abs(u - v) for r, q in zip(x, y) for u, v in zip(r, q)) / scale
        if d >= worst:
            worst, where = d, k
    print(f"{name}: state arrays, worst difference relative to the array's scale {worst:.3g} ({where})")
    if worst > vtu_tol:
        failures.append(f"{name}: {where} differs by {worst:.3g} of its scale > {vtu_tol:g}")


for f in ["history.csv", "convergence.csv", "wall_cp.csv", "flow.vtu"] + field_files:
    if f in files + field_files and os.path.exists(os.path.join(par, f)):
        a, b = open(os.path.join(ser, f)).read(), open(os.path.join(par, f)).read()
        if f == "convergence.csv":
            a, b = without_wall_clock(a), without_wall_clock(b)
        if coupled and os.path.basename(f).startswith("flow") and f.endswith(".vtu"):
            compare_flow_arrays(f)
        else:
            compare_numbers(f, a, b)
if pieces and "flow.vtu" in files:
    failures += mpi_pvtu.compare(os.path.join(ser, "flow.vtu"), os.path.join(par, "flow.pvtu"))
s, p = (json.load(open(os.path.join(d, "summary.json"))) for d in (ser, par))
# (a coupled case's steady-start residuals are checked below, relative to themselves)
coupled_residuals = ("steady_fluid_residual", "steady_structure_residual") if os.path.basename(case).startswith("coupled") else ()
for k, v in s.items():
    if isinstance(v, (int, float)) and not isinstance(v, bool) and k not in ("wall_s",) + coupled_residuals:
        if k not in p:
            failures.append(f"summary.json {k}: missing with {nranks} ranks")
        elif abs(v - p[k]) > 1e-12 * max(abs(v), 1.0) and not (k == "totals_change_rel" and abs(v - p[k]) < 1e-14):
            failures.append(f"summary.json {k}: {v} serial, {p[k]} with {nranks} ranks")

# More ranks than nodes (the periodic square at h = 8 has 7): exit 1, one line, nothing written.
bad = os.path.join(work, "bad")
square = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "input", "euler_vortex.cfg")
r = subprocess.run([mpiexec, "-n", "8", "--oversubscribe", dela, "run", square, "--no-plots", "--output", bad,
                    "--euler_mesh.h=8"], env=env, capture_output=True, text=True)
lines = [l for l in r.stderr.splitlines() if l.startswith("dela:")]
if r.returncode != 1 or len(lines) != 1 or "ranks for a mesh of" not in lines[0] or os.path.exists(bad):
    failures.append(f"more ranks than nodes: exit {r.returncode}, dela lines {lines}")

# euler.steady: more residual-smoothing sweeps than ghost rings: exit 1, one line, the folder empty.
if any(o.startswith("--euler_steady.") for o in overrides):
    bad = os.path.join(work, "bad_sweeps")
    r = subprocess.run(mpi + [dela] + args + ["--output", bad, "--euler_steady.irs_epsilon=0.5",
                                              "--euler_steady.irs_sweeps=3"], env=env, capture_output=True, text=True)
    lines = [l for l in r.stderr.splitlines() if l.startswith("dela:")]
    if r.returncode != 1 or len(lines) != 1 or "irs_sweeps: at most 2" not in lines[0] or (os.path.exists(bad) and os.listdir(bad)):
        failures.append(f"irs_sweeps = 3 on ranks: exit {r.returncode}, dela lines {lines}")

# The coupled model on ranks: what is not distributed (dirk and cvode-bdf with a direct solver,
# which need the Jacobian of the whole rhs; imex with difference-quotient Jacobians) exits 1 on
# every rank with one line, and nothing is written.
# Its history columns are energies of order 1e-4 J and deflections of 1e-5 m: compared relative
# to each column's largest |value| (1e-11: 12 printed digits), not to max(|x|, 1) as above, and
# its summary values relative to themselves (1e-12, 17 digits), but the work W_e and E_tot - W_e
# relative to E_tot: W_e is the integral of the load power, whose round-off scales with the
# energy exchanged, not with the (small, cancelling) net work.
if os.path.basename(case).startswith("coupled"):
    rows = [[[float(v) for v in l.split(",")] for l in open(os.path.join(d, "history.csv")) if l[0].isdigit() or l[0] == "-"]
            for d in (ser, par)]
    if len(rows[0]) != len(rows[1]) or not rows[0]:
        failures.append(f"coupled history.csv: {len(rows[0])} rows serial, {len(rows[1])} with {nranks} ranks")
    else:
        worst = 0.0
        names = [l for l in open(os.path.join(ser, "history.csv")) if not l.startswith("#")][0].strip().split(",")
        e_tot = names.index("E_tot [J]") if "E_tot [J]" in names else None
        for c in range(len(rows[0][0])):
            scale = max(abs(r[c]) for r in rows[0]) or 1.0
            # W_e and E_tot - W_e relative to E_tot, as in the summary below (the round-off of
            # the load power's integral scales with the energy exchanged, not with the net work).
            if e_tot is not None and names[c] in ("W_e [J]", "E_tot - W_e [J]"):
                scale = max(scale, max(abs(r[e_tot]) for r in rows[0]))
            worst = max([worst] + [abs(a[c] - b[c]) / scale for a, b in zip(*rows)])
        print(f"coupled history.csv: worst difference relative to its column's scale {worst:.3g}")
        if worst > 1e-11:
            failures.append(f"coupled history.csv: worst column-relative difference {worst:.3g} > 1e-11")
    for k, v in s.items():
        if not isinstance(v, float) or k not in p:
            continue
        scale = max(abs(v), abs(s.get("E_tot", 0.0))) if k in ("W_e", "E_tot_minus_W_e") else abs(v)
        # The steady start's residuals (coupled.start = steady) are norms of dU/dt and F - f(q)
        # after thousands of pseudo-steps, fallen to a few % of their start: the round-off of
        # the state relative to them grows as they fall (measured 2.7e-11 after 4312 steps).
        tol = 1e-10 if k in ("steady_fluid_residual", "steady_structure_residual") else 1e-12
        if abs(v - p[k]) > tol * scale:
            failures.append(f"coupled summary.json {k}: {v!r} serial, {p[k]!r} with {nranks} ranks")
    for extra in (["--integrator.method=dirk", "--integrator.table=ARKODE_SDIRK_5_3_4", "--integrator.linear_solver=dense"],
                  ["--integrator.method=imex", "--integrator.table=ARKODE_ARK436L2SA_DIRK_6_3_4",
                   "--integrator.linear_solver=dense", "--integrator.jacobian=difference-quotient"]):
        bad = os.path.join(work, "bad_coupled")
        r = subprocess.run(mpi + [dela] + args + ["--output", bad] + extra, env=env, capture_output=True, text=True)
        lines = [l for l in r.stderr.splitlines() if l.startswith("dela:")]
        if r.returncode != 1 or len(lines) != 1 or "is not distributed" not in lines[0] or os.path.exists(bad):
            failures.append(f"coupled {' '.join(extra)} on ranks: exit {r.returncode}, dela lines {lines}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
