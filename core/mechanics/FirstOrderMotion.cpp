#include "mechanics/FirstOrderMotion.h"

#include "geometry/PlacedContacts.h"

#include <algorithm>
#include <cmath>

namespace prehensile {

Eigen::Vector3d modeDisplacement(const Analysis& analysis, int mode, double amplitude)
{
    return amplitude * analysis.eigenvectors.col(mode);
}

double objectSize(const Grasp& grasp)
{
    const Eigen::Vector2d centre(grasp.objectPose.x, grasp.objectPose.y);
    double size = 0.0;
    for (const PlacedContact& pc : placedContacts(grasp)) {
        size = std::max(size, (pc.point() - centre).norm());
    }
    return size > 0.0 ? size : 1e-3;
}

Eigen::Vector3d modeDisplacementAtSize(const Analysis& analysis, int mode, double amplitude, double length)
{
    const Eigen::Vector3d v = analysis.eigenvectors.col(mode);
    const double reach = std::hypot(std::hypot(v.x(), v.y()), length * v.z());
    return reach > 0.0 ? Eigen::Vector3d(amplitude / reach * v) : Eigen::Vector3d::Zero();
}

std::vector<FingerDisplacement> firstOrderDisplacement(const Analysis& analysis, const Eigen::Vector3d& eps)
{
    std::vector<FingerDisplacement> d(analysis.fingers.size());
    for (std::size_t i = 0; i < analysis.fingers.size(); ++i) {
        const FingerAnalysis& fa = analysis.fingers[i];
        const Eigen::Index na = 2 * static_cast<Eigen::Index>(fa.contacts.size());
        const Eigen::VectorXd w = fa.q.transpose() * eps; // eq. (30): w = Q_i^T eps_o
        d[i].alpha = w.head(na);
        d[i].beta = w.tail(w.size() - na);
    }
    return d;
}

GraspPlacement firstOrderPlacement(const Grasp& grasp, const Analysis& analysis, const Eigen::Vector3d& eps)
{
    return placeGrasp(grasp, eps, firstOrderDisplacement(analysis, eps));
}

} // namespace prehensile
