"""Shared fixtures of the Python tests, run by ctest (python/CMakeLists.txt) with PYTHONPATH on
the build tree's package and PREHENSILE_CLI / PREHENSILE_SOURCE_DIR set. Nothing is skipped when
something is missing: a missing input fails the test."""

import glob
import os
import subprocess

import pytest


def _required(name):
    value = os.environ.get(name)
    if not value:
        raise RuntimeError(f"{name} is not set: run these tests through ctest (python/CMakeLists.txt)")
    return value


SOURCE_DIR = _required("PREHENSILE_SOURCE_DIR")
CLI = _required("PREHENSILE_CLI")
PROJECTS = sorted(glob.glob(os.path.join(SOURCE_DIR, "projects", "*.grasp.json")))
assert len(PROJECTS) >= 14, f"expected the example projects in {SOURCE_DIR}/projects"


def project(name):
    return os.path.join(SOURCE_DIR, "projects", name)


def run_cli(*args, input=None):
    return subprocess.run([CLI, *args], input=input, capture_output=True, text=True, timeout=600)


@pytest.fixture
def paper():
    import prehensile

    return prehensile.load(project("paper-example.grasp.json"))
