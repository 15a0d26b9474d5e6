// prehensile._core: the layout checks, the grasp quality and the load margin.
#include "Bindings.h"

namespace prehensile::python {

void bindChecks(py::module_& m)
{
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
            d["why"] = q.error;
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
            d["why"] = margin.error;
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
}

} // namespace prehensile::python
