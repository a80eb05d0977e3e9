"""The Model object (set up once, solved many times), the typed boundaries result, the solver
options of shape, and result attributes visible to dir()."""
import numpy as np
import pytest

import vfbeam


def test_a_model_solves_as_the_functions_do():
    m = vfbeam.Model(elements=60, coupling="one-way")
    assert m.elements == 60
    for a in ({"lca": 0.6, "ia": 0.6, "ta": 0.1}, {"lca": 1.0, "ia": 1.0}, {"ta": 1.0}):
        mine = m.shape(**a)
        theirs = vfbeam.shape(elements=60, coupling="one-way", **a)
        assert mine.to_dict() == theirs.to_dict()
        assert np.array_equal(mine.beam.x2, theirs.beam.x2)
    # The other calls take the model's options.
    rows = m.batch([[0.6, 0.6, 0.0, 0.0, 0.1]])
    assert rows["gap_area"][0] == pytest.approx(m.shape(lca=0.6, ia=0.6, ta=0.1).beam.gap_area, rel=1e-12)
    with pytest.raises(TypeError):
        vfbeam.Model(elementz=60)
    with pytest.raises(vfbeam.InvalidInputError):
        vfbeam.Model(elements=0)


def test_shape_takes_the_solver_options_of_beam():
    # TA = 1: the contact set takes six Newton iterations to settle.
    full = vfbeam.shape(ta=1.0)
    assert full.beam.newton_iterations > 1
    capped = vfbeam.shape(ta=1.0, max_newton_iterations=1)
    assert capped.status == "max_iterations"
    loose = vfbeam.shape(ta=1.0, tolerance=1e-2)
    assert loose.beam.newton_iterations <= full.beam.newton_iterations
    assert loose.beam.residual_norm > full.beam.residual_norm


def test_boundaries_is_a_typed_result_with_check():
    b = vfbeam.boundaries(resolution=0.05, coarse=5, elements=40)
    assert isinstance(b, vfbeam.Boundaries)
    assert b.status == b["status"] and b.succeeded
    assert len(b.curves) == len(b["curves"]) > 0
    assert {"curves", "grid_pattern", "point_solves", "status"} <= set(dir(b))
    assert vfbeam.boundaries(resolution=0.05, coarse=5, elements=40, check=True).succeeded


def test_result_attributes_are_visible_to_dir():
    b = vfbeam.beam(0.0, 0.05, 0.1, elements=40)
    assert {"gap_area", "pattern", "discretisation_error_m", "x2"} <= set(dir(b))
    s = vfbeam.shape(lca=0.6, ia=0.6, ta=0.1, elements=40).beam
    f = vfbeam.fit(s.x1[::4], s.x2[::4], free=("ta",), fixed={"lca": 0.6, "ia": 0.6}, starts=2, elements=40)
    assert {"solutions", "starts_converged", "evaluations_after_stop"} <= set(dir(f))
