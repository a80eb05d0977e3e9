"""Maps of an atlas (matplotlib, imported when a map is drawn)."""

import json as _json

import numpy as _np

from .. import InvalidInputError, MUSCLES

_PATTERN_COLOURS = {"complete": "#4c72b0", "hourglass": "#dd8452", "bowed": "#55a868",
                    "posterior-opening": "#c44e52", "open": "#8172b3"}
_TRACED = {}  # the last plane's traced boundaries
_LABELS = {"lung_pressure": "lung pressure [Pa]", **{m: f"a_{m} [-]" for m in MUSCLES}}


def _axis_muscles(ds, name):
    """The muscles an axis stands for: the muscle and those tied to it."""
    if name not in MUSCLES:
        return None
    tied = [t for t, s in _tie(ds).items() if s == name]
    return tuple([name] + tied)


def _tie(ds):
    text = ds.attrs.get("tied", "")
    return dict(p.split("=") for p in text.split(",") if p)


def slice(ds, x, y, measure, ax=None, boundaries=True, resolution=0.02, **fixed):
    """A 2-D map of `measure` (a variable of the atlas, or 'pattern') over inputs `x` and `y`,
    the other varied inputs held at `fixed` (nearest grid value). The pattern is drawn in its
    categories; other measures as colours with a colour bar in their unit. With
    boundaries=True and both axes muscles, the pattern boundaries traced by continuation
    (vfbeam.boundaries, with the atlas's model options) are drawn over the map. Returns the
    matplotlib Axes."""
    import matplotlib.pyplot as plt
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch

    if measure not in ds.data_vars:
        raise InvalidInputError(f"measure: '{measure}' is not a variable of this atlas "
                                f"({', '.join(sorted(ds.data_vars))})", "measure")
    if "sample" in ds.dims:
        raise InvalidInputError("ds: a sampled atlas has no grid to slice (plot its points with a scatter)", "ds")
    for name in (x, y):
        if name not in ds.dims:
            raise InvalidInputError(f"{'x' if name == x else 'y'}: '{name}' is not a dimension of this atlas "
                                    f"({', '.join(ds.dims)})", "x" if name == x else "y")
    for k in fixed:
        if k not in ds.dims:
            raise InvalidInputError(f"{k}: not a dimension of this atlas ({', '.join(ds.dims)})", k)
    da = ds[measure].sel(**fixed, method="nearest") if fixed else ds[measure]
    left = [d for d in da.dims if d not in (x, y)]
    if left:
        raise InvalidInputError(f"fixed: give a value for {', '.join(left)} (e.g. {left[0]}=…)", "fixed")
    da = da.transpose(y, x)
    xs, ys = ds[x].values, ds[y].values
    values = da.values
    if ax is None:
        _, ax = plt.subplots(figsize=(5.5, 4.5))
    if measure == "pattern":
        codes = _json.loads(ds.attrs["pattern_codes"])
        names = sorted(codes, key=codes.get)
        cmap = ListedColormap(["#dddddd"] + [_PATTERN_COLOURS.get(n, "#999999") for n in names])
        norm = BoundaryNorm(_np.arange(-1.5, len(names), 1.0), cmap.N)
        ax.pcolormesh(xs, ys, values, cmap=cmap, norm=norm, shading="nearest")
        present = sorted(set(int(v) for v in _np.unique(values)))
        handles = [Patch(color=_PATTERN_COLOURS.get(n, "#999999"), label=n) for n in names if codes[n] in present]
        if -1 in present:
            handles.append(Patch(color="#dddddd", label="no shape"))
        ax.legend(handles=handles, loc="upper right", fontsize=8, framealpha=0.9)
    else:
        mesh = ax.pcolormesh(xs, ys, values.astype(float), shading="nearest", cmap="viridis")
        unit = ds[measure].attrs.get("units", "")
        plt.colorbar(mesh, ax=ax, label=f"{measure} [{unit}]" if unit and unit != "1" else measure)
    if boundaries:
        _draw_boundaries(ax, ds, x, y, fixed, resolution)
    ax.set_xlabel(_axis_label(ds, x))
    ax.set_ylabel(_axis_label(ds, y))
    held = ", ".join(f"{k} = {float(ds[k].sel({k: v}, method='nearest')):g}" for k, v in fixed.items())
    ax.set_title(measure + (f" ({held})" if held else ""), fontsize=10)
    return ax


def _axis_label(ds, name):
    muscles = _axis_muscles(ds, name)
    if muscles is None:
        return _LABELS.get(name, name)
    return " = ".join(f"a_{m}" for m in muscles) + " [-]"


def _draw_boundaries(ax, ds, x, y, fixed, resolution):
    import vfbeam
    xm, ym = _axis_muscles(ds, x), _axis_muscles(ds, y)
    if xm is None or ym is None:
        return  # the lung pressure does not change the rest shape: no pattern boundary along it
    settings = _json.loads(ds.attrs["vfbeam_atlas"])
    held = {}
    for m in MUSCLES:
        if m in xm or m in ym:
            continue
        if m in fixed:
            held[m] = float(ds[m].sel({m: fixed[m]}, method="nearest"))
        elif m in ds.coords or m in ds:
            v = ds[m]
            if v.ndim == 0:
                held[m] = float(v)
    xr_ = (float(ds[x].min()), float(ds[x].max()))
    yr_ = (float(ds[y].min()), float(ds[y].max()))
    if not (xr_[0] < xr_[1] and yr_[0] < yr_[1]):
        return
    key = (_json.dumps(settings["model"], sort_keys=True), xm, ym, xr_, yr_, tuple(sorted(held.items())), resolution)
    b = _TRACED.get(key)
    if b is None:
        b = vfbeam.boundaries(x=xm, y=ym, x_range=xr_, y_range=yr_, fixed=held, resolution=resolution,
                              **settings["model"])
        _TRACED.clear()  # one plane at a time: the panels of one figure share it
        _TRACED[key] = b
    for c in b.curves:
        ax.plot(c["a_x"], c["a_y"], color="black", lw=1.2)
