#pragma once

#include "collision/LayoutFinding.h"
#include "mechanics/Analysis.h"
#include "model/Grasp.h"
#include "quality/GraspHints.h"
#include "quality/GraspQuality.h"
#include "quality/LoadMargin.h"

#include <vector>

namespace prehensile {

/// What a report of an analysis says beside the analysis itself: its hints, the layout's counts,
/// the load margin and the grasp quality. Assembled once (analysisReport) and written by
/// io/AnalysisJson, whose writers compute nothing.
struct AnalysisReport {
    std::vector<GraspHint> hints; ///< graspHints, in the reader's words
    LayoutSummary layout;         ///< summarizeLayout(checkLayout(grasp))
    LoadMargin margin;            ///< loadMargin(grasp, analysis), 360 directions
    GraspQuality quality;         ///< graspQuality(grasp)
};

/// The report of `analysis`, an analysis of `grasp`, with the hints in `reader`'s words.
AnalysisReport analysisReport(const Grasp& grasp, const Analysis& analysis,
                              HintReader reader = HintReader::CommandLine);

} // namespace prehensile
