#pragma once

#include "mechanics/Analysis.h"
#include "model/Grasp.h"

#include <string>

namespace prehensile {

struct LayoutSummary;

struct GraspQuality;

/// Force closure and epsilon in one line: "force closure: yes; epsilon L1 0.88, ..." or
/// "force closure: no (why)".
std::string qualityText(const GraspQuality& quality);

/// The layout counts in words: "8 errors, 0 warnings", "not checked (...)".
std::string layoutSummaryText(const LayoutSummary& layout);

/// The analysis as JSON text (docs/cli.md lists the keys): verdict, stable, reason, layout
/// (error and warning counts of checkLayout), grasp_valid (stable and no layout error), force_closure
/// and epsilon (graspQuality), wrench, stiffness, eigenvalues,
/// eigenvectors (row p belongs to eigenvalue p), stable, verdict, reason, in_equilibrium,
/// joint_torques, fingers (per-finger wrench, stiffness, Q), sensitivities, problems.
std::string analysisToJson(const Analysis& analysis, const Grasp& grasp, int indent = 2);

/// The analysis as text for people.
std::string analysisToText(const Analysis& analysis, const Grasp& grasp);

} // namespace prehensile
