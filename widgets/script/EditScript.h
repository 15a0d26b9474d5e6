#pragma once

#include "design/HandTemplate.h"

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace prehensile::widgets {

/// What one step of an edit script does (docs/headless.md).
enum class ScriptAction {
    Drag,   ///< a mouse drag on the canvas: press on a target, move, release
    Set,    ///< set one parameter, as the Properties panel does
    Select, ///< select a target (what Snap acts on)
    Undo,
    Redo,
    Balance,       ///< Balance forces with a minimum normal force
    ScaleSqueeze,  ///< Scale the internal (squeezing) force
    Snap,          ///< Snap a contact to the outline
    Close,         ///< Close the hand onto the outline (closeHand), with an optional squeeze
    KeepClosed,    ///< Turn "Keep fingers on the object" on or off
    New,           ///< File > New: the closed two-finger grasp round a stadium
    NewHand,       ///< File > New Hand: a hand from a template, closed and balanced (buildHandFromTemplate)
    AddFinger,     ///< Add Finger: the mirror image of the selected finger (else a default one)
    Delete,        ///< Delete the selected part
    Save,          ///< save the project (to `file`, or to the file it came from)
    Screenshot,    ///< render the window to a PNG
    WriteAnalysis, ///< the analysis as JSON, as prehensile-cli analyze --format json writes it
    Expect,        ///< assertions on the result
    Wait,          ///< run the event loop for a while (timers: autosave)
    Autosave,      ///< start autosaving, as the interactive editor does, and write the recovery file now
    Map,           ///< a stability map over two parameters (stabilityMap), kept for expect's "map"
    Optimise,      ///< the optimiser (optimiseDesign), its best design applied as one undo step when feasible
};

/// A parameter with a range: a map axis [PATH, FROM, TO, STEPS] or an optimiser's [PATH, LOWER, UPPER].
struct ScriptRange {
    std::string path;
    double from = 0.0;
    double to = 0.0;
    int steps = 0; ///< a map axis's; 0 for an optimiser's parameter
};

/// One step, with the fields its action uses. `where` names it in messages ("steps[3]").
struct ScriptStep {
    ScriptAction action = ScriptAction::Expect;
    std::string where;
    std::string name; ///< the "do" word

    std::string target;                  ///< drag, select, snap: "fingers[0].joints[1]", "outline.handles[0]", ...
    std::optional<Eigen::Vector2d> byMm; ///< drag: mouse travel, mm (x right, y up)
    std::optional<Eigen::Vector2d> toMm; ///< drag: where the grabbed point goes, mm in the base frame
    int moves = 10;                      ///< drag: mouse-move events between press and release
    bool shift = false;                  ///< drag: Shift held (a link end changes the link's length)

    std::string parameter;       ///< set, expect: a parameter path (ParameterPath.h, object.outline.*)
    std::optional<double> value; ///< set: SI value; expect: the exact value wanted (with tolerance)
    std::string text;            ///< set: a word value (object.outline.kind)
    bool expectRefused = false;  ///< set: the value must be refused

    int count = 1;             ///< undo, redo
    double minimumForce = 0.1; ///< balance, N
    double factor = 1.0;       ///< scale_squeeze
    double squeeze = 0.0;      ///< close: total normal force, N (0: keep the grasp's)
    bool on = true;            ///< keep_closed
    std::string file;          ///< save, screenshot, write_analysis, map (CSV), optimise (JSON report)
    // map, optimise
    std::optional<ScriptRange> mapX;             ///< map
    std::optional<ScriptRange> mapY;             ///< map
    std::string quantity = "lambda_min";         ///< map: mapQuantityFromName's word
    std::vector<ScriptRange> optimiseParameters; ///< optimise
    std::string objective = "lambda_min";        ///< optimise: designObjectiveFromName's word
    std::string method = "mma";                  ///< optimise: optimiserMethodFromName's word
    std::optional<double> minimumNormalForce;    ///< optimise: a constraint, N
    bool cleanLayout = false;                    ///< optimise: a constraint
    int evaluations = 400;                       ///< optimise
    bool apply = true;                           ///< optimise: apply the best design when feasible
    bool followOutline = false;                  ///< map, optimise
    bool reclose = false;                        ///< map, optimise
    bool rebalance = false;                      ///< map, optimise
    double seconds = 0.0;                        ///< wait
    HandTemplateSpec hand;                       ///< new_hand

    // expect
    std::vector<std::string> verdicts; ///< any of these verdicts
    std::optional<int> eigenvalue;     ///< index into the ascending eigenvalues of H^fs
    std::optional<double> minimum;     ///< of the eigenvalue or the parameter
    std::optional<double> maximum;
    double tolerance = 1e-9;            ///< for value
    std::optional<bool> noCheckErrors;  ///< no layout-check error
    std::optional<double> maxResidual;  ///< |G^fs| (force in N and moment in Nm, each) at most this
    std::optional<bool> modified;       ///< the document's modified mark
    std::optional<bool> graspValid;     ///< stable and no layout error (as analyze's grasp_valid)
    std::optional<std::string> banner;  ///< the analysis banner's text, exactly (e.g. "LAYOUT INVALID: 8 ERRORS")
    std::optional<bool> forceClosure;   ///< the grasp is force-closed (graspQuality)
    std::optional<std::string> epsilon; ///< "l1" or "l_infinity": Ferrari and Canny's epsilon, bounded by min/max
    /// "weakest", "counter_clockwise" or "clockwise": the load margin (N, or Nm for the moments;
    /// loadMargin, linear model), bounded by min/max; unbounded counts as infinite.
    std::optional<std::string> margin;
    /// "smallest", "largest", "positive_share" or "contour_segments" of the last map step, bounded by min/max.
    std::optional<std::string> map;
    /// "objective", "start_objective" or "evaluations" of the last optimise step, bounded by min/max.
    std::optional<std::string> optimised;
    std::optional<bool> optimiseFeasible; ///< the last optimise step found a design meeting every constraint
};

struct EditScript {
    std::string description;
    std::string project; ///< the project it runs on, relative to the script's folder (a FILE argument wins)
    std::vector<ScriptStep> steps;
};

/// A parsed script, or the first thing wrong with it, naming the step and field:
/// "steps[2].by_mm: expected [x, y] (two numbers, mm), got \"3\"".
struct EditScriptParse {
    std::optional<EditScript> script;
    std::string error;
};

EditScriptParse parseEditScript(const std::string& text);

/// Largest script file read, bytes.
inline constexpr std::size_t maxEditScriptBytes = 1 << 20;

} // namespace prehensile::widgets
