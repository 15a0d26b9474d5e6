#include "collision/CloseHand.h"

#include "collision/CloseHandExplain.h"
#include "collision/ClosingShapes.h"
#include "collision/CollisionBodies.h"
#include "collision/ContactMaking.h"
#include "geometry/ContactGeometry.h"
#include "geometry/Kinematics.h"
#include "geometry/LinkSurface.h"
#include "geometry/ObjectOutline.h"
#include "geometry/OutlineContacts.h"
#include "geometry/PlaceContact.h"
#include "geometry/PlacedContacts.h"
#include "model/Validation.h"

#include <box2d/b2_distance.h>

#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>

namespace prehensile {

using collision::BoxUnits;
using namespace detail; // the closing shapes and the contacts made (ClosingShapes.h, ContactMaking.h)

namespace {

/// Closes one finger's joints in turn. Returns the problems found.
class FingerCloser {
public:
    FingerCloser(Grasp& grasp, int finger, const ObjectOutline& outline, const collision::ObjectBody& object,
                 const BoxUnits& units, const CloseHandOptions& options, CloseHandResult& result)
        : grasp_(grasp), finger_(finger), outline_(outline), object_(object), units_(units), options_(options),
          result_(result)
    {
        if (grasp.palm) {
            addPlateShapes(*grasp.palm, shapes_);
        }
        for (std::size_t f = 0; f < grasp.fingers.size(); ++f) {
            const Finger& other = grasp.fingers[f];
            const int fi = static_cast<int>(f);
            if (!grasp.palm && !other.joints.empty() && other.joints.front().link.thickness > 0.0) {
                LinkShape palm;
                palm.finger = fi;
                palm.radius = 0.5 * other.joints.front().link.thickness;
                shapes_.push_back(palm);
            }
            for (std::size_t j = 0; j < other.joints.size(); ++j) {
                shapes_.push_back(linkShape(other.joints[j].link, fi, static_cast<int>(j)));
            }
            if (grasp.palm && !other.joints.empty()) {
                addPastMountShape(*grasp.palm, grasp, fi, shapes_);
            }
        }
    }

    void close()
    {
        Finger& finger = grasp_.fingers[static_cast<std::size_t>(finger_)];
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            if (!closeJoint(j)) {
                // A collision: the joints after it stay as they are.
                for (std::size_t k = j + 1; k < finger.joints.size(); ++k) {
                    const double q = finger.joints[k].initialValue;
                    ClosedJoint record{finger_, static_cast<int>(k), closingDirection(finger, k), q, q, false, {}, {}};
                    record.stop.cause = StopCause::EarlierJoint;
                    fillGap(record.stop, k);
                    result_.joints.push_back(record);
                }
                return;
            }
        }
    }

private:
    Finger& finger() { return grasp_.fingers[static_cast<std::size_t>(finger_)]; }

    /// The part of a link (finger f, joint k) at a point of it (base frame) that lies on piece
    /// `piece` of its shape (-1: the palm disc), or the palm plate.
    LinkPartRef partAt(const LinkShape& s, int piece, const Eigen::Vector2d& point, const Transform2& frame) const
    {
        return partOfShape(grasp_, s, piece, point, frame);
    }

    /// The least gap between the outline and the links from `joint` on where they stand, and the
    /// part that attains it.
    void fillGap(JointStop& stop, std::size_t joint)
    {
        const GapAt& g = gapAt(joint);
        stop.gap = g.gap;
        stop.nearest = {finger_, g.link, LinkPart::Pad, g.which};
        if (g.segment >= 0) {
            stop.nearest.part = LinkPart::Segment;
            stop.nearest.contact = -1;
            stop.nearest.segment = g.segment;
        }
        if (g.link >= 0 && g.which < 0 && g.segment < 0) {
            stop.nearest.part =
                boxPartAt(finger().joints[static_cast<std::size_t>(g.link)].link, rigidInverse(g.frame), g.point);
        }
        if (g.link < 0) {
            stop.nearest = {};
        }
    }

    /// Exact least gap between the outline and the links from `joint` on, m.
    double exactGap(std::size_t joint) { return gapAt(joint).gap; }

    /// The least gap of the links from a joint on in one posture, where it is attained.
    struct GapAt {
        std::size_t joint = 0;
        std::vector<double> q; ///< the finger's joint values it was found at
        double gap = std::numeric_limits<double>::infinity();
        int link = -1;
        int which = -1;
        int segment = -1;
        Eigen::Vector2d point = Eigen::Vector2d::Zero();
        Transform2 frame = Transform2::Identity();
    };

    /// The exact gap of the present posture; the last few are kept, so that the stop's gap costs
    /// nothing when the refinement has just found it there.
    const GapAt& gapAt(std::size_t joint)
    {
        std::vector<double> q;
        q.reserve(finger().joints.size());
        for (const Joint& jt : finger().joints) {
            q.push_back(jt.initialValue);
        }
        for (const GapAt& g : recentGaps_) {
            if (g.joint == joint && g.q == q) {
                return g;
            }
        }
        const FingerFrames frames = fingerFrames(finger());
        GapAt found;
        found.joint = joint;
        found.q = std::move(q);
        for (std::size_t k = joint; k < finger().joints.size(); ++k) {
            const LinkGap g = linkGap(finger().joints[k].link, frames.joints[k], outline_);
            if (g.gap.gap < found.gap) {
                found.gap = g.gap.gap;
                found.link = static_cast<int>(k);
                found.which = g.which;
                found.segment = g.segment;
                found.point = g.gap.point;
                found.frame = frames.joints[k];
            }
        }
        recentGaps_[nextGap_] = std::move(found);
        const std::size_t at = nextGap_;
        nextGap_ = (nextGap_ + 1) % recentGaps_.size();
        return recentGaps_[at];
    }

    /// The frame of a shape's carrier in the present posture.
    Transform2 frameOf(const LinkShape& s, const std::vector<FingerFrames>& frames) const
    {
        if (s.plate) {
            return translationRotation(s.centre.x(), s.centre.y(), 0.0);
        }
        const FingerFrames& f = frames[static_cast<std::size_t>(s.finger)];
        return s.joint < 0 ? f.base : f.joints[static_cast<std::size_t>(s.joint)];
    }

    bool moving(const LinkShape& s, std::size_t joint) const
    {
        return s.finger == finger_ && s.joint >= static_cast<int>(joint);
    }

    bool adjacentToMoving(const LinkShape& s, std::size_t joint) const
    {
        // The link before the joint turns with it at the pivot; the palm disc adjoins link 0.
        return s.finger == finger_ && s.joint == static_cast<int>(joint) - 1;
    }

    /// The speed bound of conservative advancement: how far any point of the links that joint j
    /// moves goes per unit of q (about `pivot`, the joint's position), plus `margin`, which it sets:
    /// how far their polygons and Box2D's floats may stray from the surfaces, m.
    double speedBound(std::size_t j, const std::vector<FingerFrames>& frames, const Eigen::Vector2d& pivot,
                      double& margin)
    {
        const Joint& joint = finger().joints[j];
        double reach = 1.0;
        margin = closingChordTolerance + floatDistanceError;
        if (joint.type == JointType::Revolute) {
            reach = 0.0;
            for (const LinkShape& s : shapes_) {
                if (!moving(s, j)) {
                    continue;
                }
                const Transform2 f = frameOf(s, frames);
                for (const auto& piece : s.pieces) {
                    for (const Eigen::Vector2d& v : piece) {
                        reach =
                            std::max(reach, (f.topLeftCorner<2, 2>() * v + f.topRightCorner<2, 1>() - pivot).norm());
                    }
                }
            }
            for (std::size_t k = j; k < finger().joints.size(); ++k) {
                reach = std::max(
                    reach, (frames[static_cast<std::size_t>(finger_)].joints[k].topRightCorner<2, 1>() - pivot).norm() +
                               finger().joints[k].link.length);
            }
        }
        for (const LinkShape& s : shapes_) {
            if (moving(s, j)) {
                margin = std::max(margin, s.sagitta + closingChordTolerance + floatDistanceError);
            }
        }
        return reach + margin;
    }

    /// Where the links that joint j moves touch the outline, refined exactly from `travelled`
    /// (where conservative advancement stopped, within handOverDistance): the touch bracketed, then
    /// false position. The travel is along the joint's closing direction from `start`; `range` is
    /// the most it may go, a joint limit when limitBinds.
    struct Refined {
        double travelled = 0.0;
        bool touched = false;
        bool atLimit = false;         ///< reached the limit without touching
        bool touchingAlready = false; ///< touching at the start: the joint does not move
    };
    Refined refineTouch(std::size_t j, double start, int direction, double travelled, double reach, double range,
                        bool limitBinds)
    {
        Joint& joint = finger().joints[j];
        const auto setTravel = [&](double t) { joint.initialValue = start + direction * t; };
        Refined out;
        out.travelled = travelled;
        // Exact refinement on the outline: bracket the touch, then false position.
        auto gapAt = [&](double t) {
            setTravel(t);
            return exactGap(j);
        };
        double a = travelled;
        double ga = gapAt(a);
        double b = a;
        double gb = ga;
        bool bracketed = false;
        if (travelled == 0.0 && std::abs(ga) <= touchingAlready) {
            // Touching as it stands (a closed hand closed again): it does not move.
            out.touchingAlready = true;
            return out;
        }
        if (ga <= 0.0) {
            // Already in (the start can be): back off until clear.
            double back = std::max(-ga / reach, options_.tolerance);
            for (int k = 0; k < 200 && gb <= 0.0; ++k, back *= 2.0) {
                a = b - back;
                ga = gapAt(a);
                if (ga > 0.0) {
                    bracketed = true;
                    break;
                }
            }
            if (!bracketed) {
                a = b;
            }
        } else {
            // Steps of twice the speed bound, or 1.2 times the secant's estimate of the touch
            // when the gap falls faster: the touch is passed in a few steps and bracketed.
            double step = std::max(2.0 * ga / reach, options_.tolerance);
            for (int k = 0; k < 400; ++k) {
                b = a + step;
                const bool last = limitBinds && b >= range;
                if (last) {
                    b = range;
                } else if (b - travelled > range + 1.0) {
                    break;
                }
                gb = gapAt(b);
                if (gb <= 0.0) {
                    bracketed = true;
                    break;
                }
                if (last) {
                    out.atLimit = true;
                    break;
                }
                const double secant = gb < ga ? 1.2 * gb * (b - a) / (ga - gb) : 0.0;
                a = b;
                ga = gb;
                step = std::max({2.0 * ga / reach, secant, options_.tolerance});
            }
        }
        if (bracketed) {
            out.travelled = touchRoot(gapAt, a, b, ga, gb, options_.tolerance);
            out.touched = true;
        }
        return out;
    }

    bool closeJoint(std::size_t j)
    {
        Joint& joint = finger().joints[j];
        const int direction = closingDirection(finger(), j);
        const double start = joint.initialValue;
        ClosedJoint record{finger_, static_cast<int>(j), direction, start, start, false, {}, {}};
        const auto finish = [&](StopCause cause) {
            record.stop.cause = cause;
            record.to = joint.initialValue;
            fillGap(record.stop, j);
            if (cause == StopCause::Object || cause == StopCause::TouchingAlready) {
                record.stop.touching = record.stop.nearest;
            }
            result_.joints.push_back(record);
        };
        // How far the joint's limit lets it close (infinity: no limit; 0 or less: at or past it).
        const double limitTravel = direction > 0 ? joint.maxValue - start : start - joint.minValue;

        // Speed bound: how far any point of the moving links goes per unit of q.
        std::vector<FingerFrames> frames;
        for (const Finger& f : grasp_.fingers) {
            frames.push_back(fingerFrames(f));
        }
        const Eigen::Vector2d pivot = frames[static_cast<std::size_t>(finger_)].joints[j].topRightCorner<2, 1>();
        double margin = 0.0;
        const double reach = speedBound(j, frames, pivot, margin);
        if (!(reach > 0.0)) {
            finish(StopCause::NothingMoves);
            return true;
        }
        const double freeRange =
            joint.type == JointType::Revolute
                ? options_.maxTurn
                : (pivot - outline_.frame().topRightCorner<2, 1>()).norm() + outline_.boundingRadius() + 2.0 * reach;
        const bool limitBinds = limitTravel <= freeRange;
        const double range = std::min(freeRange, limitTravel);
        if (!(range > 0.0)) {
            // At its limit already (or past it, which the layout checks report): it does not move.
            finish(std::abs(exactGap(j)) <= touchingAlready ? StopCause::TouchingAlready : StopCause::JointLimit);
            return true;
        }

        auto setTravel = [&](double t) { joint.initialValue = start + direction * t; };
        // The links that do not move while this joint closes, placed once.
        std::vector<WorldShape> statics;
        for (const LinkShape& s : shapes_) {
            if (!moving(s, j) && !adjacentToMoving(s, j) && !(s.finger == finger_ && s.joint < 0 && j == 0) &&
                s.against != Against::PlateOnly) {
                statics.push_back(place(s, frameOf(s, frames), units_));
            }
        }
        double travelled = 0.0;
        bool reached = false;
        bool ranOut = false;
        bool atLimit = false;
        // Conservative advancement on Box2D distances.
        for (int iteration = 0; iteration < 1000; ++iteration) {
            setTravel(travelled);
            frames[static_cast<std::size_t>(finger_)] = fingerFrames(finger());
            std::vector<WorldShape> movingShapes;
            for (const LinkShape& s : shapes_) {
                if (moving(s, j) && !s.pieces.empty()) {
                    movingShapes.push_back(place(s, frameOf(s, frames), units_));
                }
            }
            if (iteration == 0) {
                inPlate_ = shapesTouchingThePlate(movingShapes, statics);
            }
            const float far = std::numeric_limits<float>::max();
            float objectBox = far;
            for (const WorldShape& w : movingShapes) {
                if (w.shape->against != Against::PlateOnly) {
                    objectBox = std::min(objectBox, objectDistance(w, object_, objectBox));
                }
            }
            const double toObject = objectBox / BoxUnits::perMetre - margin;
            if (toObject <= handOverDistance) {
                reached = true;
                break;
            }
            // Other links, nearer than the object only.
            float linkBox = static_cast<float>((toObject + margin) * BoxUnits::perMetre);
            const LinkShape* hit = nullptr;
            const LinkShape* hitBy = nullptr;
            NearestPieces where;
            for (const WorldShape& other : statics) {
                for (const WorldShape& w : movingShapes) {
                    NearestPieces at;
                    const float d =
                        checkedAgainst(*w.shape, *other.shape) ? shapeDistance(w, other, linkBox, &at) : linkBox;
                    if (d < linkBox && !stillInPlate(inPlate_, w.shape, other.shape, d)) {
                        linkBox = d;
                        hit = other.shape;
                        hitBy = w.shape;
                        where = at;
                    }
                }
            }
            const double toLink = linkBox / BoxUnits::perMetre - floatDistanceError;
            if (hit != nullptr && toLink <= linkContactDistance) {
                // Told in words with the others (explainStop); the problem is added there too.
                record.stop.touching =
                    partAt(*hitBy, where.pieceA, units_.fromBox(where.pointA), frameOf(*hitBy, frames));
                record.stop.against = partAt(*hit, where.pieceB, units_.fromBox(where.pointB), frameOf(*hit, frames));
                finish(hit->joint < 0 ? StopCause::Palm : StopCause::Link);
                return false;
            }
            const double step = std::min(toObject, hit != nullptr ? toLink : toObject) / reach;
            if (travelled + step > range) {
                // Nothing within reach before the end of the range: safe to go to a limit.
                ranOut = true;
                break;
            }
            travelled += step;
        }
        if (reached) {
            const Refined refined = refineTouch(j, start, direction, travelled, reach, range, limitBinds);
            if (refined.touchingAlready) {
                record.touched = true;
                joint.initialValue = start;
                finish(StopCause::TouchingAlready);
                return true;
            }
            travelled = refined.travelled;
            record.touched = refined.touched;
            atLimit = refined.atLimit;
        }
        if (record.touched) {
            setTravel(travelled);
            finish(StopCause::Object);
        } else if (limitBinds && (atLimit || ranOut)) {
            setTravel(range);
            finish(StopCause::JointLimit);
        } else {
            setTravel(0.0);
            finish(StopCause::NothingInRange);
        }
        return true;
    }

    Grasp& grasp_;
    int finger_;
    const ObjectOutline& outline_;
    const collision::ObjectBody& object_;
    const BoxUnits& units_;
    const CloseHandOptions& options_;
    CloseHandResult& result_;
    std::vector<LinkShape> shapes_;
    std::vector<ShapePair> inPlate_; ///< shapesTouchingThePlate where the joint closing starts
    std::array<GapAt, 4> recentGaps_{};
    std::size_t nextGap_ = 0;
};

} // namespace

int closingDirection(const Finger& finger, std::size_t joint)
{
    if (joint >= finger.joints.size()) {
        return 1;
    }
    if (finger.joints[joint].closingDirection != 0) {
        return finger.joints[joint].closingDirection > 0 ? 1 : -1;
    }
    const FingerFrames frames = fingerFrames(finger);
    const Transform2& axis = frames.joints[joint];
    const Eigen::Vector2d pivot = axis.topRightCorner<2, 1>();
    const Eigen::Vector2d slide = axis.topLeftCorner<2, 1>();
    double sum = 0.0;
    for (std::size_t k = joint; k < finger.joints.size(); ++k) {
        for (const Transform2& lf : frames.linkContacts[k]) {
            const Eigen::Vector2d p = lf.topRightCorner<2, 1>() - pivot;
            const Eigen::Vector2d n = lf.topLeftCorner<2, 1>();
            sum += finger.joints[joint].type == JointType::Revolute ? p.x() * n.y() - p.y() * n.x() : n.dot(slide);
        }
    }
    return sum < 0.0 ? -1 : 1;
}

CloseHandResult closeHand(const Grasp& input, const CloseHandOptions& options)
{
    CloseHandResult result;
    const ObjectOutline outline(input);
    if (outline.empty()) {
        result.problems.push_back("object: it has no outline to close the hand onto");
        return result;
    }
    Grasp grasp = input;
    int contactCount = 0;
    const double total = totalForce(input, contactCount);
    BoxUnits units;
    units.origin = outline.frame().topRightCorner<2, 1>();
    const collision::ObjectBody object = collision::objectBody(outline, closingChordTolerance, units);

    for (std::size_t f = 0; f < grasp.fingers.size(); ++f) {
        FingerCloser(grasp, static_cast<int>(f), outline, object, units, options, result).close();
    }
    // What stopped each joint, in words; a joint that stopped on a link or the palm is a problem.
    for (ClosedJoint& j : result.joints) {
        j.explanation = explainStop(grasp, j, options);
        if (stoppedByABody(j)) {
            result.problems.push_back(fingerLabel(grasp, j.finger) + ": " + j.explanation);
        }
    }

    // Which links touch; a finger none of whose links touch cannot reach.
    for (std::size_t f = 0; f < grasp.fingers.size(); ++f) {
        Finger& finger = grasp.fingers[f];
        const int fi = static_cast<int>(f);
        if (finger.joints.empty()) {
            continue;
        }
        const FingerFrames frames = fingerFrames(finger);
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < finger.joints.size(); ++j) {
            Link& link = finger.joints[j].link;
            makeAndBreakContacts(input, link, frames.joints[j], outline, options.touchTolerance,
                                 contactCount > 0 ? total / contactCount : 1.0, result);
            const LinkGap g = linkGap(link, frames.joints[j], outline);
            nearest = std::min(nearest, g.gap.gap);
            if (!link.contacts.empty() || !(std::abs(g.gap.gap) <= options.touchTolerance) ||
                static_cast<int>(link.contacts.size()) >= GraspLimits::maxContactsPerLink) {
                continue;
            }
            // A link that touches with none, not with its profile (the end of its box): a flat contact
            // where it touches, pinned.
            const Transform2 toLink = rigidInverse(frames.joints[j]);
            const Eigen::Vector2d p = toLink.topLeftCorner<2, 2>() * g.gap.point + toLink.topRightCorner<2, 1>();
            const Eigen::Vector2d n = -(toLink.topLeftCorner<2, 2>() * g.gap.nearest.normal);
            Contact c;
            c.side = p.y() >= 0.0 ? Side::Left : Side::Right;
            const double sigma = c.side == Side::Left ? 1.0 : -1.0;
            c.position = p.x();
            c.surfaceOffset = std::abs(p.y());
            c.normalTilt =
                std::remainder(std::atan2(n.y(), n.x()) - sigma * std::numbers::pi / 2.0, 2.0 * std::numbers::pi);
            c.kappaFinger = 0.0;
            c.kappaObject = g.gap.nearest.curvature;
            c.kappaObjectFromOutline = true;
            copySurface(input, c);
            c.normalForce = contactCount > 0 ? total / contactCount : 1.0;
            link.contacts.push_back(c);
            ++result.createdContacts;
        }
        if (!(nearest <= options.touchTolerance)) {
            std::string why;
            for (const ClosedJoint& j : result.joints) {
                if (j.finger == fi) {
                    why += "; " + j.explanation;
                }
            }
            result.problems.push_back(fingerLabel(grasp, fi) +
                                      ": cannot reach the object: with every joint closed it stays " +
                                      formatNumber(std::round(nearest * 1e7) / 1e4) + " mm away" + why);
        }
    }

    placeAndBalance(grasp, total, contactCount, options, result);
    result.grasp = std::move(grasp);
    return result;
}

CloseHandResult keepFingersClosed(const Grasp& input, const CloseHandOptions& options)
{
    const ObjectOutline outline(input);
    if (outline.empty()) {
        CloseHandResult result;
        result.problems.push_back("object: it has no outline to keep the fingers on");
        return result;
    }
    Grasp grasp = input;
    int contactCount = 0;
    const double total = totalForce(input, contactCount);
    constexpr double converged = 1e-11; // m
    constexpr int maxIterations = 40;
    constexpr double maxNewtonStep = 0.1; // rad (m for a prismatic joint) per iteration
    bool ok = true;
    for (Finger& finger : grasp.fingers) {
        const std::size_t n = finger.joints.size();
        std::vector<std::pair<std::size_t, std::size_t>> contacts; // (joint, contact)
        for (std::size_t j = 0; j < n; ++j) {
            for (std::size_t c = 0; c < finger.joints[j].link.contacts.size(); ++c) {
                contacts.emplace_back(j, c);
            }
        }
        if (n == 0 || contacts.empty()) {
            continue;
        }
        const auto m = static_cast<Eigen::Index>(contacts.size());
        // The gaps and their derivatives: d gap / d q_j = n_o . (velocity of the touching point);
        // the touch point slides on the pad, but to first order the least distance moves as the
        // fixed point does.
        Eigen::VectorXd g(m);
        Eigen::MatrixXd jacobian(m, static_cast<Eigen::Index>(n));
        const auto evaluate = [&](Eigen::VectorXd& gaps, Eigen::MatrixXd* derivative) {
            const FingerFrames frames = fingerFrames(finger);
            if (derivative != nullptr) {
                derivative->setZero();
            }
            for (Eigen::Index r = 0; r < m; ++r) {
                const auto [k, c] = contacts[static_cast<std::size_t>(r)];
                const Link& link = finger.joints[k].link;
                const SurfaceGap gap =
                    padGap(transformed(padSurface(link.contacts[c], link.thickness), frames.joints[k]), outline);
                gaps(r) = gap.gap;
                for (std::size_t j = 0; derivative != nullptr && j <= k; ++j) {
                    const Transform2& axis = frames.joints[j];
                    const Eigen::Vector2d velocity =
                        finger.joints[j].type == JointType::Revolute
                            ? Eigen::Vector2d(-(gap.point.y() - axis(1, 2)), gap.point.x() - axis(0, 2))
                            : Eigen::Vector2d(axis(0, 0), axis(1, 0));
                    (*derivative)(r, static_cast<Eigen::Index>(j)) = gap.nearest.normal.dot(velocity);
                }
            }
        };
        const auto move = [&](const Eigen::VectorXd& step) {
            for (std::size_t j = 0; j < n; ++j) {
                finger.joints[j].initialValue += step(static_cast<Eigen::Index>(j));
            }
        };
        evaluate(g, &jacobian);
        bool done = false;
        for (int iteration = 0; iteration < maxIterations; ++iteration) {
            if (g.cwiseAbs().maxCoeff() <= converged) {
                done = true;
                break;
            }
            // The least-norm Newton step (the joints move as little as the conditions allow),
            // at most maxTurn a joint, halved until the gaps shrink: pads on a curved object can
            // leave the finger nearly free to roll, and the full step overshoots there.
            Eigen::VectorXd step = jacobian.completeOrthogonalDecomposition().solve(-g);
            if (!step.allFinite()) {
                break;
            }
            if (const double largest = step.cwiseAbs().maxCoeff(); largest > maxNewtonStep) {
                step *= maxNewtonStep / largest;
            }
            bool accepted = false;
            Eigen::VectorXd trial(m);
            for (int halving = 0; halving < 12 && !accepted; ++halving) {
                move(step);
                evaluate(trial, nullptr);
                if (trial.norm() < g.norm()) {
                    accepted = true;
                } else {
                    move(-step);
                    step *= 0.5;
                }
            }
            if (!accepted) {
                break;
            }
            evaluate(g, &jacobian);
        }
        ok = ok && done;
        if (!ok) {
            break;
        }
    }
    CloseHandResult result;
    if (ok) {
        placeAndBalance(grasp, total, contactCount, options, result);
        // Newton keeps the pads on the outline; a box or another pad can still go in.
        if (result.problems.empty() && deepestLinkBody(grasp) <= keptBodyTolerance) {
            result.changed = changedValues(input, grasp);
            result.grasp = std::move(grasp);
            return result;
        }
    }
    CloseHandResult closed = closeHand(input, options);
    closed.fellBack = true;
    std::string why;
    if (!closed.ok()) {
        why = closed.problems.empty() ? std::string("the hand does not close") : closed.problems.front();
    } else if (const double depth = deepestLinkBody(*closed.grasp); depth > keptBodyTolerance) {
        why =
            "closing again leaves a link body " + formatNumber(std::round(depth * 1e7) / 1e4) + " mm inside the object";
    } else {
        closed.changed = changedValues(input, *closed.grasp);
        return closed;
    }
    // Refused: no state, the caller keeps the grasp it had.
    if (!closed.ok() && !closed.problems.empty()) {
        closed.problems.erase(closed.problems.begin()); // said in the first line
    }
    closed.grasp.reset();
    closed.changed.clear();
    closed.problems.insert(closed.problems.begin(),
                           "the fingers cannot follow the object: " + why + "; the fingers are left as they were");
    return closed;
}

} // namespace prehensile
