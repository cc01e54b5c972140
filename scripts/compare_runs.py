#!/usr/bin/env python3
"""Compares two truck_gust runs of the same case, e.g. a GPU run against the CPU's.

    scripts/compare_runs.py REFERENCE_DIR OTHER_DIR [--variants coupled,one-way] [--tolerance 0.02]

For each variant, reads <variant>.csv of both folders and, for each compared column (the
lateral deviation Y, the yaw angle psi, the side force Fw and the yaw moment Mw), the
largest difference over the run relative to the largest magnitude of that column in the
reference. The runs agree when every relative difference is at most the tolerance and both
cover the same times. The steering angle delta is reported and not asserted: on the
steering stop (issue 21) it is ill-conditioned. Prints a Markdown table; exits 0 when all
agree, 1 when one does not, 2 on bad input (a missing file or column, with its name).

Why a tolerance and not bitwise equality: a GPU sums its reductions (the Poisson solver's
dot products, the body's load sums) in another order than the host's threads, so the two
flows differ by round-off at the first step, and the coupled run amplifies round-off.
Measured on the host, the smoke case with one thread against two (docs/validation.md, "CPU
and GPU"): the one-way loads agree to 2e-16, yet its Y differs by 3.3e-3 of its range and
delta by 4.1e-2, because the truck reaches the steering stop, where a difference of one
rounding flips the stop's branch; the coupled variant then feeds that back into the flow
(Fw 1.5e-3, Mw 2.7e-3, psi 1.6e-3). The default, 2 % of each asserted column's range, is six
times the largest of those; a wrong kernel (a sign, a missed face, a stale halo) moves the
loads by far more.
"""

import argparse
import csv
import math
import sys
from pathlib import Path

COLUMNS = ("Y", "psi", "Fw", "Mw")  # asserted
REPORTED = ("delta",)  # shown, not asserted (the steering stop)


def read_csv(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise SystemExit(f"compare_runs: cannot read {path}: {e.strerror}") from None
    if not rows:
        raise SystemExit(f"compare_runs: {path} has no rows")
    return rows


def column(rows, name, path):
    if name not in rows[0]:
        raise SystemExit(f"compare_runs: {path} has no column '{name}'")
    try:
        return [float(r[name]) for r in rows]
    except ValueError as e:
        raise SystemExit(f"compare_runs: {path}, column '{name}': {e}") from None


def compare(reference_dir, other_dir, variants, tolerance):
    """Returns (table lines, all agree)."""
    lines = ["| variant | column | max abs difference | reference max abs | relative | agrees |",
             "|---|---|---|---|---|---|"]
    ok = True
    for variant in variants:
        ref_path = Path(reference_dir) / f"{variant}.csv"
        other_path = Path(other_dir) / f"{variant}.csv"
        ref, other = read_csv(ref_path), read_csv(other_path)
        t_ref, t_other = column(ref, "t", ref_path), column(other, "t", other_path)
        if len(t_ref) != len(t_other) or any(abs(a - b) > 1e-9 for a, b in zip(t_ref, t_other)):
            lines.append(f"| {variant} | t | {len(t_ref)} vs {len(t_other)} rows | | | no |")
            ok = False
            continue
        for name in COLUMNS + REPORTED:
            asserted = name in COLUMNS
            a, b = column(ref, name, ref_path), column(other, name, other_path)
            if not all(math.isfinite(x) for x in a + b):
                lines.append(f"| {variant} | {name} | not finite | | | no |")
                ok = ok and not asserted
                continue
            diff = max(abs(x - y) for x, y in zip(a, b))
            scale = max(abs(x) for x in a)
            rel = diff / scale if scale > 0 else (0.0 if diff == 0 else math.inf)
            agrees = rel <= tolerance
            if asserted:
                ok = ok and agrees
            verdict = ("yes" if agrees else "no") if asserted else "not asserted"
            lines.append(f"| {variant} | {name} | {diff:.3g} | {scale:.3g} | {rel:.2e} | {verdict} |")
    return lines, ok


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("reference")
    p.add_argument("other")
    p.add_argument("--variants", default="coupled,one-way")
    p.add_argument("--tolerance", type=float, default=0.02)
    a = p.parse_args(argv)
    if not (a.tolerance >= 0 and math.isfinite(a.tolerance)):
        print(f"compare_runs: --tolerance must be a finite number >= 0, got {a.tolerance}", file=sys.stderr)
        return 2
    variants = [v for v in a.variants.split(",") if v]
    try:
        lines, ok = compare(a.reference, a.other, variants, a.tolerance)
    except SystemExit as e:
        print(e, file=sys.stderr)
        return 2
    print(f"Tolerance: {a.tolerance:g} of each column's largest magnitude in {a.reference}\n")
    print("\n".join(lines))
    print("\nagree" if ok else "\nDIFFER")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
