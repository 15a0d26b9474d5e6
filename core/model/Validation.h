#pragma once

#include "model/Grasp.h"
#include "model/PartPath.h"

#include <string>
#include <vector>

namespace prehensile {

enum class ProblemKind {
    InvalidValue, ///< a field holds a value the model does not accept (bad input)
    Degenerate    ///< the values are each fine but the grasp has no stiffness analysis
};

/// The largest friction coefficient a contact or material may have (past it the normal would vanish
/// from the friction cone's edges in rounding).
inline constexpr double maxFrictionCoefficient = 1e3;

/// One thing wrong with a grasp. `path` names the field as in the project file, e.g.
/// "fingers[1].joints[0].contacts[0].kappa_o"; `message` starts with it and says what is wrong
/// and what the value was.
struct GraspProblem {
    ProblemKind kind = ProblemKind::InvalidValue;
    std::string path;
    std::string message;
};

/// Every problem of the grasp that can be seen without solving anything: non-finite numbers,
/// s_a <= 0, S_p not symmetric positive definite, a normal force that does not press,
/// kappa_o + kappa_f <= 0, negative lengths, limits on counts. Empty when the grasp is fine.
std::vector<GraspProblem> validateGrasp(const Grasp& grasp);

/// A problem of a single contact, or empty; used by editors to refuse a value at the field.
std::vector<GraspProblem> validateContact(const Contact& contact, const std::string& path);
std::vector<GraspProblem> validateJoint(const Joint& joint, const std::string& path);

/// Problems of a link's profile (model/LinkProfile.h) and of where its contacts lie: at most
/// maxSegmentsPerLink segments, finite values, a half length > 0 of at most a quarter turn, valid
/// materials, and each contact on an element that exists, within it. Part of validateJoint.
std::vector<GraspProblem> validateProfile(const Link& link, const std::string& jointPath);
/// Whether the link has no profile, the default surface material and only pinned contacts (the
/// usual case before version 7: nothing for validateProfile to check).
bool profilePlain(const Link& link);
/// Whether validateProfile finds nothing, without building a message (a material other than a
/// plain diagonal one is left to validateProfile).
bool profileLooksValid(const Link& link);

/// Problems of the object outline (sizes > 0, a polygon of 3 to 256 vertices enclosing an area,
/// finite numbers), with paths like "object.outline.radius". The file loader applies the same
/// rules, so what an editor accepts always saves to a file that loads.
std::vector<GraspProblem> validateObjectShape(const ObjectShape& shape);

/// Problems of the palm (palm.thickness > 0; palm.points 2 to PalmLimits::maxPoints finite points,
/// 3 for a closed palm, no two consecutive ones the same).
std::vector<GraspProblem> validatePalm(const Palm& palm);

/// The ranges the loads are accepted in: far beyond any hand, short of where squares overflow.
struct LoadLimits {
    static constexpr double maxMass = 1e6;     ///< kg
    static constexpr double maxDistance = 1e3; ///< |centre of mass coordinate|, m
    static constexpr double maxGravity = 1e4;  ///< |gravity component|, m/s^2
    static constexpr double maxWrench = 1e9;   ///< |external force component|, N, and |moment|, Nm
};

/// Problems of the loads (object.mass, object.centre_of_mass.{x,y}, gravity.{x,y},
/// object.external_wrench.{x,y,moment}): finite and within LoadLimits.
std::vector<GraspProblem> validateLoad(const ObjectLoad& load);

/// Problems of the texts: the grasp's name and every finger's name at most
/// GraspLimits::maxNameBytes, the description at most maxDescriptionBytes (bytes of UTF-8), as
/// the file loader requires. Not part of validateGrasp(): a long name does not change the
/// mechanics; editors refuse it at the field and Save refuses to write it.
std::vector<GraspProblem> validateTexts(const Grasp& grasp);

/// Formats a number for messages: shortest form that reads back the same.
std::string formatNumber(double value);
/// Formats a computed value for messages: 6 significant digits.
std::string formatRounded(double value);

} // namespace prehensile
