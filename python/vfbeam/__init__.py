"""vfbeam: prephonatory glottal shapes from a composite vocal-fold beam model.

The same solver as the ``vfbeam`` command line, from Python: every function takes the
command's options as keyword arguments (the flag's name in snake_case: ``--closure-threshold``
is ``closure_threshold``), SI units and radians throughout, and returns numpy arrays.

    >>> import vfbeam
    >>> s = vfbeam.shape(lca=0.6, ia=0.6, ta=0.1)
    >>> s.status, s.beam.pattern
    ('converged', 'hourglass')

Functions: beam, posture, shape, sweep, batch, boundaries, fit, params, phonate, phonate_batch.
Plots: vfbeam.plot (matplotlib). Atlases over the activation space on Dask: vfbeam.atlas.
Bad input raises ValueError (InvalidInputError) naming the argument; a solve that does not
converge returns its status, and raises NotConvergedError only with check=True.
"""

import json as _json
import math as _math
import os as _os
import re as _re
import warnings as _warnings

import numpy as _np

from . import _vfbeam
from . import plot  # matplotlib itself is imported only when a plot function is called

__version__ = _vfbeam.__version__
__all__ = ["beam", "posture", "shape", "sweep", "batch", "boundaries", "fit", "params", "phonate", "phonate_batch",
           "PhonationResult", "plot", "BeamResult",
           "PostureResult", "Shape", "Branch", "BatchResult", "FitResult", "Boundaries", "Model", "InvalidInputError",
           "NotConvergedError", "FitInterrupted",
           "SolverError", "ValidityWarning", "MUSCLES", "max_elements"]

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


class FitInterrupted(KeyboardInterrupt):
    """Ctrl-C during ``vfbeam.fit``: the fit stopped at its next point solve; ``result`` is the
    FitResult of what it had (status 'interrupted', the minima found so far with linearised
    intervals). A KeyboardInterrupt, so a script that does not look for it still stops."""

    def __init__(self, result):
        super().__init__(f"the fit was interrupted: {result.message}")
        self.result = result


class NotConvergedError(RuntimeError):
    """A solve that did not converge, raised with check=True; ``result`` holds what it gave."""

    def __init__(self, message, result):
        super().__init__(message)
        self.result = result


SolverError = _vfbeam.SolverFailure


class ValidityWarning(UserWarning):
    """A result outside the model's validity (e.g. a slope |w'| beyond the small-deflection
    bound); the same sentences are in the result's ``warnings``."""


def _warn(messages):
    for m in messages:
        _warnings.warn(m, ValidityWarning, stacklevel=3)

# Library field names -> keyword arguments, where they differ.
def _argument_of_field(field):
    """The keyword argument behind a library field (the table the command line's flags share:
    io/option_names.hpp), or the field itself."""
    return _vfbeam.option_of_field(field) or field


# The fit's observation features: library field -> key of the features dict.
_FEATURE_OF_FIELD = {"pattern": "pattern", "posterior_gap_m": "posterior_gap", "max_gap_m": "max_gap",
                     "gap_area_m2": "gap_area", "glottic_angle_deg": "glottic_angle_deg",
                     "fold_length_m": "fold_length"}


def _fit_argument(field):
    """The argument of vfbeam.fit behind a library field, and its name in the message:
    x1_m[3] -> (observed_x1, observed_x1[3]), max_gap_m.sigma -> features.max_gap.sigma, the
    features reader's 'features max_gap.value' -> features.max_gap.value, fixed.a_lca ->
    fixed.lca, priors.lca.mean -> prior.lca.mean."""
    m = _re.fullmatch(r"(x1|x2)_m(\[\d+\])?", field)
    if m:
        return f"observed_{m[1]}", f"observed_{m[1]}{m[2] or ''}"
    if field == "observation":
        return "observed_x1", "observed_x1"
    if field == "noise_m":
        return "noise", "noise"
    if field == "pattern.sigma_m":
        return "features.pattern.sigma", "features.pattern.sigma"
    head, dot, rest = field.partition(".")
    if head in _FEATURE_OF_FIELD and dot:
        name = f"features.{_FEATURE_OF_FIELD[head]}.{rest}"
        return name, name
    if field.startswith("features "):
        name = "features." + field[len("features "):]
        return name, name
    if head == "fixed" and rest.startswith("a_"):
        return f"fixed.{rest[2:]}", f"fixed.{rest[2:]}"
    if head == "priors" and dot:
        return f"prior.{rest}", f"prior.{rest}"
    return field, field


def _call(function, *args, command=None):
    """Calls the C++ module, turning its InvalidInput into InvalidInputError named by argument."""
    try:
        return function(*args)
    except _vfbeam.InvalidInput as e:
        field = getattr(e, "field", "")
        argument = _argument_of_field(field)
        shown = argument
        if command == "beam" and field == "a_ta":
            argument = shown = "a_ta"
        if command == "fit":
            argument, shown = _fit_argument(field)
        message = str(e)
        if field and message.startswith(field):
            message = shown + message[len(field):]
        raise InvalidInputError(message, argument) from None


# ---- options ---------------------------------------------------------------------------

_POSTURE_OPTIONS = ("set", "collision", "collision_search", "params")
_BEAM_OPTIONS = ("elements", "anterior", "closure_threshold", "params", "theta0", "set",
                 "max_newton_iterations", "tolerance", "foundation", "posterior_spring", "beam_theory", "poisson",
                 "shear_correction")
_COUPLED_OPTIONS = ("set", "collision", "collision_search", "params", "elements", "anterior",
                    "closure_threshold", "theta0", "foundation", "posterior_spring", "beam_theory", "poisson",
                    "shear_correction", "coupling", "max_newton_iterations", "tolerance")


def _number(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.integer, _np.floating)):
        raise InvalidInputError(f"{name}: must be a number, got {value!r}", name)
    return float(value)


# The integer options and their ranges (those of the library, checked here only for values
# beyond a C int, which the conversion to C++ could not carry).
_INTEGER_RANGES = {"elements": (1, _vfbeam.max_elements), "max_newton_iterations": (1, 100000), "threads": (0, 1024),
                   "starts": (1, 10000), "max_iterations": (1, 10000)}


def _integer(name, value, allowed=None):
    if isinstance(value, bool) or not isinstance(value, (int, _np.integer)):
        if not (isinstance(value, (float, _np.floating)) and _math.isfinite(value) and float(value).is_integer()):
            raise InvalidInputError(f"{name}: must be an integer, got {value!r}", name)
    v = int(value)
    if not -2**31 < v < 2**31:
        lo, hi = allowed or _INTEGER_RANGES.get(name, (-2**31 + 1, 2**31 - 1))
        raise InvalidInputError(f"{name}: value {v} is outside the allowed range [{lo}, {hi}]", name)
    return v


def _plain(v, key, kinds):
    """v as plain JSON values (dicts, lists, numbers, strings), numpy scalars unwrapped; a value
    that is not finite, or not JSON, is an error naming its key ("a.b"); `kinds` says what a
    value may be."""
    if isinstance(v, dict):
        return {str(k): _plain(x, f"{key}.{k}" if key else str(k), kinds) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x, key, kinds) for x in v]
    if isinstance(v, _np.ndarray) and v.ndim == 0:
        v = v.item()
    if isinstance(v, _np.generic):
        v = v.item()
    if isinstance(v, float) and not _math.isfinite(v):
        raise InvalidInputError(f"{key}: value {v} is not finite", key)
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    raise InvalidInputError(f"{key}: must be {kinds}, got {v!r}", key)


def _params_json(value, path="params"):
    """A params dict as JSON text: numpy scalars and 0-d arrays as numbers; a value that is
    not finite, or not JSON, is an error naming its key."""
    return _json.dumps(_plain(value, "", "a number (or, for posture.set, a name)"))


def _text(name, value):
    if not isinstance(value, str):
        raise InvalidInputError(f"{name}: must be a string, got {value!r}", name)
    return value


def _refuse_unknown(function, allowed, given):
    """TypeError naming the keyword arguments of ``given`` that ``function`` does not take."""
    unknown = sorted(set(given) - set(allowed))
    if unknown:
        raise TypeError(f"{function}() got unexpected keyword argument(s) {', '.join(unknown)}; "
                        f"its options are {', '.join(sorted(allowed))}")


def _options(function, allowed, given):
    """The C++ module's options dict from keyword arguments (TypeError for unknown ones)."""
    _refuse_unknown(function, allowed, given)
    o = {}
    for key, value in given.items():
        if value is None:
            continue
        if key == "params":
            if isinstance(value, dict):
                o["params_json"] = _params_json(value)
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
        elif key in ("closure_threshold", "tolerance", "fs", "duration", "trajectory_interval", "foundation",
                     "posterior_spring", "poisson", "shear_correction"):
            o[key] = _number(key, value)
        else:
            o[key] = _text(key, value)
    return o


def _activations(values, function):
    return tuple(_number(m, values[m]) for m in MUSCLES)


# ---- results ---------------------------------------------------------------------------

_FIELDS = ("x", "w", "dw", "d2w", "Mc", "q", "x1", "x2")


class _Summary:
    """A result whose attributes are the keys of the CLI's JSON summary (read from the C++
    summary when first asked for)."""

    def __init__(self, summary):
        self._summary = summary  # the module's Summary: summary[key], key in summary, keys()

    def __getattr__(self, name):
        summary = self.__dict__.get("_summary")
        if summary is not None:
            key = name if name in summary else name[:-1] if name.endswith("_") else None  # lambda_: key lambda
            if key is not None and key in summary:
                value = summary[key]
                if isinstance(value, _vfbeam.Summary):
                    value = value.to_python()
                self.__dict__[name] = value
                return value
        raise AttributeError(f"{type(self).__name__} has no attribute {name!r}")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._summary.keys()))

    def to_dict(self):
        """The JSON summary, as the command line writes it (a new dict at every call)."""
        return self._summary.to_python()

    def keys(self):
        return self._summary.keys()

    @property
    def succeeded(self):
        return self.status in _SUCCEEDED

    def __repr__(self):
        fields = ", ".join(f"{k}={getattr(self, k)!r}" for k in self._repr_keys if k in self._summary)
        return f"{type(self).__name__}({fields})"


class BeamResult(_Summary):
    """A beam solution: the keys of ``vfbeam beam``'s JSON summary as attributes, and the nodal
    fields as numpy float64 arrays (one entry per node, anterior to posterior): ``x`` (m, along
    the fold), ``w`` (m, deflection toward the midline), ``dw`` (-), ``d2w`` (1/m), ``Mc``
    (N·m), ``q`` (N/m, contact load), ``x1``, ``x2`` (m, the glottal frame: x1 along the
    medial plane from the anterior commissure, x2 the half-gap, < 0 overlap).

    Summary keys (SI units): ``status``, ``message``, ``pattern`` (complete | open |
    posterior-opening | bowed | hourglass | …, see the README's shape labels), ``curvature``,
    ``gap_area`` (m², both folds), ``max_gap``, ``posterior_gap`` (m, half-gaps),
    ``contact_length`` (m), ``contact_force`` (N), ``max_overlap`` (m), ``anterior_slope``,
    ``max_abs_slope`` (-), ``strain`` (-), ``theta_g``, ``theta0`` (rad), ``a_ta`` (-),
    ``length`` (m), ``mu_c`` (N·m²), ``Mc0``, ``M_ta``, ``M_muc``, ``M_r`` (N·m), ``F0``
    (N per layer), ``closure_threshold`` (m), ``elements``, ``anterior``,
    ``newton_iterations``, ``residual_norm``, ``last_correction`` (m), ``accuracy_bound`` (m),
    ``warnings``; ``gap_profile`` is {'s': array, 'gap': array} (s = x/L, gap in m)."""

    _repr_keys = ("status", "pattern", "curvature", "gap_area", "max_gap", "posterior_gap")
    FIELDS = _FIELDS

    def __init__(self, summary, fields):
        super().__init__(summary)
        self._fields = fields  # (8, n): the rows are the arrays, in FIELDS order

    def __getattr__(self, name):
        if name in _FIELDS:
            return self.__dict__["_fields"][_FIELDS.index(name)]
        return super().__getattr__(name)

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(_FIELDS))

    @property
    def gap_profile(self):
        profile = self._summary["gap_profile"]
        return {"s": _np.asarray(profile["s"], dtype=float), "gap": _np.asarray(profile["gap"], dtype=float)}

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
        self._fields = fields
        self.status = summary["status"]
        self.warnings = summary["warnings"]

    @property
    def posture(self):
        return PostureResult(self._summary["posture"])

    @property
    def beam(self):
        b = self._summary["beam"]
        return BeamResult(b, self._fields) if b is not None else None

    @property
    def activations(self):
        return {m: self._summary["posture"]["activations"][m] for m in MUSCLES}

    @property
    def succeeded(self):
        return self.status in _SUCCEEDED

    def to_dict(self):
        return self._summary.to_python()

    def __repr__(self):
        pattern = self.beam.pattern if self.beam is not None else None
        return f"Shape(status={self.status!r}, pattern={pattern!r}, activations={self.activations!r})"


class Branch:
    """A branch traced by continuation: ``points`` (dict of numpy columns, those of
    branch.csv: lambda, a_lca … a_ta, strain, theta_g (rad), gap_area (m²), contact_length,
    max_gap, posterior_gap, xi02 (m), pattern, curvature, mu_c (N·m²), M_ta, M_muc, M_r (N·m),
    kind), ``events`` (list of dicts, the rows of events.csv: kind, lambda, a_lca … a_ta,
    detail, lambda_before, in_jump), ``profiles`` ({λ: BeamResult} at the requested λ; see
    profile() for a tolerant lookup), ``status`` ('finished' when traced to λ = 1),
    ``message``, ``warnings``, ``seconds``, ``work`` (the engine's counters, of the last
    trace), ``elements`` (the mesh), ``traces`` (branches traced: more than one under
    ``accuracy``) and ``discretisation_error_m`` (the worst point's estimate, m)."""

    def __init__(self, raw, start, end):
        self.status = raw["status"]
        self.message = raw["message"]
        self.warnings = list(raw["warnings"])
        self.seconds = raw["seconds"]
        self.corrector_failures = raw["corrector_failures"]
        self.elements, self.traces = raw["elements"], raw["traces"]
        self.discretisation_error_m = raw["discretisation_error_m"]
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

    def profile(self, lam, tol=1e-9):
        """The profile at the requested λ nearest to ``lam`` (within ``tol``): the keys of
        ``profiles`` are the λ values as the sweep computed them, which may differ from a
        literal in the last digit (numpy.linspace)."""
        for key, p in self.profiles.items():
            if abs(key - lam) <= tol:
                return p
        raise KeyError(f"no profile at lambda = {lam} (the profiles are at {sorted(self.profiles)})")

    def to_dict(self):
        """status, message, warnings, seconds, points (lists), events, profiles (λ -> summary)."""
        return {"status": self.status, "message": self.message, "warnings": self.warnings, "seconds": self.seconds,
                "start": self.start, "end": self.end,
                "points": {k: v.tolist() for k, v in self.points.items()}, "events": self.events,
                "profiles": {lam: p.to_dict() for lam, p in self.profiles.items()}}

    def __repr__(self):
        return f"Branch(status={self.status!r}, points={len(self.points['lambda'])}, events={len(self.events)})"


class FitResult(_Summary):
    """A fit of activations to an observed glottis: the keys of ``vfbeam fit``'s JSON summary
    as attributes — ``status`` ('converged' when a start converged), ``message``,
    ``solutions`` (the distinct minima, lowest cost first, each a dict: ``activations``,
    ``cost``, ``rms_m`` (m), ``pattern``, ``intervals`` {muscle: [lo, hi]} (95 %),
    ``interval_method``, ``linearised_intervals``, ``family``, ``starts``, ``at_bound``,
    ``identifiability``, ``band`` {x1_m, x2_m, sigma_m}, ``warnings``, ``posture``, ``beam``
    (the shape's summaries)), ``identifiability`` (the best solution's), ``free``, ``fixed``,
    ``bounds``, ``priors``, ``observation``, ``coupling``, ``starts``, ``starts_converged``,
    ``evaluations``, ``sensitivity_evaluations``, ``solve_seconds``, ``sensitivity_seconds``,
    ``seconds``, ``warnings``; ``best`` is the first solution (None without one), ``to_dict()``
    the whole summary. Values that are not finite are None (null in the JSON)."""

    @property
    def best(self):
        solutions = self.solutions
        return solutions[0] if solutions else None

    @property
    def succeeded(self):
        return self.status == "converged"

    def __repr__(self):
        best = self.best
        fields = (f"status={self.status!r}, solutions={len(self.solutions)}, "
                  f"best={best['activations'] if best else None!r}, rms_m={best['rms_m'] if best else None!r}")
        return f"FitResult({fields})"


_SETTINGS_CACHE = {}


def _settings(options):
    """The C++ settings of a coupled call, built once per set of options (a parameter file
    given by path is read at every call: the file may change)."""
    if "params_path" in options:
        return _call(_vfbeam.coupled_settings, options)
    key = tuple(sorted(options.items()))
    s = _SETTINGS_CACHE.get(key)
    if s is None:
        s = _call(_vfbeam.coupled_settings, options)
        if len(_SETTINGS_CACHE) > 256:
            _SETTINGS_CACHE.clear()
        _SETTINGS_CACHE[key] = s
    return s


def _checked(result, check, what):
    if check and not result.succeeded:
        raise NotConvergedError(f"{what} did not converge: {result.status}", result)
    return result


# ---- the functions ---------------------------------------------------------------------

def beam(strain, theta_g, a_ta, *, check=False, **options):
    """Solve the contact beam for nominal strain ε̄ (-), glottal half-angle θ_G (rad) and TA
    activation (-), as ``vfbeam beam``. Options: elements, anterior ('full'|'simplified'),
    closure_threshold (m), params (dict or file), theta0 (rad or 'posture'), set,
    max_newton_iterations, tolerance, and the refinements: beam_theory ('euler-bernoulli'|
    'timoshenko'), poisson (-), shear_correction (-), foundation (N/m^2), posterior_spring
    (N m/rad)."""
    o = _options("beam", _BEAM_OPTIONS, options)
    args = (_number("strain", strain), _number("theta_g", theta_g), _number("a_ta", a_ta), o)
    summary, fields = _call(_vfbeam.beam, *args, command="beam")
    _warn(summary["warnings"])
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
    _warn(summary["warnings"])
    return _checked(PostureResult(summary, trajectory), check, "the posture solve")


def _accuracy(accuracy, options):
    """The accuracy [m] a call chooses its mesh for (0: the mesh of ``elements``)."""
    if accuracy is None:
        return 0.0
    if "elements" in options:
        raise InvalidInputError("accuracy: cannot be given with elements: it chooses the mesh itself", "accuracy")
    return _number("accuracy", accuracy)


def shape(lca=0.0, ia=0.0, pca=0.0, ct=0.0, ta=0.0, *, check=False, accuracy=None, **options):
    """The coupled model: activations -> posture -> glottal shape, as ``vfbeam shape``.
    Options: those of posture (set, collision, collision_search) and of beam (elements,
    anterior, closure_threshold, params, theta0, beam_theory, poisson, shear_correction,
    foundation, posterior_spring, and the solver's max_newton_iterations and tolerance), and
    coupling ('one-way'|'two-way'). Under two-way coupling
    the summary's ``two_way`` and ``one_way`` entries report how the joint solution was
    reached and the paper's one-way solution at the same activations. ``accuracy`` (m, in
    [1e-9, 1e-4]; not with ``elements``) chooses the mesh from the default up so that the
    discretisation error's estimate is at most it, as ``--accuracy``; ``beam.elements`` is the
    mesh solved."""
    acc = _accuracy(accuracy, options)
    settings = _settings(_options("shape", _COUPLED_OPTIONS, options) if options else {})
    a = _activations(dict(lca=lca, ia=ia, pca=pca, ct=ct, ta=ta), "shape")
    summary, fields = _call(_vfbeam.shape, a, settings, acc)
    if summary["warnings"]:
        _warn(summary["warnings"])
    return _checked(Shape(summary, fields), check, "the shape solve")


def _muscle_of(key):
    """'lca', 'LCA', 'a_lca' -> 'lca'; None for anything else."""
    k = str(key).lower()
    k = k[2:] if k.startswith("a_") else k
    return k if k in MUSCLES else None


def _muscle_items(name, value, example):
    """(index, muscle, value) of a dict keyed by muscle, each muscle at most once."""
    if not isinstance(value, dict):
        raise InvalidInputError(f"{name}: must be a dict such as {example}, got {value!r}", name)
    items, seen = [], set()
    for key, v in value.items():
        m = _muscle_of(key)
        if m is None:
            raise InvalidInputError(f"{name}: unknown muscle {key!r} (the muscles are {', '.join(MUSCLES)})", name)
        if m in seen:
            raise InvalidInputError(f"{name}: the muscle {m} is given twice", name)
        seen.add(m)
        items.append((MUSCLES.index(m), m, v))
    return items


def _activation_dict(name, value):
    """The activation vector of a dict keyed by muscle (omitted muscles 0), each in [0, 1]."""
    a = [0.0] * 5
    for k, m, v in _muscle_items(name, value, "{'lca': 0.6, 'ia': 0.6}"):
        x = _number(f"{name}.{m}", v)
        if not 0.0 <= x <= 1.0:
            raise InvalidInputError(f"{name}.{m}: value {x} is outside the allowed range [0, 1]", f"{name}.{m}")
        a[k] = x
    return tuple(a)


def sweep(start=None, end=None, at=None, max_step=0.05, *, check=False, accuracy=None, **options):
    """Trace glottal shapes by continuation along the straight path from activations ``start``
    to ``end`` (dicts, omitted muscles 0), as ``vfbeam sweep``; ``at``: λ values in [0, 1] with
    an exact point and a profile. Ctrl-C stops it (KeyboardInterrupt). Options as for shape;
    ``accuracy`` (m) traces the branch again on finer meshes until every point's
    discretisation error's estimate is at most it (``elements``, ``traces`` and
    ``discretisation_error_m``, the worst point's, on the result)."""
    acc = _accuracy(accuracy, options)
    settings = _settings(_options("sweep", _COUPLED_OPTIONS, options))
    s = _activation_dict("start", {} if start is None else start)
    e = _activation_dict("end", {"ta": 1.0} if end is None else end)
    lambdas = [] if at is None else [_number("at", v) for v in _np.atleast_1d(at).tolist()]
    raw = _call(_vfbeam.sweep, s, e, lambdas, _number("max_step", max_step), settings, acc)
    branch = Branch(raw, dict(zip(MUSCLES, s)), dict(zip(MUSCLES, e)))
    _warn(branch.warnings)
    if check and not branch.succeeded:
        raise NotConvergedError(f"the sweep was not traced to lambda = 1: {branch.status} ({branch.message})", branch)
    return branch


def _muscle_list(name, value):
    names = [value] if isinstance(value, str) else list(value)
    out = []
    for key in names:
        m = _muscle_of(key)
        if m is None:
            raise InvalidInputError(f"{name}: unknown muscle {key!r} (the muscles are {', '.join(MUSCLES)})", name)
        if MUSCLES.index(m) in out:
            raise InvalidInputError(f"{name}: the muscle {m} is given twice", name)
        out.append(MUSCLES.index(m))
    if not out:
        raise InvalidInputError(f"{name}: must name at least one muscle", name)
    return out


def _range(name, value):
    try:
        a, b = (_number(name, v) for v in value)
    except (TypeError, ValueError):
        raise InvalidInputError(f"{name}: must be a pair (A, B) with 0 <= A < B <= 1, got {value!r}", name) from None
    if not (0.0 <= a < b <= 1.0):
        raise InvalidInputError(f"{name}: ({a}, {b}) is not a range with 0 <= A < B <= 1", name)
    return (a, b)


class Boundaries(dict):
    """Traced pattern boundaries (``vfbeam.boundaries``): a dict whose keys are also
    attributes — ``curves``, ``grid_x``, ``grid_y``, ``grid_pattern``, ``point_solves``,
    ``linearizations``, ``residual_evaluations``, ``seconds``, ``status``, ``message`` —
    with ``succeeded`` and ``to_dict()``."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(f"Boundaries has no attribute {name!r}") from None

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self.keys()))

    @property
    def succeeded(self):
        return self["status"] in _SUCCEEDED

    def to_dict(self):
        return dict(self)

    def __repr__(self):
        return f"Boundaries(status={self['status']!r}, curves={len(self['curves'])})"


def boundaries(x=("lca", "ia"), y=("ta",), x_range=(0.0, 1.0), y_range=(0.0, 1.0), fixed=None, resolution=0.02,
               coarse=11, *, check=False, **options):
    """Trace the boundaries between glottal patterns in the plane of two activations by
    continuation, as ``vfbeam boundaries``: ``x`` and ``y`` name the muscles tied to each axis
    (``x=('lca', 'ia')`` is a_lca = a_ia = x), ``fixed`` the activations of the others (a dict,
    omitted muscles 0). Returns a dict: ``curves`` (a list of dicts with numpy arrays ``a_x``,
    ``a_y`` and ``indicator_value`` (m), and ``indicator``, ``from``, ``to`` (the patterns on the
    indicator's negative and positive side), ``closed``, ``ends``), the coarse grid
    (``grid_x``, ``grid_y``, ``grid_pattern`` as a (ny, nx) array of str), ``point_solves``,
    ``linearizations``, ``residual_evaluations``, ``seconds``, ``status`` and ``message``, as a
    Boundaries (a dict whose keys are attributes too). ``check=True`` raises NotConvergedError
    unless the tracing converged. Options as for shape. Ctrl-C stops it (KeyboardInterrupt)."""
    settings = _settings(_options("boundaries", _COUPLED_OPTIONS, options))
    xs, ys = _muscle_list("x", x), _muscle_list("y", y)
    f = _activation_dict("fixed", {} if fixed is None else fixed)
    if coarse is None or isinstance(coarse, bool) or not isinstance(coarse, (int, _np.integer)):
        raise InvalidInputError(f"coarse: must be an integer, got {coarse!r}", "coarse")
    raw = _call(_vfbeam.boundaries, xs, ys, _range("x_range", x_range), _range("y_range", y_range), f,
                _number("resolution", resolution), int(coarse), settings)
    raw["grid_x"] = _np.asarray(raw["grid_x"])
    raw["grid_y"] = _np.asarray(raw["grid_y"])
    raw["grid_pattern"] = _np.asarray(raw["grid_pattern"], dtype=object).reshape(len(raw["grid_y"]), len(raw["grid_x"]))
    result = Boundaries(raw)
    if check and not result.succeeded:
        raise NotConvergedError(f"the boundary tracing did not converge: {result.status} ({result.message})", result)
    return result


def _observed_column(name, value):
    try:
        a = _np.asarray(value)
    except (ValueError, TypeError) as e:
        raise InvalidInputError(f"{name}: is not an array of numbers ({e})", name) from None
    if a.ndim != 1:
        raise InvalidInputError(f"{name}: must be a one-dimensional array [m], got shape {a.shape}", name)
    if a.size and a.dtype.kind not in "fiu":
        raise InvalidInputError(f"{name}: must hold numbers [m], got {a.dtype} values", name)
    return _np.ascontiguousarray(a, dtype=float)


def _observed(x1, x2, features):
    """The observed points as two float arrays of the same length (empty without points)."""
    if x1 is None and x2 is None:
        if features is None:
            raise InvalidInputError("observed_x1: is required (or features): the observed points' positions x1 [m] "
                                    "along the medial plane from the anterior commissure, with their half-gaps "
                                    "observed_x2 [m]", "observed_x1")
        return _np.zeros(0), _np.zeros(0)
    if x1 is None:
        raise InvalidInputError("observed_x1: is required with observed_x2 (the positions of the half-gaps)",
                                "observed_x1")
    if x2 is None:
        raise InvalidInputError("observed_x2: is required with observed_x1 (the half-gaps at the positions)",
                                "observed_x2")
    a1, a2 = _observed_column("observed_x1", x1), _observed_column("observed_x2", x2)
    if len(a1) != len(a2):
        raise InvalidInputError(f"observed_x2: {len(a2)} values for {len(a1)} positions observed_x1; the two must "
                                f"have the same length", "observed_x2")
    return a1, a2


def _features_json(value):
    """The features dict as JSON text for the command line's reader of --features (which
    refuses unknown keys); numpy scalars as numbers, a value that is not finite refused by key."""
    if not isinstance(value, dict):
        raise InvalidInputError(f"features: must be a dict such as {{'pattern': 'bowed', 'max_gap': {{'value': 1e-3, "
                                f"'sigma': 1e-4}}}}, got {value!r}", "features")

    return _json.dumps(_plain(value, "features", "a number or a pattern name"))


def _fit_fixed(fixed, free):
    values = _activation_dict("fixed", {} if fixed is None else fixed)
    for k, m, _ in _muscle_items("fixed", {} if fixed is None else fixed, "{'pca': 0.0}"):
        if k in free:
            raise InvalidInputError(f"fixed: sets {m}, which free fits (a muscle is either free or fixed)", "fixed")
    return values


def _fit_bounds(bounds, free):
    lower, upper = [0.0] * 5, [1.0] * 5
    for k, m, v in _muscle_items("bounds", {} if bounds is None else bounds, "{'ta': (0.2, 0.8)}"):
        lower[k], upper[k] = _range(f"bounds.{m}", v)
        if k not in free and (lower[k], upper[k]) != (0.0, 1.0):
            raise InvalidInputError(f"bounds: bounds {m}, which free does not fit", "bounds")
    return lower, upper


def _fit_priors(prior, free):
    priors = []
    for k, m, v in _muscle_items("prior", {} if prior is None else prior, "{'ct': (0.3, 0.1)}"):
        if isinstance(v, (str, dict)) or not hasattr(v, "__len__") or len(v) != 2:
            raise InvalidInputError(f"prior.{m}: must be a pair (mean, sigma), got {v!r}", f"prior.{m}")
        mean, sigma = _number(f"prior.{m}.mean", v[0]), _number(f"prior.{m}.sigma", v[1])
        if k not in free:
            raise InvalidInputError(f"prior: gives a prior for {m}, which free does not fit", "prior")
        priors.append((k, mean, sigma))
    return priors


def fit(observed_x1=None, observed_x2=None, *, noise=20e-6, features=None, free=("lca", "ia", "pca", "ct", "ta"),
        fixed=None, bounds=None, starts=16, prior=None, threads=0, max_iterations=100, extent="partial",
        search="reduced", check=False, accuracy=None, **options):
    """The inverse problem, as ``vfbeam fit``: the muscle activations that explain an observed
    glottis, with their uncertainty. ``observed_x1``, ``observed_x2``: array-likes of the same
    length (>= 2) with points of the left fold's medial edge [m] (x1 along the medial plane from
    the anterior commissure, x2 the half-gap), any spacing, part of the fold allowed; ``noise``:
    the standard deviation of each x2 [m]. ``features`` (instead of or with the points): a dict
    with any of ``pattern`` (a name, or {'value': name, 'sigma': m}; sigma defaults to noise),
    ``posterior_gap``, ``max_gap`` [m], ``gap_area`` [m²], ``glottic_angle_deg`` [deg],
    ``fold_length`` [m] (the beam's deformed length), each
    {'value': v, 'sigma': s} (the JSON of ``--features``; other keys are refused). ``free``: the
    muscles fitted; ``fixed``: {muscle: value} of the others (omitted: 0); ``bounds``:
    {muscle: (lo, hi)} of fitted ones (omitted: (0, 1)); ``prior``: {muscle: (mean, sigma)},
    Gaussian priors on fitted ones; ``starts``: starting points (Halton points in the bounds);
    ``threads``: threads running them (0: one per core); ``max_iterations``: Ceres iterations
    per start. ``extent``: 'partial' (the points cover any part of the fold) or 'whole' (from the
    anterior commissure to the vocal process: the fold's end is fitted to the largest x1).
    ``search``: 'reduced' (the global search in the drive (strain, theta_g, a_ta) on beam
    solves, where it applies: all five free, no priors, one-way coupling) or 'activations'
    (multi-start in the free activations), as ``--search``. ``accuracy`` (m, as ``--accuracy``;
    not with ``elements``): fitted again on a finer mesh until every reported solution's
    discretisation error's estimate is at most this (the result's ``elements``, ``fit_runs``,
    ``discretisation_error_m``). Options as for shape. Returns a FitResult (``.best``, ``.solutions``,
    ``.status``, the JSON summary's keys). Ctrl-C stops it (KeyboardInterrupt)."""
    acc = _accuracy(accuracy, options)
    settings = _settings(_options("fit", _COUPLED_OPTIONS, options))
    x1, x2 = _observed(observed_x1, observed_x2, features)
    features_json = None if features is None else _features_json(features)
    free_muscles = _muscle_list("free", () if free is None else free)
    fixed_values = _fit_fixed(fixed, free_muscles)
    lower, upper = _fit_bounds(bounds, free_muscles)
    priors = _fit_priors(prior, free_muscles)
    summary, interrupted = _call(_vfbeam.fit, x1, x2, _number("noise", noise), features_json, free_muscles, fixed_values, lower,
                    upper, priors, _integer("starts", starts), _integer("threads", threads, (0, 256)),
                    _integer("max_iterations", max_iterations), str(extent), _text("search", search), settings,
                    acc, command="fit")
    result = FitResult(summary)
    if interrupted:
        raise FitInterrupted(result)
    if result.best is not None:
        _warn(result.best["warnings"])
    if check and not result.succeeded:
        raise NotConvergedError(f"the fit did not converge: {result.status} ({result.message})", result)
    return result


def _activation_rows(activations):
    """The (N, 5) float array of a batch's activations, every value checked (the message
    names the row and the muscle)."""
    def array(values, what):
        try:
            a = _np.asarray(values)
        except (ValueError, TypeError) as e:
            raise InvalidInputError(f"activations: {what} is not an array of numbers ({e})", "activations") from None
        if a.dtype.kind not in "fiu":
            raise InvalidInputError(f"activations: {what} must hold numbers, got {a.dtype} values", "activations")
        return a.astype(float)

    if isinstance(activations, dict) or hasattr(activations, "columns"):  # a dict or a DataFrame
        columns = list(activations.keys()) if isinstance(activations, dict) else list(activations.columns)
        names = {}
        for c in columns:
            m = _muscle_of(c)
            if m is None:
                raise InvalidInputError(f"activations: unknown column {c!r} (the columns are lca, ia, pca, ct, ta)",
                                        "activations")
            if m in names:
                raise InvalidInputError(f"activations: the columns {names[m]!r} and {c!r} are the same muscle",
                                        "activations")
            names[m] = c
        data = {m: array(activations[c], f"column {c!r}") for m, c in names.items()}
        for m, d in data.items():
            if d.ndim != 1:
                raise InvalidInputError(f"activations: column {names[m]!r} must be one-dimensional", "activations")
        lengths = {len(d) for d in data.values()}
        if len(lengths) > 1:
            raise InvalidInputError("activations: the columns differ in length", "activations")
        n = lengths.pop() if lengths else 0
        rows = _np.zeros((n, 5))
        for k, m in enumerate(MUSCLES):
            if m in data:
                rows[:, k] = data[m]
    else:
        rows = array(activations, "the table")
        if rows.size == 0:
            rows = rows.reshape(0, 5)
        if rows.ndim == 1 and rows.size == 5:
            rows = rows.reshape(1, 5)
        if rows.ndim != 2 or rows.shape[1] != 5:
            raise InvalidInputError(f"activations: must be an (N, 5) array in the order lca, ia, pca, ct, ta, "
                                    f"got shape {rows.shape}", "activations")
    bad = _np.argwhere(~(_np.isfinite(rows) & (rows >= 0.0) & (rows <= 1.0)))
    if len(bad):
        i, k = bad[0]
        raise InvalidInputError(f"activations: row {i} (from 0), column {MUSCLES[k]}: value {rows[i, k]} is outside "
                                f"the allowed range [0, 1]", "activations")
    return _np.ascontiguousarray(rows)


class BatchResult(dict):
    """The columns of a batch (a dict of numpy arrays, the batch CSV's columns) with
    ``seconds`` (wall-clock, s), ``threads`` and ``succeeded`` (rows with a usable solution)."""

    def __init__(self, columns, seconds, threads, succeeded):
        super().__init__(columns)
        self.seconds, self.threads, self.succeeded = seconds, threads, succeeded


def batch(activations, threads=0, *, check=False, accuracy=None, **options):
    """Coupled point solves for many activation vectors, as ``vfbeam batch``: an (N, 5) array in
    the order lca, ia, pca, ct, ta, or a dict/DataFrame of columns (lca… or a_lca…, omitted
    muscles 0). Returns a dict of numpy columns, those of the batch CSV (row, a_lca, …,
    pattern, …, status, posture_status; NaN where a row has no solution), so that
    ``pandas.DataFrame(result)`` works. Uses ``threads`` C++ threads (0: one per core); Ctrl-C
    stops it. Options as for shape; ``accuracy`` (m) solves each row on the first mesh whose
    discretisation error's estimate is at most it (column ``elements``)."""
    acc = _accuracy(accuracy, options)
    settings = _settings(_options("batch", _COUPLED_OPTIONS, options))
    rows = _activation_rows(activations)
    raw = _call(_vfbeam.batch, rows, _integer("threads", threads), settings, acc)
    columns = BatchResult(raw["columns"], raw["seconds"], raw["threads"], raw["succeeded"])
    if check:
        failed = [i for i, s in enumerate(columns["status"]) if s not in _SUCCEEDED]
        if failed:
            raise NotConvergedError(f"{len(failed)} of {len(rows)} rows did not converge (first: row {failed[0] + 1})",
                                    columns)
    return columns


class Model:
    """A coupled model set up once with its options and solved many times, as CoupledModel is in
    C++: ``m = vfbeam.Model(elements=200, coupling='two-way'); m.shape(lca=0.6, ia=0.6)``. The
    options are those of ``shape`` (validated here, once); ``shape`` reuses the model's beam
    set-up (sparsity pattern, symbolic factorisation), and ``batch``, ``sweep``, ``boundaries``
    and ``fit`` take the model's options. Every solve starts cold, so a result does not depend
    on the solves before it. One solve at a time per Model (a lock); use one per thread."""

    def __init__(self, **options):
        self.options = dict(options)
        self._settings = _settings(_options("Model", _COUPLED_OPTIONS, self.options) if self.options else {})
        self._model = _vfbeam.Model(self._settings)

    @property
    def elements(self):
        return self._settings.elements

    def shape(self, lca=0.0, ia=0.0, pca=0.0, ct=0.0, ta=0.0, *, check=False):
        """As ``vfbeam.shape`` with the model's options."""
        a = _activations(dict(lca=lca, ia=ia, pca=pca, ct=ct, ta=ta), "shape")
        summary, fields = _call(self._model.shape, a, command="shape")
        if summary["warnings"]:
            _warn(summary["warnings"])
        return _checked(Shape(summary, fields), check, "the shape solve")

    def batch(self, activations, threads=0, *, check=False):
        """As ``vfbeam.batch`` with the model's options."""
        return batch(activations, threads, check=check, **self.options)

    def sweep(self, start=None, end=None, at=None, max_step=0.05, *, check=False):
        """As ``vfbeam.sweep`` with the model's options."""
        return sweep(start, end, at, max_step, check=check, **self.options)

    def boundaries(self, **arguments):
        """As ``vfbeam.boundaries`` with the model's options."""
        return boundaries(**arguments, **self.options)

    def fit(self, observed_x1=None, observed_x2=None, **arguments):
        """As ``vfbeam.fit`` with the model's options."""
        return fit(observed_x1, observed_x2, **arguments, **self.options)

    def _phonation_model_options(self):
        o = {k: v for k, v in self.options.items() if k != "coupling"}
        if self.options.get("coupling", "one-way") != "one-way":
            raise InvalidInputError("coupling: phonation runs use one-way coupling", "coupling")
        return o

    def phonate(self, lca=0.0, ia=0.0, pca=0.0, ct=0.0, ta=0.0, **arguments):
        """As ``vfbeam.phonate`` with the model's options (one-way coupling)."""
        return phonate(lca, ia, pca, ct, ta, **arguments, **self._phonation_model_options())

    def phonate_batch(self, activations, lung_pressure=800.0, threads=0, **arguments):
        """As ``vfbeam.phonate_batch`` with the model's options (one-way coupling)."""
        return phonate_batch(activations, lung_pressure, threads, **arguments, **self._phonation_model_options())

    def __reduce__(self):
        # Pickles as its options (a Dask worker, another process, rebuilds the C++ model).
        return (_model_of, (self.options,))

    def __repr__(self):
        return f"Model({', '.join(f'{k}={v!r}' for k, v in self.options.items())})"


def _model_of(options):
    return Model(**options)


# ---- phonation -------------------------------------------------------------------------

_PHONATE_OPTIONS = {"glottis": "text", "posture": "text", "duration": "number", "analysis": "number",
                    "vowel": "text", "tract": "path", "noise": "switch", "seed": "integer",
                    "distance": "number", "reference_compatible": "bool"}
#: The coupled model's options a phonation run takes (those of shape, one-way coupling): the
#: posture set and parameters, and the beam whose glottis the beam glottis uses.
_PHONATE_MODEL_OPTIONS = tuple(k for k in _COUPLED_OPTIONS if k != "coupling")

#: The signals of a phonation run, in the order of ``vfbeam phonate --signals``.
PHONATION_SIGNALS = ("t_s", "a_g_m2", "a_m_m2", "a_PGO_m2", "Ug_m3s", "Ut_m3s", "Psub_Pa", "Psup_Pa", "Pout_Pa",
                     "xu_m", "xl_m", "xb_m", "alpha_u", "alpha_l")


def _phonate_options(function, given):
    """(phonation options, coupled settings) of a phonation call's keyword arguments."""
    _refuse_unknown(function, tuple(_PHONATE_OPTIONS) + _PHONATE_MODEL_OPTIONS, given)
    model = {k: v for k, v in given.items() if k in _PHONATE_MODEL_OPTIONS}
    settings = _settings(_options(function, _PHONATE_MODEL_OPTIONS, model))
    o = {}
    for key, value in given.items():
        if value is None or key in _PHONATE_MODEL_OPTIONS:
            continue
        kind = _PHONATE_OPTIONS[key]
        if kind == "number":
            o[key] = _number(key, value)
        elif kind == "integer":
            v = _integer(key, value)
            if v < 0:
                raise InvalidInputError(f"{key}: value {v} is outside the allowed range [0, 2^63)", key)
            o[key] = v
        elif kind == "bool":
            if not isinstance(value, (bool, _np.bool_)):
                raise InvalidInputError(f"{key}: must be True or False, got {value!r}", key)
            o[key] = bool(value)
        elif kind == "switch":
            o[key] = ("on" if value else "off") if isinstance(value, (bool, _np.bool_)) else _text(key, value)
        elif kind == "path":
            if not isinstance(value, (str, _os.PathLike)):
                raise InvalidInputError(f"{key}: must be a file path, got {value!r}", key)
            o[key] = _os.fspath(value)
        else:
            o[key] = _text(key, value)
    return o, settings


class PhonationResult(_Summary):
    """A phonation run: the attributes of ``vfbeam phonate``'s JSON (status, message,
    oscillates, measures, rest_glottis, body_cover, counters, warnings, seconds) and
    ``signals``, a dict of numpy arrays named as the --signals columns (empty with
    signals=False)."""

    _repr_keys = ("status", "oscillates", "measures")

    def __init__(self, summary, rows, keep):
        super().__init__(summary)
        self.signals = {name: rows[k] for k, name in enumerate(PHONATION_SIGNALS)} if keep else {}


def phonate(lca=0.0, ia=0.0, pca=0.0, ct=0.0, ta=0.0, *, lung_pressure=800.0, signals=True, check=False, **options):
    """A phonation run from five activations, as ``vfbeam phonate``. lung_pressure [Pa];
    options: glottis ('beam'|'triangular'), posture ('static'|'transient'), duration [s],
    analysis [s], vowel (i, I, e, E, AE, V, A, O, o, U, u, uniform) or tract (a CSV path with a
    column area_m2), set, noise (True/False or 'on'/'off'), seed, distance [m],
    reference_compatible, and the model options of shape (set, params, elements, anterior,
    closure_threshold, theta0, the refinements, …; one-way coupling) for the posture and the
    beam glottis. Measures that do not exist (no oscillation) are None."""
    o, settings = _phonate_options("phonate", options)
    o["lung_pressure"] = _number("lung_pressure", lung_pressure)
    a = _activations(dict(lca=lca, ia=ia, pca=pca, ct=ct, ta=ta), "phonate")
    summary, rows = _call(_vfbeam.phonate, a, o, bool(signals), settings)
    _warn(summary["warnings"])
    return _checked(PhonationResult(summary, rows, signals), check, "the phonation run")


def phonate_batch(activations, lung_pressure=800.0, threads=0, **options):
    """Phonation runs for many activation vectors (as batch: an (N, 5) array or a dict/DataFrame
    of columns) on ``threads`` C++ threads (0: one per core), the GIL released. lung_pressure: a
    number or one value per row [Pa]. Returns a dict of numpy columns: a_lca … a_ta,
    lung_pressure_pa, status, oscillates and one column per measure (NaN where it does not
    exist), so that ``pandas.DataFrame(result)`` works; ``seconds`` is the wall-clock time.
    Options as for phonate."""
    o, settings = _phonate_options("phonate_batch", options)
    rows = _activation_rows(activations)
    p = _np.broadcast_to(_np.asarray(lung_pressure, dtype=float), (len(rows),)).copy() \
        if _np.ndim(lung_pressure) == 0 else _np.asarray(lung_pressure, dtype=float)
    raw = _call(_vfbeam.phonate_batch, rows, p, _integer("threads", threads), o, settings)
    result = BatchResult(raw["columns"], raw["seconds"], threads, int(sum(s == "converged" for s in raw["columns"]["status"])))
    return result


def params(set="Alzamendi2020"):
    """The full default parameter file as a dict: the paper's beam parameters and the posture
    set ``set`` with every value (``vfbeam params``). Change values and pass it as params=.

    Its ``posture`` section names the set (``posture['set']``) and holds every value of it:
    to study another posture set, start from ``params(set=...)`` of that set (a file naming
    one set with set= another is refused; without ``posture['set']`` its values would replace
    all of the other set's)."""
    return _call(_vfbeam.params, _text("set", set))
