"""The atlas's scaling and overhead on Dask, on one grid of phonation points.

    PYTHONPATH=build/python /usr/bin/python3 bench/atlas_bench.py [--grid G] [--elements E] [--chunk K]

Measured in one run, on the same points (default: 2000 points, a_lca = a_ia × a_ta × a_ct ×
lung pressure, beam glottis, 0.5 s runs, voice measures only):
  * baseline: ``vfbeam.phonate_batch(points, threads=1)``, one call;
  * the atlas on a LocalCluster of 1 worker process (one thread), and of 2;
each the wall-clock time of the computation (``last_run_seconds``: from the first task
submitted to the last chunk written; the cluster's start-up is reported apart). Prints a JSON
summary: seconds per point of each, the speed-up of 2 workers over 1 (target ≥ 1.8) and the
atlas's overhead per point over the batch call (1 worker against the baseline; target ≤ 5 %).
The atlases are checked equal to the baseline to the last bit.
"""

import argparse
import json
import os
import shutil
import sys
import tempfile
import time

import numpy as np

import vfbeam
import vfbeam.atlas as atlas


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grid", default="lca=0:1:10,ta=0:1:10,ct=0:0.5:5,lung_pressure=800:1400:4")
    p.add_argument("--tie", default="ia=lca")
    p.add_argument("--elements", type=int, default=100)
    p.add_argument("--chunk", type=int, default=256)
    args = p.parse_args()
    options = dict(elements=args.elements)
    design = atlas.Design(args.grid, tie=args.tie, chunk=10**7)
    inputs, _ = design.inputs(0)
    acts = np.column_stack([inputs[m] for m in vfbeam.MUSCLES])
    n = len(acts)
    print(f"atlas_bench: {n} phonation points, {args.elements} elements", file=sys.stderr)

    t0 = time.monotonic()
    ref = vfbeam.phonate_batch(acts, lung_pressure=inputs["lung_pressure"], threads=1, **options)
    baseline = time.monotonic() - t0
    print(f"atlas_bench: phonate_batch, 1 thread: {baseline:.2f} s", file=sys.stderr)

    tmp = tempfile.mkdtemp(prefix="atlas-bench-")
    runs = {}
    try:
        for workers in (1, 2):
            t0 = time.monotonic()
            ds = atlas.run(grid=args.grid, tie=args.tie, measures="voice", output=os.path.join(tmp, f"w{workers}.zarr"),
                           workers=workers, chunk=args.chunk, progress=False, **options)
            total = time.monotonic() - t0
            compute = float(ds.attrs["last_run_seconds"])
            for k in ("f0_hz", "spl_db", "flow_mean_m3s", "mfdr_m3s2"):
                if not np.array_equal(ds[k].values.ravel(), ref[k], equal_nan=True):
                    raise SystemExit(f"atlas_bench: {k} of the {workers}-worker atlas differs from phonate_batch")
            runs[workers] = {"seconds": compute, "seconds_with_startup": total, "seconds_per_point": compute / n}
            print(f"atlas_bench: atlas, {workers} worker(s): {compute:.2f} s ({total:.2f} s with the cluster's start-up)",
                  file=sys.stderr)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    summary = {"points": n, "elements": args.elements, "chunk": args.chunk, "cores": os.cpu_count(),
               "batch_seconds_per_point": baseline / n,
               "atlas": {str(k): v for k, v in runs.items()},
               "speedup_2_over_1": runs[1]["seconds"] / runs[2]["seconds"],
               "overhead_1_worker": runs[1]["seconds"] / baseline - 1.0,
               "points_per_second_2_workers": n / runs[2]["seconds"]}
    summary["hours_for_1e6_points_per_core"] = 1e6 * runs[1]["seconds_per_point"] / 3600
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
