"""The atlas's Zarr store: one array per input coordinate and per measure, laid out as xarray
reads it (each array's dimensions in the attribute ``_ARRAY_DIMENSIONS``), chunked as the
tasks are, and an array ``chunk_done`` (one element per chunk, 1 once that chunk's values are
all written) that makes an interrupted atlas resumable.

A store is created complete in a sibling folder and renamed into place, so a path is either
absent or a whole (possibly unfinished) atlas. Chunks are written by the driver as their
tasks return (the workers need no access to the store), each array chunk atomically (Zarr's
DirectoryStore writes a file and renames it), the chunk's mark last."""

import json as _json
import os as _os
import shutil as _shutil

import numpy as _np

from .. import InvalidInputError

#: The attribute that holds an atlas's settings (and tells an atlas from other stores).
SETTINGS_KEY = "vfbeam_atlas"


def _zarr():
    import zarr
    return zarr


def is_atlas(path):
    try:
        g = _zarr().open_group(str(path), mode="r")
    except Exception:  # not a Zarr group at all
        return False
    return SETTINGS_KEY in g.attrs


def settings_of(path):
    return _json.loads(_zarr().open_group(str(path), mode="r").attrs[SETTINGS_KEY])


def create(path, design, variables, attrs):
    """A new store at `path` for `design` with `variables` ({name: (dtype, unit, text)}),
    every measure not computed yet (NaN, or -1 for the coded ones)."""
    zarr = _zarr()
    path = _os.fspath(path)
    parent = _os.path.dirname(_os.path.abspath(path))
    tmp = _os.path.join(parent, f".{_os.path.basename(path)}.creating-{_os.getpid()}")
    if _os.path.exists(tmp):
        _shutil.rmtree(tmp)
    try:
        g = zarr.open_group(tmp, mode="w")
        dims = list(design.dims)
        if design.sampled:
            g.array("sample", _np.arange(design.points), chunks=design.chunks, fill_value=None)
            g["sample"].attrs["_ARRAY_DIMENSIONS"] = ["sample"]
            for k, v in design.coords.items():
                a = g.array(k, v, chunks=design.chunks, fill_value=None)
                a.attrs.update({"_ARRAY_DIMENSIONS": ["sample"], "units": _unit(k)})
        else:
            for k in dims:
                a = g.array(k, design.coords[k], fill_value=None)
                a.attrs.update({"_ARRAY_DIMENSIONS": [k], "units": _unit(k)})
        for k, v in design.fixed.items():
            a = g.array(k, _np.array(float(v)), fill_value=None)
            a.attrs.update({"_ARRAY_DIMENSIONS": [], "units": _unit(k)})
        for target, source in design.tie.items():
            src = g[source]
            a = g.array(target, src[...], chunks=src.chunks, fill_value=None)
            a.attrs.update({"_ARRAY_DIMENSIONS": list(src.attrs["_ARRAY_DIMENSIONS"]), "units": _unit(target),
                            "tied_to": source})
        coordinates = " ".join(list(design.fixed) + list(design.tie) +
                               (list(design.coords) if design.sampled else []))
        for name, (dtype, unit, text) in variables.items():
            # Coded variables hold -1 (not computed) in every element, written here, and no
            # fill value (so xarray keeps them integers); the others' fill value is NaN.
            a = g.create(name, shape=design.shape, chunks=design.chunks, dtype=dtype,
                         fill_value=None if dtype == "i1" else _np.nan)
            if dtype == "i1":
                a[...] = -1
            a.attrs.update({"_ARRAY_DIMENSIONS": dims, "units": unit, "long_name": text})
            if coordinates:
                a.attrs["coordinates"] = coordinates
        done = g.create("chunk_done", shape=(design.n_chunks,), chunks=(1,), dtype="u1", fill_value=None)
        done[...] = 0
        done.attrs.update({"_ARRAY_DIMENSIONS": ["chunk"],
                           "long_name": "1 once every value of this chunk is written (row-major over the chunks)"})
        g.attrs.update(attrs)
        zarr.consolidate_metadata(tmp)
        if _os.path.exists(path):
            raise InvalidInputError(f"output: {path} appeared while the atlas was being created", "output")
        _os.rename(tmp, path)
    except BaseException:
        _shutil.rmtree(tmp, ignore_errors=True)
        raise


def _unit(name):
    return "Pa" if name == "lung_pressure" else "1"


class Store:
    """An atlas store open for writing chunks."""

    def __init__(self, path):
        self.path = _os.fspath(path)
        self.group = _zarr().open_group(self.path, mode="r+")

    def done(self):
        return _np.asarray(self.group["chunk_done"][...], dtype=bool)

    def write(self, region, block, values):
        """The values of one chunk ({variable: flat array}), then its mark."""
        for name, v in values.items():
            self.group[name][region] = _np.asarray(v).reshape(block)

    def mark(self, index):
        self.group["chunk_done"][index] = 1

    def finish(self, attrs):
        self.group.attrs.update(attrs)
        _zarr().consolidate_metadata(self.path)
