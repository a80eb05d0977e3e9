#!/usr/bin/env python3
"""The Python package's call overhead against the same work called from C++, in one run.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--repeat 300] [--rows 10000]
                                                                     [--rounds 5] [--threads 0]

Two cases, each timed in several interleaved rounds (C++ then Python, alternating which goes
first), because a shared machine is noisy:

- shape: ``repeat`` calls of ``vfbeam.shape(...)`` in a Python loop against
  ``vfbeam._vfbeam.time_shape(a, repeat)``: the same ``repeat`` point solves in C++ (model
  construction, solve and JSON summary each time), same activations, default settings.
- batch: ``vfbeam.batch(rows, threads)`` of ``rows`` activation vectors against
  ``vfbeam._vfbeam.time_batch(rows, threads)``: the C++ batch and its result table on the same
  rows with the same thread count.

The overhead is (Python - C++) / C++, computed from the fastest round of each side (the least
disturbed) and, for comparison, from the medians. Targets: 10 % for shape, 5 % for batch.
Exit code 0 always (this measures, it does not gate).
"""

import argparse
import os
import statistics
import sys
import time

import numpy as np

import vfbeam
from vfbeam import _vfbeam

SHAPE_TARGET = 10.0  # %
BATCH_TARGET = 5.0  # %


def time_python_shape(a, repeat):
    lca, ia, pca, ct, ta = a
    shape = vfbeam.shape
    t0 = time.perf_counter()
    for _ in range(repeat):
        s = shape(lca, ia, pca, ct, ta)
    seconds = time.perf_counter() - t0
    if not s.succeeded:
        raise RuntimeError(f"vfbeam.shape{tuple(a)}: {s.status}")
    return seconds


def time_python_batch(rows, threads):
    t0 = time.perf_counter()
    result = vfbeam.batch(rows, threads=threads)
    seconds = time.perf_counter() - t0
    if len(result["row"]) != len(rows):
        raise RuntimeError("vfbeam.batch returned a wrong number of rows")
    return seconds


def interleaved(rounds, cpp, python):
    """Seconds of each side in `rounds` rounds, alternating which side runs first."""
    c, p = [], []
    for k in range(rounds):
        if k % 2 == 0:
            c.append(cpp())
            p.append(python())
        else:
            p.append(python())
            c.append(cpp())
    if any(t < 0 for t in c):
        raise RuntimeError("the C++ timing reported a failure (-1)")
    return c, p


def overhead(cpp, python):
    return 100.0 * (python - cpp) / cpp


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=300, help="point solves per shape round (default: 300)")
    parser.add_argument("--rows", type=int, default=10000, help="rows of the batch (default: 10000)")
    parser.add_argument("--rounds", type=int, default=5, help="interleaved rounds per case (default: 5)")
    parser.add_argument("--threads", type=int, default=0, help="batch threads, 0 = one per core (default: 0)")
    parser.add_argument("--activations", type=float, nargs=5, default=(0.6, 0.6, 0.0, 0.0, 0.1),
                        metavar=("LCA", "IA", "PCA", "CT", "TA"),
                        help="the shape case's activations (default: 0.6 0.6 0 0 0.1)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the batch's random rows (default: 1)")
    args = parser.parse_args(argv)
    if min(args.repeat, args.rows, args.rounds) < 1:
        parser.error("--repeat, --rows and --rounds must be at least 1")

    a = tuple(float(v) for v in args.activations)
    rows = np.ascontiguousarray(np.random.default_rng(args.seed).uniform(0.0, 1.0, (args.rows, 5)))

    # Warm-up: loads everything and faults the pages in (the batch's just before its rounds).
    _vfbeam.time_shape(a, 20)
    time_python_shape(a, 20)

    print(f"vfbeam {vfbeam.__version__}, Python {sys.version.split()[0]}, {os.cpu_count()} cores, "
          f"{args.rounds} interleaved rounds per case", flush=True)
    shape_c, shape_p = interleaved(args.rounds, lambda: _vfbeam.time_shape(a, args.repeat),
                                   lambda: time_python_shape(a, args.repeat))
    print(f"shape rounds (s)  C++: {' '.join(f'{t:.4f}' for t in shape_c)}", flush=True)
    print(f"                  Py : {' '.join(f'{t:.4f}' for t in shape_p)}", flush=True)
    vfbeam.batch(rows[: min(200, len(rows))], threads=args.threads)
    batch_c, batch_p = interleaved(args.rounds, lambda: _vfbeam.time_batch(rows, args.threads),
                                   lambda: time_python_batch(rows, args.threads))
    print(f"batch rounds (s)  C++: {' '.join(f'{t:.4f}' for t in batch_c)}", flush=True)
    print(f"                  Py : {' '.join(f'{t:.4f}' for t in batch_p)}", flush=True)

    cases = [
        (f"shape x {args.repeat} {a}", shape_c, shape_p, SHAPE_TARGET),
        (f"batch {args.rows} rows, threads {args.threads}", batch_c, batch_p, BATCH_TARGET),
    ]
    print()
    header = ("case", "C++ s (min)", "Python s (min)", "overhead % (min)", "overhead % (median)", "target", "")
    table = [header]
    for name, c, p, target in cases:
        o_min = overhead(min(c), min(p))
        o_med = overhead(statistics.median(c), statistics.median(p))
        verdict = "ok" if o_min <= target else "OVER"
        table.append((name, f"{min(c):.4f}", f"{min(p):.4f}", f"{o_min:+.1f}", f"{o_med:+.1f}", f"<= {target:g} %",
                      verdict))
    widths = [max(len(r[k]) for r in table) for k in range(len(header))]
    for i, r in enumerate(table):
        print("| " + " | ".join(v.ljust(w) for v, w in zip(r, widths)) + " |")
        if i == 0:
            print("|" + "|".join("-" * (w + 2) for w in widths) + "|")
    per_call = min(shape_p) / args.repeat - min(shape_c) / args.repeat
    print(f"\nPython cost per shape call: {1e6 * per_call:+.1f} us over {1e6 * min(shape_c) / args.repeat:.1f} us of C++; "
          f"per batch row: {1e6 * (min(batch_p) - min(batch_c)) / args.rows:+.2f} us")
    return 0


if __name__ == "__main__":
    sys.exit(main())
