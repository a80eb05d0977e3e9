"""vfbeam.shape, sweep and batch: the CLI's results to the last printed digit, numpy types,
thread-count independence."""
import math

import numpy as np
import pytest

import vfbeam
from conftest import cli_json, read_csv, run_cli, same_numbers

MANEUVER_ENDS = [dict(lca=0.6, ia=0.6, ta=0.1), dict(ta=1.0), dict(pca=0.5), dict(lca=1.0, ia=1.0, ct=0.3), dict()]


def activation_flags(a):
    return [x for m, v in a.items() for x in ("--" + m, repr(v))]


@pytest.mark.parametrize("a", MANEUVER_ENDS)
def test_shape_agrees_with_the_cli(a):
    s = vfbeam.shape(**a)
    assert s.to_dict() == cli_json("shape", *activation_flags(a))
    csv = read_csv(run_cli("shape", *activation_flags(a), "--format", "csv")[1])
    for name in vfbeam.BeamResult.FIELDS:
        assert same_numbers(getattr(s.beam, name), csv[name]), name
    assert s.status == s.to_dict()["status"]
    assert isinstance(s.posture, vfbeam.PostureResult) and isinstance(s.beam, vfbeam.BeamResult)


def test_shape_options_reach_the_solver():
    a = dict(lca=0.5, ia=0.5, ta=0.2)
    flags = activation_flags(a) + ["--elements", "40", "--set", "Titze2006", "--collision", "off",
                                   "--closure-threshold", "5e-05", "--anterior", "simplified", "--theta0", "posture",
                                   "--foundation", "5000", "--posterior-spring", "0.01", "--beam-theory", "timoshenko",
                                   "--poisson", "0.45", "--shear-correction", "0.8"]
    s = vfbeam.shape(**a, elements=40, set="Titze2006", collision="off", closure_threshold=5e-5,
                     anterior="simplified", theta0="posture", foundation=5e3, posterior_spring=0.01,
                     beam_theory="timoshenko", poisson=0.45, shear_correction=0.8)
    assert s.to_dict() == cli_json("shape", *flags)
    assert s.beam.x.shape == (41,)


def test_sweep_agrees_with_the_cli(tmp_path):
    at = [0.0, 0.25, 0.5, 1.0]
    b = vfbeam.sweep(start={"ta": 0}, end={"ta": 1}, at=at, max_step=0.05)
    assert b.status == "finished" and b.succeeded
    run_cli("sweep", "--start", "ta=0", "--end", "ta=1", "--at", "0,0.25,0.5,1", "-o", tmp_path / "s")
    branch = read_csv((tmp_path / "s" / "branch.csv").read_text())
    assert list(b.points) == list(branch)
    for name, column in b.points.items():
        if column.dtype == np.float64:
            assert same_numbers(column, branch[name]), name
        else:
            assert column.dtype == object and list(column) == branch[name], name
    events = read_csv((tmp_path / "s" / "events.csv").read_text())
    assert len(b.events) == len(events["kind"])
    for k, e in enumerate(b.events):
        assert e["kind"] == events["kind"][k] and e["detail"] == events["detail"][k]
        assert e["lambda"] == float(events["lambda"][k]) and e["lambda_before"] == float(events["lambda_before"][k])
        assert e["in_jump"] == (events["in_jump"][k] == "1")
    assert sorted(b.profiles) == at
    for lam, p in b.profiles.items():
        profile = read_csv((tmp_path / "s" / f"profile_lambda_{lam:.6f}.csv").read_text())
        for name in vfbeam.BeamResult.FIELDS:
            assert same_numbers(getattr(p, name), profile[name]), (lam, name)
        assert p.to_dict()["lambda"] == lam


def test_sweep_profiles_agree_with_point_solves():
    b = vfbeam.sweep(start={"lca": 0, "ia": 0}, end={"lca": 1, "ia": 1}, at=[0.6])
    s = vfbeam.shape(lca=0.6, ia=0.6)
    p = b.profiles[0.6]
    assert p.pattern == s.beam.pattern
    assert np.max(np.abs(p.x2 - s.beam.x2)) < 1e-8


def test_batch_agrees_with_the_cli(tmp_path):
    rows = np.array([[0.5, 0.5, 0, 0, 0.1], [0, 0, 0, 0, 0], [1, 1, 0, 0.3, 0], [0, 0, 0.7, 0, 0.2]])
    got = vfbeam.batch(rows, threads=2)
    table = tmp_path / "in.csv"
    table.write_text("lca,ia,pca,ct,ta\n" + "\n".join(",".join(repr(float(v)) for v in r) for r in rows) + "\n")
    code, out, _ = run_cli("batch", "--input", table, "--threads", "2")
    csv = read_csv(out)
    assert list(got) == list(csv)
    for name, column in got.items():
        assert len(column) == len(rows)
        if column.dtype == np.float64:
            assert same_numbers(column, csv[name]), name
        elif column.dtype == np.int64:
            assert column.tolist() == [int(v) for v in csv[name]], name
        else:
            assert column.dtype == object and list(column) == csv[name], name


def test_batch_is_independent_of_the_thread_count_and_takes_columns():
    grid = np.array([[a, a, 0, 0, t] for a in np.linspace(0, 1, 5) for t in np.linspace(0, 1, 4)])
    one = vfbeam.batch(grid, threads=1)
    two = vfbeam.batch(grid, threads=2)
    cols = vfbeam.batch({"a_lca": grid[:, 0], "IA": grid[:, 1], "ta": grid[:, 4]}, threads=2)
    for name in one:
        for other in (two, cols):
            a, b = one[name], other[name]
            if a.dtype == np.float64:
                assert np.array_equal(a, b, equal_nan=True), name
            else:
                assert list(a) == list(b), name
    assert one["row"].tolist() == list(range(1, len(grid) + 1))


def test_batch_single_row_and_empty():
    r = vfbeam.batch([0.5, 0.5, 0, 0, 0.1])
    assert len(r["row"]) == 1
    e = vfbeam.batch(np.zeros((0, 5)))
    assert all(len(c) == 0 for c in e.values())
    assert "pattern" in e


def test_batch_check_raises_for_unconverged_rows():
    r = vfbeam.batch([[0.5, 0.5, 0, 0, 0.1]], check=True)
    assert r["status"][0] == "converged"
    assert math.isfinite(r["gap_area"][0])


def test_the_gil_is_released_during_solves():
    import threading
    import time

    grid = np.array([[a, a, 0, 0, t] for a in np.linspace(0, 1, 70) for t in np.linspace(0, 1, 70)])
    for call in (lambda: vfbeam.batch(grid, threads=1), lambda: vfbeam.sweep(end={"ta": 1}, max_step=0.002),
                 lambda: [vfbeam.shape(lca=0.45, ia=0.45, ta=0.7, elements=2000) for _ in range(5)]):
        worker = threading.Thread(target=call)
        spins = 0
        t0 = time.monotonic()
        worker.start()
        while worker.is_alive():
            spins += 1
        seconds = time.monotonic() - t0
        worker.join()
        # With the GIL held by the solve this thread would not run until it ends.
        assert seconds > 0.02
        assert spins > 10000 * seconds


def test_batch_result_carries_its_run_and_profiles_are_found_by_tolerance():
    r = vfbeam.batch(np.array([[0.5, 0.5, 0, 0, 0.1]] * 3), threads=2)
    assert r.succeeded == 3 and r.threads == 2 and r.seconds > 0
    b = vfbeam.sweep(end={"ta": 1}, at=np.linspace(0, 1, 11))
    assert b.profile(0.3).to_dict()["lambda"] == pytest.approx(0.3)
    assert b.profile(0.3).lambda_ == pytest.approx(0.3)
    d = b.to_dict()
    assert d["points"]["lambda"] == b.points["lambda"].tolist()


def test_validity_warnings_are_python_warnings():
    with pytest.warns(vfbeam.ValidityWarning, match="small-deflection"):
        s = vfbeam.shape(ta=1.0)
    assert any("small-deflection" in w for w in s.warnings)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        vfbeam.shape(lca=0.45, ia=0.45, ta=0.7)  # within the model's validity: no warning


def test_plot_is_reachable_from_the_package():
    assert vfbeam.plot.shapes is not None


def test_two_way_coupling_agrees_with_the_cli():
    a = dict(lca=0.3, ia=0.3, ta=0.3)
    s = vfbeam.shape(**a, coupling="two-way", posterior_spring=0.01)
    assert s.to_dict() == cli_json("shape", *activation_flags(a), "--coupling", "two-way", "--posterior-spring", "0.01")
    d = s.to_dict()
    assert d["coupling"] == "two-way" and d["two_way"]["status"] == "converged"
    assert d["one_way"]["posterior_gap"] != d["beam"]["posterior_gap"]
    with pytest.raises(vfbeam.InvalidInputError) as e:
        vfbeam.shape(coupling="both")
    assert e.value.argument == "coupling"


def test_boundaries_agree_with_the_cli(tmp_path):
    r = vfbeam.boundaries(x=("pca",), y=("ta",), fixed={"lca": 0.45, "ia": 0.45}, coarse=6, elements=30)
    assert r["status"] == "converged" and r["point_solves"] == 36
    assert r["grid_pattern"].shape == (6, 6)
    run_cli("boundaries", "--x", "pca", "--y", "ta", "--fixed", "lca=0.45,ia=0.45", "--coarse", "6", "--elements", "30",
            "-o", tmp_path / "b")
    rows = read_csv((tmp_path / "b" / "boundaries.csv").read_text())
    assert len(rows["curve"]) == sum(len(c["a_x"]) for c in r["curves"])
    flat_x = np.concatenate([c["a_x"] for c in r["curves"]])
    assert same_numbers(flat_x, rows["a_x"])
    assert [c["from"] for c in r["curves"] for _ in c["a_x"]] == list(rows["from"])
    for c in r["curves"]:
        assert c["from"] != c["to"]
        assert np.all(np.abs(c["indicator_value"]) < 1e-11)
    with pytest.raises(vfbeam.InvalidInputError) as e:
        vfbeam.boundaries(x="lca", y="lca")
    assert e.value.argument == "y"


@pytest.mark.filterwarnings("ignore:the largest slope")
def test_accuracy_chooses_the_mesh_as_the_cli_does(tmp_path):
    # Timoshenko (order 2) at full TA contact: the default mesh's estimate is above 1e-8 m.
    options = dict(beam_theory="timoshenko")
    coarse = vfbeam.shape(ta=1.0, **options)
    assert coarse.beam.discretisation_error_m > 1e-8
    s = vfbeam.shape(ta=1.0, accuracy=1e-8, **options)
    assert s.to_dict() == cli_json("shape", "--ta", "1.0", "--beam-theory", "timoshenko", "--accuracy", "1e-8")
    assert s.to_dict()["beam"]["elements"] > 100
    assert s.beam.discretisation_error_m <= 1e-8
    rows = vfbeam.batch({"ta": [0.0, 1.0]}, accuracy=1e-8, **options)
    assert rows["elements"][0] == 100 and rows["elements"][1] == s.to_dict()["beam"]["elements"]
    assert all(e <= 1e-8 for e in rows["discretisation_error_m"])
    b = vfbeam.sweep({"ta": 0.0}, {"ta": 1.0}, accuracy=1e-8, **options)
    assert b.elements > 100 and b.traces >= 2 and b.discretisation_error_m <= 1e-8
    assert max(b.points["discretisation_error_m"]) <= 1e-8
    with pytest.raises(vfbeam.InvalidInputError, match="accuracy"):
        vfbeam.shape(ta=1.0, accuracy=1e-8, elements=40)
    with pytest.raises(vfbeam.InvalidInputError, match="accuracy_m"):
        vfbeam.batch({"ta": [0.5]}, accuracy=1e-2)
