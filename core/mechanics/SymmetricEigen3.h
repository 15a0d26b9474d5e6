#pragma once

#include <Eigen/Core>

namespace prehensile {

/// The eigenvalues (ascending) and unit eigenvectors (columns, in the same order) of a symmetric
/// 3 x 3 matrix, of which the lower triangle is read.
///
/// The algorithm of Eigen's SelfAdjointEigenSolver (Householder tridiagonalisation, implicit
/// symmetric QR steps with Wilkinson shifts, the same deflation test), at a fixed size and with
/// a shorter chain of divisions and square roots, which is what its time goes to on a 3 x 3:
/// the matrix is scaled by a power of two (exact, where Eigen divides every entry), and the shift's
/// hypot and each Givens rotation take one square root and one division (the scaled entries
/// cannot overflow; where their squares would underflow, Eigen's own forms are used). Backward
/// stable as Eigen's: the eigenvalues are those of A + E with ||E|| a small multiple of the unit
/// round-off times ||A||. A non-finite matrix is handed to Eigen's solver as it is.
/// false where the iteration did not converge (as Eigen's NoConvergence; not seen in practice).
bool symmetricEigen3(const Eigen::Matrix3d& matrix, Eigen::Vector3d& eigenvalues, Eigen::Matrix3d& eigenvectors);

} // namespace prehensile
