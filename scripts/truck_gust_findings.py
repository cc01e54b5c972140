#!/usr/bin/python3
"""The paper's findings, measured on a truck_gust run: the numbers of docs/validation.md's
findings table.

    scripts/truck_gust_findings.py [OUT_DIR]     (default out/truck_gust)

Reads OUT_DIR/<variant>.csv of coupled, one-way, quasi-steady and quasi-steady-fixed
(those present) and prints a Markdown table. The gust's entry and exit are the times the
crosswind at the centre of gravity (column Vcw) passes half its peak on the way up and
down; each measure says which window it uses.
"""
import csv
import os
import sys

import numpy as np

DEG = 180.0 / np.pi


def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def crossings(d):
    vcw = np.abs(d["Vcw"])
    half = 0.5 * vcw.max()
    inside = np.nonzero(vcw > half)[0]
    return d["t"][inside[0]], d["t"][inside[-1]]


def extreme(d, key, lo, hi, pick):
    m = (d["t"] >= lo) & (d["t"] <= hi)
    i = np.argmax(d[key][m]) if pick == "max" else np.argmin(d[key][m])
    return d[key][m][i], d["t"][m][i]


def first_yaw(d, t_in, threshold_deg=1.0):
    """The first extremum of psi after the entry whose size exceeds the threshold."""
    m = d["t"] >= t_in
    psi, t = d["psi"][m] * DEG, d["t"][m]
    start = np.nonzero(np.abs(psi) > threshold_deg)[0]
    if len(start) == 0:
        return float("nan"), float("nan")
    i = start[0]
    s = np.sign(psi[i])
    while i + 1 < len(psi) and s * psi[i + 1] >= s * psi[i]:
        i += 1
    return psi[i], t[i]


def rms_difference(a, b, key, hi, scale=1.0):
    n = min(len(a["t"]), len(b["t"]))
    m = a["t"][:n] <= hi
    return scale * np.sqrt(np.mean((a[key][:n][m] - b[key][:n][m]) ** 2))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/truck_gust"
    runs = {}
    for v in ["coupled", "one-way", "quasi-steady", "quasi-steady-fixed"]:
        p = os.path.join(out, v + ".csv")
        if os.path.exists(p):
            runs[v] = load(p)
    if "coupled" not in runs or "quasi-steady" not in runs:
        sys.exit("truck_gust_findings: needs coupled.csv and quasi-steady.csv in " + out)
    c, q = runs["coupled"], runs["quasi-steady"]
    t_in, t_out = crossings(c)
    end = min(c["t"][-1], q["t"][-1])
    rows = []
    rows.append(("CG enters / leaves the gust (coupled)", f"{t_in:.2f} s / {t_out:.2f} s"))
    for v in ["coupled", "quasi-steady"]:
        d = runs[v]
        peak = d["Fw"].max()
        rise = d["t"][np.nonzero(d["Fw"] >= 0.5 * peak)[0][0]]
        rows.append((f"{v}: Fw first at half its peak {peak / 1e3:.1f} kN", f"{rise:.2f} s"))
    for v in ["coupled", "one-way", "quasi-steady"]:
        if v not in runs:
            continue
        d = runs[v]
        pk, tp = extreme(d, "Mw", t_in - 0.8, t_in + 0.8, "max")
        tr, tt = extreme(d, "Mw", t_in - 0.8, t_in + 0.8, "min")
        xpk, xtp = extreme(d, "Mw", t_out - 0.8, t_out + 0.8, "max")
        xtr, xtt = extreme(d, "Mw", t_out - 0.8, t_out + 0.8, "min")
        rows.append((f"{v}: Mw within 0.8 s of the entry, max / min",
                     f"{pk / 1e3:+.1f} kN m at {tp:.2f} s / {tr / 1e3:+.1f} kN m at {tt:.2f} s"))
        rows.append((f"{v}: Mw within 0.8 s of the exit, max / min",
                     f"{xpk / 1e3:+.1f} kN m at {xtp:.2f} s / {xtr / 1e3:+.1f} kN m at {xtt:.2f} s"))
    for v in ["coupled", "quasi-steady", "one-way", "quasi-steady-fixed"]:
        if v in runs:
            p, tp = first_yaw(runs[v], t_in)
            rows.append((f"{v}: first yaw response (first extremum of psi beyond 1 deg)", f"{p:+.2f} deg at {tp:.2f} s"))
    for v in ["coupled", "quasi-steady"]:
        d = runs[v]
        y1 = np.interp(t_in + 1.0, d["t"], d["Y"])
        rows.append((f"{v}: Y one second after the entry", f"{y1:+.3f} m"))
    yc, yq = np.abs(c["Y"]).max(), np.abs(q["Y"]).max()
    rows.append(("max abs Y, coupled / quasi-steady (whole run)", f"{yc:.2f} m / {yq:.2f} m: ratio QS/coupled {yq / yc:.2f}"))
    first = t_out + 1.0
    mc = c["t"] <= first
    mq = q["t"] <= first
    yc1, yq1 = np.abs(c["Y"][mc]).max(), np.abs(q["Y"][mq]).max()
    rows.append((f"max abs Y to {first:.1f} s (the first response), coupled / quasi-steady",
                 f"{yc1:.2f} m / {yq1:.2f} m: ratio QS/coupled {yq1 / yc1:.2f}"))
    if "one-way" in runs and "quasi-steady-fixed" in runs:
        o, f = runs["one-way"], runs["quasi-steady-fixed"]
        for hi, label in [(first, f"to {first:.1f} s"), (end, "whole run")]:
            rows.append((f"transient entry (Fig 11): RMS difference one-way - quasi-steady-fixed, {label}",
                         f"Y {rms_difference(o, f, 'Y', hi):.3f} m, psi {rms_difference(o, f, 'psi', hi, DEG):.2f} deg"))
            rows.append((f"motion-induced (Fig 12): RMS difference coupled - one-way, {label}",
                         f"Y {rms_difference(c, o, 'Y', hi):.3f} m, psi {rms_difference(c, o, 'psi', hi, DEG):.2f} deg"))
        m1 = (c["t"] >= t_in) & (c["t"] <= t_out)
        n = min(len(c["t"]), len(o["t"]))
        m1 = m1[:n]
        rows.append(("Fig 13: mean abs Mw between entry and exit, coupled / one-way",
                     f"{np.abs(c['Mw'][:n][m1]).mean() / 1e3:.1f} / {np.abs(o['Mw'][:n][m1]).mean() / 1e3:.1f} kN m"))
    for v, d in runs.items():
        lock = np.abs(d["delta"]).max()
        at = d["t"][np.nonzero(np.abs(d["delta"]) >= 0.98 * lock)[0][0]]
        rows.append((f"{v}: largest road-wheel angle, first reached; speed U at the end",
                     f"{lock:.3f} rad at {at:.2f} s; U {d['U'][-1]:.1f} m/s at {d['t'][-1]:.1f} s"))
    print("| measure | ours |\n|---|---|")
    for k, v in rows:
        print(f"| {k} | {v} |")


if __name__ == "__main__":
    main()
