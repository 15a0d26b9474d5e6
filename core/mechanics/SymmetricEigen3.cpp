#include "mechanics/SymmetricEigen3.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Jacobi>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace prehensile {

namespace {

/// Below this, a sum of squares of scaled entries may have lost digits to underflow.
constexpr double tinySquare = 1e-290;

/// c = p / r, s = -q / r with r = sqrt(p^2 + q^2): Eigen's makeGivens (G^T (p, q) = (r, 0)),
/// with one division.
void givens(double p, double q, double& c, double& s)
{
    const double squares = p * p + q * q;
    if (squares > tinySquare) {
        const double inv = 1.0 / std::sqrt(squares);
        c = p * inv;
        s = -q * inv;
        return;
    }
    Eigen::JacobiRotation<double> rot;
    rot.makeGivens(p, q);
    c = rot.c();
    s = rot.s();
}

bool eigenFallback(const Eigen::Matrix3d& matrix, Eigen::Vector3d& values, Eigen::Matrix3d& vectors)
{
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(matrix);
    values = eig.eigenvalues();
    vectors = eig.eigenvectors();
    return eig.info() == Eigen::Success;
}

} // namespace

bool symmetricEigen3(const Eigen::Matrix3d& matrix, Eigen::Vector3d& diag, Eigen::Matrix3d& q)
{
    // The lower triangle, scaled into [1/2, 1] by the power of two at or below its largest entry.
    const double a00 = matrix(0, 0);
    const double a10 = matrix(1, 0);
    const double a20 = matrix(2, 0);
    const double a11 = matrix(1, 1);
    const double a21 = matrix(2, 1);
    const double a22 = matrix(2, 2);
    const double largest =
        std::max({std::abs(a00), std::abs(a10), std::abs(a20), std::abs(a11), std::abs(a21), std::abs(a22)});
    if (!(largest < std::numeric_limits<double>::infinity())) {
        return eigenFallback(matrix, diag, q); // inf or NaN: as Eigen has it
    }
    if (largest == 0.0) {
        diag.setZero();
        q.setIdentity();
        return true;
    }
    if (largest < std::numeric_limits<double>::min()) {
        return eigenFallback(matrix, diag, q); // subnormal: no power of two to scale by exactly
    }
    // The power of two at or below `largest`: its exponent bits alone.
    const double scale = std::bit_cast<double>(std::bit_cast<std::uint64_t>(largest) & 0x7ff0000000000000ULL);
    const double unscale = 1.0 / scale; // exact: a power of two within range
    const double m00 = a00 * unscale;
    const double m10 = a10 * unscale;
    const double m20 = a20 * unscale;
    const double m11 = a11 * unscale;
    const double m21 = a21 * unscale;
    const double m22 = a22 * unscale;

    // Householder tridiagonalisation (Eigen's 3 x 3 case).
    double sub[2];
    diag[0] = m00;
    const double v1norm2 = m20 * m20;
    if (v1norm2 <= std::numeric_limits<double>::min()) {
        diag[1] = m11;
        diag[2] = m22;
        sub[0] = m10;
        sub[1] = m21;
        q.setIdentity();
    } else {
        const double beta = std::sqrt(m10 * m10 + v1norm2);
        const double invBeta = 1.0 / beta;
        const double h01 = m10 * invBeta;
        const double h02 = m20 * invBeta;
        const double t = 2.0 * h01 * m21 + h02 * (m22 - m11);
        diag[1] = m11 + h02 * t;
        diag[2] = m22 - h02 * t;
        sub[0] = beta;
        sub[1] = m21 - h01 * t;
        q << 1.0, 0.0, 0.0, 0.0, h01, h02, 0.0, h02, -h01;
    }

    // Implicit symmetric QR steps with Wilkinson shifts (Eigen's computeFromTridiagonal_impl).
    constexpr double considerAsZero = std::numeric_limits<double>::min();
    constexpr double precisionInv = 1.0 / std::numeric_limits<double>::epsilon();
    constexpr int maxIterations = 30 * 3; // Eigen's m_maxIterations times n
    int end = 2;
    int start = 0;
    int iterations = 0;
    while (end > 0) {
        for (int i = start; i < end; ++i) {
            if (std::abs(sub[i]) < considerAsZero) {
                sub[i] = 0.0;
            } else {
                // |sub_i| <= epsilon sqrt(|d_i| + |d_i+1|), scaled against underflow
                const double scaled = precisionInv * sub[i];
                if (scaled * scaled <= std::abs(diag[i]) + std::abs(diag[i + 1])) {
                    sub[i] = 0.0;
                }
            }
        }
        while (end > 0 && sub[end - 1] == 0.0) {
            --end;
        }
        if (end <= 0) {
            break;
        }
        if (++iterations > maxIterations) {
            return eigenFallback(matrix, diag, q);
        }
        start = end - 1;
        while (start > 0 && sub[start - 1] != 0.0) {
            --start;
        }
        // Wilkinson shift
        const double td = (diag[end - 1] - diag[end]) * 0.5;
        const double e = sub[end - 1];
        double mu = diag[end];
        if (td == 0.0) {
            mu -= std::abs(e);
        } else if (e != 0.0) {
            const double e2 = e * e;
            const double squares = td * td + e2;
            const double h = squares > tinySquare ? std::sqrt(squares) : std::hypot(td, e);
            if (e2 == 0.0) {
                mu -= e / ((td + (td > 0.0 ? h : -h)) / e);
            } else {
                mu -= e2 / (td + (td > 0.0 ? h : -h));
            }
        }
        double x = diag[start] - mu;
        double z = sub[start];
        for (int k = start; k < end && z != 0.0; ++k) {
            double c = 0.0;
            double s = 0.0;
            givens(x, z, c, s);
            // T = G^T T G
            const double sdk = s * diag[k] + c * sub[k];
            const double dkp1 = s * sub[k] + c * diag[k + 1];
            diag[k] = c * (c * diag[k] - s * sub[k]) - s * (c * sub[k] - s * diag[k + 1]);
            diag[k + 1] = s * sdk + c * dkp1;
            sub[k] = c * sdk - s * dkp1;
            if (k > start) {
                sub[k - 1] = c * sub[k - 1] - s * z;
            }
            // chase the bulge
            x = sub[k];
            if (k < end - 1) {
                z = -s * sub[k + 1];
                sub[k + 1] = c * sub[k + 1];
            }
            // Q = Q G
            for (int r = 0; r < 3; ++r) {
                const double qk = q(r, k);
                const double qk1 = q(r, k + 1);
                q(r, k) = c * qk - s * qk1;
                q(r, k + 1) = s * qk + c * qk1;
            }
        }
    }
    // Ascending, the vectors with their values (Eigen's selection sort).
    for (int i = 0; i < 2; ++i) {
        int k = i;
        for (int j = i + 1; j < 3; ++j) {
            if (diag[j] < diag[k]) {
                k = j;
            }
        }
        if (k != i) {
            std::swap(diag[i], diag[k]);
            q.col(i).swap(q.col(k));
        }
    }
    diag *= scale; // exact
    return true;
}

} // namespace prehensile
