#!/usr/bin/python3
"""A crosswind_case run killed with SIGKILL and restarted, again and again, writes the same
files as one uninterrupted run, byte for byte (issue 6: checkpoint and restart lose nothing).

    check_restart.py CROSSWIND_CASE CASES_DIR WORK_DIR

The case: examples/cases/cylinder_re40.toml on a coarser grid (64 x 48 x 2, about 200 steps) to t = 3 s,
with the Smagorinsky-Van Driest model (the wall distance of the bodies), a second body, a
sphere that moves (its pose and wall distance change every step), history rows every 3
steps (a pending last row), probes, VTK snapshots with the sphere's surface (.vtr, .vtp and
their .pvd), a line, and the steady-state check (its reference fields); a checkpoint every
0.5 s of simulated time. One reference run without checkpoints, then one run killed at
five points and continued each time with --restart:
  1. before the first checkpoint (the restart must start over, and say so);
  2. the moment a checkpoint file appears;
  3. between two checkpoints, after which the newest checkpoint is corrupted (one byte
     flipped): the restart must refuse it, name it, and use the one before;
  4. the moment a VTK snapshot appears, after which the newest checkpoint is truncated;
  5. in the last part of the run (after the last periodic checkpoint).
The kills are real SIGKILLs from outside at whatever instruction the process is at; the
conditions only say when. Then every CSV, .pvd, .vtr and .vtp is byte-identical to the
reference's, and the folders hold the same files, except timing.csv: it holds the wall
time of the process that wrote it, the one output that cannot repeat (summary.csv has no
wall time and is compared). A --restart of the finished run changes nothing, and one whose
case.toml was edited is refused with a message.
"""
import filecmp
import os
import shutil
import signal
import subprocess
import sys
import time

exe, cases, work = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
ref, run = os.path.join(work, "reference"), os.path.join(work, "killed")
sets = [
    "grid.x.cells=64", "grid.y.cells=48", "time.t_end=3.0", "scheme.sgs=smagorinsky_van_driest",
    "output.history_interval=3", "output.vtk_interval=1.0", 'output.probe_names=["wake"]',
    "output.probe_points=[[2.0, 0.3, 0.0]]", "output.probe_interval=0.05", "time.steady_tolerance=1e-6",
    "time.steady_check_interval=0.4", 'output.line_names=["wake"]', "output.line_from=[[1.0, -1.0, 0.0]]",
    "output.line_to=[[1.0, 1.0, 0.0]]", "output.line_points=[11]",
    'body=[{name = "cyl", kind = "cylinder", radius = 0.5, length = 4.0, axis = "z", reference_area = 2.0, '
    'reference_velocity = 1.0}, {name = "ball", kind = "sphere", radius = 0.7, position = [4.0, 1.0, 0.0], '
    'velocity = [0.0, -0.2, 0.0], region_lo = [2.8, -1.2, -1.0], region_hi = [5.2, 2.2, 1.0]}]',
]
base = [os.path.join(cases, "cylinder_re40.toml"), "--quiet"] + [a for s in sets for a in ("--set", s)]
failures = []
exempt = {"timing.csv"}


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failures.append(what)


def rows(path):
    try:
        with open(path, "rb") as f:
            return f.read().count(b"\n") - 1
    except FileNotFoundError:
        return 0


def checkpoints():
    folder = os.path.join(run, "checkpoints")
    if not os.path.isdir(folder):
        return []
    return sorted(f for f in os.listdir(folder) if f.startswith("flow.") and f.endswith(".ckpt"))


def snapshots():
    folder = os.path.join(run, "vtk")
    return len([f for f in os.listdir(folder) if f.endswith(".vtr")]) if os.path.isdir(folder) else 0


def kill_when(args, condition, what):
    """Starts crosswind_case with args, SIGKILLs it once condition() holds; returns its log."""
    log_path = os.path.join(work, "log-%d.txt" % len(os.listdir(work)))
    with open(log_path, "w") as log:
        p = subprocess.Popen([exe] + args, stdout=log, stderr=subprocess.STDOUT)
        while p.poll() is None and not condition():
            time.sleep(0.002)
        if p.poll() is not None:
            check(False, "%s: the run ended (rc %s) before the kill point" % (what, p.returncode))
            return open(log_path).read()
        p.send_signal(signal.SIGKILL)
        p.wait()
    check(p.returncode == -signal.SIGKILL, "%s: killed with SIGKILL" % what)
    return open(log_path).read()


def restart_until(condition, what):
    return kill_when(["--restart", run, "--quiet"], condition, what)


start = time.time()
reference = subprocess.run([exe] + base + ["--out", ref], check=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True).stdout
print("reference run: %.1f s" % (time.time() - start), flush=True)

history = os.path.join(run, "history.csv")
end_rows = rows(os.path.join(ref, "history.csv"))
# 1. before the first checkpoint (t = 0.5 s, a sixth of the rows)
kill_when(base + ["--out", run, "--checkpoint-interval", "0.5"], lambda: rows(history) >= 4, "kill 1 (no checkpoint yet)")
check(checkpoints() == [], "kill 1 came before the first checkpoint")
# 2. the moment a checkpoint appears
log = restart_until(lambda: len(checkpoints()) >= 1, "kill 2 (just after a checkpoint)")
check("no valid checkpoint" in log and "starts from the beginning" in log, "restart 1 says the run starts over")
# 3. between checkpoints, then the newest is corrupted
mark = rows(history)
restart_until(lambda: rows(history) >= mark + 0.3 * end_rows, "kill 3 (between checkpoints)")
newest = checkpoints()
check(len(newest) == 2, "two checkpoints kept (%s)" % newest)
path = os.path.join(run, "checkpoints", newest[-1])
with open(path, "r+b") as f:
    f.seek(os.path.getsize(path) // 2)
    byte = f.read(1)
    f.seek(-1, 1)
    f.write(bytes([byte[0] ^ 0x5A]))
# 4. the moment a snapshot appears, then the newest checkpoint is truncated
mark = snapshots()
log = restart_until(lambda: snapshots() > mark, "kill 4 (just after a snapshot, restarted past a corrupt checkpoint)")
check("is corrupt" in log and newest[-1] in log, "restart 3 refuses the corrupt checkpoint, naming it")
check("trying the one before it" in log, "restart 3 falls back to the checkpoint before")
newest = checkpoints()
path = os.path.join(run, "checkpoints", newest[-1])
os.truncate(path, os.path.getsize(path) - 1000)
# 5. a few steps before the end, after the last periodic checkpoint (t = 2.5 s)
log = restart_until(lambda: rows(history) >= end_rows - 8, "kill 5 (near the end)")
check("is truncated" in log, "restart 4 refuses the truncated checkpoint")
# The last restart runs to the end.
r = subprocess.run([exe, "--restart", run], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
check(r.returncode == 0, "the last restart finishes (rc %d)" % r.returncode)
check("continuing from the checkpoint of step" in r.stdout, "the last restart continues from a checkpoint")


def summary(text):
    """The printed summary's lines after the first (steps and wall time), but the folder."""
    lines = text.splitlines()
    first = next(i for i, line in enumerate(lines) if " steps to t = " in line)
    return [line for line in lines[first + 1:] if line.startswith("  ") and "outputs in" not in line]


# What no CSV holds: the steady-state rate, the Poisson iterations' mean, the last loads.
check(summary(r.stdout) == summary(reference) and summary(reference),
      "the printed summary is the reference's:\n%s" % "\n".join(summary(r.stdout)))


def compare(folder=""):
    a, b = os.path.join(ref, folder), os.path.join(run, folder)
    names = sorted(f for f in os.listdir(a) if f.endswith((".csv", ".pvd", ".vtr", ".vtp")) and f not in exempt)
    check(names == sorted(f for f in os.listdir(b) if f.endswith((".csv", ".pvd", ".vtr", ".vtp")) and f not in exempt),
          "%s holds the same files" % (folder or "the output folder"))
    return all(filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False) for n in names), names


for folder in ("", "vtk"):
    for name in compare(folder)[1]:
        check(filecmp.cmp(os.path.join(ref, folder, name), os.path.join(run, folder, name), shallow=False),
              "%s is byte-identical" % os.path.join(folder, name))

# A restart of the finished run rewrites nothing that differs.
r = subprocess.run([exe, "--restart", run, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
check(r.returncode == 0 and compare()[0] and compare("vtk")[0], "a restart of the finished run changes nothing")
# An edited case is not continued.
text = open(os.path.join(run, "case.toml")).read().replace("t_end = 3.0", "t_end = 5.0")
open(os.path.join(run, "case.toml"), "w").write(text)
r = subprocess.run([exe, "--restart", run, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
check(r.returncode == 1 and "belongs to another case" in r.stdout, "a restart with an edited case.toml is refused")

print("%d failure(s), %.1f s" % (len(failures), time.time() - start))
sys.exit(1 if failures else 0)
