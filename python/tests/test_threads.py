"""One grasp shared between Python threads: while some set its parameters, others analyse,
evaluate, sweep and save it with the GIL released. Each call works on the grasp as it was when
the call began, so every result equals the serial result of one of the values set."""

import os
import threading
import time

import numpy as np
import pytest

import prehensile
from conftest import project

SET = "fingers[0].joints[1].stiffness"
VALUES = (10.0, 12.0, 15.0)
ROW_PATH = "fingers[1].joints[1].contacts[0].kappa_f"
ROWS = np.linspace(150.0, 250.0, 400).reshape(-1, 1)
# 3 s in all in CI; PREHENSILE_THREAD_TEST_SECONDS=20 for a longer run
SECONDS = float(os.environ.get("PREHENSILE_THREAD_TEST_SECONDS", "3"))
# analyze() keeps the GIL for the paper example's 4 contacts and copies the five-finger hand's 10
PROJECTS = ("paper-example.grasp.json", "five-finger-hand.grasp.json")


def analysis_key(a):
    return a.verdict, a.stiffness.tobytes(), a.eigenvalues.tobytes(), a.eigenvalue_derivatives.tobytes()


def evaluate_key(grasp):
    out = prehensile.evaluate(grasp, [ROW_PATH], ROWS, outputs=["eigenvalues", "stiffness"], threads=1)
    return out["eigenvalues"].tobytes(), out["stiffness"].tobytes()


def sweep_key(grasp):
    s = prehensile.sweep(grasp, ROW_PATH, 150.0, 250.0, 50)
    return s["eigenvalues"].tobytes(), s["current"]


@pytest.mark.parametrize("name", PROJECTS)
def test_a_grasp_shared_between_threads_gives_serial_results(tmp_path, name):
    paper = prehensile.load(project(name))
    serial = []
    for v in VALUES:
        state = paper.copy()
        state[SET] = v
        serial.append({"analysis": analysis_key(prehensile.analyze(state)), "evaluate": evaluate_key(state),
                       "sweep": sweep_key(state), "text": state.dumps()})
    for what in ("analysis", "evaluate", "sweep", "text"):
        assert len({s[what] for s in serial}) == len(VALUES), what  # each value tells its results apart
    allowed = {what: {s[what] for s in serial} for what in serial[0]}

    grasp = paper.copy()
    grasp[SET] = VALUES[0]
    deadline = time.monotonic() + SECONDS / len(PROJECTS)
    failures = []
    counts = {}

    def worker(name, step):
        n = 0
        try:
            while time.monotonic() < deadline:
                step(n)
                n += 1
        except BaseException as e:  # noqa: B902 (a thread's error fails the test below)
            failures.append(f"{name}: {type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''}")
        counts[name] = n

    def setter(n):
        grasp[SET] = VALUES[n % len(VALUES)]

    def analyser(n):
        key = analysis_key(prehensile.analyze(grasp))
        assert key in allowed["analysis"], "an analysis of no grasp that was set"

    def evaluator(n):
        if n % 2 == 0:
            assert evaluate_key(grasp) in allowed["evaluate"], "an evaluation of no grasp that was set"
        else:
            assert sweep_key(grasp) in allowed["sweep"], "a sweep of no grasp that was set"

    def saver(index):
        file = str(tmp_path / f"shared-{index}.grasp.json")

        def save(n):
            grasp.save(file)
            assert prehensile.load(file).dumps() in allowed["text"], "a saved file of no grasp that was set"

        return save

    steps = {"set-0": setter, "set-1": setter, "analyze-0": analyser, "analyze-1": analyser,
             "evaluate-0": evaluator, "evaluate-1": evaluator, "save-0": saver(0), "save-1": saver(1)}
    threads = [threading.Thread(target=worker, args=(name, step)) for name, step in steps.items()]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not failures, failures[:5]
    # every thread ran (a safe write syncs: a loaded disk allows few), and the grasp changed often
    assert all(counts[name] >= 1 for name in steps), counts
    assert counts["set-0"] + counts["set-1"] >= 100, counts
