"""A small voice atlas: shape and voice over a_lca = a_ia and a_ta at one lung pressure, on a
local Dask cluster, and maps of f0, SPL and the mean (DC) glottal flow with the traced pattern
boundaries drawn over them.

    PYTHONPATH=build/python /usr/bin/python3 examples/voice_atlas.py [OUTPUT_DIR] [--levels N]
        [--lung-pressure PA] [--workers W] [--elements E]

Writes OUTPUT_DIR/voice_atlas.zarr (resumed when it exists with the same settings) and
OUTPUT_DIR/voice_atlas.png; prints the files written. The defaults (11 × 11 points, 800 Pa,
100 elements) take about half a minute on 2 cores.
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import vfbeam.atlas as atlas  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("output", nargs="?", default="voice-atlas")
    p.add_argument("--levels", type=int, default=11, help="values per axis (default 11)")
    p.add_argument("--lung-pressure", type=float, default=800.0, help="lung pressure [Pa] (default 800)")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: the core count)")
    p.add_argument("--elements", type=int, default=100, help="beam elements (default 100)")
    p.add_argument("--resolution", type=float, default=0.02, help="boundary tracing step (default 0.02)")
    args = p.parse_args(argv)
    os.makedirs(args.output, exist_ok=True)
    store = os.path.join(args.output, "voice_atlas.zarr")
    n = args.levels
    grid = f"lca=0:1:{n},ta=0:1:{n},lung_pressure={args.lung_pressure:g}"
    ds = atlas.run(grid=grid, tie="ia=lca", measures="shape,voice", output=store, workers=args.workers,
                   elements=args.elements, resume=os.path.exists(store))
    fig, axes = plt.subplots(2, 2, figsize=(11, 9), constrained_layout=True)
    panels = [("pattern", "glottal pattern at rest"), ("f0_hz", "f0"), ("spl_db", "SPL at the lips"),
              ("flow_mean_m3s", "mean (DC) glottal flow")]
    for ax, (measure, title) in zip(axes.ravel(), panels):
        atlas.plot.slice(ds, x="lca", y="ta", measure=measure, ax=ax, resolution=args.resolution)
        ax.set_title(f"{title} ({measure}), lung pressure {args.lung_pressure:g} Pa", fontsize=10)
    figure = os.path.join(args.output, "voice_atlas.png")
    fig.savefig(figure, dpi=110)
    print(store)
    print(figure)
    return 0


if __name__ == "__main__":
    sys.exit(main())
