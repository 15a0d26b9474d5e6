#pragma once

#include "model/Pose2.h"

#include <Eigen/Core>
#include <cmath>

namespace prehensile {

/// Planar homogeneous transforms (Appendix A, eqs. (42)-(43)).
using Transform2 = Eigen::Matrix3d;
/// A planar twist (v_x, v_y, omega): the first-order motion of a frame, in some frame.
using Twist2 = Eigen::Vector3d;

/// Omega = Rot(pi/2).
inline Eigen::Matrix2d omegaMatrix()
{
    Eigen::Matrix2d o;
    o << 0.0, -1.0, 1.0, 0.0;
    return o;
}

/// A_t(p): pure translation.
inline Transform2 translation(const Eigen::Vector2d& p)
{
    Transform2 a = Transform2::Identity();
    a(0, 2) = p.x();
    a(1, 2) = p.y();
    return a;
}

/// A_r(zeta): pure rotation.
inline Transform2 rotation(double zeta)
{
    // cos(+-0) = 1 and sin(+-0) = +-0 exactly: an unturned frame (most bases and object poses)
    // needs no call to the library for them.
    const double c = zeta == 0.0 ? 1.0 : std::cos(zeta);
    const double s = zeta == 0.0 ? zeta : std::sin(zeta);
    Transform2 a = Transform2::Identity();
    a(0, 0) = c;
    a(0, 1) = -s;
    a(1, 0) = s;
    a(1, 1) = c;
    return a;
}

/// A_tr(x, y, zeta) = A_t(x, y) A_r(zeta).
inline Transform2 translationRotation(double x, double y, double zeta)
{
    Transform2 a = rotation(zeta);
    a(0, 2) = x;
    a(1, 2) = y;
    return a;
}

inline Transform2 fromPose(const Pose2& p)
{
    return translationRotation(p.x, p.y, p.theta);
}

/// Inverse of a rigid transform.
inline Transform2 rigidInverse(const Transform2& a)
{
    Transform2 inv = Transform2::Identity();
    const Eigen::Matrix2d rt = a.topLeftCorner<2, 2>().transpose();
    inv.topLeftCorner<2, 2>() = rt;
    inv.topRightCorner<2, 1>() = -rt * a.topRightCorner<2, 1>();
    return inv;
}

/// Pose coordinates (x, y, zeta) of a rigid transform: the inverse of A_tr.
inline Eigen::Vector3d poseCoordinates(const Transform2& a)
{
    return {a(0, 2), a(1, 2), std::atan2(a(1, 0), a(0, 0))};
}

/// Ad_g: a twist given in the frame of g, expressed in g's parent frame.
/// (v, omega) -> (R v - omega Omega p, omega); for a twist of pure rotation this is the paper's
/// B matrix, ^aB_b v_zeta = (-Omega ^a p_b, 1).
inline Twist2 adjoint(const Transform2& g, const Twist2& xi)
{
    const Eigen::Matrix2d r = g.topLeftCorner<2, 2>();
    const Eigen::Vector2d p = g.topRightCorner<2, 1>();
    Twist2 out;
    out.head<2>() = r * xi.head<2>() - xi.z() * (omegaMatrix() * p);
    out.z() = xi.z();
    return out;
}

/// Sliding by arc length alpha along a surface of curvature kappa whose contact frame has its x
/// axis on the outward normal, eqs. (14)-(15): A_kappa A_r(kappa alpha) A_kappa^-1 with
/// A_kappa = A_t(-u1 / kappa); for kappa = 0 the limit, a translation A_t(alpha u2).
inline Transform2 surfaceSlide(double kappa, double alpha)
{
    if (kappa == 0.0) {
        return translation(Eigen::Vector2d(0.0, alpha));
    }
    const double r = 1.0 / kappa;
    const double phi = kappa * alpha;
    // A_t(-r u1) A_r(phi) A_t(r u1) = A_r(phi) with translation -r u1 + Rot(phi) r u1.
    Transform2 a = rotation(phi);
    a(0, 2) = -r + r * std::cos(phi);
    a(1, 2) = r * std::sin(phi);
    return a;
}

} // namespace prehensile
