"""The points of an atlas: a grid (one dimension per varied input) or a scrambled Sobol sample
(one ``sample`` dimension), cut into chunks that line up with the store's chunks.

Inputs are the five activations (-) and the lung pressure (Pa), named as in ``vfbeam
phonate``: lca, ia, pca, ct, ta, lung_pressure. An input the grid does not name is 0 (a
muscle) or 800 Pa (the lung pressure, phonate's default)."""

import math as _math
import re as _re
import warnings as _warnings

import numpy as _np

from .. import InvalidInputError, MUSCLES

#: Every input of an atlas point, in the order of the store's dimensions.
INPUTS = MUSCLES + ("lung_pressure",)
#: The allowed range of each input (activations [-], lung pressure [Pa], as vfbeam phonate).
INPUT_RANGES = {**{m: (0.0, 1.0) for m in MUSCLES}, "lung_pressure": (0.0, 20000.0)}
#: The value of an input the grid does not name.
DEFAULTS = {**{m: 0.0 for m in MUSCLES}, "lung_pressure": 800.0}
#: Points per chunk (one task) unless the caller says otherwise.
DEFAULT_CHUNK = 256


def _number(text, key, what):
    try:
        v = float(text)
    except ValueError:
        raise InvalidInputError(f"grid: {key}={what}: '{text}' is not a number", "grid") from None
    if not _math.isfinite(v):
        raise InvalidInputError(f"grid: {key}={what}: '{text}' is not finite", "grid")
    return v


def parse_grid(grid):
    """{input: (start, stop, count)} from 'lca=0:1:11,pca=0,...' (spaces and upper case
    accepted) or from a dict {input: value | (start, stop, count) | [values…]}. A single value
    is (v, v, 1). Keys must be inputs; counts ≥ 1; start ≤ stop; values within the ranges of
    INPUT_RANGES. Errors name `grid`."""
    if grid is None:
        raise InvalidInputError("grid: missing (e.g. 'lca=0:1:11,ta=0:1:11')", "grid")
    items = []
    if isinstance(grid, str):
        for part in grid.split(","):
            part = part.strip()
            if not part:
                continue
            if "=" not in part:
                raise InvalidInputError(f"grid: '{part}' is not KEY=START:STOP:COUNT or KEY=VALUE", "grid")
            key, spec = (s.strip() for s in part.split("=", 1))
            items.append((key, spec))
    elif isinstance(grid, dict):
        items = list(grid.items())
    else:
        raise InvalidInputError(f"grid: must be a string or a dict, got {grid!r}", "grid")
    out = {}
    for key, spec in items:
        k = str(key).strip().lower()
        if k.startswith("a_") and k[2:] in MUSCLES:
            k = k[2:]
        if k not in INPUTS:
            raise InvalidInputError(f"grid: unknown input '{key}'; the inputs are {', '.join(INPUTS)}", "grid")
        if k in out:
            raise InvalidInputError(f"grid: '{k}' given twice", "grid")
        if isinstance(spec, str):
            fields = [f.strip() for f in spec.split(":")]
            if len(fields) == 1:
                if not fields[0]:
                    raise InvalidInputError(f"grid: {k}= is an empty range", "grid")
                v = _number(fields[0], k, spec)
                start, stop, count = v, v, 1
            elif len(fields) in (2, 3):
                start = _number(fields[0], k, spec)
                stop = _number(fields[1], k, spec)
                if len(fields) == 3:
                    try:
                        count = int(fields[2])
                    except ValueError:
                        raise InvalidInputError(f"grid: {k}={spec}: count '{fields[2]}' is not an integer",
                                                "grid") from None
                else:
                    count = 2 if stop > start else 1
            else:
                raise InvalidInputError(f"grid: {k}={spec} is not START:STOP:COUNT", "grid")
        elif isinstance(spec, (tuple, list)) and len(spec) == 3 and not isinstance(spec[2], float):
            start, stop, count = float(spec[0]), float(spec[1]), int(spec[2])
        elif isinstance(spec, (int, float, _np.integer, _np.floating)) and not isinstance(spec, bool):
            start = stop = float(spec)
            count = 1
        else:
            raise InvalidInputError(f"grid: {k}: {spec!r} is not a value or (start, stop, count)", "grid")
        if count < 1:
            raise InvalidInputError(f"grid: {k}: an empty range (count {count}; at least 1)", "grid")
        if stop < start:
            raise InvalidInputError(f"grid: {k}: an empty range (stop {stop:g} below start {start:g})", "grid")
        if count == 1 and stop != start:
            raise InvalidInputError(f"grid: {k}: {start:g}:{stop:g} with count 1 (give a count ≥ 2 or one value)",
                                    "grid")
        if count > 100000:
            raise InvalidInputError(f"grid: {k}: count {count} is outside the allowed range [1, 100000]", "grid")
        lo, hi = INPUT_RANGES[k]
        for v in (start, stop):
            if not lo <= v <= hi:
                unit = " Pa" if k == "lung_pressure" else ""
                raise InvalidInputError(f"grid: {k}: value {v:g}{unit} is outside the allowed range [{lo:g}, {hi:g}]",
                                        "grid")
        out[k] = (start, stop, count)
    if not out:
        raise InvalidInputError("grid: names no input (e.g. 'lca=0:1:11,ta=0:1:11')", "grid")
    return out


def parse_tie(tie):
    """{tied muscle: muscle it follows} from 'ia=lca[,…]' or a dict. Errors name `tie`."""
    if tie is None or tie == "" or tie == {}:
        return {}
    if isinstance(tie, str):
        pairs = []
        for part in tie.split(","):
            part = part.strip()
            if not part:
                continue
            if "=" not in part:
                raise InvalidInputError(f"tie: '{part}' is not MUSCLE=MUSCLE (e.g. ia=lca)", "tie")
            pairs.append(tuple(s.strip().lower() for s in part.split("=", 1)))
    elif isinstance(tie, dict):
        pairs = [(str(k).strip().lower(), str(v).strip().lower()) for k, v in tie.items()]
    else:
        raise InvalidInputError(f"tie: must be a string or a dict, got {tie!r}", "tie")
    out = {}
    for target, source in pairs:
        for m in (target, source):
            if m not in MUSCLES:
                raise InvalidInputError(f"tie: unknown muscle '{m}'; the muscles are {', '.join(MUSCLES)}", "tie")
        if target == source:
            raise InvalidInputError(f"tie: {target}={source} ties a muscle to itself", "tie")
        out[target] = source
    for target, source in out.items():
        if source in out:
            raise InvalidInputError(f"tie: {target}={source}, but {source} is itself tied; tie to a free muscle",
                                    "tie")
    return out


def parse_sample(sample):
    """None or ('sobol', N) from 'sobol:N'. Errors name `sample`."""
    if sample is None or sample == "":
        return None
    if isinstance(sample, tuple) and len(sample) == 2:
        kind, n = sample
    else:
        m = _re.fullmatch(r"\s*([A-Za-z]+)\s*:\s*([0-9]+)\s*", str(sample))
        if not m:
            raise InvalidInputError(f"sample: '{sample}' is not sobol:N", "sample")
        kind, n = m.group(1).lower(), int(m.group(2))
    if kind != "sobol":
        raise InvalidInputError(f"sample: '{kind}' is not a known design (sobol)", "sample")
    if not 1 <= int(n) <= 10**8:
        raise InvalidInputError(f"sample: N = {n} is outside the allowed range [1, 1e8]", "sample")
    return ("sobol", int(n))


class Design:
    """The atlas's points. Grid: `dims` are the varied inputs in INPUTS order, `coords` their
    values; sample: one dimension `sample`, `coords` holding each input's value per point.
    `fixed` holds the inputs that do not vary, `tie` the tied muscles; `chunks` is the chunk
    shape (store and tasks alike)."""

    def __init__(self, grid, tie=None, sample=None, seed=None, chunk=None):
        self.grid = parse_grid(grid)
        self.tie = parse_tie(tie)
        self.sample = parse_sample(sample)
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, (int, _np.integer)) or seed < 0:
                raise InvalidInputError(f"seed: must be an integer ≥ 0, got {seed!r}", "seed")
            if self.sample is None:
                raise InvalidInputError("seed: applies to a sample (give sample='sobol:N')", "seed")
        self.seed = None if seed is None else int(seed)
        for target, source in self.tie.items():
            if target in self.grid:
                raise InvalidInputError(f"tie: {target} follows {source}, so the grid must not give it ({target}=…)",
                                        "tie")
            if source not in self.grid:
                raise InvalidInputError(f"tie: {target} follows {source}, which the grid does not name", "tie")
        varied = [k for k in INPUTS if k in self.grid and self.grid[k][2] > 1]
        self.fixed = {k: (self.grid[k][0] if k in self.grid else DEFAULTS[k])
                      for k in INPUTS if k not in varied and k not in self.tie}
        if chunk is not None and (isinstance(chunk, bool) or not isinstance(chunk, (int, _np.integer))
                                  or not 1 <= chunk <= 10**7):
            raise InvalidInputError(f"chunk: value {chunk!r} is outside the allowed range [1, 10000000] (points)",
                                    "chunk")
        self.chunk = int(chunk) if chunk is not None else DEFAULT_CHUNK
        if self.sample is None:
            self.dims = tuple(varied)
            self.coords = {k: _np.linspace(*self.grid[k][:2], self.grid[k][2]) for k in self.dims}
            self.shape = tuple(len(self.coords[k]) for k in self.dims)
            self.chunks = _chunk_shape(self.shape, self.chunk)
        else:
            ranged = [k for k in INPUTS if k in self.grid and self.grid[k][1] > self.grid[k][0]]
            if not ranged:
                raise InvalidInputError("sample: the grid gives no range to sample (e.g. lca=0:1)", "sample")
            n = self.sample[1]
            from scipy.stats import qmc
            with _warnings.catch_warnings():
                _warnings.simplefilter("ignore", UserWarning)  # N not a power of two: balance is not promised
                u = qmc.Sobol(d=len(ranged), scramble=True, seed=self.seed).random(n)
            lo = _np.array([self.grid[k][0] for k in ranged])
            hi = _np.array([self.grid[k][1] for k in ranged])
            x = lo + u * (hi - lo)
            self.dims = ("sample",)
            self.coords = {k: x[:, j].copy() for j, k in enumerate(ranged)}
            self.fixed = {k: v for k, v in self.fixed.items() if k not in self.coords}
            self.shape = (n,)
            self.chunks = (min(n, self.chunk),)
        self.chunk_counts = tuple(-(-s // c) for s, c in zip(self.shape, self.chunks))
        self.points = int(_np.prod(self.shape)) if self.shape else 1

    @property
    def sampled(self):
        return self.sample is not None

    @property
    def n_chunks(self):
        return int(_np.prod(self.chunk_counts)) if self.chunk_counts else 1

    def region(self, index):
        """The slices of chunk `index` (row-major over the chunk grid)."""
        ids = _np.unravel_index(index, self.chunk_counts) if self.chunk_counts else ()
        return tuple(slice(i * c, min((i + 1) * c, s)) for i, c, s in zip(ids, self.chunks, self.shape))

    def inputs(self, index):
        """Every input's value at each point of chunk `index`, flattened row-major: a dict of
        1-D float arrays keyed by INPUTS, and the block's shape."""
        region = self.region(index)
        block = tuple(r.stop - r.start for r in region)
        n = int(_np.prod(block)) if block else 1
        values = {}
        if self.sampled:
            for k, v in self.coords.items():
                values[k] = v[region[0]].astype(float)
        else:
            axes = [self.coords[k][r] for k, r in zip(self.dims, region)]
            mesh = _np.meshgrid(*axes, indexing="ij") if axes else []
            for k, m in zip(self.dims, mesh):
                values[k] = m.ravel().astype(float)
        for k, v in self.fixed.items():
            values[k] = _np.full(n, float(v))
        for target, source in self.tie.items():
            values[target] = values[source].copy()
        return {k: values[k] for k in INPUTS}, block

    def settings(self):
        """The design as plain JSON values (what a resumed run must match)."""
        return {"grid": {k: list(v) for k, v in sorted(self.grid.items())},
                "tie": dict(sorted(self.tie.items())),
                "sample": None if self.sample is None else f"{self.sample[0]}:{self.sample[1]}",
                "seed": self.seed, "chunk": self.chunk}


def _chunk_shape(shape, points):
    """Chunks of about `points` points: whole trailing dimensions while they fit, the next one
    cut to fit, and 1 along the leading ones."""
    chunks = [1] * len(shape)
    room = max(1, points)
    for d in range(len(shape) - 1, -1, -1):
        if shape[d] <= room:
            chunks[d] = shape[d]
            room //= shape[d]
        else:
            chunks[d] = max(1, room)
            room = 1
    return tuple(chunks)


def grid_text(grid):
    """The grid as 'key=start:stop:count,…' (for messages)."""
    return ",".join(f"{k}={a:g}" if n == 1 else f"{k}={a:g}:{b:g}:{n}" for k, (a, b, n) in grid.items())

