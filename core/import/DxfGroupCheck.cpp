#include "import/DxfGroupCheck.h"

#include "model/Grasp.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace prehensile {

namespace {

std::string trimmed(const std::string& v)
{
    const std::size_t a = v.find_first_not_of(" \t\r\n");
    const std::size_t b = v.find_last_not_of(" \t\r\n");
    return a == std::string::npos ? std::string() : v.substr(a, b - a + 1);
}

/// The longest line dxflib reads whole (DL_DXF_MAXLINE is 1024, with the line end and a NUL).
constexpr std::size_t mostLineBytes = 1000;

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
        // dxflib reads a file at most 1024 bytes a line: a longer one would be split into two and
        // pair its groups otherwise than here.
        for (const std::string* l : {&codeLine, &value}) {
            if (l->size() > mostLineBytes) {
                return "line " + std::to_string(2 * pairs - (l == &codeLine ? 1 : 0)) + ": " +
                       std::to_string(l->size()) + " bytes long, more than the " + std::to_string(mostLineBytes) +
                       " a DXF line may have";
            }
        }
        // The group code as dxflib reads it (strtol: leading digits, 0 when there are none), so that
        // every group is checked under the code dxflib gives it.
        const unsigned int code = static_cast<unsigned int>(std::strtol(codeLine.c_str(), nullptr, 10));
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
