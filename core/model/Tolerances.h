#pragma once
// The core's tolerances, each named once with its reason, as Box2D keeps its own in one header.
// In the lowest layer (model) so that every folder of the core may include it. A relative
// tolerance is a fraction of the quantity's own scale, said at each use; an absolute one names its
// unit. The verdict's own tolerances are options (VerdictTolerances, mechanics/Analysis.h), and a
// tolerance that belongs to one algorithm alone stays a named constant beside it.

namespace prehensile::tolerances {

// Relative: fractions of the scale of the quantity compared.

/// Rounding only: results of a few dozen operations in double that differ by less than this
/// fraction of their scale (some thousands of unit roundoffs, 2.2e-16) are equal.
inline constexpr double rounding = 1e-12;

/// Zero to the accuracy kept: a value below this fraction of its scale after a solve or an
/// iteration is zero (the verdict's own zero band for eigenvalues, VerdictTolerances).
inline constexpr double relativeZero = 1e-9;

/// A cross product (twice an area) below this fraction of the squared scale is rounding: the
/// vectors are parallel.
inline constexpr double areaRounding = 1e-14;

/// A Bezier whose speed falls below this fraction of its control polygon has a cusp in rounding too.
inline constexpr double cuspSpeed = 1e-9;

/// The crossing check's polylines stray from a path by this fraction of its size: far finer than
/// any crossing a drawing means, coarse enough to keep the check quadratic in few chords.
inline constexpr double crossingChord = 1e-5;

/// The linear load margin agrees with the energy minimum within this fraction: the three digits shown.
inline constexpr double linearMarginAgreement = 1e-3;

/// The full model's margin along one direction is narrowed to this fraction of it.
inline constexpr double fullMarginNarrowing = 1e-10;

/// A centre of turning within this fraction of the grasp's size is the object origin.
inline constexpr double centreAtOrigin = 1e-6;

/// The pressing contacts' scaled wrench columns add no rank below this pivot (below the wrench
/// rank tolerance, so that a contact the balance kept is not dropped here).
inline constexpr double pressingRank = 1e-10;

/// The compliance form decides where the stiffness form keeps fewer digits of H_i than this
/// fraction (10 of the 16 a double has).
inline constexpr double stiffnessFormDigits = 1e-10;

/// A Newton step that gains nothing below this relative gradient has reached the rounding floor.
inline constexpr double newtonFloor = 1e-8;

/// The first diagonal shift tried on a scaled Hessian that is not positive definite.
inline constexpr double firstHessianShift = 1e-10;

/// Sufficient decrease of a backtracking line search (Armijo's constant, as Nocedal and Wright).
inline constexpr double armijo = 1e-4;

/// A bisection on a sampled interval stops at this fraction of the sample step.
inline constexpr double bisectionStep = 1e-7;

/// A Bezier parameter in [0, 1] converged to this is at double precision.
inline constexpr double bezierParameter = 1e-16;

// Angles (rad).

/// Two directions computed from the same numbers that differ by less than this are one direction.
inline constexpr double sameAngle = 1e-9;

/// A turn between two tangents below this is rounding: the path goes straight on.
inline constexpr double straightTurn = 1e-12;

/// Below this k s the arc terms take their series (the closed form loses digits to cancellation).
inline constexpr double arcSeries = 1e-4;

// Lengths (m) and lengths squared (m^2).

/// A length below a picometre is rounding of coordinates in metres of objects from mm to m.
inline constexpr double lengthRounding = 1e-12;

/// Polygon vertices within a picometre (this squared) are one point.
inline constexpr double samePointSquared = 1e-24;

/// Box2D vertices within 0.1 mm (this squared, float) are one point: Box2D's hull step would weld
/// closer ones, and none of our shapes has a feature that small.
inline constexpr float box2dSamePointSquared = 1e-8f;

/// A lever that turns a moment into a force is at least a nanometre: a grasp of no size divides
/// by no zero.
inline constexpr double leverFloor = 1e-9;

/// The length scale of the accuracy estimate, the verdict and the hints is at least a micrometre.
inline constexpr double lengthScaleFloor = 1e-6;

/// Points nearer than a micrometre to the object origin carry no direction for fitting a scale.
inline constexpr double fitPointFloor = 1e-6;

/// An outline drawn (SVG export, the editor) strays from the true outline by at most a micrometre:
/// below a pixel at any zoom a person uses.
inline constexpr double drawingChord = 1e-6;

/// The outline sampled for the shape handles strays from it by at most 10 micrometres.
inline constexpr double handleChord = 1e-5;

/// Points spread less than 0.1 mm have no extent to size a new outline by.
inline constexpr double extentFloor = 1e-4;

/// A MuJoCo link or pad geom is at least 0.1 mm across (a geom of no size is an error there).
inline constexpr double mjcfSmallestGeom = 1e-4;

/// The object's exported radius is at least 1 mm.
inline constexpr double mjcfSmallestObject = 1e-3;

/// m per rad: a contact's tilt weighs this little against its position in picking the nearest
/// candidate, so it only breaks ties of position.
inline constexpr double tiltTieBreak = 1e-6;

// Other units.

/// mm: a rounding step shown to a person is never below this, so that a zero step divides nothing.
inline constexpr double resolutionFloorMm = 1e-9;

/// A divisor (a stiffness, N/m) kept above this so that a zero one divides nothing by zero.
inline constexpr double divisionFloor = 1e-300;

/// A direction's component below half the last of three shown digits is shown as 0 (no "-0").
inline constexpr double shownZero = 5e-4;

} // namespace prehensile::tolerances
