#pragma once

#include "equilibrium/ForceBalance.h"
#include "model/Grasp.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace prehensile {

/// The sense of q that closes a joint: its closingDirection when set (+1 or -1); otherwise the
/// sense in which the contacts of its link and of the links after it move along their outward
/// normals (for a revolute joint the sign of the sum of (p - o) x n_f over them, o the joint;
/// for a prismatic joint the sign of the sum of n_f . x, x its axis), so a link whose contacts
/// face left closes counter-clockwise; +1 when there are none.
int closingDirection(const Finger& finger, std::size_t joint);

struct CloseHandOptions {
    /// Total of the normal forces after closing, N; 0 keeps the grasp's total (1 N a contact
    /// when it has none).
    double squeeze = 0.0;
    /// The touch is found to this, rad for a revolute joint, m for a prismatic one.
    double tolerance = 1e-10;
    /// A pad this near the outline after closing touches it, m.
    double touchTolerance = 1e-7;
    /// Farthest a revolute joint turns while closing, rad.
    double maxTurn = 3.141592653589793;
    bool balance = true;
    BalanceOptions balanceOptions;
};

/// How far one joint moved.
struct ClosedJoint {
    int finger = 0;
    int joint = 0;
    int direction = 1;
    double from = 0.0; ///< q0 before, rad or m
    double to = 0.0;   ///< q0 after
    bool touched = false;
};

struct CloseHandResult {
    /// The closed grasp: present when the object has an outline, even with problems (then it
    /// shows how far the hand got).
    std::optional<Grasp> grasp;
    /// What stops the hand closing onto the object, each naming the finger, link or contact:
    /// a finger that cannot reach, links that would collide, a contact whose pad does not touch,
    /// forces that cannot balance. Empty when the result is closed and balanced.
    std::vector<std::string> problems;
    std::vector<ClosedJoint> joints;
    int createdContacts = 0;
    /// How many contacts on a profile element were removed because the element no longer touches.
    int removedContacts = 0;
    bool ok() const { return grasp.has_value() && problems.empty(); }
};

/// Closes the hand onto the object outline, GraspIt!'s auto-grasp for planar chains. Finger by
/// finger, base to tip, each joint moves in its closing direction until a link after it touches
/// the outline with its box or a pad (docs/layout-checks.md, "The link surface"), or until a
/// link would touch another link, which is reported. The first touch is found by conservative
/// advancement on Box2D distances of the links' polygons (b2Distance, with a margin for the
/// polygons' chords), then refined in double precision on the exact outline and pads to the
/// tolerance. A joint that turns maxTurn (a prismatic one, past the object) without a touch is
/// left where it was. Then every contact is placed on the outline (placeContactOnOutline), a
/// link that touches with none gets a flat contact where it touches (kappa_o from the outline),
/// and the normal forces are balanced (balanceForces) and scaled to the squeeze.
CloseHandResult closeHand(const Grasp& grasp, const CloseHandOptions& options = {});

/// Keeps a closed hand on the object after the object, a finger base, a link length or the
/// outline moved: from the present posture, Newton on the tangency conditions (every contact's
/// pad gap to the outline zero; the joints take the least-norm step of the linearised conditions,
/// to 1e-11 m), then the contacts placed on the outline, and the forces balanced and scaled to
/// the grasp's total. When Newton does not converge in a few steps (a contact the joints cannot
/// keep on the object), it falls back to closeHand.
CloseHandResult keepFingersClosed(const Grasp& grasp, const CloseHandOptions& options = {});

} // namespace prehensile
