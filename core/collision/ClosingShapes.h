#pragma once

// The shapes of links as the hand closes, in Box2D units, and their distances to each other and to
// the object; the tolerances of closing.
// Used by collision/CloseHand.cpp.

#include "collision/CloseHand.h"
#include "collision/CollisionBodies.h"
#include "geometry/Kinematics.h"
#include "model/Grasp.h"

#include <box2d/b2_distance.h>

#include <Eigen/Core>

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace prehensile::detail {

using collision::BoxUnits;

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

LinkShape linkShape(const Link& link, int finger, int joint);

/// The palm plate as the layout checks have it (collision::palmBodies): a disc of its thickness at
/// each point and a box along each segment, appended to `shapes`.
void addPlateShapes(const Palm& palm, std::vector<LinkShape>& shapes);

/// The first link of finger `finger` past its mount, checked against the plate only, appended to
/// `shapes`; the finger's whole first link in `shapes` is then checked against all but the plate.
void addPastMountShape(const Palm& palm, const Grasp& grasp, int finger, std::vector<LinkShape>& shapes);

/// Whether a moving shape is checked against a standing one.
bool checkedAgainst(const LinkShape& movingShape, const LinkShape& standing);

/// The part of a link at a point of it (base frame) that lies on piece `piece` of its shape (-1:
/// the palm disc); the palm plate for a plate shape.
LinkPartRef partOfShape(const Grasp& grasp, const LinkShape& s, int piece, const Eigen::Vector2d& point,
                        const Transform2& frame);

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

WorldShape place(const LinkShape& shape, const Transform2& frame, const BoxUnits& units);

/// A moving shape and a standing one.
using ShapePair = std::pair<const LinkShape*, const LinkShape*>;

/// The moving shapes that touch the palm plate where they stand: a first link may lie in it by
/// up to the layout's overlap tolerance past its mount. The plate does not stop them until they
/// have left it (stillInPlate); the layout checks say whether one ends deeper.
std::vector<ShapePair> shapesTouchingThePlate(const std::vector<WorldShape>& moving,
                                              const std::vector<WorldShape>& statics);

/// Whether a moving shape still touches the plate piece it started in, `distance` (Box2D units)
/// from it now; once it has left, it is dropped from `inPlate` and the plate stops it again.
bool stillInPlate(std::vector<ShapePair>& inPlate, const LinkShape* moving, const LinkShape* standing, float distance);

/// Distance between two boxes, Box2D units (0 when they overlap).
float boxDistance(const b2AABB& a, const b2AABB& b);

float proxyDistance(const b2DistanceProxy& a, const b2DistanceProxy& b, b2Vec2* pointA = nullptr,
                    b2Vec2* pointB = nullptr);

/// Proxies of a placed shape: one per polygon, or the disc.
struct Proxy {
    b2DistanceProxy proxy;
    b2AABB box;
    int piece = -1;
};

std::vector<Proxy> proxies(const WorldShape& w);

/// Where two placed shapes come nearest: the pieces (LinkShape indices, -1 a disc) and the
/// witness point on a's.
struct NearestPieces {
    int pieceA = -1;
    int pieceB = -1;
    b2Vec2 pointA{0.0f, 0.0f};
    b2Vec2 pointB{0.0f, 0.0f};
};

/// Least distance between two placed shapes, Box2D units, or `bound` when it is no less.
float shapeDistance(const WorldShape& a, const WorldShape& b, float bound, NearestPieces* where = nullptr);

/// Least distance between a placed shape and the object, Box2D units, or `bound`.
float objectDistance(const WorldShape& a, const collision::ObjectBody& object, float bound);

std::string fingerLabel(const Grasp& grasp, int finger);

/// Root of g(t) on [a, b] with g(a) > 0 >= g(b): Illinois false position to the tolerance.
double touchRoot(const std::function<double(double)>& g, double a, double b, double ga, double gb, double tolerance);

} // namespace prehensile::detail
