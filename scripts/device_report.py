#!/usr/bin/env python3
"""The tables of the device check (scripts/device_check.sh) from Google Benchmark JSON.

    scripts/device_report.py BENCH_FLOW.json [BENCH_TRUCK_GUST.json] [--paper-duration 20]

Prints Markdown: the triad's bandwidth (the device's measured copy bandwidth); each
streaming kernel's bytes/s and its fraction of the triad; the full LES step's ns per cell
and step, with its bytes per cell held and the time a cell of it may take at the triad's
bandwidth if it streamed 1.1 kB per cell and step (docs/performance.md); and the truck gust
step on each grid with the 20 s run it projects (steps = duration / dt, dt read from the
benchmark's label). Works on any machine's JSON: the CPU suite tests it on the host's.
Exit status 2 when a file is missing or is not benchmark JSON, naming it.
"""

import argparse
import json
import re
import sys

STEP_BYTES_PER_CELL = 1100.0  # the full step's least traffic, docs/performance.md


def load(path):
    try:
        with open(path) as f:
            data = json.load(f)
    except OSError as e:
        raise SystemExit(f"device_report: cannot read {path}: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise SystemExit(f"device_report: {path} is not JSON: {e}") from None
    if not isinstance(data, dict) or "benchmarks" not in data:
        raise SystemExit(f"device_report: {path} has no 'benchmarks' list (not Google Benchmark JSON)")
    return [b for b in data["benchmarks"] if b.get("run_type", "iteration") == "iteration"]


def seconds(b):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
    return b["real_time"] * scale


def report(flow, truck, duration):
    out = []
    triad = next((b for b in flow if b["name"].startswith("BM_StreamTriad")), None)
    bw = triad.get("bytes_per_second") if triad else None
    out.append("## Bandwidth and streaming kernels\n")
    if bw:
        out.append(f"Triad (copy bandwidth): {bw / 1e9:.1f} GB/s\n")
    out.append("| kernel | bytes/s [GB/s] | fraction of the triad |")
    out.append("|---|---|---|")
    for b in flow:
        if b["name"].startswith(("BM_StreamTriad", "BM_LesStep")) or "bytes_per_second" not in b:
            continue
        frac = f"{b['bytes_per_second'] / bw:.2f}" if bw else "-"
        out.append(f"| {b['name']} | {b['bytes_per_second'] / 1e9:.1f} | {frac} |")
    out.append("\n## Full LES step (periodic cube)\n")
    out.append("| benchmark | label | cells | ns/cell/step | floor at 1.1 kB/cell [ns] | bytes held per cell | CG iterations |")
    out.append("|---|---|---|---|---|---|---|")
    for b in flow:
        if not b["name"].startswith("BM_LesStep"):
            continue
        floor = f"{STEP_BYTES_PER_CELL / bw * 1e9:.2f}" if bw else "-"
        out.append(f"| {b['name']} | {b.get('label', '')} | {b.get('cells', 0):.0f} | {b['ns_per_cell_step']:.2f} | "
                   f"{floor} | {b.get('bytes_per_cell', 0):.0f} | {b.get('poisson_iterations', 0):.1f} |")
    if truck:
        out.append("\n## Truck gust coupled step\n")
        out.append(f"| benchmark | grid, dt | cells | ms/step | ns/cell/step | CG iterations | {duration:g} s projected [min] |")
        out.append("|---|---|---|---|---|---|---|")
        for b in truck:
            label = b.get("label", "")
            m = re.search(r"dt ([0-9.eE+-]+) s", label)
            step = seconds(b)
            proj = f"{duration / float(m.group(1)) * step / 60:.1f}" if m else "-"
            out.append(f"| {b['name']} | {label} | {b.get('cells', 0):.0f} | {step * 1e3:.2f} | "
                       f"{b['ns_per_cell_step']:.2f} | {b.get('poisson_iterations', 0):.1f} | {proj} |")
    return "\n".join(out)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("flow")
    p.add_argument("truck", nargs="?")
    p.add_argument("--paper-duration", type=float, default=20.0)
    a = p.parse_args(argv)
    try:
        flow = load(a.flow)
        truck = load(a.truck) if a.truck else []
    except SystemExit as e:
        print(e, file=sys.stderr)
        return 2
    print(report(flow, truck, a.paper_duration))
    return 0


if __name__ == "__main__":
    sys.exit(main())
