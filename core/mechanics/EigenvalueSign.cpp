#include "mechanics/EigenvalueSign.h"

#include <algorithm>
#include <cmath>

namespace prehensile {

int eigenvalueSign(const Eigen::Vector3d& eigenvalues, int k, double relativeZero)
{
    const double l = eigenvalues(k);
    if (!std::isfinite(l)) {
        return 0;
    }
    // The finite eigenvalues set the scale (a direction rigid surfaces immobilise is +inf).
    double scale = 0.0;
    for (int p = 0; p < 3; ++p) {
        if (std::isfinite(eigenvalues(p))) {
            scale = std::max(scale, std::abs(eigenvalues(p)));
        }
    }
    if (std::abs(l) <= relativeZero * scale) {
        return 0;
    }
    return l > 0.0 ? 1 : -1;
}

} // namespace prehensile
