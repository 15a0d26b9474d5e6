"""Prehensile: the quasi-static stability of planar enveloping grasps, from Python.

    import prehensile as ph
    grasp = ph.load("projects/paper-example.grasp.json")
    a = ph.analyze(grasp)
    a.verdict, a.eigenvalues, a.stiffness

    values = numpy.column_stack([kappa_f, s_a])          # (N, 2)
    out = ph.evaluate(grasp, ["fingers[0].joints[1].contacts[0].kappa_f",
                              "fingers[0].joints[1].stiffness"], values)
    out["eigenvalues"], out["verdict"]                  # (N, 3), (N,)

Studies over parameter ranges on a Dask cluster: `python3 -m prehensile.study SPEC.json`
(prehensile.study). Documentation: docs/python.md.
"""

from .errors import AnalysisError, Error, ParameterError, ProjectError, WriteError
from ._core import (
    FORMAT_VERSION,
    OUTPUTS,
    VERDICTS,
    Analysis,
    FingerAnalysis,
    Grasp,
    Sensitivity,
    analyze,
    balance,
    check_layout,
    close,
    evaluate,
    grasp_valid,
    load,
    load_margin,
    loads,
    mode_energy,
    paper_example,
    quality,
    stability_map,
    sweep,
    write_file,
)

analyse = analyze

__all__ = [
    "AnalysisError", "Error", "ParameterError", "ProjectError", "WriteError",
    "FORMAT_VERSION", "OUTPUTS", "VERDICTS",
    "Analysis", "FingerAnalysis", "Grasp", "Sensitivity",
    "analyse", "analyze", "balance", "check_layout", "close", "evaluate", "grasp_valid", "load",
    "load_margin", "loads", "mode_energy", "paper_example", "quality", "stability_map", "sweep",
    "verdict_names", "write_file",
]


def verdict_names(codes):
    """The verdict words of an array of verdict codes (evaluate's "verdict"), as a numpy array."""
    import numpy

    return numpy.asarray(VERDICTS, dtype=object)[numpy.asarray(codes, dtype=numpy.intp)]
