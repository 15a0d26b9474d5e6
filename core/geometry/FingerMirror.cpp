#include "geometry/FingerMirror.h"

#include <cmath>

namespace prehensile {

namespace {

void mirrorContact(Contact& c)
{
    c.side = c.side == Side::Left ? Side::Right : Side::Left;
    c.normalTilt = -c.normalTilt;
    // S_p is in Lf: mirrored, its y axis and its turning sense flip, so S_p becomes D S_p D with
    // D = diag(1, -1, -1): the x-y and x-zeta couplings change sign, y-zeta keeps it.
    c.surfaceStiffness(0, 1) = -c.surfaceStiffness(0, 1);
    c.surfaceStiffness(1, 0) = -c.surfaceStiffness(1, 0);
    c.surfaceStiffness(0, 2) = -c.surfaceStiffness(0, 2);
    c.surfaceStiffness(2, 0) = -c.surfaceStiffness(2, 0);
}

} // namespace

Finger mirroredFinger(const Grasp& grasp, const Finger& finger)
{
    // The mirror line: through the object origin along the object's y axis, at angle phi.
    const double phi = grasp.objectPose.theta + 0.5 * std::acos(-1.0);
    const Eigen::Vector2d o(grasp.objectPose.x, grasp.objectPose.y);
    const Eigen::Vector2d d(std::cos(phi), std::sin(phi));
    const Eigen::Vector2d p = Eigen::Vector2d(finger.base.x, finger.base.y) - o;
    const Eigen::Vector2d reflected = o + 2.0 * p.dot(d) * d - p;
    Finger m = finger;
    m.base = {reflected.x(), reflected.y(), std::remainder(2.0 * phi - finger.base.theta, 2.0 * std::acos(-1.0))};
    for (Contact& c : m.baseContacts) {
        mirrorContact(c);
    }
    for (Joint& j : m.joints) {
        j.offsetAngle = -j.offsetAngle;
        if (j.type == JointType::Revolute) {
            j.initialValue = -j.initialValue;
            // The limits mirror with q: [q_min, q_max] becomes [-q_max, -q_min].
            const double lower = -j.maxValue;
            j.maxValue = -j.minValue;
            j.minValue = lower;
        }
        j.closingDirection = j.type == JointType::Revolute ? -j.closingDirection : j.closingDirection;
        for (Contact& c : j.link.contacts) {
            mirrorContact(c);
        }
    }
    return m;
}

} // namespace prehensile
