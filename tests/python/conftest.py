"""Shared helpers of the Python package's tests: the vfbeam executable (for agreement with the
command line) and CSV reading. CTest sets VFBEAM_EXECUTABLE and PYTHONPATH; by hand:
PYTHONPATH=build/python VFBEAM_EXECUTABLE=build/apps/vfbeam /usr/bin/python3 -m pytest tests/python
"""
import csv
import io
import json
import math
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def executable():
    exe = os.environ.get("VFBEAM_EXECUTABLE") or str(ROOT / "build" / "apps" / "vfbeam")
    if not os.path.exists(exe):
        # A failure, not a skip: the tests that compare with the command line must run.
        pytest.fail(f"the vfbeam executable is not at {exe} (build it, or set VFBEAM_EXECUTABLE)")
    return exe


def run_cli(*args, check=True):
    """Runs `vfbeam ARGS`; returns (exit code, stdout, stderr)."""
    p = subprocess.run([executable(), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"vfbeam {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(run_cli(*args)[1])


def read_csv(text):
    """CSV text -> {column: list of str}."""
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    return {name: [r[k] for r in body] for k, name in enumerate(header)}


def as_number(field):
    return math.nan if field == "" else float(field)


def same_numbers(array, fields):
    """True when every entry of the numpy array equals the CSV field to the last digit (an empty
    field is NaN)."""
    if len(array) != len(fields):
        return False
    for a, f in zip(array.tolist(), fields):
        b = as_number(f)
        if not ((math.isnan(a) and math.isnan(b)) or a == b):
            return False
    return True
