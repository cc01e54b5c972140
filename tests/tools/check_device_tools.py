#!/usr/bin/env python3
"""The parts of the device check that need no GPU, on the host's outputs.

    check_device_tools.py compare SMOKE_LES_DIR WORK_DIR
    check_device_tools.py report BENCH_FLOW_EXE BENCH_TRUCK_GUST_EXE WORK_DIR

compare: scripts/compare_runs.py finds a run equal to itself, finds a copy whose lateral
deviation is off by 5 % of its range (more than the 2 % tolerance) different, and names a
missing file with exit status 2. report: the host's bench_flow and bench_truck_gust JSON
(a few tiny cases) give scripts/device_report.py's tables, with a row per benchmark and
finite numbers in them.
"""
import csv
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
COMPARE = ROOT / "scripts" / "compare_runs.py"
REPORT = ROOT / "scripts" / "device_report.py"


def run(cmd):
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def check_compare(smoke, work):
    work = Path(work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    rc, out = run([sys.executable, COMPARE, smoke, smoke])
    if rc != 0 or "agree" not in out:
        fail(f"a run against itself: rc {rc}\n{out}")
    # A copy whose Y is moved by 5 % of the reference's largest |Y| in every row.
    with open(Path(smoke) / "coupled.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    scale = max(abs(float(r["Y"])) for r in rows)
    if not (scale > 0):
        fail("the smoke run's coupled Y is zero everywhere: nothing to perturb")
    for r in rows:
        r["Y"] = repr(float(r["Y"]) + 0.05 * scale)
    for name in ("coupled.csv", "one-way.csv"):
        if name == "coupled.csv":
            with open(work / name, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
                w.writeheader()
                w.writerows(rows)
        else:
            shutil.copy(Path(smoke) / name, work / name)
    rc, out = run([sys.executable, COMPARE, smoke, work])
    if rc != 1 or "| coupled | Y |" not in out or "DIFFER" not in out:
        fail(f"a copy with Y off by 5 %: rc {rc} (expected 1)\n{out}")
    (work / "one-way.csv").unlink()
    rc, out = run([sys.executable, COMPARE, smoke, work])
    if rc != 2 or "one-way.csv" not in out:
        fail(f"a missing one-way.csv: rc {rc} (expected 2, naming the file)\n{out}")
    print("compare_runs: equal runs agree, a 5 % deviation differs, a missing file is named")


def check_report(bench_flow, bench_truck, work):
    work = Path(work)
    work.mkdir(parents=True, exist_ok=True)
    flow_json, truck_json = work / "bench_flow.json", work / "bench_truck_gust.json"
    rc, out = run([bench_flow, "--benchmark_min_time=0.001",
                   "--benchmark_filter=BM_StreamTriad|BM_Divergence/32/|BM_LesStep<Central2, NoModel>/32/2/",
                   "--benchmark_format=json", f"--benchmark_out={flow_json}"])
    if rc != 0:
        fail(f"bench_flow: rc {rc}\n{out[-2000:]}")
    rc, out = run([bench_truck, "--benchmark_min_time=0.001", "--benchmark_filter=BM_TruckGustLesStep/0/6/",
                   "--benchmark_format=json", f"--benchmark_out={truck_json}"])
    if rc != 0:
        fail(f"bench_truck_gust: rc {rc}\n{out[-2000:]}")
    rc, out = run([sys.executable, REPORT, flow_json, truck_json])
    if rc != 0:
        fail(f"device_report: rc {rc}\n{out}")
    for needle in ("Triad (copy bandwidth):", "| BM_Divergence/32", "| BM_LesStep<Central2, NoModel>/32/2",
                   "| BM_TruckGustLesStep/0/6"):
        if needle not in out:
            fail(f"device_report's output lacks '{needle}'\n{out}")
    for line in out.splitlines():
        if line.startswith("| BM_"):
            cells = [c.strip() for c in line.strip("|").split("|")[2:]]
            for c in cells:
                try:
                    if not math.isfinite(float(c)):
                        fail(f"a number that is not finite in: {line}")
                except ValueError:
                    pass
    # The projection: 20 s of the default grid's dt, from its ms per step.
    truck = json.loads(truck_json.read_text())["benchmarks"][0]
    if "dt " not in truck.get("label", ""):
        fail(f"bench_truck_gust's label names no dt: {truck.get('label')}")
    bad = work / "not_json.json"
    bad.write_text("{")
    rc, out = run([sys.executable, REPORT, bad])
    if rc != 2 or "not_json.json" not in out:
        fail(f"a file that is not JSON: rc {rc} (expected 2, naming it)\n{out}")
    print("device_report: the tables from the host's benchmark JSON; a broken file is named")


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "compare":
        check_compare(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 5 and sys.argv[1] == "report":
        check_report(sys.argv[2], sys.argv[3], sys.argv[4])
    else:
        print(__doc__)
        sys.exit(2)
