#include "collision/CollisionBodies.h"
#include "collision/LayoutFinding.h"
#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/PlacedContacts.h"
#include "model/EnumNames.h"
#include "model/Validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace prehensile {

namespace {

using collision::Body;
using collision::BoxUnits;

std::string mm(double metres)
{
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.3f mm", metres * 1000.0);
    return buffer;
}

std::string degrees(double radians)
{
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.2f deg", radians * 180.0 / std::numbers::pi);
    return buffer;
}

std::string perMetre(double kappa)
{
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.6g 1/m", kappa);
    return buffer;
}

LayoutPart contactPart(const ContactRef& r)
{
    return {LayoutPart::Kind::Contact, r.finger, r.joint, r.contact};
}

const LayoutPart objectPart{LayoutPart::Kind::Object, -1, -1, -1};

/// Links next to each other in one finger share a joint and may overlap there; the palm discs
/// are one body. The palm disc of a finger counts as its link -1.
bool adjacent(const LayoutPart& a, const LayoutPart& b)
{
    if (a.kind == LayoutPart::Kind::Palm && b.kind == LayoutPart::Kind::Palm) {
        return true;
    }
    // The palm plate and a first link meet at its mount: checked past the mount only
    // (collision::firstLinkPastMount).
    if ((a.kind == LayoutPart::Kind::Palm && a.finger < 0 && b.kind == LayoutPart::Kind::Link && b.joint == 0) ||
        (b.kind == LayoutPart::Kind::Palm && b.finger < 0 && a.kind == LayoutPart::Kind::Link && a.joint == 0)) {
        return true;
    }
    return a.finger == b.finger && std::abs(a.joint - b.joint) <= 1;
}

std::string bodyName(const LayoutPart& p)
{
    if (p.kind == LayoutPart::Kind::Palm) {
        return p.finger < 0 ? std::string("palm") : "palm at " + partPath(p) + ".base";
    }
    return partPath(p);
}

/// A link is its box and its pads, several bodies of one part: one finding per pair of parts,
/// the deepest.
void keepDeepest(std::vector<LayoutFinding>& out, LayoutFinding finding)
{
    for (LayoutFinding& f : out) {
        if (f.kind == finding.kind && f.parts == finding.parts) {
            if (finding.value > f.value) {
                f = std::move(finding);
            }
            return;
        }
    }
    out.push_back(std::move(finding));
}

/// With a palm plate: each first link past its mount stays out of the plate, and each finger
/// base sits on it.
void checkMounts(const Grasp& grasp, const std::vector<Body>& bodies, const BoxUnits& units,
                 const LayoutCheckOptions& options, std::vector<LayoutFinding>& out)
{
    const Palm& palm = *grasp.palm;
    for (std::size_t f = 0; f < grasp.fingers.size(); ++f) {
        const int fi = static_cast<int>(f);
        const Finger& finger = grasp.fingers[f];
        if (finger.joints.empty()) {
            continue;
        }
        if (const std::optional<Body> past = collision::firstLinkPastMount(grasp, fi, units)) {
            for (const Body& body : bodies) {
                if (body.part.kind != LayoutPart::Kind::Palm) {
                    continue;
                }
                const auto o = collision::overlap(*past, body, units);
                if (o && o->depth > options.linkOverlapTolerance) {
                    keepDeepest(out, {FindingSeverity::Error,
                                      FindingKind::LinkLinkOverlap,
                                      {past->part, body.part},
                                      o->place,
                                      o->depth,
                                      partPath(past->part) + " and palm: overlap by " + mm(o->depth) +
                                          " past the link's mount (its first " +
                                          mm(collision::mountLength(palm, finger.joints.front().link)) +
                                          "; tolerance " + mm(options.linkOverlapTolerance) + ")"});
                }
            }
        }
        const Eigen::Vector2d base(finger.base.x, finger.base.y);
        const double off = distanceToPalm(palm, base);
        if (off > PalmLimits::mountTolerance) {
            const std::string name = finger.name.empty() ? fingerPath(fi) : fingerPath(fi) + " (" + finger.name + ")";
            out.push_back({FindingSeverity::Warning,
                           FindingKind::BaseOffPalm,
                           {{LayoutPart::Kind::Palm, fi, -1, -1}, {LayoutPart::Kind::Palm, -1, -1, -1}},
                           base,
                           off,
                           name + ": its base is " + mm(off) + " off the palm (tolerance " +
                               mm(PalmLimits::mountTolerance) + ")"});
        }
    }
}

void checkBodies(const Grasp& grasp, const ObjectOutline& outline, const LayoutCheckOptions& options,
                 std::vector<LayoutFinding>& out)
{
    BoxUnits units;
    units.origin = Eigen::Vector2d(grasp.objectPose.x, grasp.objectPose.y);
    const std::vector<Body> bodies = collision::layoutBodies(grasp, units);
    if (!outline.empty()) {
        const collision::ObjectBody object = collision::objectBody(outline, options.chordTolerance, units);
        for (const Body& body : bodies) {
            const auto o = collision::overlap(body, object, units);
            if (o && o->depth > options.penetrationTolerance) {
                keepDeepest(out, {FindingSeverity::Error,
                                  FindingKind::LinkObjectPenetration,
                                  {body.part, objectPart},
                                  o->place,
                                  o->depth,
                                  bodyName(body.part) + ": goes " + mm(o->depth) + " into the object (tolerance " +
                                      mm(options.penetrationTolerance) + ")"});
            }
        }
    }
    for (std::size_t a = 0; a < bodies.size(); ++a) {
        for (std::size_t b = a + 1; b < bodies.size(); ++b) {
            if (adjacent(bodies[a].part, bodies[b].part)) {
                continue;
            }
            const auto o = collision::overlap(bodies[a], bodies[b], units);
            if (o && o->depth > options.linkOverlapTolerance) {
                keepDeepest(out, {FindingSeverity::Error,
                                  FindingKind::LinkLinkOverlap,
                                  {bodies[a].part, bodies[b].part},
                                  o->place,
                                  o->depth,
                                  bodyName(bodies[a].part) + " and " + bodyName(bodies[b].part) + ": overlap by " +
                                      mm(o->depth) + " (tolerance " + mm(options.linkOverlapTolerance) + ")"});
            }
        }
    }
    if (grasp.palm) {
        checkMounts(grasp, bodies, units, options, out);
    }
}

void checkContacts(const Grasp& grasp, const ObjectOutline& outline, const LayoutCheckOptions& options,
                   std::vector<LayoutFinding>& out)
{
    for (const PlacedContact& pc : placedContacts(grasp)) {
        const Contact& c = *pc.contact;
        const std::string path = contactPath(pc.ref.finger, pc.ref.joint, pc.ref.contact);
        const LayoutPart part = contactPart(pc.ref);
        const Eigen::Vector2d p = pc.point();
        OutlinePoint nearest;
        if (!outline.empty()) {
            nearest = outline.closestPoint(p);
        }
        const bool follows = c.kappaObjectFromOutline && !outline.empty();
        const double kappaObject = follows ? nearest.curvature : c.kappaObject;
        const double sum = kappaObject + c.kappaFinger;
        if (!(sum > 0.0)) {
            out.push_back({FindingSeverity::Error,
                           FindingKind::CurvatureSum,
                           {part},
                           p,
                           sum,
                           path + ": kappa_o + kappa_f must be > 0, got " + perMetre(kappaObject) + " + " +
                               perMetre(c.kappaFinger) + " = " + perMetre(sum) +
                               (follows ? " (kappa_o from the outline)" : "")});
        }
        if (outline.empty()) {
            continue;
        }
        const double gap = nearest.signedDistance;
        if (std::abs(gap) > options.gapTolerance) {
            out.push_back({FindingSeverity::Error,
                           FindingKind::ContactGap,
                           {part, objectPart},
                           p,
                           gap,
                           path + ": the contact point is " + mm(std::abs(gap)) + (gap > 0.0 ? " outside" : " inside") +
                               " the object outline (tolerance " + mm(options.gapTolerance) + ")"});
        }
        const Eigen::Vector2d nf = pc.normal();
        const Eigen::Vector2d opposite = -nearest.normal;
        const double angle = std::atan2(std::abs(nf.x() * opposite.y() - nf.y() * opposite.x()), nf.dot(opposite));
        if (angle > options.normalTolerance) {
            out.push_back({FindingSeverity::Error,
                           FindingKind::NormalMismatch,
                           {part, objectPart},
                           p,
                           angle,
                           path + ": the finger normal is " + degrees(angle) +
                               " off the opposite of the outline normal (tolerance " +
                               degrees(options.normalTolerance) + ")"});
        }
        if (!follows) {
            const double difference = c.kappaObject - nearest.curvature;
            const double allowed =
                options.curvatureRelativeTolerance * std::max(std::abs(c.kappaObject), std::abs(nearest.curvature)) +
                options.curvatureAbsoluteTolerance;
            if (std::abs(difference) > allowed) {
                out.push_back({FindingSeverity::Warning,
                               FindingKind::CurvatureMismatch,
                               {part, objectPart},
                               p,
                               difference,
                               path + ": kappa_o is " + perMetre(c.kappaObject) +
                                   " but the outline's curvature there is " + perMetre(nearest.curvature)});
            }
        }
    }
}

/// Where a link carries its surface (docs/layout-checks.md, "Beyond the link's ends"): a link of
/// length 0 carries no contact and no profile segment, and each pad of its layout shape (a profile
/// segment, or a pinned contact's pad) meets the link along its axis: the pad's body, projected on
/// the link axis, overlaps [0, length]. A fingertip pad whose arc reaches back over the end of the
/// box stands on it; one wholly past the end (or behind the joint) stands on nothing.
void checkLinkEnds(const Grasp& grasp, std::vector<LayoutFinding>& out)
{
    constexpr int bodySegments = 8; // chords of a pad's surface; its ends are exact
    for (std::size_t f = 0; f < grasp.fingers.size(); ++f) {
        const Finger& finger = grasp.fingers[f];
        const FingerFrames frames = fingerFrames(finger);
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            const Link& link = finger.joints[j].link;
            const int fi = static_cast<int>(f);
            const int ji = static_cast<int>(j);
            const LayoutPart linkPart{LayoutPart::Kind::Link, fi, ji, -1};
            const Eigen::Vector2d joint = frames.joints[j].topRightCorner<2, 1>();
            if (link.length == 0.0 && (!link.contacts.empty() || !link.profile.empty())) {
                const auto count = [](std::size_t n, const char* one, const char* many) {
                    return std::to_string(n) + " " + (n == 1 ? one : many);
                };
                out.push_back({FindingSeverity::Error,
                               FindingKind::BeyondLinkEnds,
                               {linkPart},
                               joint,
                               0.0,
                               jointPath(fi, ji) + ": a link of length 0 carries " +
                                   count(link.contacts.size(), "contact", "contacts") + " and " +
                                   count(link.profile.size(), "profile segment", "profile segments") +
                                   ": there is no link for them to lie on (give it a length, or move them to a "
                                   "link that has one)"});
                continue;
            }
            for (const LinkPad& pad : linkPads(link)) {
                double lo = std::numeric_limits<double>::infinity();
                double hi = -lo;
                for (const Eigen::Vector2d& p : pad.surface.bodyOutline(bodySegments)) {
                    lo = std::min(lo, p.x());
                    hi = std::max(hi, p.x());
                }
                if (hi >= 0.0 && lo <= link.length) {
                    continue;
                }
                const double beyond = lo > link.length ? lo - link.length : -hi;
                const std::string what = pad.segment >= 0
                                             ? jointPath(fi, ji) + ".profile[" + std::to_string(pad.segment) + "]"
                                             : contactPath(fi, ji, pad.contact);
                const LayoutPart part =
                    pad.segment >= 0 ? linkPart : LayoutPart{LayoutPart::Kind::Contact, fi, ji, pad.contact};
                const Transform2& frame = frames.joints[j];
                const Eigen::Vector2d place =
                    frame.topLeftCorner<2, 2>() * pad.surface.point + frame.topRightCorner<2, 1>();
                out.push_back({FindingSeverity::Error,
                               FindingKind::BeyondLinkEnds,
                               {part},
                               place,
                               beyond,
                               what + (pad.segment >= 0 ? ": the profile segment" : ": the contact's pad") + " lies " +
                                   mm(beyond) + (lo > link.length ? " past the end of its link" : " behind its joint") +
                                   " (the link is " + mm(link.length) + " long): it stands on nothing"});
            }
        }
    }
}

/// A joint whose q0 lies outside [q_min, q_max]: the drawn posture is one the hand cannot take.
void checkJointLimits(const Grasp& grasp, std::vector<LayoutFinding>& out)
{
    for (std::size_t f = 0; f < grasp.fingers.size(); ++f) {
        const Finger& finger = grasp.fingers[f];
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            const Joint& joint = finger.joints[j];
            const bool below = joint.initialValue < joint.minValue;
            if (!below && !(joint.initialValue > joint.maxValue)) {
                continue;
            }
            const bool revolute = joint.type == JointType::Revolute;
            const auto shown = [revolute](double q) { return revolute ? degrees(q) : mm(q); };
            const double limit = below ? joint.minValue : joint.maxValue;
            const LayoutPart part{LayoutPart::Kind::Link, static_cast<int>(f), static_cast<int>(j), -1};
            LayoutFinding finding{FindingSeverity::Error,
                                  FindingKind::JointOutsideLimits,
                                  {part},
                                  fingerFrames(finger).joints[j].topRightCorner<2, 1>(),
                                  std::abs(joint.initialValue - limit),
                                  partPath(part) + ": q0 = " + shown(joint.initialValue) + " is " +
                                      shown(std::abs(joint.initialValue - limit)) + (below ? " below" : " above") +
                                      " its " + (below ? "lower limit q_min = " : "upper limit q_max = ") +
                                      shown(limit)};
            finding.unit = revolute ? "rad" : "m";
            out.push_back(std::move(finding));
        }
    }
}

/// A bound on how far any part of the layout lies from the base origin, in m: poses, link
/// lengths and thicknesses, prismatic slides, contact positions and the outline's size, summed.
double layoutExtentBound(const Grasp& grasp)
{
    const auto poseReach = [](const Pose2& p) { return std::abs(p.x) + std::abs(p.y); };
    const ObjectShape& shape = grasp.objectShape;
    double outlineSize =
        std::abs(shape.radius) + std::abs(shape.semiAxisX) + std::abs(shape.semiAxisY) + std::abs(shape.length);
    for (const Eigen::Vector2d& v : shape.vertices) {
        outlineSize = std::max(outlineSize, std::abs(shape.radius) + v.cwiseAbs().sum());
    }
    double extent = poseReach(grasp.objectPose) + poseReach(shape.placement) + outlineSize;
    const auto contactReach = [](const std::vector<Contact>& contacts) {
        double reach = 0.0;
        for (const Contact& c : contacts) {
            reach = std::max(reach, std::abs(c.position) + std::abs(c.surfaceOffset));
        }
        return reach;
    };
    for (const Finger& f : grasp.fingers) {
        double reach = poseReach(f.base) + contactReach(f.baseContacts);
        for (const Joint& j : f.joints) {
            double segmentReach = 0.0;
            for (const ProfileSegment& s : j.link.profile) {
                segmentReach =
                    std::max(segmentReach, std::abs(s.position) + std::abs(s.surfaceOffset) + std::abs(s.halfLength));
            }
            reach += std::abs(j.link.length) + std::abs(j.link.thickness) +
                     std::max(contactReach(j.link.contacts), segmentReach) +
                     (j.type == JointType::Prismatic ? std::abs(j.initialValue) : 0.0);
        }
        extent = std::max(extent, reach);
    }
    if (grasp.palm) {
        for (const Eigen::Vector2d& p : grasp.palm->points) {
            extent = std::max(extent, std::abs(p.x()) + std::abs(p.y()) + std::abs(grasp.palm->thickness));
        }
    }
    return extent;
}

} // namespace

std::vector<LayoutFinding> checkLayout(const Grasp& grasp, const LayoutCheckOptions& options)
{
    std::vector<LayoutFinding> out;
    // The collision geometry is single precision in mm: past this size it cannot resolve the
    // tolerances (and past 3e35 m it would not even hold the numbers), so nothing is checked.
    if (const double extent = layoutExtentBound(grasp); !(extent <= maxCheckedLayoutExtent)) {
        // A warning, not information: nothing about the layout is known, and `check` fails.
        out.push_back({FindingSeverity::Warning,
                       FindingKind::ChecksSkipped,
                       {objectPart},
                       Eigen::Vector2d::Zero(),
                       extent,
                       "layout: the parts reach up to " + formatNumber(extent) + " m from the base, more than the " +
                           formatNumber(maxCheckedLayoutExtent) +
                           " m the layout checks can resolve, so none of them ran (lengths are in metres: is a "
                           "length in mm written as m?)"});
        return out;
    }
    const ObjectOutline outline(grasp);
    if (outline.empty()) {
        out.push_back({FindingSeverity::Info,
                       FindingKind::ChecksSkipped,
                       {objectPart},
                       Eigen::Vector2d(grasp.objectPose.x, grasp.objectPose.y),
                       0.0,
                       "object: no outline, so link-object penetration, contact gap, normal and outline "
                       "curvature checks are skipped"});
    }
    checkJointLimits(grasp, out);
    checkBodies(grasp, outline, options, out);
    checkContacts(grasp, outline, options, out);
    checkLinkEnds(grasp, out);
    std::stable_sort(out.begin(), out.end(), [](const LayoutFinding& a, const LayoutFinding& b) {
        return static_cast<int>(a.severity) < static_cast<int>(b.severity);
    });
    return out;
}

bool checksIncomplete(const std::vector<LayoutFinding>& findings)
{
    return std::any_of(findings.begin(), findings.end(), [](const LayoutFinding& f) {
        return f.kind == FindingKind::ChecksSkipped && f.severity != FindingSeverity::Info;
    });
}

LayoutSummary summarizeLayout(const std::vector<LayoutFinding>& findings)
{
    LayoutSummary s;
    for (const LayoutFinding& f : findings) {
        switch (f.severity) {
        case FindingSeverity::Error:
            ++s.errors;
            break;
        case FindingSeverity::Warning:
            ++s.warnings;
            break;
        case FindingSeverity::Info:
            ++s.info;
            break;
        }
        if (f.kind == FindingKind::ChecksSkipped && f.severity == FindingSeverity::Info) {
            s.hasOutline = false;
        }
    }
    s.incomplete = checksIncomplete(findings);
    return s;
}

bool hasErrors(const std::vector<LayoutFinding>& findings)
{
    return std::any_of(findings.begin(), findings.end(),
                       [](const LayoutFinding& f) { return f.severity == FindingSeverity::Error; });
}

const char* severityName(FindingSeverity severity)
{
    static constexpr EnumName<FindingSeverity> names[] = {
        {FindingSeverity::Error, "error"}, {FindingSeverity::Warning, "warning"}, {FindingSeverity::Info, "info"}};
    return nameOf(names, severity, "info");
}

const char* findingKindName(FindingKind kind)
{
    static constexpr EnumName<FindingKind> names[] = {{FindingKind::LinkObjectPenetration, "link-object-penetration"},
                                                      {FindingKind::LinkLinkOverlap, "link-link-overlap"},
                                                      {FindingKind::ContactGap, "contact-gap"},
                                                      {FindingKind::NormalMismatch, "normal-mismatch"},
                                                      {FindingKind::CurvatureSum, "curvature-sum"},
                                                      {FindingKind::CurvatureMismatch, "curvature-mismatch"},
                                                      {FindingKind::JointOutsideLimits, "joint-limit"},
                                                      {FindingKind::BaseOffPalm, "base-off-palm"},
                                                      {FindingKind::ChecksSkipped, "checks-skipped"},
                                                      {FindingKind::BeyondLinkEnds, "beyond-link-ends"}};
    return nameOf(names, kind, "checks-skipped");
}

const char* partKindName(LayoutPart::Kind kind)
{
    static constexpr EnumName<LayoutPart::Kind> names[] = {{LayoutPart::Kind::Object, "object"},
                                                           {LayoutPart::Kind::Palm, "palm"},
                                                           {LayoutPart::Kind::Link, "link"},
                                                           {LayoutPart::Kind::Contact, "contact"}};
    return nameOf(names, kind, "object");
}

std::string partPath(const LayoutPart& part)
{
    switch (part.kind) {
    case LayoutPart::Kind::Object:
        return "object";
    case LayoutPart::Kind::Palm:
        return part.finger < 0 ? std::string("palm") : fingerPath(part.finger);
    case LayoutPart::Kind::Link:
        return jointPath(part.finger, part.joint);
    case LayoutPart::Kind::Contact:
        return contactPath(part.finger, part.joint, part.contact);
    }
    return "object";
}

} // namespace prehensile
