"""Figures of vfbeam results with matplotlib, as the paper (and ``vfbeam paper``) draws them.

    >>> import vfbeam, vfbeam.plot
    >>> b = vfbeam.sweep(start={}, end={"ta": 1}, at=[0, 0.5, 1])
    >>> ax = vfbeam.plot.shapes(b)            # glottal shapes at λ = 0, 0.5, 1
    >>> ax = vfbeam.plot.moments(b, against="a_ta")

matplotlib is imported when a function is called, not with the package: ``import vfbeam``
works without it. The results are in SI units (m, N·m); the figures show mm and mN·m (= N·mm).
Each function draws into ``ax`` (a new figure when None) and returns the Axes.
"""

import numbers as _numbers
import warnings as _warnings

import numpy as _np

__all__ = ["shapes", "moments", "waveform", "spectrum", "MOMENTS"]

#: The induced moment columns of a branch (N·m) and their legend labels.
MOMENTS = (("M_ta", "M_ta (TA)"), ("M_muc", "M_muc (mucosa)"), ("M_r", "M_r (rotation)"))


def _pyplot():
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the installation
        raise ImportError("vfbeam.plot needs matplotlib (e.g. apt install python3-matplotlib)") from e
    return plt


def _axes(ax, figsize):
    if ax is not None:
        return ax
    plt = _pyplot()
    _, ax = plt.subplots(figsize=figsize)
    return ax


def _beam_of(result):
    """The BeamResult of a BeamResult or a Shape (None when the Shape's posture failed)."""
    if hasattr(result, "x1") and hasattr(result, "x2"):
        return result
    if hasattr(result, "beam") and hasattr(result, "posture"):
        return result.beam
    raise TypeError(f"plot.shapes: expected a BeamResult, a Shape or a Branch, got {type(result).__name__}")


_MUSCLES = ("lca", "ia", "pca", "ct", "ta")


def _activations_text(activations, muscles=_MUSCLES):
    """'a_lca = a_ia = 0.6, a_ta = 0.1': the muscles given, those of equal value named together
    ('rest' when all are 0)."""
    groups = []
    for m in muscles:
        v = float(activations.get(m, 0.0))
        if muscles is _MUSCLES and v == 0.0:
            continue
        for g in groups:
            if g[1] == v:
                g[0].append(m)
                break
        else:
            groups.append(([m], v))
    if not groups:
        return "rest"
    return ", ".join(" = ".join(f"a_{m}" for m in names) + f" = {v:.4g}" for names, v in groups)


def _default_label(result, beam, index):
    pattern = getattr(beam, "pattern", None)
    activations = getattr(result, "activations", None)
    if isinstance(activations, dict):
        head = _activations_text(activations)
    else:
        lam = getattr(beam, "lambda", None)
        head = f"λ = {lam:.4g}" if isinstance(lam, _numbers.Real) else f"#{index + 1}"
    return f"{head} ({pattern})" if pattern else head


def _entries(results, labels):
    """(label, result) pairs from a result, a sequence, a dict {label: result} or a Branch."""
    if hasattr(results, "profiles") and hasattr(results, "points"):  # a Branch: its profiles by λ
        branch = results
        varying = [m for m in _MUSCLES if branch.start.get(m, 0.0) != branch.end.get(m, 0.0)]

        def at(lam):
            return {m: branch.start.get(m, 0.0) + lam * (branch.end.get(m, 0.0) - branch.start.get(m, 0.0))
                    for m in _MUSCLES}

        results = {f"{_activations_text(at(lam), varying)} ({branch.profiles[lam].pattern})": branch.profiles[lam]
                   for lam in sorted(branch.profiles)}
    if isinstance(results, dict):
        pairs = [(str(k), v) for k, v in results.items()]
    else:
        if not isinstance(results, (list, tuple)):
            results = [results]
        pairs = [(None, r) for r in results]
    if labels is not None:
        labels = [labels] if isinstance(labels, str) else list(labels)
        if len(labels) != len(pairs):
            raise ValueError(f"plot.shapes: {len(labels)} labels for {len(pairs)} results")
        pairs = [(str(label), r) for label, (_, r) in zip(labels, pairs)]
    return pairs


def shapes(results, ax=None, labels=None, *, title=None, legend=True, **line_options):
    """Draw glottal shapes as the paper does: both vocal folds, x2 and -x2 (mm, the half-gap
    from the medial plane; negative means overlap) against x1 (mm, along the medial plane
    from the anterior commissure to the posterior end), in one colour per result with its
    label once in the legend, at equal scales on both axes.

    results: a BeamResult, a Shape (its ``beam``), a list of them, a dict {label: result}, or
    a Branch (its profiles, in the order of λ). A Shape without a beam solution (the posture
    failed) is skipped with a warning.
    labels: legend labels, one per result (default: the dict's keys, else "λ = … (pattern)"
    for branch profiles and "#k (pattern)" otherwise).
    title: the Axes' title; legend: draw the legend; line_options: passed to ``ax.plot``.

    Draws two lines per result (the fold at +x2 first, then the one at -x2) and returns the
    matplotlib Axes (a new figure when ``ax`` is None).
    """
    pairs = _entries(results, labels)
    ax = _axes(ax, (9.0, 4.6))
    for index, (label, result) in enumerate(pairs):
        beam = _beam_of(result)
        if beam is None:
            _warnings.warn(f"plot.shapes: result {index + 1} has no beam solution (status "
                           f"{getattr(result, 'status', '?')!r}); skipped", RuntimeWarning, stacklevel=2)
            continue
        if label is None:
            label = _default_label(result, beam, index)
        x1 = 1e3 * _np.asarray(beam.x1, dtype=float)
        x2 = 1e3 * _np.asarray(beam.x2, dtype=float)
        (upper,) = ax.plot(x1, x2, label=label, **line_options)
        options = dict(line_options)
        options["color"] = upper.get_color()
        ax.plot(x1, -x2, label="_nolegend_", **options)
    ax.set_xlabel("x1 (mm)")
    ax.set_ylabel("x2 (mm)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, linewidth=0.4, alpha=0.5)
    if title is not None:
        ax.set_title(title)
    if legend and pairs:
        ax.legend(fontsize="small", loc="best")
    return ax


def _against(points, against, n):
    """The x values and axis label of a moments plot."""
    if against is None:
        return _np.asarray(points["lambda"], dtype=float), "λ (path parameter)"
    if isinstance(against, str):
        name = against
        if name not in points and ("a_" + name) in points:  # 'ta' means 'a_ta'
            name = "a_" + name
        if name not in points:
            raise KeyError(f"plot.moments: the branch has no column {against!r}; its columns are "
                           f"{', '.join(points)}")
        x = _np.asarray(points[name], dtype=float)
        units = {"strain": "strain (-)", "theta_g": "θ_G (rad)", "lambda": "λ (path parameter)"}
        return x, units.get(name, name)
    x = _np.asarray(against, dtype=float)
    if x.shape != (n,):
        raise ValueError(f"plot.moments: against has shape {x.shape}, the branch has {n} points")
    return x, None


def moments(branch, ax=None, against=None, *, total=False, title=None, legend=True, **line_options):
    """Draw the moments the layers induce along a traced branch, as the paper does: M_ta (TA
    muscle), M_muc (mucosa) and M_r (rotational spring), shown in mN·m (= N·mm; the branch
    columns are N·m), against the path parameter λ or another quantity.

    branch: a Branch from ``vfbeam.sweep`` (or a dict of columns with M_ta, M_muc, M_r and
    lambda, as ``branch.points``).
    against: None (λ), the name of a branch column ('a_ta', 'a_pca', 'strain', …; a muscle
    name such as 'ta' means 'a_ta'), or an array with one x value per branch point (the
    x label is then left to the caller).
    total: also draw the sum M_ta + M_muc + M_r (dashed grey), as ``vfbeam paper`` does.
    title, legend, line_options: as for ``shapes``.

    Draws three lines (four with total) in the branch's traced order and returns the Axes.
    """
    points = branch.points if hasattr(branch, "points") else branch
    missing = [name for name, _ in MOMENTS if name not in points]
    if missing:
        raise KeyError(f"plot.moments: no column {', '.join(missing)} (expected a Branch or its points)")
    n = len(_np.atleast_1d(points[MOMENTS[0][0]]))
    x, xlabel = _against(points, against, n)
    ax = _axes(ax, (8.2, 4.6))
    values = {name: 1e3 * _np.asarray(points[name], dtype=float) for name, _ in MOMENTS}
    for name, label in MOMENTS:
        ax.plot(x, values[name], label=label, **line_options)
    if total:
        options = dict(line_options)
        options.setdefault("color", "#444444")
        options.setdefault("linestyle", "--")
        ax.plot(x, sum(values.values()), label="M_ta + M_muc + M_r", **options)
    if xlabel is not None:
        ax.set_xlabel(xlabel)
    ax.set_ylabel("moment (mN·m)")
    ax.grid(True, linewidth=0.4, alpha=0.5)
    if title is not None:
        ax.set_title(title)
    if legend:
        ax.legend(fontsize="small", loc="best")
    return ax


def _phonation_signals(result):
    signals = getattr(result, "signals", None)
    if not signals:
        raise ValueError("the result holds no signals: run vfbeam.phonate(..., signals=True)")
    return signals


def waveform(result, ax=None, *, cycles=4, title=None, legend=True):
    """The last ``cycles`` cycles of a vfbeam.phonate result: glottal area a_g (mm²) and total
    flow U (ml/s, right axis) against time (ms)."""
    s = _phonation_signals(result)
    ax = _axes(ax, (7, 3.5))
    f0 = result.measures.get("f0_hz") or 100.0
    t = s["t_s"]
    keep = t >= t[-1] - cycles / f0
    ax.plot(1e3 * t[keep], 1e6 * s["a_g_m2"][keep], color="C0", label="area a_g")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("glottal area [mm²]")
    right = ax.twinx()
    right.plot(1e3 * t[keep], 1e6 * s["Ut_m3s"][keep], color="C1", label="flow U")
    right.set_ylabel("flow [ml/s]")
    if legend:
        lines = ax.get_lines() + right.get_lines()
        ax.legend(lines, [line.get_label() for line in lines], loc="upper right")
    ax.set_title(title if title is not None else "glottal area and flow")
    return ax


def spectrum(result, ax=None, *, analysis=0.2, fmax=3000.0, title=None):
    """The Hann-windowed spectrum of the flow over the last ``analysis`` seconds of a
    vfbeam.phonate result (dB re its maximum), up to ``fmax`` Hz, with H1 and H2 marked."""
    s = _phonation_signals(result)
    ax = _axes(ax, (7, 3.5))
    fs = 1.0 / (s["t_s"][1] - s["t_s"][0])
    n = min(len(s["t_s"]), int(round(analysis * fs)))
    u = s["Ut_m3s"][-n:]
    u = (u - u.mean()) * _np.hanning(len(u))
    nfft = 1 << int(_np.ceil(_np.log2(4 * len(u))))
    spec = _np.abs(_np.fft.rfft(u, nfft))
    f = _np.fft.rfftfreq(nfft, 1.0 / fs)
    level = 20 * _np.log10(_np.maximum(spec, 1e-12 * spec.max()) / spec.max())
    keep = f <= fmax
    ax.plot(f[keep], level[keep], color="C1")
    f0 = result.measures.get("f0_hz")
    if f0:
        for h in (1, 2):
            band = (f > (h - 0.05) * f0) & (f < (h + 0.05) * f0)
            if band.any():
                k = _np.flatnonzero(band)[_np.argmax(level[band])]
                ax.plot(f[k], level[k], "o", color="C3")
                ax.annotate(f"H{h}", (f[k], level[k]), textcoords="offset points", xytext=(4, 4))
    ax.set_xlabel("f [Hz]")
    ax.set_ylabel("level [dB re max]")
    ax.set_title(title if title is not None else "flow spectrum")
    return ax
