#include "io/CloseHandJson.h"

#include "model/PartPath.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace prehensile {

namespace {

using Json = nlohmann::ordered_json;

Json partJson(const LinkPartRef& ref)
{
    Json j;
    if (ref.part == LinkPart::Palm) {
        j["path"] = "palm";
        j["part"] = "palm";
        j["contact"] = nullptr;
        j["segment"] = nullptr;
        return j;
    }
    if (ref.finger < 0) {
        return nullptr;
    }
    j["path"] = ref.joint < 0 ? fingerPath(ref.finger) + ".base" : jointPath(ref.finger, ref.joint);
    j["part"] = ref.joint < 0 ? "palm" : linkPartName(ref.part);
    j["contact"] = ref.part == LinkPart::Pad ? Json(ref.contact) : Json(nullptr);
    j["segment"] = ref.part == LinkPart::Segment ? Json(ref.segment) : Json(nullptr);
    return j;
}

} // namespace

std::string closeHandToJson(const CloseHandResult& result, const Grasp& closed)
{
    Json root;
    root["closed"] = result.ok();
    root["problems"] = result.problems;
    root["created_contacts"] = result.createdContacts;
    Json joints = Json::array();
    for (const ClosedJoint& c : result.joints) {
        const Joint& joint =
            closed.fingers[static_cast<std::size_t>(c.finger)].joints[static_cast<std::size_t>(c.joint)];
        Json j;
        j["path"] = jointPath(c.finger, c.joint);
        j["finger"] = c.finger;
        j["joint"] = c.joint;
        j["unit"] = joint.type == JointType::Revolute ? "rad" : "m";
        j["from"] = c.from;
        j["to"] = c.to;
        j["touched"] = c.touched;
        Json stop;
        stop["cause"] = stopCauseName(c.stop.cause);
        stop["touching"] = partJson(c.stop.touching);
        stop["against"] = partJson(c.stop.against);
        stop["gap"] = std::isfinite(c.stop.gap) ? Json(c.stop.gap) : Json(nullptr);
        stop["nearest"] = std::isfinite(c.stop.gap) ? partJson(c.stop.nearest) : Json(nullptr);
        j["stop"] = stop;
        j["explanation"] = c.explanation;
        joints.push_back(j);
    }
    root["joints"] = joints;
    return root.dump(2) + "\n";
}

} // namespace prehensile
