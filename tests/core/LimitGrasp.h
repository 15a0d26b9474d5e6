#pragma once

// A grasp at every limit of the project file: 16 fingers of 10 revolute joints, 8 contacts on
// every link and 8 palm contacts per finger (1,408 contacts), and a rounded-polygon outline of
// 256 vertices. Valid (it loads and saves), analysable, and built by formula so that tests and
// benchmarks open the same grasp.

#include "io/ProjectFile.h"
#include "model/Grasp.h"

#include <cmath>
#include <numbers>
#include <string>

namespace prehensile::test {

inline Grasp limitGrasp()
{
    constexpr double pi = std::numbers::pi;
    Grasp g;
    g.name = "every limit: 16 x 10 x 8 contacts, 256-vertex outline";
    g.objectPose = {0.0, 0.0, 0.0};
    g.objectShape.kind = OutlineKind::RoundedPolygon;
    g.objectShape.radius = 0.001;
    const int vertices = static_cast<int>(maxOutlineVertices);
    for (int k = 0; k < vertices; ++k) {
        const double a = 2.0 * pi * k / vertices;
        const double r = 0.04 * (1.0 + 0.05 * std::cos(6.0 * a)); // a gently lobed disc
        g.objectShape.vertices.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    auto contact = [](double position, Side side) {
        Contact c;
        c.position = position;
        c.side = side;
        c.surfaceOffset = 0.003;
        c.kappaFinger = 150.0;
        c.kappaObject = 25.0;
        c.surfaceStiffness = Eigen::Vector3d(800.0, 600.0, 5.0).asDiagonal();
        c.normalForce = 0.5;
        return c;
    };
    for (int f = 0; f < GraspLimits::maxFingers; ++f) {
        Finger finger;
        finger.name = "finger " + std::to_string(f);
        const double a = 2.0 * pi * f / GraspLimits::maxFingers;
        finger.base = {0.12 * std::cos(a), 0.12 * std::sin(a), a + pi};
        for (int k = 0; k < GraspLimits::maxContactsPerLink; ++k) {
            finger.baseContacts.push_back(contact(0.001 * (k + 1), k % 2 == 0 ? Side::Left : Side::Right));
        }
        for (int j = 0; j < GraspLimits::maxJoints; ++j) {
            Joint joint;
            joint.type = JointType::Revolute;
            joint.initialValue = j == 0 ? 0.0 : 0.12;
            joint.stiffness = 5.0;
            joint.link.length = 0.008;
            joint.link.thickness = 0.004;
            for (int k = 0; k < GraspLimits::maxContactsPerLink; ++k) {
                joint.link.contacts.push_back(contact(0.008 * (k + 0.5) / GraspLimits::maxContactsPerLink, Side::Left));
            }
            finger.joints.push_back(joint);
        }
        g.fingers.push_back(finger);
    }
    return g;
}

} // namespace prehensile::test
