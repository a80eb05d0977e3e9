"""python3 -m vfbeam.atlas — build an atlas of shape and voice on Dask (see vfbeam.atlas.run).

Parses the options, calls vfbeam.atlas.run and prints a JSON summary on stdout; progress on
stderr. Exit 0 when every point solved, 1 when some did not (their status is in the store),
2 for bad input (nothing written), 130 after Ctrl-C (the store resumable with --resume)."""

import argparse
import json
import shlex
import sys

import numpy as np


def _parser():
    p = argparse.ArgumentParser(
        prog="python3 -m vfbeam.atlas",
        description="Shape and voice over the activation space, on a Dask cluster, into a Zarr store.")
    p.add_argument("--grid", required=True,
                   help="inputs and their values: KEY=START:STOP:COUNT or KEY=VALUE, comma-separated; keys "
                        "lca, ia, pca, ct, ta (-) and lung_pressure (Pa); inputs not given are 0 (800 Pa)")
    p.add_argument("--tie", help="tied muscles, e.g. ia=lca (IA follows LCA; one dimension, lca)")
    p.add_argument("--sample", help="sobol:N — N scrambled Sobol points inside the grid's ranges")
    p.add_argument("--seed", type=int, help="the Sobol sample's seed (integer ≥ 0)")
    p.add_argument("--measures", default="shape,voice", help="shape, voice or shape,voice (default shape,voice)")
    p.add_argument("--glottis", default="beam", help="beam or triangular: the glottis of the voice (default beam)")
    p.add_argument("-o", "--output", required=True, help="the Zarr store to write (ATLAS.zarr); never overwritten")
    p.add_argument("--scheduler", help="a Dask scheduler's address, tcp://HOST:PORT (default: a local cluster)")
    p.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for --scheduler (default 10)")
    p.add_argument("--workers", type=int, help="local worker processes of one thread (default: the core count)")
    p.add_argument("--chunk", type=int, help="points per task and per store chunk (default 256)")
    p.add_argument("--resume", action="store_true", help="complete the atlas at --output made with the same settings")
    p.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    m = p.add_argument_group("model options (as for vfbeam shape and vfbeam phonate)")
    m.add_argument("--set", help="posture parameter set")
    m.add_argument("--params", help="a parameter file (JSON; read here, so workers need not see it)")
    m.add_argument("--elements", type=int, help="beam elements (voice: 10 … 2000)")
    m.add_argument("--anterior", help="full or simplified anterior condition")
    m.add_argument("--closure-threshold", type=float, help="closure threshold [m], in [0, 1e-3]")
    m.add_argument("--theta0", help="the beam's rest half-angle [rad], or posture")
    m.add_argument("--beam-theory", help="euler-bernoulli or timoshenko")
    m.add_argument("--foundation", type=float, help="elastic foundation stiffness [N/m²]")
    m.add_argument("--posterior-spring", type=float, help="posterior rotational spring [N·m/rad]")
    m.add_argument("--poisson", type=float, help="Poisson ratio (Timoshenko)")
    m.add_argument("--shear-correction", type=float, help="shear correction factor (Timoshenko)")
    m.add_argument("--collision", help="posture collision model")
    m.add_argument("--collision-search", help="posture collision search")
    m.add_argument("--coupling", help="one-way or two-way (shape only)")
    m.add_argument("--max-newton-iterations", type=int, help="beam Newton iterations")
    m.add_argument("--tolerance", type=float, help="beam Newton tolerance")
    v = p.add_argument_group("phonation options (as for vfbeam phonate; with --measures voice)")
    v.add_argument("--posture", help="static or transient")
    v.add_argument("--duration", type=float, help="simulated time [s]")
    v.add_argument("--analysis", type=float, help="analysed tail [s]")
    v.add_argument("--vowel", help="vocal-tract vowel (i, I, e, E, AE, V, A, O, o, U, u, uniform)")
    v.add_argument("--tract", help="a vocal-tract CSV (column area_m2; every worker must be able to read it)")
    v.add_argument("--noise", help="aspiration noise: on or off")
    v.add_argument("--noise-seed", type=int, help="the aspiration noise's seed")
    v.add_argument("--distance", type=float, help="microphone distance for spl_db [m]")
    v.add_argument("--reference-compatible", action="store_true", default=None,
                   help="reproduce the original code's arithmetic")
    return p


_RUN_ARGUMENTS = ("grid", "tie", "sample", "seed", "measures", "glottis", "output", "scheduler", "timeout", "workers",
                  "chunk", "resume")


def _flag(name):
    return "--" + name.replace("_", "-")


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    args = _parser().parse_args(argv)
    import vfbeam
    import vfbeam.atlas as atlas
    given = {k: v for k, v in vars(args).items() if v is not None and k != "quiet"}
    run_args = {k: given.pop(k) for k in _RUN_ARGUMENTS if k in given}
    if "theta0" in given and given["theta0"] != "posture":
        try:
            given["theta0"] = float(given["theta0"])
        except ValueError:
            pass  # the library names it
    command = "python3 -m vfbeam.atlas " + " ".join(shlex.quote(a) for a in argv)
    try:
        ds = atlas.run(**run_args, progress=not args.quiet, command=command, **given)
    except vfbeam.InvalidInputError as e:
        text = str(e)
        name = e.argument
        if text.startswith(name + ":"):
            text = _flag(name) + text[len(name):]
        print(f"vfbeam.atlas: error: {text}", file=sys.stderr)
        return 2
    except atlas.AtlasInterrupted as e:
        print(f"vfbeam.atlas: interrupted: {e.done} of {e.total} chunks done in {e.path}; "
              "run again with --resume to complete it", file=sys.stderr)
        return 130
    a = ds.attrs
    summary = {"output": args.output, "points": int(np.prod([ds.sizes[d] for d in ds.dims if d != "chunk"])),
               "dims": {d: int(n) for d, n in ds.sizes.items() if d != "chunk"},
               "variables": sorted(k for k in ds.data_vars if k != "chunk_done"),
               "chunks": int(a["chunks"]), "chunks_computed": int(a["last_run_chunks_computed"]),
               "chunks_already_done": int(a["chunks"]) - int(a["last_run_chunks_computed"]),
               "points_computed": int(a["last_run_points_computed"]), "points_failed": int(a["points_failed"]),
               "workers": int(a["last_run_workers"]), "seconds": float(a["last_run_seconds"]),
               "points_per_second": (float(a["last_run_points_computed"]) / float(a["last_run_seconds"])
                                     if float(a["last_run_seconds"]) > 0 else None),
               "vfbeam_version": a["vfbeam_version"]}
    print(json.dumps(summary, indent=2))
    return 1 if summary["points_failed"] else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:
        sys.exit(130)
