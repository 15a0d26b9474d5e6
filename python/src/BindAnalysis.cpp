// prehensile._core: the analysis, its fingers and sensitivities, the hints and analyze().
#include "Bindings.h"

namespace prehensile::python {

void bindAnalysis(py::module_& m)
{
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
}

/// The module's analyze().
void bindAnalyze(py::module_& m)
{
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
}

} // namespace prehensile::python
