#include "mechanics/FirstOrderMotion.h"

namespace prehensile {

Eigen::Vector3d modeDisplacement(const Analysis& analysis, int mode, double amplitude)
{
    return amplitude * analysis.eigenvectors.col(mode);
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
