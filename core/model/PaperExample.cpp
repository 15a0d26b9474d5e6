#include "model/PaperExample.h"

#include <Eigen/Core>
#include <numbers>

namespace prehensile {

Grasp paperExample()
{
    const double deg = std::numbers::pi / 180.0;
    Grasp g;
    g.name = "Paper example (Section 6)";
    g.description = "Two fingers, two revolute joints each, enveloping a stadium: the numerical example of Yamada "
                    "and Yamamoto, Section 6 (Figure 3), as reconstructed in the reading notes. H^fs reproduces "
                    "eq. (41).";
    g.objectPose = {0.0, 0.015 * std::numbers::sqrt2, 0.0};
    g.objectShape.kind = OutlineKind::Stadium;
    g.objectShape.radius = 0.010;
    g.objectShape.length = 0.020;
    for (int i = 0; i < 2; ++i) {
        const double mirror = i == 0 ? 1.0 : -1.0;
        Finger f;
        f.name = i == 0 ? "right" : "left";
        f.base = {0.010 * mirror, 0.0, 0.0};
        for (int j = 0; j < 2; ++j) {
            Joint joint;
            joint.type = JointType::Revolute;
            joint.initialValue = j == 0 ? (i == 0 ? 45.0 : 135.0) * deg : 90.0 * mirror * deg;
            joint.stiffness = 10.0;
            joint.link.length = 0.030;
            joint.link.thickness = 0.008;
            Contact c;
            c.position = 0.015;
            c.side = i == 0 ? Side::Left : Side::Right;
            c.surfaceOffset = 0.005;
            c.kappaObject = 100.0;
            c.kappaFinger = 200.0;
            c.surfaceStiffness = Eigen::Vector3d(500.0, 500.0, 10.0).asDiagonal();
            c.normalForce = 2.0;
            joint.link.contacts.push_back(c);
            f.joints.push_back(joint);
        }
        g.fingers.push_back(f);
    }
    return g;
}

} // namespace prehensile
