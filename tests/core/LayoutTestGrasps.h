#pragma once

#include "TestGrasps.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace prehensile::test {

/// The paper example with its stadium outline (docs/paper-notes.md): two end semicircles of radius 10 mm
/// centred at c_1, c_2 = (+-10 mm, 15 sqrt2 mm), i.e. at (+-10 mm, 0) in the object frame. The
/// outline is part of the example's one definition (model/PaperExample).
inline Grasp paperExampleWithOutline()
{
    return paperExample();
}

/// A contact with the paper's stiffnesses.
inline Contact layoutContact(double position, Side side, double offset, double kappaF, double kappaO, double force)
{
    Contact c;
    c.position = position;
    c.side = side;
    c.surfaceOffset = offset;
    c.kappaFinger = kappaF;
    c.kappaObject = kappaO;
    c.surfaceStiffness = Eigen::Vector3d(500.0, 500.0, 10.0).asDiagonal();
    c.normalForce = force;
    return c;
}

inline Joint layoutJoint(double q0, double length, double thickness)
{
    Joint j;
    j.type = JointType::Revolute;
    j.initialValue = q0;
    j.stiffness = 10.0;
    j.link.length = length;
    j.link.thickness = thickness;
    return j;
}

/// A hand of `fingers` fingers of `joints` revolute joints each round a disc of radius r at the
/// origin: finger i starts below the disc at angle 2 pi i / fingers and curls round it, one
/// contact per link pressing on the disc. Used by the layout benchmark.
inline Grasp envelopingHand(int fingers, int joints, double r = 0.03)
{
    Grasp g;
    g.name = "enveloping hand";
    g.objectShape.kind = OutlineKind::Circle;
    g.objectShape.radius = r;
    const double thickness = 0.008;
    const double offset = 0.005; // contact surface 5 mm from the link axis, link body 4 mm
    const double axisRadius = r + offset;
    // Each link is a chord whose middle is tangent to the circle of radius axisRadius, spanning
    // the angle `step`; fingers are half a step apart.
    const double step = 2.0 * std::numbers::pi / (fingers * (joints + 0.5));
    const double half = std::tan(0.5 * step) * axisRadius;
    for (int i = 0; i < fingers; ++i) {
        Finger f;
        const double start = 2.0 * std::numbers::pi * i / fingers;
        // First joint on the circle of radius axisRadius / cos(step/2) at angle start.
        const double jointRadius = axisRadius / std::cos(0.5 * step);
        f.base = {jointRadius * std::cos(start), jointRadius * std::sin(start), 0.0};
        for (int j = 0; j < joints; ++j) {
            // Link direction: tangent, counter-clockwise, at the middle angle of its chord.
            const double middle = start + (j + 0.5) * step;
            const double absolute = middle + std::numbers::pi / 2.0;
            const double q0 = j == 0 ? absolute : step;
            Joint joint = layoutJoint(q0, 2.0 * half, thickness);
            joint.link.contacts.push_back(layoutContact(half, Side::Left, offset, 0.0, 1.0 / r, 1.0));
            f.joints.push_back(joint);
        }
        g.fingers.push_back(f);
    }
    return g;
}

} // namespace prehensile::test
