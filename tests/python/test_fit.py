"""vfbeam.fit: the inverse problem from Python (a round trip through vfbeam.shape, a
features-only fit, agreement with `vfbeam fit`, and bad input naming the argument)."""
import json
import math
import warnings

import numpy as np
import pytest

import vfbeam
from conftest import run_cli

NOISE = 20e-6
TRUTH = {"lca": 0.6, "ia": 0.6, "pca": 0.0, "ct": 0.3, "ta": 0.0}


def untimed(summary):
    """A fit's summary without its wall-clock keys."""
    return {k: v for k, v in summary.items() if k not in ("seconds", "solve_seconds", "sensitivity_seconds")}


@pytest.fixture(scope="module")
def observed():
    """25 points of the medial edge of vfbeam.shape(lca=ia=0.6, ct=0.3) on 40 elements, with
    Gaussian noise of standard deviation NOISE (a fixed seed)."""
    s = vfbeam.shape(**TRUTH, elements=40, check=True)
    x1 = np.linspace(s.beam.x1[0], s.beam.x1[-1], 25)
    x2 = np.interp(x1, s.beam.x1, s.beam.x2) + np.random.default_rng(7).normal(0.0, NOISE, x1.size)
    return x1, x2


@pytest.fixture(scope="module")
def round_trip(observed):
    """The fit of all five activations to the observation, and the warnings it issued."""
    x1, x2 = observed
    with warnings.catch_warnings(record=True) as issued:
        warnings.simplefilter("always")
        r = vfbeam.fit(x1, x2, noise=NOISE, starts=8, elements=40, check=True)
    return r, issued


def test_round_trip_recovers_the_activations(round_trip):
    r, _ = round_trip
    assert isinstance(r, vfbeam.FitResult) and r.succeeded
    assert r.status == "converged"
    best = r.best
    assert best is r.solutions[0]
    assert best["rms_m"] <= 1.5 * NOISE
    # 95 % intervals: one of the five may miss the truth (a truth on a bound, as pca = 0 here,
    # sits on the interval's edge); the coverage rate is tested in the C++ suite.
    inside = [m for m in vfbeam.MUSCLES
              if best["intervals"][m][0] - 0.01 <= TRUTH[m] <= best["intervals"][m][1] + 0.01]
    assert len(inside) >= 4, best["intervals"]
    assert set(best["activations"]) == set(vfbeam.MUSCLES)
    assert best["interval_method"] in ("profile", "linearised")


def test_the_best_solutions_warnings_are_validity_warnings(round_trip):
    r, issued = round_trip
    assert [str(w.message) for w in issued if issubclass(w.category, vfbeam.ValidityWarning)] == r.best["warnings"]


def test_the_result_is_the_cli_summary(round_trip):
    r, _ = round_trip
    keys = {"status", "message", "solutions", "identifiability", "free", "fixed", "bounds", "priors", "observation",
            "coupling", "starts", "starts_converged", "evaluations", "sensitivity_evaluations", "solve_seconds",
            "sensitivity_seconds", "seconds", "warnings"}
    assert keys <= set(r.keys())  # the CLI agreement below checks every key
    d = r.to_dict()
    assert d["solutions"] == r.solutions and d["status"] == r.status
    assert r.observation["points"] == 25 and r.observation["noise_m"] == NOISE
    # starts=8 reaches the search: the reduced one (all five free) runs 4 × 8 local fits in the drive
    assert r.free == list(vfbeam.MUSCLES) and r.search == "reduced" and r.drive_starts == 32 and r.starts >= 1
    solution_keys = {"activations", "cost", "rms_m", "pattern", "intervals", "interval_method", "linearised_intervals",
                     "family", "starts", "at_bound", "identifiability", "band", "warnings", "posture", "beam"}
    assert solution_keys <= set(r.best)
    assert r.best["beam"]["elements"] == 40
    assert json.loads(json.dumps(d)) == d  # plain JSON values
    assert "FitResult(status='converged'" in repr(r)


def test_features_only_fit_agrees_with_the_cli(tmp_path):
    # One thread on both sides: on several, each thread's solver warm-starts from the starts it
    # ran before, and which thread runs which start changes the last digits.
    features = {"pattern": "bowed", "max_gap": {"value": 1.0e-3, "sigma": 5e-5},
                "posterior_gap": {"value": np.float64(4e-4), "sigma": 1e-4}}
    args = dict(free=("lca", "ta"), fixed={"ia": 0.6}, bounds={"ta": (0.0, 0.5)}, prior={"lca": (0.5, 0.3)}, starts=4,
                threads=1, elements=20)
    r = vfbeam.fit(features=features, **args)
    assert r.status == "converged" and r.best is not None
    assert r.observation["points"] == 0 and r.observation["x1_range_m"] is None
    assert r.observation["pattern"] == {"value": "bowed", "sigma": NOISE}  # the pattern's sigma: the noise
    assert r.best["rms_m"] is None  # no observed points: NaN in C++, null in the JSON
    assert r.fixed == {"ia": 0.6, "pca": 0.0, "ct": 0.0} and r.bounds["ta"] == [0.0, 0.5]
    assert r.priors == {"lca": {"mean": 0.5, "sigma": 0.3}}
    plain = {k: (v if isinstance(v, str) else {kk: float(vv) for kk, vv in v.items()}) for k, v in features.items()}
    (tmp_path / "f.json").write_text(json.dumps(plain))
    _, out, _ = run_cli("fit", "--features", tmp_path / "f.json", "--free", "lca,ta", "--fixed", "ia=0.6",
                        "--bounds", "ta=0:0.5", "--prior", "lca=0.5:0.3", "--starts", "4", "--threads", "1",
                        "--elements", "20")
    cli = json.loads(out)
    mine = r.to_dict()
    assert untimed(mine) == untimed(cli)


def test_points_fit_agrees_with_the_cli(observed, tmp_path):
    x1, x2 = observed
    args = dict(free=["LCA", "a_ct"], fixed={"ia": 0.6}, starts=3, threads=1, elements=20)
    r = vfbeam.fit(list(x1), x2, noise=NOISE, **args)  # a list and an array
    csv = "x1,x2\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(x1.tolist(), x2.tolist()))
    (tmp_path / "obs.csv").write_text(csv)
    _, out, _ = run_cli("fit", "--observed", tmp_path / "obs.csv", "--noise", repr(NOISE), "--free", "lca,ct",
                        "--fixed", "ia=0.6", "--starts", "3", "--threads", "1", "--elements", "20")
    cli = json.loads(out)
    assert r.free == ["lca", "ct"] and r.observation["points"] == 25
    assert untimed(r.to_dict()) == untimed(cli)


@pytest.mark.parametrize("call,argument", [
    (lambda: vfbeam.fit([], [], elements=10), "observed_x1"),
    (lambda: vfbeam.fit(elements=10), "observed_x1"),
    (lambda: vfbeam.fit([0.001], [0.0], elements=10), "observed_x1"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0], elements=10), "observed_x2"),
    (lambda: vfbeam.fit([0.001, 0.002], None, elements=10), "observed_x2"),
    (lambda: vfbeam.fit([0.001, float("nan")], [0.0, 0.0], elements=10), "observed_x1"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, math.nan], elements=10), "observed_x2"),
    (lambda: vfbeam.fit([[0.001, 0.002]], [[0.0, 0.0]], elements=10), "observed_x1"),
    (lambda: vfbeam.fit(["a", "b"], [0.0, 0.0], elements=10), "observed_x1"),
    (lambda: vfbeam.fit([0.001, 0.5], [0.0, 0.0], elements=10), "observed_x1"),  # beyond 1.5 L0
    (lambda: vfbeam.fit([-0.001, 0.002], [0.0, 0.0], elements=10), "observed_x1"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], noise=-1e-5, elements=10), "noise"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], noise=1.0, elements=10), "noise"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], noise="small", elements=10), "noise"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], free=(), elements=10), "free"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], free=("lca", "tx"), elements=10), "free"),
    (lambda: vfbeam.fit(features={"max_gap": {"value": 1e-3, "sigma": 1e-4},
                                  "glotic_angle_deg": {"value": 5, "sigma": 1}}, elements=10),
     "features.glotic_angle_deg"),
    (lambda: vfbeam.fit(features={}, elements=10), "features"),
    (lambda: vfbeam.fit(features="bowed", elements=10), "features"),
    (lambda: vfbeam.fit(features={"pattern": "round"}, elements=10), "features.pattern"),
    (lambda: vfbeam.fit(features={"max_gap": {"value": 1e-3}}, elements=10), "features.max_gap"),
    (lambda: vfbeam.fit(features={"max_gap": {"value": 1e-3, "sigma": -1.0}}, elements=10), "features.max_gap.sigma"),
    (lambda: vfbeam.fit(features={"max_gap": {"value": math.inf, "sigma": 1e-4}}, elements=10),
     "features.max_gap.value"),
    (lambda: vfbeam.fit(features={"pattern": {"value": "open", "sigma": 0.0}}, elements=10), "features.pattern.sigma"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], fixed={"lca": 0.5}, elements=10), "fixed"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], free="ta", fixed={"lca": 1.5}, elements=10), "fixed.lca"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], bounds={"ta": (0.6, 0.2)}, elements=10), "bounds.ta"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], free="ta", bounds={"ct": (0.1, 0.2)}, elements=10), "bounds"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], prior={"ta": (0.5, 0.0)}, elements=10), "prior.ta.sigma"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], prior={"ta": (1.5, 0.1)}, elements=10), "prior.ta.mean"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], prior={"ta": 0.5}, elements=10), "prior.ta"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], free="ta", prior={"ct": (0.5, 0.1)}, elements=10), "prior"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], starts=0, elements=10), "starts"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], threads=300, elements=10), "threads"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], max_iterations=0, elements=10), "max_iterations"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], elements=0), "elements"),
    (lambda: vfbeam.fit([0.001, 0.002], [0.0, 0.0], search="global", elements=10), "search"),
])
def test_bad_input_names_the_argument(call, argument):
    with pytest.raises(vfbeam.InvalidInputError) as e:
        call()
    assert e.value.argument == argument
    assert str(e.value).startswith(argument), str(e.value)


def test_search_activations_agrees_with_the_cli(observed, tmp_path):
    x1, x2 = observed
    r = vfbeam.fit(x1, x2, noise=NOISE, starts=3, threads=1, elements=20, search="activations")
    csv = "x1,x2\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(x1.tolist(), x2.tolist()))
    (tmp_path / "obs.csv").write_text(csv)
    _, out, _ = run_cli("fit", "--observed", tmp_path / "obs.csv", "--noise", repr(NOISE), "--starts", "3",
                        "--threads", "1", "--elements", "20", "--search", "activations")
    cli = json.loads(out)
    assert r.search == "activations" and cli["search"] == "activations"
    assert untimed(r.to_dict()) == untimed(cli)


def test_unknown_keyword_is_a_type_error():
    with pytest.raises(TypeError, match="noise_level"):
        vfbeam.fit([0.001, 0.002], [0.0, 0.0], noise_level=1e-5)


def test_check_raises_when_no_start_converges(observed):
    x1, x2 = observed
    r = vfbeam.fit(x1, x2, noise=NOISE, free=("lca",), fixed={"ia": 0.6, "ct": 0.3}, starts=1, max_iterations=1,
                   elements=20)
    if r.succeeded:
        pytest.skip("one Ceres iteration sufficed here")
    with pytest.raises(vfbeam.NotConvergedError) as e:
        vfbeam.fit(x1, x2, noise=NOISE, free=("lca",), fixed={"ia": 0.6, "ct": 0.3}, starts=1, max_iterations=1,
                   elements=20, check=True)
    assert e.value.result.status == r.status


def test_accuracy_fits_again_on_a_finer_mesh_as_the_cli_does(observed, tmp_path):
    x1, x2 = observed
    args = dict(free=["ct", "ta"], fixed={"lca": 0.6, "ia": 0.6}, starts=2, threads=1, search="activations")
    r = vfbeam.fit(x1, x2, noise=NOISE, **args)
    assert r.elements == 100 and r.fit_runs == 1
    assert r.discretisation_error_m == max(s["beam"]["discretisation_error_m"] for s in r.solutions)
    # An accuracy above the default mesh's estimate: no second fit; the CLI's summary is the same.
    fine = vfbeam.fit(x1, x2, noise=NOISE, accuracy=1e-4, **args)
    csv = "x1,x2\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(x1.tolist(), x2.tolist()))
    (tmp_path / "obs.csv").write_text(csv)
    _, out, _ = run_cli("fit", "--observed", tmp_path / "obs.csv", "--noise", repr(NOISE), "--free", "ct,ta", "--fixed",
                        "lca=0.6,ia=0.6", "--starts", "2", "--threads", "1", "--search", "activations",
                        "--accuracy", "1e-4")
    assert untimed(fine.to_dict()) == untimed(json.loads(out))
    with pytest.raises(vfbeam.InvalidInputError, match="accuracy"):
        vfbeam.fit(x1, x2, noise=NOISE, accuracy=1e-8, elements=40, **args)
    with pytest.raises(vfbeam.InvalidInputError, match="accuracy"):
        vfbeam.fit(x1, x2, noise=NOISE, accuracy=1e-2, **args)
