"""Projects from Python: load, save, parameters by path, and errors that name the field."""

import json
import os
import pickle

import numpy as np
import pytest

import prehensile
from conftest import PROJECTS, project


@pytest.mark.parametrize("path", PROJECTS, ids=os.path.basename)
def test_save_load_round_trip(path, tmp_path):
    grasp = prehensile.load(path)
    out = tmp_path / "copy.grasp.json"
    grasp.save(str(out))
    again = prehensile.load(str(out))
    assert again == grasp
    assert again.dumps() == grasp.dumps()
    assert prehensile.loads(grasp.dumps()) == grasp
    assert pickle.loads(pickle.dumps(grasp)) == grasp


def test_get_set_and_units(paper):
    path = "fingers[0].joints[1].stiffness"
    assert paper.unit(path) == "Nm/rad"
    before = paper[path]
    copy = paper.copy()
    copy[path] = 2 * before
    assert copy.get(path) == 2 * before
    assert paper[path] == before  # the copy is independent
    assert copy != paper
    assert paper.unit("fingers[0].joints[1].contacts[0].kappa_f") == "1/m"
    assert set(paper.parameters()) >= {path, "object.pose.x"}
    for p in paper.parameters():
        assert np.isfinite(paper[p]), p


def test_set_changes_the_analysis_as_the_file_would(paper, tmp_path):
    path = "fingers[0].joints[1].contacts[0].kappa_f"
    paper[path] = 250.0
    file = tmp_path / "edited.grasp.json"
    paper.save(str(file))
    np.testing.assert_array_equal(prehensile.analyze(paper).stiffness,
                                  prehensile.analyze(prehensile.load(str(file))).stiffness)


@pytest.mark.parametrize("path, message", [
    ("fingers[7].joints[0].stiffness", "fingers[7]: "),
    ("fingers[0].joints[0].kapa_o", "fingers[0].joints[0].kapa_o: unknown parameter"),
    ("object.outline.side", "object.outline.side"),
])
def test_bad_paths_raise_with_the_path(paper, path, message):
    with pytest.raises(prehensile.ParameterError) as e:
        paper.get(path)
    assert message in str(e.value)
    assert e.value.path == path or path.startswith(e.value.path)
    with pytest.raises(prehensile.ParameterError):
        paper.set(path, 1.0)
    with pytest.raises(ValueError):  # a ParameterError is a ValueError
        paper[path]


@pytest.mark.parametrize("path, value, words", [
    ("fingers[0].joints[1].stiffness", -3.0, "expected a positive number, got -3"),
    ("fingers[0].joints[1].stiffness", float("nan"), "expected a finite number"),
    ("fingers[0].joints[1].length", -0.01, "fingers[0].joints[1].length"),
    ("fingers[1].joints[0].contacts[0].normal_force", -1.0, "normal_force"),
    ("object.outline.radius", -0.01, "object.outline.radius"),
])
def test_bad_values_raise_with_the_path_and_leave_the_grasp(paper, path, value, words):
    before = paper.copy()
    with pytest.raises(prehensile.ParameterError) as e:
        paper.set(path, value)
    assert words in str(e.value)
    assert e.value.path.startswith(path.rsplit(".", 1)[0])
    assert paper == before


def test_load_errors_name_the_file_and_the_field(tmp_path):
    missing = str(tmp_path / "nothing.grasp.json")
    with pytest.raises(prehensile.ProjectError) as e:
        prehensile.load(missing)
    assert missing in str(e.value)
    bad = tmp_path / "bad.grasp.json"
    data = json.load(open(project("paper-example.grasp.json")))
    data["fingers"][1]["joints"][0]["stiffness"] = -0.5
    bad.write_text(json.dumps(data))
    with pytest.raises(prehensile.ProjectError) as e:
        prehensile.load(str(bad))
    assert e.value.path == "fingers[1].joints[0].stiffness" and e.value.path in str(e.value)
    assert "-0.5" in str(e.value)
    with pytest.raises(prehensile.ProjectError, match="JSON|json|parse"):
        prehensile.loads("{ not json")


def test_save_failures_raise_and_keep_the_existing_file(paper, tmp_path):
    target = tmp_path / "kept.grasp.json"
    paper.save(str(target))
    before = target.read_bytes()
    with pytest.raises(prehensile.WriteError) as e:
        paper.save("/dev/full")
    assert "/dev/full" in str(e.value)
    with pytest.raises(prehensile.WriteError) as e:
        paper.save(str(tmp_path / "no-such-folder" / "x.grasp.json"))
    assert "does not exist" in str(e.value)
    with pytest.raises(prehensile.WriteError):
        paper.save(str(tmp_path))  # a folder
    assert target.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["kept.grasp.json"]  # no temporary left


def test_write_file_writes_safely_or_raises_and_keeps_the_existing_file(tmp_path):
    target = tmp_path / "data.bin"
    payload = bytes(range(256)) * 1000
    prehensile.write_file(str(target), payload)
    assert target.read_bytes() == payload
    umask = os.umask(0)
    os.umask(umask)
    assert os.stat(target).st_mode & 0o777 == 0o666 & ~umask  # the usual permissions, not mkstemp's 0600
    with pytest.raises(prehensile.WriteError) as e:
        prehensile.write_file("/dev/full", b"x")
    assert "/dev/full" in str(e.value)
    with pytest.raises(prehensile.WriteError) as e:
        prehensile.write_file(str(tmp_path / "no-such-folder" / "x.bin"), b"x")
    assert "does not exist" in str(e.value) and "no-such-folder" in str(e.value)
    with pytest.raises(TypeError):
        prehensile.write_file(str(target), "text, not bytes")
    assert target.read_bytes() == payload
    assert sorted(p.name for p in tmp_path.iterdir()) == ["data.bin"]  # no temporary left


def test_balance_close_sweep_map_and_mode_energy(paper):
    squeezed = paper.copy()
    squeezed["fingers[0].joints[1].contacts[0].normal_force"] = 3.0
    assert prehensile.analyze(squeezed).verdict == "not in equilibrium"
    balanced = prehensile.balance(squeezed)
    assert prehensile.analyze(balanced).in_equilibrium
    closed = prehensile.close(paper, keep=True)
    assert prehensile.analyze(closed).in_equilibrium
    s = prehensile.sweep(paper, "fingers[0].joints[1].contacts[0].kappa_f", 50.0, 400.0, 8)
    assert s["eigenvalues"].shape == (8, 3) and s["value"][0] == 50.0 and s["value"][-1] == 400.0
    # each point is analyze() of the grasp with that value
    g = paper.copy()
    g["fingers[0].joints[1].contacts[0].kappa_f"] = s["value"][3]
    np.testing.assert_array_equal(s["eigenvalues"][3], prehensile.analyze(g).eigenvalues)
    m = prehensile.stability_map(paper, ("fingers[0].joints[1].contacts[0].kappa_f", 50.0, 400.0, 6),
                                 ("fingers[0].joints[1].stiffness", 0.1, 1.0, 4))
    assert m["values"].shape == (4, 6) and m["verdict"].shape == (4, 6)
    g = paper.copy()
    g["fingers[0].joints[1].contacts[0].kappa_f"] = m["x"][2]
    g["fingers[0].joints[1].stiffness"] = m["y"][1]
    assert m["values"][1, 2] == prehensile.analyze(g).eigenvalues[0]
    e = prehensile.mode_energy(paper, 0, 1e-3, 11)
    assert e["energy"].shape == (11,)
    # at small amplitude the energy is the quadratic 1/2 lambda a^2 to second order
    assert e["energy"][5] == pytest.approx(0.0, abs=1e-15)
    assert e["energy"][6] == pytest.approx(e["quadratic"][6], rel=1e-2)
    with pytest.raises(prehensile.ParameterError, match="mode"):
        prehensile.mode_energy(paper, 3)
    with pytest.raises(prehensile.ParameterError, match="minimum_force"):
        prehensile.balance(paper, 0.0)


@pytest.mark.parametrize("call", [
    lambda d: prehensile.load(str(d / "paper.grasp.json") + "\0junk"),
    lambda d: prehensile.paper_example().save(str(d / "x") + "\0y"),
    lambda d: prehensile.write_file(str(d / "x") + "\0y", b"data"),
], ids=["load", "save", "write_file"])
def test_a_path_with_a_nul_is_refused_as_open_refuses_it(tmp_path, call):
    # The C library reads a name only to its NUL: "x\0y" would write the file x.
    prehensile.paper_example().save(str(tmp_path / "paper.grasp.json"))
    with pytest.raises(ValueError, match="holds a NUL character"):
        call(tmp_path)
    with pytest.raises(ValueError):
        open(str(tmp_path / "x") + "\0y", "wb")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["paper.grasp.json"]


def _heavy_grasp():
    """The paper example with 10 joints a finger and 4 contacts a link: an analysis of tens of ms."""
    data = json.loads(prehensile.paper_example().dumps())
    for finger in data["fingers"]:
        joints = []
        for j in range(10):
            joint = json.loads(json.dumps(finger["joints"][min(j, 1)]))
            joint["contacts"] = [dict(joint["contacts"][0], position=0.03 * (k + 0.5) / 4) for k in range(4)]
            joints.append(joint)
        finger["joints"] = joints
    return prehensile.loads(json.dumps(data))


@pytest.mark.parametrize("run", [
    lambda g: prehensile.sweep(g, "object.pose.x", 0.0, 1e-3, 1000),
    lambda g: prehensile.stability_map(g, ("object.pose.x", 0.0, 1e-3, 2), ("object.pose.y", 0.0, 1e-3, 1000)),
], ids=["sweep", "stability_map"])
def test_ctrl_c_stops_a_sweep_and_a_map(run):
    import _thread
    import threading
    import time

    grasp = _heavy_grasp()
    start = time.monotonic()
    prehensile.analyze(grasp, sensitivities=False)
    point = time.monotonic() - start  # a point's time: the whole run takes 1000 to 2000 of them
    timer = threading.Timer(0.3, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        run(grasp)
    timer.cancel()
    assert time.monotonic() - start < 0.3 + 2.0 + 20 * point, point  # the points under way, not the rest
    # and the next call runs normally
    assert prehensile.sweep(grasp, "object.pose.x", 0.0, 1e-3, 2)["eigenvalues"].shape == (2, 3)


def test_a_sweep_has_at_most_a_million_steps(paper):
    path = "fingers[0].joints[1].stiffness"
    with pytest.raises(prehensile.ParameterError) as e:
        prehensile.sweep(paper, path, 1.0, 2.0, 1_000_001)
    assert str(e.value) == "steps: expected 2 to 1000000 points, got 1000001" and e.value.path == "steps"
    with pytest.raises(prehensile.ParameterError, match="expected 2 to 1000000 points, got 1"):
        prehensile.sweep(paper, path, 1.0, 2.0, 1)
    with pytest.raises(prehensile.ParameterError, match="expected 2 to 1000 steps, got 1001"):
        prehensile.stability_map(paper, (path, 1.0, 2.0, 1001), ("object.pose.x", 0.0, 1e-3, 2))


def test_a_map_point_whose_rebalance_fails_says_so(paper):
    # The distal normals tilted far apart: at (-1.5, 1.5) no normal forces balance, so that point
    # was never analysed (its verdict code reads degenerate) and its failure says why; (0.5, 0)
    # balances and is analysed (no failure).
    m = prehensile.stability_map(paper, ("fingers[0].joints[1].contacts[0].normal_tilt", -1.5, 1.5, 4),
                                 ("fingers[1].joints[1].contacts[0].normal_tilt", -1.5, 1.5, 3), rebalance=True)
    assert m["failure"][2][0] == "re-balance failed"
    assert np.isnan(m["values"][2, 0])
    assert m["failure"][1][2] == ""
    assert prehensile.VERDICTS[m["verdict"][1, 2]] == "stable"
    assert len(m["failure"]) == 3 and all(len(row) == 4 for row in m["failure"])
