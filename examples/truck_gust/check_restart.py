#!/usr/bin/python3
"""A run killed with SIGKILL and restarted, again and again, writes the same files as one
uninterrupted run, byte for byte (issue: checkpoint and restart lose nothing).

    check_restart.py TRUCK_GUST WORK_DIR

The smoke preset, variants coupled (the LES) and quasi-steady, a checkpoint every 0.5 s of
simulated time. One reference run without checkpoints, then one run killed at five points
and continued each time with --restart:
  1. in the LES variant before its first checkpoint (it must start over);
  2. in the LES variant the moment a checkpoint file appears;
  3. in the LES variant between two checkpoints, after which the newest checkpoint is
     corrupted (one byte flipped): the restart must refuse it, say so, and use the one before;
  4. in the LES variant again, after which the newest checkpoint is truncated;
  5. in the quasi-steady variant, after the LES variant has finished.
The kills are real SIGKILLs from outside at whatever instruction the process is at; the
conditions only say when. Then: every CSV, .pvd and summary.md is byte-identical to the
reference, and the snapshot and slice files are the same set. A --restart of the finished
run changes nothing, and one whose case.toml was edited is refused with a message.
Last, a full disk (a file size limit): a clear message, whole CSV rows, no stray .tmp, and
a restart with space again ends byte-identical to the reference.
"""
import filecmp
import os
import shutil
import signal
import subprocess
import sys
import time

exe, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
ref, run = os.path.join(work, "reference"), os.path.join(work, "killed")
base = ["--preset", "smoke", "--variants", "coupled,quasi-steady", "--quiet"]
failures = []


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


def checkpoints(tag):
    folder = os.path.join(run, "checkpoints")
    if not os.path.isdir(folder):
        return []
    return sorted(f for f in os.listdir(folder) if f.startswith(tag + ".") and f.endswith(".ckpt"))


def kill_when(args, condition, what):
    """Starts truck_gust with args, SIGKILLs it once condition() holds; returns its log."""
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


subprocess.run([exe] + base + ["--out", ref], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)

coupled_csv = os.path.join(run, "coupled.csv")
qs_csv = os.path.join(run, "quasi-steady.csv")
# 1. before the first checkpoint (0.5 s = 25 rows at the smoke output interval of 0.02 s)
kill_when(base + ["--out", run, "--checkpoint-interval", "0.5"], lambda: rows(coupled_csv) >= 10, "kill 1 (no checkpoint yet)")
check(checkpoints("coupled") == [], "kill 1 came before the first checkpoint")
# 2. the moment a checkpoint appears
log = restart_until(lambda: len(checkpoints("coupled")) >= 1, "kill 2 (just after a checkpoint)")
check("starts from the beginning" in log, "restart 1 says the LES variant starts over")
# 3. between checkpoints, then the newest is corrupted
mark = rows(coupled_csv)
restart_until(lambda: rows(coupled_csv) >= mark + 60, "kill 3 (between checkpoints)")
newest = checkpoints("coupled")
check(len(newest) == 2, "two checkpoints kept (%s)" % newest)
path = os.path.join(run, "checkpoints", newest[-1])
with open(path, "r+b") as f:
    f.seek(os.path.getsize(path) // 2)
    byte = f.read(1)
    f.seek(-1, 1)
    f.write(bytes([byte[0] ^ 0x5A]))
mark = rows(coupled_csv)
log = restart_until(lambda: rows(coupled_csv) >= mark + 40, "kill 4 (after restarting past a corrupt checkpoint)")
check("is corrupt" in log and newest[-1] in log, "restart 3 refuses the corrupt checkpoint, naming it")
check("trying the one before it" in log, "restart 3 falls back to the checkpoint before")
# 4. truncate the newest
newest = checkpoints("coupled")
path = os.path.join(run, "checkpoints", newest[-1])
os.truncate(path, os.path.getsize(path) - 1000)
log = restart_until(lambda: rows(qs_csv) >= 100, "kill 5 (in the quasi-steady variant)")
check("is truncated" in log, "restart 4 refuses the truncated checkpoint")
# 5. the last restart runs to the end
r = subprocess.run([exe, "--restart", run, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
check(r.returncode == 0, "the last restart finishes (rc %d)" % r.returncode)
check("coupled: finished before the restart" in r.stdout, "the last restart keeps the finished LES variant")

names = sorted(f for f in os.listdir(ref) if f.endswith((".csv", ".pvd", ".md")))
for name in names:
    check(filecmp.cmp(os.path.join(ref, name), os.path.join(run, name), shallow=False), "%s is byte-identical" % name)
for folder in ("vtk", "slices"):
    check(sorted(os.listdir(os.path.join(ref, folder))) == sorted(os.listdir(os.path.join(run, folder))),
          "%s/ holds the same files" % folder)
for name in sorted(os.listdir(os.path.join(ref, "slices"))):
    check(filecmp.cmp(os.path.join(ref, "slices", name), os.path.join(run, "slices", name), shallow=False),
          "slices/%s is byte-identical" % name)

# A restart of the finished run rewrites nothing that differs.
r = subprocess.run([exe, "--restart", run, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
check(r.returncode == 0 and all(filecmp.cmp(os.path.join(ref, n), os.path.join(run, n), shallow=False) for n in names),
      "a restart of the finished run changes nothing")
# An edited case is not continued.
text = open(os.path.join(run, "case.toml")).read().replace("duration = 6.0", "duration = 7.0")
open(os.path.join(run, "case.toml"), "w").write(text)
r = subprocess.run([exe, "--restart", run, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
check(r.returncode == 1 and "belongs to another case" in r.stdout, "a restart with an edited case.toml is refused")

# A full disk: the same run with a 150 kB file size limit (RLIMIT_FSIZE with SIGXFSZ
# ignored fails a write with EFBIG just as a full disk fails it with ENOSPC). The LES
# variant must stop with a message naming the file, the other variant still runs, every
# CSV holds whole rows and no temporary file is left; restarted without the limit, the run
# ends with outputs byte-identical to the reference.
full = os.path.join(work, "full")


def limit_file_size():
    import resource
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (150000, resource.RLIM_INFINITY))


r = subprocess.run([exe] + base + ["--out", full, "--checkpoint-interval", "0.5"], preexec_fn=limit_file_size,
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
check(r.returncode == 2, "under the size limit the run reports a failed variant (rc %d)" % r.returncode)
check("coupled: cannot write" in r.stdout and "File too large" in r.stdout and "checkpoints/coupled." in r.stdout,
      "the failure names the file and the reason: %s" % [l for l in r.stdout.splitlines() if "cannot write" in l][:1])
for name in sorted(os.listdir(full)):
    if name.endswith(".csv"):
        text = open(os.path.join(full, name), "rb").read()
        check(text.endswith(b"\n"), "%s (%d bytes) ends in a whole row" % (name, len(text)))
leftovers = [os.path.join(d, f) for d, _, files in os.walk(full) for f in files if f.endswith(".tmp")]
check(leftovers == [], "no temporary file left (%s)" % leftovers)
check(filecmp.cmp(os.path.join(ref, "quasi-steady.csv"), os.path.join(full, "quasi-steady.csv"), shallow=False),
      "the variant after the failed one still runs (quasi-steady.csv as the reference)")
r = subprocess.run([exe, "--restart", full, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
# (The LES checkpoint, 1.4 MB, is the first file to pass the limit, so the LES variant
# starts over; the unit test WriteFailure.CsvKeepsWholeRowsAndSaysWhy fails a CSV itself.)
check(r.returncode == 0 and "coupled: no valid checkpoint" in r.stdout and "quasi-steady: finished before" in r.stdout,
      "the restart with space again finishes, keeping the finished variant")
for name in names:
    check(filecmp.cmp(os.path.join(ref, name), os.path.join(full, name), shallow=False),
          "after the full disk: %s is byte-identical" % name)

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
