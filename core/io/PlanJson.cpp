#include "io/PlanJson.h"

#include <cmath>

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

} // namespace

nlohmann::ordered_json planReport(const PlanResult& r)
{
    Json report{{"ok", r.ok}};
    if (!r.ok) {
        report["error"] = r.error;
        return report;
    }
    report["objective"] = designObjectiveName(r.objective);
    report["characteristic_length"] = r.characteristicLength;
    report["found"] = r.found;
    report["cancelled"] = r.cancelled;
    report["message"] = r.message;
    report["ranking"] = r.ranking;
    report["kept"] = r.kept;
    Json all = Json::array();
    for (const PlanCandidate& c : r.candidates) {
        all.push_back({{"index", c.index},
                       {"search", c.search},
                       {"pose", {{"x", c.pose.x}, {"y", c.pose.y}, {"theta", c.pose.theta}}},
                       {"squeeze", c.squeeze},
                       {"verdict", verdictName(c.verdict)},
                       {"stable", c.stable},
                       {"feasible", c.feasible},
                       {"objective", number(c.objective)},
                       {"lambda_min_unit_free", number(c.lambdaMin)},
                       {"violation", c.violation}});
    }
    report["candidates"] = all;
    return report;
}

} // namespace prehensile
