"""prehensile.analyze (and quality, load_margin, check_layout) against the CLI's JSON for every
example project. Both run the same C++ and the JSON writes each double in its shortest form that
reads back exactly, so the numbers must be equal, not close."""

import json
import math
import os

import numpy as np
import pytest

import prehensile
from conftest import PROJECTS, project, run_cli


def cli_json(path):
    r = run_cli("analyze", "--format", "json", path)
    assert r.returncode in (0, 1), r.stderr
    return json.loads(r.stdout)


@pytest.mark.parametrize("path", PROJECTS, ids=os.path.basename)
def test_analysis_equals_cli_json(path):
    expected = cli_json(path)
    grasp = prehensile.load(path)
    a = prehensile.analyze(grasp)
    assert a.verdict == expected["verdict"]
    assert a.stable == expected["stable"]
    assert a.reason == expected["reason"]
    assert a.in_equilibrium == expected["in_equilibrium"]
    np.testing.assert_array_equal(a.wrench, expected["wrench"])
    np.testing.assert_array_equal(a.stiffness, expected["stiffness"])
    allowed = 3 - a.immobilised
    np.testing.assert_array_equal(a.eigenvalues[:allowed], expected["eigenvalues"])
    assert np.all(np.isinf(a.eigenvalues[allowed:]))
    # JSON: row p is eigenvector p; Python: column p (as numpy.linalg.eigh)
    np.testing.assert_array_equal(a.eigenvectors[:, :allowed].T, np.array(expected["eigenvectors"]).reshape(allowed, 3))
    assert a.digits == expected["accuracy"]["digits"]
    assert a.lambda_1_digits == expected["accuracy"]["lambda_1_digits"]
    assert a.stiffness_error == expected["accuracy"]["stiffness_error"]
    assert a.accuracy_warning == expected["accuracy"]["warning"]
    assert len(a.joint_torques) == len(expected["joint_torques"])
    for mine, theirs in zip(a.joint_torques, expected["joint_torques"]):
        np.testing.assert_array_equal(mine, theirs)
    assert len(a.fingers) == len(expected["fingers"])
    for f, e in zip(a.fingers, expected["fingers"]):
        np.testing.assert_array_equal(f.wrench, e["wrench"])
        np.testing.assert_array_equal(f.stiffness, e["stiffness"])
        np.testing.assert_array_equal(f.q, np.array(e["q"]).reshape(f.q.shape))
        assert f.internal_negative_modes == e["internal_negative_modes"]
    assert a.sensitivity_paths == [s["parameter"] for s in expected["sensitivities"]]
    for s, e in zip(a.sensitivities, expected["sensitivities"]):
        assert s.path == e["parameter"]
        assert s.coefficient == e["coefficient"]
        np.testing.assert_array_equal(s.direction, e["direction"])
        np.testing.assert_array_equal(s.d_stiffness, e["d_stiffness"])
        np.testing.assert_array_equal(s.d_eigenvalues, e["d_eigenvalues"])
    if expected["sensitivities"]:
        np.testing.assert_array_equal(a.eigenvalue_derivatives, [e["d_eigenvalues"] for e in expected["sensitivities"]])


@pytest.mark.parametrize("path", PROJECTS, ids=os.path.basename)
def test_measures_equal_cli_json(path):
    expected = cli_json(path)
    grasp = prehensile.load(path)
    q = prehensile.quality(grasp)
    assert q["force_closure"] == expected["force_closure"]["closed"]
    assert q["why"] == expected["force_closure"]["why"]
    assert q["epsilon_l1"] == expected["epsilon"]["l1"]
    assert q["epsilon_l_infinity"] == expected["epsilon"]["l_infinity"]
    np.testing.assert_array_equal(q["torque_origin"], expected["epsilon"]["torque_origin"])
    assert q["characteristic_length"] == expected["epsilon"]["characteristic_length"]
    m = prehensile.load_margin(grasp)
    assert m["available"] == expected["margin"]["available"]
    if m["available"]:
        for key in ("weakest_force", "moment_counter_clockwise", "moment_clockwise"):
            e = expected["margin"][key]
            margin = m[key]["margin"]
            assert (math.isinf(margin) and e["margin"] is None) or margin == e["margin"], key
            assert m[key]["first_contact"] == e.get("first_contact"), key
        assert len(m["margin"]) == expected["margin"]["directions"]
    findings = prehensile.check_layout(grasp)
    errors = sum(f["severity"] == "error" for f in findings)
    warnings = sum(f["severity"] == "warning" for f in findings)
    assert errors == expected["layout"]["errors"]
    assert warnings == expected["layout"]["warnings"]
    assert prehensile.grasp_valid(grasp) == expected["grasp_valid"]


def test_degenerate_grasp_is_a_verdict_not_an_exception():
    a = prehensile.analyze(prehensile.Grasp())
    assert a.verdict == "degenerate"
    assert not a.valid
    assert a.problems and a.problems[0][1]


def test_without_sensitivities_and_forms(paper):
    full = prehensile.analyze(paper)
    bare = prehensile.analyze(paper, sensitivities=False)
    assert bare.sensitivities == [] and len(full.sensitivities) == 24
    np.testing.assert_array_equal(full.stiffness, bare.stiffness)
    compliance = prehensile.analyze(paper, form="compliance")
    # The compliance form solves another (saddle-point) system: the same H^fs to rounding, 1e-9
    # relative of its largest entry being far above the ~1e-13 the paper example loses.
    np.testing.assert_allclose(compliance.stiffness, full.stiffness, rtol=0, atol=1e-9 * np.abs(full.stiffness).max())
    with pytest.raises(prehensile.ParameterError, match="form") as e:
        prehensile.analyze(paper, form="fast")
    assert e.value.path == "form"


def test_help_reads_well():
    doc = prehensile.analyze.__doc__
    assert "analyze(grasp" in doc and "sensitivities" in doc and "verdict" in doc
    assert "values" in prehensile.evaluate.__doc__ and "GIL" in prehensile.evaluate.__doc__


@pytest.mark.parametrize("path", PROJECTS, ids=os.path.basename)
def test_hints_are_the_cli_hints_in_python_words(path):
    expected = cli_json(path)["hints"]
    grasp = prehensile.load(path)
    hints = prehensile.analyze(grasp).hints(grasp)
    assert [h["kind"] for h in hints] == [h["kind"] for h in expected]
    for h, e in zip(hints, expected):
        assert (h["point"] is None) == ("point" not in e)
        if h["point"] is not None:
            assert list(h["point"]) == e["point"]
        if h["kind"] == "move-parameter":
            assert (h["parameter"], h["direction"], h["relative"]) == (e["parameter"], e["direction"], e["relative"])
        if h["kind"] == "balance":
            assert "prehensile.balance(grasp)" in h["text"]


def test_the_hint_of_an_unstable_grasp_says_which_way_raises_lambda_1():
    grasp = prehensile.load(project("unstable-squeeze.grasp.json"))
    a = prehensile.analyze(grasp)
    # The object's curvature tops the ranking, then the hand's own top parameter: a 0.1 % move of
    # either the way its hint says raises lambda_1.
    moves = [h for h in a.hints(grasp) if h["kind"] == "move-parameter"]
    assert len(moves) == 2 and moves[0]["parameter"].endswith("kappa_o")
    for hint in moves:
        moved = grasp.copy()
        step = 0.001 * hint["direction"] * math.copysign(1.0, hint["value"])
        moved.set(hint["parameter"], hint["value"] * (1.0 + step))
        assert prehensile.analyze(moved).eigenvalues[0] > a.eigenvalues[0], hint["text"]
    # The frictionless disc: the point nothing resists turning about is the disc's centre.
    disc = prehensile.load(project("three-finger-disc.grasp.json"))
    (turn,) = [h for h in prehensile.analyze(disc).hints(disc) if h["kind"] == "concurrent-normals"]
    assert max(abs(turn["point"][0]), abs(turn["point"][1])) < 1e-12
    assert "rolling or sticking" in turn["text"]
    with pytest.raises(prehensile.ParameterError):
        prehensile.analyze(disc).hints(grasp)


def test_analyse_is_the_documented_alias_of_analyze():
    # docs/python.md, "The analysis": the same function, so the same numbers.
    grasp = prehensile.paper_example()
    assert prehensile.analyse is prehensile.analyze
    assert prehensile.analyse(grasp).eigenvalues.tolist() == prehensile.analyze(grasp).eigenvalues.tolist()
