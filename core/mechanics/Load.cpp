#include "mechanics/Load.h"

#include "geometry/Transform2.h"

namespace prehensile {

Eigen::Vector2d gravityInObjectFrame(const Grasp& grasp)
{
    const Transform2 pose = fromPose(grasp.objectPose);
    return pose.topLeftCorner<2, 2>().transpose() * grasp.load.gravity;
}

LoadTerms loadTerms(const Grasp& grasp)
{
    LoadTerms t;
    const ObjectLoad& load = grasp.load;
    const Eigen::Vector2d weight = load.mass * gravityInObjectFrame(grasp); // N, object frame
    const Eigen::Vector2d& c = load.centreOfMass;
    t.wrench.head<2>() = weight + load.externalWrench.head<2>();
    t.wrench.z() = c.x() * weight.y() - c.y() * weight.x() + load.externalWrench.z();
    t.gradient = -t.wrench;
    t.stiffness(2, 2) = weight.dot(c);
    return t;
}

double loadEnergy(const Grasp& grasp, const Eigen::Vector3d& eps)
{
    const ObjectLoad& load = grasp.load;
    const Transform2 drawn = fromPose(grasp.objectPose);
    const Transform2 moved = drawn * translationRotation(eps.x(), eps.y(), eps.z());
    const Eigen::Vector2d comDrawn = drawn.topLeftCorner<2, 2>() * load.centreOfMass + drawn.topRightCorner<2, 1>();
    const Eigen::Vector2d comMoved = moved.topLeftCorner<2, 2>() * load.centreOfMass + moved.topRightCorner<2, 1>();
    // The external force is fixed in space along the drawn object axes, applied at the object origin.
    const Eigen::Vector2d originDrawn = drawn.topRightCorner<2, 1>();
    const Eigen::Vector2d originMoved = moved.topRightCorner<2, 1>();
    const Eigen::Vector2d forceBase = drawn.topLeftCorner<2, 2>() * load.externalWrench.head<2>();
    const double gravityWork = load.mass * load.gravity.dot(comMoved - comDrawn);
    const double externalWork = forceBase.dot(originMoved - originDrawn) + load.externalWrench.z() * eps.z();
    return -gravityWork - externalWork;
}

} // namespace prehensile
