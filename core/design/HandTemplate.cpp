// Building hands from templates: the palm frame, the fingers on it, the object. The search over
// placements and the diagnosis are in HandTemplateSearch.cpp.
#include "design/HandTemplate.h"

#include "model/EnumNames.h"
#include "model/Validation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace prehensile {

namespace {

constexpr double pi = std::numbers::pi;
/// A link's default length, in the object's bounding radius.
constexpr double defaultLinkLengthFactor = 0.85;

/// Radius of a disc about the object's centre that holds it, m.
double boundingRadius(const TemplateObject& o)
{
    switch (o.kind) {
    case TemplateObjectKind::Disc:
        return o.a;
    case TemplateObjectKind::Ellipse:
        return std::max(o.a, o.b);
    case TemplateObjectKind::Stadium:
        return o.a + 0.5 * o.b;
    case TemplateObjectKind::RoundedSquare:
        return 0.5 * o.a * std::numbers::sqrt2;
    }
    return o.a;
}

ObjectShape objectShape(const TemplateObject& o, double rotation)
{
    ObjectShape s;
    s.placement.theta = rotation;
    switch (o.kind) {
    case TemplateObjectKind::Disc:
        s.kind = OutlineKind::Circle;
        s.radius = o.a;
        break;
    case TemplateObjectKind::Ellipse:
        s.kind = OutlineKind::Ellipse;
        s.semiAxisX = o.a;
        s.semiAxisY = o.b;
        break;
    case TemplateObjectKind::Stadium:
        s.kind = OutlineKind::Stadium;
        s.radius = o.a;
        s.length = o.b;
        break;
    case TemplateObjectKind::RoundedSquare: {
        s.kind = OutlineKind::RoundedPolygon;
        s.radius = o.b;
        const double h = 0.5 * o.a;
        s.vertices = {{h, -h}, {h, h}, {-h, h}, {-h, -h}};
        break;
    }
    }
    return s;
}

int fingerCount(const HandTemplateSpec& spec)
{
    return spec.hand == HandTemplateKind::ParallelGripper ? 2 : spec.fingers;
}

int phalangeCount(const HandTemplateSpec& spec)
{
    return spec.hand == HandTemplateKind::ParallelGripper ? 1 : spec.phalanges;
}

double linkLength(const HandTemplateSpec& spec, int k)
{
    if (!spec.linkLengths.empty()) {
        return spec
            .linkLengths[static_cast<std::size_t>(std::min<int>(k, static_cast<int>(spec.linkLengths.size()) - 1))];
    }
    return defaultLinkLengthFactor * boundingRadius(spec.object);
}

/// Direction of finger i's base seen from the object's centre: the first at the top, the others
/// spaced evenly counter-clockwise.
double fingerAngle(int i, int n)
{
    return 0.5 * pi + 2.0 * pi * i / n;
}

/// The palm: a closed regular polygon round the object whose inner faces carry the finger bases
/// at their middles (at least 6 sides, a multiple of the finger count).
Palm framePalm(int fingers, double baseDistance, double thickness)
{
    const int perFinger = (6 + fingers - 1) / fingers;
    const int sides = fingers * perFinger;
    const double apothem = baseDistance + 0.5 * thickness; // of the mid-line
    const double corner = apothem / std::cos(pi / sides);
    Palm palm;
    palm.closed = true;
    palm.thickness = thickness;
    for (int k = 0; k < sides; ++k) {
        const double angle = fingerAngle(0, fingers) + pi / sides + 2.0 * pi * k / sides;
        palm.points.emplace_back(corner * std::cos(angle), corner * std::sin(angle));
    }
    return palm;
}

/// Two fingers that pinch from below: a V palm whose two arms carry the bases at their middles,
/// each arm square to its finger's line to the object's centre.
Palm pinchPalm(double baseDistance, double spread, double thickness, double armBeyond)
{
    const double mid = baseDistance + 0.5 * thickness;
    const Eigen::Vector2d along(-std::sin(spread), std::cos(spread)); // up the left arm
    const Eigen::Vector2d left = mid * Eigen::Vector2d(-std::cos(spread), -std::sin(spread));
    Palm palm;
    palm.thickness = thickness;
    palm.points = {left + armBeyond * along,
                   {0.0, -mid / std::sin(spread)},
                   {-(left + armBeyond * along).x(), (left + armBeyond * along).y()}};
    return palm;
}

bool pinches(const HandTemplateSpec& spec)
{
    return spec.hand == HandTemplateKind::Fingers && spec.fingers == 2;
}

} // namespace

const char* templateObjectName(TemplateObjectKind kind)
{
    static constexpr EnumName<TemplateObjectKind> names[] = {{TemplateObjectKind::Disc, "disc"},
                                                             {TemplateObjectKind::Ellipse, "ellipse"},
                                                             {TemplateObjectKind::Stadium, "stadium"},
                                                             {TemplateObjectKind::RoundedSquare, "rounded-square"}};
    return nameOf(names, kind, "disc");
}

std::optional<TemplateObjectKind> templateObjectFromName(std::string_view name)
{
    for (TemplateObjectKind k : {TemplateObjectKind::Disc, TemplateObjectKind::Ellipse, TemplateObjectKind::Stadium,
                                 TemplateObjectKind::RoundedSquare}) {
        if (name == templateObjectName(k)) {
            return k;
        }
    }
    return std::nullopt;
}

const char* handTemplateName(HandTemplateKind kind)
{
    return kind == HandTemplateKind::ParallelGripper ? "parallel-gripper" : "fingers";
}

std::optional<HandTemplateKind> handTemplateFromName(std::string_view name)
{
    if (name == "parallel-gripper") {
        return HandTemplateKind::ParallelGripper;
    }
    if (name == "fingers") {
        return HandTemplateKind::Fingers;
    }
    return std::nullopt;
}

std::optional<std::vector<double>> parseNumberList(std::string_view text)
{
    std::vector<double> values;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string word(text.substr(start, comma - start));
        // strtod on the whole word; hexadecimal refused, as everywhere a value is typed.
        if (word.empty() || word.find_first_of("xXpP") != std::string::npos) {
            return std::nullopt;
        }
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (end != word.c_str() + word.size() || !std::isfinite(v)) {
            return std::nullopt;
        }
        values.push_back(v);
        start = comma + 1;
    }
    return values;
}

std::optional<TemplateObject> parseTemplateObject(std::string_view text, std::string& error)
{
    const std::size_t colon = text.find(':');
    const std::optional<TemplateObjectKind> kind =
        colon == std::string_view::npos ? std::nullopt : templateObjectFromName(text.substr(0, colon));
    if (!kind) {
        error = "expected disc:R, ellipse:A,B, stadium:R,L or rounded-square:S,R (sizes in m), got \"" +
                std::string(text) + "\"";
        return std::nullopt;
    }
    const std::optional<std::vector<double>> sizes = parseNumberList(text.substr(colon + 1));
    const std::size_t wanted = *kind == TemplateObjectKind::Disc ? 1 : 2;
    if (!sizes || sizes->size() != wanted) {
        error = "expected " + std::string(wanted == 1 ? "1 size" : "2 sizes, comma-separated,") + " in m after \"" +
                templateObjectName(*kind) + ":\", got \"" + std::string(text) + "\"";
        return std::nullopt;
    }
    TemplateObject o;
    o.kind = *kind;
    o.a = (*sizes)[0];
    o.b = wanted == 2 ? (*sizes)[1] : 0.0;
    return o;
}

std::vector<std::string> validateHandTemplate(const HandTemplateSpec& spec)
{
    std::vector<std::string> out;
    const auto positive = [&out](const std::string& field, double v, const char* unit) {
        if (!(v > 0.0) || !std::isfinite(v)) {
            out.push_back(field + ": expected a number > 0 " + unit + ", got " + formatNumber(v));
        }
    };
    if (spec.hand == HandTemplateKind::Fingers && (spec.fingers < 2 || spec.fingers > maxTemplateFingers)) {
        out.push_back("fingers: expected 2 to " + std::to_string(maxTemplateFingers) + ", got " +
                      std::to_string(spec.fingers));
    }
    if (spec.hand == HandTemplateKind::Fingers && (spec.phalanges < 1 || spec.phalanges > GraspLimits::maxJoints)) {
        out.push_back("phalanges: expected 1 to " + std::to_string(GraspLimits::maxJoints) + ", got " +
                      std::to_string(spec.phalanges));
    }
    if (spec.linkLengths.size() > static_cast<std::size_t>(GraspLimits::maxJoints)) {
        out.push_back("link lengths: at most " + std::to_string(GraspLimits::maxJoints) + ", got " +
                      std::to_string(spec.linkLengths.size()));
    }
    for (std::size_t k = 0; k < spec.linkLengths.size(); ++k) {
        positive("link length " + std::to_string(k + 1), spec.linkLengths[k], "m");
    }
    positive("link thickness", spec.linkThickness, "m");
    positive("palm thickness", spec.palmThickness, "m");
    if (spec.padBulge &&
        (!(*spec.padBulge >= 0.0) || !std::isfinite(*spec.padBulge) || *spec.padBulge > spec.linkThickness)) {
        out.push_back("pad bulge: expected 0 (flat phalanges) to the link thickness " +
                      formatNumber(spec.linkThickness) + " m, got " + formatNumber(*spec.padBulge) + " m");
    }
    if (spec.palmWidth != 0.0) {
        positive("palm width", spec.palmWidth, "m");
    }
    const TemplateObject& o = spec.object;
    const std::string name = templateObjectName(o.kind);
    switch (o.kind) {
    case TemplateObjectKind::Disc:
        positive(name + " radius", o.a, "m");
        break;
    case TemplateObjectKind::Ellipse:
        positive(name + " semi-axis A", o.a, "m");
        positive(name + " semi-axis B", o.b, "m");
        break;
    case TemplateObjectKind::Stadium:
        positive(name + " end radius", o.a, "m");
        positive(name + " straight length", o.b, "m");
        break;
    case TemplateObjectKind::RoundedSquare:
        positive(name + " side", o.a, "m");
        if (!(o.b >= 0.0) || !(o.b < 0.5 * o.a)) {
            out.push_back(name + " fillet radius: expected 0 up to half the side (" + formatNumber(0.5 * o.a) +
                          " m), got " + formatNumber(o.b));
        }
        break;
    }
    if (!(spec.friction >= 0.0) || !std::isfinite(spec.friction)) {
        out.push_back("friction: expected a number >= 0, got " + formatNumber(spec.friction));
    }
    positive("squeeze", spec.squeeze, "N");
    positive("joint stiffness", spec.jointStiffness, "Nm/rad");
    if (spec.palmWidth > 0.0 && 0.5 * spec.palmWidth <= boundingRadius(o)) {
        out.push_back("palm width: " + formatNumber(spec.palmWidth) + " m leaves no room for the " + name +
                      ", which needs more than " + formatNumber(2.0 * boundingRadius(o)) + " m");
    }
    return out;
}

std::vector<TemplatePlacement> templatePlacements(const HandTemplateSpec& spec)
{
    const double rho = boundingRadius(spec.object);
    const double t = spec.linkThickness;
    std::vector<double> distances;
    if (spec.palmWidth > 0.0) {
        distances.push_back(0.5 * spec.palmWidth);
    } else if (spec.hand == HandTemplateKind::ParallelGripper) {
        for (double gap : {0.3, 0.15, 0.6}) {
            distances.push_back(rho + linkLength(spec, 0) + gap * rho);
        }
    } else {
        // The first link's side touches the bounding disc at this fraction of its length.
        // Past 1, the first link cannot touch and the next one does: the frame stands clear of
        // the wrapped fingers.
        for (double reach : {0.8, 1.1, 1.4, 0.6}) {
            distances.push_back(std::hypot(reach * linkLength(spec, 0), rho + 0.5 * t));
        }
    }
    std::vector<double> rotations{0.0};
    switch (spec.object.kind) {
    case TemplateObjectKind::Disc:
        break;
    case TemplateObjectKind::Ellipse:
    case TemplateObjectKind::Stadium:
    case TemplateObjectKind::RoundedSquare:
        // Turns of the object in steps of 7.5 deg from -45 to 45 deg, nearest 0 first, and a
        // quarter turn: the contacts land on both sides of where the normals meet.
        for (int k = 1; k <= 6; ++k) {
            rotations.push_back(k * pi / 24.0);
            rotations.push_back(-k * pi / 24.0);
        }
        rotations.push_back(0.5 * pi);
        break;
    }
    const std::array<double, 3> openings{20.0 * pi / 180.0, 10.0 * pi / 180.0, 35.0 * pi / 180.0};
    std::vector<TemplatePlacement> out;
    const std::vector<double> spreads =
        pinches(spec) ? std::vector<double>{50.0 * pi / 180.0, 35.0 * pi / 180.0, 65.0 * pi / 180.0}
                      : std::vector<double>{0.0};
    // Curled fingers sweep less room: for hands whose fingers would sweep into each other.
    const std::vector<double> curls = spec.hand == HandTemplateKind::Fingers && spec.phalanges > 1
                                          ? std::vector<double>{0.0, 25.0 * pi / 180.0}
                                          : std::vector<double>{0.0};
    for (double curl : curls) {
        for (double spread : spreads) {
            for (double rotation : rotations) {
                for (double d : distances) {
                    for (double opening : openings) {
                        out.push_back({d, opening, rotation, spread, curl});
                        if (spec.hand == HandTemplateKind::ParallelGripper) {
                            break; // a jaw's opening is its distance
                        }
                    }
                }
            }
        }
    }
    return out;
}

double padBulgeOf(const HandTemplateSpec& spec)
{
    if (spec.padBulge) {
        return *spec.padBulge;
    }
    const TemplateObjectKind k = spec.object.kind;
    return k == TemplateObjectKind::Stadium || k == TemplateObjectKind::RoundedSquare ? defaultPadBulge : 0.0;
}

ProfileSegment templatePad(const Link& link, Side side, double bulge)
{
    // A circular arc through the two ends of a chord of 90 % of the link, on the box face, and
    // through the point `bulge` out of the face in the middle.
    const double c = 0.45 * link.length;
    const double radius = (c * c + bulge * bulge) / (2.0 * bulge);
    ProfileSegment pad;
    pad.side = side;
    pad.position = 0.5 * link.length;
    pad.surfaceOffset = 0.5 * link.thickness + bulge;
    pad.kappaFinger = 1.0 / radius;
    pad.halfLength = radius * std::asin(std::min(1.0, c / radius));
    return pad;
}

/// The rounded end of a phalanx: a circular arc about a point of the link axis through both corners
/// of the box's end, from the top of the pad (bulge out of the closing face) round the end to the
/// other corner; a phalanx tilted onto a flat face touches there, not at a sharp corner of its box.
/// Seen from the arc's centre it runs from -45 deg to 135 deg of the link axis towards the closing
/// side (its midpoint at 45 deg, a quarter turn to each side, as far as a segment may): past 90 deg
/// it runs under the pad, so that a phalanx tilted tip-down touches the arc, not its end.
ProfileSegment templateTip(const Link& link, Side side, double bulge)
{
    const double h = 0.5 * link.thickness;
    const double radius = h + bulge;
    const double back = std::sqrt(radius * radius - h * h); // the centre's distance behind the end
    const double sign = side == Side::Left ? 1.0 : -1.0;
    const double mid = pi / 4.0;
    ProfileSegment tip;
    tip.side = side;
    tip.position = link.length - back + radius * std::cos(mid);
    tip.surfaceOffset = radius * std::sin(mid);
    tip.normalTilt = -sign * (0.5 * pi - mid); // the normal at `mid` from the link axis
    tip.kappaFinger = 1.0 / radius;
    tip.halfLength = radius * 0.5 * pi;
    return tip;
}

Grasp buildOpenHand(const HandTemplateSpec& spec, const TemplatePlacement& placement)
{
    const int n = fingerCount(spec);
    const int links = phalangeCount(spec);
    const double rho = boundingRadius(spec.object);
    const double d = placement.baseDistance;
    const double bulge = padBulgeOf(spec);
    Grasp g;
    g.name = std::string(spec.hand == HandTemplateKind::ParallelGripper ? "Parallel gripper"
                                                                        : "Hand of " + std::to_string(n) + " fingers") +
             " round a " + templateObjectName(spec.object.kind);
    g.description = "Built from a template: a palm frame round the object, the fingers mounted on it, closed "
                    "onto the object and balanced.";
    g.objectShape = objectShape(spec.object, placement.objectRotation);
    const bool pinch = pinches(spec) && placement.spread > 0.0;
    g.palm = pinch ? pinchPalm(d, placement.spread, spec.palmThickness, linkLength(spec, 0))
                   : framePalm(n, d, spec.palmThickness);
    for (int i = 0; i < n; ++i) {
        // Pinching, the left finger closes clockwise and the right one, its mirror image,
        // counter-clockwise; round a frame every finger closes counter-clockwise.
        const double phi = pinch ? (i == 0 ? pi + placement.spread : -placement.spread) : fingerAngle(i, n);
        const int sense = pinch && i == 0 ? -1 : 1;
        Finger f;
        f.name = "finger " + std::to_string(i + 1);
        f.base = {d * std::cos(phi), d * std::sin(phi), std::remainder(phi + pi, 2.0 * pi)};
        for (int k = 0; k < links; ++k) {
            Joint j;
            j.closingDirection = sense;
            j.link.length = linkLength(spec, k);
            j.link.thickness = spec.linkThickness;
            if (spec.hand == HandTemplateKind::ParallelGripper) {
                j.type = JointType::Prismatic;
                j.stiffness = 1000.0 * spec.jointStiffness;
            } else {
                j.type = JointType::Revolute;
                j.stiffness = spec.jointStiffness;
                if (k == 0) {
                    // Turned clockwise past the line that touches the object's bounding disc.
                    const double touch = std::asin(std::min(0.99, (rho + 0.5 * spec.linkThickness) / d));
                    j.initialValue = -sense * (touch + placement.opening);
                } else {
                    j.initialValue = sense * placement.curl;
                }
                if (bulge > 0.0 && j.link.length > 0.0) {
                    // The face that leads as the joint closes: +y of the link when it closes
                    // counter-clockwise.
                    const Side leading = sense > 0 ? Side::Left : Side::Right;
                    j.link.profile.push_back(templatePad(j.link, leading, bulge));
                    j.link.profile.push_back(templateTip(j.link, leading, bulge));
                }
            }
            f.joints.push_back(j);
        }
        g.fingers.push_back(std::move(f));
    }
    return g;
}

} // namespace prehensile
