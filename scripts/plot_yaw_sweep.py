#!/usr/bin/python3
"""Plots of a yaw_sweep run, shaped like the paper's Fig 6.

    scripts/plot_yaw_sweep.py [OUT_DIR]     (default out/yaw_sweep)

Runs with Debian's /usr/bin/python3 (python3-matplotlib, with numpy).

Reads OUT_DIR/sweep.csv, OUT_DIR/coefficients.toml and OUT_DIR/strip_distribution.csv and
writes, in OUT_DIR:
  fig06_yaw_sweep.png        Cs and Cym against beta: the LES points (with the standard
                             deviation over the averaging window as bars), the fitted odd
                             polynomials of coefficients.toml, and the paper's eqs 13, 14
  strip_distribution.png     the side-force density f(s) along the body for each beta
The paper's coefficients are those of aero/odd_polynomial.hpp (paper_side_force,
paper_yaw_moment), the defaults of aero.cs and aero.cym; its Cym is read under the same
aero.moment_sign as the sweep's (coefficients.toml states which).
"""
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PAPER_CS = [1.0042e-1, 9.3349e-6, -4.9269e-9]
PAPER_CYM = [5.8404e-2, -7.5480e-6, 8.1104e-10]


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else {}


def odd(c, b):
    return sum(ck * b ** (2 * k + 1) for k, ck in enumerate(c))


def fragment(path):
    text = open(path).read()
    out = {}
    for key in ("cs", "cym"):
        m = re.search(r"^aero\.%s = \[([^\]]*)\]" % key, text, re.M)
        out[key] = [float(x) for x in m.group(1).split(",")] if m else None
    m = re.search(r"^aero\.moment_sign = (\S+)", text, re.M)
    out["sign"] = float(m.group(1)) if m else None
    return out


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/yaw_sweep"
    s = read(os.path.join(out, "sweep.csv"))
    fit = fragment(os.path.join(out, "coefficients.toml"))
    b = np.linspace(0.0, 45.0, 181)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, key, name, paper in ((axes[0], "Cs", "cs", PAPER_CS), (axes[1], "Cym", "cym", PAPER_CYM)):
        ax.errorbar(s["beta_deg"], s[key], yerr=s[key + "_std"], fmt="ko", ms=5, capsize=3, label="LES (mean, sd)")
        if fit[name]:
            bf = np.linspace(0.0, s["beta_deg"].max(), 121)  # the fit where it was fitted
            ax.plot(bf, odd(fit[name], bf), "k-", lw=1.5, label="fit, degree %d" % (2 * len(fit[name]) - 1))
        ax.plot(b, odd(paper, b), "b--", lw=1.5, label="paper, eq %d" % (13 if key == "Cs" else 14))
        if key == "Cs" and "Cs_surface" in s:
            ax.plot(s["beta_deg"], s["Cs_surface"], "r^", ms=5, mfc="none", label="LES, surface pressure only")
        ax.set_xlabel("beta [deg]")
        ax.set_ylabel(key + " [-]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    sign = fit.get("sign")
    axes[1].set_title("moment about the CG, aero.moment_sign = %g" % sign if sign else "", fontsize=9)
    axes[0].set_title("side force, reference area aero.frontal_area", fontsize=9)
    fig.tight_layout()
    path = os.path.join(out, "fig06_yaw_sweep.png")
    fig.savefig(path, dpi=130)
    print("wrote " + path)

    dist_path = os.path.join(out, "strip_distribution.csv")
    if os.path.exists(dist_path) and os.path.getsize(dist_path) > 20:
        d = read(dist_path)
        fig, ax = plt.subplots(figsize=(7, 4))
        for beta in np.unique(d["beta_deg"]):
            m = d["beta_deg"] == beta
            ax.plot(d["s"][m], d["f"][m], "-", lw=1.3, label="beta %g deg" % beta)
        ax.set_xlabel("s, distance from the nose [m]")
        ax.set_ylabel("f [1/m]  (integral 1)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        path = os.path.join(out, "strip_distribution.png")
        fig.savefig(path, dpi=130)
        print("wrote " + path)
    else:
        print("no strip_distribution.csv rows: strip_distribution.png skipped")


if __name__ == "__main__":
    main()
