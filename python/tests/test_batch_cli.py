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
    assert "4 projects: 2 analysed, 2 could not be read" in r.stderr


def test_a_line_longer_than_a_project_is_refused_and_the_rest_analysed(jsonl, tmp_path):
    # One line of 64 MiB without a newline until its end, between two projects: refused by its
    # length (read to its end, not held), the lines around it analysed, on standard input too.
    path, lines = jsonl
    limit = 4 * 1024 * 1024
    long_line = '{"name": "' + "x" * (16 * limit) + '"}'
    text = "\n".join([lines[0], long_line, lines[1]]) + "\n"
    path.write_text(text)
    for args, stdin in (([str(path)], None), (["-"], text)):
        r = run_cli("batch", *args, "--no-sensitivities", input=stdin)
        assert r.returncode == 2, r.stderr
        results = [json.loads(line) for line in r.stdout.splitlines()]
        assert [x["line"] for x in results] == [1, 2, 3]
        assert "verdict" in results[0] and "verdict" in results[2]
        assert results[1]["error"]["message"] == (f"the line is {len(long_line)} bytes, more than a project may be "
                                                  f"({limit})")
    # Held, a line of 320 MiB would need more memory than the 160 MiB of address space the run
    # has here: it streams through standard input, refused by its length, and the next line is
    # analysed. (One thread: the limit is then the same on every machine.)
    import resource
    import subprocess
    import threading

    from conftest import CLI

    def cap_memory():
        resource.setrlimit(resource.RLIMIT_AS, (160 << 20, 160 << 20))

    p = subprocess.Popen([CLI, "batch", "-", "--no-sensitivities", "--threads", "1"], stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, preexec_fn=cap_memory)

    def feed():
        p.stdin.write(b'{"name": "')
        chunk = b"x" * (1 << 20)
        for _ in range(320):
            p.stdin.write(chunk)
        p.stdin.write(b'"}\n' + lines[0].encode() + b"\n")
        p.stdin.close()

    feeder = threading.Thread(target=feed)
    feeder.start()
    out = p.stdout.read().decode()
    err = p.stderr.read().decode()
    p.wait(timeout=600)
    feeder.join()
    assert p.returncode == 2, err
    results = [json.loads(line) for line in out.splitlines()]
    assert [x["line"] for x in results] == [1, 2]
    assert results[0]["error"]["message"].startswith(f"the line is {(320 << 20) + 12} bytes")
    assert "verdict" in results[1]
    # A line of exactly the limit is read whole (and fails as the JSON it is not).
    path.write_text(lines[0] + "\n" + "x" * limit + "\n")
    r = run_cli("batch", str(path), "--no-sensitivities")
    results = [json.loads(line) for line in r.stdout.splitlines()]
    assert "more than a project may be" not in results[1]["error"]["message"]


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
