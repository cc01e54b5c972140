#!/usr/bin/python3
"""Draws the simplified truck (crosswind::body::Truck) in side, top and front view.

    scripts/plot_truck_geometry.py [DIR] [--out PNG]

DIR holds side.csv, top.csv and front.csv written by the body_preview example
(build/bin/body_preview --out DIR; default DIR out/body_preview): per pixel the smallest
signed distance along the line of sight. The truck is where it is <= 0. Default output:
docs/truck_geometry.png, made with

    build/bin/body_preview --out out/body_preview
    build/bin/body_preview --wheels --out out/body_preview_wheels
    scripts/plot_truck_geometry.py out/body_preview --wheels-dir out/body_preview_wheels
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_view(path):
    """(a, b, d) of a view CSV: unique coordinates along its two axes and d[b, a]."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, data = rows[0], np.array(rows[1:], dtype=float)
    a, b = np.unique(data[:, 0]), np.unique(data[:, 1])
    return names, a, b, data[:, 2].reshape(len(b), len(a))


def draw(ax, view, title):
    names, a, b, d = view
    ax.contourf(a, b, d, levels=[d.min() - 1.0, 0.0], colors=["#8fa8c8"])
    ax.contour(a, b, d, levels=[0.0], colors=["#1f3b63"], linewidths=1.0)
    ax.set_aspect("equal")
    ax.set_xlabel(f"{names[0]} [m]")
    ax.set_ylabel(f"{names[1]} [m]")
    ax.set_title(title, fontsize=10)
    ax.grid(True, lw=0.3, alpha=0.5)
    return a, b, d


def extent(a, b, d):
    """The view's bounding box, exact to rounding: d is at least the distance to the box's
    slab along each axis, with equality on its flat faces, so min(a + d) is its left edge."""
    aa, bb = np.meshgrid(a, b)
    return (aa + d).min(), (aa - d).max(), (bb + d).min(), (bb - d).max()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", nargs="?", default="out/body_preview")
    parser.add_argument("--wheels-dir", help="a second body_preview output (--wheels), drawn dashed")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "docs", "truck_geometry.png"))
    args = parser.parse_args()

    fig = plt.figure(figsize=(11, 6.4))
    grid = fig.add_gridspec(2, 2, width_ratios=[5, 1.3], height_ratios=[1.5, 1.0])
    side = draw(fig.add_subplot(grid[0, 0]), read_view(os.path.join(args.dir, "side.csv")),
                "side view (from +y; nose at x = 0, the road at z = 0)")
    top = draw(fig.add_subplot(grid[1, 0]), read_view(os.path.join(args.dir, "top.csv")), "top view (from +z)")
    front = draw(fig.add_subplot(grid[0, 1]), read_view(os.path.join(args.dir, "front.csv")),
                 "front view (from +x)")
    for view, ax in ((side, fig.axes[0]), (front, fig.axes[2])):
        ax.axhline(0.0, color="0.3", lw=1.5)  # the road
        ax.set_ylim(bottom=-0.5)
    if args.wheels_dir:
        for name, ax in (("side.csv", fig.axes[0]), ("front.csv", fig.axes[2])):
            _, a, b, d = read_view(os.path.join(args.wheels_dir, name))
            ax.contour(a, b, d, levels=[0.0], colors=["#b0402a"], linewidths=0.9, linestyles="--")
        fig.axes[0].text(-8.0, -0.12, "dashed: with the optional wheels (wheels = true)", fontsize=8,
                         color="#b0402a", va="top")
    x0, x1, z0, z1 = extent(*side)
    _, _, y0, y1 = extent(*top)
    ax = fig.axes[0]
    ax.annotate("", xy=(x0, z1 + 0.35), xytext=(x1, z1 + 0.35), arrowprops=dict(arrowstyle="<->", lw=0.8))
    ax.text(0.5 * (x0 + x1), z1 + 0.45, f"{x1 - x0:.2f} m", ha="center", fontsize=9)
    ax.annotate("", xy=(x1 + 0.35, 0.0), xytext=(x1 + 0.35, z1), arrowprops=dict(arrowstyle="<->", lw=0.8))
    ax.text(x1 + 0.45, 0.5 * z1, f"{z1:.2f} m", va="center", fontsize=9)
    ax.text(-5.5, 0.5 * z0, f"ground clearance {z0:.2f} m", ha="center", va="center", fontsize=8)
    ax.set_xlim(x0 - 0.4, x1 + 1.3)
    ax.set_ylim(-0.5, z1 + 0.8)
    ax = fig.axes[1]
    ax.text(x0 + 0.2, 0.0, f"width {y1 - y0:.2f} m", va="center", fontsize=9)
    fig.suptitle("crosswind::body::Truck with the TruckGeometry defaults (zero level of its signed distance)",
                 fontsize=11)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
