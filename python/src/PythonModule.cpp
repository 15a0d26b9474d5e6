// prehensile._core: the core library for Python (pybind11), numpy arrays in and out. The
// package prehensile (python/prehensile/__init__.py) re-exports it; docs/python.md.
#include "collision/CloseHand.h"
#include "collision/LayoutFinding.h"
#include "design/Evaluate.h"
#include "design/ParameterSweep.h"
#include "design/StabilityMap.h"
#include "equilibrium/ForceBalance.h"
#include "geometry/ContactGeometry.h"
#include "geometry/OutlineContacts.h"
#include "io/ProjectFile.h"
#include "io/SafeWrite.h"
#include "mechanics/Analysis.h"
#include "mechanics/ModeEnergyCurve.h"
#include "mechanics/ParameterPath.h"
#include "model/PaperExample.h"
#include "model/PartPath.h"
#include "model/Validation.h"
#include "quality/GraspHints.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace py = pybind11;
using namespace prehensile;

namespace pybind11::detail {
/// A Boost.Container small_vector (Analysis::fingers) comes out as a Python list, as a std::vector
/// does (pybind11/stl.h's list caster).
template <class T, std::size_t N>
struct type_caster<boost::container::small_vector<T, N>> : list_caster<boost::container::small_vector<T, N>, T> {
};
} // namespace pybind11::detail

namespace {

/// An error the package raises as one of its own exceptions (prehensile/errors.py), with the
/// field path as an attribute.
struct PathError {
    const char* type; ///< "ProjectError", "ParameterError", "AnalysisError", "WriteError"
    std::string message;
    std::string path;
};

[[noreturn]] void raise(const char* type, std::string message, std::string path = {})
{
    throw PathError{type, std::move(message), std::move(path)};
}

py::array_t<double> vectorArray(const Eigen::Ref<const Eigen::VectorXd>& v)
{
    py::array_t<double> out(v.size());
    std::copy(v.data(), v.data() + v.size(), out.mutable_data());
    return out;
}

py::dict sweepDict(const SweepResult& r)
{
    const std::size_t n = r.points.size();
    py::array_t<double> value(n);
    py::array_t<double> eigenvalues({n, std::size_t{3}});
    py::array_t<double> wrench({n, std::size_t{3}});
    py::array_t<std::int8_t> verdict(n);
    for (std::size_t k = 0; k < n; ++k) {
        const SweepPoint& p = r.points[k];
        value.mutable_at(k) = p.value;
        verdict.mutable_at(k) = static_cast<std::int8_t>(p.verdict);
        for (int c = 0; c < 3; ++c) {
            eigenvalues.mutable_at(k, c) = p.valid ? p.eigenvalues(c) : std::nan("");
            wrench.mutable_at(k, c) = p.valid ? p.wrench(c) : std::nan("");
        }
    }
    py::list crossings;
    for (const ZeroCrossing& z : r.zeroCrossings) {
        py::dict d;
        d["value"] = z.value;
        d["stability_lost"] = z.stabilityLost;
        crossings.append(d);
    }
    py::dict d;
    d["path"] = r.path;
    d["unit"] = r.unit;
    d["current"] = r.currentValue;
    d["value"] = value;
    d["eigenvalues"] = eigenvalues;
    d["wrench"] = wrench;
    d["verdict"] = verdict;
    d["zero_crossings"] = crossings;
    return d;
}

py::dict marginDirection(const MarginDirection& m, const LoadMargin& margin)
{
    py::dict d;
    d["angle"] = m.angle;
    d["margin"] = m.margin;
    d["first_contact"] =
        m.firstContact >= 0
            ? py::object(py::str(contactPath(margin.contacts[static_cast<std::size_t>(m.firstContact)].finger,
                                             margin.contacts[static_cast<std::size_t>(m.firstContact)].joint,
                                             margin.contacts[static_cast<std::size_t>(m.firstContact)].contact)))
            : py::object(py::none());
    d["slips"] = m.slips;
    return d;
}

std::vector<EvaluateOutput> outputsFrom(const std::vector<std::string>& names)
{
    std::vector<EvaluateOutput> outputs;
    for (const std::string& name : names) {
        const std::optional<EvaluateOutput> o = evaluateOutputFromName(name);
        if (!o) {
            raise("ParameterError", "outputs: unknown output \"" + name + "\" (allowed: " + evaluateOutputNames() + ")",
                  "outputs");
        }
        outputs.push_back(*o);
    }
    if (outputs.empty()) {
        raise("ParameterError", "outputs: expected at least one output (allowed: " + evaluateOutputNames() + ")",
              "outputs");
    }
    return outputs;
}

/// The path of a message that starts with one ("fingers[0].joints[1].stiffness: ..."), else "".
std::string leadingPath(const std::string& message)
{
    const std::size_t colon = message.find(": ");
    if (colon == std::string::npos || message.find(' ') < colon) {
        return {};
    }
    return message.substr(0, colon);
}

/// A file's path as the C++ side takes it: ValueError when it holds a NUL character, as Python's
/// open() raises (the C library would take the name cut at the NUL, another file).
const std::string& filePath(const std::string& path, const char* function)
{
    const std::size_t nul = path.find('\0');
    if (nul != std::string::npos) {
        std::string shown;
        for (const char c : path) {
            shown += c == '\0' ? std::string("\\0") : std::string(1, c);
        }
        throw py::value_error(std::string(function) + ": the path \"" + shown + "\" holds a NUL character (at " +
                              std::to_string(nul) + "), which no file name can");
    }
    return path;
}

/// Whether analyze() keeps the GIL: a grasp of up to 8 contacts is analysed in microseconds (the
/// slowest measured, 8 contacts on one link, in 0.4 ms), in about the time that copying it and
/// handing the GIL over and back would add. A larger one is copied and analysed without the GIL.
bool analysedHoldingTheGil(const Grasp& grasp)
{
    std::size_t contacts = 0;
    for (const Finger& f : grasp.fingers) {
        contacts += f.baseContacts.size();
        for (const Joint& j : f.joints) {
            contacts += j.link.contacts.size();
        }
    }
    return contacts <= 8;
}

/// Runs `work` on a thread of its own while this one, which must not hold the GIL, looks for
/// Ctrl-C every 50 ms (taking the GIL to ask). A KeyboardInterrupt sets `cancel`, which `work`
/// reads to stop early, waits for it and is raised: nothing half-done is returned. An exception
/// of `work` is raised here.
template <class Work> void runInterruptibly(std::atomic<bool>& cancel, Work&& work)
{
    std::mutex mutex;
    std::condition_variable changed;
    bool finished = false;
    std::exception_ptr failure;
    std::thread worker([&]() {
        std::exception_ptr thrown;
        try {
            work();
        } catch (...) {
            thrown = std::current_exception();
        }
        const std::lock_guard<std::mutex> lock(mutex);
        failure = thrown;
        finished = true;
        changed.notify_one();
    });
    bool interrupted = false;
    std::unique_lock<std::mutex> lock(mutex);
    while (!changed.wait_for(lock, std::chrono::milliseconds(50), [&]() { return finished; })) {
        lock.unlock();
        if (!interrupted) {
            const py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0) {
                interrupted = true;
                cancel.store(true);
            }
        }
        lock.lock();
    }
    lock.unlock();
    worker.join();
    if (interrupted) {
        const py::gil_scoped_acquire acquire;
        throw py::error_already_set();
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
}

/// The value at a path of the grasp; ParameterError naming the path when there is none.
double parameterValue(Grasp& g, const std::string& path)
{
    const ParameterResolution r = resolveParameter(g, path);
    if (!r.ok()) {
        raise("ParameterError", r.error, path);
    }
    return r.ref.value();
}

} // namespace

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

    // ------------------------------------------------------------------ Grasp
    // A Grasp may be shared between Python threads, and set() (with the GIL) replaces its parts.
    // So a function that releases the GIL takes the grasp by value: pybind11 copies it while the
    // GIL is held, and the work reads a grasp no other thread can change.
    py::class_<Grasp>(m, "Grasp", R"doc(A grasp project: the object, its outline and loads, and the fingers.

Load one with prehensile.load(path) or prehensile.loads(text); read and set any scalar
parameter by its path in the project file (docs/file-format.md), e.g.
grasp["fingers[0].joints[1].stiffness"] = 0.5.)doc")
        .def(py::init([]() { return Grasp{}; }), "An empty grasp (no fingers, no outline).")
        .def_readwrite("name", &Grasp::name)
        .def_readwrite("description", &Grasp::description)
        .def_property_readonly(
            "finger_count", [](const Grasp& g) { return g.fingers.size(); }, "How many fingers the grasp has.")
        .def(
            "copy", [](const Grasp& g) { return Grasp(g); }, "An independent copy of the grasp.")
        .def("__copy__", [](const Grasp& g) { return Grasp(g); })
        .def(
            "__deepcopy__", [](const Grasp& g, py::dict) { return Grasp(g); }, py::arg("memo"))
        .def("get", &parameterValue, py::arg("path"), "The value of the parameter at `path`, in SI units (see unit()).")
        .def("__getitem__", &parameterValue, py::arg("path"))
        .def(
            "unit",
            [](Grasp& g, const std::string& path) {
                const ParameterResolution r = resolveParameter(g, path);
                if (!r.ok()) {
                    raise("ParameterError", r.error, path);
                }
                return r.unit;
            },
            py::arg("path"), "The SI unit of the parameter at `path`: \"m\", \"rad\", \"1/m\", \"N/m\", ...")
        .def(
            "set",
            [](Grasp& g, const std::string& path, double value) {
                Grasp next = g;
                const ParameterResolution r = resolveParameter(next, path);
                if (!r.ok()) {
                    raise("ParameterError", r.error, path);
                }
                if (!std::isfinite(value)) {
                    raise("ParameterError", path + ": expected a finite number, got " + formatNumber(value), path);
                }
                r.ref.setByHand(value);
                std::vector<GraspProblem> problems = validateGrasp(next);
                if (r.outline) {
                    std::vector<GraspProblem> shape = validateObjectShape(next.objectShape);
                    problems.insert(problems.begin(), shape.begin(), shape.end());
                }
                for (const GraspProblem& p : problems) {
                    if (p.kind == ProblemKind::InvalidValue) {
                        raise("ParameterError", p.message, p.path);
                    }
                }
                // As a design point and a sweep do: kappa_o follows the outline when the outline
                // changes (evaluate's and sweep's followOutline), not when the object only moves.
                if (r.outline) {
                    deriveContactGeometry(next);
                }
                g = std::move(next);
            },
            py::arg("path"), py::arg("value"),
            R"doc(Sets the parameter at `path` to `value` (SI units).

A value the model refuses (a stiffness <= 0, kappa_o + kappa_f <= 0, a non-finite number)
raises ParameterError naming the path and the value, and leaves the grasp as it was. A kappa_o
set by hand stops following the outline, and a geometry or material value of a contact on a
link's profile pins it there; a value of the outline re-applies its curvatures to
the contacts that follow it.)doc")
        .def(
            "__setitem__",
            [](py::object self, const std::string& path, double value) { self.attr("set")(path, value); },
            py::arg("path"), py::arg("value"))
        .def(
            "parameters", [](const Grasp& g) { return designParameterPaths(g); },
            "The path of every scalar parameter a study or the optimiser can set, in the order of the file.")
        .def(
            "dumps", [](const Grasp& g) { return serializeProject(g); },
            "The project's canonical text (what save() writes).")
        .def(
            "save",
            [](Grasp g, const std::string& path) {
                const std::string& file = filePath(path, "save");
                SafeWriteResult r;
                {
                    py::gil_scoped_release release;
                    r = saveProjectFile(file, g);
                }
                if (!r.ok()) {
                    raise("WriteError", r.error, path);
                }
            },
            py::arg("path"),
            "Writes the project safely (a temporary file, synced and read back, renamed over the target); "
            "raises WriteError and leaves any existing file as it was when it cannot.")
        .def("__eq__", [](const Grasp& a, const Grasp& b) { return a == b; })
        .def("__repr__",
             [](const Grasp& g) {
                 return "<prehensile.Grasp '" + g.name + "': " + std::to_string(g.fingers.size()) + " finger" +
                        (g.fingers.size() == 1 ? "" : "s") + ">";
             })
        .def(py::pickle([](const Grasp& g) { return serializeProject(g); },
                        [](const std::string& text) {
                            LoadResult r = parseProject(text);
                            if (!r.ok()) {
                                raise("ProjectError", r.error.message, r.error.path);
                            }
                            return std::move(*r.grasp);
                        }));

    m.def(
        "load",
        [](const std::string& path) {
            const std::string& file = filePath(path, "load");
            LoadResult r;
            {
                py::gil_scoped_release release;
                r = loadProjectFile(file);
            }
            if (!r.ok()) {
                const bool namesFile = r.error.message.find(path) != std::string::npos;
                raise("ProjectError", namesFile ? r.error.message : path + ": " + r.error.message, r.error.path);
            }
            return std::move(*r.grasp);
        },
        py::arg("path"),
        R"doc(Loads a project file (.grasp.json).

Raises ProjectError when the file cannot be read or holds a value the model refuses; the
message names the file and the field, and the error's `path` attribute is the field's path
("fingers[1].joints[0].stiffness"), empty for problems of the whole file.)doc");
    m.def(
        "loads",
        [](const std::string& text) {
            LoadResult r = parseProject(text);
            if (!r.ok()) {
                raise("ProjectError", r.error.message, r.error.path);
            }
            return std::move(*r.grasp);
        },
        py::arg("text"), "Parses a project from its JSON text; ProjectError as load().");
    m.def("paper_example", &paperExample, "The paper's two-finger example (docs/analysis.md).");
    m.def(
        "write_file",
        [](const std::string& path, const py::bytes& data) {
            const std::string& file = filePath(path, "write_file");
            char* buffer = nullptr;
            Py_ssize_t length = 0;
            if (PyBytes_AsStringAndSize(data.ptr(), &buffer, &length) != 0) {
                throw py::error_already_set();
            }
            SafeWriteResult r;
            {
                // data holds a reference to the bytes, which cannot change: no need of the GIL
                py::gil_scoped_release release;
                r = writeFileSafely(file, std::string_view(buffer, static_cast<std::size_t>(length)));
            }
            if (!r.ok()) {
                raise("WriteError", r.error, path);
            }
        },
        py::arg("path"), py::arg("data"),
        R"doc(Writes `data` (bytes) to `path` as the project writes every file: to a temporary file in
the same folder, every write checked, synced, read back and compared byte for byte, then renamed
over `path`, and the folder synced. A new file gets the usual permissions (0666 less the umask);
an existing one keeps its own. Raises WriteError naming the file and the reason in words (a full
disk, a read-only folder, a file size limit) and leaves any existing file as it was.)doc");

    // ------------------------------------------------------------------ analysis
    py::class_<FingerAnalysis>(m, "FingerAnalysis", "One finger's part of an analysis.")
        .def_readonly("wrench", &FingerAnalysis::wrench, "G_i^fs, eq. (29): (N, N, Nm)")
        .def_readonly("stiffness", &FingerAnalysis::stiffness, "H_i^fs, eq. (31), 3 x 3")
        .def_readonly("q", &FingerAnalysis::q,
                      "Q_i^fs = [d alpha / d eps, d beta / d eps], eq. (30): 3 x dim w, w = (alpha_o, alpha_f) per "
                      "contact, then beta per joint")
        .def_readonly("joint_torques", &FingerAnalysis::jointTorques, "tau_a, eq. (27): Nm (revolute) or N")
        .def_readonly("normal_force_rates", &FingerAnalysis::normalForceRates,
                      "column c: d(normal force of contact c) / d eps")
        .def_readonly("internal_negative_modes", &FingerAnalysis::internalNegativeModes)
        .def_readonly("compliance_form", &FingerAnalysis::complianceForm)
        .def_readonly("immobilised", &FingerAnalysis::immobilised)
        .def_property_readonly(
            "contacts",
            [](const FingerAnalysis& f) {
                std::vector<std::string> paths;
                for (const ContactRef& c : f.contacts) {
                    paths.push_back(contactPath(c.finger, c.joint, c.contact));
                }
                return paths;
            },
            "The contacts' paths, in the order of w.");

    py::class_<Sensitivity>(m, "Sensitivity", "dH^fs/dp = coefficient b b^T for one parameter p, eqs. (34)-(38).")
        .def_property_readonly("path", [](const Sensitivity& s) { return parameterPath(s); })
        .def_readonly("coefficient", &Sensitivity::coefficient)
        .def_readonly("direction", &Sensitivity::direction, "b")
        .def_readonly("d_eigenvalues", &Sensitivity::eigenvalueDerivatives, "d lambda_p / dp, ascending p")
        .def_property_readonly("d_stiffness", &Sensitivity::stiffnessDerivative, "dH^fs / dp, 3 x 3")
        .def("__repr__", [](const Sensitivity& s) { return "<prehensile.Sensitivity " + parameterPath(s) + ">"; });

    py::class_<Analysis>(m, "Analysis", R"doc(The quasi-static stability analysis of a grasp (prehensile.analyze).

Arrays are numpy: wrench (3,), stiffness (3, 3), eigenvalues (3,) ascending, eigenvectors
(3, 3) with column p the unit vector of eigenvalue p. Units: N, m, rad (H^fs in N/m, N/rad, Nm/rad).)doc")
        .def_property_readonly("verdict", [](const Analysis& a) { return std::string(verdictName(a.verdict)); })
        .def_property_readonly("verdict_code", [](const Analysis& a) { return static_cast<int>(a.verdict); })
        .def_property_readonly("stable", &Analysis::stable)
        .def_property_readonly("valid", &Analysis::valid, "False when the grasp is degenerate (see problems).")
        .def_readonly("reason", &Analysis::reason, "Why the verdict is what it is, in one line.")
        .def_readonly("in_equilibrium", &Analysis::inEquilibrium)
        .def_readonly("wrench", &Analysis::wrench, "G^fs = (f_x, f_y, m), eq. (33), plus the loads'")
        .def_readonly("stiffness", &Analysis::stiffness, "H^fs, eq. (33), plus the loads'")
        .def_readonly("load_wrench", &Analysis::loadWrench)
        .def_readonly("load_stiffness", &Analysis::loadStiffness)
        .def_readonly("eigenvalues", &Analysis::eigenvalues,
                      "ascending; +inf for directions rigid surfaces immobilise at first order")
        .def_readonly("eigenvectors", &Analysis::eigenvectors, "column p: the unit vector of eigenvalue p")
        .def_readonly("immobilised", &Analysis::immobilised)
        .def_property_readonly("digits", [](const Analysis& a) { return a.accuracy.digits; })
        .def_property_readonly("lambda_1_digits", [](const Analysis& a) { return a.accuracy.lambdaMinDigits; })
        .def_property_readonly("stiffness_error", [](const Analysis& a) { return a.accuracy.stiffnessError; })
        .def_property_readonly("accuracy_warning", [](const Analysis& a) { return a.accuracy.warning; })
        .def_readonly("fingers", &Analysis::fingers)
        .def_readonly("sensitivities", &Analysis::sensitivities)
        .def_property_readonly(
            "joint_torques",
            [](const Analysis& a) {
                py::list out;
                for (const FingerAnalysis& f : a.fingers) {
                    out.append(vectorArray(f.jointTorques));
                }
                return out;
            },
            "tau_a of each finger, one array per finger")
        .def_property_readonly(
            "problems",
            [](const Analysis& a) {
                py::list out;
                for (const GraspProblem& p : a.problems) {
                    out.append(py::make_tuple(p.path, p.message));
                }
                return out;
            },
            "(path, message) of each problem of a degenerate grasp")
        .def_property_readonly(
            "sensitivity_paths",
            [](const Analysis& a) {
                std::vector<std::string> out;
                for (const Sensitivity& s : a.sensitivities) {
                    out.push_back(parameterPath(s));
                }
                return out;
            },
            "The parameter of each sensitivity, by path.")
        .def_property_readonly(
            "eigenvalue_derivatives",
            [](const Analysis& a) {
                Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> d(a.sensitivities.size(), 3);
                for (std::size_t k = 0; k < a.sensitivities.size(); ++k) {
                    d.row(static_cast<Eigen::Index>(k)) = a.sensitivities[k].eigenvalueDerivatives.transpose();
                }
                return d;
            },
            "(K, 3): row k is d lambda / dp of sensitivity_paths[k]")
        .def(
            "hints",
            [](const Analysis& a, const Grasp& grasp) {
                if (a.valid() && a.fingers.size() != grasp.fingers.size()) {
                    raise("ParameterError",
                          "grasp: the analysis is of a grasp of " + std::to_string(a.fingers.size()) +
                              " fingers, this one has " + std::to_string(grasp.fingers.size()) +
                              ": pass the grasp that was analysed",
                          "grasp");
                }
                py::list out;
                for (const GraspHint& h : graspHints(grasp, a, HintReader::Python)) {
                    py::dict d;
                    d["kind"] = hintKindName(h.kind);
                    d["text"] = h.text;
                    d["brief"] = h.brief;
                    if (h.kind == HintKind::MoveParameter) {
                        d["parameter"] = h.parameter;
                        d["value"] = h.value;
                        d["direction"] = h.direction;
                        d["relative"] = h.relative;
                    }
                    d["point"] = h.point ? py::object(py::make_tuple(h.point->x(), h.point->y())) : py::none();
                    d["mode"] = h.kind == HintKind::Balance ? py::none() : py::object(vectorArray(h.mode));
                    out.append(d);
                }
                return out;
            },
            py::arg("grasp"),
            R"doc(The hints that name the fix for this verdict (docs/python.md, "Hints"): a list of dicts, each
with kind ("balance", "concurrent-normals", "move-parameter", "free-mode"), text (why, and the
fix), brief, point ((x, y) m of the object frame, or None), mode (the displacement nothing
resists, or None) and, for move-parameter, parameter (a path), value, direction (+1 raise,
-1 lower: the way that raises lambda_1) and relative (d ln lambda_1 / d ln p). `grasp` is
the grasp that was analysed; empty for a stable grasp.)doc")
        .def("__repr__", [](const Analysis& a) {
            return std::string("<prehensile.Analysis ") + verdictName(a.verdict) + ": " + a.reason + ">";
        });

    m.def(
        "analyze",
        [](const Grasp& grasp, bool sensitivities, const std::string& form) {
            AnalysisOptions options;
            options.sensitivities = sensitivities;
            if (form == "automatic") {
                options.form = SolveForm::Automatic;
            } else if (form == "stiffness") {
                options.form = SolveForm::Stiffness;
            } else if (form == "compliance") {
                options.form = SolveForm::Compliance;
            } else {
                raise("ParameterError",
                      "form: expected \"automatic\", \"stiffness\" or \"compliance\", got \"" + form + "\"", "form");
            }
            if (analysedHoldingTheGil(grasp)) {
                return analyze(grasp, options);
            }
            const Grasp copy = grasp;
            const py::gil_scoped_release release;
            return analyze(copy, options);
        },
        py::arg("grasp"), py::kw_only(), py::arg("sensitivities") = true, py::arg("form") = "automatic",
        R"doc(The quasi-static stability analysis of a grasp (the paper's Sections 3-5).

Returns an Analysis: verdict ("stable", "marginal", "unstable", "not in equilibrium",
"unresolved" or "degenerate"), reason, wrench G^fs, stiffness H^fs, eigenvalues and
eigenvectors, each finger's Q_i and H_i, the joint torques and, with sensitivities=True,
d lambda / dp of every curvature and stiffness. The same numbers as
`prehensile-cli analyze --format json`. A degenerate grasp is no exception: its verdict says so
and problems names the fields.)doc");

    // ------------------------------------------------------------------ layout, quality, margin
    m.def(
        "check_layout",
        [](Grasp grasp) {
            std::vector<LayoutFinding> findings;
            {
                py::gil_scoped_release release;
                findings = checkLayout(grasp);
            }
            py::list out;
            for (const LayoutFinding& f : findings) {
                py::dict d;
                d["severity"] = severityName(f.severity);
                d["kind"] = findingKindName(f.kind);
                std::vector<std::string> parts;
                for (const LayoutPart& p : f.parts) {
                    parts.push_back(partPath(p));
                }
                d["parts"] = parts;
                d["place"] = f.place;
                d["value"] = f.value;
                d["message"] = f.message;
                out.append(d);
            }
            return out;
        },
        py::arg("grasp"),
        "The layout checks (docs/layout-checks.md): a list of findings, errors first, each a dict of severity, "
        "kind, parts (paths), place (base frame, m), value (SI) and message.");
    m.def(
        "grasp_valid",
        [](Grasp grasp) {
            py::gil_scoped_release release;
            AnalysisOptions options;
            options.sensitivities = false;
            return graspValid(analyze(grasp, options).stable(), summarizeLayout(checkLayout(grasp)));
        },
        py::arg("grasp"), "True when the grasp is stable and its layout has no error (docs/analysis.md).");
    m.def(
        "quality",
        [](Grasp grasp) {
            GraspQuality q;
            {
                py::gil_scoped_release release;
                q = graspQuality(grasp);
            }
            py::dict d;
            d["force_closure"] = q.forceClosure;
            d["why"] = q.why;
            d["epsilon_l1"] = q.epsilonL1;
            d["epsilon_l_infinity"] = q.epsilonLInfinity ? py::object(py::float_(*q.epsilonLInfinity)) : py::none();
            d["torque_origin"] = q.torqueOrigin;
            d["characteristic_length"] = q.characteristicLength;
            return d;
        },
        py::arg("grasp"), "Force closure and Ferrari and Canny's epsilon (L1, L-infinity) of the contacts.");
    m.def(
        "load_margin",
        [](Grasp grasp, int directions) {
            if (directions < 4 || directions > 100000) {
                raise("ParameterError",
                      "directions: expected a whole number from 4 to 100000, got " + std::to_string(directions),
                      "directions");
            }
            LoadMargin margin;
            {
                py::gil_scoped_release release;
                margin = loadMargin(grasp, analyze(grasp), directions);
            }
            py::dict d;
            d["available"] = margin.ok;
            d["why"] = margin.why;
            if (margin.ok) {
                d["weakest_force"] = marginDirection(margin.weakest, margin);
                d["moment_counter_clockwise"] = marginDirection(margin.counterClockwise, margin);
                d["moment_clockwise"] = marginDirection(margin.clockwise, margin);
                py::array_t<double> angle(margin.forces.size());
                py::array_t<double> value(margin.forces.size());
                for (std::size_t k = 0; k < margin.forces.size(); ++k) {
                    angle.mutable_at(k) = margin.forces[k].angle;
                    value.mutable_at(k) = margin.forces[k].margin;
                }
                d["angle"] = angle;
                d["margin"] = value;
            }
            return d;
        },
        py::arg("grasp"), py::arg("directions") = 360,
        "The load margin (linear model, docs/analysis.md): the weakest force direction, the pure moments and the "
        "margin over `directions` force angles (base frame).");

    // ------------------------------------------------------------------ balance and close
    m.def(
        "balance",
        [](Grasp grasp, double minimumForce) {
            if (!(minimumForce > 0.0) || !std::isfinite(minimumForce)) {
                raise("ParameterError", "minimum_force: expected a number > 0 N, got " + formatNumber(minimumForce),
                      "minimum_force");
            }
            ForceBalance b;
            {
                py::gil_scoped_release release;
                b = balanceForces(grasp, BalanceOptions{minimumForce});
            }
            if (!b.balanced || !b.grasp) {
                raise("AnalysisError", "the forces do not balance: " + b.reason, "");
            }
            return std::move(*b.grasp);
        },
        py::arg("grasp"), py::arg("minimum_force") = 0.1,
        "The grasp with its normal forces balanced (G^fs = 0, every force >= minimum_force, closest to the "
        "forces given); AnalysisError says why when no balance exists.");
    m.def(
        "close",
        [](Grasp grasp, double squeeze, bool keep) {
            if (!(squeeze >= 0.0) || !std::isfinite(squeeze)) {
                raise("ParameterError", "squeeze: expected a number >= 0 N, got " + formatNumber(squeeze), "squeeze");
            }
            CloseHandOptions options;
            options.squeeze = squeeze;
            CloseHandResult r;
            {
                py::gil_scoped_release release;
                r = keep ? keepFingersClosed(grasp, options) : closeHand(grasp, options);
            }
            if (!r.ok()) {
                const std::string why =
                    r.problems.empty() ? std::string("the object has no outline to close on") : r.problems.front();
                raise("AnalysisError", "the hand does not close: " + why, leadingPath(why));
            }
            return std::move(*r.grasp);
        },
        py::arg("grasp"), py::kw_only(), py::arg("squeeze") = 0.0, py::arg("keep") = false,
        "Closes the hand onto the object outline (keep=True: keeps an already closed hand on it after a change), "
        "places the contacts and balances the forces to `squeeze` N in all (0: the grasp's total).");

    // ------------------------------------------------------------------ sweeps, maps, mode energy
    m.def(
        "sweep",
        [](Grasp grasp, const std::string& path, double start, double stop, int steps, bool followOutline) {
            SweepOptions options;
            options.followOutline = followOutline;
            std::atomic<bool> cancel{false};
            options.cancel = &cancel;
            SweepResult r;
            {
                const py::gil_scoped_release release;
                runInterruptibly(cancel, [&]() { r = sweepParameter(grasp, path, start, stop, steps, options); });
            }
            if (!r.ok) {
                raise("ParameterError", r.error, leadingPath(r.error).empty() ? path : leadingPath(r.error));
            }
            return sweepDict(r);
        },
        py::arg("grasp"), py::arg("path"), py::arg("start"), py::arg("stop"), py::arg("steps"), py::kw_only(),
        py::arg("follow_outline") = false,
        "analyze() with the parameter at `path` at `steps` values from start to stop (both included): a dict of "
        "value (n,), eigenvalues (n, 3), wrench (n, 3), verdict codes (n,) and zero_crossings of lambda_1. At most "
        "1,000,000 steps; Ctrl-C stops it (KeyboardInterrupt).");
    m.def(
        "stability_map",
        [](Grasp grasp, const std::tuple<std::string, double, double, int>& x,
           const std::tuple<std::string, double, double, int>& y, const std::string& quantity, bool followOutline,
           bool reclose, bool rebalance, int threads) {
            const std::optional<MapQuantity> q = mapQuantityFromName(quantity);
            if (!q) {
                raise("ParameterError",
                      "quantity: expected lambda_min, lambda_2, lambda_3, margin, epsilon or valid, got \"" + quantity +
                          "\"",
                      "quantity");
            }
            MapOptions options;
            options.quantity = *q;
            options.followOutline = followOutline;
            options.reclose = reclose;
            options.rebalance = rebalance;
            options.threads = threads;
            const MapAxis ax{std::get<0>(x), std::get<1>(x), std::get<2>(x), std::get<3>(x)};
            const MapAxis ay{std::get<0>(y), std::get<1>(y), std::get<2>(y), std::get<3>(y)};
            std::atomic<bool> cancel{false};
            options.cancel = &cancel;
            StabilityMap map;
            {
                const py::gil_scoped_release release;
                runInterruptibly(cancel, [&]() { map = stabilityMap(grasp, ax, ay, options); });
            }
            if (!map.ok) {
                raise("ParameterError", map.error, leadingPath(map.error));
            }
            py::array_t<double> xs(ax.steps);
            py::array_t<double> ys(ay.steps);
            for (int i = 0; i < ax.steps; ++i) {
                xs.mutable_at(i) = ax.at(i);
            }
            for (int j = 0; j < ay.steps; ++j) {
                ys.mutable_at(j) = ay.at(j);
            }
            py::array_t<std::int8_t> verdicts({ay.steps, ax.steps});
            for (std::size_t k = 0; k < map.verdicts.size(); ++k) {
                verdicts.mutable_data()[k] = static_cast<std::int8_t>(map.verdicts[k]);
            }
            // The step that failed before a point's analysis ("" where it was analysed): its verdict
            // then reads degenerate, which the failure explains.
            py::list failures;
            for (int j = 0; j < ay.steps; ++j) {
                py::list row;
                for (int i = 0; i < ax.steps; ++i) {
                    const std::size_t k =
                        static_cast<std::size_t>(j) * static_cast<std::size_t>(ax.steps) + static_cast<std::size_t>(i);
                    row.append(mapPointFailureName(k < map.failures.size() ? map.failures[k] : MapPointFailure::None));
                }
                failures.append(row);
            }
            const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values = map.values;
            py::dict d;
            d["x"] = xs;
            d["y"] = ys;
            d["values"] = values;
            d["verdict"] = verdicts;
            d["failure"] = failures;
            d["x_unit"] = map.xUnit;
            d["y_unit"] = map.yUnit;
            d["current"] = py::make_tuple(map.currentX, map.currentY);
            return d;
        },
        py::arg("grasp"), py::arg("x"), py::arg("y"), py::kw_only(), py::arg("quantity") = "lambda_min",
        py::arg("follow_outline") = false, py::arg("reclose") = false, py::arg("rebalance") = false,
        py::arg("threads") = 0,
        "A stability map: x and y are (path, from, to, steps); values[j, i] is the quantity at (x[i], y[j]) (NaN "
        "where there is none), verdict the verdict codes, failure[j][i] the step that failed before the point's "
        "analysis "
        "(\"re-balance failed\", \"re-closing failed\", \"outline not valid\"; \"\" where it was analysed). At most "
        "1,000 steps an axis; Ctrl-C stops it after the points under way (KeyboardInterrupt).");
    m.def(
        "mode_energy",
        [](Grasp grasp, int mode, double amplitude, int steps, bool firstOrder) {
            if (mode < 0 || mode > 2) {
                raise("ParameterError", "mode: expected 0, 1 or 2 (lambda_1 to lambda_3), got " + std::to_string(mode),
                      "mode");
            }
            if (!(amplitude > 0.0) || !std::isfinite(amplitude)) {
                raise("ParameterError", "amplitude: expected a number > 0, got " + formatNumber(amplitude),
                      "amplitude");
            }
            if (steps < 3 || steps > 100001) {
                raise("ParameterError", "steps: expected a whole number from 3 to 100001, got " + std::to_string(steps),
                      "steps");
            }
            ModeEnergyCurve c;
            std::string noAnalysis;
            {
                py::gil_scoped_release release;
                const Analysis a = analyze(grasp);
                if (a.valid()) {
                    ModeEnergyOptions options;
                    options.firstOrder = firstOrder;
                    c = modeEnergyCurve(grasp, a, mode, amplitude, steps, options);
                } else {
                    noAnalysis = a.reason;
                }
            }
            if (!noAnalysis.empty()) {
                raise("AnalysisError", "no analysis: " + noAnalysis, "");
            }
            if (!c.ok) {
                raise("AnalysisError", c.message, "");
            }
            py::array_t<double> amp(c.points.size());
            py::array_t<double> energy(c.points.size());
            py::array_t<double> quadratic(c.points.size());
            for (std::size_t k = 0; k < c.points.size(); ++k) {
                amp.mutable_at(k) = c.points[k].amplitude;
                energy.mutable_at(k) = c.points[k].energy;
                quadratic.mutable_at(k) = c.points[k].quadratic;
            }
            py::dict d;
            d["mode"] = c.mode;
            d["eigenvalue"] = c.eigenvalue;
            d["eigenvector"] = c.eigenvector;
            d["amplitude"] = amp;
            d["energy"] = energy;
            d["quadratic"] = quadratic;
            return d;
        },
        py::arg("grasp"), py::arg("mode") = 0, py::arg("amplitude") = 1e-3, py::arg("steps") = 41, py::kw_only(),
        py::arg("first_order") = false,
        "The energy U^fs(a v_p) - U^fs(0) along eigenmode `mode` for `steps` amplitudes over [-amplitude, "
        "amplitude], with the fingers' alpha and beta minimised (or first_order), against 1/2 lambda_p a^2.");

    // ------------------------------------------------------------------ batch evaluation
    m.def(
        "evaluate",
        [](Grasp grasp, const std::vector<std::string>& paths,
           py::array_t<double, py::array::c_style | py::array::forcecast> values,
           const std::vector<std::string>& outputNames, bool followOutline, bool reclose, bool rebalance, int threads,
           const std::string& invalid) {
            if (values.ndim() != 2 && !(values.ndim() == 1 && paths.size() == 1)) {
                raise("ParameterError",
                      "values: expected an (N, " + std::to_string(paths.size()) +
                          ") array (a row per design, a column "
                          "per path), got " +
                          std::to_string(values.ndim()) + " dimensions",
                      "values");
            }
            if (values.ndim() == 2 && static_cast<std::size_t>(values.shape(1)) != paths.size()) {
                raise("ParameterError",
                      "values: expected " + std::to_string(paths.size()) + " columns (one per path), got " +
                          std::to_string(values.shape(1)),
                      "values");
            }
            if (invalid != "raise" && invalid != "mark") {
                raise("ParameterError", "invalid: expected \"raise\" or \"mark\", got \"" + invalid + "\"", "invalid");
            }
            EvaluateOptions options;
            options.steps = {followOutline, reclose, rebalance};
            options.outputs = outputsFrom(outputNames);
            options.threads = threads;
            options.refuseInvalidValues = invalid == "raise";
            if (threads < 0 || threads > 256) {
                raise("ParameterError",
                      "threads: expected 0 (one per hardware thread) to 256, got " + std::to_string(threads),
                      "threads");
            }
            const std::span<const double> data(values.data(), static_cast<std::size_t>(values.size()));
            EvaluateResult r;
            {
                // A large batch can be interrupted (Ctrl-C); a small one (under ~10 ms) just runs.
                std::atomic<bool> cancel{false};
                options.cancel = &cancel;
                const py::gil_scoped_release release;
                const std::size_t rows = paths.empty() ? 0 : data.size() / paths.size();
                if (rows < 4096) {
                    r = evaluateDesigns(grasp, paths, data, options);
                } else {
                    runInterruptibly(cancel, [&]() { r = evaluateDesigns(grasp, paths, data, options); });
                }
            }
            if (!r.ok) {
                std::string path = leadingPath(r.error);
                for (const std::string& p : paths) {
                    if (r.error.find(p) != std::string::npos) {
                        path = p;
                        break;
                    }
                }
                raise("ParameterError", r.error, path);
            }
            py::dict d;
            const auto n = static_cast<py::ssize_t>(r.rows);
            for (const EvaluateOutput o : options.outputs) {
                const EvaluateResult::Rows& rows = r.output(o);
                const char* name = evaluateOutputName(o);
                if (o == EvaluateOutput::Verdict) {
                    py::array_t<std::int8_t> v(n);
                    std::copy(r.verdicts.begin(), r.verdicts.end(), v.mutable_data());
                    d[name] = v;
                } else if (o == EvaluateOutput::Valid || o == EvaluateOutput::InEquilibrium) {
                    py::array_t<bool> v(n);
                    for (py::ssize_t k = 0; k < n; ++k) {
                        v.mutable_at(k) = rows(k, 0) != 0.0;
                    }
                    d[name] = v;
                } else {
                    std::vector<py::ssize_t> shape{n};
                    if (rows.cols() == 3) {
                        shape.push_back(3);
                    } else if (rows.cols() == 9) {
                        shape.push_back(3);
                        shape.push_back(3);
                    }
                    py::array_t<double> v(shape);
                    std::copy(rows.data(), rows.data() + rows.size(), v.mutable_data());
                    d[name] = v;
                }
            }
            py::list errors;
            for (const EvaluateRowError& e : r.rowErrors) {
                errors.append(py::make_tuple(e.row, e.message));
            }
            d["errors"] = errors;
            return d;
        },
        py::arg("grasp"), py::arg("paths"), py::arg("values"), py::kw_only(),
        py::arg("outputs") = std::vector<std::string>{"eigenvalues", "verdict"}, py::arg("follow_outline") = false,
        py::arg("reclose") = false, py::arg("rebalance") = false, py::arg("threads") = 0, py::arg("invalid") = "raise",
        R"doc(Analyses many designs of one grasp in C++, on all cores, without the GIL.

`values` is an (N, P) array: row r sets the parameter at paths[k] to values[r, k] in a copy of
the grasp (then the steps: follow_outline, reclose, rebalance), which is analysed as analyze()
would (without sensitivities). Returns a dict of arrays, one entry per output asked for:
eigenvalues (N, 3), verdict (N,) int8 codes into prehensile.VERDICTS, in_equilibrium (N,) bool,
wrench (N, 3), stiffness (N, 3, 3), eigenvectors (N, 3, 3), digits (N,), min_normal_force (N,),
margin (N,), epsilon (N,), valid (N,) bool; plus errors: (row, why) of the designs without an
analysis (NaN outputs). A bad path, a non-finite value or (invalid="raise") a value the model
refuses raises ParameterError naming the row and the path; invalid="mark" makes such designs
degenerate instead.)doc");
}
