"""Atlases of shape and voice over the activation space, on Dask's distributed scheduler.

    >>> import vfbeam.atlas
    >>> ds = vfbeam.atlas.run(grid="lca=0:1:6,ta=0:1:6,lung_pressure=800", tie="ia=lca",
    ...                       measures="shape,voice", output="small.zarr", workers=2)
    >>> ds.f0_hz.sel(lca=0.6, ta=0.2)

Every point of a grid (one dimension per varied input) or of a scrambled Sobol sample (one
``sample`` dimension) is solved with the library's batch calls (``vfbeam.batch`` for the
shape, ``vfbeam.phonate_batch`` for the voice) in tasks of one chunk each, on a LocalCluster of
``workers`` processes with one thread each, or on an existing cluster given by its scheduler's
address. Results go to a Zarr store that ``xarray.open_zarr`` (or ``vfbeam.atlas.open``)
opens as a Dataset; an interrupted or killed run leaves a store that ``resume=True``
completes, recomputing only the chunks not marked done. The command line is
``python3 -m vfbeam.atlas`` (``--help``); the store's format is in docs/atlas.md.
"""

import builtins as _builtins
import json as _json
import logging as _logging
import math as _math
import os as _os
import sys as _sys
import time as _time

import numpy as _np

import vfbeam as _vfbeam
from .. import InvalidInputError
from . import design as _design
from . import measures as _measures
from . import store as _store
from .design import Design, INPUTS
from . import plot  # matplotlib is imported only when a plot is drawn

__all__ = ["run", "open", "plot", "Design", "AtlasInterrupted", "INPUTS", "MODEL_OPTIONS", "PHONATION_OPTIONS"]

#: The model options of an atlas (those of vfbeam.shape and vfbeam.phonate): posture and beam.
MODEL_OPTIONS = _vfbeam._COUPLED_OPTIONS
#: The phonation options of an atlas with voice measures (those of vfbeam.phonate; the noise
#: generator's seed is `noise_seed`, since `seed` seeds the Sobol sample).
PHONATION_OPTIONS = ("posture", "duration", "analysis", "vowel", "tract", "noise", "noise_seed", "distance",
                     "reference_compatible")


#: glibc's trim and mmap thresholds in the local cluster's workers [bytes] (see _connect);
#: workers of an external cluster want them too:
#: MALLOC_TRIM_THRESHOLD_=33554432 MALLOC_MMAP_THRESHOLD_=33554432 dask-worker …
MALLOC_THRESHOLD = 33554432


class AtlasInterrupted(KeyboardInterrupt):
    """Ctrl-C during ``run``: the chunks finished so far are in the store (``path``), marked
    done; ``run(..., resume=True)`` with the same settings completes it. ``done`` and
    ``total`` count chunks."""

    def __init__(self, path, done, total):
        super().__init__(f"atlas interrupted: {done} of {total} chunks done in {path}; resume=True completes it")
        self.path, self.done, self.total = path, done, total


def _parse_measures(measures):
    if isinstance(measures, str):
        names = [m.strip().lower() for m in measures.split(",") if m.strip()]
    else:
        names = [str(m).strip().lower() for m in measures]
    if not names:
        raise InvalidInputError("measures: empty (shape, voice or shape,voice)", "measures")
    for m in names:
        if m not in ("shape", "voice"):
            raise InvalidInputError(f"measures: '{m}' is not shape or voice", "measures")
    return tuple(m for m in ("shape", "voice") if m in names)


def _model_options(model, options):
    """The model's keyword options as plain values a worker can rebuild (a params file is read
    here, so workers on other machines need no access to it)."""
    if model is not None:
        if not isinstance(model, _vfbeam.Model):
            raise InvalidInputError(f"model: must be a vfbeam.Model, got {model!r}", "model")
        if options:
            raise InvalidInputError(f"model: give a Model or model options ({', '.join(sorted(options))}), not both",
                                    "model")
        options = dict(model.options)
    out = {}
    for k, v in options.items():
        if v is None:
            continue
        if k == "params" and isinstance(v, (str, _os.PathLike)):
            try:
                with _builtins.open(_os.fspath(v)) as f:
                    v = _json.load(f)
            except OSError as e:
                raise InvalidInputError(f"params: cannot read {_os.fspath(v)}: {e.strerror}", "params") from None
            except ValueError as e:
                raise InvalidInputError(f"params: {_os.fspath(v)} is not JSON: {e}", "params") from None
        out[k] = v
    return out


def _phonation_options(options):
    out = {}
    for k, v in options.items():
        if v is None:
            continue
        out["seed" if k == "noise_seed" else k] = v
    return out


def _json_plain(v):
    return _json.loads(_json.dumps(v, default=lambda x: x.item() if hasattr(x, "item") else str(x)))


def _differences(stored, given):
    out = []
    for k in sorted(set(stored) | set(given)):
        if stored.get(k) != given.get(k):
            out.append(f"{k}: {_json.dumps(stored.get(k))} in the store, {_json.dumps(given.get(k))} given")
    return out


def _progress_printer(enabled, total_points):
    state = {"last": 0.0, "t0": _time.monotonic()}

    def show(done_points, computed_points, final=False):
        if callable(enabled):
            enabled(done_points, total_points)
            return
        if not enabled:
            return
        now = _time.monotonic()
        if not final and now - state["last"] < 2.0:
            return
        state["last"] = now
        elapsed = now - state["t0"]
        rate = computed_points / elapsed if elapsed > 0 else 0.0
        left = (total_points - done_points) / rate if rate > 0 else float("nan")
        eta = "" if not _math.isfinite(left) else f", about {_duration(left)} left"
        print(f"atlas: {done_points} of {total_points} points ({100.0 * done_points / max(total_points, 1):.1f} %), "
              f"{rate:.1f} points/s{eta if not final else ''}", file=_sys.stderr, flush=True)

    return show


def _duration(s):
    if s < 90:
        return f"{s:.0f} s"
    if s < 5400:
        return f"{s / 60:.0f} min"
    return f"{s / 3600:.1f} h"


def _connect(scheduler, timeout, workers):
    """A Dask client: on the cluster at `scheduler`, or on a new LocalCluster of `workers`
    single-threaded worker processes. Returns (client, cluster or None)."""
    from distributed import Client, LocalCluster
    if scheduler is not None:
        if not isinstance(scheduler, str) or not scheduler.strip():
            raise InvalidInputError(f"scheduler: must be an address such as tcp://HOST:PORT, got {scheduler!r}",
                                    "scheduler")
        try:
            client = Client(scheduler, timeout=f"{timeout}s")
        except (OSError, TimeoutError) as e:
            raise InvalidInputError(f"scheduler: no Dask scheduler answered at {scheduler} within {timeout:g} s "
                                    f"({type(e).__name__})", "scheduler") from None
        except ValueError as e:
            raise InvalidInputError(f"scheduler: {scheduler} is not a scheduler address ({e})", "scheduler") from None
        return client, None
    import dask
    # Dask's nanny starts workers with MALLOC_TRIM_THRESHOLD_=65536. Any explicit trim
    # threshold also stops glibc from raising its mmap threshold, so every buffer of 128 KiB or
    # more is then mapped and unmapped afresh: the phonation runs took 22–34 % longer in such
    # workers (500 runs: 8.27 s with 65536, 7.7 s with 32 MiB alone, 6.16 s without). Both
    # thresholds at 32 MiB (glibc's own ceiling for them) give the speed of a plain process back;
    # environment variables of those names still win.
    with dask.config.set({"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": MALLOC_THRESHOLD,
                          "distributed.nanny.pre-spawn-environ.MALLOC_MMAP_THRESHOLD_": MALLOC_THRESHOLD}):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, silence_logs=_logging.ERROR,
                               dashboard_address=":0")
    return Client(cluster), cluster


def _check_number(name, value, lo, hi, integer=False):
    ok = not isinstance(value, bool) and isinstance(value, (int, float, _np.integer, _np.floating))
    if ok and integer:
        ok = float(value).is_integer()
    if not ok or not lo <= value <= hi:
        kind = "an integer" if integer else "a number"
        raise InvalidInputError(f"{name}: value {value!r} is outside the allowed range [{lo:g}, {hi:g}] ({kind})",
                                name)
    return int(value) if integer else float(value)


def run(grid, *, tie=None, sample=None, seed=None, measures="shape,voice", glottis="beam", output=None,
        scheduler=None, timeout=10.0, workers=None, chunk=None, resume=False, progress=True, model=None,
        command=None, **options):
    """Build (or, with resume=True, complete) the atlas at `output` and return it opened as an
    xarray Dataset.

    grid: 'lca=0:1:11,ia=0:1:11,ct=0:1:6,lung_pressure=400:1600:4' (START:STOP:COUNT, or one
    value) or a dict; inputs lca, ia, pca, ct, ta (-) and lung_pressure (Pa); those not given
    are 0 (800 Pa). tie: 'ia=lca' (IA follows LCA). sample: 'sobol:N' draws N scrambled Sobol
    points in the grid's ranges (seeded by `seed`). measures: 'shape', 'voice' or
    'shape,voice'. glottis: 'beam' or 'triangular' (voice). scheduler: a Dask scheduler's
    address (tcp://HOST:PORT, answering within `timeout` s), else a LocalCluster of `workers`
    processes (default: the core count). chunk: points per task (default 256). progress:
    True (lines on stderr), False, or a callable(done_points, total_points). model: a
    vfbeam.Model whose options to use, or the model options as keywords (MODEL_OPTIONS), and
    the phonation options (PHONATION_OPTIONS). Ctrl-C raises AtlasInterrupted after saving what
    is complete."""
    import xarray as _xr
    from distributed import as_completed

    if output is None:
        raise InvalidInputError("output: missing (the Zarr store to write, e.g. atlas.zarr)", "output")
    output = _os.fspath(output)
    unknown = sorted(set(options) - set(MODEL_OPTIONS) - set(PHONATION_OPTIONS))
    if unknown:
        raise TypeError(f"run() got unexpected keyword argument(s) {', '.join(unknown)}; its model options are "
                        f"{', '.join(MODEL_OPTIONS)} and its phonation options {', '.join(PHONATION_OPTIONS)}")
    measures = _parse_measures(measures)
    if glottis not in ("beam", "triangular"):
        raise InvalidInputError(f"glottis: '{glottis}' is not beam or triangular", "glottis")
    timeout = _check_number("timeout", timeout, 0.1, 3600)
    if workers is not None and scheduler is not None:
        raise InvalidInputError("workers: a cluster given by scheduler has its own workers", "workers")
    workers = _check_number("workers", (_os.cpu_count() or 1) if workers is None else workers, 1, 1024,
                            integer=True)

    exists = _os.path.exists(output)
    if exists and not resume:
        what = "an atlas (resume=True completes it)" if _store.is_atlas(output) else "not an atlas"
        raise InvalidInputError(f"output: {output} exists and is {what}; it is never overwritten", "output")
    if resume and not exists:
        raise InvalidInputError(f"output: {output} does not exist, so there is nothing to resume", "output")
    if resume and not _store.is_atlas(output):
        raise InvalidInputError(f"output: {output} is not an atlas (no {_store.SETTINGS_KEY} attribute); "
                                "it is never overwritten", "output")
    stored = _store.settings_of(output) if resume else None
    if resume and chunk is None:
        chunk = stored["design"]["chunk"]
    if sample is not None and seed is None:
        # A sample is drawn from a recorded seed, so that --resume draws the same points.
        seed = stored["design"]["seed"] if resume else int.from_bytes(_os.urandom(4), "little")

    design = Design(grid, tie=tie, sample=sample, seed=seed, chunk=chunk)
    model_options = _model_options(model, {k: v for k, v in options.items() if k in MODEL_OPTIONS})
    phonation = _phonation_options({k: v for k, v in options.items() if k in PHONATION_OPTIONS})
    if "voice" in measures:
        phonation["glottis"] = glottis
        if model_options.get("coupling", "one-way") != "one-way":
            raise InvalidInputError("coupling: phonation runs use one-way coupling (give measures='shape' for "
                                    "two-way shapes)", "coupling")
        model_options.pop("coupling", None)
    elif phonation:
        raise InvalidInputError(f"{sorted(phonation)[0]}: a phonation option, but measures has no voice", "measures")
    # Every option checked here, by the library, on zero points: bad input fails before any
    # store or cluster exists.
    _vfbeam.batch(_np.zeros((0, 5)), threads=1, **model_options)
    voice_names = ()
    if "voice" in measures:
        checked = _vfbeam.phonate_batch(_np.zeros((0, 5)), lung_pressure=_np.zeros(0), threads=1, **model_options,
                                        **phonation)
        voice_names = _measures.voice_measure_names(checked)
    if "voice" not in measures and "lung_pressure" in design.dims:
        _vfbeam._warn(["lung_pressure varies, but the shape does not depend on it (measures has no voice)"])

    settings = _json_plain({"design": design.settings(), "measures": list(measures), "glottis": glottis,
                            "model": model_options, "phonation": phonation})
    if resume:
        diff = _differences(stored, settings)
        if diff:
            raise InvalidInputError("resume: the store was made with other settings: " + "; ".join(diff), "resume")

    client, cluster = _connect(scheduler, timeout, workers)
    try:
        # Every worker imports the package before the clock starts (and fails here, naming
        # the worker, when it cannot); all must run this version.
        if scheduler is not None:
            try:
                client.wait_for_workers(1, timeout=timeout)
            except TimeoutError:
                raise InvalidInputError(f"scheduler: the cluster at {scheduler} has no worker after {timeout:g} s",
                                        "scheduler") from None
        versions = client.run(_measures.ready)
        other = {w: v for w, v in versions.items() if v != _vfbeam.__version__}
        if other:
            raise InvalidInputError(f"scheduler: workers run another vfbeam version ({other}; this is "
                                    f"{_vfbeam.__version__})", "scheduler")
    except Exception:
        client.close()
        if cluster is not None:
            cluster.close()
        raise
    show = _progress_printer(progress, design.points)
    t0 = _time.monotonic()
    computed_chunks = computed_points = 0
    try:
        if progress is True and getattr(client, "dashboard_link", None):
            print(f"atlas: Dask dashboard at {client.dashboard_link}", file=_sys.stderr, flush=True)
        variables = _measures.variables(measures, voice_names)
        if not resume:
            _store.create(output, design, variables, _attributes(settings, design, command))
        st = _store.Store(output)
        done = st.done()
        pending = [i for i in range(design.n_chunks) if not done[i]]
        done_points = design.points - sum(_block_points(design, i) for i in pending)
        if progress is True:
            print(f"atlas: {design.points} points in {design.n_chunks} chunks of up to "
                  f"{int(_np.prod(design.chunks))}; {len(pending)} to compute on "
                  f"{len(client.scheduler_info()['workers'])} workers", file=_sys.stderr, flush=True)
        job = {"measures": measures, "model": model_options, "phonation": phonation, "voice_names": voice_names}
        futures = {}
        for i in pending:
            inputs, _ = design.inputs(i)
            futures[client.submit(_measures.solve_points, job, inputs, pure=False, key=f"vfbeam-atlas-{i}-{_os.getpid()}-{t0}")] = i
        try:
            for future in as_completed(list(futures)):
                i = futures[future]
                values = future.result()
                region = design.region(i)
                st.write(region, tuple(r.stop - r.start for r in region), values)
                st.mark(i)
                computed_chunks += 1
                n = _block_points(design, i)
                computed_points += n
                done_points += n
                show(done_points, computed_points)
        except KeyboardInterrupt:
            client.cancel(list(futures))
            total_done = int(st.done().sum())
            st.finish({"complete": 0, "chunks_done": total_done})
            raise AtlasInterrupted(output, total_done, design.n_chunks) from None
        seconds = _time.monotonic() - t0
        show(done_points, computed_points, final=True)
        failed = _failed_points(st, measures)
        st.finish({"complete": 1, "chunks_done": design.n_chunks, "points_failed": failed,
                   "last_run_chunks_computed": computed_chunks, "last_run_points_computed": computed_points,
                   "last_run_seconds": seconds, "last_run_workers": len(client.scheduler_info()["workers"])})
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return _xr.open_zarr(output)


def _block_points(design, i):
    return int(_np.prod([r.stop - r.start for r in design.region(i)]))


def _failed_points(st, measures):
    g = st.group
    bad = 0
    if "shape" in measures:
        s = g["shape_status"][...]
        bad += int(_np.sum(~_np.isin(s, [0, 1, 8])))
    if "voice" in measures:
        bad += int(_np.sum(g["voice_status"][...] != 0))
    return bad


def _attributes(settings, design, command):
    a = {_store.SETTINGS_KEY: _json.dumps(settings, sort_keys=True),
         "vfbeam_version": _vfbeam.__version__,
         "command": command if isinstance(command, str) else "vfbeam.atlas.run(" + _json.dumps(settings) + ")",
         "title": "vfbeam atlas of prephonatory shape and voice",
         "grid": _design.grid_text(design.grid),
         "sample": "" if design.sample is None else f"sobol:{design.sample[1]} seed {design.seed}",
         "tied": ",".join(f"{t}={s}" for t, s in design.tie.items()),
         "pattern_codes": _json.dumps(_measures.PATTERN_CODES),
         "shape_status_codes": _json.dumps(_measures.SHAPE_STATUS_CODES),
         "voice_status_codes": _json.dumps(_measures.VOICE_STATUS_CODES),
         "not_computed_code": _measures.NOT_COMPUTED,
         "complete": 0, "chunks": design.n_chunks}
    return a


def open(path):
    """The atlas at `path` as an xarray Dataset (InvalidInputError naming `path` when it is not
    an atlas)."""
    import xarray as _xr
    path = _os.fspath(path)
    if not _os.path.exists(path):
        raise InvalidInputError(f"path: {path} does not exist", "path")
    if not _store.is_atlas(path):
        raise InvalidInputError(f"path: {path} is not a vfbeam atlas", "path")
    return _xr.open_zarr(path)
