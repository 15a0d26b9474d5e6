// prehensile._core: the core library for Python (pybind11), numpy arrays in and out. The
// package prehensile (python/prehensile/__init__.py) re-exports it; docs/python.md.
#include "Bindings.h"

using namespace prehensile;
using python::PathError;

PYBIND11_MODULE(_core, m)
{
    m.doc() = "Prehensile's core: the quasi-static stability of planar enveloping grasps (docs/python.md).";

    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) {
                std::rethrow_exception(p);
            }
        } catch (const PathError& e) {
            py::object type = py::module_::import("prehensile.errors").attr(e.type);
            py::object error = type(e.message, e.path);
            PyErr_SetObject(type.ptr(), error.ptr());
        }
    });

    m.attr("VERDICTS") =
        py::make_tuple("stable", "marginal", "unstable", "not in equilibrium", "unresolved", "degenerate");
    m.attr("OUTPUTS") =
        py::cast(std::vector<std::string>{"eigenvalues", "verdict", "in_equilibrium", "wrench", "stiffness",
                                          "eigenvectors", "digits", "min_normal_force", "margin", "epsilon", "valid"});
    m.attr("FORMAT_VERSION") = projectFormatVersion;

    // One file an area (Bind*.cpp), in the order their types are first used.
    python::bindGrasp(m);
    python::bindProjectFiles(m);
    python::bindAnalysis(m);
    python::bindAnalyze(m);
    python::bindChecks(m);
    python::bindBalance(m);
    python::bindSweeps(m);
    python::bindModeEnergy(m);
    python::bindEvaluate(m);
}
