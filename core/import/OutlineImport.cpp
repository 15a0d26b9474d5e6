#include "import/OutlineImport.h"

#include "model/Validation.h"

#include <charconv>
#include <cmath>

namespace prehensile {

std::string outlineScaleProblem(double scale)
{
    if (!(scale > 0.0) || !std::isfinite(scale)) {
        return "--scale: expected a positive number, got " + formatRounded(scale);
    }
    return {};
}

ObjectShape scaledOutline(ObjectShape s, double k)
{
    s.radius *= k;
    s.semiAxisX *= k;
    s.semiAxisY *= k;
    s.length *= k;
    s.placement.x *= k;
    s.placement.y *= k;
    for (Eigen::Vector2d& v : s.vertices) {
        v *= k;
    }
    for (PathSegment& p : s.path) {
        p.from *= k;
        p.to *= k;
        p.control1 *= k;
        p.control2 *= k;
    }
    return s;
}

OutlineImport chooseOutline(const std::vector<FoundOutline>& found, double metresPerUnit,
                            const OutlineImportOptions& options, const std::string& noneFound, const char* pickWith)
{
    OutlineImport out;
    for (std::size_t k = 0; k < found.size(); ++k) {
        out.elements.push_back(std::to_string(k) + ": " + found[k].what);
    }
    if (found.empty()) {
        out.error = noneFound;
        return out;
    }
    std::size_t pick = 0;
    if (!options.element.empty()) {
        std::size_t index = 0;
        const char* end = options.element.data() + options.element.size();
        const auto [ptr, err] = std::from_chars(options.element.data(), end, index);
        bool named = false;
        for (std::size_t k = 0; k < found.size() && !named; ++k) {
            if (!found[k].id.empty() && found[k].id == options.element) {
                index = k;
                named = true;
            }
        }
        if (!named && (err != std::errc{} || ptr != end || index >= found.size())) {
            out.error = "--element: no closed shape \"" + options.element + "\"; the drawing has " +
                        std::to_string(found.size()) + ": " + out.elements.front() + (found.size() > 1 ? ", ..." : "");
            return out;
        }
        pick = index;
    } else if (found.size() > 1) {
        out.error = "the drawing has " + std::to_string(found.size()) + " closed shapes; pick one with --element " +
                    pickWith + ":";
        for (const std::string& e : out.elements) {
            out.error += "\n  " + e;
        }
        return out;
    }
    const ObjectShape shape = scaledOutline(found[pick].shape, metresPerUnit * options.scale);
    const std::vector<GraspProblem> problems = validateObjectShape(shape);
    if (!problems.empty()) {
        out.error = "shape " + out.elements[pick] + ": " + problems.front().message;
        return out;
    }
    out.shape = shape;
    return out;
}

} // namespace prehensile
