"""vfbeam.phonate and phonate_batch: the command line's results, the signals as numpy arrays,
null measures for a steady leak, the batch equal to the single runs, errors naming the argument."""
import math

import numpy as np
import pytest

import vfbeam
from conftest import cli_json

CASE_A = dict(lca=0.5, ia=0.5, ct=0.1, ta=0.25)
REFERENCE = dict(glottis="triangular", posture="transient", duration=0.7, analysis=0.1, noise=False,
                 reference_compatible=True)


def test_phonate_agrees_with_the_cli():
    r = vfbeam.phonate(**CASE_A, **REFERENCE)
    j = cli_json("phonate", "--lca", 0.5, "--ia", 0.5, "--ct", 0.1, "--ta", 0.25, "--glottis", "triangular",
                 "--posture", "transient", "--duration", 0.7, "--analysis", 0.1, "--noise", "off",
                 "--reference-compatible")
    assert r.status == j["status"] == "converged"
    assert r.oscillates and j["oscillates"]
    for key, value in j["measures"].items():
        assert r.measures[key] == pytest.approx(value, rel=1e-12), key
    # The specification's section-12 table: f0 124.7 Hz (1 %).
    assert r.measures["f0_hz"] == pytest.approx(124.7, rel=0.01)
    assert r.signals["Ug_m3s"].dtype == np.float64
    assert len(r.signals["t_s"]) == 30870
    assert r.signals["t_s"][-1] == pytest.approx(0.7)


def test_a_steady_leak_has_null_measures():
    r = vfbeam.phonate(ct=0.2, ta=0.2, glottis="triangular", duration=0.3, analysis=0.1, noise=False,
                       signals=False)
    assert r.status == "converged"
    assert not r.oscillates
    assert r.measures["f0_hz"] is None
    assert r.measures["flow_mean_m3s"] > 0
    assert r.signals == {}


def test_batch_equals_single_runs_on_any_thread_count():
    rows = np.array([[0.5, 0.5, 0, 0.1, 0.25], [0.7, 0.7, 0, 0.5, 0.5], [0, 0, 0, 0.2, 0.2]])
    options = dict(glottis="triangular", duration=0.3, analysis=0.1, noise=False)
    one = vfbeam.phonate_batch(rows, lung_pressure=800, threads=1, **options)
    two = vfbeam.phonate_batch(rows, lung_pressure=[800, 800, 800], threads=2, **options)
    for k, a in enumerate(rows):
        single = vfbeam.phonate(**dict(zip(vfbeam.MUSCLES, a)), signals=False, **options)
        f0 = single.measures["f0_hz"]
        for b in (one, two):
            assert bool(b["oscillates"][k]) == single.oscillates
            assert (math.isnan(b["f0_hz"][k]) if f0 is None else b["f0_hz"][k] == f0)


def test_errors_name_the_argument():
    with pytest.raises(vfbeam.InvalidInputError) as e:
        vfbeam.phonate(lung_pressure=-5)
    assert e.value.argument == "lung_pressure"
    with pytest.raises(vfbeam.InvalidInputError) as e:
        vfbeam.phonate(vowel="Q")
    assert e.value.argument == "vowel"
    with pytest.raises(vfbeam.InvalidInputError) as e:
        vfbeam.phonate(duration=0.1, analysis=0.2)
    assert e.value.argument == "analysis"
    with pytest.raises(TypeError):
        vfbeam.phonate(tempo=3)


def test_plots_of_a_phonation_run():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import vfbeam.plot
    r = vfbeam.phonate(**CASE_A, glottis="triangular", noise=False)
    ax = vfbeam.plot.waveform(r)
    assert len(ax.get_lines()) == 1
    ax = vfbeam.plot.spectrum(r, analysis=0.2)
    assert len(ax.get_lines()) == 3  # the spectrum, H1 and H2
