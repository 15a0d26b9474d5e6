#pragma once

#include "model/ContactRef.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// The area, first moment and polar second moment of the region an outline encloses, in the
/// outline frame, exactly: Green's theorem over its segments and arcs (an arc adds its chord and
/// the circular segment between chord and arc), or the ellipse's closed form.
struct RegionMoments {
    double area = 0.0;                               ///< m^2
    Eigen::Vector2d first = Eigen::Vector2d::Zero(); ///< integral of (x, y) dA, m^3
    double polar = 0.0;                              ///< integral of x^2 + y^2 dA about the frame origin, m^4

    Eigen::Vector2d centroid() const { return first / area; }
    /// sqrt(J_c / A) with J_c the polar moment about the centroid, m.
    double radiusOfGyration() const;
};
RegionMoments regionMoments(const ObjectShape& shape);

/// Where torques are taken and how they are scaled against forces (Ferrari and Canny): a contact
/// wrench is (f_x, f_y, m / rho) with m the moment about `torqueOrigin`.
struct QualityOptions {
    /// Object frame. Default: the centre of mass when the object has a mass (Grasp::load), else
    /// the centroid of the outline's region (a uniform object's centre of mass), or the
    /// object-frame origin without an outline.
    std::optional<Eigen::Vector2d> torqueOrigin;
    /// rho, m. Default: the radius of gyration of the outline's region about its centroid, or
    /// without an outline the root mean square distance of the contacts from the torque origin.
    std::optional<double> characteristicLength;
};

/// Force closure and Ferrari and Canny's epsilon of a grasp (docs/analysis.md, "Grasp quality"),
/// from the contact points, normals and friction coefficients, in the object frame. A contact
/// with friction mu pushes anywhere in its planar cone, whose two edges are n +- mu t per newton
/// of normal force; without friction only along n. Epsilon is the radius of the largest ball
/// about the origin of wrench space inside the set of wrenches the contacts can apply with
///   L1:        normal forces summing to at most 1 (the convex hull of the edge wrenches);
///   L-infinity: every normal force at most 1 (the Minkowski sum of the contacts' cones cut at 1);
/// in newtons per newton of normal force (wrench (f_x, f_y, m / rho)). Both are 0 when the grasp
/// is not force-closed and positive when it is. The stiffness analysis does not enter.
struct GraspQuality {
    bool forceClosure = false;
    double epsilonL1 = 0.0;
    /// Computed for up to maxLInfinityContacts contacts (its cost grows as the cube of the count).
    std::optional<double> epsilonLInfinity;
    Eigen::Vector2d torqueOrigin = Eigen::Vector2d::Zero(); ///< object frame, m
    double characteristicLength = 0.0;                      ///< rho, m
    /// The edge wrenches (f_x, f_y, m / rho), two per contact with friction, one without.
    std::vector<Eigen::Vector3d> edges;
    /// edgeContact[k]: the contact of edges[k], in the order of contactWrenches.
    std::vector<ContactRef> edgeContact;
    /// Why the grasp is not force-closed, in words (empty when it is).
    std::string error;
};

inline constexpr int maxLInfinityContacts = 256;

/// A contact as quality sees it, in the object frame: where the force acts, its direction (unit:
/// the link pushes the object along it) and mu.
struct PlanarContact {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
    double friction = 0.0;
    ContactRef ref;
};

/// The grasp's contacts in the object frame, in the order of contactWrenches.
std::vector<PlanarContact> planarContacts(const Grasp& grasp);

/// The torque origin and rho of QualityOptions' defaults for the grasp.
void defaultQualityScale(const Grasp& grasp, const QualityOptions& options, Eigen::Vector2d& torqueOrigin,
                         double& characteristicLength);

/// Force closure and epsilon of contacts, torques about `torqueOrigin` scaled by 1 / rho.
GraspQuality contactQuality(const std::vector<PlanarContact>& contacts, const Eigen::Vector2d& torqueOrigin,
                            double rho);

GraspQuality graspQuality(const Grasp& grasp, const QualityOptions& options = {});

} // namespace prehensile
