#include "io/HintsJson.h"

namespace prehensile {

nlohmann::ordered_json hintsJson(const std::vector<GraspHint>& hints)
{
    using Json = nlohmann::ordered_json;
    Json out = Json::array();
    for (const GraspHint& h : hints) {
        Json j = {{"kind", hintKindName(h.kind)}, {"text", h.text}, {"brief", h.brief}};
        if (h.kind == HintKind::MoveParameter) {
            j["parameter"] = h.parameter;
            j["value"] = h.value;
            j["direction"] = h.direction;
            j["relative"] = h.relative;
        }
        if (h.point) {
            j["point"] = {h.point->x(), h.point->y()};
        }
        if (h.kind != HintKind::Balance) {
            j["mode"] = {h.mode.x(), h.mode.y(), h.mode.z()};
        }
        out.push_back(std::move(j));
    }
    return out;
}

std::string hintsText(const std::vector<GraspHint>& hints)
{
    std::string out;
    for (const GraspHint& h : hints) {
        out += "hint: " + h.text + "\n";
    }
    return out;
}

} // namespace prehensile
