"""Errors name the argument; params() and params= agree with the CLI's parameter file."""
import json

import numpy as np
import pytest

import vfbeam
from conftest import cli_json


@pytest.mark.parametrize("call,argument", [
    (lambda: vfbeam.shape(lca=1.5), "lca"),
    (lambda: vfbeam.shape(ta=float("nan")), "ta"),
    (lambda: vfbeam.posture(ct=-0.1), "ct"),
    (lambda: vfbeam.shape(elements=0), "elements"),
    (lambda: vfbeam.shape(elements=vfbeam.max_elements + 1), "elements"),
    (lambda: vfbeam.shape(elements=2.5), "elements"),
    (lambda: vfbeam.shape(closure_threshold=-1.0), "closure_threshold"),
    (lambda: vfbeam.shape(foundation=-1.0), "foundation"),
    (lambda: vfbeam.shape(beam_theory="thick"), "beam_theory"),
    (lambda: vfbeam.beam(0.1, 0.1, 0.1, poisson=0.5), "poisson"),
    (lambda: vfbeam.shape(shear_correction=0.0), "shear_correction"),
    (lambda: vfbeam.beam(0.1, 0.1, 0.1, posterior_spring=5.0), "posterior_spring"),
    (lambda: vfbeam.shape(anterior="middle"), "anterior"),
    (lambda: vfbeam.shape(set="Nobody"), "set"),
    (lambda: vfbeam.shape(theta0="rest"), "theta0"),
    (lambda: vfbeam.shape(theta0=3.0), "theta0"),
    (lambda: vfbeam.shape(collision="maybe"), "collision"),
    (lambda: vfbeam.posture(method="implicit"), "method"),
    (lambda: vfbeam.posture(method="fixed-step", fs=10.0), "fs"),
    (lambda: vfbeam.posture(method="fixed-step", duration=-1.0), "duration"),
    (lambda: vfbeam.posture(trajectory_interval=0.01), "trajectory_interval"),
    (lambda: vfbeam.beam(-2.0, 0.1, 0.1), "strain"),
    (lambda: vfbeam.beam(0.1, 2.0, 0.1), "theta_g"),
    (lambda: vfbeam.beam(0.1, 0.1, 1.1), "a_ta"),
    (lambda: vfbeam.beam(0.1, 0.1, 0.1, tolerance=1.0), "tolerance"),
    (lambda: vfbeam.sweep(start={"ta": 0}, end={"ta": 1}, max_step=0.0), "max_step"),
    (lambda: vfbeam.sweep(start={"tx": 0}), "start"),
    (lambda: vfbeam.sweep(at=[1.5]), "at"),
    (lambda: vfbeam.batch([[0, 0, 0, 0, 2]]), "activations"),
    (lambda: vfbeam.batch([[0, 0, 0], [0, 0]]), "activations"),
    (lambda: vfbeam.batch([["x", 0, 0, 0, 0]]), "activations"),
    (lambda: vfbeam.batch({"lca": [0.1], "LCA": [0.9]}), "activations"),
    (lambda: vfbeam.batch({"lca": [0.1, 0.2], "ta": [0.1]}), "activations"),
    (lambda: vfbeam.shape(elements=2**70), "elements"),
    (lambda: vfbeam.shape(elements=1e30), "elements"),
    (lambda: vfbeam.batch([[0, 0, 0, 0, 0]], threads=2**70), "threads"),
    (lambda: vfbeam.sweep(end={"ta": 1.5}), "end.ta"),
    (lambda: vfbeam.sweep(start=[0, 0, 0, 0, 0]), "start"),
    (lambda: vfbeam.shape(params={"beam": {"L0_m": float("nan")}}), "beam.L0_m"),
    (lambda: vfbeam.shape(params={"beam": {"L0_m": object()}}), "beam.L0_m"),
    (lambda: vfbeam.batch([[0, 0, 0]]), "activations"),
    (lambda: vfbeam.batch([[0, 0, 0, 0, 0]], threads=-1), "threads"),
    (lambda: vfbeam.shape(params={"beam": {"L0_m": 1.0}}), "beam.L0_m"),
    (lambda: vfbeam.shape(params={"posture": {"TA": {"sigma_m_Pa": -1}}}), "posture.TA.sigma_m_Pa"),
    (lambda: vfbeam.shape(params="/nonexistent/params.json"), "params"),
    (lambda: vfbeam.params(set="Nobody"), "set"),
])
def test_bad_input_raises_value_error_naming_the_argument(call, argument):
    with pytest.raises(ValueError) as e:
        call()
    assert isinstance(e.value, vfbeam.InvalidInputError)
    assert e.value.argument == argument
    assert str(e.value).startswith(argument)


def test_unknown_keyword_is_a_type_error():
    # (shape takes the beam solver's tolerance; the posture's sampling rate is not its option)
    with pytest.raises(TypeError, match="fs"):
        vfbeam.shape(fs=44100)


@pytest.mark.parametrize("set_name", ["Alzamendi2020", "Titze2006"])
def test_params_is_the_cli_parameter_file(set_name):
    assert vfbeam.params(set_name) == cli_json("params", "--set", set_name)


def test_params_dict_and_file_change_the_model_as_the_cli_file_does(tmp_path):
    p = vfbeam.params()
    p["beam"]["L0_m"] = 0.014
    p["posture"]["TA"]["sigma_m_Pa"] = 1.2e5
    path = tmp_path / "p.json"
    path.write_text(json.dumps(p))
    a = dict(lca=0.5, ia=0.5, ta=0.3)
    from_dict = vfbeam.shape(**a, params=p)
    from_file = vfbeam.shape(**a, params=path)
    from_cli = cli_json("shape", "--lca", "0.5", "--ia", "0.5", "--ta", "0.3", "--params", path)
    assert from_dict.to_dict() == from_cli == from_file.to_dict()
    default = vfbeam.shape(**a)
    assert from_dict.beam.length != default.beam.length
    assert from_dict.posture.overrides["TA.sigma_m_Pa"] == 1.2e5
    # Only the posture values change the posture.
    q = {"posture": {"M_a_kg": 2e-3}}
    assert vfbeam.posture(lca=0.5, params=q).strain == vfbeam.posture(lca=0.5).strain  # a static balance: no mass
    r = {"posture": {"LCA": {"sigma_m_Pa": 2e5}}}
    assert vfbeam.posture(lca=0.5, params=r).strain != vfbeam.posture(lca=0.5).strain


def test_parameter_file_set_and_set_argument():
    p = vfbeam.params("Titze2006")
    assert vfbeam.posture(lca=0.3, params=p).set == "Titze2006"
    with pytest.raises(ValueError) as e:
        vfbeam.posture(lca=0.3, set="Palaparthi2019", params=p)
    assert e.value.argument == "set"


def test_batch_errors_name_the_row_and_column():
    rows = np.zeros((1000, 5))
    rows[999, 4] = 1.5
    with pytest.raises(ValueError, match="row 999 .*column ta: value 1.5"):
        vfbeam.batch(rows)


def test_params_take_numpy_numbers():
    import numpy as np
    p = vfbeam.params()
    p["beam"]["L0_m"] = np.float64(0.014)
    p["beam"]["layers"]["ta"]["n"] = np.int64(8)
    p["posture"]["TA"]["sigma_m_Pa"] = np.array(1.2e5)
    s = vfbeam.shape(lca=0.5, ia=0.5, params=p)
    assert s.beam.length == pytest.approx(0.014 * (1 + s.posture.strain))
