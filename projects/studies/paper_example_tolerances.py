# %% [markdown]
# # How often does the paper example hold when the object is made to +-10 %?
#
# A notebook-style script (cells marked `# %%`, as Jupyter, VS Code and Spyder read them):
#
#     PYTHONPATH=build/release/python python3 projects/studies/paper_example_tolerances.py
#
# runs the study `paper-example-tolerances.study.json` (200,000 designs: the object's curvature
# kappa_o at each of the four contacts drawn from a Latin hypercube over 90 to 110 1/m) on a
# Dask LocalCluster, reads the table back as a pandas DataFrame, and plots what it found into
# paper-example-tolerances.png. `--designs N` runs a smaller sample, `--serial` runs without
# Dask, `--scheduler tcp://HOST:8786` on a cluster, `--output DIR` writes elsewhere.

# %%
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # a file, no window
import matplotlib.pyplot as plt
import numpy as np

import prehensile
from prehensile import study

# Dask starts its workers as fresh interpreters that import this file: everything below runs in
# the client only.
if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--designs", type=int, help="how many designs (default: the spec's 200,000)")
    parser.add_argument("--serial", action="store_true", help="no Dask")
    parser.add_argument("--scheduler", help="a dask scheduler's address")
    parser.add_argument("--output", default=os.path.join(here, "paper-example-tolerances"), help="results folder")
    args = parser.parse_args()

    # %% The spec, read and checked field by field (a StudyError names the field).
    spec = study.read_spec(os.path.join(here, "paper-example-tolerances.study.json"))
    if args.designs:
        spec.count = args.designs
        spec.chunk_size = min(spec.chunk_size, max(1, args.designs // 4))
    grasp = prehensile.load(spec.project_path)
    drawn = prehensile.analyze(grasp)
    print(f"drawn grasp: {drawn.verdict}, lambda_1 = {drawn.eigenvalues[0]:.4g}")

    # %% Run it: chunks of designs go to prehensile.evaluate on the workers.
    result = study.run(spec, serial=args.serial, scheduler=args.scheduler, output=args.output, progress=False)
    frame = result.frame()
    print(f"{result.designs} designs in {result.elapsed:.1f} s ({result.designs / result.elapsed:,.0f} designs/s)")

    # %% What share holds, and which tolerance matters most.
    stable = frame["verdict"] == "stable"
    share = stable.mean()
    print(f"stable: {share:.1%} of the designs")
    kappas = [p.path for p in spec.parameters]
    total = frame[kappas].sum(axis=1)
    correlation = {p: np.corrcoef(frame[p], frame["lambda_1"])[0, 1] for p in kappas}
    for p, r in correlation.items():
        print(f"  corr(lambda_1, {p}) = {r:+.3f}")

    # %% Plot: lambda_1 over the sum of the four curvatures, and its histogram.
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    shown = frame.sample(min(len(frame), 20000), random_state=1)
    colours = np.where(shown["verdict"] == "stable", "#2a7f62", "#c0392b")
    left.scatter(total.loc[shown.index], shown["lambda_1"], s=2, c=colours, alpha=0.5, linewidths=0)
    left.axhline(0.0, color="0.3", linewidth=0.8)
    left.axvline(400.0, color="0.6", linewidth=0.8, linestyle="--")
    left.set_xlabel("sum of the four kappa_o (1/m); drawn: 400")
    left.set_ylabel("lambda_1 of H^fs (N/m)")
    left.set_title("green: stable, red: not")
    right.hist(frame["lambda_1"], bins=120, color="#4063a8")
    right.axvline(0.0, color="#c0392b", linewidth=1.0)
    right.set_xlabel("lambda_1 (N/m)")
    right.set_ylabel("designs")
    right.set_title(f"{share:.1%} of {len(frame):,} designs stable")
    fig.suptitle("Paper example, object curvature within +-10 % at every contact")
    figure = os.path.join(args.output, "paper-example-tolerances.png")
    fig.savefig(figure, dpi=110)
    print(f"figure: {figure}")
    sys.exit(0)
