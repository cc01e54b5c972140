"""What the kill-and-restart tests of truck_gust and crosswind_case share: start a driver,
SIGKILL it from outside once a condition on its outputs holds, damage a checkpoint, and
keep the list of checks that failed."""
import os
import signal
import subprocess
import time

failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what, flush=True)
    if not ok:
        failures.append(what)


def rows(path):
    """Data rows of a CSV file so far (0 when it does not exist yet)."""
    try:
        with open(path, "rb") as f:
            return f.read().count(b"\n") - 1
    except FileNotFoundError:
        return 0


def checkpoints(run, tag):
    """The checkpoint files of `tag` in the run folder, oldest first."""
    folder = os.path.join(run, "checkpoints")
    if not os.path.isdir(folder):
        return []
    return sorted(f for f in os.listdir(folder) if f.startswith(tag + ".") and f.endswith(".ckpt"))


def kill_when(exe, args, condition, what, log_dir):
    """Starts exe with args and SIGKILLs it once condition() holds (polled every 2 ms), at
    whatever instruction it is at; returns its output."""
    log_path = os.path.join(log_dir, "log-%d.txt" % len(os.listdir(log_dir)))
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


def flip_byte(path):
    """Corrupts a file in its middle (one byte changed)."""
    with open(path, "r+b") as f:
        f.seek(os.path.getsize(path) // 2)
        byte = f.read(1)
        f.seek(-1, 1)
        f.write(bytes([byte[0] ^ 0x5A]))


def cut_short(path, n=1000):
    os.truncate(path, os.path.getsize(path) - n)
