// The words and units of an analysis: verdict names, parameter paths and units, a displacement
// described in words.

#include "mechanics/Analysis.h"
#include "model/EnumNames.h"
#include "model/PartPath.h"
#include "model/Tolerances.h"

#include <cmath>
#include <cstdio>

namespace prehensile {

const char* verdictName(Verdict v)
{
    static constexpr EnumName<Verdict> names[] = {
        {Verdict::Stable, "stable"},         {Verdict::Marginal, "marginal"},
        {Verdict::Unstable, "unstable"},     {Verdict::NotInEquilibrium, "not in equilibrium"},
        {Verdict::Unresolved, "unresolved"}, {Verdict::Degenerate, "degenerate"}};
    return nameOf(names, v, "degenerate");
}

std::string parameterPath(const Sensitivity& s)
{
    if (s.kind == ParameterKind::JointStiffness) {
        return jointPath(s.finger, s.joint) + ".stiffness";
    }
    if (s.kind == ParameterKind::JointCoupling) {
        return jointStiffnessPath(s.finger, s.joint, s.index);
    }
    if (s.kind == ParameterKind::TendonStiffness) {
        return tendonPath(s.finger, s.index) + ".stiffness";
    }
    if (s.kind == ParameterKind::SynergyStiffness) {
        return synergyStiffnessPath(s.index);
    }
    const std::string base = contactPath(s.finger, s.joint, s.contact);
    switch (s.kind) {
    case ParameterKind::KappaObject:
        return base + ".kappa_o";
    case ParameterKind::KappaFinger:
        return base + ".kappa_f";
    case ParameterKind::SurfaceStiffnessX:
        return base + ".surface_stiffness.x";
    case ParameterKind::SurfaceStiffnessY:
        return base + ".surface_stiffness.y";
    case ParameterKind::SurfaceStiffnessZeta:
        return base + ".surface_stiffness.zeta";
    case ParameterKind::JointStiffness:
    case ParameterKind::JointCoupling:
    case ParameterKind::TendonStiffness:
    case ParameterKind::SynergyStiffness:
        break;
    }
    return base;
}

const char* parameterUnit(const Sensitivity& s, const Grasp& grasp)
{
    switch (s.kind) {
    case ParameterKind::KappaObject:
    case ParameterKind::KappaFinger:
        return "1/m";
    case ParameterKind::JointStiffness:
        return grasp.fingers.at(s.finger).joints.at(s.joint).type == JointType::Revolute ? "Nm/rad" : "N/m";
    case ParameterKind::SurfaceStiffnessX:
    case ParameterKind::SurfaceStiffnessY:
        return "N/m";
    case ParameterKind::SurfaceStiffnessZeta:
        return "Nm/rad";
    case ParameterKind::JointCoupling: {
        // K_ab couples a torque (or force) of joint a to the motion of joint b
        const Finger& f = grasp.fingers.at(static_cast<std::size_t>(s.finger));
        const bool ra = f.joints.at(static_cast<std::size_t>(s.joint)).type == JointType::Revolute;
        const bool rb = f.joints.at(static_cast<std::size_t>(s.index)).type == JointType::Revolute;
        return ra && rb ? "Nm/rad" : !ra && !rb ? "N/m" : "N/rad";
    }
    case ParameterKind::TendonStiffness:
        return "N/m";
    case ParameterKind::SynergyStiffness:
        return "Nm/rad";
    }
    return "";
}

std::string describeDisplacement(const Eigen::Vector3d& eps, double size)
{
    const Eigen::Vector2d v = eps.head<2>();
    const double turn = eps.z();
    char text[160];
    if (std::abs(turn) * 1000.0 * size < v.norm() || turn == 0.0) {
        const Eigen::Vector2d u = v.norm() > 0.0 ? Eigen::Vector2d(v / v.norm()) : Eigen::Vector2d::Zero();
        std::snprintf(text, sizeof text, "sliding along (%.3g, %.3g)", u.x() == 0.0 ? 0.0 : u.x(),
                      u.y() == 0.0 ? 0.0 : u.y());
        return text;
    }
    // v + zeta x c = 0: the centre c = (-v_y, v_x) / zeta
    const Eigen::Vector2d c(-v.y() / turn, v.x() / turn);
    if (c.norm() <= tolerances::centreAtOrigin * size) {
        return "turning about the object origin";
    }
    return "turning about (" + formatNumber(c.x()) + ", " + formatNumber(c.y()) + ") m of the object frame";
}

} // namespace prehensile
