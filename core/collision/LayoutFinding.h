#pragma once

#include <Eigen/Core>
#include <numbers>
#include <string>
#include <vector>

namespace prehensile {

struct Grasp;

enum class FindingSeverity { Error, Warning, Info };

enum class FindingKind {
    LinkObjectPenetration, ///< a link (or the palm) goes into the object deeper than the tolerance
    LinkLinkOverlap,       ///< two non-adjacent links (or a link and the palm) overlap
    ContactGap,            ///< a contact point is off the object outline
    NormalMismatch,        ///< a finger normal is not opposite the outline normal
    CurvatureSum,          ///< kappa_o + kappa_f <= 0 at a contact
    CurvatureMismatch,     ///< a hand-set kappa_o differs from the outline's curvature there
    BaseOffPalm,           ///< a finger's base is off the palm plate (a warning)
    ChecksSkipped,         ///< checks that could not run: no outline (info), a layout too large (warning)
    BeyondLinkEnds,        ///< a profile segment or a pinned contact's pad lies past its link's ends, or a
                           ///< link of length 0 carries a contact or a segment
    JointOutsideLimits     ///< a joint's q0 lies below its q_min or above its q_max
};

/// A part of the layout a finding is about.
struct LayoutPart {
    enum class Kind { Object, Palm, Link, Contact };
    Kind kind = Kind::Object;
    int finger = -1;  ///< Palm (-1: the grasp's palm plate), Link, Contact
    int joint = -1;   ///< Link; Contact (-1: a base / palm contact)
    int contact = -1; ///< Contact

    friend bool operator==(const LayoutPart&, const LayoutPart&) = default;
};

/// One result of the layout checks. `value` is the measured quantity in SI units (penetration
/// or overlap depth and gap in m, angle in rad, curvature in 1/m); `place` is where it is, in
/// the base frame; `message` names the parts and the numbers (mm and degrees, as the editor shows).
struct LayoutFinding {
    FindingSeverity severity = FindingSeverity::Info;
    FindingKind kind = FindingKind::ChecksSkipped;
    std::vector<LayoutPart> parts;
    Eigen::Vector2d place = Eigen::Vector2d::Zero();
    double value = 0.0;
    std::string message;
    /// The unit of `value` when the kind alone does not say it (a joint limit: rad or m).
    const char* unit = nullptr;
};

/// Tolerances of the layout checks (docs/layout-checks.md).
struct LayoutCheckOptions {
    double penetrationTolerance = 1e-4;                ///< m: deepest a link may go into the object
    double linkOverlapTolerance = 1e-4;                ///< m: deepest two links may overlap
    double gapTolerance = 1e-4;                        ///< m: farthest a contact point may be off the outline
    double normalTolerance = std::numbers::pi / 180.0; ///< rad: finger normal vs -outline normal
    /// A hand-set kappa_o counts as the outline's when |kappa_o - kappa_outline| <= relative *
    /// max(|kappa_o|, |kappa_outline|) + absolute.
    double curvatureRelativeTolerance = 0.01;
    double curvatureAbsoluteTolerance = 0.1; ///< 1/m
    double chordTolerance = 1e-6;            ///< m: the outline's polygons stray from it by at most this
};

/// Largest layout, in m from the base origin, that checkLayout checks; a larger one gets a single
/// ChecksSkipped finding (the collision geometry is single precision, in mm).
inline constexpr double maxCheckedLayoutExtent = 100.0;

/// Every layout problem of the grasp in its drawn configuration: errors first, then warnings, then
/// information. Links are boxes of length x thickness about their axis; the palm is the grasp's
/// plate when it has one (a link's first mountLength may sit in it, and a finger base farther
/// than PalmLimits::mountTolerance from it is a warning), else a disc at each finger base of the
/// first link's thickness; the object is its outline.
std::vector<LayoutFinding> checkLayout(const Grasp& grasp, const LayoutCheckOptions& options = {});

bool hasErrors(const std::vector<LayoutFinding>& findings);

/// The layout half of the verdict, in counts.
struct LayoutSummary {
    int errors = 0;
    int warnings = 0;
    int info = 0;
    bool incomplete = false; ///< checks that should have run could not (checksIncomplete)
    bool hasOutline = true;  ///< false: the object has no outline, so nothing was checked against it
};

LayoutSummary summarizeLayout(const std::vector<LayoutFinding>& findings);

/// A grasp is valid when it is mechanically stable and its layout has no error and was checked
/// (docs/analysis.md, "Valid grasps"): stable numbers about contacts that float off the object,
/// or links inside it, are about a grasp that cannot exist.
inline bool graspValid(bool stable, const LayoutSummary& layout)
{
    return stable && layout.errors == 0 && !layout.incomplete;
}
/// True when checks that should have run could not (a ChecksSkipped warning): the layout is
/// then unknown, and `prehensile-cli check` fails as it does on an error.
bool checksIncomplete(const std::vector<LayoutFinding>& findings);
const char* severityName(FindingSeverity severity); ///< "error", "warning", "info"
const char* findingKindName(FindingKind kind);      ///< e.g. "link-object-penetration"
const char* partKindName(LayoutPart::Kind kind);    ///< "object", "palm", "link", "contact"
/// The part as a path in the project file: "object", "fingers[0]", "fingers[0].joints[1]", ...
std::string partPath(const LayoutPart& part);

} // namespace prehensile
