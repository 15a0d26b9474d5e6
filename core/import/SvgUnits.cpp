#include "import/SvgUnits.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

namespace prehensile {

namespace {

std::string attribute(const xmlNode* node, const char* name)
{
    xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
    if (value == nullptr) {
        return {};
    }
    std::string text(reinterpret_cast<const char*>(value));
    xmlFree(value);
    return text;
}

std::string trimmed(const std::string& v)
{
    const std::size_t a = v.find_first_not_of(" \t\r\n");
    const std::size_t b = v.find_last_not_of(" \t\r\n");
    return a == std::string::npos ? std::string() : v.substr(a, b - a + 1);
}

std::string shown(const std::string& text)
{
    return "\"" + text.substr(0, 40) + (text.size() > 40 ? "..." : "") + "\"";
}

} // namespace

double svgRootLength(const std::string& name, const std::string& raw, std::string& error)
{
    const std::string text = trimmed(raw);
    double number = 0.0;
    const auto [ptr, err] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (err != std::errc{} || !std::isfinite(number) || text.empty() ||
        std::isalpha(static_cast<unsigned char>(text[0]))) {
        error = name + ": " + shown(raw) + " is not a length (a finite number and its units)";
        return 0.0;
    }
    const std::string unit = trimmed(std::string(ptr, text.data() + text.size()));
    static const std::pair<const char*, double> units[] = {
        {"", 1e-3},           {"mm", 1e-3},          {"cm", 1e-2}, {"in", 0.0254}, {"pt", 0.0254 / 72.0},
        {"pc", 0.0254 / 6.0}, {"px", 0.0254 / 96.0},
    };
    for (const auto& [word, metres] : units) {
        if (unit == word) {
            if (!(number > 0.0)) {
                error = name + ": " + shown(raw) + " is not a positive length";
                return 0.0;
            }
            return number * metres;
        }
    }
    if (unit == "%" || unit == "em" || unit == "ex") {
        error = name + ": " + shown(raw) +
                " is relative to a viewport or a font; give an absolute length (mm, cm, in, pt, pc, px or a plain "
                "number in mm)";
    } else {
        error = name + ": unknown units \"" + unit.substr(0, 16) + "\" in " + shown(raw) +
                "; expected mm, cm, in, pt, pc, px or a plain number (mm)";
    }
    return 0.0;
}

SvgViewport readSvgViewport(const xmlNode* root)
{
    SvgViewport v;
    double width = 0.0;
    double height = 0.0;
    if (const std::string w = attribute(root, "width"); !w.empty()) {
        width = svgRootLength("width", w, v.error);
    }
    if (const std::string h = attribute(root, "height"); !h.empty() && v.error.empty()) {
        height = svgRootLength("height", h, v.error);
    }
    if (!v.error.empty()) {
        return v;
    }
    const std::string box = attribute(root, "viewBox");
    if (box.empty()) {
        return v;
    }
    std::vector<double> numbers;
    std::string text = box;
    std::replace(text.begin(), text.end(), ',', ' ');
    const char* p = text.data();
    const char* end = text.data() + text.size();
    while (p < end && numbers.size() <= 4) {
        while (p < end && std::isspace(static_cast<unsigned char>(*p))) {
            ++p;
        }
        if (p == end) {
            break;
        }
        double n = 0.0;
        const auto [next, err] = std::from_chars(p, end, n);
        if (err != std::errc{} || !std::isfinite(n) || std::isalpha(static_cast<unsigned char>(*p))) {
            numbers.clear();
            break;
        }
        numbers.push_back(n);
        p = next;
    }
    if (numbers.size() != 4 || !(numbers[2] > 0.0) || !(numbers[3] > 0.0)) {
        v.error = "viewBox: " + shown(box) +
                  " is not four numbers min-x min-y width height with a positive width "
                  "and height";
        return v;
    }
    double kx = width > 0.0 ? width / numbers[2] : 0.0;
    double ky = height > 0.0 ? height / numbers[3] : 0.0;
    if (kx == 0.0 && ky == 0.0) {
        kx = ky = 1e-3;
    } else if (kx == 0.0) {
        kx = ky;
    } else if (ky == 0.0) {
        ky = kx;
    } else if (trimmed(attribute(root, "preserveAspectRatio")).rfind("none", 0) != 0) {
        kx = ky = std::min(kx, ky);
    }
    v.metresPerUnitX = kx;
    v.metresPerUnitY = ky;
    return v;
}

} // namespace prehensile
