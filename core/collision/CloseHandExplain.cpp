#include "collision/CloseHandExplain.h"

#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "model/EnumNames.h"
#include "model/PartPath.h"
#include "model/Validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace prehensile {

namespace {

constexpr double degPerRad = 180.0 / std::numbers::pi;

/// A length for a person: mm to 1e-4 mm (the touch is found to 1e-7 m).
std::string mm(double metres)
{
    return formatNumber(std::round(metres * 1e7) / 1e4 + 0.0) + " mm";
}

/// A joint travel or value for a person: deg to 1e-4 deg (rad to 1e-10 inside), or mm.
std::string jointAmount(const Joint& joint, double q)
{
    return joint.type == JointType::Revolute ? formatNumber(std::round(q * degPerRad * 1e4) / 1e4 + 0.0) + " deg"
                                             : mm(q);
}

/// "its box end" (a part of the joint's own link), "the pad of contact 1 of fingers[0].joints[2]",
/// "the palm disc at fingers[1].base".
std::string partWords(const LinkPartRef& ref, const ClosedJoint& of)
{
    if (ref.part == LinkPart::Palm) {
        return "the palm";
    }
    if (ref.joint < 0) {
        return "the palm disc at " + fingerPath(ref.finger) + ".base";
    }
    const bool own = ref.finger == of.finger && ref.joint == of.joint;
    const std::string owner = jointPath(ref.finger, ref.joint);
    std::string part;
    switch (ref.part) {
    case LinkPart::BoxEnd:
        part = "box end";
        break;
    case LinkPart::BoxSide:
        part = "box side";
        break;
    case LinkPart::Pad:
        part = "pad of contact " + std::to_string(ref.contact);
        break;
    case LinkPart::Segment:
        part = "profile segment " + std::to_string(ref.segment);
        break;
    case LinkPart::Palm:
        return "the palm";
    case LinkPart::None:
        return own ? "its link" : owner;
    }
    return own ? "its " + part : "the " + part + " of " + owner;
}

std::string nearestClause(const JointStop& stop, const ClosedJoint& of)
{
    if (!std::isfinite(stop.gap)) {
        return "";
    }
    return "; " + partWords(stop.nearest, of) +
           (stop.gap < 0.0 ? " is " + mm(-stop.gap) + " inside the object"
                           : " stays " + mm(stop.gap) + " from the object");
}

} // namespace

const char* stopCauseName(StopCause cause)
{
    static constexpr EnumName<StopCause> names[] = {{StopCause::Object, "object"},
                                                    {StopCause::Link, "link"},
                                                    {StopCause::Palm, "palm"},
                                                    {StopCause::JointLimit, "joint-limit"},
                                                    {StopCause::NothingInRange, "nothing-in-range"},
                                                    {StopCause::TouchingAlready, "touching-already"},
                                                    {StopCause::EarlierJoint, "earlier-joint"},
                                                    {StopCause::NothingMoves, "nothing-moves"}};
    return nameOf(names, cause, "nothing-moves");
}

const char* linkPartName(LinkPart part)
{
    static constexpr EnumName<LinkPart> names[] = {
        {LinkPart::None, ""},   {LinkPart::BoxEnd, "box-end"},  {LinkPart::BoxSide, "box-side"},
        {LinkPart::Pad, "pad"}, {LinkPart::Segment, "segment"}, {LinkPart::Palm, "palm"}};
    return nameOf(names, part, "");
}

LinkPart boxPartAt(const Link& link, const Transform2& toLink, const Eigen::Vector2d& point)
{
    const Eigen::Vector2d p = toLink.topLeftCorner<2, 2>() * point + toLink.topRightCorner<2, 1>();
    const double toEnd = std::min(std::abs(p.x()), std::abs(p.x() - link.length));
    const double toSide = std::abs(0.5 * link.thickness - std::abs(p.y()));
    return toEnd < toSide ? LinkPart::BoxEnd : LinkPart::BoxSide;
}

bool stoppedByABody(const ClosedJoint& joint)
{
    return joint.stop.cause == StopCause::Link || joint.stop.cause == StopCause::Palm;
}

std::string explainStop(const Grasp& closed, const ClosedJoint& j, const CloseHandOptions& options)
{
    const Joint& joint = closed.fingers[static_cast<std::size_t>(j.finger)].joints[static_cast<std::size_t>(j.joint)];
    const std::string path = jointPath(j.finger, j.joint);
    const std::string after = path + " stopped after " + jointAmount(joint, std::abs(j.to - j.from));
    const JointStop& stop = j.stop;
    switch (stop.cause) {
    case StopCause::Object:
        return after + ": " + partWords(stop.touching, j) + " touches the object (gap " + mm(std::max(stop.gap, 0.0)) +
               ")";
    case StopCause::Link:
    case StopCause::Palm:
        return after + ", before the object: " + partWords(stop.touching, j) + " touches " +
               partWords(stop.against, j) + " (gap 0 mm)" + nearestClause(stop, j);
    case StopCause::JointLimit:
        return after + " at its " +
               (j.direction > 0 ? "upper limit q_max = " + jointAmount(joint, joint.maxValue)
                                : "lower limit q_min = " + jointAmount(joint, joint.minValue)) +
               nearestClause(stop, j);
    case StopCause::NothingInRange:
        return path + " did not move: nothing touches " +
               (joint.type == JointType::Revolute ? "within " + jointAmount(joint, options.maxTurn) + " of turning"
                                                  : std::string("while it slides past the object")) +
               nearestClause(stop, j);
    case StopCause::TouchingAlready:
        return path + " did not move: " + partWords(stop.touching, j) + " touches the object already";
    case StopCause::EarlierJoint:
        return path + " did not move: an earlier joint of the finger stopped on a link" + nearestClause(stop, j);
    case StopCause::NothingMoves:
        return path + " did not move: it drives no link with a body";
    }
    return path;
}

std::string joinExplanations(const CloseHandResult& result)
{
    std::string out;
    for (const ClosedJoint& j : result.joints) {
        out += (out.empty() ? "" : "\n") + j.explanation;
    }
    return out;
}

std::string describeChanges(const std::vector<ChangedValue>& changed, std::size_t most)
{
    const auto shown = [](const ChangedValue& v, double x) {
        if (std::isnan(x)) {
            return std::string("none");
        }
        const std::string unit = v.unit;
        if (unit == "deg") {
            return formatNumber(std::round(x * degPerRad * 1e4) / 1e4 + 0.0);
        }
        if (unit == "mm") {
            return formatNumber(std::round(x * 1e7) / 1e4 + 0.0);
        }
        return formatRounded(x);
    };
    std::vector<const ChangedValue*> visible;
    std::size_t hidden = 0;
    for (const ChangedValue& v : changed) {
        if (shown(v, v.before) != shown(v, v.after)) {
            visible.push_back(&v);
        } else {
            ++hidden;
        }
    }
    std::string out;
    std::size_t listed = 0;
    for (const ChangedValue* v : visible) {
        if (listed == most) {
            break;
        }
        out += (out.empty() ? "" : ", ") + v->path + " " + shown(*v, v->before) + " -> " + shown(*v, v->after) + " " +
               v->unit;
        ++listed;
    }
    const std::size_t more = visible.size() - listed;
    if (more > 0) {
        out += (out.empty() ? "" : ", and ") + std::to_string(more) + " more";
    }
    if (hidden > 0) {
        out += (out.empty() ? "" : "; ") + std::to_string(hidden) + " below the shown digits";
    }
    return out.empty() ? std::string("nothing") : out;
}

double deepestLinkBody(const Grasp& grasp)
{
    const ObjectOutline outline(grasp);
    double deepest = 0.0;
    if (outline.empty()) {
        return deepest;
    }
    for (const Finger& finger : grasp.fingers) {
        const FingerFrames frames = fingerFrames(finger);
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            deepest = std::max(deepest, -linkGap(finger.joints[j].link, frames.joints[j], outline).gap.gap);
        }
    }
    return deepest;
}

std::vector<ChangedValue> changedValues(const Grasp& before, const Grasp& after)
{
    std::vector<ChangedValue> out;
    const auto note = [&out](std::string path, double a, double b, const char* unit) {
        if (a != b) {
            out.push_back({std::move(path), a, b, unit});
        }
    };
    const auto contacts = [&](const std::vector<Contact>& a, const std::vector<Contact>& b, int f, int j) {
        const std::size_t n = std::max(a.size(), b.size());
        for (std::size_t c = 0; c < n; ++c) {
            const std::string path = contactPath(f, j, static_cast<int>(c));
            const double nan = std::numeric_limits<double>::quiet_NaN();
            const Contact* ca = c < a.size() ? &a[c] : nullptr;
            const Contact* cb = c < b.size() ? &b[c] : nullptr;
            if (ca == nullptr || cb == nullptr) {
                // Created or removed: its position says which.
                out.push_back({path + ".position", ca ? ca->position : nan, cb ? cb->position : nan, "mm"});
                continue;
            }
            note(path + ".position", ca->position, cb->position, "mm");
            note(path + ".surface_offset", ca->surfaceOffset, cb->surfaceOffset, "mm");
            note(path + ".normal_tilt", ca->normalTilt, cb->normalTilt, "deg");
            note(path + ".kappa_f", ca->kappaFinger, cb->kappaFinger, "1/m");
            note(path + ".kappa_o", ca->kappaObject, cb->kappaObject, "1/m");
        }
    };
    const std::size_t fingers = std::min(before.fingers.size(), after.fingers.size());
    for (std::size_t f = 0; f < fingers; ++f) {
        const Finger& a = before.fingers[f];
        const Finger& b = after.fingers[f];
        const int fi = static_cast<int>(f);
        contacts(a.baseContacts, b.baseContacts, fi, -1);
        for (std::size_t j = 0; j < std::min(a.joints.size(), b.joints.size()); ++j) {
            const int ji = static_cast<int>(j);
            note(jointPath(fi, ji) + ".q0", a.joints[j].initialValue, b.joints[j].initialValue,
                 a.joints[j].type == JointType::Revolute ? "deg" : "mm");
            contacts(a.joints[j].link.contacts, b.joints[j].link.contacts, fi, ji);
        }
    }
    return out;
}

} // namespace prehensile
