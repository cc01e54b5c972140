#!/usr/bin/python3
"""Compares the centrelines of a crosswind_case cavity run with Ghia, Ghia & Shin (1982).

    scripts/compare_cavity_ghia.py OUT_DIR RE      (RE: 100, 400 or 1000)

Reads OUT_DIR/line_u_vertical_centreline.csv (u along x = 1/2) and
OUT_DIR/line_v_horizontal_centreline.csv (v along y = 1/2), interpolates them linearly at
Ghia's points (data/reference/ghia1982_*.csv) and prints the largest deviations, in units
of the lid speed; exits 1 when one exceeds --tolerance (default 0.02, the tolerance of
tests/les/test_lid_driven_cavity.cpp).
"""
import argparse
import bisect
import csv
import os
import sys

REFERENCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "reference")


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#") and line.strip())]
    names = rows[0]
    return {n: [float(r[i]) for r in rows[1:]] for i, n in enumerate(names)}


def interpolate(xs, ys, x):
    i = min(max(bisect.bisect_right(xs, x), 1), len(xs) - 1)
    s = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
    return (1 - s) * ys[i - 1] + s * ys[i]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out_dir")
    p.add_argument("re", choices=["100", "400", "1000"])
    p.add_argument("--tolerance", type=float, default=0.02)
    a = p.parse_args()
    worst = {}
    for line, ref, coord, comp in (("u_vertical_centreline", "ghia1982_u_vertical_centreline.csv", "y", "u"),
                                   ("v_horizontal_centreline", "ghia1982_v_horizontal_centreline.csv", "x", "v")):
        run = read(os.path.join(a.out_dir, "line_%s.csv" % line))
        ghia = read(os.path.join(REFERENCE, ref))
        pairs = sorted(zip(run[coord], run[comp]))
        xs, ys = [q[0] for q in pairs], [q[1] for q in pairs]
        worst[comp] = max(abs(interpolate(xs, ys, x) - g) for x, g in zip(ghia[coord], ghia["%s_Re%s" % (comp, a.re)]))
    print("max deviation from Ghia et al. (1982), Re = %s: u %.4f, v %.4f (tolerance %.3f)" %
          (a.re, worst["u"], worst["v"], a.tolerance))
    return 0 if max(worst.values()) <= a.tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
