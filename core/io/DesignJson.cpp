#include "io/DesignJson.h"

#include "model/Validation.h"

#include <cmath>
#include <ostream>

namespace prehensile {

namespace {

using Json = nlohmann::ordered_json;

Json number(double v)
{
    if (std::isnan(v)) {
        return nullptr;
    }
    if (std::isinf(v)) {
        return v > 0.0 ? "inf" : "-inf";
    }
    return v;
}

Json evaluation(const OptimiseResult& r, const OptimiseEvaluation& e)
{
    Json values = Json::object();
    for (std::size_t k = 0; k < r.parameters.size() && static_cast<Eigen::Index>(k) < e.values.size(); ++k) {
        values[r.parameters[k].path] = e.values(static_cast<Eigen::Index>(k));
    }
    Json j{{"index", e.index},
           {"start", e.start},
           {"values", values},
           {"objective", number(e.objective)},
           {"lambda_min_unit_free", number(e.lambdaMin)},
           {"minimum_normal_force", number(e.minimumNormalForce)},
           {"verdict", verdictName(e.verdict)},
           {"feasible", e.feasible}};
    if (!e.feasible) {
        j["violation"] = e.violation;
    }
    return j;
}

} // namespace

/// A value cell: empty where there is none, inf for an eigenvalue immobilised at first order.
static std::string valueCell(double v)
{
    return std::isnan(v) ? std::string() : formatNumber(v);
}

/// The verdict at point (i, j), or the step that failed before it could be analysed ("re-balance
/// failed": no verdict, since there is no analysis).
static const char* pointVerdict(const StabilityMap& m, int j, int i)
{
    const std::size_t k =
        static_cast<std::size_t>(j) * static_cast<std::size_t>(m.x.steps) + static_cast<std::size_t>(i);
    const MapPointFailure failure = k < m.failures.size() ? m.failures[k] : MapPointFailure::None;
    return failure == MapPointFailure::None ? verdictName(m.verdicts[k]) : mapPointFailureName(failure);
}

void writeMapCsv(const StabilityMap& m, std::ostream& out)
{
    out << "x,y," << mapQuantityName(m.quantity) << ",verdict\n";
    for (int j = 0; j < m.y.steps; ++j) {
        for (int i = 0; i < m.x.steps; ++i) {
            out << formatNumber(m.x.at(i)) << "," << formatNumber(m.y.at(j)) << "," << valueCell(m.values(j, i)) << ","
                << pointVerdict(m, j, i) << "\n";
        }
    }
}

/// Streamed row by row: a million-point map costs its rows, not a JSON tree of them.
void writeMapJson(const StabilityMap& m, std::ostream& out)
{
    const auto axis = [](const MapAxis& a, const std::string& unit, double current) {
        return Json{{"parameter", a.path}, {"unit", unit},     {"from", a.from},
                    {"to", a.to},          {"steps", a.steps}, {"current_value", current}};
    };
    out << "{\n  \"quantity\": " << Json(mapQuantityName(m.quantity)).dump()
        << ",\n  \"x\": " << axis(m.x, m.xUnit, m.currentX).dump()
        << ",\n  \"y\": " << axis(m.y, m.yUnit, m.currentY).dump() << ",\n  \"values\": [";
    for (int j = 0; j < m.y.steps; ++j) {
        Json row = Json::array();
        Json verdicts = Json::array();
        for (int i = 0; i < m.x.steps; ++i) {
            const double v = m.values(j, i);
            // null: no value there; a string for an eigenvalue immobilised at first order
            row.push_back(std::isnan(v) ? Json(nullptr) : std::isinf(v) ? Json(v > 0 ? "inf" : "-inf") : Json(v));
        }
        out << (j == 0 ? "\n    " : ",\n    ") << row.dump();
    }
    out << "\n  ],\n  \"verdicts\": [";
    for (int j = 0; j < m.y.steps; ++j) {
        Json row = Json::array();
        for (int i = 0; i < m.x.steps; ++i) {
            row.push_back(pointVerdict(m, j, i));
        }
        out << (j == 0 ? "\n    " : ",\n    ") << row.dump();
    }
    out << "\n  ],\n  \"zero_contour\": [";
    const std::vector<ContourSegment> contour = zeroContour(m);
    for (std::size_t k = 0; k < contour.size(); ++k) {
        const ContourSegment& s = contour[k];
        out << (k == 0 ? "\n    " : ",\n    ") << Json{s.a.x(), s.a.y(), s.b.x(), s.b.y()}.dump();
    }
    out << (contour.empty() ? "]" : "\n  ]") << "\n}\n";
}

nlohmann::ordered_json optimiseReport(const OptimiseResult& r)
{
    Json report{{"ok", r.ok}};
    if (!r.ok) {
        report["error"] = r.error;
        return report;
    }
    Json parameters = Json::array();
    for (std::size_t k = 0; k < r.parameters.size(); ++k) {
        parameters.push_back({{"path", r.parameters[k].path},
                              {"unit", k < r.units.size() ? r.units[k] : std::string()},
                              {"lower", r.parameters[k].lower},
                              {"upper", r.parameters[k].upper}});
    }
    report["objective"] = designObjectiveName(r.objective);
    report["method"] = optimiserMethodName(r.method);
    report["characteristic_length"] = r.characteristicLength;
    report["parameters"] = parameters;
    report["feasible"] = r.feasible;
    report["cancelled"] = r.cancelled;
    report["applied"] = r.grasp.has_value();
    report["layout_errors"] = r.layoutErrors;
    report["message"] = r.message;
    report["stop_reason"] = r.stopReason;
    if (!r.evaluations.empty()) {
        report["start"] = evaluation(r, r.start);
        report["end"] = evaluation(r, r.best);
    }
    Json all = Json::array();
    for (const OptimiseEvaluation& e : r.evaluations) {
        all.push_back(evaluation(r, e));
    }
    report["evaluations"] = all;
    return report;
}

} // namespace prehensile
