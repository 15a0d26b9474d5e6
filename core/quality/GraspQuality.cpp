#include "quality/GraspQuality.h"

#include "geometry/Kinematics.h"
#include "geometry/ObjectOutline.h"
#include "geometry/Transform2.h"
#include "model/PathCurve.h"
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace prehensile {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

/// The fan from the frame origin over the segment a -> b: a triangle (O, a, b), signed.
void addSegment(RegionMoments& m, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    const double c = cross(a, b);
    m.area += c / 2.0;
    m.first += c * (a + b) / 6.0;
    m.polar += c * (a.squaredNorm() + a.dot(b) + b.squaredNorm()) / 12.0;
}

/// An arc: its chord, plus the circular segment between chord and arc (signed by the sweep: a
/// convex arc adds it, a concave one takes it away).
void addArc(RegionMoments& m, const ObjectOutline::Piece& p)
{
    const double r = p.radius;
    const double t0 = p.start;
    const double t1 = p.start + p.sweep;
    const Eigen::Vector2d u = r * Eigen::Vector2d(std::cos(t0), std::sin(t0));
    const Eigen::Vector2d v = r * Eigen::Vector2d(std::cos(t1), std::sin(t1));
    addSegment(m, p.centre + u, p.centre + v);
    // About the centre: the sector less the triangle (centre, start, end).
    const double sectorArea = r * r * p.sweep / 2.0;
    const Eigen::Vector2d sectorFirst =
        (r * r * r / 3.0) * Eigen::Vector2d(std::sin(t1) - std::sin(t0), std::cos(t0) - std::cos(t1));
    const double sectorPolar = r * r * r * r * p.sweep / 4.0;
    const double c = cross(u, v);
    const double triangleArea = c / 2.0;
    const Eigen::Vector2d triangleFirst = triangleArea * (u + v) / 3.0;
    const double trianglePolar = c * (u.squaredNorm() + u.dot(v) + v.squaredNorm()) / 12.0;
    const double area = sectorArea - triangleArea;
    const Eigen::Vector2d first = sectorFirst - triangleFirst;
    const double polar = sectorPolar - trianglePolar;
    // Moved from the centre to the frame origin (parallel axes).
    m.area += area;
    m.first += first + area * p.centre;
    m.polar += polar + 2.0 * p.centre.dot(first) + p.centre.squaredNorm() * area;
}

/// A cubic Bezier of a path outline: Green's integrals of cross(B, B') (area), times B (first
/// moment) and times |B|^2 (polar), of degrees 5, 8 and 11 in t, by six Gauss-Legendre points
/// (exact to degree 11).
void addBezier(RegionMoments& m, const ObjectOutline::Piece& p)
{
    static constexpr double nodes[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                        0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
    static constexpr double weights[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                          0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
    const PathSegment curve = bezierOf(p);
    for (int k = 0; k < 6; ++k) {
        const double t = 0.5 * (1.0 + nodes[k]);
        const double w = 0.5 * weights[k];
        const Eigen::Vector2d b = bezierPoint(curve, t);
        const double c = cross(b, bezierFirst(curve, t));
        m.area += w * c / 2.0;
        m.first += w * c * b / 3.0;
        m.polar += w * c * b.squaredNorm() / 4.0;
    }
}

/// The facets of the convex hull of `points` (3D) as outward unit normals n and offsets d, with
/// n . x + d = 0 on the facet and < 0 inside; empty when the points do not span a solid.
struct Facet {
    Eigen::Vector3d normal;
    double offset;
};

std::vector<Facet> hullFacets(const std::vector<Eigen::Vector3d>& points)
{
    std::vector<Facet> facets;
    if (points.size() < 4) {
        return facets;
    }
    std::vector<coordT> coords;
    coords.reserve(3 * points.size());
    for (const Eigen::Vector3d& p : points) {
        coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    }
    // Qhull's messages (a flat input is an error to it, an answer to us) go nowhere.
    static std::FILE* const sink = std::fopen("/dev/null", "w");
    qhT context;
    qhT* qh = &context;
    qh_zero(qh, sink);
    char options[] = "qhull Qt";
    const int status =
        qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, sink);
    if (status == 0) {
        facetT* facet = nullptr;
        FORALLfacets
        {
            facets.push_back({Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2]), facet->offset});
        }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0;
    int totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    return facets;
}

/// The load the contacts cannot resist, in words: the contacts' wrenches all have u . w <= 0, so
/// a load along -u (physical units: the moment unscaled) finds nothing to push against it.
std::string unresisted(const Eigen::Vector3d& u, double rho)
{
    const Eigen::Vector3d load(-u.x(), -u.y(), -u.z() * rho);
    const double force = std::max(std::abs(load.x()), std::abs(load.y()));
    // A direction, to three digits (no "-0").
    const auto number = [](double v) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.3g", std::abs(v) < tolerances::shownZero ? 0.0 : v);
        return std::string(buffer);
    };
    if (!(force > tolerances::relativeZero * std::abs(u.z()))) {
        return std::string("no combination of contact forces resists a pure moment ") +
               (load.z() > 0.0 ? "counter-clockwise" : "clockwise");
    }
    const Eigen::Vector3d shown = load / force;
    return "no combination of contact forces resists a load along (f_x, f_y, m) = (" + number(shown.x()) + " N, " +
           number(shown.y()) + " N, " + number(shown.z()) + " Nm)";
}

} // namespace

double RegionMoments::radiusOfGyration() const
{
    const double centroidPolar = polar - area * centroid().squaredNorm();
    return std::sqrt(std::max(centroidPolar, 0.0) / area);
}

RegionMoments regionMoments(const ObjectShape& shape)
{
    RegionMoments m;
    if (shape.kind == OutlineKind::Ellipse) {
        const double a = shape.semiAxisX;
        const double b = shape.semiAxisY;
        m.area = std::numbers::pi * a * b;
        m.polar = m.area * (a * a + b * b) / 4.0;
        return m;
    }
    if (shape.kind == OutlineKind::None) {
        return m;
    }
    ObjectShape local = shape;
    local.placement = Pose2{};
    const ObjectOutline outline(local, Pose2{});
    for (const ObjectOutline::Piece& p : outline.pieces()) {
        if (p.bezier) {
            addBezier(m, p);
        } else if (p.arc) {
            addArc(m, p);
        } else {
            addSegment(m, p.a, p.b);
        }
    }
    return m;
}

std::vector<PlanarContact> planarContacts(const Grasp& grasp)
{
    // The force on the object is along Lf's x axis: the link pushes.
    std::vector<PlanarContact> placed;
    const Transform2 toObject = rigidInverse(fromPose(grasp.objectPose));
    for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
        const Finger& f = grasp.fingers[i];
        const FingerFrames frames = fingerFrames(f);
        const auto add = [&](const Transform2& frame, const Contact& c, int joint, int k) {
            const Transform2 local = toObject * frame;
            placed.push_back({local.topRightCorner<2, 1>(), local.block<2, 1>(0, 0), c.friction,
                              ContactRef{static_cast<int>(i), joint, k}});
        };
        for (std::size_t k = 0; k < f.baseContacts.size(); ++k) {
            add(frames.baseContacts[k], f.baseContacts[k], -1, static_cast<int>(k));
        }
        for (std::size_t j = 0; j < f.joints.size(); ++j) {
            for (std::size_t k = 0; k < f.joints[j].link.contacts.size(); ++k) {
                add(frames.linkContacts[j][k], f.joints[j].link.contacts[k], static_cast<int>(j), static_cast<int>(k));
            }
        }
    }
    return placed;
}

void defaultQualityScale(const Grasp& grasp, const QualityOptions& options, Eigen::Vector2d& torqueOrigin,
                         double& characteristicLength)
{
    const bool outline = grasp.objectShape.kind != OutlineKind::None;
    const RegionMoments region = regionMoments(grasp.objectShape);
    const Transform2 placement = fromPose(grasp.objectShape.placement);
    const bool solid = outline && region.area > 0.0;
    const Eigen::Vector2d centroid =
        solid ? Eigen::Vector2d(placement.topLeftCorner<2, 2>() * region.centroid() + placement.topRightCorner<2, 1>())
              : Eigen::Vector2d::Zero();
    // A symmetric outline's centroid comes out as rounding (1e-19 m): it is at the origin.
    const double size = std::sqrt(std::max(region.area, 0.0));
    const Eigen::Vector2d snapped =
        centroid.unaryExpr([size](double c) { return std::abs(c) <= tolerances::rounding * size ? 0.0 : c; });
    // With a mass the moments are taken about its centre of mass, where the weight acts.
    torqueOrigin = options.torqueOrigin.value_or(grasp.load.mass > 0.0 ? grasp.load.centreOfMass : snapped);
    if (options.characteristicLength) {
        characteristicLength = *options.characteristicLength;
    } else if (solid) {
        // About the centroid; when the torques are taken elsewhere, about that point.
        const double r = region.radiusOfGyration();
        characteristicLength = std::sqrt(r * r + (torqueOrigin - snapped).squaredNorm());
    } else {
        const std::vector<PlanarContact> contacts = planarContacts(grasp);
        double sum = 0.0;
        for (const PlanarContact& p : contacts) {
            sum += (p.point - torqueOrigin).squaredNorm();
        }
        characteristicLength = contacts.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(contacts.size()));
    }
}

GraspQuality graspQuality(const Grasp& grasp, const QualityOptions& options)
{
    Eigen::Vector2d origin;
    double rho = 0.0;
    defaultQualityScale(grasp, options, origin, rho);
    return contactQuality(planarContacts(grasp), origin, rho);
}

GraspQuality contactQuality(const std::vector<PlanarContact>& placed, const Eigen::Vector2d& torqueOrigin, double rho)
{
    GraspQuality q;
    q.torqueOrigin = torqueOrigin;
    q.characteristicLength = rho;
    if (placed.empty()) {
        q.error = "the grasp has no contacts";
        return q;
    }
    if (!(rho > 0.0) || !std::isfinite(rho)) {
        q.error = "the characteristic length rho is " + formatNumber(rho) + " m (expected > 0)";
        return q;
    }
    // The edge wrenches, and each contact's cone for the Minkowski sum.
    std::vector<std::vector<Eigen::Vector3d>> cones;
    double largest = 0.0;
    for (const PlanarContact& p : placed) {
        const auto wrench = [&](const Eigen::Vector2d& force) {
            return Eigen::Vector3d(force.x(), force.y(), cross(p.point - torqueOrigin, force) / rho);
        };
        const Eigen::Vector2d tangent(-p.normal.y(), p.normal.x());
        std::vector<Eigen::Vector3d> cone;
        if (p.friction > 0.0) {
            cone = {wrench(p.normal + p.friction * tangent), wrench(p.normal - p.friction * tangent)};
        } else {
            cone = {wrench(p.normal)};
        }
        for (const Eigen::Vector3d& w : cone) {
            q.edges.push_back(w);
            q.edgeContact.push_back(p.ref);
            largest = std::max(largest, w.norm());
        }
        cones.push_back(std::move(cone));
    }
    // Wrenches within this of the origin's facets count as touching it: rounding of the frames.
    const double tolerance = tolerances::rounding * largest;

    // Flat: the wrenches span at most a plane through the origin, or the hull of the edges is
    // flat. Qhull needs a solid.
    Eigen::Matrix<double, 3, Eigen::Dynamic> matrix(3, static_cast<Eigen::Index>(q.edges.size()));
    for (std::size_t k = 0; k < q.edges.size(); ++k) {
        matrix.col(static_cast<Eigen::Index>(k)) = q.edges[k];
    }
    const Eigen::JacobiSVD<Eigen::Matrix<double, 3, Eigen::Dynamic>> svd(matrix, Eigen::ComputeFullU);
    // Fewer than three edge wrenches (one or two frictionless contacts) span a plane at most.
    const double third = svd.singularValues().size() >= 3 ? svd.singularValues()(2) : 0.0;
    if (!(third > tolerance)) {
        const std::string load = unresisted(svd.matrixU().col(2), rho);
        q.error = "the contact wrenches span only a plane: " + load +
                  ", nor the opposite (every contact force passes through one point, or all are parallel)";
        return q;
    }
    // Force-closed: the origin strictly inside the hull of the edges, at distance epsilon_L1 from
    // its nearest facet.
    const std::vector<Facet> facets = hullFacets(q.edges);
    double epsilon = facets.empty() ? 0.0 : INFINITY;
    const Facet* worst = nullptr;
    for (const Facet& f : facets) {
        if (-f.offset < epsilon) {
            epsilon = -f.offset;
            worst = &f;
        }
    }
    if (facets.empty() || !(epsilon > tolerance)) {
        const Eigen::Vector3d u = worst != nullptr ? worst->normal : Eigen::Vector3d::UnitZ();
        q.error = unresisted(u, rho);
        return q;
    }
    q.forceClosure = true;
    q.epsilonL1 = epsilon;

    // L-infinity: the smallest support value of the Minkowski sum over its candidate facet
    // normals (a facet of a sum of polytopes in 3D is a facet of one summand, or lies along an
    // edge of each of two).
    if (static_cast<int>(cones.size()) <= maxLInfinityContacts) {
        std::vector<Eigen::Vector3d> edgeDirections;
        std::vector<int> owner;
        std::vector<Eigen::Vector3d> candidates;
        for (std::size_t i = 0; i < cones.size(); ++i) {
            const std::vector<Eigen::Vector3d>& c = cones[i];
            for (const Eigen::Vector3d& w : c) {
                edgeDirections.push_back(w);
                owner.push_back(static_cast<int>(i));
            }
            if (c.size() == 2) {
                edgeDirections.push_back(c[1] - c[0]);
                owner.push_back(static_cast<int>(i));
                candidates.push_back(c[0].cross(c[1]));
            }
        }
        for (std::size_t a = 0; a < edgeDirections.size(); ++a) {
            for (std::size_t b = a + 1; b < edgeDirections.size(); ++b) {
                if (owner[a] != owner[b]) {
                    candidates.push_back(edgeDirections[a].cross(edgeDirections[b]));
                }
            }
        }
        double best = INFINITY;
        for (const Eigen::Vector3d& c : candidates) {
            const double n = c.norm();
            if (!(n > tolerances::areaRounding * largest * largest)) {
                continue; // parallel edges: no facet direction
            }
            for (const double sign : {1.0, -1.0}) {
                const Eigen::Vector3d u = sign * c / n;
                double h = 0.0;
                for (const std::vector<Eigen::Vector3d>& cone : cones) {
                    double top = 0.0;
                    for (const Eigen::Vector3d& w : cone) {
                        top = std::max(top, u.dot(w));
                    }
                    h += top;
                    if (h >= best) {
                        break;
                    }
                }
                best = std::min(best, h);
            }
        }
        q.epsilonLInfinity = best;
    }
    return q;
}

} // namespace prehensile
