#!/usr/bin/python3
"""smoke.yaw_sweep: runs `yaw_sweep --preset smoke` and checks what it wrote.

    check_sweep.py YAW_SWEEP_EXE TRUCK_GUST_EXE OUT_DIR

Checks:
  - sweep.csv has the documented columns, one row per angle, every value finite;
  - Cs at beta = 0 is zero to 1 % of Cs at the largest angle. Why 1 %: the grid (its fine band
    is symmetric about y = 0), the truck, the uniform inflow and the schemes are all mirror-
    symmetric about y = 0 at beta = 0, so the mean side force vanishes up to round-off and
    whatever asymmetry round-off seeds in the wake over the short run (measured: 2e-12 of
    Cs(30 deg) on the smoke grid). An error of axis or sign (a side force read in grid axes,
    the yaw applied the wrong way) gives O(1) there instead;
  - Cs increases strictly with beta (a box-like body over 0-30 deg);
  - coefficients.toml has aero.cs and aero.cym arrays of finite numbers;
  - strip_distribution.csv has a block per beta > 0, s from 0 to the body length, f finite
    and integrating to 1 by the trapezoidal rule (the loader's normalisation);
  - truck_gust reads the fragment as its case file (quasi-steady and strip variants, smoke
    preset): it runs, its case.toml holds the fitted aero.cs and the distribution file, and
    the strip provider loaded the table (a bad table is an error at construction).
"""
import csv
import math
import os
import re
import subprocess
import sys


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def read_csv(path):
    if not os.path.exists(path):
        fail("missing " + path)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(path + " has no rows")
    return rows


def main():
    exe, truck_gust, out = sys.argv[1], sys.argv[2], sys.argv[3]
    r = subprocess.run([exe, "--preset", "smoke", "--quiet", "--out", out], capture_output=True, text=True)
    print(r.stdout + r.stderr)
    if r.returncode != 0:
        fail("yaw_sweep exited with %d" % r.returncode)

    rows = read_csv(os.path.join(out, "sweep.csv"))
    columns = ["beta_deg", "Cs", "Cym", "Cs_std", "Cym_std", "samples", "Cs_surface", "x_cp", "x_cp_surface"]
    for c in columns:
        if c not in rows[0]:
            fail("sweep.csv: no column " + c)
    data = [{c: float(row[c]) for c in columns} for row in rows]
    for d in data:
        for c, v in d.items():
            if not math.isfinite(v):
                fail("sweep.csv: %s = %r at beta %s" % (c, v, d["beta_deg"]))
    if len(data) != 3:
        fail("sweep.csv: %d rows, the smoke preset has 3 angles" % len(data))
    beta = [d["beta_deg"] for d in data]
    cs = [d["Cs"] for d in data]
    if beta[0] != 0.0:
        fail("the smoke sweep should start at beta = 0, got %g" % beta[0])
    if not abs(cs[0]) <= 0.01 * abs(cs[-1]):
        fail("Cs(0) = %g is not zero to 1 %% of Cs(%g) = %g (mirror symmetry)" % (cs[0], beta[-1], cs[-1]))
    for i in range(1, len(cs)):
        if not cs[i] > cs[i - 1]:
            fail("Cs does not increase with beta: Cs(%g) = %g after Cs(%g) = %g" % (beta[i], cs[i], beta[i - 1], cs[i - 1]))
    print("sweep.csv: Cs(0) = %.3g, Cs(%g) = %.4g; Cs increasing" % (cs[0], beta[-1], cs[-1]))

    path = os.path.join(out, "coefficients.toml")
    if not os.path.exists(path):
        fail("missing " + path)
    text = open(path).read()
    coeffs = {}
    for key in ("cs", "cym"):
        m = re.search(r"^aero\.%s = \[([^\]]*)\]" % key, text, re.M)
        if not m:
            fail("coefficients.toml has no aero.%s line" % key)
        coeffs[key] = [float(x) for x in m.group(1).split(",")]
        if not coeffs[key] or not all(math.isfinite(x) for x in coeffs[key]):
            fail("coefficients.toml: aero.%s = %r" % (key, coeffs[key]))

    strip = read_csv(os.path.join(out, "strip_distribution.csv"))
    blocks = {}
    for row in strip:
        b, s, f = float(row["beta_deg"]), float(row["s"]), float(row["f"])
        if not (math.isfinite(b) and math.isfinite(s) and math.isfinite(f)):
            fail("strip_distribution.csv: a value is not finite: %r" % row)
        blocks.setdefault(b, []).append((s, f))
    if sorted(blocks) != [b for b in beta if b > 0]:
        fail("strip_distribution.csv: blocks %r, expected the angles > 0 %r" % (sorted(blocks), beta[1:]))
    for b, nodes in blocks.items():
        integral = sum(0.5 * (nodes[i][0] - nodes[i - 1][0]) * (nodes[i][1] + nodes[i - 1][1]) for i in range(1, len(nodes)))
        if abs(integral - 1.0) > 1e-6 or nodes[0][0] != 0.0:
            fail("strip_distribution.csv: beta %g: s starts at %g, integral of f %g (expected 0 and 1)" % (b, nodes[0][0], integral))

    tg_out = os.path.join(out, "truck_gust")
    r = subprocess.run([truck_gust, path, "--preset", "smoke", "--variants", "quasi-steady,strip", "--quiet", "--out", tg_out],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout + r.stderr)
        fail("truck_gust with coefficients.toml exited with %d" % r.returncode)
    case = open(os.path.join(tg_out, "case.toml")).read()
    m = re.search(r"^cs = \[([^\]]*)\]", case, re.M)
    if not m or abs(float(m.group(1).split(",")[0]) - coeffs["cs"][0]) > 1e-9 * abs(coeffs["cs"][0]):
        fail("truck_gust's case.toml does not hold the fitted aero.cs")
    if not re.search(r"^distribution = [\"'].*strip_distribution\.csv[\"']", case, re.M):
        fail("truck_gust's case.toml does not name strip_distribution.csv")
    for v in ("quasi-steady", "strip"):
        if not os.path.exists(os.path.join(tg_out, v + ".csv")):
            fail("truck_gust wrote no %s.csv" % v)
    print("truck_gust ran the quasi-steady and strip variants from coefficients.toml")
    print("PASS")


if __name__ == "__main__":
    main()
