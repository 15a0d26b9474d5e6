#pragma once

#include "mechanics/Analysis.h"
#include "mechanics/Energy.h"
#include "mechanics/GraspPlacement.h"
#include "model/Grasp.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

/// eps_o = a v_p: the object displacement of amplitude a along eigenvector p of H^fs. p is the
/// index into Analysis::eigenvalues (0 = lambda_1, the smallest); a carries the units of the
/// unit vector v_p, whose entries are (m, m, rad).
Eigen::Vector3d modeDisplacement(const Analysis& analysis, int mode, double amplitude);

/// The size of the object as the animation sees it: the largest distance from the object frame
/// to a contact point, m (1 mm when there are no contacts).
double objectSize(const Grasp& grasp);

/// eps_o along eigenvector p scaled so that `amplitude` is a length: the displacement of a point
/// at distance `length` from the object frame, |(v_x, v_y, length v_zeta)|, equals it. A rotation
/// mode of amplitude a turns the object by a / length, so every mode moves the object's edge by
/// about a (the editor's animation takes length = objectSize).
Eigen::Vector3d modeDisplacementAtSize(const Analysis& analysis, int mode, double amplitude, double length);

/// The finger displacements that follow an object displacement at first order, eq. (30):
/// (alpha_i, beta_i) = Q_i^T eps_o for every finger. The analysis must be valid.
std::vector<FingerDisplacement> firstOrderDisplacement(const Analysis& analysis, const Eigen::Vector3d& eps);

/// The grasp moved by eps_o with the fingers following at first order: placeGrasp of
/// firstOrderDisplacement. Cheap enough for every frame of an animation.
GraspPlacement firstOrderPlacement(const Grasp& grasp, const Analysis& analysis, const Eigen::Vector3d& eps);

} // namespace prehensile
