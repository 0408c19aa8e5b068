#!/usr/bin/env python3
"""Per-rank checkpoints of `mpirun -np N dela run` and their restart (issue 15; label mpi).

usage: mpi_restart.py DELA MPIEXEC NP CASE WORKDIR [--override ...]

A fixed-step run (the case's integrator with a fixed dt) is run three ways on N ranks:
  full   t0 .. t_end with checkpoints every run.checkpoint_dt (its last pieces at t_c);
  cut    stopped early, at t_end' < t_c (an interrupted run; its last pieces at t_s < t_c);
  again  --restart cut/checkpoint.bin to t_end, writing pieces at t_c on the way.
Checks: every rank wrote its own piece checkpoint.rank<k>of<N>.bin and no checkpoint.bin;
again's pieces at t_c equal full's byte for byte (time, step, state, history, counters; the
wall-clock seconds excluded), and its history.csv, flow.vtu and wall_cp.csv equal full's
character for character: the restart is the uninterrupted run; a restart from a piece with one
value nudged by 1e-9 does not (the pieces are read). Then bad restarts exit 1 on
every rank with one `dela:` line and no output folder: pieces of another rank count, a serial
checkpoint, two ranks' pieces swapped (a load that fails on some ranks only), a piece of
another partition (its partition line changed), and pieces of different times.
"""
import os, shutil, struct, subprocess, sys

dela, mpiexec, nranks, case, work = sys.argv[1:6]
overrides = sys.argv[6:]
n = int(nranks)
env = dict(os.environ, OMP_WAIT_POLICY="passive", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
mpi = [mpiexec, "--oversubscribe", "-n"]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
base = ["run", case, "--no-plots", "--quiet", "--euler.threads=1"] + overrides
every = ["--run.checkpoint_dt=0.02"]
full, cut, again = (os.path.join(work, d) for d in ("full", "cut", "again"))
subprocess.run(mpi + [nranks, dela] + base + every + ["--run.t_end=0.05", "--output", full], env=env, check=True)
subprocess.run(mpi + [nranks, dela] + base + every + ["--run.t_end=0.03", "--output", cut], env=env, check=True)
subprocess.run(mpi + [nranks, dela] + base + every + ["--run.t_end=0.05", "--output", again, "--restart",
                                             os.path.join(cut, "checkpoint.bin")], env=env, check=True)
failures = []


def pieces(d, ranks):
    return [os.path.join(d, f"checkpoint.rank{k}of{ranks}.bin") for k in range(ranks)]


def without_wall_clock(path):
    """The checkpoint's bytes (core/transient.cpp Checkpoint::save) with IntegratorStats::wall_s zeroed."""
    b = bytearray(open(path, "rb").read())
    pos = 8 + 8 + 8
    (ny,) = struct.unpack_from("<Q", b, pos)
    pos += 8 + 8 * ny
    (ncol,) = struct.unpack_from("<Q", b, pos)
    pos += 8
    for _ in range(ncol):
        (ls,) = struct.unpack_from("<Q", b, pos)
        pos += 8 + ls
    (nrow,) = struct.unpack_from("<Q", b, pos)
    pos += 8 + 8 * ncol * nrow
    wall = pos + 8 * 8  # eight counters, then wall_s
    b[wall:wall + 8] = bytes(8)
    return bytes(b), struct.unpack_from("<d", b, 8)[0]


for d in (full, cut, again):
    names = sorted(f for f in os.listdir(d) if f.startswith("checkpoint"))
    want = sorted(os.path.basename(p) for p in pieces(d, n))
    if names != want:
        failures.append(f"{d}: checkpoint files {names}, expected {want}")
if not failures:
    for a, b in zip(pieces(full, n), pieces(again, n)):
        (ba, ta), (bb, tb) = without_wall_clock(a), without_wall_clock(b)
        print(f"{os.path.basename(a)}: t = {ta} uninterrupted, {tb} restarted, {len(ba)} bytes, "
              f"{'identical' if ba == bb else 'DIFFERENT'}")
        if ba != bb or ta != tb:
            failures.append(f"{os.path.basename(a)}: the restarted run's piece differs from the uninterrupted run's")
    ta = without_wall_clock(pieces(cut, n)[0])[1]
    if not ta < without_wall_clock(pieces(full, n)[0])[1]:
        failures.append(f"the cut run's checkpoint (t = {ta}) is not before the full run's")
# Control: the restart reads its state from the pieces (a run that ignored them and started
# afresh would match too). One value of rank 0's cut piece nudged by 1e-9 relative must show.
nudged, nudged_out = os.path.join(work, "nudged"), os.path.join(work, "nudged_out")
shutil.copytree(cut, nudged)
with open(pieces(nudged, n)[0], "r+b") as fh:
    fh.seek(32)  # y[0], after the magic, t, h and the state size
    (y0,) = struct.unpack("<d", fh.read(8))
    fh.seek(32)
    fh.write(struct.pack("<d", y0 * (1 + 1e-9)))
subprocess.run(mpi + [nranks, dela] + base + every + ["--run.t_end=0.05", "--output", nudged_out, "--restart",
                                             os.path.join(nudged, "checkpoint.bin")], env=env, check=True)
if without_wall_clock(pieces(nudged_out, n)[0])[0] == without_wall_clock(pieces(full, n)[0])[0]:
    failures.append("a restart from a nudged piece equals the uninterrupted run: the pieces are not read")
else:
    print("control: a restart from a piece nudged by 1e-9 differs from the uninterrupted run")
for f in ("history.csv", "flow.vtu", "wall_cp.csv"):
    a, b = (os.path.join(d, f) for d in (full, again))
    if os.path.exists(a) != os.path.exists(b) or (os.path.exists(a) and open(a).read() != open(b).read()):
        failures.append(f"{f}: the restarted run's differs from the uninterrupted run's")
    elif os.path.exists(a):
        print(f"{f}: identical")


def refused(what, ranks, restart, fragment):
    out = os.path.join(work, "refused")
    r = subprocess.run(mpi + [str(ranks), dela] + base + every + ["--run.t_end=0.05", "--output", out, "--restart", restart],
                       env=env, capture_output=True, text=True, timeout=120)
    lines = [l for l in r.stderr.splitlines() if l.startswith("dela:")]
    print(f"{what}: exit {r.returncode}, {lines}")
    if r.returncode != 1 or len(lines) != 1 or fragment not in lines[0] or os.path.exists(out):
        failures.append(f"{what}: exit {r.returncode}, dela lines {lines}, output written: {os.path.exists(out)}")


# Pieces of another rank count (a short real run on m ranks) and a serial checkpoint.
m = 3 if n == 2 else 2
other, serial = os.path.join(work, f"np{m}"), os.path.join(work, "serial")
short = ["--run.t_end=0.003", "--run.checkpoint_dt=0.002"]
subprocess.run(mpi + [str(m), dela] + base + short + ["--output", other], env=env, check=True)
subprocess.run([dela] + base + short + ["--output", serial], env=env, check=True)
refused(f"{m}-rank checkpoint on {n} ranks", n, os.path.join(other, "checkpoint.bin"), f"written on {m} ranks")
refused(f"serial checkpoint on {n} ranks", n, os.path.join(serial, "checkpoint.bin"), "serial checkpoint")
# Rank 0's and rank 1's pieces swapped: each fails its own load (state size or partition line).
swap = os.path.join(work, "swapped")
os.makedirs(swap)
p = pieces(full, n)
for k, src in enumerate([p[1], p[0]] + p[2:]):
    shutil.copy(src, os.path.join(swap, f"checkpoint.rank{k}of{n}.bin"))
refused(f"pieces of ranks 0 and 1 swapped", n, os.path.join(swap, "checkpoint.bin"), "--restart")
# Rank 0's piece of t = 0.04 beside the others' of t = 0.02 (a run stopped between two writes).
mixed = os.path.join(work, "mixed")
shutil.copytree(cut, mixed)
shutil.copy(pieces(full, n)[0], pieces(mixed, n)[0])
refused("pieces of different times", n, os.path.join(mixed, "checkpoint.bin"), "different times")
# Rank 0's piece with another partition line (its hash changed): the state sizes agree, the part does not.
moved = os.path.join(work, "moved")
shutil.copytree(cut, moved)
b = open(pieces(moved, n)[0], "rb").read()
at = b.rindex(b"fnv1a ") + len(b"fnv1a ")
open(pieces(moved, n)[0], "wb").write(b[:at] + (b"1" if b[at:at + 1] != b"1" else b"2") + b[at + 1:])
refused("another partition", n, os.path.join(moved, "checkpoint.bin"), "of another partition")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
