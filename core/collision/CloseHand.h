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

/// What stopped a joint while the hand closed.
enum class StopCause {
    Object,          ///< a link from this joint on touches the object
    Link,            ///< a link from this joint on touches another link (`against`)
    Palm,            ///< a link from this joint on touches a palm disc (`against`, joint -1)
    JointLimit,      ///< the joint reached its q_min or q_max
    NothingInRange,  ///< nothing touched within maxTurn (a prismatic joint: past the object); left where it was
    TouchingAlready, ///< a link from this joint on touched the object as it stood; it did not move
    EarlierJoint,    ///< not closed: an earlier joint of the finger stopped on a link or the palm
    NothingMoves     ///< the joint drives no link with a body
};

/// The part of a link that touches or comes nearest.
enum class LinkPart {
    None,
    BoxEnd,  ///< an end face of the link's box (at the joint or at the next)
    BoxSide, ///< a long face of the link's box
    Pad,     ///< the pad of pinned contact `contact`
    Segment, ///< profile segment `segment` of the link
    Palm     ///< the palm plate (Grasp::palm); finger and joint -1
};

/// A part of a link: finger, joint (the link's), which part and, for a pad, its contact.
struct LinkPartRef {
    int finger = -1;
    int joint = -1; ///< -1 with finger set: that finger's palm disc; -1 with part Palm: the palm plate
    LinkPart part = LinkPart::None;
    int contact = -1;
    int segment = -1; ///< for a profile segment, its index in Link::profile

    friend bool operator==(const LinkPartRef&, const LinkPartRef&) = default;
};

/// Why a joint stopped where it did, and how far its links stay from the object there.
struct JointStop {
    StopCause cause = StopCause::NothingMoves;
    LinkPartRef touching; ///< the part of a moving link that touched (Object, Link, Palm, TouchingAlready)
    LinkPartRef against;  ///< what it touched (Link, Palm)
    /// Least gap between the object and the links from this joint on where it stopped, m
    /// (infinity: no link with a body), and the part that attains it.
    double gap = 0.0;
    LinkPartRef nearest;
};

/// How far one joint moved, and what stopped it.
struct ClosedJoint {
    int finger = 0;
    int joint = 0;
    int direction = 1;
    double from = 0.0; ///< q0 before, rad or m
    double to = 0.0;   ///< q0 after
    bool touched = false;
    JointStop stop;
    /// The stop in words: "fingers[1].joints[0] stopped after 34.2173 deg: the box end of
    /// fingers[1].joints[1] touches fingers[0].joints[1]; the pad of contact 0 of fingers[1].joints[1]
    /// stays 0.61 mm from the object" (angles to 1e-4 deg, lengths to 1e-4 mm).
    std::string explanation;
};

/// Short names for files and tests: "object", "link", "palm", "joint-limit", "nothing-in-range",
/// "touching-already", "earlier-joint", "nothing-moves"; "", "box-end", "box-side", "pad".
const char* stopCauseName(StopCause cause);
const char* linkPartName(LinkPart part);

/// One value keepFingersClosed changed: the path of the value in the project file
/// ("fingers[0].joints[1].q0", "fingers[0].joints[1].contacts[0].normal_tilt"), before and after
/// in SI units, and the value's display unit ("deg", "mm", "1/m").
struct ChangedValue {
    std::string path;
    double before = 0.0;
    double after = 0.0;
    const char* unit = "";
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
    /// keepFingersClosed only: every value it changed (joints' q0, contacts' position, surface
    /// offset, normal tilt, kappa_o), in the order of the file; forces, which always follow, apart.
    std::vector<ChangedValue> changed;
    /// keepFingersClosed only: it fell back to closeHand (Newton could not keep the contacts, or
    /// its state left a link body inside the object).
    bool fellBack = false;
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

/// The explanation of every joint, one a line, for a message.
std::string joinExplanations(const CloseHandResult& result);

/// The changed values for a person, at most `most` of them (deg and mm to 1e-4, 1/m to 6 digits):
/// "fingers[0].joints[1].q0 12.5 -> 13.1 deg, fingers[0].joints[1].contacts[0].normal_tilt 0 ->
/// 23.6 deg, and 2 more; 3 below the shown digits"; "nothing" when the list is empty.
std::string describeChanges(const std::vector<ChangedValue>& changed, std::size_t most = 4);

/// How deep the deepest link body (box and pads) of the grasp goes into the object, m (0 when
/// none does, and when the object has no outline): exact, the least signed distance of every
/// link's surface (linkGap).
double deepestLinkBody(const Grasp& grasp);

/// Deepest a link body may go into the object in a state keepFingersClosed accepts, m.
inline constexpr double keptBodyTolerance = 1e-6;

/// Keeps a closed hand on the object after the object, a finger base, a link length or the
/// outline moved: from the present posture, Newton on the tangency conditions (every contact's
/// pad gap to the outline zero; the joints take the least-norm step of the linearised conditions,
/// to 1e-11 m), then the contacts placed on the outline, and the forces balanced and scaled to
/// the grasp's total. When Newton does not converge in a few steps (a contact the joints cannot
/// keep on the object), or its state leaves a link body deeper than keptBodyTolerance inside the
/// object, it falls back to closeHand; when that also fails or leaves a body inside, it refuses:
/// no grasp, and the problems say why (the caller keeps the grasp it had). `changed` lists every
/// value of the accepted state that differs from the input.
CloseHandResult keepFingersClosed(const Grasp& grasp, const CloseHandOptions& options = {});

} // namespace prehensile
