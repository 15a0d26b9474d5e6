#include "collision/ClosingShapes.h"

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

namespace prehensile::detail {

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

void addPlateShapes(const Palm& palm, std::vector<LinkShape>& shapes)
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
        shapes.push_back(disc);
    }
    LinkShape boxes;
    boxes.finger = -1;
    boxes.plate = true;
    for (const std::array<Eigen::Vector2d, 4>& q : collision::palmSegmentBoxes(palm)) {
        boxes.pieces.push_back({q[0], q[1], q[2], q[3]});
        boxes.pieceContact.push_back(-1);
        boxes.pieceSegment.push_back(-1);
    }
    if (!boxes.pieces.empty()) {
        shapes.push_back(std::move(boxes));
    }
}

void addPastMountShape(const Palm& palm, const Grasp& grasp, int finger, std::vector<LinkShape>& shapes)
{
    const Link& link = grasp.fingers[static_cast<std::size_t>(finger)].joints.front().link;
    for (LinkShape& s : shapes) {
        if (s.finger == finger && s.joint == 0) {
            s.against = Against::AllButPlate;
        }
    }
    const double from = collision::mountLength(palm, link);
    if (!(link.length > from) || !(link.thickness > 0.0)) {
        return;
    }
    const double h = 0.5 * link.thickness;
    LinkShape past;
    past.finger = finger;
    past.joint = 0;
    past.against = Against::PlateOnly;
    past.pieces.push_back({{from, -h}, {link.length, -h}, {link.length, h}, {from, h}});
    past.pieceContact.push_back(-1);
    past.pieceSegment.push_back(-1);
    shapes.push_back(std::move(past));
}

bool checkedAgainst(const LinkShape& movingShape, const LinkShape& standing)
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

std::vector<ShapePair> shapesTouchingThePlate(const std::vector<WorldShape>& moving,
                                              const std::vector<WorldShape>& statics)
{
    std::vector<ShapePair> out;
    const float touching = static_cast<float>(linkContactDistance * BoxUnits::perMetre);
    for (const WorldShape& w : moving) {
        for (const WorldShape& other : statics) {
            if (other.shape->plate && checkedAgainst(*w.shape, *other.shape) &&
                shapeDistance(w, other, 2.0f * touching) <= touching) {
                out.emplace_back(w.shape, other.shape);
            }
        }
    }
    return out;
}

bool stillInPlate(std::vector<ShapePair>& inPlate, const LinkShape* moving, const LinkShape* standing, float distance)
{
    const auto at = std::find(inPlate.begin(), inPlate.end(), std::make_pair(moving, standing));
    if (at == inPlate.end()) {
        return false;
    }
    if (distance > static_cast<float>(2.0 * linkContactDistance * BoxUnits::perMetre)) {
        inPlate.erase(at);
        return false;
    }
    return true;
}

LinkPartRef partOfShape(const Grasp& grasp, const LinkShape& s, int piece, const Eigen::Vector2d& point,
                        const Transform2& frame)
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
    const Link& link = grasp.fingers[static_cast<std::size_t>(s.finger)].joints[static_cast<std::size_t>(s.joint)].link;
    ref.part = boxPartAt(link, rigidInverse(frame), point);
    return ref;
}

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

float boxDistance(const b2AABB& a, const b2AABB& b)
{
    const float dx = std::max({0.0f, a.lowerBound.x - b.upperBound.x, b.lowerBound.x - a.upperBound.x});
    const float dy = std::max({0.0f, a.lowerBound.y - b.upperBound.y, b.lowerBound.y - a.upperBound.y});
    return std::sqrt(dx * dx + dy * dy);
}

float proxyDistance(const b2DistanceProxy& a, const b2DistanceProxy& b, b2Vec2* pointA, b2Vec2* pointB)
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

float shapeDistance(const WorldShape& a, const WorldShape& b, float bound, NearestPieces* where)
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

} // namespace prehensile::detail
