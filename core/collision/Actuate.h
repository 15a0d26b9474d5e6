#pragma once

// Actuate (docs/analysis.md, "Actuation"): the fingers close as their tendons pull against the
// return springs, the quasi-static closing of an underactuated hand.

#include "collision/CloseHand.h"
#include "model/Grasp.h"
#include "model/Validation.h"

#include <optional>
#include <string>
#include <vector>

namespace prehensile {

struct ActuateOptions {
    /// The tension of the pulling tendon at the end of the closing, N (>= 0); nullopt keeps each
    /// tendon's tension from the file.
    std::optional<double> tension;
    /// Which tendon of each actuated finger `tension` sets (its index); nullopt: the finger's only
    /// tendon (a finger with several is refused, naming it).
    std::optional<int> tendon;
    /// The closing is searched in this many equal steps of the tension before each touch is refined.
    int steps = 64;
    /// Where the touch is found, as a fraction of the final tension.
    double tolerance = 1e-13;
};

/// How one joint of an actuated finger closed.
struct ActuatedJoint {
    int finger = 0;
    int joint = 0;
    double from = 0.0; ///< its rest angle (the posture at zero tension), rad or m
    double to = 0.0;   ///< q0 after the closing
    /// The tension at which it stopped moving (a link from it on, or after it, touched, or it met a
    /// limit), N; the final tension when it never stopped.
    double heldAt = 0.0;
    enum class Cause { Touch, Limit, Free } cause = Cause::Free;
    int touchingLink = -1; ///< the link whose touch holds it (Touch)
};

struct ActuateResult {
    /// The closed grasp, with its contacts where the profiles touch (their forces are computed on
    /// every analysis); nullopt when the input is refused.
    std::optional<Grasp> grasp;
    /// Why it cannot close (a bad option, a finger not actuated, a link inside the object at rest,
    /// a finger that cannot reach, links that collide), each naming the finger or the option.
    std::vector<std::string> problems;
    std::vector<ActuatedJoint> joints;
    int createdContacts = 0;
    /// The closed grasp's actuation problem: an ejected contact (its computed normal force not
    /// positive, in words) or an unbalanced joint; nullopt when every contact presses.
    std::optional<GraspProblem> ejection;
    bool ok() const { return grasp.has_value() && problems.empty(); }
};

/// Closes every actuated finger (forcesFromActuation, with the tension of options) as its tendon
/// pulls: the tension grows from zero; the free joints follow the equilibrium posture of the
/// springs, K_q (q - q_rest) = r t (with the held joints' terms on the right); when a link touches
/// the object it and every joint before it are held there, and the joints after it go on (the
/// proximal phalanx stops at its first touch and the distal ones wrap on); a joint that meets its
/// limit is held at it. The touch is bracketed in `steps` steps of tension and refined by
/// bisection on the exact gap (linkGap). The contacts are then made where the profiles touch and
/// placed on the outline (closeHand's contact making, the joints held), the layout is checked, and
/// the computed forces tell whether the grasp holds or ejects. Fingers that are not actuated stay.
ActuateResult actuate(const Grasp& grasp, const ActuateOptions& options = {});

/// What each joint did, one a line, for a person: "fingers[0].joints[0] closed 0 -> 41.3 deg, held
/// at 3.2 N by the touch of link 1" (angles to 0.1 deg, tensions to 3 digits).
std::vector<std::string> describeActuation(const Grasp& grasp, const ActuateResult& result);

} // namespace prehensile
