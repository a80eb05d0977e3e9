"""What an atlas records at each point, and the task that computes it for a chunk of points
with the library's batch calls (``vfbeam.batch`` for the shape, ``vfbeam.phonate_batch`` for
the voice), on one thread: a Dask worker runs one task per thread."""

import numpy as _np

import vfbeam as _vfbeam

#: The glottal patterns' codes in the `pattern` variable (-1: no usable shape at that point).
PATTERN_CODES = {"complete": 0, "hourglass": 1, "bowed": 2, "posterior-opening": 3, "open": 4}
#: The codes of `shape_status` (the coupled solve's status; -1: not computed yet).
SHAPE_STATUS_CODES = {"converged": 0, "precision_limited": 1, "precision_insufficient": 2, "max_iterations": 3,
                      "line_search_failed": 4, "linear_solver_failed": 5, "time_limit": 6, "non_finite": 7,
                      "sliding_equilibrium": 8, "interrupted": 9, "homotopy_failed": 10, "other": 99}
#: The codes of `voice_status` (the phonation run's status; -1: not computed yet).
VOICE_STATUS_CODES = {"converged": 0, "unstable": 1, "failed": 2, "other": 99}
NOT_COMPUTED = -1

#: The shape's variables: name → (batch column, unit, description).
SHAPE_VARIABLES = {
    "pattern": ("pattern", "", "glottal pattern (codes in the attribute pattern_codes; -1 none)"),
    "gap_area_m2": ("gap_area", "m2", "glottal gap area of the rest shape"),
    "max_gap_m": ("max_gap", "m", "largest half-gap along the fold"),
    "posterior_gap_m": ("posterior_gap", "m", "half-gap at the vocal process"),
    "contact_length_m": ("contact_length", "m", "length of the fold in contact at the midline"),
    "strain": ("strain", "1", "mean strain of the fold, from the posture"),
    "theta_g": ("theta_g", "rad", "glottal half-angle at the vocal process, from the posture"),
    "discretisation_error_m": ("discretisation_error_m", "m", "estimated discretisation error of the beam shape"),
    "shape_status": ("status", "", "status of the coupled solve (codes in the attribute shape_status_codes)"),
}

#: Units of the phonation measures, by their JSON names (vfbeam phonate).
_VOICE_UNITS = {"f0_hz": "Hz", "jitter": "1", "area_max_m2": "m2", "area_min_m2": "m2", "membranous_area_min_m2": "m2",
                "closed_fraction": "1", "flow_mean_m3s": "m3 s-1", "flow_min_m3s": "m3 s-1", "flow_max_m3s": "m3 s-1",
                "flow_ac_m3s": "m3 s-1", "mfdr_m3s2": "m3 s-2", "h1_h2_db": "dB", "open_quotient": "1",
                "speed_quotient": "1", "closing_quotient": "1", "naq": "1", "shimmer": "dB",
                "subglottal_pressure_pa": "Pa", "collision_pressure_max_pa": "Pa", "vocal_efficiency": "1",
                "spl_db": "dB", "spl_lips_db": "dB", "cpp_db": "dB"}
_PHONATE_COLUMNS_NOT_MEASURES = ("a_lca", "a_ia", "a_pca", "a_ct", "a_ta", "lung_pressure_pa", "status", "oscillates")


def voice_measure_names(columns=None):
    """The phonation measures' JSON names: the measure columns of ``vfbeam.phonate_batch``'s
    result `columns` (by default, of a call on no rows)."""
    if columns is None:
        columns = _vfbeam.phonate_batch(_np.zeros((0, 5)), lung_pressure=_np.zeros(0), threads=1)
    return tuple(k for k in columns if k not in _PHONATE_COLUMNS_NOT_MEASURES)


def variables(measures, voice_names):
    """{name: (dtype, unit, description)} of the variables the measures record."""
    out = {}
    if "shape" in measures:
        for name, (_, unit, text) in SHAPE_VARIABLES.items():
            kind = "i1" if name in ("pattern", "shape_status") else "f8"
            out[name] = (kind, unit, text)
    if "voice" in measures:
        for name in voice_names:
            out[name] = ("f8", _VOICE_UNITS.get(name, ""), f"phonation measure {name} (NaN: does not exist)")
        out["oscillates"] = ("i1", "", "the folds oscillate (1), do not (0), not computed (-1)")
        out["voice_status"] = ("i1", "", "status of the phonation run (codes in the attribute voice_status_codes)")
    return out


def ready():
    """True on a worker that can import the package (its version)."""
    return _vfbeam.__version__


def _codes(values, table):
    other = table["other"]
    return _np.array([table.get(str(v), other) for v in values], dtype="i1")


def solve_points(job, inputs):
    """The measures at the points `inputs` ({input: 1-D array}, as Design.inputs) with the
    library's batch calls on one thread: {variable: 1-D array}. `job` holds `measures` and the
    keyword options of the calls (`model`, `phonation`). Every point gets a value: a failed
    solve is its status, with NaN measures."""
    acts = _np.column_stack([inputs[m] for m in _vfbeam.MUSCLES])
    out = {}
    if "shape" in job["measures"]:
        # The shape does not depend on the lung pressure: one solve per distinct activation vector.
        unique, inverse = _np.unique(acts, axis=0, return_inverse=True) if len(acts) else (acts, _np.zeros(0, int))
        inverse = _np.asarray(inverse).reshape(-1)
        r = _vfbeam.batch(unique, threads=1, **job["model"])
        for name, (column, _, _) in SHAPE_VARIABLES.items():
            col = r[column]
            if name == "pattern":
                v = _np.array([PATTERN_CODES.get(str(p), NOT_COMPUTED) for p in col], dtype="i1")
            elif name == "shape_status":
                v = _codes(col, SHAPE_STATUS_CODES)
            else:
                v = _np.asarray(col, dtype=float)
            out[name] = v[inverse]
    if "voice" in job["measures"]:
        r = _vfbeam.phonate_batch(acts, lung_pressure=inputs["lung_pressure"], threads=1, **job["model"],
                                  **job["phonation"])
        for name in job["voice_names"]:
            out[name] = _np.asarray(r[name], dtype=float)
        out["oscillates"] = _np.asarray(r["oscillates"], dtype="i1")
        out["voice_status"] = _codes(r["status"], VOICE_STATUS_CODES)
    return out
