#pragma once

// The reference the analytic derivatives are checked against: the explicit energy of eq. (20)
// differentiated by central finite differences, and the Schur complement of eq. (30)-(31).

#include "mechanics/Energy.h"
#include "model/Grasp.h"

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace prehensile::test {

/// Finger energy as a function of z = (eps, alpha, beta).
inline std::function<double(const Eigen::VectorXd&)> fingerEnergyOfZ(const Grasp& g, int finger)
{
    const Finger& f = g.fingers[static_cast<std::size_t>(finger)];
    const int na = alphaCount(f);
    const int nb = static_cast<int>(f.joints.size());
    return [&g, finger, na, nb](const Eigen::VectorXd& z) {
        return fingerEnergy(g, finger, z.head<3>(), z.segment(3, na), z.segment(3 + na, nb));
    };
}

inline int fingerVariableCount(const Finger& f)
{
    return 3 + alphaCount(f) + static_cast<int>(f.joints.size());
}

/// Central-difference gradient at z = 0, Richardson-extrapolated (error O(h^4)).
inline Eigen::VectorXd gradientFD(const std::function<double(const Eigen::VectorXd&)>& u, int n, double h = 3e-5)
{
    auto diff = [&](double step) {
        Eigen::VectorXd gr(n);
        for (int a = 0; a < n; ++a) {
            Eigen::VectorXd p = Eigen::VectorXd::Zero(n);
            Eigen::VectorXd m = Eigen::VectorXd::Zero(n);
            p(a) = step;
            m(a) = -step;
            gr(a) = (u(p) - u(m)) / (2.0 * step);
        }
        return gr;
    };
    return (4.0 * diff(h / 2.0) - diff(h)) / 3.0;
}

/// Central-difference Hessian at z = 0, Richardson-extrapolated (error O(h^4)).
inline Eigen::MatrixXd hessianFD(const std::function<double(const Eigen::VectorXd&)>& u, int n, double h = 3e-5)
{
    auto diff = [&](double s) {
        Eigen::MatrixXd hs(n, n);
        const double u0 = u(Eigen::VectorXd::Zero(n));
        for (int a = 0; a < n; ++a) {
            Eigen::VectorXd p = Eigen::VectorXd::Zero(n);
            p(a) = s;
            hs(a, a) = (u(p) - 2.0 * u0 + u(-p)) / (s * s);
            for (int b = a + 1; b < n; ++b) {
                Eigen::VectorXd pp = Eigen::VectorXd::Zero(n);
                Eigen::VectorXd pm = Eigen::VectorXd::Zero(n);
                pp(a) = s;
                pp(b) = s;
                pm(a) = s;
                pm(b) = -s;
                const double v = (u(pp) - u(pm) - u(-pm) + u(-pp)) / (4.0 * s * s);
                hs(a, b) = v;
                hs(b, a) = v;
            }
        }
        return hs;
    };
    return (4.0 * diff(h / 2.0) - diff(h)) / 3.0;
}

struct OracleFinger {
    Eigen::MatrixXd uzz;      ///< full Hessian of U_iq in z = (eps, alpha, beta)
    Eigen::VectorXd gradient; ///< dU_iq/dz at 0
    Eigen::MatrixXd q;        ///< Q_i (eq. (30)) from the blocks of uzz
    Eigen::Matrix3d h;        ///< H_i (eq. (31)) from the blocks of uzz
};

inline OracleFinger oracleFinger(const Grasp& g, int finger, double step = 3e-5)
{
    const int n = fingerVariableCount(g.fingers[static_cast<std::size_t>(finger)]);
    const auto u = fingerEnergyOfZ(g, finger);
    OracleFinger o;
    o.uzz = hessianFD(u, n, step);
    o.gradient = gradientFD(u, n, step);
    const int m = n - 3;
    if (m == 0) {
        o.q.resize(3, 0);
        o.h = o.uzz.topLeftCorner<3, 3>();
        return o;
    }
    const Eigen::MatrixXd bw = o.uzz.topRightCorner(3, m);
    const Eigen::MatrixXd cww = o.uzz.bottomRightCorner(m, m);
    o.q = -bw * cww.inverse();                                // eq. (30)
    o.h = o.uzz.topLeftCorner<3, 3>() + o.q * bw.transpose(); // eq. (31)
    return o;
}

/// H^fs of the whole grasp from the oracle (eq. (33)).
inline Eigen::Matrix3d oracleStiffness(const Grasp& g, double step = 3e-5)
{
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < g.fingers.size(); ++i) {
        h += oracleFinger(g, static_cast<int>(i), step).h;
    }
    return h;
}

} // namespace prehensile::test
