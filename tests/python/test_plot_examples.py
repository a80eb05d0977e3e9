"""vfbeam.plot and the examples (examples/paper_figures.py, examples/pattern_map_study.py).

Run with the built package on the path:
    PYTHONPATH=build/python /usr/bin/python3 -m pytest -q tests/python/test_plot_examples.py
"""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import vfbeam  # noqa: E402
import vfbeam.plot  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
ELEMENTS = 32  # a coarse mesh keeps the sweeps fast


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def branch():
    b = vfbeam.sweep(start={}, end={"ta": 1.0}, at=[0.0, 0.5, 1.0], elements=ELEMENTS)
    assert b.status == "finished", b.message
    return b


def _legend_texts(ax):
    legend = ax.get_legend()
    return [t.get_text() for t in legend.get_texts()] if legend is not None else []


def _environment():
    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    return env


def _assert_png(path):
    assert path.is_file(), f"{path} was not written"
    data = path.read_bytes()
    assert len(data) > 1000, f"{path} is only {len(data)} bytes"
    assert data[:8] == PNG_SIGNATURE, f"{path} is not a PNG"


# ---- vfbeam.plot ---------------------------------------------------------------------------

def test_shapes_draws_both_folds_of_each_result():
    a = vfbeam.shape(lca=0.6, ia=0.6, ta=0.1, elements=ELEMENTS)
    b = vfbeam.shape(ta=1.0, elements=ELEMENTS)
    assert a.beam is not None and b.beam is not None
    ax = vfbeam.plot.shapes([a, b.beam])  # a Shape and a BeamResult
    assert isinstance(ax, matplotlib.axes.Axes)
    assert len(ax.lines) == 4
    upper, lower = ax.lines[0], ax.lines[1]
    np.testing.assert_allclose(upper.get_xdata(), 1e3 * a.beam.x1)
    np.testing.assert_allclose(upper.get_ydata(), 1e3 * a.beam.x2)
    np.testing.assert_allclose(lower.get_ydata(), -1e3 * a.beam.x2)
    assert upper.get_color() == lower.get_color()
    assert ax.lines[2].get_color() != upper.get_color()
    assert ax.get_xlabel() == "x1 (mm)" and ax.get_ylabel() == "x2 (mm)"
    assert len(_legend_texts(ax)) == 2  # each result once
    assert a.beam.pattern in _legend_texts(ax)[0]


def test_shapes_takes_a_dict_of_labels_an_axes_and_a_branch(branch):
    fig, ax = plt.subplots()
    results = {"λ = 0": branch.profiles[min(branch.profiles)], "λ = 1": branch.profiles[max(branch.profiles)]}
    assert vfbeam.plot.shapes(results, ax=ax) is ax
    assert len(ax.lines) == 4
    assert _legend_texts(ax) == ["λ = 0", "λ = 1"]
    ax = vfbeam.plot.shapes(branch, labels=["a", "b", "c"])
    assert len(ax.lines) == 6 and _legend_texts(ax) == ["a", "b", "c"]
    with pytest.raises(ValueError):
        vfbeam.plot.shapes(results, labels=["only one"])


def test_moments_draws_the_three_moments(branch):
    ax = vfbeam.plot.moments(branch)
    assert isinstance(ax, matplotlib.axes.Axes)
    assert len(ax.lines) == 3
    n = len(branch.points["lambda"])
    np.testing.assert_allclose(ax.lines[0].get_xdata(), branch.points["lambda"])
    np.testing.assert_allclose(ax.lines[0].get_ydata(), 1e3 * branch.points["M_ta"])
    np.testing.assert_allclose(ax.lines[1].get_ydata(), 1e3 * branch.points["M_muc"])
    np.testing.assert_allclose(ax.lines[2].get_ydata(), 1e3 * branch.points["M_r"])
    assert all(len(line.get_xdata()) == n for line in ax.lines)
    assert len(_legend_texts(ax)) == 3


def test_moments_against_an_activation_and_with_the_total(branch):
    fig, ax = plt.subplots()
    assert vfbeam.plot.moments(branch, ax=ax, against="a_ta", total=True) is ax
    assert len(ax.lines) == 4
    np.testing.assert_allclose(ax.lines[0].get_xdata(), branch.points["a_ta"])
    total = 1e3 * (branch.points["M_ta"] + branch.points["M_muc"] + branch.points["M_r"])
    np.testing.assert_allclose(ax.lines[3].get_ydata(), total)
    assert ax.get_xlabel() == "a_ta"
    ax = vfbeam.plot.moments(branch, against="ta")  # a muscle's name means its column
    np.testing.assert_allclose(ax.lines[0].get_xdata(), branch.points["a_ta"])
    with pytest.raises(KeyError):
        vfbeam.plot.moments(branch, against="no_such_column")


def test_import_vfbeam_does_not_import_matplotlib():
    code = "import sys, vfbeam; assert 'matplotlib' not in sys.modules, 'matplotlib imported'; print('ok')"
    r = subprocess.run([sys.executable, "-c", code], env=_environment(), capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "ok"


# ---- the examples --------------------------------------------------------------------------

def test_paper_figures_writes_ten_pngs(tmp_path):
    out = tmp_path / "figures"
    r = subprocess.run([sys.executable, str(EXAMPLES / "paper_figures.py"), str(out), "--elements", str(ELEMENTS),
                        "--dpi", "60"], env=_environment(), capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    printed = [Path(line) for line in r.stdout.splitlines() if line.strip()]
    ids = ("1_lca_ia", "2_ta", "3_ta_hourglass", "4_adductors", "5_pca")
    expected = [out / f"{i}_{kind}.png" for i in ids for kind in ("shapes", "moments")]
    assert sorted(printed) == sorted(expected)
    for path in expected:
        _assert_png(path)


def test_pattern_map_study_writes_the_map_and_the_csv(tmp_path):
    out = tmp_path / "map"
    n = 6
    r = subprocess.run([sys.executable, str(EXAMPLES / "pattern_map_study.py"), str(out), "--n", str(n),
                        "--threads", "2"], env=_environment(), capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"rows: {n * n}" in r.stdout
    assert "seconds:" in r.stdout and "patterns:" in r.stdout
    _assert_png(out / "pattern_map.png")
    lines = (out / "pattern_map.csv").read_text().splitlines()
    assert len(lines) == n * n + 1
    header = lines[0].split(",")
    assert header[:6] == ["row", "a_lca", "a_ia", "a_pca", "a_ct", "a_ta"] and "pattern" in header
    first = dict(zip(header, lines[1].split(",")))
    last = dict(zip(header, lines[-1].split(",")))
    assert float(first["a_lca"]) == 0.0 and float(first["a_ta"]) == 0.0
    assert float(last["a_lca"]) == float(last["a_ia"]) == 1.0 and float(last["a_ta"]) == 1.0
    # The counts printed agree with the CSV.
    patterns = [dict(zip(header, line.split(",")))["pattern"] for line in lines[1:]]
    printed = r.stdout.split("patterns:")[1].splitlines()[0]
    for name in set(p for p in patterns if p):
        assert f"{name} {patterns.count(name)}" in printed
