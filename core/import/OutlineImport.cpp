#include "import/OutlineImport.h"

#include "import/DxfOutline.h"
#include "import/SvgOutline.h"
#include "model/Validation.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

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

namespace {

/// How far from the drawing's origin an imported outline may reach (m): a grasped object and its
/// place in a drawing are far smaller; a hostile 1e300 is refused here, not analysed.
constexpr double mostReach = 1000.0;

/// The largest coordinate, radius or semi-axis of the shape (m).
double farthest(const ObjectShape& s)
{
    double far = std::max({std::abs(s.placement.x), std::abs(s.placement.y)}) +
                 std::max({std::abs(s.radius), std::abs(s.semiAxisX), std::abs(s.semiAxisY)});
    for (const PathSegment& p : s.path) {
        far = std::max({far, p.from.cwiseAbs().maxCoeff(), p.to.cwiseAbs().maxCoeff()});
        if (p.kind == PathSegmentKind::Bezier) {
            far = std::max({far, p.control1.cwiseAbs().maxCoeff(), p.control2.cwiseAbs().maxCoeff()});
        }
    }
    return far;
}

} // namespace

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
    if (const double reach = farthest(shape); !(reach <= mostReach)) {
        out.error = "shape " + out.elements[pick] + ": reaches " + formatRounded(reach) +
                    " m from the drawing's origin, beyond the " + formatRounded(mostReach) +
                    " m an object's outline may (check the drawing's units and --scale)";
        return out;
    }
    const std::vector<GraspProblem> problems = validateObjectShape(shape);
    if (!problems.empty()) {
        out.error = "shape " + out.elements[pick] + ": " + problems.front().message;
        return out;
    }
    out.shape = shape;
    return out;
}

DrawingKind drawingKind(const std::string& file)
{
    std::string extension = std::filesystem::path(file).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".svg") {
        return DrawingKind::Svg;
    }
    if (extension == ".dxf") {
        return DrawingKind::Dxf;
    }
    std::ifstream in(file, std::ios::binary);
    std::string head(512, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    const std::size_t first = head.find_first_not_of(" \t\r\n\xef\xbb\xbf");
    if (first == std::string::npos) {
        return DrawingKind::Unknown;
    }
    if (head.compare(first, 5, "<?xml") == 0 || head.compare(first, 4, "<svg") == 0 ||
        (head[first] == '<' && head.find("<svg") != std::string::npos)) {
        return DrawingKind::Svg;
    }
    const std::string line = head.substr(first, head.find_first_of("\r\n", first) - first);
    if (line == "0" || line == "999") {
        return DrawingKind::Dxf;
    }
    return DrawingKind::Unknown;
}

OutlineImport importOutline(const std::string& file, const OutlineImportOptions& options)
{
    switch (drawingKind(file)) {
    case DrawingKind::Svg:
        return importSvgOutline(file, options);
    case DrawingKind::Dxf:
        return importDxfOutline(file, options);
    case DrawingKind::Unknown:
        break;
    }
    OutlineImport out;
    std::error_code ec;
    out.error = std::filesystem::is_regular_file(file, ec)
                    ? "expected a .dxf drawing or an .svg one; \"" + file + "\" is neither by its name nor by its start"
                    : "cannot open \"" + file + "\": no such file";
    return out;
}

} // namespace prehensile
