#include "geometry/LinkSurface.h"

#include "geometry/Kinematics.h"
#include "model/Tolerances.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace prehensile {

namespace {

/// sin(k s) / k and (1 - cos(k s)) / k, with their limits for small k s.
void arcTerms(double k, double s, double& along, double& drop)
{
    const double phi = k * s;
    if (std::abs(phi) < tolerances::arcSeries) {
        along = s * (1.0 - phi * phi / 6.0);
        drop = 0.5 * phi * s * (1.0 - phi * phi / 12.0);
        return;
    }
    along = std::sin(phi) / k;
    drop = (1.0 - std::cos(phi)) / k;
}

Eigen::Vector2d apply(const Transform2& frame, const Eigen::Vector2d& p)
{
    return frame.topLeftCorner<2, 2>() * p + frame.topRightCorner<2, 1>();
}

/// Root of h on [a, b] with h(a) < 0 < h(b): Illinois false position, to rounding.
double illinois(const std::function<double(double)>& h, double a, double b, double ha, double hb)
{
    int side = 0;
    for (int i = 0; i < 100; ++i) {
        const double c = (a * hb - b * ha) / (hb - ha);
        if (!(c > a && c < b) ||
            b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b))) {
            return std::clamp(c, a, b);
        }
        const double hc = h(c);
        if (hc == 0.0) {
            return c;
        }
        if (hc < 0.0) {
            a = c;
            ha = hc;
            if (side == -1) {
                hb *= 0.5;
            }
            side = -1;
        } else {
            b = c;
            hb = hc;
            if (side == 1) {
                ha *= 0.5;
            }
            side = 1;
        }
    }
    return 0.5 * (a + b);
}

/// Least signed distance along a smooth curve c(s), s in [s0, s1], with unit tangent t(s): the
/// ends and every stationary point of sd(c(s)) (a root of n_o . t going from - to +) among
/// `intervals` equal pieces. One piece suffices when sd is convex along the curve (a straight
/// curve and a convex object).
SurfaceGap minimiseAlong(const std::function<Eigen::Vector2d(double)>& curve,
                         const std::function<Eigen::Vector2d(double)>& tangent, double s0, double s1, int intervals,
                         const ObjectOutline& outline)
{
    auto sample = [&](double s) {
        SurfaceGap g;
        g.s = s;
        g.point = curve(s);
        g.nearest = outline.closestPoint(g.point);
        g.gap = g.nearest.signedDistance;
        return g;
    };
    auto slope = [&](const SurfaceGap& g) { return g.nearest.normal.dot(tangent(g.s)); };
    // Ties (a flat stretch along a flat stretch touches all along) go to the point nearest s = 0,
    // for a pad its contact point: a contact that touches already stays where it is.
    auto better = [](const SurfaceGap& a, const SurfaceGap& b) {
        constexpr double tie = 1e-14; // m
        return a.gap < b.gap - tie || (a.gap <= b.gap + tie && std::abs(a.s) < std::abs(b.s));
    };
    SurfaceGap best = sample(s0);
    if (!(s1 > s0)) {
        return best;
    }
    SurfaceGap previous = best;
    double previousSlope = slope(previous);
    for (int i = 1; i <= intervals; ++i) {
        const double s = i == intervals ? s1 : s0 + (s1 - s0) * i / intervals;
        SurfaceGap next = sample(s);
        const double nextSlope = slope(next);
        if (previousSlope < 0.0 && nextSlope > 0.0) {
            const auto h = [&](double x) { return slope(sample(x)); };
            const SurfaceGap root = sample(illinois(h, previous.s, next.s, previousSlope, nextSlope));
            if (better(root, best)) {
                best = root;
            }
        }
        if (better(next, best)) {
            best = next;
        }
        previous = next;
        previousSlope = nextSlope;
    }
    return best;
}

} // namespace

Eigen::Vector2d PadSurface::pointAt(double s) const
{
    double along = 0.0;
    double drop = 0.0;
    arcTerms(curvature, s, along, drop);
    return point + along * tangent() - drop * normal;
}

Eigen::Vector2d PadSurface::normalAt(double s) const
{
    const double phi = curvature * s;
    return std::cos(phi) * normal + std::sin(phi) * tangent();
}

double PadSurface::sagitta(int segments) const
{
    if (curvature == 0.0 || segments <= 0) {
        return 0.0;
    }
    const double half = 0.5 * std::abs(curvature) * 2.0 * halfWidth / segments;
    return (1.0 - std::cos(half)) / std::abs(curvature);
}

std::vector<Eigen::Vector2d> PadSurface::bodyOutline(int segments) const
{
    segments = std::max(1, segments);
    std::vector<Eigen::Vector2d> surface;
    std::vector<Eigen::Vector2d> roots;
    for (int i = 0; i <= segments; ++i) {
        const Eigen::Vector2d s = pointAt(-halfWidth + 2.0 * halfWidth * i / segments);
        surface.push_back(s);
        roots.push_back(s - std::max(0.0, (s - point).dot(normal) + depth) * normal);
    }
    std::vector<Eigen::Vector2d> out = surface;
    out.push_back(roots.back());
    out.push_back(roots.front());
    return out;
}

std::vector<std::vector<Eigen::Vector2d>> PadSurface::bodyPieces(int segments) const
{
    segments = std::max(1, segments);
    std::vector<std::vector<Eigen::Vector2d>> pieces;
    const std::vector<Eigen::Vector2d> outline = bodyOutline(segments);
    const std::size_t n = static_cast<std::size_t>(segments) + 1;
    bool rootsBehind = true;
    for (std::size_t i = 0; i < n; ++i) {
        rootsBehind = rootsBehind && (outline[i] - point).dot(normal) + depth > 0.0;
    }
    if (curvature >= 0.0 && rootsBehind && outline.size() <= 8) {
        pieces.push_back(outline); // convex: the whole boss is one polygon
        return pieces;
    }
    // Otherwise strips between the surface and the root line, each a convex trapezoid.
    const Eigen::Vector2d rootFirst = outline[n + 1];
    const Eigen::Vector2d rootLast = outline[n];
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double a = static_cast<double>(i) / segments;
        const double b = static_cast<double>(i + 1) / segments;
        const Eigen::Vector2d ra = (1.0 - a) * rootFirst + a * rootLast;
        const Eigen::Vector2d rb = (1.0 - b) * rootFirst + b * rootLast;
        const Eigen::Vector2d sa = outline[i];
        const Eigen::Vector2d sb = outline[i + 1];
        const double height = std::min((sa - ra).norm(), (sb - rb).norm());
        if (height > tolerances::lengthRounding) {
            pieces.push_back({sa, sb, rb, ra});
        }
    }
    return pieces;
}

PadSurface padSurface(const Contact& contact, double linkThickness)
{
    const Transform2 lf = contactFrameOnLink(contact);
    PadSurface pad;
    pad.point = lf.topRightCorner<2, 1>();
    pad.normal = lf.topLeftCorner<2, 1>();
    pad.curvature = contact.kappaFinger;
    pad.halfWidth = 0.5 * std::max(0.0, linkThickness);
    if (contact.kappaFinger != 0.0) {
        pad.halfWidth = std::min(pad.halfWidth, 0.5 * std::numbers::pi / std::abs(contact.kappaFinger));
    }
    pad.depth = std::max(0.0, contact.surfaceOffset);
    return pad;
}

Contact segmentMidpoint(const ProfileSegment& segment)
{
    Contact c;
    c.side = segment.side;
    c.position = segment.position;
    c.surfaceOffset = segment.surfaceOffset;
    c.normalTilt = segment.normalTilt;
    c.kappaFinger = segment.kappaFinger;
    return c;
}

PadSurface segmentSurface(const ProfileSegment& segment)
{
    const Transform2 lf = contactFrameOnLink(segmentMidpoint(segment));
    PadSurface pad;
    pad.point = lf.topRightCorner<2, 1>();
    pad.normal = lf.topLeftCorner<2, 1>();
    pad.curvature = segment.kappaFinger;
    pad.halfWidth = std::max(0.0, segment.halfLength);
    pad.depth = std::max(0.0, segment.surfaceOffset);
    return pad;
}

PadSurface faceSurface(const Link& link, Side side)
{
    const double sign = side == Side::Left ? 1.0 : -1.0;
    const double h = 0.5 * std::max(0.0, link.thickness);
    PadSurface pad;
    pad.point = {0.5 * link.length, sign * h};
    pad.normal = {0.0, sign};
    pad.curvature = 0.0;
    pad.halfWidth = 0.5 * std::max(0.0, link.length);
    pad.depth = h;
    return pad;
}

PadSurface contactSurface(const Link& link, const Contact& contact)
{
    if (contact.on == ContactPlace::BoxFace) {
        return faceSurface(link, contact.side);
    }
    if (contact.on == ContactPlace::Segment && contact.segment >= 0 &&
        static_cast<std::size_t>(contact.segment) < link.profile.size()) {
        return segmentSurface(link.profile[static_cast<std::size_t>(contact.segment)]);
    }
    return padSurface(contact, link.thickness);
}

std::vector<LinkPad> linkPads(const Link& link)
{
    std::vector<LinkPad> pads;
    pads.reserve(link.profile.size() + link.contacts.size());
    for (std::size_t k = 0; k < link.profile.size(); ++k) {
        pads.push_back({segmentSurface(link.profile[k]), static_cast<int>(k), -1});
    }
    for (std::size_t c = 0; c < link.contacts.size(); ++c) {
        if (link.contacts[c].pinned()) {
            pads.push_back({padSurface(link.contacts[c], link.thickness), -1, static_cast<int>(c)});
        }
    }
    return pads;
}

PadSurface transformed(const PadSurface& pad, const Transform2& frame)
{
    PadSurface out = pad;
    out.point = apply(frame, pad.point);
    out.normal = frame.topLeftCorner<2, 2>() * pad.normal;
    return out;
}

std::vector<Eigen::Vector2d> linkBox(const Link& link)
{
    const double h = 0.5 * link.thickness;
    return {{0.0, -h}, {link.length, -h}, {link.length, h}, {0.0, h}};
}

SurfaceGap padGap(const PadSurface& pad, const ObjectOutline& outline)
{
    if (pad.curvature > 0.0) {
        // The arc's points nearest the object: its centre's nearest direction, when on the arc.
        const double r = 1.0 / pad.curvature;
        const Eigen::Vector2d centre = pad.point - r * pad.normal;
        const OutlinePoint q = outline.closestPoint(centre);
        const Eigen::Vector2d towards = -q.normal;
        const double phi = std::atan2(towards.dot(pad.tangent()), towards.dot(pad.normal));
        const double s = phi * r;
        if (std::abs(s) <= pad.halfWidth) {
            SurfaceGap g;
            g.gap = q.signedDistance - r;
            g.s = s;
            g.point = centre + r * towards;
            g.nearest = q;
            g.nearest.signedDistance = g.gap;
            return g;
        }
    }
    const auto curve = [&](double s) { return pad.pointAt(s); };
    const auto tangent = [&](double s) {
        const double phi = pad.curvature * s;
        return Eigen::Vector2d(std::cos(phi) * pad.tangent() - std::sin(phi) * pad.normal);
    };
    // A flat pad on a convex object: sd is convex along it, two halves suffice (the middle one
    // sampled, for ties); otherwise 8 pieces.
    const int intervals = pad.curvature == 0.0 && outline.convex() ? 2 : 8;
    return minimiseAlong(curve, tangent, -pad.halfWidth, pad.halfWidth, intervals, outline);
}

SurfaceGap segmentGap(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const ObjectOutline& outline)
{
    const double length = (b - a).norm();
    const Eigen::Vector2d t = length > 0.0 ? Eigen::Vector2d((b - a) / length) : Eigen::Vector2d::UnitX();
    const auto curve = [&](double s) { return Eigen::Vector2d(a + s * t); };
    const auto tangent = [&](double) { return t; };
    return minimiseAlong(curve, tangent, 0.0, length, outline.convex() ? 1 : 8, outline);
}

LinkGap linkGap(const Link& link, const Transform2& frame, const ObjectOutline& outline)
{
    LinkGap best;
    bool any = false;
    if (link.length > 0.0 && link.thickness > 0.0) {
        const std::vector<Eigen::Vector2d> local = linkBox(link);
        if (outline.convex()) {
            // sd is convex along each edge: its least value is at a corner, or inside an edge
            // whose slope n_o . t changes sign between its corners. The corners are looked up
            // once for the four edges.
            std::array<SurfaceGap, 4> corner;
            for (std::size_t k = 0; k < 4; ++k) {
                corner[k].point = apply(frame, local[k]);
                corner[k].nearest = outline.closestPoint(corner[k].point);
                corner[k].gap = corner[k].nearest.signedDistance;
            }
            for (std::size_t k = 0; k < 4; ++k) {
                const SurfaceGap& a = corner[k];
                const SurfaceGap& b = corner[(k + 1) % 4];
                SurfaceGap g = a;
                const Eigen::Vector2d t = (b.point - a.point).normalized();
                if (a.nearest.normal.dot(t) < 0.0 && b.nearest.normal.dot(t) > 0.0) {
                    g = segmentGap(a.point, b.point, outline);
                }
                if (!any || g.gap < best.gap.gap) {
                    best = {g, -1, -1};
                    any = true;
                }
            }
        } else {
            for (std::size_t k = 0; k < local.size(); ++k) {
                const SurfaceGap g =
                    segmentGap(apply(frame, local[k]), apply(frame, local[(k + 1) % local.size()]), outline);
                if (!any || g.gap < best.gap.gap) {
                    best = {g, -1, -1};
                    any = true;
                }
            }
        }
    }
    for (const LinkPad& pad : linkPads(link)) {
        const SurfaceGap g = padGap(transformed(pad.surface, frame), outline);
        if (!any || g.gap < best.gap.gap) {
            best = {g, pad.contact, pad.segment};
            any = true;
        }
    }
    if (!any) {
        best.gap.gap = std::numeric_limits<double>::infinity();
    }
    return best;
}

} // namespace prehensile
