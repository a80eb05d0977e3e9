"""vfbeam.beam and vfbeam.posture: the CLI's results to the last printed digit, numpy types."""
import numpy as np
import pytest

import vfbeam
from conftest import cli_json, read_csv, run_cli, same_numbers

BEAM_CASES = [
    (0.1, 0.05, 0.3, {}),
    (0.0, 0.1, 0.5, {"elements": 64, "anterior": "simplified"}),
    (-0.2, 0.02, 0.0, {"closure_threshold": 2e-4, "theta0": 0.2}),
    (-0.3685, 0.1833, 1.0, {"foundation": 1e4, "posterior_spring": 0.02}),
    (-0.1786, 0.0249, 0.1, {"beam_theory": "timoshenko", "foundation": 5e3, "posterior_spring": 0.01,
                            "poisson": 0.45, "shear_correction": 0.8}),
]


def beam_flags(strain, theta_g, a_ta, options):
    flags = ["beam", "--strain", repr(strain), "--theta-g", repr(theta_g), "--a-ta", repr(a_ta)]
    for key, value in options.items():
        flags += ["--" + key.replace("_", "-"), repr(value) if not isinstance(value, str) else value]
    return flags


@pytest.mark.parametrize("strain,theta_g,a_ta,options", BEAM_CASES)
def test_beam_agrees_with_the_cli(strain, theta_g, a_ta, options):
    r = vfbeam.beam(strain, theta_g, a_ta, **options)
    assert r.to_dict() == cli_json(*beam_flags(strain, theta_g, a_ta, options))
    csv = read_csv(run_cli(*beam_flags(strain, theta_g, a_ta, options), "--format", "csv")[1])
    for name in vfbeam.BeamResult.FIELDS:
        assert same_numbers(getattr(r, name), csv[name]), name


def test_beam_result_types_and_attributes():
    r = vfbeam.beam(0.1, 0.05, 0.3, elements=50)
    assert r.status == "converged" and r.succeeded
    for name in vfbeam.BeamResult.FIELDS:
        a = getattr(r, name)
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (51,)
    assert r.x[0] == 0.0 and r.x[-1] == pytest.approx(r.length)
    assert set(r.gap_profile) == {"s", "gap"} and r.gap_profile["s"].shape == (21,)
    for key in r.to_dict():
        assert hasattr(r, key)
    assert r.pattern in ("complete", "open", "posterior-opening", "bowed", "hourglass", "anterior-opening")


def test_beam_not_converged_is_a_status_and_raises_only_when_asked():
    r = vfbeam.beam(0.0, 0.1, 0.5, max_newton_iterations=1)
    assert r.status == "max_iterations" and not r.succeeded
    with pytest.raises(vfbeam.NotConvergedError) as e:
        vfbeam.beam(0.0, 0.1, 0.5, max_newton_iterations=1, check=True)
    assert e.value.result.status == "max_iterations"


@pytest.mark.parametrize("method", ["static", "dynamic", "fixed-step"])
def test_posture_agrees_with_the_cli(method):
    kwargs = dict(lca=0.5, ia=0.4, ct=0.2, ta=0.1)
    flags = ["posture", "--lca", "0.5", "--ia", "0.4", "--ct", "0.2", "--ta", "0.1", "--method", method]
    if method == "fixed-step":
        kwargs["fs"] = 4000.0
        flags += ["--fs", "4000"]
    p = vfbeam.posture(method=method, **kwargs)
    assert p.to_dict() == cli_json(*flags)
    assert p.method == method and p.status in ("converged", "sliding_equilibrium")
    assert isinstance(p.theta_g, float) and p.activations == {"lca": 0.5, "ia": 0.4, "pca": 0.0, "ct": 0.2, "ta": 0.1}


def test_posture_trajectory_matches_the_cli_file(tmp_path):
    p = vfbeam.posture(lca=0.5, method="dynamic", trajectory_interval=0.01)
    out = tmp_path / "t.csv"
    run_cli("posture", "--lca", "0.5", "--method", "dynamic", "--trajectory", out, "--trajectory-interval", "0.01")
    csv = read_csv(out.read_text())
    assert list(p.trajectory) == list(csv)
    for name, column in p.trajectory.items():
        assert column.dtype == np.float64
        assert same_numbers(column, csv[name]), name


@pytest.mark.parametrize("set_name", ["Alzamendi2020", "Titze2006", "Palaparthi2019"])
def test_posture_sets(set_name):
    p = vfbeam.posture(lca=0.3, set=set_name)
    assert p.set == set_name
    assert p.to_dict() == cli_json("posture", "--lca", "0.3", "--set", set_name)
