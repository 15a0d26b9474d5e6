#include "export/SvgExport.h"

#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "model/PartPath.h"
#include "model/Tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace prehensile {

namespace {

// The canvas's light palette (widgets/canvas/CanvasPalette.h).
constexpr const char* palmFill = "#d3d9e1";
constexpr const char* palmStroke = "#7d8a9c";
constexpr const char* linkFill = "#a9c1de";
constexpr const char* linkStroke = "#2f5586";
constexpr const char* jointFill = "#ffffff";
constexpr const char* objectFill = "#2ea06e";
constexpr const char* objectStroke = "#2a8c60";
constexpr const char* forceColour = "#d95f0e";
constexpr const char* normalColour = "#9a6b3c";
constexpr const char* textColour = "#5b6778";

/// Chords along a pad's surface, as the canvas draws it.
constexpr int padSegments = 24;

std::string number(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.4f", v); // 0.1 um: finer than any drawn or printed detail
    std::string s = b;
    while (s.size() > 1 && s.back() == '0') {
        s.pop_back();
    }
    if (s.back() == '.') {
        s.pop_back();
    }
    return s == "-0" ? "0" : s;
}

std::string escaped(const std::string& text)
{
    std::string out;
    for (char c : text) {
        if (c == '&') {
            out += "&amp;";
        } else if (c == '<') {
            out += "&lt;";
        } else if (c == '>') {
            out += "&gt;";
        } else if (c == '"') {
            out += "&quot;";
        } else {
            out += c;
        }
    }
    return out;
}

/// Collects the elements and the extent of the drawing, in mm with y down.
class Drawing {
public:
    Eigen::Vector2d mm(const Eigen::Vector2d& base)
    {
        const Eigen::Vector2d p(1000.0 * base.x(), -1000.0 * base.y());
        low_ = low_.cwiseMin(p);
        high_ = high_.cwiseMax(p);
        return p;
    }

    void polygon(const std::string& id, const std::vector<Eigen::Vector2d>& points, const char* fill,
                 const char* stroke, double width, double fillOpacity = 1.0)
    {
        if (points.size() < 2) {
            return;
        }
        std::string d;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Eigen::Vector2d p = mm(points[i]);
            d += (i == 0 ? "M" : " L") + number(p.x()) + " " + number(p.y());
        }
        body_ += "  <path id=\"" + escaped(id) + "\" d=\"" + d + " Z\" fill=\"" + fill + "\" fill-opacity=\"" +
                 number(fillOpacity) + "\" stroke=\"" + stroke + "\" stroke-width=\"" + number(width) + "\"/>\n";
    }

    void polyline(const std::string& id, const std::vector<Eigen::Vector2d>& points, bool closed, const char* stroke,
                  double width)
    {
        std::string d;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Eigen::Vector2d p = mm(points[i]);
            d += (i == 0 ? "M" : " L") + number(p.x()) + " " + number(p.y());
        }
        body_ += "  <path id=\"" + escaped(id) + "\" d=\"" + d + (closed ? " Z" : "") + "\" fill=\"none\" stroke=\"" +
                 stroke + "\" stroke-width=\"" + number(width) +
                 "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
    }

    void circle(const std::string& id, const Eigen::Vector2d& centre, double radiusMm, const char* fill,
                const char* stroke)
    {
        const Eigen::Vector2d c = mm(centre);
        body_ += "  <circle id=\"" + escaped(id) + "\" cx=\"" + number(c.x()) + "\" cy=\"" + number(c.y()) + "\" r=\"" +
                 number(radiusMm) + "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\" stroke-width=\"0.3\"/>\n";
    }

    void line(const std::string& id, const Eigen::Vector2d& from, const Eigen::Vector2d& toMm, const char* stroke)
    {
        const Eigen::Vector2d a = mm(from);
        low_ = low_.cwiseMin(toMm);
        high_ = high_.cwiseMax(toMm);
        body_ += "  <line id=\"" + escaped(id) + "\" x1=\"" + number(a.x()) + "\" y1=\"" + number(a.y()) + "\" x2=\"" +
                 number(toMm.x()) + "\" y2=\"" + number(toMm.y()) + "\" stroke=\"" + stroke +
                 "\" stroke-width=\"0.35\"/>\n";
    }

    bool empty() const { return low_.x() > high_.x(); }
    const Eigen::Vector2d& low() const { return low_; }
    const Eigen::Vector2d& high() const { return high_; }
    const std::string& body() const { return body_; }

private:
    Eigen::Vector2d low_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d high_ = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
    std::string body_;
};

std::vector<Eigen::Vector2d> placed(const std::vector<Eigen::Vector2d>& points, const Transform2& frame)
{
    std::vector<Eigen::Vector2d> out;
    out.reserve(points.size());
    for (const Eigen::Vector2d& p : points) {
        out.push_back((frame * Eigen::Vector3d(p.x(), p.y(), 1.0)).head<2>());
    }
    return out;
}

void drawContact(Drawing& d, const std::string& id, const Transform2& lf, double normalLengthMm)
{
    const Eigen::Vector2d p = lf.topRightCorner<2, 1>();
    const Eigen::Vector2d n = lf.topLeftCorner<2, 1>();
    // The normal of the link surface, towards the object, drawn normalLengthMm long.
    const Eigen::Vector2d from = d.mm(p);
    d.line(id + ".normal", p, from + normalLengthMm * Eigen::Vector2d(n.x(), -n.y()), normalColour);
    d.circle(id, p, 0.6, forceColour, forceColour);
}

void drawFinger(Drawing& d, const Finger& finger, int fi, double normalLengthMm)
{
    const FingerFrames frames = fingerFrames(finger);
    for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
        const PadSurface pad = transformed(padSurface(finger.baseContacts[k], 0.0), frames.base);
        d.polygon(contactPath(fi, -1, static_cast<int>(k)) + ".pad", pad.bodyOutline(padSegments), linkFill, linkStroke,
                  0.3);
    }
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        const Link& link = finger.joints[j].link;
        const Transform2& frame = frames.joints[j];
        const std::string id = jointPath(fi, static_cast<int>(j));
        d.polygon(id, placed(linkBox(link), frame), linkFill, linkStroke, 0.35);
        for (const LinkPad& pad : linkPads(link)) {
            const std::string padId = pad.segment >= 0 ? id + ".profile[" + std::to_string(pad.segment) + "]"
                                                       : contactPath(fi, static_cast<int>(j), pad.contact) + ".pad";
            d.polygon(padId, transformed(pad.surface, frame).bodyOutline(padSegments), linkFill, linkStroke, 0.3);
        }
    }
    // Joints over the links, as the canvas draws them.
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        d.circle(jointPath(fi, static_cast<int>(j)) + ".joint", frames.joints[j].topRightCorner<2, 1>(), 1.0, jointFill,
                 linkStroke);
    }
    for (std::size_t k = 0; k < finger.baseContacts.size(); ++k) {
        drawContact(d, contactPath(fi, -1, static_cast<int>(k)), frames.baseContacts[k], normalLengthMm);
    }
    for (std::size_t j = 0; j < finger.joints.size(); ++j) {
        for (std::size_t k = 0; k < finger.joints[j].link.contacts.size(); ++k) {
            drawContact(d, contactPath(fi, static_cast<int>(j), static_cast<int>(k)), frames.linkContacts[j][k],
                        normalLengthMm);
        }
    }
}

std::string rounded(double v)
{
    if (std::isinf(v)) {
        return v > 0 ? "inf" : "-inf";
    }
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

std::vector<std::string> legendLines(const Grasp& grasp, const Analysis& a)
{
    std::vector<std::string> lines;
    if (!grasp.name.empty()) {
        lines.push_back(grasp.name);
    }
    lines.push_back(std::string("verdict: ") + verdictName(a.verdict));
    if (a.valid()) {
        lines.push_back("eigenvalues of H^fs: " + rounded(a.eigenvalues(0)) + ", " + rounded(a.eigenvalues(1)) + ", " +
                        rounded(a.eigenvalues(2)) + " (N/m and Nm/rad)");
    }
    return lines;
}

} // namespace

std::string exportSvg(const Grasp& grasp, const Analysis& analysis, const SvgOptions& options)
{
    Drawing d;
    if (grasp.palm && !grasp.palm->points.empty()) {
        std::vector<Eigen::Vector2d> mid = grasp.palm->points;
        const double width = 1000.0 * grasp.palm->thickness;
        d.polyline("palm.edge", mid, grasp.palm->closed, palmStroke, width + 0.5);
        d.polyline("palm", mid, grasp.palm->closed, palmFill, width);
    }
    const ObjectOutline outline(grasp);
    if (!outline.empty()) {
        d.polygon("object", outline.tessellate(tolerances::drawingChord), objectFill, objectStroke, 0.4, 0.14);
    }
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        drawFinger(d, grasp.fingers[i], static_cast<int>(i), options.normalLengthMm);
    }
    if (d.empty()) {
        d.mm(Eigen::Vector2d::Zero());
    }
    // The palm's stroke reaches half its thickness beyond its mid-line.
    const double palmReach = grasp.palm ? 500.0 * grasp.palm->thickness + 0.5 : 0.0;
    Eigen::Vector2d low = d.low() - Eigen::Vector2d::Constant(options.marginMm + palmReach);
    Eigen::Vector2d high = d.high() + Eigen::Vector2d::Constant(options.marginMm + palmReach);
    std::string legend;
    if (options.legend) {
        const std::vector<std::string> lines = legendLines(grasp, analysis);
        const double lineHeight = 5.0;
        double y = high.y() + lineHeight;
        for (const std::string& line : lines) {
            legend += "  <text x=\"" + number(low.x() + options.marginMm) + "\" y=\"" + number(y) +
                      "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"3.5\" fill=\"" + textColour + "\">" +
                      escaped(line) + "</text>\n";
            y += lineHeight;
        }
        high.y() = y;
        // Room for the longest line: DejaVu Sans averages under 0.62 em a character.
        std::size_t longest = 0;
        for (const std::string& line : lines) {
            longest = std::max(longest, line.size());
        }
        high.x() = std::max(high.x(), low.x() + 2.0 * options.marginMm + 0.62 * 3.5 * static_cast<double>(longest));
    }
    const Eigen::Vector2d size = high - low;
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(size.x()) + "mm\" height=\"" +
           number(size.y()) + "mm\" viewBox=\"" + number(low.x()) + " " + number(low.y()) + " " + number(size.x()) +
           " " + number(size.y()) + "\">\n";
    out += "  <title>" + escaped(grasp.name) + "</title>\n";
    out += "  <rect x=\"" + number(low.x()) + "\" y=\"" + number(low.y()) + "\" width=\"" + number(size.x()) +
           "\" height=\"" + number(size.y()) + "\" fill=\"#fbfcfd\"/>\n";
    out += d.body();
    out += legend;
    out += "</svg>\n";
    return out;
}

} // namespace prehensile
