#include "mechanics/LoadedEquilibrium.h"

#include "mechanics/Load.h"
#include "mechanics/LoadedEquilibriumSolver.h"
#include <cmath>

namespace prehensile {

void loadDerivatives(const Grasp& grasp, const Eigen::Vector3d& eps, Eigen::Vector3d& gradient,
                     Eigen::Matrix3d& hessian)
{
    // V = -m g_o . ((x, y) + R(zeta) c) - F . (x, y) - M zeta (Load.h)
    const ObjectLoad& load = grasp.load;
    const Eigen::Vector2d weight = load.mass * gravityInObjectFrame(grasp);
    const double c = std::cos(eps.z());
    const double s = std::sin(eps.z());
    const Eigen::Vector2d& p = load.centreOfMass;
    const Eigen::Vector2d turned(c * p.x() - s * p.y(), s * p.x() + c * p.y()); // R(zeta) c
    const Eigen::Vector2d turnedRate(-turned.y(), turned.x());                  // R'(zeta) c
    gradient.head<2>() = -weight - load.externalWrench.head<2>();
    gradient.z() = -weight.dot(turnedRate) - load.externalWrench.z();
    hessian.setZero();
    hessian(2, 2) = weight.dot(turned); // -m g_o . R''(zeta) c, R'' = -R
}

LoadedEquilibrium loadedEquilibrium(const Grasp& grasp, const Analysis& analysis, const Eigen::Vector3d& applied,
                                    const MinimizeOptions& options, const Eigen::Vector3d* start)
{
    return LoadedEquilibriumSolver(grasp, analysis, options).solve(applied, start);
}

} // namespace prehensile
