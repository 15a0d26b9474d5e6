#include "io/FullMarginJson.h"

#include "model/PartPath.h"
#include "quality/FullLoadMargin.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace prehensile {

namespace {

using Json = nlohmann::ordered_json;

Json finite(double v)
{
    return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json contactJson(const LoadMargin& linear, int c)
{
    if (c < 0 || static_cast<std::size_t>(c) >= linear.contacts.size()) {
        return nullptr;
    }
    const ContactRef& r = linear.contacts[static_cast<std::size_t>(c)];
    return contactPath(r.finger, r.joint, r.contact);
}

Json directionJson(const FullMarginDirection& d, const LoadMargin& linear)
{
    Json j;
    if (!std::isnan(d.angle)) {
        j["angle"] = d.angle;
    }
    const bool reached = d.end != FullMarginEnd::NotReached;
    j["margin"] = reached ? Json(d.margin) : Json(nullptr);
    j["ends_at"] = reached ? finite(d.endsAt) : Json(nullptr);
    j["end"] = fullMarginEndName(d.end);
    if (!reached) {
        j["holds_up_to"] = d.margin;
    }
    j["contact"] = contactJson(linear, d.contact);
    j["linear_margin"] = finite(d.linearMargin);
    return j;
}

/// Three significant digits: the figure for a person (the tolerance is 1e-3).
std::string digits3(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string amount(const FullMarginDirection& d, const char* unit)
{
    if (d.end == FullMarginEnd::NotReached) {
        return "over " + digits3(d.margin) + " " + unit + " (not reached)";
    }
    std::string text = digits3(d.margin) + " " + unit + " (" + fullMarginEndName(d.end);
    return text + ")";
}

} // namespace

std::string fullMarginToJson(const FullLoadMargin& m, const LoadMargin& linear, int indent, bool withCurve)
{
    Json j;
    j["available"] = m.ok;
    if (!m.ok) {
        j["why"] = m.error;
        return j.dump(indent) + "\n";
    }
    j["model"] = "full energy";
    j["relative_tolerance"] = m.relativeTolerance;
    j["force_limit"] = m.forceLimit;
    j["moment_limit"] = m.momentLimit;
    j["weakest_force"] = directionJson(m.weakest, linear);
    j["moment_counter_clockwise"] = directionJson(m.counterClockwise, linear);
    j["moment_clockwise"] = directionJson(m.clockwise, linear);
    j["directions"] = m.forces.size();
    if (withCurve) {
        Json curve = Json::array();
        for (const FullMarginDirection& d : m.forces) {
            curve.push_back(directionJson(d, linear));
        }
        j["curve"] = curve;
    }
    return j.dump(indent) + "\n";
}

std::string fullMarginText(const FullLoadMargin& m, const LoadMargin& linear)
{
    if (!m.ok) {
        return "load margin (full model): none (" + m.error + ")";
    }
    char angle[32];
    std::snprintf(angle, sizeof angle, "%.0f", m.weakest.angle * 180.0 / std::numbers::pi);
    std::string text =
        "load margin (full model): weakest force " + amount(m.weakest, "N") + " towards " + angle + " deg (base frame)";
    if (m.weakest.contact >= 0) {
        text += ", " + contactJson(linear, m.weakest.contact).get<std::string>();
    }
    text += std::isfinite(linear.weakest.margin) ? "; linear model " + digits3(linear.weakest.margin) + " N"
                                                 : std::string("; linear model unbounded");
    text += "; moments " + amount(m.counterClockwise, "Nm") + " counter-clockwise, " + amount(m.clockwise, "Nm") +
            " clockwise";
    return text;
}

} // namespace prehensile
