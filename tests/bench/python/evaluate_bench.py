"""The Python side of a study: prehensile.evaluate over 1,000,000 rows of the paper example,
designs per second on 1 thread and on every core (docs/python.md quotes the numbers).

    PYTHONPATH=build/release/python python3 tests/bench/python/evaluate_bench.py [ROWS]
"""

import os
import statistics
import sys
import time

import numpy as np

import prehensile


def main():
    rows = int(sys.argv[1]) if len(sys.argv) > 1 else 1_000_000
    source = os.path.join(os.path.dirname(__file__), "..", "..", "..", "projects", "paper-example.grasp.json")
    grasp = prehensile.load(source)
    paths = ["fingers[0].joints[1].contacts[0].kappa_f", "fingers[1].joints[0].stiffness"]
    rng = np.random.default_rng(1)
    values = np.column_stack([rng.uniform(40, 400, rows), rng.uniform(0.05, 1.0, rows)])
    print(f"prehensile.evaluate, paper example, {rows:,} rows, outputs eigenvalues and verdict "
          f"({os.cpu_count()} cores)")
    for threads in (1, 0):
        times = []
        for _ in range(3):
            start = time.perf_counter()
            out = prehensile.evaluate(grasp, paths, values, threads=threads)
            times.append(time.perf_counter() - start)
        assert out["eigenvalues"].shape == (rows, 3)
        median = statistics.median(times)
        label = "1 thread" if threads == 1 else "all cores"
        print(f"  {label:9s}: median {median:.3f} s of 3, {rows / median:,.0f} designs/s")


if __name__ == "__main__":
    main()
