"""prehensile-cli batch: one analysis per project line, equal to `analyze --format json`; shards
split a file exactly; bad lines are reported by line and the others still analysed."""

import json

import pytest

from conftest import PROJECTS, run_cli


@pytest.fixture
def jsonl(tmp_path):
    lines = [json.dumps(json.load(open(p))) for p in PROJECTS]
    path = tmp_path / "projects.jsonl"
    path.write_text("\n".join(lines) + "\n")
    return path, lines


def test_each_line_equals_analyze(jsonl, tmp_path):
    path, lines = jsonl
    out = tmp_path / "out.jsonl"
    r = run_cli("batch", str(path), "-o", str(out), "--threads", "2")
    assert r.returncode == 0, r.stderr
    results = [json.loads(line) for line in out.read_text().splitlines()]
    assert [x["line"] for x in results] == list(range(1, len(lines) + 1))
    for result, project in zip(results, PROJECTS):
        expected = json.loads(run_cli("analyze", "--format", "json", project).stdout)
        del result["line"]
        assert result == expected, project


def test_shards_partition_the_lines(jsonl):
    path, lines = jsonl
    seen = []
    for i in (1, 2, 3):
        r = run_cli("batch", str(path), "--shard", f"{i}/3", "--no-sensitivities")
        assert r.returncode == 0, r.stderr
        numbers = [json.loads(line)["line"] for line in r.stdout.splitlines()]
        assert numbers == list(range(i, len(lines) + 1, 3))
        seen += numbers
    assert sorted(seen) == list(range(1, len(lines) + 1))


def test_bad_lines_are_reported_and_the_rest_analysed(jsonl, tmp_path):
    path, lines = jsonl
    broken = json.loads(lines[0])
    broken["fingers"][0]["joints"][0]["stiffness"] = -1
    text = "\n".join([lines[0], "{ not json", "", json.dumps(broken), lines[1]]) + "\n"
    path.write_text(text)
    r = run_cli("batch", str(path))
    assert r.returncode == 2
    results = [json.loads(line) for line in r.stdout.splitlines()]
    assert [x["line"] for x in results] == [1, 2, 4, 5]  # the blank line 3 is no project
    assert "verdict" in results[0] and "verdict" in results[3]
    assert results[1]["error"]["message"]
    assert results[2]["error"]["path"] == "fingers[0].joints[0].stiffness"
    assert "-1" in results[2]["error"]["message"]
    assert "4 projects analysed: 2 could not be read" in r.stderr


def test_standard_input_and_refusals(jsonl, tmp_path):
    path, lines = jsonl
    r = run_cli("batch", "-", "--no-sensitivities", input=lines[0] + "\n")
    assert r.returncode == 0 and json.loads(r.stdout)["line"] == 1
    for shard in ("0/3", "4/3", "1/0", "a/b", "2"):
        r = run_cli("batch", str(path), "--shard", shard)
        assert r.returncode == 2 and "--shard" in r.stderr and shard in r.stderr
    r = run_cli("batch", str(path), "-o", str(path))
    assert r.returncode == 2 and "input file" in r.stderr
    assert path.read_text().splitlines() == lines
    r = run_cli("batch", str(tmp_path / "missing.jsonl"))
    assert r.returncode == 2 and "missing.jsonl" in r.stderr


def test_a_failed_write_leaves_the_existing_output(jsonl, tmp_path):
    path, lines = jsonl
    out = tmp_path / "out.jsonl"
    out.write_text("earlier results\n")
    r = run_cli("batch", str(path), "-o", "/dev/full")
    assert r.returncode == 3 and "/dev/full" in r.stderr
    r = run_cli("batch", str(path), "-o", str(tmp_path / "no-folder" / "out.jsonl"))
    assert r.returncode == 3 and "does not exist" in r.stderr
    assert out.read_text() == "earlier results\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.jsonl", "projects.jsonl"]


def test_a_full_disk_midway_leaves_the_existing_output(jsonl, tmp_path):
    import resource
    import signal
    import subprocess

    from conftest import CLI

    path, lines = jsonl
    out = tmp_path / "out.jsonl"
    out.write_text("earlier results\n")

    def full_disk():  # no file of the process may grow past 20 kB: writes fail with EFBIG
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (20000, 20000))

    r = subprocess.run([CLI, "batch", str(path), "-o", str(out)], capture_output=True, text=True,
                       preexec_fn=full_disk, timeout=600)
    assert r.returncode == 3, r.stderr
    assert "File too large" in r.stderr and str(out) in r.stderr
    assert out.read_text() == "earlier results\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.jsonl", "projects.jsonl"]
