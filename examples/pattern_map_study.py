#!/usr/bin/env python3
"""A pattern map study with vfbeam.batch: an n x n grid of a_lca = a_ia (rising together)
against a_ta, the other muscles inactive (n = 100: 10,000 coupled point solves).

    PYTHONPATH=build/python /usr/bin/python3 examples/pattern_map_study.py [OUTPUT_DIR] [--n 100] [--threads 0]

Writes OUTPUT_DIR/pattern_map.csv (the batch's columns, one row per grid point, SI units;
empty fields where a row did not converge, as ``vfbeam batch`` writes them) and
OUTPUT_DIR/pattern_map.png (the glottal pattern of every grid point, blank where a row did not
converge), and prints the number of rows, the seconds of the batch and the count per pattern.
Default folder: pattern-map. Exit code 1 when any row did not converge.
"""

import argparse
import collections
import csv
import math
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

import vfbeam  # noqa: E402

#: The patterns in the order and colours of ``vfbeam batch --map`` (core/src/glottal_pattern.cpp).
PATTERNS = ("complete", "hourglass", "bowed", "posterior-opening", "open")
COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd")
SUCCEEDED = ("converged", "precision_limited", "sliding_equilibrium")


def grid_rows(n):
    """The (n*n, 5) activations: a_lca = a_ia varies slowest, a_ta fastest, both over [0, 1]."""
    values = np.linspace(0.0, 1.0, n)
    adductor, ta = np.meshgrid(values, values, indexing="ij")
    rows = np.zeros((n * n, 5))
    rows[:, 0] = rows[:, 1] = adductor.ravel()
    rows[:, 4] = ta.ravel()
    return values, rows


def _field(value):
    if isinstance(value, (float, np.floating)):
        return "" if math.isnan(value) else repr(float(value))
    if isinstance(value, np.integer):
        return str(int(value))
    return str(value)


def write_csv(path, columns):
    names = list(columns)
    n = len(columns[names[0]]) if names else 0
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(names)
        for i in range(n):
            w.writerow([_field(columns[c][i]) for c in names])


def plot_map(path, values, result, n):
    """The pattern of each grid point as a coloured cell: a_ta across, a_lca = a_ia up."""
    code = {p: k for k, p in enumerate(PATTERNS)}
    ok = np.array([s in SUCCEEDED for s in result["status"]])
    cells = np.array([code.get(p, -1) if good else -1 for p, good in zip(result["pattern"], ok)])
    cells = np.ma.masked_less(cells.reshape(n, n), 0)  # rows: a_lca = a_ia; columns: a_ta
    if n > 1:
        mid = 0.5 * (values[1:] + values[:-1])
        edges = np.concatenate(([values[0] - (mid[0] - values[0])], mid, [values[-1] + (values[-1] - mid[-1])]))
    else:
        edges = np.array([values[0] - 0.5, values[0] + 0.5])
    fig, ax = plt.subplots(figsize=(7.4, 6.0), layout="constrained")
    cmap = ListedColormap(COLORS)
    cmap.set_bad("white")
    ax.pcolormesh(edges, edges, cells, cmap=cmap, norm=BoundaryNorm(np.arange(len(PATTERNS) + 1) - 0.5, len(PATTERNS)),
                  shading="flat")
    ax.set_xlabel("a_ta")
    ax.set_ylabel("a_lca = a_ia")
    ax.set_aspect("equal")
    ax.set_title(f"Glottal pattern (Alzamendi2020, a_pca = a_ct = 0), {n} x {n} grid")
    used = [k for k in range(len(PATTERNS)) if np.any(cells == k)]
    handles = [Patch(facecolor=COLORS[k], label=PATTERNS[k]) for k in used]
    if np.ma.count_masked(cells):
        handles.append(Patch(facecolor="white", edgecolor="black", label="not converged"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
    fig.savefig(path, dpi=150)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output", nargs="?", default="pattern-map", help="output folder (default: pattern-map)")
    parser.add_argument("--n", type=int, default=100, help="grid values per axis (default: 100, 10,000 rows)")
    parser.add_argument("--threads", type=int, default=0, help="C++ threads, 0 = one per core (default: 0)")
    parser.add_argument("--elements", type=int, default=None, help="beam elements (default: the model's, 100)")
    args = parser.parse_args(argv)
    if args.n < 1:
        parser.error("--n must be at least 1")

    os.makedirs(args.output, exist_ok=True)
    values, rows = grid_rows(args.n)
    t0 = time.perf_counter()
    result = vfbeam.batch(rows, threads=args.threads, elements=args.elements)
    seconds = time.perf_counter() - t0

    ok = [s in SUCCEEDED for s in result["status"]]
    counts = collections.Counter(p for p, good in zip(result["pattern"], ok) if good)
    print(f"rows: {len(rows)}")
    print(f"seconds: {seconds:.3f}")
    print("patterns: " + ", ".join(f"{p} {counts[p]}" for p in PATTERNS if counts[p]))
    failed = len(rows) - sum(ok)
    if failed:
        print(f"not converged: {failed}")

    csv_path = os.path.join(args.output, "pattern_map.csv")
    png_path = os.path.join(args.output, "pattern_map.png")
    write_csv(csv_path, result)
    print(csv_path)
    plot_map(png_path, values, result, args.n)
    print(png_path)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
