"""prehensile.evaluate: every row equals analyze() of the grasp with that row's values set, for
any thread count; bad paths and values raise naming the path (and the row)."""

import os
import zlib

import numpy as np
import pytest

import prehensile
from conftest import PROJECTS, project

ALL_OUTPUTS = list(prehensile.OUTPUTS)


def random_rows(grasp, paths, n, rng):
    """Values within +-30 % of each parameter's own (positive quantities stay positive)."""
    own = np.array([grasp[p] for p in paths])
    scale = np.where(own != 0.0, np.abs(own), 1e-3)
    return own + scale * rng.uniform(-0.3, 0.3, size=(n, len(paths)))


def settable(grasp, rng, count):
    # curvatures, stiffnesses, forces, joint values and the pose: what studies vary
    words = ("kappa_f", "kappa_o", "stiffness", "normal_force", "q0", "pose", "surface_stiffness.x")
    paths = [p for p in grasp.parameters() if any(w in p for w in words)]
    return list(rng.choice(paths, size=min(count, len(paths)), replace=False))


@pytest.mark.parametrize("path", PROJECTS, ids=os.path.basename)
def test_each_row_equals_analyze(path):
    rng = np.random.default_rng(zlib.crc32(os.path.basename(path).encode()))
    grasp = prehensile.load(path)
    paths = settable(grasp, rng, 4)
    values = random_rows(grasp, paths, 40, rng)
    out = prehensile.evaluate(grasp, paths, values, outputs=ALL_OUTPUTS, invalid="mark")
    for r in range(values.shape[0]):
        g = grasp.copy()
        try:
            for p, v in zip(paths, values[r]):
                g.set(p, v)
        except prehensile.ParameterError:
            assert out["verdict"][r] == prehensile.VERDICTS.index("degenerate")
            continue
        a = prehensile.analyze(g, sensitivities=False)
        assert prehensile.VERDICTS[out["verdict"][r]] == a.verdict, r
        if not a.valid:
            assert np.all(np.isnan(out["eigenvalues"][r])) and not out["valid"][r]
            assert any(row == r for row, _ in out["errors"])
            continue
        np.testing.assert_array_equal(out["eigenvalues"][r], a.eigenvalues)
        np.testing.assert_array_equal(out["wrench"][r], a.wrench)
        np.testing.assert_array_equal(out["stiffness"][r], a.stiffness)
        np.testing.assert_array_equal(out["eigenvectors"][r], a.eigenvectors)
        assert out["in_equilibrium"][r] == a.in_equilibrium
        assert out["digits"][r] == a.digits
        margin = prehensile.load_margin(g)
        if margin["available"]:
            assert out["margin"][r] == margin["weakest_force"]["margin"]
        else:
            assert np.isnan(out["margin"][r])
        assert out["epsilon"][r] == prehensile.quality(g)["epsilon_l1"]
        assert out["valid"][r] == prehensile.grasp_valid(g)


def test_thread_count_does_not_change_a_value(paper):
    rng = np.random.default_rng(7)
    paths = ["fingers[0].joints[1].contacts[0].kappa_f", "fingers[1].joints[1].stiffness", "object.pose.theta"]
    values = random_rows(paper, paths, 3000, rng)
    one = prehensile.evaluate(paper, paths, values, outputs=["eigenvalues", "verdict", "stiffness"], threads=1)
    two = prehensile.evaluate(paper, paths, values, outputs=["eigenvalues", "verdict", "stiffness"], threads=2)
    many = prehensile.evaluate(paper, paths, values, outputs=["eigenvalues", "verdict", "stiffness"], threads=7)
    for key in ("eigenvalues", "verdict", "stiffness"):
        np.testing.assert_array_equal(one[key], two[key])
        np.testing.assert_array_equal(one[key], many[key])


def test_steps_equal_their_single_operations():
    grasp = prehensile.load(project("three-finger-disc.grasp.json"))
    force = [p for p in grasp.parameters() if p.endswith("normal_force")][0]
    values = np.array([[grasp[force] * f] for f in (0.8, 1.0, 1.7)])
    out = prehensile.evaluate(grasp, [force], values, outputs=["eigenvalues", "in_equilibrium"], rebalance=True)
    for r in range(3):
        g = grasp.copy()
        g[force] = values[r, 0]
        a = prehensile.analyze(prehensile.balance(g), sensitivities=False)
        np.testing.assert_array_equal(out["eigenvalues"][r], a.eigenvalues)
        assert out["in_equilibrium"][r]
    radius = "object.outline.radius"
    values = np.array([[grasp[radius] * f] for f in (0.98, 1.0, 1.02)])
    out = prehensile.evaluate(grasp, [radius], values, reclose=True)
    for r in range(3):
        g = grasp.copy()
        g[radius] = values[r, 0]
        a = prehensile.analyze(prehensile.close(g, keep=True), sensitivities=False)
        np.testing.assert_array_equal(out["eigenvalues"][r], a.eigenvalues)


def test_a_one_column_vector_and_an_empty_batch(paper):
    path = "fingers[0].joints[1].stiffness"
    out = prehensile.evaluate(paper, [path], np.array([0.2, 0.5, 0.9]))
    assert out["eigenvalues"].shape == (3, 3)
    empty = prehensile.evaluate(paper, [path], np.zeros((0, 1)))
    assert empty["eigenvalues"].shape == (0, 3) and empty["verdict"].shape == (0,)


@pytest.mark.parametrize("paths, words, field", [
    (["fingers[5].joints[0].stiffness"], "fingers[5]", "fingers[5]"),
    (["fingers[0].joints[0].stifness"], "fingers[0].joints[0].stifness", "fingers[0].joints[0].stifness"),
    (["fingers[0].joints[1].stiffness", "fingers[0].joints[1].stiffness"], "fingers[0].joints[1].stiffness",
     "fingers[0].joints[1].stiffness"),
])
def test_bad_paths_raise_with_the_path(paper, paths, words, field):
    with pytest.raises(prehensile.ParameterError) as e:
        prehensile.evaluate(paper, paths, np.ones((2, len(paths))))
    assert words in str(e.value)
    assert e.value.path == field


def test_bad_values_raise_with_the_row_and_the_path(paper):
    paths = ["fingers[0].joints[1].contacts[0].kappa_f", "fingers[0].joints[1].stiffness"]
    values = np.tile([100.0, 0.5], (1000, 1))
    values[617, 1] = -2.0
    with pytest.raises(prehensile.ParameterError) as e:
        prehensile.evaluate(paper, paths, values)
    assert "row 617" in str(e.value) and "fingers[0].joints[1].stiffness" in str(e.value) and "-2" in str(e.value)
    assert e.value.path == "fingers[0].joints[1].stiffness"
    marked = prehensile.evaluate(paper, paths, values, invalid="mark")
    assert prehensile.VERDICTS[marked["verdict"][617]] == "degenerate"
    assert [row for row, _ in marked["errors"]] == [617]
    assert np.all(np.isnan(marked["eigenvalues"][617])) and np.all(np.isfinite(marked["eigenvalues"][:617]))
    values[3, 0] = np.inf
    with pytest.raises(prehensile.ParameterError) as e:
        prehensile.evaluate(paper, paths, values, invalid="mark")
    assert "values[3, 0]" in str(e.value) and "kappa_f" in str(e.value) and e.value.path == paths[0]


@pytest.mark.parametrize("kwargs, field", [
    ({"outputs": ["lambda"]}, "outputs"),
    ({"outputs": []}, "outputs"),
    ({"invalid": "ignore"}, "invalid"),
    ({"threads": -1}, "threads"),
])
def test_bad_options_raise_naming_them(paper, kwargs, field):
    with pytest.raises(prehensile.ParameterError) as e:
        prehensile.evaluate(paper, ["fingers[0].joints[1].stiffness"], np.ones((2, 1)), **kwargs)
    assert field in str(e.value)


def test_wrong_shapes_raise(paper):
    with pytest.raises(prehensile.ParameterError, match="columns"):
        prehensile.evaluate(paper, ["fingers[0].joints[1].stiffness", "object.pose.x"], np.ones((4, 3)))
    with pytest.raises(prehensile.ParameterError, match="dimensions"):
        prehensile.evaluate(paper, ["fingers[0].joints[1].stiffness", "object.pose.x"], np.ones(4))


def test_ctrl_c_cancels_a_long_batch(paper):
    import _thread
    import threading
    import time

    # Re-closing the hand costs about 15 us a design: 1,000,000 of them on one thread take
    # far longer (15 s here) than the 4 s allowed below, so only a cancelled batch returns in time.
    values = np.tile([paper["object.pose.x"]], (1_000_000, 1))
    timer = threading.Timer(0.3, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        prehensile.evaluate(paper, ["object.pose.x"], values, reclose=True, threads=1)
    timer.cancel()
    assert time.monotonic() - start < 4.0
    # and the next call runs normally
    assert prehensile.evaluate(paper, ["object.pose.x"], values[:10], reclose=True)["eigenvalues"].shape == (10, 3)


def test_an_outline_of_no_size_is_a_refused_value(paper):
    values = np.array([[paper["object.outline.radius"]], [-0.01], [0.0]])
    with pytest.raises(prehensile.ParameterError) as e:
        prehensile.evaluate(paper, ["object.outline.radius"], values)
    assert "row 1" in str(e.value) and "object.outline.radius: expected a positive number, got -0.01" in str(e.value)
    assert e.value.path == "object.outline.radius"
    marked = prehensile.evaluate(paper, ["object.outline.radius"], values, invalid="mark")
    assert [row for row, _ in marked["errors"]] == [1, 2]
    assert np.isfinite(marked["eigenvalues"][0]).all() and np.isnan(marked["eigenvalues"][1:]).all()
