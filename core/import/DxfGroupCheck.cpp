#include "import/DxfGroupCheck.h"

#include "model/Grasp.h"

#include <charconv>
#include <cmath>

namespace prehensile {

namespace {

std::string trimmed(const std::string& v)
{
    const std::size_t a = v.find_first_not_of(" \t\r\n");
    const std::size_t b = v.find_last_not_of(" \t\r\n");
    return a == std::string::npos ? std::string() : v.substr(a, b - a + 1);
}

/// The most a count group of the entity may hold, or 0 when the group is no count.
long long mostCount(const std::string& entity, unsigned int code)
{
    const auto segments = static_cast<long long>(GraspLimits::maxPathSegments);
    if (entity == "LWPOLYLINE" && code == 90) {
        return segments;
    }
    if (entity == "SPLINE" && code >= 72 && code <= 74) {
        return 2 * segments + 64; // knots: control points + degree + 1, wrapped points too
    }
    if (entity == "LEADER" && code == 76) {
        return segments;
    }
    return 0;
}

} // namespace

std::string dxfGroupFault(std::istream& drawing)
{
    std::string entity;
    std::size_t pairs = 0;
    // An LWPOLYLINE's declared vertices (group 90) against those it has (groups 10): dxflib
    // would make up the missing ones at (0, 0).
    std::size_t entityLine = 0;
    long long declared = -1;
    long long vertices = 0;
    const auto vertexFault = [&]() -> std::string {
        if (entity != "LWPOLYLINE" || declared < 0 || declared == vertices) {
            return {};
        }
        return "line " + std::to_string(entityLine) + ": the LWPOLYLINE there declares " + std::to_string(declared) +
               " vertices (group code 90) but has " + std::to_string(vertices);
    };
    bool ended = false;
    for (std::string codeLine, value; std::getline(drawing, codeLine) && std::getline(drawing, value);) {
        ++pairs;
        ended = false;
        const std::string codeText = trimmed(codeLine);
        unsigned int code = 0;
        const auto [end, bad] = std::from_chars(codeText.data(), codeText.data() + codeText.size(), code);
        if (bad != std::errc{} || end != codeText.data() + codeText.size()) {
            continue; // not a group code: dxflib's to judge
        }
        const std::string text = trimmed(value);
        const std::string line = "line " + std::to_string(2 * pairs) + ": group code " + std::to_string(code);
        if (code == 0) {
            if (std::string fault = vertexFault(); !fault.empty()) {
                return fault;
            }
            entity = text;
            entityLine = 2 * pairs;
            declared = -1;
            vertices = 0;
            ended = text == "EOF";
            continue;
        }
        if (entity == "LWPOLYLINE" && code == 10) {
            ++vertices;
        }
        const bool real = (code >= 10 && code <= 59) || (code >= 110 && code <= 149) || (code >= 210 && code <= 239);
        if (real) {
            double number = 0.0;
            const auto [ptr, err] = std::from_chars(text.data(), text.data() + text.size(), number);
            if (err != std::errc{} || ptr != text.data() + text.size() || !std::isfinite(number)) {
                return line + " holds \"" + text.substr(0, 40) + "\", expected a finite number";
            }
            continue;
        }
        if (const long long most = mostCount(entity, code); most > 0) {
            long long count = 0;
            const auto [ptr, err] = std::from_chars(text.data(), text.data() + text.size(), count);
            if (err != std::errc{} || ptr != text.data() + text.size() || count > most) {
                return line + " of a " + entity + " holds \"" + text.substr(0, 40) +
                       "\", expected a count of at most " + std::to_string(most);
            }
            if (entity == "LWPOLYLINE") {
                declared = count;
            }
        }
    }
    if (std::string fault = vertexFault(); !fault.empty()) {
        return fault;
    }
    if (pairs == 0) {
        return "the drawing is empty (not one group code and value)";
    }
    if (!ended) {
        return "line " + std::to_string(2 * pairs) +
               ": the drawing ends without its closing pair 0 / EOF (truncated, or not a DXF drawing)";
    }
    return {};
}

} // namespace prehensile
