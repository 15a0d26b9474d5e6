#pragma once

#include "design/AnalysisReport.h"
#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <string>
#include <vector>

namespace prehensile {

/// The loads in one line: "load: none", "load: 50 g at (0, 0) mm under gravity (0, -9.81) m/s^2; ...".
std::string loadText(const Grasp& grasp, const Analysis& analysis);

/// The load margin in one line: "load margin (linear model): weakest force 2.37 N towards 319 deg ...".
std::string marginText(const LoadMargin& margin);

/// The load margin as JSON (docs/cli.md): available, why, model, weakest_force,
/// moment_counter_clockwise, moment_clockwise, directions and, with withCurve, curve (every
/// direction's angle, margin and first_contact; a margin of null is unbounded).
std::string marginToJson(const LoadMargin& margin, int indent = 2, bool withCurve = true);

/// Force closure and epsilon in one line: "force closure: yes; epsilon L1 0.88, ..." or
/// "force closure: no (why)".
std::string qualityText(const GraspQuality& quality);

/// The layout counts in words: "8 errors, 0 warnings", "not checked (...)".
std::string layoutSummaryText(const LayoutSummary& layout);

/// The analysis as JSON text (docs/cli.md lists the keys): verdict, stable, reason, hints (graspHints
/// in the command line's words), layout
/// (error and warning counts of checkLayout), grasp_valid (stable and no layout error), force_closure
/// and epsilon (graspQuality), load (the loads and their wrench), margin (loadMargin, without the
/// curve), wrench, stiffness, eigenvalues,
/// eigenvectors (row p belongs to eigenvalue p), stable, verdict, reason, in_equilibrium,
/// joint_torques, fingers (per-finger wrench, stiffness, Q), sensitivities, problems.
/// One rolling or sticking contact of an analysis: the friction its forces need (|f_t| / f_n) and
/// whether that is more than its coefficient (it slips).
struct ContactModelLine {
    std::string path;
    const Contact* contact = nullptr; ///< into the grasp
    double needed = 0.0;
    bool slips = false;
};

/// The rolling and sticking contacts of the analysis, in its order; empty for a sliding grasp.
std::vector<ContactModelLine> contactModelLines(const Analysis& analysis, const Grasp& grasp);

/// The report's hints, layout, margin and quality are written as they are: the writer computes
/// none of them (analysisReport does).
std::string analysisToJson(const Analysis& analysis, const Grasp& grasp, const AnalysisReport& report, int indent = 2);

/// The analysis as text for people; the hints are lines "hint: ..." under the verdict.
std::string analysisToText(const Analysis& analysis, const Grasp& grasp, const AnalysisReport& report);

/// analysisToJson and analysisToText with the report assembled for them (analysisReport, in the
/// command line's words).
std::string analysisToJson(const Analysis& analysis, const Grasp& grasp, int indent = 2);
std::string analysisToText(const Analysis& analysis, const Grasp& grasp);

} // namespace prehensile
