#!/usr/bin/python3
"""Plots of a truck_gust run, shaped like the paper's figures.

    scripts/plot_truck_gust.py [OUT_DIR]     (default out/truck_gust)

Runs with Debian's /usr/bin/python3, where scripts/setup.sh installed python3-matplotlib.

Reads OUT_DIR/<variant>.csv for every variant present and writes, in OUT_DIR:
  fig03_crosswind.png   crosswind at the centre of gravity versus time (paper Fig 3)
  fig07_aero_loads.png  side force Fw and yaw moment Mw versus time (paper Fig 7)
  fig10_deviation_yaw.png  lateral deviation Y and yaw angle psi versus time (paper Fig 10)
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

VARIANTS = ["coupled", "one-way", "quasi-steady", "quasi-steady-fixed", "strip", "replay"]
STYLE = {
    "coupled": dict(color="k", lw=1.8, label="fully coupled (LES)"),
    "one-way": dict(color="tab:gray", lw=1.5, label="one-way coupled (LES, fixed attitude)"),
    "quasi-steady": dict(color="tab:blue", lw=1.5, label="quasi-steady"),
    "quasi-steady-fixed": dict(color="tab:blue", lw=1.2, ls="--", label="quasi-steady, fixed attitude"),
    "strip": dict(color="tab:red", lw=1.3, label="strip theory"),
    "replay": dict(color="tab:green", lw=1.2, ls=":", label="replay"),
}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def two_panels(runs, top, bottom, title, path, xlim=None):
    """Two stacked time series (column, axis label, scale) of every variant."""
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for ax, (column, label, scale) in zip(axes, (top, bottom)):
        for v, d in runs.items():
            ax.plot(d["t"], [x * scale for x in d[column]], **STYLE[v])
        ax.set(ylabel=label)
        ax.grid(alpha=0.3)
        if xlim:
            ax.set_xlim(*xlim)
    axes[0].set(title=title)
    axes[1].set(xlabel="t [s]")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/truck_gust"
    runs = {}
    for v in VARIANTS:
        p = os.path.join(out, v + ".csv")
        if os.path.exists(p):
            runs[v] = read(p)
    if not runs:
        sys.exit(f"plot_truck_gust: no variant CSV in {out}")

    fig, ax = plt.subplots(figsize=(7, 3.2))
    first = next(iter(runs.values()))
    ax.plot(first["t"], first["Vcw"], color="k")
    ax.set(xlabel="t [s]", ylabel="crosswind at the CG [m/s]", title="Crosswind profile (cf. paper Fig 3)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig03_crosswind.png"), dpi=120)
    plt.close(fig)

    two_panels(runs, ("Fw", "Fw [kN]", 1e-3), ("Mw", "Mw [kN m]", 1e-3),
               "Aerodynamic side force and yaw moment (cf. paper Fig 7)",
               os.path.join(out, "fig07_aero_loads.png"), xlim=(0, 10))
    two_panels(runs, ("Y", "Y [m]", 1.0), ("psi", "psi [deg]", 180.0 / math.pi),
               "Lateral deviation and yaw angle (cf. paper Fig 10)",
               os.path.join(out, "fig10_deviation_yaw.png"))
    print(f"plot_truck_gust: wrote fig03_crosswind.png, fig07_aero_loads.png, fig10_deviation_yaw.png in {out}")


if __name__ == "__main__":
    main()
