"""vfbeam: prephonatory glottal shapes from a composite vocal-fold beam model.

The same solver as the ``vfbeam`` command line, from Python: every function takes the
command's options as keyword arguments (the flag's name in snake_case: ``--closure-threshold``
is ``closure_threshold``), SI units and radians throughout, and returns numpy arrays.

    >>> import vfbeam
    >>> s = vfbeam.shape(lca=0.6, ia=0.6, ta=0.1)
    >>> s.status, s.beam.pattern
    ('converged', 'hourglass')

Functions: beam, posture, shape, sweep, batch, params. Plots: vfbeam.plot (matplotlib).
Bad input raises ValueError (InvalidInputError) naming the argument; a solve that does not
converge returns its status, and raises NotConvergedError only with check=True.
"""

import json as _json
import os as _os

import numpy as _np

from . import _vfbeam

__version__ = _vfbeam.__version__
__all__ = ["beam", "posture", "shape", "sweep", "batch", "params", "BeamResult", "PostureResult", "Shape",
           "Branch", "InvalidInputError", "NotConvergedError", "SolverError", "MUSCLES", "max_elements"]

#: The muscles in the order of every activation vector.
MUSCLES = ("lca", "ia", "pca", "ct", "ta")
#: The finest beam mesh accepted (elements).
max_elements = _vfbeam.max_elements

#: Statuses of a usable solution (every other status is a failure).
_SUCCEEDED = ("converged", "precision_limited", "sliding_equilibrium")


class InvalidInputError(ValueError):
    """Bad input; ``argument`` names the keyword argument (or parameter-file key)."""

    def __init__(self, message, argument):
        super().__init__(message)
        self.argument = argument


class NotConvergedError(RuntimeError):
    """A solve that did not converge, raised with check=True; ``result`` holds what it gave."""

    def __init__(self, message, result):
        super().__init__(message)
        self.result = result


SolverError = _vfbeam.SolverFailure

# Library field names -> keyword arguments, where they differ.
_ARGUMENT_OF_FIELD = {
    "a_lca": "lca", "a_ia": "ia", "a_pca": "pca", "a_ct": "ct", "a_ta": "ta",
    "relative_residual_tol": "tolerance", "fs_hz": "fs", "duration_s": "duration",
    "trajectory_interval_s": "trajectory_interval", "theta0_rad": "theta0",
    "theta_g": "theta_g", "max_step": "max_step",
}


def _call(function, *args, command=None):
    """Calls the C++ module, turning its InvalidInput into InvalidInputError named by argument."""
    try:
        return function(*args)
    except _vfbeam.InvalidInput as e:
        field = getattr(e, "field", "")
        argument = _ARGUMENT_OF_FIELD.get(field, field)
        if command == "beam" and field == "a_ta":
            argument = "a_ta"
        message = str(e)
        if field and message.startswith(field):
            message = argument + message[len(field):]
        raise InvalidInputError(message, argument) from None


# ---- options ---------------------------------------------------------------------------

_POSTURE_OPTIONS = ("set", "collision", "collision_search", "params")
_BEAM_OPTIONS = ("elements", "anterior", "closure_threshold", "params", "theta0", "set",
                 "max_newton_iterations", "tolerance")
_COUPLED_OPTIONS = ("set", "collision", "collision_search", "params", "elements", "anterior",
                    "closure_threshold", "theta0")


def _number(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.integer, _np.floating)):
        raise InvalidInputError(f"{name}: must be a number, got {value!r}", name)
    return float(value)


def _integer(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, _np.integer)):
        if isinstance(value, (float, _np.floating)) and float(value).is_integer():
            return int(value)
        raise InvalidInputError(f"{name}: must be an integer, got {value!r}", name)
    return int(value)


def _text(name, value):
    if not isinstance(value, str):
        raise InvalidInputError(f"{name}: must be a string, got {value!r}", name)
    return value


def _options(function, allowed, given):
    """The C++ module's options dict from keyword arguments (TypeError for unknown ones)."""
    unknown = sorted(set(given) - set(allowed))
    if unknown:
        raise TypeError(f"{function}() got unexpected keyword argument(s) {', '.join(unknown)}; "
                        f"its options are {', '.join(sorted(allowed))}")
    o = {}
    for key, value in given.items():
        if value is None:
            continue
        if key == "params":
            if isinstance(value, dict):
                o["params_json"] = _json.dumps(value)
            elif isinstance(value, (str, _os.PathLike)):
                o["params_path"] = _os.fspath(value)
            else:
                raise InvalidInputError(f"params: must be a dict or a file path, got {value!r}", "params")
        elif key == "theta0":
            if isinstance(value, str):
                if value != "posture":
                    raise InvalidInputError(f"theta0: '{value}' is neither a half-angle in radians nor 'posture'",
                                            "theta0")
                o["theta0_posture"] = True
            else:
                o["theta0"] = _number("theta0", value)
        elif key in ("elements", "max_newton_iterations"):
            o[key] = _integer(key, value)
        elif key in ("closure_threshold", "tolerance", "fs", "duration", "trajectory_interval"):
            o[key] = _number(key, value)
        else:
            o[key] = _text(key, value)
    return o


def _activations(values, function):
    return tuple(_number(m, values[m]) for m in MUSCLES)


# ---- results ---------------------------------------------------------------------------

class _Summary:
    """A result whose attributes are the keys of the CLI's JSON summary."""

    def __init__(self, summary):
        self._summary = summary
        for key, value in summary.items():
            setattr(self, key, value)

    def to_dict(self):
        """The JSON summary, as the command line writes it."""
        return _json.loads(_json.dumps(self._summary))

    def keys(self):
        return self._summary.keys()

    @property
    def succeeded(self):
        return self._summary.get("status") in _SUCCEEDED

    def __repr__(self):
        fields = ", ".join(f"{k}={self._summary[k]!r}" for k in self._repr_keys if k in self._summary)
        return f"{type(self).__name__}({fields})"


class BeamResult(_Summary):
    """A beam solution: the keys of ``vfbeam beam``'s JSON summary as attributes, and the nodal
    fields as numpy arrays (one entry per node, anterior to posterior): ``x`` (m, along the
    fold), ``w`` (m, deflection toward the midline), ``dw`` (-), ``d2w`` (1/m), ``Mc`` (N·m),
    ``q`` (N/m, contact load), ``x1``, ``x2`` (m, the glottal frame; x2 is the half-gap).
    ``gap_profile`` is {'s': array, 'gap': array} (s = x/L, gap in m)."""

    _repr_keys = ("status", "pattern", "curvature", "gap_area", "max_gap", "posterior_gap")
    FIELDS = ("x", "w", "dw", "d2w", "Mc", "q", "x1", "x2")

    def __init__(self, summary, fields):
        super().__init__(summary)
        profile = summary.get("gap_profile", {"s": [], "gap": []})
        self.gap_profile = {"s": _np.asarray(profile["s"], dtype=float),
                            "gap": _np.asarray(profile["gap"], dtype=float)}
        for name in self.FIELDS:
            setattr(self, name, _np.asarray(fields[name], dtype=float))

    def profile(self):
        """The nodal fields as a dict of arrays (the columns of ``vfbeam beam --format csv``)."""
        return {name: getattr(self, name) for name in self.FIELDS}


class PostureResult(_Summary):
    """A posture: the keys of ``vfbeam posture``'s JSON summary as attributes (strain, theta_g
    in rad, xi02 in m, glottic_angle_deg, …); ``trajectory`` is a dict of arrays (t in s and
    the outputs) when a trajectory_interval was given, else None."""

    _repr_keys = ("status", "set", "method", "strain", "theta_g", "xi02")

    def __init__(self, summary, trajectory=None):
        super().__init__(summary)
        self.trajectory = trajectory


class Shape:
    """A coupled point solve: ``posture`` (PostureResult), ``beam`` (BeamResult, None when the
    posture failed), ``status``, ``warnings``; ``to_dict()`` is ``vfbeam shape``'s summary."""

    def __init__(self, summary, fields):
        self._summary = summary
        self.status = summary["status"]
        self.warnings = summary["warnings"]
        self.posture = PostureResult(summary["posture"])
        self.beam = BeamResult(summary["beam"], fields) if summary["beam"] is not None else None
        self.activations = {m: summary["posture"]["activations"][m] for m in MUSCLES}

    @property
    def succeeded(self):
        return self.status in _SUCCEEDED

    def to_dict(self):
        return _json.loads(_json.dumps(self._summary))

    def __repr__(self):
        pattern = self.beam.pattern if self.beam is not None else None
        return f"Shape(status={self.status!r}, pattern={pattern!r}, activations={self.activations!r})"


class Branch:
    """A branch traced by continuation: ``points`` (dict of numpy columns, those of
    branch.csv), ``events`` (list of dicts, the rows of events.csv), ``profiles`` ({λ:
    BeamResult} at the requested λ), ``status``, ``message``, ``warnings``, ``seconds``."""

    def __init__(self, raw, start, end):
        self.status = raw["status"]
        self.message = raw["message"]
        self.warnings = list(raw["warnings"])
        self.seconds = raw["seconds"]
        self.corrector_failures = raw["corrector_failures"]
        self.work = raw["work"]
        self.start, self.end = start, end
        self.points = raw["points"]
        ev = raw["events"]
        names = list(ev.keys())
        self.events = [{k: (ev[k][i].item() if hasattr(ev[k][i], "item") else ev[k][i]) for k in names}
                       for i in range(len(ev[names[0]]) if names else 0)]
        for e in self.events:
            e["in_jump"] = bool(e["in_jump"])
        self.profiles = {lam: BeamResult(summary, fields) for lam, summary, fields in raw["profiles"]}

    @property
    def succeeded(self):
        return self.status == "finished"

    def __repr__(self):
        return f"Branch(status={self.status!r}, points={len(self.points['lambda'])}, events={len(self.events)})"


def _checked(result, check, what):
    if check and not result.succeeded:
        raise NotConvergedError(f"{what} did not converge: {result.status}", result)
    return result


# ---- the functions ---------------------------------------------------------------------

def beam(strain, theta_g, a_ta, *, check=False, **options):
    """Solve the contact beam for nominal strain ε̄ (-), glottal half-angle θ_G (rad) and TA
    activation (-), as ``vfbeam beam``. Options: elements, anterior ('full'|'simplified'),
    closure_threshold (m), params (dict or file), theta0 (rad or 'posture'), set,
    max_newton_iterations, tolerance."""
    o = _options("beam", _BEAM_OPTIONS, options)
    args = (_number("strain", strain), _number("theta_g", theta_g), _number("a_ta", a_ta), o)
    summary, fields = _call(_vfbeam.beam, *args, command="beam")
    return _checked(BeamResult(summary, fields), check, "the beam solve")


def posture(lca=0.0, ia=0.0, pca=0.0, ct=0.0, ta=0.0, *, set=None, method="static", check=False,
            **options):
    """The posture model for five activations in [0, 1], as ``vfbeam posture``. set: the
    parameter set (Alzamendi2020 | Titze2006 | Palaparthi2019; None: the parameter file's
    posture set, else Alzamendi2020). method:
    'static' | 'dynamic' | 'fixed-step'; options: collision ('on'|'off'), collision_search
    ('original'|'closed-form'), params, fs (Hz), duration (s), trajectory_interval (s; with
    a dynamic method, records ``trajectory``)."""
    o = _options("posture", _POSTURE_OPTIONS + ("fs", "duration", "trajectory_interval"), options)
    if set is not None:
        o["set"] = _text("set", set)
    o["method"] = _text("method", method)
    a = _activations(dict(lca=lca, ia=ia, pca=pca, ct=ct, ta=ta), "posture")
    summary, trajectory = _call(_vfbeam.posture, a, o)
    return _checked(PostureResult(summary, trajectory), check, "the posture solve")


def shape(lca=0.0, ia=0.0, pca=0.0, ct=0.0, ta=0.0, *, check=False, **options):
    """The coupled model: activations -> posture -> glottal shape, as ``vfbeam shape``.
    Options: those of posture (set, collision, collision_search) and of beam (elements,
    anterior, closure_threshold, params, theta0)."""
    o = _options("shape", _COUPLED_OPTIONS, options)
    a = _activations(dict(lca=lca, ia=ia, pca=pca, ct=ct, ta=ta), "shape")
    summary, fields = _call(_vfbeam.shape, a, o)
    return _checked(Shape(summary, fields), check, "the shape solve")


def _activation_dict(name, value):
    if not isinstance(value, dict):
        raise InvalidInputError(f"{name}: must be a dict such as {{'lca': 0.6, 'ia': 0.6}}", name)
    unknown = sorted(k for k in value if k not in MUSCLES)
    if unknown:
        raise InvalidInputError(f"{name}: unknown muscle(s) {', '.join(unknown)} (the muscles are "
                                f"{', '.join(MUSCLES)})", name)
    return tuple(_number(f"{name}.{m}", value.get(m, 0.0)) for m in MUSCLES)


def sweep(start=None, end=None, at=None, max_step=0.05, *, check=False, **options):
    """Trace glottal shapes by continuation along the straight path from activations ``start``
    to ``end`` (dicts, omitted muscles 0), as ``vfbeam sweep``; ``at``: λ values in [0, 1] with
    an exact point and a profile. Ctrl-C stops it (KeyboardInterrupt). Options as for shape."""
    o = _options("sweep", _COUPLED_OPTIONS, options)
    s = _activation_dict("start", {} if start is None else start)
    e = _activation_dict("end", {"ta": 1.0} if end is None else end)
    lambdas = [] if at is None else [_number("at", v) for v in _np.atleast_1d(at).tolist()]
    raw = _call(_vfbeam.sweep, s, e, lambdas, _number("max_step", max_step), o)
    branch = Branch(raw, dict(zip(MUSCLES, s)), dict(zip(MUSCLES, e)))
    if check and not branch.succeeded:
        raise NotConvergedError(f"the sweep was not traced to lambda = 1: {branch.status} ({branch.message})", branch)
    return branch


def _activation_rows(activations):
    if isinstance(activations, dict) or hasattr(activations, "columns"):  # a dict or a DataFrame
        columns = list(activations.keys()) if isinstance(activations, dict) else list(activations.columns)
        names = {}
        for c in columns:
            key = str(c).lower()
            key = key[2:] if key.startswith("a_") else key
            if key not in MUSCLES:
                raise InvalidInputError(f"activations: unknown column {c!r} (the columns are lca, ia, pca, ct, ta)",
                                        "activations")
            names[key] = c
        lengths = {len(_np.atleast_1d(_np.asarray(activations[c]))) for c in columns}
        if len(lengths) > 1:
            raise InvalidInputError("activations: the columns differ in length", "activations")
        n = lengths.pop() if lengths else 0
        rows = _np.zeros((n, 5))
        for k, m in enumerate(MUSCLES):
            if m in names:
                rows[:, k] = _np.asarray(activations[names[m]], dtype=float)
        return rows
    rows = _np.asarray(activations, dtype=float)
    if rows.ndim == 1 and rows.size == 5:
        rows = rows.reshape(1, 5)
    if rows.ndim != 2 or rows.shape[1] != 5:
        raise InvalidInputError(f"activations: must be an (N, 5) array in the order lca, ia, pca, ct, ta, "
                                f"got shape {rows.shape}", "activations")
    return rows


def batch(activations, threads=0, *, check=False, **options):
    """Coupled point solves for many activation vectors, as ``vfbeam batch``: an (N, 5) array in
    the order lca, ia, pca, ct, ta, or a dict/DataFrame of columns (lca… or a_lca…, omitted
    muscles 0). Returns a dict of numpy columns, those of the batch CSV (row, a_lca, …,
    pattern, …, status, posture_status; NaN where a row has no solution), so that
    ``pandas.DataFrame(result)`` works. Uses ``threads`` C++ threads (0: one per core); Ctrl-C
    stops it. Options as for shape."""
    o = _options("batch", _COUPLED_OPTIONS, options)
    rows = _np.ascontiguousarray(_activation_rows(activations), dtype=float)
    raw = _call(_vfbeam.batch, rows, _integer("threads", threads), o)
    columns = raw["columns"]
    if check:
        failed = [i for i, s in enumerate(columns["status"]) if s not in _SUCCEEDED]
        if failed:
            raise NotConvergedError(f"{len(failed)} of {len(rows)} rows did not converge (first: row {failed[0] + 1})",
                                    columns)
    return columns


def params(set="Alzamendi2020"):
    """The full default parameter file as a dict: the paper's beam parameters and the posture
    set ``set`` with every value (``vfbeam params``). Change values and pass it as params=."""
    return _call(_vfbeam.params, _text("set", set))
