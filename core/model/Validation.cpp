#include "model/Validation.h"

#include "model/Finite.h"
#include "model/JointCoupling.h"
#include "model/PathCurve.h"
#include "model/Polygon.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace prehensile {

std::string formatNumber(double value)
{
    if (std::isnan(value)) {
        return "NaN";
    }
    if (std::isinf(value)) {
        return value > 0 ? "inf" : "-inf";
    }
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

std::string formatRounded(double value)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

namespace {

/// Relative tolerance of the S_p checks: symmetric to this fraction of its largest entry, and its
/// smallest eigenvalue above this fraction of it (rounding of a matrix typed or computed in double).
constexpr double spdTolerance = 1e-12;

/// Largest friction coefficient accepted. Real pairs of surfaces stay below about 5 (rubber on
/// rough ground); past 1e3 the normal would vanish from the cone's edges n +- mu t in rounding,
/// and force closure and epsilon would be about a half-plane, not the cone.
constexpr double maxFriction = maxFrictionCoefficient;

/// The units of S_p's entries: x and y in N/m, zeta in Nm/rad, a translation-rotation coupling N/rad.
constexpr const char* stiffnessUnits[3][3] = {
    {"N/m", "N/m", "N/rad"}, {"N/m", "N/m", "N/rad"}, {"N/rad", "N/rad", "Nm/rad"}};
constexpr const char* axisUnitsText = "x and y in N/m, zeta in Nm/rad";

/// The first axis of S_p whose diagonal entry is not > 0, or -1.
int nonPositiveAxis(const Eigen::Matrix3d& s)
{
    for (int a = 0; a < 3; ++a) {
        if (!(s(a, a) > 0.0)) {
            return a;
        }
    }
    return -1;
}

/// Whether D S D (D = diag(1 / sqrt(S_ii)), unit diagonal) is positive definite with the margin
/// spdTolerance: validateContact's rule, without its messages.
bool scaledPositiveDefinite(const Eigen::Matrix3d& s)
{
    if (nonPositiveAxis(s) >= 0) {
        return false;
    }
    const Eigen::Vector3d d = s.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::Matrix3d scaled = d.asDiagonal() * s * d.asDiagonal();
    const Eigen::LLT<Eigen::Matrix3d> llt(scaled - spdTolerance * Eigen::Matrix3d::Identity());
    return llt.info() == Eigen::Success;
}

void add(std::vector<GraspProblem>& out, ProblemKind kind, std::string path, const std::string& what)
{
    std::string message = path + ": " + what;
    out.push_back({kind, std::move(path), std::move(message)});
}

void requireFinite(std::vector<GraspProblem>& out, const std::string& path, double value)
{
    if (!std::isfinite(value)) {
        add(out, ProblemKind::InvalidValue, path, "expected a finite number, got " + formatNumber(value));
    }
}

/// requireFinite for a path still to be made (prefix + suffix), made only when the value fails:
/// a valid grasp (every analysis) builds no path string.
void requireFinite(std::vector<GraspProblem>& out, const std::string& prefix, const char* suffix, double value)
{
    if (!std::isfinite(value)) {
        requireFinite(out, prefix + suffix, value);
    }
}

} // namespace

std::vector<GraspProblem> validateContact(const Contact& c, const std::string& path)
{
    std::vector<GraspProblem> out;
    requireFinite(out, path + ".position", c.position);
    requireFinite(out, path + ".surface_offset", c.surfaceOffset);
    requireFinite(out, path + ".normal_tilt", c.normalTilt);
    requireFinite(out, path + ".kappa_f", c.kappaFinger);
    requireFinite(out, path + ".kappa_o", c.kappaObject);
    requireFinite(out, path + ".normal_force", c.normalForce);
    requireFinite(out, path + ".friction", c.friction);
    requireFinite(out, path + ".tangential_force", c.tangentialForce);
    bool stiffnessFinite = true;
    for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) {
            stiffnessFinite = stiffnessFinite && std::isfinite(c.surfaceStiffness(r, k));
        }
    }
    if (!stiffnessFinite) {
        add(out, ProblemKind::InvalidValue, path + ".surface_stiffness", "expected finite numbers");
    }
    if (!out.empty()) {
        return out;
    }
    if (c.surfaceOffset < 0.0) {
        add(out, ProblemKind::InvalidValue, path + ".surface_offset",
            "expected a number >= 0 m, got " + formatNumber(c.surfaceOffset));
    }
    if (!(c.normalForce > 0.0)) {
        add(out, ProblemKind::InvalidValue, path + ".normal_force",
            "the normal force must press (> 0 N), got " + formatNumber(c.normalForce) + " N");
    }
    if (c.friction < 0.0 || c.friction > maxFriction) {
        add(out, ProblemKind::InvalidValue, path + ".friction",
            "expected a friction coefficient from 0 (frictionless) to 1000, got " + formatNumber(c.friction));
    } else if (c.model != ContactModel::Sliding && !(c.friction > 0.0)) {
        add(out, ProblemKind::InvalidValue, path + ".friction",
            std::string("a ") + contactModelName(c.model) +
                " contact holds only by friction: expected a friction coefficient > 0, got " +
                formatNumber(c.friction) + " (or make it a sliding contact)");
    }
    if (c.model == ContactModel::Sliding && c.tangentialForce != 0.0) {
        add(out, ProblemKind::InvalidValue, path + ".tangential_force",
            "a sliding contact is frictionless and carries no tangential force, got " +
                formatNumber(c.tangentialForce) + " N (make it a rolling or sticking contact)");
    }
    static constexpr const char* axisNames[3] = {"x", "y", "zeta"};
    static constexpr const char* couplingNames[3][3] = {
        {"", "xy", "x_zeta"}, {"xy", "", "y_zeta"}, {"x_zeta", "y_zeta", ""}};
    for (int a = 0; a < 3; ++a) {
        for (int b = a + 1; b < 3; ++b) {
            const int rigidOne = c.rigid[static_cast<std::size_t>(a)] ? a : b;
            if ((c.rigid[static_cast<std::size_t>(a)] || c.rigid[static_cast<std::size_t>(b)]) &&
                (c.surfaceStiffness(a, b) != 0.0 || c.surfaceStiffness(b, a) != 0.0)) {
                add(out, ProblemKind::InvalidValue, path + ".surface_stiffness." + couplingNames[a][b],
                    std::string("couples the rigid axis ") + axisNames[rigidOne] +
                        " to another: a rigid axis does not deform, so it has no coupling; expected 0, got " +
                        formatNumber(c.surfaceStiffness(a, b)));
            }
        }
    }
    if (!out.empty()) {
        return out;
    }
    const Eigen::Matrix3d s = deformingStiffness(c);
    if ((s - s.transpose()).cwiseAbs().maxCoeff() > spdTolerance * s.cwiseAbs().maxCoeff()) {
        add(out, ProblemKind::InvalidValue, path + ".surface_stiffness", "S_p must be symmetric");
    } else if (const int axis = nonPositiveAxis(s); axis >= 0) {
        add(out, ProblemKind::InvalidValue, path + ".surface_stiffness",
            std::string("S_p must be positive definite, but its ") + axisNames[axis] + " stiffness is " +
                formatNumber(s(axis, axis)) + " " + stiffnessUnits[axis][axis] +
                ": every axis needs a stiffness > 0 (" + axisUnitsText + ")");
    } else {
        // Definiteness is judged on D S_p D with D = diag(1 / sqrt(S_ii)): unit-free, each axis on
        // its own scale, so that N/m and Nm/rad never compare (a congruence: S_p is positive
        // definite exactly when it is). Its eigenvalues lie in (0, 3]; a margin against round-off.
        const Eigen::Vector3d d = s.diagonal().cwiseSqrt().cwiseInverse();
        const Eigen::Matrix3d scaled = d.asDiagonal() * s * d.asDiagonal();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scaled);
        const double lowest = eig.eigenvalues()(0);
        if (!(lowest > spdTolerance)) {
            // The direction it gives way along, in the axes' own units.
            Eigen::Vector3d v = d.asDiagonal() * eig.eigenvectors().col(0);
            Eigen::Index largest = 0;
            v.cwiseAbs().maxCoeff(&largest);
            v = v / v(largest) + Eigen::Vector3d::Zero(); // its largest component 1, no -0
            std::string couplings;
            for (int a = 0; a < 3; ++a) {
                for (int b = a + 1; b < 3; ++b) {
                    if (s(a, b) != 0.0) {
                        couplings += std::string(couplings.empty() ? "" : ", ") + couplingNames[a][b] + " " +
                                     formatNumber(s(a, b)) + " " + stiffnessUnits[a][b];
                    }
                }
            }
            add(out, ProblemKind::InvalidValue, path + ".surface_stiffness",
                "S_p must be positive definite, but its couplings (" + couplings +
                    ") are too strong for its diagonal (x " + formatNumber(s(0, 0)) + " N/m, y " +
                    formatNumber(s(1, 1)) + " N/m, zeta " + formatNumber(s(2, 2)) +
                    " Nm/rad): with each axis scaled by its own stiffness the smallest eigenvalue is " +
                    formatRounded(lowest) + " (needs > 0), and S_p gives way along (x, y, zeta) = (" +
                    formatRounded(v(0)) + " m, " + formatRounded(v(1)) + " m, " + formatRounded(v(2)) + " rad)");
        }
    }
    const double sum = c.kappaObject + c.kappaFinger;
    if (!(sum > 0.0)) {
        add(out, ProblemKind::Degenerate, path + ".kappa_o",
            "kappa_o + kappa_f must be > 0 1/m (the surfaces would overlap), got " + formatNumber(c.kappaObject) +
                " + " + formatNumber(c.kappaFinger) + " = " + formatNumber(sum) + " 1/m");
    }
    return out;
}

std::vector<GraspProblem> validateJoint(const Joint& j, const std::string& path)
{
    std::vector<GraspProblem> out;
    requireFinite(out, path + ".offset_angle", j.offsetAngle);
    requireFinite(out, path + ".q0", j.initialValue);
    requireFinite(out, path + ".stiffness", j.stiffness);
    requireFinite(out, path + ".length", j.link.length);
    requireFinite(out, path + ".thickness", j.link.thickness);
    if (!out.empty()) {
        return out;
    }
    if (!(j.stiffness > 0.0)) {
        add(out, ProblemKind::InvalidValue, path + ".stiffness",
            "expected a positive number, got " + formatNumber(j.stiffness));
    }
    if (j.link.length < 0.0) {
        add(out, ProblemKind::InvalidValue, path + ".length",
            "expected a number >= 0 m, got " + formatNumber(j.link.length));
    }
    if (j.link.thickness < 0.0) {
        add(out, ProblemKind::InvalidValue, path + ".thickness",
            "expected a number >= 0 m, got " + formatNumber(j.link.thickness));
    }
    // A limit is a finite number, or the infinity on its own side: none.
    const char* unit = j.type == JointType::Revolute ? " rad" : " m";
    if (std::isnan(j.minValue) || j.minValue == std::numeric_limits<double>::infinity()) {
        add(out, ProblemKind::InvalidValue, path + ".q_min",
            "expected a finite number (or no limit), got " + formatNumber(j.minValue));
    } else if (std::isnan(j.maxValue) || j.maxValue == -std::numeric_limits<double>::infinity()) {
        add(out, ProblemKind::InvalidValue, path + ".q_max",
            "expected a finite number (or no limit), got " + formatNumber(j.maxValue));
    } else if (!(j.minValue < j.maxValue)) {
        add(out, ProblemKind::InvalidValue, path + ".q_max",
            "the upper joint limit q_max must be above the lower one q_min, got q_min = " + formatNumber(j.minValue) +
                unit + " and q_max = " + formatNumber(j.maxValue) + unit);
    }
    if (static_cast<int>(j.link.contacts.size()) > GraspLimits::maxContactsPerLink) {
        add(out, ProblemKind::InvalidValue, path + ".contacts",
            "at most " + std::to_string(GraspLimits::maxContactsPerLink) + " contacts per link, got " +
                std::to_string(j.link.contacts.size()));
    }
    if (!profilePlain(j.link)) {
        std::vector<GraspProblem> profile = validateProfile(j.link, path);
        out.insert(out.end(), profile.begin(), profile.end());
    }
    return out;
}

namespace {

bool finite(double v)
{
    return std::isfinite(v);
}

/// The same conditions as validateContact, without building any message: the common case of a
/// valid grasp (every drag event) costs no allocation.
bool contactLooksValid(const Contact& c)
{
    const std::uint64_t carries = nonFiniteCarry(c.position) | nonFiniteCarry(c.surfaceOffset) |
                                  nonFiniteCarry(c.normalTilt) | nonFiniteCarry(c.kappaFinger) |
                                  nonFiniteCarry(c.kappaObject) | nonFiniteCarry(c.normalForce) |
                                  nonFiniteCarry(c.friction) | nonFiniteCarry(c.tangentialForce);
    if (!noNonFinite(carries) || !allFiniteEntries(c.surfaceStiffness)) {
        return false;
    }
    if (c.model == ContactModel::Sliding ? c.tangentialForce != 0.0 : !(c.friction > 0.0)) {
        return false;
    }
    if (c.surfaceOffset < 0.0 || !(c.normalForce > 0.0) || c.friction < 0.0 || c.friction > maxFriction ||
        !(c.kappaObject + c.kappaFinger > 0.0)) {
        return false;
    }
    if (c.anyRigid()) {
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b) {
                if (a != b && (c.rigid[static_cast<std::size_t>(a)] || c.rigid[static_cast<std::size_t>(b)]) &&
                    c.surfaceStiffness(a, b) != 0.0) {
                    return false;
                }
            }
        }
    }
    // A reference in the usual case: a copy of the matrix costs more than the checks on it.
    Eigen::Matrix3d deforming;
    const Eigen::Matrix3d& s = c.anyRigid() ? (deforming = deformingStiffness(c)) : c.surfaceStiffness;
    const double big = s.cwiseAbs().maxCoeff();
    if (s(0, 1) == 0.0 && s(0, 2) == 0.0 && s(1, 2) == 0.0 && s(1, 0) == 0.0 && s(2, 0) == 0.0 && s(2, 1) == 0.0) {
        // Diagonal S_p, the usual case: positive definite when the diagonal is (D S D = I).
        return s(0, 0) > 0.0 && s(1, 1) > 0.0 && s(2, 2) > 0.0;
    }
    if ((s - s.transpose()).cwiseAbs().maxCoeff() > spdTolerance * big) {
        return false;
    }
    return scaledPositiveDefinite(s);
}

/// The same conditions as validateObjectShape for an outline other than a rounded polygon or a
/// path, without building any string (every analysis of a grasp with an outline); a rounded
/// polygon and a path are left to validateObjectShape.
bool shapeLooksValid(const ObjectShape& shape)
{
    const auto positive = [](double v) { return v > 0.0 && finite(v); };
    if (shape.kind == OutlineKind::None) {
        return true; // no outline, nothing placed
    }
    if (!(finite(shape.placement.x) && finite(shape.placement.y) && finite(shape.placement.theta))) {
        return false;
    }
    switch (shape.kind) {
    case OutlineKind::None:
        break;
    case OutlineKind::Circle:
        return positive(shape.radius);
    case OutlineKind::Ellipse:
        return positive(shape.semiAxisX) && positive(shape.semiAxisY);
    case OutlineKind::Stadium:
        return positive(shape.radius) && positive(shape.length);
    case OutlineKind::RoundedPolygon:
    case OutlineKind::Path:
        return false;
    }
    return false;
}

bool jointLooksValid(const Joint& j)
{
    const std::uint64_t carries = nonFiniteCarry(j.offsetAngle) | nonFiniteCarry(j.initialValue) |
                                  nonFiniteCarry(j.stiffness) | nonFiniteCarry(j.link.length) |
                                  nonFiniteCarry(j.link.thickness);
    return noNonFinite(carries) && j.stiffness > 0.0 && j.link.length >= 0.0 && j.link.thickness >= 0.0 &&
           j.minValue < j.maxValue && j.minValue < std::numeric_limits<double>::infinity() &&
           j.maxValue > -std::numeric_limits<double>::infinity() &&
           static_cast<int>(j.link.contacts.size()) <= GraspLimits::maxContactsPerLink &&
           (profilePlain(j.link) || profileLooksValid(j.link));
}

} // namespace

std::vector<GraspProblem> validateObjectShape(const ObjectShape& shape)
{
    std::vector<GraspProblem> out;
    if (shape.kind == OutlineKind::None) {
        return out;
    }
    const std::string p = "object.outline";
    requireFinite(out, p, ".placement.x", shape.placement.x);
    requireFinite(out, p, ".placement.y", shape.placement.y);
    requireFinite(out, p, ".placement.theta", shape.placement.theta);
    auto positive = [&out, &p](const char* key, double v) {
        if (!(v > 0.0) || !std::isfinite(v)) {
            add(out, ProblemKind::InvalidValue, p + "." + key, "expected a positive number, got " + formatNumber(v));
        }
    };
    switch (shape.kind) {
    case OutlineKind::None:
        break;
    case OutlineKind::Circle:
        positive("radius", shape.radius);
        break;
    case OutlineKind::Ellipse:
        positive("semi_axis_x", shape.semiAxisX);
        positive("semi_axis_y", shape.semiAxisY);
        break;
    case OutlineKind::Stadium:
        positive("radius", shape.radius);
        positive("length", shape.length);
        break;
    case OutlineKind::RoundedPolygon: {
        if (!(shape.radius >= 0.0) || !std::isfinite(shape.radius)) {
            add(out, ProblemKind::InvalidValue, p + ".radius",
                "expected a number >= 0 m, got " + formatNumber(shape.radius));
        }
        const std::size_t n = shape.vertices.size();
        if (n < 3 || n > GraspLimits::maxOutlineVertices) {
            add(out, ProblemKind::InvalidValue, p + ".vertices",
                "a rounded polygon needs 3 to " + std::to_string(GraspLimits::maxOutlineVertices) + " vertices, got " +
                    std::to_string(n));
            break;
        }
        double twiceArea = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Vector2d& a = shape.vertices[i];
            const Eigen::Vector2d& b = shape.vertices[(i + 1) % n];
            if (!a.allFinite()) {
                add(out, ProblemKind::InvalidValue, p + ".vertices[" + std::to_string(i) + "]",
                    "expected finite numbers");
                return out;
            }
            twiceArea += a.x() * b.y() - b.x() * a.y();
        }
        if (twiceArea == 0.0) {
            add(out, ProblemKind::InvalidValue, p + ".vertices", "the vertices enclose no area (they lie on one line)");
        } else if (const std::optional<PolygonFault> fault = polygonFault(shape.vertices)) {
            auto edge = [n](std::size_t k) {
                return "edge " + std::to_string(k) + " (vertices " + std::to_string(k) + " to " +
                       std::to_string((k + 1) % n) + ")";
            };
            add(out, ProblemKind::InvalidValue, p + ".vertices",
                fault->first == fault->second
                    ? edge(fault->first) + " has zero length: two consecutive vertices are the same point"
                    : "the outline crosses itself: " + edge(fault->first) + " meets " + edge(fault->second) +
                          "; list the vertices in order around the outline");
        }
        break;
    }
    case OutlineKind::Path: {
        const std::size_t n = shape.path.size();
        if (n > GraspLimits::maxPathSegments) {
            add(out, ProblemKind::InvalidValue, p + ".path",
                "a path may have at most " + std::to_string(GraspLimits::maxPathSegments) + " segments, got " +
                    std::to_string(n));
        } else if (const std::optional<PathFault> fault = pathFault(shape.path)) {
            const bool named = n > 0 && fault->second < 0;
            add(out, ProblemKind::InvalidValue, named ? p + ".path[" + std::to_string(fault->first) + "]" : p + ".path",
                fault->message);
        }
        break;
    }
    }
    return out;
}

std::vector<GraspProblem> validatePalm(const Palm& palm)
{
    std::vector<GraspProblem> out;
    const std::string p = "palm";
    if (!(palm.thickness > 0.0) || !std::isfinite(palm.thickness)) {
        add(out, ProblemKind::InvalidValue, p + ".thickness",
            "expected a positive number (the plate's thickness, m), got " + formatNumber(palm.thickness));
    }
    const std::size_t n = palm.points.size();
    const std::size_t fewest = palm.closed ? 3 : 2;
    if (n < fewest || n > PalmLimits::maxPoints) {
        add(out, ProblemKind::InvalidValue, p + ".points",
            std::string(palm.closed ? "a closed" : "an open") + " palm needs " + std::to_string(fewest) + " to " +
                std::to_string(PalmLimits::maxPoints) + " points, got " + std::to_string(n));
        return out;
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!palm.points[i].allFinite()) {
            add(out, ProblemKind::InvalidValue, p + ".points[" + std::to_string(i) + "]", "expected finite numbers");
            return out;
        }
    }
    const std::size_t segments = palm.closed ? n : n - 1;
    for (std::size_t k = 0; k < segments; ++k) {
        if (palm.points[k] == palm.points[(k + 1) % n]) {
            add(out, ProblemKind::InvalidValue, p + ".points[" + std::to_string((k + 1) % n) + "]",
                "the same point as points[" + std::to_string(k) + "]: a palm segment needs a length");
            return out;
        }
    }
    return out;
}

std::vector<GraspProblem> validateTexts(const Grasp& g)
{
    std::vector<GraspProblem> out;
    auto check = [&out](const std::string& text, const std::string& path, std::size_t maxBytes) {
        if (text.size() > maxBytes) {
            add(out, ProblemKind::InvalidValue, path,
                "expected a string of at most " + std::to_string(maxBytes) + " bytes, got one of " +
                    std::to_string(text.size()) + " bytes");
        }
    };
    check(g.name, "name", GraspLimits::maxNameBytes);
    check(g.description, "description", GraspLimits::maxDescriptionBytes);
    for (std::size_t i = 0; i < g.fingers.size(); ++i) {
        check(g.fingers[i].name, fingerPath(static_cast<int>(i)) + ".name", GraspLimits::maxNameBytes);
    }
    return out;
}

std::vector<GraspProblem> validateLoad(const ObjectLoad& load)
{
    std::vector<GraspProblem> out;
    const auto within = [&out](const std::string& path, double value, double lower, double upper, const char* what) {
        if (!std::isfinite(value) || value < lower || value > upper) {
            add(out, ProblemKind::InvalidValue, path, std::string("expected ") + what + ", got " + formatNumber(value));
        }
    };
    within("object.mass", load.mass, 0.0, LoadLimits::maxMass, "a mass from 0 to 1e6 kg");
    within("object.centre_of_mass.x", load.centreOfMass.x(), -LoadLimits::maxDistance, LoadLimits::maxDistance,
           "a coordinate from -1000 to 1000 m");
    within("object.centre_of_mass.y", load.centreOfMass.y(), -LoadLimits::maxDistance, LoadLimits::maxDistance,
           "a coordinate from -1000 to 1000 m");
    within("gravity.x", load.gravity.x(), -LoadLimits::maxGravity, LoadLimits::maxGravity,
           "an acceleration from -1e4 to 1e4 m/s^2");
    within("gravity.y", load.gravity.y(), -LoadLimits::maxGravity, LoadLimits::maxGravity,
           "an acceleration from -1e4 to 1e4 m/s^2");
    within("object.external_wrench.x", load.externalWrench.x(), -LoadLimits::maxWrench, LoadLimits::maxWrench,
           "a force from -1e9 to 1e9 N");
    within("object.external_wrench.y", load.externalWrench.y(), -LoadLimits::maxWrench, LoadLimits::maxWrench,
           "a force from -1e9 to 1e9 N");
    within("object.external_wrench.moment", load.externalWrench.z(), -LoadLimits::maxWrench, LoadLimits::maxWrench,
           "a moment from -1e9 to 1e9 Nm");
    return out;
}

std::vector<GraspProblem> validateGrasp(const Grasp& g)
{
    std::vector<GraspProblem> out;
    auto append = [&out](std::vector<GraspProblem>&& more) {
        for (GraspProblem& p : more) {
            out.push_back(std::move(p));
        }
    };
    if (!(finite(g.objectPose.x) && finite(g.objectPose.y) && finite(g.objectPose.theta))) {
        requireFinite(out, "object.pose", ".x", g.objectPose.x);
        requireFinite(out, "object.pose", ".y", g.objectPose.y);
        requireFinite(out, "object.pose", ".theta", g.objectPose.theta);
    }
    if (g.objectShape.kind != OutlineKind::None && !shapeLooksValid(g.objectShape)) {
        for (GraspProblem& p : validateObjectShape(g.objectShape)) {
            out.push_back(std::move(p));
        }
    }
    if (!(g.load == ObjectLoad{})) {
        append(validateLoad(g.load));
    }
    if (g.palm) {
        append(validatePalm(*g.palm));
    }
    if (g.fingers.empty()) {
        add(out, ProblemKind::InvalidValue, "fingers", "a grasp needs at least one finger");
    }
    if (static_cast<int>(g.fingers.size()) > GraspLimits::maxFingers) {
        add(out, ProblemKind::InvalidValue, "fingers",
            "at most " + std::to_string(GraspLimits::maxFingers) + " fingers, got " + std::to_string(g.fingers.size()));
    }
    // The sizes once each: a vector's size is a subtraction and a multiplication, and a call that
    // reports a problem could, for all the compiler knows, change them.
    int totalContacts = 0;
    const std::size_t fingerCount = g.fingers.size();
    for (std::size_t i = 0; i < fingerCount; ++i) {
        const Finger& f = g.fingers[i];
        const int fi = static_cast<int>(i);
        const std::size_t jointCount = f.joints.size();
        const std::size_t baseCount = f.baseContacts.size();
        const bool fingerOk =
            noNonFinite(nonFiniteCarry(f.base.x) | nonFiniteCarry(f.base.y) | nonFiniteCarry(f.base.theta)) &&
            jointCount <= static_cast<std::size_t>(GraspLimits::maxJoints) &&
            baseCount <= static_cast<std::size_t>(GraspLimits::maxContactsPerLink);
        const std::string fp = fingerOk ? std::string() : fingerPath(static_cast<int>(i));
        if (!fingerOk) {
            requireFinite(out, fp + ".base.x", f.base.x);
            requireFinite(out, fp + ".base.y", f.base.y);
            requireFinite(out, fp + ".base.theta", f.base.theta);
        }
        if (jointCount > static_cast<std::size_t>(GraspLimits::maxJoints)) {
            add(out, ProblemKind::InvalidValue, fp + ".joints",
                "at most " + std::to_string(GraspLimits::maxJoints) + " joints per finger, got " +
                    std::to_string(jointCount));
        }
        if (baseCount > static_cast<std::size_t>(GraspLimits::maxContactsPerLink)) {
            add(out, ProblemKind::InvalidValue, fp + ".contacts",
                "at most " + std::to_string(GraspLimits::maxContactsPerLink) + " contacts on a base, got " +
                    std::to_string(baseCount));
        }
        for (std::size_t k = 0; k < baseCount; ++k) {
            if (!contactLooksValid(f.baseContacts[k])) {
                append(validateContact(f.baseContacts[k], contactPath(fi, -1, static_cast<int>(k))));
            }
            if (!f.baseContacts[k].pinned()) {
                const std::string path = contactPath(fi, -1, static_cast<int>(k)) + ".on";
                add(out, ProblemKind::InvalidValue, path,
                    std::string("a contact on the finger base lies on no link's profile: expected it pinned, got \"") +
                        contactPlaceName(f.baseContacts[k].on) + "\"");
            }
        }
        totalContacts += static_cast<int>(baseCount);
        for (std::size_t j = 0; j < jointCount; ++j) {
            const Joint& joint = f.joints[j];
            const int ji = static_cast<int>(j);
            if (!jointLooksValid(joint)) {
                append(validateJoint(joint, jointPath(fi, ji)));
            }
            const auto& contacts = joint.link.contacts;
            const std::size_t contactCount = contacts.size();
            for (std::size_t k = 0; k < contactCount; ++k) {
                if (!contactLooksValid(contacts[k])) {
                    append(validateContact(contacts[k], contactPath(fi, ji, static_cast<int>(k))));
                }
            }
            totalContacts += static_cast<int>(contactCount);
        }
        if (!f.jointStiffness.empty() || !f.tendons.empty()) {
            append(validateJointCoupling(f, fi));
        }
    }
    if (g.synergies.any() || !g.synergies.stiffness.empty()) {
        append(validateSynergies(g));
    }
    if (!g.fingers.empty() && totalContacts == 0) {
        add(out, ProblemKind::Degenerate, "fingers", "no finger touches the object: the grasp has no contact");
    }
    return out;
}

} // namespace prehensile
