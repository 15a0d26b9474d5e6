#pragma once

#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace prehensile {

/// The hands a template builds (docs/templates.md).
enum class HandTemplateKind {
    ParallelGripper, ///< two opposed prismatic jaws, each one link (phalanges ignored)
    Fingers          ///< N revolute fingers spaced evenly round the object (2, 3 at 120 deg, 5 ...)
};

enum class TemplateObjectKind { Disc, Ellipse, Stadium, RoundedSquare };

/// The object a template grasps, sizes in m: disc (a = radius), ellipse (a, b = semi-axes),
/// stadium (a = end radius, b = straight length), rounded square (a = side, b = fillet radius).
struct TemplateObject {
    TemplateObjectKind kind = TemplateObjectKind::Disc;
    double a = 0.03;
    double b = 0.0;
};

/// Everything a hand template needs; the defaults make a three-finger hand round a 30 mm disc.
struct HandTemplateSpec {
    HandTemplateKind hand = HandTemplateKind::Fingers;
    int fingers = 3;   ///< 2 to maxTemplateFingers (a parallel gripper has 2)
    int phalanges = 3; ///< links per finger, 1 to GraspLimits::maxJoints
    /// Link lengths base to tip, m; fewer than the phalanges: the last repeats; empty: 0.85 times
    /// the object's bounding radius (the radius of the disc about its centre that holds it).
    std::vector<double> linkLengths;
    double linkThickness = 0.007; ///< m
    /// Each phalanx carries a rounded pad on its closing side (a circular arc over 90 % of the
    /// link, standing this far out of the box face in its middle) and a rounded tip (a quarter
    /// circle through the box's corner), so that a phalanx lying on a flat face touches at a point
    /// of curvature kappa_f > 0, as a point contact needs; 0: flat phalanges (box faces only), m.
    /// None: defaultPadBulge for an object with straight sides (stadium, rounded square), else 0
    /// (a convex finger surface on a curved object only lowers the rolling stiffness).
    std::optional<double> padBulge;
    /// Inner width of the palm frame (twice the distance of the finger bases from the object's
    /// centre), m; 0: chosen by the search.
    double palmWidth = 0.0;
    double palmThickness = 0.008; ///< m
    TemplateObject object;
    ContactModel contactModel = ContactModel::Sliding;
    double friction = 0.0;
    double squeeze = 1.0;        ///< total of the normal forces, N
    double jointStiffness = 5.0; ///< Nm/rad (N/m for a jaw: times 1000)
};

inline constexpr int maxTemplateFingers = 8;
/// The pad bulge a template gives an object with straight sides, m.
inline constexpr double defaultPadBulge = 0.0015;

/// The pad bulge of a template: its own, else the default for its object, m.
double padBulgeOf(const HandTemplateSpec& spec);

/// One placement of the hand round the object that the search tries.
struct TemplatePlacement {
    double baseDistance = 0.0;   ///< finger base from the object's centre, m
    double opening = 0.0;        ///< rad the fingers are opened past touching the object's bounding disc
    double objectRotation = 0.0; ///< rad
    /// Two fingers pinch from below (a V palm, mirror images closing towards each other): each
    /// base this far below the horizontal through the object's centre, rad; 0 for other hands.
    double spread = 0.0;
    /// Every joint after the first starts turned this far in its closing sense, rad: a curled
    /// finger sweeps less room while its first joint closes.
    double curl = 0.0;
};

/// The spec's problems in words, naming the field and value; empty when it can be built.
std::vector<std::string> validateHandTemplate(const HandTemplateSpec& spec);

/// The open hand: palm frame, fingers mounted on it and opened, the object at the centre. No
/// contacts yet: closing makes them where the links touch.
Grasp buildOpenHand(const HandTemplateSpec& spec, const TemplatePlacement& placement);

/// The placements the search tries, in order.
std::vector<TemplatePlacement> templatePlacements(const HandTemplateSpec& spec);

struct HandTemplateResult {
    /// The closed, balanced grasp: the first stable, layout-valid one found, else the best tried
    /// (empty when none closed at all).
    std::optional<Grasp> grasp;
    bool stable = false;
    bool layoutValid = false;
    Verdict verdict = Verdict::Degenerate;
    int tried = 0;
    /// When no stable valid grasp was found: why, and what to change, in words.
    std::string error;
    bool ok() const { return grasp.has_value() && stable && layoutValid; }
};

/// Builds the hand, closes it (closeHand), gives the contacts the spec's model and friction,
/// balances and analyses it; over templatePlacements until a stable, layout-valid grasp results.
HandTemplateResult buildHandFromTemplate(const HandTemplateSpec& spec);

/// The object of "disc:R", "ellipse:A,B", "stadium:R,L" or "rounded-square:S,R" (sizes in m), as
/// the CLI and edit scripts write it; nothing, with `error` saying what was expected, otherwise.
std::optional<TemplateObject> parseTemplateObject(std::string_view text, std::string& error);

/// The numbers of a comma-separated list ("0.03,0.02"), each a whole word; nothing otherwise.
std::optional<std::vector<double>> parseNumberList(std::string_view text);

/// "disc", "ellipse", "stadium", "rounded-square"; "parallel-gripper", "fingers".
const char* templateObjectName(TemplateObjectKind kind);
std::optional<TemplateObjectKind> templateObjectFromName(std::string_view name);
const char* handTemplateName(HandTemplateKind kind);
std::optional<HandTemplateKind> handTemplateFromName(std::string_view name);

} // namespace prehensile
