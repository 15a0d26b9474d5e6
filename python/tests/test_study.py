"""prehensile.study: a study on a 2-worker LocalCluster gives the table a serial run gives; a
worker killed mid-study loses no design and counts none twice; specs are checked field by field."""

import json
import os
import resource
import signal
import stat
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

import prehensile
from prehensile import study
from conftest import project

KAPPA = "fingers[0].joints[1].contacts[0].kappa_f"
STIFFNESS = "fingers[1].joints[0].stiffness"
FORCE = "fingers[0].joints[1].contacts[0].normal_force"


def spec_dict(tmp_path, **changes):
    data = {
        "project": project("paper-example.grasp.json"),
        "parameters": [{"path": KAPPA, "from": 40.0, "to": 400.0}, {"path": STIFFNESS, "from": 0.05, "to": 1.0}],
        "sample": {"method": "random", "count": 3000, "seed": 5},
        "outputs": ["eigenvalues", "verdict", "wrench"],
        "chunk_size": 250,
        "output": str(tmp_path / "study"),
    }
    data.update(changes)
    return data


def cluster(workers=2):
    from distributed import Client, LocalCluster

    c = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    return c, Client(c)


def test_local_cluster_gives_the_serial_table(tmp_path):
    spec = study.spec_from_dict(spec_dict(tmp_path))
    serial = study.run(spec, serial=True, output=str(tmp_path / "serial")).frame()
    c, client = cluster()
    try:
        run = study.run(spec, client=client, output=str(tmp_path / "dask"))
        assert run.workers == 2
        distributed = run.frame()
    finally:
        client.close()
        c.close()
    pd.testing.assert_frame_equal(serial, distributed)
    assert len(serial) == 3000 and list(serial["design"]) == list(range(3000))
    # and each row is what evaluate says of its values
    values = serial[[KAPPA, STIFFNESS]].to_numpy()
    direct = prehensile.evaluate(prehensile.load(spec.project_path), [KAPPA, STIFFNESS], values)
    np.testing.assert_array_equal(serial[["lambda_1", "lambda_2", "lambda_3"]].to_numpy(), direct["eigenvalues"])
    assert list(serial["verdict"]) == list(prehensile.verdict_names(direct["verdict"]))


def test_a_killed_worker_loses_no_design_and_counts_none_twice(tmp_path):
    # margin and epsilon make a chunk take ~0.1 s, so that the victim is busy when it dies
    spec = study.spec_from_dict(spec_dict(tmp_path, outputs=["eigenvalues", "verdict", "margin", "epsilon"],
                                          sample={"method": "latin_hypercube", "count": 16000, "seed": 3},
                                          chunk_size=800))
    c, client = cluster()
    killed = []
    try:
        pids = client.run(os.getpid)

        def on_chunk(k):
            if killed:
                return
            busy = [address for address, keys in client.processing().items() if keys and address in pids]
            assert busy, "no worker had a chunk to lose"
            os.kill(pids[busy[0]], signal.SIGKILL)
            killed.append((busy[0], k))

        run = study.run(spec, client=client, on_chunk=on_chunk)
        after = client.run(os.getpid)
    finally:
        client.close()
        c.close()
    assert killed
    assert pids[killed[0][0]] not in after.values()  # that process is gone (the nanny started another)
    frame = run.frame()  # read() refuses partitions without every design exactly once
    assert len(frame) == 16000
    assert frame["design"].is_unique and list(frame["design"]) == list(range(16000))
    serial = study.run(spec, serial=True, output=str(tmp_path / "serial")).frame()
    pd.testing.assert_frame_equal(serial, frame)


def test_resume_keeps_written_partitions(tmp_path):
    spec = study.spec_from_dict(spec_dict(tmp_path))
    first = study.run(spec, serial=True)
    part = os.path.join(first.folder, "part-00003.csv")
    stamp = os.stat(part).st_mtime_ns
    os.unlink(os.path.join(first.folder, "part-00005.csv"))
    again = study.run(spec, serial=True, resume=True)
    assert os.stat(part).st_mtime_ns == stamp
    pd.testing.assert_frame_equal(first.frame(), again.frame())


def test_samples():
    base = {"project": project("paper-example.grasp.json"), "output": "x"}
    grid = study.spec_from_dict({**base, "parameters": [{"path": KAPPA, "from": 50, "to": 100, "steps": 3},
                                                        {"path": STIFFNESS, "from": 0.1, "to": 0.2, "steps": 2}]})
    assert grid.count == 6
    np.testing.assert_array_equal(study.design_values(grid, 0, 6),
                                  [[50, 0.1], [50, 0.2], [75, 0.1], [75, 0.2], [100, 0.1], [100, 0.2]])
    lhs = study.spec_from_dict({**base, "parameters": [{"path": KAPPA, "from": 50, "to": 100},
                                                       {"path": STIFFNESS, "from": 0.1, "to": 0.2}],
                                "sample": {"method": "latin_hypercube", "count": 500, "seed": 9}})
    u = study.latin_hypercube(lhs)
    for k in range(2):
        assert sorted(np.floor(u[:, k] * 500).astype(int)) == list(range(500))  # one design per stratum
    values = study.design_values(lhs, 0, 500)
    assert values[:, 0].min() >= 50 and values[:, 0].max() < 100
    rnd = study.spec_from_dict({**base, "parameters": [{"path": KAPPA, "from": 50, "to": 100}],
                                "sample": {"method": "random", "count": 1000, "seed": 1}, "chunk_size": 100})
    np.testing.assert_array_equal(study.design_values(rnd, 300, 400), study.design_values(rnd, 300, 400))
    assert not np.array_equal(study.design_values(rnd, 300, 400), study.design_values(rnd, 400, 500))


@pytest.mark.parametrize("changes, field", [
    ({"sample": {"method": "sobol", "count": 10}}, "sample.method"),
    ({"parameters": [{"path": "fingers[3].joints[0].stiffness", "from": 1, "to": 2}]}, "parameters[0].path"),
    ({"parameters": [{"path": KAPPA, "from": 1, "to": "x"}]}, "parameters[0].to"),
    ({"parameters": [{"path": KAPPA, "from": 1, "to": 2, "step": 3}]}, "parameters[0].step"),
    ({"sample": "grid"}, "parameters[0].steps"),
    ({"sample": {"method": "random", "count": 0}}, "sample.count"),
    ({"outputs": ["eigenvalues", "lambda"]}, "outputs[1]"),
    ({"steps": {"reclose": "yes"}}, "steps.reclose"),
    ({"chunk_size": 0}, "chunk_size"),
    ({"format": "parquet"}, "format"),
    ({"colour": "red"}, "colour"),
    ({"project": "paper\0example.grasp.json"}, "project"),
    ({"output": "out\0put"}, "output"),
])
def test_bad_specs_name_the_field(tmp_path, changes, field):
    with pytest.raises(study.StudyError) as e:
        study.spec_from_dict(spec_dict(tmp_path, **changes))
    assert e.value.path == field and str(e.value).startswith(field + ":")


def test_hdf5_partitions_read_back_as_the_csv_ones(tmp_path):
    csv = study.run(study.spec_from_dict(spec_dict(tmp_path)), serial=True, output=str(tmp_path / "csv")).frame()
    h5 = study.run(study.spec_from_dict(spec_dict(tmp_path, format="hdf5")), serial=True,
                   output=str(tmp_path / "h5")).frame()
    pd.testing.assert_frame_equal(csv, h5, check_dtype=False)


def test_command_line(tmp_path):
    spec = tmp_path / "study.json"
    spec.write_text(json.dumps(spec_dict(tmp_path)))
    env = dict(os.environ)
    r = subprocess.run([sys.executable, "-m", "prehensile.study", str(spec), "--serial", "--no-progress"],
                       capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "3000 designs in 12 chunks" in r.stdout and "stable:" in r.stdout
    spec.write_text(json.dumps(spec_dict(tmp_path, outputs=["lambda"])))
    r = subprocess.run([sys.executable, "-m", "prehensile.study", str(spec), "--serial"], capture_output=True,
                       text=True, env=env, timeout=600)
    assert r.returncode == 2 and "outputs[0]: unknown output" in r.stderr


def test_a_reader_that_leaves_is_no_error(tmp_path):
    # `python3 -m prehensile.study SPEC | head -0`: the summary meets a closed pipe; the study is
    # written all the same and nothing is reported.
    spec = tmp_path / "study.json"
    spec.write_text(json.dumps(spec_dict(tmp_path, sample={"method": "random", "count": 500, "seed": 5})))
    reader, writer = os.pipe()
    os.close(reader)
    r = subprocess.run([sys.executable, "-m", "prehensile.study", str(spec), "--serial", "--no-progress"],
                       stdout=writer, stderr=subprocess.PIPE, text=True, timeout=600)
    os.close(writer)
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr and "BrokenPipe" not in r.stderr, r.stderr
    assert len(study.read(tmp_path / "study")) == 500



def test_partitions_and_manifest_are_written_as_every_project_file(tmp_path):
    # prehensile.write_file: read back and compared before the rename, the usual permissions
    # (mkstemp's were 0600), no temporary file left
    spec = study.spec_from_dict(spec_dict(tmp_path, sample={"method": "random", "count": 500, "seed": 5}))
    study.run(spec, serial=True, output=str(tmp_path / "s"), progress=False)
    umask = os.umask(0)
    os.umask(umask)
    names = sorted(os.listdir(tmp_path / "s"))
    assert [n for n in names if n.startswith("part-")] == ["part-00000.csv", "part-00001.csv"]
    assert not [n for n in names if n.startswith(".")], names
    for name in names:
        assert stat.S_IMODE(os.stat(tmp_path / "s" / name).st_mode) == 0o666 & ~umask, name
    assert len(study.read(tmp_path / "s")) == 500


def _file_size_limit():
    # RLIMIT_FSIZE holds for root too: a write past 4 KiB fails with EFBIG (SIGXFSZ ignored)
    resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)


def test_a_study_that_cannot_write_names_the_file_and_the_reason(tmp_path):
    spec = tmp_path / "study.json"
    spec.write_text(json.dumps(spec_dict(tmp_path, sample={"method": "random", "count": 500, "seed": 5})))
    r = subprocess.run([sys.executable, "-m", "prehensile.study", str(spec), "--serial", "--no-progress"],
                       preexec_fn=_file_size_limit, capture_output=True, text=True, timeout=600)
    assert r.returncode == 3, r.stderr
    assert "part-00000.csv" in r.stderr and "File too large" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr, r.stderr
    left = os.listdir(tmp_path / "study")
    assert not [n for n in left if n.startswith(".")], left  # no temporary file
    assert "part-00000.csv" not in left  # nor a partial partition


def test_a_latin_hypercube_is_made_chunk_by_chunk_with_every_stratum_once(tmp_path):
    spec = study.spec_from_dict(spec_dict(tmp_path, sample={"method": "latin_hypercube", "count": 1001, "seed": 4},
                                          parameters=[{"path": KAPPA, "from": 40.0, "to": 400.0},
                                                      {"path": STIFFNESS, "from": 0.05, "to": 1.0},
                                                      {"path": FORCE, "from": 1.0, "to": 2.0}]))
    whole = study.latin_hypercube(spec)
    for k in range(3):
        assert sorted(np.floor(whole[:, k] * 1001).astype(int)) == list(range(1001)), k  # one design a stratum
    # any rows alone give the rows of the whole, so chunks of any size give the same sample
    pieces = np.vstack([study.latin_hypercube(spec, a, min(1001, a + 97)) for a in range(0, 1001, 97)])
    np.testing.assert_array_equal(pieces, whole)
    np.testing.assert_array_equal(study.design_values(spec, 500, 600)[:, 1], 0.05 + whole[500:600, 1] * 0.95)
    # the seed decides the sample, and the columns are not one permutation
    other = study.spec_from_dict({**spec.source, "sample": {"method": "latin_hypercube", "count": 1001, "seed": 5}},
                                 os.path.dirname(spec.project_path))
    assert not np.array_equal(study.latin_hypercube(other), whole)
    assert abs(np.corrcoef(whole.T)[0, 1]) < 0.1 and not np.array_equal(np.argsort(whole[:, 0]),
                                                                      np.argsort(whole[:, 1]))


LARGEST_HYPERCUBE = """
import json, sys, tracemalloc
import numpy as np
from prehensile import study
spec = study.spec_from_dict(json.loads(sys.argv[1]))
tracemalloc.start()
for first in (0, 5 * 10**8, 10**9 - 20000):
    values = study.design_values(spec, first, first + 20000)
    assert values.shape == (20000, 2)
    assert 40.0 <= values[:, 0].min() and values[:, 0].max() < 400.0
    strata = np.floor((values[:, 0] - 40.0) / 360.0 * 10**9)
    assert len(np.unique(strata)) == 20000  # no stratum twice among them
print(tracemalloc.get_traced_memory()[1])
"""


def _address_space_limit():
    # 2 GiB of address space: a sample built whole (16 GB) fails at once rather than filling the machine
    resource.setrlimit(resource.RLIMIT_AS, (2 * 2**30, 2 * 2**30))


def test_a_latin_hypercube_of_the_largest_count_holds_only_its_chunks(tmp_path):
    data = spec_dict(tmp_path, sample={"method": "latin_hypercube", "count": 10**9, "seed": 1}, chunk_size=20000)
    r = subprocess.run([sys.executable, "-c", LARGEST_HYPERCUBE, json.dumps(data)], capture_output=True, text=True,
                       preexec_fn=_address_space_limit, timeout=600)
    assert r.returncode == 0, r.stderr
    assert int(r.stdout) < 20 * 2**20, r.stdout  # a chunk's few MB, not 16 GB


def test_a_study_streams_its_latin_hypercube(tmp_path):
    import tracemalloc

    # 10^7 designs: built whole, the hypercube alone takes 160 MB before the first chunk
    spec = study.spec_from_dict(spec_dict(tmp_path, sample={"method": "latin_hypercube", "count": 10**7, "seed": 2},
                                          chunk_size=2000))

    class Enough(Exception):
        pass

    def stop_after(k):
        if k == 1:
            raise Enough()

    tracemalloc.start()
    try:
        with pytest.raises(Enough):
            study.run(spec, serial=True, on_chunk=stop_after)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 40 * 2**20, peak
    assert sorted(n for n in os.listdir(tmp_path / "study") if n.startswith("part-")) == ["part-00000.csv",
                                                                                         "part-00001.csv"]


def test_resume_refuses_a_folder_of_another_spec(tmp_path):
    first = study.spec_from_dict(spec_dict(tmp_path))
    study.run(first, serial=True)
    os.unlink(tmp_path / "study" / "part-00005.csv")  # as a killed run leaves it
    # another range, written into the same folder: refused, naming both hashes, the folder unchanged
    other = study.spec_from_dict(spec_dict(tmp_path, parameters=[{"path": KAPPA, "from": 400.0, "to": 800.0},
                                                                 {"path": STIFFNESS, "from": 0.05, "to": 1.0}]))
    assert study.spec_hash(other) != study.spec_hash(first)
    before = sorted(os.listdir(tmp_path / "study"))
    with pytest.raises(study.StudyError) as e:
        study.run(other, serial=True, resume=True)
    assert e.value.path == "output"
    assert study.spec_hash(first) in str(e.value) and study.spec_hash(other) in str(e.value), str(e.value)
    assert sorted(os.listdir(tmp_path / "study")) == before
    # the spec that wrote it resumes; without --resume another spec replaces every partition
    study.run(first, serial=True, resume=True)
    assert len(study.read(tmp_path / "study")) == 3000
    smaller = study.spec_from_dict(spec_dict(tmp_path, sample={"method": "random", "count": 500, "seed": 5}))
    study.run(smaller, serial=True)
    assert sorted(n for n in os.listdir(tmp_path / "study") if n.startswith("part-")) == ["part-00000.csv",
                                                                                         "part-00001.csv"]
    # from the command line: exit status 2 and both hashes
    spec_file = tmp_path / "other.json"
    spec_file.write_text(json.dumps(spec_dict(tmp_path)))
    r = subprocess.run([sys.executable, "-m", "prehensile.study", str(spec_file), "--serial", "--no-progress",
                        "--resume"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 2, r.stderr
    assert study.spec_hash(first) in r.stderr and study.spec_hash(smaller) in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("field, text", [
    ("sample.count", "Infinity"), ("sample.count", "NaN"), ("sample.count", "-Infinity"),
    ("sample.seed", "Infinity"), ("sample.seed", "NaN"),
    ("parameters[0].steps", "Infinity"), ("parameters[1].steps", "NaN"),
    ("chunk_size", "Infinity"), ("chunk_size", "NaN"),
    ("parameters[0].from", "NaN"), ("parameters[1].to", "-Infinity"),
])
def test_a_spec_with_a_non_finite_number_exits_2_naming_the_field(tmp_path, field, text):
    data = spec_dict(tmp_path, sample={"method": "random", "count": 100, "seed": 1})
    if field.startswith("parameters"):
        data["sample"] = "grid"
        for p in data["parameters"]:
            p["steps"] = 3
    token = "@@VALUE@@"
    where = data
    parts = field.replace("]", "").replace("[", ".").split(".")
    for part in parts[:-1]:
        where = where[int(part)] if part.isdigit() else where[part]
    where[parts[-1]] = token
    spec_file = tmp_path / "spec.json"
    spec_file.write_text(json.dumps(data).replace(f'"{token}"', text))
    r = subprocess.run([sys.executable, "-m", "prehensile.study", str(spec_file), "--serial", "--no-progress"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr, r.stderr
    words = {"Infinity": "got infinity", "-Infinity": "got minus infinity", "NaN": "got NaN (not a number)"}[text]
    assert f"{field}: expected a " in r.stderr and words in r.stderr, r.stderr
