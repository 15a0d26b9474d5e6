#pragma once
// The units of an SVG drawing for the SVG outline import (SvgOutline): the root's width, height
// and viewBox, and the lengths inside its elements, for SVG++. Internal to core/import.

#include <libxml/tree.h>
#include <svgpp/definitions.hpp>
#include <svgpp/policy/error.hpp>

#include <string>

namespace prehensile {

/// A refusal raised while SVG++ walks the drawing; SVG++ adds the element it was in.
class SvgRefusal : public svgpp::exception_base {
public:
    explicit SvgRefusal(std::string message) : message_(std::move(message)) {}
    const char* what() const noexcept override { return message_.c_str(); }

private:
    std::string message_;
};

/// Metres per user unit along x and y, from the root's width, height and viewBox (the same
/// along both unless preserveAspectRatio is "none"); or the reason in words.
struct SvgViewport {
    double metresPerUnitX = 1e-3;
    double metresPerUnitY = 1e-3;
    std::string error;
};

/// Without a viewBox a user unit is 1 mm. With one, width / (viewBox width) and height /
/// (viewBox height), the smaller of the two unless preserveAspectRatio is "none"; a missing
/// width or height takes the other's, and both missing 1 mm. Lengths are mm, cm, in, pt, pc, px
/// (1/96 in) or plain numbers (mm); %, em, ex and other units are refused.
SvgViewport readSvgViewport(const xmlNode* root);

/// Metres in the length `text` of the root's attribute `name`, or 0 with `error` set.
double svgRootLength(const std::string& name, const std::string& text, std::string& error);

/// Lengths inside elements (r="5mm") for SVG++, in user units: plain numbers and px as they are,
/// absolute units by the drawing's user units per mm; em, ex and % are refused.
class SvgLengthFactory {
public:
    using length_type = double;
    using number_type = double;
    using coordinate_type = double;

    explicit SvgLengthFactory(double userUnitsPerMm) : perMm_(userUnitsPerMm) {}

    double create_length(double v, svgpp::tag::length_units::none) const { return v; }
    double create_length(double v, svgpp::tag::length_units::px) const { return v; }
    double create_length(double v, svgpp::tag::length_units::mm) const { return v * perMm_; }
    double create_length(double v, svgpp::tag::length_units::cm) const { return v * 10.0 * perMm_; }
    double create_length(double v, svgpp::tag::length_units::in) const { return v * 25.4 * perMm_; }
    double create_length(double v, svgpp::tag::length_units::pt) const { return v * 25.4 / 72.0 * perMm_; }
    double create_length(double v, svgpp::tag::length_units::pc) const { return v * 25.4 / 6.0 * perMm_; }
    double create_length(double, svgpp::tag::length_units::em) const { throw relative("em"); }
    double create_length(double, svgpp::tag::length_units::ex) const { throw relative("ex"); }
    template <class Dimension> static double length_to_user_coordinate(double length, Dimension) { return length; }
    template <class Dimension> double create_length(double, svgpp::tag::length_units::percent, Dimension) const
    {
        throw relative("%");
    }

private:
    static SvgRefusal relative(const char* unit)
    {
        return SvgRefusal(std::string("a length in ") + unit +
                          ", relative to a font or a viewport, where an absolute one (mm, cm, in, pt, pc, px or a "
                          "plain number) is needed");
    }
    double perMm_;
};

} // namespace prehensile
