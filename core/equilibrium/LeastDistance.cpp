#include "equilibrium/LeastDistance.h"

#include "model/Tolerances.h"

#include <Eigen/QR>
#include <algorithm>
#include <limits>
#include <vector>

namespace prehensile {

Eigen::VectorXd nonNegativeLeastSquares(const Eigen::MatrixXd& e, const Eigen::VectorXd& f)
{
    const Eigen::Index n = e.cols();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    if (n == 0) {
        return x;
    }
    std::vector<bool> passive(static_cast<std::size_t>(n), false);
    const double tolerance = 10.0 * std::numeric_limits<double>::epsilon() * e.cwiseAbs().colwise().sum().maxCoeff() *
                             static_cast<double>(std::max(e.rows(), n));
    auto solvePassive = [&](Eigen::VectorXd& z) {
        std::vector<Eigen::Index> idx;
        for (Eigen::Index j = 0; j < n; ++j) {
            if (passive[static_cast<std::size_t>(j)]) {
                idx.push_back(j);
            }
        }
        Eigen::MatrixXd ep(e.rows(), static_cast<Eigen::Index>(idx.size()));
        for (std::size_t k = 0; k < idx.size(); ++k) {
            ep.col(static_cast<Eigen::Index>(k)) = e.col(idx[k]);
        }
        const Eigen::VectorXd zp = ep.colPivHouseholderQr().solve(f);
        z = Eigen::VectorXd::Zero(n);
        for (std::size_t k = 0; k < idx.size(); ++k) {
            z(idx[k]) = zp(static_cast<Eigen::Index>(k));
        }
    };
    const int maxIterations = 30 * static_cast<int>(n) + 30;
    for (int iteration = 0; iteration < maxIterations; ++iteration) {
        const Eigen::VectorXd w = e.transpose() * (f - e * x);
        Eigen::Index best = -1;
        for (Eigen::Index j = 0; j < n; ++j) {
            if (!passive[static_cast<std::size_t>(j)] && w(j) > tolerance && (best < 0 || w(j) > w(best))) {
                best = j;
            }
        }
        if (best < 0) {
            break; // Kuhn-Tucker conditions hold
        }
        passive[static_cast<std::size_t>(best)] = true;
        for (int inner = 0; inner < maxIterations; ++inner) {
            Eigen::VectorXd z;
            solvePassive(z);
            bool allPositive = true;
            for (Eigen::Index j = 0; j < n; ++j) {
                allPositive = allPositive && (!passive[static_cast<std::size_t>(j)] || z(j) > 0.0);
            }
            if (allPositive) {
                x = z;
                break;
            }
            // Step from x towards z until the first passive variable reaches zero.
            double alpha = 1.0;
            for (Eigen::Index j = 0; j < n; ++j) {
                if (passive[static_cast<std::size_t>(j)] && z(j) <= 0.0) {
                    alpha = std::min(alpha, x(j) / (x(j) - z(j)));
                }
            }
            x += alpha * (z - x);
            for (Eigen::Index j = 0; j < n; ++j) {
                if (passive[static_cast<std::size_t>(j)] && x(j) <= tolerance) {
                    passive[static_cast<std::size_t>(j)] = false;
                    x(j) = 0.0;
                }
            }
        }
    }
    return x;
}

std::optional<Eigen::VectorXd> leastDistance(const Eigen::MatrixXd& g, const Eigen::VectorXd& h)
{
    const Eigen::Index m = g.rows();
    const Eigen::Index k = g.cols();
    if (m == 0) {
        return Eigen::VectorXd::Zero(k);
    }
    // Scaled to unit size first: G by its largest row norm (the same constraints, a row of
    // rounding noise stays noise beside the others) and h by its largest |h_i| (the least-distance
    // point of G x >= h / s is x / s). The NNLS below certifies infeasibility by a residual that
    // falls like 1 / |x| and loses digits like |x|^2 (Lawson and Hanson: ||r||^2 = 1 / (1 + |x|^2)):
    // unscaled, a load of 1e4 N on forces of 1 N made both tests below (the residual and the
    // slack) decide by rounding, and balance failed at 1000 kg while 2000 kg balanced.
    const double rowSize = g.rowwise().norm().maxCoeff();
    const double boundSize = h.cwiseAbs().maxCoeff();
    if (!(boundSize > 0.0)) {
        return Eigen::VectorXd::Zero(k); // every bound is 0: x = 0 holds them
    }
    if (!(rowSize > 0.0)) {
        return h.maxCoeff() > 0.0 ? std::nullopt : std::optional<Eigen::VectorXd>(Eigen::VectorXd::Zero(k));
    }
    const Eigen::MatrixXd scaledG = g / rowSize;
    const Eigen::VectorXd scaledH = h / boundSize; // x = (boundSize / rowSize) x' with scaledG x' >= scaledH
    // min || [G^T; h^T] u - (0, ..., 0, 1) ||, u >= 0.
    Eigen::MatrixXd e(k + 1, m);
    e.topRows(k) = scaledG.transpose();
    e.row(k) = scaledH.transpose();
    Eigen::VectorXd f = Eigen::VectorXd::Zero(k + 1);
    f(k) = 1.0;
    const Eigen::VectorXd u = nonNegativeLeastSquares(e, f);
    const Eigen::VectorXd r = e * u - f;
    if (r.norm() <= tolerances::rounding || !(r(k) < 0.0)) {
        return std::nullopt;
    }
    const Eigen::VectorXd x = -r.head(k) / r(k);
    // A feasible problem gives a feasible x; rounding aside, anything else is infeasibility.
    const Eigen::VectorXd slack = scaledG * x - scaledH;
    const double scale = 1.0 + scaledH.cwiseAbs().maxCoeff() + (scaledG.cwiseAbs() * x.cwiseAbs()).maxCoeff();
    if (slack.minCoeff() < -tolerances::relativeZero * scale) {
        return std::nullopt;
    }
    return Eigen::VectorXd(x * (boundSize / rowSize));
}

} // namespace prehensile
