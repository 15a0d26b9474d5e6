"""Design studies on Dask: many designs of one grasp, evaluated in chunks on a cluster.

    python3 -m prehensile.study SPEC.json [--scheduler tcp://HOST:8786] [--workers N]

A study is a sample over parameter ranges of a project (a grid, a random sample or a Latin
hypercube), the outputs chosen, and a folder for the results. The designs are cut into chunks;
each chunk is one task, run by prehensile.evaluate on a worker of a dask.distributed cluster
(by default a LocalCluster on this machine). The client writes each chunk's rows as one
partition, part-NNNNN.csv (or .h5), atomically (a temporary file renamed into place), as
results arrive. A task whose worker dies is run again by the scheduler; a chunk is written once
whatever happens, so the output holds every design exactly once, and study.json records what
was run. study-spec.json, written before the first partition, records the spec's hash, so that
--resume refuses a folder another spec wrote. read(folder) gives the table as a pandas DataFrame.

The spec (JSON; relative paths are relative to the spec's folder):

    {
      "project": "../paper-example.grasp.json",
      "parameters": [
        {"path": "fingers[0].joints[1].contacts[0].kappa_f", "from": 50, "to": 400, "steps": 36},
        {"path": "fingers[0].joints[1].stiffness", "from": 0.1, "to": 1.0, "steps": 10}
      ],
      "sample": "grid",                       # or {"method": "random" | "latin_hypercube",
                                              #     "count": 100000, "seed": 1}
      "outputs": ["eigenvalues", "verdict"],  # any of prehensile.OUTPUTS
      "steps": {"follow_outline": false, "reclose": false, "rebalance": false},
      "chunk_size": 10000,
      "output": "paper-example-study",
      "format": "csv"                         # or "hdf5" (needs h5py)
    }

docs/python.md has a worked study.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import re
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

import numpy as np

import prehensile
from prehensile._sampling import latin_hypercube
from prehensile.errors import ParameterError

MAX_DESIGNS = 10**9
METHODS = ("grid", "random", "latin_hypercube")


class StudyError(prehensile.Error, ValueError):
    """A study spec that cannot be run, naming the field ("parameters[1].to")."""


# --------------------------------------------------------------------------- the spec


@dataclass
class Parameter:
    path: str
    lower: float
    upper: float
    steps: int = 0  # grid only


@dataclass
class Spec:
    """A study, read and checked by read_spec()."""

    project_path: str
    project_text: str
    parameters: list
    method: str
    count: int
    seed: int
    outputs: list
    steps: dict
    chunk_size: int
    output: str
    format: str
    source: dict = field(default_factory=dict)

    @property
    def paths(self) -> list:
        return [p.path for p in self.parameters]

    @property
    def chunks(self) -> int:
        return (self.count + self.chunk_size - 1) // self.chunk_size


def _fail(path: str, message: str):
    raise StudyError(f"{path}: {message}", path)


def _shown(value: Any) -> str:
    """A spec's value as a message gives it: JSON's spelling, non-finite numbers in words (Python's
    json reads Infinity, -Infinity and NaN, which are no JSON)."""
    if isinstance(value, float) and math.isnan(value):
        return "NaN (not a number)"
    if isinstance(value, float) and math.isinf(value):
        return "infinity" if value > 0 else "minus infinity"
    return json.dumps(value)


def _number(value: Any, path: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        _fail(path, f"expected a finite number, got {_shown(value)}")
    return float(value)


def _whole(value: Any, path: str, lo: int, hi: int) -> int:
    if (isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value)
            or value != int(value) or not lo <= value <= hi):
        _fail(path, f"expected a whole number from {lo} to {hi}, got {_shown(value)}")
    return int(value)


def spec_from_dict(data: dict, base: str = ".") -> Spec:
    """Checks a study spec given as a dict; relative paths are taken from `base`."""
    if not isinstance(data, dict):
        _fail("spec", "expected a JSON object")
    known = {"project", "parameters", "sample", "outputs", "steps", "chunk_size", "output", "format", "description"}
    for key in data:
        if key not in known:
            _fail(key, f"unknown key (allowed: {', '.join(sorted(known))})")
    if "project" not in data or not isinstance(data["project"], str):
        _fail("project", "expected the path of a project file")
    if "\0" in data["project"]:
        _fail("project", f"the path {json.dumps(data['project'])} holds a NUL character, which no file name can")
    project_path = os.path.normpath(os.path.join(base, data["project"]))
    try:
        with open(project_path, "r", encoding="utf-8") as f:
            project_text = f.read()
    except OSError as e:
        _fail("project", f"cannot read {project_path}: {e.strerror}")
    grasp = prehensile.loads(project_text)

    sample = data.get("sample", "grid")
    if isinstance(sample, str):
        sample = {"method": sample}
    if not isinstance(sample, dict):
        _fail("sample", 'expected "grid" or {"method": ..., "count": ..., "seed": ...}')
    method = sample.get("method", "grid")
    if method not in METHODS:
        _fail("sample.method", f"expected one of {', '.join(METHODS)}, got {json.dumps(method)}")
    for key in sample:
        if key not in ("method", "count", "seed"):
            _fail(f"sample.{key}", "unknown key (allowed: method, count, seed)")

    raw = data.get("parameters")
    if not isinstance(raw, list) or not raw:
        _fail("parameters", "expected a list of {path, from, to} (and steps for a grid)")
    parameters = []
    for k, p in enumerate(raw):
        where = f"parameters[{k}]"
        if not isinstance(p, dict):
            _fail(where, "expected {path, from, to}")
        for key in p:
            if key not in ("path", "from", "to", "steps"):
                _fail(f"{where}.{key}", "unknown key (allowed: path, from, to, steps)")
        if not isinstance(p.get("path"), str):
            _fail(f"{where}.path", "expected a parameter path such as fingers[0].joints[0].stiffness")
        try:
            grasp.get(p["path"])
        except ParameterError as e:
            raise StudyError(f"{where}.path: {e}", f"{where}.path") from None
        lower = _number(p.get("from"), f"{where}.from")
        upper = _number(p.get("to"), f"{where}.to")
        steps = 0
        if method == "grid":
            steps = _whole(p.get("steps"), f"{where}.steps", 1, 10**6)
        elif "steps" in p:
            _fail(f"{where}.steps", f"a {method} sample has no steps (its count is sample.count)")
        parameters.append(Parameter(p["path"], lower, upper, steps))
    paths = [p.path for p in parameters]
    if len(set(paths)) != len(paths):
        _fail("parameters", "a path is given twice")

    if method == "grid":
        if "count" in sample or "seed" in sample:
            _fail("sample", "a grid has no count or seed (its size is the product of the steps)")
        count = math.prod(p.steps for p in parameters)
        if count > MAX_DESIGNS:
            _fail("parameters", f"the grid has {count} designs, more than {MAX_DESIGNS}")
        seed = 0
    else:
        count = _whole(sample.get("count"), "sample.count", 1, MAX_DESIGNS)
        seed = _whole(sample.get("seed", 0), "sample.seed", 0, 2**63 - 1)

    outputs = data.get("outputs", ["eigenvalues", "verdict"])
    if not isinstance(outputs, list) or not outputs:
        _fail("outputs", f"expected a list of outputs ({', '.join(prehensile.OUTPUTS)})")
    for k, o in enumerate(outputs):
        if o not in prehensile.OUTPUTS:
            _fail(f"outputs[{k}]", f"unknown output {json.dumps(o)} (allowed: {', '.join(prehensile.OUTPUTS)})")
    steps = data.get("steps", {})
    if not isinstance(steps, dict):
        _fail("steps", "expected {follow_outline, reclose, rebalance}")
    for key, value in steps.items():
        if key not in ("follow_outline", "reclose", "rebalance"):
            _fail(f"steps.{key}", "unknown key (allowed: follow_outline, reclose, rebalance)")
        if not isinstance(value, bool):
            _fail(f"steps.{key}", f"expected true or false, got {json.dumps(value)}")
    chunk_size = _whole(data.get("chunk_size", 10000), "chunk_size", 1, 10**7)
    output = data.get("output")
    if not isinstance(output, str) or not output:
        _fail("output", "expected the folder to write the results to")
    if "\0" in output:
        _fail("output", f"the path {json.dumps(output)} holds a NUL character, which no folder name can")
    fmt = data.get("format", "csv")
    if fmt not in ("csv", "hdf5"):
        _fail("format", f'expected "csv" or "hdf5", got {json.dumps(fmt)}')
    if fmt == "hdf5":
        try:
            import h5py  # noqa: F401
        except ImportError:
            _fail("format", "hdf5 needs h5py (Debian: python3-h5py); use csv")
    return Spec(project_path, project_text, parameters, method, count, seed, list(outputs),
                {k: bool(v) for k, v in steps.items()}, chunk_size, os.path.normpath(os.path.join(base, output)),
                fmt, data)


def read_spec(path: str) -> Spec:
    """Reads and checks a study spec file; StudyError names the field."""
    try:
        with open(path, "r", encoding="utf-8") as f:
            data = json.load(f)
    except OSError as e:
        raise StudyError(f"{path}: cannot read: {e.strerror}", "") from None
    except json.JSONDecodeError as e:
        raise StudyError(f"{path}: not JSON: {e.msg} at line {e.lineno} column {e.colno}", "") from None
    return spec_from_dict(data, os.path.dirname(os.path.abspath(path)))


# --------------------------------------------------------------------------- the designs


def design_values(spec: Spec, start: int, stop: int) -> np.ndarray:
    """The (stop - start, P) parameter values of designs start to stop - 1, made for those rows
    alone (memory in proportion to stop - start, whatever the count). A grid runs through the
    last parameter fastest; a random sample draws chunk k from its own generator seeded with
    (seed, k); a Latin hypercube takes its rows from latin_hypercube()."""
    lower = np.array([p.lower for p in spec.parameters])
    upper = np.array([p.upper for p in spec.parameters])
    if spec.method == "grid":
        index = np.unravel_index(np.arange(start, stop), [p.steps for p in spec.parameters])
        columns = []
        for k, p in enumerate(spec.parameters):
            axis = np.linspace(p.lower, p.upper, p.steps) if p.steps > 1 else np.array([p.lower])
            columns.append(axis[index[k]])
        return np.column_stack(columns)
    if spec.method == "random":
        chunk = start // spec.chunk_size
        rng = np.random.default_rng([spec.seed, chunk])
        u = rng.random((stop - start, len(spec.parameters)))
        return lower + u * (upper - lower)
    return lower + latin_hypercube(spec, start, stop) * (upper - lower)


def output_columns(outputs: list) -> list:
    """The table's column names of each output."""
    names = []
    for o in outputs:
        if o == "eigenvalues":
            names += ["lambda_1", "lambda_2", "lambda_3"]
        elif o == "wrench":
            names += ["G_x", "G_y", "G_zeta"]
        elif o == "stiffness":
            names += [f"H_{r}{c}" for r in range(1, 4) for c in range(1, 4)]
        elif o == "eigenvectors":
            names += [f"v{p}_{a}" for p in range(1, 4) for a in ("x", "y", "zeta")]
        else:
            names.append(o)
    return names


def evaluate_chunk(project_text: str, paths: list, values: np.ndarray, outputs: list, steps: dict, first: int,
                   threads: int = 1):
    """One chunk of a study: the designs' table (a pandas DataFrame), rows first .. first + len - 1.
    Runs on a worker; everything it needs comes in its arguments."""
    import pandas as pd

    grasp = prehensile.loads(project_text)
    result = prehensile.evaluate(grasp, paths, values, outputs=outputs, threads=threads, invalid="mark", **steps)
    n = values.shape[0]
    table = {"design": np.arange(first, first + n, dtype=np.int64)}
    for k, path in enumerate(paths):
        table[path] = values[:, k]
    for o in outputs:
        column = result[o]
        if o == "verdict":
            table["verdict"] = prehensile.verdict_names(column)
        elif o == "eigenvalues" or o == "wrench":
            for c, name in enumerate(output_columns([o])):
                table[name] = column[:, c]
        elif o == "stiffness":
            for c, name in enumerate(output_columns([o])):
                table[name] = column[:, c // 3, c % 3]
        elif o == "eigenvectors":
            # v{p}_{axis}: component `axis` of eigenvector p (column p of the 3 x 3 matrix)
            for c, name in enumerate(output_columns([o])):
                table[name] = column[:, c % 3, c // 3]
        else:
            table[o] = column
    errors = np.full(n, "", dtype=object)
    for row, why in result["errors"]:
        errors[row] = why
    table["error"] = errors
    return pd.DataFrame(table)


# --------------------------------------------------------------------------- partitions


def _part_name(chunk: int, fmt: str) -> str:
    return f"part-{chunk:05d}." + ("csv" if fmt == "csv" else "h5")


def _write_part(folder: str, chunk: int, frame, fmt: str) -> str:
    """Writes one partition as the project writes every file (prehensile.write_file: a temporary
    file in the folder, synced, read back and compared byte for byte, renamed into place)."""
    final = os.path.join(folder, _part_name(chunk, fmt))
    if fmt == "csv":
        # pandas writes each double's shortest repr; read_part parses it back exactly
        data = frame.to_csv(index=False, lineterminator="\n").encode("utf-8")
    else:
        import io

        import h5py

        buffer = io.BytesIO()
        with h5py.File(buffer, "w") as h:
            for name in frame.columns:
                column = frame[name].to_numpy()
                if column.dtype == object:
                    h.create_dataset(name, data=column.astype(str).astype(h5py.string_dtype()))
                else:
                    h.create_dataset(name, data=column)
            h.attrs["columns"] = json.dumps(list(frame.columns))
        data = buffer.getvalue()
    prehensile.write_file(final, data)
    return final


def _read_part(path: str):
    import pandas as pd

    if path.endswith(".csv"):
        frame = pd.read_csv(path, keep_default_na=False, na_values=["", "NaN", "nan"],
                            dtype={"error": str, "verdict": str}, float_precision="round_trip")
        frame["error"] = frame["error"].fillna("")  # no error: an empty text, not a missing value
        return frame
    import h5py

    with h5py.File(path, "r") as h:
        columns = json.loads(h.attrs["columns"])
        data = {}
        for name in columns:
            values = h[name][()]
            if values.dtype.kind in ("O", "S"):
                values = np.array([v.decode("utf-8") if isinstance(v, bytes) else v for v in values], dtype=object)
            data[name] = values
    return pd.DataFrame(data, columns=columns)


def read(folder: str):
    """The table of a study's folder as one pandas DataFrame, ordered by design. Checks that the
    partitions hold every design exactly once (study.json says how many)."""
    import pandas as pd

    manifest_path = os.path.join(folder, "study.json")
    with open(manifest_path, "r", encoding="utf-8") as f:
        manifest = json.load(f)
    fmt = manifest["format"]
    frames = [_read_part(os.path.join(folder, _part_name(k, fmt))) for k in range(manifest["chunks"])]
    frame = pd.concat(frames, ignore_index=True).sort_values("design", kind="stable").reset_index(drop=True)
    designs = frame["design"].to_numpy()
    if len(designs) != manifest["designs"] or not np.array_equal(designs, np.arange(manifest["designs"])):
        raise StudyError(f"{folder}: the partitions do not hold designs 0 to {manifest['designs'] - 1} exactly once",
                         "")
    return frame


# --------------------------------------------------------------------------- running

SPEC_RECORD = "study-spec.json"
_PART_FILE = re.compile(r"part-[0-9]{5,}\.(csv|h5)")


def _spec_identity(spec: Spec) -> dict:
    """What decides a study's partitions (not where they go): the project's text, the parameters,
    the sample, the outputs, the steps, the chunks and the format."""
    return {
        "project_sha256": hashlib.sha256(spec.project_text.encode("utf-8")).hexdigest(),
        "parameters": [{"path": p.path, "from": p.lower, "to": p.upper, "steps": p.steps} for p in spec.parameters],
        "method": spec.method,
        "count": spec.count,
        "seed": spec.seed,
        "outputs": list(spec.outputs),
        "steps": {k: bool(spec.steps.get(k, False)) for k in ("follow_outline", "reclose", "rebalance")},
        "chunk_size": spec.chunk_size,
        "format": spec.format,
    }


def spec_hash(spec: Spec) -> str:
    """The spec's hash (16 hex digits of the SHA-256 of _spec_identity): two specs with the same
    hash write the same partitions."""
    text = json.dumps(_spec_identity(spec), sort_keys=True)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def _recorded_spec_hash(folder: str) -> Optional[str]:
    """The hash of the spec that wrote the folder's partitions (study-spec.json, written before
    them, or study.json), None when neither says."""
    for name in (SPEC_RECORD, "study.json"):
        try:
            with open(os.path.join(folder, name), "r", encoding="utf-8") as f:
                recorded = json.load(f).get("spec_hash")
        except (OSError, ValueError, AttributeError):
            continue
        if isinstance(recorded, str):
            return recorded
    return None



@dataclass
class Study:
    """What run() did: the folder, how many designs and chunks, and how long it took."""

    folder: str
    designs: int
    chunks: int
    elapsed: float
    workers: int = 0

    def frame(self):
        """The results as a pandas DataFrame (read(folder))."""
        return read(self.folder)


def _progress(total: int, enabled: bool):
    if not enabled:
        return None
    try:
        from tqdm import tqdm

        return tqdm(total=total, unit="design", unit_scale=True, file=sys.stderr, smoothing=0.1)
    except ImportError:
        return None


def run(spec, *, client=None, scheduler: Optional[str] = None, workers: Optional[int] = None, serial: bool = False,
        output: Optional[str] = None, resume: bool = False, progress: bool = False,
        on_chunk: Optional[Callable[[int], None]] = None) -> Study:
    """Runs a study (a Spec, a dict or a spec file's path) and writes its partitions.

    serial=True evaluates the chunks one after the other in this process (all cores, no Dask).
    Otherwise the chunks go to a dask.distributed cluster: `client` if given, else one connected
    to `scheduler` ("tcp://HOST:8786"), else a LocalCluster of `workers` processes (default: one
    per core, one thread each). resume=True keeps the partitions a killed run already wrote.
    on_chunk(k) is called on this side as chunk k is written (for tests and progress)."""
    if isinstance(spec, str):
        spec = read_spec(spec)
    elif isinstance(spec, dict):
        spec = spec_from_dict(spec)
    folder = output or spec.output
    os.makedirs(folder, exist_ok=True)
    manifest_path = os.path.join(folder, "study.json")
    this_hash = spec_hash(spec)
    parts = [name for name in os.listdir(folder) if _PART_FILE.fullmatch(name)]
    if resume and parts:
        recorded = _recorded_spec_hash(folder)
        if recorded != this_hash:
            whose = f"another spec (spec hash {recorded})" if recorded else "a spec it does not record"
            raise StudyError(f"output: {folder} holds partitions written by {whose}, not by this spec (spec hash "
                             f"{this_hash}); run without --resume to replace them, or give another output folder",
                             "output")
    if os.path.exists(manifest_path):
        os.unlink(manifest_path)  # the folder's table is unknown until this run ends
    if not resume:
        for name in parts:  # this spec's, or another's: the folder is this run's now
            os.unlink(os.path.join(folder, name))
    # Which spec the partitions belong to, before the first of them: a resumed run checks it.
    record = {"prehensile_study_spec": 1, "spec_hash": this_hash, **_spec_identity(spec)}
    prehensile.write_file(os.path.join(folder, SPEC_RECORD), (json.dumps(record, indent=2) + "\n").encode("utf-8"))
    done = set()
    if resume:
        for k in range(spec.chunks):
            if os.path.exists(os.path.join(folder, _part_name(k, spec.format))):
                done.add(k)
    bar = _progress(spec.count, progress)
    started = time.monotonic()
    worker_count = 0

    def rows(k):
        return k * spec.chunk_size, min(spec.count, (k + 1) * spec.chunk_size)

    def written(k, frame):
        if k in done:
            return  # a chunk whose result came twice is written once
        first, last = rows(k)
        if len(frame) != last - first or frame["design"].iloc[0] != first:
            raise StudyError(f"chunk {k}: expected designs {first} to {last - 1}, got {len(frame)} rows", "")
        _write_part(folder, k, frame, spec.format)
        done.add(k)
        if bar is not None:
            bar.update(len(frame))
        if on_chunk is not None:
            on_chunk(k)

    todo = [k for k in range(spec.chunks) if k not in done]
    if bar is not None:
        bar.update(sum(rows(k)[1] - rows(k)[0] for k in done))
    if serial:
        for k in todo:
            first, last = rows(k)
            frame = evaluate_chunk(spec.project_text, spec.paths, design_values(spec, first, last), spec.outputs,
                                   spec.steps, first, threads=0)
            written(k, frame)
    else:
        from distributed import Client, LocalCluster, as_completed

        own_cluster = None
        own_client = None
        if client is None:
            if scheduler:
                own_client = Client(scheduler, timeout="10s")
            else:
                n = workers or os.cpu_count() or 1
                own_cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                           dashboard_address=None)
                own_client = Client(own_cluster)
            client = own_client
        try:
            worker_count = len(client.scheduler_info().get("workers", {}))
            # A window of chunks in flight: the client holds the values of those only.
            window = max(8, 4 * max(worker_count, 1))
            token = f"{os.getpid()}-{time.time_ns()}"
            pending = iter(todo)

            def submit(k):
                first, last = rows(k)
                return client.submit(evaluate_chunk, spec.project_text, spec.paths,
                                     design_values(spec, first, last), spec.outputs, spec.steps, first, 1,
                                     key=f"prehensile-study-{token}-{k}", retries=3)

            futures = {}
            queue = as_completed()
            for k in pending:
                f = submit(k)
                futures[f.key] = k
                queue.add(f)
                if len(futures) >= window:
                    break
            for future in queue:
                k = futures.pop(future.key)
                frame = future.result()
                written(k, frame)
                future.release()
                nxt = next(pending, None)
                if nxt is not None:
                    f = submit(nxt)
                    futures[f.key] = nxt
                    queue.add(f)
        finally:
            if own_client is not None:
                own_client.close()
            if own_cluster is not None:
                own_cluster.close()
    if bar is not None:
        bar.close()
    elapsed = time.monotonic() - started
    missing = [k for k in range(spec.chunks) if k not in done]
    if missing:
        raise StudyError(f"chunks {missing[:10]} were not written", "")
    manifest = {
        "prehensile_study": 1,
        "project": spec.project_path,
        "method": spec.method,
        "seed": spec.seed,
        "parameters": [{"path": p.path, "from": p.lower, "to": p.upper, **({"steps": p.steps} if p.steps else {})}
                       for p in spec.parameters],
        "outputs": spec.outputs,
        "steps": spec.steps,
        "designs": spec.count,
        "chunk_size": spec.chunk_size,
        "chunks": spec.chunks,
        "format": spec.format,
        "columns": ["design"] + spec.paths + output_columns(spec.outputs) + ["error"],
        "elapsed_seconds": elapsed,
        "spec_hash": this_hash,
    }
    prehensile.write_file(manifest_path, (json.dumps(manifest, indent=2) + "\n").encode("utf-8"))
    return Study(folder, spec.count, spec.chunks, elapsed, worker_count)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m prehensile.study",
                                     description="Run a design study of a grasp project on a Dask cluster "
                                                 "(docs/python.md).")
    parser.add_argument("spec", help="the study spec (JSON)")
    parser.add_argument("--scheduler", help="address of a running dask scheduler, e.g. tcp://HOST:8786 "
                                            "(default: a LocalCluster on this machine)")
    parser.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    parser.add_argument("--serial", action="store_true", help="no Dask: evaluate the chunks in this process")
    parser.add_argument("--output", help="the results' folder (default: the spec's output)")
    parser.add_argument("--resume", action="store_true", help="keep the partitions an earlier run wrote")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        print(f"prehensile.study: --workers: expected 1 or more, got {args.workers}", file=sys.stderr)
        return 2
    try:
        spec = read_spec(args.spec)
        study = run(spec, scheduler=args.scheduler, workers=args.workers, serial=args.serial, output=args.output,
                    resume=args.resume, progress=not args.no_progress)
    except prehensile.WriteError as e:
        # names the file and the reason: a full disk, a read-only folder, a file size limit
        print(f"prehensile.study: {e}", file=sys.stderr)
        return 3
    except prehensile.Error as e:
        message = str(e) if str(e).startswith(args.spec) else f"{args.spec}: {e}"
        print(f"prehensile.study: {message}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"prehensile.study: {e}", file=sys.stderr)
        return 3
    rate = study.designs / study.elapsed if study.elapsed > 0 else float("inf")
    try:
        print(f"{study.designs} designs in {study.chunks} chunks, {study.elapsed:.2f} s ({rate:,.0f} designs/s): "
              f"{study.folder}")
        if "verdict" in spec.outputs:
            frame = study.frame()
            counts = frame["verdict"].value_counts()
            print(", ".join(f"{v}: {counts[v]}" for v in counts.index))
        sys.stdout.flush()
    except BrokenPipeError:
        # The summary's reader left (`| head`): the study is written all the same. Python would
        # report the pipe again as it flushes stdout on exit; point stdout at nothing first.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    return 0


if __name__ == "__main__":
    sys.exit(main())
