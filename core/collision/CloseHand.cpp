#include "collision/CloseHand.h"

#include "collision/CloseHandExplain.h"
#include "collision/CollisionBodies.h"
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

namespace {

constexpr int padSegments = collision::padPolygonSegments;
/// The object's polygons stray from the outline by at most this while closing, m.
constexpr double closingChordTolerance = 2e-5;
/// Box2D computes in float in mm about an origin near the object: its distances are good to
/// about this for layouts of some 100 mm, m.
constexpr double floatDistanceError = 1e-6;
/// Conservative advancement hands over to the exact refinement this far from a touch, m.
constexpr double handOverDistance = 1e-5;
/// A link this near the outline, either way, touches it already: its joint does not move, m.
constexpr double touchingAlready = 1e-12;
/// Two links this near count as colliding, m.
constexpr double linkContactDistance = 1e-6;

/// Which bodies a link shape is checked against while closing. A first link sits in the palm
/// plate at its mount by design: its whole shape is checked against all but the plate, and its
/// part past the mount (collision::mountLength) against the plate only, as the layout checks do.
enum class Against { All, AllButPlate, PlateOnly };

/// A link's layout shape in its joint frame: convex polygons (box and pads) or a palm disc; or a
/// piece of the palm plate (finger -1) in the base frame: its boxes, or a disc at one of its points.
struct LinkShape {
    int finger = 0;
    int joint = -1; ///< -1: the palm disc at the finger base, or the palm plate
    bool plate = false;
    Against against = Against::All;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero(); ///< of a plate disc, base frame
    double radius = 0.0;
    std::vector<std::vector<Eigen::Vector2d>> pieces;
    std::vector<int> pieceContact; ///< per piece: k the pad of pinned contact k, else -1
    std::vector<int> pieceSegment; ///< per piece: k profile segment k, else -1 (-1 in both: the box)
    double sagitta = 0.0;          ///< farthest a polygon's chord strays inside a pad's surface, m
};

LinkShape linkShape(const Link& link, int finger, int joint)
{
    LinkShape shape;
    shape.finger = finger;
    shape.joint = joint;
    if (link.length > 0.0 && link.thickness > 0.0) {
        shape.pieces.push_back(linkBox(link));
        shape.pieceContact.push_back(-1);
        shape.pieceSegment.push_back(-1);
    }
    for (const LinkPad& linkPad : linkPads(link)) {
        const PadSurface& pad = linkPad.surface;
        for (auto& piece : pad.bodyPieces(padSegments)) {
            shape.pieces.push_back(std::move(piece));
            shape.pieceContact.push_back(linkPad.contact);
            shape.pieceSegment.push_back(linkPad.segment);
        }
        shape.sagitta = std::max(shape.sagitta, pad.sagitta(padSegments));
    }
    return shape;
}

struct WorldPiece {
    std::array<b2Vec2, b2_maxPolygonVertices> v{};
    int count = 0;
    int index = 0; ///< of the piece in its LinkShape
    b2AABB box{};
};

/// A link shape placed in the base frame, in Box2D units.
struct WorldShape {
    const LinkShape* shape = nullptr;
    bool disc = false;
    b2Vec2 centre{0.0f, 0.0f};
    float radius = 0.0f;
    std::vector<WorldPiece> pieces;
    b2AABB box{};
};

WorldShape place(const LinkShape& shape, const Transform2& frame, const BoxUnits& units)
{
    WorldShape w;
    w.shape = &shape;
    if (shape.joint < 0 && shape.pieces.empty()) {
        w.disc = true;
        w.centre = units.toBox(frame.topRightCorner<2, 1>());
        w.radius = static_cast<float>(shape.radius * BoxUnits::perMetre);
        w.box.lowerBound = w.centre - b2Vec2(w.radius, w.radius);
        w.box.upperBound = w.centre + b2Vec2(w.radius, w.radius);
        return w;
    }
    bool first = true;
    for (std::size_t i = 0; i < shape.pieces.size(); ++i) {
        const auto& local = shape.pieces[i];
        if (local.empty()) {
            continue;
        }
        WorldPiece p;
        p.index = static_cast<int>(i);
        for (const Eigen::Vector2d& v : local) {
            if (p.count == b2_maxPolygonVertices) {
                break;
            }
            p.v[static_cast<std::size_t>(p.count++)] =
                units.toBox(frame.topLeftCorner<2, 2>() * v + frame.topRightCorner<2, 1>());
        }
        p.box.lowerBound = p.box.upperBound = p.v[0];
        for (int k = 1; k < p.count; ++k) {
            p.box.lowerBound = b2Min(p.box.lowerBound, p.v[static_cast<std::size_t>(k)]);
            p.box.upperBound = b2Max(p.box.upperBound, p.v[static_cast<std::size_t>(k)]);
        }
        if (first) {
            w.box = p.box;
            first = false;
        } else {
            w.box.Combine(p.box);
        }
        w.pieces.push_back(p);
    }
    return w;
}

/// Distance between two boxes, Box2D units (0 when they overlap).
float boxDistance(const b2AABB& a, const b2AABB& b)
{
    const float dx = std::max({0.0f, a.lowerBound.x - b.upperBound.x, b.lowerBound.x - a.upperBound.x});
    const float dy = std::max({0.0f, a.lowerBound.y - b.upperBound.y, b.lowerBound.y - a.upperBound.y});
    return std::sqrt(dx * dx + dy * dy);
}

float proxyDistance(const b2DistanceProxy& a, const b2DistanceProxy& b, b2Vec2* pointA = nullptr,
                    b2Vec2* pointB = nullptr)
{
    b2DistanceInput input;
    input.proxyA = a;
    input.proxyB = b;
    input.transformA.SetIdentity();
    input.transformB.SetIdentity();
    input.useRadii = true;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput output;
    b2Distance(&output, &cache, &input);
    if (pointA != nullptr) {
        *pointA = output.pointA;
        *pointB = output.pointB;
    }
    return output.distance;
}

/// Proxies of a placed shape: one per polygon, or the disc.
struct Proxy {
    b2DistanceProxy proxy;
    b2AABB box;
    int piece = -1;
};
std::vector<Proxy> proxies(const WorldShape& w)
{
    std::vector<Proxy> out;
    if (w.disc) {
        b2DistanceProxy p;
        p.Set(&w.centre, 1, w.radius);
        out.push_back({p, w.box, -1});
        return out;
    }
    for (const WorldPiece& piece : w.pieces) {
        b2DistanceProxy p;
        p.Set(piece.v.data(), piece.count, 0.0f);
        out.push_back({p, piece.box, piece.index});
    }
    return out;
}

/// Where two placed shapes come nearest: the pieces (LinkShape indices, -1 a disc) and the
/// witness point on a's.
struct NearestPieces {
    int pieceA = -1;
    int pieceB = -1;
    b2Vec2 pointA{0.0f, 0.0f};
    b2Vec2 pointB{0.0f, 0.0f};
};

/// Least distance between two placed shapes, Box2D units, or `bound` when it is no less.
float shapeDistance(const WorldShape& a, const WorldShape& b, float bound, NearestPieces* where = nullptr)
{
    if (boxDistance(a.box, b.box) >= bound) {
        return bound;
    }
    float best = bound;
    const auto pa = proxies(a);
    const auto pb = proxies(b);
    for (const Proxy& A : pa) {
        for (const Proxy& B : pb) {
            if (boxDistance(A.box, B.box) < best) {
                b2Vec2 pointA;
                b2Vec2 pointB;
                const float d = proxyDistance(A.proxy, B.proxy, &pointA, &pointB);
                if (d < best) {
                    best = d;
                    if (where != nullptr) {
                        *where = {A.piece, B.piece, pointA, pointB};
                    }
                }
            }
        }
    }
    return best;
}

/// Least distance between a placed shape and the object, Box2D units, or `bound`.
float objectDistance(const WorldShape& a, const collision::ObjectBody& object, float bound)
{
    if (boxDistance(a.box, object.bounds) >= bound) {
        return bound;
    }
    float best = bound;
    for (const Proxy& pr : proxies(a)) {
        const b2DistanceProxy& proxyA = pr.proxy;
        const b2AABB& boxA = pr.box;
        if (object.disc) {
            b2DistanceProxy disc;
            disc.Set(&object.circle.m_p, 1, object.circle.m_radius);
            best = std::min(best, proxyDistance(proxyA, disc));
            continue;
        }
        for (std::size_t k = 0; k < object.pieces.size(); ++k) {
            if (boxDistance(boxA, object.pieceBounds[k]) >= best) {
                continue;
            }
            b2DistanceProxy piece;
            piece.Set(object.pieces[k].m_vertices, object.pieces[k].m_count, 0.0f);
            best = std::min(best, proxyDistance(proxyA, piece));
        }
    }
    return best;
}

std::string fingerLabel(const Grasp& grasp, int finger)
{
    const std::string& name = grasp.fingers[static_cast<std::size_t>(finger)].name;
    return fingerPath(finger) + (name.empty() ? "" : " (" + name + ")");
}

/// Root of g(t) on [a, b] with g(a) > 0 >= g(b): Illinois false position to the tolerance.
double touchRoot(const std::function<double(double)>& g, double a, double b, double ga, double gb, double tolerance)
{
    int side = 0;
    for (int i = 0; i < 200 && b - a > tolerance; ++i) {
        double c = (a * gb - b * ga) / (gb - ga);
        if (!(c > a && c < b)) {
            c = 0.5 * (a + b);
        }
        const double gc = g(c);
        if (gc > 0.0) {
            a = c;
            ga = gc;
            if (side == 1) {
                gb *= 0.5;
            }
            side = 1;
        } else {
            b = c;
            gb = gc;
            if (side == -1) {
                ga *= 0.5;
            }
            side = -1;
        }
    }
    // The side that does not go into the object.
    return a;
}

/// Closes one finger's joints in turn. Returns the problems found.
class FingerCloser {
public:
    FingerCloser(Grasp& grasp, int finger, const ObjectOutline& outline, const collision::ObjectBody& object,
                 const BoxUnits& units, const CloseHandOptions& options, CloseHandResult& result)
        : grasp_(grasp), finger_(finger), outline_(outline), object_(object), units_(units), options_(options),
          result_(result)
    {
        if (grasp.palm) {
            addPlate(*grasp.palm);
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
                addPastMount(*grasp.palm, fi);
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

    /// The palm plate as the layout checks have it (collision::palmBodies): a disc of its
    /// thickness at each point and a box along each segment.
    void addPlate(const Palm& palm)
    {
        const double h = 0.5 * palm.thickness;
        if (!(h > 0.0)) {
            return;
        }
        for (const Eigen::Vector2d& p : palm.points) {
            LinkShape disc;
            disc.finger = -1;
            disc.plate = true;
            disc.centre = p;
            disc.radius = h;
            shapes_.push_back(disc);
        }
        LinkShape boxes;
        boxes.finger = -1;
        boxes.plate = true;
        const std::size_t n = palm.points.size();
        const std::size_t segments = palm.closed && n > 2 ? n : (n > 0 ? n - 1 : 0);
        for (std::size_t k = 0; k < segments; ++k) {
            const Eigen::Vector2d a = palm.points[k];
            const Eigen::Vector2d b = palm.points[(k + 1) % n];
            const Eigen::Vector2d along = b - a;
            if (!(along.norm() > 0.0)) {
                continue;
            }
            const Eigen::Vector2d across = Eigen::Vector2d(-along.y(), along.x()).normalized() * h;
            boxes.pieces.push_back({a - across, b - across, b + across, a + across});
            boxes.pieceContact.push_back(-1);
            boxes.pieceSegment.push_back(-1);
        }
        if (!boxes.pieces.empty()) {
            shapes_.push_back(std::move(boxes));
        }
    }

    /// The first link of finger `fi` past its mount, checked against the plate only; the whole
    /// first link is then checked against all but the plate.
    void addPastMount(const Palm& palm, int fi)
    {
        const Link& link = grasp_.fingers[static_cast<std::size_t>(fi)].joints.front().link;
        for (LinkShape& s : shapes_) {
            if (s.finger == fi && s.joint == 0) {
                s.against = Against::AllButPlate;
            }
        }
        const double from = collision::mountLength(palm, link);
        if (!(link.length > from) || !(link.thickness > 0.0)) {
            return;
        }
        const double h = 0.5 * link.thickness;
        LinkShape past;
        past.finger = fi;
        past.joint = 0;
        past.against = Against::PlateOnly;
        past.pieces.push_back({{from, -h}, {link.length, -h}, {link.length, h}, {from, h}});
        past.pieceContact.push_back(-1);
        past.pieceSegment.push_back(-1);
        shapes_.push_back(std::move(past));
    }

    /// Whether a moving shape is checked against a standing one.
    static bool checkedAgainst(const LinkShape& movingShape, const LinkShape& standing)
    {
        switch (movingShape.against) {
        case Against::All:
            return true;
        case Against::AllButPlate:
            return !standing.plate;
        case Against::PlateOnly:
            return standing.plate;
        }
        return true;
    }

    /// The part of a link (finger f, joint k) at a point of it (base frame) that lies on piece
    /// `piece` of its shape (-1: the palm disc).
    LinkPartRef partAt(const LinkShape& s, int piece, const Eigen::Vector2d& point, const Transform2& frame) const
    {
        LinkPartRef ref{s.finger, s.joint, LinkPart::None, -1};
        if (s.plate) {
            ref.part = LinkPart::Palm;
            return ref;
        }
        if (s.joint < 0 || piece < 0 || piece >= static_cast<int>(s.pieceContact.size())) {
            return ref;
        }
        const int contact = s.pieceContact[static_cast<std::size_t>(piece)];
        const int segment = s.pieceSegment[static_cast<std::size_t>(piece)];
        if (segment >= 0) {
            ref.part = LinkPart::Segment;
            ref.segment = segment;
            return ref;
        }
        if (contact >= 0) {
            ref.part = LinkPart::Pad;
            ref.contact = contact;
            return ref;
        }
        const Link& link =
            grasp_.fingers[static_cast<std::size_t>(s.finger)].joints[static_cast<std::size_t>(s.joint)].link;
        ref.part = boxPartAt(link, rigidInverse(frame), point);
        return ref;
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
            Transform2 at = Transform2::Identity();
            at.topRightCorner<2, 1>() = s.centre;
            return at;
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
        double reach = 1.0;
        double margin = closingChordTolerance + floatDistanceError;
        const Eigen::Vector2d pivot = frames[static_cast<std::size_t>(finger_)].joints[j].topRightCorner<2, 1>();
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
        reach += margin;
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
        // A moving link that touches the palm plate where it stands (a first link may lie in it by
        // up to the layout's overlap tolerance past its mount) is not stopped by it: the layout
        // checks say whether it ends deeper.
        std::vector<std::pair<const LinkShape*, const LinkShape*>> inPlateAtStart;
        {
            for (const LinkShape& s : shapes_) {
                if (!moving(s, j) || s.pieces.empty()) {
                    continue;
                }
                const WorldShape w = place(s, frameOf(s, frames), units_);
                for (const WorldShape& other : statics) {
                    const float touching = static_cast<float>(linkContactDistance * BoxUnits::perMetre);
                    if (other.shape->plate && checkedAgainst(s, *other.shape) &&
                        shapeDistance(w, other, 2.0f * touching) <= touching) {
                        inPlateAtStart.emplace_back(&s, other.shape);
                    }
                }
            }
        }
        // Still touching the plate it started in (once it has left, the plate stops it again).
        const auto stillInPlate = [&](const LinkShape* m, const LinkShape* other, float distance) {
            const auto at = std::find(inPlateAtStart.begin(), inPlateAtStart.end(), std::make_pair(m, other));
            if (at == inPlateAtStart.end()) {
                return false;
            }
            if (distance > static_cast<float>(2.0 * linkContactDistance * BoxUnits::perMetre)) {
                inPlateAtStart.erase(at);
                return false;
            }
            return true;
        };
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
                    if (!checkedAgainst(*w.shape, *other.shape)) {
                        continue;
                    }
                    NearestPieces at;
                    const float d = shapeDistance(w, other, linkBox, &at);
                    if (stillInPlate(w.shape, other.shape, d)) {
                        continue;
                    }
                    if (d < linkBox) {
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
                record.touched = true;
                joint.initialValue = start;
                finish(StopCause::TouchingAlready);
                return true;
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
                        atLimit = true;
                        break;
                    }
                    const double secant = gb < ga ? 1.2 * gb * (b - a) / (ga - gb) : 0.0;
                    a = b;
                    ga = gb;
                    step = std::max({2.0 * ga / reach, secant, options_.tolerance});
                }
            }
            if (bracketed) {
                travelled = touchRoot(gapAt, a, b, ga, gb, options_.tolerance);
                record.touched = true;
            }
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
    std::array<GapAt, 4> recentGaps_{};
    std::size_t nextGap_ = 0;
};

double totalForce(const Grasp& grasp, int& count)
{
    double total = 0.0;
    count = 0;
    for (const PlacedContact& pc : placedContacts(grasp)) {
        total += pc.contact->normalForce;
        ++count;
    }
    return total;
}

/// The surface a created contact takes: that of the grasp's first contact (its stiffness and rigid
/// axes), else the paper's.
void copySurface(const Grasp& grasp, Contact& c)
{
    for (const PlacedContact& pc : placedContacts(grasp)) {
        c.surfaceStiffness = pc.contact->surfaceStiffness;
        c.rigid = pc.contact->rigid;
        return;
    }
    c.surfaceStiffness = Eigen::Vector3d(500.0, 500.0, 10.0).asDiagonal();
}

/// Where a profile element of a link touches the outline: its gap, when within the touch tolerance
/// and tangent there (the element's normal opposite the outline's: not its edge), in the base frame.
std::optional<SurfaceGap> elementTouch(const PadSurface& local, const Transform2& frame, const ObjectOutline& outline,
                                       double tolerance)
{
    const PadSurface pad = transformed(local, frame);
    const SurfaceGap g = padGap(pad, outline);
    if (!(std::abs(g.gap) <= tolerance)) {
        return std::nullopt;
    }
    const double mismatch = std::acos(std::clamp(-pad.normalAt(g.s).dot(g.nearest.normal), -1.0, 1.0));
    if (mismatch > PlaceContactOptions{}.maxNormalMismatch) {
        return std::nullopt;
    }
    return g;
}

/// The surface a created contact takes: that of the grasp's first contact (its stiffness and rigid
/// axes), else the paper's.
void copySurface(const Grasp& grasp, Contact& c);

/// Contacts are what the profile does (docs/analysis.md, "Where a contact lies"): a contact on an
/// element of the link that no longer touches the outline is removed, and each element that
/// touches with no contact on it gets one where it touches, on the element, with its material and
/// a kappa_o that follows the outline. Segments come before the box faces they stand on, and a
/// touch within the link's thickness of a contact already there is that contact's. Pinned contacts
/// are left as they are.
void makeAndBreakContacts(const Grasp& input, Link& link, const Transform2& frame, const ObjectOutline& outline,
                          double tolerance, double normalForce, CloseHandResult& result)
{
    struct Element {
        int segment = -1; ///< -1: a box face
        Side side = Side::Left;
        PadSurface surface;
        std::optional<SurfaceGap> touch;
    };
    std::vector<Element> elements;
    for (std::size_t k = 0; k < link.profile.size(); ++k) {
        elements.push_back({static_cast<int>(k), link.profile[k].side, segmentSurface(link.profile[k]), {}});
    }
    if (link.length > 0.0 && link.thickness > 0.0) {
        elements.push_back({-1, Side::Left, faceSurface(link, Side::Left), {}});
        elements.push_back({-1, Side::Right, faceSurface(link, Side::Right), {}});
    }
    for (Element& e : elements) {
        e.touch = elementTouch(e.surface, frame, outline, tolerance);
    }
    const auto elementOf = [&](const Contact& c) -> const Element* {
        for (const Element& e : elements) {
            if (c.on == ContactPlace::Segment ? e.segment == c.segment
                                              : (c.on == ContactPlace::BoxFace && e.segment < 0 && e.side == c.side)) {
                return &e;
            }
        }
        return nullptr;
    };
    const std::size_t before = link.contacts.size();
    std::erase_if(link.contacts, [&](const Contact& c) {
        if (c.pinned()) {
            return false;
        }
        const Element* e = elementOf(c);
        return e == nullptr || !e->touch;
    });
    result.removedContacts += static_cast<int>(before - link.contacts.size());
    const auto contactPoint = [&](const Contact& c) {
        return Eigen::Vector2d((frame * contactFrameOnLink(c)).topRightCorner<2, 1>());
    };
    for (const Element& e : elements) {
        if (!e.touch || static_cast<int>(link.contacts.size()) >= GraspLimits::maxContactsPerLink) {
            continue;
        }
        const bool taken = std::any_of(link.contacts.begin(), link.contacts.end(), [&](const Contact& c) {
            return (!c.pinned() && elementOf(c) == &e) ||
                   (contactPoint(c) - e.touch->point).norm() < std::max(link.thickness, tolerance);
        });
        if (taken) {
            continue;
        }
        const bool ownMaterial =
            e.segment >= 0 && link.profile[static_cast<std::size_t>(e.segment)].material.has_value();
        if (!ownMaterial && link.surface == SurfaceMaterial{}) {
            // A link surface with no material of its own takes the grasp's, as a created contact
            // always did (copySurface), so that the contacts it carries keep it.
            Contact surface;
            copySurface(input, surface);
            link.surface.surfaceStiffness = surface.surfaceStiffness;
            link.surface.rigid = surface.rigid;
        }
        Contact like;
        like.kappaObject = e.touch->nearest.curvature;
        like.kappaObjectFromOutline = true;
        like.normalForce = normalForce;
        Contact probe;
        probe.on = e.segment < 0 ? ContactPlace::BoxFace : ContactPlace::Segment;
        probe.segment = std::max(0, e.segment);
        probe.side = e.side;
        const double s = arcOfPadParameter(link, probe, e.touch->s);
        link.contacts.push_back(contactOn(link, e.segment, e.side, s, like));
        ++result.createdContacts;
    }
}

/// Every contact on the outline where its pad touches, then the forces balanced and scaled to the
/// squeeze (the options', else `total` of the grasp's `contactCount` contacts before).
void placeAndBalance(Grasp& grasp, double total, int contactCount, const CloseHandOptions& options,
                     CloseHandResult& result)
{
    PlaceContactOptions place;
    place.maxGap = options.touchTolerance;
    for (const PlacedContact& pc : placedContacts(grasp)) {
        const ContactOnOutline placed = placeContactOnOutline(grasp, pc.ref, place);
        if (placed.contact) {
            *contactAt(grasp, pc.ref) = *placed.contact;
        } else {
            result.problems.push_back(placed.message);
        }
    }

    // Contacts that follow the outline take kappa_o exactly as the editor derives it (at the outline
    // point nearest the contact point): the same number as the touch's to rounding, and then the
    // stored and the derived value are one.
    deriveContactGeometry(grasp);

    if (options.balance && result.problems.empty()) {
        int count = 0;
        totalForce(grasp, count);
        const double squeeze = options.squeeze > 0.0 ? options.squeeze : (contactCount > 0 ? total : count * 1.0);
        const ForceBalance balanced = balanceForces(grasp, options.balanceOptions);
        if (!balanced.balanced) {
            result.problems.push_back("forces: " + balanced.reason);
        } else {
            const double sum = balanced.forces.sum();
            // Balanced forces scale as a whole and stay balanced to their relative rounding, as long as
            // every force, and its products with the grasp's lengths, remain normal doubles.
            constexpr double smallestForce = 1e-280;
            const double weakest = balanced.forces.minCoeff() * (squeeze / sum);
            const ScaledForces scaled = scaleInternalForce(*balanced.grasp, squeeze / sum);
            if (scaled.grasp && !(weakest >= smallestForce)) {
                result.problems.push_back("forces: a squeeze of " + formatNumber(squeeze) +
                                          " N leaves a normal force of " + formatRounded(weakest) + " N, below " +
                                          formatNumber(smallestForce) +
                                          " N, where a double no longer keeps the forces balanced to their relative "
                                          "precision; squeeze at least " +
                                          formatRounded(squeeze * (smallestForce / weakest)) + " N");
                grasp = *balanced.grasp;
            } else if (scaled.grasp) {
                grasp = *scaled.grasp;
            } else {
                result.problems.push_back("forces: " + scaled.message);
                grasp = *balanced.grasp;
            }
        }
    }
}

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
